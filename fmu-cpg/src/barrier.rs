//! Logarithmic barriers that keep rho and xi strictly inside their bounds.
//!
//! One side (upper; the lower side is the mirror image), threshold `th`, bound `max`, gain `k`,
//! `w = max - th`, `s = (x - th) / w`:
//!
//! ```text
//! B(x) = 0                                   x <= th
//! B(x) = k (ln((max - x)/w) + s + s^2/2)     th < x < max
//! ```
//!
//! the log barrier plus the Taylor terms that make B twice continuously differentiable at the
//! threshold (B = B' = B'' = 0 there). B <= 0, B' <= 0, and B -> -inf at the bound.
//!
//! Added to the target of the critically damped law, `x'' = g((g/4)(u + B(x) - x) - x')`, the
//! law is realised in the barrier coordinate `z = h(x) = x - B(x)`: `z'' = g((g/4)(u - z) - z')`.
//! `h` is the identity between the thresholds and a strictly increasing map of the open interval
//! (min, max) onto the real line, so `x = h^-1(z)` lies strictly inside for every finite z. The
//! integrated law is linear in z (no stiffness near the bound), and the bound holds by
//! construction, whatever the forcing and the step size.

use serde::{Deserialize, Serialize};

/// One side of a barrier, written for the upper side; the lower side is used mirrored.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Side {
    pub th: f64,
    pub max: f64,
    pub k: f64,
}

/// The largest float strictly below `x` (finite `x`).
fn next_below(x: f64) -> f64 {
    if x > 0.0 {
        f64::from_bits(x.to_bits() - 1)
    } else if x < 0.0 {
        f64::from_bits(x.to_bits() + 1)
    } else {
        -f64::from_bits(1)
    }
}

/// x, x', x'' from the barrier coordinate and its rates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mapped {
    pub x: f64,
    pub xd: f64,
    pub xdd: f64,
}

impl Side {
    fn w(&self) -> f64 {
        self.max - self.th
    }
    fn a(&self) -> f64 {
        self.k / self.w()
    }

    /// B(x) for th < x < max.
    pub fn b(&self, x: f64) -> f64 {
        if x <= self.th {
            return 0.0;
        }
        let s = (x - self.th) / self.w();
        self.k * ((-s).ln_1p() + s + 0.5 * s * s)
    }

    /// z = h(x) = x - B(x), for x < max.
    pub fn h(&self, x: f64) -> f64 {
        x - self.b(x)
    }

    /// Solves h(x) = z for x in (th, max), z > th; returns (s, e) with s = (x - th)/w and
    /// e = 1 - s = (max - x)/w, each computed without cancellation.
    fn solve(&self, z: f64) -> (f64, f64) {
        let a = self.a();
        let big_z = (z - self.th) / self.w();
        // In y = ln e: G(y) = s - a (y + s + s^2/2), s = -expm1(y); G is strictly decreasing
        // on y <= 0, G(0) = 0, G(y) >= -a y - (1.5 a + 1). Bracketed Newton on G(y) = Z.
        let g = |y: f64| {
            let s = -y.exp_m1();
            s - a * (y + s + 0.5 * s * s) - big_z
        };
        let dg = |y: f64| {
            let s = -y.exp_m1();
            -(1.0 - s) - a * s * s
        };
        let mut hi = 0.0_f64; // g(hi) <= 0
        let mut lo = -(big_z + 1.5 * a + 1.0) / a - 1.0; // g(lo) > 0
        let mut y =
            if big_z < 0.5 { (-big_z).ln_1p() } else { ((1.0 - big_z) / a - 1.5).min(-0.7) };
        if !(y > lo && y < hi) {
            y = 0.5 * (lo + hi);
        }
        for _ in 0..200 {
            let f = g(y);
            if f > 0.0 {
                lo = y;
            } else {
                hi = y;
            }
            let mut next = y - f / dg(y);
            if !(next > lo && next < hi) {
                next = 0.5 * (lo + hi);
            }
            let done = (next - y).abs() <= 4.0 * f64::EPSILON * y.abs().max(1.0);
            y = next;
            if done || hi - lo <= 4.0 * f64::EPSILON * lo.abs().max(1.0) {
                break;
            }
        }
        (-y.exp_m1(), y.exp())
    }

    /// Maps (z, z', z'') with z > th to (x, x', x'') on the barrier branch.
    fn map_branch(&self, z: f64, zd: f64, zdd: f64) -> Mapped {
        let (s, e) = self.solve(z);
        let w = self.w();
        let a = self.a();
        let mut x = if s <= 0.5 { self.th + w * s } else { self.max - w * e };
        if x >= self.max {
            x = next_below(self.max);
        }
        // h'(x) = D/e with D = e + a s^2; h''(x) = (a/w)(1 - e^2)/e^2. Written so that e -> 0
        // (deep in the barrier, e underflowed) gives x' = x'' = 0, not 0 * inf.
        let dd = e + a * s * s;
        let xd = zd * e / dd;
        let xdd = zdd * e / dd - (a / w) * (1.0 - e * e) * zd * zd * e / (dd * dd * dd);
        Mapped { x, xd, xdd }
    }
}

/// Two-sided barrier: lower side (th_lo, min, k_lo), upper side (th_hi, max, k_hi), with
/// min < th_lo <= th_hi < max.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Barrier {
    pub upper: Side,
    /// The lower side in mirrored coordinates (x -> -x).
    pub lower_mirrored: Side,
}

impl Barrier {
    pub fn new(min: f64, th_lo: f64, k_lo: f64, th_hi: f64, max: f64, k_hi: f64) -> Self {
        Barrier {
            upper: Side { th: th_hi, max, k: k_hi },
            lower_mirrored: Side { th: -th_lo, max: -min, k: k_lo },
        }
    }

