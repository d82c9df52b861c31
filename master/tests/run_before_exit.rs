//! `execution::run_before_exit` (what `cosim-master run` calls): the same rows as
//! `execution::run_with`, bit for bit, for a run that completes and for one that fails inside
//! the FMU, and no unpacked directory left behind (the memory it leaves to the operating system
//! holds no file). One test in this file, so that no other test's directories are counted.

mod common;
use common::*;
use cosim_master::execution::{self, RunOptions};
use cosim_master::observer::{MemoryObserver, Observer};
use std::path::Path;

/// The run's outcome (as text) and its rows, each value as its bits.
fn rows(ssp: &Path, opts: &RunOptions, exiting: bool) -> (String, Vec<String>, Vec<String>) {
    let mut obs = MemoryObserver::default();
    let mut observers: [&mut dyn Observer; 1] = [&mut obs];
    let r = if exiting {
        execution::run_before_exit(ssp, false, opts, &mut observers)
    } else {
        execution::run_with(ssp, false, opts, &mut observers)
    };
    let outcome = match r {
        Ok(s) => format!("ok: {} steps to {}", s.steps, s.end_time.to_bits()),
        Err(e) => format!("error: {e}"),
    };
    let rows = obs.rows.iter().map(|(t, v)| format!("{} {v:?}", t.to_bits())).collect();
    (outcome, obs.columns, rows)
}

#[test]
fn a_run_before_exit_records_the_same_and_removes_its_directories() {
    let dir = tempfile::tempdir().unwrap();
    let ssp = write_scenario(dir.path(), &loop_scenario());
    cosim_master::fmu::QUIET.store(true, std::sync::atomic::Ordering::Relaxed);
    let ok = RunOptions { record: vec!["a.x".into(), "b.y".into()], ..Default::default() };
    let failing = RunOptions { params: vec!["b.fail_at=0.55".into()], ..ok.clone() };
    for opts in [&ok, &failing] {
        let freed = rows(&ssp, opts, false);
        let left = rows(&ssp, opts, true);
        assert_eq!(left, freed, "the same outcome and rows");
        assert!(left.2.len() >= 6, "{} rows", left.2.len());
        assert_eq!(temp_dirs_of_this_process(), 0, "every unpacked directory removed");
    }
    assert!(rows(&ssp, &failing, true).0.starts_with("error: "), "the failing run fails");
}
