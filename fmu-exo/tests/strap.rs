//! The compliant straps' joint-space stiffness and damping inside the exoskeleton's step
//! (`strap_stiffness_*`, `strap_damping_*`; couplings 0 and 1, native engine): the held
//! tau_int_* plus the straps' response to the joint's motion since the communication point,
//! implicit in the engine's step.

mod common;
use common::*;

/// The right knee's excursion over one doStep of 0.3 s from rest at 0.5 rad, under a held
/// tau_int_r_knee of −1 N·m (the exoskeleton feels +1 N·m) and the strap stiffness `k` and
/// damping `b` at the knee: no gravity, no ground, no actuator torque (coupling 0).
fn knee_excursion(k: f64, b: f64) -> f64 {
    let p = [
        ("control_mode", 0.0),
        ("gravity", 0.0),
        ("ground_enabled", 0.0),
        ("q0_r_knee", 0.5),
        ("strap_stiffness_r_knee", k),
        ("strap_damping_r_knee", b),
    ];
    let mut sim = Sim::new(&p);
    sim.set("tau_int_r_knee", -1.0);
    sim.step(0.3);
    sim.real("q_r_knee") - 0.5
}

#[test]
fn the_straps_stiffness_acts_as_a_spring_about_the_communication_point() {
    // Undamped, from rest, a spring of 20 N·m/rad under 1 N·m swings between 0 and 2 / 20
    // rad from where the step began, whatever the inertia; held, the torque accelerates the
    // exoskeleton's shank and foot well beyond.
    let spring = knee_excursion(20.0, 0.0);
    assert!(spring > 0.0 && spring <= 0.1 + 1e-3, "{spring}");
    let held = knee_excursion(0.0, 0.0);
    assert!(held > 2.0 * 0.1, "{held}");
    // The default straps' knee stiffness and damping (1137 N·m/rad, 68.2 N·m·s/rad): the
    // static deflection 1 / 1137 rad, never more than twice it.
    let stiff = knee_excursion(1137.0, 68.2);
    assert!(stiff > 0.0 && stiff < 2.0 / 1137.0, "{stiff}");
}

#[test]
fn the_hip_straps_are_stable_at_the_internal_step() {
    // The default straps' hip stiffness and damping, 5525 N·m/rad and 331.5 N·m·s/rad: the
    // damping alone is far more than twice the exoskeleton's thigh inertia per 1 ms step, so
    // taken explicitly it would flip the velocity's sign and grow at every internal step.
    // Implicit, 10 N·m held on the hip over a 0.3 s step deflects it by the static 10 / 5525
    // rad, never more than twice that, and every joint stays finite.
    let p = [
        ("control_mode", 0.0),
        ("gravity", 0.0),
        ("ground_enabled", 0.0),
        ("strap_stiffness_r_hip", 5525.0),
        ("strap_damping_r_hip", 331.5),
    ];
    let mut sim = Sim::new(&p);
    sim.set("tau_int_r_hip", -10.0);
    sim.step(0.3);
    assert!(sim.joint("qd").iter().all(|v| v.is_finite()));
    let q = sim.real("q_r_hip");
    assert!(q > 0.0 && q < 2.0 * 10.0 / 5525.0, "{q}");
}

#[test]
fn the_rapier_engine_refuses_the_straps_response() {
    let err = Sim::try_new(&[("engine", 1.0), ("strap_damping_l_knee", 10.0)])
        .err()
        .expect("rapier with strap_* set must be refused");
    let log = err.log();
    assert!(log.contains("strap_stiffness") && log.contains("engine"), "{log}");
}

/// The joint outputs' bits after 1 s of position control from a flexed knee, with `extra`.
fn rigid_run(extra: &[(&str, f64)]) -> Vec<u64> {
    let mut p = vec![("coupling", 2.0), ("ground_enabled", 0.0), ("q0_r_knee", 0.5)];
    p.extend_from_slice(extra);
    let mut sim = Sim::new(&p);
    sim.set("tau_cns_r_knee", 2.0);
    for _ in 0..10 {
        sim.step(0.1);
    }
    sim.output_bits()
}

#[test]
fn unset_or_with_the_rigid_coupling_the_straps_change_nothing() {
    let plain = rigid_run(&[]);
    assert_eq!(rigid_run(&[("strap_stiffness_r_knee", 1137.0)]), plain);
    // Coupling 0 with the parameters at 0 is the held exchange, bit for bit.
    let held = |extra: &[(&str, f64)]| {
        let mut p = vec![("control_mode", 0.0), ("ground_enabled", 0.0), ("q0_r_knee", 0.5)];
        p.extend_from_slice(extra);
        let mut sim = Sim::new(&p);
        sim.set("tau_int_r_knee", -1.0);
        sim.step(0.3);
        sim.output_bits()
    };
    let zero = [("strap_stiffness_r_knee", 0.0), ("strap_damping_r_knee", 0.0)];
    assert_eq!(held(&zero), held(&[]));
    assert_ne!(held(&[("strap_stiffness_r_knee", 20.0)]), held(&[]));
}
