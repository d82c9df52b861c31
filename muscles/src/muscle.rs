//! One muscle: its properties, curves and fixed-width pennation, and its rigid-tendon state
//! from MTU length and speed.

use crate::bezier::SmoothCurve;
use crate::curves::{ActiveForceLength, FiberForceLength, ForceVelocity, TendonForceLength};
use crate::thelen::ThelenCurves;
use crate::InputError;

/// SimTK::SignificantReal (machine epsilon to the 7/8).
pub const SIGNIFICANT_REAL: f64 = 1.8189894035458617e-14;
/// Below this `fiber_damping` Millard2012's fibre is undamped (OpenSim's threshold).
pub const MIN_NONZERO_DAMPING: f64 = 0.001;

/// The built curves of a Millard2012EquilibriumMuscle, after OpenSim's finalize adjustments.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct MillardCurves {
    /// The active force-length curve's parameters, as adjusted.
    pub active_force_length: ActiveForceLength,
    /// The force-velocity curve's parameters, as adjusted.
    pub force_velocity: ForceVelocity,
    /// The passive fibre curve's parameters.
    pub fiber_force_length: FiberForceLength,
    /// The tendon curve's parameters.
    pub tendon_force_length: TendonForceLength,
    /// Active force-length multiplier of normalized fibre length.
    pub fal: SmoothCurve,
    /// Force-velocity multiplier of normalized fibre velocity.
    pub fv: SmoothCurve,
    /// Normalized fibre velocity of the force-velocity multiplier.
    pub fv_inverse: SmoothCurve,
    /// Passive fibre force (normalized) of normalized fibre length.
    pub fpe: SmoothCurve,
    /// Tendon force (normalized) of tendon length over slack length.
    pub fse: SmoothCurve,
    /// Fibre damping (normalized, 0 when undamped).
    pub fiber_damping: f64,
}

/// The curves of either supported muscle class.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum Curves {
    /// `Millard2012EquilibriumMuscle`.
    Millard(Box<MillardCurves>),
    /// `Thelen2003Muscle`.
    Thelen(ThelenCurves),
}

/// `MuscleFixedWidthPennationModel`: constant parallelogram height.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Pennation {
    /// Optimal fibre length (m).
    pub optimal_fiber_length: f64,
    /// Pennation angle at the optimal fibre length (rad).
    pub pennation_angle_at_optimal: f64,
    /// The largest pennation angle the model allows (rad).
    pub maximum_pennation_angle: f64,
    /// The parallelogram's constant height, l_opt·sin φ_opt (m).
    pub height: f64,
    /// sin of `maximum_pennation_angle`.
    pub max_sin: f64,
    /// Shortest fibre the pennation model allows (m).
    pub min_fiber_length: f64,
    /// That fibre's projection on the tendon (m).
    pub min_fiber_length_along_tendon: f64,
}

impl Pennation {
    /// The pennation of a fibre of optimal length `lopt` (m) at angles `phi_opt` (at optimal
    /// length) and `phi_max` (the largest), in rad.
    pub fn new(lopt: f64, phi_opt: f64, phi_max: f64) -> Self {
        let height = lopt * phi_opt.sin();
        let max_sin = phi_max.sin();
        let min = if phi_max > SIGNIFICANT_REAL { height / max_sin } else { lopt * 0.01 };
        Pennation {
            optimal_fiber_length: lopt,
            pennation_angle_at_optimal: phi_opt,
            maximum_pennation_angle: phi_max,
            height,
            max_sin,
            min_fiber_length: min,
            min_fiber_length_along_tendon: min * phi_max.cos(),
        }
    }

    /// Pennation angle at fibre length `lce` (clamped at the maximum).
    pub fn angle(&self, lce: f64) -> f64 {
        if self.pennation_angle_at_optimal <= f64::EPSILON {
            return 0.0;
        }
        if lce > self.min_fiber_length {
            let s = self.height / lce;
            if s < self.max_sin {
                s.asin()
            } else {
                self.maximum_pennation_angle
            }
        } else {
            self.maximum_pennation_angle
        }
    }

