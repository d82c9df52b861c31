//! A dedicated solver for static optimization's quadratic program
//!
//! minimize Σ x_i²  subject to  A x = b,  lb ≤ x ≤ ub
//!
//! (n ≈ 86 bounded variables: muscle activations and reserve activations; m ≈ 6 equalities:
//! one per driven coordinate). Because the Hessian is the identity, the dual is a smooth
//! concave function of m multipliers y: x(y) = clamp(Aᵀy, lb, ub), ∇ = b − A x(y), and its
//! generalized Hessian is −A_F A_Fᵀ over the variables strictly inside their bounds. A
//! semi-smooth Newton method with an Armijo line search on the dual converges in a few
//! m×m Cholesky solves; warm-started from the previous frame's multipliers it usually takes
//! one or two. Every operation runs in a fixed order, so results are deterministic.

use crate::InputError;

/// One problem: A stored by columns (`a[i*m..(i+1)*m]` is variable i's column).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Qp {
    /// Number of equality constraints (rows of A).
    pub m: usize,
    /// A, column-major: `m` entries per variable.
    pub a: Vec<f64>,
    /// Right-hand side, `m` entries.
    pub b: Vec<f64>,
    /// Lower bounds, one per variable.
    pub lb: Vec<f64>,
    /// Upper bounds, one per variable.
    pub ub: Vec<f64>,
}

/// The result: primal x, dual y (x = clamp(Aᵀy)), Newton iterations, max |A x − b|.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Solution {
    /// The minimizer.
    pub x: Vec<f64>,
    /// The multipliers of the equalities.
    pub y: Vec<f64>,
    /// Newton iterations taken.
    pub iterations: usize,
    /// max |A x − b| at the end.
    pub residual: f64,
    /// The residual met the tolerance within the iteration limit.
    pub converged: bool,
}

impl Qp {
    /// The number of variables.
    pub fn n(&self) -> usize {
        self.lb.len()
    }

    fn column(&self, i: usize) -> &[f64] {
        &self.a[i * self.m..(i + 1) * self.m]
    }

    /// Checks dimensions, finiteness and lb ≤ ub; the message names the offending entry.
    pub fn check(&self) -> Result<(), InputError> {
        let n = self.n();
        if self.ub.len() != n || self.a.len() != n * self.m || self.b.len() != self.m {
            return Err(InputError::QpDimensions {
                lower: n,
                upper: self.ub.len(),
                matrix: self.a.len(),
                rhs: self.b.len(),
                m: self.m,
            });
        }
        if let Some(k) = self.a.iter().position(|v| !v.is_finite()) {
            return Err(InputError::QpMatrix {
                row: k % self.m,
                column: k / self.m,
                value: self.a[k],
            });
        }
        if let Some(j) = self.b.iter().position(|v| !v.is_finite()) {
            return Err(InputError::QpRightHandSide { index: j, value: self.b[j] });
        }
        if let Some(i) = (0..n).find(|&i| !(self.lb[i] <= self.ub[i]) || self.lb[i].is_nan()) {
            return Err(InputError::QpBounds { index: i, lower: self.lb[i], upper: self.ub[i] });
        }
        Ok(())
    }

    /// x(y) = clamp(Aᵀy), the dual value φ(y) = b·y − Σ (s_i x_i − x_i²/2) and r = b − A x;
    /// s = Aᵀy into `w.s` (the Newton matrix's test of which variables are free).
    fn primal(&self, y: &[f64], w: &mut Point) -> f64 {
        // Six equalities (the driven coordinates) with the loops' length known to the compiler.
        if self.m == 6 {
            self.primal_of::<6>(y, w)
        } else {
            self.primal_of::<0>(y, w)
        }
    }

    /// [`Self::primal`] with m = `M` (0: m as the problem says), the same operations in the
    /// same order either way.
    fn primal_of<const M: usize>(&self, y: &[f64], w: &mut Point) -> f64 {
        let m = if M == 0 { self.m } else { M };
        let (y, r) = (&y[..m], &mut w.r[..m]);
        r.copy_from_slice(&self.b);
        let mut phi = dot(&self.b, y);
        for i in 0..self.n() {
            let col = &self.a[i * m..(i + 1) * m];
            let s = dot(col, y);
            w.s[i] = s;
            let xi = s.clamp(self.lb[i], self.ub[i]);
            w.x[i] = xi;
            phi -= s * xi - 0.5 * xi * xi;
            for j in 0..m {
                r[j] -= col[j] * xi;
            }
        }
        phi
    }