    pub fn min(&self) -> f64 {
        -self.lower_mirrored.max
    }
    pub fn max(&self) -> f64 {
        self.upper.max
    }

    /// B(x) = B_hi(x) + B_lo(x): <= 0 above th_hi, >= 0 below th_lo, zero between.
    pub fn b(&self, x: f64) -> f64 {
        self.upper.b(x) - self.lower_mirrored.b(-x)
    }

    /// The barrier coordinate z = x - B(x) of a value strictly inside the bounds.
    pub fn to_z(&self, x: f64) -> f64 {
        x - self.b(x)
    }

    /// x, x', x'' from z, z', z''.
    pub fn from_z(&self, z: f64, zd: f64, zdd: f64) -> Mapped {
        if z > self.upper.th {
            self.upper.map_branch(z, zd, zdd)
        } else if -z > self.lower_mirrored.th {
            let m = self.lower_mirrored.map_branch(-z, -zd, -zdd);
            Mapped { x: -m.x, xd: -m.xd, xdd: -m.xdd }
        } else {
            Mapped { x: z, xd: zd, xdd: zdd }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rho_barrier() -> Barrier {
        Barrier::new(0.8, 0.9, 1.6, 1.1, 1.2, 1.6)
    }

    #[test]
    fn identity_between_thresholds() {
        let b = rho_barrier();
        for &x in &[0.9, 0.95, 1.0, 1.05, 1.1] {
            assert_eq!(b.to_z(x), x);
            assert_eq!(b.from_z(x, 0.3, -0.2), Mapped { x, xd: 0.3, xdd: -0.2 });
        }
    }

    #[test]
    fn inverse_round_trips_and_stays_inside() {
        let b = rho_barrier();
        let mut prev = f64::NEG_INFINITY;
        for i in -4000..=4000 {
            let z = 1.0 + (i as f64) * 0.05 * (1.0 + (i as f64).abs() * 0.01);
            let m = b.from_z(z, 0.0, 0.0);
            assert!(m.x > 0.8 && m.x < 1.2, "z = {z}: x = {} outside (0.8, 1.2)", m.x);
            assert!(m.x >= prev, "h^-1 must be monotone: z = {z}");
            prev = m.x;
            // Away from the bounds (where h is well conditioned), h(x) gives z back.
            if (m.x - 1.2).abs() > 1e-4 && (m.x - 0.8).abs() > 1e-4 {
                let back = b.to_z(m.x);
                assert!(
                    (back - z).abs() <= 1e-9 * z.abs().max(1.0),
                    "z = {z}: h(h^-1(z)) = {back}"
                );
            }
        }
        // Far past the bound in z, x is clamped one ulp inside, never at or past the bound.
        assert!(b.from_z(1e12, 1.0, 1.0).x < 1.2);
        assert!(b.from_z(-1e12, 1.0, 1.0).x > 0.8);
        let deep = b.from_z(1e6, 5.0, 3.0);
        assert_eq!((deep.xd, deep.xdd), (0.0, 0.0));
    }

    #[test]
    fn inverse_is_robust_over_extreme_gains_and_widths() {
        for &k in &[1e-9, 1e-3, 0.05, 1.6, 5.0, 1e3, 1e8] {
            for &(th, max) in &[(1.1, 1.2), (0.0, 1e-6), (-3.0, 40.0), (0.26, 0.2617993877991494)] {
                let side = Side { th, max, k };
                let mut prev = f64::NEG_INFINITY;
                for i in 0..400 {
                    let z = th + (max - th) * (1e-9 * 1.25f64.powi(i) - 1e-9);
                    let m = side.map_branch(z.max(th + f64::MIN_POSITIVE), 1.0, 1.0);
                    assert!(m.x < max && m.x >= th, "k {k}, ({th}, {max}), z {z}: x {}", m.x);
                    assert!(m.x >= prev, "k {k}: not monotone at z {z}");
                    assert!(m.xd.is_finite() && m.xdd.is_finite() && m.xd >= 0.0 && m.xd <= 1.0);
                    prev = m.x;
                }
            }
        }
    }

    #[test]
    fn barrier_is_c2_at_threshold_and_diverges_at_bound() {
        let s = Side { th: 1.1, max: 1.2, k: 1.6 };
        let eps = 1e-5;
        // B, B', B'' vanish at the threshold: B(th + eps) = O(eps^3).
        assert!(s.b(1.1 + eps).abs() < 1.6 * (eps / 0.1).powi(3));
        assert!(s.b(1.2 - 1e-12) < -1.6 * 20.0);
    }

    #[test]
    fn derivatives_match_finite_differences_of_the_map() {
        // x(t) = h^-1(z(t)) with z(t) = z0 + v t + a t^2 / 2: compare x', x'' with central
        // differences of x.
        let b = rho_barrier();
        for &(z0, v, acc) in
            &[(1.13, 0.4, -0.3), (1.5, -0.7, 2.0), (0.85, -0.2, 0.1), (0.5, 0.3, 0.2)]
        {
            let zt = |t: f64| z0 + v * t + 0.5 * acc * t * t;
            let x = |t: f64| b.from_z(zt(t), 0.0, 0.0).x;
            let m = b.from_z(z0, v, acc);
            let h = 1e-4;
            let xd_fd = (x(h) - x(-h)) / (2.0 * h);
            let xdd_fd = (x(h) - 2.0 * x(0.0) + x(-h)) / (h * h);
            assert!((m.xd - xd_fd).abs() < 1e-7, "z0 {z0}: x' {} vs {xd_fd}", m.xd);
            assert!((m.xdd - xdd_fd).abs() < 1e-4, "z0 {z0}: x'' {} vs {xdd_fd}", m.xdd);
        }
    }
}
