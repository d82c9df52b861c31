//! SSP 1.0: `.ssp` archives, `SystemStructure.ssd` and `.ssv` parameter sets, read into plain
//! data ([`Scenario`]). Nothing here knows the FMUs or the algorithm; [`crate::system`] checks
//! the scenario against the model descriptions.
//!
//! Parameter precedence (later overrides earlier): bindings of a component, then bindings of
//! the systems around it from the innermost to the root, each list in document order; the CLI's
//! `--parameter-set` and `--param` come after all of them.

pub mod writer;

use crate::error::Error;
use crate::modeldesc::{Value, VarType};
use std::collections::{HashMap, HashSet};
use std::path::{Path, PathBuf};
use xml_tree::Node;

#[derive(Clone, Copy, Debug, PartialEq)]
/// An SSP `LinearTransformation` of a connection: the end receives `factor · start + offset`.
pub struct LinearTransformation {
    /// The scale.
    pub factor: f64,
    /// The offset, in the end connector's unit.
    pub offset: f64,
}

#[derive(Clone, Debug, PartialEq)]
/// A component's `<Connector>` in the SSD.
pub struct ConnectorDecl {
    /// The variable's name in the FMU.
    pub name: String,
    /// Its kind as written (`input`, `output`, `parameter`, ...).
    pub kind: String,
    /// Its declared type, when the connector gives one.
    pub ty: Option<VarType>,
    /// Its unit, when given.
    pub unit: Option<String>,
    /// The line of the element, for messages.
    pub line: usize,
}

#[derive(Clone, Debug, PartialEq)]
/// A `<Component>` of the SSD: one FMU instance.
pub struct ComponentDecl {
    /// Flattened name: `sub.comp` for a component of nested system `sub`.
    pub name: String,
    /// As written in the SSD (`resources/exo.fmu`).
    pub source: String,
    /// Resolved against the scenario's base directory.
    pub path: PathBuf,
    /// Its declared connectors.
    pub connectors: Vec<ConnectorDecl>,
    /// The line of the element, for messages.
    pub line: usize,
}

#[derive(Clone, Debug, PartialEq)]
/// A `<Connection>` of the SSD, from an output to an input.
pub struct ConnectionDecl {
    /// The component the value comes from.
    pub start_element: String,
    /// Its connector (variable).
    pub start_connector: String,
    /// The component the value goes to.
    pub end_element: String,
    /// Its connector (variable).
    pub end_connector: String,
    /// The connection's linear transformation, when it has one.
    pub transform: Option<LinearTransformation>,
    /// The line of the element, for messages.
    pub line: usize,
}

/// One parameter value for `component.variable`, with where it came from (for messages).
#[derive(Clone, Debug, PartialEq)]
pub struct ParameterAssignment {
    /// The component's name.
    pub component: String,
    /// The variable's name.
    pub variable: String,
    /// The value.
    pub value: Value,
    /// Where it came from (`scenario.ssp/params.ssv:12`, `--param`).
    pub origin: String,
}

#[derive(Debug, Default)]
/// A scenario read from an SSP or SSD: the system's components, connections, parameter bindings and
/// default experiment.
pub struct Scenario {
    /// The scenario's name (the file name without extension).
    pub name: String,
    /// The SSD as named in messages (`scenario.ssp/SystemStructure.ssd`).
    pub file: String,
    /// The root system's name.
    pub system_name: String,
    /// Every component, nested systems flattened.
    pub components: Vec<ComponentDecl>,
    /// Every connection, between flattened names.
    pub connections: Vec<ConnectionDecl>,
    /// In precedence order: a later entry for the same variable wins.
    pub parameters: Vec<ParameterAssignment>,
    /// The default experiment's start time (s), when the SSD gives one.
    pub start_time: Option<f64>,
    /// Its stop time (s), when given.
    pub stop_time: Option<f64>,
    /// The communication step (s), when an annotation gives one.
    pub step_size: Option<f64>,
    /// Which annotation gave `step_size`.
    pub step_source: Option<String>,
    /// Warnings found while reading (e.g. two annotations disagree).
    pub warnings: Vec<String>,
    /// The files read besides the components' FMUs: the scenario and its `.ssv` files (paths
    /// inside an unpacked archive included), so that no output overwrites one.
    pub inputs: Vec<PathBuf>,
    /// Keeps an unpacked archive alive for as long as the scenario is used.
    pub unpacked: Option<tempfile::TempDir>,
}

