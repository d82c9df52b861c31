//! The FMI 2.0 C entry points, generic over the model. All of this crate's unsafe code lives
//! here: pointer and length checks, the `Box<Component>` behind `fmi2Component`, and the call
//! into the importer's variadic logger. Every entry point runs inside `catch_unwind`, so a
//! panic in model code becomes fmi2Error instead of unwinding into C.

#![allow(clippy::missing_safety_doc)]

use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicPtr, Ordering};
use std::sync::{Mutex, MutexGuard, PoisonError};

use crate::instance::{Call, Instance, Logger, SavedState, Status};
use crate::model::{Env, Model};
use crate::spec::Value;

/// `fmi2Component`: the opaque instance handle, a `Box<Component<M>>` made by [`instantiate`].
pub type Fmi2Component = *mut c_void;
/// `fmi2Status`: 0 OK, 1 Warning, 2 Discard, 3 Error, 4 Fatal, 5 Pending (see [`Status`]).
pub type Fmi2Status = c_int;
/// `fmi2Boolean`: 0 is false, anything else true.
pub type Fmi2Boolean = c_int;
/// `fmi2FMUstate`: the opaque handle of a saved state, a `Box<SavedState>` of this FMU.
pub type Fmi2FmuState = *mut c_void;

/// `fmi2CallbackLogger`: variadic in C. Rust may call, but not define, such a function.
pub type Fmi2CallbackLogger = Option<
    unsafe extern "C" fn(
        env: *mut c_void,
        instance_name: *const c_char,
        status: Fmi2Status,
        category: *const c_char,
        message: *const c_char,
        ...
    ),
>;

/// `fmi2CallbackFunctions`: what the importer passes to `fmi2Instantiate`, in the C layout.
#[repr(C)]
pub struct Fmi2CallbackFunctions {
    /// `logger`: receives every message of the instance; null means no messages.
    pub logger: Fmi2CallbackLogger,
    /// `allocateMemory` (calloc-like). Not used: this FMU allocates with Rust's allocator.
    pub allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    /// `freeMemory`. Not used, as `allocate_memory`.
    pub free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    /// `stepFinished`, for asynchronous steps. Not used: `fmi2DoStep` always completes.
    pub step_finished: Option<unsafe extern "C" fn(*mut c_void, Fmi2Status)>,
    /// `componentEnvironment`: the importer's pointer, passed back as the logger's first
    /// argument.
    pub component_environment: *mut c_void,
}

/// `fmi2CoSimulation`, the `fmuType` value of `fmi2Instantiate` this FMU accepts.
const FMI2_CO_SIMULATION: c_int = 1;
const STATUS_KIND_DO_STEP: c_int = 0;
const STATUS_KIND_PENDING: c_int = 1;
const STATUS_KIND_LAST_SUCCESSFUL_TIME: c_int = 2;
const STATUS_KIND_TERMINATED: c_int = 3;

/// What `fmi2Component` points to.
pub struct Component<M: Model> {
    inst: Instance<M>,
    /// Keeps strings returned by fmi2GetString alive until the next call, as FMI requires.
    strings: Vec<CString>,
}

/// The importer's logger as a Rust closure. Raw pointers are copied in; the importer
/// guarantees they outlive the instance (FMI 2.0, fmi2Instantiate).
fn make_logger(name: &str, cb: Fmi2CallbackLogger, env: *mut c_void) -> Option<Logger> {
    let f = cb?;
    let name = CString::new(name.replace('\0', " ")).unwrap_or_default();
    let env = env as usize;
    Some(Box::new(move |status: Status, category: &str, message: &str| {
        let cat = CString::new(category.replace('\0', " ")).unwrap_or_default();
        // The message is the format string with every '%' doubled: importers that format it
        // print it unchanged, importers that print it raw still show the text, and no
        // directive can ever read a missing variadic argument.
        let msg = CString::new(message.replace('\0', " ").replace('%', "%%")).unwrap_or_default();
        // SAFETY: `f` is the importer's fmi2CallbackLogger, valid for the instance's lifetime;
        // every string argument is a NUL-terminated CString alive for the call, and the format
        // holds no conversion directive, so no variadic argument is read.
        unsafe { f(env as *mut c_void, name.as_ptr(), status as c_int, cat.as_ptr(), msg.as_ptr()) }
    }))
}

fn panic_text(p: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic payload".to_string()
    }
}

/// Runs `f` on the component behind `c`, turning null pointers and panics into fmi2Error. An
/// instance in the Fatal state answers fmi2Fatal without running `f`.
///
/// # Safety
/// `c` must be null or a pointer returned by [`instantiate`] for the same `M` and not yet freed.
unsafe fn with<M: Model>(
    c: Fmi2Component,
    f: impl FnOnce(&mut Component<M>) -> Status,
) -> Fmi2Status {
    let body = |comp: &mut Component<M>| {
        if comp.inst.state() == crate::State::Fatal {
            Status::Fatal
        } else {
            f(comp)
        }
    };
    // SAFETY: forwarded contract.
    unsafe { with_even_if_fatal::<M>(c, body) }
}

