//! cosim-master: an SSP-driven FMI 2.0 Co-Simulation master.
//!
//! Layers, from the file formats up:
//! - [`ssp`] reads `.ssp` / `.ssd` / `.ssv` into plain data and writes SSPs;
//! - [`fmu`] unpacks an FMU, reads its model description and loads its binary (the only unsafe
//!   code of the master);
//! - [`slave`] is the safe interface the algorithm drives, with a mock for tests;
//! - [`system`] resolves an SSP against the FMUs' model descriptions and validates it;
//! - [`algorithm`] is the fixed-step zero-order-hold master (Jacobi or Gauss–Seidel);
//! - [`observer`] writes results (CSV, or memory for tests);
//! - [`execution`] ties them together, [`schedule`] changes values in the middle of a run;
//!   [`cli`] is the command line;
//! - [`env`] is a step-level environment (action in, observation out) for learning;
//! - [`api`] loads a scenario once for many in-memory runs, [`metrics`] reduces a run to the
//!   built-in metrics, [`sweep`] runs a table of parameter sets (`cosim-master sweep`).

#![warn(missing_docs)]

pub mod algorithm;
pub mod api;
pub mod archive;
pub mod bench;
pub mod cli;
pub mod env;
pub mod error;
pub mod execution;
pub mod fmu;
pub mod metrics;
pub mod modeldesc;
pub mod observer;
pub mod schedule;
pub mod slave;
pub mod ssp;
pub mod sweep;
pub mod system;
pub mod wiring;

pub use error::{Error, Result};
