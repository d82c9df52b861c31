//! One muscle's current path (OpenSim's `GeometryPath::computePath`: the active points, then
//! `applyWrapObjects`), its length, and the generalized forces of a unit tension along it.

use nalgebra::Vector3;

use super::cylinder::{WrapAction, WrapResult};
use super::kinematics::BodyKinematics;
use super::{MusclePath, Muscles, PathWrap, PointKind, WrapObject};

type V3 = Vector3<f64>;

/// A point of the current path.
#[derive(Clone, Copy, Debug)]
struct CurPoint {
    body: Option<usize>,
    ground: V3,
    /// The wrap object of a wrap point (tangent point), else None.
    wrap_object: Option<usize>,
    /// What the point is: a path point, or the first or second tangent point of a PathWrap.
    tag: Tag,
    /// For the second tangent point, the length of the helix before it.
    wrap_length: f64,
    /// A moving point's coordinate and d(location)/dq in the body's tree frame.
    moving: Option<(usize, V3)>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Tag {
    Point(usize),
    Wrap1(usize),
    Wrap2(usize),
}

/// The ground position of each PathWrap's two tangent points as OpenSim's lengths and force
/// directions see it: `Point::getLocationInGround` caches the first value it computes after
/// the coordinates change, and moving a tangent point (`PathWrapPoint::setLocation`) does not
/// clear that cache. With several PathWraps, later rounds of `applyWrapObjects` therefore
/// move the tangent points (which the wrapping itself and the points of application of the
/// forces follow) while lengths, wrap decisions and directions keep their first positions.
type GroundCache = Vec<[Option<V3>; 2]>;

impl CurPoint {
    /// The position `getLocationInGround` returns (see [`GroundCache`]).
    fn cached(&self, cache: &mut GroundCache) -> V3 {
        match self.tag {
            Tag::Point(_) => self.ground,
            Tag::Wrap1(w) => *cache[w][0].get_or_insert(self.ground),
            Tag::Wrap2(w) => *cache[w][1].get_or_insert(self.ground),
        }
    }
}

/// Buffers of one path evaluation, reused from muscle to muscle.
#[derive(Clone, Debug, Default)]
pub(crate) struct PathScratch {
    path: Vec<CurPoint>,
    force: Vec<f64>,
    speed: Vec<f64>,
    /// Wrench of the unit tension on each body it pulls: (body, force, moment about the body's
    /// origin), both in ground.
    wrench: Vec<(usize, V3, V3)>,
    /// The same for segments within one body (lengthening speed only).
    same_body: Vec<(usize, V3, V3)>,
    cache: GroundCache,
    wraps: WrapBuffers,
}

/// What [`apply_wraps`] keeps between its rounds, reused from muscle to muscle (nothing is
/// allocated per evaluation once they have grown to the most PathWraps of a path).
#[derive(Clone, Debug, Default)]
struct WrapBuffers {
    memo: WrapMemo,
    /// The order in which the PathWraps are applied.
    order: Vec<usize>,
    /// The last action of each PathWrap in the current round.
    result: Vec<WrapAction>,
}

/// The wraps of one path evaluation by segment: (wrap object, the bits of the segment's end
/// points in ground) and what the cylinder's `wrap_line` returned. Later rounds of `applyWrapObjects`
/// try many of the same segments again; the cylinder's result is a function of these alone.
type WrapMemo = Vec<(usize, [u64; 6], (WrapAction, Option<WrapResult>))>;

fn memo_key(a: &CurPoint, b: &CurPoint) -> [u64; 6] {
    let (p, q) = (a.ground, b.ground);
    [p.x, p.y, p.z, q.x, q.y, q.z].map(f64::to_bits)
}

/// What [`PathScratch::evaluate`] gives: the length, the generalized forces of a unit tension
/// (OpenSim's `produceForces`: what moment arms are made of) and the generalized forces whose
/// product with the speeds is minus the lengthening speed (`calcSpeedBetween` over the path).
pub(crate) struct PathGeometry<'a> {
    pub length: f64,
    pub force: &'a [f64],
    pub speed: &'a [f64],
}

