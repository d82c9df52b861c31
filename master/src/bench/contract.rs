//! The controller contract: what a controller FMU may drive and read in the test-bed, by
//! variable name (documented in `docs/benchmark.md`, "The controller contract").
//!
//! A controller drives exoskeleton inputs, by outputs of the same names:
//! - position mode: `q_ref_<j>` (and optionally `qd_ref_<j>`) for every joint j; the
//!   exoskeleton's PD tracks them, with `tau_cmd_<j>` as feed-forward if also driven;
//! - torque mode: `tau_cmd_<j>` for every joint and no `q_ref_<j>`; the bench then sets the
//!   exoskeleton's `control_mode` to torque.
//!
//! It may read, by inputs of the same names, what the device senses: the exoskeleton's
//! outputs `q_<j>`, `qd_<j>`, `qdd_<j>`, `tau_motor_<j>`, `grf_r/l`, `heel_r/l`, `toe_r/l` and
//! the interaction torque `tau_int_<j>` from the human (the cuffs' torque sensors). Nothing
//! else of the human (intention, own torque) is readable.

use crate::modeldesc::{Causality, ModelInfo};
use exo_conventions::JOINTS;

/// How a controller drives the exoskeleton.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// It drives the position references `q_ref_*` (the exoskeleton in position mode).
    Position,
    /// It drives the torque commands `tau_cmd_*` and no position reference (torque mode).
    Torque,
    /// It drives none of the exoskeleton's inputs.
    None,
}

/// The exoskeleton's outputs a controller may read.
pub fn exo_readable() -> Vec<String> {
    let mut out = Vec::new();
    for p in ["q", "qd", "qdd", "tau_motor"] {
        out.extend(JOINTS.iter().map(|j| format!("{p}_{j}")));
    }
    out.extend(["grf_r", "grf_l", "heel_r", "heel_l", "toe_r", "toe_l"].map(String::from));
    out
}

/// The human's outputs a controller may read.
pub fn human_readable() -> Vec<String> {
    JOINTS.iter().map(|j| format!("tau_int_{j}")).collect()
}

/// The exoskeleton inputs a controller may drive.
pub fn drivable() -> Vec<String> {
    let per = |p: &str| JOINTS.iter().map(move |j| format!("{p}_{j}")).collect::<Vec<_>>();
    [per("q_ref"), per("qd_ref"), per("tau_cmd")].concat()
}

/// How a controller FMU fits the contract.
#[derive(Clone, Debug, PartialEq)]
pub struct Fit {
    /// Which inputs of the exoskeleton it drives.
    pub mode: Mode,
    /// Exoskeleton inputs it drives (its outputs of those names).
    pub drives: Vec<String>,
    /// `(its input, the component that provides it: "exo" or "human")`.
    pub reads: Vec<(String, &'static str)>,
    /// Its inputs the test-bed does not provide (they stay at their start values).
    pub unread: Vec<String>,
    /// What its mode needs and it lacks, by name.
    pub missing: Vec<String>,
}

impl Fit {
    /// The fit of a controller with model description `md`.
    pub fn of(md: &ModelInfo) -> Fit {
        let has = |c: Causality| -> Vec<&str> {
            md.variables.iter().filter(|v| v.causality == c).map(|v| v.name.as_str()).collect()
        };
        let (outs, ins) = (has(Causality::Output), has(Causality::Input));
        let drives: Vec<String> =
            drivable().into_iter().filter(|d| outs.contains(&d.as_str())).collect();
        let any = |p: &str| drives.iter().any(|d| d.starts_with(p));
        let mode = match (any("q_ref_"), any("tau_cmd_")) {
            (true, _) => Mode::Position,
            (false, true) => Mode::Torque,
            _ => Mode::None,
        };
        let need = match mode {
            Mode::Position => "q_ref",
            _ => "tau_cmd",
        };
        let missing = JOINTS.iter().map(|j| format!("{need}_{j}"));
        let missing = missing.filter(|n| !drives.contains(n)).collect();
        let (exo, human) = (exo_readable(), human_readable());
        let (mut reads, mut unread) = (Vec::new(), Vec::new());
        for i in ins {
            match (exo.iter().any(|x| x == i), human.iter().any(|x| x == i)) {
                (true, _) => reads.push((i.to_string(), "exo")),
                (false, true) => reads.push((i.to_string(), "human")),
                _ => unread.push(i.to_string()),
            }
        }
        Fit { mode, drives, reads, unread, missing }
    }

