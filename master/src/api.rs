//! The master as a library: load a scenario once, run it many times with other parameters,
//! keep the results in memory as columns, and reduce them to metrics.
//!
//! A [`Session`] unpacks the scenario and loads the FMU binaries once, and reuses the FMU
//! instances from run to run: after a run, whatever its outcome, each instance is reset
//! (fmi2Reset, which returns it to the state right after fmi2Instantiate, every variable at its
//! start value) and kept for the next run, which sets its parameters, calls
//! fmi2SetupExperiment and initializes again. Each run so starts from the state a new
//! `cosim-master run` process starts from and gives the same values bit for bit. An instance
//! that ended in fmi2Fatal is freed, not reset (FMI 2.0 allows nothing else); an FMU whose
//! fmi2Reset fails is noted ([`Session::notes`], and on stderr unless quiet) and instantiated
//! afresh for every later run. [`Session::set_reuse`] turns reuse off. Runs on several threads
//! at once each take instances of their own. The run itself is [`execution::run_reusable`],
//! the code path of the command line.
//!
//! Used by `cosim-master sweep` ([`crate::sweep`]) and by the Python package `exo_cosim`.

use crate::error::Error;
use crate::execution::{self, Loaded, RunOptions, RunSummary};
use crate::fmu::turn::PythonTurn;
use crate::fmu::Fmu;
use crate::modeldesc::Value;
use crate::observer::{CsvObserver, Observer};
use crate::slave::{Slave, Status};
use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};

/// One instance per component, `None` where the next run instantiates afresh.
type InstanceSet = Vec<Option<Box<dyn Slave>>>;

/// A scenario loaded once for many runs. `Sync`: runs may go on several threads at once, each
/// with its own instances (refused for FMUs that can be instantiated only once per process;
/// runs of sessions with a pythonfmu FMU take turns, [`crate::fmu::turn`]).
pub struct Session {
    // Field order is drop order: the instances go before their FMUs, and the FMUs before the
    // unpacked scenario they came from.
    /// Instance sets reset after their run, ready for the next.
    idle: Mutex<Vec<InstanceSet>>,
    reuse: bool,
    /// Per component: its FMU's fmi2Reset failed, so every run instantiates it afresh.
    no_reset: Vec<AtomicBool>,
    notes: Mutex<Vec<String>>,
    fmus: Vec<Arc<Fmu>>,
    loaded: Loaded,
}

impl Session {
    fn new(loaded: Loaded, fmus: Vec<Arc<Fmu>>) -> Session {
        let no_reset = loaded.system.components.iter().map(|_| AtomicBool::new(false)).collect();
        let (idle, notes) = (Mutex::new(Vec::new()), Mutex::new(Vec::new()));
        Session { idle, reuse: true, no_reset, notes, fmus, loaded }
    }

    /// Reads the scenario (`.ssp`, `.ssd` or a lone `.fmu`), unpacks and loads its FMUs.
    pub fn open(path: &Path) -> Result<Session, Error> {
        Session::open_with(path, false)
    }

    /// [`Session::open`]; with `allow_external` the scenario may name files outside its
    /// archive (`--allow-external`).
    pub fn open_with(path: &Path, allow_external: bool) -> Result<Session, Error> {
        let (loaded, fmus) = execution::load_with(path, true, allow_external)?;
        Ok(Session::new(loaded, fmus))
    }

    /// Reads the scenario and the FMUs' model descriptions only: enough for [`Session::check`],
    /// not for running (which then fails with a usage error).
    pub fn describe(path: &Path) -> Result<Session, Error> {
        let (loaded, fmus) = execution::load(path, false)?;
        Ok(Session::new(loaded, fmus))
    }

    /// With `false`, every run instantiates the FMUs afresh and frees them at its end
    /// (default `true`: instances are reset and reused).
    pub fn set_reuse(&mut self, on: bool) {
        self.reuse = on;
        if let (false, Ok(idle)) = (on, self.idle.get_mut()) {
            idle.clear();
        }
    }

