//! Writes SSP 1.0 files that cosim-master, libcosim (OSP) and OMSimulator all read: the step
//! size is written both as OSP's `osp:FixedStepAlgorithm baseStepSize` (in the
//! DefaultExperiment) and as OMSimulator's `oms:FixedStepMaster stepSize` (on the root
//! system); parameters are inline component-level bindings. Archives are deterministic (fixed
//! entry order and timestamps).

use super::{ComponentDecl, ConnectionDecl, ConnectorDecl, ParameterAssignment, Scenario};
use crate::error::Error;
use crate::modeldesc::{Causality, ModelInfo, Value, VarType};
use crate::system::System;
use model_description::escape as esc;
use std::fmt::Write as _;
use std::io::Write as _;
use std::path::Path;
use std::sync::Arc;

/// Shortest round-trip decimal of a float, as the SSP readers of other tools parse it.
fn num(x: f64) -> String {
    format!("{x:?}")
}

/// A connector's type. An FMU enumeration is written as an Integer connector: SSP's
/// `ssc:Enumeration` must name an enumeration the SSD itself defines, and the values cross the
/// connection as integers either way.
fn type_element(ty: VarType, unit: Option<&str>) -> String {
    match unit {
        Some(u) if ty == VarType::Real => format!("<ssc:Real unit=\"{}\"/>", esc(u)),
        _ => format!("<ssc:{}/>", ty.base().name()),
    }
}

fn value_element(v: &Value) -> String {
    match v {
        Value::Real(x) => format!("<ssv:Real value=\"{}\"/>", num(*x)),
        Value::Integer(i) => format!("<ssv:Integer value=\"{i}\"/>"),
        Value::Boolean(b) => format!("<ssv:Boolean value=\"{b}\"/>"),
        Value::String(s) => format!("<ssv:String value=\"{}\"/>", esc(s)),
    }
}

/// Renders `SystemStructure.ssd` for a flat scenario. Connector types must be known
/// (`ConnectorDecl::ty`); `step_size` and `stop_time` are required so other tools can run it.
pub fn ssd_xml(s: &Scenario) -> Result<String, Error> {
    let bad = |m: String| Error::scenario(&s.name, m);
    let step = s.step_size.ok_or_else(|| bad("a step size is required to write an SSP".into()))?;
    let stop = s.stop_time.ok_or_else(|| bad("a stop time is required to write an SSP".into()))?;
    let start = s.start_time.unwrap_or(0.0);
    let mut o = String::new();
    write_ssd_open(&mut o, s);
    o.push_str("    <ssd:Elements>\n");
    for c in &s.components {
        write_component(&mut o, s, c)?;
    }
    o.push_str("    </ssd:Elements>\n    <ssd:Connections>\n");
    for c in &s.connections {
        write_connection(&mut o, c);
    }
    o.push_str("    </ssd:Connections>\n");
    write_oms_step(&mut o, step);
    o.push_str("  </ssd:System>\n");
    write_default_experiment(&mut o, start, stop, step);
    o.push_str("</ssd:SystemStructureDescription>\n");
    Ok(o)
}

/// The XML declaration, the root element with its namespaces and the opening `ssd:System`.
fn write_ssd_open(o: &mut String, s: &Scenario) {
    o.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        o,
        "<ssd:SystemStructureDescription xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\" \
xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\" \
xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" \
xmlns:osp=\"http://opensimulationplatform.com/SSP/OSPAnnotations\" \
xmlns:oms=\"https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd\" \
version=\"1.0\" name=\"{}\">",
        esc(&s.name)
    );
    let _ = writeln!(
        o,
        "  <ssd:System name=\"{}\">",
        esc(if s.system_name.is_empty() { "root" } else { &s.system_name })
    );
}

