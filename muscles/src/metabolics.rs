//! Muscle metabolic rate as OpenSim 4.6's probes compute it, with their defaults:
//! `Umberger2010MuscleMetabolicsProbe` (Umberger et al. 2003 / 2010, W/kg scaled by muscle mass)
//! and `Bhargava2004MuscleMetabolicsProbe` (Bhargava et al. 2004, W). Per muscle from its
//! excitation, activation, fibre length and velocity and active and passive fibre force; the
//! whole-body rate adds the basal term `basal_coefficient · body_mass^basal_exponent`.

use std::f64::consts::FRAC_PI_2;

/// One muscle's state, as the probes read it from OpenSim's muscle.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct MuscleState {
    /// Neural excitation u, in [0, 1].
    pub excitation: f64,
    /// Activation a, in [0, 1].
    pub activation: f64,
    /// Fibre length over optimal fibre length.
    pub norm_fiber_length: f64,
    /// Fibre lengthening velocity (m/s; shortening negative).
    pub fiber_velocity: f64,
    /// Active fibre force (N, along the fibre): F_iso·a·f_L·f_V.
    pub active_fiber_force: f64,
    /// Passive fibre force (N, along the fibre).
    pub passive_fiber_force: f64,
    /// The active force-length multiplier f_L.
    pub active_force_length: f64,
}

impl MuscleState {
    /// The probes' inputs from a rigid-tendon state at an excitation and activation.
    pub fn of(fiber: &crate::FiberState, excitation: f64, activation: f64) -> Self {
        MuscleState {
            excitation,
            activation,
            norm_fiber_length: fiber.norm_fiber_length,
            fiber_velocity: fiber.fiber_velocity,
            active_fiber_force: fiber.active_fiber_force,
            passive_fiber_force: fiber.passive_fiber_force,
            active_force_length: fiber.active_force_length,
        }
    }
}

/// sin and cos of π/2·u at excitation u: both probes' fibre recruitment (computed once for
/// both, [`Umberger2010::rate_with`], [`Bhargava2004::rate_with`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Recruitment {
    sin: f64,
    cos: f64,
}

impl Recruitment {
    /// The terms at excitation `u`.
    pub fn of(u: f64) -> Self {
        let x = FRAC_PI_2 * u;
        Recruitment { sin: x.sin(), cos: x.cos() }
    }

    /// (slow, fast): the shares ratio·sin and (1 − ratio)·(1 − cos) of a muscle with a share
    /// `ratio` of slow-twitch fibres.
    fn shares(&self, ratio: f64) -> (f64, f64) {
        (ratio * self.sin, (1.0 - ratio) * (1.0 - self.cos))
    }
}

/// The muscle's constants the probes use.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct MuscleConstants {
    /// F_iso (N).
    pub max_isometric_force: f64,
    /// Optimal fibre length (m).
    pub optimal_fiber_length: f64,
    /// In optimal fibre lengths per second.
    pub max_contraction_velocity: f64,
    /// Muscle mass (kg).
    pub mass: f64,
    /// Share of slow-twitch fibres, in [0, 1].
    pub ratio_slow_twitch_fibers: f64,
}

impl MuscleConstants {
    /// The probes' defaults: mass = F_iso / specific tension (0.25 MPa) · density
    /// (1059.7 kg/m³) · optimal fibre length; half slow-twitch fibres.
    pub fn of(m: &crate::Muscle) -> Self {
        MuscleConstants {
            max_isometric_force: m.max_isometric_force,
            optimal_fiber_length: m.optimal_fiber_length,
            max_contraction_velocity: m.max_contraction_velocity,
            mass: m.max_isometric_force / 0.25e6 * 1059.7 * m.optimal_fiber_length,
            ratio_slow_twitch_fibers: 0.5,
        }
    }
}

/// The basal rate (W) of both probes by default: 1.2 W/kg · body mass.
pub fn basal_rate(body_mass: f64) -> f64 {
    1.2 * body_mass
}

