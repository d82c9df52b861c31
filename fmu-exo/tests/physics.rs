//! The multibody against analytic and independently computed results.

mod common;
use common::*;

const DEG: f64 = std::f64::consts::PI / 180.0;

/// Wide limits so that free-swing tests never touch them.
const WIDE: [(&str, f64); 6] = [
    ("hip_min", -3.0),
    ("hip_max", 3.0),
    ("knee_min", -3.0),
    ("knee_max", 3.0),
    ("ankle_min", -3.0),
    ("ankle_max", 3.0),
];

engine_test! {
fn compound_pendulum_period_matches_analytic() {
    // Thigh alone: shank and foot made negligible, so the right leg is a compound pendulum
    // about the hip with I = I_c + m d².
    let theta0 = 0.1;
    let mut p: Vec<(&str, f64)> = vec![
        ("control_mode", 0.0),
        ("ground_enabled", 0.0),
        ("mass_shank", 1e-6),
        ("inertia_shank", 1e-9),
        ("mass_foot", 1e-6),
        ("inertia_foot", 1e-9),
        ("q0_r_hip", theta0),
    ];
    p.extend_from_slice(&WIDE);
    let mut sim = Sim::new(&p);
    let (m, d, ic, g): (f64, f64, f64, f64) = (1.715, 0.18, 0.025, 9.81);
    let t0 = 2.0 * std::f64::consts::PI * ((ic + m * d * d) / (m * g * d)).sqrt();
    let t_exact = t0 * (1.0 + theta0 * theta0 / 16.0 + 11.0 * theta0.powi(4) / 3072.0);
    // Downward zero crossings of the hip angle, interpolated linearly.
    let h = 1e-3;
    let mut prev = sim.real("q_r_hip");
    let mut crossings = Vec::new();
    while sim.t < 3.0 * t_exact {
        sim.step(h);
        let q = sim.real("q_r_hip");
        if prev > 0.0 && q <= 0.0 {
            crossings.push(sim.t - h * q / (q - prev));
        }
        prev = q;
    }
    assert!(crossings.len() >= 2, "no full period in {crossings:?}");
    let n = crossings.len() - 1;
    let period = (crossings[n] - crossings[0]) / n as f64;
    let err = (period - t_exact) / t_exact;
    println!("pendulum period {period:.6} s, analytic {t_exact:.6} s, relative error {err:.2e}");
    assert!(err.abs() < 2e-3, "period {period} vs analytic {t_exact} (error {err:.2e})");
}
}

engine_test! {
fn free_triple_pendulum_conserves_energy() {
    let mut p: Vec<(&str, f64)> = vec![
        ("control_mode", 0.0),
        ("ground_enabled", 0.0),
        ("q0_r_hip", 0.4),
        ("q0_r_knee", 0.6),
        ("q0_r_ankle", -0.2),
        ("q0_l_hip", -0.3),
    ];
    p.extend_from_slice(&WIDE);
    let mut sim = Sim::new(&p);
    let energy = |s: &Sim| s.inst.model().running.as_ref().unwrap().energy();
    let e0 = energy(&sim);
    // Energy swing scale: the potential energy above the hanging rest pose.
    let rest = Sim::new(&[("control_mode", 0.0), ("ground_enabled", 0.0)]);
    let scale = e0 - energy(&rest);
    let mut worst: f64 = 0.0;
    let mut last = 0.0;
    while sim.t < 4.0 {
        sim.step(0.01);
        last = energy(&sim) - e0;
        worst = worst.max(last.abs());
    }
    println!(
        "energy: initial swing energy {scale:.4} J, max |drift| {worst:.3e} J ({:.2e} relative), final {last:.3e} J",
        worst / scale
    );
    assert!(scale > 1.0);
    assert!(worst / scale < 1e-2, "energy drift {worst} J of {scale} J");
}
}

