use nalgebra::{Matrix3, Vector3};

use super::*;

const G: f64 = 9.81;

fn link(m: f64, c: f64, i: f64) -> MassProps {
    MassProps {
        mass: m,
        com: Vector3::new(0.0, -c, 0.0),
        inertia: Matrix3::from_diagonal(&Vector3::new(0.3 * i, 0.7 * i, i)),
    }
}

fn double_pendulum(m1: f64, c1: f64, i1: f64, l1: f64, m2: f64, c2: f64, i2: f64) -> Tree {
    let mut b = TreeBuilder::new(Vector3::new(0.0, -G, 0.0));
    let q1 = b.add_coordinate("q1", 0.0);
    let q2 = b.add_coordinate("q2", 0.0);
    let a = b
        .add_body(
            "a",
            Parent::Ground,
            Pose::identity(),
            Joint::revolute(Vector3::z(), q1).unwrap(),
            link(m1, c1, i1),
        )
        .unwrap();
    b.add_body(
        "b",
        Parent::Body(a),
        Pose::translation(Vector3::new(0.0, -l1, 0.0)),
        Joint::revolute(Vector3::z(), q2).unwrap(),
        link(m2, c2, i2),
    )
    .unwrap();
    b.build()
}

#[test]
fn double_pendulum_matches_closed_form_equations_of_motion() {
    let (m1, c1, i1, l1, m2, c2, i2) = (7.5, 0.18, 0.12, 0.43, 3.4, 0.19, 0.05);
    let tree = double_pendulum(m1, c1, i1, l1, m2, c2, i2);
    for (q, qd, qdd) in [
        ([0.3, -0.5], [1.0, 0.5], [0.0, 2.0]),
        ([-1.1, 0.9], [-2.0, 3.0], [4.0, -1.5]),
        ([2.5, 0.0], [0.0, 0.0], [0.0, 0.0]),
    ] {
        let tau = tree.inverse_dynamics(&q, &qd, &qdd).unwrap();
        let (s2, c2q) = (q[1].sin(), q[1].cos());
        let m11 = i1 + i2 + m1 * c1 * c1 + m2 * (l1 * l1 + c2 * c2 + 2.0 * l1 * c2 * c2q);
        let m12 = i2 + m2 * (c2 * c2 + l1 * c2 * c2q);
        let m22 = i2 + m2 * c2 * c2;
        let h = m2 * l1 * c2 * s2;
        let g1 = m1 * G * c1 * q[0].sin() + m2 * G * (l1 * q[0].sin() + c2 * (q[0] + q[1]).sin());
        let g2 = m2 * G * c2 * (q[0] + q[1]).sin();
        let t1 = m11 * qdd[0] + m12 * qdd[1] - h * (2.0 * qd[0] * qd[1] + qd[1] * qd[1]) + g1;
        let t2 = m12 * qdd[0] + m22 * qdd[1] + h * qd[0] * qd[0] + g2;
        assert!((tau[0] - t1).abs() < 1e-12, "{} vs {t1}", tau[0]);
        assert!((tau[1] - t2).abs() < 1e-12, "{} vs {t2}", tau[1]);
        let m = tree.mass_matrix(&q).unwrap();
        assert!((m[(0, 0)] - m11).abs() < 1e-12 && (m[(0, 1)] - m12).abs() < 1e-12);
        assert!((m[(1, 0)] - m12).abs() < 1e-12 && (m[(1, 1)] - m22).abs() < 1e-12);
    }
}

