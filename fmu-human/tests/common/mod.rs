//! Helpers shared by the FMU-level integration tests.

use fmi2_export::{Env, Instance, Status, Value};
use fmu_human::variables::spec;
use fmu_human::HumanModel;

/// An instance in initialization mode on the built-in model at its defaults (not the FMU's
/// default Rajagopal model), with these parameters set.
pub fn begin(params: &[(&str, Value)]) -> Instance<HumanModel> {
    let mut inst =
        Instance::<HumanModel>::instantiate("human", &spec().guid, Env::default(), None, false)
            .expect("instantiate");
    assert_eq!(inst.setup_experiment(0.0, None), Status::Ok);
    assert_eq!(inst.enter_initialization_mode(), Status::Ok);
    let builtin = ("model_file", Value::String(String::new()));
    for (name, v) in std::iter::once(&builtin).chain(params) {
        assert_eq!(inst.set(&[spec().vr(name)], vec![v.clone()]), Status::Ok, "{name}");
    }
    inst
}
