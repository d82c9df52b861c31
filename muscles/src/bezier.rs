//! OpenSim's smooth segmented functions: C2-continuous chains of quintic Bézier corners
//! (`SegmentedQuinticBezierToolkit`, `SmoothSegmentedFunction`), linear outside their domain.

use crate::error::{interval, Limit, ParamError};

/// One quintic Bézier segment: six control points in x and in y, and what makes the
/// parameter u of a given x cheap to find (built from the points; a saved segment holds the
/// points only and is rebuilt from them).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(from = "Points", into = "Points")]
pub struct Segment {
    x: [f64; 6],
    y: [f64; 6],
    inverse: Inverse,
}

/// A segment's control points, its saved form.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Points {
    /// The control points' abscissae.
    pub x: [f64; 6],
    /// The control points' ordinates.
    pub y: [f64; 6],
}

impl From<Points> for Segment {
    fn from(p: Points) -> Self {
        Segment::new(p.x, p.y)
    }
}

impl From<Segment> for Points {
    fn from(s: Segment) -> Self {
        Points { x: s.x, y: s.y }
    }
}

/// The control points of a corner from (x0, y0) with slope `dydx0` to (x1, y1) with slope
/// `dydx1`: the two tangent lines meet at a corner point; `curviness` in [0, 1] (already
/// scaled, see [`scale_curviness`]) places the inner control points towards it.
pub fn corner(
    (x0, y0, dydx0): (f64, f64, f64),
    (x1, y1, dydx1): (f64, f64, f64),
    curviness: f64,
) -> Result<Segment, ParamError> {
    let unit = interval(Some(Limit::closed(0.0)), Some(Limit::closed(1.0)));
    ParamError::check("curviness", curviness, unit)?;
    let root_eps = f64::EPSILON.sqrt();
    let xc = if (dydx0 - dydx1).abs() > root_eps {
        (y1 - y0 - x1 * dydx1 + x0 * dydx0) / (dydx0 - dydx1)
    } else {
        (x1 + x0) / 2.0
    };
    let yc = (xc - x1) * dydx1 + y1;
    let a = (xc - x0).powi(2) + (yc - y0).powi(2);
    let b = (xc - x1).powi(2) + (yc - y1).powi(2);
    let c = (x1 - x0).powi(2) + (y1 - y0).powi(2);
    if !(c > a && c > b) {
        return Err(ParamError::NotCShaped { from: (x0, y0), to: (x1, y1) });
    }
    let x0m = x0 + curviness * (xc - x0);
    let y0m = y0 + curviness * (yc - y0);
    let x1m = x1 + curviness * (xc - x1);
    let y1m = y1 + curviness * (yc - y1);
    Ok(Segment::new([x0, x0m, x0m, x1m, x1m, x1], [y0, y0m, y0m, y1m, y1m, y1]))
}

/// OpenSim's mapping of a user curviness in [0, 1] to the corner parameter.
pub fn scale_curviness(c: f64) -> f64 {
    0.1 + 0.8 * c
}

/// The `order`-th derivative (0, 1 or 2) with respect to u of a quintic Bézier polynomial.
fn bezier(u: f64, p: &[f64; 6], order: u8) -> f64 {
    let v = 1.0 - u;
    match order {
        0 => {
            let (u2, v2) = (u * u, v * v);
            v2 * v2 * v * p[0]
                + 5.0 * v2 * v2 * u * p[1]
                + 10.0 * v2 * v * u2 * p[2]
                + 10.0 * v2 * u2 * u * p[3]
                + 5.0 * v * u2 * u2 * p[4]
                + u2 * u2 * u * p[5]
        }
        1 => {
            let d = |k: usize| p[k + 1] - p[k];
            let (u2, v2) = (u * u, v * v);
            5.0 * (v2 * v2 * d(0)
                + 4.0 * v2 * v * u * d(1)
                + 6.0 * v2 * u2 * d(2)
                + 4.0 * v * u2 * u * d(3)
                + u2 * u2 * d(4))
        }
        _ => {
            let dd = |k: usize| p[k + 2] - 2.0 * p[k + 1] + p[k];
            20.0 * (v * v * v * dd(0)
                + 3.0 * v * v * u * dd(1)
                + 3.0 * v * u * u * dd(2)
                + u * u * u * dd(3))
        }
    }
}

/// Cells of a segment's table of x at evenly spaced u (Newton's start and bracket).
const CELLS: usize = 16;

/// What finds u(x) in a segment quickly: x(u) − x₀ in powers of u (Horner's scheme, where the
/// Bernstein form takes three times the operations), tabulated at u = k / [`CELLS`]. The cell
/// that holds x brackets the root (the table is computed by the same polynomial as Newton's
/// residual, so the bracket holds bit for bit) and a cubic Hermite interpolation of u(x)
/// across it starts Newton within about 1e-7, one step from the tolerance.
#[derive(Clone, Debug, PartialEq)]
struct Inverse {
    /// Coefficients of u¹ … u⁵ of x(u) − x₀ (from the forward differences of the points).
    c: [f64; 5],
    /// x(u) − x₀ at u = k / CELLS.
    table: [f64; CELLS + 1],
    /// du/dx there (infinite where dx/du vanishes).
    dudx: [f64; CELLS + 1],
    /// The table increases strictly (every curve OpenSim builds); else the bracket is [0, 1].
    monotone: bool,
}