/// [`with`] for the calls that stay legal in the Fatal state (freeing memory).
///
/// # Safety
/// As [`with`].
unsafe fn with_even_if_fatal<M: Model>(
    c: Fmi2Component,
    f: impl FnOnce(&mut Component<M>) -> Status,
) -> Fmi2Status {
    if c.is_null() {
        return Status::Error as Fmi2Status;
    }
    let ptr = c as *mut Component<M>;
    // SAFETY: per this function's contract `ptr` came from Box::into_raw in `instantiate` and
    // is live; FMI forbids concurrent calls on one instance, so this is the only reference.
    let comp = unsafe { &mut *ptr };
    match catch_unwind(AssertUnwindSafe(|| f(comp))) {
        Ok(s) => s as Fmi2Status,
        Err(p) => {
            let msg = format!("model code panicked: {}", panic_text(&*p));
            // The payload's own Drop may panic too; never let that unwind into C.
            let _ = catch_unwind(AssertUnwindSafe(move || drop(p)));
            // SAFETY: as above; the closure that borrowed the component has ended.
            let comp = unsafe { &mut *ptr };
            catch_unwind(AssertUnwindSafe(|| comp.inst.poison(&msg))).unwrap_or(Status::Error)
                as Fmi2Status
        }
    }
}

/// A slice from a C array; `None` when the pointer is null but the length is not zero.
///
/// # Safety
/// When non-null, `ptr` must point to `n` valid, initialised elements.
unsafe fn slice<'a, T>(ptr: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if ptr.is_null() {
        None
    } else {
        // SAFETY: non-null and, per the contract, valid for `n` elements.
        Some(unsafe { std::slice::from_raw_parts(ptr, n) })
    }
}

/// # Safety
/// When non-null, `ptr` must point to `n` writable elements.
unsafe fn slice_mut<'a, T>(ptr: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if ptr.is_null() {
        None
    } else {
        // SAFETY: non-null and, per the contract, valid and writable for `n` elements.
        Some(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
    }
}

/// # Safety
/// `p` must be null or a NUL-terminated string.
unsafe fn cstr<'a>(p: *const c_char) -> Option<&'a str> {
    if p.is_null() {
        None
    } else {
        // SAFETY: non-null and NUL-terminated per the contract.
        unsafe { CStr::from_ptr(p) }.to_str().ok()
    }
}

/// The texts `exo_cosim_describe` hands out: model description, documentation page, variables
/// table. Each exported model owns one cache (`export_fmu!` declares it), because a `static`
/// inside a generic function is one per binary, not one per model.
pub type DescriptionTexts = Lazy<[CString; 3]>;

/// `M`'s three description texts, generated from its variable table.
pub fn description_texts<M: Model>() -> [CString; 3] {
    let spec = M::spec();
    let c = |s: String| CString::new(s.replace('\0', " ")).unwrap_or_default();
    [
        c(crate::xml::model_description_xml(spec)),
        c(crate::xml::documentation_html(spec)),
        c(crate::xml::variables_markdown(spec)),
    ]
}

/// Text `what` (0, 1 or 2) generated from `M`'s variable table, built once into `cache` and
/// kept until the library is unloaded; null for any other request. `cache` must belong to `M`
/// alone.
pub fn describe<M: Model>(cache: &'static DescriptionTexts, what: c_int) -> *const c_char {
    let found = catch_unwind(|| {
        let texts = cache.get();
        usize::try_from(what).ok().and_then(|i| texts.get(i)).map(|s| s.as_ptr())
    });
    found.ok().flatten().unwrap_or(std::ptr::null())
}

/// A value built at its first use and freed when the FMU library is unloaded: the holder for
/// every `static` of a model library that owns heap memory (variable tables, cached texts).
///
/// `std::sync::LazyLock` would do, but `dlclose` never runs Rust destructors of statics, so a
/// host that loads and unloads the library for every run (FMPy's `simulate_fmu`) would lose
/// the value's heap memory each time. A `Lazy` registers itself when it is built, and the
/// unload hook `export_fmu!` installs frees every registered value ([`release_statics`]).
pub struct Lazy<T> {
    value: AtomicPtr<T>,
    init: fn() -> T,
}

impl<T> Lazy<T> {
    /// An empty holder that builds its value with `init` at the first [`Lazy::get`].
    pub const fn new(init: fn() -> T) -> Self {
        Self { value: AtomicPtr::new(std::ptr::null_mut()), init }
    }
}

