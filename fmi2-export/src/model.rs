//! What a model implements. Everything FMI-specific (call sequence, C types, pointers, logging,
//! state serialization) lives in the layer; a model sees only its variables and time.

use std::path::PathBuf;

use serde::{de::DeserializeOwned, Serialize};

use crate::spec::{ModelSpec, Value, Vr};

/// How bad a model failure is; mapped onto fmi2Discard / fmi2Error / fmi2Fatal.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Severity {
    /// `fmi2Discard`: the step is refused but the instance stays usable (the importer may
    /// retry with a smaller step or stop); outside a step, the call fails without a state change.
    Discard,
    /// `fmi2Error`: the instance moves to its Error state; `fmi2Reset` can start over.
    Error,
    /// `fmi2Fatal`: the instance can no longer be used; only freeing it remains.
    Fatal,
}

/// A model failure with the reason a user reads in the master's log.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ModelError {
    /// Which FMI status the failure becomes.
    pub severity: Severity,
    /// Why, for a user: names the variable, value or condition at fault.
    pub message: String,
}

impl ModelError {
    /// A failure reported as fmi2Error.
    pub fn error(message: impl Into<String>) -> Self {
        ModelError { severity: Severity::Error, message: message.into() }
    }
    /// A failure reported as fmi2Discard.
    pub fn discard(message: impl Into<String>) -> Self {
        ModelError { severity: Severity::Discard, message: message.into() }
    }
    /// A failure reported as fmi2Fatal.
    pub fn fatal(message: impl Into<String>) -> Self {
        ModelError { severity: Severity::Fatal, message: message.into() }
    }
}

impl From<String> for ModelError {
    fn from(s: String) -> Self {
        ModelError::error(s)
    }
}

impl From<&str> for ModelError {
    fn from(s: &str) -> Self {
        ModelError::error(s)
    }
}

impl std::fmt::Display for ModelError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}

/// The result of a model callback: `T` (by default nothing) or the failure to report.
pub type ModelResult<T = ()> = Result<T, ModelError>;

/// The current values of every variable, indexed by value reference.
#[derive(Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Values {
    values: Vec<Value>,
    /// While on (the model's step), the value each write replaced, so that a failed step is
    /// undone without copying the whole table before every step.
    #[serde(skip)]
    journal: Journal,
}

/// The writes of a step in progress: (value reference, value before the write), in order.
#[derive(Debug, Default)]
struct Journal {
    on: bool,
    old: Vec<(Vr, Value)>,
}

/// Bookkeeping of a step, not part of the values: two tables with the same values are equal.
impl PartialEq for Journal {
    fn eq(&self, _: &Journal) -> bool {
        true
    }
}

impl Clone for Values {
    fn clone(&self) -> Self {
        Values { values: self.values.clone(), journal: Journal::default() }
    }
    /// Reuses the allocation.
    fn clone_from(&mut self, source: &Self) {
        self.values.clone_from(&source.values);
    }
}

impl Values {
    /// Every variable at its start value.
    pub fn from_spec(spec: &ModelSpec) -> Self {
        let values = spec.variables.iter().map(|v| v.start.clone()).collect();
        Values { values, journal: Journal::default() }
    }

    /// Starts recording every write (the layer, before the model's step).
    pub(crate) fn begin_journal(&mut self) {
        self.journal.old.clear();
        self.journal.on = true;
    }

    /// Stops recording; with `undo`, every write since [`Values::begin_journal`] is undone,
    /// the latest first, so each variable gets back the value it had before the step.
    pub(crate) fn end_journal(&mut self, undo: bool) {
        self.journal.on = false;
        if undo {
            while let Some((vr, old)) = self.journal.old.pop() {
                self.values[vr as usize] = old;
            }
        }
        self.journal.old.clear();
    }

    /// Notes the value at `vr` before a write, while the journal is on.
    fn note(&mut self, vr: Vr) {
        if self.journal.on {
            if let Some(v) = self.values.get(vr as usize) {
                self.journal.old.push((vr, v.clone()));
            }
        }
    }