    /// Instance sets kept for the next runs (reset after their run).
    pub fn idle_instance_sets(&self) -> usize {
        self.idle.lock().map(|i| i.len()).unwrap_or(0)
    }

    /// What happened to instance reuse: one line per FMU whose fmi2Reset failed.
    pub fn notes(&self) -> Vec<String> {
        self.notes.lock().map(|n| n.clone()).unwrap_or_default()
    }

    /// The scenario as loaded: the SSP read and resolved against its FMUs' descriptions.
    pub fn loaded(&self) -> &Loaded {
        &self.loaded
    }

    /// Warnings found while reading the scenario and resolving it against the FMUs.
    pub fn warnings(&self) -> Vec<String> {
        let (s, sys) = (&self.loaded.scenario, &self.loaded.system);
        s.warnings.iter().chain(&sys.warnings).cloned().collect()
    }

    /// True when several runs may go at once in this process.
    pub fn concurrent_runs_allowed(&self) -> bool {
        !self
            .loaded
            .system
            .components
            .iter()
            .any(|c| c.model.can_be_instantiated_only_once_per_process)
    }

    /// Checks options without running: the experiment times, every `--param` (name, type,
    /// causality), every scheduled change (`--at`) and every record pattern.
    pub fn check(&self, opts: &RunOptions) -> Result<Checked, Error> {
        let times = execution::experiment(&self.loaded, opts)?;
        let mut sys = self.loaded.system.clone();
        execution::apply_cli_parameters(&mut sys, opts)?;
        crate::schedule::Schedule::resolve(&sys, opts, times)?;
        let vars = execution::select_recorded(&sys, opts, self.loaded.single_fmu)?;
        Ok(Checked { times, columns: vars.iter().map(|&r| sys.var_name(r)).collect() })
    }

    /// One run, feeding `observers` as `cosim-master run` does, on the instances of an earlier
    /// run after fmi2Reset (or fresh ones); they are reset and kept again at its end.
    pub fn run(
        &self,
        opts: &RunOptions,
        observers: &mut [&mut dyn Observer],
    ) -> Result<RunSummary, Error> {
        let times = execution::experiment(&self.loaded, opts)?;
        if self.fmus.len() != self.loaded.system.components.len() {
            return Err(Error::Usage(format!(
                "{}: opened to check options only (Session::describe); open it to run",
                self.loaded.scenario.file
            )));
        }
        // A run with a pythonfmu FMU holds the process-wide Python turn from its first call to
        // its instances' reset: two such runs never overlap (crate::fmu::turn).
        let _turn = PythonTurn::take(self.fmus.iter().any(|f| f.is_pythonfmu()));
        let slaves = self.instances()?;
        let (system, single) = (self.loaded.system.clone(), self.loaded.single_fmu);
        let (result, slaves) =
            execution::run_reusable(system, slaves, single, times, opts, observers);
        self.recycle(slaves, &result);
        result
    }

    /// An idle instance set, completed with fresh instances where it has none.
    fn instances(&self) -> Result<Vec<Box<dyn Slave>>, Error> {
        let pooled = match self.reuse {
            true => self.idle.lock().ok().and_then(|mut idle| idle.pop()),
            false => None,
        };
        let mut set = pooled.unwrap_or_default().into_iter();
        let mut slaves: Vec<Box<dyn Slave>> = Vec::with_capacity(self.fmus.len());
        for (c, fmu) in self.loaded.system.components.iter().zip(&self.fmus) {
            slaves.push(match set.next().flatten() {
                Some(s) => s,
                None => Box::new(fmu.instantiate(&c.name, false)?),
            });
        }
        Ok(slaves)
    }