fn num_attr(el: Node<'_>, name: &str, file: &str) -> Result<Option<f64>, Error> {
    match el.attr(name) {
        None => Ok(None),
        Some(s) => s.trim().parse::<f64>().map(Some).map_err(|_| Error::Xml {
            file: file.into(),
            line: el.line(),
            message: format!("attribute {name}=\"{s}\" of <{}> is not a number", el.name()),
        }),
    }
}

fn req_attr<'a>(el: Node<'a>, name: &str, file: &str) -> Result<&'a str, Error> {
    el.attr(name).ok_or_else(|| Error::Xml {
        file: file.into(),
        line: el.line(),
        message: format!("<{}> lacks the attribute {name}", el.name()),
    })
}

fn type_of(el: Node<'_>) -> Option<(VarType, Option<String>)> {
    el.children().find_map(|c| {
        let ty = match c.local_name() {
            "Real" => VarType::Real,
            "Integer" => VarType::Integer,
            "Boolean" => VarType::Boolean,
            "String" => VarType::String,
            "Enumeration" => VarType::Enumeration,
            _ => return None,
        };
        Some((ty, c.attr("unit").map(str::to_string)))
    })
}

/// Parameters as read: (name, value, line).
pub type ParameterValues = Vec<(String, Value, usize)>;

/// Reads the parameters of one `<ssv:ParameterSet>` as (name, value, line).
pub fn parameter_set(set: Node<'_>, file: &str) -> Result<ParameterValues, Error> {
    if set.local_name() != "ParameterSet" {
        return Err(Error::Xml {
            file: file.into(),
            line: set.line(),
            message: format!("expected <ssv:ParameterSet>, found <{}>", set.name()),
        });
    }
    let mut out = Vec::new();
    let Some(params) = set.child("Parameters") else { return Ok(out) };
    for p in params.children_named("Parameter") {
        let name = req_attr(p, "name", file)?.to_string();
        let Some(v) = p.children().next() else {
            return Err(Error::Xml {
                file: file.into(),
                line: p.line(),
                message: format!("parameter {name} has no value element"),
            });
        };
        let bad = |what: &str| Error::Xml {
            file: file.into(),
            line: v.line(),
            message: format!("parameter {name}: {what}"),
        };
        let text = v.attr("value").ok_or_else(|| bad("no value attribute"))?;
        let value = match v.local_name() {
            "Real" => Value::parse_as(VarType::Real, text),
            "Integer" | "Enumeration" => Value::parse_as(VarType::Integer, text),
            "Boolean" => Value::parse_as(VarType::Boolean, text),
            "String" => Some(Value::String(text.to_string())),
            other => return Err(bad(&format!("unsupported value type <{other}>"))),
        }
        .ok_or_else(|| bad(&format!("\"{text}\" is not a valid {}", v.local_name())))?;
        out.push((name, value, p.line()));
    }
    Ok(out)
}

/// Reads a `.ssv` file.
pub fn read_ssv(path: &Path, display: &str) -> Result<ParameterValues, Error> {
    let bytes =
        xml_tree::read_file(path, &xml_tree::Limits::default()).map_err(|e| Error::io(path, e))?;
    let doc = xml_tree::Document::parse_bytes(&bytes, display, &xml_tree::Limits::default())?;
    parameter_set(doc.root(), display)
}

struct Reader<'a> {
    file: &'a str,
    base: &'a Path,
    paths: Paths,
    scenario: Scenario,
    /// System-level parameter assignments, applied after the components' own.
    system_params: Vec<(usize, ParameterAssignment)>,
    /// Raw connections with flattened endpoints; `None` element = the system's own connector.
    raw: Vec<(Endpoint, Endpoint, Option<LinearTransformation>, usize)>,
    /// Full names of the systems seen so far.
    systems: HashSet<String>,
    /// Full names of the components seen so far.
    component_names: HashSet<String>,
}

