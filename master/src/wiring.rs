//! Inputs that a scenario's physics reads but nothing drives: a warning naming each of them.
//!
//! An FMU input that is not connected keeps its start value for the whole run, which is
//! right for an optional input and silently wrong for one the model's equations use (the
//! exoskeleton's torque commands in torque mode, the human's joint torques under the rigid
//! coupling). Which inputs matter depends on the model and on its mode parameters, which a
//! model description does not say, so this table says it for the project's own models,
//! matched by `modelName`; other models are not checked.

use crate::modeldesc::{Causality, Value};
use crate::system::{System, VarRef};

/// Inputs (by name prefix) that a model reads, when `mode` (an Integer parameter) has one of
/// `values` (an empty `mode`: always).
struct Reads {
    model: &'static str,
    mode: &'static str,
    values: &'static [i32],
    prefixes: &'static [&'static str],
    why: &'static str,
}

const READS: &[Reads] = &[
    Reads {
        model: "exo",
        mode: "control_mode",
        values: &[0],
        prefixes: &["tau_cmd_"],
        why: "torque mode (control_mode 0) applies tau_cmd",
    },
    Reads {
        model: "exo",
        mode: "control_mode",
        values: &[1, 2],
        prefixes: &["q_ref_", "qd_ref_"],
        why: "position mode (control_mode 1) tracks q_ref and qd_ref; the tunnel (control_mode 2) \
              is centred on them",
    },
    Reads {
        model: "exo",
        mode: "coupling",
        values: &[0, 1],
        prefixes: &["tau_int_"],
        why: "coupling 0 and 1 apply the human's interaction torque human.tau_int",
    },
    Reads {
        model: "exo",
        mode: "coupling",
        values: &[2],
        prefixes: &["tau_cns_"],
        why: "the rigid coupling (coupling 2) applies the human's own joint torque \
              human.tau_cns; without it the human is passive weight and tau_int is meaningless",
    },
    Reads {
        model: "human",
        mode: "",
        values: &[],
        prefixes: &["q_", "qd_", "qdd_"],
        why: "the human's inverse dynamics follows the exoskeleton's q, qd, qdd",
    },
    Reads {
        model: "cpg",
        mode: "",
        values: &[],
        prefixes: &["q_", "qd_", "tau_int_"],
        why: "the CPG adapts to the exoskeleton's q, qd and the human's tau_int",
    },
];

/// The value an Integer parameter of component `comp` has in the system (binding, else start).
fn mode(sys: &System, comp: usize, name: &str) -> Option<i32> {
    let (var, v) = sys.components[comp].model.variable(name)?;
    let bound = sys.parameters.iter().find(|p| p.var == VarRef { comp, var });
    match bound.map(|p| &p.value).or(v.start.as_ref()) {
        Some(Value::Integer(i)) => Some(*i),
        _ => None,
    }
}

/// One warning per rule of [`READS`] that applies and has unconnected inputs, naming them.
pub fn unconnected_inputs(sys: &System) -> Vec<String> {
    let mut out = Vec::new();
    for (ci, c) in sys.components.iter().enumerate() {
        for r in READS.iter().filter(|r| r.model == c.model.model_name) {
            if !r.mode.is_empty() && !mode(sys, ci, r.mode).is_some_and(|m| r.values.contains(&m)) {
                continue;
            }
            let missing: Vec<&str> = (c.model.variables.iter().enumerate())
                .filter(|(_, v)| v.causality == Causality::Input)
                .filter(|(_, v)| r.prefixes.iter().any(|p| v.name.starts_with(p)))
                .filter(|(vi, _)| {
                    !sys.connections.iter().any(|k| k.to == VarRef { comp: ci, var: *vi })
                })
                .map(|(_, v)| v.name.as_str())
                .collect();
            if !missing.is_empty() {
                out.push(format!(
                    "{}: nothing is connected to {} ({}): they stay at their start values",
                    c.name,
                    missing.join(", "),
                    r.why
                ));
            }
        }
    }
    out
}
