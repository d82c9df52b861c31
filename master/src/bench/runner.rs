//! Runs a suite: every controller × scenario × seed on the sweep engine's threads
//! ([`crate::sweep::on_threads`]), one [`Session`] per scenario file (and per controller FMU
//! and scenario), scored by [`super::indicators`]. The scores are the same for any number of
//! workers: each run starts from reset or fresh instances, which give the same values.

use super::indicators::{self, Joints, Motion, Scores};
use super::suite::{Components, Suite};
use crate::api::{Column, Columns, Session};
use crate::error::Error;
use crate::execution::RunOptions;
use exo_conventions::JOINTS;
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// The human's strap links, in the order of its `cuff_f*_<link>` outputs.
const STRAPS: [&str; 6] = ["thigh_r", "shank_r", "foot_r", "thigh_l", "shank_l", "foot_l"];

/// The person's cadence when the human is passive: the CPG's nominal 0.2 Hz stride
/// (fmu-cpg's `Omega0`), the cadence of the normative gait in the test-bed.
pub const NOMINAL_CADENCE_HZ: f64 = 0.2;

/// What a run records: the human's and the exoskeleton's outputs the indicators read, and
/// the parameters they need (the person's, the device's limits, the perturbation).
pub fn record_patterns(c: &Components) -> Vec<String> {
    let (e, h) = (&c.exo, &c.human);
    let mut out = Vec::new();
    for j in JOINTS {
        for v in ["q", "qd", "qdd", "tau_motor"] {
            out.push(format!("{e}.{v}_{j}"));
        }
        for v in ["tau_int", "tau_cns", "intent_q", "q_h"] {
            out.push(format!("{h}.{v}_{j}"));
        }
    }
    out.extend(
        STRAPS.iter().flat_map(|s| [format!("{h}.cuff_fx_{s}"), format!("{h}.cuff_fy_{s}")]),
    );
    out.extend(
        ["grf_r", "grf_l", "tau_max", "hip_min", "hip_max", "knee_min", "knee_max"]
            .map(|v| format!("{e}.{v}")),
    );
    let more = ["ankle_min", "ankle_max", "disturbance_joint", "disturbance_torque"];
    out.extend(
        more.iter().chain(&["disturbance_start", "disturbance_stop"]).map(|v| format!("{e}.{v}")),
    );
    out.extend(
        ["active", "intent_omega", "dynamics", "muscles", "effort", "metabolic_rate"]
            .map(|v| format!("{h}.{v}")),
    );
    out
}

/// A recorded column as numbers, or why not.
fn series(cols: &Columns, name: &str) -> Result<Vec<f64>, String> {
    cols.get(name).and_then(Column::as_f64).ok_or_else(|| format!("{name} was not recorded"))
}

fn joints(cols: &Columns, comp: &str, var: &str) -> Result<Joints, String> {
    let v: Vec<Vec<f64>> = JOINTS
        .iter()
        .map(|j| series(cols, &format!("{comp}.{var}_{j}")))
        .collect::<Result<_, _>>()?;
    v.try_into().map_err(|_| "six joints".to_string())
}

/// The indicators' view of a run's recorded columns.
pub fn motion(cols: &Columns, c: &Components) -> Result<Motion, String> {
    let (e, h) = (c.exo.as_str(), c.human.as_str());
    let first = |name: String| -> Result<f64, String> {
        series(cols, &name)?.first().copied().ok_or_else(|| format!("{name}: no sample"))
    };
    let active = first(format!("{h}.active"))? != 0.0;
    let compliant = first(format!("{h}.dynamics"))? == 2.0;
    let muscles = first(format!("{h}.muscles"))? != 0.0;
    let straps = STRAPS.iter().map(|s| -> Result<[Vec<f64>; 2], String> {
        Ok([series(cols, &format!("{h}.cuff_fx_{s}"))?, series(cols, &format!("{h}.cuff_fy_{s}"))?])
    });
    let limit = |k: &str| -> Result<[f64; 2], String> {
        Ok([first(format!("{e}.{k}_min"))?, first(format!("{e}.{k}_max"))?])
    };
    let pulse = first(format!("{e}.disturbance_joint"))? >= 1.0
        && first(format!("{e}.disturbance_torque"))? != 0.0;
    let window =
        [first(format!("{e}.disturbance_start"))?, first(format!("{e}.disturbance_stop"))?];
    Ok(Motion {
        time: cols.time.clone(),
        q: joints(cols, e, "q")?,
        qd: joints(cols, e, "qd")?,
        qdd: joints(cols, e, "qdd")?,
        tau_motor: joints(cols, e, "tau_motor")?,
        tau_int: joints(cols, h, "tau_int")?,
        tau_cns: joints(cols, h, "tau_cns")?,
        person_q: if compliant { Some(joints(cols, h, "q_h")?) } else { None },
        intent: if active { Some(joints(cols, h, "intent_q")?) } else { None },
        straps: if compliant { Some(straps.collect::<Result<_, _>>()?) } else { None },
        cadence_hz: match active {
            true => first(format!("{h}.intent_omega"))? / (2.0 * std::f64::consts::PI),
            false => NOMINAL_CADENCE_HZ,
        },
        tau_max: first(format!("{e}.tau_max"))?,
        limits: [limit("hip")?, limit("knee")?, limit("ankle")?],
        perturbation: pulse.then_some(window),
        muscles: match muscles {
            true => Some([
                series(cols, &format!("{h}.effort"))?,
                series(cols, &format!("{h}.metabolic_rate"))?,
            ]),
            false => None,
        },
    })
}

