//! fmi2Reset of the fixture after a run with every kind of variable changed (Real, Integer,
//! Boolean and String parameters and inputs): every variable is back at its start value and
//! the next run equals a run of a fresh instance bit for bit.

use fmi2_export::testing::check_reset;
use fmi2_export::{Env, Value};
use fmu_fixture::Fixture;

#[test]
fn reset_restores_start_values_and_fresh_runs() {
    let params = [
        ("k", Value::Real(3.0)),
        ("x0", Value::Real(0.5)),
        ("u", Value::Real(0.75)),
        ("count_in", Value::Integer(4)),
        ("flag_in", Value::Boolean(true)),
        ("tag", Value::String("changed".into())),
    ];
    check_reset::<Fixture>(&Env::default(), &params, 0.125, 8).unwrap();
}
