//! The variable table: the single hand-written description of a model's interface.
//!
//! A model builds one [`ModelSpec`] with [`SpecBuilder`]. Runtime dispatch (get/set by value
//! reference), the GUID, `modelDescription.xml` and the HTML documentation are all derived from
//! it, so they cannot disagree.

use std::borrow::Cow;

/// Value reference. In exo-cosim a value reference is the variable's index in the table.
pub type Vr = u32;

/// The FMI kinds and the value type are the `model-description` crate's, shared with the
/// master.
pub use model_description::{Causality, Initial, Value, Variability};

/// An FMI 2.0 enumeration type: a mode parameter's named values. Declared once as a `static`
/// and referred to by every variable of that type; `modelDescription.xml` carries it in
/// `TypeDefinitions` and the variable as `<Enumeration declaredType=...>`.
#[derive(Debug, PartialEq, Eq)]
pub struct Enumeration {
    /// The type's name in `TypeDefinitions` (for example `"exo.Engine"`).
    pub name: &'static str,
    /// The type's `description` in `TypeDefinitions`.
    pub description: &'static str,
    /// The named values, in the order `<Item>`s are written.
    pub items: &'static [EnumItem],
}

/// One named value of an [`Enumeration`].
#[derive(Debug, PartialEq, Eq)]
pub struct EnumItem {
    /// The item's name in `<Item name=...>` (for example `"rapier"`).
    pub name: &'static str,
    /// The Integer the item travels as through `fmi2SetInteger`/`fmi2GetInteger`.
    pub value: i32,
    /// What choosing the item does.
    pub description: &'static str,
}

impl Enumeration {
    /// The item with this value.
    pub fn item(&self, value: i32) -> Option<&EnumItem> {
        self.items.iter().find(|i| i.value == value)
    }

    /// "0 native, 1 rapier": the items as text, for messages and documentation.
    pub fn items_text(&self) -> String {
        let items: Vec<String> =
            self.items.iter().map(|i| format!("{} {}", i.value, i.name)).collect();
        items.join(", ")
    }
}

/// One row of the variable table.
#[derive(Clone, Debug)]
pub struct VarDef {
    /// The `ScalarVariable` name, unique in the table.
    pub name: String,
    /// The value reference: the variable's index in [`ModelSpec::variables`].
    pub vr: Vr,
    /// The `ScalarVariable` description, for users: the declaration's own text where it has no
    /// placeholder (no copy per variable), the filled template otherwise.
    pub description: Cow<'static, str>,
    /// What the variable is for (parameter, input, output, ...).
    pub causality: Causality,
    /// When the variable may change; parameters set after initialization must be
    /// [`Variability::Tunable`].
    pub variability: Variability,
    /// How the variable gets its initial value; `None` leaves the FMI 2.0 default.
    pub initial: Option<Initial>,
    /// Start value; its variant fixes the variable's type.
    pub start: Value,
    /// The unit of a Real (FMI unit name, e.g. `"rad"`, `"N.m"`); collected into
    /// `UnitDefinitions`.
    pub unit: Option<Cow<'static, str>>,
    /// The declared `min` (inclusive), in `unit`; `fmi2Set*` refuses smaller values.
    pub min: Option<f64>,
    /// The declared `max` (inclusive), in `unit`; `fmi2Set*` refuses larger values.
    pub max: Option<f64>,
    /// For outputs: the inputs this output depends on directly (direct feedthrough).
    pub depends_on: Vec<Vr>,
    /// For Integer variables of an enumeration type: the type (its items are the only values).
    pub enumeration: Option<&'static Enumeration>,
    /// For outputs: at initialization the variable depends on every known (every exact
    /// parameter and every input), so its `<InitialUnknowns>` entry lists none (FMI 2.0's
    /// "depends on all knowns") instead of every parameter one by one.
    pub initial_depends_on_all: bool,
}