    /// J = Σ_free a_i a_iᵀ (lower triangle, row-major m×m) plus a tiny ridge, at the point
    /// whose s = Aᵀy is `s`.
    fn newton_matrix(&self, s: &[f64], jac: &mut [f64]) {
        if self.m == 6 {
            self.newton_matrix_of::<6>(s, jac)
        } else {
            self.newton_matrix_of::<0>(s, jac)
        }
    }

    /// [`Self::newton_matrix`] with m = `M` (0: m as the problem says).
    fn newton_matrix_of<const M: usize>(&self, s: &[f64], jac: &mut [f64]) {
        let m = if M == 0 { self.m } else { M };
        let jac = &mut jac[..m * m];
        jac.iter_mut().for_each(|v| *v = 0.0);
        let bounds = self.lb.iter().zip(&self.ub);
        for (i, (si, (lb, ub))) in s[..self.n()].iter().zip(bounds).enumerate() {
            let col = &self.a[i * m..(i + 1) * m];
            if si > lb && si < ub {
                for p in 0..m {
                    for q in 0..=p {
                        jac[p * m + q] += col[p] * col[q];
                    }
                }
            }
        }
        let scale = (0..m).map(|p| jac[p * m + p]).fold(0.0_f64, f64::max).max(1.0);
        for p in 0..m {
            jac[p * m + p] += 1e-13 * scale;
        }
    }
}

/// A dual point's primal: x = clamp(s), s = Aᵀy, and the residual r = b − A x.
#[derive(Clone, Debug, Default)]
struct Point {
    x: Vec<f64>,
    s: Vec<f64>,
    r: Vec<f64>,
}

impl Point {
    fn resize(&mut self, n: usize, m: usize) {
        self.x.resize(n, 0.0);
        self.s.resize(n, 0.0);
        self.r.resize(m, 0.0);
    }
}

/// The solver's buffers, kept between frames (a frame allocates only its solution).
#[derive(Clone, Debug, Default)]
struct Work {
    /// The current point and the line search's trial point.
    at: Point,
    trial: Point,
    /// The trial multipliers, the Newton matrix and the Newton direction.
    yt: Vec<f64>,
    jac: Vec<f64>,
    d: Vec<f64>,
}

/// Σ a_k b_k in order (six terms, the driven coordinates' count, written out: the same sum).
fn dot(a: &[f64], b: &[f64]) -> f64 {
    if let (Ok(a), Ok(b)) = (<&[f64; 6]>::try_from(a), <&[f64; 6]>::try_from(b)) {
        let p: [f64; 6] = std::array::from_fn(|k| a[k] * b[k]);
        return -0.0 + p[0] + p[1] + p[2] + p[3] + p[4] + p[5];
    }
    a.iter().zip(b).map(|(p, q)| p * q).sum()
}

/// Solves J d = r in place (J symmetric positive definite, lower triangle, row-major).
fn cholesky_solve(jac: &mut [f64], m: usize, r: &mut [f64]) {
    for p in 0..m {
        for q in 0..=p {
            let mut s = jac[p * m + q];
            for k in 0..q {
                s -= jac[p * m + k] * jac[q * m + k];
            }
            jac[p * m + q] =
                if p == q { s.max(f64::MIN_POSITIVE).sqrt() } else { s / jac[q * m + q] };
        }
    }
    for p in 0..m {
        let s = r[p] - (0..p).map(|k| jac[p * m + k] * r[k]).sum::<f64>();
        r[p] = s / jac[p * m + p];
    }
    for p in (0..m).rev() {
        let s = r[p] - (p + 1..m).map(|k| jac[k * m + p] * r[k]).sum::<f64>();
        r[p] = s / jac[p * m + p];
    }
}

/// The solver with its work space and the last frame's multipliers (the warm start).
#[derive(Clone, Debug, Default)]
pub struct Solver {
    warm: Vec<f64>,
    work: Work,
    /// Stop when max |A x − b| is below this times 1 + max |b|.
    pub tolerance: f64,
    /// Newton iterations before giving up.
    pub max_iterations: usize,
}

