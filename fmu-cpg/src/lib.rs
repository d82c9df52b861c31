//! exo-cosim cpg FMU.