/// One `ssd:Component` with its typed connectors and its inline parameter bindings.
fn write_component(o: &mut String, s: &Scenario, c: &ComponentDecl) -> Result<(), Error> {
    let bad = |m: String| Error::scenario(&s.name, m);
    if c.name.contains('.') {
        return Err(bad(format!(
            "component name \"{}\" contains '.'; the writer handles flat systems only",
            c.name
        )));
    }
    let _ = writeln!(
        o,
        "      <ssd:Component name=\"{}\" type=\"application/x-fmu-sharedlibrary\" source=\"{}\">",
        esc(&c.name),
        esc(&c.source)
    );
    o.push_str("        <ssd:Connectors>\n");
    for ConnectorDecl { name, kind, ty, unit, .. } in &c.connectors {
        let ty = ty.ok_or_else(|| bad(format!("connector {}.{name} has no type", c.name)))?;
        let _ = writeln!(
            o,
            "          <ssd:Connector name=\"{}\" kind=\"{}\">{}</ssd:Connector>",
            esc(name),
            esc(kind),
            type_element(ty, unit.as_deref())
        );
    }
    o.push_str("        </ssd:Connectors>\n");
    let params: Vec<&ParameterAssignment> =
        s.parameters.iter().filter(|p| p.component == c.name).collect();
    if !params.is_empty() {
        write_parameter_bindings(o, &c.name, &params);
    }
    o.push_str("      </ssd:Component>\n");
    Ok(())
}

/// A component's parameters as one inline `ssv:ParameterSet` named after the component.
fn write_parameter_bindings(o: &mut String, component: &str, params: &[&ParameterAssignment]) {
    o.push_str("        <ssd:ParameterBindings>\n          <ssd:ParameterBinding>\n            <ssd:ParameterValues>\n");
    let _ =
        writeln!(o, "              <ssv:ParameterSet version=\"1.0\" name=\"{}\">", esc(component));
    o.push_str("                <ssv:Parameters>\n");
    for p in params {
        let _ = writeln!(
            o,
            "                  <ssv:Parameter name=\"{}\">{}</ssv:Parameter>",
            esc(&p.variable),
            value_element(&p.value)
        );
    }
    o.push_str("                </ssv:Parameters>\n              </ssv:ParameterSet>\n");
    o.push_str("            </ssd:ParameterValues>\n          </ssd:ParameterBinding>\n        </ssd:ParameterBindings>\n");
}

/// One `ssd:Connection`, with its `ssc:LinearTransformation` when it has one.
fn write_connection(o: &mut String, c: &ConnectionDecl) {
    let ConnectionDecl {
        start_element,
        start_connector,
        end_element,
        end_connector,
        transform,
        ..
    } = c;
    let open = format!(
        "      <ssd:Connection startElement=\"{}\" startConnector=\"{}\" endElement=\"{}\" endConnector=\"{}\"",
        esc(start_element),
        esc(start_connector),
        esc(end_element),
        esc(end_connector)
    );
    match transform {
        None => {
            let _ = writeln!(o, "{open}/>");
        }
        Some(t) => {
            let _ = writeln!(
                o,
                "{open}>\n        <ssc:LinearTransformation factor=\"{}\" offset=\"{}\"/>\n      </ssd:Connection>",
                num(t.factor),
                num(t.offset)
            );
        }
    }
}

/// The step size as OMSimulator reads it: `oms:FixedStepMaster` on the root system.
fn write_oms_step(o: &mut String, step: f64) {
    let _ = writeln!(
        o,
        "    <ssd:Annotations>\n      <ssc:Annotation type=\"org.openmodelica\">\n        <oms:Annotations>\n          <oms:SimulationInformation>\n            <oms:FixedStepMaster description=\"oms-ma\" stepSize=\"{}\"/>\n          </oms:SimulationInformation>\n        </oms:Annotations>\n      </ssc:Annotation>\n    </ssd:Annotations>",
        num(step)
    );
}

/// The experiment, with the step size as OSP reads it: `osp:FixedStepAlgorithm`.
fn write_default_experiment(o: &mut String, start: f64, stop: f64, step: f64) {
    let _ = writeln!(
        o,
        "  <ssd:DefaultExperiment startTime=\"{}\" stopTime=\"{}\">\n    <ssd:Annotations>\n      <ssc:Annotation type=\"com.opensimulationplatform\">\n        <osp:Algorithm>\n          <osp:FixedStepAlgorithm baseStepSize=\"{}\"/>\n        </osp:Algorithm>\n      </ssc:Annotation>\n    </ssd:Annotations>\n  </ssd:DefaultExperiment>",
        num(start),
        num(stop),
        num(step)
    );
}

