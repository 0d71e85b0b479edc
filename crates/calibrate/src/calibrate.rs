//! The whole calibration: fit on PD and PD+MBT, predict PD+FMT, sensitivities, refit on all
//! six numbers, and the ideal plant for comparison.

use fuzzymap_mapping::Progress;
use serde::Serialize;

use crate::error::Result;
use crate::fit::{fit, CalibrationConfig, CalibrationObserver, Fit};
use crate::objective::{Comparison, Evaluator, ALL, FITTED};
use crate::params::{ParameterInfo, PlantParameters, PARAMETERS, STRIBECK_VELOCITY_RAD_S};
use crate::sensitivity::{sensitivity, Sensitivity};
use fuzzymap_experiment::Experiment;

/// The parameters of the ideal plant: no Coulomb or Stribeck friction, Table 1's μ.
pub const IDEAL: PlantParameters = PlantParameters {
    coulomb_nm: [0.0, 0.0],
    static_ratio: 1.0,
    viscous_scale: 1.0,
};

/// Everything `calibration.json` holds.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Calibration {
    /// The experiment calibrated.
    pub experiment: String,
    /// The settings.
    pub config: CalibrationConfig,
    /// The identified parameters and their bounds.
    pub parameters: [ParameterInfo; 4],
    /// v_s, fixed, rad/s.
    pub stribeck_velocity_rad_s: f64,
    /// The ideal plant's metrics against the paper's (PD, PD+MBT, PD+FMT low cost).
    pub ideal: Vec<Comparison>,
    /// The fit on PD and PD+MBT (four numbers): the calibrated parameters.
    pub fit: Fit,
    /// All three controllers at the calibrated parameters: PD and PD+MBT fitted, PD+FMT low
    /// cost predicted.
    pub calibrated: Vec<Comparison>,
    /// Sensitivities at the calibrated parameters (rows: all six residuals; the first four
    /// are the fitted ones).
    pub sensitivity: Sensitivity,
    /// The fit on all six numbers, started from the calibrated parameters.
    pub fit_all: Fit,
    /// All three controllers at the six-number fit.
    pub calibrated_all: Vec<Comparison>,
}

/// Calibrates the plant of `exp` (see the crate documentation).
///
/// # Errors
/// A map-training failure, a controller that refuses, the optimiser's failure.
pub fn calibrate(
    exp: &Experiment,
    config: &CalibrationConfig,
    progress: &dyn Progress,
    observer: &dyn CalibrationObserver,
) -> Result<Calibration> {
    config.validate()?;
    let eval = Evaluator::new(exp, progress)?;
    let ideal = eval.compare(&IDEAL, &ALL)?;
    let first = fit(
        &eval,
        &FITTED,
        config.start(),
        config,
        observer,
        "fit PD, PD+MBT",
    )?;
    let calibrated = eval.compare(&first.parameters, &ALL)?;
    let sens = sensitivity(&eval, &first.parameters, &ALL, 2 * FITTED.len())?;
    let all = fit(
        &eval,
        &ALL,
        first.parameters,
        config,
        observer,
        "fit all six",
    )?;
    let calibrated_all = eval.compare(&all.parameters, &ALL)?;
    Ok(Calibration {
        experiment: exp.source.clone(),
        config: *config,
        parameters: PARAMETERS,
        stribeck_velocity_rad_s: STRIBECK_VELOCITY_RAD_S,
        ideal,
        fit: first,
        calibrated,
        sensitivity: sens,
        fit_all: all,
        calibrated_all,
    })
}

/// The experiment file `calibrate` writes: a header naming the command, then `text` (the
/// calibrated experiment, `source` its name) with `[plant]`'s friction keys set to `p`.
///
/// # Errors
/// [`crate::CalibrateError::Toml`] when `text` is not a TOML table.
pub fn calibrated_experiment(
    text: &str,
    source: &str,
    config: &CalibrationConfig,
    p: &PlantParameters,
) -> Result<String> {
    let header = format!(
        "# Written by `fuzzymap calibrate --seed {} --max-iters {}` from {}: the [plant] friction\n\
         # keys (coulomb_nm, static_friction_nm, stribeck_velocity_rad_s, friction_scale) fitted to\n\
         # the paper's PD and PD+MBT metrics; see calibration.json.\n",
        config.seed, config.max_iters, source
    );
    Ok(header + &p.rewrite_experiment(text)?)
}
