//! What the master needs from an FMU's `modelDescription.xml`, as plain data.
//!
//! [`ModelInfo::parse`] reads the document; [`ModelInfo::check_cosimulation`] applies the
//! master's requirements (FMI 2.0, Co-Simulation, a GUID).

use crate::error::Error;
use model_description as md;

/// The FMI kinds and the value type are the shared `model-description` crate's, the same the
/// FMUs' variable tables use.
pub use model_description::{Causality, Initial, Value, VarType, Variability};

#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
/// One `<ScalarVariable>`.
pub struct Variable {
    /// Its name.
    pub name: String,
    /// Its value reference.
    pub value_reference: u32,
    /// Its causality.
    pub causality: Causality,
    /// Its variability.
    pub variability: Variability,
    /// Its `initial` attribute, when the description gives one.
    pub initial: Option<Initial>,
    /// Its type.
    pub ty: VarType,
    /// Its start value, when the description gives one.
    pub start: Option<Value>,
    /// The unit of a Real, when given.
    pub unit: Option<String>,
    /// The description, when given.
    pub description: Option<String>,
}

/// One `<Unknown>` of the ModelStructure, with 0-based variable indices.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Unknown {
    /// The 0-based index of the unknown in the variable list.
    pub index: usize,
    /// `None`: the attribute is absent, so the unknown depends on all knowns.
    pub dependencies: Option<Vec<usize>>,
}

#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
/// What the master reads from an FMU's `modelDescription.xml`.
pub struct ModelInfo {
    /// `fmiVersion` (the master takes `2.0`).
    pub fmi_version: String,
    /// `modelName`.
    pub model_name: String,
    /// `guid`, handed to `fmi2Instantiate`.
    pub guid: String,
    /// From `<CoSimulation modelIdentifier=…>`; `None` when the FMU is not for Co-Simulation.
    pub model_identifier: Option<String>,
    /// Whether the FMU can save and restore its state (`canGetAndSetFMUstate`).
    pub can_get_and_set_fmu_state: bool,
    /// Whether a process may hold only one instance of it (`canBeInstantiatedOnlyOncePerProcess`).
    pub can_be_instantiated_only_once_per_process: bool,
    /// The default experiment's start time (s), when given.
    pub default_start: Option<f64>,
    /// Its stop time (s), when given.
    pub default_stop: Option<f64>,
    /// Its step size (s), when given.
    pub default_step: Option<f64>,
    /// The variables, in document order (index = position).
    pub variables: Vec<Variable>,
    /// The `<Outputs>` of the ModelStructure.
    pub outputs: Vec<Unknown>,
    /// The `<InitialUnknowns>` of the ModelStructure.
    pub initial_unknowns: Vec<Unknown>,
    /// The names of `<LogCategories>`, in document order.
    pub log_categories: Vec<String>,
    /// The variables' indices by name, built at the first look-up.
    #[serde(skip)]
    pub names: NameIndex,
}

/// A variable's index by its name: [`ModelInfo::variable`] in constant time (a scenario that
/// declares a connector for each of the human's ~2,000 variables looks up every one).
#[derive(Clone, Default)]
pub struct NameIndex(std::sync::OnceLock<(usize, std::collections::HashMap<String, usize>)>);

impl std::fmt::Debug for NameIndex {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("NameIndex")
    }
}

/// Derived from the variables, so never a difference between two models.
impl PartialEq for NameIndex {
    fn eq(&self, _: &NameIndex) -> bool {
        true
    }
}

impl ModelInfo {
    /// The first variable named `name`, with its index.
    pub fn variable(&self, name: &str) -> Option<(usize, &Variable)> {
        let (n, index) = self.names.0.get_or_init(|| {
            let mut m = std::collections::HashMap::with_capacity(self.variables.len());
            for (i, v) in self.variables.iter().enumerate() {
                m.entry(v.name.clone()).or_insert(i);
            }
            (self.variables.len(), m)
        });
        let hit = index.get(name).and_then(|&i| Some((i, self.variables.get(i)?)));
        match hit {
            // The index is of these variables (they were not changed after it was built).
            Some((i, v)) if *n == self.variables.len() && v.name == name => Some((i, v)),
            // Not there (an error to report, rarely on a hot path), or variables changed.
            _ => self.variables.iter().enumerate().find(|(_, v)| v.name == name),
        }
    }