/// `Umberger2010MuscleMetabolicsProbe`'s options (OpenSim's defaults in `Default`).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Umberger2010 {
    /// Scale of the activation-maintenance heat (1.5: aerobic conditions).
    pub aerobic_factor: f64,
    /// Slow-twitch share of the recruited fibres from the excitation (Bhargava 2004) instead of
    /// the fixed ratio.
    pub use_bhargava_recruitment_model: bool,
    /// Count the work of a lengthening fibre (negative) in the rate.
    pub include_negative_mechanical_work: bool,
    /// Keep each muscle's total rate at or above zero by raising its shortening heat.
    pub forbid_negative_total_power: bool,
    /// Keep each muscle's heat rate at or above 1 W/kg.
    pub enforce_minimum_heat_rate_per_muscle: bool,
}

impl Default for Umberger2010 {
    fn default() -> Self {
        Umberger2010 {
            aerobic_factor: 1.5,
            use_bhargava_recruitment_model: true,
            include_negative_mechanical_work: true,
            forbid_negative_total_power: true,
            enforce_minimum_heat_rate_per_muscle: true,
        }
    }
}

impl Umberger2010 {
    /// Slow-twitch share of the recruited fibres (Bhargava's recruitment when enabled).
    fn slow_twitch(&self, ratio: f64, u: f64, r: Recruitment) -> f64 {
        if !self.use_bhargava_recruitment_model {
            return ratio;
        }
        let (slow, fast) = r.shares(ratio);
        if u == 0.0 {
            1.0
        } else {
            slow / (slow + fast)
        }
    }

    /// Shortening/lengthening heat rate (W/kg) before the force-length scaling.
    fn shortening(&self, c: &MuscleConstants, s: &MuscleState, big_a: f64, slow: f64) -> f64 {
        let v_n = s.fiber_velocity / c.optimal_fiber_length;
        let alpha_fast = 153.0 / c.max_contraction_velocity;
        let alpha_slow = 100.0 / (c.max_contraction_velocity / 2.5);
        let sdot = if v_n <= 0.0 {
            let slow_rate = (-alpha_slow * v_n).min(100.0);
            let fast_rate = alpha_fast * v_n * (1.0 - slow);
            self.aerobic_factor * big_a * big_a * (slow_rate * slow - fast_rate)
        } else {
            let k = if self.include_negative_mechanical_work { 4.0 } else { 0.3 };
            self.aerobic_factor * big_a * k * alpha_slow * v_n
        };
        if s.norm_fiber_length > 1.0 {
            sdot * s.active_force_length
        } else {
            sdot
        }
    }

    /// The muscle's metabolic rate (W).
    pub fn rate(&self, c: &MuscleConstants, s: &MuscleState) -> f64 {
        self.rate_with(c, s, Recruitment::of(s.excitation))
    }

    /// [`Self::rate`] with the recruitment terms of the state's excitation given, bit for bit.
    pub fn rate_with(&self, c: &MuscleConstants, s: &MuscleState, r: Recruitment) -> f64 {
        let (u, a) = (s.excitation, s.activation);
        let big_a = if u > a { u } else { 0.5 * (u + a) };
        let slow = self.slow_twitch(c.ratio_slow_twitch_fibers, u, r);
        let unscaled = 128.0 * (1.0 - slow) + 25.0;
        let am = if s.norm_fiber_length <= 1.0 {
            self.aerobic_factor * big_a.powf(0.6) * unscaled
        } else {
            self.aerobic_factor
                * big_a.powf(0.6)
                * (0.4 * unscaled + 0.6 * unscaled * s.active_force_length)
        };
        let mut sdot = self.shortening(c, s, big_a, slow);
        let f_act = s.active_fiber_force.max(0.0);
        let v = s.fiber_velocity;
        let wdot = if self.include_negative_mechanical_work || v <= 0.0 {
            -f_act * v / c.mass
        } else {
            0.0
        };
        if self.forbid_negative_total_power && am + sdot + wdot < 0.0 {
            sdot -= am + sdot + wdot;
        }
        let mut heat = am + sdot;
        if self.enforce_minimum_heat_rate_per_muscle && heat < 1.0 {
            heat = 1.0;
        }
        (heat + wdot) * c.mass
    }
}

