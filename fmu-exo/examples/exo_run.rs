//! Runs the exo model in-process from an input CSV and writes every output with full
//! precision, for comparison with runs of the packaged FMU (FMPy, masters).
//!
//! Usage: exo_run INPUT.csv OUTPUT.csv [name=value ...]
//!
//! INPUT.csv: a header `time,<input names>`, then one row per communication point. The step
//! from row k to row k+1 uses row k's inputs and the step size t[k+1] − t[k]; columns not
//! given keep their start values. name=value pairs set parameters before initialization.
//! OUTPUT.csv: `time,<every output>`, one row after initialization and one after each step;
//! Reals in shortest round-trip form, Booleans as 0/1.

use std::fmt::Write as _;
use std::process::ExitCode;

use fmi2_export::{Causality, Env, Instance, Model, Status, Value};
use fmu_exo::ExoModel;

fn run(args: &[String]) -> Result<(), String> {
    let [input, output, params @ ..] = args else {
        return Err("usage: exo_run INPUT.csv OUTPUT.csv [name=value ...]".into());
    };
    let spec = ExoModel::spec();
    let text = std::fs::read_to_string(input).map_err(|e| format!("{input}: {e}"))?;
    let mut lines = text.lines().enumerate().filter(|(_, l)| !l.trim().is_empty());
    let (_, header) = lines.next().ok_or_else(|| format!("{input}: empty file"))?;
    let cols: Vec<&str> = header.split(',').map(str::trim).collect();
    if cols.first() != Some(&"time") {
        return Err(format!("{input}:1: the first column must be `time`"));
    }
    let mut vrs = Vec::new();
    for c in &cols[1..] {
        let v = spec.by_name(c).ok_or_else(|| format!("{input}:1: no variable named {c}"))?;
        if v.causality != Causality::Input {
            return Err(format!("{input}:1: {c} is not an input"));
        }
        vrs.push(v.vr);
    }
    let mut rows: Vec<(f64, Vec<f64>)> = Vec::new();
    for (n, l) in lines {
        let cells: Result<Vec<f64>, _> = l.split(',').map(|c| c.trim().parse::<f64>()).collect();
        let cells = cells.map_err(|e| format!("{input}:{}: {e}", n + 1))?;
        if cells.len() != cols.len() {
            return Err(format!(
                "{input}:{}: {} values, header has {}",
                n + 1,
                cells.len(),
                cols.len()
            ));
        }
        if let Some((t_prev, _)) = rows.last() {
            if cells[0].partial_cmp(t_prev) != Some(std::cmp::Ordering::Greater) {
                return Err(format!("{input}:{}: time {} does not increase", n + 1, cells[0]));
            }
        }
        rows.push((cells[0], cells[1..].to_vec()));
    }
    if rows.is_empty() {
        return Err(format!("{input}: no rows"));
    }

    let msgs = std::sync::Arc::new(std::sync::Mutex::new(Vec::<String>::new()));
    let m2 = msgs.clone();
    let logger: fmi2_export::instance::Logger =
        Box::new(move |_s, _c, m| m2.lock().unwrap().push(m.to_string()));
    let fail = |what: &str| format!("{what} failed: {}", msgs.lock().unwrap().join("; "));
    let mut inst =
        Instance::<ExoModel>::instantiate("exo", &spec.guid, Env::default(), Some(logger), false)?;
    let (t0, t_end) = (rows[0].0, rows[rows.len() - 1].0);
    if inst.setup_experiment(t0, Some(t_end)) != Status::Ok {
        return Err(fail("setup_experiment"));
    }
    if inst.enter_initialization_mode() != Status::Ok {
        return Err(fail("enter_initialization_mode"));
    }
    for p in params {
        let (name, val) =
            p.split_once('=').ok_or_else(|| format!("parameter `{p}`: expected name=value"))?;
        let def = spec.by_name(name).ok_or_else(|| format!("no variable named {name}"))?;
        let bad = |e: String| format!("{name} = {val}: {e}");
        let v = match def.start {
            Value::Real(_) => {
                Value::Real(val.parse().map_err(|e: std::num::ParseFloatError| bad(e.to_string()))?)
            }
            Value::Integer(_) => Value::Integer(
                val.parse().map_err(|e: std::num::ParseIntError| bad(e.to_string()))?,
            ),
            Value::Boolean(_) => Value::Boolean(match val {
                "1" | "true" => true,
                "0" | "false" => false,
                _ => return Err(bad("expected true/false/1/0".into())),
            }),
            Value::String(_) => Value::String(val.to_string()),
        };
        if inst.set(&[def.vr], vec![v]) != Status::Ok {
            return Err(fail(&format!("setting {name}")));
        }
    }
    let set_inputs = |inst: &mut Instance<ExoModel>, row: &[f64]| {
        let vals = row.iter().map(|x| Value::Real(*x)).collect();
        inst.set(&vrs, vals)
    };
    if set_inputs(&mut inst, &rows[0].1) != Status::Ok {
        return Err(fail("setting the initial inputs"));
    }
    if inst.exit_initialization_mode() != Status::Ok {
        return Err(fail("exit_initialization_mode"));
    }

    let outs: Vec<_> = spec.variables.iter().filter(|v| v.causality == Causality::Output).collect();
    let mut csv = String::from("time");
    for o in &outs {
        csv.push(',');
        csv.push_str(&o.name);
    }
    csv.push('\n');
    let record = |csv: &mut String, t: f64, inst: &Instance<ExoModel>| {
        let _ = write!(csv, "{t:?}");
        for o in &outs {
            match inst.values().get(o.vr) {
                Some(Value::Real(x)) => {
                    let _ = write!(csv, ",{x:?}");
                }
                Some(Value::Boolean(b)) => {
                    let _ = write!(csv, ",{}", *b as i32);
                }
                Some(Value::Integer(i)) => {
                    let _ = write!(csv, ",{i}");
                }
                _ => csv.push(','),
            }
        }
        csv.push('\n');
    };
    record(&mut csv, t0, &inst);
    for k in 0..rows.len() - 1 {
        let (t, ref u) = rows[k];
        let h = rows[k + 1].0 - t;
        if set_inputs(&mut inst, u) != Status::Ok {
            return Err(fail(&format!("setting the inputs at t = {t}")));
        }
        if inst.do_step(t, h, true) != Status::Ok {
            return Err(fail(&format!("doStep at t = {t}")));
        }
        record(&mut csv, rows[k + 1].0, &inst);
    }
    std::fs::write(output, csv).map_err(|e| format!("{output}: {e}"))?;
    Ok(())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("exo_run: {e}");
            ExitCode::FAILURE
        }
    }
}
