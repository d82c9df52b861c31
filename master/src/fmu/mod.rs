//! FMU handling: unpack the archive (through the cache of unpacked FMUs, [`cache`], or into a
//! temporary directory removed on drop), read and check
//! the model description, load `binaries/linux64/<modelIdentifier>.so`, resolve every fmi2
//! symbol, and create instances. All unsafe code of the master is in this module.

pub mod cache;
pub mod ffi;
pub mod loader;
pub mod parsed;
mod python;
pub mod signals;
pub mod turn;

use crate::error::Error;
use crate::modeldesc::ModelInfo;
use crate::slave::{Slave, Status};
use ffi::*;
use std::collections::VecDeque;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::mem::ManuallyDrop;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Arc, Mutex};
use turn::PythonTurn;

/// Suppresses the forwarding of FMU log messages to stderr (`--quiet`).
pub static QUIET: AtomicBool = AtomicBool::new(false);

/// How many of an instance's last log lines are kept for error reports.
pub const LOG_LINES: usize = 20;
/// Longer log lines are cut to this many bytes in that record (not when printed).
const LOG_LINE_BYTES: usize = 4096;

/// Reads `modelDescription.xml` of an FMU file without loading its binary (for `inspect`).
pub fn read_model_description(path: &Path) -> Result<ModelInfo, Error> {
    read_model_description_as(path, &path.display().to_string())
}

/// [`read_model_description`], naming the FMU `shown` in errors (`scenario.ssp:resources/x.fmu`
/// for an FMU unpacked from an archive).
pub fn read_model_description_as(path: &Path, shown: &str) -> Result<ModelInfo, Error> {
    let shown = shown.to_string();
    let mut zip = crate::archive::Archive::open(path, crate::archive::Limits::from_env()?)
        .map_err(as_fmu_error)?;
    let bytes = zip.read("modelDescription.xml").map_err(as_fmu_error)?;
    let bytes = bytes.ok_or_else(|| Error::Fmu {
        file: shown.clone(),
        message: "no modelDescription.xml at the root of the archive".into(),
    })?;
    let text = String::from_utf8(bytes).map_err(|e| Error::Fmu {
        file: shown.clone(),
        message: format!("cannot read modelDescription.xml: {e}"),
    })?;
    let model = ModelInfo::parse(&text, &format!("{shown}/modelDescription.xml"))?;
    // An FMU without Co-Simulation can still be inspected; its identifier names no binary here.
    if let Ok(id) = model.check_cosimulation(&shown) {
        loader::check_identifier(id, &shown)?;
    }
    Ok(model)
}

/// An error naming a path in the temporary directory `unpacked` (with its trailing `/`) names
/// it inside the user's FMU `shown` instead.
fn hide_dir(e: Error, unpacked: &str, shown: &str) -> Error {
    let fix = |s: String| s.replace(unpacked, &format!("{shown}:"));
    match e {
        Error::Fmu { file, message } => Error::Fmu { file: fix(file), message: fix(message) },
        Error::Xml { file, line, message } => {
            Error::Xml { file: fix(file), line, message: fix(message) }
        }
        e => e,
    }
}

/// Archive errors about an FMU are reported as FMU errors (same file, same message).
fn as_fmu_error(e: Error) -> Error {
    match e {
        Error::Archive { file, message } => Error::Fmu { file, message },
        e => e,
    }
}

/// The typed entry points the master calls (the rest are only checked to exist).
struct Functions {
    instantiate: fmi2InstantiateTYPE,
    free_instance: fmi2FreeInstanceTYPE,
    setup_experiment: fmi2SetupExperimentTYPE,
    enter_initialization_mode: fmi2ComponentCallTYPE,
    exit_initialization_mode: fmi2ComponentCallTYPE,
    terminate: fmi2ComponentCallTYPE,
    reset: fmi2ComponentCallTYPE,
    set_debug_logging: fmi2SetDebugLoggingTYPE,
    get_real: fmi2GetRealTYPE,
    get_integer: fmi2GetIntegerTYPE,
    get_boolean: fmi2GetBooleanTYPE,
    get_string: fmi2GetStringTYPE,
    set_real: fmi2SetRealTYPE,
    set_integer: fmi2SetIntegerTYPE,
    set_boolean: fmi2SetBooleanTYPE,
    set_string: fmi2SetStringTYPE,
    do_step: fmi2DoStepTYPE,
    get_fmu_state: fmi2GetFMUstateTYPE,
    set_fmu_state: fmi2SetFMUstateTYPE,
    free_fmu_state: fmi2FreeFMUstateTYPE,
}