impl PathScratch {
    pub fn evaluate<'a>(
        &'a mut self,
        set: &Muscles,
        muscle: &MusclePath,
        q: &[f64],
        kin: &BodyKinematics,
    ) -> PathGeometry<'a> {
        self.active_points(set, muscle, q, kin);
        self.cache.clear();
        self.cache.resize(muscle.wraps.len(), [None, None]);
        self.wraps.memo.clear();
        apply_wraps(&mut self.path, set, muscle, kin, &mut self.cache, &mut self.wraps);
        let length = path_length(&self.path, &mut self.cache);
        self.generalized_forces(q.len(), kin);
        PathGeometry { length, force: &self.force, speed: &self.speed }
    }

    /// The active path points, in order.
    fn active_points(
        &mut self,
        set: &Muscles,
        muscle: &MusclePath,
        q: &[f64],
        kin: &BodyKinematics,
    ) {
        self.path.clear();
        for (k, p) in muscle.points.iter().enumerate() {
            if !is_active(&p.kind, q) {
                continue;
            }
            let (local, moving) = point_location(set, &p.kind, q);
            self.path.push(CurPoint {
                body: p.body,
                ground: kin.to_ground(p.body, &local),
                wrap_object: None,
                tag: Tag::Point(k),
                wrap_length: 0.0,
                moving,
            });
        }
    }

    /// Generalized forces of a unit tension pulling each point towards its neighbours on
    /// other bodies (OpenSim's `produceForces`); [`PathGeometry::speed`] adds the segments
    /// within one body, which OpenSim's lengthening speed counts and its forces do not (they
    /// matter for moving points, and for tangent points whose cached positions lag, see
    /// [`GroundCache`]).
    fn generalized_forces(&mut self, nq: usize, kin: &BodyKinematics) {
        self.force.clear();
        self.force.resize(nq, 0.0);
        self.speed.clear();
        self.speed.resize(nq, 0.0);
        self.wrench.clear();
        self.same_body.clear();
        for s in self.path.windows(2) {
            let (a, b) = (&s[0], &s[1]);
            let d = b.cached(&mut self.cache) - a.cached(&mut self.cache);
            let n = d.norm();
            // `normalize` is `unscale(norm)`: the same numbers, one square root fewer.
            let u = if n < SIGNIFICANT_REAL { d * f64::NAN } else { d.unscale(n) };
            let (gen, wrench) = if a.body == b.body {
                (&mut self.speed, &mut self.same_body)
            } else {
                (&mut self.force, &mut self.wrench)
            };
            for (p, f) in [(a, u), (b, -u)] {
                add_wrench(wrench, kin, p.body, p.ground, f);
                if let Some((c, dp)) = p.moving {
                    gen[c] += (rotation(kin, p.body) * dp).dot(&f);
                }
            }
        }
        project(&self.wrench, kin, &mut self.force);
        project(&self.same_body, kin, &mut self.speed);
        for (s, f) in self.speed.iter_mut().zip(&self.force) {
            *s += f;
        }
    }
}

/// Adds the generalized forces of body wrenches (force, moment about the body's origin).
fn project(wrench: &[(usize, V3, V3)], kin: &BodyKinematics, out: &mut [f64]) {
    for &(b, f, m) in wrench {
        for (c, (w, v)) in kin.columns(b) {
            out[c] += w.dot(&m) + v.dot(&f);
        }
    }
}

/// `SimTK::SignificantReal` (ε^(7/8)).
const SIGNIFICANT_REAL: f64 = 1.8189894035458617e-14;

fn rotation(kin: &BodyKinematics, body: Option<usize>) -> nalgebra::Matrix3<f64> {
    body.map_or(nalgebra::Matrix3::identity(), |b| kin.pose[b].rot)
}

/// Adds force `f` at ground point `p` to the wrench on `body` (nothing for the ground).
fn add_wrench(
    wrench: &mut Vec<(usize, V3, V3)>,
    kin: &BodyKinematics,
    body: Option<usize>,
    p: V3,
    f: V3,
) {
    let Some(b) = body else { return };
    let m = (p - kin.pose[b].pos).cross(&f);
    match wrench.iter_mut().find(|w| w.0 == b) {
        Some(w) => {
            w.1 += f;
            w.2 += m;
        }
        None => wrench.push((b, f, m)),
    }
}

fn is_active(kind: &PointKind, q: &[f64]) -> bool {
    match kind {
        PointKind::Conditional { coord, range, .. } => {
            q[*coord] >= range[0] - 1e-5 && q[*coord] <= range[1] + 1e-5
        }
        _ => true,
    }
}