impl<T: Send + Sync + 'static> Lazy<T> {
    /// The value, built on the first call. Concurrent first calls may each build one; the
    /// first stored wins and the others are dropped, so every caller sees the same value.
    pub fn get(&'static self) -> &'static T {
        let p = self.value.load(Ordering::Acquire);
        if p.is_null() {
            return self.build();
        }
        // SAFETY: a non-null pointer came from `Box::into_raw` in `build` and is freed only by
        // `release_statics`, whose caller guarantees no reference is used after it.
        unsafe { &*p }
    }

    fn build(&'static self) -> &'static T {
        let fresh = Box::into_raw(Box::new((self.init)()));
        let null = std::ptr::null_mut();
        match self.value.compare_exchange(null, fresh, Ordering::AcqRel, Ordering::Acquire) {
            Ok(_) => {
                held().push(self);
                // SAFETY: `fresh` is now owned by this holder; see `get`.
                unsafe { &*fresh }
            }
            Err(winner) => {
                // SAFETY: `fresh` was never shared: the exchange failed, so only this call has it.
                drop(unsafe { Box::from_raw(fresh) });
                // SAFETY: `winner` is the stored value; see `get`.
                unsafe { &*winner }
            }
        }
    }
}

/// A built [`Lazy`] whose value [`release_statics`] frees.
trait Release: Sync {
    /// Drops the value, leaving the holder empty.
    ///
    /// # Safety
    /// No reference to the value may be used afterwards.
    unsafe fn release(&self);
}

impl<T: Send + Sync> Release for Lazy<T> {
    unsafe fn release(&self) {
        let p = self.value.swap(std::ptr::null_mut(), Ordering::AcqRel);
        if !p.is_null() {
            // SAFETY: `p` came from `Box::into_raw` and the swap took it out of the holder, so
            // it is freed once; the caller guarantees no reference to it is used any more.
            drop(unsafe { Box::from_raw(p) });
        }
    }
}

/// The holders of this library built so far. `fmi2-export` is linked into every FMU library,
/// so each library has its own list.
static HELD: Mutex<Vec<&'static dyn Release>> = Mutex::new(Vec::new());

fn held() -> MutexGuard<'static, Vec<&'static dyn Release>> {
    HELD.lock().unwrap_or_else(PoisonError::into_inner)
}

/// Frees the value of every [`Lazy`] of this library built so far, and the list of them. Called
/// by the unload hook of `export_fmu!`; a later [`Lazy::get`] builds its value again.
///
/// # Safety
/// No reference handed out by a [`Lazy`] of this library may be used after the call: no
/// instance, state or description text obtained from the library is used any more, and no
/// other thread is inside one of its functions.
pub unsafe fn release_statics() {
    let built = std::mem::take(&mut *held());
    for holder in built {
        // SAFETY: the caller's guarantee.
        unsafe { holder.release() };
    }
}

/// `fmi2GetTypesPlatform`: `"default"`, the standard header types.
pub fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`: `"2.0"`.
pub fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2Instantiate`: a new Co-Simulation instance of `M`, or null after logging the reason
/// (empty name, Model Exchange requested, GUID mismatch, the model could not be created).
/// `resourceLocation` is read as a `file:` URI (anything else leaves [`Env::resources`] unset);
/// `visible` is ignored.
///
/// # Safety
/// FMI 2.0 fmi2Instantiate contract: strings NUL-terminated or null, `functions` null or valid.
pub unsafe fn instantiate<M: Model>(
    instance_name: *const c_char,
    fmu_type: c_int,
    guid: *const c_char,
    resource_location: *const c_char,
    functions: *const Fmi2CallbackFunctions,
    _visible: Fmi2Boolean,
    logging_on: Fmi2Boolean,
) -> Fmi2Component {
    let result = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: per the FMI contract `functions` is null or points to a valid struct.
        let (cb, env) = match unsafe { functions.as_ref() } {
            Some(f) => (f.logger, f.component_environment),
            None => (None, std::ptr::null_mut()),
        };
        // SAFETY: string arguments are null or NUL-terminated per the FMI contract.
        let name = unsafe { cstr(instance_name) };
        let mut logger = make_logger(name.unwrap_or("?"), cb, env);
        let fail = |logger: &mut Option<Logger>, msg: &str| {
            if let Some(l) = logger.as_mut() {
                l(Status::Error, "logStatusError", msg);
            }
            std::ptr::null_mut()
        };
        let Some(name) = name.filter(|n| !n.is_empty()) else {
            return fail(&mut logger, "fmi2Instantiate: instanceName is null or empty");
        };
        if fmu_type != FMI2_CO_SIMULATION {
            return fail(
                &mut logger,
                &format!(
                    "fmi2Instantiate: fmuType {fmu_type} requested; this FMU is Co-Simulation only"
                ),
            );
        }
        // SAFETY: as above.
        let Some(guid) = (unsafe { cstr(guid) }) else {
            return fail(&mut logger, "fmi2Instantiate: fmuGUID is null");
        };
        // SAFETY: as above.
        let resources = unsafe { cstr(resource_location) }.and_then(crate::uri::file_uri_to_path);
        let env = Env { instance_name: name.to_string(), resources };
        match Instance::<M>::instantiate(name, guid, env, logger, logging_on != 0) {
            Ok(inst) => {
                Box::into_raw(Box::new(Component { inst, strings: Vec::new() })) as Fmi2Component
            }
            // The instance already reported the reason through the logger.
            Err(_) => std::ptr::null_mut(),
        }
    }));
    result.unwrap_or(std::ptr::null_mut())
}