/// An unpacked, loaded FMU. Shared (`Arc`) by its instances; the library is unloaded and the
/// directory removed only after the last instance is freed.
///
/// Once a call returns fmi2Fatal, "the model computations are irreparably corrupted for all
/// FMU instances" and "it is not possible to call any other function for any of the FMU
/// instances" (FMI 2.0, section 2.1.3): from then on no function of the library is called,
/// not fmi2FreeInstance, not fmi2Instantiate, and the library is never unloaded (unloading
/// runs its finalizers: pythonfmu's finalizes its Python interpreter, which crashed on the
/// state the failed call left). New instances come from the FMU loaded again (unpacked anew,
/// so its library is a separate copy in the process).
pub struct Fmu {
    /// The FMU's file, as messages name it.
    pub file: String,
    /// Its model description (shared with the systems resolved from it).
    pub model: Arc<ModelInfo>,
    fns: Functions,
    fatal: AtomicBool,
    /// Exported with pythonfmu: its calls take the process-wide Python turn ([`turn`]).
    python: bool,
    /// The archive, for loading it again after a Fatal, and that copy once loaded.
    path: PathBuf,
    reloaded: Mutex<Option<Arc<Fmu>>>,
    // Closed in `Drop` (unless fatal), before the directory is removed (or the cache entry
    // released) with the fields.
    lib: ManuallyDrop<libloading::Library>,
    dir: cache::Unpacked,
}

impl Drop for Fmu {
    fn drop(&mut self) {
        if self.is_fatal() {
            return;
        }
        // SAFETY: `lib` is dropped exactly once, here; the function pointers copied from it
        // (`fns`) are only used through instances, and every instance holds an `Arc` to this
        // `Fmu`, so none is left.
        unsafe { ManuallyDrop::drop(&mut self.lib) };
    }
}

impl std::fmt::Debug for Fmu {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Fmu({})", self.file)
    }
}

fn file_uri(p: &Path) -> String {
    let mut s = String::from("file://");
    for b in p.to_string_lossy().bytes() {
        match b {
            b'A'..=b'Z' | b'a'..=b'z' | b'0'..=b'9' | b'/' | b'-' | b'_' | b'.' | b'~' => {
                s.push(b as char)
            }
            _ => s.push_str(&format!("%{b:02X}")),
        }
    }
    s
}

impl Fmu {
    /// Unpacks, checks and loads an FMU.
    pub fn open(path: &Path) -> Result<Arc<Fmu>, Error> {
        Fmu::open_as(path, &path.display().to_string())
    }

    /// [`Fmu::open`], naming the FMU `shown` in errors and in [`Fmu::file`]; a path inside the
    /// temporary directory it is unpacked to is shown as `shown:path/in/the/fmu`.
    pub fn open_as(path: &Path, shown: &str) -> Result<Arc<Fmu>, Error> {
        Fmu::open_with(path, shown, false)
    }

    /// `fresh`: unpacked into a temporary directory of its own, not taken from the cache, so
    /// that its library is a copy of its own in the process (a cached one is the same file for
    /// every load, which the dynamic loader loads once).
    fn open_with(path: &Path, shown: &str, fresh: bool) -> Result<Arc<Fmu>, Error> {
        let file = shown.to_string();
        if !crate::archive::deferred::exists(path) {
            return Err(Error::Fmu { file, message: "file not found".into() });
        }
        let dir = if fresh {
            cache::Unpacked::Temp(crate::archive::unpack_fmu(path).map_err(as_fmu_error)?)
        } else {
            cache::unpack(path, shown).map_err(as_fmu_error)?
        };
        let unpacked = format!("{}/", dir.path().display());
        let fmu = Fmu::load(dir, file, path).map_err(|e| hide_dir(e, &unpacked, shown))?;
        // Such an FMU's library must not be shared with another load of it.
        if fmu.dir.is_cached() && fmu.model.can_be_instantiated_only_once_per_process {
            return Fmu::open_with(path, shown, true);
        }
        Ok(fmu)
    }