    /// Fibre length from MTU length and tendon length.
    pub fn fiber_length(&self, mtu_length: f64, tendon_length: f64) -> f64 {
        let along = mtu_length - tendon_length;
        if along >= self.min_fiber_length_along_tendon {
            (self.height * self.height + along * along).sqrt()
        } else {
            self.min_fiber_length
        }
    }
}

/// A muscle as read from an `.osim` file.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Muscle {
    /// The muscle's name in the file.
    pub name: String,
    /// `Millard2012EquilibriumMuscle` or `Thelen2003Muscle`.
    pub class: String,
    /// F_iso (N).
    pub max_isometric_force: f64,
    /// Optimal fibre length (m).
    pub optimal_fiber_length: f64,
    /// Tendon slack length (m).
    pub tendon_slack_length: f64,
    /// Pennation angle at the optimal fibre length (rad).
    pub pennation_angle_at_optimal: f64,
    /// Max shortening speed, in optimal fibre lengths per second.
    pub max_contraction_velocity: f64,
    /// The file's rigid-tendon flag (this crate's state is rigid-tendon either way).
    pub ignore_tendon_compliance: bool,
    /// Activation time constant (s).
    pub activation_time_constant: f64,
    /// Deactivation time constant (s).
    pub deactivation_time_constant: f64,
    /// The activation floor of the activation dynamics.
    pub minimum_activation: f64,
    /// Static optimization's bounds on the activation (`min_control`, `max_control`).
    pub min_control: f64,
    /// Upper activation bound of static optimization.
    pub max_control: f64,
    /// The fixed-width pennation model.
    pub pennation: Pennation,
    /// Below this fibre length the muscle produces no active force.
    pub min_fiber_length: f64,
    /// The class's curves.
    pub curves: Curves,
}

/// Rigid-tendon fibre state and forces at one MTU length and speed.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FiberState {
    /// Fibre length (m).
    pub fiber_length: f64,
    /// Fibre lengthening velocity (m/s; shortening negative).
    pub fiber_velocity: f64,
    /// Fibre length over optimal fibre length.
    pub norm_fiber_length: f64,
    /// Fibre velocity in max contraction velocities (l_opt·v_max).
    pub norm_fiber_velocity: f64,
    /// Pennation angle (rad).
    pub pennation_angle: f64,
    /// Active force-length multiplier.
    pub active_force_length: f64,
    /// Force-velocity multiplier.
    pub force_velocity: f64,
    /// Passive fibre force over F_iso.
    pub passive_force_length: f64,
    /// Active fibre force along the fibre at the (clamped) activation (N).
    pub active_fiber_force: f64,
    /// Passive elastic (+ damping, Millard) fibre force along the fibre (N).
    pub passive_fiber_force: f64,
    /// The active fibre force along the tendon (N).
    pub active_force: f64,
    /// The passive fibre force along the tendon (N).
    pub passive_force: f64,
    /// Tendon force = active + passive along the tendon (N).
    pub tendon_force: f64,
    /// The fibre is at its minimum length and not lengthening: no force, no velocity.
    pub clamped: bool,
}

impl Muscle {
    /// The muscle with a scaled strength (max isometric force) and optimal fibre length (the
    /// pennation model and minimum fibre length follow), for muscle-level impairment. Scales
    /// must be positive and finite.
    pub fn impaired(
        &self,
        strength: f64,
        optimal_fiber_length_scale: f64,
    ) -> Result<Muscle, InputError> {
        let positive = |v: f64| v > 0.0 && v.is_finite();
        if !(positive(strength) && positive(optimal_fiber_length_scale)) {
            return Err(InputError::Impairment {
                muscle: self.name.clone(),
                strength,
                fiber_length_scale: optimal_fiber_length_scale,
            });
        }
        let mut m = self.clone();
        m.max_isometric_force *= strength;
        m.optimal_fiber_length *= optimal_fiber_length_scale;
        let p = &self.pennation;
        m.pennation = Pennation::new(
            m.optimal_fiber_length,
            p.pennation_angle_at_optimal,
            p.maximum_pennation_angle,
        );
        m.min_fiber_length = m.minimum_fiber_length();
        Ok(m)
    }

