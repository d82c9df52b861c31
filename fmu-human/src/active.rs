//! The active human: the person's own joint torque tau_CNS (paper eq. 1), from an intended gait,
//! an internal-model feed-forward, a delayed joint impedance around the intention and
//! impairments (weakness, spasticity). The equations, parameters and their sources are in
//! `fmu-human/README.md` ("The active human").
//!
//! With the human's segments attached rigidly to the exoskeleton, the interaction torque is
//! `tau_int = ID(q, q', q'') - tau_CNS`: what the exoskeleton must add to the person's own
//! torque to move the person's leg along (q, q', q'').

use std::collections::VecDeque;
use std::f64::consts::PI;

use fmi2_export::{ModelError, ModelResult, Values};
use serde::{Deserialize, Serialize};

use crate::engine::Engine;
use crate::gait_fourier as fourier;
pub use crate::variables::LEGS;
use crate::variables::{ActiveParamVrs, NJ};

const S: usize = fourier::HARMONICS;

pub use crate::variables::{ActiveParams, AdaptParams};

impl ActiveParams {
    /// The parameters in `values`, with the nominal mean angle added to each joint's
    /// `intent_offset_<j>`.
    pub fn from_values(values: &Values, v: &ActiveParamVrs) -> ActiveParams {
        let mut p = ActiveParams::read(values, v);
        for (j, o) in p.offset.iter_mut().enumerate() {
            *o += fourier::XI0[j % 3];
        }
        p
    }

    /// The intended angle, velocity and acceleration of joint j at intended phase theta,
    /// moving at the person's own frequency.
    pub fn intended(&self, j: usize, theta: f64) -> [f64; 3] {
        let k = j % 3;
        let (mut f, mut f1, mut f2) = (0.0, 0.0, 0.0);
        for l in 0..S {
            let lf = (l + 1) as f64;
            let (sn, cs) = (lf * theta).sin_cos();
            let (c, d) = (fourier::C[k][l], fourier::D[k][l]);
            f += c * cs + d * sn;
            f1 += lf * (d * cs - c * sn);
            f2 -= lf * lf * (c * cs + d * sn);
        }
        let a = self.amplitude[j];
        let w = self.omega;
        [self.offset[j] + a * f, a * f1 * w, a * f2 * w * w]
    }

    /// The impedance torque of joint j around the intention: on the delayed error (sample
    /// `d`), the intrinsic share on the current one (`now`).
    fn impedance(&self, j: usize, d: &Sample, now: &Sample) -> f64 {
        let at = |x: &Sample| {
            let i = self.intended(j, x.theta[j / 3]);
            self.stiffness[j] * (i[0] - x.q[j]) + self.damping[j] * (i[1] - x.qd[j])
        };
        // The default (no intrinsic share) is the delayed law alone, bit for bit: the blend
        // would turn a -0.0 into 0.0 and carry a non-finite current sample into the result.
        if self.intrinsic == 0.0 {
            return at(d);
        }
        (1.0 - self.intrinsic) * at(d) + self.intrinsic * at(now)
    }

    /// Phase of the actual motion of `leg` as the person reads it from the hip and knee angles
    /// `q`: the nearest point of the intended hip-knee path, found by a fixed number of
    /// Gauss-Newton steps (each limited to 0.5 rad) from the phase the person expects,
    /// `start`. Velocities are not used: sampled at the communication points they carry the
    /// exoskeleton's tracking transients. Deterministic in its inputs.
    pub fn phase_of(&self, leg: usize, q: &[f64; 2], start: f64) -> f64 {
        let mut phi = start;
        for _ in 0..PHASE_ITERATIONS {
            let (mut num, mut den) = (0.0, 0.0);
            for k in 0..2 {
                let [qi, qdi, _] = self.intended(3 * leg + k, phi);
                let g = qdi / self.omega;
                num += g * (q[k] - qi);
                den += g * g;
            }
            if den > 0.0 {
                phi += (num / den).clamp(-0.5, 0.5);
            }
        }
        phi
    }
}

/// Gauss-Newton steps of the sensed-phase estimate.
const PHASE_ITERATIONS: usize = 8;

