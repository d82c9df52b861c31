//! Helpers shared by the FMU-level integration tests.

use fmi2_export::{Env, Instance, Status, Value};
use fmu_human::variables::{spec, JOINTS};
use fmu_human::HumanModel;

#[allow(dead_code)]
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

/// A smooth test motion at time t: every joint swinging, legs half a period apart.
#[allow(dead_code)]
pub fn motion(t: f64) -> [[f64; 6]; 3] {
    let w = 1.4;
    let mut k = [[0.0; 6]; 3];
    for j in 0..6 {
        let ph = w * t + if j < 3 { 0.0 } else { std::f64::consts::PI } + 0.3 * (j % 3) as f64;
        let a = [0.3, 0.5, 0.15][j % 3];
        let c = [0.12, 0.45, 0.0][j % 3];
        k[0][j] = c + a * ph.cos();
        k[1][j] = -a * w * ph.sin();
        k[2][j] = -a * w * w * ph.cos();
    }
    k
}

#[allow(dead_code)]
pub fn set_motion(inst: &mut Instance<HumanModel>, t: f64) {
    let k = motion(t);
    for (i, what) in ["q", "qd", "qdd"].iter().enumerate() {
        set_each(inst, what, &k[i]);
    }
}

/// Steps n times of h along the test motion; returns tau_int and tau_cns after each step.
#[allow(dead_code)]
pub fn run(
    inst: &mut Instance<HumanModel>,
    t0: f64,
    n: usize,
    h: f64,
) -> Vec<(Vec<f64>, Vec<f64>)> {
    let mut out = Vec::new();
    for i in 0..n {
        let t = t0 + i as f64 * h;
        set_motion(inst, t);
        assert_eq!(inst.do_step(t, h, true), Status::Ok);
        set_motion(inst, t + h);
        out.push((reals(inst, &each("tau_int")), reals(inst, &each("tau_cns"))));
    }
    out
}

/// The bit patterns of `x`.
#[allow(dead_code)]
pub fn bits(x: &[f64]) -> Vec<u64> {
    x.iter().map(|v| v.to_bits()).collect()
}

#[allow(dead_code)]
/// The entry a cache read used or wrote.
pub fn entry_of(o: &fmu_human::model_cache::Outcome) -> std::path::PathBuf {
    use fmu_human::model_cache::Outcome;
    match o {
        Outcome::Stored { entry, .. } | Outcome::Hit(entry) => entry.clone(),
        other => panic!("no entry: {other:?}"),
    }
}

#[allow(dead_code)]
/// Damaged versions of a cache entry's bytes `good`, each named: cut in half, one bit of byte
/// `flip_at` flipped, garbage of the same length, empty, and `other`, another key's whole
/// entry under this one's name.
pub fn damaged(good: &[u8], flip_at: usize, other: Vec<u8>) -> [(&'static str, Vec<u8>); 5] {
    let mut flipped = good.to_vec();
    flipped[flip_at] ^= 4;
    [
        ("truncated", good[..good.len() / 2].to_vec()),
        ("a flipped bit", flipped),
        ("garbage", vec![0x5a; good.len()]),
        ("empty", Vec::new()),
        ("another key's entry", other),
    ]
}

#[allow(dead_code)]
/// The model file `path` through the model cache `settings`, named by its path.
pub fn load_model(
    path: &std::path::Path,
    kinematics: fmu_human::osim::Kinematics,
    settings: Option<(std::path::PathBuf, u64)>,
) -> (fmu_human::osim::OsimModel, fmu_human::model_cache::Outcome) {
    let name = path.display().to_string();
    fmu_human::model_cache::load_named(path, &name, kinematics, settings).unwrap()
}