impl VarDef {
    /// Checks a value an importer sets against the declared range (inclusive, as FMI 2.0
    /// defines `min` and `max`) and, for an enumeration, against its items. The message names
    /// the variable, the value and the range.
    pub fn check_range(&self, v: &Value) -> Result<(), String> {
        let x = match v {
            Value::Real(x) => *x,
            Value::Integer(i) => {
                if let Some(e) = self.enumeration {
                    if e.item(*i).is_none() {
                        return Err(format!(
                            "{} = {i} is not a value of the enumeration {} ({})",
                            self.name,
                            e.name,
                            e.items_text()
                        ));
                    }
                }
                f64::from(*i)
            }
            _ => return Ok(()),
        };
        let inside = self.min.is_none_or(|lo| x >= lo) && self.max.is_none_or(|hi| x <= hi);
        if !inside {
            return Err(format!(
                "{} = {} is outside its declared range {}",
                self.name,
                short(x),
                self.range_text()
            ));
        }
        Ok(())
    }

    /// "[lo, hi]", "[lo, inf)", "(-inf, hi]": the declared range in messages.
    pub fn range_text(&self) -> String {
        let lo = self.min.map_or("(-inf".to_string(), |x| format!("[{}", short(x)));
        let hi = self.max.map_or("inf)".to_string(), |x| format!("{}]", short(x)));
        format!("{lo}, {hi}")
    }

    /// Whether the FMI 2.0 rules let `modelDescription.xml` carry a start value for this variable.
    pub fn has_start(&self) -> bool {
        !matches!(self.initial, Some(Initial::Calculated))
            && self.causality != Causality::Independent
    }
}

/// Static facts about a model besides its variables.
#[derive(Clone, Debug)]
pub struct ModelInfo {
    /// `modelName` in `modelDescription.xml`.
    pub model_name: String,
    /// The C symbol prefix and the shared library's file name.
    pub model_identifier: String,
    /// One line on what the model is: the description's `description` attribute and the
    /// documentation page's lead.
    pub description: String,
    /// `author` in `modelDescription.xml`.
    pub author: String,
    /// The model's version, `version` in `modelDescription.xml`.
    pub version: String,
    /// Whether the model reads files from the FMU's `resources/` folder (see
    /// [`crate::Env::resources`]). Informational: the layer passes the folder either way.
    pub needs_resources: bool,
    /// `DefaultExperiment` `startTime` (s).
    pub default_start: f64,
    /// `DefaultExperiment` `stopTime` (s).
    pub default_stop: f64,
    /// `DefaultExperiment` `stepSize`: the communication step the model is meant for (s).
    pub default_step: f64,
    /// Free-form paragraphs for the generated documentation page (HTML-escaped on output).
    pub documentation: Vec<String>,
}

/// The full interface of a model.
#[derive(Clone, Debug)]
pub struct ModelSpec {
    /// Everything about the model besides its variables.
    pub info: ModelInfo,
    /// Every variable, indexed by value reference.
    pub variables: Vec<VarDef>,
    /// Derived from everything above; changes whenever the interface changes.
    pub guid: String,
}

impl ModelSpec {
    /// The variable with value reference `vr`, if there is one.
    pub fn var(&self, vr: Vr) -> Option<&VarDef> {
        self.variables.get(vr as usize)
    }

    /// The variable called `name`, if there is one.
    pub fn by_name(&self, name: &str) -> Option<&VarDef> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// Value reference of a variable by name. Panics when absent: for model code that looks up
    /// its own table once at start-up, where absence is a programming error caught by tests.
    pub fn vr(&self, name: &str) -> Vr {
        self.by_name(name)
            .unwrap_or_else(|| panic!("no variable named {name} in {}", self.info.model_name))
            .vr
    }
}

/// Numbers in messages and in the generated documentation: `1e308`, not 309 digits.
pub use model_description::short_number as short;

/// Builds a [`ModelSpec`]; value references are assigned in declaration order.
pub struct SpecBuilder {
    info: ModelInfo,
    vars: Vec<VarDef>,
    /// A hash of every name declared so far: a new name is compared with the others only when
    /// its hash was seen (the human FMU's 2,000 variables made the plain scan quadratic).
    name_hashes: std::collections::HashSet<u64, std::hash::BuildHasherDefault<Spread>>,
}

/// A name's hash for [`SpecBuilder::name_hashes`] (XXH3, already the GUID's digest: a few
/// instructions for a short name, where SipHash took a tenth of the table's build).
fn name_hash(name: &str) -> u64 {
    twox_hash::XxHash3_64::oneshot(name.as_bytes())
}

/// The set's hasher over [`name_hash`]es, which are already well spread: the hash itself.
#[derive(Default)]
struct Spread(u64);

