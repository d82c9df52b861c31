//! A path segment over a `WrapCylinder`, as OpenSim 4.6 computes it.
//!
//! OpenSim's cylinder wrap is not a geodesic solver: it picks tangent points from the four
//! candidates of the two end points, slides them along the cylinder to the plane through the
//! end points and an "apex" on the surface, and joins them by a helix. With more than one wrap
//! on a path it then nudges the tangent points until each straight part meets the helix within
//! 0.1°. The PathWrap `method` (hybrid, midpoint, axial) is not read by cylinders. Everything
//! here follows that algorithm step for step (including its choices of which points and lines
//! to intersect), so that lengths and the branches taken agree with OpenSim's; the vector
//! helpers at the end reproduce the arithmetic of OpenSim's `WrapMath`.

// Several tests are written `!(a > b)` on purpose: a NaN takes the branch it takes in OpenSim.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use nalgebra::{Matrix3, Vector3};

type V3 = Vector3<f64>;

/// What a wrap attempt found (OpenSim's `WrapObject::WrapAction`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum WrapAction {
    NoWrap,
    InsideRadius,
    Wrapped,
    Mandatory,
}

/// The tangent points (in the cylinder's frame) and the length of the helix between them.
#[derive(Clone, Copy, Debug)]
pub(crate) struct WrapResult {
    pub r1: V3,
    pub r2: V3,
    pub length: f64,
}

/// A wrap cylinder: axis z through the origin of its frame, radius, length (the wrap is
/// refused when both tangent points lie beyond its ends) and quadrant.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub(crate) struct Cylinder {
    pub radius: f64,
    pub length: f64,
    /// The constrained axis (0, 1, 2) and side (±1), or None for quadrant `all`.
    pub quadrant: Option<(usize, i32)>,
}

/// OpenSim's `WrapMath` line tolerance.
const LINE_EPSILON: f64 = 1e-5;
/// OpenSim's `ROUNDOFF_ERROR`.
const ROUNDOFF_ERROR: f64 = 2e-13;
/// Tangency tolerance of the helix adjustment (OpenSim: 0.1 degree).
const TANGENCY_THRESHOLD: f64 = 0.1 * std::f64::consts::PI / 180.0;
/// Most adjustment rounds of the tangent points.
const MAX_ITERATIONS: usize = 100;
/// Length of one sampled piece of the helix (m); the adjustment looks at the second sample.
const WRAP_SEGMENT: f64 = 0.002;

const P0: V3 = V3::new(0.0, 0.0, -1.0);
const DN: V3 = V3::new(0.0, 0.0, 1.0);

/// OpenSim's `DSIGN`: +1 for x ≥ 0, else −1 (NaN gives −1).
fn dsign(x: f64) -> i32 {
    if x >= 0.0 {
        1
    } else {
        -1
    }
}

impl Cylinder {
    /// Wraps the segment p1–p2 (both in the cylinder's frame). `single` is OpenSim's
    /// `singleWrap` (the path has one PathWrap): then the helix is not adjusted.
    pub(crate) fn wrap_line(
        &self,
        p1: V3,
        p2: V3,
        single: bool,
    ) -> (WrapAction, Option<WrapResult>) {
        let r = self.radius;
        let r2 = r * r;
        if dist2_from_axis(p1) < r2 || dist2_from_axis(p2) < r2 {
            return (WrapAction::InsideRadius, None);
        }
        let half = 0.5 * self.length;
        let nan = V3::repeat(f64::NAN);
        let (near12, t12, near00) =
            match intersect_lines(p1, p2, V3::new(0.0, 0.0, -half), V3::new(0.0, 0.0, half)) {
                Some((a, s, b, _)) => (a, s, b),
                None => (nan, f64::NAN, nan),
            };
        let crosses = (near12 - near00).norm_squared() < r2 && t12 > 0.0 && t12 < 1.0;
        let mut code = WrapAction::Wrapped;
        if self.quadrant.is_none() {
            if !crosses {
                return (WrapAction::NoWrap, None);
            }
            code = WrapAction::Mandatory;
        }
        let (p11, _) = closest_point_on_line(p1, P0, DN);
        let (p22, _) = closest_point_on_line(p2, P0, DN);
        let (r1a, r1b, p11_dist) = tangent_candidates(p1, p11, r);
        let (r2a, r2b, p22_dist) = tangent_candidates(p2, p22, r);
        let cand = Candidates { r1a, r1b, r2a, r2b, p11, p22 };
        let (mut t1, mut t2, far_side, long_wrap) = match self.quadrant {
            Some((axis, sign)) => {
                if dsign(p1[axis]) == sign || dsign(p2[axis]) == sign {
                    if crosses {
                        code = WrapAction::Mandatory;
                    } else if !(dsign(p1[axis]) != dsign(p2[axis]) && dsign(near12[axis]) != sign) {
                        return (WrapAction::NoWrap, None);
                    }
                }
                let (t1, t2, far) = cand.constrained(axis, sign);
                (t1, t2, far, is_long_wrap(p1, p2, t1, t2, p11, p22))
            }
            None => {
                let (t1, t2) = cand.unconstrained();
                (t1, t2, false, false)
            }
        };
        let apex = apex(p1, p2, p11_dist, p22_dist, r, far_side);
        slide_to_plane(p1, p2, apex, p11, p22, &mut t1, &mut t2);
        if (t1.z < -half || t1.z > half) && (t2.z < -half || t2.z > half) {
            return (WrapAction::NoWrap, None);
        }
        let length = spiral(p1, p2, &mut t1, &mut t2, r, long_wrap, single);
        (code, Some(WrapResult { r1: t1, r2: t2, length }))
    }
}