/// A 3-D two-legged tree exercising every joint feature: non-orthogonal rotation axes,
/// spline, polynomial, multiplier and linear functions on rotations and translations, rotated
/// parent frames, off-diagonal inertias and offset centres of mass.
fn spline_tree() -> Tree {
    let mut b = TreeBuilder::new(Vector3::new(0.3, -9.80665, 0.2));
    let c: Vec<usize> = ["flex", "add", "rot", "knee", "ankle", "free_ty", "hip_l"]
        .iter()
        .map(|n| b.add_coordinate(n, 0.0))
        .collect();
    // Pelvis moves vertically (prismatic) so the root is not fixed.
    let pelvis = b
        .add_body(
            "pelvis",
            Parent::Ground,
            Pose::from_xyz_body_fixed(Vector3::new(0.1, -0.2, 0.3), Vector3::new(0.0, 0.9, 0.0)),
            Joint::prismatic(Vector3::new(0.1, 1.0, 0.0), c[5]).unwrap(),
            skewed_inertia(11.0),
        )
        .unwrap();
    let thigh = b
        .add_body(
            "thigh",
            Parent::Body(pelvis),
            Pose::from_xyz_body_fixed(
                Vector3::new(0.0, 0.2, -0.1),
                Vector3::new(-0.05, -0.07, 0.08),
            ),
            spline_tree_hip(&c),
            skewed_inertia(9.0),
        )
        .unwrap();
    let shank = b
        .add_body(
            "shank",
            Parent::Body(thigh),
            Pose::identity(),
            spline_tree_knee(&c),
            skewed_inertia(3.5),
        )
        .unwrap();
    b.add_body(
        "foot",
        Parent::Body(shank),
        Pose::from_xyz_body_fixed(Vector3::new(0.05, 0.0, 0.1), Vector3::new(0.0, -0.43, 0.0)),
        Joint::revolute(Vector3::new(-0.1, -0.2, 1.0), c[4]).unwrap(),
        skewed_inertia(1.2),
    )
    .unwrap();
    b.add_body(
        "thigh_l",
        Parent::Body(pelvis),
        Pose::translation(Vector3::new(-0.05, -0.07, -0.08)),
        Joint::universal(c[6], c[1]).unwrap(),
        skewed_inertia(8.0),
    )
    .unwrap();
    b.build()
}

/// Mass `m` with an offset centre of mass and an inertia with off-diagonal terms.
fn skewed_inertia(m: f64) -> MassProps {
    MassProps {
        mass: m,
        com: Vector3::new(0.02 * m, -0.1, 0.01),
        inertia: Matrix3::new(0.1, 0.01, -0.02, 0.01, 0.05, 0.005, -0.02, 0.005, 0.12) * m,
    }
}

/// A SIMM spline through `ys` at x = -2, -1.2, -0.4, ...
fn spline(ys: &[f64]) -> Function {
    let xs: Vec<f64> = (0..ys.len()).map(|i| -2.0 + i as f64 * 0.8).collect();
    Function::SimmSpline(SimmSpline::new(xs, ys.to_vec()).unwrap())
}

/// The spline tree's hip: three rotations on non-orthogonal axes (one through a linear
/// function), a polynomial and a constant translation.
fn spline_tree_hip(c: &[usize]) -> Joint {
    Joint::custom(
        [
            TransformAxis::identity(Vector3::z(), c[0]),
            TransformAxis {
                axis: Vector3::new(1.0, 0.2, 0.0),
                function: Function::Linear { slope: -1.0, intercept: 0.1 },
                coord: Some(c[1]),
            },
            TransformAxis::identity(Vector3::new(0.1, 1.0, 0.3), c[2]),
        ],
        [
            TransformAxis {
                axis: Vector3::x(),
                function: Function::Polynomial(vec![0.01, -0.02, 0.0]),
                coord: Some(c[0]),
            },
            TransformAxis::fixed(Vector3::y()),
            TransformAxis { axis: Vector3::z(), function: Function::Constant(0.08), coord: None },
        ],
    )
    .unwrap()
}

/// The spline tree's knee: one coordinate driving spline (and scaled spline) rotations and
/// translations, like OpenSim's knee.
fn spline_tree_knee(c: &[usize]) -> Joint {
    Joint::custom(
        [
            TransformAxis {
                axis: Vector3::x(),
                function: spline(&[0.1, 0.0, -0.05, 0.02, 0.1, 0.05]),
                coord: Some(c[3]),
            },
            TransformAxis {
                axis: Vector3::y(),
                function: Function::Multiplier {
                    scale: 1.1,
                    function: Box::new(spline(&[-0.2, -0.1, 0.0, 0.15, 0.2, 0.1])),
                },
                coord: Some(c[3]),
            },
            TransformAxis::identity(Vector3::z(), c[3]),
        ],
        [
            TransformAxis {
                axis: Vector3::x(),
                function: spline(&[0.01, -0.003, 0.0, 0.004, 0.02, 0.03]),
                coord: Some(c[3]),
            },
            TransformAxis {
                axis: Vector3::y(),
                function: spline(&[-0.42, -0.41, -0.40, -0.405, -0.41, -0.43]),
                coord: Some(c[3]),
            },
            TransformAxis::fixed(Vector3::z()),
        ],
    )
    .unwrap()
}