/// A point's location in its body's tree frame and, for a moving point, its coordinate and
/// d(location)/dq. The location reads the coordinate clamped to its range, the derivative
/// the coordinate as it is (both as in OpenSim's MovingPathPoint).
fn point_location(set: &Muscles, kind: &PointKind, q: &[f64]) -> (V3, Option<(usize, V3)>) {
    match kind {
        PointKind::Fixed(at) | PointKind::Conditional { at, .. } => (*at, None),
        PointKind::Moving { frame, functions, coord } => {
            let x = coord.map_or(0.0, |c| q[c].clamp(set.ranges[c][0], set.ranges[c][1]));
            let loc = V3::from_fn(|i, _| functions[i].eval(x)[0]);
            let moving = coord.map(|c| {
                let dp = V3::from_fn(|i, _| functions[i].eval(q[c])[1]);
                (c, frame.rot * dp)
            });
            (frame.apply(&loc), moving)
        }
    }
}

/// OpenSim's `GeometryPath::applyWrapObjects`: each PathWrap in turn wraps the segment of its
/// range that it must wrap or that it lengthens least; with several PathWraps, repeated (at
/// most 8 rounds) until the length changes by less than 0.5 mm.
fn apply_wraps(
    path: &mut Vec<CurPoint>,
    set: &Muscles,
    muscle: &MusclePath,
    kin: &BodyKinematics,
    cache: &mut GroundCache,
    bufs: &mut WrapBuffers,
) {
    let n = muscle.wraps.len();
    if n == 0 {
        return;
    }
    let WrapBuffers { memo, order, result } = bufs;
    order.clear();
    order.extend(0..n);
    result.clear();
    result.resize(n, WrapAction::NoWrap);
    let max_rounds = if n < 2 { 1 } else { 8 };
    let mut last_length = f64::INFINITY;
    for round in 0..max_rounds {
        for i in 0..n {
            let w = order[i];
            remove_wrap_points(path, w);
            match wrap_one(path, set, muscle, w, kin, cache, memo) {
                Some(action) => result[i] = action,
                None => return, // no active point in its range: OpenSim stops wrapping
            }
        }
        let length = path_length(path, cache);
        if (length - last_length).abs() < 0.0005 {
            break;
        }
        last_length = length;
        if round == 0
            && n > 1
            && result[0] == WrapAction::NoWrap
            && result[1] == WrapAction::InsideRadius
        {
            order.swap(0, 1);
            remove_wrap_points(path, 0);
        }
    }
}

fn remove_wrap_points(path: &mut Vec<CurPoint>, w: usize) {
    if let Some(j) = path.iter().position(|p| p.tag == Tag::Wrap1(w)) {
        path.drain(j..j + 2);
    }
}

/// One PathWrap `w` over the current path; returns the last wrap action tried (None when
/// its range has no active point).
fn wrap_one(
    path: &mut Vec<CurPoint>,
    set: &Muscles,
    muscle: &MusclePath,
    w: usize,
    kin: &BodyKinematics,
    cache: &mut GroundCache,
    memo: &mut WrapMemo,
) -> Option<WrapAction> {
    let pw: &PathWrap = &muscle.wraps[w];
    let wo = &set.wraps[pw.object];
    if !wo.active {
        return Some(WrapAction::NoWrap);
    }
    let (action, best) = best_wrap(path, set, muscle, pw, kin, cache, memo)?;
    if let Some((at, wr)) = best {
        insert_wrap_points(path, wo, pw, w, kin, at, &wr);
    }
    Some(action)
}

