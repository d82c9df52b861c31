//! What `cosim-master bench` writes: `scores.csv` and `scores.parquet` (the sweep's writer),
//! the EUROBENCH-format files of each run, and `report.md`.

use super::indicators::{self, Motion, Scores};
use super::runner::{Outcome, Plan, Run};
use super::signal;
use super::suite::Suite;
use crate::api::Columns;
use crate::error::Error;
use crate::sweep::output::{Cells, Results};
use exo_conventions::JOINTS;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The scores table: controller, scenario, seed, status, error, end_time, one column per
/// indicator (missing where it does not apply, and for a failed run).
pub fn table(suite: &Suite, plan: &Plan, outcomes: &[Outcome]) -> Results {
    let runs = plan.runs.iter();
    let text = |f: &dyn Fn(&Run) -> String| Cells::Text(runs.clone().map(|r| Some(f(r))).collect());
    let mut names: Vec<String> =
        ["controller", "scenario", "seed", "status", "error", "end_time"].map(String::from).into();
    let mut columns = vec![
        text(&|r| suite.controllers[r.controller].name.clone()),
        text(&|r| suite.scenarios[r.scenario].name.clone()),
        Cells::Int(runs.clone().map(|r| Some(r.seed as i64)).collect()),
        Cells::Text(outcomes.iter().map(|o| Some(status(o).into())).collect()),
        Cells::Text(outcomes.iter().map(|o| o.error.clone()).collect()),
        Cells::Real(outcomes.iter().map(|o| Some(o.end_time)).collect()),
    ];
    for (k, n) in indicators::names().into_iter().enumerate() {
        names.push(n);
        columns.push(Cells::Real(outcomes.iter().map(|o| o.scores.values[k]).collect()));
    }
    Results { names, columns }
}

/// The run's status in the results: "failed" when it has an error, else "ok".
pub fn status(o: &Outcome) -> &'static str {
    if o.error.is_some() {
        "failed"
    } else {
        "ok"
    }
}

/// The directory of a run's EUROBENCH files: `DIR/eurobench/<controller>/<scenario>_seed<N>`.
pub fn run_dir(dir: &Path, suite: &Suite, r: &Run) -> PathBuf {
    let (c, s) = (&suite.controllers[r.controller].name, &suite.scenarios[r.scenario].name);
    dir.join("eurobench").join(c).join(format!("{s}_seed{}", r.seed))
}

/// EUROBENCH file-name stem: `subject_<controller>_cond_<scenario>_run_<seed>`.
fn stem(suite: &Suite, r: &Run) -> String {
    let (c, s) = (&suite.controllers[r.controller].name, &suite.scenarios[r.scenario].name);
    format!("subject_{c}_cond_{s}_run_{}", r.seed)
}

/// Semicolon-separated columns with a header, one row per sample of `time`: a column
/// `time` (s) first.
fn write_table(path: &Path, header: &[String], cols: &[&[f64]], time: &[f64]) -> Result<(), Error> {
    write_columns(path, "time", header, cols, time)
}

fn write_columns(
    path: &Path,
    first: &str,
    header: &[String],
    cols: &[&[f64]],
    x: &[f64],
) -> Result<(), Error> {
    let (time, mut o) = (x, format!("{first};{}\n", header.join(";")));
    for (i, t) in time.iter().enumerate() {
        let _ = write!(o, "{t:?}");
        for c in cols {
            let _ = write!(o, ";{:?}", c[i]);
        }
        o.push('\n');
    }
    std::fs::write(path, o).map_err(|e| Error::io(path, e))
}

