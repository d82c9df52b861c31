//! The CPG's RK4 steps compiled a second time for processors with AVX, chosen at run time.
//!
//! With AVX the laws' lanes go four to a vector where SSE2 (every x86-64 processor) takes two,
//! and its three-operand instructions save SSE2's register copies. The operations are the same
//! IEEE 754 double operations in the same order (only `avx` is enabled, not `fma`, and Rust
//! never contracts a multiply and an add), so the results are bit for bit those of the SSE2
//! build: `rk4`'s tests compare the two on every processor that has AVX.
#![allow(unsafe_code)]

use crate::rk4::Stepper;

/// [`Stepper::run_laws`], in its AVX build when the processor has AVX.
pub(crate) fn run_laws(s: &mut Stepper, n: u64, h: f64, rest: f64) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx") {
        // SAFETY: `run_laws_avx` needs the AVX instructions and nothing else, and the
        // processor has them (detected just above, at run time).
        return unsafe { run_laws_avx(s, n, h, rest) };
    }
    s.run_laws(n, h, rest)
}

/// The AVX build: [`Stepper::run_laws`] and everything it calls are `inline(always)`, so they
/// are compiled here with AVX enabled.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
fn run_laws_avx(s: &mut Stepper, n: u64, h: f64, rest: f64) {
    s.run_laws(n, h, rest)
}
