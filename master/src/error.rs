//! The master's one error type. Every variant names what it is about: the file and line, the
//! component and variable, the simulation time.

use std::path::PathBuf;

/// A result whose error is the master's [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// A number for a message: as `{}` prints it, but in exponent form when that would be long.
pub use model_description::short_number as num;

/// "a" or "an" before `word` (by its first letter: "an input", "a parameter").
pub fn article(word: &str) -> &'static str {
    match word.chars().next().map(|c| c.to_ascii_lowercase()) {
        Some('a' | 'e' | 'i' | 'o' | 'u') => "an",
        _ => "a",
    }
}

/// Everything that can go wrong in the master, from reading a scenario to the end of a run.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// Malformed XML or an XML document that does not follow its schema.
    #[error("{file}:{line}: {message}")]
    Xml {
        /// The document's file (or its name inside an archive).
        file: String,
        /// The line the fault is on (1-based).
        line: usize,
        /// What is wrong.
        message: String,
    },

    /// A well-formed SSP whose content is inconsistent (unknown component, type mismatch, …).
    #[error("{file}: {message}")]
    Scenario {
        /// The SSP, SSD or SSV file.
        file: String,
        /// What is inconsistent.
        message: String,
    },

    /// A file that is not the archive it should be, or lacks an entry.
    #[error("{file}: {message}")]
    Archive {
        /// The archive's path.
        file: String,
        /// What is wrong with it.
        message: String,
    },

    /// An FMU that cannot be used (wrong version, no Co-Simulation, missing binary or symbol).
    #[error("FMU {file}: {message}")]
    Fmu {
        /// The FMU's path (or its name in the scenario).
        file: String,
        /// Why it cannot be used.
        message: String,
    },

    /// A bad --param / --parameter-set / --record / option value.
    #[error("{0}")]
    Usage(String),

    /// Direct-feedthrough outputs that depend on each other through connections.
    #[error("algebraic loop: {0}")]
    AlgebraicLoop(String),

    /// An FMU call failed during the run.
    #[error("{component}: {call} returned {status} at t = {}{}", num(*time), message.as_ref().map(|m| format!(": {m}")).unwrap_or_default())]
    Simulation {
        /// The component (FMU instance) whose call failed.
        component: String,
        /// The FMI call (`fmi2DoStep`, `fmi2SetReal`, ...).
        call: String,
        /// The status it returned.
        status: crate::slave::Status,
        /// The simulation time of the call (s).
        time: f64,
        /// The FMU's last logged error, when it logged one.
        message: Option<String>,
    },

    /// An FMU output became NaN or infinite.
    #[error("{component}.{variable} is {} at t = {}", num(*value), num(*time))]
    NotFinite {
        /// The component whose output it is.
        component: String,
        /// The output's name.
        variable: String,
        /// The value read (NaN or ±inf).
        value: f64,
        /// The simulation time of the read (s).
        time: f64,
    },

    /// An FMU asked to stop (fmi2Discard); results up to `time` are valid.
    #[error("{component}: doStep returned Discard at t = {}; simulation stopped at the last successful time {}{}", num(*time), num(*time), message.as_ref().map(|m| format!(": {m}")).unwrap_or_default())]
    Discard {
        /// The component that discarded the step.
        component: String,
        /// The last successful communication time (s).
        time: f64,
        /// The FMU's logged reason, when it logged one.
        message: Option<String>,
    },

    /// SIGINT or SIGTERM arrived; the run stopped at the communication point `time`, whose
    /// results are recorded.
    #[error("interrupted by {}: stopped at t = {}", crate::fmu::signals::name(*signal), num(*time))]
    Interrupted {
        /// The signal's number (2 SIGINT, 15 SIGTERM).
        signal: i32,
        /// The communication point the run stopped at (s).
        time: f64,
    },

    /// Reading or writing a file failed.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The operating system's error.
        #[source]
        source: std::io::Error,
    },
}

/// Process exit codes of `cosim-master`.
pub mod exit_code {
    /// Success.
    pub const OK: i32 = 0;
    /// The simulation started but did not finish (FMU error, NaN output, Discard).
    pub const SIMULATION_FAILED: i32 = 1;
    /// Command-line usage error (also clap's code).
    pub const USAGE: i32 = 2;
    /// The scenario, FMU or parameter file is invalid: nothing was simulated.
    pub const INVALID_INPUT: i32 = 3;
    /// Reading or writing a file failed.
    pub const IO: i32 = 4;
    /// Interrupted by SIGINT (128 + 2), as shells report it.
    pub const SIGINT: i32 = 130;
    /// Terminated by SIGTERM (128 + 15).
    pub const SIGTERM: i32 = 143;
}

impl From<xml_tree::Error> for Error {
    fn from(e: xml_tree::Error) -> Self {
        Error::Xml { file: e.file, line: e.line, message: e.message }
    }
}

impl Error {
    /// The process exit code `cosim-master` ends with for this error ([`exit_code`]).
    pub fn exit_code(&self) -> i32 {
        match self {
            Error::Simulation { .. } | Error::NotFinite { .. } | Error::Discard { .. } => {
                exit_code::SIMULATION_FAILED
            }
            Error::Usage(_) => exit_code::USAGE,
            Error::Interrupted { signal, .. } => 128 + signal,
            Error::Io { .. } => exit_code::IO,
            Error::Xml { .. }
            | Error::Scenario { .. }
            | Error::Archive { .. }
            | Error::Fmu { .. }
            | Error::AlgebraicLoop(_) => exit_code::INVALID_INPUT,
        }
    }

    /// An [`Error::Io`] on `path`.
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Error::Io { path: path.into(), source }
    }

    /// An [`Error::Scenario`] in `file`.
    pub fn scenario(file: impl Into<String>, message: impl Into<String>) -> Self {
        Error::Scenario { file: file.into(), message: message.into() }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_in_messages_are_short() {
        assert_eq!(num(1e308), "1e308");
        assert_eq!(num(-1e-300), "-1e-300");
        assert_eq!(num(0.30000000000000004), "0.30000000000000004");
        assert_eq!(num(20.0), "20");
        assert_eq!(num(0.0), "0");
        assert_eq!(num(f64::INFINITY), "inf");
        assert!(num(f64::NAN) == "NaN");
        let e = Error::NotFinite {
            component: "c".into(),
            variable: "x".into(),
            value: f64::NAN,
            time: 1e300,
        };
        assert_eq!(e.to_string(), "c.x is NaN at t = 1e300");
    }

    #[test]
    fn articles() {
        assert_eq!(format!("{} input", article("input")), "an input");
        assert_eq!(format!("{} output", article("output")), "an output");
        assert_eq!(format!("{} parameter", article("parameter")), "a parameter");
        assert_eq!(
            format!("{} calculatedParameter", article("calculatedParameter")),
            "a calculatedParameter"
        );
    }
}
