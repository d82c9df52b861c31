//! The adapting person (issue 23): the error-effort rule's fixed point and rate, the learned
//! profile in the FMU state, and `adaptation_person = false` bit-identical to the fixed
//! internal model.

// Bins and joints index the profile and the reference in parallel.
#![allow(clippy::needless_range_loop)]

use fmi2_export::{Env, Instance, Status, Value};
use fmu_human::active::{AdaptParams, Adaptation};
use fmu_human::variables::spec;
use fmu_human::HumanModel;

mod common;

use common::{bits, run};

/// FNV-1a over the bit patterns of every tau_int and tau_cns of a run: a fingerprint of it.
fn fingerprint(out: &[(Vec<f64>, Vec<f64>)]) -> u64 {
    let mut h = 0xcbf2_9ce4_8422_2325_u64;
    for (tau, cns) in out {
        for b in bits(tau).into_iter().chain(bits(cns)) {
            h = (h ^ b).wrapping_mul(0x0100_0000_01b3);
        }
    }
    h
}

/// 5 s of the active human along the test motion at h = 0.01 s with these extra parameters;
/// the run's fingerprint and the last tau_cns.
fn five_seconds(extra: &[(&str, Value)]) -> (u64, Vec<u64>) {
    let mut params = vec![("active", Value::Boolean(true))];
    params.extend(extra.iter().cloned());
    let mut inst = common::begin(&params);
    assert_eq!(inst.exit_initialization_mode(), Status::Ok);
    let out = run(&mut inst, 0.0, 500, 0.01);
    (fingerprint(&out), bits(&out[out.len() - 1].1))
}

/// Recorded from the build of main before the adapting person existed (commit 9f579c3):
/// the fingerprint of the 5 s run and its last tau_cns, bit for bit.
const MAIN_FINGERPRINT: u64 = 0x9f38_f00c_1b0e_4531;
const MAIN_LAST_TAU_CNS: [u64; 6] = [
    0x4029_6e05_8440_0f6c,
    0xc00c_69d4_6f54_e323,
    0xbffd_0d19_ba3f_34d2,
    0xc02c_efc7_db04_fe83,
    0x4010_079f_7bc8_ca6a,
    0x4030_d3b5_d3a0_ebd4,
];

#[test]
fn adaptation_person_false_is_the_fixed_internal_model_of_main_bit_for_bit() {
    for extra in [vec![], vec![("adaptation_person", Value::Boolean(false))]] {
        let (fingerprint, last) = five_seconds(&extra);
        assert_eq!(fingerprint, MAIN_FINGERPRINT, "{extra:?}");
        assert_eq!(last, MAIN_LAST_TAU_CNS, "{extra:?}");
    }
    // The adapting person is a different model: the golden check can fail.
    let (adapting, _) = five_seconds(&[("adaptation_person", Value::Boolean(true))]);
    assert_ne!(adapting, MAIN_FINGERPRINT);
}

/// The error-effort rule on the profile with a constant tracking error e in every bin of both
/// legs over each stride (several samples per bin).
fn constant_error_strides(a: &mut Adaptation, e: &[f64; 6], strides: usize) {
    let bins = a.params.bins();
    for _ in 0..strides {
        for k in 0..bins {
            for m in 0..5 {
                let phase =
                    2.0 * std::f64::consts::PI * (k as f64 + 0.1 + 0.2 * m as f64) / bins as f64;
                for leg in 0..2 {
                    a.record(
                        leg,
                        phase + 2.0 * std::f64::consts::PI * 3.0,
                        e,
                        0.01 + 0.001 * m as f64,
                    );
                }
            }
        }
        a.end_stride(0);
        a.end_stride(1);
    }
}

#[test]
fn the_rule_converges_to_its_fixed_point_at_the_rate_of_the_retention() {
    let (f, g) = (0.8, 0.2);
    let params =
        AdaptParams { person: true, retention: f, rate: g, lead: 0, smoothing: 0, bins: 7 };
    let u0: Vec<[f64; 6]> =
        (0..7).map(|k| std::array::from_fn(|j| 20.0 * (k as f64 + 1.0) - 7.0 * j as f64)).collect();
    // A constant gait error (rad) per joint.
    let e = [0.025, -0.05, 0.01, 0.15, -0.005, 0.0];
    let fixed = e.map(|x| -g * x / (1.0 - f));
    let mut a = Adaptation::new(params, u0.clone());
    for n in 1..=10 {
        constant_error_strides(&mut a, &e, 1);
        for k in 0..7 {
            for j in 0..6 {
                let predicted = f.powi(n) * (u0[k][j] - fixed[j]);
                let got = a.profile[k][j] - fixed[j];
                assert!((got - predicted).abs() < 1e-11, "stride {n} bin {k} joint {j}: {got}");
            }
        }
    }
    constant_error_strides(&mut a, &e, 150);
    for row in &a.profile {
        for j in 0..6 {
            assert!((row[j] - fixed[j]).abs() < 1e-9, "{} vs {}", row[j], fixed[j]);
        }
    }
}

