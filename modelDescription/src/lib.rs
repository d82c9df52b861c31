//! FMI 2.0 `modelDescription.xml` as plain Rust data.
//!
//! One schema serves both directions: the FMUs render their description from their variable
//! tables with [`ModelDescription::to_xml`], and the master reads any FMU's description with
//! [`ModelDescription::parse`]. Parsing is tolerant of elements this crate does not model
//! (vendor annotations, unit definitions, ModelExchange details) and strict about the ones it
//! does: a malformed document is reported with its line.
//!
//! Field names follow the XML attribute or element they map (`model_name` for `modelName`);
//! each field's doc names that attribute. Optional attributes are `Option`s, and absent ones
//! are not written.

#![warn(missing_docs)]

use serde::{Deserialize, Serialize};

mod error;
mod escape;
mod kinds;
pub use error::Error;
pub use escape::escape;
pub use kinds::{Causality, Initial, Value, VarType, Variability};

/// A number as a user reads it in a message or a generated page: the shortest text that parses
/// back to the same value, in exponent form when that would be long (`1e308`, not 309 digits;
/// `1e-300`, not 300 zeros).
pub fn short_number(x: f64) -> String {
    let a = x.abs();
    if a.is_finite() && a != 0.0 && !(1e-5..1e16).contains(&a) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// `<fmiModelDescription>`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(rename = "fmiModelDescription")]
pub struct ModelDescription {
    /// `fmiVersion`: the FMI version the document follows, `"2.0"` for every FMU this project
    /// writes or loads.
    #[serde(rename = "@fmiVersion")]
    pub fmi_version: String,
    /// `modelName`: the model's name as a tool shows it.
    #[serde(rename = "@modelName")]
    pub model_name: String,
    /// `guid`: the fingerprint of this description. The importer passes it to
    /// `fmi2Instantiate`; this project's FMUs refuse one that differs from the GUID they were
    /// built with.
    #[serde(rename = "@guid")]
    pub guid: String,
    /// `description`: one line on what the model is.
    #[serde(rename = "@description", default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    /// `author`.
    #[serde(rename = "@author", default, skip_serializing_if = "Option::is_none")]
    pub author: Option<String>,
    /// `version`: the model's own version (not the FMI version).
    #[serde(rename = "@version", default, skip_serializing_if = "Option::is_none")]
    pub version: Option<String>,
    /// `generationTool`: the tool that wrote the FMU.
    #[serde(rename = "@generationTool", default, skip_serializing_if = "Option::is_none")]
    pub generation_tool: Option<String>,
    /// `variableNamingConvention`: `"flat"` or `"structured"`.
    #[serde(
        rename = "@variableNamingConvention",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub variable_naming_convention: Option<String>,
    /// `numberOfEventIndicators` (Model Exchange only; 0 in this project's FMUs).
    #[serde(rename = "@numberOfEventIndicators", default, skip_serializing_if = "Option::is_none")]
    pub number_of_event_indicators: Option<u32>,
    /// `<CoSimulation>`: present when the FMU implements the Co-Simulation interface.
    #[serde(rename = "CoSimulation", default, skip_serializing_if = "Option::is_none")]
    pub co_simulation: Option<CoSimulation>,
    /// `<ModelExchange>`: present when the FMU implements the Model Exchange interface.
    #[serde(rename = "ModelExchange", default, skip_serializing_if = "Option::is_none")]
    pub model_exchange: Option<ModelExchange>,
    /// `<UnitDefinitions>`: the units the variables' `unit` attributes name.
    #[serde(rename = "UnitDefinitions", default, skip_serializing_if = "Option::is_none")]
    pub unit_definitions: Option<UnitDefinitions>,
    /// `<TypeDefinitions>`: the simple types variables declare with `declaredType`.
    #[serde(rename = "TypeDefinitions", default, skip_serializing_if = "Option::is_none")]
    pub type_definitions: Option<TypeDefinitions>,
    /// `<LogCategories>`: the categories `fmi2SetDebugLogging` accepts.
    #[serde(rename = "LogCategories", default, skip_serializing_if = "Option::is_none")]
    pub log_categories: Option<LogCategories>,
    /// `<DefaultExperiment>`: the start/stop time and step size a tool uses by default.
    #[serde(rename = "DefaultExperiment", default, skip_serializing_if = "Option::is_none")]
    pub default_experiment: Option<DefaultExperiment>,
    /// `<ModelVariables>`: every variable; a variable's 1-based position here is its
    /// ModelStructure index.
    #[serde(rename = "ModelVariables")]
    pub model_variables: ModelVariables,
    /// `<ModelStructure>`: outputs, derivatives and initial unknowns with their dependencies.
    #[serde(rename = "ModelStructure")]
    pub model_structure: ModelStructure,
}

/// `<CoSimulation>` capabilities.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct CoSimulation {
    /// `modelIdentifier`: the shared library's file name without extension
    /// (`binaries/<platform>/<modelIdentifier>.so`) and the prefix of its entry points.
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    /// `needsExecutionTool`: the FMU needs an external tool to run.
    #[serde(rename = "@needsExecutionTool", default, skip_serializing_if = "Option::is_none")]
    pub needs_execution_tool: Option<bool>,
    /// `canHandleVariableCommunicationStepSize`: `fmi2DoStep` accepts a step size that
    /// changes from call to call.
    #[serde(
        rename = "@canHandleVariableCommunicationStepSize",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub can_handle_variable_communication_step_size: Option<bool>,
    /// `canInterpolateInputs`: the FMU accepts input derivatives
    /// (`fmi2SetRealInputDerivatives`) and interpolates with them.
    #[serde(rename = "@canInterpolateInputs", default, skip_serializing_if = "Option::is_none")]
    pub can_interpolate_inputs: Option<bool>,
    /// `maxOutputDerivativeOrder`: the highest order `fmi2GetRealOutputDerivatives` serves.
    #[serde(
        rename = "@maxOutputDerivativeOrder",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub max_output_derivative_order: Option<u32>,
    /// `canRunAsynchronuously` (sic, the standard's spelling): `fmi2DoStep` may return
    /// `fmi2Pending`.
    #[serde(rename = "@canRunAsynchronuously", default, skip_serializing_if = "Option::is_none")]
    pub can_run_asynchronuously: Option<bool>,
    /// `canBeInstantiatedOnlyOncePerProcess`: a second `fmi2Instantiate` in the same
    /// process is not supported.
    #[serde(
        rename = "@canBeInstantiatedOnlyOncePerProcess",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub can_be_instantiated_only_once_per_process: Option<bool>,
    /// `canNotUseMemoryManagementFunctions`: the FMU ignores the allocator callbacks it
    /// is given.
    #[serde(
        rename = "@canNotUseMemoryManagementFunctions",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub can_not_use_memory_management_functions: Option<bool>,
    /// `canGetAndSetFMUstate`: `fmi2GetFMUstate`, `fmi2SetFMUstate` and
    /// `fmi2FreeFMUstate` are supported.
    #[serde(rename = "@canGetAndSetFMUstate", default, skip_serializing_if = "Option::is_none")]
    pub can_get_and_set_fmu_state: Option<bool>,
    /// `canSerializeFMUstate`: `fmi2SerializeFMUstate` and `fmi2DeSerializeFMUstate`
    /// are supported.
    #[serde(rename = "@canSerializeFMUstate", default, skip_serializing_if = "Option::is_none")]
    pub can_serialize_fmu_state: Option<bool>,
    /// `providesDirectionalDerivative`: `fmi2GetDirectionalDerivative` is supported.
    #[serde(
        rename = "@providesDirectionalDerivative",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub provides_directional_derivative: Option<bool>,
}

