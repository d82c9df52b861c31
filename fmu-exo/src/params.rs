//! The parameters of the exoskeleton model: one struct, read once from the variable table at
//! initialization and checked there, so bad values fail with the variable's name.

use fmi2_export::{ModelResult, Values, Vr};
use serde::{Deserialize, Serialize};

use crate::variables::vars;

pub use exo_conventions::JOINTS;

/// coupling 0: the paper's torque exchange, -tau_int applied over the step.
pub const COUPLING_TORQUE: i32 = 0;
/// coupling 1: -tau_int applied with its inertial part taken from M_h_* inside the step.
pub const COUPLING_ADDED_MASS: i32 = 1;
/// coupling 2 (default): the human's segments (add_*) attached rigidly and the human's own
/// torque tau_cns_* applied at the joints; tau_int_* not applied.
pub const COUPLING_RIGID: i32 = 2;

/// Links that can carry attached mass properties (a strapped human segment).
pub const LINKS: [&str; 7] =
    ["pelvis", "thigh_r", "shank_r", "foot_r", "thigh_l", "shank_l", "foot_l"];

/// Mass properties of one planar segment in its own frame: origin at the proximal joint, x
/// anterior, y along the segment (the segment extends towards −y), z lateral.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Segment {
    pub mass: f64,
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

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Params {
    /// 0 torque, 1 position.
    pub control_mode: i32,
    /// How the human is coupled: [`COUPLING_TORQUE`], [`COUPLING_ADDED_MASS`] or
    /// [`COUPLING_RIGID`].
    pub coupling: i32,
    /// 0 pelvis fixed to the world, 1 vertical slider with body-weight support.
    pub pelvis_mode: i32,
    pub dt_internal: f64,
    pub gravity: f64,
    pub pelvis_clearance: f64,
    pub bws_fraction: f64,
    pub belt_speed: f64,
    pub ground_enabled: bool,
    pub friction: f64,
    pub contact_radius: f64,
    pub contact_frequency: f64,
    pub switch_threshold: f64,
    pub solver_substeps: i32,
    pub tau_max: f64,
    pub tau_rate_max: f64,
    pub gravity_compensation: bool,
    pub pd_implicit: bool,
    pub kp: [f64; 6],
    pub kd: [f64; 6],
    /// Reflected rotor inertia of each actuator, added to the joint's diagonal inertia.
    pub armature: [f64; 6],
    /// Viscous joint friction (torque −friction·q̇).
    pub viscous: [f64; 6],
    pub q0: [f64; 6],
    pub qd0: [f64; 6],
    /// Lower and upper limits of hip, knee, ankle (both sides).
    pub q_min: [f64; 3],
    pub q_max: [f64; 3],
    pub disturbance_joint: i32,
    pub disturbance_torque: f64,
    pub disturbance_start: f64,
    pub disturbance_stop: f64,
    pub hip_width: f64,
    pub thigh_length: f64,
    pub shank_length: f64,
    pub ankle_height: f64,
    pub heel_offset: f64,
    pub toe_offset: f64,
    /// The exoskeleton's own segments: pelvis/back frame, thigh, shank, foot (same both sides).
    pub pelvis: Segment,
    pub thigh: Segment,
    pub shank: Segment,
    pub foot: Segment,
    /// Attached mass properties per link, in [`LINKS`] order.
    pub attached: [Segment; 7],
    /// 0 native planar engine, 1 rapier.
    pub engine: i32,
    /// Native engine: the compliant contact (Simscape's Spatial Contact Force form) and the
    /// joint-limit springs.
    pub contact_stiffness: f64,
    pub contact_damping: f64,
    pub contact_transition_width: f64,
    pub friction_dynamic: f64,
    pub friction_critical_velocity: f64,
    pub limit_stiffness: f64,
    pub limit_damping: f64,
}

/// The six per-joint values of a parameter.
fn joints(v: &Values, vrs: &[Vr; 6]) -> [f64; 6] {
    std::array::from_fn(|j| v.real(vrs[j]))
}

/// A segment from its mass, com_x, com_y, inertia parameters.
fn segment(v: &Values, vrs: &[Vr; 4]) -> Segment {
    Segment { mass: v.real(vrs[0]), com: [v.real(vrs[1]), v.real(vrs[2])], inertia: v.real(vrs[3]) }
}

/// The attached segments per link. They are the human only in the rigid coupling; in the
/// others the human's inertia and weight come through tau_int.
fn attached_segments(v: &Values) -> [Segment; 7] {
    let pv = &vars().params;
    let coupling = v.integer(pv.coupling);
    std::array::from_fn(|l| match coupling {
        COUPLING_RIGID => segment(v, &pv.attached[l]),
        _ => Segment { mass: 0.0, com: [0.0; 2], inertia: 0.0 },
    })
}

/// The smallest internal step (the physics tests measure accelerations over 1 µs steps);
/// together with [`MAX_INTERNAL_STEPS`] it bounds the work of one doStep.
pub const DT_INTERNAL_MIN: f64 = 1e-6;
/// The most internal steps one doStep may take (about a second of CPU time).
pub const MAX_INTERNAL_STEPS: f64 = 1e6;