    /// Resets the instances of a finished run and keeps them for the next.
    fn recycle(&self, slaves: Vec<Box<dyn Slave>>, result: &Result<RunSummary, Error>) {
        if !self.reuse || slaves.len() != self.fmus.len() {
            return;
        }
        let names = self.loaded.system.components.iter().map(|c| c.name.as_str());
        let (set, notes) = reset_all(slaves, names, fatal_component(result), &self.no_reset);
        if !notes.is_empty() {
            if !crate::fmu::QUIET.load(Ordering::Relaxed) {
                notes.iter().for_each(|n| eprintln!("note: {n}"));
            }
            if let Ok(mut all) = self.notes.lock() {
                all.extend(notes);
            }
        }
        if set.iter().any(Option::is_some) {
            if let Ok(mut idle) = self.idle.lock() {
                idle.push(set);
            }
        }
    }

    /// One run into memory. The columns hold every communication point recorded, also when
    /// the run failed (up to the failure).
    pub fn run_columns(&self, opts: &RunOptions) -> (Columns, Result<RunSummary, Error>) {
        let mut cols = Columns::default();
        let result = self.run(opts, &mut [&mut cols]);
        (cols, result)
    }
}

/// The component whose FMU returned fmi2Fatal in the run, if any.
fn fatal_component(result: &Result<RunSummary, Error>) -> Option<&str> {
    match result {
        Err(Error::Simulation { component, status: Status::Fatal, .. }) => Some(component),
        _ => None,
    }
}

/// fmi2Reset on each instance of a finished run, in component order: the instances ready for
/// another run (`None` for one freed) and a note for each FMU whose reset failed, which is
/// then marked in `no_reset` and not reset again. The instance of the `fatal` component is
/// freed without a reset call.
fn reset_all<'a>(
    slaves: Vec<Box<dyn Slave>>,
    names: impl Iterator<Item = &'a str>,
    fatal: Option<&str>,
    no_reset: &[AtomicBool],
) -> (InstanceSet, Vec<String>) {
    let mut notes = Vec::new();
    let mut set = Vec::with_capacity(slaves.len());
    for ((mut s, name), failed) in slaves.into_iter().zip(names).zip(no_reset) {
        if fatal == Some(name) || failed.load(Ordering::Relaxed) {
            set.push(None);
            continue;
        }
        let status = s.reset();
        if matches!(status, Status::Ok | Status::Warning) {
            set.push(Some(s));
            continue;
        }
        let why = s.last_message().map(|m| format!(": {m}")).unwrap_or_default();
        notes.push(format!(
            "{name}: fmi2Reset returned {}{why}; its FMU is instantiated afresh for every \
             later run",
            status.name()
        ));
        failed.store(true, Ordering::Relaxed);
        set.push(None);
    }
    (set, notes)
}

/// What [`Session::check`] found: the experiment's (start, stop, step) and the recorded columns.
#[derive(Clone, Debug, PartialEq)]
pub struct Checked {
    /// The experiment's (start, stop, step) times (s).
    pub times: (f64, f64, f64),
    /// The recorded columns, `component.variable` each.
    pub columns: Vec<String>,
}

/// One recorded variable over time.
#[derive(Clone, Debug, PartialEq)]
pub enum Column {
    /// Real values.
    Real(Vec<f64>),
    /// Integer (and enumeration) values.
    Integer(Vec<i32>),
    /// Boolean values.
    Boolean(Vec<bool>),
    /// String values.
    String(Vec<String>),
}

impl Column {
    fn for_value(v: &Value) -> Column {
        match v {
            Value::Real(_) => Column::Real(Vec::new()),
            Value::Integer(_) => Column::Integer(Vec::new()),
            Value::Boolean(_) => Column::Boolean(Vec::new()),
            Value::String(_) => Column::String(Vec::new()),
        }
    }

