//! The benchmark suite file (`bench/standard.toml`; format in `docs/benchmark.md`): settings,
//! controllers and scenarios. Paths are relative to the suite file. Errors name the file, and
//! the line where the TOML reader gives one.

use super::indicators::Settings;
use crate::error::Error;
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    suite: SuiteHead,
    #[serde(default)]
    settings: SettingsFile,
    #[serde(default)]
    components: Components,
    #[serde(default, rename = "controller")]
    controllers: Vec<Controller>,
    #[serde(default, rename = "scenario")]
    scenarios: Vec<ScenarioFile>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct SuiteHead {
    name: String,
    #[serde(default = "default_seeds")]
    seeds: Vec<u64>,
}

fn default_seeds() -> Vec<u64> {
    vec![0]
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct SettingsFile {
    settle: Option<f64>,
    near_limit_deg: Option<f64>,
    recovery_tolerance: Option<f64>,
    max_tau_int: Option<f64>,
    max_limit_overshoot_deg: Option<f64>,
}

/// The component names the indicators read (the human and the exoskeleton) and the one a
/// controller FMU replaces.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct Components {
    /// The exoskeleton's component name (default `exo`).
    pub exo: String,
    /// The human's component name (default `human`).
    pub human: String,
    /// The controller's component name, which a controller FMU replaces (default `cpg`).
    pub controller: String,
}

impl Default for Components {
    fn default() -> Self {
        Components { exo: "exo".into(), human: "human".into(), controller: "cpg".into() }
    }
}

/// A controller: parameters on the scenario (`component.variable=value`, applied after the
/// scenario's own), and optionally an FMU that replaces the scenario's controller component.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Controller {
    /// The controller's name in the results.
    pub name: String,
    #[serde(default)]
    /// What it is, for the report.
    pub description: String,
    #[serde(default)]
    /// The FMU that replaces the scenario's controller component (resolved against the suite file);
    /// `None` keeps the scenario's.
    pub fmu: Option<PathBuf>,
    #[serde(default)]
    /// Its parameters, `component.variable=value` each.
    pub params: Vec<String>,
}

/// A parameter drawn from the run's seed, uniformly in `[min, max)`; each `also` entry sets
/// another parameter to the drawn value plus its number.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Seeded {
    /// The parameter, `component.variable`.
    pub name: String,
    /// The smallest value drawn (inclusive).
    pub min: f64,
    /// The bound of the values drawn (exclusive).
    pub max: f64,
    #[serde(default)]
    /// Further parameters set to the drawn value plus their number.
    pub also: BTreeMap<String, f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct ScenarioFile {
    name: String,
    ssp: PathBuf,
    #[serde(default)]
    description: String,
    #[serde(default)]
    params: Vec<String>,
    stop_time: Option<f64>,
    step: Option<f64>,
    seeds: Option<Vec<u64>>,
    #[serde(default)]
    seeded: Vec<Seeded>,
}

/// One scenario of the suite, its paths resolved.
#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    /// The scenario's name in the results.
    pub name: String,
    /// Its SSP file, resolved against the suite file.
    pub ssp: PathBuf,
    /// What it tests, for the report.
    pub description: String,
    /// Its parameters, `component.variable=value` each, applied before the controller's.
    pub params: Vec<String>,
    /// The stop time (s); `None`: the SSP's.
    pub stop_time: Option<f64>,
    /// The communication step (s); `None`: the SSP's.
    pub step: Option<f64>,
    /// The seeds it is run with, one run per seed and controller (the suite's when the scenario
    /// names none).
    pub seeds: Vec<u64>,
    /// The parameters drawn from each run's seed.
    pub seeded: Vec<Seeded>,
}

/// A suite, read and checked.
#[derive(Clone, Debug, PartialEq)]
pub struct Suite {
    /// The suite's name.
    pub name: String,
    /// The suite file it was read from.
    pub file: PathBuf,
    /// The scoring settings.
    pub settings: Settings,
    /// The component names the indicators read.
    pub components: Components,
    /// The controllers compared.
    pub controllers: Vec<Controller>,
    /// The scenarios each controller runs.
    pub scenarios: Vec<Scenario>,
}