/// One sample of the kinematics the person senses, with the intended phase at that time.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Sample {
    /// Time of the sample (s).
    pub t: f64,
    /// Joint angles (rad).
    pub q: [f64; NJ],
    /// Joint velocities (rad/s).
    pub qd: [f64; NJ],
    /// Intended phase per leg at that time (rad, unwrapped).
    pub theta: [f64; LEGS],
}

impl Sample {
    fn lerp(&self, other: &Sample, t: f64) -> Sample {
        let dt = other.t - self.t;
        let w = if dt > 0.0 { ((t - self.t) / dt).clamp(0.0, 1.0) } else { 1.0 };
        let mix = |a: f64, b: f64| a + w * (b - a);
        Sample {
            t,
            q: std::array::from_fn(|j| mix(self.q[j], other.q[j])),
            qd: std::array::from_fn(|j| mix(self.qd[j], other.qd[j])),
            theta: std::array::from_fn(|s| mix(self.theta[s], other.theta[s])),
        }
    }
}

impl AdaptParams {
    /// The number of phase bins (`adaptation_bins`, declared at least 2).
    pub fn bins(&self) -> usize {
        self.bins as usize
    }

    /// The phase lead in bins, modulo the number of bins.
    pub fn lead(&self) -> usize {
        self.lead as usize % self.bins()
    }
}

/// The learned feed-forward: per joint, `bins` nodes over the own phase of its leg (node k at
/// 2 pi k / bins, linear interpolation, periodic), and the running sums of the tracking error
/// over the current stride of each leg, per node's bin. The error is kinematic (rad): the gait
/// error e = q - q_int of the delayed sample the person senses, so e = 0 where the device
/// keeps the person on their intention, and the learning does not depend on how stiff the
/// person's impedance is.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Adaptation {
    /// The rule's constants.
    pub params: AdaptParams,
    /// `u[j][k]`: the feed-forward of joint j at node k (N.m).
    pub profile: Vec<[f64; NJ]>,
    /// Per bin k: the time integral of e_j (rad) over the current stride within the bin.
    error_time: Vec<[f64; NJ]>,
    /// Per bin k and leg: the time spent in the bin in the current stride.
    time: Vec<[f64; LEGS]>,
}

/// Bin index and interpolation weight of the (unwrapped) phase in `bins` bins.
fn bin_of(phase: f64, bins: usize) -> (usize, f64) {
    let x = phase.rem_euclid(2.0 * PI) / (2.0 * PI) * bins as f64;
    let k = (x.floor() as usize).min(bins - 1);
    (k, x - k as f64)
}

impl Adaptation {
    /// The rule's start: the given profile (the internal model's feed-forward at the nodes).
    pub fn new(params: AdaptParams, profile: Vec<[f64; NJ]>) -> Adaptation {
        let b = params.bins();
        Adaptation { params, profile, error_time: vec![[0.0; NJ]; b], time: vec![[0.0; LEGS]; b] }
    }

    /// The learned feed-forward of joint j at its leg's phase `phase`.
    pub fn feed_forward(&self, j: usize, phase: f64) -> f64 {
        let b = self.params.bins();
        let (k, w) = bin_of(phase, b);
        (1.0 - w) * self.profile[k][j] + w * self.profile[(k + 1) % b][j]
    }

    /// Adds the gait error `e` (rad, per joint) of `leg`, held for `h` at its
    /// own phase `phase`, to the bin the phase lies in.
    pub fn record(&mut self, leg: usize, phase: f64, e: &[f64; NJ], h: f64) {
        let (k, _) = bin_of(phase, self.params.bins());
        for j in 3 * leg..3 * leg + 3 {
            self.error_time[k][j] += h * e[j];
        }
        self.time[k][leg] += h;
    }