/// Tries the PathWrap `pw` on each segment of the current path in its range (a segment already
/// on one wrap object aside); returns the last action tried and where to insert the wrap points
/// (the first mandatory wrap, else the wrap that lengthens the path least), or None when the
/// range has no active point.
fn best_wrap(
    path: &[CurPoint],
    set: &Muscles,
    muscle: &MusclePath,
    pw: &PathWrap,
    kin: &BodyKinematics,
    cache: &mut GroundCache,
    memo: &mut WrapMemo,
) -> Option<(WrapAction, Option<(usize, WrapResult)>)> {
    let wo = &set.wraps[pw.object];
    let (start, end) = wrap_range(path, muscle, pw)?;
    let single = muscle.wraps.len() == 1;
    let to_cylinder = cylinder_frame(wo, kin).inverse();
    let mut action = WrapAction::NoWrap;
    let mut best: Option<(usize, WrapResult)> = None;
    let mut min_change = f64::INFINITY;
    for pt1 in start..end {
        let (a, b) = (&path[pt1], &path[pt1 + 1]);
        if a.wrap_object.is_some() && a.wrap_object == b.wrap_object {
            continue;
        }
        let key = memo_key(a, b);
        let known = memo.iter().find(|m| m.0 == pw.object && m.1 == key).map(|m| m.2);
        let (act, wr) = known.unwrap_or_else(|| {
            let result = wo.cylinder.wrap_line(
                to_cylinder.apply(&a.ground),
                to_cylinder.apply(&b.ground),
                single,
            );
            memo.push((pw.object, key, result));
            result
        });
        action = act;
        let Some(wr) = wr else { continue };
        if act == WrapAction::Mandatory {
            best = Some((pt1 + 1, wr));
            break;
        }
        if act == WrapAction::Wrapped {
            let change = length_change(wo, a, b, &wr, kin, cache);
            if change < min_change {
                best = Some((pt1 + 1, wr));
                min_change = change;
            }
        }
    }
    Some((action, best))
}

/// Inserts the wrap's tangent points on object `wo` (of PathWrap `w`) into the path at `at`.
fn insert_wrap_points(
    path: &mut Vec<CurPoint>,
    wo: &WrapObject,
    pw: &PathWrap,
    w: usize,
    kin: &BodyKinematics,
    at: usize,
    wr: &WrapResult,
) {
    let body = wo.body;
    let point = |r: V3, tag: Tag, wrap_length: f64| {
        let local = wo.pose.apply(&r);
        CurPoint {
            body,
            ground: kin.to_ground(body, &local),
            wrap_object: Some(pw.object),
            tag,
            wrap_length,
            moving: None,
        }
    };
    path.insert(at, point(wr.r1, Tag::Wrap1(w), 0.0));
    path.insert(at + 1, point(wr.r2, Tag::Wrap2(w), wr.length));
}

/// The positions in the current path of the first and last active path points of the
/// PathWrap's range.
fn wrap_range(path: &[CurPoint], muscle: &MusclePath, pw: &PathWrap) -> Option<(usize, usize)> {
    let np = muscle.points.len() as i32;
    let first = if pw.range[0] < 1 { 0 } else { pw.range[0] - 1 };
    let last = if pw.range[1] < 1 { np - 1 } else { pw.range[1] - 1 };
    let in_path = |k: i32| path.iter().position(|p| p.tag == Tag::Point(k as usize));
    // A point is in the current path exactly when it is active.
    let start = (first..=last).find_map(in_path)?;
    let end = (first..=last).rev().find_map(in_path)?;
    Some((start, end))
}

/// The wrap object's cylinder frame in ground (segments are wrapped in that frame, the
/// tangent points come back in it).
fn cylinder_frame(wo: &WrapObject, kin: &BodyKinematics) -> multibody::Pose {
    match wo.body {
        Some(body) => kin.pose[body].compose(&wo.pose),
        None => wo.pose,
    }
}

/// How much a wrap lengthens segment a–b (OpenSim's `calcPathLengthChange`).
fn length_change(
    wo: &WrapObject,
    a: &CurPoint,
    b: &CurPoint,
    wr: &WrapResult,
    kin: &BodyKinematics,
    cache: &mut GroundCache,
) -> f64 {
    let g = |r: &V3| kin.to_ground(wo.body, &wo.pose.apply(r));
    let (a, b) = (a.cached(cache), b.cached(cache));
    let straight = (a - b).norm();
    let wrapped = (a - g(&wr.r1)).norm() + wr.length + (b - g(&wr.r2)).norm();
    wrapped - straight
}

/// The length of the current path: straight segments, and the helix between the two tangent
/// points of a wrap.
fn path_length(path: &[CurPoint], cache: &mut GroundCache) -> f64 {
    let Some(first) = path.first() else { return 0.0 };
    let mut length = 0.0;
    let mut p1 = first.cached(cache);
    for s in path.windows(2) {
        // Every point's position is asked for, as OpenSim does (which fills the cache).
        let p2 = s[1].cached(cache);
        if s[0].wrap_object.is_some() && s[0].wrap_object == s[1].wrap_object {
            length += s[1].wrap_length;
        } else {
            length += (p1 - p2).norm();
        }
        p1 = p2;
    }
    length
}
