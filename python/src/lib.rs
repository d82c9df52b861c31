//! `exo_cosim._native`: the master's library API ([`cosim_master::api`]) for Python. The
//! Python package `exo_cosim` wraps it (DataFrames, Arrow tables, Dask sweeps); this module only
//! converts. Runs release the GIL. Errors raise `CosimError` subclasses carrying the master's
//! message and exit code.

mod env;

use cosim_master::algorithm::Method;
use cosim_master::api::{self, Column};
use cosim_master::error::{exit_code, Error};
use cosim_master::execution::{self, RunOptions};
use cosim_master::fmu::signals;
use cosim_master::metrics::Plan;
use cosim_master::modeldesc::Value;
use cosim_master::schedule::TypedChange;
use pyo3::create_exception;
use pyo3::exceptions::{PyException, PyRuntimeError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyBytes, PyDict, PyInt, PyList, PyString};
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{self, RecvTimeoutError};
use std::sync::Arc;
use std::time::Duration;

mod bench;
mod muscles;
mod osim;

create_exception!(_native, CosimError, PyException, "An error of the co-simulation master.");
create_exception!(_native, SimulationError, CosimError, "The simulation started and failed.");
create_exception!(_native, UsageError, CosimError, "A bad option or parameter.");
create_exception!(_native, InvalidInputError, CosimError, "An invalid scenario or FMU.");
create_exception!(_native, FileError, CosimError, "A file could not be read or written.");

/// The exception of the master's exit category, with `exit_code` and `category` attributes.
fn py_error(py: Python<'_>, message: &str, code: i32) -> PyErr {
    let (err, category) = match code {
        exit_code::SIMULATION_FAILED => {
            (SimulationError::new_err(message.to_string()), "simulation")
        }
        exit_code::USAGE => (UsageError::new_err(message.to_string()), "usage"),
        exit_code::IO => (FileError::new_err(message.to_string()), "io"),
        _ => (InvalidInputError::new_err(message.to_string()), "invalid-input"),
    };
    let value = err.value(py);
    // Attributes on a fresh exception instance cannot fail in practice; if they did, the
    // exception is still raised with its message.
    let _ = value.setattr("exit_code", code);
    let _ = value.setattr("category", category);
    err
}

fn to_py(py: Python<'_>, e: &Error) -> PyErr {
    py_error(py, &e.to_string(), e.exit_code())
}

/// A Python parameter value as a typed value: bool a Boolean, int an Integer (a Real when it
/// does not fit 32 bits and a float holds it exactly), float a Real, str a String, any other
/// number (numpy scalars) a Real; errors name it `label` (`params["x.y"]`, `at[0]["x.y"]`).
fn param_value(label: &str, v: &Bound<'_, PyAny>) -> PyResult<Value> {
    Ok(if v.is_instance_of::<PyBool>() {
        Value::Boolean(v.extract::<bool>()?)
    } else if v.is_instance_of::<PyInt>() {
        match v.extract::<i64>().map(i32::try_from) {
            Ok(Ok(i)) => Value::Integer(i),
            _ => Value::Real(exact_float(label, v)?),
        }
    } else if v.is_instance_of::<PyString>() {
        Value::String(v.extract::<String>()?)
    } else if let Ok(x) = v.extract::<f64>() {
        Value::Real(x)
    } else {
        return Err(py_error(
            v.py(),
            &format!("{label}: {} is not a bool, int, float or str", v.repr()?),
            exit_code::USAGE,
        ));
    })
}

/// The int `v` as the float that equals it (Python compares an int and a float exactly), or
/// an error naming `label`: a Real parameter is not silently rounded.
fn exact_float(label: &str, v: &Bound<'_, PyAny>) -> PyResult<f64> {
    let inexact = |why: &str| {
        let msg = format!("{label}: the int {} {why}; give a float", v.repr()?);
        Err(py_error(v.py(), &msg, exit_code::USAGE))
    };
    match v.extract::<f64>() {
        Ok(x) if v.eq(x)? => Ok(x),
        Ok(_) => inexact("is not exactly a float (it has more than 53 significant bits)"),
        Err(_) => inexact("is too large for a float"),
    }
}

#[allow(clippy::too_many_arguments)]
fn options(
    py: Python<'_>,
    params: Option<&Bound<'_, PyDict>>,
    start_time: Option<f64>,
    stop_time: Option<f64>,
    step: Option<f64>,
    record: Option<Vec<String>>,
    algorithm: &str,
) -> PyResult<RunOptions> {
    let mut opts = RunOptions {
        start: start_time,
        stop: stop_time,
        step,
        python_params: true,
        ..Default::default()
    };
    opts.record = record.unwrap_or_default();
    opts.method = match algorithm {
        "jacobi" => Method::Jacobi,
        "gauss-seidel" | "gauss_seidel" => Method::GaussSeidel,
        other => {
            let msg = format!("algorithm {other:?}: expected \"jacobi\" or \"gauss-seidel\"");
            return Err(py_error(py, &msg, exit_code::USAGE));
        }
    };
    opts.typed_params = typed_params(params)?;
    Ok(opts)
}

