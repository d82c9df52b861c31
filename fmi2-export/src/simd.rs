//! Model code compiled a second time for processors with AVX, chosen at run time.
//!
//! A model's hot loop (the CPG's RK4 steps, the exo's internal steps) is a [`Kernel`]: with
//! [`with_avx`] it runs in a build with AVX enabled when the processor has AVX, else in the
//! build for every x86-64 processor (SSE2). AVX gives four doubles to a vector where SSE2
//! gives two, and three-operand instructions that save SSE2's register copies. The
//! operations are the same IEEE 754 double operations in the same order: only `avx` is
//! enabled, not `fma`, and Rust never contracts a multiply and an add, so both builds give
//! the same results bit for bit (the model crates' tests compare them). The model crates
//! keep `#![deny(unsafe_code)]`: the one `unsafe` call is here.
#![allow(unsafe_code)]

/// A computation [`with_avx`] runs. `run` must be `#[inline(always)]`, and so must what it
/// calls where the time goes, so that it is compiled into the AVX build.
pub trait Kernel {
    /// What the computation returns.
    type Output;
    /// The computation.
    fn run(self) -> Self::Output;
}

/// Set (to anything) in the environment, the SSE2 builds run whatever the processor: for
/// tools that do not decode every AVX instruction (valgrind 3.19), and to compare the builds.
pub const NO_AVX_VAR: &str = "EXO_COSIM_NO_AVX";

/// Whether kernels run their AVX build: the processor has AVX and `EXO_COSIM_NO_AVX` is not
/// set (both looked at once per process).
pub fn avx_in_use() -> bool {
    static AVX: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *AVX.get_or_init(|| {
        #[cfg(target_arch = "x86_64")]
        let has = std::arch::is_x86_feature_detected!("avx");
        #[cfg(not(target_arch = "x86_64"))]
        let has = false;
        has && std::env::var_os(NO_AVX_VAR).is_none()
    })
}

/// Runs `k` in its AVX build when [`avx_in_use`], else in the SSE2 build.
pub fn with_avx<K: Kernel>(k: K) -> K::Output {
    #[cfg(target_arch = "x86_64")]
    if avx_in_use() {
        // SAFETY: `run_avx` needs the AVX instructions and nothing else, and the processor
        // has them (`avx_in_use` detected them at run time).
        return unsafe { run_avx(k) };
    }
    k.run()
}

/// Runs `k` in its SSE2 build, whatever the processor (for tests that compare the builds).
pub fn without_avx<K: Kernel>(k: K) -> K::Output {
    k.run()
}

/// The AVX build of `k.run()`.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
fn run_avx<K: Kernel>(k: K) -> K::Output {
    k.run()
}
