//! exo-cosim exo FMU: the Technaid Exo-H3 lower-limb exoskeleton as an FMI 2.0 Co-Simulation
//! model: joint controllers, actuator limits, foot-ground contact and a pelvis constraint
//! around one of two physics engines, a native planar reduced-coordinate engine with
//! compliant contact and rapier3d (f64, the default).

#![deny(unsafe_code)]
#![warn(missing_docs)]
// `!(x > 0.0)` is deliberate: it also rejects NaN. Joint-indexed loops over several parallel
// arrays read better with an index.
#![allow(clippy::neg_cmp_op_on_partial_ord, clippy::needless_range_loop)]

pub mod dynamics;
pub mod engine;
pub mod error;
pub mod human_default;
pub mod legs;
pub mod model;
pub mod params;
pub mod planar;
pub mod strap;
pub mod tunnel;
pub mod variables;
pub mod world;

pub use error::ExoError;
pub use model::ExoModel;

fmi2_export::export_fmu!(crate::model::ExoModel);