    /// Fits when it drives the exoskeleton in one mode with every joint's command.
    pub fn ok(&self) -> bool {
        self.mode != Mode::None && self.missing.is_empty()
    }

    /// The `bench --check` report.
    pub fn report(&self, file: &str) -> String {
        let mode = match self.mode {
            Mode::Position => "position (the exoskeleton's PD tracks q_ref)",
            Mode::Torque => "torque (tau_cmd applied; the bench sets exo.control_mode=0)",
            Mode::None => "none: it drives no q_ref_<j> or tau_cmd_<j> of the exoskeleton",
        };
        let list = |v: &[String]| if v.is_empty() { "(none)".to_string() } else { v.join(", ") };
        let reads: Vec<String> = self.reads.iter().map(|(i, c)| format!("{c}.{i}")).collect();
        let verdict = if self.ok() {
            "fits the controller contract"
        } else {
            "does NOT fit the controller contract"
        };
        format!(
            "{file}: {verdict}\n  mode: {mode}\n  drives: {}\n  reads: {}\n  inputs the test-bed \
             does not provide (left at their start values): {}\n  missing: {}\n",
            list(&self.drives.iter().map(|d| format!("exo.{d}")).collect::<Vec<_>>()),
            list(&reads),
            list(&self.unread),
            list(&self.missing)
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A model description with these (name, causality) Real variables.
    fn md(vars: &[(&str, &str)]) -> ModelInfo {
        let mut xml = String::from(
            "<?xml version=\"1.0\"?><fmiModelDescription fmiVersion=\"2.0\" modelName=\"c\" \
             guid=\"{g}\"><CoSimulation modelIdentifier=\"c\"/><ModelVariables>",
        );
        for (i, (name, causality)) in vars.iter().enumerate() {
            let start = if *causality == "input" { " start=\"0\"" } else { "" };
            xml += &format!(
                "<ScalarVariable name=\"{name}\" valueReference=\"{i}\" causality=\"{causality}\"><Real{start}/></ScalarVariable>"
            );
        }
        let outs: Vec<String> = (1..=vars.len())
            .filter(|&i| vars[i - 1].1 == "output")
            .map(|i| format!("<Unknown index=\"{i}\"/>"))
            .collect();
        xml += &format!(
            "</ModelVariables><ModelStructure><Outputs>{}</Outputs></ModelStructure></fmiModelDescription>",
            outs.concat()
        );
        ModelInfo::parse(&xml, "c.fmu").unwrap()
    }

    #[test]
    fn a_torque_controller_missing_a_joint_is_named_with_what_it_reads_and_lacks() {
        let mut vars: Vec<(String, &str)> =
            JOINTS[..5].iter().map(|j| (format!("tau_cmd_{j}"), "output")).collect();
        vars.extend([("q_r_hip".into(), "input"), ("tau_int_l_knee".into(), "input")]);
        vars.extend([("intent_q_r_hip".into(), "input"), ("gain".into(), "parameter")]);
        let vars: Vec<(&str, &str)> = vars.iter().map(|(n, c)| (n.as_str(), *c)).collect();
        let fit = Fit::of(&md(&vars));
        assert_eq!(fit.mode, Mode::Torque);
        assert_eq!(fit.missing, ["tau_cmd_l_ankle"]);
        assert_eq!(fit.reads, [("q_r_hip".into(), "exo"), ("tau_int_l_knee".into(), "human")]);
        // The person's intention is not something a device can sense.
        assert_eq!(fit.unread, ["intent_q_r_hip"]);
        assert!(!fit.ok());
        let report = fit.report("c.fmu");
        assert!(report.starts_with("c.fmu: does NOT fit the controller contract"), "{report}");
        assert!(report.contains("missing: tau_cmd_l_ankle"), "{report}");
    }

    #[test]
    fn position_wins_over_torque_and_nothing_driven_is_no_mode() {
        let mut vars: Vec<(String, &str)> =
            JOINTS.iter().map(|j| (format!("q_ref_{j}"), "output")).collect();
        vars.push(("tau_cmd_r_hip".into(), "output"));
        let vars: Vec<(&str, &str)> = vars.iter().map(|(n, c)| (n.as_str(), *c)).collect();
        let fit = Fit::of(&md(&vars));
        assert_eq!((fit.mode, fit.ok()), (Mode::Position, true));
        assert_eq!(fit.drives.len(), 7);
        let none = Fit::of(&md(&[("y", "output")]));
        assert_eq!(none.mode, Mode::None);
        assert_eq!(none.missing.len(), 6);
    }
}