    /// The end of a stride of `leg`: node k learns u <- f u - g e with e the stride's smoothed
    /// time-mean error at bin k + lead (modulo the bins, [`Adaptation::stride_errors`]); a
    /// node with no error there keeps its value. The sums restart.
    pub fn end_stride(&mut self, leg: usize) {
        let AdaptParams { retention: f, rate: g, .. } = self.params;
        let (b, lead) = (self.params.bins(), self.params.lead());
        let errors = self.stride_errors(leg);
        for k in 0..b {
            if let Some(e) = errors[(k + lead) % b] {
                for (j, e) in (3 * leg..3 * leg + 3).zip(e) {
                    self.profile[k][j] = f * self.profile[k][j] - g * e;
                }
            }
        }
        for k in 0..b {
            self.error_time[k][3 * leg..3 * leg + 3].fill(0.0);
            self.time[k][leg] = 0.0;
        }
    }

    /// The stride's mean error of `leg`'s joints per bin, smoothed over the bins: the error's
    /// time integral and the time, each filtered `smoothing` times by the periodic binomial
    /// kernel (1/4, 1/2, 1/4), then divided (a zero-phase low-pass of the error over the
    /// phase, gain cos(pi h / bins)^(2 smoothing) at harmonic h); None where no time is left.
    fn stride_errors(&self, leg: usize) -> Vec<Option<[f64; 3]>> {
        let b = self.params.bins();
        let mut rows: Vec<[f64; 4]> = (0..b)
            .map(|k| {
                let e = &self.error_time[k][3 * leg..3 * leg + 3];
                [e[0], e[1], e[2], self.time[k][leg]]
            })
            .collect();
        for _ in 0..self.params.smoothing {
            rows = (0..b)
                .map(|k| {
                    let (l, c, r) = (&rows[(k + b - 1) % b], &rows[k], &rows[(k + 1) % b]);
                    std::array::from_fn(|i| 0.25 * l[i] + 0.5 * c[i] + 0.25 * r[i])
                })
                .collect();
        }
        let mean = |r: &[f64; 4]| (r[3] > 0.0).then(|| [r[0] / r[3], r[1] / r[3], r[2] / r[3]]);
        rows.iter().map(mean).collect()
    }

    /// Whether the profile and the sums are finite (a restored state must be).
    pub fn is_finite(&self) -> bool {
        let rows = self.profile.iter().chain(&self.error_time);
        let finite = rows.flatten().chain(self.time.iter().flatten()).all(|x| x.is_finite());
        finite && self.profile.len() == self.params.bins() && self.time.len() == self.params.bins()
    }
}

/// What the active human outputs at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ActiveOutputs {
    /// The person's own joint torque (N·m).
    pub tau_cns: [f64; NJ],
    /// The intended joint angles (rad).
    pub intent_q: [f64; NJ],
    /// Intended phase per leg (rad, unwrapped).
    pub theta: [f64; LEGS],
    /// Its rate: own frequency plus entrainment (rad/s).
    pub rate: [f64; LEGS],
    /// Phase of the actual motion per leg as the person senses it, delayed (rad).
    pub sensed: [f64; LEGS],
}

/// The active human's state: the intended phases and the sensed history the delay reads.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ActiveState {
    /// The person's parameters.
    pub params: ActiveParams,
    /// Intended phase per leg, unwrapped.
    pub theta: [f64; LEGS],
    /// Time of the current input sample: the end of the last step; None before the first.
    pub t_now: Option<f64>,
    /// Committed samples, oldest first: the one at or before `t_now - delay` and all later.
    pub history: VecDeque<Sample>,
    /// The adapting person's learned feed-forward (`adaptation_person`); None: the fixed
    /// internal model.
    pub adaptation: Option<Adaptation>,
}

/// x wrapped into (-pi, pi].
fn wrap(x: f64) -> f64 {
    let y = x.rem_euclid(2.0 * PI);
    if y > PI {
        y - 2.0 * PI
    } else {
        y
    }
}

/// Continuous dead zone: sign(x) max(|x| - threshold, 0).
fn dead_zone(x: f64, threshold: f64) -> f64 {
    let m = (x.abs() - threshold).max(0.0);
    if x < 0.0 {
        -m
    } else {
        m
    }
}

impl ActiveState {
    /// The state at the start: intended phases at `phi0`, no history, no adaptation.
    pub fn new(params: ActiveParams) -> Self {
        let history = VecDeque::new();
        ActiveState { theta: params.phi0, params, t_now: None, history, adaptation: None }
    }