    fn load(dir: cache::Unpacked, file: String, path: &Path) -> Result<Arc<Fmu>, Error> {
        let md_path = dir.path().join("modelDescription.xml");
        let text = std::fs::read_to_string(&md_path).map_err(|_| Error::Fmu {
            file: file.clone(),
            message: "no modelDescription.xml at the root of the archive".into(),
        })?;
        let model = parsed::model_info(&dir, &text, &file)?;
        let id = model.check_cosimulation(&file)?.to_string();
        loader::check_identifier(&id, &file)?;
        let so = loader::binary_path(dir.path(), &id, &file)?;
        let lib = loader::load(&so, dir.path(), &id, &file)?;
        for name in ALL_SYMBOLS {
            // SAFETY: only the symbol's presence is checked; the pointer is not used.
            let found = unsafe { lib.get::<unsafe extern "C" fn()>(name.as_bytes()) };
            if found.is_err() {
                return Err(Error::Fmu {
                    file,
                    message: format!(
                        "binaries/linux64/{id}.so does not export the function {name}"
                    ),
                });
            }
        }
        macro_rules! sym {
            ($name:literal, $ty:ty) => {{
                // SAFETY: the symbol exists (checked above) and FMI 2.0 fixes its C signature,
                // which `$ty` transcribes. The pointer is copied out; it stays valid while
                // `lib` is loaded, and `lib` lives in the same `Fmu` as the copies.
                let s = unsafe { lib.get::<$ty>($name.as_bytes()) }.map_err(|e| Error::Fmu {
                    file: file.clone(),
                    message: format!("{}: {e}", $name),
                })?;
                *s
            }};
        }
        let fns = Functions {
            instantiate: sym!("fmi2Instantiate", fmi2InstantiateTYPE),
            free_instance: sym!("fmi2FreeInstance", fmi2FreeInstanceTYPE),
            setup_experiment: sym!("fmi2SetupExperiment", fmi2SetupExperimentTYPE),
            enter_initialization_mode: sym!("fmi2EnterInitializationMode", fmi2ComponentCallTYPE),
            exit_initialization_mode: sym!("fmi2ExitInitializationMode", fmi2ComponentCallTYPE),
            terminate: sym!("fmi2Terminate", fmi2ComponentCallTYPE),
            reset: sym!("fmi2Reset", fmi2ComponentCallTYPE),
            set_debug_logging: sym!("fmi2SetDebugLogging", fmi2SetDebugLoggingTYPE),
            get_real: sym!("fmi2GetReal", fmi2GetRealTYPE),
            get_integer: sym!("fmi2GetInteger", fmi2GetIntegerTYPE),
            get_boolean: sym!("fmi2GetBoolean", fmi2GetBooleanTYPE),
            get_string: sym!("fmi2GetString", fmi2GetStringTYPE),
            set_real: sym!("fmi2SetReal", fmi2SetRealTYPE),
            set_integer: sym!("fmi2SetInteger", fmi2SetIntegerTYPE),
            set_boolean: sym!("fmi2SetBoolean", fmi2SetBooleanTYPE),
            set_string: sym!("fmi2SetString", fmi2SetStringTYPE),
            do_step: sym!("fmi2DoStep", fmi2DoStepTYPE),
            get_fmu_state: sym!("fmi2GetFMUstate", fmi2GetFMUstateTYPE),
            set_fmu_state: sym!("fmi2SetFMUstate", fmi2SetFMUstateTYPE),
            free_fmu_state: sym!("fmi2FreeFMUstate", fmi2FreeFMUstateTYPE),
        };
        let (fatal, lib) = (AtomicBool::new(false), ManuallyDrop::new(lib));
        let (path, reloaded) = (path.to_path_buf(), Mutex::new(None));
        let python = turn::is_pythonfmu(dir.path());
        let model = Arc::new(model);
        Ok(Arc::new(Fmu { file, model, fns, fatal, python, path, reloaded, lib, dir }))
    }

