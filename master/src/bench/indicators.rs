//! The benchmark's performance indicators, computed only from the human's and the
//! exoskeleton's recorded outputs (never the controller's). One implementation, used by
//! `cosim-master bench` and by `exo_cosim.bench`; `docs/benchmark.md` defines each one.

use super::signal::{self, CYCLE_BINS};
use exo_conventions::{fourier, JOINTS};

/// Six series, one per joint in [`JOINTS`] order.
pub type Joints = [Vec<f64>; 6];

/// What the indicators read from one run.
#[derive(Clone, Debug, Default)]
pub struct Motion {
    /// The sample times (s).
    pub time: Vec<f64>,
    /// The exoskeleton's joint angles, velocities and accelerations, and its motor torques.
    pub q: Joints,
    /// The exoskeleton's joint velocities (rad/s).
    pub qd: Joints,
    /// The exoskeleton's joint accelerations (rad/s²).
    pub qdd: Joints,
    /// The exoskeleton's motor torques (N·m).
    pub tau_motor: Joints,
    /// The human's interaction torque and own (CNS) torque.
    pub tau_int: Joints,
    /// The human's own (CNS) torque (N·m).
    pub tau_cns: Joints,
    /// The human's own joint angles when it hangs in compliant straps (`human.q_h_*`); `None`
    /// for a rigid coupling, where they are the exoskeleton's. The gait indicators and the
    /// recovery read these (the person's motion); the device and safety ones `q`.
    pub person_q: Option<Joints>,
    /// The active human's intended joint angles (`human.intent_q_*`); `None` for a passive
    /// human, whose intention is the normative gait.
    pub intent: Option<Joints>,
    /// The compliant straps' force components (x, y), one pair per strap; `None` for a rigid
    /// coupling.
    pub straps: Option<Vec<[Vec<f64>; 2]>>,
    /// The person's cadence (strides per second).
    pub cadence_hz: f64,
    /// The actuator saturation (N·m) and the joint limits (rad) of hip, knee and ankle.
    pub tau_max: f64,
    /// The joint limits (rad), lower and upper, of hip, knee and ankle.
    pub limits: [[f64; 2]; 3],
    /// The perturbation's start and stop times (s), if the run has one.
    pub perturbation: Option<[f64; 2]>,
    /// With the human's muscle layer on: Σa² (`human.effort`) and the Umberger 2010
    /// metabolic rate (`human.metabolic_rate`, W) at each sample; `None` without it.
    pub muscles: Option<[Vec<f64>; 2]>,
}

/// The thresholds of the indicators and of the failure checks (the suite's `[settings]`).
#[derive(Clone, Debug, PartialEq)]
pub struct Settings {
    /// Indicators are computed over `t >= settle` (s).
    pub settle: f64,
    /// "Near a joint limit" is within this of it (rad; 2°).
    pub near_limit: f64,
    /// A perturbed run has recovered when every joint is within this (rad) of its
    /// pre-perturbation stride for a whole stride.
    pub recovery_tolerance: f64,
    /// A run whose |τ_int| exceeds this anywhere (N·m) has failed.
    pub max_tau_int: f64,
    /// A run whose joint angle passes a limit by more than this (rad) has failed.
    pub max_limit_overshoot: f64,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            settle: 2.0,
            near_limit: 2f64.to_radians(),
            recovery_tolerance: 0.05,
            max_tau_int: 300.0,
            max_limit_overshoot: 5f64.to_radians(),
        }
    }
}

/// The muscle-level indicators: the time means of Σa² and of the metabolic rate, empty
/// unless the run has the human's muscle layer on.
pub const MUSCLE: [&str; 2] = ["sum_a2", "metabolic_rate"];

/// The person's own effort at the end of a run is taken over its last this many seconds
/// (`rms_tau_cns_end`; what an adapting person does once adapted).
pub const END_WINDOW: f64 = 5.0;

