//! `cosim-master bench` for Python (`exo_cosim.bench`): the suite runner, the controller
//! check and the indicator names, one implementation with the command line's.

use super::{interruptible, to_py};
use cosim_master::bench::{self, indicators, BenchArgs};
use pyo3::prelude::*;
use std::path::PathBuf;

/// Runs a suite into `output` as `cosim-master bench SUITE -o OUTPUT` does (scores.csv,
/// the EUROBENCH files, report.md, report.html), with the GIL released.
#[pyfunction]
#[pyo3(signature = (suite, output, controllers=Vec::new(), jobs=None, only=Vec::new()))]
fn bench_run(
    py: Python<'_>,
    suite: PathBuf,
    output: PathBuf,
    controllers: Vec<String>,
    jobs: Option<usize>,
    only: Vec<String>,
) -> PyResult<()> {
    let args = BenchArgs {
        suite: Some(suite),
        controllers,
        output: Some(output),
        check: None,
        jobs,
        only,
        quiet: true,
    };
    interruptible(py, move || bench::execute(args))?.map_err(|e| to_py(py, &e))
}

/// `cosim-master bench --check`: the contract report; UsageError when the FMU does not fit.
#[pyfunction]
fn bench_check(py: Python<'_>, fmu: PathBuf) -> PyResult<String> {
    bench::check(&fmu).map_err(|e| to_py(py, &e))
}

/// The indicator columns, in the order of scores.csv.
#[pyfunction]
fn bench_indicators() -> Vec<String> {
    indicators::names()
}

/// Adds the functions to `_native`.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(bench_run, m)?)?;
    m.add_function(wrap_pyfunction!(bench_check, m)?)?;
    m.add_function(wrap_pyfunction!(bench_indicators, m)?)
}