/// The two tangent-point candidates of end point p (p_axis its foot on the axis) and the
/// distance of p from the axis.
fn tangent_candidates(p: V3, p_axis: V3, r: f64) -> (V3, V3, f64) {
    let (vv, dist) = normalize_or_zero(p - p_axis);
    let sin_theta = r / dist;
    let d = r * sin_theta;
    let pp = p_axis + vv * d;
    let d2 = (r * r - d * d).sqrt();
    let uu = DN.cross(&vv);
    (pp + uu * d2, pp - uu * d2, dist)
}

/// The four candidates r1a, r1b (first end) and r2a, r2b (second end), with the ends' feet.
struct Candidates {
    r1a: V3,
    r1b: V3,
    r2a: V3,
    r2b: V3,
    p11: V3,
    p22: V3,
}

impl Candidates {
    /// The pair nearest to parallel (quadrant `all`).
    fn unconstrained(&self) -> (V3, V3) {
        let n = |v: V3| normalize_or_zero(v).0;
        let (a1, b1) = (n(self.r1a - self.p11), n(self.r1b - self.p11));
        let (a2, b2) = (n(self.r2a - self.p22), n(self.r2b - self.p22));
        let (d1, d2, d3, d4) = (a1.dot(&a2), a1.dot(&b2), b1.dot(&a2), b1.dot(&b2));
        if d1 > d2 && d1 > d3 && d1 > d4 {
            (self.r1a, self.r2a)
        } else if d2 > d3 && d2 > d4 {
            (self.r1a, self.r2b)
        } else if d3 > d4 {
            (self.r1b, self.r2a)
        } else {
            (self.r1b, self.r2b)
        }
    }

    /// The pair on the active side of a constrained quadrant, and whether the wrap goes
    /// around the far side.
    fn constrained(&self, axis: usize, sign: i32) -> (V3, V3, bool) {
        let angle = |a: V3, b: V3| (a.dot(&b) / (a.norm() * b.norm())).acos();
        let alpha = angle(self.r1a - self.p11, self.r2b - self.p22);
        let beta = angle(self.r1b - self.p11, self.r2a - self.p22);
        let on = |v: &V3| dsign(v[axis]) == sign;
        let ab = (self.r1a, self.r2b, alpha > beta); // r1a–r2b: far side when alpha > beta
        let ba = (self.r1b, self.r2a, !(alpha > beta)); // r1b–r2a: far side otherwise
        match (on(&self.r1a), on(&self.r1b)) {
            (true, true) => {
                if on(&self.r2a) {
                    ba
                } else {
                    ab
                }
            }
            (true, false) => ab,
            (false, true) => ba,
            (false, false) => {
                if on(&self.r2a) {
                    ba
                } else if on(&self.r2b) {
                    ab
                } else if alpha > beta {
                    (self.r1a, self.r2b, true)
                } else {
                    (self.r1b, self.r2a, true)
                }
            }
        }
    }
}

