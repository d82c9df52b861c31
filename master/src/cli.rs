//! The command line: `cosim-master run FILE` and `cosim-master inspect FILE`.

use crate::algorithm::Method;
use crate::error::{exit_code, Error};
use crate::execution::{self, RunOptions};
use crate::observer::{CsvObserver, Observer};
use clap::{Parser, Subcommand, ValueEnum};
use std::fmt::Write as _;
use std::path::PathBuf;

#[derive(Parser, Debug)]
#[command(
    name = "cosim-master",
    version,
    about = "Run FMI 2.0 Co-Simulation FMUs coupled by an SSP system structure",
    long_about = "Run FMI 2.0 Co-Simulation FMUs coupled by an SSP 1.0 system structure, with a \
fixed communication step and zero-order hold between steps.\n\n\
Exit codes: 0 success; 1 the simulation failed (an FMU returned Error/Fatal/Discard or a \
non-finite output; the results up to that point are in the output file); 2 command-line usage; \
3 invalid scenario, FMU or parameter file; 4 a file could not be read or written; 130 / 143 \
interrupted by SIGINT / SIGTERM (stopped at a communication point, results up to it written, \
temporary files removed)."
)]
/// The command line of `cosim-master`.
pub struct Cli {
    #[command(subcommand)]
    /// The command to run.
    pub command: Command,
}

#[derive(Clone, Copy, Debug, ValueEnum)]
/// The co-simulation algorithm, as `--algorithm` names it.
pub enum Algorithm {
    /// Every FMU steps from the values exchanged at the start of the step.
    Jacobi,
    /// FMUs step in element order; each sees the outputs of those already stepped.
    GaussSeidel,
}