/// `fmi2FreeInstance`: drops the instance; null is ignored.
///
/// # Safety
/// `c` null or from [`instantiate`]; not used again afterwards.
pub unsafe fn free_instance<M: Model>(c: Fmi2Component) {
    if c.is_null() {
        return;
    }
    // SAFETY: `c` came from Box::into_raw in `instantiate` and FMI forbids any later use.
    let comp = unsafe { Box::from_raw(c as *mut Component<M>) };
    // A panicking Drop in model code must not unwind into C either.
    let _ = catch_unwind(AssertUnwindSafe(move || drop(comp)));
}

/// `fmi2SetDebugLogging`: turns logging on or off for the `n` categories (all when `n` is 0).
///
/// # Safety
/// FMI contract for `c` and `categories` (n strings).
pub unsafe fn set_debug_logging<M: Model>(
    c: Fmi2Component,
    on: Fmi2Boolean,
    n: usize,
    categories: *const *const c_char,
) -> Fmi2Status {
    let body = |comp: &mut Component<M>| {
        // SAFETY: `categories` points to `n` string pointers per the FMI contract.
        let Some(ptrs) = (unsafe { slice(categories, n) }) else {
            return comp.inst.reject("fmi2SetDebugLogging: categories is null");
        };
        let mut cats = Vec::with_capacity(n);
        for p in ptrs {
            // SAFETY: each entry is a NUL-terminated string per the FMI contract.
            match unsafe { cstr(*p) } {
                Some(s) => cats.push(s.to_string()),
                None => return comp.inst.reject("fmi2SetDebugLogging: a category is null"),
            }
        }
        comp.inst.set_debug_logging(on != 0, &cats)
    };
    // SAFETY: `c` per contract.
    unsafe { with::<M>(c, body) }
}

/// `fmi2SetupExperiment`: start time, and optional tolerance and stop time.
///
/// # Safety
/// FMI contract for `c`.
pub unsafe fn setup_experiment<M: Model>(
    c: Fmi2Component,
    tolerance_defined: Fmi2Boolean,
    tolerance: f64,
    start: f64,
    stop_defined: Fmi2Boolean,
    stop: f64,
) -> Fmi2Status {
    let body = |comp: &mut Component<M>| {
        comp.inst.setup_experiment_with_tolerance(
            (tolerance_defined != 0).then_some(tolerance),
            start,
            (stop_defined != 0).then_some(stop),
        )
    };
    // SAFETY: `c` per contract.
    unsafe { with::<M>(c, body) }
}

/// `fmi2EnterInitializationMode`.
///
/// # Safety
/// FMI contract for `c`.
pub unsafe fn enter_initialization_mode<M: Model>(c: Fmi2Component) -> Fmi2Status {
    // SAFETY: `c` per contract.
    unsafe { with::<M>(c, |comp| comp.inst.enter_initialization_mode()) }
}

/// `fmi2ExitInitializationMode`: the model validates its parameters and starts.
///
/// # Safety
/// FMI contract for `c`.
pub unsafe fn exit_initialization_mode<M: Model>(c: Fmi2Component) -> Fmi2Status {
    // SAFETY: `c` per contract.
    unsafe { with::<M>(c, |comp| comp.inst.exit_initialization_mode()) }
}

/// `fmi2Terminate`.
///
/// # Safety
/// FMI contract for `c`.
pub unsafe fn terminate<M: Model>(c: Fmi2Component) -> Fmi2Status {
    // SAFETY: `c` per contract.
    unsafe { with::<M>(c, |comp| comp.inst.terminate()) }
}

/// `fmi2Reset`: back to the state right after `fmi2Instantiate`, with start values.
///
/// # Safety
/// FMI contract for `c`.
pub unsafe fn reset<M: Model>(c: Fmi2Component) -> Fmi2Status {
    // SAFETY: `c` per contract.
    unsafe { with::<M>(c, |comp| comp.inst.reset()) }
}

/// `fmi2GetReal`: `n` Real values by value reference.
///
/// # Safety
/// FMI contract: `vr` and `value` arrays of length `n`.
pub unsafe fn get_real<M: Model>(
    c: Fmi2Component,
    vr: *const u32,
    n: usize,
    value: *mut f64,
) -> Fmi2Status {
    let body = |comp: &mut Component<M>| {
        // SAFETY: arrays of length `n` per the FMI contract.
        let (Some(vrs), Some(out)) = (unsafe { slice(vr, n) }, unsafe { slice_mut(value, n) })
        else {
            return comp.inst.reject("fmi2GetReal: null array");
        };
        comp.inst.get(vrs, out, "Real", |v| match v {
            Value::Real(x) => Some(*x),
            _ => None,
        })
    };
    // SAFETY: `c` per contract.
    unsafe { with::<M>(c, body) }
}

