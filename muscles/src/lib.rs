//! exo-muscles: the mechanics of OpenSim 4.6's muscles as pure functions of given MTU
//! lengths, speeds and moment arms. Millard2012EquilibriumMuscle and Thelen2003Muscle
//! properties read from an `.osim` file, their force curves, the rigid-tendon fibre state,
//! static optimization (OpenSim's StaticOptimization problem, a dedicated solver),
//! activation dynamics and metabolic rate. See README.md.

// Parameter checks are written `!(x > 0.0)` on purpose: a NaN fails them and is refused.
#![allow(clippy::neg_cmp_op_on_partial_ord)]
#![warn(missing_docs)]

pub mod activation;
pub mod bezier;
pub mod curves;
pub mod error;
pub mod frame;
pub mod metabolics;
pub mod muscle;
pub mod osim;
pub mod so;
pub mod static_opt;
pub mod thelen;

pub use error::{InputError, Interval, Limit, ParamError, ReadError};
pub use muscle::{Curves, FiberState, Muscle, RigidTendon};

use std::path::Path;

/// An error in a model file, naming the file, the line and the muscle (empty when the error
/// is not one muscle's).
#[derive(Clone, Debug, PartialEq)]
pub struct Error {
    /// The file, as given.
    pub file: String,
    /// The line of the element at fault (0: the file as a whole).
    pub line: usize,
    /// The muscle's name, or empty.
    pub muscle: String,
    /// What is wrong.
    pub kind: Box<ReadError>,
}

impl std::fmt::Display for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.muscle.is_empty() {
            write!(f, "{}:{}: {}", self.file, self.line, self.kind)
        } else {
            write!(f, "{}:{}: muscle {}: {}", self.file, self.line, self.muscle, self.kind)
        }
    }
}

impl std::error::Error for Error {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        Some(self.kind.as_ref())
    }
}

/// The muscles of an `.osim` file and the muscles left out (name, class) when
/// `skip_unsupported` is set.
pub struct MuscleSet {
    /// The muscles read, in file order.
    pub muscles: Vec<Muscle>,
    /// The muscles left out, as (name, class).
    pub skipped: Vec<(String, String)>,
}

impl MuscleSet {
    /// Reads the muscles of the `.osim` file at `path`.
    pub fn from_file(path: &Path, skip_unsupported: bool) -> Result<Self, Error> {
        let file = path.display().to_string();
        let io = |e: std::io::Error| Error {
            file: file.clone(),
            line: 0,
            muscle: String::new(),
            kind: Box::new(ReadError::Xml(e.to_string())),
        };
        let limits = xml_tree::Limits::default();
        let bytes = xml_tree::read_file(path, &limits).map_err(io)?;
        let root = xml_tree::parse_bytes(&bytes, &file, &limits).map_err(|e| Error {
            file: file.clone(),
            line: e.line,
            muscle: String::new(),
            kind: Box::new(ReadError::Xml(e.message.clone())),
        })?;
        Self::from_tree(&root, &file, skip_unsupported)
    }

    /// Reads the muscles of an `.osim` file's element tree (`file` names it in errors).
    pub fn from_tree(
        root: &xml_tree::Element,
        file: &str,
        skip_unsupported: bool,
    ) -> Result<Self, Error> {
        let (muscles, skipped) = osim::read_muscles(root, file, skip_unsupported)?;
        Ok(MuscleSet { muscles, skipped })
    }

    /// The muscle named `name`.
    pub fn get(&self, name: &str) -> Option<&Muscle> {
        self.muscles.iter().find(|m| m.name == name)
    }
}