#[derive(Subcommand, Debug)]
/// The commands of `cosim-master`.
pub enum Command {
    /// Simulate a scenario: an .ssp archive, an unpacked .ssd, or a single .fmu.
    Run {
        /// The .ssp, .ssd or .fmu file.
        file: PathBuf,
        /// Start time in s [default: the scenario's DefaultExperiment, else 0].
        #[arg(long, value_name = "SECONDS", allow_negative_numbers = true)]
        start_time: Option<f64>,
        /// Stop time in s [default: the scenario's DefaultExperiment].
        #[arg(long, value_name = "SECONDS", allow_negative_numbers = true)]
        stop_time: Option<f64>,
        /// Communication step in s [default: the osp:FixedStepAlgorithm or oms:FixedStepMaster
        /// annotation; for a lone FMU its DefaultExperiment stepSize].
        #[arg(long, value_name = "SECONDS", allow_negative_numbers = true)]
        step: Option<f64>,
        /// Co-simulation algorithm.
        #[arg(long, value_enum, default_value = "jacobi")]
        algorithm: Algorithm,
        /// Set a parameter or input start value: component.variable=value (repeatable; applied
        /// after every other binding).
        #[arg(long = "param", value_name = "COMPONENT.VARIABLE=VALUE")]
        params: Vec<String>,
        /// Change a tunable parameter or an unconnected input in the middle of the run:
        /// TIME:component.variable=value, set at the first communication point at or after
        /// TIME (repeatable; the name may be a glob, `exo.kp_*`).
        #[arg(long = "at", value_name = "TIME:COMPONENT.VARIABLE=VALUE")]
        at: Vec<String>,
        /// An .ssv parameter set with component.variable names, applied after the scenario's
        /// own bindings (repeatable).
        #[arg(long = "parameter-set", value_name = "FILE.ssv")]
        parameter_sets: Vec<PathBuf>,
        /// Results file (CSV: time, then component.variable columns).
        #[arg(long, short, default_value = "results.csv")]
        output: PathBuf,
        /// Variables to record, as glob patterns over component.variable (repeatable; `*` any
        /// run of characters, `?` one). A pattern with a wildcard records the inputs and
        /// outputs it matches; only when it matches neither, the parameters it matches
        /// [default: every connected output; for a single FMU every output].
        #[arg(long, value_name = "PATTERN")]
        record: Vec<String>,
        /// Wildcard --record patterns record parameters too.
        #[arg(long)]
        record_all: bool,
        /// Print no FMU log messages, warnings, progress or summary (errors still go to stderr).
        #[arg(long, short)]
        quiet: bool,
        /// Report where the time went: in FMU calls and in the master, per step, FMU and
        /// exchanged variable.
        #[arg(long)]
        timing: bool,
        /// Jacobi only: step the FMUs on parallel threads, one per instance (same results for
        /// FMUs whose instances are independent).
        #[arg(long)]
        parallel: bool,
        /// Refuse a run of more communication steps than this (before the first step).
        #[arg(long, value_name = "N", default_value_t = execution::DEFAULT_MAX_STEPS)]
        max_steps: u64,
        /// Let the scenario load FMUs and .ssv files outside its archive (or outside the
        /// directory of an unpacked .ssd): absolute paths, "..", symbolic links out.
        #[arg(long)]
        allow_external: bool,
        /// Print every FMU log message to stderr, prefixed with the instance name, with the
        /// FMUs' debug logging on: for every category, or with `=CATEGORIES` (comma-separated)
        /// for those. Without it only warnings and errors are printed; the last log lines of
        /// an FMU whose call fails are shown in the error in any case.
        #[arg(long, value_name = "CATEGORIES", num_args = 0..=1, require_equals = true, default_missing_value = "")]
        fmu_log: Option<String>,
    },
    /// Run a scenario once per row of a table of parameters; write parameters and metrics.
    Sweep(crate::sweep::SweepArgs),
    /// Score controllers on a benchmark suite (controllers x scenarios x seeds), or check a
    /// controller FMU against the controller contract (--check).
    Bench(crate::bench::BenchArgs),
    /// Describe a scenario or FMU: components, variables, connections, parameters, experiment.
    Inspect {
        /// The .ssp, .ssd or .fmu file.
        file: PathBuf,
        /// Let the scenario name files outside its archive (as `run --allow-external`).
        #[arg(long)]
        allow_external: bool,
        /// List only variables of these causalities (comma-separated or repeated: input,
        /// output, parameter, calculatedParameter, local, independent).
        #[arg(long, value_name = "CAUSALITY", value_delimiter = ',')]
        causality: Vec<String>,
        /// List only variables whose component.variable matches this glob (`*`, `?`; any
        /// causality).
        #[arg(long = "match", value_name = "PATTERN")]
        pattern: Option<String>,
    },
    /// Assemble an .ssp from FMUs (readable by cosim-master, libcosim and OMSimulator).
    Pack {
        /// The .ssp to write.
        output: PathBuf,
        /// A component: NAME=FILE.fmu (repeatable; one FMU file may serve several components).
        #[arg(long = "component", value_name = "NAME=FILE.fmu", required = true)]
        components: Vec<String>,
        /// A connection FROM=TO between component.variable names, optionally with a
        /// LinearTransformation: FROM=TO,FACTOR,OFFSET (repeatable).
        #[arg(
            long = "connect",
            value_name = "FROM=TO[,FACTOR,OFFSET]",
            allow_hyphen_values = true
        )]
        connections: Vec<String>,
        /// A parameter binding component.variable=value (repeatable).
        #[arg(long = "param", value_name = "COMPONENT.VARIABLE=VALUE")]
        params: Vec<String>,
        /// Name of the system structure [default: the output file's stem].
        #[arg(long)]
        name: Option<String>,
        #[arg(long, value_name = "SECONDS", default_value_t = 0.0, allow_negative_numbers = true)]
        /// Start time of the experiment.
        start_time: f64,
        #[arg(long, value_name = "SECONDS", allow_negative_numbers = true)]
        /// Stop time of the experiment.
        stop_time: f64,
        /// Communication step, written as osp:FixedStepAlgorithm and oms:FixedStepMaster.
        #[arg(long, value_name = "SECONDS")]
        step: f64,
    },
}

