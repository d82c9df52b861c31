//! exo-cosim exo FMU: the Technaid Exo-H3 lower-limb exoskeleton as an FMI 2.0 Co-Simulation
//! model, with rapier3d (f64) reduced-coordinate multibody physics, joint controllers,
//! actuator limits, foot-ground contact and a pelvis constraint.

pub mod model;
pub mod params;
pub mod spec;
pub mod world;

pub use model::ExoModel;

fmi2_export::export_fmu!(crate::model::ExoModel);
