//! Tensor-product cubic B-splines on uniform grids: interpolation of node values (not-a-knot
//! ends) and evaluation with the gradient, linear beyond the grid.

use serde::{Deserialize, Serialize};

/// A uniform grid over one coordinate: `n` nodes from `lo`, `h` apart.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub(crate) struct Axis {
    pub lo: f64,
    pub h: f64,
    pub n: usize,
}

impl Axis {
    /// The grid over `[lo, hi]` with nodes at most `spacing` apart, at least 4 of them.
    pub fn over(lo: f64, hi: f64, spacing: f64) -> Axis {
        let n = (((hi - lo) / spacing).ceil() as usize + 1).max(4);
        Axis { lo, h: (hi - lo) / (n - 1) as f64, n }
    }

    /// Node `k`.
    pub fn node(&self, k: usize) -> f64 {
        if k + 1 == self.n {
            return self.lo + self.h * (self.n - 1) as f64;
        }
        self.lo + self.h * k as f64
    }

    fn hi(&self) -> f64 {
        self.node(self.n - 1)
    }

    /// At `x`: the first of the four coefficients that span it, the four basis values and
    /// their derivatives, and how far `x` lies beyond the grid (0 inside it).
    pub(crate) fn basis(&self, x: f64) -> Basis {
        let xc = x.clamp(self.lo, self.hi());
        let t = (xc - self.lo) / self.h;
        let cell = (t.floor() as usize).min(self.n - 2);
        let u = t - cell as f64;
        let v = 1.0 - u;
        let b = [
            v * v * v / 6.0,
            (3.0 * u * u * u - 6.0 * u * u + 4.0) / 6.0,
            (-3.0 * u * u * u + 3.0 * u * u + 3.0 * u + 1.0) / 6.0,
            u * u * u / 6.0,
        ];
        let db = [
            -v * v / (2.0 * self.h),
            (3.0 * u * u - 4.0 * u) / (2.0 * self.h),
            (-3.0 * u * u + 2.0 * u + 1.0) / (2.0 * self.h),
            u * u / (2.0 * self.h),
        ];
        (cell, b, db, x - xc)
    }

    /// The LU factors (partial pivoting) of the interpolation matrix: the n node conditions
    /// and the two not-a-knot conditions (continuous third derivative at the second and the
    /// last but one node), over the n + 2 coefficients.
    fn factor(&self) -> Lu {
        let (n, m) = (self.n, self.n + 2);
        let mut a = vec![0.0; m * m];
        for k in 0..n {
            a[k * m + k..k * m + k + 3].copy_from_slice(&[1.0 / 6.0, 4.0 / 6.0, 1.0 / 6.0]);
        }
        let not_a_knot = [-1.0, 4.0, -6.0, 4.0, -1.0];
        a[n * m..n * m + 5].copy_from_slice(&not_a_knot);
        a[(n + 1) * m + n - 3..(n + 1) * m + n + 2].copy_from_slice(&not_a_knot);
        Lu::new(a, m)
    }
}

/// A dense LU factorization with partial pivoting (the matrices have at most a few dozen rows).
struct Lu {
    a: Vec<f64>,
    m: usize,
    pivot: Vec<usize>,
}

impl Lu {
    fn new(mut a: Vec<f64>, m: usize) -> Lu {
        let mut pivot = Vec::with_capacity(m);
        for k in 0..m {
            let p = (k..m).max_by(|&i, &j| a[i * m + k].abs().total_cmp(&a[j * m + k].abs()));
            let p = p.unwrap_or(k);
            pivot.push(p);
            for c in 0..m {
                a.swap(k * m + c, p * m + c);
            }
            for i in k + 1..m {
                let f = a[i * m + k] / a[k * m + k];
                a[i * m + k] = f;
                for c in k + 1..m {
                    a[i * m + c] -= f * a[k * m + c];
                }
            }
        }
        Lu { a, m, pivot }
    }