/// `fmi2GetInteger`: `n` Integer (and enumeration) values by value reference.
///
/// # Safety
/// FMI contract: `vr` and `value` arrays of length `n`.
pub unsafe fn get_integer<M: Model>(
    c: Fmi2Component,
    vr: *const u32,
    n: usize,
    value: *mut c_int,
) -> Fmi2Status {
    let body = |comp: &mut Component<M>| {
        // SAFETY: arrays of length `n` per the FMI contract.
        let (Some(vrs), Some(out)) = (unsafe { slice(vr, n) }, unsafe { slice_mut(value, n) })
        else {
            return comp.inst.reject("fmi2GetInteger: null array");
        };
        comp.inst.get(vrs, out, "Integer", |v| match v {
            Value::Integer(x) => Some(*x),
            _ => None,
        })
    };
    // SAFETY: `c` per contract.
    unsafe { with::<M>(c, body) }
}

/// `fmi2GetBoolean`: `n` Boolean values by value reference.
///
/// # Safety
/// FMI contract: `vr` and `value` arrays of length `n`.
pub unsafe fn get_boolean<M: Model>(
    c: Fmi2Component,
    vr: *const u32,
    n: usize,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    let body = |comp: &mut Component<M>| {
        // SAFETY: arrays of length `n` per the FMI contract.
        let (Some(vrs), Some(out)) = (unsafe { slice(vr, n) }, unsafe { slice_mut(value, n) })
        else {
            return comp.inst.reject("fmi2GetBoolean: null array");
        };
        comp.inst.get(vrs, out, "Boolean", |v| match v {
            Value::Boolean(x) => Some(c_int::from(*x)),
            _ => None,
        })
    };
    // SAFETY: `c` per contract.
    unsafe { with::<M>(c, body) }
}

/// `fmi2GetString`: `n` String values by value reference; the pointers stay valid until
/// the next `fmi2GetString` on this instance (a NUL inside a value is written as a space).
///
/// # Safety
/// FMI contract: `vr` and `value` arrays of length `n`.
pub unsafe fn get_string<M: Model>(
    c: Fmi2Component,
    vr: *const u32,
    n: usize,
    value: *mut *const c_char,
) -> Fmi2Status {
    let body = |comp: &mut Component<M>| {
        // SAFETY: arrays of length `n` per the FMI contract.
        let (Some(vrs), Some(out)) = (unsafe { slice(vr, n) }, unsafe { slice_mut(value, n) })
        else {
            return comp.inst.reject("fmi2GetString: null array");
        };
        let mut texts = vec![String::new(); n];
        let st = comp.inst.get(vrs, &mut texts, "String", |v| match v {
            Value::String(s) => Some(s.clone()),
            _ => None,
        });
        if st != Status::Ok {
            return st;
        }
        comp.strings = texts
            .into_iter()
            .map(|s| CString::new(s.replace('\0', " ")).unwrap_or_default())
            .collect();
        for (o, s) in out.iter_mut().zip(&comp.strings) {
            *o = s.as_ptr();
        }
        Status::Ok
    };
    // SAFETY: `c` per contract.
    unsafe { with::<M>(c, body) }
}

/// Shared body of the four setters.
///
/// # Safety
/// FMI contract: `vr` and `value` arrays of length `n`.
unsafe fn set_values<M: Model, T: Copy>(
    c: Fmi2Component,
    vr: *const u32,
    n: usize,
    value: *const T,
    what: &str,
    conv: impl Fn(T) -> Option<Value>,
) -> Fmi2Status {
    let body = |comp: &mut Component<M>| {
        // SAFETY: arrays of length `n` per the FMI contract.
        let (Some(vrs), Some(vals)) = (unsafe { slice(vr, n) }, unsafe { slice(value, n) }) else {
            return comp.inst.reject(&format!("fmi2Set{what}: null array"));
        };
        let mut converted = Vec::with_capacity(n);
        for v in vals {
            match conv(*v) {
                Some(x) => converted.push(x),
                None => {
                    return comp.inst.reject(&format!("fmi2Set{what}: invalid value (null string)"))
                }
            }
        }
        comp.inst.set(vrs, converted)
    };
    // SAFETY: `c` per contract.
    unsafe { with::<M>(c, body) }
}

/// `fmi2SetReal`: `n` Real values by value reference; a value outside the variable's
/// declared range, or a variable that may not be set now, is refused with `fmi2Error`.
///
/// # Safety
/// FMI contract: `vr` and `value` arrays of length `n`.
pub unsafe fn set_real<M: Model>(
    c: Fmi2Component,
    vr: *const u32,
    n: usize,
    value: *const f64,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { set_values::<M, f64>(c, vr, n, value, "Real", |x| Some(Value::Real(x))) }
}