    /// The directory it is unpacked in.
    pub fn unpacked_dir(&self) -> &Path {
        self.dir.path()
    }

    /// Exported with pythonfmu (it carries `resources/slavemodule.txt`): only one call into
    /// such FMUs runs at a time in the process ([`turn`]).
    pub fn is_pythonfmu(&self) -> bool {
        self.python
    }

    /// A call of one of its instances returned fmi2Fatal: nothing of it may be called again.
    pub fn is_fatal(&self) -> bool {
        self.fatal.load(Ordering::SeqCst)
    }

    /// The FMU loaded again from its archive (once), for the instances created after a Fatal.
    fn reloaded(&self) -> Result<Arc<Fmu>, Error> {
        let mut copy = self.reloaded.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(f) = copy.as_ref() {
            return Ok(Arc::clone(f));
        }
        let f = Fmu::open_with(&self.path, &self.file, true)?;
        *copy = Some(Arc::clone(&f));
        Ok(f)
    }

    /// Creates an instance named `name` (fmi2Instantiate for Co-Simulation). Debug logging is
    /// always on (`loggingOn`), so that an FMU which reports its failures only then (pythonfmu)
    /// still does; its messages are kept for error reports, and printed when `echo` (else only
    /// warnings and errors are).
    pub fn instantiate(self: &Arc<Self>, name: &str, echo: bool) -> Result<FmuSlave, Error> {
        let bad = |m: String| Error::Fmu {
            file: self.file.clone(),
            message: format!("instance {name}: {m}"),
        };
        if self.is_fatal() {
            return self.reloaded()?.instantiate(name, echo);
        }
        let c_name = CString::new(name).map_err(|_| bad("name contains NUL".into()))?;
        let c_guid =
            CString::new(self.model.guid.as_str()).map_err(|_| bad("GUID contains NUL".into()))?;
        let c_res = CString::new(file_uri(&self.dir.path().join("resources")))
            .map_err(|_| bad("path contains NUL".into()))?;
        let env = Box::new(LogEnv {
            sink: log_sink,
            instance: name.to_string(),
            seq: AtomicU64::new(0),
            last: Mutex::new(None),
            echo: AtomicBool::new(echo),
            recent: Mutex::new(VecDeque::new()),
        });
        let env_ptr = &*env as *const LogEnv as *mut c_void;
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger: Some(cosim_master_logger),
            allocate_memory: Some(cosim_master_calloc),
            free_memory: Some(cosim_master_free),
            step_finished: None,
            component_environment: env_ptr,
        });
        let _turn = PythonTurn::take(self.python);
        // SAFETY: all strings are NUL-terminated and outlive the call; `callbacks` and the
        // environment it points to are boxed and kept in the returned slave, so they outlive
        // the instance (freed in `FmuSlave::drop` before the boxes).
        let c = unsafe {
            (self.fns.instantiate)(
                c_name.as_ptr(),
                FMI2_COSIMULATION,
                c_guid.as_ptr(),
                c_res.as_ptr(),
                &*callbacks,
                FMI2_FALSE,
                FMI2_TRUE,
            )
        };
        if c.is_null() {
            let last = env.last.lock().ok().and_then(|m| m.clone()).map(|(_, m)| m);
            return Err(bad(format!(
                "fmi2Instantiate failed{}{}",
                last.map(|m| format!(": {m}")).unwrap_or_default(),
                log_block(name, &env.lines())
            )));
        }
        Ok(FmuSlave {
            component: c,
            host: ManuallyDrop::new(Host { _callbacks: callbacks, env }),
            fmu: Arc::clone(self),
            strings: Vec::new(),
            mark: 0,
            saved: std::ptr::null_mut(),
        })
    }
}

/// What an instance holds of the master: the callbacks and the environment they get.
struct Host {
    _callbacks: Box<fmi2CallbackFunctions>,
    env: Box<LogEnv>,
}