    /// The number of variables (one past the highest value reference).
    pub fn len(&self) -> usize {
        self.values.len()
    }
    /// Whether the table has no variables.
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }

    /// The value at `vr`, or `None` for an unknown value reference.
    pub fn get(&self, vr: Vr) -> Option<&Value> {
        self.values.get(vr as usize)
    }
    /// The value at `vr` for writing, or `None` for an unknown value reference. The caller
    /// keeps the variable's type (the typed setters below panic on a mismatch instead).
    pub fn get_mut(&mut self, vr: Vr) -> Option<&mut Value> {
        self.note(vr);
        self.values.get_mut(vr as usize)
    }

    /// The Real at `vr`. Model code passes its own value references, so a wrong type is a bug
    /// in the model; the layer turns the panic into fmi2Error.
    pub fn real(&self, vr: Vr) -> f64 {
        match self.values.get(vr as usize) {
            Some(Value::Real(x)) => *x,
            other => panic!("value reference {vr} is not a Real: {other:?}"),
        }
    }
    /// Writes the Real at `vr`; panics, like [`Values::real`], when it is not a Real.
    pub fn set_real(&mut self, vr: Vr, x: f64) {
        // The journal entry written here, not by `note`: no clone of a `Value` per write.
        match self.values.get_mut(vr as usize) {
            Some(Value::Real(v)) => {
                if self.journal.on {
                    self.journal.old.push((vr, Value::Real(*v)));
                }
                *v = x
            }
            other => panic!("value reference {vr} is not a Real: {other:?}"),
        }
    }
    /// The Integer (or enumeration value) at `vr`; panics, like [`Values::real`], on a
    /// wrong type.
    pub fn integer(&self, vr: Vr) -> i32 {
        match self.values.get(vr as usize) {
            Some(Value::Integer(x)) => *x,
            other => panic!("value reference {vr} is not an Integer: {other:?}"),
        }
    }
    /// Writes the Integer at `vr`; panics on a wrong type.
    pub fn set_integer(&mut self, vr: Vr, x: i32) {
        self.note(vr);
        match self.values.get_mut(vr as usize) {
            Some(Value::Integer(v)) => *v = x,
            other => panic!("value reference {vr} is not an Integer: {other:?}"),
        }
    }
    /// The Boolean at `vr`; panics on a wrong type.
    pub fn boolean(&self, vr: Vr) -> bool {
        match self.values.get(vr as usize) {
            Some(Value::Boolean(x)) => *x,
            other => panic!("value reference {vr} is not a Boolean: {other:?}"),
        }
    }
    /// Writes the Boolean at `vr`; panics on a wrong type.
    pub fn set_boolean(&mut self, vr: Vr, x: bool) {
        self.note(vr);
        match self.values.get_mut(vr as usize) {
            Some(Value::Boolean(v)) => *v = x,
            other => panic!("value reference {vr} is not a Boolean: {other:?}"),
        }
    }
    /// The String at `vr`; panics on a wrong type.
    pub fn string(&self, vr: Vr) -> &str {
        match self.values.get(vr as usize) {
            Some(Value::String(x)) => x,
            other => panic!("value reference {vr} is not a String: {other:?}"),
        }
    }
    /// Writes the String at `vr`, reusing its allocation; panics on a wrong type.
    pub fn set_string(&mut self, vr: Vr, x: &str) {
        self.note(vr);
        match self.values.get_mut(vr as usize) {
            Some(Value::String(v)) => {
                v.clear();
                v.push_str(x)
            }
            other => panic!("value reference {vr} is not a String: {other:?}"),
        }
    }
}

/// Where the model runs: given at instantiation.
#[derive(Clone, Debug, Default)]
pub struct Env {
    /// The `instanceName` given to `fmi2Instantiate`.
    pub instance_name: String,
    /// The FMU's unpacked `resources/` folder, when the importer gave a `file:` URI.
    pub resources: Option<PathBuf>,
}

/// Messages from model code, forwarded to the importer's logger with the instance name.
pub trait Log {
    /// Sends `message` under `category`. Through the FMI layer, `"logStatusWarning"` and
    /// `"logStatusError"` reach the importer as warnings and errors whatever the debug-logging
    /// settings; other categories (`"logEvents"`) only when debug logging selects them.
    fn log(&mut self, category: &str, message: &str);
}

