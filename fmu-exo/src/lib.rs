//! exo-cosim exo FMU.
