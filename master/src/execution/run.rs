//! The run: options applied, the master built, initialized and stepped to the stop time, the
//! observers fed at every communication point.

use super::progress::Progress;
use super::record::{record, recorded_sources, select_recorded};
use super::timing::Clock;
use super::{
    apply_cli_parameters, experiment, load_with, refuse_overwriting, RunOptions, RunSummary,
};
use crate::algorithm::Master;
use crate::error::Error;
use crate::observer::Observer;
use crate::schedule::Schedule;
use crate::slave::{Slave, Status};
use crate::system::{System, VarRef};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::atomic::Ordering;
use std::time::{Duration, Instant};

/// SIGINT / SIGTERM (see [`crate::fmu::signals`]): stop at this communication point.
fn stop_if_interrupted(master: &Master) -> Result<(), Error> {
    match crate::fmu::signals::pending() {
        Some(signal) => Err(Error::Interrupted { signal, time: master.time() }),
        None => Ok(()),
    }
}

/// Initializes and steps to the stop time, recording every communication point; stops at the
/// first failure or non-finite output, or at a communication point after SIGINT / SIGTERM.
fn simulate(
    master: &mut Master,
    vars: &[VarRef],
    schedule: &mut Schedule,
    observers: &mut [&mut dyn Observer],
    progress: &mut Progress,
) -> Result<(), Error> {
    let mut buf = Vec::with_capacity(vars.len());
    let sources = recorded_sources(master, vars);
    let vars: Vec<(VarRef, Option<usize>)> = vars.iter().copied().zip(sources).collect();
    let vars = vars.as_slice();
    master.set_recorded(&vars.iter().map(|v| v.0).collect::<Vec<_>>());
    let bad = master.initialize()?;
    let bad = if bad.is_none() { schedule.apply_due(master)? } else { bad };
    let bad_rec = record(master, vars, &mut buf, observers)?;
    if let Some(e) = bad.or(bad_rec) {
        return Err(e);
    }
    while !master.is_finished() {
        stop_if_interrupted(master)?;
        let bad = master.step()?;
        let bad = if bad.is_none() { schedule.apply_due(master)? } else { bad };
        let bad_rec = record(master, vars, &mut buf, observers)?;
        if let Some(e) = bad.or(bad_rec) {
            return Err(e);
        }
        progress.show(master.steps_done(), master.steps_total(), master.time(), false);
    }
    Ok(())
}

/// Runs a loaded system with the given slaves (one per component, in order).
pub fn run_system(
    system: System,
    slaves: Vec<Box<dyn Slave>>,
    loaded_single: bool,
    times: (f64, f64, f64),
    opts: &RunOptions,
    observers: &mut [&mut dyn Observer],
) -> Result<RunSummary, Error> {
    run_reusable(system, slaves, loaded_single, times, opts, observers).0
}

/// [`run_system`], also giving the slaves back after the run, whatever its outcome, for a
/// caller to reset and run again; none when the run failed before the master was built (bad
/// options, an algebraic loop): those slaves are freed.
pub fn run_reusable(
    mut system: System,
    slaves: Vec<Box<dyn Slave>>,
    loaded_single: bool,
    times: (f64, f64, f64),
    opts: &RunOptions,
    observers: &mut [&mut dyn Observer],
) -> (Result<RunSummary, Error>, Vec<Box<dyn Slave>>) {
    if let Err(e) = apply_cli_parameters(&mut system, opts) {
        return (Err(e), slaves);
    }
    let mut schedule = match Schedule::resolve(&system, opts, times) {
        Ok(s) => s,
        Err(e) => return (Err(e), slaves),
    };
    let mut slaves = slaves;
    if let Err(e) = set_fmu_log(&system, &mut slaves, opts.fmu_log.as_deref()) {
        return (Err(e), slaves);
    }
    let unwired = crate::wiring::unconnected_inputs(&system);
    if !crate::fmu::QUIET.load(Ordering::Relaxed) {
        unwired.iter().for_each(|w| eprintln!("warning: {w}"));
    }
    let vars = match select_recorded(&system, opts, loaded_single) {
        Ok(v) => v,
        Err(e) => return (Err(e), slaves),
    };
    let (clock, slaves) = Clock::wrap(opts.timing, slaves);
    let (exchanged, fmus) = (system.connections.len(), system.components.len());
    let (start, stop, h) = times;
    let mut master = match Master::new(system, slaves, opts.method, start, stop, h) {
        Ok(m) => m,
        Err(e) => return (Err(e), Vec::new()),
    };
    let run = drive(&mut master, &vars, &mut schedule, opts, observers);
    let result = run.map(|(total, summary)| {
        let timing = opts
            .timing
            .then(|| clock.timing(master.steps_done(), (fmus, exchanged, vars.len()), total));
        let warnings = unwired.into_iter().chain(summary.warnings).collect();
        RunSummary { timing, warnings, ..summary }
    });
    let names: Vec<String> = master.system.components.iter().map(|c| c.name.clone()).collect();
    let slaves: Vec<Box<dyn Slave>> =
        master.into_slaves().into_iter().map(|s| s.into_inner()).collect();
    (result.map_err(|e| with_fmu_log(e, &names, &slaves)), slaves)
}