    fn push(&mut self, v: &Value) {
        // A variable keeps its type: the master reads it with its declared type every time.
        match (self, v) {
            (Column::Real(c), Value::Real(x)) => c.push(*x),
            (Column::Integer(c), Value::Integer(x)) => c.push(*x),
            (Column::Boolean(c), Value::Boolean(x)) => c.push(*x),
            (Column::String(c), Value::String(x)) => c.push(x.clone()),
            (c, v) => unreachable!("column {c:?} received a {}", v.var_type().name()),
        }
    }

    /// Row `i` as a value of the column's type.
    fn value(&self, i: usize) -> Value {
        match self {
            Column::Real(c) => Value::Real(c[i]),
            Column::Integer(c) => Value::Integer(c[i]),
            Column::Boolean(c) => Value::Boolean(c[i]),
            Column::String(c) => Value::String(c[i].clone()),
        }
    }

    /// Real and Integer columns as f64 (Booleans 0/1); `None` for Strings.
    pub fn as_f64(&self) -> Option<Vec<f64>> {
        match self {
            Column::Real(c) => Some(c.clone()),
            Column::Integer(c) => Some(c.iter().map(|&x| x as f64).collect()),
            Column::Boolean(c) => Some(c.iter().map(|&b| b as u8 as f64).collect()),
            Column::String(_) => None,
        }
    }
}

/// Results in memory: `time` and one column per recorded `component.variable`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Columns {
    /// The recorded columns' names, `component.variable` each.
    pub names: Vec<String>,
    /// The communication times of the rows (s).
    pub time: Vec<f64>,
    /// Empty until the first row (types are taken from the first values).
    pub data: Vec<Column>,
}

impl Columns {
    /// The column recorded as `name` (`component.variable`).
    pub fn get(&self, name: &str) -> Option<&Column> {
        self.names.iter().position(|n| n == name).and_then(|i| self.data.get(i))
    }

    /// Writes the columns as `cosim-master run -o` writes its results file: the same header,
    /// the same number format, so the bytes equal the CLI's for the same run. Like the CLI's,
    /// no file is written when there is no row.
    pub fn write_csv(&self, path: &Path) -> Result<(), Error> {
        let mut out = CsvObserver::create(path)?;
        out.header(&self.names)?;
        let mut row = Vec::with_capacity(self.data.len());
        for (i, &t) in self.time.iter().enumerate() {
            row.clear();
            row.extend(self.data.iter().map(|c| c.value(i)));
            out.row(t, &row)?;
        }
        out.finish()
    }
}