/// The component environment: the C shim calls `sink` (first field) with the formatted message.
#[repr(C)]
struct LogEnv {
    sink: unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char),
    instance: String,
    /// Count of Warning-or-worse messages, and the last of them with its number.
    seq: AtomicU64,
    last: Mutex<Option<(u64, String)>>,
    /// Print every message (`--fmu-log`), not only warnings and errors.
    echo: AtomicBool,
    /// The last [`LOG_LINES`] messages, as printed.
    recent: Mutex<VecDeque<String>>,
}

impl LogEnv {
    fn lines(&self) -> Vec<String> {
        self.recent.lock().map(|r| r.iter().cloned().collect()).unwrap_or_default()
    }

    fn keep(&self, line: &str) {
        let mut cut = line.len().min(LOG_LINE_BYTES);
        while !line.is_char_boundary(cut) {
            cut -= 1;
        }
        if let Ok(mut recent) = self.recent.lock() {
            if recent.len() == LOG_LINES {
                recent.pop_front();
            }
            recent.push_back(line[..cut].to_string());
        }
    }
}

/// An instance's last log lines as an indented block for an error message ("" when none).
pub fn log_block(instance: &str, lines: &[String]) -> String {
    if lines.is_empty() {
        return String::new();
    }
    let mut s = format!("\n  last log lines of {instance}:");
    for l in lines {
        s.push_str("\n    ");
        s.push_str(&l.replace('\n', "\n    "));
    }
    s
}

fn cstr(p: *const c_char) -> String {
    if p.is_null() {
        return String::new();
    }
    // SAFETY: non-null pointers handed to the logger are NUL-terminated C strings (FMI 2.0),
    // valid for the duration of the call; the text is copied out at once.
    unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
}

unsafe extern "C" fn log_sink(
    env: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    // No panic may cross back into C.
    let _ = std::panic::catch_unwind(|| {
        if env.is_null() {
            return;
        }
        // SAFETY: `env` is the `LogEnv` we passed as componentEnvironment; it lives in the
        // `FmuSlave` until after fmi2FreeInstance, and is only read here (Mutex for `last`).
        let env = unsafe { &*(env as *const LogEnv) };
        let status = Status::from_raw(status);
        let inst = cstr(instance);
        let inst = if inst.is_empty() { env.instance.clone() } else { inst };
        let (cat, msg) = (cstr(category), cstr(message));
        if status >= Status::Warning {
            let n = env.seq.fetch_add(1, Ordering::Relaxed) + 1;
            if let Ok(mut last) = env.last.lock() {
                *last = Some((n, msg.clone()));
            }
        }
        let cat = if cat.is_empty() { String::new() } else { format!(" ({cat})") };
        let line = format!("[{inst}] {}{cat}: {msg}", status.name());
        env.keep(&line);
        // `--fmu-log` asks for every line, also with `--quiet`.
        if env.echo.load(Ordering::Relaxed)
            || (status >= Status::Warning && !QUIET.load(Ordering::Relaxed))
        {
            eprintln!("{line}");
        }
    });
}

/// One instance of a loaded FMU.
pub struct FmuSlave {
    component: fmi2Component,
    /// Dropped after the instance is freed; leaked after a Fatal (see Drop).
    host: ManuallyDrop<Host>,
    fmu: Arc<Fmu>,
    /// Scratch space for fmi2SetString's C strings.
    strings: Vec<CString>,
    /// Message count when the latest call began (see `last_message`).
    mark: u64,
    /// The FMU state `save_state` took (null until then), freed with the instance.
    saved: fmi2FMUstate,
}

// SAFETY: an FmuSlave owns its instance exclusively (`&mut self` for every call), so moving it
// to another thread never lets two threads call one instance at once. FMI 2.0 instances of an
// FMU that does not declare canBeInstantiatedOnlyOncePerProcess are independent, and the raw
// pointers (the component and the callback environment) stay valid wherever the slave goes;
// the logger sink only reads the environment and locks its Mutex.
unsafe impl Send for FmuSlave {}