/// `{"component.variable": value}` as (name, value of its own type) pairs; errors name the
/// entry `params["component.variable"]`.
fn typed_params(d: Option<&Bound<'_, PyDict>>) -> PyResult<Vec<(String, Value)>> {
    let Some(d) = d else { return Ok(Vec::new()) };
    let typed = |(k, v): (Bound<'_, PyAny>, Bound<'_, PyAny>)| {
        let name: String = k.extract()?;
        let value = param_value(&format!("params[{name:?}]"), &v)?;
        Ok((name, value))
    };
    d.iter().map(typed).collect()
}

/// `at=[(time, {name: value}), ...]` as typed changes, in order, each naming its entry.
fn typed_at(at: Option<Vec<(f64, Bound<'_, PyDict>)>>) -> PyResult<Vec<TypedChange>> {
    let mut out = Vec::new();
    for (index, (time, changes)) in at.unwrap_or_default().into_iter().enumerate() {
        for (k, v) in changes.iter() {
            let name: String = k.extract()?;
            let value = param_value(&format!("at[{index}][{name:?}]"), &v)?;
            out.push(TypedChange { index, time, name, value });
        }
    }
    Ok(out)
}

fn set_value(d: &Bound<'_, PyDict>, key: &str, v: &Value) -> PyResult<()> {
    match v {
        Value::Real(x) => d.set_item(key, *x),
        Value::Integer(x) => d.set_item(key, *x),
        Value::Boolean(x) => d.set_item(key, *x),
        Value::String(x) => d.set_item(key, x),
    }
}

/// How often a run checks for Python signals.
const SIGNAL_POLL: Duration = Duration::from_millis(50);

/// Runs `f` on a thread of its own with the GIL released; meanwhile, every [`SIGNAL_POLL`],
/// this thread runs Python's signal handlers. When one raises (Ctrl-C's KeyboardInterrupt),
/// the run in `f` is asked to stop at its next communication point (its results are then
/// discarded, its instances reset as after any run) and the exception is raised once `f` has
/// returned. Signal handlers run only on Python's main thread; elsewhere this only waits.
fn interruptible<T: Send>(py: Python<'_>, f: impl FnOnce() -> T + Send) -> PyResult<T> {
    let stop = Arc::new(AtomicBool::new(false));
    let flag = Arc::clone(&stop);
    let (tx, mut rx) = mpsc::channel();
    std::thread::scope(|scope| {
        scope.spawn(move || {
            // The receiver is gone only if this thread raised already; nothing to tell then.
            let _ = tx.send(signals::with_stop_flag(flag, f));
        });
        let mut raised = None;
        loop {
            let (got, back) = py.detach(move || (rx.recv_timeout(SIGNAL_POLL), rx));
            rx = back;
            match got {
                Ok(out) => return raised.map_or(Ok(out), Err),
                // The run panicked: the scope re-raises its panic when it ends.
                Err(RecvTimeoutError::Disconnected) => {
                    return Err(PyRuntimeError::new_err("the run ended without a result"))
                }
                Err(RecvTimeoutError::Timeout) => {}
            }
            if raised.is_none() {
                if let Err(e) = py.check_signals() {
                    stop.store(true, Ordering::SeqCst);
                    raised = Some(e);
                }
            }
        }
    })
}

/// A scenario loaded once (SSP unpacked, FMU binaries loaded) for many runs.
#[pyclass(frozen, module = "exo_cosim._native")]
struct Session {
    inner: Arc<api::Session>,
    path: PathBuf,
}

#[pymethods]
impl Session {
    /// `load=False` reads only the descriptions: enough for `check`, not for `run`.
    /// `reuse=False` instantiates the FMUs afresh for every run instead of resetting them.
    #[new]
    #[pyo3(signature = (path, quiet = true, load = true, reuse = true))]
    fn new(py: Python<'_>, path: PathBuf, quiet: bool, load: bool, reuse: bool) -> PyResult<Self> {
        cosim_master::fmu::QUIET.store(quiet, Ordering::Relaxed);
        let p = path.clone();
        let open = move || match load {
            true => api::Session::open(&p),
            false => api::Session::describe(&p),
        };
        let mut inner = py.detach(open).map_err(|e| to_py(py, &e))?;
        inner.set_reuse(reuse);
        Ok(Session { inner: Arc::new(inner), path })
    }

    /// One line per FMU whose fmi2Reset failed (instantiated afresh for every later run).
    #[getter]
    fn notes(&self) -> Vec<String> {
        self.inner.notes()
    }

    #[getter]
    fn path(&self) -> PathBuf {
        self.path.clone()
    }

    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.inner.warnings()
    }

    /// Checks parameters, times and record patterns without running; returns the columns.
    #[pyo3(signature = (params = None, start_time = None, stop_time = None, step = None, record = None, algorithm = "jacobi", at = None))]
    #[allow(clippy::too_many_arguments)]
    fn check(
        &self,
        py: Python<'_>,
        params: Option<&Bound<'_, PyDict>>,
        start_time: Option<f64>,
        stop_time: Option<f64>,
        step: Option<f64>,
        record: Option<Vec<String>>,
        algorithm: &str,
        at: Option<Vec<(f64, Bound<'_, PyDict>)>>,
    ) -> PyResult<Vec<String>> {
        let mut opts = options(py, params, start_time, stop_time, step, record, algorithm)?;
        opts.typed_at = typed_at(at)?;
        Ok(self.inner.check(&opts).map_err(|e| to_py(py, &e))?.columns)
    }

    /// Runs once, the GIL released, on the instances of the previous run after fmi2Reset (or
    /// fresh ones). Options that fail before the run raise; a run that fails is returned with
    /// its error (see `RunResult.error`). Ctrl-C (any Python signal handler that raises) stops
    /// the run at its next communication point and raises (see [`interruptible`]).
    #[pyo3(signature = (params = None, start_time = None, stop_time = None, step = None, record = None, algorithm = "jacobi", settle = cosim_master::metrics::DEFAULT_SETTLE_S, log = None, at = None))]
    #[allow(clippy::too_many_arguments)]
    fn run(
        &self,
        py: Python<'_>,
        params: Option<&Bound<'_, PyDict>>,
        start_time: Option<f64>,
        stop_time: Option<f64>,
        step: Option<f64>,
        record: Option<Vec<String>>,
        algorithm: &str,
        settle: f64,
        log: Option<Vec<String>>,
        at: Option<Vec<(f64, Bound<'_, PyDict>)>>,
    ) -> PyResult<RunResult> {
        let mut opts = options(py, params, start_time, stop_time, step, record, algorithm)?;
        opts.fmu_log = log;
        opts.typed_at = typed_at(at)?;
        let checked = self.inner.check(&opts).map_err(|e| to_py(py, &e))?;
        let inner = Arc::clone(&self.inner);
        let (cols, result, plan) = interruptible(py, move || {
            let (cols, result) = inner.run_columns(&opts);
            (cols, result, Plan::new(&checked.columns))
        })?;
        let error = result.as_ref().err().map(|e| (e.to_string(), e.exit_code()));
        let metrics = match error {
            None => plan.compute(&cols, settle),
            Some(_) => vec![f64::NAN; plan.names().len()],
        };
        let warnings = result.map(|s| s.warnings).unwrap_or_default();
        Ok(RunResult { cols, metric_names: plan.names(), metrics, error, warnings })
    }
}

/// The results of one run, in memory.
#[pyclass(frozen, module = "exo_cosim._native")]
struct RunResult {
    cols: api::Columns,
    metric_names: Vec<String>,
    metrics: Vec<f64>,
    error: Option<(String, i32)>,
    warnings: Vec<String>,
}

fn le_bytes<T: Copy, const N: usize>(v: &[T], f: impl Fn(T) -> [u8; N]) -> Vec<u8> {
    v.iter().flat_map(|&x| f(x)).collect()
}

#[pymethods]
impl RunResult {
    /// The recorded columns, `component.variable`.
    #[getter]
    fn names(&self) -> Vec<String> {
        self.cols.names.clone()
    }

    /// The communication points as little-endian float64 bytes.
    fn time<'py>(&self, py: Python<'py>) -> Bound<'py, PyBytes> {
        PyBytes::new(py, &le_bytes(&self.cols.time, f64::to_le_bytes))
    }

    /// Column `i` as (dtype, data): "f8" / "i4" / "b1" with little-endian bytes, or "str"
    /// with a list of strings.
    fn column<'py>(&self, py: Python<'py>, i: usize) -> PyResult<(&'static str, Py<PyAny>)> {
        let Some(c) = self.cols.data.get(i) else {
            let n = self.cols.names.len();
            // A run that failed before its first point has names but no data.
            if i < n {
                return Ok(("f8", PyBytes::new(py, &[]).into_any().unbind()));
            }
            return Err(pyo3::exceptions::PyIndexError::new_err(format!("column {i} of {n}")));
        };
        Ok(match c {
            Column::Real(v) => {
                ("f8", PyBytes::new(py, &le_bytes(v, f64::to_le_bytes)).into_any().unbind())
            }
            Column::Integer(v) => {
                ("i4", PyBytes::new(py, &le_bytes(v, i32::to_le_bytes)).into_any().unbind())
            }
            Column::Boolean(v) => {
                let b: Vec<u8> = v.iter().map(|&x| x as u8).collect();
                ("b1", PyBytes::new(py, &b).into_any().unbind())
            }
            Column::String(v) => ("str", PyList::new(py, v)?.into_any().unbind()),
        })
    }

    /// The built-in metrics ({} of names to values; NaN for a failed run).
    #[getter]
    fn metrics<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for (k, v) in self.metric_names.iter().zip(&self.metrics) {
            d.set_item(k, *v)?;
        }
        Ok(d)
    }

    /// None, or (message, exit code) of the failure.
    #[getter]
    fn error(&self) -> Option<(String, i32)> {
        self.error.clone()
    }

    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.warnings.clone()
    }

    /// Writes the results file `cosim-master run -o PATH` writes for the same run, byte for
    /// byte (nothing is written for a run without a row). Raises `FileError` naming the path.
    fn write_csv(&self, py: Python<'_>, path: PathBuf) -> PyResult<()> {
        self.cols.write_csv(&path).map_err(|e| to_py(py, &e))
    }

    /// Raises the run's error as its `CosimError` subclass; does nothing for a success.
    fn raise_error(&self, py: Python<'_>) -> PyResult<()> {
        match &self.error {
            None => Ok(()),
            Some((m, c)) => Err(py_error(py, m, *c)),
        }
    }
}