    /// Variable indices that output/unknown `index` depends on directly, from the Outputs list.
    /// `None` means "all inputs" (FMI 2.0: absent dependencies).
    pub fn output_dependencies(&self, index: usize) -> Option<Option<&[usize]>> {
        self.outputs.iter().find(|u| u.index == index).map(|u| u.dependencies.as_deref())
    }

    /// Dependencies of an initial unknown; `None` if it is not listed.
    pub fn initial_dependencies(&self, index: usize) -> Option<Option<&[usize]>> {
        self.initial_unknowns.iter().find(|u| u.index == index).map(|u| u.dependencies.as_deref())
    }

    /// The master's requirements on an FMU: FMI 2.0, Co-Simulation, a GUID.
    pub fn check_cosimulation(&self, file: &str) -> Result<&str, Error> {
        if self.fmi_version != "2.0" {
            return Err(Error::Fmu {
                file: file.into(),
                message: format!(
                    "fmiVersion is \"{}\"; cosim-master supports FMI 2.0 only",
                    self.fmi_version
                ),
            });
        }
        if self.guid.trim().is_empty() {
            return Err(Error::Fmu {
                file: file.into(),
                message: "modelDescription.xml has no guid".into(),
            });
        }
        match &self.model_identifier {
            Some(id) if !id.is_empty() => Ok(id),
            _ => Err(Error::Fmu {
                file: file.into(),
                message:
                    "not a Co-Simulation FMU (modelDescription.xml has no <CoSimulation> element)"
                        .into(),
            }),
        }
    }

    /// Parses `modelDescription.xml` with the shared `model-description` crate. `file` names
    /// the document in errors.
    pub fn parse(text: &str, file: &str) -> Result<ModelInfo, Error> {
        let d = md::ModelDescription::parse(text).map_err(|e| document_error(e, file))?;
        let variables = d
            .model_variables
            .variables
            .iter()
            .map(|v| variable(v, file))
            .collect::<Result<Vec<_>, _>>()?;
        let n = variables.len();
        let outputs = unknowns(&d.model_structure.outputs, n, file)?;
        let initial_unknowns = unknowns(&d.model_structure.initial_unknowns, n, file)?;
        let cs = d.co_simulation.as_ref();
        let de = d.default_experiment.as_ref();
        Ok(ModelInfo {
            fmi_version: d.fmi_version.clone(),
            model_name: d.model_name.clone(),
            guid: d.guid.clone(),
            model_identifier: cs.map(|c| c.model_identifier.clone()),
            can_get_and_set_fmu_state: cs
                .and_then(|c| c.can_get_and_set_fmu_state)
                .unwrap_or(false),
            can_be_instantiated_only_once_per_process: cs
                .and_then(|c| c.can_be_instantiated_only_once_per_process)
                .unwrap_or(false),
            default_start: de.and_then(|e| e.start_time),
            default_stop: de.and_then(|e| e.stop_time),
            default_step: de.and_then(|e| e.step_size),
            outputs,
            initial_unknowns,
            variables,
            log_categories: d
                .log_categories
                .iter()
                .flat_map(|l| l.categories.iter().map(|c| c.name.clone()))
                .collect(),
            names: NameIndex::default(),
        })
    }
}

/// The shared crate's error as the master's, naming the document.
fn document_error(e: md::Error, file: &str) -> Error {
    match e {
        md::Error::Xml { line, message, .. } => Error::Xml {
            file: file.to_string(),
            line,
            message: format!("malformed XML: {message}"),
        },
        other => Error::Fmu { file: file.to_string(), message: other.to_string() },
    }
}

/// One `<ScalarVariable>` as the master keeps it.
fn variable(v: &md::ScalarVariable, file: &str) -> Result<Variable, Error> {
    let ty = v.var_type().ok_or_else(|| Error::Fmu {
        file: file.to_string(),
        message: format!("variable {} has no type element", v.name),
    })?;
    Ok(Variable {
        name: v.name.clone(),
        value_reference: v.value_reference,
        causality: v.causality,
        variability: v.variability,
        initial: v.initial,
        ty,
        start: start_value(v),
        unit: v.unit().map(str::to_string),
        description: v.description.clone(),
    })
}

/// The start value of whichever type element the variable has.
fn start_value(v: &md::ScalarVariable) -> Option<Value> {
    if let Some(r) = &v.real {
        r.start.map(Value::Real)
    } else if let Some(i) = v.integer.as_ref().or(v.enumeration.as_ref()) {
        i.start.map(Value::Integer)
    } else if let Some(b) = &v.boolean {
        b.start.map(Value::Boolean)
    } else {
        v.string.as_ref().and_then(|s| s.start.clone()).map(Value::String)
    }
}