impl FmuSlave {
    /// The FMU this is an instance of.
    pub fn fmu(&self) -> &Arc<Fmu> {
        &self.fmu
    }

    /// Makes one call of this instance (`f` gets the entry points and the component), unless
    /// its FMU returned fmi2Fatal before: then nothing is called and the status is Fatal. A
    /// Fatal status marks the FMU (see [`Fmu`]).
    fn call(&mut self, f: impl FnOnce(&Functions, fmi2Component) -> fmi2Status) -> Status {
        if self.fmu.is_fatal() {
            return Status::Fatal;
        }
        self.mark = self.host.env.seq.load(Ordering::Relaxed);
        let _turn = PythonTurn::take(self.fmu.python);
        let status = Status::from_raw(f(&self.fmu.fns, self.component));
        if status == Status::Fatal {
            self.fmu.fatal.store(true, Ordering::SeqCst);
        }
        status
    }
}

impl Drop for FmuSlave {
    fn drop(&mut self) {
        if self.fmu.is_fatal() {
            // FMI 2.0 allows no call after fmi2Fatal, fmi2FreeInstance included: the instance
            // is left to the process, and `host` with it (the FMU may still use it).
            return;
        }
        // SAFETY: `component` came from fmi2Instantiate of this library (kept alive by `fmu`),
        // is non-null and is freed exactly once, here; `saved` is null or a state of it, freed
        // (and nulled) by fmi2FreeFMUstate before the instance. `host` is dropped exactly
        // once, here, after the instance that used it is gone.
        unsafe {
            if !self.saved.is_null() {
                (self.fmu.fns.free_fmu_state)(self.component, &mut self.saved);
            }
            (self.fmu.fns.free_instance)(self.component);
            ManuallyDrop::drop(&mut self.host);
        }
    }
}

macro_rules! checked_len {
    ($vr:expr, $values:expr) => {
        if $vr.len() != $values.len() {
            return Status::Error;
        }
    };
}