impl Solver {
    /// Tolerance 1e-10 relative to 1 + max |b|, at most 100 Newton iterations.
    pub fn new() -> Self {
        Solver { warm: Vec::new(), work: Work::default(), tolerance: 1e-10, max_iterations: 100 }
    }

    /// Forgets the warm start.
    pub fn reset(&mut self) {
        self.warm.clear();
    }

    /// The multipliers the next solve starts from (empty: a cold start).
    pub fn warm(&self) -> &[f64] {
        &self.warm
    }

    /// Starts the next solve from multipliers `y` (ignored unless their count is the problem's).
    pub fn set_warm(&mut self, y: &[f64]) {
        self.warm.clear();
        self.warm.extend_from_slice(y);
    }

    /// Solves `qp`, starting from the previous solution's multipliers when the sizes match.
    pub fn solve(&mut self, qp: &Qp) -> Result<Solution, InputError> {
        qp.check()?;
        let (n, m) = (qp.n(), qp.m);
        let mut y = if self.warm.len() == m { self.warm.clone() } else { vec![0.0; m] };
        let w = &mut self.work;
        w.at.resize(n, m);
        w.trial.resize(n, m);
        w.yt.resize(m, 0.0);
        w.jac.resize(m * m, 0.0);
        w.d.resize(m, 0.0);
        let tol = self.tolerance * (1.0 + qp.b.iter().fold(0.0_f64, |a, v| a.max(v.abs())));
        let mut phi = qp.primal(&y, &mut w.at);
        let mut iterations = 0;
        while max_abs(&w.at.r) > tol && iterations < self.max_iterations {
            iterations += 1;
            match w.newton_step(qp, &mut y, phi, tol) {
                Some(next) => phi = next,
                None => break,
            }
        }
        let residual = max_abs(&w.at.r);
        let converged = residual <= tol;
        if converged {
            self.warm.clone_from(&y);
        } else {
            self.warm.clear();
        }
        let x = w.at.x.clone();
        Ok(Solution { x, y, iterations, residual, converged })
    }
}

impl Work {
    /// One Newton step from y (dual value `phi`, primal in `self.at`) with an Armijo line
    /// search: the new dual value, y and `self.at` moved; None when no step was accepted.
    fn newton_step(&mut self, qp: &Qp, y: &mut Vec<f64>, phi: f64, tol: f64) -> Option<f64> {
        let m = qp.m;
        qp.newton_matrix(&self.at.s, &mut self.jac);
        self.d.copy_from_slice(&self.at.r);
        cholesky_solve(&mut self.jac, m, &mut self.d);
        let slope = dot(&self.at.r, &self.d);
        let mut t = 1.0;
        for _ in 0..60 {
            for ((yt, y), d) in self.yt.iter_mut().zip(y.iter()).zip(&self.d) {
                *yt = y + t * d;
            }
            let phi_t = qp.primal(&self.yt, &mut self.trial);
            if phi_t >= phi + 1e-4 * t * slope || max_abs(&self.trial.r) <= tol {
                std::mem::swap(y, &mut self.yt);
                std::mem::swap(&mut self.at, &mut self.trial);
                return Some(phi_t);
            }
            t *= 0.5;
        }
        None
    }
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0_f64, |a, x| a.max(x.abs()))
}

/// The KKT residual of (x, y) for `qp`: max of |A x − b|, the bound violations and
/// |x − clamp(Aᵀy)| (stationarity with complementary, correctly signed bound multipliers).
pub fn kkt_residual(qp: &Qp, x: &[f64], y: &[f64]) -> f64 {
    let mut r = qp.b.clone();
    let mut worst = 0.0_f64;
    for (i, &xi) in x.iter().enumerate() {
        let col = qp.column(i);
        for (rj, cj) in r.iter_mut().zip(col) {
            *rj -= cj * xi;
        }
        worst = worst.max((qp.lb[i] - xi).max(xi - qp.ub[i]).max(0.0));
        worst = worst.max((xi - dot(col, y).clamp(qp.lb[i], qp.ub[i])).abs());
    }
    worst.max(max_abs(&r))
}