/// One run of the suite.
#[derive(Clone, Debug)]
pub struct Run {
    /// The controller's index in the suite.
    pub controller: usize,
    /// The scenario's index in the suite.
    pub scenario: usize,
    /// The seed the seeded parameters are drawn from.
    pub seed: u64,
    /// The index of the session (loaded scenario) it runs on.
    pub session: usize,
    /// Its options, the scenario's, controller's and seeded parameters among them.
    pub opts: RunOptions,
}

/// The sessions and the runs, every run's options checked.
pub struct Plan {
    /// One loaded session per scenario (and controller FMU).
    pub sessions: Vec<Session>,
    /// Every run, in the suite's order.
    pub runs: Vec<Run>,
}

/// A run's outcome: its scores (all missing for a failed run) and why it failed.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Outcome {
    /// Why the run failed, `None` when it finished.
    pub error: Option<String>,
    /// The time the run reached (s).
    pub end_time: f64,
    /// The indicators.
    pub scores: Scores,
    /// The gait cycles against the intended ones (successful runs; the report's figures).
    pub cycles: Option<indicators::Cycles>,
}

impl Outcome {
    /// A failed run: the reason, no indicator values.
    fn failed(why: String, end_time: f64) -> Outcome {
        let scores = Scores { values: vec![None; indicators::names().len()], failure: None };
        Outcome { error: Some(why), end_time, scores, cycles: None }
    }
}

/// Whether [`plan`] packs each controller FMU into each scenario (`dir/ssp/`), or opens the
/// scenarios another plan of the same suite packed there (a Dask worker's, beside the
/// driver's: [`super::Prepared`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Packing {
    /// Write `dir/ssp/<controller>__<scenario>.ssp`.
    Write,
    /// Open the ones already written.
    Reuse,
}

/// Opens the sessions and plans every run; a controller FMU is packed into each scenario in
/// `dir/ssp/` (or, with [`Packing::Reuse`], found there). Every run's parameters are checked
/// before any run starts.
pub fn plan(suite: &Suite, dir: &Path, packing: Packing) -> Result<Plan, Error> {
    let mut sessions: Vec<Session> = Vec::new();
    let mut by_file: HashMap<PathBuf, usize> = HashMap::new();
    let mut open = |path: &Path, sessions: &mut Vec<Session>| -> Result<usize, Error> {
        if let Some(&i) = by_file.get(path) {
            return Ok(i);
        }
        sessions.push(Session::open(path)?);
        by_file.insert(path.to_path_buf(), sessions.len() - 1);
        Ok(sessions.len() - 1)
    };
    let mut runs = Vec::new();
    for (si, s) in suite.scenarios.iter().enumerate() {
        let base = open(&s.ssp, &mut sessions)?;
        for (ci, c) in suite.controllers.iter().enumerate() {
            let (session, extra) = match &c.fmu {
                None => (base, c.params.clone()),
                Some(fmu) => {
                    let out = dir.join("ssp").join(format!("{}__{}.ssp", c.name, s.name));
                    let sc = &sessions[base].loaded().scenario;
                    let fit = packed(sc, suite, fmu, &out, packing)?;
                    let mut p = c.params.clone();
                    if fit.mode == super::contract::Mode::Torque {
                        p.push(format!("{}.control_mode=0", suite.components.exo));
                    }
                    (open(&out, &mut sessions)?, p)
                }
            };
            for &seed in &s.seeds {
                let opts = options(suite, si, &extra, seed, c.fmu.is_some());
                let at = format!(
                    "{}: scenario {}, controller {}, seed {seed}",
                    suite.file.display(),
                    s.name,
                    c.name
                );
                sessions[session].check(&opts).map_err(|e| Error::Usage(format!("{at}: {e}")))?;
                runs.push(Run { controller: ci, scenario: si, seed, session, opts });
            }
        }
    }
    Ok(Plan { sessions, runs })
}