#[derive(Clone, Debug, PartialEq, Eq, Hash)]
enum Endpoint {
    Component(String, String),
    /// A connector of (nested or root) system `path`.
    System(String, String),
}

fn join(prefix: &str, name: &str) -> String {
    if prefix.is_empty() {
        name.to_string()
    } else {
        format!("{prefix}.{name}")
    }
}

impl Reader<'_> {
    fn bindings(
        &mut self,
        owner: Node<'_>,
        scope: &str,
        depth: usize,
        component: Option<&str>,
    ) -> Result<(), Error> {
        let Some(pbs) = owner.child("ParameterBindings") else { return Ok(()) };
        for pb in pbs.children_named("ParameterBinding") {
            let prefix = pb.attr("prefix").unwrap_or("");
            let (values, origin_file) = self.binding_values(pb)?;
            if pb.child("ParameterMapping").is_some() {
                return Err(Error::Xml {
                    file: self.file.into(),
                    line: pb.line(),
                    message: "parameter mappings (.ssm) are not supported".into(),
                });
            }
            for (name, value, line) in values {
                let full = format!("{prefix}{name}");
                let origin = format!("{origin_file}:{line}");
                match component {
                    Some(c) => self.scenario.parameters.push(ParameterAssignment {
                        component: c.to_string(),
                        variable: full,
                        value,
                        origin,
                    }),
                    None => {
                        let qualified = join(scope, &full);
                        self.system_params.push((
                            depth,
                            ParameterAssignment {
                                component: String::new(),
                                variable: qualified,
                                value,
                                origin,
                            },
                        ));
                    }
                }
            }
        }
        Ok(())
    }

    /// The values of one `<ssd:ParameterBinding>` (from its `.ssv` source or inline) and the
    /// file they come from.
    fn binding_values(&mut self, pb: Node<'_>) -> Result<(ParameterValues, String), Error> {
        let file = self.file;
        let at_binding =
            |message: String| Error::Xml { file: file.into(), line: pb.line(), message };
        if let Some(src) = pb.attr("source") {
            if src.contains("://") && !src.starts_with("file://") {
                return Err(at_binding(format!(
                    "parameter source \"{src}\" is not a file in the scenario"
                )));
            }
            let path = self.confine("ParameterBinding source", src, pb.line())?;
            if !path.is_file() {
                return Err(at_binding(format!("parameter file \"{src}\" does not exist")));
            }
            if !src.ends_with(".ssv") {
                return Err(at_binding(format!("parameter source \"{src}\" is not an .ssv file")));
            }
            let values = read_ssv(&path, src)?;
            self.scenario.inputs.push(path);
            return Ok((values, src.to_string()));
        }
        let Some(pv) = pb.child("ParameterValues") else {
            return Err(at_binding(
                "<ssd:ParameterBinding> has neither a source nor inline <ssd:ParameterValues>"
                    .into(),
            ));
        };
        let set = pv.child("ParameterSet").ok_or_else(|| Error::Xml {
            file: self.file.into(),
            line: pv.line(),
            message: "<ssd:ParameterValues> has no <ssv:ParameterSet>".into(),
        })?;
        Ok((parameter_set(set, self.file)?, self.file.to_string()))
    }

    /// `src` resolved against the scenario's base directory. Unless external files are
    /// allowed, it must stay inside it: no absolute path, no `..` above it, no symbolic link
    /// that resolves outside it (`what` and `line` name the attribute in the error).
    fn confine(&self, what: &str, src: &str, line: usize) -> Result<PathBuf, Error> {
        let rel = Path::new(src.strip_prefix("file://").unwrap_or(src));
        let path = self.base.join(rel);
        let Some(why) = self.escape(rel, &path) else { return Ok(path) };
        match (&self.paths.archive, self.paths.allow_external) {
            // Outside an archive means beside the .ssp, as if it were unpacked where it is.
            (Some(dir), true) => Ok(dir.join(rel)),
            (None, true) => Ok(path),
            (archive, false) => {
                let inside = match archive {
                    Some(_) => "the archive",
                    None => "the directory of the .ssd",
                };
                Err(Error::Xml {
                    file: self.file.into(),
                    line,
                    message: format!(
                        "{what}=\"{src}\" {why}: outside {inside}; refused (--allow-external \
                         loads it)"
                    ),
                })
            }
        }
    }

    /// Why `rel` (resolved to `path`) leaves the base directory, if it does.
    fn escape(&self, rel: &Path, path: &Path) -> Option<String> {
        if rel.has_root() {
            return Some("is an absolute path".into());
        }
        let mut depth = 0usize;
        for c in rel.components() {
            match c {
                std::path::Component::Normal(_) => depth += 1,
                std::path::Component::ParentDir if depth == 0 => {
                    return Some("climbs out with \"..\"".into())
                }
                std::path::Component::ParentDir => depth -= 1,
                _ => {}
            }
        }
        let (real, base) = (path.canonicalize().ok()?, self.base.canonicalize().ok()?);
        (!real.starts_with(&base)).then(|| format!("resolves to {}", real.display()))
    }

    fn system(&mut self, sys: Node<'_>, scope: &str, depth: usize) -> Result<(), Error> {
        self.systems.insert(scope.to_string());
        if let Some(elements) = sys.child("Elements") {
            for el in elements.children() {
                match el.local_name() {
                    "Component" => self.component(el, scope, depth)?,
                    "System" => {
                        let name = req_attr(el, "name", self.file)?;
                        self.system(el, &join(scope, name), depth + 1)?;
                    }
                    "SignalDictionaryReference" => {}
                    other => {
                        return Err(Error::Xml {
                            file: self.file.into(),
                            line: el.line(),
                            message: format!(
                                "element <{other}> is not supported in <ssd:Elements>"
                            ),
                        })
                    }
                }
            }
        }
        if let Some(conns) = sys.child("Connections") {
            self.connections(sys, conns, scope)?;
        }
        self.bindings(sys, scope, depth, None)
    }

    fn component(&mut self, el: Node<'_>, scope: &str, depth: usize) -> Result<(), Error> {
        let name = req_attr(el, "name", self.file)?;
        if name.trim().is_empty() {
            return Err(Error::Xml {
                file: self.file.into(),
                line: el.line(),
                message: format!("<{}> has an empty name=\"{name}\"", el.name()),
            });
        }
        let full = join(scope, name);
        if !self.component_names.insert(full.clone()) {
            return Err(Error::Xml {
                file: self.file.into(),
                line: el.line(),
                message: format!("two components are named \"{full}\""),
            });
        }
        if let Some(t) = el.attr("type") {
            if t != "application/x-fmu-sharedlibrary" {
                return Err(Error::Xml {
                    file: self.file.into(),
                    line: el.line(),
                    message: format!("component {full}: type \"{t}\" is not supported (only FMUs)"),
                });
            }
        }
        let source = req_attr(el, "source", self.file)?.to_string();
        let mut connectors = Vec::new();
        if let Some(cs) = el.child("Connectors") {
            // A packed SSD declares every variable: one allocation for all of them.
            connectors.reserve_exact(cs.children().count());
            for c in cs.children_named("Connector") {
                let (ty, unit) = type_of(c).map(|(t, u)| (Some(t), u)).unwrap_or((None, None));
                connectors.push(ConnectorDecl {
                    name: req_attr(c, "name", self.file)?.to_string(),
                    kind: req_attr(c, "kind", self.file)?.to_string(),
                    ty,
                    unit,
                    line: c.line(),
                });
            }
        }
        let path = self.confine(&format!("component {full}: source"), &source, el.line())?;
        let line = el.line();
        self.scenario.components.push(ComponentDecl {
            name: full.clone(),
            source,
            path,
            connectors,
            line,
        });
        self.bindings(el, scope, depth, Some(&full))
    }

    /// The `<ssd:Connection>`s of one system, with endpoints flattened to full names.
    fn connections(&mut self, sys: Node<'_>, conns: Node<'_>, scope: &str) -> Result<(), Error> {
        let nested: HashSet<&str> = sys
            .child("Elements")
            .map(|e| e.children_named("System").filter_map(|s| s.attr("name")).collect())
            .unwrap_or_default();
        for c in conns.children_named("Connection") {
            let endpoint = |elem: Option<&str>, conn: &str| -> Endpoint {
                match elem {
                    None | Some("") => Endpoint::System(scope.to_string(), conn.to_string()),
                    Some(e) => {
                        let full = join(scope, e);
                        if self.systems.contains(&full) || nested.contains(e) {
                            Endpoint::System(full, conn.to_string())
                        } else {
                            Endpoint::Component(full, conn.to_string())
                        }
                    }
                }
            };
            let start = endpoint(c.attr("startElement"), req_attr(c, "startConnector", self.file)?);
            let end = endpoint(c.attr("endElement"), req_attr(c, "endConnector", self.file)?);
            let transform = self.transform(c)?;
            self.raw.push((start, end, transform, c.line()));
        }
        Ok(())
    }

    fn transform(&self, c: Node<'_>) -> Result<Option<LinearTransformation>, Error> {
        let mut transform = None;
        for t in c.children() {
            match t.local_name() {
                "LinearTransformation" => {
                    transform = Some(LinearTransformation {
                        factor: num_attr(t, "factor", self.file)?.unwrap_or(1.0),
                        offset: num_attr(t, "offset", self.file)?.unwrap_or(0.0),
                    })
                }
                "BooleanMappingTransformation"
                | "IntegerMappingTransformation"
                | "EnumerationMappingTransformation" => {
                    return Err(Error::Xml {
                        file: self.file.into(),
                        line: t.line(),
                        message: format!(
                            "<{}> is not supported; only ssc:LinearTransformation",
                            t.name()
                        ),
                    })
                }
                _ => {}
            }
        }
        Ok(transform)
    }

    /// Resolves connections through system connectors into component-to-component ones.
    fn flatten_connections(&mut self) -> Result<(), Error> {
        let mut driver: HashMap<Endpoint, usize> = HashMap::new();
        for (i, (_, end, _, line)) in self.raw.iter().enumerate() {
            if let Endpoint::System(..) = end {
                if driver.insert(end.clone(), i).is_some() {
                    return Err(Error::Xml {
                        file: self.file.into(),
                        line: *line,
                        message: format!(
                            "system connector {} is driven by two connections",
                            show(end)
                        ),
                    });
                }
            }
        }
        for (start, end, transform, line) in &self.raw {
            let Endpoint::Component(end_el, end_conn) = end else { continue };
            let mut start = start.clone();
            let mut t = *transform;
            let mut hops = 0;
            while let Endpoint::System(..) = start {
                let Some(&j) = driver.get(&start) else {
                    return Err(Error::Xml {
                        file: self.file.into(),
                        line: *line,
                        message: format!(
                            "{}.{end_conn} is connected to the system connector {}, which nothing drives",
                            end_el,
                            show(&start)
                        ),
                    });
                };
                let (s2, _, t2, _) = &self.raw[j];
                // Upstream transform first, then ours: y = f2·(f1·x + o1) + o2.
                t = compose(*t2, t);
                start = s2.clone();
                hops += 1;
                if hops > self.raw.len() {
                    return Err(Error::Xml {
                        file: self.file.into(),
                        line: *line,
                        message: "connections between system connectors form a cycle".into(),
                    });
                }
            }
            let Endpoint::Component(se, sc) = start else { unreachable!() };
            self.scenario.connections.push(ConnectionDecl {
                start_element: se,
                start_connector: sc,
                end_element: end_el.clone(),
                end_connector: end_conn.clone(),
                transform: t,
                line: *line,
            });
        }
        Ok(())
    }
}