/// `<ModelExchange>`: only recognised, so that a dual-interface FMU parses.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ModelExchange {
    /// `modelIdentifier`: the shared library's name for the Model Exchange interface.
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
}

/// `<UnitDefinitions>`: the units of the description. Only unit names are modelled; base-unit
/// exponents and display units are skipped when parsing.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct UnitDefinitions {
    /// The `<Unit>` elements, in document order.
    #[serde(rename = "Unit", default)]
    pub units: Vec<Unit>,
}

/// `<Unit name="...">`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Unit {
    /// `name`: the unit as variables name it in their `unit` attribute, e.g. `"N.m"`.
    #[serde(rename = "@name")]
    pub name: String,
}

/// `<TypeDefinitions>`: the declared types variables refer to with `declaredType`. Only
/// enumerations are modelled; other simple types are recognised by name.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct TypeDefinitions {
    /// The `<SimpleType>` elements, in document order.
    #[serde(rename = "SimpleType", default)]
    pub types: Vec<SimpleType>,
}

/// `<SimpleType name="...">` with its Enumeration items when it is an enumeration.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct SimpleType {
    /// `name`: what variables write in their `declaredType` attribute.
    #[serde(rename = "@name")]
    pub name: String,
    /// `description`.
    #[serde(rename = "@description", default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    /// The `<Enumeration>` child, when the type is an enumeration (`None` for Real, Integer,
    /// Boolean and String types).
    #[serde(rename = "Enumeration", default, skip_serializing_if = "Option::is_none")]
    pub enumeration: Option<EnumerationType>,
}

