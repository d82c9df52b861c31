//! The safe interface the algorithm drives. [`crate::fmu::FmuSlave`] implements it over a
//! loaded FMU; [`MockSlave`] implements it in plain Rust for the algorithm's tests.

use std::sync::{Arc, Mutex};

/// fmi2Status.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    /// The call succeeded.
    Ok,
    /// It succeeded, with something to look at in the log.
    Warning,
    /// The FMU cannot go on from here; the results up to now are valid (doStep only).
    Discard,
    /// The call failed; the instance may be freed or reset.
    Error,
    /// The instance is unusable; no further call may be made to it.
    Fatal,
    /// An asynchronous doStep is still running (never, as cosim-master steps synchronously).
    Pending,
}

impl Status {
    /// The status an FMU returned as its C value (an out-of-range value counts as fatal).
    pub fn from_raw(s: i32) -> Status {
        match s {
            0 => Status::Ok,
            1 => Status::Warning,
            2 => Status::Discard,
            3 => Status::Error,
            4 => Status::Fatal,
            5 => Status::Pending,
            // An out-of-range status is a broken FMU: treat it as fatal.
            _ => Status::Fatal,
        }
    }
    /// The status as FMI spells it (`fmi2OK` without the prefix): "OK", "Warning", ...
    pub fn name(self) -> &'static str {
        match self {
            Status::Ok => "OK",
            Status::Warning => "Warning",
            Status::Discard => "Discard",
            Status::Error => "Error",
            Status::Fatal => "Fatal",
            Status::Pending => "Pending",
        }
    }
}

impl std::fmt::Display for Status {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// One FMU instance in Co-Simulation, as the algorithm sees it. `Send`: with `--parallel`,
/// Jacobi steps each instance on a thread of its own (one call at a time per instance).
pub trait Slave: Send {
    /// fmi2SetupExperiment: the start time and, when known, the stop time of the run.
    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Status;
    /// fmi2EnterInitializationMode.
    fn enter_initialization_mode(&mut self) -> Status;
    /// fmi2ExitInitializationMode: initialization done, ready to step.
    fn exit_initialization_mode(&mut self) -> Status;
    /// fmi2SetReal of these value references.
    fn set_real(&mut self, vr: &[u32], values: &[f64]) -> Status;
    /// fmi2GetReal of these value references into `values`.
    fn get_real(&mut self, vr: &[u32], values: &mut [f64]) -> Status;
    /// fmi2SetInteger of these value references.
    fn set_integer(&mut self, vr: &[u32], values: &[i32]) -> Status;
    /// fmi2GetInteger of these value references into `values`.
    fn get_integer(&mut self, vr: &[u32], values: &mut [i32]) -> Status;
    /// fmi2SetBoolean of these value references.
    fn set_boolean(&mut self, vr: &[u32], values: &[bool]) -> Status;
    /// fmi2GetBoolean of these value references into `values`.
    fn get_boolean(&mut self, vr: &[u32], values: &mut [bool]) -> Status;
    /// fmi2SetString of these value references.
    fn set_string(&mut self, vr: &[u32], values: &[String]) -> Status;
    /// fmi2GetString of these value references into `values`.
    fn get_string(&mut self, vr: &[u32], values: &mut [String]) -> Status;
    /// fmi2DoStep from communication time `t` over the step `h`.
    fn do_step(&mut self, t: f64, h: f64) -> Status;
    /// fmi2Terminate: the run is over.
    fn terminate(&mut self) -> Status;
    /// fmi2Reset: back to the state right after fmi2Instantiate, every variable at its start
    /// value, for another run of the same instance.
    fn reset(&mut self) -> Status;
    /// fmi2GetFMUstate into the slave's one saved-state slot (replacing what it held), for
    /// [`Slave::restore_state`]. Error when the FMU cannot save its state.
    fn save_state(&mut self) -> Status {
        Status::Error
    }
    /// fmi2SetFMUstate from the slot [`Slave::save_state`] filled; Error when it is empty.
    fn restore_state(&mut self) -> Status {
        Status::Error
    }
    /// The slave a wrapper wraps (for reuse after a run); any other slave itself.
    fn into_inner(self: Box<Self>) -> Box<dyn Slave>;
    /// The last Warning/Error/Fatal message the FMU logged, for error reports.
    fn last_message(&self) -> Option<String> {
        None
    }
    /// At the start of every run. `--fmu-log`: `Some(categories)` turns the FMU's debug
    /// logging on for those (every category when empty) and prints all its messages; `None`:
    /// every category, warnings and errors printed. The lines kept for `recent_log` start
    /// afresh.
    fn set_log(&mut self, _echo: Option<&[String]>) -> Status {
        Status::Ok
    }
    /// The FMU's last log lines, oldest first, for error reports (kept with or without
    /// `--fmu-log`).
    fn recent_log(&self) -> Vec<String> {
        Vec::new()
    }
}

/// The variables of a mock: values by value reference.
#[derive(Clone, Debug, Default)]
pub struct MockState {
    /// Real values by value reference.
    pub real: Vec<f64>,
    /// Integer values by value reference.
    pub integer: Vec<i32>,
    /// Boolean values by value reference.
    pub boolean: Vec<bool>,
    /// String values by value reference.
    pub string: Vec<String>,
}

type StepFn = Box<dyn FnMut(&mut MockState, f64, f64) -> Status + Send>;
type EvalFn = Box<dyn FnMut(&mut MockState) + Send>;

/// A slave written in Rust: `step` advances the state, `eval` recomputes direct-feedthrough
/// outputs from the inputs (called before every get, as an FMU evaluates lazily). Every call is
/// appended to `calls` (`"name.doStep(t)"`, `"name.set(vr)"`, …) so tests can check the order.
pub struct MockSlave {
    /// The instance's name, in the call log.
    pub name: String,
    /// The current values.
    pub state: MockState,
    /// The state `reset` restores, and the status it returns.
    initial: MockState,
    /// What `reset` returns (a test sets a failure here).
    pub reset_status: Status,
    /// What `save_state` took, for `restore_state`.
    saved: Option<MockState>,
    step: StepFn,
    eval: EvalFn,
    /// Every call made, in order, shared with the test.
    pub calls: Arc<Mutex<Vec<String>>>,
    /// The message `last_message` reports.
    pub message: Option<String>,
}

impl MockSlave {
    /// A mock named `name` starting at `state`, stepped by `step`, evaluated by `eval`, logging its
    /// calls into `calls`.
    pub fn new(
        name: &str,
        state: MockState,
        step: impl FnMut(&mut MockState, f64, f64) -> Status + Send + 'static,
        eval: impl FnMut(&mut MockState) + Send + 'static,
        calls: Arc<Mutex<Vec<String>>>,
    ) -> Self {
        MockSlave {
            name: name.to_string(),
            initial: state.clone(),
            reset_status: Status::Ok,
            saved: None,
            state,
            step: Box::new(step),
            eval: Box::new(eval),
            calls,
            message: None,
        }
    }

