//! The cache of unpacked FMUs (`src/fmu/cache.rs`) through the command line: concurrent runs
//! share one entry, a damaged entry is replaced, a cache that cannot take an FMU leaves it to
//! a temporary directory, and the results are bit for bit those of a run without the cache.

mod common;

use common::{loop_scenario, stderr, write_scenario};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};

fn command(ssp: &Path, out: &Path, cache: &Path, max: Option<&str>) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_cosim-master"));
    c.args(["run", ssp.to_str().unwrap(), "-o", out.to_str().unwrap()]);
    c.env("COSIM_MASTER_CACHE", cache);
    match max {
        Some(m) => c.env("COSIM_MASTER_CACHE_MAX_BYTES", m),
        None => c.env_remove("COSIM_MASTER_CACHE_MAX_BYTES"),
    };
    c
}

fn run(ssp: &Path, out: &Path, cache: &Path, max: Option<&str>) -> Output {
    command(ssp, out, cache, max).output().expect("run cosim-master")
}

fn spawn(ssp: &Path, out: &Path, cache: &Path) -> Child {
    let mut c = command(ssp, out, cache, None);
    c.stdout(Stdio::piped()).stderr(Stdio::piped()).spawn().expect("start cosim-master")
}

/// The entries of a cache root (and anything else in it).
fn listing(root: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = match std::fs::read_dir(root) {
        Ok(r) => r.flatten().map(|e| e.path()).collect(),
        Err(_) => Vec::new(),
    };
    v.sort();
    v
}

/// The scenario and the results of a run without the cache.
fn setup(dir: &Path) -> (PathBuf, Vec<u8>) {
    let ssp = write_scenario(dir, &loop_scenario());
    let out = dir.join("reference.csv");
    let o = run(&ssp, &out, Path::new("off"), None);
    assert!(o.status.success(), "{}", stderr(&o));
    (ssp, std::fs::read(out).unwrap())
}

#[test]
fn two_concurrent_runs_share_one_entry_and_give_the_results_of_a_run_without_the_cache() {
    let d = tempfile::tempdir().unwrap();
    let (ssp, reference) = setup(d.path());
    for round in 0..3 {
        let cache = d.path().join(format!("cache{round}"));
        let (a, b) = (d.path().join("a.csv"), d.path().join("b.csv"));
        let runs = [spawn(&ssp, &a, &cache), spawn(&ssp, &b, &cache)];
        for r in runs {
            let o = r.wait_with_output().unwrap();
            assert!(o.status.success(), "{}", stderr(&o));
            assert!(!stderr(&o).contains("FMU cache"), "{}", stderr(&o));
        }
        assert_eq!(std::fs::read(&a).unwrap(), reference);
        assert_eq!(std::fs::read(&b).unwrap(), reference);
        let entries = listing(&cache);
        assert_eq!(entries.len(), 1, "one entry and nothing left over: {entries:?}");
        assert!(entries[0].join(".manifest").is_file() && entries[0].join(".lock").is_file());
    }
}

#[test]
fn a_damaged_entry_is_replaced_and_the_results_stay_the_same() {
    let d = tempfile::tempdir().unwrap();
    let (ssp, reference) = setup(d.path());
    let cache = d.path().join("cache");
    let out = d.path().join("r.csv");
    assert!(run(&ssp, &out, &cache, None).status.success());
    let entry = listing(&cache).remove(0);
    let so = entry.join("binaries/linux64/fixture.so");
    let good = std::fs::read(&so).unwrap();
    // Half the library overwritten with zeros: loading it as it is would crash or fail.
    let mut bad = good.clone();
    bad[good.len() / 2..].fill(0);
    std::fs::write(&so, &bad).unwrap();
    let o = run(&ssp, &out, &cache, None);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(std::fs::read(&out).unwrap(), reference);
    assert_eq!(std::fs::read(&so).unwrap(), good, "the entry is unpacked again");
    assert_eq!(listing(&cache), vec![entry]);
}

#[test]
fn a_cache_that_cannot_take_the_fmu_leaves_it_to_a_temporary_directory() {
    let d = tempfile::tempdir().unwrap();
    let (ssp, reference) = setup(d.path());
    let out = d.path().join("r.csv");
    // Too small for the FMU (the size bound standing in for a full disk).
    let cache = d.path().join("small");
    let o = run(&ssp, &out, &cache, Some("1000"));
    assert!(o.status.success(), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(
        e.contains("warning: the FMU cache") && e.contains("COSIM_MASTER_CACHE_MAX_BYTES"),
        "{e}"
    );
    assert!(e.contains("resources/fixture.fmu") && e.contains("temporary directory"), "{e}");
    assert_eq!(std::fs::read(&out).unwrap(), reference);
    assert!(listing(&cache).is_empty(), "{:?}", listing(&cache));
    // A root that cannot be made.
    let file = d.path().join("plain");
    std::fs::write(&file, "x").unwrap();
    let o = run(&ssp, &out, &file.join("cache"), None);
    assert!(o.status.success() && stderr(&o).contains("cannot create it"), "{}", stderr(&o));
    assert_eq!(std::fs::read(&out).unwrap(), reference);
    // A bad bound is a usage error naming the variable.
    let o = run(&ssp, &out, &cache, Some("lots"));
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("COSIM_MASTER_CACHE_MAX_BYTES=\"lots\""), "{}", stderr(&o));
}