/// `<Enumeration>` inside a `SimpleType`: its items.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct EnumerationType {
    /// The `<Item>` elements, in document order.
    #[serde(rename = "Item", default)]
    pub items: Vec<EnumerationItem>,
}

/// `<Item name="..." value="..."/>` of an enumeration.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct EnumerationItem {
    /// `name`: the item's symbolic name.
    #[serde(rename = "@name")]
    pub name: String,
    /// `value`: the Integer the item travels as through `fmi2SetInteger`/`fmi2GetInteger`.
    #[serde(rename = "@value")]
    pub value: i32,
    /// `description`.
    #[serde(rename = "@description", default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
}

/// `<LogCategories>`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct LogCategories {
    /// The `<Category>` elements, in document order.
    #[serde(rename = "Category", default)]
    pub categories: Vec<Category>,
}

/// `<Category name="...">`: one log category.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Category {
    /// `name`: what `fmi2SetDebugLogging` takes in its `categories` argument.
    #[serde(rename = "@name")]
    pub name: String,
    /// `description`: what the category logs.
    #[serde(rename = "@description", default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
}

/// `<DefaultExperiment>`: the experiment a tool runs when the user sets none.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct DefaultExperiment {
    /// `startTime` (s).
    #[serde(rename = "@startTime", default, skip_serializing_if = "Option::is_none")]
    pub start_time: Option<f64>,
    /// `stopTime` (s).
    #[serde(rename = "@stopTime", default, skip_serializing_if = "Option::is_none")]
    pub stop_time: Option<f64>,
    /// `tolerance`: the relative tolerance for the FMU's own solvers.
    #[serde(rename = "@tolerance", default, skip_serializing_if = "Option::is_none")]
    pub tolerance: Option<f64>,
    /// `stepSize`: the default communication step (s).
    #[serde(rename = "@stepSize", default, skip_serializing_if = "Option::is_none")]
    pub step_size: Option<f64>,
}

/// `<ModelVariables>`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ModelVariables {
    /// The `<ScalarVariable>` elements, in document order (index 1 first).
    #[serde(rename = "ScalarVariable", default)]
    pub variables: Vec<ScalarVariable>,
}