/// The controller contract's fit of `fmu`, packed into `scenario` at `out` first with
/// [`Packing::Write`].
fn packed(
    scenario: &crate::ssp::Scenario,
    suite: &Suite,
    fmu: &Path,
    out: &Path,
    packing: Packing,
) -> Result<super::contract::Fit, Error> {
    if packing == Packing::Reuse {
        let md = crate::fmu::read_model_description(fmu)?;
        if !out.is_file() {
            let why = "not there: the plan that packs the controller into the scenario runs first";
            return Err(Error::Usage(format!("{}: {why}", out.display())));
        }
        return Ok(super::contract::Fit::of(&md));
    }
    let d = out.parent().unwrap_or(Path::new("."));
    std::fs::create_dir_all(d).map_err(|e| Error::io(d, e))?;
    let _ = std::fs::remove_file(out);
    super::swap::swap_controller(scenario, &suite.components, fmu, out)
}

/// A run's options: the scenario's parameters (those of the controller component only for
/// controllers that are parameter sets on it), the controller's, then the seed's draws.
fn options(suite: &Suite, si: usize, controller: &[String], seed: u64, fmu: bool) -> RunOptions {
    let s = &suite.scenarios[si];
    let ctrl = format!("{}.", suite.components.controller);
    let own = s.params.iter().filter(|p| !(fmu && p.starts_with(&ctrl))).cloned();
    let mut params: Vec<String> = own.chain(controller.iter().cloned()).collect();
    params.extend(super::suite::seeded_params(s, seed));
    RunOptions {
        stop: s.stop_time,
        step: s.step,
        params,
        record: record_patterns(&suite.components),
        ..RunOptions::default()
    }
}

/// Runs and scores one run; `keep` receives its columns and motion when it succeeded.
pub fn run_one(
    session: &Session,
    opts: &RunOptions,
    suite: &Suite,
    keep: &dyn Fn(&Columns, &Motion, &Scores),
) -> Outcome {
    let (cols, result) = session.run_columns(opts);
    let end_time = cols.time.last().copied().unwrap_or(f64::NAN);
    let failed = |why: String| Outcome::failed(why, end_time);
    if let Err(e) = result {
        return failed(e.to_string());
    }
    let m = match motion(&cols, &suite.components) {
        Ok(m) => m,
        Err(why) => return failed(why),
    };
    let scores = indicators::compute(&m, &suite.settings);
    if let Some(why) = scores.failure.clone() {
        return failed(why);
    }
    keep(&cols, &m, &scores);
    let cycles = Some(indicators::cycles(&m, suite.settings.settle));
    Outcome { error: None, end_time, scores, cycles }
}

/// Every run of `plan` on `jobs` threads; outcomes in plan order.
pub fn run_all(
    plan: &Plan,
    suite: &Suite,
    jobs: usize,
    progress: bool,
    keep: &(dyn Fn(&Run, &Columns, &Motion, &Scores) + Sync),
) -> Vec<Outcome> {
    // Runs with a pythonfmu controller take turns inside Session::run (crate::fmu::turn).
    let outcomes = crate::sweep::on_threads(plan.runs.len(), jobs, progress, |i| {
        let r = &plan.runs[i];
        let out = run_one(&plan.sessions[r.session], &r.opts, suite, &|c, m, s| keep(r, c, m, s));
        let bad = out.error.is_some();
        (out, bad)
    });
    let lost = || Outcome::failed("the run's thread stopped before it finished".into(), f64::NAN);
    outcomes.into_iter().map(|o| o.unwrap_or_else(lost)).collect()
}