#[test]
fn the_lead_shifts_and_the_smoothing_filters_the_error_harmonic_by_harmonic() {
    // A gait error that is one harmonic h of the stride, e_k = a cos(2 pi h (k + 1/2) / bins)
    // (its value at bin k's centre, the same time in every bin): the smoothing multiplies it by
    // cos(pi h / bins)^(2 passes), the lead moves it by `lead` bins, so node k converges to
    // -g / (1 - f) cos(pi h / bins)^(2 passes) a cos(2 pi h (k + lead + 1/2) / bins).
    let (f, g, bins, lead, passes) = (0.9, 15.0, 20, 3, 5);
    let params = AdaptParams { person: true, retention: f, rate: g, lead, smoothing: passes, bins };
    let tau = 2.0 * std::f64::consts::PI;
    let at = |h: f64, k: f64| (tau * h * (k + 0.5) / bins as f64).cos();
    for h in [1.0, 2.0, 5.0] {
        let a = [0.1, -0.2, 0.05, 0.3, 0.0, -0.1];
        let mut u = Adaptation::new(params, vec![[0.0; 6]; bins as usize]);
        for _ in 0..300 {
            for k in 0..bins as usize {
                let e = a.map(|x| x * at(h, k as f64));
                for leg in 0..2 {
                    u.record(leg, tau * (k as f64 + 0.5) / bins as f64, &e, 0.01);
                }
            }
            u.end_stride(0);
            u.end_stride(1);
        }
        let gain = (std::f64::consts::PI * h / bins as f64).cos().powi(2 * passes);
        for k in 0..bins as usize {
            for j in 0..6 {
                let want = -g / (1.0 - f) * gain * a[j] * at(h, (k + lead as usize) as f64);
                let got = u.profile[k][j];
                assert!((got - want).abs() < 1e-9, "harmonic {h} node {k} joint {j}: {got} {want}");
            }
        }
    }
}

#[test]
fn between_the_nodes_the_profile_is_interpolated_and_periodic() {
    let params =
        AdaptParams { person: true, retention: 0.8, rate: 0.2, lead: 0, smoothing: 0, bins: 4 };
    let profile = (0..4).map(|k| [k as f64; 6]).collect();
    let a = Adaptation::new(params, profile);
    let quarter = std::f64::consts::FRAC_PI_2;
    assert_eq!(a.feed_forward(0, 0.5 * quarter), 0.5);
    assert_eq!(a.feed_forward(4, 3.5 * quarter), 1.5);
    assert_eq!(a.feed_forward(2, -0.5 * quarter), 1.5);
}

/// An initialized adapting person (strides of about 5 s at the default own frequency).
fn adapting() -> Instance<HumanModel> {
    adapting_with(&[])
}

fn adapting_with(extra: &[(&str, Value)]) -> Instance<HumanModel> {
    let mut params = vec![
        ("active", Value::Boolean(true)),
        ("adaptation_person", Value::Boolean(true)),
        ("adaptation_bins", Value::Integer(12)),
    ];
    params.extend(extra.iter().cloned());
    let mut inst = common::begin(&params);
    assert_eq!(inst.exit_initialization_mode(), Status::Ok);
    inst
}

#[test]
fn the_learned_profile_restores_bit_identically_in_a_second_instance() {
    let mut inst = adapting();
    // Two strides learned (the test motion runs off the intention: errors), then saved.
    run(&mut inst, 0.0, 1200, 0.01);
    let saved = inst.save_state().expect("save");
    let first = run(&mut inst, 12.0, 600, 0.01);
    let mut copy = adapting();
    assert_eq!(copy.restore_state(&saved.0), Status::Ok);
    let again = run(&mut copy, 12.0, 600, 0.01);
    assert_eq!(fingerprint(&first), fingerprint(&again));
    // What was restored is learned: a person who keeps the internal model's profile (f = 1,
    // g = 0) over the same 12 s continues differently.
    let mut fixed = adapting_with(&[
        ("adaptation_retention", Value::Real(1.0)),
        ("adaptation_rate", Value::Real(0.0)),
    ]);
    run(&mut fixed, 0.0, 1200, 0.01);
    assert_ne!(fingerprint(&run(&mut fixed, 12.0, 600, 0.01)), fingerprint(&first));
}

