//! The FMUs inside an `.ssp` are not written to disk when the FMU cache holds their entry
//! already (`src/archive/deferred.rs`): the component loads from the entry, whoever needs
//! the file gets it written from the archive, and the results are those without the cache.

mod common;

use common::{fixture_fmu, fixture_so, loop_scenario, make_fmu, once_per_process_xml, stderr};
use cosim_master::archive::deferred;
use cosim_master::ssp::{self, writer};
use std::path::{Path, PathBuf};
use std::process::Command;

/// `cosim-master run SSP -o OUT` with the cache at `cache` (`off` for none).
fn run(ssp: &Path, out: &Path, cache: &Path) -> Vec<u8> {
    let o = Command::new(env!("CARGO_BIN_EXE_cosim-master"))
        .args(["run", ssp.to_str().unwrap(), "-o", out.to_str().unwrap(), "--quiet"])
        .env("COSIM_MASTER_CACHE", cache)
        .env_remove("COSIM_MASTER_CACHE_MAX_BYTES")
        .output()
        .expect("run cosim-master");
    assert!(o.status.success(), "{}", stderr(&o));
    std::fs::read(out).unwrap()
}

/// The loop scenario around `fmu` (its components `keep` only) as `name.ssp` in `dir`.
fn scenario(dir: &Path, name: &str, fmu: &Path, keep: &[&str]) -> PathBuf {
    let mut s = loop_scenario();
    s.name = name.into();
    s.components.retain(|c| keep.contains(&c.name.as_str()));
    let kept = |v: &String| keep.contains(&v.as_str());
    s.connections.retain(|c| kept(&c.start_element) && kept(&c.end_element));
    s.parameters.retain(|p| keep.contains(&p.component.as_str()));
    let out = dir.join(format!("{name}.ssp"));
    writer::write_ssp(&out, &s, &[("resources/fixture.fmu".into(), fmu)]).unwrap();
    out
}

#[test]
fn a_cached_fmu_is_not_written_again_and_is_written_for_whoever_needs_the_file() {
    let d = tempfile::tempdir().unwrap();
    let fmu = fixture_fmu(d.path());
    let ssp = scenario(d.path(), "loop", &fmu, &["a", "b", "c"]);
    let cache = d.path().join("cache");
    let reference = run(&ssp, &d.path().join("off.csv"), Path::new("off"));
    // This process's only use of the variable: the cache the runs below filled.
    std::env::set_var("COSIM_MASTER_CACHE", &cache);
    let first = ssp::open(&ssp, false).unwrap();
    let path = first.components[0].path.clone();
    assert!(path.is_file(), "an empty cache: the FMU is written");
    assert_eq!(run(&ssp, &d.path().join("miss.csv"), &cache), reference);
    let again = ssp::open(&ssp, false).unwrap();
    let path = &again.components[0].path;
    assert!(!path.exists() && deferred::exists(path), "a cached FMU is not written");
    // Writing an SSP from the scenario's sources (as `bench` does) writes the file first.
    let copy = d.path().join("copy.ssp");
    writer::write_ssp(&copy, &again, &[("resources/fixture.fmu".into(), path.as_path())]).unwrap();
    assert_eq!(std::fs::read(path).unwrap(), std::fs::read(&fmu).unwrap());
    deferred::materialize(path).unwrap();
    assert_eq!(run(&copy, &d.path().join("copy.csv"), &cache), reference);
    assert_eq!(run(&ssp, &d.path().join("hit.csv"), &cache), reference);
    // Two runs at once from an empty cache.
    let empty = d.path().join("empty");
    let (a, b) = (d.path().join("a.csv"), d.path().join("b.csv"));
    std::thread::scope(|s| {
        let t = s.spawn(|| run(&ssp, &a, &empty));
        assert_eq!(run(&ssp, &b, &empty), reference);
        assert_eq!(t.join().unwrap(), reference);
    });
}

#[test]
fn an_fmu_instantiated_once_per_process_runs_from_an_ssp_whose_fmu_is_cached() {
    let d = tempfile::tempdir().unwrap();
    let xml = once_per_process_xml();
    let fmu = make_fmu(&d.path().join("fixture.fmu"), &xml, Some(&fixture_so()));
    let ssp = scenario(d.path(), "once", &fmu, &["a"]);
    let cache = d.path().join("cache");
    let reference = run(&ssp, &d.path().join("off.csv"), Path::new("off"));
    assert!(String::from_utf8_lossy(&reference).lines().count() > 2);
    for round in 0..2 {
        let out = d.path().join(format!("r{round}.csv"));
        assert_eq!(run(&ssp, &out, &cache), reference, "run {round}");
    }
}