impl Observer for Columns {
    fn header(&mut self, columns: &[String]) -> Result<(), Error> {
        self.names = columns.to_vec();
        self.time.clear();
        self.data.clear();
        Ok(())
    }
    fn row(&mut self, time: f64, values: &[Value]) -> Result<(), Error> {
        if self.data.is_empty() {
            self.data = values.iter().map(Column::for_value).collect();
        }
        self.time.push(time);
        for (c, v) in self.data.iter_mut().zip(values) {
            c.push(v);
        }
        Ok(())
    }
    fn finish(&mut self) -> Result<(), Error> {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn columns_write_the_csv_the_cli_writes() {
        let dir = tempfile::tempdir().unwrap();
        let (direct, via) = (dir.path().join("direct.csv"), dir.path().join("columns.csv"));
        let names: Vec<String> = vec!["a.x".into(), "a.n".into(), "a.b".into(), "a.s".into()];
        let rows = [
            (
                0.0,
                vec![
                    Value::Real(1e-7),
                    Value::Integer(-2),
                    Value::Boolean(true),
                    Value::String("p,\"q\"".into()),
                ],
            ),
            (
                0.1,
                vec![
                    Value::Real(f64::NAN),
                    Value::Integer(3),
                    Value::Boolean(false),
                    Value::String(String::new()),
                ],
            ),
        ];
        let (mut csv, mut cols) = (CsvObserver::create(&direct).unwrap(), Columns::default());
        for o in [&mut csv as &mut dyn Observer, &mut cols] {
            o.header(&names).unwrap();
            for (t, r) in &rows {
                o.row(*t, r).unwrap();
            }
            o.finish().unwrap();
        }
        cols.write_csv(&via).unwrap();
        let text = std::fs::read_to_string(&via).unwrap();
        assert_eq!(text, std::fs::read_to_string(&direct).unwrap());
        assert!(text.starts_with("time,a.x,a.n,a.b,a.s\n0.0,1e-7,-2,"), "{text}");
    }

    #[test]
    fn columns_keep_rows_by_type() {
        let mut c = Columns::default();
        c.header(&["a.x".into(), "a.n".into(), "a.b".into()]).unwrap();
        c.row(0.0, &[Value::Real(0.5), Value::Integer(2), Value::Boolean(true)]).unwrap();
        c.row(0.1, &[Value::Real(-1.0), Value::Integer(3), Value::Boolean(false)]).unwrap();
        assert_eq!(c.time, vec![0.0, 0.1]);
        assert_eq!(c.get("a.x"), Some(&Column::Real(vec![0.5, -1.0])));
        assert_eq!(c.get("a.n").and_then(Column::as_f64), Some(vec![2.0, 3.0]));
        assert_eq!(c.get("a.b").and_then(Column::as_f64), Some(vec![1.0, 0.0]));
        assert_eq!(c.get("a.y"), None);
    }

    fn mock(name: &str, calls: &Arc<Mutex<Vec<String>>>, reset: Status) -> Box<dyn Slave> {
        let state = crate::slave::MockState { real: vec![1.0], ..Default::default() };
        let mut m =
            crate::slave::MockSlave::new(name, state, |_, _, _| Status::Ok, |_| {}, calls.clone());
        m.reset_status = reset;
        m.message = Some("cannot rebuild the model".into());
        m.state.real[0] = 5.0; // what a run left behind
        Box::new(m)
    }

    #[test]
    fn reset_keeps_good_instances_and_falls_back_for_failing_or_fatal_ones() {
        let calls = Arc::new(Mutex::new(Vec::new()));
        let no_reset: Vec<AtomicBool> = (0..3).map(|_| AtomicBool::new(false)).collect();
        let names = ["a", "b", "c"];
        let run = |fatal, statuses: [Status; 3]| {
            let slaves = names.iter().zip(statuses).map(|(n, st)| mock(n, &calls, st)).collect();
            reset_all(slaves, names.into_iter(), fatal, &no_reset)
        };
        let (set, notes) = run(Some("c"), [Status::Ok, Status::Error, Status::Ok]);
        let kept: Vec<bool> = set.iter().map(Option::is_some).collect();
        assert_eq!(kept, [true, false, false]);
        // The kept instance is back at its start values.
        let mut x = [0.0];
        set.into_iter().flatten().next().unwrap().get_real(&[0], &mut x);
        assert_eq!(x, [1.0]);
        assert_eq!(
            notes,
            ["b: fmi2Reset returned Error: cannot rebuild the model; its FMU is instantiated \
              afresh for every later run"]
        );
        // The fatal instance was freed without fmi2Reset (FMI 2.0 allows only FreeInstance).
        assert_eq!(*calls.lock().unwrap(), ["a.reset", "b.reset"]);
        // b is not reset again, and noted only once; a reset that fails later is noted then.
        calls.lock().unwrap().clear();
        let (set, notes) = run(None, [Status::Ok, Status::Ok, Status::Fatal]);
        assert_eq!(set.iter().map(Option::is_some).collect::<Vec<_>>(), [true, false, false]);
        assert_eq!(notes.len(), 1);
        assert!(notes[0].starts_with("c: fmi2Reset returned Fatal"), "{}", notes[0]);
        assert_eq!(*calls.lock().unwrap(), ["a.reset", "c.reset"]);
        assert!(no_reset[1].load(Ordering::Relaxed) && no_reset[2].load(Ordering::Relaxed));
    }
}