/// `Bhargava2004MuscleMetabolicsProbe`'s options (OpenSim's defaults in `Default`).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Bhargava2004 {
    /// Activation heat rate of slow-twitch fibres (W/kg).
    pub activation_constant_slow_twitch: f64,
    /// Activation heat rate of fast-twitch fibres (W/kg).
    pub activation_constant_fast_twitch: f64,
    /// Maintenance heat rate of slow-twitch fibres (W/kg).
    pub maintenance_constant_slow_twitch: f64,
    /// Maintenance heat rate of fast-twitch fibres (W/kg).
    pub maintenance_constant_fast_twitch: f64,
    /// Shortening heat coefficient 0.16 a·f_L·F_iso + 0.18 F shortening and 0.157 F lengthening
    /// (F the fibre force), instead of 0.25 F shortening and none lengthening.
    pub use_force_dependent_shortening_prop_constant: bool,
    /// Count the work of a lengthening fibre (negative) in the rate.
    pub include_negative_mechanical_work: bool,
    /// Keep each muscle's total rate at or above zero by raising its shortening heat.
    pub forbid_negative_total_power: bool,
    /// Keep each muscle's heat rate at or above 1 W/kg.
    pub enforce_minimum_heat_rate_per_muscle: bool,
}

impl Default for Bhargava2004 {
    fn default() -> Self {
        Bhargava2004 {
            activation_constant_slow_twitch: 40.0,
            activation_constant_fast_twitch: 133.0,
            maintenance_constant_slow_twitch: 74.0,
            maintenance_constant_fast_twitch: 111.0,
            use_force_dependent_shortening_prop_constant: false,
            include_negative_mechanical_work: true,
            forbid_negative_total_power: true,
            enforce_minimum_heat_rate_per_muscle: true,
        }
    }
}

/// The probe's default fibre-length dependence of the maintenance rate: piecewise linear
/// through (0, 0.5), (0.5, 0.5), (1, 1), (1.5, 0), (2, 0), constant outside.
pub fn maintenance_length_dependence(l_n: f64) -> f64 {
    const X: [f64; 5] = [0.0, 0.5, 1.0, 1.5, 2.0];
    const Y: [f64; 5] = [0.5, 0.5, 1.0, 0.0, 0.0];
    if l_n <= X[0] {
        return Y[0];
    }
    if l_n >= X[4] {
        return Y[4];
    }
    let k = (1..X.len()).find(|&k| l_n <= X[k]).unwrap_or(X.len() - 1);
    let t = (l_n - X[k - 1]) / (X[k] - X[k - 1]);
    Y[k - 1] + t * (Y[k] - Y[k - 1])
}

impl Bhargava2004 {
    /// The muscle's metabolic rate (W).
    pub fn rate(&self, c: &MuscleConstants, s: &MuscleState) -> f64 {
        self.rate_with(c, s, Recruitment::of(s.excitation))
    }

    /// [`Self::rate`] with the recruitment terms of the state's excitation given, bit for bit.
    pub fn rate_with(&self, c: &MuscleConstants, s: &MuscleState, r: Recruitment) -> f64 {
        let (slow, fast) = r.shares(c.ratio_slow_twitch_fibers);
        let adot = c.mass
            * (self.activation_constant_slow_twitch * slow
                + self.activation_constant_fast_twitch * fast);
        let mdot = c.mass
            * maintenance_length_dependence(s.norm_fiber_length)
            * (self.maintenance_constant_slow_twitch * slow
                + self.maintenance_constant_fast_twitch * fast);
        let v = s.fiber_velocity;
        let f_total = s.active_fiber_force + s.passive_fiber_force;
        let alpha = match (self.use_force_dependent_shortening_prop_constant, v <= 0.0) {
            (true, true) => {
                0.16 * s.activation * s.active_force_length * c.max_isometric_force + 0.18 * f_total
            }
            (true, false) => 0.157 * f_total,
            (false, true) => 0.25 * f_total,
            (false, false) => 0.0,
        };
        let mut sdot = -alpha * v;
        let wdot = if self.include_negative_mechanical_work || v <= 0.0 {
            -s.active_fiber_force * v
        } else {
            0.0
        };
        if self.forbid_negative_total_power && adot + mdot + sdot + wdot < 0.0 {
            sdot -= adot + mdot + sdot + wdot;
        }
        let mut heat = adot + mdot + sdot;
        if self.enforce_minimum_heat_rate_per_muscle && heat < c.mass {
            heat = c.mass;
        }
        heat + wdot
    }
}
