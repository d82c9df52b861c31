//! Time of the CPG's own doStep calls for the paper scenario's shape: 20 s at a 0.1 s
//! communication step (the default 1 ms internal step, adaptation on), with gait-like inputs
//! set before every step, through the export layer's `Instance` (the code behind the C API).
//! Prints the best of several repetitions (the machine is shared) in ms per 20 s and µs per
//! doStep. Build with --release.
//!
//! Usage: cpg_bench [repetitions] [communication step in s]

use fmi2_export::{Env, Instance, Status, Value};
use fmu_cpg::variables::{spec, JOINTS};
use fmu_cpg::Cpg;

/// Seconds spent in doStep for one 20 s run at communication step `h`.
fn run(h: f64) -> f64 {
    let vr = |n: &str| spec().vr(n);
    let mut inst = Instance::<Cpg>::instantiate("bench", &spec().guid, Env::default(), None, false)
        .expect("instantiate");
    inst.setup_experiment(0.0, Some(20.0));
    inst.enter_initialization_mode();
    assert_eq!(inst.exit_initialization_mode(), Status::Ok);
    let inputs: Vec<u32> =
        JOINTS.iter().flat_map(|j| [vr(&format!("qd_{j}")), vr(&format!("tau_int_{j}"))]).collect();
    let n = (20.0 / h).round() as u64;
    let mut in_steps = 0.0;
    for k in 0..n {
        let t = k as f64 * h;
        let vals = (0..inputs.len()).map(|i| Value::Real((t + i as f64).sin() * 3.0)).collect();
        assert_eq!(inst.set(&inputs, vals), Status::Ok);
        let t0 = std::time::Instant::now();
        assert_eq!(inst.do_step(t, h, true), Status::Ok);
        in_steps += t0.elapsed().as_secs_f64();
    }
    in_steps
}

fn main() {
    let mut args = std::env::args().skip(1);
    let reps: usize = args.next().map(|a| a.parse().expect("repetitions")).unwrap_or(5);
    let h: f64 = args.next().map(|a| a.parse().expect("step in s")).unwrap_or(0.1);
    let best = (0..reps).map(|_| run(h)).fold(f64::INFINITY, f64::min);
    let steps = (20.0 / h).round();
    println!(
        "cpg doStep, 20 s at h = {h} s: {:.3} ms ({:.2} µs per doStep, best of {reps})",
        best * 1e3,
        best * 1e6 / steps
    );
}
