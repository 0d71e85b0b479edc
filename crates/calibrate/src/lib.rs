#![doc = include_str!("../README.md")]
#![forbid(unsafe_code)]

mod calibrate;
mod error;
mod fit;
mod objective;
mod params;
mod report;
mod sensitivity;

pub use calibrate::{calibrate, calibrated_experiment, Calibration, IDEAL};
pub use error::{CalibrateError, Result};
pub use fit::{fit, CalibrationConfig, CalibrationObserver, Fit};
pub use objective::{
    cost, residuals, Comparison, Evaluator, ALL, FAILED_RESIDUAL, FITTED, RMS_TOLERANCE,
    VALIDATION, VARIANCE_TOLERANCE,
};
pub use params::{
    to_bounded, to_unbounded, ParameterInfo, PlantParameters, PARAMETERS, PARAMETER_COUNT,
    STRIBECK_VELOCITY_RAD_S,
};
pub use report::markdown;
pub use sensitivity::{sensitivity, Sensitivity, STEP_FRACTION};
