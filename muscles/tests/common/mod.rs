//! Random static-optimization problems and a clarabel reference solution, shared by the
//! solver's tests and benchmark.
#![allow(dead_code)]

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, SolverStatus, SupportedConeT,
};
use exo_muscles::so::Qp;

/// A small deterministic generator (64-bit LCG, top bits), so problems are the same on every run.
pub struct Lcg(pub u64);

impl Lcg {
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        lo + (hi - lo) * ((self.0 >> 11) as f64 / (1u64 << 53) as f64)
    }
}

/// `nm` muscles (each crossing one or two of `nc` coordinates, force per activation 100–3000 N,
/// moment arms up to 6 cm, activation in [0.01, 1]) plus `nc` unbounded unit reserves, torques
/// up to `tau_max` N·m.
pub fn random_qp(rng: &mut Lcg, nm: usize, nc: usize, tau_max: f64) -> Qp {
    let mut a = Vec::new();
    for i in 0..nm {
        let f = rng.uniform(100.0, 3000.0);
        let first = i % nc;
        let second = (first + 1 + (rng.uniform(0.0, 1.0) * (nc - 1) as f64) as usize) % nc;
        let two = rng.uniform(0.0, 1.0) < 0.4;
        for j in 0..nc {
            let r = if j == first || (two && j == second) { rng.uniform(-0.06, 0.06) } else { 0.0 };
            a.push(f * r);
        }
    }
    for j in 0..nc {
        a.extend((0..nc).map(|k| if k == j { 1.0 } else { 0.0 }));
    }
    let mut lb = vec![0.01; nm];
    let mut ub = vec![1.0; nm];
    lb.extend(std::iter::repeat_n(f64::NEG_INFINITY, nc));
    ub.extend(std::iter::repeat_n(f64::INFINITY, nc));
    let b = (0..nc).map(|_| rng.uniform(-tau_max, tau_max)).collect();
    Qp { m: nc, a, b, lb, ub }
}

/// A column-compressed matrix from dense columns (rows × cols, column-major).
fn csc(rows: usize, cols: usize, dense: &[f64]) -> CscMatrix<f64> {
    let (mut colptr, mut rowval, mut nzval) = (vec![0], Vec::new(), Vec::new());
    for c in 0..cols {
        for r in 0..rows {
            let v = dense[c * rows + r];
            if v != 0.0 {
                rowval.push(r);
                nzval.push(v);
            }
        }
        colptr.push(rowval.len());
    }
    CscMatrix::new(rows, cols, colptr, rowval, nzval)
}

/// The clarabel form of `qp`: P = 2I, equalities in a zero cone, finite bounds as
/// nonnegative rows. Returns (P, A, b, cones).
pub fn clarabel_form(
    qp: &Qp,
) -> (CscMatrix<f64>, CscMatrix<f64>, Vec<f64>, Vec<SupportedConeT<f64>>) {
    let (n, m) = (qp.n(), qp.m);
    let p = CscMatrix::new(n, n, (0..=n).collect(), (0..n).collect(), vec![2.0; n]);
    let finite: Vec<(usize, f64, f64)> = (0..n)
        .flat_map(|i| [(i, 1.0, qp.ub[i]), (i, -1.0, -qp.lb[i])])
        .filter(|(_, _, b)| b.is_finite())
        .collect();
    let rows = m + finite.len();
    let mut dense = vec![0.0; rows * n];
    for i in 0..n {
        for j in 0..m {
            dense[i * rows + j] = qp.a[i * m + j];
        }
    }
    for (k, &(i, sign, _)) in finite.iter().enumerate() {
        dense[i * rows + m + k] = sign;
    }
    let mut b = qp.b.clone();
    b.extend(finite.iter().map(|f| f.2));
    let cones = vec![SupportedConeT::ZeroConeT(m), SupportedConeT::NonnegativeConeT(finite.len())];
    (p, csc(rows, n, &dense), b, cones)
}

/// clarabel's solution of `qp` (tight tolerances), or None if it did not solve.
pub fn clarabel_solve(qp: &Qp) -> Option<Vec<f64>> {
    let (p, a, b, cones) = clarabel_form(qp);
    let settings = DefaultSettingsBuilder::default()
        .verbose(false)
        .tol_gap_abs(1e-12)
        .tol_gap_rel(1e-12)
        .tol_feas(1e-12)
        .build()
        .ok()?;
    let q = vec![0.0; qp.n()];
    let mut solver = DefaultSolver::new(&p, &q, &a, &b, &cones, settings).ok()?;
    solver.solve();
    matches!(solver.solution.status, SolverStatus::Solved | SolverStatus::AlmostSolved)
        .then(|| solver.solution.x.clone())
}