#[test]
fn an_invalid_adaptation_parameter_is_refused_naming_it() {
    let mut inst =
        Instance::<HumanModel>::instantiate("human", &spec().guid, Env::default(), None, false)
            .expect("instantiate");
    assert_eq!(inst.setup_experiment(0.0, None), Status::Ok);
    assert_eq!(inst.enter_initialization_mode(), Status::Ok);
    for (name, v) in [
        ("adaptation_retention", Value::Real(1.5)),
        ("adaptation_rate", Value::Real(f64::NAN)),
        ("adaptation_bins", Value::Integer(1)),
        ("adaptation_lead", Value::Integer(-1)),
        ("adaptation_smoothing", Value::Integer(-1)),
    ] {
        assert_ne!(inst.set(&[spec().vr(name)], vec![v]), Status::Ok, "{name}");
    }
}

#[test]
fn the_adaptation_starts_at_the_internal_model() {
    // At initialization the legs sit at phases 0 and pi, nodes 0 and bins / 2 of the profile:
    // the learned feed-forward there is the internal model's, bit for bit.
    let cns = |adapt: bool| {
        let mut inst = common::begin(&[
            ("active", Value::Boolean(true)),
            ("adaptation_person", Value::Boolean(adapt)),
            ("adaptation_bins", Value::Integer(12)),
        ]);
        common::set_motion(&mut inst, 0.0);
        assert_eq!(inst.exit_initialization_mode(), Status::Ok);
        common::reals(&mut inst, &common::each("tau_cns"))
    };
    let (fixed, adapting) = (cns(false), cns(true));
    assert!(fixed.iter().any(|x| *x != 0.0));
    assert_eq!(bits(&fixed), bits(&adapting));
}

/// 45 s at h = 0.01 s of a person moved exactly along their own intention (q the intent_q of
/// the previous output, q' its backward difference): per completed stride of the right leg's
/// own phase, the RMS over the stride of the norm of the right leg's tau_cns.
fn rms_tau_cns_per_stride_on_the_intention(adapt: bool) -> Vec<f64> {
    let mut inst = common::begin(&[
        ("active", Value::Boolean(true)),
        ("adaptation_person", Value::Boolean(adapt)),
    ]);
    let h = 0.01;
    let mut q = common::reals(&mut inst, &common::each("intent_q"));
    common::set_each(&mut inst, "q", &q);
    assert_eq!(inst.exit_initialization_mode(), Status::Ok);
    let phase = ["intent_phase_r".to_string()];
    let (mut strides, mut sum, mut n, mut stride) = (Vec::new(), 0.0, 0, 0);
    for i in 0..4500 {
        assert_eq!(inst.do_step(i as f64 * h, h, true), Status::Ok);
        let next = common::reals(&mut inst, &common::each("intent_q"));
        let qd: Vec<f64> = next.iter().zip(&q).map(|(a, b)| (a - b) / h).collect();
        q = next;
        common::set_each(&mut inst, "q", &q);
        common::set_each(&mut inst, "qd", &qd);
        let theta = common::reals(&mut inst, &phase)[0];
        let k = (theta / (2.0 * std::f64::consts::PI)).floor() as i64;
        if k != stride {
            strides.push((sum / n as f64).sqrt());
            (sum, n, stride) = (0.0, 0, k);
        }
        let cns = common::reals(&mut inst, &common::each("tau_cns"));
        sum += cns[..3].iter().map(|x| x * x).sum::<f64>();
        n += 1;
    }
    strides.remove(0); // the first stride started before the run: incomplete
    strides
}

#[test]
fn a_device_that_keeps_the_person_on_their_intention_makes_them_slack_at_the_rate_f() {
    // The gait error, the error of the rule, is about zero: the learned feed-forward decays by
    // the default f per stride and the person's effort with it; the fixed internal model keeps
    // its effort.
    let f = fmu_human::variables::ADAPTATION_RETENTION_DEFAULT;
    let (fixed, adapting) = (
        rms_tau_cns_per_stride_on_the_intention(false),
        rms_tau_cns_per_stride_on_the_intention(true),
    );
    assert!(adapting.len() >= 7, "{adapting:?}");
    for w in fixed.windows(2) {
        assert!((w[1] / w[0] - 1.0).abs() < 0.02, "{fixed:?}");
    }
    for w in adapting[1..].windows(2) {
        let ratio = w[1] / w[0];
        assert!((ratio - f).abs() < 0.01, "{ratio} against f = {f}: {adapting:?}");
    }
}