/// Whether the tangent points make a wrap of more than half the cylinder.
fn is_long_wrap(p1: V3, p2: V3, t1: V3, t2: V3, p11: V3, p22: V3) -> bool {
    let sum_musc = (t1 - p1) + (t2 - p2);
    let sum_r = (t1 - p11) + (t2 - p22);
    sum_r.dot(&sum_musc) < 0.0
}

/// The apex: the point of the surface, in the plane through the axis and the segment's
/// weighted midpoint, on the near (or far) side.
fn apex(p1: V3, p2: V3, p11_dist: f64, p22_dist: f64, r: f64, far_side: bool) -> V3 {
    let t = p11_dist / (p11_dist + p22_dist);
    let mpt = p1 + (p2 - p1) * t;
    let (axispt, _) = closest_point_on_line(mpt, P0, DN);
    let l1 = normalize_or_zero(p1 - axispt).0;
    let l2 = normalize_or_zero(p2 - axispt).0;
    let normal = normalize_or_zero(unit(l1.cross(&l2))).0;
    let vert1 = normalize_or_zero(DN.cross(&normal)).0;
    let vert2 = normalize_or_zero(normal.cross(&DN)).0;
    let apex1 = axispt + vert1 * r;
    let apex2 = axispt + vert2 * r;
    let nearer_is_1 = (mpt - apex1).norm_squared() < (mpt - apex2).norm_squared();
    if nearer_is_1 != far_side {
        apex1
    } else {
        apex2
    }
}

/// Slides the tangent points along the cylinder to the plane through p1, p2 and the apex,
/// where that keeps them between the ends' feet on the axis (OpenSim's test, as written).
fn slide_to_plane(p1: V3, p2: V3, apex: V3, p11: V3, p22: V3, t1: &mut V3, t2: &mut V3) {
    let uu = normalize_or_zero(p1 - apex).0;
    let vv = normalize_or_zero(p2 - apex).0;
    let normal = unit(uu.cross(&vv));
    let d = -p1.x * normal.x - p1.y * normal.y - p1.z * normal.z;
    let r1p = intersect_segment_plane(*t1 - DN * 10.0, *t1 + DN * 10.0, normal, d);
    let r2p = intersect_segment_plane(*t2 - DN * 10.0, *t2 + DN * 10.0, normal, d);
    if let Some(r1p) = r1p {
        // OpenSim passes the foot p22 as the line's direction here.
        let (foot, _) = closest_point_on_line(r1p, p11, p22);
        if (foot - p22).norm_squared() < (p11 - p22).norm_squared() {
            *t1 = r1p;
        }
    }
    if let Some(r2p) = r2p {
        let (foot, _) = closest_point_on_line(r2p, p22, p11);
        if (foot - p11).norm_squared() < (p22 - p11).norm_squared() {
            *t2 = r2p;
        }
    }
}

/// The helix from t1 to t2 and its length; unless `single`, first adjusts the tangent points
/// until the straight parts meet the helix within [`TANGENCY_THRESHOLD`].
fn spiral(p1: V3, p2: V3, t1: &mut V3, t2: &mut V3, r: f64, far: bool, single: bool) -> f64 {
    let sense = if far { -1.0 } else { 1.0 };
    let mut iterations = 0;
    loop {
        let (a1, _) = closest_point_on_line(*t1, P0, DN);
        let (a2, _) = closest_point_on_line(*t2, P0, DN);
        let axial = (a2 - a1).dot(&DN);
        let (uu, vv) = (*t1 - a1, *t2 - a2);
        let mut theta = uu.cross(&vv).dot(&DN).atan2(uu.dot(&vv));
        if far {
            theta = 2.0 * std::f64::consts::PI - theta;
        }
        let x = r * theta;
        let length = (x * x + axial * axial).sqrt();
        // OpenSim samples the helix every WRAP_SEGMENT and adjusts at the second sample.
        let n = ((length / WRAP_SEGMENT) as i32).max(1);
        if single || n < 2 || iterations >= MAX_ITERATIONS {
            return length;
        }
        let at = |start: &V3, t: f64| {
            let (s, c) = (sense * t * theta).sin_cos();
            Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0) * start + DN * (t * axial)
        };
        let t = 1.0 / n as f64;
        let w1 = at(t1, t);
        let adjusted1 = adjust_tangent_point(p1, t1, w1);
        // The second sample is taken from the (possibly moved) first tangent point.
        let w2 = at(t1, 1.0 - t);
        let adjusted2 = adjust_tangent_point(p2, t2, w2);
        if !(adjusted1 || adjusted2) {
            return length;
        }
        iterations += 1;
    }
}