engine_test! {
fn pure_joint_torque_gives_inverse_mass_matrix_times_torque() {
    let q = [0.4, 0.7, -0.2, -0.1, 0.3, 0.2];
    let tau_cmd = [3.0, -2.0, 0.5, 1.0, 2.0, -0.3];
    let tau_int = [0.0, 1.5, 0.0, -0.5, 0.0, 0.2];
    let mut p: Vec<(&str, f64)> = vec![
        ("control_mode", 0.0),
        ("ground_enabled", 0.0),
        ("gravity", 0.0),
        ("dt_internal", 1e-5),
    ];
    let names: Vec<String> = JOINTS.iter().map(|j| format!("q0_{j}")).collect();
    for j in 0..6 {
        p.push((names[j].as_str(), q[j]));
    }
    let mut sim = Sim::new(&p);
    sim.set_joint("tau_cmd", tau_cmd);
    sim.set_joint("tau_int", tau_int);
    sim.step(1e-5);
    let qdd = sim.joint("qdd");
    let tau_motor = sim.joint("tau_motor");
    let leg = Leg { gravity: 0.0, ..DEFAULT_LEG };
    for side in 0..2 {
        let o = 3 * side;
        let qs = [q[o], q[o + 1], q[o + 2]];
        // The exoskeleton feels its motor torque minus the torque it applies to the human.
        let tau: [f64; 3] = std::array::from_fn(|k| tau_cmd[o + k] - tau_int[o + k]);
        let expected = solve3(leg.mass_matrix(qs), tau);
        for k in 0..3 {
            assert_eq!(tau_motor[o + k], tau_cmd[o + k]);
            let err = (qdd[o + k] - expected[k]).abs();
            println!("{}: qdd {:.6} oracle {:.6}", JOINTS[o + k], qdd[o + k], expected[k]);
            assert!(
                err < 1e-4 * expected[k].abs().max(1.0),
                "{}: qdd {} vs M⁻¹τ {}",
                JOINTS[o + k],
                qdd[o + k],
                expected[k]
            );
        }
    }
}
}

engine_test! {
fn forward_dynamics_with_gravity_and_velocities_matches_the_lagrangian() {
    // Gravity, velocity-product terms and joint torques at once, over one 1 µs step.
    let q = [0.5, 0.8, -0.2, -0.3, 0.4, 0.15];
    let qd = [1.5, -2.0, 3.0, -1.0, 2.5, -1.5];
    let tau = [5.0, -3.0, 1.0, -2.0, 4.0, 0.5];
    let qdd = qdd_after_one_step(&[], q, qd, tau, 1e-6);
    for side in 0..2 {
        let o = 3 * side;
        let expected = DEFAULT_LEG.forward_dynamics(
            [q[o], q[o + 1], q[o + 2]],
            [qd[o], qd[o + 1], qd[o + 2]],
            [tau[o], tau[o + 1], tau[o + 2]],
        );
        for k in 0..3 {
            println!("{}: qdd {:.5} oracle {:.5}", JOINTS[o + k], qdd[o + k], expected[k]);
            assert_rel(JOINTS[o + k], qdd[o + k], expected[k], 1e-3);
        }
    }
}
}

engine_test! {
fn holding_torque_equals_gravity_moment() {
    let q_ref = [0.5, 0.6, 0.1, -0.2, 0.3, -0.1];
    let mut sim = Sim::new(&[("control_mode", 1.0), ("ground_enabled", 0.0)]);
    sim.set_joint("q_ref", q_ref);
    for _ in 0..30 {
        sim.step(0.1);
    }
    let q = sim.joint("q");
    let tau = sim.joint("tau_motor");
    for side in 0..2 {
        let o = 3 * side;
        let g = DEFAULT_LEG.holding_torque([q[o], q[o + 1], q[o + 2]]);
        for k in 0..3 {
            println!("{}: tau_motor {:.6} gravity moment {:.6}", JOINTS[o + k], tau[o + k], g[k]);
            assert!(
                (tau[o + k] - g[k]).abs() < 1e-3,
                "{}: {} vs {}",
                JOINTS[o + k],
                tau[o + k],
                g[k]
            );
        }
    }
}
}

engine_test! {
fn gravity_compensation_removes_the_static_error() {
    let q_ref = [0.5, 0.6, 0.1, -0.2, 0.3, -0.1];
    let mut plain = Sim::new(&[("ground_enabled", 0.0)]);
    let mut comp = Sim::new(&[("ground_enabled", 0.0), ("gravity_compensation", 1.0)]);
    for s in [&mut plain, &mut comp] {
        s.set_joint("q_ref", q_ref);
        for _ in 0..30 {
            s.step(0.1);
        }
    }
    let (qp, qc) = (plain.joint("q"), comp.joint("q"));
    for j in 0..6 {
        let o = j / 3 * 3;
        let g = DEFAULT_LEG.holding_torque([qp[o], qp[o + 1], qp[o + 2]])[j % 3];
        assert!(
            (qc[j] - q_ref[j]).abs() < 1e-6,
            "{}: compensated error {}",
            JOINTS[j],
            qc[j] - q_ref[j]
        );
        // Without compensation the static error is the gravity moment over the stiffness.
        let expected = -g / 400.0;
        assert!(
            ((qp[j] - q_ref[j]) - expected).abs() < 1e-3 * expected.abs() + 1e-7,
            "{}: plain error {} vs -G/Kp {}",
            JOINTS[j],
            qp[j] - q_ref[j],
            expected
        );
    }
}
}

