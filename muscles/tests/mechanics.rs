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
            let x = w[0].x[5];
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

#[test]
fn bad_property_is_an_error_naming_file_line_and_muscle() {
    let text = std::fs::read_to_string(osim("gait10dof18musc.osim")).unwrap();
    let bad = text.replacen(
        "<max_isometric_force>2700</max_isometric_force>",
        "<max_isometric_force>strong</max_isometric_force>",
        1,
    );
    let dir = std::env::temp_dir().join(format!("exo-muscles-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("bad.osim");
    std::fs::write(&path, bad).unwrap();
    let e = MuscleSet::from_file(&path, false).err().expect("refused").to_string();
    std::fs::remove_dir_all(&dir).unwrap();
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
    assert!(d.step(0.3, f64::NAN, 0.01, 1).unwrap_err().contains("excitation"));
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
