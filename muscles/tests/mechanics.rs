//! Properties of the curves, the rigid-tendon state, the reader and the activation dynamics
//! that hold by construction in OpenSim (the values themselves are checked against live
//! OpenSim in tests/python/test_muscle_mechanics.py).

use exo_muscles::activation::ActivationDynamics;
use exo_muscles::curves::{ActiveForceLength, FiberForceLength, ForceVelocity, TendonForceLength};
use exo_muscles::thelen::ThelenCurves;
use exo_muscles::{Curves, MuscleSet};
use std::path::PathBuf;

fn osim(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../tests/data/osim").join(name)
}

#[test]
fn curves_pass_their_defining_points_with_continuous_slopes() {
    let fal = ActiveForceLength::default().build().unwrap();
    assert!((fal.value(1.0) - 1.0).abs() < 1e-12 && fal.eval(1.0)[1].abs() < 1e-9);
    let fv = ForceVelocity::default().build().unwrap();
    assert!((fv.value(0.0) - 1.0).abs() < 1e-12 && (fv.eval(0.0)[1] - 5.0).abs() < 1e-9);
    assert!((fv.value(1.0) - 1.4).abs() < 1e-12 && fv.value(-1.0).abs() < 1e-12);
    let fpe = FiberForceLength::default().build().unwrap();
    assert!((fpe.value(1.7) - 1.0).abs() < 1e-12 && fpe.value(1.0).abs() < 1e-12);
    let fse = TendonForceLength::default().build().unwrap();
    assert!((fse.value(1.049) - 1.0).abs() < 1e-9 && fse.value(1.0).abs() < 1e-12);
    for c in [&fal, &fv, &fpe, &fse] {
        for w in c.segments.windows(2) {
            let x = w[0].x()[5];
            let (l, r) = (c.eval(x - 1e-9), c.eval(x + 1e-9));
            assert!(
                (l[0] - r[0]).abs() < 1e-7 && (l[1] - r[1]).abs() < 1e-5,
                "C1 at the join x = {x}"
            );
        }
    }
}

#[test]
fn inverse_force_velocity_inverts_the_curve_between_the_near_vmax_points() {
    let p = ForceVelocity {
        concentric_slope_at_vmax: 0.1,
        eccentric_slope_at_vmax: 0.1,
        ..Default::default()
    };
    let (fv, inv) = (p.build().unwrap(), p.build_inverse().unwrap());
    for k in 0..=36 {
        let v = -0.9 + 0.05 * k as f64;
        assert!((inv.value(fv.value(v)) - v).abs() < 1e-10, "v = {v}");
    }
}

#[test]
fn thelen_force_velocity_inverts_its_velocity_law() {
    let t = ThelenCurves::default();
    for &a in &[0.05, 0.5, 1.0] {
        for k in 0..=40 {
            let v = -1.2 + 0.06 * k as f64;
            let fv = t.force_velocity(v, a, 0.8);
            assert!((t.fiber_velocity(a, 0.8, a * 0.8 * fv) - v).abs() < 1e-12, "a = {a}, v = {v}");
        }
    }
    assert!((t.force_velocity(0.0, 0.7, 0.9) - 1.0).abs() < 1e-15);
}

#[test]
fn reader_takes_every_muscle_of_the_shipped_models() {
    let raj = MuscleSet::from_file(&osim("Rajagopal2016.osim"), false).unwrap();
    assert_eq!(raj.muscles.len(), 80);
    let rigid = raj.muscles.iter().filter(|m| m.ignore_tendon_compliance).count();
    assert_eq!(rigid, 34);
    assert!(raj
        .muscles
        .iter()
        .all(|m| matches!(m.curves, Curves::Millard(_)) && m.min_control == 0.01));
    let g2392 = MuscleSet::from_file(&osim("gait2392_thelen2003muscle.osim"), false).unwrap();
    assert_eq!(g2392.muscles.len(), 92);
    let gmed = g2392.get("glut_med1_r").unwrap();
    assert_eq!((gmed.max_isometric_force, gmed.activation_time_constant), (819.0, 0.01));
    let Curves::Thelen(t) = &gmed.curves else { panic!("Thelen2003Muscle") };
    assert_eq!((t.kshape_active, t.flen, t.af), (0.5, 1.8, 0.3));
    assert_eq!(
        MuscleSet::from_file(&osim("gait10dof18musc.osim"), false).unwrap().muscles.len(),
        18
    );
}