impl Slave for FmuSlave {
    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Status {
        let has_stop = if stop.is_some() { FMI2_TRUE } else { FMI2_FALSE };
        let stop = stop.unwrap_or(0.0);
        // SAFETY: valid instance (see Drop); plain values.
        self.call(|f, c| unsafe { (f.setup_experiment)(c, FMI2_FALSE, 0.0, start, has_stop, stop) })
    }
    fn enter_initialization_mode(&mut self) -> Status {
        // SAFETY: valid instance.
        self.call(|f, c| unsafe { (f.enter_initialization_mode)(c) })
    }
    fn exit_initialization_mode(&mut self) -> Status {
        // SAFETY: valid instance.
        self.call(|f, c| unsafe { (f.exit_initialization_mode)(c) })
    }
    fn set_real(&mut self, vr: &[u32], values: &[f64]) -> Status {
        checked_len!(vr, values);
        // SAFETY: both arrays have `vr.len()` elements and outlive the call.
        self.call(|f, c| unsafe { (f.set_real)(c, vr.as_ptr(), vr.len(), values.as_ptr()) })
    }
    fn get_real(&mut self, vr: &[u32], values: &mut [f64]) -> Status {
        checked_len!(vr, values);
        let out = values.as_mut_ptr();
        // SAFETY: the output array has room for `vr.len()` values.
        self.call(|f, c| unsafe { (f.get_real)(c, vr.as_ptr(), vr.len(), out) })
    }
    fn set_integer(&mut self, vr: &[u32], values: &[i32]) -> Status {
        checked_len!(vr, values);
        // SAFETY: as set_real; i32 is C int on linux64.
        self.call(|f, c| unsafe { (f.set_integer)(c, vr.as_ptr(), vr.len(), values.as_ptr()) })
    }
    fn get_integer(&mut self, vr: &[u32], values: &mut [i32]) -> Status {
        checked_len!(vr, values);
        let out = values.as_mut_ptr();
        // SAFETY: as get_real.
        self.call(|f, c| unsafe { (f.get_integer)(c, vr.as_ptr(), vr.len(), out) })
    }
    fn set_boolean(&mut self, vr: &[u32], values: &[bool]) -> Status {
        checked_len!(vr, values);
        let v: Vec<fmi2Boolean> = values.iter().map(|&b| b as fmi2Boolean).collect();
        // SAFETY: as set_real.
        self.call(|f, c| unsafe { (f.set_boolean)(c, vr.as_ptr(), vr.len(), v.as_ptr()) })
    }
    fn get_boolean(&mut self, vr: &[u32], values: &mut [bool]) -> Status {
        checked_len!(vr, values);
        let mut v = vec![0 as fmi2Boolean; vr.len()];
        let out = v.as_mut_ptr();
        // SAFETY: as get_real.
        let s = self.call(|f, c| unsafe { (f.get_boolean)(c, vr.as_ptr(), vr.len(), out) });
        for (o, i) in values.iter_mut().zip(&v) {
            *o = *i != 0;
        }
        s
    }
    fn set_string(&mut self, vr: &[u32], values: &[String]) -> Status {
        checked_len!(vr, values);
        self.strings.clear();
        for s in values {
            match CString::new(s.as_str()) {
                Ok(c) => self.strings.push(c),
                Err(_) => return Status::Error,
            }
        }
        let ptrs: Vec<fmi2String> = self.strings.iter().map(|c| c.as_ptr()).collect();
        // SAFETY: `ptrs` points into `self.strings`, which the call does not touch and which
        // lives on after it; the FMU copies the strings.
        self.call(|f, c| unsafe { (f.set_string)(c, vr.as_ptr(), vr.len(), ptrs.as_ptr()) })
    }
    fn get_string(&mut self, vr: &[u32], values: &mut [String]) -> Status {
        checked_len!(vr, values);
        let mut ptrs: Vec<fmi2String> = vec![std::ptr::null(); vr.len()];
        let out = ptrs.as_mut_ptr();
        // SAFETY: room for `vr.len()` pointers; the FMU's strings are copied out below before
        // any further call (FMI 2.0 keeps them valid until then).
        let s = self.call(|f, c| unsafe { (f.get_string)(c, vr.as_ptr(), vr.len(), out) });
        for (o, p) in values.iter_mut().zip(&ptrs) {
            *o = cstr(*p);
        }
        s
    }
    fn do_step(&mut self, t: f64, h: f64) -> Status {
        // SAFETY: valid instance; plain values.
        self.call(|f, c| unsafe { (f.do_step)(c, t, h, FMI2_TRUE) })
    }
    fn terminate(&mut self) -> Status {
        // SAFETY: valid instance.
        self.call(|f, c| unsafe { (f.terminate)(c) })
    }
    fn reset(&mut self) -> Status {
        // SAFETY: valid instance.
        self.call(|f, c| unsafe { (f.reset)(c) })
    }
    fn save_state(&mut self) -> Status {
        let mut slot = self.saved;
        // SAFETY: valid instance; `slot` is null or a state this instance's FMU allocated,
        // which it may overwrite in place; the pointer it leaves is kept in `saved`.
        let st = self.call(|f, c| unsafe { (f.get_fmu_state)(c, &mut slot) });
        self.saved = slot;
        st
    }
    fn restore_state(&mut self) -> Status {
        if self.saved.is_null() {
            return Status::Error;
        }
        let state = self.saved;
        // SAFETY: valid instance; `state` came from fmi2GetFMUstate of this instance and is
        // still held (freed only in Drop).
        self.call(|f, c| unsafe { (f.set_fmu_state)(c, state) })
    }
    fn into_inner(self: Box<Self>) -> Box<dyn Slave> {
        self
    }
    fn last_message(&self) -> Option<String> {
        // Only a message logged during the latest call belongs to its status.
        let last = self.host.env.last.lock().ok()?.clone()?;
        (last.0 > self.mark).then_some(last.1)
    }
    fn set_log(&mut self, echo: Option<&[String]>) -> Status {
        self.host.env.echo.store(echo.is_some(), Ordering::Relaxed);
        // A run's error shows that run's lines only, whichever run the instance served before.
        if let Ok(mut recent) = self.host.env.recent.lock() {
            recent.clear();
        }
        // No categories (None, or `--fmu-log` alone) means every category.
        let names = echo.unwrap_or_default();
        let Ok(c_names) =
            names.iter().map(|n| CString::new(n.as_str())).collect::<Result<Vec<_>, _>>()
        else {
            return Status::Error;
        };
        let ptrs: Vec<fmi2String> = c_names.iter().map(|c| c.as_ptr()).collect();
        // SAFETY: valid instance; `ptrs` holds `ptrs.len()` NUL-terminated strings that live
        // in `c_names` until after the call.
        self.call(|f, c| unsafe { (f.set_debug_logging)(c, FMI2_TRUE, ptrs.len(), ptrs.as_ptr()) })
    }
    fn recent_log(&self) -> Vec<String> {
        self.host.env.lines()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn env() -> Box<LogEnv> {
        Box::new(LogEnv {
            sink: log_sink,
            instance: "exo".into(),
            seq: AtomicU64::new(0),
            last: Mutex::new(None),
            echo: AtomicBool::new(false),
            recent: Mutex::new(VecDeque::new()),
        })
    }

    #[test]
    fn the_last_log_lines_are_kept_whatever_is_printed() {
        let e = env();
        let p = &*e as *const LogEnv as *mut c_void;
        for i in 0..LOG_LINES + 5 {
            let msg = CString::new(format!("line {i}")).unwrap();
            // SAFETY: `p` is a live LogEnv; the format has no directive.
            unsafe { cosim_master_logger(p, c"ctl".as_ptr(), 0, c"logAll".as_ptr(), msg.as_ptr()) };
        }
        let lines = e.lines();
        assert_eq!(lines.len(), LOG_LINES);
        assert_eq!(lines[0], "[ctl] OK (logAll): line 5");
        assert_eq!(lines[LOG_LINES - 1], format!("[ctl] OK (logAll): line {}", LOG_LINES + 4));
        // A traceback keeps its lines, indented under the instance's heading; long lines are cut.
        let block = log_block("ctl", &["a\nb".to_string()]);
        assert_eq!(block, "\n  last log lines of ctl:\n    a\n    b");
        assert_eq!(log_block("ctl", &[]), "");
        e.keep(&"é".repeat(LOG_LINE_BYTES));
        assert_eq!(e.lines().last().unwrap().len(), LOG_LINE_BYTES);
    }

    #[test]
    fn c_shim_formats_variadic_messages_of_any_length() {
        let e = env();
        let p = &*e as *const LogEnv as *mut c_void;
        let long = "x".repeat(5000);
        let c_long = CString::new(long.clone()).unwrap();
        // SAFETY: `p` is a live LogEnv; the format matches the arguments (int, string, double);
        // every string is NUL-terminated and outlives the call.
        unsafe {
            cosim_master_logger(
                p,
                c"exo".as_ptr(),
                3,
                c"logStatusError".as_ptr(),
                c"joint %d: %s %.2f".as_ptr(),
                4 as c_int,
                c_long.as_ptr(),
                1.5f64,
            );
        }
        let last = e.last.lock().unwrap().clone().unwrap();
        assert_eq!(last.0, 1);
        assert_eq!(last.1, format!("joint 4: {long} 1.50"));
        // Status OK messages are printed but not kept for error reports; a null format is empty.
        // SAFETY: as above; a null format is handled by the shim.
        unsafe {
            cosim_master_logger(p, c"exo".as_ptr(), 0, c"logEvents".as_ptr(), c"fine".as_ptr());
            cosim_master_logger(p, std::ptr::null(), 1, std::ptr::null(), std::ptr::null());
        }
        let last = e.last.lock().unwrap().clone().unwrap();
        assert_eq!((last.0, last.1.as_str()), (2, ""));
        // A null environment is ignored rather than dereferenced.
        // SAFETY: the shim checks for null before using the environment.
        unsafe {
            cosim_master_logger(
                std::ptr::null_mut(),
                c"exo".as_ptr(),
                3,
                c"c".as_ptr(),
                c"m".as_ptr(),
            )
        };
    }
}