engine_test! {
fn standing_on_the_ground_carries_the_unsupported_weight() {
    // Slider pelvis, straight legs held in position mode, 30 % body-weight support.
    let bws = 0.3;
    let mut sim = Sim::new(&[
        ("pelvis_mode", 1.0),
        ("bws_fraction", bws),
        ("pelvis_clearance", 0.01),
        ("coupling", 2.0),
        ("add_mass_pelvis", 20.0),
        ("gravity_compensation", 1.0),
    ]);
    for _ in 0..15 {
        sim.step(0.1);
    }
    let total = 7.591 + 2.0 * (1.715 + 1.647 + 0.909) + 20.0;
    let expected = (1.0 - bws) * total * 9.81;
    let (r, l) = (sim.real("grf_r"), sim.real("grf_l"));
    let pen = sim.real("penetration");
    println!("grf_r {r:.3} N, grf_l {l:.3} N, sum {:.3} N, expected {expected:.3} N, penetration {:.2} mm, pelvis_y {:.4} m", r + l, pen * 1e3, sim.real("pelvis_y"));
    assert!(((r + l) - expected).abs() < 0.01 * expected, "sum {} vs {expected}", r + l);
    assert!((r - l).abs() < 0.02 * expected, "asymmetric: {r} vs {l}");
    assert!(
        sim.boolean("heel_r")
            && sim.boolean("toe_r")
            && sim.boolean("heel_l")
            && sim.boolean("toe_l")
    );
    assert!(pen < 0.5e-3, "penetration {pen} m");
    // The pelvis rests where the soles touch the ground.
    let stand = 0.42 + 0.43 + 0.07;
    assert!((sim.real("pelvis_y") - stand).abs() < 3e-3, "pelvis at {}", sim.real("pelvis_y"));
}
}

engine_test! {
fn a_drop_onto_the_ground_penetrates_little() {
    // Slider pelvis released 5 cm above the ground with held straight legs, no support.
    let mut sim = Sim::new(&[
        ("pelvis_mode", 1.0),
        ("pelvis_clearance", 0.05),
        ("gravity_compensation", 1.0),
    ]);
    let mut peak: f64 = 0.0;
    let mut grf_peak: f64 = 0.0;
    while sim.t < 0.6 {
        sim.step(1e-3);
        peak = peak.max(sim.real("penetration"));
        grf_peak = grf_peak.max(sim.real("grf_r") + sim.real("grf_l"));
    }
    let weight = (7.591 + 2.0 * (1.715 + 1.647 + 0.909)) * 9.81;
    println!(
        "drop from 5 cm: peak penetration {:.2} mm, peak vertical reaction {grf_peak:.0} N ({:.1} body weights), final {:.1} N",
        peak * 1e3,
        grf_peak / weight,
        sim.real("grf_r") + sim.real("grf_l")
    );
    assert!(peak < 3e-3, "peak penetration {peak} m");
    assert!(grf_peak > weight, "the impact should load the feet more than the weight");
}
}

engine_test! {
fn limits_hold_under_impact() {
    // Full torque into the knee flexion and hip extension limits, sampled every internal step.
    let mut sim = Sim::new(&[("control_mode", 0.0), ("ground_enabled", 0.0)]);
    sim.set("tau_cmd_r_knee", 40.0);
    sim.set("tau_cmd_l_hip", -40.0);
    sim.set("tau_cmd_l_ankle", 40.0);
    let (mut knee, mut hip, mut ankle) = (f64::MIN, f64::MAX, f64::MIN);
    while sim.t < 0.8 {
        sim.step(1e-3);
        knee = knee.max(sim.real("q_r_knee"));
        hip = hip.min(sim.real("q_l_hip"));
        ankle = ankle.max(sim.real("q_l_ankle"));
    }
    println!(
        "knee max {:.3} deg, hip min {:.3} deg, ankle max {:.3} deg",
        knee / DEG,
        hip / DEG,
        ankle / DEG
    );
    for (what, x, lim) in
        [("knee", knee, 100.0 * DEG), ("hip", -hip, 25.0 * DEG), ("ankle", ankle, 25.0 * DEG)]
    {
        assert!(x > lim - 0.5 * DEG, "{what} never reached its limit: {x}");
        assert!(x < lim + 0.5 * DEG, "{what} overshoots its limit: {} deg", x / DEG);
    }
    // Resting on the limit: the final value sits at the limit.
    assert!((sim.real("q_r_knee") - 100.0 * DEG).abs() < 0.2 * DEG);
}
}

