//! `--timing`: a slave wrapper that counts the time spent in FMU calls, and the report.

use crate::slave::{Slave, Status};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

/// Wraps a slave to add the time spent in its calls to a shared counter.
struct Timed {
    inner: Box<dyn Slave>,
    /// Nanoseconds inside calls, and the number of calls (shared by all slaves).
    spent: Arc<AtomicU64>,
    calls: Arc<AtomicU64>,
}

macro_rules! timed {
    ($self:ident, $call:expr) => {{
        let t0 = Instant::now();
        let r = $call;
        $self.spent.fetch_add(t0.elapsed().as_nanos() as u64, Ordering::Relaxed);
        $self.calls.fetch_add(1, Ordering::Relaxed);
        r
    }};
}

/// What timing one call costs: (the whole `Instant::now()` + `elapsed()` pair, the part of it
/// that lands inside the measured interval). The report takes both out of the figures.
fn timer_cost() -> (Duration, Duration) {
    let n = 20_000u32;
    let mut inside = Duration::ZERO;
    let t0 = Instant::now();
    for _ in 0..n {
        let t = Instant::now();
        inside += t.elapsed();
    }
    (t0.elapsed() / n, std::hint::black_box(inside) / n)
}

impl Slave for Timed {
    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Status {
        timed!(self, self.inner.setup_experiment(start, stop))
    }
    fn enter_initialization_mode(&mut self) -> Status {
        timed!(self, self.inner.enter_initialization_mode())
    }
    fn exit_initialization_mode(&mut self) -> Status {
        timed!(self, self.inner.exit_initialization_mode())
    }
    fn set_real(&mut self, vr: &[u32], v: &[f64]) -> Status {
        timed!(self, self.inner.set_real(vr, v))
    }
    fn get_real(&mut self, vr: &[u32], v: &mut [f64]) -> Status {
        timed!(self, self.inner.get_real(vr, v))
    }
    fn set_integer(&mut self, vr: &[u32], v: &[i32]) -> Status {
        timed!(self, self.inner.set_integer(vr, v))
    }
    fn get_integer(&mut self, vr: &[u32], v: &mut [i32]) -> Status {
        timed!(self, self.inner.get_integer(vr, v))
    }
    fn set_boolean(&mut self, vr: &[u32], v: &[bool]) -> Status {
        timed!(self, self.inner.set_boolean(vr, v))
    }
    fn get_boolean(&mut self, vr: &[u32], v: &mut [bool]) -> Status {
        timed!(self, self.inner.get_boolean(vr, v))
    }
    fn set_string(&mut self, vr: &[u32], v: &[String]) -> Status {
        timed!(self, self.inner.set_string(vr, v))
    }
    fn get_string(&mut self, vr: &[u32], v: &mut [String]) -> Status {
        timed!(self, self.inner.get_string(vr, v))
    }
    fn do_step(&mut self, t: f64, h: f64) -> Status {
        timed!(self, self.inner.do_step(t, h))
    }
    fn terminate(&mut self) -> Status {
        timed!(self, self.inner.terminate())
    }
    fn reset(&mut self) -> Status {
        timed!(self, self.inner.reset())
    }
    fn into_inner(self: Box<Self>) -> Box<dyn Slave> {
        self.inner
    }
    fn last_message(&self) -> Option<String> {
        self.inner.last_message()
    }
    fn set_log(&mut self, echo: Option<&[String]>) -> Status {
        self.inner.set_log(echo)
    }
    fn recent_log(&self) -> Vec<String> {
        self.inner.recent_log()
    }
}

/// The counters of a timed run: every slave wrapped in [`Timed`], all adding to them.
pub(super) struct Clock {
    spent: Arc<AtomicU64>,
    calls: Arc<AtomicU64>,
    timer: (Duration, Duration),
}

