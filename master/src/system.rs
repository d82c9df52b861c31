//! A scenario checked against its FMUs' model descriptions: every connection and parameter
//! resolved to variable indices, with types and causalities validated.

use crate::error::Error;
use crate::modeldesc::{Causality, ModelInfo, Value, VarType, Variability};
use crate::ssp::{ConnectionDecl, LinearTransformation, Scenario};
use std::path::PathBuf;
use std::sync::Arc;

/// `file:line`, or just `file` for declarations made without a document (line 0).
fn at(file: &str, line: usize) -> String {
    if line == 0 {
        file.to_string()
    } else {
        format!("{file}:{line}")
    }
}

/// A variable of the system: component index and index into its model's variables.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct VarRef {
    /// The component's index in [`System::components`].
    pub comp: usize,
    /// The variable's index in its model's variables.
    pub var: usize,
}

#[derive(Clone, Debug)]
/// A component of the system: an FMU instance with its model description.
pub struct Component {
    /// The component's (flattened) name.
    pub name: String,
    /// Its FMU file.
    pub path: PathBuf,
    /// Shared: a run's copy of the system (its parameters applied) does not copy the models.
    pub model: Arc<ModelInfo>,
}

#[derive(Clone, Debug)]
/// A connection between two variables, resolved.
pub struct Connection {
    /// The output the value comes from.
    pub from: VarRef,
    /// The input (or parameter) it goes to.
    pub to: VarRef,
    /// The connection's linear transformation, when it has one.
    pub transform: Option<LinearTransformation>,
    /// Base type (Enumeration exchanged as Integer).
    pub ty: VarType,
}

#[derive(Clone, Debug)]
/// A parameter value for one variable, precedence applied.
pub struct Parameter {
    /// The variable.
    pub var: VarRef,
    /// Its value.
    pub value: Value,
    /// Where the value came from, for messages.
    pub origin: String,
}

#[derive(Clone, Debug, Default)]
/// A scenario resolved against its FMUs' model descriptions and checked: what a run is made from.
pub struct System {
    /// Every component.
    pub components: Vec<Component>,
    /// Every connection.
    pub connections: Vec<Connection>,
    /// Final values (precedence applied), in first-binding order.
    pub parameters: Vec<Parameter>,
    /// Suspicious but valid things (differing units on a connection).
    pub warnings: Vec<String>,
}

impl System {
    /// The model-description entry of `r`.
    pub fn var(&self, r: VarRef) -> &crate::modeldesc::Variable {
        &self.components[r.comp].model.variables[r.var]
    }

    /// `component.variable` of `r`.
    pub fn var_name(&self, r: VarRef) -> String {
        format!("{}.{}", self.components[r.comp].name, self.var(r).name)
    }

    /// The index of the component called `name`.
    pub fn component_index(&self, name: &str) -> Option<usize> {
        self.components.iter().position(|c| c.name == name)
    }

    /// Looks up `component.variable` (the component name is the longest matching prefix, so
    /// variable names may contain dots).
    pub fn lookup(&self, qualified: &str) -> Option<VarRef> {
        let mut best: Option<VarRef> = None;
        let mut best_len = 0;
        for (ci, c) in self.components.iter().enumerate() {
            if qualified.len() > c.name.len() + 1
                && qualified.starts_with(&c.name)
                && qualified.as_bytes()[c.name.len()] == b'.'
                && c.name.len() >= best_len
            {
                if let Some((vi, _)) = c.model.variable(&qualified[c.name.len() + 1..]) {
                    best = Some(VarRef { comp: ci, var: vi });
                    best_len = c.name.len();
                }
            }
        }
        best
    }

    /// Checks a parameter assignment and adds it, replacing an earlier value for the same
    /// variable (later bindings win).
    pub fn assign(
        &mut self,
        component: &str,
        variable: &str,
        value: &Value,
        origin: &str,
    ) -> Result<(), Error> {
        let ci = self.component_index(component).ok_or_else(|| {
            Error::scenario(
                origin,
                format!("parameter {component}.{variable}: no component named \"{component}\""),
            )
        })?;
        let (vi, v) = self.components[ci].model.variable(variable).ok_or_else(|| {
            Error::scenario(
                origin,
                format!(
                    "parameter {component}.{variable}: {component} has no variable \"{variable}\""
                ),
            )
        })?;
        if !matches!(v.causality, Causality::Parameter | Causality::Input)
            || v.variability == Variability::Constant
        {
            return Err(Error::scenario(
                origin,
                format!(
                    "parameter {component}.{variable}: a {} {} variable cannot be set",
                    v.variability,
                    v.causality.name()
                ),
            ));
        }
        let value = value.coerce(v.ty).ok_or_else(|| {
            Error::scenario(
                origin,
                format!(
                    "parameter {component}.{variable}: value {value} ({}) does not fit the variable's type {}",
                    value.var_type().name(),
                    v.ty.name()
                ),
            )
        })?;
        let var = VarRef { comp: ci, var: vi };
        match self.parameters.iter_mut().find(|p| p.var == var) {
            Some(p) => {
                p.value = value;
                p.origin = origin.to_string();
            }
            None => self.parameters.push(Parameter { var, value, origin: origin.to_string() }),
        }
        Ok(())
    }