/// The scenario's experiment, components, variables, connections and parameter bindings,
/// read without loading the FMU binaries.
#[pyfunction]
fn inspect<'py>(py: Python<'py>, path: PathBuf) -> PyResult<Bound<'py, PyDict>> {
    let (loaded, _) = execution::load(&path, false).map_err(|e| to_py(py, &e))?;
    let times = execution::experiment(&loaded, &RunOptions::default());
    let (s, sys) = (&loaded.scenario, &loaded.system);
    let out = PyDict::new(py);
    out.set_item("name", &s.name)?;
    out.set_item("file", &s.file)?;
    out.set_item("system", &s.system_name)?;
    let (start, stop, step) = match times {
        Ok((a, b, c)) => (Some(a), Some(b), Some(c)),
        Err(_) => (s.start_time, s.stop_time, s.step_size),
    };
    let exp = PyDict::new(py);
    exp.set_item("start_time", start)?;
    exp.set_item("stop_time", stop)?;
    exp.set_item("step", step)?;
    out.set_item("experiment", exp)?;
    let vars = PyList::empty(py);
    for c in &sys.components {
        for v in &c.model.variables {
            let d = PyDict::new(py);
            d.set_item("name", format!("{}.{}", c.name, v.name))?;
            d.set_item("component", &c.name)?;
            d.set_item("variable", &v.name)?;
            d.set_item("causality", v.causality.name())?;
            d.set_item("variability", v.variability.name())?;
            d.set_item("type", v.ty.name())?;
            d.set_item("unit", v.unit.as_deref())?;
            d.set_item("description", v.description.as_deref())?;
            match &v.start {
                Some(x) => set_value(&d, "start", x)?,
                None => d.set_item("start", py.None())?,
            }
            vars.append(d)?;
        }
    }
    out.set_item("variables", vars)?;
    let conns: Vec<(String, String)> =
        sys.connections.iter().map(|c| (sys.var_name(c.from), sys.var_name(c.to))).collect();
    out.set_item("connections", conns)?;
    let params = PyDict::new(py);
    for p in &sys.parameters {
        set_value(&params, &sys.var_name(p.var), &p.value)?;
    }
    out.set_item("parameters", params)?;
    let warnings: Vec<&String> = s.warnings.iter().chain(&sys.warnings).collect();
    out.set_item("warnings", warnings)?;
    Ok(out)
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add_class::<Session>()?;
    m.add_class::<RunResult>()?;
    muscles::register(m)?;
    m.add_class::<env::EnvTemplate>()?;
    m.add_class::<env::StepEnv>()?;
    m.add_class::<env::StepVecEnv>()?;
    m.add_function(wrap_pyfunction!(inspect, m)?)?;
    osim::register(m)?;
    bench::register(m)?;
    m.add("CosimError", py.get_type::<CosimError>())?;
    m.add("SimulationError", py.get_type::<SimulationError>())?;
    m.add("UsageError", py.get_type::<UsageError>())?;
    m.add("InvalidInputError", py.get_type::<InvalidInputError>())?;
    m.add("FileError", py.get_type::<FileError>())?;
    Ok(())
}
