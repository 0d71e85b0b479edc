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
    /// The task has M coordinates where the Jacobian must be square (M = N joints) for J⁻¹.
    #[error(
        "the task Jacobian is {task} × {joints}: PD+MBT/PD+FMT need a square task Jacobian \
         (task dimension = number of joints); no null-space term is implemented"
    )]
    NotSquare {
        /// The number of joints N.
        joints: usize,
        /// The task dimension M.
        task: usize,
    },
    /// The task type has a different dimension than the one the chain was instantiated with.
    #[error("a {task} task has {expected} coordinates: the model was built for {found}")]
    TaskDimension {
        /// The task (`"position"`, `"planar"`, `"pose"`).
        task: &'static str,
        /// Its dimension.
        expected: usize,
        /// The M given.
        found: usize,
    },
    /// A planar task on a chain whose joint does not move in the base x-y plane.
    #[error(
        "joint {} is not planar: its axis has base-z component {} at q = 0, expected ±1 \
         (revolute) or 0 (prismatic) for a planar (x, y, phi) task",
        .joint + 1, Num(*.axis_z)
    )]
    NotPlanar {
        /// The 0-based joint index.
        joint: usize,
        /// The axis' base-z component at q = 0.
        axis_z: f64,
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
