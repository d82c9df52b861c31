//! fmi2Reset of the CPG after a run with other gains, frequency and interaction torques: every
//! variable is back at its start value and the next run equals a run of a fresh instance bit
//! for bit (`fmi2_export::testing::check_reset`).

use fmi2_export::testing::check_reset;
use fmi2_export::{Env, Value};
use fmu_cpg::Cpg;

#[test]
fn reset_restores_start_values_and_fresh_runs() {
    let params = [
        ("adaptation", Value::Boolean(false)),
        ("Omega0", Value::Real(2.0)),
        ("lambda_r_hip", Value::Real(0.01)),
        ("tau_int_r_hip", Value::Real(5.0)),
    ];
    check_reset::<Cpg>(&Env::default(), &params, 0.01, 50).unwrap();
    check_reset::<Cpg>(&Env::default(), &[("tau_int_l_knee", Value::Real(-8.0))], 0.01, 50)
        .unwrap();
}