impl Inverse {
    fn new(p: &[f64; 6]) -> Self {
        let mut d = *p;
        let mut c = [0.0; 5];
        for (k, binomial) in [5.0, 10.0, 10.0, 5.0, 1.0].into_iter().enumerate() {
            for i in 0..5 - k {
                d[i] = d[i + 1] - d[i];
            }
            c[k] = binomial * d[0];
        }
        let mut inv =
            Inverse { c, table: [0.0; CELLS + 1], dudx: [0.0; CELLS + 1], monotone: true };
        for k in 0..=CELLS {
            let u = k as f64 / CELLS as f64;
            (inv.table[k], inv.dudx[k]) = (inv.offset(u), 1.0 / inv.slope(u));
        }
        inv.monotone = inv.table.windows(2).all(|w| w[0] < w[1]);
        inv
    }

    /// x(u) − x₀.
    fn offset(&self, u: f64) -> f64 {
        let c = &self.c;
        u * (c[0] + u * (c[1] + u * (c[2] + u * (c[3] + u * c[4]))))
    }

    /// dx/du.
    fn slope(&self, u: f64) -> f64 {
        let c = &self.c;
        c[0] + u * (2.0 * c[1] + u * (3.0 * c[2] + u * (4.0 * c[3] + u * 5.0 * c[4])))
    }

    /// (lo, hi, u): the bracket of the root of x(u) − x₀ = `xr` and Newton's start in it.
    fn start(&self, xr: f64) -> (f64, f64, f64) {
        let span = self.table[CELLS];
        if !self.monotone {
            return (0.0, 1.0, if span > 0.0 { (xr / span).clamp(0.0, 1.0) } else { 0.5 });
        }
        let k = self.table.partition_point(|&t| t <= xr).clamp(1, CELLS) - 1;
        let du = 1.0 / CELLS as f64;
        let (lo, hi) = (k as f64 * du, (k + 1) as f64 * du);
        let width = self.table[k + 1] - self.table[k];
        let t = ((xr - self.table[k]) / width).clamp(0.0, 1.0);
        // The slopes of u(x) in the cell's units, limited to 3 (monotone, and finite where
        // dx/du vanishes at a segment's end).
        let m = |k: usize| (width * CELLS as f64 * self.dudx[k]).clamp(0.0, 3.0);
        let (t2, t3) = (t * t, t * t * t);
        let cell = (t3 - 2.0 * t2 + t) * m(k) + (3.0 * t2 - 2.0 * t3) + (t3 - t2) * m(k + 1);
        (lo, hi, lo + du * cell.clamp(0.0, 1.0))
    }
}

impl Segment {
    /// The segment with control points `x` and `y`.
    pub fn new(x: [f64; 6], y: [f64; 6]) -> Self {
        Segment { x, y, inverse: Inverse::new(&x) }
    }

    /// The control points' abscissae.
    pub fn x(&self) -> &[f64; 6] {
        &self.x
    }

    /// The control points' ordinates.
    pub fn y(&self) -> &[f64; 6] {
        &self.y
    }

    /// The parameter u in [0, 1] at which the segment's x equals `x` (x(u) increases
    /// monotonically on every curve OpenSim builds): safeguarded Newton in a shrinking bracket,
    /// to the tolerance OpenSim uses (100 machine epsilons on x).
    fn solve_u(&self, x: f64) -> f64 {
        self.solve(x).0
    }

    /// [`Self::solve_u`] and the Newton (or bisection) steps it took.
    fn solve(&self, x: f64) -> (f64, usize) {
        let xr = x - self.x[0];
        let inv = &self.inverse;
        let (mut lo, mut hi, mut u) = inv.start(xr);
        let tol = f64::EPSILON * 100.0;
        let mut steps = 0;
        while steps < 100 {
            let f = inv.offset(u) - xr;
            if f.abs() <= tol {
                break;
            }
            steps += 1;
            if f < 0.0 {
                lo = u;
            } else {
                hi = u;
            }
            let df = inv.slope(u);
            let next = if df > 0.0 { u - f / df } else { f64::NAN };
            u = if next > lo && next < hi { next } else { 0.5 * (lo + hi) };
            if hi - lo <= f64::EPSILON {
                break;
            }
        }
        (u, steps)
    }

    /// y at `x` inside the segment (the first element of [`Segment::eval`], bit for bit).
    fn value(&self, x: f64) -> f64 {
        bezier(self.solve_u(x), &self.y, 0)
    }

    /// y and its first two derivatives with respect to x at `x` inside the segment.
    fn eval(&self, x: f64) -> [f64; 3] {
        let u = self.solve_u(x);
        let (dx, dy) = (bezier(u, &self.x, 1), bezier(u, &self.y, 1));
        let (d2x, d2y) = (bezier(u, &self.x, 2), bezier(u, &self.y, 2));
        let t1 = 1.0 / dx;
        [bezier(u, &self.y, 0), dy * t1, (d2y * t1 - dy / (dx * dx) * d2x) * t1]
    }
}

