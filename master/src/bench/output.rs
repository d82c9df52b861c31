//! What `cosim-master bench` writes: `scores.csv` and `scores.parquet` (the sweep's writer),
//! the EUROBENCH-format files of each run, and `report.md`.

use super::indicators::{self, Motion, Scores};
use super::runner::{Outcome, Plan, Run};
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

/// Semicolon-separated columns with a header, one row per sample.
fn write_table(path: &Path, header: &[String], cols: &[&[f64]], time: &[f64]) -> Result<(), Error> {
    let mut o = format!("time;{}\n", header.join(";"));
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
    write_indicator_yamls(&d, s)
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

/// `report.md`: per controller the mean of the headline indicators over its successful runs
/// and the failed-run count (the leaderboard, sorted by gait_rmse), then one table per
/// scenario.
pub fn report_md(suite: &Suite, plan: &Plan, outcomes: &[Outcome]) -> String {
    let names = indicators::names();
    let idx = |n: &str| names.iter().position(|x| x == n).unwrap_or(0);
    let mut o = format!("# Benchmark `{}`\n\n", suite.name);
    let _ = writeln!(o, "{} runs ({} controllers × {} scenarios × seeds), {} failed. Indicators: `docs/benchmark.md`.\n",
        outcomes.len(), suite.controllers.len(), suite.scenarios.len(), outcomes.iter().filter(|o| o.error.is_some()).count());
    let head: Vec<String> = HEADLINE
        .iter()
        .map(|(n, u, _)| if u.is_empty() { n.to_string() } else { format!("{n} ({u})") })
        .collect();
    let row = |sel: &dyn Fn(&Run) -> bool| -> (String, usize, usize) {
        let mine: Vec<&Outcome> =
            plan.runs.iter().zip(outcomes).filter(|(r, _)| sel(r)).map(|(_, o)| o).collect();
        let ok: Vec<&&Outcome> = mine.iter().filter(|o| o.error.is_none()).collect();
        let cells: Vec<String> = HEADLINE
            .iter()
            .map(|(n, _, _)| {
                let v: Vec<f64> = ok.iter().filter_map(|o| o.scores.values[idx(n)]).collect();
                if v.is_empty() {
                    "–".into()
                } else {
                    format!("{:.3}", v.iter().sum::<f64>() / v.len() as f64)
                }
            })
            .collect();
        (cells.join(" | "), mine.len() - ok.len(), mine.len())
    };
    let _ = writeln!(o, "## Leaderboard (means over every scenario and seed)\n\n| controller | failed | {} |\n|---|---|{}", head.join(" | "), "---|".repeat(HEADLINE.len()));
    let mut board: Vec<(f64, String)> = (0..suite.controllers.len())
        .map(|ci| {
            let (cells, failed, n) = row(&|r| r.controller == ci);
            let key =
                cells.split(" | ").next().and_then(|c| c.parse().ok()).unwrap_or(f64::INFINITY);
            (
                key + failed as f64 * 1e6,
                format!("| {} | {failed}/{n} | {cells} |", suite.controllers[ci].name),
            )
        })
        .collect();
    board.sort_by(|a, b| a.0.total_cmp(&b.0));
    board.iter().for_each(|(_, l)| {
        let _ = writeln!(o, "{l}");
    });
    for (si, s) in suite.scenarios.iter().enumerate() {
        let _ = writeln!(
            o,
            "\n## {}\n\n{}\n\n| controller | failed | {} |\n|---|---|{}",
            s.name,
            s.description,
            head.join(" | "),
            "---|".repeat(HEADLINE.len())
        );
        for (ci, c) in suite.controllers.iter().enumerate() {
            let (cells, failed, n) = row(&|r| r.controller == ci && r.scenario == si);
            let _ = writeln!(o, "| {} | {failed}/{n} | {cells} |", c.name);
        }
    }
    let failed: Vec<String> = plan
        .runs
        .iter()
        .zip(outcomes)
        .filter_map(|(r, o)| {
            o.error.as_ref().map(|e| {
                format!(
                    "- {} × {} seed {}: {}",
                    suite.controllers[r.controller].name,
                    suite.scenarios[r.scenario].name,
                    r.seed,
                    e.lines().next().unwrap_or("")
                )
            })
        })
        .collect();
    if !failed.is_empty() {
        let _ = writeln!(o, "\n## Failed runs\n\n{}", failed.join("\n"));
    }
    o
}
