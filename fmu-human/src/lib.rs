//! exo-cosim's human FMU: OpenSim-compatible inverse dynamics of the lower limbs.
//!
//! * [`multibody`]: reusable kinematic trees (inverse dynamics, mass matrix, bias forces);
//! * [`osim`]: reads OpenSim 4.x `.osim` models into a tree;
//! * [`builtin`]: the built-in 7-segment model, written as `.osim` text;
//! * [`variables`] and [`model`]: the FMU (interface and model).
// Model code has no unsafe; only the export macro's entry points (from fmi2-export) allow it.
#![deny(unsafe_code)]
// Per-joint loops index several parallel arrays; an index reads clearer than zipped iterators.
#![allow(clippy::needless_range_loop)]

pub mod builtin;
pub mod model;
/// The multibody library this FMU computes with, re-exported for its users.
pub use multibody;
pub mod osim;
pub mod variables;

pub use model::{Engine, HumanModel};

fmi2_export::export_fmu!(crate::model::HumanModel);
