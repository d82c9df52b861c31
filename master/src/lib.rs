//! cosim-master library.
