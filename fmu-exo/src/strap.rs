//! The compliant straps' stiffness and damping inside the exoskeleton's step
//! (`strap_stiffness_<j>`, `strap_damping_<j>`; couplings 0 and 1).
//!
//! With the human in compliant straps (fmu-human's `dynamics = 2`) the human FMU computes the
//! straps' torque on the exoskeleton's joints over the coming step, `tau_int_<j>`, and the
//! exoskeleton holds it over the step. Held, the straps' stiffness is a feedback loop sampled
//! at the exchange: the exoskeleton's light links on the 5000 N/m straps (joint-space about
//! 5500 N·m/rad at the hip, 1100 at the knee) swing far faster than a 0.1 s exchange can
//! sample, and a torque-free device diverges (docs/benchmark.md, `transparent`). With these
//! parameters the exoskeleton also feels, at every internal step, the straps' linearised
//! response to its own motion since the communication point with the human held there:
//! tau_int + K (q − q_k) + B (q̇ − q̇_k), K and B the diagonal of the straps' joint-space
//! stiffness J_eᵀ k J_e and damping J_eᵀ b J_e. The native engine takes the response
//! implicitly to the end of each internal step (`planar::add_straps`), as it does the joint
//! limits, since explicit at 1 ms the hip's 330 N·m·s/rad would outrun the thigh's inertia.
//!
//! Anchored at the communication point, the response also resists the exoskeleton following
//! the person within the step, about a damping K·H/2 per joint at a step H (measured:
//! docs/benchmark.md); anchored on an extrapolation of the exoskeleton's own motion instead it
//! did not stabilise the exchange.

use crate::params::Params;

/// The exoskeleton's joint angles and velocities at the communication point.
pub type Anchor = ([f64; 6], [f64; 6]);

/// The anchor of a step starting from (q, q̇), when the straps' response is in use.
pub fn anchor(p: &Params, q: [f64; 6], qd: [f64; 6]) -> Option<Anchor> {
    p.straps_in_use().then_some((q, qd))
}

/// Adds to `tau_int` (the torque on the human; the exoskeleton feels its negative) the straps'
/// response to the exoskeleton at (q, q̇), moved from the anchor.
pub fn respond(a: &Anchor, p: &Params, q: &[f64; 6], v: &[f64; 6], tau_int: &mut [f64; 6]) {
    spring_about(a, &p.strap_stiffness, &p.strap_damping, q, v, tau_int);
}

/// Adds to `tau_int` a joint-space spring and damper (stiffness `k`, damping `b` per joint)
/// about the anchor: k (q − q_k) + b (q̇ − q̇_k). The straps' response and the rigid coupling's
/// undelayed person impedance are both this.
pub fn spring_about(
    a: &Anchor,
    k: &[f64; 6],
    b: &[f64; 6],
    q: &[f64; 6],
    v: &[f64; 6],
    tau_int: &mut [f64; 6],
) {
    let (q_k, v_k) = a;
    for j in 0..6 {
        tau_int[j] += k[j] * (q[j] - q_k[j]) + b[j] * (v[j] - v_k[j]);
    }
}
