//! Joint-space dynamics of the planar tree, shared by both engines and by the controllers:
//! link poses ([`Kin`]), point Jacobians, mass matrix, gravity and velocity-product terms.
//!
//! Generalized coordinates of the model's own bookkeeping: index 0 is the pelvis slider
//! (unused with a fixed pelvis), 1..=6 the joints in [`crate::params::JOINTS`] order.

use nalgebra::{SMatrix, SVector};
use serde::{Deserialize, Serialize};

use crate::params::{Params, Segment, LINKS};

/// Generalized coordinates: the pelvis slider, then the six joints.
pub const NDOF: usize = 7;
/// A joint-space matrix (slider first).
pub type Mat = SMatrix<f64, NDOF, NDOF>;
/// A joint-space vector (slider first).
pub type Vec7 = SVector<f64, NDOF>;

/// Parent and child link (index into [`LINKS`]) of each joint.
pub const JOINT_PARENT: [usize; 6] = [0, 1, 2, 0, 4, 5];
/// The child link of each joint (index into [`LINKS`]).
pub const JOINT_CHILD: [usize; 6] = [1, 2, 3, 4, 5, 6];
/// Each joint's rotation axis is `AXIS_SIGN[j]` times the world lateral axis +z: with x
/// anterior and y up, a positive rotation about +z swings a limb forward (hip flexion) or
/// lifts the toes (dorsiflexion); knee flexion swings the shank backwards, about −z.
pub const AXIS_SIGN: [f64; 6] = [1.0, -1.0, 1.0, 1.0, -1.0, 1.0];
/// Ancestor joints of each link (index into LINKS), root first.
pub const ANCESTORS: [&[usize]; 7] = [&[], &[0], &[0, 1], &[0, 1, 2], &[3], &[3, 4], &[3, 4, 5]];

/// Mass properties the dynamics use: own plus attached per link, own alone (gravity
/// compensation), actuator armature and viscous friction.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Inertia {
    /// Own plus attached mass properties per link, in [`LINKS`] order.
    pub segments: [Segment; 7],
    /// The exoskeleton's own mass properties per link.
    pub own: [Segment; 7],
    /// Gravity (m/s², along −y).
    pub gravity: f64,
    /// Reflected actuator rotor inertia per joint (kg·m²).
    pub armature: [f64; 6],
    /// Viscous joint friction per joint (N·m·s/rad).
    pub viscous: [f64; 6],
}

impl Inertia {
    /// Own plus attached mass of every link.
    pub fn total_mass(&self) -> f64 {
        self.segments.iter().map(|s| s.mass).sum()
    }

    /// The links' own and attached mass properties, armature and friction of `p`.
    pub fn new(p: &Params) -> Inertia {
        Inertia {
            segments: std::array::from_fn(|l| p.total(l)),
            own: std::array::from_fn(|l| p.own(l)),
            gravity: p.gravity,
            armature: p.armature,
            viscous: p.viscous,
        }
    }
}

/// Sagittal poses of the links: each frame's origin (its proximal joint; the pelvis frame
/// midway between the hip axes) and its rotation as (cos, sin) about +z.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Kin {
    /// Each link frame's origin (m; x anterior, y up).
    pub origin: [[f64; 2]; LINKS.len()],
    /// Each link frame's rotation about +z as (cos, sin).
    pub rot: [[f64; 2]; LINKS.len()],
}

impl Kin {
    /// The poses of the planar tree at joint angles `q` with the hip axis at height `y`.
    #[inline(always)]
    pub fn planar(p: &Params, q: &[f64; 6], y: f64) -> Kin {
        let mut origin = [[0.0, y]; 7];
        let mut rot = [[1.0, 0.0]; 7];
        for side in 0..2 {
            let base = 1 + 3 * side;
            let mut angle = 0.0;
            for k in 0..3 {
                angle += AXIS_SIGN[3 * side + k] * q[3 * side + k];
                let (s, c) = angle.sin_cos();
                rot[base + k] = [c, s];
                if k > 0 {
                    let len = if k == 1 { p.thigh_length } else { p.shank_length };
                    let o = origin[base + k - 1];
                    let [cp, sp] = rot[base + k - 1];
                    origin[base + k] = [o[0] + len * sp, o[1] - len * cp];
                }
            }
        }
        Kin { origin, rot }
    }

    /// World position of a point given in a link's frame.
    #[inline(always)]
    pub fn point(&self, link: usize, local: [f64; 2]) -> [f64; 2] {
        let [c, s] = self.rot[link];
        let o = self.origin[link];
        [o[0] + c * local[0] - s * local[1], o[1] + s * local[0] + c * local[1]]
    }

    /// Columns of the linear (x, y) and angular Jacobians of a world point `p` fixed to `link`.
    pub fn jacobian(&self, link: usize, p: [f64; 2]) -> ([f64; NDOF], [f64; NDOF], [f64; NDOF]) {
        self.jacobian_over(ANCESTORS[link], p)
    }

