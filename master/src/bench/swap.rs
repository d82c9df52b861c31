//! A controller FMU put in the place of a scenario's controller component: the scenario
//! repacked with that FMU, wired by the controller contract ([`super::contract`]).

use super::contract::Fit;
use super::suite::Components;
use crate::error::Error;
use crate::modeldesc::Value;
use crate::ssp::writer::{pack, PackConnection, PackSpec};
use crate::ssp::Scenario;
use std::path::Path;

/// Writes `out`: `scenario` with its component `c.controller` loaded from `fmu` instead,
/// every connection to or from the old controller dropped, the contract's connections
/// added (the FMU's outputs to the exoskeleton's inputs of the same names, the exoskeleton's
/// and the human's outputs to its inputs of the same names), the other components'
/// parameter bindings kept and the old controller's dropped. Returns the FMU's fit; an FMU
/// that does not fit is refused with the `bench --check` report.
pub fn swap_controller(
    scenario: &Scenario,
    c: &Components,
    fmu: &Path,
    out: &Path,
) -> Result<Fit, Error> {
    let md = crate::fmu::read_model_description(fmu)?;
    let fit = Fit::of(&md);
    if !fit.ok() {
        return Err(Error::Usage(fit.report(&fmu.display().to_string())));
    }
    let ctrl = c.controller.as_str();
    if !scenario.components.iter().any(|k| k.name == ctrl) {
        return Err(Error::Usage(format!(
            "{}: no component {ctrl} to put the controller FMU {} in its place",
            scenario.file,
            fmu.display()
        )));
    }
    let components = scenario
        .components
        .iter()
        .map(|k| (k.name.clone(), if k.name == ctrl { fmu.to_path_buf() } else { k.path.clone() }));
    let connections = wiring(scenario, c, &fit);
    let text = |v: &Value| match v {
        Value::String(s) => s.clone(),
        v => v.to_string(),
    };
    let params = scenario.parameters.iter().filter(|p| p.component != ctrl);
    let spec = PackSpec {
        name: scenario.name.clone(),
        components: components.collect(),
        connections,
        parameters: params
            .map(|p| (format!("{}.{}", p.component, p.variable), text(&p.value)))
            .collect(),
        start: scenario.start_time.unwrap_or(0.0),
        stop: scenario.stop_time.unwrap_or(20.0),
        step: scenario.step_size.unwrap_or(0.1),
    };
    pack(out, &spec)?;
    Ok(fit)
}

/// The connections of `scenario` that do not touch the controller, then the contract's to and
/// from the controller FMU of `fit`.
fn wiring(scenario: &Scenario, c: &Components, fit: &Fit) -> Vec<PackConnection> {
    let ctrl = c.controller.as_str();
    let kept =
        scenario.connections.iter().filter(|k| k.start_element != ctrl && k.end_element != ctrl);
    let mut out: Vec<PackConnection> = kept
        .map(|k| {
            let t = k.transform.as_ref().map(|t| (t.factor, t.offset));
            let from = format!("{}.{}", k.start_element, k.start_connector);
            (from, format!("{}.{}", k.end_element, k.end_connector), t)
        })
        .collect();
    out.extend(fit.drives.iter().map(|d| (format!("{ctrl}.{d}"), format!("{}.{d}", c.exo), None)));
    for (input, from) in &fit.reads {
        let from = if *from == "exo" { &c.exo } else { &c.human };
        out.push((format!("{from}.{input}"), format!("{ctrl}.{input}"), None));
    }
    out
}
