//! Forward dynamics of the exoskeleton against the human crate's independent multibody code
//! (recursive Newton-Euler, mass matrix) built on the same tree: with gravity, velocities
//! and joint torques, the exoskeleton's acceleration over one very short internal step equals
//! M(q)⁻¹ (τ − C(q, q̇) q̇ − G(q)).

mod common;
use common::*;

use multibody::{Joint, MassProps, Parent, Pose, TreeBuilder};
use nalgebra::{Matrix3, Vector3};

engine_test! {
fn forward_dynamics_matches_the_human_crate_multibody() {
    let q = [0.5, 0.8, -0.2, -0.3, 0.4, 0.15];
    let qd = [1.5, -2.0, 3.0, -1.0, 2.5, -1.5];
    let tau_cmd = [5.0, -3.0, 1.0, -2.0, 4.0, 0.5];
    let qdd = qdd_after_one_step(&[], q, qd, tau_cmd, 1e-6);
    let expected = exo_tree().forward_dynamics(&q, &qd, &tau_cmd).unwrap();
    for j in 0..6 {
        println!("{}: qdd {:.6} oracle {:.6}", JOINTS[j], qdd[j], expected[j]);
        assert_rel(JOINTS[j], qdd[j], expected[j], 1e-4);
    }
}
}

/// The exoskeleton's legs as a human-crate tree: pelvis fixed at the hip height, hip/ankle
/// about +z, knee about −z, the default segments.
fn exo_tree() -> multibody::Tree {
    let mut b = TreeBuilder::new(Vector3::new(0.0, -9.81, 0.0));
    let seg = |m: f64, cx: f64, cy: f64, i: f64| MassProps {
        mass: m,
        com: Vector3::new(cx, cy, 0.0),
        inertia: Matrix3::from_diagonal_element(i),
    };
    let segs = [
        seg(1.715, 0.0, -0.18, 0.025),
        seg(1.647, 0.0, -0.18, 0.025),
        seg(0.909, 0.05, -0.045, 0.0047),
    ];
    let coords: Vec<usize> = JOINTS.iter().map(|j| b.add_coordinate(j, 0.0)).collect();
    for side in 0..2 {
        let z = if side == 0 { 0.18 } else { -0.18 };
        add_leg(&mut b, z, &coords[3 * side..3 * side + 3], &segs);
    }
    b.build()
}

/// One leg, thigh, shank and foot, hanging from the hip at lateral offset `z`.
fn add_leg(b: &mut TreeBuilder, z: f64, coords: &[usize], segs: &[MassProps; 3]) {
    let h = 0.42 + 0.43 + 0.07;
    let thigh = b
        .add_body(
            "thigh",
            Parent::Ground,
            Pose::translation(Vector3::new(0.0, h, z)),
            Joint::revolute(Vector3::z(), coords[0]).unwrap(),
            segs[0],
        )
        .unwrap();
    let shank = b
        .add_body(
            "shank",
            Parent::Body(thigh),
            Pose::translation(Vector3::new(0.0, -0.42, 0.0)),
            Joint::revolute(-Vector3::z(), coords[1]).unwrap(),
            segs[1],
        )
        .unwrap();
    b.add_body(
        "foot",
        Parent::Body(shank),
        Pose::translation(Vector3::new(0.0, -0.43, 0.0)),
        Joint::revolute(Vector3::z(), coords[2]).unwrap(),
        segs[2],
    )
    .unwrap();
}