    fn solve(&self, b: &mut [f64]) {
        let m = self.m;
        for k in 0..m {
            b.swap(k, self.pivot[k]);
        }
        for i in 0..m {
            let s: f64 = (0..i).map(|c| self.a[i * m + c] * b[c]).sum();
            b[i] -= s;
        }
        for i in (0..m).rev() {
            let s: f64 = (i + 1..m).map(|c| self.a[i * m + c] * b[c]).sum();
            b[i] = (b[i] - s) / self.a[i * m + i];
        }
    }
}

/// The coefficients of the tensor-product spline through `values` (row-major over `axes`,
/// the last axis fastest), row-major over `n + 2` coefficients per axis.
pub(crate) fn interpolate(axes: &[Axis], values: &[f64]) -> Vec<f64> {
    let mut shape: Vec<usize> = axes.iter().map(|a| a.n).collect();
    let mut data = values.to_vec();
    for (d, axis) in axes.iter().enumerate() {
        let lu = axis.factor();
        let inner: usize = shape[d + 1..].iter().product();
        let outer: usize = shape[..d].iter().product();
        let (n, m) = (shape[d], shape[d] + 2);
        let mut out = vec![0.0; outer * m * inner];
        let mut fibre = vec![0.0; m];
        for o in 0..outer {
            for i in 0..inner {
                fibre.fill(0.0);
                for k in 0..n {
                    fibre[k] = data[(o * n + k) * inner + i];
                }
                lu.solve(&mut fibre);
                for (k, c) in fibre.iter().enumerate() {
                    out[(o * m + k) * inner + i] = *c;
                }
            }
        }
        shape[d] = m;
        data = out;
    }
    data
}

/// The spline of coefficients `coef` over `axes` (at most three) at `x` (one value per axis):
/// its value and gradient. Beyond the grid it continues linearly from the nearest point of the
/// grid's box.
#[cfg(test)]
pub(crate) fn evaluate(axes: &[Axis], coef: &[f64], x: &[f64], grad: &mut [f64]) -> f64 {
    let mut at = [NO_BASIS; 3];
    for k in 0..axes.len() {
        at[k] = axes[k].basis(x[k]);
    }
    evaluate_at(axes, &at, coef, grad)
}

/// A placeholder basis (of no axis).
pub(crate) const NO_BASIS: Basis = (0, [0.0; 4], [0.0; 4], 0.0);

/// [`evaluate`] with each axis' basis at its x given (`at[k] = axes[k].basis(x[k])`),
/// bit for bit.
pub(crate) fn evaluate_at(axes: &[Axis], at: &[Basis; 3], coef: &[f64], grad: &mut [f64]) -> f64 {
    let d = axes.len();
    let value = match d {
        0 => coef[0],
        1 => along(&coef[at[0].0..at[0].0 + 4], &at[0].1, &at[0].2, &mut grad[0]),
        2 => plane(axes[1].n + 2, coef, at, grad),
        _ => space([axes[1].n + 2, axes[2].n + 2], coef, at, grad),
    };
    value + (0..d).map(|k| grad[k] * at[k].3).sum::<f64>()
}

/// One axis: Σ b·c, and Σ b′·c into `grad`.
fn along(c: &[f64], b: &[f64; 4], db: &[f64; 4], grad: &mut f64) -> f64 {
    let (mut v, mut g) = (0.0, 0.0);
    for k in 0..4 {
        v += b[k] * c[k];
        g += db[k] * c[k];
    }
    *grad = g;
    v
}

/// An axis' basis at a point: (first coefficient, values, derivatives, distance beyond).
pub(crate) type Basis = (usize, [f64; 4], [f64; 4], f64);

/// Two axes (`stride`: the second's coefficient count): the value, the gradient into `grad`.
fn plane(stride: usize, coef: &[f64], at: &[Basis; 3], grad: &mut [f64]) -> f64 {
    let (mut v, mut g0, mut g1) = (0.0, 0.0, 0.0);
    for i in 0..4 {
        let row = (at[0].0 + i) * stride + at[1].0;
        let mut g = 0.0;
        let inner = along(&coef[row..row + 4], &at[1].1, &at[1].2, &mut g);
        v += at[0].1[i] * inner;
        g0 += at[0].2[i] * inner;
        g1 += at[0].1[i] * g;
    }
    (grad[0], grad[1]) = (g0, g1);
    v
}

