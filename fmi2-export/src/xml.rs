//! `modelDescription.xml` and `documentation/index.html`, both generated from the variable
//! table so that neither can drift from the code.

use std::collections::BTreeSet;
use std::fmt::Write as _;

use model_description as md;
use model_description::escape as esc;

use crate::instance::LOG_CATEGORIES;
use crate::spec::{short, Causality, Enumeration, Initial, ModelInfo, ModelSpec, Value, VarDef};

/// The model description of a spec, as schema data.
pub fn model_description(spec: &ModelSpec) -> md::ModelDescription {
    let info = &spec.info;
    md::ModelDescription {
        fmi_version: "2.0".into(),
        model_name: info.model_name.clone(),
        guid: spec.guid.clone(),
        description: Some(info.description.clone()),
        author: Some(info.author.clone()),
        version: Some(info.version.clone()),
        generation_tool: Some(format!("exo-cosim fmi2-export {}", env!("CARGO_PKG_VERSION"))),
        variable_naming_convention: Some("flat".into()),
        number_of_event_indicators: Some(0),
        co_simulation: Some(co_simulation(info)),
        model_exchange: None,
        unit_definitions: unit_definitions(spec),
        type_definitions: type_definitions(spec),
        log_categories: Some(log_categories()),
        default_experiment: Some(md::DefaultExperiment {
            start_time: Some(info.default_start),
            stop_time: Some(info.default_stop),
            tolerance: None,
            step_size: Some(info.default_step),
        }),
        model_variables: md::ModelVariables {
            variables: spec.variables.iter().map(scalar_variable).collect(),
        },
        model_structure: model_structure(spec),
    }
}

/// The capability flags of the Co-Simulation interface every exported model offers.
fn co_simulation(info: &ModelInfo) -> md::CoSimulation {
    md::CoSimulation {
        model_identifier: info.model_identifier.clone(),
        needs_execution_tool: Some(false),
        can_handle_variable_communication_step_size: Some(true),
        can_interpolate_inputs: Some(false),
        max_output_derivative_order: Some(0),
        can_run_asynchronuously: Some(false),
        can_be_instantiated_only_once_per_process: Some(false),
        can_not_use_memory_management_functions: Some(true),
        can_get_and_set_fmu_state: Some(true),
        can_serialize_fmu_state: Some(true),
        provides_directional_derivative: Some(false),
    }
}

/// Every unit the variables use, sorted; none when no variable has a unit.
fn unit_definitions(spec: &ModelSpec) -> Option<md::UnitDefinitions> {
    let units: BTreeSet<&str> = spec.variables.iter().filter_map(|v| v.unit.as_deref()).collect();
    (!units.is_empty()).then(|| md::UnitDefinitions {
        units: units.into_iter().map(|u| md::Unit { name: u.to_string() }).collect(),
    })
}

/// The enumeration types the variables declare, in order of first use; none when no variable
/// is an enumeration.
fn type_definitions(spec: &ModelSpec) -> Option<md::TypeDefinitions> {
    let mut types: Vec<&Enumeration> = Vec::new();
    for e in spec.variables.iter().filter_map(|v| v.enumeration) {
        if !types.iter().any(|t| t.name == e.name) {
            types.push(e);
        }
    }
    let text = |s: &str| (!s.is_empty()).then(|| s.to_string());
    (!types.is_empty()).then(|| md::TypeDefinitions {
        types: types
            .into_iter()
            .map(|e| md::SimpleType {
                name: e.name.to_string(),
                description: text(e.description),
                enumeration: Some(md::EnumerationType {
                    items: e
                        .items
                        .iter()
                        .map(|i| md::EnumerationItem {
                            name: i.name.to_string(),
                            value: i.value,
                            description: text(i.description),
                        })
                        .collect(),
                }),
            })
            .collect(),
    })
}

/// The log categories an instance accepts in `fmi2SetDebugLogging`.
fn log_categories() -> md::LogCategories {
    md::LogCategories {
        categories: LOG_CATEGORIES
            .iter()
            .map(|(n, d)| md::Category { name: n.to_string(), description: Some(d.to_string()) })
            .collect(),
    }
}