    /// [`Kin::jacobian`] for the link whose ancestor joints are `anc` (a fixed-size list in
    /// [`terms`], so that the loop has a known length).
    #[inline(always)]
    fn jacobian_over(&self, anc: &[usize], p: [f64; 2]) -> ([f64; NDOF], [f64; NDOF], [f64; NDOF]) {
        let mut jx = [0.0; NDOF];
        let mut jy = [0.0; NDOF];
        let mut jw = [0.0; NDOF];
        jy[0] = 1.0;
        for &j in anc {
            let o = self.origin[JOINT_CHILD[j]];
            let sg = AXIS_SIGN[j];
            jx[1 + j] = -sg * (p[1] - o[1]);
            jy[1 + j] = sg * (p[0] - o[0]);
            jw[1 + j] = sg;
        }
        (jx, jy, jw)
    }
}

/// Joint-space dynamics terms of the planar tree in the 7-coordinate layout.
pub struct Terms {
    /// Mass matrix, armature included.
    pub mass: Mat,
    /// Generalized gravity force of all masses (own and attached).
    pub gravity: Vec7,
    /// Generalized gravity force of the exoskeleton's own links only.
    pub gravity_own: Vec7,
    /// Velocity-product generalized forces −C(q, q̇) q̇ (planar: centripetal terms only).
    pub velocity: Vec7,
}

/// Link `L`'s ancestor joints ([`ANCESTORS`]) as an array of their count `N` (checked when
/// the constants below are evaluated, at compile time).
const fn ancestors<const N: usize>(link: usize) -> [usize; N] {
    assert!(ANCESTORS[link].len() == N);
    let mut a = [0; N];
    let mut i = 0;
    while i < N {
        a[i] = ANCESTORS[link][i];
        i += 1;
    }
    a
}

const ANC0: [usize; 0] = ancestors(0);
const ANC1: [usize; 1] = ancestors(1);
const ANC2: [usize; 2] = ancestors(2);
const ANC3: [usize; 3] = ancestors(3);
const ANC4: [usize; 1] = ancestors(4);
const ANC5: [usize; 2] = ancestors(5);
const ANC6: [usize; 3] = ancestors(6);

/// Mass matrix, gravity and velocity-product terms at the poses `k` and joint velocities `qd`
/// (rad/s). The links are visited in [`LINKS`] order, each with its ancestors as a constant
/// array: every loop then has a known length and every index is a constant, with the same
/// operations in the same order as a loop over [`ANCESTORS`].
#[inline(always)]
pub fn terms(k: &Kin, m: &Inertia, qd: &[f64; 6]) -> Terms {
    let mut t = Terms {
        mass: Mat::zeros(),
        gravity: Vec7::zeros(),
        gravity_own: Vec7::zeros(),
        velocity: Vec7::zeros(),
    };
    add_link(&mut t, k, m, qd, 0, &ANC0);
    add_link(&mut t, k, m, qd, 1, &ANC1);
    add_link(&mut t, k, m, qd, 2, &ANC2);
    add_link(&mut t, k, m, qd, 3, &ANC3);
    add_link(&mut t, k, m, qd, 4, &ANC4);
    add_link(&mut t, k, m, qd, 5, &ANC5);
    add_link(&mut t, k, m, qd, 6, &ANC6);
    for j in 0..6 {
        t.mass[(1 + j, 1 + j)] += m.armature[j];
    }
    t
}

/// Adds link `l`'s share (its ancestor joints `anc`) to the terms.
#[inline(always)]
fn add_link<const N: usize>(
    t: &mut Terms,
    k: &Kin,
    m: &Inertia,
    qd: &[f64; 6],
    l: usize,
    anc: &[usize; N],
) {
    let g = m.gravity;
    let s = &m.segments[l];
    let c = k.point(l, s.com);
    let (jx, jy, jw) = k.jacobian_over(anc, c);
    // Velocity-product acceleration of the centre of mass: every segment vector of the
    // chain turns at its absolute angular velocity ω, contributing −ω² r.
    let mut acc = [0.0; 2];
    let mut omega = 0.0;
    for (i, &j) in anc.iter().enumerate() {
        omega += AXIS_SIGN[j] * qd[j];
        let from = k.origin[JOINT_CHILD[j]];
        let end = match anc.get(i + 1) {
            Some(&next) => k.origin[JOINT_CHILD[next]],
            None => c,
        };
        acc[0] -= omega * omega * (end[0] - from[0]);
        acc[1] -= omega * omega * (end[1] - from[1]);
    }
    // Only the slider and this link's ancestor joints move it: columns 0, then 1 + anc.
    let col = |i: usize| if i == 0 { 0 } else { 1 + anc[i - 1] };
    for ia in 0..N + 1 {
        let a = col(ia);
        let (xa, ya, wa) = (s.mass * jx[a], s.mass * jy[a], s.inertia * jw[a]);
        for ib in 0..N + 1 {
            let b = col(ib);
            t.mass[(a, b)] += xa * jx[b] + ya * jy[b] + wa * jw[b];
        }
        t.gravity[a] -= g * ya;
        t.velocity[a] -= xa * acc[0] + ya * acc[1];
    }
    // Own links: their centre of mass differs from the combined one when mass is attached.
    let o = &m.own[l];
    let co = k.point(l, o.com);
    t.gravity_own[0] -= o.mass * g;
    for &j in anc.iter() {
        let from = k.origin[JOINT_CHILD[j]];
        t.gravity_own[1 + j] -= o.mass * g * AXIS_SIGN[j] * (co[0] - from[0]);
    }
}

