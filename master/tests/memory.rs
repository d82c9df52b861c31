//! 100 runs of a scenario in one process through the library API (load, instantiate, run,
//! free, unpacked directories removed), every tenth one failing inside the FMU: the memory the
//! master holds does not grow from run to run. A counting global allocator measures the bytes
//! allocated and not yet freed; this file holds one test so that nothing else allocates
//! meanwhile.

mod common;
use common::*;
use cosim_master::execution::{self, RunOptions};
use cosim_master::observer::{MemoryObserver, Observer};
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicI64, Ordering};
use std::time::{Duration, Instant};

struct Counting;

static LIVE: AtomicI64 = AtomicI64::new(0);

// SAFETY: every call is forwarded unchanged to the system allocator, which upholds
// GlobalAlloc's contract; the counter is only an atomic add on the side.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        LIVE.fetch_add(layout.size() as i64, Ordering::Relaxed);
        // SAFETY: same layout as given to us, which the caller guarantees is valid.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        LIVE.fetch_sub(layout.size() as i64, Ordering::Relaxed);
        // SAFETY: `ptr` came from `alloc`/`realloc` above with this layout.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        LIVE.fetch_add(new_size as i64 - layout.size() as i64, Ordering::Relaxed);
        // SAFETY: forwarded with the caller's guarantees on `ptr`, `layout` and `new_size`.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static ALLOC: Counting = Counting;

#[test]
fn a_hundred_runs_in_one_process_hold_no_more_memory_than_ten() {
    let dir = tempfile::tempdir().unwrap();
    let ssp = write_scenario(dir.path(), &loop_scenario());
    cosim_master::fmu::QUIET.store(true, Ordering::Relaxed);
    let ok = RunOptions::default();
    let failing = RunOptions { params: vec!["b.fail_at=0.55".into()], ..ok.clone() };
    let t0 = Instant::now();
    let mut live_at_10 = 0;
    for i in 1..=100 {
        let mut obs = MemoryObserver::default();
        let mut observers: [&mut dyn Observer; 1] = [&mut obs];
        let opts = if i % 10 == 0 { &failing } else { &ok };
        let r = execution::run(&ssp, opts, &mut observers);
        assert_eq!(r.is_err(), i % 10 == 0, "run {i}: {r:?}");
        assert!(obs.finished && obs.rows.len() >= 6, "run {i} recorded {} rows", obs.rows.len());
        drop(obs);
        if i == 10 {
            live_at_10 = LIVE.load(Ordering::Relaxed);
        }
        assert!(t0.elapsed() < Duration::from_secs(120), "100 runs take over 2 minutes");
    }
    let growth = LIVE.load(Ordering::Relaxed) - live_at_10;
    eprintln!(
        "live heap: {live_at_10} bytes after run 10, growth to run 100: {growth} bytes; {:.1} s",
        t0.elapsed().as_secs_f64()
    );
    // Under 64 bytes a run: one leaked String or Vec per run would exceed it.
    assert!(growth < 90 * 64, "live heap grew by {growth} bytes from run 10 to run 100");
    assert_eq!(temp_dirs_of_this_process(), 0, "every unpacked directory removed");
}