/// `fmi2SetInteger`: as [`set_real`], for Integer and enumeration variables.
///
/// # Safety
/// FMI contract: `vr` and `value` arrays of length `n`.
pub unsafe fn set_integer<M: Model>(
    c: Fmi2Component,
    vr: *const u32,
    n: usize,
    value: *const c_int,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { set_values::<M, c_int>(c, vr, n, value, "Integer", |x| Some(Value::Integer(x))) }
}

/// `fmi2SetBoolean`: as [`set_real`], for Boolean variables.
///
/// # Safety
/// FMI contract: `vr` and `value` arrays of length `n`.
pub unsafe fn set_boolean<M: Model>(
    c: Fmi2Component,
    vr: *const u32,
    n: usize,
    value: *const Fmi2Boolean,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        set_values::<M, Fmi2Boolean>(c, vr, n, value, "Boolean", |x| Some(Value::Boolean(x != 0)))
    }
}

/// `fmi2SetString`: as [`set_real`], for String variables; a null string is refused.
///
/// # Safety
/// FMI contract: `vr` and `value` arrays of length `n`, strings NUL-terminated.
pub unsafe fn set_string<M: Model>(
    c: Fmi2Component,
    vr: *const u32,
    n: usize,
    value: *const *const c_char,
) -> Fmi2Status {
    let conv = |p: *const c_char| {
        // SAFETY: null or NUL-terminated per the FMI contract; `cstr` checks for null.
        unsafe { cstr(p) }.map(|s| Value::String(s.to_string()))
    };
    // SAFETY: forwarded contract.
    unsafe { set_values::<M, *const c_char>(c, vr, n, value, "String", conv) }
}

/// `fmi2GetFMUstate`: saves the instance into a new state, or into `*state` when that is
/// already a state of this FMU.
///
/// # Safety
/// FMI contract: `state` points to an fmi2FMUstate (null or from this FMU).
pub unsafe fn get_fmu_state<M: Model>(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    let body = |comp: &mut Component<M>| {
        if state.is_null() {
            return comp.inst.reject("fmi2GetFMUstate: FMUstate pointer is null");
        }
        match comp.inst.save_state() {
            Ok(saved) => {
                // SAFETY: `state` is non-null and points to a writable fmi2FMUstate.
                let slot = unsafe { &mut *state };
                if slot.is_null() {
                    *slot = Box::into_raw(Box::new(saved)) as Fmi2FmuState;
                } else {
                    // SAFETY: a non-null slot holds a state this FMU allocated earlier;
                    // FMI lets the FMU overwrite it in place.
                    unsafe { *(*slot as *mut SavedState) = saved };
                }
                Status::Ok
            }
            Err(s) => s,
        }
    };
    // SAFETY: `c` per contract.
    unsafe { with::<M>(c, body) }
}

/// `fmi2SetFMUstate`: restores a state saved by this FMU.
///
/// # Safety
/// FMI contract: `state` from fmi2GetFMUstate/fmi2DeSerializeFMUstate of this FMU.
pub unsafe fn set_fmu_state<M: Model>(c: Fmi2Component, state: Fmi2FmuState) -> Fmi2Status {
    let body = |comp: &mut Component<M>| {
        if state.is_null() {
            return comp.inst.reject("fmi2SetFMUstate: FMUstate is null");
        }
        // SAFETY: a non-null state was allocated by this FMU as a SavedState.
        let saved = unsafe { &*(state as *const SavedState) };
        comp.inst.restore_state(&saved.0)
    };
    // SAFETY: `c` per contract.
    unsafe { with::<M>(c, body) }
}

/// `fmi2FreeFMUstate`: frees `*state` and sets it to null.
///
/// # Safety
/// FMI contract: `state` points to a state of this FMU or to null. Legal in every state,
/// Fatal included: freeing memory never depends on the model.
pub unsafe fn free_fmu_state<M: Model>(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    let body = |comp: &mut Component<M>| {
        let st = comp.inst.check_call(Call::FreeFmuState);
        if st != Status::Ok {
            return st;
        }
        if state.is_null() {
            return Status::Ok;
        }
        // SAFETY: non-null pointer to an fmi2FMUstate slot.
        let slot = unsafe { &mut *state };
        if !slot.is_null() {
            // SAFETY: the slot holds a Box<SavedState> from this FMU, freed exactly once.
            drop(unsafe { Box::from_raw(*slot as *mut SavedState) });
            *slot = std::ptr::null_mut();
        }
        Status::Ok
    };
    // SAFETY: `c` per contract.
    unsafe { with_even_if_fatal::<M>(c, body) }
}