fn pack_spec(
    output: &std::path::Path,
    components: Vec<String>,
    connections: Vec<String>,
    params: Vec<String>,
    name: Option<String>,
    times: (f64, f64, f64),
) -> Result<crate::ssp::writer::PackSpec, Error> {
    let mut spec = crate::ssp::writer::PackSpec {
        name: name.unwrap_or_else(|| {
            output.file_stem().and_then(|s| s.to_str()).unwrap_or("system").to_string()
        }),
        start: times.0,
        stop: times.1,
        step: times.2,
        ..Default::default()
    };
    if !(times.2 > 0.0 && times.1 > times.0) {
        return Err(Error::Usage(format!(
            "need step > 0 and stop > start; got start {}, stop {}, step {}",
            crate::error::num(times.0),
            crate::error::num(times.1),
            crate::error::num(times.2)
        )));
    }
    for c in components {
        let (n, f) = c
            .split_once('=')
            .ok_or_else(|| Error::Usage(format!("--component {c}: expected NAME=FILE.fmu")))?;
        spec.components.push((n.to_string(), PathBuf::from(f)));
    }
    for c in connections {
        let (from, rest) = c
            .split_once('=')
            .ok_or_else(|| Error::Usage(format!("--connect {c}: expected FROM=TO")))?;
        let mut parts = rest.split(',');
        let to = parts.next().unwrap_or_default().to_string();
        let t = match (parts.next(), parts.next(), parts.next()) {
            (None, _, _) => None,
            (Some(f), Some(o), None) => Some((
                f.trim().parse::<f64>().map_err(|_| {
                    Error::Usage(format!("--connect {c}: factor \"{f}\" is not a number"))
                })?,
                o.trim().parse::<f64>().map_err(|_| {
                    Error::Usage(format!("--connect {c}: offset \"{o}\" is not a number"))
                })?,
            )),
            _ => {
                return Err(Error::Usage(format!(
                    "--connect {c}: expected FROM=TO or FROM=TO,FACTOR,OFFSET"
                )))
            }
        };
        spec.connections.push((from.to_string(), to, t));
    }
    for p in params {
        let (n, v) = p.split_once('=').ok_or_else(|| {
            Error::Usage(format!("--param {p}: expected component.variable=value"))
        })?;
        spec.parameters.push((n.to_string(), v.to_string()));
    }
    Ok(spec)
}

/// Runs the command line and returns the process exit code.
pub fn main_with_args<I, T>(args: I) -> i32
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    let cli = match Cli::try_parse_from(args) {
        Ok(c) => c,
        Err(e) => {
            let _ = e.print();
            return if e.use_stderr() { exit_code::USAGE } else { exit_code::OK };
        }
    };
    // Directories of runs that were killed before they could clean up (at most once a minute).
    let tmp = std::env::temp_dir();
    crate::archive::remove_stale_temp_dirs_now_and_then(&tmp, crate::archive::SWEEP_INTERVAL);
    match execute(cli) {
        Ok(()) => exit_code::OK,
        Err(e) => {
            eprintln!("error: {e}");
            e.exit_code()
        }
    }
}