/// The run's `jointAngles` (degrees), `jointTorques` (the human's net joint torques,
/// τ_int + τ_CNS, N·m) and `grf` (vertical ground reaction force per foot, N) CSV files, and
/// one YAML file per indicator (`type: 'scalar'`; per-joint indicators also as one
/// `type: 'vector'` file with the joints as labels).
pub fn write_eurobench(
    dir: &Path,
    suite: &Suite,
    r: &Run,
    cols: &Columns,
    m: &Motion,
    s: &Scores,
) -> Result<(), Error> {
    let d = run_dir(dir, suite, r);
    std::fs::create_dir_all(&d).map_err(|e| Error::io(&d, e))?;
    let stem = stem(suite, r);
    let joints: Vec<String> = JOINTS.iter().map(|j| j.to_string()).collect();
    let deg: Vec<Vec<f64>> =
        m.q.iter().map(|q| q.iter().map(|v| v.to_degrees()).collect()).collect();
    let net: Vec<Vec<f64>> = (0..6)
        .map(|j| m.tau_int[j].iter().zip(&m.tau_cns[j]).map(|(a, b)| a + b).collect())
        .collect();
    let refs = |v| indicators::tails(v, 0);
    write_table(&d.join(format!("{stem}_jointAngles.csv")), &joints, &refs(&deg), &m.time)?;
    write_table(&d.join(format!("{stem}_jointTorques.csv")), &joints, &refs(&net), &m.time)?;
    let e = &suite.components.exo;
    let grf: Vec<Vec<f64>> = ["grf_r", "grf_l"]
        .iter()
        .map(|g| {
            cols.get(&format!("{e}.{g}"))
                .and_then(|c| c.as_f64())
                .unwrap_or_else(|| vec![f64::NAN; m.time.len()])
        })
        .collect();
    write_table(
        &d.join(format!("{stem}_grf.csv")),
        &["right_fy".into(), "left_fy".into()],
        &refs(&grf),
        &m.time,
    )?;
    write_cycles(&d.join("gait_cycle.csv"), &indicators::cycles(m, suite.settings.settle))?;
    write_indicator_yamls(&d, s)
}

/// `gait_cycle.csv` beside the EUROBENCH files: per bin of the cycle (percent), each joint's
/// mean cycle and the intended one aligned onto it, in degrees (the report's figures).
fn write_cycles(path: &Path, c: &indicators::Cycles) -> Result<(), Error> {
    let mut header: Vec<String> = JOINTS.iter().map(|j| format!("q_{j}")).collect();
    header.extend(JOINTS.iter().map(|j| format!("intended_{j}")));
    let deg = |v: &Vec<f64>| v.iter().map(|x| x.to_degrees()).collect::<Vec<f64>>();
    let curves: Vec<Vec<f64>> = c.measured.iter().chain(&c.reference).map(deg).collect();
    let bins: Vec<f64> =
        (0..signal::CYCLE_BINS).map(|b| 100.0 * b as f64 / signal::CYCLE_BINS as f64).collect();
    write_columns(path, "percent", &header, &indicators::tails(&curves, 0), &bins)
}

fn yaml_number(x: f64) -> String {
    format!("{x:?}")
}

fn write_indicator_yamls(d: &Path, s: &Scores) -> Result<(), Error> {
    let names = indicators::names();
    let write = |name: &str, text: String| {
        let p = d.join(format!("{name}.yaml"));
        std::fs::write(&p, text).map_err(|e| Error::io(&p, e))
    };
    for (n, v) in names.iter().zip(&s.values) {
        if let Some(v) = v {
            write(n, format!("type: 'scalar'\nvalue: {}\n", yaml_number(*v)))?;
        }
    }
    for base in ["rms_tau_int", "peak_tau_int"] {
        let values: Option<Vec<String>> =
            JOINTS.iter().map(|j| s.get(&format!("{base}_{j}")).map(yaml_number)).collect();
        if let Some(v) = values {
            let labels: Vec<String> = JOINTS.iter().map(|j| format!("'{j}'")).collect();
            write(
                &format!("{base}_per_joint"),
                format!(
                    "type: 'vector'\nlabel: [{}]\nvalue: [{}]\n",
                    labels.join(", "),
                    v.join(", ")
                ),
            )?;
        }
    }
    Ok(())
}

/// The indicators of the report's table, with their units and whether lower is better.
pub const HEADLINE: [(&str, &str, bool); 9] = [
    ("gait_rmse", "rad", true),
    ("gait_corr", "", false),
    ("cadence_error", "", true),
    ("rms_tau_int", "N·m", true),
    ("peak_tau_int", "N·m", true),
    ("rms_tau_cns", "N·m", true),
    ("rms_tau_motor", "N·m", true),
    ("positive_work", "J", true),
    ("time_near_joint_limit", "s", true),
];