/// Moves tangent point `r` when the line from `p` to it is not tangent to the helix towards
/// sample `w` within the threshold; returns whether it moved.
fn adjust_tangent_point(p: V3, r: &mut V3, w: V3) -> bool {
    let (pr, pr_mag) = normalize_or_zero(*r - p);
    let (rw, rw_mag) = normalize_or_zero(w - *r);
    if is_tangent(pr.dot(&DN), rw.dot(&DN)) {
        return false;
    }
    // `closest_point_on_line(p, r, DN)` and `(w, r, DN)`, whose normalizations of p − r =
    // −(r − p) and of w − r are the ones above (negation is exact; a zero vector stays +0).
    let rp = if pr_mag >= f64::EPSILON { -pr } else { V3::zeros() };
    let pa = *r + DN * (rp.dot(&DN) * pr_mag);
    let wa = *r + DN * (rw.dot(&DN) * rw_mag);
    let target = nearest_on_second_line(p, w, pa, wa).unwrap_or(V3::repeat(f64::NAN));
    *r += (target - *r) * 1.5;
    true
}

/// Whether the angles to the axis of directions with cosines `cos_alpha` and `cos_omega` are
/// within [`TANGENCY_THRESHOLD`] (OpenSim: `!(|acos α − acos ω| > threshold)`), deciding
/// without the arc cosines where bounds on them settle it: |acos x − acos y| lies between
/// |x − y| and |x − y| / √(1 − m²), m = max(|x|, |y|) (the mean value theorem). The margins
/// cover the rounding of the arc cosines (1e-12 absolute) and of the bound (1 − m² ≥ 1e-3
/// keeps its relative error near 1e-13), so the answer is the arc cosines' own.
fn is_tangent(cos_alpha: f64, cos_omega: f64) -> bool {
    let m = cos_alpha.abs().max(cos_omega.abs());
    // m ≤ 1 is false for a NaN: then only the arc cosines decide.
    if m <= 1.0 {
        let diff = (cos_alpha - cos_omega).abs();
        if diff > TANGENCY_THRESHOLD + 1e-12 {
            return false;
        }
        let room = 1.0 - m * m;
        if room >= 1e-3 && diff / room.sqrt() < TANGENCY_THRESHOLD * (1.0 - 1e-9) {
            return true;
        }
    }
    !((cos_alpha.acos() - cos_omega.acos()).abs() > TANGENCY_THRESHOLD)
}

/// `v` normalized, and its norm (`WrapMath::NormalizeOrZero`: zero below machine epsilon).
pub(crate) fn normalize_or_zero(v: V3) -> (V3, f64) {
    let mag = v.norm();
    if mag >= f64::EPSILON {
        (v * (1.0 / mag), mag)
    } else {
        (V3::zeros(), mag)
    }
}

/// `SimTK::UnitVec3(v)`: v divided by its norm (NaN for a zero vector).
fn unit(v: V3) -> V3 {
    v / v.norm()
}

/// Squared distance of `p` from the cylinder's axis (OpenSim's distance from the line through
/// `P0` along `DN`, whose unit vector is `DN` itself: dividing by its norm 1 changes no bit).
fn dist2_from_axis(p: V3) -> f64 {
    let d = P0 - p;
    (d - DN * d.dot(&DN)).norm_squared()
}

/// The point of the line through `at` along `dir` nearest to `p`, and its parameter along
/// `dir` (`WrapMath::GetClosestPointOnLineToPoint`).
fn closest_point_on_line(p: V3, at: V3, dir: V3) -> (V3, f64) {
    let (v1, mag) = normalize_or_zero(p - at);
    // The axis is already a unit vector: normalizing it would return it unchanged.
    let (v2, mag2) = if dir == DN { (DN, 1.0) } else { normalize_or_zero(dir) };
    let t = v1.dot(&v2) * mag;
    (at + v2 * t, t / mag2)
}