    /// Resolves a scenario. `models[i]` is the model description of `scenario.components[i]`
    /// (owned, or shared with the loaded FMU).
    pub fn resolve<M: Into<Arc<ModelInfo>>>(
        scenario: &Scenario,
        models: Vec<M>,
    ) -> Result<System, Error> {
        let mut sys = System {
            components: scenario
                .components
                .iter()
                .zip(models)
                .map(|(c, m)| Component {
                    name: c.name.clone(),
                    path: c.path.clone(),
                    model: m.into(),
                })
                .collect(),
            ..Default::default()
        };
        sys.check_connectors(scenario)?;
        for c in &scenario.connections {
            sys.connect(c, &at(&scenario.file, c.line))?;
        }
        for p in &scenario.parameters {
            sys.assign(&p.component, &p.variable, &p.value, &p.origin)?;
        }
        Ok(sys)
    }

    /// Declared connectors must exist in the FMU with the declared type.
    fn check_connectors(&self, scenario: &Scenario) -> Result<(), Error> {
        for (ci, decl) in scenario.components.iter().enumerate() {
            for con in &decl.connectors {
                // Formatted only for an error: a packed SSD declares every variable.
                let at = || at(&scenario.file, con.line);
                let (_, v) = self.components[ci].model.variable(&con.name).ok_or_else(|| {
                    Error::scenario(
                        at(),
                        format!(
                            "component {}: connector {} is not a variable of {}",
                            decl.name, con.name, decl.source
                        ),
                    )
                })?;
                match con.ty {
                    Some(ty) if ty.base() != v.ty.base() => {
                        return Err(Error::scenario(
                            at(),
                            format!(
                                "component {}: connector {} is declared {} but the FMU's variable is {}",
                                decl.name,
                                con.name,
                                ty.name(),
                                v.ty.name()
                            ),
                        ))
                    }
                    _ => {}
                }
            }
        }
        Ok(())
    }

    /// `element.connector` of a connection, as a variable of the system.
    fn endpoint(&self, elem: &str, conn: &str, at: &str) -> Result<VarRef, Error> {
        let ci = self.component_index(elem).ok_or_else(|| {
            Error::scenario(at, format!("connection refers to an unknown component \"{elem}\""))
        })?;
        let (vi, _) = self.components[ci].model.variable(conn).ok_or_else(|| {
            Error::scenario(
                at,
                format!("connection refers to an unknown connector \"{conn}\" of component {elem}"),
            )
        })?;
        Ok(VarRef { comp: ci, var: vi })
    }

    /// Checks one connection (causalities, types, transformation, a single driver) and adds it;
    /// a unit mismatch without a transformation is a warning.
    fn connect(&mut self, c: &ConnectionDecl, at: &str) -> Result<(), Error> {
        let from = self.endpoint(&c.start_element, &c.start_connector, at)?;
        let to = self.endpoint(&c.end_element, &c.end_connector, at)?;
        self.check_causalities(from, to, at)?;
        let (fv, tv) = (self.var(from), self.var(to));
        if fv.ty.base() != tv.ty.base() {
            return Err(Error::scenario(
                at,
                format!(
                    "mismatched types: {} is {} but {} is {}",
                    self.var_name(from),
                    fv.ty.name(),
                    self.var_name(to),
                    tv.ty.name()
                ),
            ));
        }
        if c.transform.is_some() && fv.ty != VarType::Real {
            return Err(Error::scenario(
                at,
                format!(
                    "ssc:LinearTransformation on {} → {}: only Real connections can be transformed",
                    self.var_name(from),
                    self.var_name(to)
                ),
            ));
        }
        if let Some(prev) = self.connections.iter().find(|k| k.to == to) {
            return Err(Error::scenario(
                at,
                format!(
                    "{} is driven twice (by {} and {})",
                    self.var_name(to),
                    self.var_name(prev.from),
                    self.var_name(from)
                ),
            ));
        }
        let ty = fv.ty.base();
        if let (Some(fu), Some(tu)) = (&fv.unit, &tv.unit) {
            if fu != tu && c.transform.is_none() {
                let w = format!(
                    "{at}: {} is in {fu} but {} is in {tu}; cosim-master does not convert units (add an ssc:LinearTransformation)",
                    self.var_name(from),
                    self.var_name(to)
                );
                self.warnings.push(w);
            }
        }
        self.connections.push(Connection { from, to, transform: c.transform, ty });
        Ok(())
    }

    /// A connection goes from an output or (calculated) parameter to an input or parameter.
    fn check_causalities(&self, from: VarRef, to: VarRef, at: &str) -> Result<(), Error> {
        let (fv, tv) = (self.var(from), self.var(to));
        if !matches!(
            fv.causality,
            Causality::Output | Causality::CalculatedParameter | Causality::Parameter
        ) {
            return Err(Error::scenario(
                at,
                format!("connection source {} is {} {} variable; expected an output or (calculated) parameter", self.var_name(from), crate::error::article(fv.causality.name()), fv.causality.name()),
            ));
        }
        if !matches!(tv.causality, Causality::Input | Causality::Parameter) {
            return Err(Error::scenario(
                at,
                format!(
                    "connection target {} is {} {} variable; expected an input or parameter",
                    self.var_name(to),
                    crate::error::article(tv.causality.name()),
                    tv.causality.name()
                ),
            ));
        }
        // A fixed parameter is set once, in initialization mode: from a (calculated)
        // parameter that is all there is, from an output it would silently never follow.
        let fixed = tv.causality == Causality::Parameter && tv.variability == Variability::Fixed;
        if fixed && fv.causality == Causality::Output {
            return Err(Error::scenario(
                at,
                format!(
                    "connection {} → {}: the target is a fixed parameter, set once before the \
                     run, but the source is an output that changes during it (connect an input, \
                     or set the parameter with a parameter binding)",
                    self.var_name(from),
                    self.var_name(to)
                ),
            ));
        }
        Ok(())
    }
}