/// A chain of Bézier segments on [x0, x1], extended linearly with the end slopes outside.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SmoothCurve {
    /// The segments, in increasing x.
    pub segments: Vec<Segment>,
    /// Start of the domain.
    pub x0: f64,
    /// End of the domain.
    pub x1: f64,
    /// The value at `x0`.
    pub y0: f64,
    /// The value at `x1`.
    pub y1: f64,
    /// The slope at `x0`, also that of the linear extension below it.
    pub dydx0: f64,
    /// The slope at `x1`, also that of the linear extension above it.
    pub dydx1: f64,
}

impl SmoothCurve {
    /// A curve through the segments, with the end points and slopes of its domain.
    pub fn new(segments: Vec<Segment>, ends: [(f64, f64, f64); 2]) -> Self {
        let [(x0, y0, dydx0), (x1, y1, dydx1)] = ends;
        SmoothCurve { segments, x0, x1, y0, y1, dydx0, dydx1 }
    }

    /// The curve with x and y exchanged (OpenSim's inverse curves swap the control points).
    pub fn swapped(segments: Vec<Segment>, ends: [(f64, f64, f64); 2]) -> Self {
        let segments = segments.into_iter().map(|s| Segment::new(s.y, s.x)).collect();
        let [(x0, y0, d0), (x1, y1, d1)] = ends;
        SmoothCurve::new(segments, [(y0, x0, 1.0 / d0), (y1, x1, 1.0 / d1)])
    }

    /// Value, first and second derivative at `x` (NaN in, NaN out).
    pub fn eval(&self, x: f64) -> [f64; 3] {
        if x < self.x0 {
            return [self.y0 + self.dydx0 * (x - self.x0), self.dydx0, 0.0];
        }
        if x > self.x1 {
            return [self.y1 + self.dydx1 * (x - self.x1), self.dydx1, 0.0];
        }
        if x.is_nan() {
            return [f64::NAN; 3];
        }
        self.segment(x).eval(x)
    }

    /// The segment that holds `x` (within the domain).
    fn segment(&self, x: f64) -> &Segment {
        let last = self.segments.len() - 1;
        let idx = self.segments.iter().position(|s| x >= s.x[0] && x < s.x[5]).unwrap_or(last);
        &self.segments[idx]
    }

    /// The curve's value at `x`: `eval(x)[0]` bit for bit, without the derivatives.
    pub fn value(&self, x: f64) -> f64 {
        if x < self.x0 {
            return self.y0 + self.dydx0 * (x - self.x0);
        }
        if x > self.x1 {
            return self.y1 + self.dydx1 * (x - self.x1);
        }
        if x.is_nan() {
            return f64::NAN;
        }
        self.segment(x).value(x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::curves::{ActiveForceLength, FiberForceLength, ForceVelocity, TendonForceLength};

    /// u(x) by bisection on the Bernstein form alone (the definition, without the table).
    fn bisect(s: &Segment, x: f64) -> f64 {
        let (mut lo, mut hi) = (0.0_f64, 1.0_f64);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if bezier(mid, &s.x, 0) < x {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    }

    fn curves() -> Vec<SmoothCurve> {
        let fv = ForceVelocity::default();
        vec![
            ActiveForceLength::default().build().unwrap(),
            fv.build().unwrap(),
            ForceVelocity::inverse_defaults().build_inverse().unwrap(),
            FiberForceLength::default().build().unwrap(),
            TendonForceLength::default().build().unwrap(),
        ]
    }

    #[test]
    fn the_parameter_meets_the_tolerance_on_the_bernstein_form_in_one_or_two_steps() {
        let (mut evaluations, mut steps, mut worst) = (0, 0, 0);
        for c in curves() {
            for s in &c.segments {
                for k in 0..=5000 {
                    let x = s.x[0] + (s.x[5] - s.x[0]) * k as f64 / 5000.0;
                    let (u, n) = s.solve(x);
                    let residual = (bezier(u, &s.x, 0) - x).abs();
                    assert!(residual <= 2e-13, "x = {x}: residual {residual:e}");
                    let y = (bezier(u, &s.y, 0), bezier(bisect(s, x), &s.y, 0));
                    assert!((y.0 - y.1).abs() <= 1e-12, "x = {x}: y {} vs {}", y.0, y.1);
                    (evaluations, steps, worst) = (evaluations + 1, steps + n, worst.max(n));
                }
            }
        }
        let mean = steps as f64 / evaluations as f64;
        assert!(mean <= 1.8 && worst <= 3, "Newton steps: mean {mean}, worst {worst}");
    }

    #[test]
    fn a_saved_segment_comes_back_with_its_table() {
        let c = &curves()[0];
        let points: Vec<Points> = c.segments.iter().cloned().map(Points::from).collect();
        let back: Vec<Segment> = points.into_iter().map(Segment::from).collect();
        assert_eq!(back, c.segments);
    }
}