/// A ModelStructure list with 0-based indices into `n` variables (1-based in the XML). The
/// crate checks the range; an index it let through anyway is an error here, not an underflow.
fn unknowns(list: &Option<md::Unknowns>, n: usize, file: &str) -> Result<Vec<Unknown>, Error> {
    let idx = |i: u32| -> Result<usize, Error> {
        (i as usize).checked_sub(1).filter(|&k| k < n).ok_or_else(|| Error::Fmu {
            file: file.to_string(),
            message: format!("ModelStructure index {i} is outside 1..={n}"),
        })
    };
    let mut out = Vec::new();
    for u in list.iter().flat_map(|l| &l.unknowns) {
        let dependencies = match &u.dependencies {
            None => None,
            Some(d) => Some(d.iter().map(|&j| idx(j)).collect::<Result<Vec<_>, _>>()?),
        };
        out.push(Unknown { index: idx(u.index)?, dependencies });
    }
    Ok(out)
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    pub const SAMPLE: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="gain" guid="{abc}">
  <CoSimulation modelIdentifier="gain" canGetAndSetFMUstate="true"/>
  <DefaultExperiment startTime="0" stopTime="2" stepSize="0.1"/>
  <ModelVariables>
    <ScalarVariable name="k" valueReference="0" causality="parameter" variability="fixed"><Real start="2"/></ScalarVariable>
    <ScalarVariable name="u" valueReference="1" causality="input"><Real start="0" unit="rad"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="2" causality="output"><Real/></ScalarVariable>
    <ScalarVariable name="n" valueReference="3" causality="output" variability="discrete"><Integer/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="3" dependencies="2"/><Unknown index="4" dependencies=""/></Outputs>
  </ModelStructure>
</fmiModelDescription>
"#;

    #[test]
    fn parses_variables_and_structure() {
        let m = ModelInfo::parse(SAMPLE, "gain.fmu").unwrap();
        assert_eq!(m.check_cosimulation("gain.fmu").unwrap(), "gain");
        assert_eq!(m.variables.len(), 4);
        let (i, u) = m.variable("u").unwrap();
        assert_eq!(i, 1);
        assert_eq!(u.unit.as_deref(), Some("rad"));
        assert_eq!(m.variables[0].start, Some(Value::Real(2.0)));
        assert_eq!(m.output_dependencies(2), Some(Some(&[1usize][..])));
        assert_eq!(m.output_dependencies(3), Some(Some(&[][..])));
        assert_eq!(m.default_step, Some(0.1));
        // The kinds are the shared crate's types, not strings.
        assert_eq!(m.variables[0].variability, Variability::Fixed);
        assert_eq!(m.variables[3].variability, Variability::Discrete);
        assert_eq!(u.variability, Variability::Continuous);
        assert_eq!(m.variables[0].causality, md::Causality::Parameter);
        assert_eq!(m.variables[3].ty, md::VarType::Integer);
    }

    #[test]
    fn rejects_wrong_version_and_model_exchange() {
        let v1 = SAMPLE.replace("fmiVersion=\"2.0\"", "fmiVersion=\"1.0\"");
        let m = ModelInfo::parse(&v1, "old.fmu").unwrap();
        let e = m.check_cosimulation("old.fmu").unwrap_err().to_string();
        assert!(e.contains("fmiVersion is \"1.0\""), "{e}");
        let me = SAMPLE
            .replace("<CoSimulation modelIdentifier=\"gain\" canGetAndSetFMUstate=\"true\"/>", "");
        let e = ModelInfo::parse(&me, "me.fmu")
            .unwrap()
            .check_cosimulation("me.fmu")
            .unwrap_err()
            .to_string();
        assert!(e.contains("not a Co-Simulation FMU"), "{e}");
    }

    #[test]
    fn bad_index_names_line() {
        let bad = SAMPLE.replace("<Unknown index=\"3\"", "<Unknown index=\"9\"");
        let e = ModelInfo::parse(&bad, "gain.fmu/modelDescription.xml").unwrap_err().to_string();
        assert!(e.contains("gain.fmu/modelDescription.xml") && e.contains("index 9"), "{e}");
        let broken = SAMPLE.replace("</ModelVariables>", "</ModelVariable>");
        match ModelInfo::parse(&broken, "gain.fmu/modelDescription.xml") {
            Err(Error::Xml { line, .. }) => assert_eq!(line, 10),
            other => panic!("{other:?}"),
        }
    }
}
