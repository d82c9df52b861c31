//! The active human through the FMU interface: the passive human unchanged with active = false,
//! tau_int = ID - tau_cns, a person without strength is passive, and the intention's phase and
//! the delay's history restore bit-identically from a saved FMU state.

use fmi2_export::{Env, Instance, Status, Value};
use fmu_human::variables::{spec, DEFAULT_COORDS};
use fmu_human::{osim, Engine, HumanModel};

use common::{bits, motion, run};

mod common;

/// An initialized instance with these parameters.
fn human(params: &[(&str, Value)]) -> Instance<HumanModel> {
    let mut inst = common::begin(params);
    assert_eq!(inst.exit_initialization_mode(), Status::Ok);
    inst
}

fn engine() -> Engine {
    let text = fmu_human::builtin::osim_text(75.0, 1.75).unwrap();
    let model = osim::parse(&text, "built-in").unwrap();
    Engine::new(model, DEFAULT_COORDS, [1.0; 6]).unwrap()
}

#[test]
fn active_false_is_the_passive_inverse_dynamics_bit_for_bit() {
    let mut e = engine();
    let mut inst = human(&[("active", Value::Boolean(false))]);
    for (i, (tau, cns)) in run(&mut inst, 0.0, 30, 0.1).into_iter().enumerate() {
        let k = motion(i as f64 * 0.1 + 0.1);
        let id = e.evaluate(&k[0], &k[1], &k[2]).unwrap();
        assert_eq!(bits(&tau), bits(&id), "step {i}");
        assert!(cns.iter().all(|c| *c == 0.0));
    }
}

#[test]
fn the_interaction_torque_is_the_inverse_dynamics_minus_the_persons_torque() {
    let mut e = engine();
    let mut inst = human(&[("active", Value::Boolean(true))]);
    let mut hip_sq = 0.0;
    for (i, (tau, cns)) in run(&mut inst, 0.0, 30, 0.1).into_iter().enumerate() {
        let k = motion(i as f64 * 0.1 + 0.1);
        let id = e.evaluate(&k[0], &k[1], &k[2]).unwrap();
        for j in 0..6 {
            assert_eq!(tau[j].to_bits(), (id[j] - cns[j]).to_bits(), "step {i} joint {j}");
        }
        hip_sq += cns[0] * cns[0] / 30.0;
    }
    // The person carries the own leg: the own hip torque is of the size of its gravity moment.
    assert!(hip_sq.sqrt() > 3.0, "RMS hip torque {}", hip_sq.sqrt());
}

#[test]
fn a_person_without_strength_or_reflexes_is_the_passive_human() {
    let zero: Vec<(String, Value)> =
        common::each("strength").into_iter().map(|n| (n, Value::Real(0.0))).collect();
    let mut params: Vec<(&str, Value)> =
        zero.iter().map(|(n, v)| (n.as_str(), v.clone())).collect();
    params.push(("active", Value::Boolean(true)));
    let mut weak = human(&params);
    let mut passive = human(&[]);
    let a = run(&mut weak, 0.0, 20, 0.1);
    let b = run(&mut passive, 0.0, 20, 0.1);
    for (x, y) in a.iter().zip(&b) {
        assert_eq!(bits(&x.0), bits(&y.0));
        assert!(x.1.iter().all(|c| *c == 0.0));
    }
}

#[test]
fn spasticity_resists_fast_stretch_on_its_joint_only() {
    let base = [("active", Value::Boolean(true))];
    let mut healthy = human(&base);
    let mut spastic = human(&[
        base[0].clone(),
        ("spasticity_gain_r_knee", Value::Real(5.0)),
        ("spasticity_threshold_r_knee", Value::Real(0.2)),
    ]);
    let a = run(&mut healthy, 0.0, 40, 0.05);
    let b = run(&mut spastic, 0.0, 40, 0.05);
    let mut resisted = 0;
    for (i, (x, y)) in a.iter().zip(&b).enumerate() {
        for j in [0, 2, 3, 4, 5] {
            assert_eq!(x.1[j].to_bits(), y.1[j].to_bits(), "step {i} joint {j}");
        }
        let d = y.1[1] - x.1[1];
        // Knee velocity read 40 ms earlier; the reflex opposes it beyond 0.2 rad/s.
        let qd = motion(i as f64 * 0.05 + 0.05 - 0.04)[1][1];
        if qd.abs() > 0.25 {
            assert!(d * qd < 0.0, "step {i}: reflex {d} against knee velocity {qd}");
            resisted += 1;
        }
    }
    assert!(resisted > 10);
}

#[test]
fn the_intention_and_its_delay_restore_bit_identically_from_a_saved_state() {
    let mut inst = human(&[("active", Value::Boolean(true)), ("intent_omega", Value::Real(1.6))]);
    run(&mut inst, 0.0, 17, 0.1);
    let saved = inst.save_state().expect("save");
    let first = run(&mut inst, 1.7, 15, 0.1);
    let phase_first = common::reals(&mut inst, &["intent_phase_r".into(), "intent_phase_l".into()]);
    assert_eq!(inst.restore_state(&saved.0), Status::Ok);
    let again = run(&mut inst, 1.7, 15, 0.1);
    let phase_again = common::reals(&mut inst, &["intent_phase_r".into(), "intent_phase_l".into()]);
    for (x, y) in first.iter().zip(&again) {
        assert_eq!(bits(&x.0), bits(&y.0));
        assert_eq!(bits(&x.1), bits(&y.1));
    }
    assert_eq!(bits(&phase_first), bits(&phase_again));
    // The intended phase advanced at about the own frequency over the 3.2 s.
    assert!((phase_first[0] - 1.6 * 3.2).abs() < 1.5, "{}", phase_first[0]);
}

#[test]
fn an_active_parameter_outside_its_declared_range_is_refused_naming_it() {
    let log = std::sync::Arc::new(std::sync::Mutex::new(Vec::<String>::new()));
    let sink = log.clone();
    let mut inst = Instance::<HumanModel>::instantiate(
        "human",
        &spec().guid,
        Env::default(),
        Some(Box::new(move |_s, _c, m| sink.lock().unwrap().push(m.to_string()))),
        true,
    )
    .unwrap();
    assert_eq!(inst.setup_experiment(0.0, None), Status::Ok);
    assert_eq!(inst.enter_initialization_mode(), Status::Ok);
    let set =
        |inst: &mut Instance<HumanModel>, n: &str, v: Value| inst.set(&[spec().vr(n)], vec![v]);
    assert_eq!(set(&mut inst, "model_file", Value::String(String::new())), Status::Ok);
    assert_eq!(set(&mut inst, "active", Value::Boolean(true)), Status::Ok);
    // The declared range is the enforced range: refused when set, the value left as it was.
    assert_eq!(set(&mut inst, "strength_r_knee", Value::Real(-0.5)), Status::Error);
    let text = log.lock().unwrap().join("\n");
    assert!(text.contains("strength_r_knee") && text.contains("-0.5"), "{text}");
    assert_eq!(set(&mut inst, "intent_omega", Value::Real(25.0)), Status::Error);
    assert_eq!(inst.exit_initialization_mode(), Status::Ok);
}