/// `fmi2SerializedFMUstateSize`: the byte length [`serialize_fmu_state`] writes.
///
/// # Safety
/// FMI contract: `state` from this FMU, `size` writable.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: Fmi2Component,
    state: Fmi2FmuState,
    size: *mut usize,
) -> Fmi2Status {
    let body = |comp: &mut Component<M>| {
        let st = comp.inst.check_call(Call::SerializeFmuState);
        if st != Status::Ok {
            return st;
        }
        if state.is_null() || size.is_null() {
            return comp.inst.reject("fmi2SerializedFMUstateSize: null argument");
        }
        // SAFETY: non-null state from this FMU; `size` non-null and writable.
        unsafe { *size = (*(state as *const SavedState)).0.len() };
        Status::Ok
    };
    // SAFETY: `c` per contract.
    unsafe { with::<M>(c, body) }
}

/// `fmi2SerializeFMUstate`: copies a saved state into the importer's buffer.
///
/// # Safety
/// FMI contract: `state` from this FMU, `bytes` writable for `size` bytes.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: Fmi2Component,
    state: Fmi2FmuState,
    bytes: *mut u8,
    size: usize,
) -> Fmi2Status {
    let body = |comp: &mut Component<M>| {
        let st = comp.inst.check_call(Call::SerializeFmuState);
        if st != Status::Ok {
            return st;
        }
        if state.is_null() {
            return comp.inst.reject("fmi2SerializeFMUstate: FMUstate is null");
        }
        // SAFETY: non-null state allocated by this FMU.
        let saved = unsafe { &*(state as *const SavedState) };
        if size < saved.0.len() {
            let msg = format!(
                "fmi2SerializeFMUstate: buffer of {size} bytes is smaller than the state ({} bytes)",
                saved.0.len()
            );
            return comp.inst.reject(&msg);
        }
        // SAFETY: `bytes` is writable for `size` >= len bytes per the FMI contract.
        let Some(out) = (unsafe { slice_mut(bytes, saved.0.len()) }) else {
            return comp.inst.reject("fmi2SerializeFMUstate: buffer is null");
        };
        out.copy_from_slice(&saved.0);
        Status::Ok
    };
    // SAFETY: `c` per contract.
    unsafe { with::<M>(c, body) }
}

/// `fmi2DeSerializeFMUstate`: a state from bytes, checked to be one this instance may
/// take (same model and variable table) before it is handed out.
///
/// # Safety
/// FMI contract: `bytes` readable for `size` bytes, `state` writable.
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: Fmi2Component,
    bytes: *const u8,
    size: usize,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    let body = |comp: &mut Component<M>| {
        let st = comp.inst.check_call(Call::DeserializeFmuState);
        if st != Status::Ok {
            return st;
        }
        // SAFETY: readable for `size` bytes per the FMI contract.
        let (Some(data), false) = (unsafe { slice(bytes, size) }, state.is_null()) else {
            return comp.inst.reject("fmi2DeSerializeFMUstate: null argument");
        };
        // Check the state before handing it out: it must be one this instance may take.
        if let Err(e) = comp.inst.validate_state(data) {
            return comp.inst.reject(&format!("fmi2DeSerializeFMUstate: refused: {e}"));
        }
        let saved = SavedState(data.to_vec());
        // SAFETY: `state` is non-null and writable.
        let slot = unsafe { &mut *state };
        if slot.is_null() {
            *slot = Box::into_raw(Box::new(saved)) as Fmi2FmuState;
        } else {
            // SAFETY: a non-null slot holds a state this FMU allocated; like fmi2GetFMUstate,
            // overwrite it in place so that the importer's pointer stays valid.
            unsafe { *(*slot as *mut SavedState) = saved };
        }
        Status::Ok
    };
    // SAFETY: `c` per contract.
    unsafe { with::<M>(c, body) }
}

/// `fmi2GetDirectionalDerivative`: always `fmi2Error`.
///
/// Declared unsupported in modelDescription.xml (providesDirectionalDerivative="false").
///
/// # Safety
/// FMI contract for `c`.
pub unsafe fn get_directional_derivative<M: Model>(c: Fmi2Component) -> Fmi2Status {
    let body = |comp: &mut Component<M>| {
        comp.inst.reject("fmi2GetDirectionalDerivative: not provided by this FMU")
    };
    // SAFETY: `c` per contract.
    unsafe { with::<M>(c, body) }
}

/// `fmi2SetRealInputDerivatives`: always `fmi2Error`.
///
/// Declared unsupported (canInterpolateInputs="false").
///
/// # Safety
/// FMI contract for `c`.
pub unsafe fn set_real_input_derivatives<M: Model>(c: Fmi2Component) -> Fmi2Status {
    let body = |comp: &mut Component<M>| {
        comp.inst.reject("fmi2SetRealInputDerivatives: this FMU cannot interpolate inputs")
    };
    // SAFETY: `c` per contract.
    unsafe { with::<M>(c, body) }
}