impl Clock {
    /// With `on`, the slaves wrapped to count their calls' time; without, as they are.
    pub(super) fn wrap(on: bool, slaves: Vec<Box<dyn Slave>>) -> (Clock, Vec<Box<dyn Slave>>) {
        let spent = Arc::new(AtomicU64::new(0));
        let calls = Arc::new(AtomicU64::new(0));
        let timer = if on { timer_cost() } else { (Duration::ZERO, Duration::ZERO) };
        let slaves = if on {
            let wrap = |s| {
                let (spent, calls) = (Arc::clone(&spent), Arc::clone(&calls));
                Box::new(Timed { inner: s, spent, calls }) as Box<dyn Slave>
            };
            slaves.into_iter().map(wrap).collect()
        } else {
            slaves
        };
        (Clock { spent, calls, timer }, slaves)
    }

    /// The report of a run of `steps` steps and `(FMUs, exchanged, recorded)` variables that
    /// took `total`.
    pub(super) fn timing(
        &self,
        steps: u64,
        sizes: (usize, usize, usize),
        total: Duration,
    ) -> Timing {
        let (fmus, exchanged, recorded) = sizes;
        Timing {
            steps,
            fmus,
            exchanged,
            recorded,
            total,
            in_fmus: Duration::from_nanos(self.spent.load(Ordering::Relaxed)),
            calls: self.calls.load(Ordering::Relaxed),
            timer_cost: self.timer,
        }
    }
}

/// Where the time of a run went (`--timing`).
#[derive(Clone, Debug)]
pub struct Timing {
    /// The communication steps taken.
    pub steps: u64,
    /// The FMUs of the system.
    pub fmus: usize,
    /// The values exchanged per step (connections).
    pub exchanged: usize,
    /// The values recorded per step.
    pub recorded: usize,
    /// Initialization plus all steps, observers included.
    pub total: Duration,
    /// Inside FMU calls (fmi2DoStep, get/set, …).
    pub in_fmus: Duration,
    /// FMU calls timed, and what timing one costs (whole, and the part inside the interval).
    pub calls: u64,
    /// What timing one call costs: the whole pair of timer calls, and the part inside the interval.
    pub timer_cost: (Duration, Duration),
}

impl Timing {
    fn times(&self, d: Duration) -> Duration {
        Duration::from_secs_f64(d.as_secs_f64() * self.calls as f64)
    }
    /// Time inside the FMUs, without the timer's share.
    pub fn fmus(&self) -> Duration {
        self.in_fmus.saturating_sub(self.times(self.timer_cost.1))
    }
    /// Time outside FMU calls, without the timer's share.
    pub fn master(&self) -> Duration {
        self.total
            .saturating_sub(self.in_fmus)
            .saturating_sub(self.times(self.timer_cost.0.saturating_sub(self.timer_cost.1)))
    }
    /// Master and FMUs without the timer's share.
    pub fn untimed_total(&self) -> Duration {
        self.fmus() + self.master()
    }
    /// Master overhead per communication step, in µs.
    pub fn master_per_step_us(&self) -> f64 {
        self.master().as_secs_f64() * 1e6 / self.steps.max(1) as f64
    }
    /// The text `--timing` prints: where the run's time went, the timer's share taken out.
    pub fn report(&self) -> String {
        let steps = self.steps.max(1) as f64;
        let master_us = self.master().as_secs_f64() * 1e6;
        let per_step = master_us / steps;
        format!(
            "timing: {} steps, {} FMUs, {} exchanged variables, {} recorded\n  total {:.3} ms (of which timing {} FMU calls took {:.3} ms), in FMU calls {:.3} ms, master {:.3} ms ({:.2} % of FMUs + master)\n  master overhead per step {:.3} µs; divided by FMUs {:.3} µs, by exchanged variables {:.3} µs",
            self.steps,
            self.fmus,
            self.exchanged,
            self.recorded,
            self.total.as_secs_f64() * 1e3,
            self.calls,
            self.times(self.timer_cost.0).as_secs_f64() * 1e3,
            self.fmus().as_secs_f64() * 1e3,
            master_us / 1e3,
            100.0 * self.master().as_secs_f64() / self.untimed_total().as_secs_f64().max(1e-12),
            per_step,
            per_step / self.fmus.max(1) as f64,
            per_step / self.exchanged.max(1) as f64,
        )
    }
}
