//! Master overhead per communication step (time outside the FMUs' own calls), in rings of N
//! instances of the trivial fixture model exchanging M variables, fitted as `a + b·N + c·M` µs
//! per step. Two measurements:
//! - the fixture FMU loaded through FFI, with `--timing`'s split (inside / outside FMU calls,
//!   the timer's own cost taken out);
//! - the same rings with in-process slaves that do the fixture's arithmetic and nothing else:
//!   the whole run time is then an upper bound of the master's own cost, free of timer noise.
//!
//! `cargo run --release -p cosim-master --example overhead [-- path/to/fixture.fmu]`
//! (default `target/fmu/fixture.fmu`, built by `scripts/build`).

use cosim_master::execution::{run, run_system, RunOptions};
use cosim_master::modeldesc::VarType;
use cosim_master::observer::{MemoryObserver, Observer};
use cosim_master::slave::{Slave, Status};
use cosim_master::ssp::{writer, ComponentDecl, ConnectionDecl, ConnectorDecl, Scenario};
use cosim_master::system::System;
use std::path::{Path, PathBuf};
use std::time::Instant;

const EXCHANGES: [(&str, &str, VarType); 3] = [
    ("x", "u", VarType::Real),
    ("n_steps", "count_in", VarType::Integer),
    ("positive", "flag_in", VarType::Boolean),
];

/// A ring f0 → f1 → … → f0 carrying the first `per` of EXCHANGES on every link.
fn ring(n: usize, per: usize) -> Scenario {
    let name = |i: usize| format!("f{i}");
    let mut s = Scenario {
        name: format!("ring{n}x{per}"),
        system_name: "root".into(),
        start_time: Some(0.0),
        stop_time: Some(20.0),
        step_size: Some(0.001),
        ..Default::default()
    };
    for i in 0..n {
        let mut connectors = Vec::new();
        for (o, inp, ty) in &EXCHANGES[..per] {
            connectors.push(ConnectorDecl {
                name: o.to_string(),
                kind: "output".into(),
                ty: Some(*ty),
                unit: None,
                line: 0,
            });
            connectors.push(ConnectorDecl {
                name: inp.to_string(),
                kind: "input".into(),
                ty: Some(*ty),
                unit: None,
                line: 0,
            });
        }
        s.components.push(ComponentDecl {
            name: name(i),
            source: "resources/fixture.fmu".into(),
            path: PathBuf::new(),
            connectors,
            line: 0,
        });
        for (o, inp, _) in &EXCHANGES[..per] {
            s.connections.push(ConnectionDecl {
                start_element: name(i),
                start_connector: o.to_string(),
                end_element: name((i + 1) % n),
                end_connector: inp.to_string(),
                transform: None,
                line: 0,
            });
        }
    }
    s
}

