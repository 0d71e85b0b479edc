//! Sensitivities of the residuals to the parameters: a central finite-difference Jacobian,
//! its singular values and condition number (is the fit well posed?).

use fuzzymap_experiment::ControllerId;
use nalgebra::DMatrix;
use rayon::prelude::*;
use serde::Serialize;

use crate::error::Result;
use crate::objective::{residuals, Evaluator};
use crate::params::{PlantParameters, PARAMETERS, PARAMETER_COUNT};

/// Relative step of the finite differences, as a fraction of each parameter's range.
pub const STEP_FRACTION: f64 = 0.02;

/// The Jacobian ∂r/∂θ at a point, scaled by each parameter's range (so a column is the change
/// of the residuals over the whole bound), and what its singular values say.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Sensitivity {
    /// Residual names, rows (`pd.rms`, `pd.variance`, …).
    pub residuals: Vec<String>,
    /// Parameter names, columns.
    pub parameters: Vec<&'static str>,
    /// ∂r_i/∂θ_j · (upper_j − lower_j), row-major.
    pub jacobian: Vec<Vec<f64>>,
    /// Singular values of the rows of the fitted controllers, largest first.
    pub fitted_singular_values: Vec<f64>,
    /// σ_max / σ_min of those rows (∞ when σ_min = 0).
    pub fitted_condition_number: f64,
    /// The right singular vector of the smallest singular value of those rows: the
    /// combination of (range-scaled) parameters the fitted numbers determine least.
    pub fitted_weakest_direction: Vec<f64>,
    /// Singular values of all rows.
    pub all_singular_values: Vec<f64>,
    /// σ_max / σ_min of all rows.
    pub all_condition_number: f64,
}

fn weakest_direction(rows: &[Vec<f64>]) -> Vec<f64> {
    let m = DMatrix::from_fn(rows.len(), PARAMETER_COUNT, |i, j| rows[i][j]);
    let svd = m.svd(false, true);
    let Some(v_t) = svd.v_t else {
        return Vec::new();
    };
    let s = &svd.singular_values;
    let k = (0..s.len())
        .min_by(|&a, &b| s[a].total_cmp(&s[b]))
        .unwrap_or(0);
    // A sign convention, so the same fit prints the same vector: largest entry positive.
    let row: Vec<f64> = v_t.row(k).iter().copied().collect();
    let big = row
        .iter()
        .copied()
        .fold(0.0, |a: f64, b| if b.abs() > a.abs() { b } else { a });
    row.iter()
        .map(|v| if big < 0.0 { -v } else { *v })
        .collect()
}

fn singular_values(rows: &[Vec<f64>]) -> (Vec<f64>, f64) {
    let m = DMatrix::from_fn(rows.len(), PARAMETER_COUNT, |i, j| rows[i][j]);
    let mut s: Vec<f64> = m.singular_values().iter().copied().collect();
    s.sort_by(|a, b| b.total_cmp(a));
    let cond = match (s.first(), s.last()) {
        (Some(&hi), Some(&lo)) if lo > 0.0 => hi / lo,
        _ => f64::INFINITY,
    };
    (s, cond)
}

/// The Jacobian of the residuals of `ids` at `p`; `fitted_rows` of them (from the top) are the
/// fitted controllers'. Each step is [`STEP_FRACTION`] of the range, central where both sides
/// lie within the bounds and one-sided at a bound; the 2 × 4 points run in parallel.
///
/// # Errors
/// A plant or controller that refuses.
pub fn sensitivity(
    eval: &Evaluator<'_>,
    p: &PlantParameters,
    ids: &[ControllerId],
    fitted_rows: usize,
) -> Result<Sensitivity> {
    let theta = p.to_vector();
    let points: Vec<(usize, f64, f64)> = PARAMETERS
        .iter()
        .enumerate()
        .map(|(j, info)| {
            let h = STEP_FRACTION * (info.upper - info.lower);
            let hi = (theta[j] + h).min(info.upper);
            let lo = (theta[j] - h).max(info.lower);
            (j, lo, hi)
        })
        .collect();
    let at = |j: usize, v: f64| {
        let mut t = theta;
        t[j] = v;
        eval.compare(&PlantParameters::from_vector(&t), ids)
            .map(|c| residuals(&c))
    };
    let columns: Vec<Vec<f64>> = points
        .par_iter()
        .map(|&(j, lo, hi)| {
            let (r_hi, r_lo) = rayon::join(|| at(j, hi), || at(j, lo));
            let (r_hi, r_lo) = (r_hi?, r_lo?);
            let range = PARAMETERS[j].upper - PARAMETERS[j].lower;
            Ok(r_hi
                .iter()
                .zip(&r_lo)
                .map(|(a, b)| (a - b) / (hi - lo) * range)
                .collect())
        })
        .collect::<Result<_>>()?;
    let rows = columns.first().map_or(0, Vec::len);
    let jacobian: Vec<Vec<f64>> = (0..rows)
        .map(|i| columns.iter().map(|c| c[i]).collect())
        .collect();
    let (fitted_singular_values, fitted_condition_number) =
        singular_values(&jacobian[..fitted_rows.min(rows)]);
    let fitted_weakest_direction = weakest_direction(&jacobian[..fitted_rows.min(rows)]);
    let (all_singular_values, all_condition_number) = singular_values(&jacobian);
    Ok(Sensitivity {
        residuals: ids
            .iter()
            .flat_map(|id| {
                [
                    format!("{}.rms", id.key()),
                    format!("{}.variance", id.key()),
                ]
            })
            .collect(),
        parameters: PARAMETERS.iter().map(|p| p.name).collect(),
        jacobian,
        fitted_singular_values,
        fitted_condition_number,
        fitted_weakest_direction,
        all_singular_values,
        all_condition_number,
    })
}