/// Kinetic and potential energy from body poses alone (finite differences along q̇), so the
/// check below shares nothing with the Newton–Euler recursion but the forward kinematics.
fn energies(tree: &Tree, q: &[f64], qd: &[f64]) -> (f64, f64) {
    let eps = 1e-5;
    let qp: Vec<f64> = q.iter().zip(qd).map(|(a, b)| a + eps * b).collect();
    let qm: Vec<f64> = q.iter().zip(qd).map(|(a, b)| a - eps * b).collect();
    let (p0, pp, pm) =
        (tree.body_poses(q).unwrap(), tree.body_poses(&qp).unwrap(), tree.body_poses(&qm).unwrap());
    let (mut t, mut v) = (0.0, 0.0);
    for (i, body) in tree.bodies().iter().enumerate() {
        let m = &body.mass;
        let vc = (pp[i].apply(&m.com) - pm[i].apply(&m.com)) / (2.0 * eps);
        let rdot = (pp[i].rot - pm[i].rot) / (2.0 * eps);
        let wskew = p0[i].rot.transpose() * rdot; // body-frame angular velocity, skew form
        let w = Vector3::new(wskew[(2, 1)], wskew[(0, 2)], wskew[(1, 0)]);
        t += 0.5 * m.mass * vc.norm_squared() + 0.5 * w.dot(&(m.inertia * w));
        v -= m.mass * tree.gravity().dot(&p0[i].apply(&m.com));
    }
    (t, v)
}

#[test]
fn inverse_dynamics_satisfies_lagranges_equations_on_spline_joints() {
    let tree = spline_tree();
    let n = tree.nq();
    let q = [0.4, -0.2, 0.3, 0.9, -0.25, 0.05, 0.6];
    let qd = [1.5, -0.7, 0.4, -2.2, 1.1, 0.3, -0.9];
    let qdd = [3.0, 1.0, -2.0, 5.0, -4.0, 1.5, 2.0];
    let tau = tree.inverse_dynamics(&q, &qd, &qdd).unwrap();
    // Lagrange: τ_j = d/dt ∂T/∂q̇_j − ∂T/∂q_j + ∂V/∂q_j. T is quadratic in q̇, so a unit
    // central difference in q̇ is exact.
    let dt_dqd = |q: &[f64], qd: &[f64], j: usize| {
        let mut a = qd.to_vec();
        let mut b = qd.to_vec();
        a[j] += 1.0;
        b[j] -= 1.0;
        (energies(&tree, q, &a).0 - energies(&tree, q, &b).0) / 2.0
    };
    let h = 1e-4;
    for j in 0..n {
        let at = |s: f64| {
            let qs: Vec<f64> = (0..n).map(|k| q[k] + qd[k] * s + 0.5 * qdd[k] * s * s).collect();
            let qds: Vec<f64> = (0..n).map(|k| qd[k] + qdd[k] * s).collect();
            dt_dqd(&qs, &qds, j)
        };
        let ddt = (at(h) - at(-h)) / (2.0 * h);
        let mut qa = q.to_vec();
        let mut qb = q.to_vec();
        qa[j] += h;
        qb[j] -= h;
        let (ta, va) = energies(&tree, &qa, &qd);
        let (tb, vb) = energies(&tree, &qb, &qd);
        let lag = ddt - (ta - tb) / (2.0 * h) + (va - vb) / (2.0 * h);
        assert!(
            (tau[j] - lag).abs() < 2e-5 * (1.0 + lag.abs()),
            "coordinate {j}: RNEA {} vs Lagrange {lag}",
            tau[j]
        );
    }
}

#[test]
fn mass_matrix_and_bias_decompose_inverse_dynamics_and_invert_it() {
    let tree = spline_tree();
    let q = [0.1, 0.3, -0.4, 1.2, 0.2, -0.1, -0.3];
    let qd = [-1.0, 0.5, 0.8, 2.0, -1.5, 0.2, 0.7];
    let qdd = [2.0, -3.0, 1.0, -6.0, 3.0, 0.5, -1.0];
    let m = tree.mass_matrix(&q).unwrap();
    assert!((&m - m.transpose()).amax() < 1e-12);
    assert!(m.clone().cholesky().is_some(), "mass matrix must be positive definite");
    let lhs = tree.inverse_dynamics(&q, &qd, &qdd).unwrap();
    let rhs = &m * nalgebra::DVector::from_column_slice(&qdd) + tree.bias(&q, &qd).unwrap();
    assert!((&lhs - &rhs).amax() < 1e-10 * (1.0 + lhs.amax()));
    let back = tree.forward_dynamics(&q, &qd, lhs.as_slice()).unwrap();
    for (a, b) in back.iter().zip(&qdd) {
        assert!((a - b).abs() < 1e-9, "{a} vs {b}");
    }
}

