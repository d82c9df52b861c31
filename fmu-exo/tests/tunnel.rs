//! control_mode 2, the tunnel (`fmu_exo::tunnel`): the feed-forward alone inside a tunnel of
//! half-width tunnel_width_* around q_ref_*, a compliant wall (kp_*, kd_*) outside it.

mod common;
use common::*;
use fmu_exo::tunnel::wall;

/// A device without ground, the right knee bent so that every joint can move both ways.
fn device(mode: f64, extra: &[(&str, f64)]) -> Sim {
    let mut p = vec![
        ("control_mode", mode),
        ("ground_enabled", 0.0),
        ("q0_r_knee", 0.8),
        ("q0_l_knee", 0.6),
    ];
    p.extend_from_slice(extra);
    Sim::new(&p)
}

/// Runs 0.3 s of a feed-forward (inputs chosen to keep every joint within 0.5 rad of q_ref).
fn run_feed_forward(sim: &mut Sim) -> Vec<u64> {
    sim.set_joint("q_ref", [0.1, 0.8, 0.0, -0.1, 0.6, 0.05]);
    sim.set_joint("qd_ref", [0.5, -0.3, 0.2, 0.1, 0.0, -0.4]);
    sim.set_joint("tau_cmd", [1.5, -0.7, 0.2, -1.0, 0.4, -0.1]);
    let mut bits = Vec::new();
    for _ in 0..3 {
        sim.step(0.1);
        bits.extend(sim.output_bits());
    }
    bits
}

engine_test! {
    fn inside_the_tunnel_the_joint_feels_only_the_feed_forward() {
        // Gravity on, a wide tunnel that the motion never leaves: the torque mode's run bit
        // for bit; with the gravity compensation, the position mode's at zero gains (the
        // transparent device) bit for bit.
        let wide: Vec<(String, f64)> = joint_params("tunnel_width", &[0.9; 6]);
        let mut tunnel = by_ref(&wide);
        let mut torque = device(0.0, &[]);
        let mut inside = device(2.0, &tunnel);
        let want = run_feed_forward(&mut torque);
        assert_eq!(run_feed_forward(&mut inside), want);
        let q = inside.joint("q");
        assert!(q.iter().zip([0.1, 0.8, 0.0, -0.1, 0.6, 0.05]).all(|(a, b)| (a - b).abs() < 0.9), "{q:?}");
        assert!(q != [0.1, 0.8, 0.0, -0.1, 0.6, 0.05], "the joints did not move");
        let zero: Vec<(String, f64)> =
            [joint_params("kp", &[0.0; 6]), joint_params("kd", &[0.0; 6])].concat();
        let mut transparent = by_ref(&zero);
        transparent.push(("gravity_compensation", 1.0));
        let want = run_feed_forward(&mut device(1.0, &transparent));
        tunnel.push(("gravity_compensation", 1.0));
        assert_eq!(run_feed_forward(&mut device(2.0, &tunnel)), want);
    }
}

/// The actuator torques of the first internal step with the joints at q0, at rest, under the
/// references q_ref, qd_ref (no gravity, no feed-forward, kp 100, kd 10, width 0.1 rad).
fn first_torques(q0: [f64; 6], q_ref: [f64; 6], qd_ref: [f64; 6]) -> [f64; 6] {
    let p: Vec<(String, f64)> = [
        joint_params("q0", &q0),
        joint_params("kp", &[100.0; 6]),
        joint_params("kd", &[10.0; 6]),
        joint_params("tunnel_width", &[0.1; 6]),
    ]
    .concat();
    let mut p = by_ref(&p);
    p.extend([("control_mode", 2.0), ("ground_enabled", 0.0), ("gravity", 0.0)]);
    let mut sim = Sim::new(&p);
    sim.set_joint("q_ref", q_ref);
    sim.set_joint("qd_ref", qd_ref);
    sim.step(1e-3);
    sim.joint("tau_motor")
}

const Q0: [f64; 6] = [0.2, 0.8, 0.0, -0.1, 0.5, 0.1];

engine_test! {
    fn outside_the_tunnel_the_wall_pulls_back_by_kp_times_the_depth() {
        // Errors e = q_ref − q of +0.25, −0.3, +0.1 (on the wall), −0.05 (inside), +0.4, −0.15:
        // depths 0.15, 0.2, 0, 0, 0.3, 0.05 beyond the wall, towards the path.
        let e = [0.25, -0.3, 0.1, -0.05, 0.4, -0.15];
        let q_ref: [f64; 6] = std::array::from_fn(|j| Q0[j] + e[j]);
        let tau = first_torques(Q0, q_ref, [0.0; 6]);
        // The joints at rest: no damping; kp (|e| − w) with the sign of e.
        for (j, want) in [15.0, -20.0, 0.0, 0.0, 30.0, -5.0].into_iter().enumerate() {
            assert!((tau[j] - want).abs() < 1e-9, "{}: {} vs {want}", JOINTS[j], tau[j]);
        }
    }
}

#[test]
fn the_walls_damping_ramps_in_over_one_half_width() {
    // Depth d beyond the wall of half-width w: kp d + min(1, d / w) kd ė.
    let (kp, kd, w) = (100.0, 10.0, 0.1);
    assert_eq!(wall(kp, kd, w, 0.1, 2.0), 0.0);
    assert_eq!(wall(kp, kd, w, -0.07, 2.0), 0.0);
    assert!((wall(kp, kd, w, 0.15, 2.0) - (5.0 + 0.5 * 20.0)).abs() < 1e-12);
    assert!((wall(kp, kd, w, -0.3, 2.0) - (-20.0 + 20.0)).abs() < 1e-12);
    // Without a tunnel the wall is the PD.
    assert!((wall(kp, kd, 0.0, -0.3, 2.0) - (-30.0 + 20.0)).abs() < 1e-12);
}

engine_test! {
    fn the_walls_torque_is_continuous_at_the_wall() {
        // The right hip crossing the wall while moving 2 rad/s slower than the path: just
        // inside the torque is 0, just outside it is within kp δ + kd 2 δ / w of 0.
        let at = |e: f64| {
            let q_ref: [f64; 6] = std::array::from_fn(|j| Q0[j] + if j == 0 { e } else { 0.0 });
            first_torques(Q0, q_ref, [2.0, 0.0, 0.0, 0.0, 0.0, 0.0])[0]
        };
        let delta = 1e-6;
        assert_eq!(at(0.1 - delta), 0.0);
        let outside = at(0.1 + delta);
        assert!(outside > 0.0 && outside < 100.0 * delta + 10.0 * 2.0 * delta / 0.1 + 1e-9, "{outside}");
        // Deeper, the damping is in full: kp 0.2 + kd 2.
        assert!((at(0.3) - 40.0).abs() < 1e-6, "{}", at(0.3));
    }
}

#[test]
fn the_control_modes_are_torque_position_tunnel_and_nothing_else() {
    use fmi2_export::Model;
    let spec = fmu_exo::ExoModel::spec();
    let v = spec.by_name("control_mode").unwrap();
    assert!(format!("{v:?}").contains("ControlMode"), "{v:?}");
    for mode in [0.0, 1.0, 2.0] {
        assert!(Sim::try_new(&[("control_mode", mode)]).is_ok(), "control_mode {mode} refused");
    }
    for (name, x) in [("control_mode", 3.0), ("control_mode", -1.0), ("tunnel_width_l_knee", -0.1)]
    {
        match Sim::try_new(&[(name, x)]) {
            Ok(_) => panic!("{name} = {x} accepted"),
            Err(e) => assert!(e.log().contains(name), "message for {name}: {e}"),
        }
    }
}