fn show(e: &Endpoint) -> String {
    match e {
        Endpoint::Component(c, n) => format!("{c}.{n}"),
        Endpoint::System(s, n) if s.is_empty() => n.clone(),
        Endpoint::System(s, n) => format!("{s}.{n}"),
    }
}

fn compose(
    first: Option<LinearTransformation>,
    then: Option<LinearTransformation>,
) -> Option<LinearTransformation> {
    match (first, then) {
        (None, t) | (t, None) => t,
        (Some(a), Some(b)) => Some(LinearTransformation {
            factor: b.factor * a.factor,
            offset: b.factor * a.offset + b.offset,
        }),
    }
}

/// Where the paths of an SSD (component and `.ssv` sources) may lead.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Paths {
    /// `--allow-external`: also outside the scenario (absolute, `..`, symbolic links out).
    pub allow_external: bool,
    /// For an archive unpacked into the base: the directory of the `.ssp`, against which
    /// allowed paths that leave the archive resolve, as for an `.ssd` in that directory
    /// (`../x.fmu` is `x.fmu` in the parent of the `.ssp`'s directory).
    pub archive: Option<PathBuf>,
}

/// Parses the text of a `SystemStructure.ssd`. `base` resolves `source` attributes, which must
/// stay inside it.
pub fn parse_ssd(text: &str, file: &str, base: &Path) -> Result<Scenario, Error> {
    parse_ssd_with(text, file, base, Paths::default())
}

