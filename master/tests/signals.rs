//! SIGINT / SIGTERM on a real `cosim-master run`: the run stops at a communication point with
//! complete rows up to it, exits 130 / 143, and leaves no temporary directory; directories of
//! dead runs are removed at start-up.

mod common;
use common::*;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

fn temp_dirs(tmp: &Path) -> Vec<String> {
    std::fs::read_dir(tmp)
        .unwrap()
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with("cosim-master-"))
        .collect()
}

/// Starts `cosim-master run` of the loop scenario with `args` (stderr piped, `TMPDIR` in
/// `dir`, the cache of unpacked FMUs off so that the FMU, too, is unpacked to a temporary
/// directory) and waits until `ready(tmp, results)`; kills it if that takes more than 30 s.
/// Returns the child, the `TMPDIR` and the results file.
fn start_run(
    dir: &Path,
    args: &[&str],
    ready: &dyn Fn(&Path, &Path) -> bool,
) -> (Child, PathBuf, PathBuf) {
    let tmp = dir.join("tmp");
    std::fs::create_dir(&tmp).unwrap();
    let ssp = write_scenario(dir, &loop_scenario());
    let out = dir.join("r.csv");
    let mut child = Command::new(env!("CARGO_BIN_EXE_cosim-master"))
        .args(["run", ssp.to_str().unwrap(), "-o", out.to_str().unwrap()])
        .args(args)
        .env("TMPDIR", &tmp)
        .env("COSIM_MASTER_CACHE", "off")
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let t0 = Instant::now();
    while !ready(&tmp, &out) {
        let (late, ended) = (t0.elapsed() > Duration::from_secs(30), child.try_wait().unwrap());
        if late {
            child.kill().unwrap();
        }
        assert!(!late, "not ready after 30 s");
        assert!(ended.is_none(), "the run ended before the signal: {ended:?}");
        std::thread::sleep(Duration::from_millis(20));
    }
    (child, tmp, out)
}

/// Runs a scenario of 10^9 steps, sends `signal` once rows are being written, and checks the
/// exit code, the results file and the temporary directories.
fn interrupt(signal: &str, code: i32) {
    let dir = tempfile::tempdir().unwrap();
    let args = [
        "--stop-time",
        "1e9",
        "--step",
        "1",
        "--max-steps",
        "1000000000",
        "--record",
        "a.x",
        "--record",
        "b.y",
    ];
    let results = |_: &Path, out: &Path| std::fs::metadata(out).is_ok_and(|m| m.len() >= 10_000);
    let (mut child, tmp, out) = start_run(dir.path(), &args, &results);
    assert_eq!(temp_dirs(&tmp).len(), 2, "the scenario and its FMU are unpacked");
    let st = Command::new("kill").args([signal, &child.id().to_string()]).status().unwrap();
    assert!(st.success());
    let t1 = Instant::now();
    while child.try_wait().unwrap().is_none() {
        assert!(t1.elapsed() < Duration::from_secs(10), "no exit 10 s after {signal}");
        std::thread::sleep(Duration::from_millis(10));
    }
    let o = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert_eq!(o.status.code(), Some(code), "{err}");
    let text = std::fs::read_to_string(&out).unwrap();
    assert!(text.ends_with('\n'), "the last row is complete");
    let (header, rows) = read_csv(&out);
    assert_eq!(header, ["time", "a.x", "b.y"]);
    for (n, r) in rows.iter().enumerate() {
        assert_eq!(r.len(), 3, "row {n} complete");
        assert_eq!(r[0], n as f64, "rows on the time grid, none missing");
    }
    let last = rows.last().unwrap()[0];
    let name = if code == 130 { "SIGINT" } else { "SIGTERM" };
    assert!(err.contains(&format!("interrupted by {name}: stopped at t = {last}")), "{err}");
    assert!(err.contains(&format!("results up to t = {last} are in")), "{err}");
    assert_eq!(temp_dirs(&tmp), Vec::<String>::new(), "temporary directories removed");
}

#[test]
fn sigint_stops_at_a_communication_point_and_cleans_up() {
    interrupt("-INT", 130);
}

#[test]
fn sigterm_stops_at_a_communication_point_and_cleans_up() {
    interrupt("-TERM", 143);
}

#[test]
fn directories_of_dead_runs_are_removed_at_start_up() {
    let dir = tempfile::tempdir().unwrap();
    let tmp = dir.path().join("tmp");
    let mut child = Command::new("true").spawn().unwrap();
    let dead = child.id();
    child.wait().unwrap();
    let stale = tmp.join(format!("cosim-master-{dead}-x1y2z3"));
    std::fs::create_dir_all(stale.join("binaries/linux64")).unwrap();
    std::fs::write(stale.join("binaries/linux64/a.so"), b"left by a killed run").unwrap();
    let foreign = tmp.join("cosim-master-keep");
    std::fs::create_dir_all(&foreign).unwrap();
    let fmu = fixture_fmu(dir.path());
    let o = Command::new(env!("CARGO_BIN_EXE_cosim-master"))
        .args(["inspect", fmu.to_str().unwrap()])
        .env("TMPDIR", &tmp)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(!stale.exists(), "stale directory removed");
    assert!(foreign.exists(), "a directory not named by a pid is left alone");
}

/// Waits up to `limit` for `child` to exit.
fn exited_within(child: &mut std::process::Child, limit: Duration) -> bool {
    let t0 = Instant::now();
    while t0.elapsed() < limit {
        if child.try_wait().unwrap().is_some() {
            return true;
        }
        std::thread::sleep(Duration::from_millis(10));
    }
    false
}

/// A run blocked inside one fmi2DoStep (the fixture sleeps 600 s at t = 0.5) defers the first
/// signal; a second one, of either kind, ends the process at once.
fn second_signal_during_a_blocked_call(first: &str, second: &str, killed_by: i32) {
    use std::os::unix::process::ExitStatusExt;
    let dir = tempfile::tempdir().unwrap();
    let unpacked = |tmp: &Path, _: &Path| temp_dirs(tmp).len() == 2;
    let (mut child, _, _) = start_run(dir.path(), &["--param", "b.sleep_at=0.5"], &unpacked);
    // Instantiating and the steps up to t = 0.4 take milliseconds (the rows stay in the
    // writer's buffer): the run is now inside the sleeping step.
    std::thread::sleep(Duration::from_millis(1000));
    let pid = child.id().to_string();
    let kill = |sig: &str| {
        let st = Command::new("kill").args([sig, &pid]).status().unwrap();
        assert!(st.success(), "kill {sig}");
    };
    kill(first);
    let deferred = !exited_within(&mut child, Duration::from_millis(500));
    kill(second);
    let ended = exited_within(&mut child, Duration::from_secs(5));
    if !ended {
        child.kill().unwrap();
    }
    let status = child.wait().unwrap();
    assert!(deferred, "the first signal is deferred while the FMU call runs: {status}");
    assert!(ended, "no exit 5 s after the second signal ({first} then {second})");
    assert_eq!(status.signal(), Some(killed_by), "{status}");
}

#[test]
fn a_second_sigterm_ends_a_run_blocked_in_an_fmu_call() {
    second_signal_during_a_blocked_call("-TERM", "-TERM", libc::SIGTERM);
}

#[test]
fn sigterm_after_sigint_ends_a_run_blocked_in_an_fmu_call() {
    // `timeout` sending SIGTERM to a run already interrupted with Ctrl-C.
    second_signal_during_a_blocked_call("-INT", "-TERM", libc::SIGTERM);
}
