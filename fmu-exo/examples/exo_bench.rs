//! Wall and CPU time of the exo model alone, native engine against rapier in the same run:
//! 20 s simulated at the default 1 ms internal step, in position mode on a gait-like
//! reference with the feet brushing the belt, inputs exchanged every 10 ms (the
//! value references are looked up once). Build with --release. Prints a table: µs per
//! internal step, real-time factor and the ratio to rapier, the best of several
//! repetitions per engine, interleaved (the machine is shared).
//!
//! The soles start on the belt (`pelvis_clearance = 0` unless given), so that both engines
//! work through their contacts.
//!
//! Usage: exo_bench [repetitions] [name=value ...]   (EXO_BENCH_SECONDS shortens the run;
//! EXO_BENCH_ENGINE=0 or 1 runs one engine only, for a profiler)

use fmi2_export::{Env, Instance, Model, Status, Value};
use fmu_exo::ExoModel;

/// CPU time of this thread in seconds (Linux: /proc/thread-self/schedstat, in ns); wall
/// clock time is inflated whenever the shared machine is busy.
fn cpu_time() -> Option<f64> {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns: f64 = s.split_whitespace().next()?.parse().ok()?;
    Some(ns * 1e-9)
}

/// Best wall and CPU time of the runs so far, and what the last run saw.
#[derive(Default)]
struct Timing {
    wall: f64,
    cpu: f64,
    grf_peak: f64,
    pen_peak: f64,
}

fn parse(k: &str, v: &str) -> Value {
    match ExoModel::spec().by_name(k).unwrap_or_else(|| panic!("no variable {k}")).start {
        Value::Real(_) => Value::Real(v.parse().expect("a number")),
        Value::Integer(_) => Value::Integer(v.parse().expect("an integer")),
        Value::Boolean(_) => Value::Boolean(v == "true" || v == "1"),
        Value::String(_) => Value::String(v.to_string()),
    }
}

/// One 20 s run on `engine`; returns (wall, cpu, peak grf_r, peak penetration).
fn run(engine: i32, params: &[(String, String)], t_end: f64) -> (f64, f64, f64, f64) {
    let spec = ExoModel::spec();
    let vr = |n: &str| spec.vr(n);
    let mut inst =
        Instance::<ExoModel>::instantiate("bench", &spec.guid, Env::default(), None, false)
            .unwrap();
    inst.setup_experiment(0.0, Some(t_end));
    inst.enter_initialization_mode();
    assert_eq!(inst.set(&[vr("engine")], vec![Value::Integer(engine)]), Status::Ok);
    for (k, v) in params {
        assert_eq!(inst.set(&[vr(k)], vec![parse(k, v)]), Status::Ok, "{k}");
    }
    assert_eq!(inst.exit_initialization_mode(), Status::Ok);
    let q_ref: Vec<u32> =
        exo_conventions::JOINTS.iter().map(|j| vr(&format!("q_ref_{j}"))).collect();
    let (grf_r, pen) = (vr("grf_r"), vr("penetration"));
    let h = 0.01;
    let w = 2.0 * std::f64::consts::PI * 0.9;
    let (mut grf_peak, mut pen_peak) = (0.0f64, 0.0f64);
    let start = std::time::Instant::now();
    let cpu0 = cpu_time();
    let n = (t_end / h).round() as u64;
    let mut vals = Vec::with_capacity(6);
    for k in 0..n {
        let t = k as f64 * h;
        vals.clear();
        for side in 0..2 {
            let ph = w * t + side as f64 * std::f64::consts::PI;
            let refs = [0.35 * ph.sin(), 0.55 - 0.5 * (ph + 0.8).cos(), 0.15 * (ph + 1.5).sin()];
            vals.extend(refs.map(Value::Real));
        }
        assert_eq!(inst.set(&q_ref, std::mem::take(&mut vals)), Status::Ok);
        assert_eq!(inst.do_step(t, h, true), Status::Ok);
        grf_peak = grf_peak.max(inst.values().real(grf_r));
        pen_peak = pen_peak.max(inst.values().real(pen));
    }
    let wall = start.elapsed().as_secs_f64();
    let cpu = match (cpu0, cpu_time()) {
        (Some(a), Some(b)) => b - a,
        _ => f64::NAN,
    };
    (wall, cpu, grf_peak, pen_peak)
}

fn main() {
    let mut args = std::env::args().skip(1);
    let reps: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(5);
    let mut params: Vec<(String, String)> = args
        .map(|e| {
            let (k, v) = e.split_once('=').expect("name=value");
            (k.to_string(), v.to_string())
        })
        .collect();
    if !params.iter().any(|(k, _)| k == "pelvis_clearance") {
        params.push(("pelvis_clearance".into(), "0".into()));
    }
    let only: Option<usize> = std::env::var("EXO_BENCH_ENGINE").ok().and_then(|s| s.parse().ok());
    let t_end: f64 =
        std::env::var("EXO_BENCH_SECONDS").ok().and_then(|s| s.parse().ok()).unwrap_or(20.0);
    let dt = params
        .iter()
        .find(|(k, _)| k == "dt_internal")
        .map_or(1e-3, |(_, v)| v.parse().expect("dt_internal"));
    let steps = (t_end / dt).round();
    let mut timing: [Timing; 2] = [Timing::default(), Timing::default()];
    for t in &mut timing {
        t.wall = f64::INFINITY;
        t.cpu = f64::INFINITY;
    }
    for _ in 0..reps {
        for (engine, t) in timing.iter_mut().enumerate() {
            if only.is_some_and(|o| o != engine) {
                continue;
            }
            let (wall, cpu, g, p) = run(engine as i32, &params, t_end);
            t.wall = t.wall.min(wall);
            t.cpu = t.cpu.min(cpu);
            t.grf_peak = g;
            t.pen_peak = p;
        }
    }
    println!(
        "{t_end} s simulated, {steps} internal steps, best of {reps} per engine (interleaved)\n"
    );
    println!("| engine | wall s | CPU s | CPU µs per internal step | real time (CPU) | CPU vs rapier | peak grf_r N | peak penetration mm |");
    println!("|---|---|---|---|---|---|---|---|");
    for (engine, t) in timing.iter().enumerate() {
        if !t.cpu.is_finite() {
            continue;
        }
        // "–" where rapier did not run (EXO_BENCH_ENGINE=0): there is no ratio.
        let vs_rapier = match timing[1].cpu.is_finite() {
            true => format!("{:.1}× faster", timing[1].cpu / t.cpu),
            false => "–".to_string(),
        };
        println!(
            "| {} | {:.4} | {:.4} | {:.3} | {:.0}× | {vs_rapier} | {:.1} | {:.2} |",
            ["0 native", "1 rapier"][engine],
            t.wall,
            t.cpu,
            t.cpu / steps * 1e6,
            t_end / t.cpu,
            t.grf_peak,
            t.pen_peak * 1e3
        );
    }
}
