//! The objective: the §6 metrics of the simulated controllers against the paper's measured
//! ones, as relative errors.

use fuzzymap_experiment::{self as experiment, ControllerId, Experiment};
use fuzzymap_mapping::{MapSet, Progress};
use rayon::prelude::*;
use serde::Serialize;

use crate::error::Result;
use crate::params::PlantParameters;

/// The controllers whose metrics are fitted: PD and PD+MBT (four numbers).
pub const FITTED: [ControllerId; 2] = [ControllerId::Pd, ControllerId::Mbt];

/// The controller predicted as a validation: PD+FMT with the low-cost maps (two numbers).
pub const VALIDATION: ControllerId = ControllerId::FmtLowcost;

/// All three controllers the paper measured, in residual order.
pub const ALL: [ControllerId; 3] = [
    ControllerId::Pd,
    ControllerId::Mbt,
    ControllerId::FmtLowcost,
];

/// The relative residual given to each metric of a run that failed (diverged): larger than any
/// plausible fit, finite so the simplex can move away from it.
pub const FAILED_RESIDUAL: f64 = 10.0;

/// One controller's simulated and measured §6 metrics (whole run).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Comparison {
    /// Controller key (`pd`, `mbt`, `fmt_lowcost`).
    pub controller: &'static str,
    /// Simulated RMS of e, m (NaN for a failed run).
    pub rms_error_m: f64,
    /// Simulated variance of e, m².
    pub variance_m2: f64,
    /// The paper's RMS ("quadratic error"), m.
    pub paper_rms_error_m: f64,
    /// The paper's variance, m².
    pub paper_variance_m2: f64,
    /// (simulated − paper) / paper of the RMS.
    pub rms_residual: f64,
    /// (simulated − paper) / paper of the variance.
    pub variance_residual: f64,
}

impl Comparison {
    /// The two residuals, RMS first.
    pub fn residuals(&self) -> [f64; 2] {
        [self.rms_residual, self.variance_residual]
    }
}

/// Simulates controllers of an experiment under trial plant parameters. The fuzzy maps of
/// PD+FMT are trained once here: they depend on `[arm]` and `[mapping]`, not on `[plant]`.
pub struct Evaluator<'a> {
    exp: &'a Experiment,
    maps: MapSet,
}

impl core::fmt::Debug for Evaluator<'_> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Evaluator")
            .field("experiment", &self.exp.source)
            .finish_non_exhaustive()
    }
}

impl<'a> Evaluator<'a> {
    /// Trains the validation controller's maps.
    ///
    /// # Errors
    /// A training failure.
    pub fn new(exp: &'a Experiment, progress: &dyn Progress) -> Result<Self> {
        let maps = experiment::maps_for(exp, VALIDATION, None, progress)?;
        Ok(Evaluator { exp, maps })
    }

    /// The experiment.
    pub fn experiment(&self) -> &Experiment {
        self.exp
    }

    /// Simulates each of `ids` under `p`, in parallel, and compares with the paper.
    ///
    /// # Errors
    /// A plant or controller that refuses its parameters (a diverged run is not an error: its
    /// residuals are [`FAILED_RESIDUAL`]).
    pub fn compare(&self, p: &PlantParameters, ids: &[ControllerId]) -> Result<Vec<Comparison>> {
        let sim = p.simulator(&self.exp.sim, [self.exp.arm.mu1, self.exp.arm.mu2])?;
        ids.par_iter()
            .map(|&id| {
                let mut controller = experiment::controller(self.exp, id, &self.maps)?;
                let run = sim.run(&mut *controller, &*self.exp.trajectory, &mut ());
                Ok(comparison(id, run.ok().map(|o| o.metrics.whole)))
            })
            .collect()
    }
}

fn comparison(id: ControllerId, m: Option<fuzzymap_sim::WindowMetrics>) -> Comparison {
    let paper = id.info().paper.unwrap_or(experiment::PAPER_TRACKING[0]);
    let (rms, var) = m.map_or((f64::NAN, f64::NAN), |m| (m.rms_error_m, m.variance_m2));
    let rel = |sim: f64, paper: f64| {
        if sim.is_finite() {
            (sim - paper) / paper
        } else {
            FAILED_RESIDUAL
        }
    };
    Comparison {
        controller: id.key(),
        rms_error_m: rms,
        variance_m2: var,
        paper_rms_error_m: paper.rms_error_m,
        paper_variance_m2: paper.variance_m2,
        rms_residual: rel(rms, paper.rms_error_m),
        variance_residual: rel(var, paper.variance_m2),
    }
}

/// The residual vector of comparisons: RMS and variance of each, in order.
pub fn residuals(c: &[Comparison]) -> Vec<f64> {
    c.iter().flat_map(Comparison::residuals).collect()
}

/// The goal's tolerance on the RMS (issue 12): within 10 % of the paper's.
pub const RMS_TOLERANCE: f64 = 0.10;

/// The goal's tolerance on the variance: within 25 % of the paper's.
pub const VARIANCE_TOLERANCE: f64 = 0.25;

/// The cost: Σ (r / tolerance)² over the relative residuals, each divided by the goal's
/// tolerance of its kind ([`RMS_TOLERANCE`], [`VARIANCE_TOLERANCE`]), so that a term below 1
/// is a number within the goal. (Unweighted, the fit spends the variances' slack on
/// matching them to a few per cent while the PD RMS stays 14 % high.)
pub fn cost(c: &[Comparison]) -> f64 {
    c.iter()
        .map(|c| {
            let (a, b) = (
                c.rms_residual / RMS_TOLERANCE,
                c.variance_residual / VARIANCE_TOLERANCE,
            );
            a * a + b * b
        })
        .sum()
}
