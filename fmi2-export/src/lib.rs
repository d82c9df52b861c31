//! The FMI 2.0 Co-Simulation export layer of exo-cosim.
//!
//! A model crate implements [`Model`] (physics plus one variable table built with
//! [`SpecBuilder`]) and writes `fmi2_export::export_fmu!(MyModel);` in its `lib.rs`. This crate
//! supplies every `fmi2*` C entry point, the call-sequence rules, logging, FMU state
//! save/restore/serialization, and the generated `modelDescription.xml` and documentation.

#![warn(missing_docs)]

pub mod declare;
pub mod guid;
pub mod instance;
pub mod limits;
pub mod model;
mod snapshot;
pub mod spec;
pub mod testing;
pub mod uri;

pub use instance::{Instance, SavedState, State, Status};
pub use limits::InternalStep;
pub use model::{Env, Log, Model, ModelError, ModelResult, NoLog, Severity, Values};
pub use snapshot::MAX_STATE_STRING_BYTES;
pub use spec::{
    Causality, EnumItem, Enumeration, Initial, ModelInfo, ModelSpec, SpecBuilder, Value, VarDef,
    Variability, Vr,
};

pub mod ffi;
pub use ffi::Lazy;
mod macros;
// The one module with unsafe outside the C API: the call of a kernel's AVX build.
pub mod simd;
pub mod xml;
