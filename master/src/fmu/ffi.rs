//! FMI 2.0 C types and function-pointer types, as the importer sees them (fmi2TypesPlatform.h,
//! fmi2FunctionTypes.h). Booleans are `int`; strings are NUL-terminated `char*`.
#![allow(non_camel_case_types)]

use std::ffi::{c_char, c_int, c_void};

/// An FMU instance, as `fmi2Instantiate` returns it (opaque).
pub type fmi2Component = *mut c_void;
/// The importer's own pointer, passed back to its callbacks (opaque to the FMU).
pub type fmi2ComponentEnvironment = *mut c_void;
/// A saved FMU state (opaque), from `fmi2GetFMUstate`.
pub type fmi2FMUstate = *mut c_void;
/// A variable's value reference.
pub type fmi2ValueReference = u32;
/// A Real value: a C `double`.
pub type fmi2Real = f64;
/// An Integer value: a C `int`.
pub type fmi2Integer = c_int;
/// A Boolean value: a C `int`, [`FMI2_TRUE`] or [`FMI2_FALSE`].
pub type fmi2Boolean = c_int;
/// A String value: a NUL-terminated C string.
pub type fmi2String = *const c_char;
/// The status every call returns (`fmi2OK` 0 ... `fmi2Pending` 5).
pub type fmi2Status = c_int;
/// The interface type `fmi2Instantiate` asks for.
pub type fmi2Type = c_int;

/// The Boolean true.
pub const FMI2_TRUE: fmi2Boolean = 1;
/// The Boolean false.
pub const FMI2_FALSE: fmi2Boolean = 0;
/// `fmi2CoSimulation`: the interface type cosim-master instantiates.
pub const FMI2_COSIMULATION: fmi2Type = 1;

/// The importer's logger: printf-style message with variadic arguments.
pub type fmi2CallbackLogger = Option<
    unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        ...
    ),
>;
/// The importer's allocator (`calloc`'s signature).
pub type fmi2CallbackAllocateMemory = Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>;
/// The importer's deallocator (`free`'s signature).
pub type fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(*mut c_void)>;
/// Called when an asynchronous doStep ends (unused: cosim-master steps synchronously).
pub type fmi2StepFinished = Option<unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2Status)>;

#[repr(C)]
/// The callbacks the importer hands to `fmi2Instantiate`, laid out as the C struct.
pub struct fmi2CallbackFunctions {
    /// The logger.
    pub logger: fmi2CallbackLogger,
    /// The allocator.
    pub allocate_memory: fmi2CallbackAllocateMemory,
    /// The deallocator.
    pub free_memory: fmi2CallbackFreeMemory,
    /// The asynchronous step's callback (null).
    pub step_finished: fmi2StepFinished,
    /// The importer's pointer passed back to the logger.
    pub component_environment: fmi2ComponentEnvironment,
}

/// The C signature of `fmi2Instantiate`.
pub type fmi2InstantiateTYPE = unsafe extern "C" fn(
    fmi2String,
    fmi2Type,
    fmi2String,
    fmi2String,
    *const fmi2CallbackFunctions,
    fmi2Boolean,
    fmi2Boolean,
) -> fmi2Component;
/// The C signature of `fmi2FreeInstance`.
pub type fmi2FreeInstanceTYPE = unsafe extern "C" fn(fmi2Component);
/// The C signature of `fmi2SetupExperiment`.
pub type fmi2SetupExperimentTYPE = unsafe extern "C" fn(
    fmi2Component,
    fmi2Boolean,
    fmi2Real,
    fmi2Real,
    fmi2Boolean,
    fmi2Real,
) -> fmi2Status;
/// The C signature of `fmi2SetDebugLogging`.
pub type fmi2SetDebugLoggingTYPE =
    unsafe extern "C" fn(fmi2Component, fmi2Boolean, usize, *const fmi2String) -> fmi2Status;
/// The C signature of the calls that take only the instance (`fmi2EnterInitializationMode`,
/// `fmi2ExitInitializationMode`, `fmi2Terminate`, `fmi2Reset`).
pub type fmi2ComponentCallTYPE = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
/// The C signature of `fmi2GetReal`.
pub type fmi2GetRealTYPE = unsafe extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *mut fmi2Real,
) -> fmi2Status;
/// The C signature of `fmi2GetInteger`.
pub type fmi2GetIntegerTYPE = unsafe extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *mut fmi2Integer,
) -> fmi2Status;
/// The C signature of `fmi2GetBoolean`.
pub type fmi2GetBooleanTYPE = unsafe extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *mut fmi2Boolean,
) -> fmi2Status;
/// The C signature of `fmi2GetString`.
pub type fmi2GetStringTYPE = unsafe extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *mut fmi2String,
) -> fmi2Status;
/// The C signature of `fmi2SetReal`.
pub type fmi2SetRealTYPE = unsafe extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *const fmi2Real,
) -> fmi2Status;
/// The C signature of `fmi2SetInteger`.
pub type fmi2SetIntegerTYPE = unsafe extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *const fmi2Integer,
) -> fmi2Status;
/// The C signature of `fmi2SetBoolean`.
pub type fmi2SetBooleanTYPE = unsafe extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *const fmi2Boolean,
) -> fmi2Status;
/// The C signature of `fmi2SetString`.
pub type fmi2SetStringTYPE = unsafe extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *const fmi2String,
) -> fmi2Status;
/// The C signature of `fmi2GetFMUstate`.
pub type fmi2GetFMUstateTYPE = unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status;
/// The C signature of `fmi2SetFMUstate`.
pub type fmi2SetFMUstateTYPE = unsafe extern "C" fn(fmi2Component, fmi2FMUstate) -> fmi2Status;
/// The C signature of `fmi2FreeFMUstate` (that of `fmi2GetFMUstate`).
pub type fmi2FreeFMUstateTYPE = fmi2GetFMUstateTYPE;
/// The C signature of `fmi2DoStep`.
pub type fmi2DoStepTYPE =
    unsafe extern "C" fn(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean) -> fmi2Status;

/// Every function of the FMI 2.0 Co-Simulation interface; an FMU must export all of them.
pub const ALL_SYMBOLS: &[&str] = &[
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

// The C logger shim (csrc/logger_shim.c) and its allocation callbacks.
extern "C" {
    /// The `fmi2CallbackLogger` handed to every FMU: formats the variadic message in C and
    /// hands the finished text to the sink whose address starts the component environment.
    pub fn cosim_master_logger(
        env: fmi2ComponentEnvironment,
        instance: fmi2String,
        status: fmi2Status,
        category: fmi2String,
        message: fmi2String,
        ...
    );
    /// The `fmi2CallbackAllocateMemory` handed to every FMU: C's `calloc`.
    pub fn cosim_master_calloc(nobj: usize, size: usize) -> *mut c_void;
    /// The `fmi2CallbackFreeMemory` handed to every FMU: C's `free`.
    pub fn cosim_master_free(obj: *mut c_void);
}