impl std::hash::Hasher for Spread {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        // Only `u64`s are hashed; fold any other bytes in all the same.
        for b in bytes {
            self.0 = self.0.rotate_left(8) ^ u64::from(*b);
        }
    }
    fn write_u64(&mut self, h: u64) {
        self.0 = h;
    }
}

/// Handle to the row just added, to refine it.
pub struct VarBuilder<'a> {
    def: &'a mut VarDef,
}

impl<'a> VarBuilder<'a> {
    /// Sets the unit of a Real (FMI unit name, e.g. `"rad/s"`).
    pub fn unit(self, unit: &str) -> Self {
        self.def.unit = Some(Cow::Owned(unit.to_string()));
        self
    }
    /// Sets the unit of a Real from a declaration's text, without a copy.
    pub(crate) fn unit_text(self, unit: &'static str) -> Self {
        self.def.unit = Some(Cow::Borrowed(unit));
        self
    }
    /// Declares the smallest value the variable takes (inclusive); the layer enforces it.
    pub fn min(self, v: f64) -> Self {
        self.def.min = Some(v);
        self
    }
    /// Declares the largest value the variable takes (inclusive); the layer enforces it.
    pub fn max(self, v: f64) -> Self {
        self.def.max = Some(v);
        self
    }
    /// `min(lo)` and `max(hi)`.
    pub fn range(self, lo: f64, hi: f64) -> Self {
        self.min(lo).max(hi)
    }
    /// Makes an Integer variable an enumeration: its items are the only values it takes, and
    /// its range is theirs.
    pub fn enumeration(self, e: &'static Enumeration) -> Self {
        let start = match self.def.start {
            Value::Integer(i) => i,
            _ => panic!("enumeration {} on {}, which is not an Integer", e.name, self.def.name),
        };
        assert!(
            e.item(start).is_some(),
            "start {start} of {} is not an item of {}",
            self.def.name,
            e.name
        );
        let lo = e.items.iter().map(|i| i.value).min().expect("an enumeration has items");
        let hi = e.items.iter().map(|i| i.value).max().expect("an enumeration has items");
        self.def.enumeration = Some(e);
        self.range(f64::from(lo), f64::from(hi))
    }
    /// Declares direct feedthrough from these inputs (outputs only).
    pub fn depends_on(self, inputs: &[Vr]) -> Self {
        self.def.depends_on = inputs.to_vec();
        self
    }
    /// Declares that at initialization the output depends on every known: every exact
    /// parameter and every input (see [`VarDef::initial_depends_on_all`]).
    pub fn initially_depends_on_all(self) -> Self {
        self.def.initial_depends_on_all = true;
        self
    }
    /// Overrides the variability the causality implies (for example [`Variability::Tunable`]
    /// for a parameter that may change between steps).
    pub fn variability(self, v: Variability) -> Self {
        self.def.variability = v;
        self
    }
    /// Overrides the `initial` attribute the causality implies.
    pub fn initial(self, i: Initial) -> Self {
        self.def.initial = Some(i);
        self
    }
    /// The value reference the row was given.
    pub fn vr(&self) -> Vr {
        self.def.vr
    }
}

impl SpecBuilder {
    /// An empty table for the model `info` describes.
    pub fn new(info: ModelInfo) -> Self {
        SpecBuilder { info, vars: Vec::new(), name_hashes: Default::default() }
    }

    /// Makes room for `rows` more rows at once (a declared struct reserves its rows).
    pub fn reserve(&mut self, rows: usize) {
        self.vars.reserve(rows);
        self.name_hashes.reserve(rows);
    }