/// [`parse_ssd`] with the given path confinement.
pub fn parse_ssd_with(
    text: &str,
    file: &str,
    base: &Path,
    paths: Paths,
) -> Result<Scenario, Error> {
    let doc = xml_tree::Document::parse(text, file, &xml_tree::Limits::default())?;
    let root = doc.root();
    if root.local_name() != "SystemStructureDescription" {
        return Err(Error::Xml {
            file: file.into(),
            line: root.line(),
            message: format!(
                "root element is <{}>, expected <ssd:SystemStructureDescription>",
                root.name()
            ),
        });
    }
    let sys = root.child("System").ok_or_else(|| Error::Xml {
        file: file.into(),
        line: root.line(),
        message: "no <ssd:System> in the system structure description".into(),
    })?;
    let mut r = Reader {
        file,
        base,
        paths,
        scenario: Scenario {
            name: root.attr("name").unwrap_or_default().to_string(),
            file: file.to_string(),
            system_name: req_attr(sys, "name", file)?.to_string(),
            ..Default::default()
        },
        system_params: Vec::new(),
        raw: Vec::new(),
        systems: HashSet::new(),
        component_names: HashSet::new(),
    };
    r.system(sys, "", 0)?;
    r.flatten_connections()?;
    r.apply_system_parameters()?;
    if let Some(de) = root.child("DefaultExperiment") {
        r.default_experiment(de)?;
    }
    if let Some(ann) = sys.child("Annotations") {
        r.omsimulator_step(ann)?;
    }
    Ok(r.scenario)
}