/// The indicator names, in the order [`compute`] returns them.
pub fn names() -> Vec<String> {
    let mut n: Vec<String> =
        ["gait_rmse", "gait_corr", "cadence_error", "step_time_si", "rom_si", "rms_tau_int"]
            .map(String::from)
            .into();
    n.extend(JOINTS.iter().map(|j| format!("rms_tau_int_{j}")));
    n.push("peak_tau_int".into());
    n.extend(JOINTS.iter().map(|j| format!("peak_tau_int_{j}")));
    n.extend(
        ["rms_strap_force", "peak_strap_force", "rms_tau_cns", "rms_tau_cns_end"].map(String::from),
    );
    n.extend(MUSCLE.map(String::from));
    n.extend(
        [
            "rms_tau_motor",
            "positive_work",
            "time_at_torque_limit",
            "time_near_joint_limit",
            "peak_jerk",
            "recovery_time",
        ]
        .map(String::from),
    );
    n
}

/// A run's indicators (one per [`names`], `None` where it does not apply) and why it failed
/// the checks, if it did.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Scores {
    /// One value per indicator of [`names`], `None` where it does not apply.
    pub values: Vec<Option<f64>>,
    /// Why the run failed the checks, `None` when it passed.
    pub failure: Option<String>,
}

impl Scores {
    /// The value of indicator `name`.
    pub fn get(&self, name: &str) -> Option<f64> {
        names().iter().position(|n| n == name).and_then(|i| self.values[i])
    }
}

/// The indicators of `m`.
pub fn compute(m: &Motion, s: &Settings) -> Scores {
    let from = m.time.partition_point(|&t| t < s.settle - 1e-9);
    let w = Window { t: &m.time[from..], from };
    let mut v: Vec<Option<f64>> = gait(m, &w).into_iter().map(Some).collect();
    let (int, cns) = (tails(&m.tau_int, from), tails(&m.tau_cns, from));
    let rms: Vec<f64> = int.iter().map(|x| signal::rms(x)).collect();
    let peak: Vec<f64> = int.iter().map(|x| signal::peak_abs(x)).collect();
    v.push(Some(rms.iter().sum()));
    v.extend(rms.iter().map(|&x| Some(x)));
    v.push(Some(peak.iter().fold(0.0, |a: f64, &b| a.max(b))));
    v.extend(peak.iter().map(|&x| Some(x)));
    let (strap_rms, strap_peak) = straps(m, from);
    v.extend([strap_rms, strap_peak, Some(cns.iter().map(|x| signal::rms(x)).sum())]);
    let end = m.time.partition_point(|&t| t < m.time.last().unwrap_or(&0.0) - END_WINDOW - 1e-9);
    v.push(Some(tails(&m.tau_cns, end.max(from)).iter().map(|x| signal::rms(x)).sum()));
    match &m.muscles {
        Some(series) => v.extend(series.iter().map(|x| Some(signal::mean(w.of(x))))),
        None => v.extend(MUSCLE.map(|_| None)),
    }
    v.extend(device(m, &w, s).map(Some));
    v.push(Some(peak_jerk(m, &w)));
    v.push(recovery_time(m, &w, s));
    // An indicator that is undefined for this motion (NaN) is missing, not a number.
    let values = v.into_iter().map(|x| x.filter(|x| x.is_finite())).collect();
    Scores { values, failure: failure(m, s) }
}

/// Each series from sample `from` on.
pub(crate) fn tails(x: &[Vec<f64>], from: usize) -> Vec<&[f64]> {
    x.iter().map(|x| &x[from.min(x.len())..]).collect()
}

impl Motion {
    /// The person's joint angles: their own in compliant straps, else the exoskeleton's.
    pub fn person(&self) -> &Joints {
        self.person_q.as_ref().unwrap_or(&self.q)
    }
}

/// The indicators' window: its times and the index of its first sample in the run.
struct Window<'a> {
    t: &'a [f64],
    from: usize,
}

