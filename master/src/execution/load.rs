//! Loading a scenario: the SSP (or a lone FMU), its FMUs unpacked and loaded, resolved into a
//! [`System`].

use crate::error::Error;
use crate::fmu::Fmu;
use crate::modeldesc::ModelInfo;
use crate::ssp::{self, ComponentDecl, Scenario};
use crate::system::System;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// A scenario with its FMUs' model descriptions, resolved into a [`System`].
pub struct Loaded {
    /// The scenario as read.
    pub scenario: Scenario,
    /// The scenario resolved against its FMUs.
    pub system: System,
    /// Whether the scenario is a lone `.fmu` (its DefaultExperiment then serves as the scenario's).
    pub single_fmu: bool,
}

fn is_fmu(path: &Path) -> bool {
    path.extension().and_then(|e| e.to_str()).map(|e| e.eq_ignore_ascii_case("fmu")) == Some(true)
}

impl Loaded {
    /// The files the scenario reads: the scenario itself, its `.ssv` files and its FMUs.
    pub fn inputs(&self) -> impl Iterator<Item = &Path> {
        let fmus = self.system.components.iter().map(|c| c.path.as_path());
        self.scenario.inputs.iter().map(PathBuf::as_path).chain(fmus)
    }
}

/// Refuses to write `output` (named as the option `option`) over one of `inputs`.
pub fn refuse_overwriting<'a>(
    option: &str,
    output: &Path,
    inputs: impl IntoIterator<Item = &'a Path>,
) -> Result<(), Error> {
    let Ok(out) = output.canonicalize() else { return Ok(()) };
    for input in inputs {
        if input.canonicalize().is_ok_and(|i| i == out) {
            return Err(Error::Usage(format!(
                "{option} {}: that is the input file {}; refusing to overwrite it (choose \
                 another output file)",
                output.display(),
                input.display()
            )));
        }
    }
    Ok(())
}

/// Reads the scenario and the model descriptions. With `load`, the FMUs are unpacked and their
/// binaries loaded (returned per component); without, only the descriptions are read. The
/// scenario's paths stay inside it ([`load_with`] to allow external ones).
pub fn load(path: &Path, load: bool) -> Result<(Loaded, Vec<Arc<Fmu>>), Error> {
    load_with(path, load, false)
}

/// [`load`]; with `allow_external` (`--allow-external`) an SSD may name files outside its
/// archive, or outside the directory of an unpacked `.ssd`.
pub fn load_with(
    path: &Path,
    load: bool,
    allow_external: bool,
) -> Result<(Loaded, Vec<Arc<Fmu>>), Error> {
    if !path.exists() {
        return Err(Error::io(
            path,
            std::io::Error::new(std::io::ErrorKind::NotFound, "no such file"),
        ));
    }
    let single_fmu = is_fmu(path);
    let scenario = if single_fmu { lone_fmu(path) } else { ssp::open(path, allow_external)? };
    let (models, fmus) = read_models(&scenario, load)?;
    check_once_per_process(&scenario, &models)?;
    let system = System::resolve(&scenario, models)?;
    Ok((Loaded { scenario, system, single_fmu }, fmus))
}

/// The scenario of a lone FMU: one component named after the file.
fn lone_fmu(path: &Path) -> Scenario {
    let name = path.file_stem().and_then(|s| s.to_str()).unwrap_or("fmu").to_string();
    Scenario {
        name: name.clone(),
        file: path.display().to_string(),
        system_name: name.clone(),
        components: vec![ComponentDecl {
            name,
            source: path.display().to_string(),
            path: path.to_path_buf(),
            connectors: Vec::new(),
            line: 0,
        }],
        ..Default::default()
    }
}

/// Each component's model description, and the loaded FMUs (none without `load`).
type Models = (Vec<Arc<ModelInfo>>, Vec<Arc<Fmu>>);

/// Each component's model description, in order; with `load`, also its FMU unpacked and its
/// binary loaded (one per file, shared by the components that use it). A loaded FMU's
/// description is shared with the system, not copied.
fn read_models(scenario: &Scenario, load: bool) -> Result<Models, Error> {
    let mut cache: HashMap<PathBuf, Arc<Fmu>> = HashMap::new();
    let mut fmus = Vec::new();
    let mut models: Vec<Arc<ModelInfo>> = Vec::new();
    for c in &scenario.components {
        if !crate::archive::deferred::exists(&c.path) {
            let at = if c.line > 0 {
                format!("{}:{}", scenario.file, c.line)
            } else {
                scenario.file.clone()
            };
            return Err(Error::scenario(
                at,
                format!("component {}: FMU file {} not found", c.name, c.source),
            ));
        }
        if load {
            let key = crate::archive::deferred::canonical(&c.path);
            let fmu = match cache.get(&key) {
                Some(f) => Arc::clone(f),
                None => {
                    let f = Fmu::open_as(&c.path, &shown_fmu(c, scenario))
                        .map_err(|e| name_fmu(e, c))?;
                    cache.insert(key, Arc::clone(&f));
                    f
                }
            };
            models.push(Arc::clone(&fmu.model));
            fmus.push(fmu);
        } else {
            let m = crate::fmu::read_model_description_as(&c.path, &shown_fmu(c, scenario))
                .map_err(|e| name_fmu(e, c))?;
            models.push(Arc::new(m));
        }
    }
    Ok((models, fmus))
}

/// Several instances of one FMU, unless it forbids that.
fn check_once_per_process(scenario: &Scenario, models: &[Arc<ModelInfo>]) -> Result<(), Error> {
    for (i, c) in scenario.components.iter().enumerate() {
        if models[i].can_be_instantiated_only_once_per_process {
            let key = crate::archive::deferred::canonical(&c.path);
            let users: Vec<&str> = scenario
                .components
                .iter()
                .filter(|d| crate::archive::deferred::canonical(&d.path) == key)
                .map(|d| d.name.as_str())
                .collect();
            if users.len() > 1 {
                return Err(Error::Fmu {
                    file: c.source.clone(),
                    message: format!(
                        "declares canBeInstantiatedOnlyOncePerProcess but components {} all use it",
                        users.join(", ")
                    ),
                });
            }
        }
    }
    Ok(())
}

/// How a component's FMU is named to the user: an FMU inside an `.ssp` by the archive and its
/// `source` (`scenario.ssp:resources/x.fmu`), never by the temporary directory it was unpacked
/// to; any other by its path.
pub fn shown_fmu(c: &ComponentDecl, scenario: &Scenario) -> String {
    match scenario.unpacked {
        Some(_) => {
            let archive = scenario.file.trim_end_matches("/SystemStructure.ssd");
            format!("{archive}:{}", c.source)
        }
        None => c.path.display().to_string(),
    }
}

/// Errors about an FMU file also say which component uses it.
fn name_fmu(e: Error, c: &ComponentDecl) -> Error {
    match e {
        Error::Fmu { file, message } => {
            Error::Fmu { file: format!("{file} (component {})", c.name), message }
        }
        e => e,
    }
}
