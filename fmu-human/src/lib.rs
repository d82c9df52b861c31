//! exo-cosim human FMU: OpenSim-compatible inverse dynamics of the lower limbs.

pub mod multibody;
pub mod osim;