/// Writes an `.ssp` archive: `SystemStructure.ssd` first, then `files` as (path in the archive,
/// file on disk), e.g. `("resources/exo.fmu", "target/fmu/exo.fmu")`.
pub fn write_ssp(out: &Path, s: &Scenario, files: &[(String, &Path)]) -> Result<(), Error> {
    let ssd = ssd_xml(s)?;
    let f = std::fs::File::create(out).map_err(|e| Error::io(out, e))?;
    let mut z = zip::ZipWriter::new(f);
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(zip::DateTime::default());
    let zerr = |e: zip::result::ZipError| Error::io(out, std::io::Error::other(e));
    z.start_file("SystemStructure.ssd", opts).map_err(zerr)?;
    z.write_all(ssd.as_bytes()).map_err(|e| Error::io(out, e))?;
    for (name, path) in files {
        crate::archive::deferred::materialize(path)?;
        let data = std::fs::read(path).map_err(|e| Error::io(*path, e))?;
        // FMUs are zip archives already: store them as they are.
        let o = if name.ends_with(".fmu") {
            opts.compression_method(zip::CompressionMethod::Stored)
        } else {
            opts
        };
        z.start_file(name.as_str(), o).map_err(zerr)?;
        z.write_all(&data).map_err(|e| Error::io(out, e))?;
    }
    z.finish().map_err(zerr)?;
    Ok(())
}

/// `from` component.variable, `to` component.variable, LinearTransformation (factor, offset).
pub type PackConnection = (String, String, Option<(f64, f64)>);

/// What `cosim-master pack` assembles: FMU files as components, connections and parameters by
/// `component.variable` name, and the experiment.
#[derive(Clone, Debug, Default)]
pub struct PackSpec {
    /// The system structure's name.
    pub name: String,
    /// (component name, FMU file).
    pub components: Vec<(String, std::path::PathBuf)>,
    /// (`from` component.variable, `to` component.variable, LinearTransformation factor/offset).
    pub connections: Vec<PackConnection>,
    /// (`component.variable`, value text), parsed by the variable's type.
    pub parameters: Vec<(String, String)>,
    /// The default experiment's start time (s).
    pub start: f64,
    /// Its stop time (s).
    pub stop: f64,
    /// Its communication step (s), written as the step annotations.
    pub step: f64,
}

/// Builds a checked scenario from FMU files and writes it as an `.ssp` with the FMUs in
/// `resources/`. Every input, output and (calculated) parameter of each FMU is declared as a
/// connector, as OMSimulator expects; connections and parameters are validated against the
/// model descriptions before anything is written.
pub fn pack(out: &Path, spec: &PackSpec) -> Result<(), Error> {
    let mut s = Scenario {
        name: spec.name.clone(),
        file: out.display().to_string(),
        system_name: "root".into(),
        start_time: Some(spec.start),
        stop_time: Some(spec.stop),
        step_size: Some(spec.step),
        ..Default::default()
    };
    let mut files: Vec<(String, &Path)> = Vec::new();
    let mut models = Vec::new();
    for (name, path) in &spec.components {
        check_component_name(&s, name)?;
        let source = archive_source(&mut files, path)?;
        let md = crate::fmu::read_model_description(path)?;
        md.check_cosimulation(&path.display().to_string())?;
        s.components.push(ComponentDecl {
            name: name.clone(),
            source,
            path: path.clone(),
            connectors: connectors(&md),
            line: 0,
        });
        models.push(md);
    }
    let mut sys = System::resolve(&s, models)?;
    for (from, to, t) in &spec.connections {
        s.connections.push(pack_connection(&sys, from, to, *t)?);
    }
    for (name, text) in &spec.parameters {
        pack_parameter(&mut s, &mut sys, name, text)?;
    }
    // The connections must form a valid system (types, directions, no double drivers).
    System::resolve(&s, sys.components.iter().map(|c| Arc::clone(&c.model)).collect())?;
    let fmus = spec.components.iter().map(|(_, p)| p.as_path());
    crate::execution::refuse_overwriting("pack", out, fmus)?;
    write_ssp(out, &s, &files)
}

