//! Runs the CPG in process (through the export layer's `Instance`, the code path behind the C
//! API) on an input table and writes every output at full precision.
//!
//! ```text
//! cargo run --release -p fmu-cpg --example cpg_run -- \
//!     --input in.csv --output out.csv --step 0.1 --stop 10 [--param name=value ...]
//! ```
//!
//! `in.csv`: header `time,<input names>`, then one row per communication step: the inputs held
//! over the step that starts at `time` (row k at time start + k * step). `out.csv`: header
//! `time,<every output>`, one row after initialization and one after each step, numbers written
//! with Rust's shortest round-trip formatting, so parsing them gives the exact f64.
//! Communication points are start + k * step and step sizes their differences, as FMPy's
//! `simulate_fmu` computes them.

use std::fmt::Write as _;
use std::process::ExitCode;

use fmi2_export::{Causality, Env, Instance, Status, Value, VarDef, Vr};
use fmu_cpg::variables::spec;
use fmu_cpg::Cpg;

struct Args {
    input: String,
    output: String,
    step: f64,
    stop: f64,
    params: Vec<(String, String)>,
}

fn parse_args() -> Result<Args, String> {
    let mut it = std::env::args().skip(1);
    let (mut input, mut output, mut step, mut stop) = (None, None, None, None);
    let mut params = Vec::new();
    while let Some(a) = it.next() {
        let mut val = || it.next().ok_or_else(|| format!("{a} needs a value"));
        match a.as_str() {
            "--input" => input = Some(val()?),
            "--output" => output = Some(val()?),
            "--step" => step = Some(val()?.parse::<f64>().map_err(|e| format!("--step: {e}"))?),
            "--stop" => stop = Some(val()?.parse::<f64>().map_err(|e| format!("--stop: {e}"))?),
            "--param" => {
                let v = val()?;
                let (n, x) =
                    v.split_once('=').ok_or_else(|| format!("--param {v}: expected name=value"))?;
                params.push((n.to_string(), x.to_string()));
            }
            other => return Err(format!("unknown argument {other}")),
        }
    }
    let step = step.ok_or("--step is required")?;
    if !(step > 0.0 && step.is_finite()) {
        return Err(format!("--step {step} must be a positive number"));
    }
    Ok(Args {
        input: input.ok_or("--input is required")?,
        output: output.ok_or("--output is required")?,
        step,
        stop: stop.ok_or("--stop is required")?,
        params,
    })
}

fn status(what: &str, s: Status) -> Result<(), String> {
    if s == Status::Ok {
        Ok(())
    } else {
        Err(format!("{what} returned {s:?}"))
    }
}

/// The input table: the value references of its columns and its rows as (line number, values
/// with the time first).
struct Table {
    vrs: Vec<Vr>,
    rows: Vec<(usize, Vec<f64>)>,
}

fn read_table(path: &str) -> Result<Table, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{path}: {e}"))?;
    let mut lines = text.lines().enumerate().filter(|(_, l)| !l.trim().is_empty());
    let (_, header) = lines.next().ok_or_else(|| format!("{path}: empty file"))?;
    let cols: Vec<&str> = header.split(',').map(str::trim).collect();
    let vrs = input_columns(path, &cols)?;
    let mut rows = Vec::new();
    for (i, l) in lines {
        rows.push((i + 1, parse_row(path, &cols, i + 1, l)?));
    }
    Ok(Table { vrs, rows })
}

/// The value references of the header's input columns after `time`.
fn input_columns(path: &str, cols: &[&str]) -> Result<Vec<Vr>, String> {
    if cols.first() != Some(&"time") {
        return Err(format!("{path}:1: the first column must be time"));
    }
    let mut vrs = Vec::new();
    for c in &cols[1..] {
        let v = spec().by_name(c).ok_or_else(|| format!("{path}:1: no variable named {c}"))?;
        if v.causality != Causality::Input {
            return Err(format!("{path}:1: {c} is not an input"));
        }
        vrs.push(v.vr);
    }
    Ok(vrs)
}