#[test]
fn held_off_the_intention_by_a_constant_angle_the_learned_feed_forward_pushes_back() {
    // q = intent_q + delta at every step (no damping, no entrainment: the impedance's correction
    // is -K delta exactly). The rule's error is the gait error, e = delta, the same in every bin
    // (so neither the lead nor the smoothing changes it): every node converges to
    // u* = -g delta / (1 - f), and tau_cns = u* - K delta = -delta (K + g / (1 - f)) at every
    // phase, the learned share the same on every joint however stiff its impedance.
    let (f, g) = (0.5, 12.5);
    let mut params = vec![
        ("active", Value::Boolean(true)),
        ("adaptation_person", Value::Boolean(true)),
        ("adaptation_retention", Value::Real(f)),
        ("adaptation_rate", Value::Real(g)),
        ("intent_omega", Value::Real(2.0 * std::f64::consts::PI)),
        ("entrainment", Value::Real(0.0)),
    ];
    let damping = common::each("damping");
    params.extend(damping.iter().map(|n| (n.as_str(), Value::Real(0.0))));
    let mut inst = common::begin(&params);
    let delta = [0.05, -0.1, 0.03, -0.04, 0.08, -0.02];
    let off = |q: Vec<f64>| -> Vec<f64> { q.iter().zip(&delta).map(|(a, d)| a + d).collect() };
    let q = off(common::reals(&mut inst, &common::each("intent_q")));
    common::set_each(&mut inst, "q", &q);
    assert_eq!(inst.exit_initialization_mode(), Status::Ok);
    let k = common::reals(&mut inst, &common::each("stiffness"));
    let h = 0.01;
    for i in 0..4000 {
        assert_eq!(inst.do_step(i as f64 * h, h, true), Status::Ok);
        let q = off(common::reals(&mut inst, &common::each("intent_q")));
        common::set_each(&mut inst, "q", &q);
        // The last stride (1 s): converged at every phase.
        if i >= 3900 {
            let cns = common::reals(&mut inst, &common::each("tau_cns"));
            for j in 0..6 {
                let want = -delta[j] * (k[j] + g / (1.0 - f));
                assert!((cns[j] - want).abs() < 1e-6, "step {i} joint {j}: {} vs {want}", cns[j]);
            }
        }
    }
}

/// The active person on their own (`dynamics = 1`: no device, the legs hanging from the held
/// pelvis, 70 % of the impedance intrinsic) with a constant extra load `load` (N.m) on both
/// knees, from the intended pose at rest, at communication step 0.1 s: per stride of the
/// right leg's own phase, sqrt(mean_t sum_j (q_h_j - intent_q_j)^2) (rad).
fn gait_error_per_stride_under_a_load(adapt: bool, load: f64, strides: usize) -> Vec<f64> {
    let mut inst = common::begin(&[
        ("active", Value::Boolean(true)),
        ("adaptation_person", Value::Boolean(adapt)),
        ("dynamics", Value::Integer(1)),
        ("impedance_intrinsic_fraction", Value::Real(0.7)),
        ("dt_internal", Value::Real(5e-3)),
    ]);
    let q = common::reals(&mut inst, &common::each("intent_q"));
    common::set_each(&mut inst, "q", &q);
    assert_eq!(inst.exit_initialization_mode(), Status::Ok);
    let tau = [0.0, load, 0.0, 0.0, load, 0.0];
    common::set_each(&mut inst, "tau_ext", &tau);
    let (h, phase) = (0.1, ["intent_phase_r".to_string()]);
    let (mut out, mut sum, mut n, mut stride) = (Vec::new(), 0.0, 0, 0);
    let mut i = 0;
    while out.len() <= strides {
        assert_eq!(inst.do_step(i as f64 * h, h, true), Status::Ok);
        i += 1;
        let k = (common::reals(&mut inst, &phase)[0] / (2.0 * std::f64::consts::PI)).floor();
        if k as i64 != stride {
            out.push((sum / n as f64).sqrt());
            (sum, n, stride) = (0.0, 0, k as i64);
        }
        let q = common::reals(&mut inst, &common::each("q_h"));
        let want = common::reals(&mut inst, &common::each("intent_q"));
        sum += q.iter().zip(&want).map(|(a, b)| (a - b).powi(2)).sum::<f64>();
        n += 1;
    }
    out.remove(0); // the first stride started before the run
    out
}

#[test]
fn a_person_pushed_off_their_gait_by_a_load_learns_back_toward_it() {
    // 2 N.m on each knee, whose impedance is only 2 N.m/rad stiff: the fixed internal model
    // walks about 0.3 rad off the intention, stride after stride. The adapting person learns
    // the feed-forward the load needs from the gait error (not from the impedance's small
    // correction torque), and walks closer to the intention stride by stride.
    let fixed = gait_error_per_stride_under_a_load(false, 2.0, 2);
    let adapting = gait_error_per_stride_under_a_load(true, 2.0, 7);
    println!("gait error per stride (rad), fixed {fixed:.3?}, adapting {adapting:.3?}");
    assert!((fixed[1] / fixed[0] - 1.0).abs() < 0.05 && fixed[1] > 0.2, "{fixed:?}");
    let last = adapting[adapting.len() - 1];
    assert!(last < 0.55 * fixed[1], "adapting {adapting:?}, fixed {fixed:?}");
    assert!(adapting[4..].iter().all(|e| *e < 0.75 * fixed[1]), "{adapting:?}");
}