#[test]
fn repeated_calls_are_bit_identical_and_reuse_the_workspace() {
    let tree = spline_tree();
    let q = [0.2; 7];
    let qd = [0.5; 7];
    let qdd = [-1.0; 7];
    let mut ws = Workspace::default();
    let mut a = [0.0; 7];
    let mut b = [0.0; 7];
    tree.inverse_dynamics_into(&mut ws, &q, &qd, &qdd, &mut a).unwrap();
    tree.inverse_dynamics_into(&mut ws, &q, &qd, &qdd, &mut b).unwrap();
    assert_eq!(a.map(f64::to_bits), b.map(f64::to_bits));
    let c = tree.inverse_dynamics(&q, &qd, &qdd).unwrap();
    assert_eq!(c.as_slice(), &a);
}

#[test]
fn bad_inputs_are_errors_naming_the_argument() {
    let tree = double_pendulum(1.0, 0.1, 0.01, 0.3, 1.0, 0.1, 0.01);
    let e = tree.inverse_dynamics(&[0.0], &[0.0, 0.0], &[0.0, 0.0]).unwrap_err();
    assert_eq!(e, MultibodyError::Length { what: "q", expected: 2, got: 1 });
    let e = tree.inverse_dynamics(&[0.0, 0.0], &[0.0, f64::NAN], &[0.0, 0.0]).unwrap_err();
    assert!(e.to_string().contains("qd[1]"), "{e}");
    let mut b = TreeBuilder::new(Vector3::zeros());
    let c = b.add_coordinate("c", 0.0);
    assert!(b
        .add_body("x", Parent::Body(0), Pose::identity(), Joint::weld(), link(1.0, 0.1, 0.1))
        .is_err());
    assert!(Joint::revolute(Vector3::zeros(), c).is_err());
    assert!(b
        .add_body(
            "x",
            Parent::Ground,
            Pose::identity(),
            Joint::revolute(Vector3::z(), 5).unwrap(),
            link(1.0, 0.1, 0.1)
        )
        .is_err());
}

#[test]
fn reduced_tree_gives_the_same_forces_for_the_moving_coordinates() {
    let tree = spline_tree();
    let q0 = [0.3, -0.2, 0.25, 0.7, -0.3, 0.04, 0.5];
    // Freeze the pelvis slider, the hip adduction and the left hip: the pelvis is then welded to
    // the ground and drops out; the thigh's joint still reads the frozen adduction.
    let moving = [true, false, true, true, true, false, false];
    let (small, map) = tree.reduced(&moving, &q0).unwrap();
    assert!(small.bodies().len() < tree.bodies().len());
    let mut q = q0.to_vec();
    let mut qd = vec![0.0; 7];
    let mut qdd = vec![0.0; 7];
    for (c, v) in [(0, 1.2), (2, -0.4), (3, 0.9), (4, 0.3)] {
        q[c] += 0.1 * v;
        qd[c] = v;
        qdd[c] = -3.0 * v;
    }
    let full = tree.inverse_dynamics(&q, &qd, &qdd).unwrap();
    let mut qs = vec![0.0; small.nq()];
    let mut qds = vec![0.0; small.nq()];
    let mut qdds = vec![0.0; small.nq()];
    for c in 0..7 {
        if let Some(k) = map[c] {
            qs[k] = q[c];
            qds[k] = qd[c];
            qdds[k] = qdd[c];
        }
    }
    let red = small.inverse_dynamics(&qs, &qds, &qdds).unwrap();
    for c in (0..7).filter(|c| moving[*c]) {
        let k = map[c].unwrap();
        assert!(
            (full[c] - red[k]).abs() < 1e-11 * (1.0 + full[c].abs()),
            "{c}: {} vs {}",
            full[c],
            red[k]
        );
    }
    assert!((0..7).all(|c| map[c].is_some() == moving[c]), "frozen coordinates are dropped");
}
