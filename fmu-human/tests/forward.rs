//! The human's own dynamics (`dynamics = 1`): forward dynamics inverts inverse dynamics on the
//! OpenSim models (couplers included), the FMU integrates the joints driven by tau_ext so that
//! the inverse-dynamics torques of a motion reproduce that motion, a passive leg keeps its
//! energy, the state restores bit-identically, and inverse dynamics stays the default.

use std::path::PathBuf;

use fmi2_export::{Instance, Status, Value};
use fmu_human::forward::accelerations;
use fmu_human::variables::{spec, DEFAULT_COORDS, JOINTS, NJ};
use fmu_human::{osim, Engine, HumanModel};

fn osim_file(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../tests/data/osim").join(name)
}

fn engine(file: &str, signs: [f64; NJ]) -> Engine {
    let model = osim::load(&osim_file(file)).expect("model");
    Engine::new(model, DEFAULT_COORDS, signs).expect("engine")
}

/// A deterministic pseudo-random sequence in [-1, 1) (xorshift), for test states.
fn sequence(seed: u64) -> impl FnMut() -> f64 {
    let mut x = seed;
    move || {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        (x >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
}

#[test]
fn forward_dynamics_returns_the_accelerations_inverse_dynamics_was_given() {
    let knee_negative = [1.0, -1.0, 1.0, 1.0, -1.0, 1.0];
    for (file, signs) in [
        ("Rajagopal2016.osim", [1.0; NJ]),
        ("Rajagopal2015_v4.osim", [1.0; NJ]),
        ("gait2392_thelen2003muscle.osim", knee_negative),
    ] {
        let mut e = engine(file, signs);
        let mut r = sequence(0x9e37_79b9_7f4a_7c15);
        let mut worst = 0.0f64;
        for _ in 0..20 {
            // Within the joints' ranges: hip -0.4..1.2, knee 0..1.6, ankle -0.4..0.4 rad.
            let q: [f64; NJ] = std::array::from_fn(|j| match j % 3 {
                0 => 0.4 + 0.8 * r(),
                1 => 0.8 + 0.8 * r(),
                _ => 0.4 * r(),
            });
            let qd: [f64; NJ] = std::array::from_fn(|_| 4.0 * r());
            let qdd: [f64; NJ] = std::array::from_fn(|_| 30.0 * r());
            let tau = e.evaluate(&q, &qd, &qdd).unwrap();
            let back = accelerations(&mut e, &q, &qd, &tau).unwrap();
            for j in 0..NJ {
                worst = worst.max((back[j] - qdd[j]).abs());
            }
        }
        assert!(worst < 1e-10, "{file}: max |qdd - FD(ID(qdd))| = {worst:e}");
    }
}

mod common;

fn human(params: &[(&str, Value)], q0: &[f64; NJ], qd0: &[f64; NJ]) -> Instance<HumanModel> {
    let mut inst = common::begin(params);
    set_each(&mut inst, "q", q0);
    set_each(&mut inst, "qd", qd0);
    assert_eq!(inst.exit_initialization_mode(), Status::Ok);
    inst
}

use common::set_each;

fn get_each(inst: &mut Instance<HumanModel>, prefix: &str) -> [f64; NJ] {
    common::reals(inst, &common::each(prefix)).try_into().expect("one value a joint")
}

fn engine_builtin() -> Engine {
    let text = fmu_human::builtin::osim_text(75.0, 1.75).unwrap();
    Engine::new(osim::parse(&text, "built-in").unwrap(), DEFAULT_COORDS, [1.0; NJ]).unwrap()
}

/// A smooth motion: every joint swinging at 1.2 rad/s, legs half a period apart.
fn motion(t: f64) -> [[f64; NJ]; 3] {
    let w = 1.2;
    let mut k = [[0.0; NJ]; 3];
    for j in 0..NJ {
        let ph = w * t + if j < 3 { 0.0 } else { std::f64::consts::PI } + 0.4 * (j % 3) as f64;
        let (c, a) = [(0.2, 0.3), (0.5, 0.4), (0.0, 0.15)][j % 3];
        k[0][j] = c + a * ph.cos();
        k[1][j] = -a * w * ph.sin();
        k[2][j] = -a * w * w * ph.cos();
    }
    k
}

/// The exoskeleton's inputs q, qd, qdd at the motion's time t.
fn set_motion(inst: &mut Instance<HumanModel>, t: f64) {
    let m = motion(t);
    for (k, what) in ["q", "qd", "qdd"].iter().enumerate() {
        set_each(inst, what, &m[k]);
    }
}

fn forward(dt: f64) -> [(&'static str, Value); 2] {
    [("dynamics", Value::Integer(1)), ("dt_internal", Value::Real(dt))]
}

/// Runs the forward human for 1 s at communication step h, tau_ext the inverse dynamics of
/// the motion at the middle of each step; the largest |q_h - q| at the end.
fn track_motion(h: f64) -> f64 {
    let mut e = engine_builtin();
    let start = motion(0.0);
    let mut inst = human(&forward(h), &start[0], &start[1]);
    let n = (1.0 / h).round() as usize;
    for i in 0..n {
        let m = motion((i as f64 + 0.5) * h);
        let tau = e.evaluate(&m[0], &m[1], &m[2]).unwrap();
        set_each(&mut inst, "tau_ext", &tau);
        assert_eq!(inst.do_step(i as f64 * h, h, true), Status::Ok);
        assert_eq!(get_each(&mut inst, "tau_int"), tau, "tau_int: the torque applied");
    }
    let q = get_each(&mut inst, "q_h");
    let want = motion(n as f64 * h)[0];
    (0..NJ).map(|j| (q[j] - want[j]).abs()).fold(0.0, f64::max)
}

#[test]
fn inverse_dynamics_torques_drive_the_forward_human_along_the_motion() {
    let coarse = track_motion(1e-3);
    let fine = track_motion(2.5e-4);
    println!("max |q_h - q| after 1 s: {coarse:.3e} rad at 1 ms, {fine:.3e} rad at 0.25 ms");
    assert!(coarse < 2e-3, "1 ms: max |q_h - q| after 1 s = {coarse:e} rad");
    // First order: a quarter of the step, about a quarter of the error.
    assert!(fine < 0.35 * coarse, "1 ms {coarse:e}, 0.25 ms {fine:e}");
}

#[test]
fn the_accelerations_output_is_forward_dynamics_at_the_state_and_torque() {
    let mut e = engine_builtin();
    let m = motion(0.3);
    let mut inst = human(&forward(1e-3), &m[0], &m[1]);
    let tau = [5.0, -3.0, 1.0, -8.0, 2.0, 0.5];
    set_each(&mut inst, "tau_ext", &tau);
    let want = accelerations(&mut e, &m[0], &m[1], &tau).unwrap();
    assert_eq!(get_each(&mut inst, "qdd_h"), want);
    assert_eq!(get_each(&mut inst, "q_h"), m[0]);
    assert_eq!(get_each(&mut inst, "qd_h"), m[1]);
}

/// The leg's mechanical energy: kinetic from the mass matrix, potential from the work of
/// gravity (the bias at rest) integrated along a straight path from q = 0.
fn energy(e: &mut Engine, q: &[f64; NJ], qd: &[f64; NJ]) -> f64 {
    let d = fmu_human::forward::joint_dynamics(e, q, qd).unwrap();
    let v = nalgebra::Vector6::from_column_slice(qd);
    let kinetic = 0.5 * (v.transpose() * d.mass * v)[0];
    let steps = 200;
    let mut potential = 0.0;
    for k in 0..steps {
        let s = (k as f64 + 0.5) / steps as f64;
        let qs: [f64; NJ] = std::array::from_fn(|j| s * q[j]);
        let g = e.evaluate(&qs, &[0.0; NJ], &[0.0; NJ]).unwrap();
        potential += (0..NJ).map(|j| g[j] * q[j]).sum::<f64>() / steps as f64;
    }
    kinetic + potential
}

#[test]
fn a_passive_leg_swinging_freely_keeps_its_energy() {
    let mut e = engine_builtin();
    let q0 = [0.6, 0.3, 0.1, -0.3, 0.8, -0.1];
    let mut inst = human(&forward(1e-3), &q0, &[0.0; NJ]);
    let e0 = energy(&mut e, &q0, &[0.0; NJ]);
    let mut drift = 0.0f64;
    for i in 0..200 {
        assert_eq!(inst.do_step(i as f64 * 0.01, 0.01, true), Status::Ok);
        let (q, qd) = (get_each(&mut inst, "q_h"), get_each(&mut inst, "qd_h"));
        drift = drift.max((energy(&mut e, &q, &qd) - e0).abs());
    }
    let moved = get_each(&mut inst, "q_h");
    assert!((0..NJ).any(|j| (moved[j] - q0[j]).abs() > 0.1), "the leg swings: {moved:?}");
    println!("energy {e0:.4} J, largest deviation over 2 s {drift:.3e} J");
    // Semi-implicit Euler keeps the energy within O(dt) of the start, no drift.
    assert!(drift < 0.02 * e0.abs().max(1.0), "energy drift {drift} J of {e0} J");
}

#[test]
fn the_forward_state_restores_bit_identically() {
    for (dynamics, active) in [(1, false), (2, false), (1, true), (2, true)] {
        restores_bit_identically(dynamics, active);
    }
}

fn restores_bit_identically(dynamics: i32, active: bool) {
    let m = motion(0.0);
    let params = [
        ("dynamics", Value::Integer(dynamics)),
        ("mass_matrix_outputs", Value::Boolean(true)),
        ("knee_misalignment_x_l", Value::Real(0.01)),
        ("active", Value::Boolean(active)),
        ("impedance_intrinsic_fraction", Value::Real(0.7)),
    ];
    let mut inst = human(&params, &m[0], &m[1]);
    for i in 0..5 {
        assert_eq!(inst.do_step(i as f64 * 0.01, 0.01, true), Status::Ok);
    }
    let saved = inst.save_state().expect("save");
    let run = |inst: &mut Instance<HumanModel>| {
        set_each(inst, "tau_ext", &[1.0, 2.0, 0.5, -1.0, -2.0, 0.2]);
        for i in 5..15 {
            assert_eq!(inst.do_step(i as f64 * 0.01, 0.01, true), Status::Ok);
        }
        let mut out = get_each(inst, "q_h").to_vec();
        out.extend(get_each(inst, "tau_int"));
        out.push(get_one(inst, "M_r_hip_r_knee"));
        out
    };
    let first = run(&mut inst);
    assert_eq!(inst.restore_state(&saved.0), Status::Ok);
    assert_eq!(run(&mut inst), first);
}

#[test]
fn inverse_dynamics_is_the_default_and_the_human_state_outputs_stay_zero() {
    let m = motion(0.2);
    let mut inst = human(&[], &m[0], &m[1]);
    let qdd_vrs: Vec<u32> = JOINTS.iter().map(|j| spec().vr(&format!("qdd_{j}"))).collect();
    assert_eq!(inst.set(&qdd_vrs, m[2].iter().map(|v| Value::Real(*v)).collect()), Status::Ok);
    let want = engine_builtin().evaluate(&m[0], &m[1], &m[2]).unwrap();
    assert_eq!(get_each(&mut inst, "tau_int"), want);
    assert_eq!(inst.do_step(0.0, 0.1, true), Status::Ok);
    for what in ["q_h", "qd_h", "qdd_h"] {
        assert_eq!(get_each(&mut inst, what), [0.0; NJ], "{what}");
    }
}

#[test]
fn bad_dynamics_and_internal_steps_fail_initialization() {
    let cases = [
        ("dt_internal", Value::Real(0.5)),
        ("dt_internal", Value::Real(0.0)),
        ("dynamics", Value::Integer(3)),
    ];
    for (name, v) in cases {
        let mut inst = common::begin(&[("dynamics", Value::Integer(1))]);
        let set = inst.set(&[spec().vr(name)], vec![v]);
        // Either the layer refuses the value outright or initialization does.
        assert!(set != Status::Ok || inst.exit_initialization_mode() != Status::Ok, "{name}");
    }
}

/// The active human with its own dynamics (70 % of its impedance intrinsic), no torque from
/// outside, from rest at the motion's start: its state after `total` s at communication step h (dt_internal 1 ms).
fn active_free(h: f64, total: f64) -> [f64; NJ] {
    let m = motion(0.0);
    let params = [
        ("dynamics", Value::Integer(1)),
        ("active", Value::Boolean(true)),
        ("impedance_intrinsic_fraction", Value::Real(0.7)),
        ("dt_internal", Value::Real(1e-3)),
    ];
    let mut inst = human(&params, &m[0], &[0.0; NJ]);
    let n = (total / h).round() as usize;
    for i in 0..n {
        assert_eq!(inst.do_step(i as f64 * h, h, true), Status::Ok);
    }
    get_each(&mut inst, "q_h")
}

#[test]
fn the_persons_torque_is_evaluated_at_every_internal_step() {
    // tau_CNS from the human's state at each internal step, its delay history sampled there:
    // one 0.1 s step of 100 internal steps is the same motion as 100 steps of 1 ms.
    let coarse = active_free(0.1, 0.5);
    let fine = active_free(1e-3, 0.5);
    let diff = (0..NJ).map(|j| (coarse[j] - fine[j]).abs()).fold(0.0, f64::max);
    let moved = (0..NJ).map(|j| (fine[j] - motion(0.0)[0][j]).abs()).fold(0.0, f64::max);
    println!("max |q_h(0.1 s steps) - q_h(1 ms steps)| after 0.5 s: {diff:e}; moved {moved}");
    assert!(moved > 0.05, "the person moves the leg: {moved} rad");
    assert!(diff < 1e-9, "{diff:e} rad");
}

/// The active human in the default straps with 70 % of its impedance intrinsic, the
/// exoskeleton's inputs moved along the motion at communication step h for 3 s: the largest
/// strap force.
fn active_in_cuffs(h: f64, intrinsic: f64) -> f64 {
    let m = motion(0.0);
    let params = [
        ("dynamics", Value::Integer(2)),
        ("active", Value::Boolean(true)),
        ("impedance_intrinsic_fraction", Value::Real(intrinsic)),
    ];
    let mut inst = human(&params, &m[0], &m[1]);
    let n = (3.0 / h).round() as usize;
    let mut largest = 0.0f64;
    for i in 0..n {
        set_motion(&mut inst, i as f64 * h);
        if inst.do_step(i as f64 * h, h, true) != Status::Ok {
            return f64::INFINITY;
        }
        for s in fmu_human::cuff::STRAPS {
            let f = [
                get_one(&mut inst, &format!("cuff_fx_{s}")),
                get_one(&mut inst, &format!("cuff_fy_{s}")),
            ];
            largest = largest.max(f[0].hypot(f[1]));
        }
    }
    if largest.is_finite() {
        largest
    } else {
        f64::INFINITY
    }
}

fn get_one(inst: &mut Instance<HumanModel>, name: &str) -> f64 {
    common::reals(inst, &[name.to_string()])[0]
}

#[test]
fn the_active_human_stays_in_its_straps_when_its_impedance_is_partly_intrinsic() {
    for h in [0.1, 0.01] {
        let f = active_in_cuffs(h, 0.7);
        println!("largest strap force at {h} s: {f:.1} N");
        // The leg weighs about 130 N over three straps; a blow-up reaches thousands.
        assert!(f < 300.0, "{h} s: {f} N");
    }
    // All of it 40 ms late, the light foot in its strap oscillates and the run blows up.
    let delayed = active_in_cuffs(0.01, 0.0);
    assert!(delayed > 1000.0, "fully delayed impedance: {delayed} N");
}

/// The human in cuffs of strap stiffness k (damping 2·sqrt(k·4 kg), a fixed damping ratio),
/// its exoskeleton's inputs moved along the motion for 1 s at communication step 10 ms:
/// the largest |tau_int − ID(motion)| and |q_h − q| over the last half second.
fn strapped(k: f64, misalignment: f64) -> (f64, f64) {
    let mut e = engine_builtin();
    let h = 0.01;
    let mut params: Vec<(String, Value)> =
        vec![("dynamics".into(), Value::Integer(2)), ("dt_internal".into(), Value::Real(1e-3))];
    for s in fmu_human::cuff::STRAPS {
        params.push((format!("cuff_stiffness_{s}"), Value::Real(k)));
        params.push((format!("cuff_damping_{s}"), Value::Real(2.0 * (k * 4.0).sqrt())));
    }
    params.push(("knee_misalignment_x_r".into(), Value::Real(misalignment)));
    let named: Vec<(&str, Value)> = params.iter().map(|(n, v)| (n.as_str(), v.clone())).collect();
    let start = motion(0.0);
    let mut inst = human(&named, &start[0], &start[1]);
    let (mut tau_err, mut q_err) = (0.0f64, 0.0f64);
    for i in 0..100 {
        set_motion(&mut inst, i as f64 * h);
        assert_eq!(inst.do_step(i as f64 * h, h, true), Status::Ok);
        if i >= 50 {
            // tau_int after the step is its mean: compare with the rigid torque mid-step.
            let mid = motion((i as f64 + 0.5) * h);
            let rigid = e.evaluate(&mid[0], &mid[1], &mid[2]).unwrap();
            let tau = get_each(&mut inst, "tau_int");
            let q = get_each(&mut inst, "q_h");
            let next = motion((i + 1) as f64 * h);
            for j in 0..NJ {
                tau_err = tau_err.max((tau[j] - rigid[j]).abs());
                q_err = q_err.max((q[j] - next[0][j]).abs());
            }
        }
    }
    (tau_err, q_err)
}

#[test]
fn stiffer_cuffs_converge_to_the_rigid_coupling() {
    let errs: Vec<(f64, f64)> = [5e3, 5e4, 5e5].iter().map(|k| strapped(*k, 0.0)).collect();
    println!("max |tau_int - ID| and |q_h - q| at k = 5e3, 5e4, 5e5 N/m: {errs:?}");
    for w in errs.windows(2) {
        assert!(w[1].0 < 0.5 * w[0].0 && w[1].1 < 0.2 * w[0].1, "{errs:?}");
    }
    assert!(errs[2].0 < 1.0 && errs[2].1 < 1e-3, "{errs:?}");
}

#[test]
fn a_misaligned_knee_loads_the_straps() {
    let aligned = strapped(5e3, 0.0);
    let misaligned = strapped(5e3, 0.02);
    println!("aligned {aligned:?}, 2 cm misaligned {misaligned:?}");
    assert!(misaligned.1 > 2.0 * aligned.1, "{aligned:?} {misaligned:?}");
}

#[test]
fn tau_int_at_a_communication_point_is_the_coming_steps_mean() {
    let m = motion(0.0);
    let mut inst = human(&[("dynamics", Value::Integer(2))], &m[0], &m[1]);
    let h = 0.01;
    for i in 0..5 {
        set_motion(&mut inst, i as f64 * h);
        // Read before the step: from the second step on, the step previewed with these inputs.
        let ahead = get_each(&mut inst, "tau_int");
        assert_eq!(inst.do_step(i as f64 * h, h, true), Status::Ok);
        let after = get_each(&mut inst, "tau_int");
        if i > 0 {
            assert_eq!(ahead, after, "step {i}");
        }
    }
    // The same steps without reading ahead give the same state bit for bit.
    let mut plain = human(&[("dynamics", Value::Integer(2))], &m[0], &m[1]);
    for i in 0..5 {
        set_motion(&mut plain, i as f64 * h);
        assert_eq!(plain.do_step(i as f64 * h, h, true), Status::Ok);
    }
    assert_eq!(get_each(&mut plain, "q_h"), get_each(&mut inst, "q_h"));
}
