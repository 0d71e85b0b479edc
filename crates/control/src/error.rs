//! Errors of the controllers.

use fuzzymap_real::Num;

use fuzzymap_arm::ArmError;
use fuzzymap_fis::FisError;
use fuzzymap_manipulator::ManipulatorError;

/// What can go wrong in a controller.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ControlError {
    /// A measurement, a reference, the time or the computed torque is NaN or infinite.
    #[error("non-finite {what}: the controller refuses to output a torque")]
    NonFinite {
        /// Which quantity (`"joint state"`, `"reference"`, `"time"`, `"torque"`, …).
        what: &'static str,
    },
    /// A gain is not a finite number > 0.
    #[error("gain `{name}` = {}: expected a finite number > 0", Num(*.value))]
    InvalidGain {
        /// `"kp"` or `"kd"`.
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// A fuzzy map does not have the number of inputs or outputs the controller needs.
    #[error("fuzzy map `{map}` has {found} {what}: expected {expected}")]
    MapShape {
        /// Which map (`"jt11"`, `"bjinv21"`, `"kt21"`, …).
        map: &'static str,
        /// `"inputs"` or `"outputs"`.
        what: &'static str,
        /// What the map has.
        found: usize,
        /// What was expected (e.g. `"1 or 2"`).
        expected: &'static str,
    },
    /// The arm model failed: singular Jacobian (with det J), unreachable point, …
    #[error(transparent)]
    Arm {
        /// The arm's error.
        #[from]
        source: ArmError,
    },
    /// The manipulator model failed: a singular task Jacobian (with its pivot and det J), a
    /// non-square task, an inertia matrix that is not positive definite, …
    #[error(transparent)]
    Manipulator {
        /// The model's error.
        source: ManipulatorError,
    },
    /// A fuzzy map failed: no rule fired under [`fuzzymap_fis::NoFirePolicy::Error`], …
    #[error("fuzzy map `{map}`: {source}")]
    Fis {
        /// Which map.
        map: &'static str,
        /// The inference engine's error.
        source: FisError,
    },
}

impl From<ManipulatorError> for ControlError {
    /// The SCARA's own errors stay [`ControlError::Arm`] (as the SCARA laws always reported
    /// them); every other model error is [`ControlError::Manipulator`].
    fn from(e: ManipulatorError) -> Self {
        match e {
            ManipulatorError::Arm { source } => ControlError::Arm { source },
            source => ControlError::Manipulator { source },
        }
    }
}

/// Result alias of the control crate.
pub type Result<T> = core::result::Result<T, ControlError>;