/// `<ScalarVariable>` with exactly one of the type elements set.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ScalarVariable {
    /// `name`: unique among the description's variables.
    #[serde(rename = "@name")]
    pub name: String,
    /// `valueReference`: the handle `fmi2Get*`/`fmi2Set*` take for this variable, within its
    /// base type (variables of one type that share it are aliases).
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    /// `description`.
    #[serde(rename = "@description", default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    /// `causality` (FMI 2.0 default: local).
    #[serde(rename = "@causality", default)]
    pub causality: Causality,
    /// `variability` (FMI 2.0 default: continuous).
    #[serde(rename = "@variability", default)]
    pub variability: Variability,
    /// `initial`; absent means the standard's default for the causality and variability.
    #[serde(rename = "@initial", default, skip_serializing_if = "Option::is_none")]
    pub initial: Option<Initial>,
    /// The `<Real>` child, when the variable is a Real.
    #[serde(rename = "Real", default, skip_serializing_if = "Option::is_none")]
    pub real: Option<RealType>,
    /// The `<Integer>` child, when the variable is an Integer.
    #[serde(rename = "Integer", default, skip_serializing_if = "Option::is_none")]
    pub integer: Option<IntegerType>,
    /// The `<Boolean>` child, when the variable is a Boolean.
    #[serde(rename = "Boolean", default, skip_serializing_if = "Option::is_none")]
    pub boolean: Option<BooleanType>,
    /// The `<String>` child, when the variable is a String.
    #[serde(rename = "String", default, skip_serializing_if = "Option::is_none")]
    pub string: Option<StringType>,
    /// The `<Enumeration>` child, when the variable is an enumeration: the same attributes
    /// as an Integer, with `declaredType` naming the enumeration's `SimpleType`.
    #[serde(rename = "Enumeration", default, skip_serializing_if = "Option::is_none")]
    pub enumeration: Option<IntegerType>,
}

impl ScalarVariable {
    /// The variable's base type; `None` when the element has no type child (invalid FMI).
    pub fn var_type(&self) -> Option<VarType> {
        if self.real.is_some() {
            Some(VarType::Real)
        } else if self.integer.is_some() {
            Some(VarType::Integer)
        } else if self.boolean.is_some() {
            Some(VarType::Boolean)
        } else if self.string.is_some() {
            Some(VarType::String)
        } else if self.enumeration.is_some() {
            Some(VarType::Enumeration)
        } else {
            None
        }
    }

    /// The start value as text, as written in the XML.
    pub fn start_text(&self) -> Option<String> {
        if let Some(r) = &self.real {
            return r.start.map(|v| format!("{v}"));
        }
        if let Some(i) = self.integer.as_ref().or(self.enumeration.as_ref()) {
            return i.start.map(|v| v.to_string());
        }
        if let Some(b) = &self.boolean {
            return b.start.map(|v| v.to_string());
        }
        self.string.as_ref().and_then(|s| s.start.clone())
    }

    /// The `unit` of a Real variable (`None` for other types or when it has none).
    pub fn unit(&self) -> Option<&str> {
        self.real.as_ref().and_then(|r| r.unit.as_deref())
    }
}

/// `<Real>` inside a `ScalarVariable`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct RealType {
    /// `declaredType`: the `SimpleType` the variable is declared with.
    #[serde(rename = "@declaredType", default, skip_serializing_if = "Option::is_none")]
    pub declared_type: Option<String>,
    /// `unit`: one of the `UnitDefinitions`' units, e.g. `"rad"`.
    #[serde(rename = "@unit", default, skip_serializing_if = "Option::is_none")]
    pub unit: Option<String>,
    /// `min`: the smallest value the variable may take, in `unit`.
    #[serde(rename = "@min", default, skip_serializing_if = "Option::is_none")]
    pub min: Option<f64>,
    /// `max`: the largest value the variable may take, in `unit`.
    #[serde(rename = "@max", default, skip_serializing_if = "Option::is_none")]
    pub max: Option<f64>,
    /// `nominal`: the value's typical magnitude, for scaling.
    #[serde(rename = "@nominal", default, skip_serializing_if = "Option::is_none")]
    pub nominal: Option<f64>,
    /// `start`: the initial or guess value, in `unit`.
    #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
    pub start: Option<f64>,
    /// `derivative`: for a state derivative, the 1-based `ModelVariables` index of the
    /// variable it is the derivative of.
    #[serde(rename = "@derivative", default, skip_serializing_if = "Option::is_none")]
    pub derivative: Option<u32>,
}

