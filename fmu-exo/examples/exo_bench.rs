//! Wall time of the exo model alone: 20 s simulated at the default 1 ms internal step, in
//! position mode on a gait-like reference with foot contact, inputs exchanged every 10 ms.
//! Build with --release. Prints µs per internal step and the real-time factor, the best of
//! several repetitions (the machine is shared).
//!
//! Usage: exo_bench [repetitions] [name=value ...]

use fmi2_export::{Env, Instance, Model, Status, Value};
use fmu_exo::ExoModel;

/// CPU time of this thread in seconds (Linux: /proc/thread-self/schedstat, in ns); wall
/// clock time is inflated whenever the shared machine is busy.
fn cpu_time() -> Option<f64> {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns: f64 = s.split_whitespace().next()?.parse().ok()?;
    Some(ns * 1e-9)
}

fn main() {
    let mut args = std::env::args().skip(1);
    let reps: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(5);
    let extra: Vec<String> = args.collect();
    let spec = ExoModel::spec();
    let vr = |n: &str| spec.vr(n);
    let joints = ["r_hip", "r_knee", "r_ankle", "l_hip", "l_knee", "l_ankle"];
    // EXO_BENCH_SECONDS shortens the run (e.g. under valgrind).
    let t_end: f64 =
        std::env::var("EXO_BENCH_SECONDS").ok().and_then(|s| s.parse().ok()).unwrap_or(20.0);
    let h = 0.01;
    let mut best = f64::INFINITY;
    let mut best_cpu = f64::INFINITY;
    let mut internal_steps = 0u64;
    let mut grf_peak: f64 = 0.0;
    let mut pen_peak: f64 = 0.0;
    for _ in 0..reps {
        let mut inst =
            Instance::<ExoModel>::instantiate("bench", &spec.guid, Env::default(), None, false)
                .unwrap();
        inst.setup_experiment(0.0, Some(t_end));
        inst.enter_initialization_mode();
        let mut params: Vec<(String, String)> = Vec::new();
        for e in &extra {
            let (k, v) = e.split_once('=').expect("name=value");
            params.push((k.to_string(), v.to_string()));
        }
        for (k, v) in &params {
            let val = match spec.by_name(k).expect("parameter name").start {
                Value::Real(_) => Value::Real(v.parse().unwrap()),
                Value::Integer(_) => Value::Integer(v.parse().unwrap()),
                Value::Boolean(_) => Value::Boolean(v == "true" || v == "1"),
                Value::String(_) => Value::String(v.clone()),
            };
            assert_eq!(inst.set(&[vr(k)], vec![val]), Status::Ok, "{k}");
        }
        assert_eq!(inst.exit_initialization_mode(), Status::Ok);
        let dt = inst.values().real(vr("dt_internal"));
        let w = 2.0 * std::f64::consts::PI * 0.9;
        let start = std::time::Instant::now();
        let cpu0 = cpu_time();
        let n = (t_end / h).round() as u64;
        for k in 0..n {
            let t = k as f64 * h;
            for side in 0..2 {
                let ph = w * t + side as f64 * std::f64::consts::PI;
                let refs =
                    [0.35 * ph.sin(), 0.55 - 0.5 * (ph + 0.8).cos(), 0.15 * (ph + 1.5).sin()];
                for j in 0..3 {
                    inst.set(
                        &[vr(&format!("q_ref_{}", joints[3 * side + j]))],
                        vec![Value::Real(refs[j])],
                    );
                }
            }
            assert_eq!(inst.do_step(t, h, true), Status::Ok);
            grf_peak = grf_peak.max(inst.values().real(vr("grf_r")));
            pen_peak = pen_peak.max(inst.values().real(vr("penetration")));
        }
        let wall = start.elapsed().as_secs_f64();
        if let (Some(a), Some(b)) = (cpu0, cpu_time()) {
            best_cpu = best_cpu.min(b - a);
        }
        internal_steps = (t_end / dt).round() as u64;
        best = best.min(wall);
    }
    println!(
        "{t_end} s simulated in {best:.3} s wall (best of {reps}): {:.2} us per internal step, {:.0}x faster than real time; peak grf_r {grf_peak:.1} N, peak penetration {:.2} mm",
        best / internal_steps as f64 * 1e6,
        t_end / best,
        pen_peak * 1e3
    );
    if best_cpu.is_finite() {
        println!(
            "CPU time {best_cpu:.3} s: {:.2} us per internal step, {:.0}x faster than real time",
            best_cpu / internal_steps as f64 * 1e6,
            t_end / best_cpu
        );
    }
}
