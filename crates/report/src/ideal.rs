//! The finding that compares this experiment's plant with the ideal one (issue 12, item 2),
//! measured by the distance of each to the paper's §6.1 RMS errors.

use crate::data::{ControllerRun, ReportData};

/// The largest |relative deviation| of the whole-run RMS error from the paper's, over the
/// controllers the paper measured, on this plant and on the ideal one (fractions).
fn worst_deviations(runs: &[ControllerRun]) -> Option<(f64, f64, usize)> {
    let pairs: Vec<(f64, f64)> = runs
        .iter()
        .filter_map(|r| {
            let p = r
                .paper
                .as_ref()
                .filter(|p| p.rms_error_m > 0.0)?
                .rms_error_m;
            let ideal = r.ideal.as_ref()?.rms_error_m;
            Some(((r.whole.rms_error_m - p).abs() / p, (ideal - p).abs() / p))
        })
        .collect();
    let worst = |f: fn(&(f64, f64)) -> f64| pairs.iter().map(f).fold(0.0, f64::max);
    (!pairs.is_empty()).then(|| (worst(|q| q.0), worst(|q| q.1), pairs.len()))
}

/// This plant against the ideal one, measured by the distance to the paper's RMS errors (only
/// when the report has ideal-plant runs).
pub(crate) fn plant_vs_ideal(data: &ReportData) -> Option<String> {
    let (plant, ideal, n) = worst_deviations(&data.controllers)?;
    let verdict = if plant < ideal {
        "this plant is closer to the paper's robot than the ideal one"
    } else {
        "this plant is not closer to the paper's robot than the ideal one"
    };
    Some(format!(
        "With this experiment's plant every RMS error is within {:.1} % of the paper's, \
         against {:.1} % on the ideal plant (the largest relative deviation over the {n} \
         controllers the paper measured; whole run): {verdict}.",
        plant * 100.0,
        ideal * 100.0
    ))
}