    /// The intended angles, velocities and accelerations of every joint at the phases theta.
    fn intended_kinematics(&self, theta: &[f64; LEGS]) -> [[f64; NJ]; 3] {
        let mut kin = [[0.0; NJ]; 3];
        for j in 0..NJ {
            let i = self.params.intended(j, theta[j / 3]);
            for (k, row) in kin.iter_mut().enumerate() {
                row[j] = i[k];
            }
        }
        kin
    }

    /// The internal model's feed-forward at the nodes of a profile of `bins` bins: at node k,
    /// each leg's joints from the inverse dynamics of the intended gait with that leg at phase
    /// 2 pi k / bins and the other leg at its initial phase difference (phi0) from it.
    pub fn internal_model_profile(
        &self,
        engine: &mut Engine,
        bins: usize,
    ) -> ModelResult<Vec<[f64; NJ]>> {
        let phi0 = self.params.phi0;
        let mut profile = vec![[0.0; NJ]; bins];
        for (k, node) in profile.iter_mut().enumerate() {
            let phase = 2.0 * PI * k as f64 / bins as f64;
            for leg in 0..LEGS {
                let theta = std::array::from_fn(|s| phase + phi0[s] - phi0[leg]);
                let kin = self.intended_kinematics(&theta);
                let ff = engine
                    .evaluate(&kin[0], &kin[1], &kin[2])
                    .map_err(|e| ModelError::error(format!("adapting person, profile: {e}")))?;
                node[3 * leg..3 * leg + 3].copy_from_slice(&ff[3 * leg..3 * leg + 3]);
            }
        }
        Ok(profile)
    }

    fn current(&self, q: &[f64; NJ], qd: &[f64; NJ]) -> Sample {
        Sample { t: self.t_now.unwrap_or(0.0), q: *q, qd: *qd, theta: self.theta }
    }

    /// The sensed sample at time `now - delay`, linearly interpolated between the samples
    /// received (the current inputs are the newest); before the first sample, the first.
    fn delayed(&self, now: &Sample) -> Sample {
        let t = now.t - self.params.delay;
        if self.t_now.is_none() || t >= now.t {
            return *now;
        }
        let mut later = now;
        for s in self.history.iter().rev() {
            if s.t <= t {
                return s.lerp(later, t);
            }
            later = s;
        }
        Sample { t, ..*later }
    }

    /// Sensed phase of each leg at the current time: the phase of the delayed sample, carried
    /// forward over the delay at the person's own frequency.
    fn sensed(&self, d: &Sample) -> [f64; LEGS] {
        let p = &self.params;
        std::array::from_fn(|s| {
            let q = [d.q[3 * s], d.q[3 * s + 1]];
            p.phase_of(s, &q, d.theta[s]) + p.omega * p.delay
        })
    }

    /// tau_CNS and the intention at the current inputs (q, q'), with the engine for the
    /// feed-forward's inverse dynamics.
    pub fn outputs(
        &self,
        engine: &mut Engine,
        q: &[f64; NJ],
        qd: &[f64; NJ],
    ) -> ModelResult<ActiveOutputs> {
        let p = &self.params;
        let now = self.current(q, qd);
        let d = self.delayed(&now);
        let ff_kin = self.intended_kinematics(&self.theta);
        let mut out =
            ActiveOutputs { theta: self.theta, intent_q: ff_kin[0], ..Default::default() };
        let ff = match &self.adaptation {
            Some(a) => std::array::from_fn(|j| a.feed_forward(j, self.theta[j / 3])),
            None => engine
                .evaluate(&ff_kin[0], &ff_kin[1], &ff_kin[2])
                .map_err(|e| ModelError::error(format!("active human, feed-forward: {e}")))?,
        };
        for j in 0..NJ {
            let fb = p.impedance(j, &d, &now);
            let reflex = -p.spasticity_gain[j] * dead_zone(d.qd[j], p.spasticity_threshold[j]);
            out.tau_cns[j] = p.strength[j] * (ff[j] + fb) + reflex;
        }
        out.sensed = self.sensed(&d);
        for s in 0..LEGS {
            out.rate[s] = p.omega + p.entrainment * (out.sensed[s] - self.theta[s]).sin();
        }
        Ok(out)
    }

