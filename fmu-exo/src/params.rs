//! The parameters of the exoskeleton model: one struct, declared with the variable table
//! (`crate::variables::Params`), read once at initialization and checked there for how the
//! parameters relate to each other (each one's range is declared and enforced by the FMI
//! layer), and the mass properties the model derives from them.

use fmi2_export::{ModelResult, Values};
use serde::{Deserialize, Serialize};

use crate::variables::{name, vars, AttachedSegment, OwnSegment};
pub use crate::variables::{
    Params, COUPLING_ADDED_MASS, COUPLING_RIGID, COUPLING_TORQUE, DT_INTERNAL, JOINTS, LINKS,
};

/// Mass properties of one planar segment in its own frame: origin at the proximal joint, x
/// anterior, y along the segment (the segment extends towards −y), z lateral.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Segment {
    /// Mass (kg).
    pub mass: f64,
    /// Centre of mass in the segment's frame: x anterior, y along the segment (m).
    pub com: [f64; 2],
    /// Sagittal moment of inertia about the centre of mass.
    pub inertia: f64,
}

impl Segment {
    /// Two rigidly joined segments, combined about their common centre of mass.
    pub fn combine(&self, other: &Segment) -> Segment {
        let m = self.mass + other.mass;
        if m <= 0.0 {
            return Segment { mass: 0.0, com: [0.0; 2], inertia: 0.0 };
        }
        let c = [
            (self.mass * self.com[0] + other.mass * other.com[0]) / m,
            (self.mass * self.com[1] + other.mass * other.com[1]) / m,
        ];
        let d2 = |s: &Segment| (s.com[0] - c[0]).powi(2) + (s.com[1] - c[1]).powi(2);
        let i = self.inertia + self.mass * d2(self) + other.inertia + other.mass * d2(other);
        Segment { mass: m, com: c, inertia: i }
    }
}

impl OwnSegment {
    /// The segment's mass properties.
    pub fn segment(&self) -> Segment {
        Segment { mass: self.mass, com: [self.com_x, self.com_y], inertia: self.inertia }
    }
}

impl AttachedSegment {
    /// The attached mass properties.
    pub fn segment(&self) -> Segment {
        Segment { mass: self.mass, com: [self.com_x, self.com_y], inertia: self.inertia }
    }
}

impl Params {
    /// True when a strap stiffness or damping is set and the coupling takes tau_int from the
    /// human (every coupling but the rigid one): the straps' response acts inside the step.
    pub fn straps_in_use(&self) -> bool {
        let set = self.strap_stiffness.iter().chain(&self.strap_damping).any(|&x| x != 0.0);
        set && self.coupling != COUPLING_RIGID
    }

    /// The height of the hip axis above the ground.
    pub fn pelvis_height(&self) -> f64 {
        self.thigh_length + self.shank_length + self.ankle_height + self.pelvis_clearance
    }

    /// The exo's own segment of a link (index into [`LINKS`]).
    pub fn own(&self, link: usize) -> Segment {
        let k = match link {
            0 => 0,
            1 | 4 => 1,
            2 | 5 => 2,
            _ => 3,
        };
        self.segments[k].segment()
    }

    /// The mass properties attached to a link. They are the human only in the rigid coupling;
    /// in the others the human's inertia and weight come through tau_int, and nothing is
    /// attached.
    pub fn attached(&self, link: usize) -> Segment {
        match self.coupling {
            COUPLING_RIGID => self.attached[link].segment(),
            _ => Segment { mass: 0.0, com: [0.0; 2], inertia: 0.0 },
        }
    }

    /// Own plus attached mass properties of a link.
    pub fn total(&self, link: usize) -> Segment {
        self.own(link).combine(&self.attached(link))
    }

    /// The mass of every link with what is attached to it (kg): the device and, in the rigid
    /// coupling, the human segments it carries.
    pub fn total_mass(&self) -> f64 {
        (0..LINKS.len()).map(|l| self.total(l).mass).sum()
    }

    /// Every parameter from the variable table, checked.
    pub fn from_values(v: &Values) -> ModelResult<Params> {
        let p = Params::read(v, &vars().params);
        p.check()?;
        Ok(p)
    }

    /// The checks that relate parameters to each other; each parameter's own range is
    /// declared in the variable table and enforced by the FMI layer when it is set.
    fn check(&self) -> ModelResult {
        let err = |m: String| -> ModelResult { Err(m.into()) };
        let v = &vars().params;
        if self.contact_radius > self.ankle_height {
            return err(format!(
                "{} = {} m is larger than {} = {} m: the contact spheres would reach above the ankle axis",
                name(v.contact_radius),
                self.contact_radius,
                name(v.ankle_height),
                self.ankle_height
            ));
        }
        for (limit, vr) in self.limits.iter().zip(&v.limits) {
            if !(limit.min < limit.max) {
                return err(format!(
                    "{} = {} rad is not below {} = {} rad",
                    name(vr.min),
                    limit.min,
                    name(vr.max),
                    limit.max
                ));
            }
        }
        if self.straps_in_use() && self.engine != 0 {
            return err(format!(
                "strap_stiffness_* / strap_damping_* are set with {} = {}: the straps' \
                 response inside the step is solved implicitly by the native engine only \
                 (engine = 0)",
                name(v.engine),
                self.engine
            ));
        }
        for j in 0..6 {
            let (limit, vr) = (&self.limits[j % 3], &v.limits[j % 3]);
            if self.q0[j] < limit.min || self.q0[j] > limit.max {
                return err(format!(
                    "{} = {} rad is outside the joint limits [{}, {}] ({}, {})",
                    name(v.q0[j]),
                    self.q0[j],
                    limit.min,
                    limit.max,
                    name(vr.min),
                    name(vr.max)
                ));
            }
        }
        Ok(())
    }
}