/// One `ScalarVariable` element: its attributes and its typed child.
fn scalar_variable(v: &VarDef) -> md::ScalarVariable {
    let start = v.has_start();
    let mut sv = md::ScalarVariable {
        name: v.name.clone(),
        value_reference: v.vr,
        description: (!v.description.is_empty()).then(|| v.description.to_string()),
        causality: v.causality,
        variability: v.variability,
        initial: v.initial,
        ..Default::default()
    };
    match &v.start {
        Value::Real(x) => {
            sv.real = Some(md::RealType {
                unit: v.unit.as_deref().map(str::to_string),
                // xs:double spells infinity INF; an infinite bound is simply no bound.
                min: v.min.filter(|x| x.is_finite()),
                max: v.max.filter(|x| x.is_finite()),
                start: start.then_some(*x),
                ..Default::default()
            })
        }
        Value::Integer(x) if v.enumeration.is_some() => {
            sv.enumeration = Some(md::IntegerType {
                declared_type: v.enumeration.map(|e| e.name.to_string()),
                start: start.then_some(*x),
                ..Default::default()
            })
        }
        Value::Integer(x) => {
            sv.integer = Some(md::IntegerType {
                min: v.min.filter(|m| m.abs() <= f64::from(i32::MAX)).map(|m| m as i32),
                max: v.max.filter(|m| m.abs() <= f64::from(i32::MAX)).map(|m| m as i32),
                start: start.then_some(*x),
                ..Default::default()
            })
        }
        Value::Boolean(x) => sv.boolean = Some(md::BooleanType { start: start.then_some(*x) }),
        Value::String(x) => sv.string = Some(md::StringType { start: start.then(|| x.clone()) }),
    }
    sv
}

/// ModelStructure indices are 1-based positions in ModelVariables (= vr + 1 here).
fn index(vr: u32) -> u32 {
    vr + 1
}

/// The outputs with their direct feedthrough, and the initial unknowns with theirs.
fn model_structure(spec: &ModelSpec) -> md::ModelStructure {
    let outputs = outputs(spec);
    let initial_unknowns = initial_unknowns(spec);
    md::ModelStructure {
        outputs: (!outputs.is_empty()).then_some(md::Unknowns { unknowns: outputs }),
        derivatives: None,
        initial_unknowns: (!initial_unknowns.is_empty())
            .then_some(md::Unknowns { unknowns: initial_unknowns }),
    }
}

/// Every output, depending on the inputs it declares.
fn outputs(spec: &ModelSpec) -> Vec<md::Unknown> {
    spec.variables
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| md::Unknown {
            index: index(v.vr),
            dependencies: Some(v.depends_on.iter().map(|d| index(*d)).collect()),
            dependencies_kind: None,
        })
        .collect()
}

/// The outputs and calculated parameters computed in initialization mode.
fn initial_unknowns(spec: &ModelSpec) -> Vec<md::Unknown> {
    // Exact parameters: what every initial unknown may depend on (FMI 2.0 2.2.8).
    let parameters: Vec<u32> = spec
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Parameter && v.initial == Some(Initial::Exact))
        .map(|v| index(v.vr))
        .collect();
    spec.variables
        .iter()
        .filter(|v| {
            matches!(v.causality, Causality::Output | Causality::CalculatedParameter)
                && matches!(v.initial, Some(Initial::Approx | Initial::Calculated))
        })
        .map(|v| {
            // `initialize` may use every parameter, and of the inputs only those the output
            // declares (its direct feedthrough), so closed loops are no algebraic loops at
            // initialization unless a feedthrough chain makes one.
            let deps: BTreeSet<u32> =
                v.depends_on.iter().map(|d| index(*d)).chain(parameters.iter().copied()).collect();
            md::Unknown {
                index: index(v.vr),
                dependencies: (!v.initial_depends_on_all).then(|| deps.into_iter().collect()),
                dependencies_kind: None,
            }
        })
        .collect()
}

/// The `modelDescription.xml` text of a spec.
pub fn model_description_xml(spec: &ModelSpec) -> String {
    model_description(spec).to_xml().unwrap_or_else(|e| {
        panic!("rendering the model description of {}: {e}", spec.info.model_name)
    })
}

fn start_text(v: &VarDef) -> String {
    if !v.has_start() {
        return "(computed)".into();
    }
    match &v.start {
        Value::Real(x) => format!("{x}"),
        Value::Integer(x) => x.to_string(),
        Value::Boolean(x) => x.to_string(),
        Value::String(x) if x.is_empty() => "\"\"".into(),
        Value::String(x) => format!("\"{x}\""),
    }
}