impl Reader<'_> {
    /// System bindings, innermost systems first so that the root's win, each assigned to the
    /// component its qualified name starts with.
    fn apply_system_parameters(&mut self) -> Result<(), Error> {
        let mut sp = std::mem::take(&mut self.system_params);
        sp.sort_by_key(|(depth, _)| std::cmp::Reverse(*depth));
        let mut names: Vec<&str> =
            self.scenario.components.iter().map(|c| c.name.as_str()).collect();
        names.sort_by_key(|n| std::cmp::Reverse(n.len()));
        let mut assigned = Vec::with_capacity(sp.len());
        for (_, mut p) in sp {
            let comp = names
                .iter()
                .find(|n| p.variable.len() > n.len() + 1 && p.variable.starts_with(*n) && p.variable.as_bytes()[n.len()] == b'.')
                .ok_or_else(|| Error::scenario(&p.origin, format!("parameter {}: no component of that name (system-level parameters are named component.variable)", p.variable)))?;
            p.variable = p.variable[comp.len() + 1..].to_string();
            p.component = comp.to_string();
            assigned.push(p);
        }
        self.scenario.parameters.extend(assigned);
        Ok(())
    }

    /// Start and stop time, and OSP's step size annotation.
    fn default_experiment(&mut self, de: Node<'_>) -> Result<(), Error> {
        let file = self.file;
        self.scenario.start_time = num_attr(de, "startTime", file)?;
        self.scenario.stop_time = num_attr(de, "stopTime", file)?;
        let Some(ann) = de.child("Annotations") else { return Ok(()) };
        for a in ann.children_named("Annotation") {
            if a.attr("type") != Some("com.opensimulationplatform") {
                continue;
            }
            if let Some(f) = a.descendants_named("FixedStepAlgorithm").next() {
                let h = num_attr(f, "baseStepSize", file)?.ok_or_else(|| Error::Xml {
                    file: file.into(),
                    line: f.line(),
                    message: "<osp:FixedStepAlgorithm> lacks baseStepSize".into(),
                })?;
                self.scenario.step_size = Some(h);
                self.scenario.step_source =
                    Some(format!("osp:FixedStepAlgorithm baseStepSize ({file}:{})", f.line()));
            }
        }
        Ok(())
    }

    /// OMSimulator's step size annotation of the root system; OSP's wins when both are given.
    fn omsimulator_step(&mut self, ann: Node<'_>) -> Result<(), Error> {
        let file = self.file;
        for a in ann.children_named("Annotation") {
            if a.attr("type") != Some("org.openmodelica") {
                continue;
            }
            let Some(f) = a.descendants_named("FixedStepMaster").next() else { continue };
            let Some(h) = num_attr(f, "stepSize", file)? else { continue };
            match self.scenario.step_size {
                None => {
                    self.scenario.step_size = Some(h);
                    self.scenario.step_source =
                        Some(format!("oms:FixedStepMaster stepSize ({file}:{})", f.line()));
                }
                Some(h0) if h0 != h => self.scenario.warnings.push(format!(
                    "{file}:{}: oms:FixedStepMaster stepSize {h} differs from osp:FixedStepAlgorithm baseStepSize {h0}; using {h0}",
                    f.line()
                )),
                Some(_) => {}
            }
        }
        Ok(())
    }
}

