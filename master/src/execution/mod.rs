//! Loads a scenario (`.ssp`, `.ssd` or a single `.fmu`), builds the slaves and the master, and
//! runs it to the stop time, feeding the observers at every communication point.
//!
//! By concern: loading (the scenario and its FMUs), names (globs, suggestions),
//! recording (what is recorded, one row per point), parameters (`--param`, `--parameter-set`),
//! the experiment (times and the step bound), timing (`--timing`), the progress bar, and the
//! run itself.

mod experiment;
mod load;
mod names;
mod params;
mod progress;
mod record;
mod run;
mod timing;

pub use experiment::experiment;
pub use load::{load, load_with, refuse_overwriting, shown_fmu, Loaded};
pub use names::{did_you_mean, glob};
pub use params::apply_cli_parameters;
pub(crate) use params::{shown, typed_value};
pub use record::select_recorded;
pub use run::{run, run_before_exit, run_reusable, run_system, run_with};
pub use timing::Timing;

use crate::algorithm::Method;
use std::path::PathBuf;

#[derive(Clone, Debug)]
/// How a run goes: the command line's options (and the API's) besides the scenario.
pub struct RunOptions {
    /// The start time (s); `None`: the scenario's, else 0.
    pub start: Option<f64>,
    /// The stop time (s); `None`: the scenario's.
    pub stop: Option<f64>,
    /// The communication step (s); `None`: the scenario's.
    pub step: Option<f64>,
    /// The co-simulation algorithm (Jacobi or Gauss–Seidel).
    pub method: Method,
    /// `component.variable=value`, applied last (in order).
    pub params: Vec<String>,
    /// `.ssv` files with `component.variable` names, applied after the scenario's bindings.
    pub parameter_sets: Vec<PathBuf>,
    /// Glob patterns (`*`, `?`) over `component.variable`; empty = the default selection. A
    /// pattern with a wildcard selects the inputs and outputs it matches (every variable it
    /// matches when it matches neither, or with `record_all`).
    pub record: Vec<String>,
    /// Wildcard record patterns match every variable (inputs and parameters too).
    pub record_all: bool,
    /// Measure the time spent inside FMU calls and in the master (`--timing`).
    pub timing: bool,
    /// Show a progress bar on the terminal (`--progress`).
    pub progress: bool,
    /// Jacobi: step the FMUs on parallel threads.
    pub parallel: bool,
    /// The most communication steps a run may take ([`DEFAULT_MAX_STEPS`]; `--max-steps`).
    pub max_steps: u64,
    /// The results file the caller writes, refused when it is one of the run's input files.
    pub output: Option<PathBuf>,
    /// `--fmu-log`: print every FMU log message, with debug logging on for these categories
    /// (all when empty); `None`: warnings and errors only.
    pub fmu_log: Option<Vec<String>>,
    /// `params` came from Python's `params=` (errors name them so, not as `--param`).
    pub python_params: bool,
    /// `component.variable` with a value of its own type (Python's `params=`: bool, int,
    /// float, str), applied after `params`: a number is converted to the variable's type
    /// where that is lossless, 0 and 1 count as Booleans, a String is parsed as `--param`
    /// parses its text.
    pub typed_params: Vec<(String, crate::modeldesc::Value)>,
    /// Changes in the middle of the run, `TIME:component.variable=value` (`--at`; a glob
    /// name sets every match), landing at the first communication point at or after TIME
    /// ([`crate::schedule`]).
    pub at: Vec<String>,
    /// Python's `at=`: changes with values of their own type, converted as `typed_params`
    /// are and set after `at`'s; errors name them `at[i]["component.variable"]`.
    pub typed_at: Vec<crate::schedule::TypedChange>,
}

/// The default bound on the communication steps of one run: 10^8 (a 20 s scenario at 1 ms
/// takes 20,000; 10^8 steps of even the cheapest system take minutes and gigabytes of CSV).
pub const DEFAULT_MAX_STEPS: u64 = 100_000_000;

impl Default for RunOptions {
    fn default() -> Self {
        RunOptions {
            start: None,
            stop: None,
            step: None,
            method: Method::Jacobi,
            params: Vec::new(),
            parameter_sets: Vec::new(),
            record: Vec::new(),
            record_all: false,
            timing: false,
            progress: false,
            parallel: false,
            max_steps: DEFAULT_MAX_STEPS,
            output: None,
            fmu_log: None,
            python_params: false,
            typed_params: Vec::new(),
            at: Vec::new(),
            typed_at: Vec::new(),
        }
    }
}

/// `--fmu-log[=CATEGORIES]`: a comma-separated list, empty for every category.
pub fn fmu_log_categories(arg: Option<&str>) -> Option<Vec<String>> {
    let names = arg?.split(',').map(str::trim).filter(|c| !c.is_empty());
    Some(names.map(String::from).collect())
}

#[derive(Clone, Debug)]
/// What a finished run reports besides its results.
pub struct RunSummary {
    /// The communication steps taken.
    pub steps: u64,
    /// The time the run ended at (s).
    pub end_time: f64,
    /// Warnings collected during the run.
    pub warnings: Vec<String>,
    /// Where the run's time went, when `timing` was asked for.
    pub timing: Option<Timing>,
}
