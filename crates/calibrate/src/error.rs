//! Errors of the calibration.

use fuzzymap_experiment::ExperimentError;
use fuzzymap_sim::SimError;

/// What can go wrong when calibrating.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum CalibrateError {
    /// A setting of the calibration is out of range.
    #[error("calibration setting `{key}` = {value}: expected {expected}")]
    InvalidSetting {
        /// The setting's name.
        key: &'static str,
        /// The value given (as text).
        value: String,
        /// What was expected.
        expected: &'static str,
    },
    /// The experiment (maps, controllers) refused.
    #[error(transparent)]
    Experiment(#[from] ExperimentError),
    /// The plant refused a parameter (outside the bounds should never reach it).
    #[error(transparent)]
    Sim(#[from] SimError),
    /// The optimiser failed.
    #[error("the optimiser failed: {message}")]
    Optimiser {
        /// argmin's message.
        message: String,
    },
    /// The experiment text could not be rewritten with the calibrated parameters.
    #[error("writing the calibrated experiment: {message}")]
    Toml {
        /// What went wrong.
        message: String,
    },
}

/// Result alias of the calibration.
pub type Result<T> = core::result::Result<T, CalibrateError>;