/// The header and separator of a headline table.
fn table_head() -> String {
    let head: Vec<String> = HEADLINE
        .iter()
        .map(|(n, u, _)| if u.is_empty() { n.to_string() } else { format!("{n} ({u})") })
        .collect();
    format!(
        "| controller | failed | {} |\n|---|---|{}\n",
        head.join(" | "),
        "---|".repeat(HEADLINE.len())
    )
}

/// The headline cells of a group of runs: the mean of each indicator over its successful
/// runs; the failed count and the runs.
fn cells(runs: &[&Outcome]) -> (Vec<Option<f64>>, usize, usize) {
    let names = indicators::names();
    let ok: Vec<&&Outcome> = runs.iter().filter(|o| o.error.is_none()).collect();
    let mean = |n: &str| {
        let k = names.iter().position(|x| x == n)?;
        let v: Vec<f64> = ok.iter().filter_map(|o| o.scores.values[k]).collect();
        (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64)
    };
    (HEADLINE.iter().map(|(n, _, _)| mean(n)).collect(), runs.len() - ok.len(), runs.len())
}

fn row(name: &str, (values, failed, n): &(Vec<Option<f64>>, usize, usize)) -> String {
    let v: Vec<String> =
        values.iter().map(|v| v.map_or("–".into(), |x| format!("{x:.3}"))).collect();
    format!("| {name} | {failed}/{n} | {} |\n", v.join(" | "))
}

/// The outcomes of the runs `sel` picks.
fn picked<'a>(
    plan: &Plan,
    outcomes: &'a [Outcome],
    sel: &dyn Fn(&Run) -> bool,
) -> Vec<&'a Outcome> {
    plan.runs.iter().zip(outcomes).filter(|(r, _)| sel(r)).map(|(_, o)| o).collect()
}

/// The leaderboard: one row per controller, fewest failures first, then by gait_rmse.
pub fn leaderboard(suite: &Suite, plan: &Plan, outcomes: &[Outcome]) -> String {
    let mut rows: Vec<(usize, f64, String)> = (0..suite.controllers.len())
        .map(|ci| {
            let c = cells(&picked(plan, outcomes, &|r| r.controller == ci));
            (c.1, c.0[0].unwrap_or(f64::INFINITY), row(&suite.controllers[ci].name, &c))
        })
        .collect();
    rows.sort_by(|a, b| a.0.cmp(&b.0).then(a.1.total_cmp(&b.1)));
    table_head() + &rows.into_iter().map(|r| r.2).collect::<String>()
}

/// `report.md`: the leaderboard (means over each controller's successful runs, failures
/// counted), a table per scenario, the failed runs and why.
pub fn report_md(suite: &Suite, plan: &Plan, outcomes: &[Outcome]) -> String {
    let failed = outcomes.iter().filter(|o| o.error.is_some()).count();
    let mut o = format!(
        "# Benchmark `{}`\n\n{} runs ({} controllers × {} scenarios × seeds), {failed} failed. \
         Indicators: `docs/benchmark.md`.\n\n## Leaderboard (means over every scenario and \
         seed)\n\n{}",
        suite.name,
        outcomes.len(),
        suite.controllers.len(),
        suite.scenarios.len(),
        leaderboard(suite, plan, outcomes)
    );
    for (si, s) in suite.scenarios.iter().enumerate() {
        let _ = write!(o, "\n## {}\n\n{}\n\n{}", s.name, s.description, table_head());
        for (ci, c) in suite.controllers.iter().enumerate() {
            let sel = |r: &Run| r.controller == ci && r.scenario == si;
            o += &row(&c.name, &cells(&picked(plan, outcomes, &sel)));
        }
    }
    let why = plan.runs.iter().zip(outcomes).filter_map(|(r, out)| {
        let (c, s) = (&suite.controllers[r.controller].name, &suite.scenarios[r.scenario].name);
        let first = |e: &String| e.lines().next().unwrap_or("").to_string();
        out.error.as_ref().map(|e| format!("- {c} × {s} seed {}: {}\n", r.seed, first(e)))
    });
    let why: String = why.collect();
    if !why.is_empty() {
        let _ = write!(o, "\n## Failed runs\n\n{why}");
    }
    o
}
