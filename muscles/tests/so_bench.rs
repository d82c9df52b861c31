//! Benchmark of the static-optimization solver: µs per frame for 80 muscles + 6 reserves on
//! a smooth sequence of frames (torques and forces varying as along a gait cycle), warm-started
//! and cold, with clarabel on the same frames in the same run as the peer. Run with
//! `cargo test --release -p exo-muscles --test so_bench -- --ignored --nocapture`; the plain
//! test run counts the Newton iterations per frame on a short sequence.

mod common;

use common::{clarabel_solve, random_qp, Lcg};
use exo_muscles::so::{Qp, Solver};
use std::f64::consts::TAU;
use std::time::Instant;

/// `count` frames: one random problem whose torques and columns vary smoothly in time.
fn gait_frames(count: usize) -> Vec<Qp> {
    let mut rng = Lcg(2026);
    let base = random_qp(&mut rng, 80, 6, 60.0);
    let phase: Vec<f64> = (0..base.a.len()).map(|_| rng.uniform(0.0, TAU)).collect();
    (0..count)
        .map(|k| {
            let t = k as f64 * 0.01;
            let mut q = base.clone();
            for (j, b) in q.b.iter_mut().enumerate() {
                *b = 60.0 * (TAU * t + j as f64).sin();
            }
            for (v, p) in q.a[..80 * 6].iter_mut().zip(&phase) {
                *v *= 1.0 + 0.2 * (TAU * t + p).sin();
            }
            q
        })
        .collect()
}

/// (µs per frame warm, µs per frame cold, µs per frame clarabel).
fn measure(frames: &[Qp], with_clarabel: bool) -> (f64, f64, f64) {
    let per = |d: std::time::Duration| d.as_secs_f64() * 1e6 / frames.len() as f64;
    let mut solver = Solver::new();
    let t = Instant::now();
    for q in frames {
        assert!(solver.solve(q).unwrap().converged);
    }
    let warm = per(t.elapsed());
    let t = Instant::now();
    for q in frames {
        solver.reset();
        assert!(solver.solve(q).unwrap().converged);
    }
    let cold = per(t.elapsed());
    let mut clar = f64::NAN;
    if with_clarabel {
        let t = Instant::now();
        for q in frames {
            assert!(clarabel_solve(q).is_some());
        }
        clar = per(t.elapsed());
    }
    (warm, cold, clar)
}

/// Newton iterations per frame over the sequence, warm-started and cold.
fn iterations(frames: &[Qp]) -> (f64, f64) {
    let mut solver = Solver::new();
    let warm: usize = frames.iter().map(|q| solver.solve(q).unwrap().iterations).sum();
    let cold: usize = frames
        .iter()
        .map(|q| {
            solver.reset();
            solver.solve(q).unwrap().iterations
        })
        .sum();
    (warm as f64 / frames.len() as f64, cold as f64 / frames.len() as f64)
}

/// The cost of a frame is a few m×m Newton solves: counted (deterministic, unlike time on a
/// shared machine), warm starts at most 2.5 on average, cold at most 8.
#[test]
fn a_frame_takes_a_few_newton_steps() {
    let frames = gait_frames(200);
    let (warm, cold) = iterations(&frames);
    println!("Newton iterations per frame: warm {warm:.2}, cold {cold:.2}");
    assert!(warm <= 2.5 && cold <= 8.0, "warm {warm}, cold {cold}");
}

#[test]
#[ignore = "benchmark: run in release with --ignored --nocapture"]
fn benchmark_against_clarabel() {
    let frames = gait_frames(1000);
    let (warm, cold, clar) = measure(&frames, true);
    println!("static optimization, 80 muscles + 6 reserves, {} frames:", frames.len());
    println!("  dedicated solver, warm-started: {warm:.2} µs/frame");
    println!("  dedicated solver, cold:         {cold:.2} µs/frame");
    println!("  clarabel (setup + solve):       {clar:.2} µs/frame");
    println!("  clarabel / warm = {:.0}x, clarabel / cold = {:.0}x", clar / warm, clar / cold);
}