impl Window<'_> {
    fn of<'b>(&self, x: &'b [f64]) -> &'b [f64] {
        &x[self.from.min(x.len())..]
    }

    /// Sample durations: `t[i + 1] - t[i]`, the last sample's as the one before.
    fn dt(&self, i: usize) -> f64 {
        match (self.t.get(i), self.t.get(i + 1)) {
            (Some(a), Some(b)) => b - a,
            _ if i > 0 => self.t[i] - self.t[i - 1],
            _ => 0.0,
        }
    }
}

/// The normative gait's cycle of leg joint `k` (hip, knee, ankle), from that leg's heel
/// strike: exo-conventions' Fourier fit of Winter's data.
pub fn normative_cycle(k: usize) -> Vec<f64> {
    let at = |theta: f64| {
        let mut f = fourier::XI0[k];
        for l in 0..fourier::HARMONICS {
            let (sn, cs) = (((l + 1) as f64) * theta).sin_cos();
            f += fourier::C[k][l] * cs + fourier::D[k][l] * sn;
        }
        f
    };
    let bins = 0..CYCLE_BINS;
    bins.map(|b| at(2.0 * std::f64::consts::PI * b as f64 / CYCLE_BINS as f64)).collect()
}

/// A leg's stride events from its hip angle: upward crossings of the middle of its range over
/// the window, with a hysteresis `band` (a tenth of the reference hip's range).
fn leg_events(t: &[f64], hip: &[f64], band: f64) -> Vec<f64> {
    let lo = hip.iter().fold(f64::INFINITY, |a, &b| a.min(b));
    signal::upward_crossings(t, hip, lo + 0.5 * range(hip), band)
}

/// The mean cycle of a joint over its leg's strides; a leg without a whole stride (one that
/// does not walk) has the constant cycle of its mean angle.
fn cycle_or_still(t: &[f64], x: &[f64], events: &[f64]) -> Vec<f64> {
    signal::mean_cycle(t, x, events).unwrap_or_else(|| vec![signal::mean(x); CYCLE_BINS])
}

/// The reference cycles: the intention's own strides for an active human, else the
/// normative gait.
fn reference_cycles(m: &Motion, w: &Window) -> Vec<Vec<f64>> {
    let Some(intent) = &m.intent else {
        return (0..6).map(|j| normative_cycle(j % 3)).collect();
    };
    let band = 0.1 * range(&normative_cycle(0));
    let events: Vec<Vec<f64>> = [0, 3].map(|h| leg_events(w.t, w.of(&intent[h]), band)).into();
    (0..6).map(|j| cycle_or_still(w.t, w.of(&intent[j]), &events[j / 3])).collect()
}

fn range(x: &[f64]) -> f64 {
    let hi = x.iter().fold(f64::NEG_INFINITY, |a, &b| a.max(b));
    hi - x.iter().fold(f64::INFINITY, |a, &b| a.min(b))
}

/// A run's mean gait cycles ([`CYCLE_BINS`] bins from each leg's stride event) and the
/// reference's, shifted onto them by the phase alignment; each leg's stride events.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Cycles {
    /// The person's mean cycle per joint, in [`JOINTS`] order.
    pub measured: Vec<Vec<f64>>,
    /// The reference's cycle per joint, shifted per leg onto the measured one.
    pub reference: Vec<Vec<f64>>,
    /// Each leg's stride events (s): right, left.
    pub events: [Vec<f64>; 2],
}

/// The gait cycles of `m` over `t >= settle` against the person's intended gait.
pub fn cycles(m: &Motion, settle: f64) -> Cycles {
    let from = m.time.partition_point(|&t| t < settle - 1e-9);
    cycles_in(m, &Window { t: &m.time[from..], from })
}