/// A log that drops everything (for in-process use and tests).
pub struct NoLog;
impl Log for NoLog {
    fn log(&mut self, _category: &str, _message: &str) {}
}

/// A model exported through the FMI 2.0 layer.
///
/// The model struct holds only internal state (integrator state, physics world); inputs,
/// outputs and parameters live in [`Values`]. `Serialize + Deserialize` is what makes
/// fmi2GetFMUstate / fmi2SerializeFMUstate work: a serialized model plus its `Values` must
/// continue bit-identically.
pub trait Model: Sized + Serialize + DeserializeOwned + 'static {
    /// Whether the layer checks that every Real output and calculated parameter is finite
    /// after initialization, each evaluation and each step, failing with fmi2Error naming the
    /// first that is not. Only a fixture standing in for FMUs that do not check (to test an
    /// importer's own checks) turns it off.
    const CHECK_OUTPUTS: bool = true;

    /// The variable table, built once.
    fn spec() -> &'static ModelSpec;

    /// Called by fmi2Instantiate and fmi2Reset. Parameters are still at their start values.
    fn new(env: &Env) -> ModelResult<Self>;

    /// Parameters and inputs as set so far are the ones to use: check them, build what depends
    /// on them, and compute the initial outputs and calculated parameters. An output may use
    /// only parameters and the inputs it declares in `depends_on` (that is what
    /// modelDescription.xml tells importers that order initialization). Runs at the first
    /// read in initialization mode and again at fmi2ExitInitializationMode if a value changed
    /// since, so it must start from the parameters each time (idempotent).
    fn initialize(&mut self, values: &mut Values, env: &Env, log: &mut dyn Log) -> ModelResult;

    /// Recompute outputs that depend directly on inputs (declared with `depends_on`). Called
    /// only after `initialize`, before a read, when an input changed since the last
    /// evaluation. Models without direct feedthrough keep the default.
    fn evaluate(&mut self, values: &mut Values, log: &mut dyn Log) -> ModelResult {
        let _ = (values, log);
        Ok(())
    }

    /// Advance from `t` to `t + h`, with inputs held over the interval. On `Err` the layer
    /// restores `values`; the model must leave its own state as it was (compute into locals
    /// and commit at the end), so that a discarded step can be retried or abandoned.
    fn do_step(&mut self, values: &mut Values, t: f64, h: f64, log: &mut dyn Log) -> ModelResult;

    /// Checks a model state decoded from the importer's bytes (fmi2SetFMUstate,
    /// fmi2DeSerializeFMUstate) against the model's own invariants, with `values` already
    /// checked against the variable table. The message says what is wrong. States the layer
    /// saved itself always pass; the default accepts everything that decodes.
    fn check_state(&self, values: &Values) -> Result<(), String> {
        let _ = values;
        Ok(())
    }
}

#[cfg(test)]
mod journal_tests {
    use super::*;
    use crate::spec::SpecBuilder;

    #[test]
    fn an_undone_step_gets_every_written_value_back_and_a_kept_one_keeps_them() {
        let info = crate::spec::test_info("j");
        let mut b = SpecBuilder::new(info);
        let x = b.output("x", Value::Real(1.0), "x").vr();
        let n = b.output("n", Value::Integer(3), "n").vr();
        let s = b.local("s", Value::String("a".into()), "s").vr();
        let spec = b.build();
        let mut v = Values::from_spec(&spec);
        let before = v.clone();
        v.begin_journal();
        v.set_real(x, 2.0);
        v.set_real(x, 3.0);
        v.set_integer(n, 4);
        v.set_string(s, "bc");
        if let Some(Value::Real(r)) = v.get_mut(x) {
            *r = 5.0;
        }
        v.end_journal(true);
        assert_eq!(v.values, before.values);
        v.begin_journal();
        v.set_real(x, 2.0);
        v.end_journal(false);
        assert_eq!(v.real(x), 2.0);
        // Outside a step nothing is recorded.
        v.set_real(x, 7.0);
        assert!(v.journal.old.is_empty());
    }
}
