//! The experiment's error: one enum, every message naming the key, the value and what was
//! expected (STYLE.md conventions 5 and 6).

use std::path::PathBuf;

use fuzzymap_arm::ArmError;
use fuzzymap_control::ControlError;
use fuzzymap_fis::FisError;
use fuzzymap_mapping::MappingError;
use fuzzymap_sim::SimError;

/// What can go wrong loading, validating or building an experiment.
///
/// The messages carry their causes' text (no `source()` chain), so a caller that prints the
/// chain prints each message once.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ExperimentError {
    /// A value outside what is accepted.
    #[error("`{key}` = {value}: expected {expected}")]
    Invalid {
        /// Key path in the experiment file (`simulation.duration_s`).
        key: String,
        /// The value given, as text.
        value: String,
        /// What is accepted.
        expected: String,
    },
    /// A size over its documented limit (issue 11: checked before anything is allocated).
    #[error("`{key}`: {estimate} exceeds the limit of {limit}")]
    Budget {
        /// Key path(s) of the settings that make the size.
        key: String,
        /// The estimate, with its unit (`2e12 time steps (duration × rate × substeps)`).
        estimate: String,
        /// The limit, with its unit.
        limit: String,
    },
    /// TOML syntax, an unknown key or a wrong type (key path, line and column in the text).
    #[error("{message}")]
    Toml {
        /// The description (with the key path, line and column when known).
        message: String,
        /// The key path (`simulation.duration_s`), when known.
        key: Option<String>,
        /// 1-based line in the text, when known.
        line: Option<usize>,
        /// 1-based column in the text, when known.
        column: Option<usize>,
    },
    /// An unreadable file.
    #[error("reading {}: {cause}", path.display())]
    Read {
        /// The file.
        path: PathBuf,
        /// The I/O error.
        cause: std::io::Error,
    },
    /// A lower error with what was being done.
    #[error("{context}: {cause}")]
    Context {
        /// What was being done (`trajectory.file`, `training the maps`).
        context: String,
        /// The error.
        cause: Box<ExperimentError>,
    },
    /// An error in the experiment file `file`.
    #[error("{file}: {cause}")]
    InFile {
        /// The file (or `experiments/paper.toml (embedded)`).
        file: String,
        /// The error.
        cause: Box<ExperimentError>,
    },
    /// The arm model.
    #[error("{0}")]
    Arm(#[from] ArmError),
    /// The simulator.
    #[error("{0}")]
    Sim(#[from] SimError),
    /// The fuzzy maps.
    #[error("{0}")]
    Mapping(#[from] MappingError),
    /// A controller.
    #[error("{0}")]
    Control(#[from] ControlError),
    /// A fuzzy system.
    #[error("{0}")]
    Fis(#[from] FisError),
    /// A URDF arm (reading or cutting the chain); boxed, the chain's errors are large.
    #[error("{0}")]
    Chain(Box<fuzzymap_chain::ChainError>),
}

/// Where an [`ExperimentError`] is ([`ExperimentError::location`]); `None` where unknown.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct ErrorLocation<'a> {
    /// The experiment file, or the source name of a text (`experiments/paper.toml (embedded)`).
    pub file: Option<&'a str>,
    /// The key path (`arm.m1`, `simulation.duration_s`).
    pub key: Option<&'a str>,
    /// 1-based line in the text.
    pub line: Option<usize>,
    /// 1-based column in the text.
    pub column: Option<usize>,
}

/// `Result` with [`ExperimentError`].
pub type Result<T, E = ExperimentError> = core::result::Result<T, E>;

impl ExperimentError {
    /// An [`ExperimentError::Invalid`]. A value that is a number is written in the messages'
    /// one number format ([`fuzzymap_real::Num`]: `-1e308`, not 309 digits).
    pub(crate) fn invalid(
        key: impl Into<String>,
        value: impl core::fmt::Display,
        expected: impl Into<String>,
    ) -> Self {
        let text = value.to_string();
        let value = match text.parse::<f64>() {
            Ok(v) => fuzzymap_real::Num(v).to_string(),
            Err(_) => text,
        };
        ExperimentError::Invalid {
            key: key.into(),
            value,
            expected: expected.into(),
        }
    }

    /// Where the error is, looking through [`ExperimentError::InFile`] and
    /// [`ExperimentError::Context`]: the file (or source name), the key path, and the 1-based
    /// line and column in the text (TOML errors only).
    pub fn location(&self) -> ErrorLocation<'_> {
        match self {
            ExperimentError::InFile { file, cause } => ErrorLocation {
                file: Some(file),
                ..cause.location()
            },
            ExperimentError::Context { cause, .. } => cause.location(),
            ExperimentError::Invalid { key, .. } | ExperimentError::Budget { key, .. } => {
                ErrorLocation {
                    key: Some(key),
                    ..ErrorLocation::default()
                }
            }
            ExperimentError::Toml {
                key, line, column, ..
            } => ErrorLocation {
                file: None,
                key: key.as_deref(),
                line: *line,
                column: *column,
            },
            _ => ErrorLocation::default(),
        }
    }

    /// This error with what was being done.
    pub(crate) fn context(self, context: impl Into<String>) -> Self {
        ExperimentError::Context {
            context: context.into(),
            cause: Box::new(self),
        }
    }
}

/// `.context(…)` on results whose error converts into [`ExperimentError`].
pub(crate) trait ResultExt<T> {
    /// Wraps the error with what was being done.
    fn context_with(self, what: impl FnOnce() -> String) -> Result<T>;
}

impl<T, E: Into<ExperimentError>> ResultExt<T> for core::result::Result<T, E> {
    fn context_with(self, what: impl FnOnce() -> String) -> Result<T> {
        self.map_err(|e| e.into().context(what()))
    }
}

impl From<fuzzymap_chain::ChainError> for ExperimentError {
    fn from(e: fuzzymap_chain::ChainError) -> Self {
        ExperimentError::Chain(Box::new(e))
    }
}