/// The error reading gait10dof18musc.osim, written as `file`, with hamstrings_r's
/// max_isometric_force (2700) replaced by `text`.
fn refused_max_isometric_force(text: &str, file: &str) -> exo_muscles::Error {
    let model = std::fs::read_to_string(osim("gait10dof18musc.osim")).unwrap();
    let bad = model.replacen(
        "<max_isometric_force>2700</max_isometric_force>",
        &format!("<max_isometric_force>{text}</max_isometric_force>"),
        1,
    );
    let dir = std::env::temp_dir().join(format!("exo-muscles-{}-{file}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(file);
    std::fs::write(&path, bad).unwrap();
    let e = MuscleSet::from_file(&path, false).err().expect("refused");
    std::fs::remove_dir_all(&dir).unwrap();
    e
}

#[test]
fn bad_property_is_an_error_naming_file_line_and_muscle() {
    let e = refused_max_isometric_force("strong", "bad.osim").to_string();
    assert!(
        e.contains("bad.osim:")
            && e.contains("muscle hamstrings_r")
            && e.contains("max_isometric_force"),
        "{e}"
    );
}

#[test]
fn rigid_tendon_geometry_keeps_the_fibre_width() {
    let raj = MuscleSet::from_file(&osim("Rajagopal2016.osim"), false).unwrap();
    let m = raj.muscles.iter().find(|m| m.pennation_angle_at_optimal > 0.2).unwrap();
    let l = m.tendon_slack_length + m.optimal_fiber_length;
    let s = m.rigid_tendon_state(l, -0.1, 0.6);
    let width = m.optimal_fiber_length * m.pennation_angle_at_optimal.sin();
    assert!((s.fiber_length * s.pennation_angle.sin() - width).abs() < 1e-12);
    assert!((s.fiber_length * s.pennation_angle.cos() - m.optimal_fiber_length).abs() < 1e-12);
    assert!((s.fiber_velocity + 0.1 * s.pennation_angle.cos()).abs() < 1e-15);
    assert!(
        s.active_force > 0.0 && (s.tendon_force - s.active_force - s.passive_force).abs() < 1e-9
    );
}

#[test]
fn activation_rises_faster_than_it_falls_and_refuses_nan() {
    let d = ActivationDynamics {
        activation_time_constant: 0.01,
        deactivation_time_constant: 0.04,
        minimum_activation: 0.01,
    };
    let up = d.step(0.01, 1.0, 0.02, 20).unwrap();
    let down = d.step(1.0, 0.0, 0.02, 20).unwrap();
    assert!(up > 0.6 && down > 0.4 && (1.0 - down) < up, "rise {up}, fall to {down}");
    assert!((d.step(0.3, 0.7, 2.0, 400).unwrap() - 0.7).abs() < 1e-9, "settles at the excitation");
    assert!(d.step(0.3, f64::NAN, 0.01, 1).unwrap_err().to_string().contains("excitation"));
    let clamped = d.step(0.3, 7.0, 0.05, 50).unwrap();
    assert_eq!(
        clamped.to_bits(),
        d.step(0.3, 1.0, 0.05, 50).unwrap().to_bits(),
        "excitation clamped to 1"
    );
}

#[test]
fn a_fibre_at_its_minimum_length_carries_no_force() {
    let raj = MuscleSet::from_file(&osim("Rajagopal2016.osim"), false).unwrap();
    let m = raj.muscles.iter().find(|m| m.ignore_tendon_compliance).unwrap();
    let short = m.tendon_slack_length + 0.1 * m.min_fiber_length;
    let s = m.rigid_tendon_state(short, -0.2, 1.0);
    assert!(s.clamped && s.fiber_length == m.min_fiber_length);
    assert_eq!((s.fiber_velocity, s.tendon_force, s.force_velocity), (0.0, 0.0, 1.0));
    // Lengthening fast at a long fibre: the damping force adds to the passive force.
    let long = m.tendon_slack_length + 1.2 * m.optimal_fiber_length;
    let (slow, fast) = (m.rigid_tendon_state(long, 0.0, 0.5), m.rigid_tendon_state(long, 0.5, 0.5));
    assert!(!fast.clamped && fast.passive_fiber_force > slow.passive_fiber_force);
}

#[test]
fn torques_of_the_optimal_activations_add_up_with_the_reserves() {
    use exo_muscles::frame::joint_torques;
    use exo_muscles::static_opt::StaticOptimization;
    let raj = MuscleSet::from_file(&osim("Rajagopal2016.osim"), false).unwrap();
    let n = raj.muscles.len();
    // Lengths near each muscle's slack + optimal length, speeds and moment arms of a made-up
    // frame: the identity holds for any.
    let lengths: Vec<f64> =
        raj.muscles.iter().map(|m| m.tendon_slack_length + m.optimal_fiber_length).collect();
    let speeds: Vec<f64> = (0..n).map(|i| 0.05 * ((i % 7) as f64 - 3.0)).collect();
    let arms: Vec<f64> = (0..6 * n)
        .map(|k| if k % 6 == (k / n) % 6 { 0.04 } else { -0.01 * ((k % 5) as f64) })
        .collect();
    let tau = [40.0, -25.0, 60.0, -10.0, 5.0, 80.0];
    let mut so = StaticOptimization::new(&raj.muscles, 6);
    let frame = so.solve(&raj.muscles, &arms, &tau, &lengths, &speeds).unwrap();
    let (forces, active_tau) =
        joint_torques(&raj.muscles, &arms, &lengths, &speeds, &frame.activations, false).unwrap();
    for j in 0..6 {
        let so_tau: f64 = (0..n).map(|i| frame.forces[i] * arms[j * n + i]).sum();
        assert!((so_tau + frame.reserves[j] - tau[j]).abs() < 1e-8, "coordinate {j}");
    }
    // The rigid-tendon active force differs from SO's force per activation only by OpenSim's
    // pennation quirk (the angle at the normalized fibre length): their ratio is the cosines'.
    let mut corrected = vec![0.0; n];
    for (i, m) in raj.muscles.iter().enumerate() {
        let s = m.rigid_tendon_state(lengths[i], speeds[i], frame.activations[i]);
        corrected[i] = frame.forces[i] * s.pennation_angle.cos()
            / m.pennation.angle(s.norm_fiber_length).cos();
        assert!((forces[i] - corrected[i]).abs() <= 1e-9 * corrected[i].max(1.0), "{}", m.name);
    }
    for j in 0..6 {
        let expected: f64 = (0..n).map(|i| corrected[i] * arms[j * n + i]).sum();
        assert!((active_tau[j] - expected).abs() < 1e-8, "coordinate {j}");
    }
    assert!(forces.iter().all(|f| *f >= 0.0));
}

#[test]
fn impairment_scales_strength_and_fibre_length() {
    let raj = MuscleSet::from_file(&osim("Rajagopal2016.osim"), false).unwrap();
    let m = raj.get("soleus_r").unwrap();
    let weak = m.impaired(0.5, 1.0).unwrap();
    let l = m.tendon_slack_length + m.optimal_fiber_length;
    let (s, w) = (m.rigid_tendon_state(l, 0.0, 0.8), weak.rigid_tendon_state(l, 0.0, 0.8));
    assert!((w.tendon_force - 0.5 * s.tendon_force).abs() < 1e-9 * s.tendon_force);
    let short = m.impaired(1.0, 0.8).unwrap();
    assert!((short.optimal_fiber_length - 0.8 * m.optimal_fiber_length).abs() < 1e-15);
    assert!(short.min_fiber_length < m.min_fiber_length);
    assert!(m.impaired(f64::NAN, 1.0).is_err() && m.impaired(1.0, 0.0).is_err());
    assert_eq!(exo_muscles::activation::stretch_reflex(2.0, 0.1, 0.05), 0.0);
    assert!((exo_muscles::activation::stretch_reflex(2.0, 0.1, 0.3) - 0.4).abs() < 1e-15);
}

#[test]
fn set_metabolic_rate_adds_muscles_and_basal_rate() {
    use exo_muscles::frame::metabolic_rates;
    use exo_muscles::metabolics::MuscleConstants;
    let raj = MuscleSet::from_file(&osim("Rajagopal2016.osim"), false).unwrap();
    let n = raj.muscles.len();
    // Fibres at their optimal length (the length along the tendon is l_opt·cos φ_opt).
    let lengths: Vec<f64> = raj
        .muscles
        .iter()
        .map(|m| {
            m.tendon_slack_length + m.optimal_fiber_length * m.pennation_angle_at_optimal.cos()
        })
        .collect();
    let zero = vec![0.0; n];
    let rest = vec![0.01; n];
    let (u0, b0) = metabolic_rates(&raj.muscles, &lengths, &zero, &rest, &rest, 0.0);
    // Isometric at optimal length, no shortening heat, no work. Umberger: activation heat
    // 1.5·A^0.6·(128·(1 − r_slow) + 25) W/kg with Bhargava's recruitment r_slow at u = 0.01;
    // Bhargava: its activation and maintenance heat at u = 0.01 is below the 1 W/kg floor.
    let mass: f64 = raj.muscles.iter().map(|m| MuscleConstants::of(m).mass).sum();
    let h = std::f64::consts::FRAC_PI_2 * 0.01;
    let (slow, fast) = (0.5 * h.sin(), 0.5 * (1.0 - h.cos()));
    let am = 1.5 * 0.01_f64.powf(0.6) * (128.0 * (1.0 - slow / (slow + fast)) + 25.0);
    assert!((u0 - am * mass).abs() < 1e-9 * u0, "Umberger {u0} vs {} W", am * mass);
    assert!((b0 - mass).abs() < 1e-9 * mass, "Bhargava {b0} vs {mass} W");
    let (u75, b75) = metabolic_rates(&raj.muscles, &lengths, &zero, &rest, &rest, 75.0);
    assert!((u75 - u0 - 90.0).abs() < 1e-9 && (b75 - b0 - 90.0).abs() < 1e-9, "basal 1.2 W/kg");
    let full = vec![1.0; n];
    let (u1, b1) = metabolic_rates(&raj.muscles, &lengths, &zero, &full, &full, 0.0);
    assert!(u1 > 10.0 * u0 && b1 > 10.0 * b0, "full isometric drive costs far more: {u1} {b1}");
}

#[test]
fn a_curve_value_alone_is_the_value_of_the_full_evaluation_bit_for_bit() {
    let curves = [
        ActiveForceLength::default().build().unwrap(),
        ForceVelocity::default().build().unwrap(),
        FiberForceLength::default().build().unwrap(),
        TendonForceLength::default().build().unwrap(),
    ];
    for c in &curves {
        for k in 0..=4000 {
            let x = c.x0 - 0.1 + (c.x1 - c.x0 + 0.2) * k as f64 / 4000.0;
            assert_eq!(c.value(x).to_bits(), c.eval(x)[0].to_bits(), "x = {x}");
        }
        assert!(c.value(f64::NAN).is_nan());
    }
}

#[test]
fn parameter_errors_carry_the_parameter_its_value_and_the_allowed_interval() {
    use exo_muscles::{ParamError, ReadError};
    let fv = ForceVelocity { concentric_curviness: 1.5, ..ForceVelocity::default() };
    let e = fv.build().unwrap_err();
    assert!(
        matches!(e, ParamError::OutOfRange { name: "concentric_curviness", value, .. } if value == 1.5),
        "{e:?}"
    );
    assert_eq!(e.to_string(), "concentric_curviness = 1.5 must be in [0, 1]");
    let fpe = FiberForceLength { strain_at_one_norm_force: -0.1, ..FiberForceLength::default() };
    assert_eq!(
        fpe.build().unwrap_err().to_string(),
        "strain_at_one_norm_force = -0.1 must be > strain_at_zero_force = 0"
    );

    let e = refused_max_isometric_force("-5", "negative.osim");
    assert_eq!(e.muscle, "hamstrings_r");
    let ReadError::Param { source, .. } = e.kind.as_ref() else { panic!("{e}") };
    assert!(
        matches!(source, ParamError::OutOfRange { name: "max_isometric_force", value, .. } if *value == -5.0),
        "{e}"
    );
    assert!(e.to_string().contains("max_isometric_force = -5 must be finite and > 0"), "{e}");
}

/// The fibre of [`Muscle::rigid_tendon`], computed once per length and speed, gives the state
/// at every activation and the force static optimization buys, bit for bit what OpenSim's
/// formulas give from scratch; static optimization on it is static optimization from lengths.
#[test]
fn one_fibre_evaluation_serves_every_activation_and_static_optimization() {
    use exo_muscles::static_opt::StaticOptimization;
    let raj = MuscleSet::from_file(&osim("Rajagopal2016.osim"), false).unwrap();
    let g23 = MuscleSet::from_file(&osim("gait2392_thelen2003muscle.osim"), false).unwrap();
    for set in [&raj, &g23] {
        for m in &set.muscles {
            // From well below the shortest fibre (clamped, no force) to a long, passive one.
            for k in 0..14 {
                let l = m.tendon_slack_length + m.optimal_fiber_length * (0.12 * k as f64 - 0.1);
                let v = m.optimal_fiber_length * (0.9 * ((k % 5) as f64 - 2.0));
                let fibre = m.rigid_tendon(l, v);
                for a in [0.0, 0.37, 1.0] {
                    let s = fibre.state(m, a);
                    let lce = m.pennation.fiber_length(l, m.tendon_slack_length);
                    assert_eq!(s.fiber_length, lce.max(m.min_fiber_length), "{} at {l}", m.name);
                    let active = m.max_isometric_force
                        * m.clamp_activation(a)
                        * s.active_force_length
                        * s.force_velocity;
                    let expected = if s.clamped { 0.0 } else { active };
                    assert_eq!(s.active_fiber_force.to_bits(), expected.to_bits(), "{}", m.name);
                }
                let so = fibre.so_force_per_activation(m);
                assert_eq!(so.to_bits(), opensim_so_force(m, l, v).to_bits(), "{} at {l}", m.name);
            }
        }
    }
    // The same frame solved from the fibres and from the lengths: the same bits.
    let n = raj.muscles.len();
    let lengths: Vec<f64> =
        raj.muscles.iter().map(|m| m.tendon_slack_length + 0.9 * m.optimal_fiber_length).collect();
    let speeds: Vec<f64> = (0..n).map(|i| 0.04 * ((i % 5) as f64 - 2.0)).collect();
    let arms: Vec<f64> = (0..6 * n).map(|k| 0.03 * (((k * 7) % 11) as f64 / 11.0 - 0.4)).collect();
    let tau = [30.0, -20.0, 45.0, -12.0, 8.0, 60.0];
    let fibres: Vec<_> =
        (0..n).map(|i| raj.muscles[i].rigid_tendon(lengths[i], speeds[i])).collect();
    let mut so = StaticOptimization::new(&raj.muscles, 6);
    let a = so.solve_frame(&raj.muscles, &arms, &tau, (&lengths, &speeds)).unwrap();
    let mut so = StaticOptimization::new(&raj.muscles, 6);
    let b = so.solve_fibers(&raj.muscles, &arms, &tau, (&lengths, &speeds), &fibres).unwrap();
    assert_eq!(a, b);
    let short = &fibres[..n - 1];
    let err = so.solve_fibers(&raj.muscles, &arms, &tau, (&lengths, &speeds), short).unwrap_err();
    assert!(err.to_string().contains(&format!("{}", n - 1)), "{err}");
}

/// OpenSim 4.6's `calcInextensibleTendonActiveFiberForce(s, 1.0)` for Millard2012, written out
/// from its source: the unclamped fibre, no force at or below the minimum length, and the
/// pennation angle taken at the normalized fibre length (its quirk). Thelen2003: the
/// rigid-tendon active force at activation 1.
fn opensim_so_force(m: &exo_muscles::Muscle, l: f64, v: f64) -> f64 {
    let Curves::Millard(c) = &m.curves else {
        return m.rigid_tendon_state(l, v, 1.0).active_force;
    };
    let lce = m.pennation.fiber_length(l, m.tendon_slack_length);
    let vce = v * m.pennation.angle(lce).cos();
    if lce <= m.min_fiber_length {
        return 0.0;
    }
    let lopt = m.optimal_fiber_length;
    let (lce_n, v_n) = (lce / lopt, vce / (lopt * m.max_contraction_velocity));
    m.max_isometric_force * c.fal.value(lce_n) * c.fv.value(v_n) * m.pennation.angle(lce_n).cos()
}
