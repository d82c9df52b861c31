//! Body poses and velocity Jacobians in the ground frame, and OpenSim's coupling vectors.

use multibody::{Parent, Pose, Tree};
use nalgebra::Vector3;

use crate::OsimModel;

type V3 = Vector3<f64>;

/// The ground pose of every tree body and, per body and coordinate, the angular velocity and
/// the velocity of the body's origin (both in ground) for a unit speed of that coordinate.
#[derive(Clone, Debug, Default)]
pub(crate) struct BodyKinematics {
    pub pose: Vec<Pose>,
    /// `jac[b * nq + c]` = (ω, v of the origin).
    jac: Vec<(V3, V3)>,
    /// The coordinates that move each body (its joint's and its ancestors'), ascending: the
    /// only columns of its Jacobian that can be non-zero.
    moving: Vec<Vec<usize>>,
    nq: usize,
    unit: Vec<f64>,
    /// The current joint's velocity (ω in its child frame, v in its parent frame) for a unit
    /// speed of each of its coordinates, in `Joint::coords` order.
    columns: Vec<(V3, V3)>,
    /// The columns [`Self::columns`] visits per body: every one of `moving` (None), or those
    /// of the coordinates selected by `selected_mask` ([`Self::select`]).
    selected: Option<Vec<Vec<usize>>>,
    selected_mask: Vec<bool>,
}

/// A joint's transform and, into `columns`, its velocity for a unit speed of each coordinate
/// it reads that `keep` selects (zero for the others): one evaluation per coordinate kept (the
/// transform does not depend on the speeds, so any of them gives it; a joint with no
/// coordinate kept is evaluated once for it).
fn joint_motion(
    joint: &multibody::Joint,
    q: &[f64],
    unit: &mut [f64],
    columns: &mut Vec<(V3, V3)>,
    keep: impl Fn(usize) -> bool,
) -> (nalgebra::Matrix3<f64>, V3) {
    columns.clear();
    let mut transform = None;
    for &c in joint.coords() {
        if !keep(c) {
            columns.push((V3::zeros(), V3::zeros()));
            continue;
        }
        unit[c] = 1.0;
        let (rot, pos, w, v) = joint.motion(q, unit);
        unit[c] = 0.0;
        transform = Some((rot, pos));
        columns.push((w, v));
    }
    transform.unwrap_or_else(|| {
        let (rot, pos, _, _) = joint.motion(q, unit);
        (rot, pos)
    })
}

impl BodyKinematics {
    /// Recomputes poses and Jacobians at `q` (parents come before children in the tree), the
    /// Jacobians' columns of the coordinates whose `mask` entry is true only (None: all), and
    /// restricts [`Self::columns`] to those.
    pub fn update(&mut self, tree: &Tree, q: &[f64], mask: Option<&[bool]>) {
        let nq = tree.nq();
        let nb = tree.bodies().len();
        self.nq = nq;
        self.pose.clear();
        self.jac.clear();
        self.jac.resize(nb * nq, (V3::zeros(), V3::zeros()));
        self.unit.clear();
        self.unit.resize(nq, 0.0);
        if self.moving.len() != nb {
            self.moving = moving_coordinates(tree);
            self.selected = None;
        }
        self.select(mask);
        for (b, body) in tree.bodies().iter().enumerate() {
            let keep = |c: usize| mask.is_none_or(|m| m[c]);
            let (rot, pos) = joint_motion(&body.joint, q, &mut self.unit, &mut self.columns, keep);
            let parent_pose = match body.parent {
                Parent::Ground => Pose::identity(),
                Parent::Body(p) => self.pose[p],
            };
            let f = parent_pose.compose(&body.parent_frame);
            let pose = f.compose(&Pose { rot, pos });
            if let Parent::Body(p) = body.parent {
                let shift = pose.pos - parent_pose.pos;
                let parent_columns = self.selected.as_ref().map_or(&self.moving[p], |s| &s[p]);
                for &c in parent_columns {
                    let (w, v) = self.jac[p * nq + c];
                    self.jac[b * nq + c] = (w, v + w.cross(&shift));
                }
            }
            for (&c, (w, v)) in body.joint.coords().iter().zip(&self.columns) {
                let col = &mut self.jac[b * nq + c];
                col.0 += pose.rot * w;
                col.1 += f.rot * v;
            }
            self.pose.push(pose);
        }
    }

    /// The Jacobian columns of body `b` that can be non-zero, (coordinate, (ω, v)), of the
    /// selected coordinates only after [`Self::select`].
    pub fn columns(&self, b: usize) -> impl Iterator<Item = (usize, &(V3, V3))> {
        let list = self.selected.as_ref().map_or(&self.moving[b], |s| &s[b]);
        list.iter().map(move |&c| (c, &self.jac[b * self.nq + c]))
    }

    /// Restricts [`Self::columns`] to the coordinates whose `mask` entry is true (None: every
    /// coordinate); the lists are rebuilt only when the mask changes.
    fn select(&mut self, mask: Option<&[bool]>) {
        let Some(mask) = mask else {
            self.selected = None;
            return;
        };
        if self.selected.is_some() && self.selected_mask == mask {
            return;
        }
        self.selected_mask = mask.to_vec();
        let keep = |m: &Vec<usize>| m.iter().copied().filter(|&c| mask[c]).collect();
        self.selected = Some(self.moving.iter().map(keep).collect());
    }

    /// A point given in body `b`'s tree frame (None: the ground), in ground.
    pub fn to_ground(&self, body: Option<usize>, local: &V3) -> V3 {
        match body {
            Some(b) => self.pose[b].apply(local),
            None => *local,
        }
    }
}

/// The coordinates that move each body of the tree (parents come first).
fn moving_coordinates(tree: &Tree) -> Vec<Vec<usize>> {
    let mut moving: Vec<Vec<usize>> = Vec::with_capacity(tree.bodies().len());
    for body in tree.bodies() {
        let mut m = match body.parent {
            Parent::Ground => Vec::new(),
            Parent::Body(p) => moving[p].clone(),
        };
        m.extend_from_slice(body.joint.coords());
        m.sort_unstable();
        m.dedup();
        moving.push(m);
    }
    moving
}

/// OpenSim's coupling vector of every coordinate c (`MomentArmSolver::computeCouplingVector`):
/// the speeds of all coordinates when c moves at unit speed and the couplers hold, as
/// (coordinate, speed) pairs. A dependent coordinate moves its independent one at 1/f′.
pub(crate) fn coupling_into(model: &OsimModel, q: &[f64], out: &mut Vec<Vec<(usize, f64)>>) {
    let nq = model.tree.nq();
    out.resize(nq, Vec::new());
    let slope = |k: &crate::Coupler| k.eval(q[k.independent])[1];
    for (c, row) in out.iter_mut().enumerate() {
        row.clear();
        // The coordinate that actually moves and its speed when c moves at unit speed.
        let (ind, u) = match model.couplers.iter().find(|k| k.dependent == c) {
            Some(k) => (k.independent, 1.0 / slope(k)),
            None => (c, 1.0),
        };
        row.push((ind, u));
        for k in model.couplers.iter().filter(|k| k.independent == ind) {
            row.push((k.dependent, if k.dependent == c { 1.0 } else { slope(k) * u }));
        }
    }
}