/// The mutually nearest points of lines p1–p2 and p3–p4 and their parameters (fractions of
/// p1→p2 and p3→p4), or None for parallel lines (`WrapMath::IntersectLines`).
fn intersect_lines(p1: V3, p2: V3, p3: V3, p4: V3) -> Option<(V3, f64, V3, f64)> {
    let l = LinePair::new(p1, p2, p3, p4)?;
    let t = det(p3 - p1, l.vec1, l.cross) / l.denom;
    let s = det(p3 - p1, l.vec2, l.cross) / l.denom;
    Some((p1 + l.vec1 * s, s / l.mag1, p3 + l.vec2 * t, t / l.mag2))
}

/// The point of line p3–p4 nearest to line p1–p2: the third result of [`intersect_lines`],
/// bit for bit, without computing the others.
fn nearest_on_second_line(p1: V3, p2: V3, p3: V3, p4: V3) -> Option<V3> {
    let l = LinePair::new(p1, p2, p3, p4)?;
    let t = det(p3 - p1, l.vec1, l.cross) / l.denom;
    Some(p3 + l.vec2 * t)
}

/// The determinant of the matrix with rows a, b, c, expanded along a as SimTK's det().
fn det(a: V3, b: V3, c: V3) -> f64 {
    a.dot(&b.cross(&c))
}

/// What `WrapMath::IntersectLines` computes of two lines before their nearest points: unit
/// directions, lengths, their cross product and its squared norm (None: parallel lines).
struct LinePair {
    vec1: V3,
    mag1: f64,
    vec2: V3,
    mag2: f64,
    cross: V3,
    denom: f64,
}

impl LinePair {
    fn new(p1: V3, p2: V3, p3: V3, p4: V3) -> Option<LinePair> {
        let (vec1, mag1) = normalize_or_zero(p2 - p1);
        let (vec2, mag2) = normalize_or_zero(p4 - p3);
        let cross = vec1.cross(&vec2);
        let denom = cross.norm_squared();
        if denom.abs() <= ROUNDOFF_ERROR {
            return None;
        }
        Some(LinePair { vec1, mag1, vec2, mag2, cross, denom })
    }
}

/// Where segment a–b meets the plane n·x + d = 0, within [`LINE_EPSILON`] of its ends.
fn intersect_segment_plane(a: V3, b: V3, n: V3, d: f64) -> Option<V3> {
    let v = b - a;
    let dot = v.dot(&n);
    if dot.abs() < LINE_EPSILON {
        return None;
    }
    let t = (-d - n.x * a.x - n.y * a.y - n.z * a.z) / dot;
    // Written as OpenSim's test, so that a NaN parameter passes as there.
    #[allow(clippy::manual_range_contains)]
    if t < -LINE_EPSILON || t > 1.0 + LINE_EPSILON {
        return None;
    }
    Some(a + v * t)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The tangency test as OpenSim writes it, with both arc cosines.
    fn by_arc_cosines(a: f64, b: f64) -> bool {
        !((a.acos() - b.acos()).abs() > TANGENCY_THRESHOLD)
    }

    #[test]
    fn the_tangency_shortcuts_answer_as_the_arc_cosines() {
        // Cosines across [−1, 1] (and just outside it, and NaN), each against partners at
        // differences around the threshold and around its bound √(1 − m²) · threshold, where
        // the shortcuts hand over to the arc cosines.
        let mut cosines: Vec<f64> = (-1000..=1000).map(|k| k as f64 / 1000.0).collect();
        cosines.extend([1.0 - 1e-4, -1.0 + 1e-4, 0.9995, -0.9995, 1.0 + 1e-12, f64::NAN]);
        let mut differences = vec![0.0, 1e-9, 1e-6, 1e-4];
        for s in [0.5, 0.9, 0.99, 0.999, 0.999999, 1.0, 1.000001, 1.001, 1.1, 2.0] {
            differences.push(s * TANGENCY_THRESHOLD);
            for m in [0.0, 0.3, 0.7, 0.9, 0.99, 0.9995] {
                differences.push(s * TANGENCY_THRESHOLD * (1.0f64 - m * m).sqrt());
            }
        }
        let (mut checked, mut tangent) = (0, 0);
        for &a in &cosines {
            for &d in &differences {
                for b in [a + d, a - d] {
                    assert_eq!(is_tangent(a, b), by_arc_cosines(a, b), "cosines {a:e}, {b:e}");
                    checked += 1;
                    tangent += usize::from(by_arc_cosines(a, b));
                }
            }
        }
        // Both answers occur often: the comparison is not one-sided.
        assert!(tangent > checked / 10 && tangent < checked * 9 / 10, "{tangent} of {checked}");
    }
}