/// `<Integer>` inside a `ScalarVariable`; also the attributes of `<Enumeration>`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct IntegerType {
    /// `declaredType`: the `SimpleType` the variable is declared with (required for an
    /// enumeration).
    #[serde(rename = "@declaredType", default, skip_serializing_if = "Option::is_none")]
    pub declared_type: Option<String>,
    /// `min`: the smallest value the variable may take.
    #[serde(rename = "@min", default, skip_serializing_if = "Option::is_none")]
    pub min: Option<i32>,
    /// `max`: the largest value the variable may take.
    #[serde(rename = "@max", default, skip_serializing_if = "Option::is_none")]
    pub max: Option<i32>,
    /// `start`: the initial or guess value.
    #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
    pub start: Option<i32>,
}

/// `<Boolean>` inside a `ScalarVariable`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct BooleanType {
    /// `start`: the initial or guess value.
    #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
    pub start: Option<bool>,
}

/// `<String>` inside a `ScalarVariable`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct StringType {
    /// `start`: the initial or guess value.
    #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
    pub start: Option<String>,
}

/// `<ModelStructure>`: which variables are outputs, derivatives and initial unknowns, and
/// what they depend on.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ModelStructure {
    /// `<Outputs>`: one `<Unknown>` per output variable.
    #[serde(rename = "Outputs", default, skip_serializing_if = "Option::is_none")]
    pub outputs: Option<Unknowns>,
    /// `<Derivatives>`: one `<Unknown>` per state derivative.
    #[serde(rename = "Derivatives", default, skip_serializing_if = "Option::is_none")]
    pub derivatives: Option<Unknowns>,
    /// `<InitialUnknowns>`: the variables computed in Initialization Mode.
    #[serde(rename = "InitialUnknowns", default, skip_serializing_if = "Option::is_none")]
    pub initial_unknowns: Option<Unknowns>,
}

/// A list of `<Unknown>` elements (`<Outputs>`, `<Derivatives>` or `<InitialUnknowns>`).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Unknowns {
    /// The `<Unknown>` elements, in document order.
    #[serde(rename = "Unknown", default)]
    pub unknowns: Vec<Unknown>,
}

/// `<Unknown index="..." dependencies="...">`: indices are 1-based positions in ModelVariables.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Unknown {
    /// `index`: the 1-based position of the unknown in `ModelVariables`.
    #[serde(rename = "@index")]
    pub index: u32,
    /// `None`: the attribute is absent, meaning "depends on all knowns".
    #[serde(
        rename = "@dependencies",
        default,
        skip_serializing_if = "Option::is_none",
        with = "index_list"
    )]
    pub dependencies: Option<Vec<u32>>,
    /// `dependenciesKind`: how the unknown depends on each entry of `dependencies`
    /// (`"dependent"`, `"constant"`, `"fixed"`, `"tunable"` or `"discrete"`), as one
    /// whitespace-separated list.
    #[serde(rename = "@dependenciesKind", default, skip_serializing_if = "Option::is_none")]
    pub dependencies_kind: Option<String>,
}

/// Whitespace-separated index lists, as FMI writes them in attributes.
mod index_list {
    use serde::{Deserialize, Deserializer, Serializer};

    pub fn serialize<S: Serializer>(v: &Option<Vec<u32>>, s: S) -> Result<S::Ok, S::Error> {
        match v {
            Some(list) => {
                let text: Vec<String> = list.iter().map(|i| i.to_string()).collect();
                s.serialize_str(&text.join(" "))
            }
            None => s.serialize_none(),
        }
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Option<Vec<u32>>, D::Error> {
        let text: Option<String> = Option::deserialize(d)?;
        match text {
            None => Ok(None),
            Some(t) => t
                .split_whitespace()
                .map(|w| {
                    w.parse::<u32>().map_err(|_| {
                        serde::de::Error::custom(format!("dependency index {w:?} is not a number"))
                    })
                })
                .collect::<Result<Vec<_>, _>>()
                .map(Some),
        }
    }
}

impl ModelDescription {
    /// Parses a `modelDescription.xml` document.
    pub fn parse(xml: &str) -> Result<Self, Error> {
        error::check_well_formed(xml)?;
        let md: ModelDescription =
            quick_xml::de::from_str(xml).map_err(|e| Error::Schema { message: e.to_string() })?;
        md.check()?;
        Ok(md)
    }