/// Opens a `.ssp` archive (unpacked to a temporary directory that lives with the scenario) or an
/// unpacked `.ssd` file. Its paths must stay inside the archive, or the directory of the
/// `.ssd`, unless `allow_external`.
pub fn open(path: &Path, allow_external: bool) -> Result<Scenario, Error> {
    let shown = path.display().to_string();
    // A FIFO or a device named as the scenario would block the read.
    xml_tree::check_regular_file(path).map_err(|e| Error::io(path, e))?;
    let is_ssd = path.extension().and_then(|e| e.to_str()).map(|e| e.eq_ignore_ascii_case("ssd"))
        == Some(true);
    if is_ssd {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        let base = path.parent().map(Path::to_path_buf).unwrap_or_else(|| PathBuf::from("."));
        let base = if base.as_os_str().is_empty() { PathBuf::from(".") } else { base };
        let paths = Paths { allow_external, archive: None };
        let mut s = parse_ssd_with(&text, &shown, &base, paths)?;
        s.inputs.push(path.to_path_buf());
        return Ok(s);
    }
    let (dir, mut zip) = crate::archive::unpack_ssp_structure(path)?;
    let ssd = dir.path().join("SystemStructure.ssd");
    if !ssd.is_file() {
        return Err(Error::Archive {
            file: shown,
            message: "no SystemStructure.ssd at the root of the archive".into(),
        });
    }
    let text = std::fs::read_to_string(&ssd).map_err(|e| Error::io(&ssd, e))?;
    let beside = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    let paths = Paths { allow_external, archive: Some(beside.to_path_buf()) };
    let mut s = parse_ssd_with(&text, &format!("{shown}/SystemStructure.ssd"), dir.path(), paths)?;
    s.inputs.push(path.to_path_buf());
    crate::archive::extract_sources(
        &mut zip,
        dir.path(),
        s.components.iter().map(|c| c.path.as_path()),
        &crate::fmu::cache::hold,
        crate::fmu::cache::usable_root().as_deref(),
    )?;
    s.unpacked = Some(dir);
    Ok(s)
}

#[cfg(test)]
mod tests;