engine_test! {
fn treadmill_belt_drags_loaded_feet_backwards() {
    // A standing exoskeleton with held joints: on a still belt the hips stay put; on a moving
    // belt friction pulls the feet back harder than the hip actuators can resist, so the
    // hips extend.
    let hips = |belt: f64| {
        let mut sim = Sim::new(&[
            ("pelvis_mode", 1.0),
            ("pelvis_clearance", 0.005),
            ("belt_speed", belt),
            ("gravity_compensation", 1.0),
        ]);
        for _ in 0..3 {
            sim.step(0.1);
        }
        (sim.real("q_r_hip"), sim.real("q_l_hip"), sim.real("tau_motor_r_hip"))
    };
    let (r0, l0, _) = hips(0.0);
    let (r1, l1, tau) = hips(0.5);
    println!("still belt: hips {r0:.4} {l0:.4}; belt 0.5 m/s: hips {r1:.4} {l1:.4}, r_hip torque {tau:.2}");
    assert!(r0.abs() < 0.01 && l0.abs() < 0.01);
    assert!(r1 < -0.05 && l1 < -0.05);
    assert!(tau > 39.0, "the hip actuator resists the drag at its limit: {tau}");
}
}

engine_test! {
fn bad_parameters_fail_with_their_name() {
    for (name, x) in [
        ("q0_r_knee", -0.2),
        ("dt_internal", 0.0),
        ("disturbance_joint", 7.0),
        ("mass_thigh", 0.0),
        ("control_mode", 3.0),
        ("bws_fraction", 1.5),
    ] {
        match Sim::try_new(&[(name, x)]) {
            Ok(_) => panic!("{name} = {x} accepted"),
            Err(e) => assert!(e.log().contains(name), "message for {name}: {e}"),
        }
    }
}
}

engine_test! {
fn attached_mass_properties_combine_rigidly_with_the_links() {
    // A strapped human segment on each right link: the leg moves like one made of the combined
    // rigid bodies (parallel-axis theorem), and gravity compensation leaves the attached weight
    // to the PD (it compensates the exoskeleton's own links only).
    let add = [(2.0, 0.02, -0.2, 0.03), (1.5, -0.01, -0.15, 0.02), (0.8, 0.06, -0.05, 0.004)];
    let attached = attached_params(&["thigh_r", "shank_r", "foot_r"], &add);
    attached_segments_add_their_inertia(&attached, &add);
    gravity_compensation_leaves_the_attached_weight_to_the_pd(&attached, &add);
}
}

/// Two rigid bodies (mass, com_x, com_y, inertia) as one, about their common centre of mass.
fn combine_rigidly(own: Seg, a: Seg) -> Seg {
    let m = own.0 + a.0;
    let cx = (own.0 * own.1 + a.0 * a.1) / m;
    let cy = (own.0 * own.2 + a.0 * a.2) / m;
    let d2 = |s: Seg| (s.1 - cx).powi(2) + (s.2 - cy).powi(2);
    (m, cx, cy, own.3 + own.0 * d2(own) + a.3 + a.0 * d2(a))
}

/// (mass, com_x, com_y, inertia).
type Seg = (f64, f64, f64, f64);

/// The right leg's values, the left leg's zero.
fn right_leg(x: [f64; 3]) -> [f64; 6] {
    [x[0], x[1], x[2], 0.0, 0.0, 0.0]
}

/// Without gravity, the accelerations under joint torques are those of the combined links.
fn attached_segments_add_their_inertia(attached: &[(String, f64)], add: &[Seg; 3]) {
    let mut extra = vec![("coupling".to_string(), 2.0), ("gravity".to_string(), 0.0)];
    extra.extend_from_slice(attached);
    let q = [0.3, 0.5, 0.1];
    let tau = [4.0, -2.0, 1.0];
    let qdd = qdd_after_one_step(&extra, right_leg(q), [0.0; 6], right_leg(tau), 1e-5);
    let mut leg = Leg { gravity: 0.0, ..DEFAULT_LEG };
    for (k, a) in add.iter().enumerate() {
        leg.seg[k] = combine_rigidly(DEFAULT_LEG.seg[k], *a);
    }
    let expected = solve3(leg.mass_matrix(q), tau);
    for k in 0..3 {
        assert_rel(JOINTS[k], qdd[k], expected[k], 1e-4);
    }
}