impl Params {
    /// The height of the hip axis above the ground.
    pub fn pelvis_height(&self) -> f64 {
        self.thigh_length + self.shank_length + self.ankle_height + self.pelvis_clearance
    }

    /// The exo's own segment of a link (index into [`LINKS`]).
    pub fn own(&self, link: usize) -> Segment {
        match link {
            0 => self.pelvis,
            1 | 4 => self.thigh,
            2 | 5 => self.shank,
            _ => self.foot,
        }
    }

    /// Own plus attached mass properties of a link.
    pub fn total(&self, link: usize) -> Segment {
        self.own(link).combine(&self.attached[link])
    }

    pub fn total_mass(&self) -> f64 {
        (0..LINKS.len()).map(|l| self.total(l).mass).sum()
    }

    /// Every parameter from the variable table, checked.
    pub fn from_values(v: &Values) -> ModelResult<Params> {
        let p = Params::read(v);
        p.check()?;
        Ok(p)
    }

    /// Every parameter as the variable table holds it, unchecked.
    fn read(v: &Values) -> Params {
        let pv = &vars().params;
        let r = |vr| v.real(vr);
        Params {
            control_mode: v.integer(pv.control_mode),
            coupling: v.integer(pv.coupling),
            pelvis_mode: v.integer(pv.pelvis_mode),
            dt_internal: r(pv.dt_internal),
            gravity: r(pv.gravity),
            pelvis_clearance: r(pv.pelvis_clearance),
            bws_fraction: r(pv.bws_fraction),
            belt_speed: r(pv.belt_speed),
            ground_enabled: v.boolean(pv.ground_enabled),
            friction: r(pv.friction),
            contact_radius: r(pv.contact_radius),
            contact_frequency: r(pv.contact_frequency),
            switch_threshold: r(pv.switch_threshold),
            solver_substeps: v.integer(pv.solver_substeps),
            tau_max: r(pv.tau_max),
            tau_rate_max: r(pv.tau_rate_max),
            gravity_compensation: v.boolean(pv.gravity_compensation),
            pd_implicit: v.boolean(pv.pd_implicit),
            kp: joints(v, &pv.kp),
            kd: joints(v, &pv.kd),
            armature: joints(v, &pv.armature),
            viscous: joints(v, &pv.viscous),
            q0: joints(v, &pv.q0),
            qd0: joints(v, &pv.qd0),
            q_min: pv.q_min.map(r),
            q_max: pv.q_max.map(r),
            disturbance_joint: v.integer(pv.disturbance_joint),
            disturbance_torque: r(pv.disturbance_torque),
            disturbance_start: r(pv.disturbance_start),
            disturbance_stop: r(pv.disturbance_stop),
            hip_width: r(pv.hip_width),
            thigh_length: r(pv.thigh_length),
            shank_length: r(pv.shank_length),
            ankle_height: r(pv.ankle_height),
            heel_offset: r(pv.heel_offset),
            toe_offset: r(pv.toe_offset),
            pelvis: segment(v, &pv.segments[0]),
            thigh: segment(v, &pv.segments[1]),
            shank: segment(v, &pv.segments[2]),
            foot: segment(v, &pv.segments[3]),
            attached: attached_segments(v),
            engine: v.integer(pv.engine),
            contact_stiffness: r(pv.contact_stiffness),
            contact_damping: r(pv.contact_damping),
            contact_transition_width: r(pv.contact_transition_width),
            friction_dynamic: r(pv.friction_dynamic),
            friction_critical_velocity: r(pv.friction_critical_velocity),
            limit_stiffness: r(pv.limit_stiffness),
            limit_damping: r(pv.limit_damping),
        }
    }

    fn check(&self) -> ModelResult {
        self.check_modes()?;
        self.check_ranges()?;
        self.check_joints()?;
        self.check_segments()
    }

    /// Modes, step, support fraction, disturbance joint, solver substeps, engine.
    fn check_modes(&self) -> ModelResult {
        let err = |m: String| -> ModelResult { Err(m.into()) };
        if !matches!(self.control_mode, 0 | 1) {
            return err(format!(
                "control_mode = {}: must be 0 (torque) or 1 (position)",
                self.control_mode
            ));
        }
        if !matches!(self.coupling, COUPLING_TORQUE | COUPLING_ADDED_MASS | COUPLING_RIGID) {
            return err(format!(
                "coupling = {}: must be 0 (torque exchange), 1 (added mass) or 2 (rigid)",
                self.coupling
            ));
        }
        if !matches!(self.pelvis_mode, 0 | 1) {
            return err(format!(
                "pelvis_mode = {}: must be 0 (fixed) or 1 (vertical slider)",
                self.pelvis_mode
            ));
        }
        if !(self.dt_internal >= DT_INTERNAL_MIN && self.dt_internal <= 0.01) {
            return err(format!(
                "dt_internal = {} s: must be in [{DT_INTERNAL_MIN}, 0.01]",
                self.dt_internal
            ));
        }
        if !matches!(self.engine, 0 | 1) {
            return err(format!("engine = {}: must be 0 (native) or 1 (rapier)", self.engine));
        }
        if !(0.0..=1.0).contains(&self.bws_fraction) {
            return err(format!("bws_fraction = {}: must be in [0, 1]", self.bws_fraction));
        }
        if !(0..=6).contains(&self.disturbance_joint) {
            return err(format!(
                "disturbance_joint = {}: must be 0 (none) or 1..6 (r_hip r_knee r_ankle l_hip l_knee l_ankle)",
                self.disturbance_joint
            ));
        }
        if !(1..=50).contains(&self.solver_substeps) {
            return err(format!("solver_substeps = {}: must be in 1..=50", self.solver_substeps));
        }
        Ok(())
    }