/// Least squares for y = a + b·x1 + c·x2 (normal equations, Cramer's rule).
fn fit(rows: &[(f64, f64, f64)]) -> (f64, f64, f64) {
    let mut m = [[0.0f64; 3]; 3];
    let mut v = [0.0f64; 3];
    for &(x1, x2, y) in rows {
        let r = [1.0, x1, x2];
        for i in 0..3 {
            for j in 0..3 {
                m[i][j] += r[i] * r[j];
            }
            v[i] += r[i] * y;
        }
    }
    let det = |m: &[[f64; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let d = det(&m);
    let solve = |k: usize| {
        let mut mk = m;
        for i in 0..3 {
            mk[i][k] = v[i];
        }
        det(&mk) / d
    };
    (solve(0), solve(1), solve(2))
}

/// The fixture's arithmetic in process: x += u·h, n_steps counts (value references as in the
/// fixture's model description).
struct Trivial {
    real: [f64; 16],
    int: [i32; 16],
    boolean: [bool; 16],
}

impl Slave for Trivial {
    fn setup_experiment(&mut self, _: f64, _: Option<f64>) -> Status {
        Status::Ok
    }
    fn enter_initialization_mode(&mut self) -> Status {
        Status::Ok
    }
    fn exit_initialization_mode(&mut self) -> Status {
        Status::Ok
    }
    fn set_real(&mut self, vr: &[u32], v: &[f64]) -> Status {
        for (r, x) in vr.iter().zip(v) {
            self.real[*r as usize] = *x;
        }
        Status::Ok
    }
    fn get_real(&mut self, vr: &[u32], v: &mut [f64]) -> Status {
        for (r, x) in vr.iter().zip(v) {
            *x = self.real[*r as usize];
        }
        Status::Ok
    }
    fn set_integer(&mut self, vr: &[u32], v: &[i32]) -> Status {
        for (r, x) in vr.iter().zip(v) {
            self.int[*r as usize] = *x;
        }
        Status::Ok
    }
    fn get_integer(&mut self, vr: &[u32], v: &mut [i32]) -> Status {
        for (r, x) in vr.iter().zip(v) {
            *x = self.int[*r as usize];
        }
        Status::Ok
    }
    fn set_boolean(&mut self, vr: &[u32], v: &[bool]) -> Status {
        for (r, x) in vr.iter().zip(v) {
            self.boolean[*r as usize] = *x;
        }
        Status::Ok
    }
    fn get_boolean(&mut self, vr: &[u32], v: &mut [bool]) -> Status {
        for (r, x) in vr.iter().zip(v) {
            *x = self.boolean[*r as usize];
        }
        Status::Ok
    }
    fn set_string(&mut self, _: &[u32], _: &[String]) -> Status {
        Status::Ok
    }
    fn get_string(&mut self, _: &[u32], _: &mut [String]) -> Status {
        Status::Ok
    }
    fn reset(&mut self) -> Status {
        (self.real, self.int, self.boolean) = ([0.0; 16], [0; 16], [false; 16]);
        Status::Ok
    }
    fn into_inner(self: Box<Self>) -> Box<dyn Slave> {
        self
    }
    fn do_step(&mut self, _t: f64, h: f64) -> Status {
        self.real[3] += self.real[0] * h;
        self.int[5] += 1;
        self.boolean[6] = self.real[3] > 0.0;
        Status::Ok
    }
    fn terminate(&mut self) -> Status {
        Status::Ok
    }
}

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let fmu = std::env::args()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target/fmu/fixture.fmu"));
    if !fmu.is_file() {
        eprintln!("{} not found: run scripts/build, or pass the fixture FMU's path", fmu.display());
        std::process::exit(2);
    }
    let dir = tempfile::tempdir().expect("temporary directory");
    let configs = [(1, 1), (2, 1), (4, 1), (8, 1), (16, 1), (4, 2), (4, 3), (8, 3)];
    println!(
        "{:>4} {:>4} {:>10} {:>12} {:>12} {:>10}",
        "N", "M", "steps", "FMU µs/step", "master µs/step", "master %"
    );
    let mut rows = Vec::new();
    for (n, per) in configs {
        let s = ring(n, per);
        let ssp = dir.path().join(format!("{}.ssp", s.name));
        writer::write_ssp(&ssp, &s, &[("resources/fixture.fmu".into(), fmu.as_path())])
            .expect("write ssp");
        // Record one variable only: recording cost is not exchange cost.
        let opts = RunOptions { record: vec!["f0.x".into()], timing: true, ..Default::default() };
        let mut best: Option<cosim_master::execution::Timing> = None;
        for _ in 0..3 {
            let mut mem = MemoryObserver::default();
            let mut obs: [&mut dyn Observer; 1] = [&mut mem];
            let t = run(&ssp, &opts, &mut obs).expect("run").timing.expect("timing");
            if best.as_ref().map(|b| t.master() < b.master()).unwrap_or(true) {
                best = Some(t);
            }
        }
        let t = best.expect("three runs");
        let steps = t.steps as f64;
        let m = (n * per) as f64;
        let master = t.master_per_step_us();
        println!(
            "{n:>4} {:>4} {:>10} {:>12.3} {:>12.3} {:>9.1} %",
            n * per,
            t.steps,
            t.fmus().as_secs_f64() * 1e6 / steps,
            master,
            100.0 * t.master().as_secs_f64() / t.untimed_total().as_secs_f64()
        );
        rows.push((n as f64, m, master));
    }
    let (a, b, c) = fit(&rows);
    println!("fixture FMU, --timing split: master overhead per step ≈ {a:.3} µs + {b:.3} µs per FMU + {c:.3} µs per exchanged variable\n");

    println!("{:>4} {:>4} {:>10} {:>16}", "N", "M", "steps", "whole run µs/step");
    let mut rows = Vec::new();
    for (n, per) in configs {
        let s = ring(n, per);
        let ssp = dir.path().join(format!("{}.ssp", s.name));
        let (loaded, _) = cosim_master::execution::load(&ssp, false).expect("load");
        let system: System = loaded.system;
        let opts = RunOptions { record: vec!["f0.x".into()], ..Default::default() };
        let mut best = f64::INFINITY;
        let mut steps = 0;
        for _ in 0..5 {
            let slaves: Vec<Box<dyn Slave>> = (0..n)
                .map(|_| {
                    Box::new(Trivial { real: [0.0; 16], int: [0; 16], boolean: [false; 16] })
                        as Box<dyn Slave>
                })
                .collect();
            let mut mem = MemoryObserver::default();
            let mut obs: [&mut dyn Observer; 1] = [&mut mem];
            let t0 = Instant::now();
            let summary =
                run_system(system.clone(), slaves, false, (0.0, 20.0, 0.001), &opts, &mut obs)
                    .expect("run");
            best = best.min(t0.elapsed().as_secs_f64() * 1e6 / summary.steps as f64);
            steps = summary.steps;
        }
        println!("{n:>4} {:>4} {steps:>10} {best:>16.3}", n * per);
        rows.push((n as f64, (n * per) as f64, best));
    }
    let (a, b, c) = fit(&rows);
    println!("in-process slaves, whole run: master overhead per step ≤ {a:.3} µs + {b:.3} µs per FMU + {c:.3} µs per exchanged variable");
}
