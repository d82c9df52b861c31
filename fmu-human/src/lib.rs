//! exo-cosim human FMU.