/// `fmi2GetRealOutputDerivatives`: always `fmi2Error`.
///
/// Declared unsupported (maxOutputDerivativeOrder="0").
///
/// # Safety
/// FMI contract for `c`.
pub unsafe fn get_real_output_derivatives<M: Model>(c: Fmi2Component) -> Fmi2Status {
    let body = |comp: &mut Component<M>| {
        comp.inst.reject("fmi2GetRealOutputDerivatives: this FMU provides no output derivatives")
    };
    // SAFETY: `c` per contract.
    unsafe { with::<M>(c, body) }
}

/// `fmi2DoStep`: advances the model from `t` by `h` seconds; `t` must be the instance's
/// current time.
///
/// # Safety
/// FMI contract for `c`.
pub unsafe fn do_step<M: Model>(
    c: Fmi2Component,
    t: f64,
    h: f64,
    no_set_prior: Fmi2Boolean,
) -> Fmi2Status {
    // SAFETY: `c` per contract.
    unsafe { with::<M>(c, |comp| comp.inst.do_step(t, h, no_set_prior != 0)) }
}

/// `fmi2CancelStep`: always `fmi2Error`.
///
/// Steps are synchronous, so there is never one to cancel.
///
/// # Safety
/// FMI contract for `c`.
pub unsafe fn cancel_step<M: Model>(c: Fmi2Component) -> Fmi2Status {
    let body = |comp: &mut Component<M>| {
        comp.inst.reject("fmi2CancelStep: no asynchronous step is in progress")
    };
    // SAFETY: `c` per contract.
    unsafe { with::<M>(c, body) }
}

/// Shared body of the five status getters.
///
/// # Safety
/// FMI contract for `c`; `out` writable when non-null.
unsafe fn status_query<M: Model, T>(
    c: Fmi2Component,
    kind: c_int,
    out: *mut T,
    answer: impl FnOnce(&Instance<M>, c_int) -> Option<T>,
) -> Fmi2Status {
    let body = |comp: &mut Component<M>| {
        let st = comp.inst.get_status_check();
        if st != Status::Ok {
            return st;
        }
        if out.is_null() {
            return comp.inst.reject("fmi2Get*Status: value pointer is null");
        }
        match answer(&comp.inst, kind) {
            Some(v) => {
                // SAFETY: `out` is non-null and writable.
                unsafe { out.write(v) };
                Status::Ok
            }
            // FMI 2.0: a status not available for this kind is reported as Discard.
            None => Status::Discard,
        }
    };
    // SAFETY: `c` per contract.
    unsafe { with::<M>(c, body) }
}

/// `fmi2GetStatus`: the status of the last `fmi2DoStep` for `fmi2DoStepStatus` and
/// `fmi2PendingStatus`; `fmi2Discard` for other kinds.
///
/// # Safety
/// FMI contract.
pub unsafe fn get_status<M: Model>(
    c: Fmi2Component,
    kind: c_int,
    out: *mut Fmi2Status,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        status_query::<M, Fmi2Status>(c, kind, out, |inst, k| {
            (k == STATUS_KIND_DO_STEP || k == STATUS_KIND_PENDING)
                .then_some(inst.last_status() as Fmi2Status)
        })
    }
}

/// `fmi2GetRealStatus`: the current time for `fmi2LastSuccessfulTime`; `fmi2Discard`
/// for other kinds.
///
/// # Safety
/// FMI contract.
pub unsafe fn get_real_status<M: Model>(
    c: Fmi2Component,
    kind: c_int,
    out: *mut f64,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        status_query::<M, f64>(c, kind, out, |inst, k| {
            (k == STATUS_KIND_LAST_SUCCESSFUL_TIME).then_some(inst.time())
        })
    }
}

/// `fmi2GetIntegerStatus`: no Integer status exists, always `fmi2Discard`.
///
/// # Safety
/// FMI contract.
pub unsafe fn get_integer_status<M: Model>(
    c: Fmi2Component,
    kind: c_int,
    out: *mut c_int,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { status_query::<M, c_int>(c, kind, out, |_, _| None) }
}

/// `fmi2GetBooleanStatus`: false for `fmi2Terminated` (the model never ends the
/// simulation early); `fmi2Discard` for other kinds.
///
/// # Safety
/// FMI contract.
pub unsafe fn get_boolean_status<M: Model>(
    c: Fmi2Component,
    kind: c_int,
    out: *mut Fmi2Boolean,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        status_query::<M, Fmi2Boolean>(c, kind, out, |_, k| {
            // The model never asks to end the simulation early.
            (k == STATUS_KIND_TERMINATED).then_some(0)
        })
    }
}

/// `fmi2GetStringStatus`: an empty string for `fmi2PendingStatus`; `fmi2Discard` for
/// other kinds.
///
/// # Safety
/// FMI contract.
pub unsafe fn get_string_status<M: Model>(
    c: Fmi2Component,
    kind: c_int,
    out: *mut *const c_char,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        status_query::<M, *const c_char>(c, kind, out, |_, k| {
            (k == STATUS_KIND_PENDING).then_some(c"".as_ptr())
        })
    }
}
