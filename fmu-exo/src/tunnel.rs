//! `control_mode` 2, the tunnel: path control in the exoskeleton's own internal step, after
//! the Lokomat's path controller (Duschau-Wicke, von Zitzewitz, Caprez, Lünenburger and
//! Riener, "Path control: a method for patient-cooperative robot-aided gait rehabilitation",
//! IEEE TNSRE 18(1), 2010).
//!
//! The controller streams the path as `q_ref_<j>`, `qd_ref_<j>` and a feed-forward
//! `tau_cmd_<j>`. Per joint, with e = q_ref − q and the tunnel's half-width w
//! (`tunnel_width_<j>`):
//! - inside the tunnel, |e| ≤ w, the joint gets the feed-forward alone (plus the gravity
//!   compensation of the exoskeleton's own links, with `gravity_compensation`, as in position
//!   mode): zero impedance, the person moves freely;
//! - outside it a compliant wall, kp·(e ∓ w) + s·kd·(q̇_ref − q̇) with s = min(1, (|e| − w)/w)
//!   (s = 1 when w = 0, the plain PD): the stiffness pulls the joint back to the tunnel's
//!   nearest wall, not to the path; the damping is ramped in over one half-width beyond the
//!   wall so that the torque is continuous when the joint crosses it.
//!
//! The wall is evaluated at the start of each internal step (explicit): unlike position
//! mode's implicit PD, a crossing of the wall inside the step is not anticipated. Explicit,
//! kd·dt_internal must stay below twice the joint's apparent inertia (the initialization
//! warns, as for the explicit PD). The command does not depend on the engine: both engines
//! run it.

use crate::dynamics::Vec7;
use crate::params::Params;

/// `control_mode` value of the tunnel.
pub const CONTROL_TUNNEL: i32 = 2;

/// The wall's torque for the tracking error `e` = q_ref − q and its rate `ed` = q̇_ref − q̇,
/// at a half-width `w`: 0 inside (|e| ≤ w).
pub fn wall(kp: f64, kd: f64, w: f64, e: f64, ed: f64) -> f64 {
    let depth = e.abs() - w;
    if !(depth > 0.0) {
        return 0.0;
    }
    let s = if w > 0.0 { (depth / w).min(1.0) } else { 1.0 };
    kp * depth.copysign(e) + s * kd * ed
}

/// The streamed path of one communication step: `q_ref_<j>`, `qd_ref_<j>`, `tau_cmd_<j>`.
pub struct Path<'a> {
    /// The path's joint angles, `q_ref_<j>` (rad).
    pub q_ref: &'a [f64; 6],
    /// The path's joint velocities, `qd_ref_<j>` (rad/s).
    pub qd_ref: &'a [f64; 6],
    /// The feed-forward torques, `tau_cmd_<j>` (N·m).
    pub tau_cmd: &'a [f64; 6],
}

/// The actuator torques of the tunnel at the joint state (q, v), before saturation.
pub fn command(
    p: &Params,
    path: &Path,
    q: &[f64; 6],
    v: &[f64; 6],
    gravity_own: &Vec7,
) -> [f64; 6] {
    std::array::from_fn(|j| {
        let mut tau = path.tau_cmd[j];
        if p.gravity_compensation {
            tau -= gravity_own[1 + j];
        }
        let e = path.q_ref[j] - q[j];
        if e.abs() > p.tunnel_width[j] {
            tau += wall(p.kp[j], p.kd[j], p.tunnel_width[j], e, path.qd_ref[j] - v[j]);
        }
        tau
    })
}