impl Suite {
    /// Reads and checks the suite file at `path`.
    pub fn read(path: &Path) -> Result<Suite, Error> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        Suite::parse(&text, path)
    }

    /// Parses `text` as the suite file `path` (relative paths are resolved against its
    /// directory).
    pub fn parse(text: &str, path: &Path) -> Result<Suite, Error> {
        let shown = path.display().to_string();
        let f: File = toml::from_str(text).map_err(|e| {
            let line = e.span().map(|s| 1 + text[..s.start].matches('\n').count());
            let at = line.map(|l| format!("{shown}:{l}")).unwrap_or(shown.clone());
            Error::Usage(format!("{at}: {}", e.message()))
        })?;
        let dir = path.parent().unwrap_or(Path::new("."));
        let bad = |what: String| Error::Usage(format!("{shown}: {what}"));
        let settings = settings(&f.settings).map_err(bad)?;
        let mut controllers = f.controllers;
        for c in &mut controllers {
            c.fmu = c.fmu.as_ref().map(|p| dir.join(p));
        }
        let scenarios = f.scenarios.into_iter().map(|s| Scenario {
            ssp: dir.join(&s.ssp),
            seeds: s.seeds.unwrap_or_else(|| f.suite.seeds.clone()),
            name: s.name,
            description: s.description,
            params: s.params,
            stop_time: s.stop_time,
            step: s.step,
            seeded: s.seeded,
        });
        let suite = Suite {
            name: f.suite.name,
            file: path.to_path_buf(),
            settings,
            components: f.components,
            controllers,
            scenarios: scenarios.collect(),
        };
        suite.check().map_err(bad)?;
        Ok(suite)
    }

    /// Names unique and usable in file names, at least one seed, seeded ranges ordered.
    fn check(&self) -> Result<(), String> {
        let mut seen = std::collections::HashSet::new();
        let names = self.controllers.iter().map(|c| ("controller", &c.name));
        for (kind, name) in names.chain(self.scenarios.iter().map(|s| ("scenario", &s.name))) {
            check_name(kind, name)?;
            if !seen.insert((kind, name)) {
                return Err(format!("two {kind}s are named {name}"));
            }
        }
        for s in &self.scenarios {
            if s.seeds.is_empty() {
                return Err(format!("scenario {}: seeds is empty", s.name));
            }
            if let Some(x) =
                s.seeded.iter().find(|x| !x.min.is_finite() || !x.max.is_finite() || x.min > x.max)
            {
                return Err(format!(
                    "scenario {}: seeded {}: min and max must be finite with min <= max",
                    s.name, x.name
                ));
            }
        }
        Ok(())
    }

    /// Adds a controller given on the command line (`NAME=PATH.fmu`); a name the suite has
    /// already is refused.
    pub fn add_controller(&mut self, spec: &str) -> Result<(), Error> {
        let usage = |m: String| Error::Usage(format!("--controller {spec}: {m}"));
        let (name, path) =
            spec.split_once('=').ok_or_else(|| usage("expected NAME=PATH.fmu".into()))?;
        check_name("controller", name).map_err(usage)?;
        if self.controllers.iter().any(|c| c.name == name) {
            return Err(usage(format!("the suite has a controller named {name} already")));
        }
        self.controllers.push(Controller {
            name: name.into(),
            description: format!("{path} (command line)"),
            fmu: Some(PathBuf::from(path)),
            params: Vec::new(),
        });
        Ok(())
    }
}

fn check_name(kind: &str, name: &str) -> Result<(), String> {
    let ok = |c: char| c.is_ascii_alphanumeric() || c == '_' || c == '-';
    if name.is_empty() || !name.chars().all(ok) {
        return Err(format!("{kind} name \"{name}\": use letters, digits, '_' and '-' only"));
    }
    Ok(())
}

fn settings(f: &SettingsFile) -> Result<Settings, String> {
    let d = Settings::default();
    let s = Settings {
        settle: f.settle.unwrap_or(d.settle),
        near_limit: f.near_limit_deg.map_or(d.near_limit, f64::to_radians),
        recovery_tolerance: f.recovery_tolerance.unwrap_or(d.recovery_tolerance),
        max_tau_int: f.max_tau_int.unwrap_or(d.max_tau_int),
        max_limit_overshoot: f
            .max_limit_overshoot_deg
            .map_or(d.max_limit_overshoot, f64::to_radians),
    };
    let all = [s.settle, s.near_limit, s.recovery_tolerance, s.max_tau_int, s.max_limit_overshoot];
    if all.iter().any(|x| !x.is_finite() || *x < 0.0) {
        return Err("[settings]: every value must be a finite number >= 0".into());
    }
    Ok(s)
}

/// The value of seeded parameter `x` for `seed` in scenario `scenario`: a SplitMix64 draw
/// from the seed and the names, the same on every machine and worker.
pub fn draw(x: &Seeded, scenario: &str, seed: u64) -> f64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in scenario.bytes().chain([0]).chain(x.name.bytes()) {
        h = (h ^ b as u64).wrapping_mul(0x100_0000_01b3);
    }
    let mut z = h ^ seed.wrapping_mul(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^= z >> 31;
    let u = (z >> 11) as f64 / (1u64 << 53) as f64;
    x.min + u * (x.max - x.min)
}