/// Held at a pose with gravity compensation: the static error is the attached weight's
/// moment over the stiffness.
fn gravity_compensation_leaves_the_attached_weight_to_the_pd(
    attached: &[(String, f64)],
    add: &[Seg; 3],
) {
    let mut p2: Vec<(&str, f64)> =
        vec![("coupling", 2.0), ("ground_enabled", 0.0), ("gravity_compensation", 1.0)];
    p2.extend(by_ref(attached));
    let mut held = Sim::new(&p2);
    let q_ref = [0.4, 0.6, 0.1, 0.0, 0.0, 0.0];
    held.set_joint("q_ref", q_ref);
    for _ in 0..30 {
        held.step(0.1);
    }
    let qh = held.joint("q");
    let mut attached_only = Leg { ..DEFAULT_LEG };
    attached_only.seg[..3].copy_from_slice(&add[..3]);
    let g = attached_only.holding_torque([qh[0], qh[1], qh[2]]);
    for k in 0..3 {
        let err = qh[k] - q_ref[k];
        assert!(
            (err + g[k] / 400.0).abs() < 1e-3 * (g[k] / 400.0).abs() + 1e-7,
            "{}: error {err} vs -G_attached/Kp {}",
            JOINTS[k],
            -g[k] / 400.0
        );
    }
}

engine_test! {
fn sign_conventions_flexion_and_dorsiflexion_are_positive() {
    // World axes: x anterior, y up, z right. Link frames sit at their proximal joints.
    let pose = |q: [f64; 3]| {
        let sim = Sim::new(&[
            ("control_mode", 0.0),
            ("ground_enabled", 0.0),
            ("q0_r_hip", q[0]),
            ("q0_r_knee", q[1]),
            ("q0_r_ankle", q[2]),
        ]);
        let run = sim.inst.model().running.as_ref().unwrap();
        let k = run.engine.kinematics(&run.params);
        let knee = k.origin[2];
        let ankle = k.origin[3];
        let toe = k.point(3, [0.17, -0.05]);
        // The lateral axis exists only in rapier's 3-D world; the planar engine puts the
        // right leg on +z by its definition.
        let hip_z = match &run.engine {
            fmu_exo::engine::Engine::Rapier(w) => w.world.bodies[w.links[1]].translation().z,
            fmu_exo::engine::Engine::Native(_) => 0.18,
        };
        (knee, ankle, toe, hip_z)
    };
    let (knee0, ankle0, toe0, hip_z) = pose([0.0, 0.0, 0.0]);
    assert!(hip_z > 0.0, "the right hip is on the +z side");
    assert!(knee0[0].abs() < 1e-12 && ankle0[0].abs() < 1e-12);
    let (knee, _, _, _) = pose([0.5, 0.0, 0.0]);
    assert!(knee[0] > 0.1, "hip flexion swings the knee forward: {knee:?}");
    let (knee, ankle, _, _) = pose([0.0, 0.8, 0.0]);
    assert!(ankle[0] < knee[0] - 0.1, "knee flexion swings the ankle backwards: {ankle:?}");
    let (_, ankle, toe, _) = pose([0.0, 0.0, 0.3]);
    assert!(toe[1] - ankle[1] > toe0[1] - ankle0[1] + 0.03, "dorsiflexion lifts the toes");
}
}

engine_test! {
fn armature_and_viscous_friction_enter_the_joint_dynamics() {
    // q̈ = (M + diag(armature))⁻¹ (τ − c q̇) over one short step without gravity.
    let q = [0.3, 0.6, -0.1];
    let qd = [1.0, -2.0, 0.5];
    let tau = [2.0, 1.0, -0.5];
    let arm = [0.05, 0.03, 0.01];
    let c = [0.8, 0.5, 0.2];
    let mut extra = vec![("gravity".to_string(), 0.0)];
    extra.extend(joint_params("armature", &arm));
    extra.extend(joint_params("viscous", &c));
    let qdd = qdd_after_one_step(&extra, right_leg(q), right_leg(qd), right_leg(tau), 1e-6);
    let leg = Leg { gravity: 0.0, ..DEFAULT_LEG };
    let mut m = leg.mass_matrix(q);
    for k in 0..3 {
        m[k][k] += arm[k];
    }
    let cor = leg.coriolis(q, qd);
    let expected = solve3(m, std::array::from_fn(|k| tau[k] - c[k] * qd[k] - cor[k]));
    for k in 0..3 {
        println!("{}: qdd {:.5} expected {:.5}", JOINTS[k], qdd[k], expected[k]);
        assert_rel(JOINTS[k], qdd[k], expected[k], 1e-3);
    }
}
}