    /// The shortest fibre: the pennation model's, and for Millard2012 also the active
    /// force-length curve's (`min_norm_active_fiber_length`·l_opt).
    pub fn minimum_fiber_length(&self) -> f64 {
        match &self.curves {
            Curves::Millard(c) => {
                let active =
                    c.active_force_length.min_norm_active_fiber_length * self.optimal_fiber_length;
                SIGNIFICANT_REAL.max(active.max(self.pennation.min_fiber_length))
            }
            Curves::Thelen(_) => self.pennation.min_fiber_length,
        }
    }

    /// Activation clamped to [minimum_activation, 1], as the activation model clamps it.
    pub fn clamp_activation(&self, a: f64) -> f64 {
        a.clamp(self.minimum_activation, 1.0)
    }

    /// The rigid-tendon state as Millard2012 computes it with `ignore_tendon_compliance`:
    /// tendon at slack length, fibre length from the constant-thickness pennation model
    /// (clamped at the minimum fibre length), fibre velocity (MTU speed)·cos φ (zero when the
    /// clamped fibre leaves the tendon slack), force-velocity from the normalized velocity;
    /// a clamped fibre (at its minimum length and shortening) carries no force, and a negative
    /// total fibre force is cancelled by the damping force.
    pub fn rigid_tendon_state(
        &self,
        mtu_length: f64,
        mtu_speed: f64,
        activation: f64,
    ) -> FiberState {
        self.rigid_tendon(mtu_length, mtu_speed).state(self, activation)
    }

    /// What the rigid-tendon state at MTU length and speed is made of before the activation
    /// enters (each of the muscle's curves evaluated once): [`RigidTendon::state`] gives the
    /// state at any activation, [`RigidTendon::so_force_per_activation`] the force static
    /// optimization buys, both bit for bit what [`Self::rigid_tendon_state`] and
    /// [`Self::so_force_per_activation`] return.
    pub fn rigid_tendon(&self, mtu_length: f64, mtu_speed: f64) -> RigidTendon {
        let lce_free = self.pennation.fiber_length(mtu_length, self.tendon_slack_length);
        let lce = lce_free.max(self.min_fiber_length);
        let phi = self.pennation.angle(lce);
        let cos = phi.cos();
        let lopt = self.optimal_fiber_length;
        let buckling = mtu_length - lce * cos < self.tendon_slack_length - SIGNIFICANT_REAL;
        let mut vce = if buckling { 0.0 } else { mtu_speed * cos };
        let clamped = (lce <= self.min_fiber_length && vce <= 0.0) || lce < self.min_fiber_length;
        if clamped {
            vce = 0.0;
        }
        let (lce_n, v_n) = (lce / lopt, vce / (lopt * self.max_contraction_velocity));
        let (fal, fv, fpe) = match &self.curves {
            Curves::Millard(c) => (c.fal.value(lce_n), c.fv.value(v_n), c.fpe.value(lce_n)),
            Curves::Thelen(t) => {
                (t.active_force_length(lce_n), f64::NAN, t.passive_force_length(lce_n))
            }
        };
        RigidTendon {
            mtu_speed,
            lce_free,
            lce,
            phi,
            cos,
            vce,
            lce_n,
            v_n,
            fal,
            fv,
            fpe,
            buckling,
            clamped,
        }
    }