    /// Lengths, stiffnesses and coefficients that must be positive or non-negative.
    fn check_ranges(&self) -> ModelResult {
        let err = |m: String| -> ModelResult { Err(m.into()) };
        let positive = [
            ("tau_max", self.tau_max),
            ("thigh_length", self.thigh_length),
            ("shank_length", self.shank_length),
            ("contact_radius", self.contact_radius),
            ("contact_frequency", self.contact_frequency),
            ("hip_width", self.hip_width),
            ("contact_transition_width", self.contact_transition_width),
            ("friction_critical_velocity", self.friction_critical_velocity),
        ];
        for (n, x) in positive {
            if !(x > 0.0) {
                return err(format!("{n} = {x}: must be > 0"));
            }
        }
        let non_negative = [
            ("gravity", self.gravity),
            ("friction", self.friction),
            ("tau_rate_max", self.tau_rate_max),
            ("switch_threshold", self.switch_threshold),
            ("ankle_height", self.ankle_height),
            ("heel_offset", self.heel_offset),
            ("toe_offset", self.toe_offset),
            ("contact_stiffness", self.contact_stiffness),
            ("contact_damping", self.contact_damping),
            ("friction_dynamic", self.friction_dynamic),
            ("limit_stiffness", self.limit_stiffness),
            ("limit_damping", self.limit_damping),
        ];
        for (n, x) in non_negative {
            if !(x >= 0.0) {
                return err(format!("{n} = {x}: must be >= 0"));
            }
        }
        if self.contact_radius > self.ankle_height {
            return err(format!(
                "contact_radius = {} m is larger than ankle_height = {} m: the contact spheres would reach above the ankle axis",
                self.contact_radius, self.ankle_height
            ));
        }
        Ok(())
    }

    /// Gains, actuator parameters, limits and initial angles per joint.
    fn check_joints(&self) -> ModelResult {
        let err = |m: String| -> ModelResult { Err(m.into()) };
        for j in 0..6 {
            if !(self.kp[j] >= 0.0) {
                return err(format!("kp_{} = {}: must be >= 0", JOINTS[j], self.kp[j]));
            }
            if !(self.kd[j] >= 0.0) {
                return err(format!("kd_{} = {}: must be >= 0", JOINTS[j], self.kd[j]));
            }
            if !(self.armature[j] >= 0.0) {
                return err(format!("armature_{} = {}: must be >= 0", JOINTS[j], self.armature[j]));
            }
            if !(self.viscous[j] >= 0.0) {
                return err(format!("viscous_{} = {}: must be >= 0", JOINTS[j], self.viscous[j]));
            }
        }
        let names = ["hip", "knee", "ankle"];
        for k in 0..3 {
            if !(self.q_min[k] < self.q_max[k]) {
                return err(format!(
                    "{0}_min = {1} rad is not below {0}_max = {2} rad",
                    names[k], self.q_min[k], self.q_max[k]
                ));
            }
        }
        for j in 0..6 {
            let k = j % 3;
            if self.q0[j] < self.q_min[k] || self.q0[j] > self.q_max[k] {
                return err(format!(
                    "q0_{} = {} rad is outside the joint limits [{}, {}] ({}_min, {}_max)",
                    JOINTS[j], self.q0[j], self.q_min[k], self.q_max[k], names[k], names[k]
                ));
            }
        }
        Ok(())
    }

    /// The own and the attached mass properties.
    fn check_segments(&self) -> ModelResult {
        let err = |m: String| -> ModelResult { Err(m.into()) };
        for (n, s) in [
            ("pelvis", self.pelvis),
            ("thigh", self.thigh),
            ("shank", self.shank),
            ("foot", self.foot),
        ] {
            if !(s.mass > 0.0) {
                return err(format!("mass_{n} = {}: must be > 0", s.mass));
            }
            if !(s.inertia > 0.0) {
                return err(format!("inertia_{n} = {}: must be > 0", s.inertia));
            }
        }
        for (l, s) in self.attached.iter().enumerate() {
            if !(s.mass >= 0.0) {
                return err(format!("add_mass_{} = {}: must be >= 0", LINKS[l], s.mass));
            }
            if !(s.inertia >= 0.0) {
                return err(format!("add_inertia_{} = {}: must be >= 0", LINKS[l], s.inertia));
            }
        }
        Ok(())
    }
}
