//! The crate's error type.

use fuzzymap_real::Num;

use fuzzymap_anfis::AnfisError;
use fuzzymap_arm::ArmError;
use fuzzymap_chain::ChainError;
use fuzzymap_fis::FisError;

/// What can go wrong while configuring, training, loading or checking fuzzy maps.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum MappingError {
    /// A configuration value out of its domain.
    #[error("mapping.{key} = {value}: expected {expected}")]
    Config {
        /// The key path below `[mapping]` (`domain.train_points`, `jt.mfs`, …).
        key: String,
        /// The value given.
        value: String,
        /// What is accepted.
        expected: &'static str,
    },
    /// The arm model refused a point of the domain (unreachable, singular).
    #[error("arm model: {0}")]
    Arm(#[from] ArmError),
    /// A fuzzy system could not be evaluated or is invalid.
    #[error("map {setup}/{element}: {source}")]
    Fis {
        /// The setup.
        setup: String,
        /// The element.
        element: String,
        /// The cause.
        source: FisError,
    },
    /// Training an element failed.
    #[error("training {setup}/{element}: {source}")]
    Anfis {
        /// The setup.
        setup: String,
        /// The element.
        element: String,
        /// The cause.
        source: AnfisError,
    },
    /// A file or directory could not be read or written.
    #[error("{path}: {message}")]
    Io {
        /// The path.
        path: String,
        /// The operating system's message.
        message: String,
    },
    /// A map the setup needs is missing from a map directory.
    #[error("{path}: missing (setup {setup} needs element {element})")]
    MissingMap {
        /// The expected file.
        path: String,
        /// The setup.
        setup: String,
        /// The element.
        element: String,
    },
    /// A loaded map has a number of inputs the setup cannot use.
    #[error("{path}: {found} inputs; a {setup_kind} map takes {expected}")]
    MapInputs {
        /// The file.
        path: String,
        /// Inputs found.
        found: usize,
        /// What the kind of setup takes.
        expected: &'static str,
        /// The kind of setup.
        setup_kind: &'static str,
    },
    /// A map directory holds no setup directory that could be recognised.
    #[error("{path}: no map set found (expected sub-directories jt*, bjinv* or structured* with .fis files)")]
    NoMaps {
        /// The directory.
        path: String,
    },
    /// A matrix needed for Ψ is singular at a point of the domain.
    #[error(
        "the exact {matrix} is singular at angle {} rad, radius {} m",
        Num(*.angle), Num(*.radius)
    )]
    SingularExact {
        /// `"Jᵀ"` or `"B J⁻¹"`.
        matrix: &'static str,
        /// Angle, rad.
        angle: f64,
        /// Radius, m.
        radius: f64,
    },
    /// The chain model refused a state (n-joint maps).
    #[error("chain model: {0}")]
    Chain(#[from] ChainError),
    /// A size that grows as a product (grid points, rules, parameters) is above its budget.
    #[error("{what}: {value} is above the budget of {limit} ({hint})")]
    Budget {
        /// What was counted (`training grid points`, `rules of map jt_11`, …).
        what: String,
        /// The size asked for.
        value: usize,
        /// The budget.
        limit: usize,
        /// How to get under it.
        hint: String,
    },
    /// An exact n × n matrix is singular at a joint state of the domain.
    #[error("the exact {matrix} is singular at q = {q:?} rad")]
    SingularAtState {
        /// `"J"`, `"Jᵀ"` or `"B J⁻¹"`.
        matrix: &'static str,
        /// The joint state, rad.
        q: Vec<f64>,
    },
    /// The arm lacks the structure a structured map set needs.
    #[error("structured maps: {reason}")]
    Structure {
        /// Why (which joint, which axis, what was expected).
        reason: String,
    },
}

impl MappingError {
    /// An I/O error on `path`.
    pub fn io(path: &std::path::Path, e: &std::io::Error) -> Self {
        MappingError::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        }
    }
}

/// The crate's result type.
pub type Result<T> = core::result::Result<T, MappingError>;
