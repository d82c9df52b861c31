//! fmi2Reset of the exoskeleton after runs with other parameters and inputs (either engine,
//! a held reference, an actuator disturbance): every variable is back at its start value and
//! the next run equals a run of a fresh instance bit for bit (`fmi2_export::testing::check_reset`).

use fmi2_export::testing::check_reset;
use fmi2_export::{Env, Value};
use fmu_exo::ExoModel;

#[test]
fn reset_restores_start_values_and_fresh_runs() {
    let env = Env::default();
    let rapier = [
        ("q_ref_r_hip", Value::Real(0.3)),
        ("kp_r_hip", Value::Real(250.0)),
        ("gravity_compensation", Value::Boolean(true)),
        ("disturbance_torque", Value::Real(-35.0)),
    ];
    check_reset::<ExoModel>(&env, &rapier, 0.01, 20).unwrap();
    let planar = [("engine", Value::Integer(0)), ("q_ref_l_knee", Value::Real(0.5))];
    check_reset::<ExoModel>(&env, &planar, 0.01, 20).unwrap();
}