    /// Adds a row; `name` and `description` are moved in (a declaration hands over the name it
    /// formatted and, where it has no placeholder, its own static description).
    pub(crate) fn push(
        &mut self,
        name: String,
        causality: Causality,
        start: Value,
        description: Cow<'static, str>,
    ) -> VarBuilder<'_> {
        let seen = !self.name_hashes.insert(name_hash(&name));
        assert!(
            !(seen && self.vars.iter().any(|v| v.name == name)),
            "duplicate variable name {name}"
        );
        let continuous = matches!(start, Value::Real(_));
        let (variability, initial) = match causality {
            Causality::Parameter => (Variability::Fixed, Some(Initial::Exact)),
            Causality::CalculatedParameter => (Variability::Fixed, Some(Initial::Calculated)),
            Causality::Input => {
                (if continuous { Variability::Continuous } else { Variability::Discrete }, None)
            }
            Causality::Output => (
                if continuous { Variability::Continuous } else { Variability::Discrete },
                Some(Initial::Calculated),
            ),
            Causality::Local => (
                if continuous { Variability::Continuous } else { Variability::Discrete },
                Some(Initial::Calculated),
            ),
            Causality::Independent => (Variability::Continuous, None),
        };
        let vr = self.vars.len() as Vr;
        self.vars.push(VarDef {
            name,
            vr,
            description,
            causality,
            variability,
            initial,
            start,
            unit: None,
            min: None,
            max: None,
            depends_on: Vec::new(),
            enumeration: None,
            initial_depends_on_all: false,
        });
        VarBuilder { def: self.vars.last_mut().expect("just pushed") }
    }

    /// A fixed parameter (set before or during initialization).
    pub fn parameter(&mut self, name: &str, start: Value, description: &str) -> VarBuilder<'_> {
        self.push(
            name.to_string(),
            Causality::Parameter,
            start,
            Cow::Owned(description.to_string()),
        )
    }
    /// A parameter computed by the model during initialization.
    pub fn calculated_parameter(
        &mut self,
        name: &str,
        start: Value,
        description: &str,
    ) -> VarBuilder<'_> {
        self.push(
            name.to_string(),
            Causality::CalculatedParameter,
            start,
            Cow::Owned(description.to_string()),
        )
    }
    /// An input (continuous for a Real, discrete otherwise), set by the importer before steps.
    pub fn input(&mut self, name: &str, start: Value, description: &str) -> VarBuilder<'_> {
        self.push(name.to_string(), Causality::Input, start, Cow::Owned(description.to_string()))
    }
    /// An output; `start` gives its type and the value it holds before the model computes it.
    pub fn output(&mut self, name: &str, start: Value, description: &str) -> VarBuilder<'_> {
        self.push(name.to_string(), Causality::Output, start, Cow::Owned(description.to_string()))
    }
    /// A local variable: computed by the model, readable for inspection, not for connections.
    pub fn local(&mut self, name: &str, start: Value, description: &str) -> VarBuilder<'_> {
        self.push(name.to_string(), Causality::Local, start, Cow::Owned(description.to_string()))
    }

    /// The finished table, with its GUID. Panics on a start value outside its own range or a
    /// `depends_on` that names no input: errors in the model's source, caught by its tests.
    pub fn build(self) -> ModelSpec {
        let mut spec = ModelSpec { info: self.info, variables: self.vars, guid: String::new() };
        for v in &spec.variables {
            if let Err(e) = v.check_range(&v.start) {
                panic!("the start value is invalid: {e}");
            }
            for d in &v.depends_on {
                let dep = spec
                    .variables
                    .get(*d as usize)
                    .unwrap_or_else(|| panic!("{} depends on unknown value reference {d}", v.name));
                assert!(
                    dep.causality == Causality::Input,
                    "{} depends on {}, which is not an input",
                    v.name,
                    dep.name
                );
            }
        }
        spec.guid = spec.compute_guid();
        spec
    }
}

impl ModelSpec {
    /// The GUID: a fingerprint of everything the model description is rendered from (the
    /// model's information and every field of every variable, enumerations included) and of
    /// the description's format version, so that any change an importer could see in the XML
    /// changes it ([`crate::guid`]). Hashed from the table itself, not from the rendered XML: a
    /// table of a thousand variables renders to hundreds of kilobytes, which every process
    /// would otherwise render once at start-up.
    pub fn compute_guid(&self) -> String {
        crate::guid::of(&self.info, &self.variables)
    }
}

/// The facts of a model for the layer's unit tests.
#[cfg(test)]
pub(crate) fn test_info(name: &str) -> ModelInfo {
    ModelInfo {
        model_name: name.into(),
        model_identifier: name.into(),
        description: String::new(),
        author: String::new(),
        version: "0".into(),
        needs_resources: false,
        default_start: 0.0,
        default_stop: 1.0,
        default_step: 0.1,
        documentation: Vec::new(),
    }
}