fn cycles_in(m: &Motion, w: &Window) -> Cycles {
    let reference = reference_cycles(m, w);
    let band = 0.1 * range(&reference[0]);
    let q = m.person();
    let events: [Vec<f64>; 2] = [0, 3].map(|h| leg_events(w.t, w.of(&q[h]), band));
    let measured: Vec<Vec<f64>> =
        (0..6).map(|j| cycle_or_still(w.t, w.of(&q[j]), &events[j / 3])).collect();
    let mut aligned = reference.clone();
    for leg in [0..3, 3..6] {
        let shift = signal::best_shift(
            &tails(&measured[leg.clone()], 0),
            &tails(&reference[leg.clone()], 0),
        );
        for j in leg {
            aligned[j] = signal::rotate(&reference[j], shift);
        }
    }
    Cycles { measured, reference: aligned, events }
}

/// gait_rmse, gait_corr, cadence_error, step_time_si, rom_si.
fn gait(m: &Motion, w: &Window) -> [f64; 5] {
    let Cycles { measured, reference, events } = cycles_in(m, w);
    let (mut sq, mut corr) = (0.0, 0.0);
    for (a, r) in measured.iter().zip(&reference) {
        sq += a.iter().zip(r).map(|(a, b)| (a - b).powi(2)).sum::<f64>();
        corr += signal::correlation(a, r) / 6.0;
    }
    let rmse = (sq / (6 * CYCLE_BINS) as f64).sqrt();
    let strides: Vec<f64> = events.iter().flat_map(|e| e.windows(2).map(|p| p[1] - p[0])).collect();
    let cadence = if strides.is_empty() { 0.0 } else { 1.0 / signal::mean(&strides) };
    let cadence_error = (cadence - m.cadence_hz).abs() / m.cadence_hz;
    let rom = |j: usize| {
        let r = signal::stride_ranges(w.t, w.of(&m.person()[j]), &events[j / 3]);
        if r.is_empty() {
            range(w.of(&m.person()[j]))
        } else {
            signal::mean(&r)
        }
    };
    let rom_si = (0..3).map(|k| signal::symmetry_index(rom(k), rom(k + 3))).sum::<f64>() / 3.0;
    [rmse, corr, cadence_error, step_time_si(&events[0], &events[1]), rom_si]
}

/// The symmetry index of the step times: a right step ends at a right event and starts at
/// the left event before it, and the other way round. NaN without a step of each side.
fn step_time_si(right: &[f64], left: &[f64]) -> f64 {
    let steps = |to: &[f64], from: &[f64]| -> Vec<f64> {
        let before = |t: f64| from.iter().rev().find(|&&f| f < t).map(|f| t - f);
        to.iter().filter_map(|&t| before(t)).collect()
    };
    let (r, l) = (steps(right, left), steps(left, right));
    if r.is_empty() || l.is_empty() {
        return f64::NAN;
    }
    signal::symmetry_index(signal::mean(&r), signal::mean(&l))
}

/// RMS and peak of the straps' force magnitudes over the window, every strap pooled.
fn straps(m: &Motion, from: usize) -> (Option<f64>, Option<f64>) {
    let Some(straps) = &m.straps else { return (None, None) };
    let mag: Vec<f64> = straps
        .iter()
        .flat_map(|[x, y]| x[from..].iter().zip(&y[from..]).map(|(a, b)| a.hypot(*b)))
        .collect();
    (Some(signal::rms(&mag)), Some(signal::peak_abs(&mag)))
}

/// rms_tau_motor, positive_work, time_at_torque_limit, time_near_joint_limit.
fn device(m: &Motion, w: &Window, s: &Settings) -> [f64; 4] {
    let rms = m.tau_motor.iter().map(|x| signal::rms(w.of(x))).sum();
    let (mut work, mut at_limit, mut near) = (0.0, 0.0, 0.0);
    for i in 0..w.t.len() {
        let (k, dt) = (w.from + i, w.dt(i));
        let power = (0..6).map(|j| (m.tau_motor[j][k] * m.qd[j][k]).max(0.0)).sum::<f64>();
        work += power * dt;
        if (0..6).any(|j| m.tau_motor[j][k].abs() >= 0.999 * m.tau_max) {
            at_limit += dt;
        }
        let close = |j: usize| {
            let [lo, hi] = m.limits[j % 3];
            m.q[j][k] <= lo + s.near_limit || m.q[j][k] >= hi - s.near_limit
        };
        if (0..6).any(close) {
            near += dt;
        }
    }
    [rms, work, at_limit, near]
}

