//! Nelder–Mead on the bounded parameters (argmin), with progress through an observer.
//!
//! Why Nelder–Mead: four parameters, an objective that costs two 20 s closed loops per point
//! and has no gradient (the runs are deterministic but the metrics are sums over 20,000
//! samples of a discontinuous-in-the-limit friction model); the simplex needs about n + 1
//! evaluations to start and one or two per iteration, where a particle swarm of the usual
//! 20–40 particles needs that many per iteration. The bounds enter through the sin transform
//! of [`crate::params::to_bounded`].

use core::cell::Cell;

use argmin::core::{CostFunction, Executor, State};
use argmin::solver::neldermead::NelderMead;
use fuzzymap_experiment::ControllerId;
use fuzzymap_sim::NormalRng;
use serde::Serialize;

use crate::error::{CalibrateError, Result};
use crate::objective::{cost, Evaluator};
use crate::params::{to_bounded, to_unbounded, PlantParameters, PARAMETERS, PARAMETER_COUNT};

/// Settings of one calibration.
///
/// | Name | Default | Unit | Meaning |
/// |---|---|---|---|
/// | `seed` | 1 | – | picks the start point inside the bounds |
/// | `max_iters` | 80 | – | Nelder–Mead iterations per fit |
/// | `sd_tolerance` | 1e-6 | – | stop when the simplex' costs differ by less (std) |
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CalibrationConfig {
    /// Seed of the start point.
    pub seed: u64,
    /// Iterations per fit.
    pub max_iters: u64,
    /// Standard deviation of the simplex' costs at which the fit stops.
    pub sd_tolerance: f64,
}

impl Default for CalibrationConfig {
    fn default() -> Self {
        CalibrationConfig {
            seed: 1,
            max_iters: 80,
            sd_tolerance: 1e-6,
        }
    }
}

impl CalibrationConfig {
    /// Checks the settings.
    ///
    /// # Errors
    /// [`CalibrateError::InvalidSetting`] for zero iterations or a non-positive tolerance.
    pub fn validate(&self) -> Result<()> {
        if self.max_iters == 0 {
            return Err(CalibrateError::InvalidSetting {
                key: "max_iters",
                value: "0".into(),
                expected: "at least 1 iteration",
            });
        }
        if !(self.sd_tolerance.is_finite() && self.sd_tolerance > 0.0) {
            return Err(CalibrateError::InvalidSetting {
                key: "sd_tolerance",
                value: self.sd_tolerance.to_string(),
                expected: "a finite tolerance > 0",
            });
        }
        Ok(())
    }

    /// The start point: each parameter uniform in the middle half of its bounds, from `seed`.
    pub fn start(&self) -> PlantParameters {
        let mut rng = NormalRng::new(self.seed);
        let mut theta = [0.0; PARAMETER_COUNT];
        for (t, p) in theta.iter_mut().zip(&PARAMETERS) {
            let u = (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
            *t = p.lower + (p.upper - p.lower) * (0.25 + 0.5 * u);
        }
        PlantParameters::from_vector(&theta)
    }
}

/// Sees the calibration's progress (no-op for `()`).
pub trait CalibrationObserver: Sync {
    /// After each objective evaluation of `stage`, with the number of evaluations so far and
    /// the best cost seen.
    fn on_evaluation(&self, stage: &str, evaluations: usize, best_cost: f64) {
        let _ = (stage, evaluations, best_cost);
    }
}

impl CalibrationObserver for () {}

/// The outcome of one fit.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Fit {
    /// The controllers fitted.
    pub fitted: Vec<&'static str>,
    /// Where it started.
    pub start: PlantParameters,
    /// The best parameters.
    pub parameters: PlantParameters,
    /// Σ r² at the best parameters.
    pub cost: f64,
    /// Nelder–Mead iterations.
    pub iterations: u64,
    /// Objective evaluations (each simulates every fitted controller once).
    pub evaluations: usize,
    /// Why it stopped (argmin's reason).
    pub termination: String,
}

struct Problem<'a> {
    eval: &'a Evaluator<'a>,
    ids: &'a [ControllerId],
    observer: &'a dyn CalibrationObserver,
    stage: &'a str,
    count: Cell<usize>,
    best: Cell<f64>,
}

impl CostFunction for Problem<'_> {
    type Param = Vec<f64>;
    type Output = f64;

    fn cost(&self, z: &Vec<f64>) -> core::result::Result<f64, argmin::core::Error> {
        let theta = to_bounded(z);
        let c = self
            .eval
            .compare(&PlantParameters::from_vector(&theta), self.ids)?;
        let value = cost(&c);
        self.count.set(self.count.get() + 1);
        if value < self.best.get() {
            self.best.set(value);
        }
        self.observer
            .on_evaluation(self.stage, self.count.get(), self.best.get());
        Ok(value)
    }
}

/// Fits the parameters so that `ids`' metrics match the paper's, from `start`.
///
/// # Errors
/// A controller or plant that refuses, or the optimiser's failure.
pub fn fit(
    eval: &Evaluator<'_>,
    ids: &[ControllerId],
    start: PlantParameters,
    config: &CalibrationConfig,
    observer: &dyn CalibrationObserver,
    stage: &str,
) -> Result<Fit> {
    config.validate()?;
    let z0 = to_unbounded(&start.to_vector());
    // The simplex: z0 and z0 + 0.4 e_i (about a fifth of each range near the middle).
    let mut simplex = vec![z0.clone()];
    for i in 0..PARAMETER_COUNT {
        let mut z = z0.clone();
        z[i] += if z[i] > 1.0 { -0.4 } else { 0.4 };
        simplex.push(z);
    }
    let opt = |e: argmin::core::Error| CalibrateError::Optimiser {
        message: e.to_string(),
    };
    let solver = NelderMead::new(simplex)
        .with_sd_tolerance(config.sd_tolerance)
        .map_err(opt)?;
    let problem = Problem {
        eval,
        ids,
        observer,
        stage,
        count: Cell::new(0),
        best: Cell::new(f64::INFINITY),
    };
    let res = Executor::new(problem, solver)
        .configure(|s| s.max_iters(config.max_iters))
        .run()
        .map_err(opt)?;
    let state = res.state();
    let z = state.get_best_param().cloned().unwrap_or(z0);
    Ok(Fit {
        fitted: ids.iter().map(|id| id.key()).collect(),
        start,
        parameters: PlantParameters::from_vector(&to_bounded(&z)),
        cost: state.get_best_cost(),
        iterations: state.get_iter(),
        evaluations: res.problem.problem.as_ref().map_or(0, |p| p.count.get()),
        termination: state.get_termination_status().to_string(),
    })
}
