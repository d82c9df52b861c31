//! `testing::check_reset`, the check the model crates run on their own models: it passes for a
//! model whose state is all in the model and its values, and fails for one that keeps state
//! outside (a process-wide step counter), which fmi2Reset cannot restore.

use std::sync::atomic::{AtomicI32, Ordering};
use std::sync::LazyLock;

use fmi2_export::testing::check_reset;
use fmi2_export::{Env, Log, Model, ModelResult, ModelSpec, SpecBuilder, Value, Values};
use serde::{Deserialize, Serialize};

mod common;

/// `gain` (parameter) times the integral of `u` (input, start 1) in `x`; the steps in `n`.
fn spec(name: &str) -> ModelSpec {
    let mut b = SpecBuilder::new(common::info(name));
    b.parameter("gain", Value::Real(2.0), "Gain").unit("1");
    b.input("u", Value::Real(1.0), "Input").unit("1");
    b.output("x", Value::Real(0.0), "gain · ∫u").unit("1");
    b.output("n", Value::Integer(0), "Steps counted");
    b.build()
}

static SPEC: LazyLock<ModelSpec> = LazyLock::new(|| spec("resettable"));
static OUTSIDE_SPEC: LazyLock<ModelSpec> = LazyLock::new(|| spec("outside"));
static STEPS: AtomicI32 = AtomicI32::new(0);

/// Counts its steps in its state (`outside` false) or in the process-wide `STEPS`.
#[derive(Serialize, Deserialize)]
struct Counter<const OUTSIDE: bool> {
    integral: f64,
    steps: i32,
}

impl<const OUTSIDE: bool> Model for Counter<OUTSIDE> {
    fn spec() -> &'static ModelSpec {
        if OUTSIDE {
            &OUTSIDE_SPEC
        } else {
            &SPEC
        }
    }
    fn new(_env: &Env) -> ModelResult<Self> {
        Ok(Counter { integral: 0.0, steps: 0 })
    }
    fn initialize(&mut self, _: &mut Values, _: &Env, _: &mut dyn Log) -> ModelResult {
        Ok(())
    }
    fn do_step(&mut self, v: &mut Values, _t: f64, h: f64, _: &mut dyn Log) -> ModelResult {
        self.integral += v.real(1) * h;
        self.steps += 1;
        v.set_real(2, v.real(0) * self.integral);
        v.set_integer(
            3,
            if OUTSIDE { STEPS.fetch_add(1, Ordering::Relaxed) + 1 } else { self.steps },
        );
        Ok(())
    }
}

#[test]
fn check_reset_passes_for_state_in_the_model_and_fails_for_state_outside() {
    let env = Env::default();
    let params = [("gain", Value::Real(-3.5)), ("u", Value::Real(0.25))];
    check_reset::<Counter<false>>(&env, &params, 0.1, 5).unwrap();
    let e = check_reset::<Counter<true>>(&env, &params, 0.1, 5).unwrap_err();
    assert_eq!(e, "outside: 1 steps into the run after fmi2Reset, n is Some(Integer(11)), not Integer(1) (fresh)");
    // A parameter that does not exist is named.
    let e = check_reset::<Counter<false>>(&env, &[("gian", Value::Real(1.0))], 0.1, 1).unwrap_err();
    assert_eq!(e, "no variable gian");
}
