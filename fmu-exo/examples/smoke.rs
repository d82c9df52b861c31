use fmi2_export::{Env, Instance, Model, Value};
use fmu_exo::ExoModel;
fn main() {
    let spec = ExoModel::spec();
    let mut inst: Instance<ExoModel> =
        Instance::instantiate("x", &spec.guid, Env::default(), None, false).unwrap();
    inst.setup_experiment(0.0, None);
    inst.enter_initialization_mode();
    let set = |inst: &mut Instance<ExoModel>, n: &str, v: Value| {
        let s = inst.set(&[spec.vr(n)], vec![v]);
        assert_eq!(s, fmi2_export::Status::Ok, "{n}");
    };
    set(&mut inst, "q0_r_hip", Value::Real(0.3));
    set(&mut inst, "control_mode", Value::Integer(0));
    for kv in std::env::var("EXO_SET").unwrap_or_default().split(',').filter(|s| !s.is_empty()) {
        let (k, v) = kv.split_once('=').unwrap();
        let val = match &spec.by_name(k).unwrap().start {
            Value::Real(_) => Value::Real(v.parse().unwrap()),
            Value::Integer(_) => Value::Integer(v.parse().unwrap()),
            Value::Boolean(_) => Value::Boolean(v == "true"),
            _ => panic!(),
        };
        set(&mut inst, k, val);
    }
    inst.exit_initialization_mode();
    let t0 = std::time::Instant::now();
    let h = 0.1;
    for k in 0..200 {
        let st = inst.do_step(k as f64 * h, h, true);
        assert_eq!(st, fmi2_export::Status::Ok);
        if k % 10 == 0 {
            let v = inst.values();
            let g = |n: &str| v.real(spec.vr(n));
            println!(
                "t={:.1} q={:.4} {:.4} {:.4} grf={:.2} pen={:.5} tau={:.3}",
                (k + 1) as f64 * h,
                g("q_r_hip"),
                g("q_r_knee"),
                g("q_r_ankle"),
                g("grf_r"),
                g("penetration"),
                g("tau_motor_r_hip")
            );
        }
    }
    let el = t0.elapsed().as_secs_f64();
    println!("wall {el:.3} s for 20 s, {:.2} us/step", el / 20000.0 * 1e6);
}
