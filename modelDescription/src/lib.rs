//! FMI 2.0 model-description schema types.