    fn log(&self, s: String) {
        if let Ok(mut c) = self.calls.lock() {
            c.push(format!("{}.{s}", self.name));
        }
    }
}

fn set<T: Clone>(store: &mut [T], vr: &[u32], values: &[T]) -> Status {
    for (r, v) in vr.iter().zip(values) {
        match store.get_mut(*r as usize) {
            Some(slot) => *slot = v.clone(),
            None => return Status::Error,
        }
    }
    Status::Ok
}

fn get<T: Clone>(store: &[T], vr: &[u32], values: &mut [T]) -> Status {
    for (r, v) in vr.iter().zip(values.iter_mut()) {
        match store.get(*r as usize) {
            Some(x) => *v = x.clone(),
            None => return Status::Error,
        }
    }
    Status::Ok
}

impl Slave for MockSlave {
    fn setup_experiment(&mut self, start: f64, _stop: Option<f64>) -> Status {
        self.log(format!("setup({start})"));
        Status::Ok
    }
    fn enter_initialization_mode(&mut self) -> Status {
        self.log("enterInit".into());
        Status::Ok
    }
    fn exit_initialization_mode(&mut self) -> Status {
        self.log("exitInit".into());
        Status::Ok
    }
    fn set_real(&mut self, vr: &[u32], values: &[f64]) -> Status {
        self.log(format!("setReal({vr:?})"));
        set(&mut self.state.real, vr, values)
    }
    fn get_real(&mut self, vr: &[u32], values: &mut [f64]) -> Status {
        (self.eval)(&mut self.state);
        get(&self.state.real, vr, values)
    }
    fn set_integer(&mut self, vr: &[u32], values: &[i32]) -> Status {
        self.log(format!("setInteger({vr:?})"));
        set(&mut self.state.integer, vr, values)
    }
    fn get_integer(&mut self, vr: &[u32], values: &mut [i32]) -> Status {
        (self.eval)(&mut self.state);
        get(&self.state.integer, vr, values)
    }
    fn set_boolean(&mut self, vr: &[u32], values: &[bool]) -> Status {
        self.log(format!("setBoolean({vr:?})"));
        set(&mut self.state.boolean, vr, values)
    }
    fn get_boolean(&mut self, vr: &[u32], values: &mut [bool]) -> Status {
        (self.eval)(&mut self.state);
        get(&self.state.boolean, vr, values)
    }
    fn set_string(&mut self, vr: &[u32], values: &[String]) -> Status {
        self.log(format!("setString({vr:?})"));
        set(&mut self.state.string, vr, values)
    }
    fn get_string(&mut self, vr: &[u32], values: &mut [String]) -> Status {
        (self.eval)(&mut self.state);
        get(&self.state.string, vr, values)
    }
    fn do_step(&mut self, t: f64, h: f64) -> Status {
        self.log(format!("doStep({t})"));
        (self.step)(&mut self.state, t, h)
    }
    fn terminate(&mut self) -> Status {
        self.log("terminate".into());
        Status::Ok
    }
    fn reset(&mut self) -> Status {
        self.log("reset".into());
        if self.reset_status == Status::Ok {
            self.state = self.initial.clone();
        }
        self.reset_status
    }
    fn save_state(&mut self) -> Status {
        self.log("saveState".into());
        self.saved = Some(self.state.clone());
        Status::Ok
    }
    fn restore_state(&mut self) -> Status {
        self.log("restoreState".into());
        match &self.saved {
            Some(s) => {
                self.state = s.clone();
                Status::Ok
            }
            None => Status::Error,
        }
    }
    fn into_inner(self: Box<Self>) -> Box<dyn Slave> {
        self
    }
    fn last_message(&self) -> Option<String> {
        self.message.clone()
    }
}