/// Three axes (`strides`: the second's and third's coefficient counts).
fn space(strides: [usize; 2], coef: &[f64], at: &[Basis; 3], grad: &mut [f64]) -> f64 {
    let (mut v, mut g) = (0.0, [0.0; 3]);
    let mut inner = [0.0; 2];
    for i in 0..4 {
        let start = (at[0].0 + i) * strides[0] * strides[1];
        let sub = [at[1], at[2], at[2]];
        let p = plane(strides[1], &coef[start..], &sub, &mut inner);
        v += at[0].1[i] * p;
        g[0] += at[0].2[i] * p;
        g[1] += at[0].1[i] * inner[0];
        g[2] += at[0].1[i] * inner[1];
    }
    grad[..3].copy_from_slice(&g);
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A cubic is reproduced exactly (not-a-knot ends), and so are its derivatives.
    #[test]
    fn a_cubic_in_two_variables_is_reproduced() {
        let f = |x: f64, y: f64| 0.3 + x * x * x - 2.0 * x * y * y + 0.5 * y;
        let axes = [Axis::over(-0.5, 2.0, 0.3), Axis::over(0.0, 1.2, 0.25)];
        let mut values = Vec::new();
        for i in 0..axes[0].n {
            for j in 0..axes[1].n {
                values.push(f(axes[0].node(i), axes[1].node(j)));
            }
        }
        let coef = interpolate(&axes, &values);
        let mut g = [0.0; 2];
        for (x, y) in [(0.11, 0.93), (-0.5, 0.0), (1.99, 1.2), (0.7, 0.31)] {
            let v = evaluate(&axes, &coef, &[x, y], &mut g);
            assert!((v - f(x, y)).abs() < 1e-12, "{v} at {x}, {y}");
            assert!((g[0] - (3.0 * x * x - 2.0 * y * y)).abs() < 1e-11);
            assert!((g[1] - (-4.0 * x * y + 0.5)).abs() < 1e-11);
        }
        // Beyond the grid: linear from the edge.
        let edge = evaluate(&axes, &coef, &[2.0, 0.5], &mut g);
        let dx = g[0];
        let out = evaluate(&axes, &coef, &[2.5, 0.5], &mut g);
        assert!((out - (edge + 0.5 * dx)).abs() < 1e-12);
    }

    /// In three variables too (the third axis of the tensor).
    #[test]
    fn a_cubic_in_three_variables_is_reproduced() {
        let f = |x: [f64; 3]| x[0] * x[1] * x[2] - x[2] * x[2] * x[2] + 2.0 * x[0] * x[1];
        let axes =
            [Axis::over(0.0, 1.0, 0.3), Axis::over(-1.0, 0.5, 0.4), Axis::over(0.2, 2.0, 0.5)];
        let mut values = Vec::new();
        for i in 0..axes[0].n {
            for j in 0..axes[1].n {
                for k in 0..axes[2].n {
                    values.push(f([axes[0].node(i), axes[1].node(j), axes[2].node(k)]));
                }
            }
        }
        let coef = interpolate(&axes, &values);
        let mut g = [0.0; 3];
        let x = [0.37, -0.21, 1.33];
        let v = evaluate(&axes, &coef, &x, &mut g);
        assert!((v - f(x)).abs() < 1e-12, "{v}");
        let exact =
            [x[1] * x[2] + 2.0 * x[1], x[0] * x[2] + 2.0 * x[0], x[0] * x[1] - 3.0 * x[2] * x[2]];
        for k in 0..3 {
            assert!((g[k] - exact[k]).abs() < 1e-10, "{k}: {} vs {}", g[k], exact[k]);
        }
    }
}
