//! Helpers shared by the FMU-level integration tests.

use fmi2_export::{Env, Instance, Status, Value};
use fmu_human::variables::{spec, JOINTS};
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

/// The Real variables `names`.
#[allow(dead_code)]
pub fn reals(inst: &mut Instance<HumanModel>, names: &[String]) -> Vec<f64> {
    let vrs: Vec<u32> = names.iter().map(|n| spec().vr(n)).collect();
    let mut out = vec![0.0; vrs.len()];
    let st = inst.get(&vrs, &mut out, "Real", |v| match v {
        Value::Real(x) => Some(*x),
        _ => None,
    });
    assert_eq!(st, Status::Ok);
    out
}

/// `prefix_<j>` for every joint j.
#[allow(dead_code)]
pub fn each(prefix: &str) -> Vec<String> {
    JOINTS.iter().map(|j| format!("{prefix}_{j}")).collect()
}

/// Sets `prefix_<j>` of every joint j to `x[j]`.
#[allow(dead_code)]
pub fn set_each(inst: &mut Instance<HumanModel>, prefix: &str, x: &[f64]) {
    let vrs: Vec<u32> = each(prefix).iter().map(|n| spec().vr(n)).collect();
    assert_eq!(inst.set(&vrs, x.iter().map(|v| Value::Real(*v)).collect()), Status::Ok);
}