    /// The state after a step from t to t + h with the inputs (q, q') held: the sample at t
    /// joins the history and the intended phases advance. Pure: the caller commits.
    pub fn stepped(&self, t: f64, h: f64, q: &[f64; NJ], qd: &[f64; NJ]) -> ActiveState {
        let mut next = self.clone();
        next.step(t, h, q, qd);
        next
    }

    /// [`ActiveState::stepped`] in place.
    pub fn step(&mut self, t: f64, h: f64, q: &[f64; NJ], qd: &[f64; NJ]) {
        let theta = self.theta;
        self.t_now = Some(t);
        let now = self.current(q, qd);
        let d = self.delayed(&now);
        let sensed = self.sensed(&d);
        self.learn(h, &d);
        let p = &self.params;
        // Between sensory updates the person predicts the actual phase to advance at the own
        // frequency, so the phase error e = theta - sensed obeys e' = -k sin(e), solved exactly.
        let decay = (-p.entrainment * h).exp();
        for s in 0..LEGS {
            let e0 = wrap(theta[s] - sensed[s]);
            let e1 = 2.0 * ((0.5 * e0).tan() * decay).atan();
            self.theta[s] = theta[s] + p.omega * h + (e1 - e0);
            let wrapped = (self.theta[s] / (2.0 * PI)).floor() > (theta[s] / (2.0 * PI)).floor();
            if let (true, Some(a)) = (wrapped, self.adaptation.as_mut()) {
                a.end_stride(s);
            }
        }
        self.history.push_back(now);
        // Keep the newest sample at or before the earliest time a later evaluation can read.
        let horizon = t + h - p.delay;
        while self.history.len() > 1 && self.history[1].t <= horizon {
            self.history.pop_front();
        }
        self.t_now = Some(t + h);
    }
}

impl ActiveState {
    /// The adapting person records the gait error of the step (held for `h`): e = q - q_int of
    /// the delayed sample `d`, the motion as the person senses it against their intention at
    /// that time.
    fn learn(&mut self, h: f64, d: &Sample) {
        let Some(mut a) = self.adaptation.take() else {
            return;
        };
        let e = std::array::from_fn(|j| d.q[j] - self.params.intended(j, d.theta[j / 3])[0]);
        for s in 0..LEGS {
            a.record(s, self.theta[s], &e, h);
        }
        self.adaptation = Some(a);
    }
}