/// A component name the SSD and `component.variable` names can carry, not taken yet.
fn check_component_name(s: &Scenario, name: &str) -> Result<(), Error> {
    if name.is_empty() || name.contains(['.', '/', '"']) {
        return Err(Error::Usage(format!(
            "component name \"{name}\" must be non-empty without '.', '/' or '\"'"
        )));
    }
    if s.components.iter().any(|c| c.name == name) {
        return Err(Error::Usage(format!("two components are named {name}")));
    }
    Ok(())
}

/// The FMU's path in the archive, `resources/<file name>`, added to `files` once; two
/// different FMU files of the same name are refused.
fn archive_source<'a>(
    files: &mut Vec<(String, &'a Path)>,
    path: &'a Path,
) -> Result<String, Error> {
    let file = path
        .file_name()
        .and_then(|f| f.to_str())
        .ok_or_else(|| Error::Usage(format!("{}: not a file name", path.display())))?;
    let source = format!("resources/{file}");
    match files.iter().find(|(n, _)| *n == source) {
        Some((_, p)) if *p != path => {
            return Err(Error::Usage(format!(
                "{} and {} would both be {source}",
                p.display(),
                path.display()
            )))
        }
        Some(_) => {}
        None => files.push((source.clone(), path)),
    }
    Ok(source)
}

/// Every input, output and (calculated) parameter of a model, as a typed connector.
fn connectors(md: &ModelInfo) -> Vec<ConnectorDecl> {
    md.variables
        .iter()
        .filter(|v| {
            matches!(
                v.causality,
                Causality::Input
                    | Causality::Output
                    | Causality::Parameter
                    | Causality::CalculatedParameter
            )
        })
        .map(|v| ConnectorDecl {
            name: v.name.clone(),
            kind: v.causality.name().to_string(),
            ty: Some(v.ty),
            unit: v.unit.clone(),
            line: 0,
        })
        .collect()
}

/// The connection `--connect from=to` names, between variables the system has.
fn pack_connection(
    sys: &System,
    from: &str,
    to: &str,
    t: Option<(f64, f64)>,
) -> Result<ConnectionDecl, Error> {
    let a = sys
        .lookup(from)
        .ok_or_else(|| Error::Usage(format!("--connect {from}={to}: no variable {from}")))?;
    let b = sys
        .lookup(to)
        .ok_or_else(|| Error::Usage(format!("--connect {from}={to}: no variable {to}")))?;
    Ok(ConnectionDecl {
        start_element: sys.components[a.comp].name.clone(),
        start_connector: sys.var(a).name.clone(),
        end_element: sys.components[b.comp].name.clone(),
        end_connector: sys.var(b).name.clone(),
        transform: t.map(|(factor, offset)| super::LinearTransformation { factor, offset }),
        line: 0,
    })
}

/// `--param name=text`: the text parsed by the variable's type, checked by the system and
/// recorded in the scenario, replacing an earlier value of the same variable.
fn pack_parameter(s: &mut Scenario, sys: &mut System, name: &str, text: &str) -> Result<(), Error> {
    let r = sys
        .lookup(name)
        .ok_or_else(|| Error::Usage(format!("--param {name}={text}: no variable {name}")))?;
    let ty = sys.var(r).ty;
    let value = Value::parse_as(ty, text).ok_or_else(|| {
        Error::Usage(format!("--param {name}={text}: \"{text}\" is not a valid {}", ty.name()))
    })?;
    let (c, v) = (sys.components[r.comp].name.clone(), sys.var(r).name.clone());
    sys.assign(&c, &v, &value, "--param")?;
    s.parameters.retain(|p| !(p.component == c && p.variable == v));
    s.parameters.push(ParameterAssignment {
        component: c,
        variable: v,
        value,
        origin: String::new(),
    });
    Ok(())
}