    /// The force per unit activation that OpenSim 4.6's StaticOptimization uses with
    /// `use_muscle_physiology = true`: `calcInextensibleTendonActiveFiberForce(s, 1.0)`.
    /// For Millard2012 this reproduces OpenSim's evaluation exactly, including that it takes the
    /// pennation angle at the *normalized* fibre length (`calcActiveFiberForceAlongTendon`
    /// passes `lceN` to `calcPennationAngle`). For Thelen2003 it is the rigid-tendon active
    /// force at activation 1.
    pub fn so_force_per_activation(&self, mtu_length: f64, mtu_speed: f64) -> f64 {
        self.rigid_tendon(mtu_length, mtu_speed).so_force_per_activation(self)
    }
}

/// A muscle's rigid-tendon fibre at one MTU length and speed, its curves evaluated once
/// ([`Muscle::rigid_tendon`]); the activation enters in [`RigidTendon::state`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigidTendon {
    mtu_speed: f64,
    /// The pennation model's fibre length before the clamp at the minimum fibre length.
    lce_free: f64,
    lce: f64,
    phi: f64,
    /// cos φ.
    cos: f64,
    vce: f64,
    lce_n: f64,
    v_n: f64,
    fal: f64,
    /// Millard2012's force-velocity multiplier at `v_n` (Thelen2003's depends on activation).
    fv: f64,
    fpe: f64,
    buckling: bool,
    clamped: bool,
}

impl RigidTendon {
    /// Fibre velocity in max contraction velocities (l_opt·v_max).
    pub fn norm_fiber_velocity(&self) -> f64 {
        self.v_n
    }

    /// The state at `activation` (clamped as the activation model clamps it) of muscle `m`,
    /// the muscle this was computed for.
    pub fn state(&self, m: &Muscle, activation: f64) -> FiberState {
        let a = m.clamp_activation(activation);
        let (fal, fpe) = (self.fal, self.fpe);
        let mut fv = match &m.curves {
            Curves::Millard(_) => self.fv,
            Curves::Thelen(t) => t.force_velocity(self.v_n, a, fal),
        };
        if self.buckling || self.clamped {
            fv = 1.0;
        }
        let fiso = m.max_isometric_force;
        let beta = match &m.curves {
            Curves::Millard(c) => c.fiber_damping,
            Curves::Thelen(_) => 0.0,
        };
        let (active, mut passive) = if self.clamped {
            (0.0, 0.0)
        } else {
            (fiso * a * fal * fv, fiso * (fpe + beta * self.v_n))
        };
        if active + passive < 0.0 {
            passive = -active;
        }
        let cos = self.cos;
        FiberState {
            fiber_length: self.lce,
            fiber_velocity: self.vce,
            norm_fiber_length: self.lce_n,
            norm_fiber_velocity: self.v_n,
            pennation_angle: self.phi,
            active_force_length: fal,
            force_velocity: fv,
            passive_force_length: fpe,
            active_fiber_force: active,
            passive_fiber_force: passive,
            active_force: active * cos,
            passive_force: passive * cos,
            tendon_force: (active + passive) * cos,
            clamped: self.clamped,
        }
    }

    /// The force per unit activation static optimization takes for muscle `m`
    /// ([`Muscle::so_force_per_activation`]).
    pub fn so_force_per_activation(&self, m: &Muscle) -> f64 {
        let Curves::Millard(c) = &m.curves else {
            return self.state(m, 1.0).active_force;
        };
        // OpenSim's unclamped fibre: no force at or below the minimum length; above it the
        // fibre is the rigid-tendon state's, its velocity too unless the tendon buckles.
        if !(self.lce_free > m.min_fiber_length) {
            return if self.lce_free.is_nan() { f64::NAN } else { 0.0 };
        }
        let fv = if self.buckling {
            let vce = self.mtu_speed * self.cos;
            c.fv.value(vce / (m.optimal_fiber_length * m.max_contraction_velocity))
        } else {
            self.fv
        };
        m.max_isometric_force * self.fal * fv * m.pennation.angle(self.lce_n).cos()
    }
}