/// Parameters of a healthy active human for the unit tests.
#[cfg(test)]
pub(crate) fn test_params() -> ActiveParams {
    ActiveParams {
        active: true,
        omega: 1.3,
        amplitude: [1.0; NJ],
        offset: std::array::from_fn(|j| fourier::XI0[j % 3]),
        phi0: [0.0, PI],
        entrainment: 0.5,
        stiffness: [50.0; NJ],
        damping: [3.0; NJ],
        strength: [1.0; NJ],
        delay: 0.04,
        intrinsic: 0.0,
        spasticity_gain: [0.0; NJ],
        spasticity_threshold: [0.5; NJ],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    use super::test_params as params;

    #[test]
    fn the_sensed_phase_of_the_intended_gait_is_its_phase() {
        let p = params();
        // From an expectation up to a quarter radian off, the estimate lands on the phase itself,
        // or, where the path nearly stands still (terminal swing into heel strike), on a phase
        // whose intended angles are within 0.03 rad of the actual ones.
        let mut exact = 0;
        for leg in 0..LEGS {
            for i in 0..64 {
                let th = 2.0 * PI * i as f64 / 64.0;
                let at = |phi: f64| [p.intended(3 * leg, phi)[0], p.intended(3 * leg + 1, phi)[0]];
                let q = at(th);
                for off in [-0.25, -0.1, 0.1, 0.25] {
                    let est = p.phase_of(leg, &q, th + off);
                    let e = at(est);
                    let dist = ((e[0] - q[0]).powi(2) + (e[1] - q[1]).powi(2)).sqrt();
                    assert!(dist < 0.03, "phase {th} from {off} off: {est}, {dist} rad away");
                    exact += usize::from(wrap(est - th).abs() < 1e-6);
                }
            }
        }
        assert!(exact >= 4 * 2 * 64 * 9 / 10, "exact in {exact} of {} cases", 4 * 2 * 64);
    }

    #[test]
    fn the_intended_derivatives_are_those_of_the_angle_in_time() {
        let p = params();
        let (th, dt) = (1.1, 1e-6);
        let a = p.intended(1, th - p.omega * dt);
        let b = p.intended(1, th + p.omega * dt);
        let m = p.intended(1, th);
        assert!(((b[0] - a[0]) / (2.0 * dt) - m[1]).abs() < 1e-6);
        assert!(((b[1] - a[1]) / (2.0 * dt) - m[2]).abs() < 1e-5);
    }

    #[test]
    fn the_phase_error_decays_at_the_entrainment_rate_and_steps_compose() {
        let p = params();
        // The actual motion sits still at the nominal hip pose of phase 0 (sensed phase fixed
        // apart from the prediction), intention 1 rad ahead.
        let mut s = ActiveState::new(p.clone());
        s.theta = [1.0, 1.0 + PI];
        let one = s.stepped(0.0, 0.2, &[0.0; NJ], &[0.0; NJ]);
        let two = s.stepped(0.0, 0.1, &[0.0; NJ], &[0.0; NJ]);
        assert!(one.theta[0].is_finite() && two.theta[0].is_finite());
        // Phase advance is the own frequency plus the error's exact decay.
        let sensed = s.sensed(&s.delayed(&s.current(&[0.0; NJ], &[0.0; NJ])))[0];
        let e0 = wrap(1.0 - sensed);
        let e1 = 2.0 * ((0.5 * e0).tan() * (-0.5f64 * 0.2).exp()).atan();
        assert!((one.theta[0] - (1.0 + 1.3 * 0.2 + e1 - e0)).abs() < 1e-12);
        assert!(e1.abs() < e0.abs());
    }

    #[test]
    fn the_delay_interpolates_the_history_and_the_history_stays_short() {
        let p = params();
        let mut s = ActiveState::new(p);
        for k in 0..50 {
            let x = k as f64 * 0.01;
            s = s.stepped(x, 0.01, &[x; NJ], &[0.0; NJ]);
        }
        // At t = 0.5 with the current input 0.5, the delayed angle is q(0.46) = 0.46.
        let d = s.delayed(&s.current(&[0.5; NJ], &[0.0; NJ]));
        assert!((d.q[0] - 0.46).abs() < 1e-12, "{}", d.q[0]);
        assert!(s.history.len() <= 6, "history of {} samples", s.history.len());
    }

    #[test]
    fn the_intrinsic_share_of_the_impedance_acts_on_the_current_error() {
        let mut p = params();
        let (j, theta) = (1, [0.7, 0.7 + PI]);
        let d = Sample { t: 0.0, q: [0.1; NJ], qd: [0.5; NJ], theta };
        let now = Sample { t: 0.04, q: [0.3; NJ], qd: [-0.2; NJ], theta };
        let i = p.intended(j, theta[0]);
        let at = |x: &Sample| 50.0 * (i[0] - x.q[j]) + 3.0 * (i[1] - x.qd[j]);
        assert_eq!(p.impedance(j, &d, &now), at(&d));
        p.intrinsic = 1.0;
        assert!((p.impedance(j, &d, &now) - at(&now)).abs() < 1e-12);
        p.intrinsic = 0.7;
        assert!((p.impedance(j, &d, &now) - (0.3 * at(&d) + 0.7 * at(&now))).abs() < 1e-12);
    }

    #[test]
    fn spasticity_resists_stretch_beyond_the_threshold_only() {
        assert_eq!(dead_zone(0.3, 0.5), 0.0);
        assert!((dead_zone(1.5, 0.5) - 1.0).abs() < 1e-15);
        assert!((dead_zone(-1.5, 0.5) + 1.0).abs() < 1e-15);
    }
}
