//! Errors of the manipulator models.

use fuzzymap_arm::ArmError;
use fuzzymap_chain::ChainError;
use fuzzymap_real::Num;

/// What can go wrong evaluating a manipulator model.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ManipulatorError {
    /// The closed-form SCARA failed (singular J with det J, non-finite state, …).
    #[error(transparent)]
    Arm {
        /// The arm's error.
        #[from]
        source: ArmError,
    },
    /// The serial chain failed (inertia matrix not positive definite, …).
    #[error(transparent)]
    Chain {
        /// The chain's error.
        #[from]
        source: ChainError,
    },
    /// The square task Jacobian is singular or nearly so: J⁻¹ v cannot be applied.
    #[error(
        "singular task Jacobian ({dim} × {dim}): smallest pivot {} at column {}, \
         expected |pivot| > {} (det J = {det:e})",
        Num(*.pivot), .column + 1, Num(*.tolerance)
    )]
    Singular {
        /// The task dimension M = N.
        dim: usize,
        /// The 0-based column where elimination found the small pivot.
        column: usize,
        /// That pivot (units of the Jacobian's column: m/rad or rad/rad).
        pivot: f64,
        /// The threshold on |pivot|.
        tolerance: f64,
        /// det J of the factored matrix (product of the pivots so far, sign included).
        det: f64,
    },
    /// A state or torque is NaN or infinite.
    #[error("non-finite {what}")]
    NonFinite {
        /// Which quantity.
        what: &'static str,
    },
}

/// Result alias of the manipulator crate.
pub type Result<T> = core::result::Result<T, ManipulatorError>;