/// `documentation/index.html`: the model's own text and every variable in a table.
pub fn documentation_html(spec: &ModelSpec) -> String {
    let mut h = String::new();
    html_head(&mut h, &spec.info);
    html_intro(&mut h, spec);
    let groups = [
        ("Inputs", Causality::Input),
        ("Outputs", Causality::Output),
        ("Parameters", Causality::Parameter),
        ("Calculated parameters", Causality::CalculatedParameter),
        ("Locals", Causality::Local),
    ];
    for (title, c) in groups {
        let vars: Vec<_> = spec.variables.iter().filter(|v| v.causality == c).collect();
        if vars.is_empty() {
            continue;
        }
        let _ = writeln!(h, "<h2>{title}</h2>\n<table>\n<tr><th>name</th><th>vr</th><th>type</th><th>unit</th><th>default</th><th>variability</th><th>meaning</th></tr>");
        for v in vars {
            html_variable_row(&mut h, spec, v);
        }
        let _ = writeln!(h, "</table>");
    }
    let _ = writeln!(h, "</body>\n</html>");
    h
}

/// The page's head, with its title and style sheet, up to the opening `<body>`.
fn html_head(h: &mut String, info: &ModelInfo) {
    let _ = writeln!(h, "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">");
    let _ = writeln!(h, "<title>{} — exo-cosim FMU</title>", esc(&info.model_name));
    let _ = writeln!(
        h,
        "<style>body{{font-family:sans-serif;max-width:72em;margin:2em auto;padding:0 1em}}\
         table{{border-collapse:collapse}}td,th{{border:1px solid #bbb;padding:.25em .5em;text-align:left;vertical-align:top}}\
         th{{background:#eee}}code{{font-size:95%}}</style>\n</head>\n<body>"
    );
}

/// The heading, the model's description and documentation, and its default experiment.
fn html_intro(h: &mut String, spec: &ModelSpec) {
    let info = &spec.info;
    let _ = writeln!(h, "<h1>{}</h1>\n<p>{}</p>", esc(&info.model_name), esc(&info.description));
    let _ = writeln!(
        h,
        "<p>FMI 2.0 Co-Simulation · model identifier <code>{}</code> · GUID <code>{}</code> · version {}</p>",
        esc(&info.model_identifier),
        esc(&spec.guid),
        esc(&info.version)
    );
    for p in &info.documentation {
        let _ = writeln!(h, "<p>{}</p>", esc(p));
    }
    let _ = writeln!(
        h,
        "<p>Default experiment: start {} s, stop {} s, communication step {} s.</p>",
        info.default_start, info.default_stop, info.default_step
    );
}

/// One variable's table row; its meaning ends with its range and its direct feedthrough.
fn html_variable_row(h: &mut String, spec: &ModelSpec, v: &VarDef) {
    let _ = writeln!(
        h,
        "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{:?}</td><td>{}{}{}</td></tr>",
        esc(&v.name),
        v.vr,
        type_text(v),
        esc(v.unit.as_deref().unwrap_or("")),
        esc(&start_text(v)),
        v.variability,
        esc(&v.description),
        esc(&range_text(v)),
        esc(&feedthrough_text(spec, v))
    );
}

/// The type column: the base type, or "Enumeration" for an enumeration.
fn type_text(v: &VarDef) -> &'static str {
    if v.enumeration.is_some() {
        "Enumeration"
    } else {
        v.start.type_name()
    }
}

/// " Range [lo, hi]." and the like, " Values: 0 a, 1 b." for an enumeration, or nothing for
/// an unbounded variable.
fn range_text(v: &VarDef) -> String {
    if let Some(e) = v.enumeration {
        return format!(" Values: {}.", e.items_text());
    }
    match (v.min, v.max) {
        (Some(lo), Some(hi)) => format!(" Range [{}, {}].", short(lo), short(hi)),
        (Some(lo), None) => format!(" Minimum {}.", short(lo)),
        (None, Some(hi)) => format!(" Maximum {}.", short(hi)),
        (None, None) => String::new(),
    }
}

/// " Direct feedthrough from a, b." naming the inputs an output depends on, or nothing.
fn feedthrough_text(spec: &ModelSpec, v: &VarDef) -> String {
    if v.depends_on.is_empty() {
        return String::new();
    }
    let names: Vec<&str> =
        v.depends_on.iter().filter_map(|d| spec.var(*d)).map(|d| d.name.as_str()).collect();
    format!(" Direct feedthrough from {}.", names.join(", "))
}

/// Markdown table of a spec's variables, for the README.
pub fn variables_markdown(spec: &ModelSpec) -> String {
    let mut s = String::from(
        "| variable | causality | type | unit | default | meaning |\n|---|---|---|---|---|---|\n",
    );
    for v in &spec.variables {
        let _ = writeln!(
            s,
            "| `{}` | {:?} | {} | {} | {} | {} |",
            v.name,
            v.causality,
            type_text(v),
            v.unit.as_deref().unwrap_or(""),
            start_text(v).replace('|', "\\|"),
            format!("{}{}", v.description, range_text(v)).replace('|', "\\|")
        );
    }
    s
}