/// Kinetic plus gravitational potential energy (zero at y = 0) of the moving links; the
/// pelvis counts only when it moves (`slider`).
pub fn energy(k: &Kin, m: &Inertia, v: &[f64; 6], vy: f64, slider: bool) -> f64 {
    let mut e = 0.0;
    for l in 0..LINKS.len() {
        if l == 0 && !slider {
            continue;
        }
        let s = &m.segments[l];
        let c = k.point(l, s.com);
        let (jx, jy, jw) = k.jacobian(l, c);
        let vel = |jac: &[f64; NDOF]| jac[0] * vy + (0..6).map(|j| jac[1 + j] * v[j]).sum::<f64>();
        let (vx, vyc, w) = (vel(&jx), vel(&jy), vel(&jw));
        e += 0.5 * s.mass * (vx * vx + vyc * vyc) + 0.5 * s.inertia * w * w;
        e += s.mass * m.gravity * c[1];
    }
    e
}

#[cfg(test)]
mod tests {
    use super::*;

    /// [`terms`] as first written, a loop over [`ANCESTORS`]: the specification the unrolled
    /// form must reproduce bit for bit.
    fn terms_loop(k: &Kin, m: &Inertia, qd: &[f64; 6]) -> Terms {
        let (mut mass, mut gravity) = (Mat::zeros(), Vec7::zeros());
        let (mut gravity_own, mut velocity) = (Vec7::zeros(), Vec7::zeros());
        let g = m.gravity;
        for (l, anc) in ANCESTORS.iter().enumerate() {
            let s = &m.segments[l];
            let c = k.point(l, s.com);
            let (jx, jy, jw) = k.jacobian(l, c);
            let (mut acc, mut omega) = ([0.0; 2], 0.0);
            for (i, &j) in anc.iter().enumerate() {
                omega += AXIS_SIGN[j] * qd[j];
                let from = k.origin[JOINT_CHILD[j]];
                let end = anc.get(i + 1).map_or(c, |&next| k.origin[JOINT_CHILD[next]]);
                acc[0] -= omega * omega * (end[0] - from[0]);
                acc[1] -= omega * omega * (end[1] - from[1]);
            }
            let mut cols = [0usize; 4];
            for (i, &j) in anc.iter().enumerate() {
                cols[1 + i] = 1 + j;
            }
            let cols = &cols[..1 + anc.len()];
            for &a in cols {
                let (xa, ya, wa) = (s.mass * jx[a], s.mass * jy[a], s.inertia * jw[a]);
                for &b in cols {
                    mass[(a, b)] += xa * jx[b] + ya * jy[b] + wa * jw[b];
                }
                gravity[a] -= g * ya;
                velocity[a] -= xa * acc[0] + ya * acc[1];
            }
            let o = &m.own[l];
            let co = k.point(l, o.com);
            gravity_own[0] -= o.mass * g;
            for &j in anc.iter() {
                let from = k.origin[JOINT_CHILD[j]];
                gravity_own[1 + j] -= o.mass * g * AXIS_SIGN[j] * (co[0] - from[0]);
            }
        }
        for j in 0..6 {
            mass[(1 + j, 1 + j)] += m.armature[j];
        }
        Terms { mass, gravity, gravity_own, velocity }
    }

    fn bits(t: &Terms) -> Vec<u64> {
        let all = t.mass.iter().chain(&t.gravity).chain(&t.gravity_own).chain(&t.velocity);
        all.map(|v| v.to_bits()).collect()
    }

    #[test]
    fn the_unrolled_terms_are_the_loop_form_bit_for_bit() {
        assert_eq!(ANC6, [3, 4, 5]);
        let mut s = 0x9e37_79b9_7f4a_7c15_u64;
        let mut next = move || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let spec = crate::variables::spec();
        let p = Params::from_values(&fmi2_export::Values::from_spec(spec)).unwrap();
        for case in 0..2_000 {
            let mut m = Inertia::new(&p);
            for seg in m.segments.iter_mut().chain(m.own.iter_mut()) {
                seg.mass *= 1.0 + next();
                seg.com = [seg.com[0] + 0.1 * next(), seg.com[1] + 0.1 * next()];
            }
            let q: [f64; 6] = std::array::from_fn(|_| 3.0 * next());
            let qd: [f64; 6] = std::array::from_fn(|_| 20.0 * next());
            let k = Kin::planar(&p, &q, 0.9 + next());
            assert_eq!(bits(&terms(&k, &m, &qd)), bits(&terms_loop(&k, &m, &qd)), "case {case}");
        }
    }
}