/// One data row, with as many numbers as the header has columns.
fn parse_row(path: &str, cols: &[&str], line: usize, l: &str) -> Result<Vec<f64>, String> {
    let vals: Result<Vec<f64>, String> = l
        .split(',')
        .enumerate()
        .map(|(k, f)| {
            f.trim()
                .parse::<f64>()
                .map_err(|e| format!("{path}:{line}: column {}: {e}", cols.get(k).unwrap_or(&"?")))
        })
        .collect();
    let vals = vals?;
    if vals.len() != cols.len() {
        return Err(format!("{path}:{line}: {} fields, expected {}", vals.len(), cols.len()));
    }
    Ok(vals)
}

/// Row `k`'s inputs (the last row's past the end of the table; none for an empty table).
fn set_inputs(inst: &mut Instance<Cpg>, table: &Table, k: usize) -> Result<(), String> {
    let Some((_, vals)) = table.rows.get(k).or(table.rows.last()) else {
        return Ok(());
    };
    let vs = vals[1..].iter().map(|x| Value::Real(*x)).collect();
    status("set inputs", inst.set(&table.vrs, vs))
}

/// The `--param` values, parsed by the variable's type.
fn set_params(inst: &mut Instance<Cpg>, params: &[(String, String)]) -> Result<(), String> {
    for (n, x) in params {
        let v = spec().by_name(n).ok_or_else(|| format!("--param: no variable named {n}"))?;
        let value = match v.start {
            Value::Real(_) => Value::Real(x.parse().map_err(|e| format!("--param {n}: {e}"))?),
            Value::Integer(_) => {
                Value::Integer(x.parse().map_err(|e| format!("--param {n}: {e}"))?)
            }
            Value::Boolean(_) => Value::Boolean(matches!(x.as_str(), "true" | "1")),
            Value::String(_) => Value::String(x.clone()),
        };
        status(&format!("set {n}"), inst.set(&[v.vr], vec![value]))?;
    }
    Ok(())
}

/// An instance initialized at `start` with the parameters and the first row's inputs.
fn initialize(args: &Args, table: &Table, start: f64) -> Result<Instance<Cpg>, String> {
    let mut inst = Instance::<Cpg>::instantiate("cpg", &spec().guid, Env::default(), None, false)?;
    status("setup_experiment", inst.setup_experiment(start, Some(args.stop)))?;
    status("enter_initialization_mode", inst.enter_initialization_mode())?;
    set_params(&mut inst, &args.params)?;
    set_inputs(&mut inst, table, 0)?;
    status("exit_initialization_mode", inst.exit_initialization_mode())?;
    Ok(inst)
}

/// The CSV header: time and every output.
fn csv_header(outs: &[&VarDef]) -> String {
    let mut csv = String::from("time");
    for v in outs {
        let _ = write!(csv, ",{}", v.name);
    }
    csv.push('\n');
    csv
}

/// One CSV row: the time and every output at full precision.
fn record(csv: &mut String, outs: &[&VarDef], inst: &Instance<Cpg>, t: f64) {
    let _ = write!(csv, "{t:?}");
    for v in outs {
        let _ = write!(csv, ",{:?}", inst.values().real(v.vr));
    }
    csv.push('\n');
}

fn run(args: Args) -> Result<(), String> {
    let table = read_table(&args.input)?;
    let start = 0.0;
    let mut inst = initialize(&args, &table, start)?;
    let outs: Vec<_> =
        spec().variables.iter().filter(|v| v.causality == Causality::Output).collect();
    let mut csv = csv_header(&outs);
    record(&mut csv, &outs, &inst, start);
    let mut k = 0usize;
    let mut t = start;
    while t < args.stop && (args.stop - t).abs() > 1e-9 * args.step {
        if let Some((line, vals)) = table.rows.get(k) {
            if (vals[0] - t).abs() > 1e-9 * args.step.max(t.abs()) {
                return Err(format!(
                    "{}:{line}: row {k} is at time {}, expected the communication point {t}",
                    args.input, vals[0]
                ));
            }
        }
        set_inputs(&mut inst, &table, k)?;
        let next = start + (k + 1) as f64 * args.step;
        status(&format!("do_step at {t}"), inst.do_step(t, next - t, true))?;
        k += 1;
        t = next;
        record(&mut csv, &outs, &inst, t);
    }
    std::fs::write(&args.output, csv).map_err(|e| format!("{}: {e}", args.output))
}

fn main() -> ExitCode {
    match parse_args().and_then(run) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("cpg_run: {e}");
            ExitCode::FAILURE
        }
    }
}