fn execute(cli: Cli) -> Result<(), Error> {
    match cli.command {
        Command::Run {
            file,
            start_time,
            stop_time,
            step,
            algorithm,
            params,
            at,
            parameter_sets,
            output,
            record,
            record_all,
            quiet,
            timing,
            parallel,
            max_steps,
            allow_external,
            fmu_log,
        } => {
            crate::fmu::QUIET.store(quiet, std::sync::atomic::Ordering::Relaxed);
            refuse_repeated(&params)?;
            let opts = RunOptions {
                start: start_time,
                stop: stop_time,
                step,
                method: match algorithm {
                    Algorithm::Jacobi => Method::Jacobi,
                    Algorithm::GaussSeidel => Method::GaussSeidel,
                },
                params,
                parameter_sets,
                record,
                record_all,
                timing,
                progress: !quiet,
                parallel,
                max_steps,
                output: Some(output.clone()),
                fmu_log: execution::fmu_log_categories(fmu_log.as_deref()),
                python_params: false,
                typed_params: Vec::new(),
                at,
                typed_at: Vec::new(),
            };
            run_command(&file, allow_external, &opts, &output, quiet)
        }
        Command::Sweep(args) => crate::sweep::execute(args),
        Command::Bench(args) => crate::bench::execute(args),
        Command::Inspect { file, allow_external, causality, pattern } => {
            let filter = VariableFilter { causality, pattern };
            filter.check()?;
            print!("{}", inspect_with(&file, allow_external, &filter)?);
            Ok(())
        }
        Command::Pack {
            output,
            components,
            connections,
            params,
            name,
            start_time,
            stop_time,
            step,
        } => {
            let spec = pack_spec(
                &output,
                components,
                connections,
                params,
                name,
                (start_time, stop_time, step),
            )?;
            crate::ssp::writer::pack(&output, &spec)?;
            eprintln!("wrote {}", output.display());
            Ok(())
        }
    }
}

/// A variable given twice with `--param` is refused (rather than the last one winning).
fn refuse_repeated(params: &[String]) -> Result<(), Error> {
    let name = |p: &str| p.split_once('=').map_or(p, |(n, _)| n).trim().to_string();
    for (i, p) in params.iter().enumerate() {
        if let Some(first) = params[..i].iter().find(|q| name(q) == name(p)) {
            return Err(Error::Usage(format!(
                "--param {p}: {} is already set by --param {first}; give each variable once",
                name(p)
            )));
        }
    }
    Ok(())
}

/// `cosim-master run`: SIGINT/SIGTERM stop the run at the next communication point.
fn run_command(
    file: &std::path::Path,
    allow_external: bool,
    opts: &RunOptions,
    output: &std::path::Path,
    quiet: bool,
) -> Result<(), Error> {
    crate::fmu::signals::install();
    let mut csv = CsvObserver::create(output)?;
    let mut observers: [&mut dyn Observer; 1] = [&mut csv];
    let result = execution::run_before_exit(file, allow_external, opts, &mut observers);
    let created = csv.created();
    let summary = result.inspect_err(|e| {
        if quiet || !created {
            return;
        }
        if let Error::Interrupted { time, .. } = e {
            eprintln!("results up to t = {} are in {}", crate::error::num(*time), output.display());
        } else if e.exit_code() == exit_code::SIMULATION_FAILED {
            eprintln!("results up to the failure are in {}", output.display());
        }
    })?;
    if let Some(t) = &summary.timing {
        eprintln!("{}", t.report());
    }
    if !quiet {
        eprintln!(
            "{} steps to t = {}; results in {}{}",
            summary.steps,
            crate::error::num(summary.end_time),
            output.display(),
            if summary.warnings.is_empty() {
                String::new()
            } else {
                format!(" ({} warnings)", summary.warnings.len())
            }
        );
    }
    Ok(())
}

/// Which variables `inspect` lists: of these causalities (all when empty) and matching the
/// glob `pattern` over `component.variable`.
#[derive(Clone, Debug, Default)]
pub struct VariableFilter {
    /// Causalities to list (`input`, `output`, ...).
    pub causality: Vec<String>,
    /// Glob pattern (`*`, `?`) over `component.variable`.
    pub pattern: Option<String>,
}

const CAUSALITIES: &[&str] =
    &["parameter", "calculatedParameter", "input", "output", "local", "independent"];

impl VariableFilter {
    fn check(&self) -> Result<(), Error> {
        match self.causality.iter().find(|c| !CAUSALITIES.contains(&c.as_str())) {
            Some(c) => Err(Error::Usage(format!(
                "--causality {c}: expected one of {}",
                CAUSALITIES.join(", ")
            ))),
            None => Ok(()),
        }
    }