/// Applies `--fmu-log` to every instance (see [`Slave::set_log`]).
fn set_fmu_log(
    system: &System,
    slaves: &mut [Box<dyn Slave>],
    echo: Option<&[String]>,
) -> Result<(), Error> {
    for (c, s) in system.components.iter().zip(slaves.iter_mut()) {
        if matches!(s.set_log(echo), Status::Ok | Status::Warning) {
            continue;
        }
        let why = s.last_message().map(|m| format!(": {m}")).unwrap_or_default();
        let declared = &c.model.log_categories;
        return Err(Error::Usage(format!(
            "--fmu-log {}: {}: fmi2SetDebugLogging failed{why} (its model description declares {})",
            echo.unwrap_or_default().join(","),
            c.name,
            if declared.is_empty() { "no log categories".to_string() } else { declared.join(", ") }
        )));
    }
    Ok(())
}

/// A failed FMU call's error, with that FMU's last log lines.
fn with_fmu_log(e: Error, names: &[String], slaves: &[Box<dyn Slave>]) -> Error {
    let lines = |component: &str| {
        let i = names.iter().position(|n| n == component);
        i.and_then(|i| slaves.get(i)).map(|s| s.recent_log()).unwrap_or_default()
    };
    let add = |component: &str, message: Option<String>| {
        let block = crate::fmu::log_block(component, &lines(component));
        match (message, block.is_empty()) {
            (m, true) => m,
            (m, false) => Some(format!("{}{block}", m.unwrap_or_default())),
        }
    };
    match e {
        Error::Simulation { component, call, status, time, message } => {
            let message = add(&component, message);
            Error::Simulation { component, call, status, time, message }
        }
        Error::Discard { component, time, message } => {
            let message = add(&component, message);
            Error::Discard { component, time, message }
        }
        e => e,
    }
}

/// Initializes, steps to the end and terminates, feeding the observers; the time it took.
fn drive(
    master: &mut Master,
    vars: &[VarRef],
    schedule: &mut Schedule,
    opts: &RunOptions,
    observers: &mut [&mut dyn Observer],
) -> Result<(Duration, RunSummary), Error> {
    master.set_parallel(opts.parallel)?;
    let columns: Vec<String> = vars.iter().map(|&r| master.system.var_name(r)).collect();
    for o in observers.iter_mut() {
        o.header(&columns)?;
    }
    let t0 = Instant::now();
    let mut progress =
        Progress { on: opts.progress && std::io::stderr().is_terminal(), last: Instant::now() };
    let result = simulate(master, vars, schedule, observers, &mut progress);
    let total = t0.elapsed();
    for o in observers.iter_mut() {
        o.finish()?;
    }
    if progress.on {
        progress.show(master.steps_done(), master.steps_total(), master.time(), true);
    }
    result?;
    master.terminate();
    let summary = RunSummary {
        steps: master.steps_done(),
        end_time: master.time(),
        warnings: master.warnings.clone(),
        timing: None,
    };
    Ok((total, summary))
}

/// Loads and runs `path` (`.ssp`, `.ssd` or `.fmu`).
pub fn run(
    path: &Path,
    opts: &RunOptions,
    observers: &mut [&mut dyn Observer],
) -> Result<RunSummary, Error> {
    run_with(path, false, opts, observers)
}

/// [`run`]; with `allow_external` the scenario may name files outside itself ([`load_with`]).
/// `opts.output` is refused when it is the scenario, a parameter file or an FMU.
pub fn run_with(
    path: &Path,
    allow_external: bool,
    opts: &RunOptions,
    observers: &mut [&mut dyn Observer],
) -> Result<RunSummary, Error> {
    run_then(path, (allow_external, false), opts, observers)
}

/// [`run_with`] for a process that exits next (the CLI): the FMU instances are freed and their
/// libraries unloaded as by [`run_with`], and the unpacked scenario's directory removed, but
/// the memory of the scenario, the system and the model descriptions (thousands of small
/// allocations, 2.5 M instructions to free one by one for `paper_gait`) is left to the
/// operating system. FMI calls and files are the same as [`run_with`]'s.
pub fn run_before_exit(
    path: &Path,
    allow_external: bool,
    opts: &RunOptions,
    observers: &mut [&mut dyn Observer],
) -> Result<RunSummary, Error> {
    run_then(path, (allow_external, true), opts, observers)
}

/// [`run_with`]; `(allow_external, exiting)`: with `exiting`, see [`run_before_exit`].
fn run_then(
    path: &Path,
    (allow_external, exiting): (bool, bool),
    opts: &RunOptions,
    observers: &mut [&mut dyn Observer],
) -> Result<RunSummary, Error> {
    if let Some(out) = &opts.output {
        let sets = opts.parameter_sets.iter().map(PathBuf::as_path);
        refuse_overwriting("--output", out, sets.chain([path]))?;
    }
    let (mut loaded, fmus) = load_with(path, true, allow_external)?;
    if let Some(out) = &opts.output {
        refuse_overwriting("--output", out, loaded.inputs())?;
    }
    for w in loaded.scenario.warnings.iter().chain(&loaded.system.warnings) {
        if !crate::fmu::QUIET.load(std::sync::atomic::Ordering::Relaxed) {
            eprintln!("warning: {w}");
        }
    }
    let times = experiment(&loaded, opts)?;
    let mut slaves: Vec<Box<dyn Slave>> = Vec::with_capacity(fmus.len());
    for (c, fmu) in loaded.system.components.iter().zip(&fmus) {
        slaves.push(Box::new(fmu.instantiate(&c.name, opts.fmu_log.is_some())?));
    }
    let single = loaded.single_fmu;
    // Slaves are dropped (instances freed) inside run_system, before `fmus` and `loaded` (the
    // unpacked scenario) go.
    let summary = run_system(loaded.system.clone(), slaves, single, times, opts, observers);
    drop(fmus);
    drop(loaded.scenario.unpacked.take());
    if exiting {
        std::mem::forget(loaded);
    }
    summary
}