    /// Reads and parses a file; errors name the file.
    pub fn from_file(path: &std::path::Path) -> Result<Self, Error> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| Error::Io { path: path.display().to_string(), message: e.to_string() })?;
        Self::parse(&text).map_err(|e| e.in_file(path))
    }

    /// Consistency rules a parser must enforce beyond XML shape.
    fn check(&self) -> Result<(), Error> {
        let n = self.model_variables.variables.len() as u32;
        let mut seen = std::collections::BTreeMap::new();
        for (i, v) in self.model_variables.variables.iter().enumerate() {
            if v.var_type().is_none() {
                return Err(Error::Schema {
                    message: format!("ScalarVariable {:?} has no type element", v.name),
                });
            }
            if let Some(prev) = seen.insert(v.name.as_str(), i) {
                return Err(Error::Schema {
                    message: format!(
                        "ScalarVariable name {:?} appears twice (positions {} and {})",
                        v.name,
                        prev + 1,
                        i + 1
                    ),
                });
            }
        }
        let lists = [
            ("Outputs", &self.model_structure.outputs),
            ("Derivatives", &self.model_structure.derivatives),
            ("InitialUnknowns", &self.model_structure.initial_unknowns),
        ];
        for (what, list) in lists {
            for u in list.iter().flat_map(|l| &l.unknowns) {
                let deps = u.dependencies.iter().flatten();
                for idx in std::iter::once(&u.index).chain(deps) {
                    if *idx == 0 || *idx > n {
                        return Err(Error::Schema {
                            message: format!(
                                "ModelStructure/{what}: index {idx} is outside 1..={n}"
                            ),
                        });
                    }
                }
            }
        }
        Ok(())
    }

    /// Renders the document, two-space indented, with an XML declaration.
    pub fn to_xml(&self) -> Result<String, Error> {
        let mut body = String::new();
        let mut ser = quick_xml::se::Serializer::new(&mut body);
        ser.indent(' ', 2);
        self.serialize(ser).map_err(|e| Error::Schema { message: e.to_string() })?;
        Ok(format!("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n"))
    }

    /// The items of the enumeration a variable declares (`None` for other variables, or when
    /// its declared type is not defined).
    pub fn enumeration_items(&self, v: &ScalarVariable) -> Option<&[EnumerationItem]> {
        let name = v.enumeration.as_ref()?.declared_type.as_deref()?;
        let types = self.type_definitions.as_ref()?;
        let t = types.types.iter().find(|t| t.name == name)?;
        t.enumeration.as_ref().map(|e| e.items.as_slice())
    }

    /// The variable with this name.
    pub fn variable(&self, name: &str) -> Option<&ScalarVariable> {
        self.model_variables.variables.iter().find(|v| v.name == name)
    }

    /// The variable at a 1-based ModelStructure index.
    pub fn by_index(&self, index: u32) -> Option<&ScalarVariable> {
        index.checked_sub(1).and_then(|i| self.model_variables.variables.get(i as usize))
    }

    /// Outputs (by name) that depend directly on inputs, with those inputs' names: the
    /// direct-feedthrough edges a master must order. An absent `dependencies` attribute means
    /// "may depend on every input".
    pub fn feedthrough(&self) -> Vec<(String, Vec<String>)> {
        let inputs: Vec<&ScalarVariable> = self
            .model_variables
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Input)
            .collect();
        let mut out = Vec::new();
        for u in self.model_structure.outputs.iter().flat_map(|l| &l.unknowns) {
            let Some(var) = self.by_index(u.index) else { continue };
            let deps: Vec<String> = match &u.dependencies {
                None => inputs.iter().map(|v| v.name.clone()).collect(),
                Some(list) => list
                    .iter()
                    .filter_map(|i| self.by_index(*i))
                    .filter(|v| v.causality == Causality::Input)
                    .map(|v| v.name.clone())
                    .collect(),
            };
            if !deps.is_empty() {
                out.push((var.name.clone(), deps));
            }
        }
        out
    }
}