/// The largest |d qdd / dt| of any joint over the window (rad/s³).
fn peak_jerk(m: &Motion, w: &Window) -> f64 {
    let mut peak: f64 = 0.0;
    for x in &m.qdd {
        for i in 1..w.t.len() {
            let (k, dt) = (w.from + i, w.t[i] - w.t[i - 1]);
            peak = peak.max(((x[k] - x[k - 1]) / dt).abs());
        }
    }
    peak
}

/// Seconds from the end of the perturbation until every joint is back within
/// `recovery_tolerance` of its motion one or more whole strides earlier, before the
/// perturbation, and stays there for a stride. The stride is the mean right-hip stride before
/// the perturbation (the person's cadence if there is none). A run that does not recover
/// scores the time to its end. `None` without a perturbation.
fn recovery_time(m: &Motion, w: &Window, s: &Settings) -> Option<f64> {
    let [start, stop] = m.perturbation?;
    let before: Vec<f64> = {
        let band = 0.1 * range(&normative_cycle(0));
        let e = leg_events(w.t, w.of(&m.person()[0]), band);
        e.into_iter().filter(|&t| t < start).collect()
    };
    let stride = match before.len() {
        0 | 1 => 1.0 / m.cadence_hz,
        n => (before[n - 1] - before[0]) / (n - 1) as f64,
    };
    let t = &m.time;
    let deviation = |at: f64| {
        let back = stride * ((at - start) / stride).floor().max(0.0) + stride;
        let q = |j: usize, x: f64| signal::interp(t, &m.person()[j], x);
        (0..6).map(|j| (q(j, at) - q(j, at - back)).abs()).fold(0.0, f64::max)
    };
    let end = *t.last()?;
    let mut since: Option<f64> = None;
    for &at in t.iter().filter(|&&x| x >= stop) {
        match (deviation(at) <= s.recovery_tolerance, since) {
            (true, None) => since = Some(at),
            (true, Some(r)) if at - r >= stride => return Some(r - stop),
            (false, _) => since = None,
            _ => {}
        }
    }
    Some(end - stop)
}

/// Why the run failed: a non-finite value, |τ_int| beyond the bound, a joint past its limit.
fn failure(m: &Motion, s: &Settings) -> Option<String> {
    let series = [("q", &m.q), ("qd", &m.qd), ("tau_int", &m.tau_int), ("tau_motor", &m.tau_motor)];
    for (what, x) in series {
        for (j, x) in x.iter().enumerate() {
            if let Some(i) = x.iter().position(|v| !v.is_finite()) {
                return Some(format!("{what}_{} is {} at t = {} s", JOINTS[j], x[i], m.time[i]));
            }
        }
    }
    for (j, x) in m.tau_int.iter().enumerate() {
        if let Some(i) = x.iter().position(|v| v.abs() > s.max_tau_int) {
            return Some(format!(
                "|tau_int_{}| = {:.1} N·m at t = {} s, above the bound of {} N·m",
                JOINTS[j],
                x[i].abs(),
                m.time[i],
                s.max_tau_int
            ));
        }
    }
    for (j, x) in m.q.iter().enumerate() {
        let [lo, hi] = m.limits[j % 3];
        let (lo, hi) = (lo - s.max_limit_overshoot, hi + s.max_limit_overshoot);
        if let Some(i) = x.iter().position(|&v| v < lo || v > hi) {
            return Some(format!(
                "q_{} = {:.3} rad at t = {} s, beyond its limit by more than {:.3} rad",
                JOINTS[j], x[i], m.time[i], s.max_limit_overshoot
            ));
        }
    }
    None
}

#[cfg(test)]
#[path = "indicator_tests.rs"]
mod tests;