    fn keeps(&self, component: &str, v: &crate::modeldesc::Variable) -> bool {
        let name = format!("{component}.{}", v.name);
        (self.causality.is_empty() || self.causality.iter().any(|c| c == v.causality.name()))
            && self.pattern.as_ref().is_none_or(|p| execution::glob(p, &name))
    }
}

/// The text `cosim-master inspect` prints.
pub fn inspect(file: &std::path::Path, filter: &VariableFilter) -> Result<String, Error> {
    inspect_with(file, false, filter)
}

/// [`inspect`], with `--allow-external`.
pub fn inspect_with(
    file: &std::path::Path,
    allow_external: bool,
    filter: &VariableFilter,
) -> Result<String, Error> {
    let (loaded, _) = execution::load_with(file, false, allow_external)?;
    let s = &loaded.scenario;
    let sys = &loaded.system;
    let mut o = String::new();
    if loaded.single_fmu {
        let _ = writeln!(o, "FMU {}", s.file);
    } else {
        let _ = writeln!(o, "scenario {} ({}), system {}", s.name, s.file, s.system_name);
    }
    let md = loaded.single_fmu.then(|| &sys.components[0].model);
    let show = |x: Option<f64>| x.map(crate::error::num).unwrap_or_else(|| "-".into());
    let start = s.start_time.or(md.and_then(|m| m.default_start));
    let stop = s.stop_time.or(md.and_then(|m| m.default_stop));
    let step = s.step_size.or(md.and_then(|m| m.default_step));
    let _ = writeln!(
        o,
        "experiment: start {} s, stop {} s, step {} s{}",
        show(start),
        show(stop),
        show(step),
        s.step_source.as_ref().map(|x| format!(" (from {x})")).unwrap_or_default()
    );
    let _ = writeln!(o, "\ncomponents ({}):", sys.components.len());
    for c in &sys.components {
        let m = &c.model;
        let file = match s.components.iter().find(|d| d.name == c.name) {
            Some(decl) => execution::shown_fmu(decl, s),
            None => c.path.display().to_string(),
        };
        let _ = writeln!(
            o,
            "  {}: {} (model {}, FMI {}, guid {})",
            c.name, file, m.model_name, m.fmi_version, m.guid
        );
        let _ = writeln!(
            o,
            "    {:<28} {:<20} {:<12} {:<8} {:<8} {:<12} description",
            "variable", "causality", "variability", "type", "unit", "start"
        );
        for v in m.variables.iter().filter(|v| filter.keeps(&c.name, v)) {
            let line = format!(
                "    {:<28} {:<20} {:<12} {:<8} {:<8} {:<12} {}",
                v.name,
                v.causality.name(),
                v.variability,
                v.ty.name(),
                v.unit.as_deref().unwrap_or("-"),
                v.start.as_ref().map(|x| x.to_string()).unwrap_or_else(|| "-".into()),
                v.description.as_deref().unwrap_or("")
            );
            let _ = writeln!(o, "{}", line.trim_end());
        }
    }
    let _ = writeln!(o, "\nconnections ({}):", sys.connections.len());
    for c in &sys.connections {
        let t =
            c.transform.map(|t| format!("  (× {} + {})", t.factor, t.offset)).unwrap_or_default();
        let _ = writeln!(o, "  {} -> {}{t}", sys.var_name(c.from), sys.var_name(c.to));
    }
    let _ = writeln!(o, "\nparameter bindings ({}):", sys.parameters.len());
    for p in &sys.parameters {
        let _ = writeln!(o, "  {} = {}  ({})", sys.var_name(p.var), p.value, p.origin);
    }
    for w in s.warnings.iter().chain(&sys.warnings) {
        let _ = writeln!(o, "warning: {w}");
    }
    Ok(o)
}