/// The `component.variable=value` parameters seed `seed` draws for scenario `s`.
pub fn seeded_params(s: &Scenario, seed: u64) -> Vec<String> {
    let mut out = Vec::new();
    for x in &s.seeded {
        let v = draw(x, &s.name, seed);
        out.push(format!("{}={v:?}", x.name));
        out.extend(x.also.iter().map(|(n, d)| format!("{n}={:?}", v + d)));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    const SUITE: &str = r#"
[suite]
name = "mini"
seeds = [1, 2]

[settings]
settle = 1.5

[[controller]]
name = "fixed"
params = ["cpg.adaptation=false"]

[[scenario]]
name = "healthy"
ssp = "../target/ssp/paper_gait.ssp"
stop_time = 6.0

[[scenario]]
name = "pulse"
ssp = "x.ssp"
seeds = [7]
[[scenario.seeded]]
name = "exo.disturbance_start"
min = 4.0
max = 5.0
also = { "exo.disturbance_stop" = 0.5 }
"#;

    #[test]
    fn a_suite_parses_with_defaults_and_resolved_paths() {
        let s = Suite::parse(SUITE, Path::new("bench/mini.toml")).unwrap();
        assert_eq!(s.settings.settle, 1.5);
        assert_eq!(s.settings.max_tau_int, Settings::default().max_tau_int);
        assert_eq!(s.components, Components::default());
        assert_eq!(s.scenarios[0].ssp, Path::new("bench/../target/ssp/paper_gait.ssp"));
        assert_eq!(
            (s.scenarios[0].seeds.clone(), s.scenarios[1].seeds.clone()),
            (vec![1, 2], vec![7])
        );
        let p = seeded_params(&s.scenarios[1], 7);
        let start: f64 = p[0].strip_prefix("exo.disturbance_start=").unwrap().parse().unwrap();
        assert!((4.0..5.0).contains(&start), "{p:?}");
        assert_eq!(p[1], format!("exo.disturbance_stop={:?}", start + 0.5));
        // The same seed draws the same value; another seed another.
        assert_eq!(seeded_params(&s.scenarios[1], 7), p);
        assert_ne!(seeded_params(&s.scenarios[1], 8), p);
    }

    #[test]
    fn the_standard_suite_has_the_six_baselines_the_learned_policy_and_the_issue_s_scenarios() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../bench/standard.toml");
        let s = Suite::read(&path).unwrap();
        let names: Vec<&str> = s.controllers.iter().map(|c| c.name.as_str()).collect();
        let controllers = [
            "transparent",
            "fixed_trajectory",
            "cpg_paper",
            "cpg_tuned",
            "assist_as_needed",
            "python_example",
            "learned_policy",
        ];
        assert_eq!(names, controllers);
        let scenario = |n: &str| s.scenarios.iter().find(|x| x.name == n).unwrap();
        assert_eq!(scenario("long_run").stop_time, Some(120.0));
        assert_eq!(scenario("adapting_person").stop_time, Some(120.0));
        assert!(scenario("hemiparetic_muscles").ssp.ends_with("hemiparetic_muscles.ssp"));
        assert_eq!(scenario("healthy_h10ms").step, Some(0.01));
        assert_eq!(scenario("hip_pulse").seeds, [1, 2]);
        assert!(s.scenarios.iter().all(|x| x.ssp.starts_with(path.parent().unwrap())));
    }

    #[test]
    fn bad_suites_are_refused_with_file_line_and_name() {
        let e = Suite::parse("[suite]\nname = \"a\"\nseedz = [1]\n", Path::new("s.toml"));
        let e = e.unwrap_err().to_string();
        assert!(e.starts_with("s.toml:3: unknown field `seedz`"), "{e}");
        let two = format!("{SUITE}\n[[controller]]\nname = \"fixed\"\n");
        let e = Suite::parse(&two, Path::new("s.toml")).unwrap_err().to_string();
        assert_eq!(e, "s.toml: two controllers are named fixed");
        let mut s = Suite::parse(SUITE, Path::new("s.toml")).unwrap();
        let e = s.add_controller("fixed=a.fmu").unwrap_err().to_string();
        assert!(e.contains("has a controller named fixed already"), "{e}");
        assert!(s.add_controller("a b=x.fmu").is_err());
        s.add_controller("mine=ctrl.fmu").unwrap();
        assert_eq!(s.controllers[1].fmu.as_deref(), Some(Path::new("ctrl.fmu")));
    }
}
