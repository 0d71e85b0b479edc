//! `calibration.md`: ideal and calibrated side by side with the paper's numbers.

use core::fmt::Write as _;

use crate::calibrate::Calibration;
use crate::objective::Comparison;

fn pct(r: f64) -> String {
    format!("{:+.1} %", 100.0 * r)
}

fn rows(out: &mut String, ideal: &[Comparison], cal: &[Comparison], all: &[Comparison]) {
    for ((i, c), a) in ideal.iter().zip(cal).zip(all) {
        let _ = writeln!(
            out,
            "| {} | RMS, mm | {:.2} | {:.3} ({}) | {:.3} ({}) | {:.3} ({}) |",
            c.controller,
            c.paper_rms_error_m * 1e3,
            i.rms_error_m * 1e3,
            pct(i.rms_residual),
            c.rms_error_m * 1e3,
            pct(c.rms_residual),
            a.rms_error_m * 1e3,
            pct(a.rms_residual),
        );
        let _ = writeln!(
            out,
            "| {} | variance, 10⁻⁶ m² | {:.2} | {:.3} ({}) | {:.3} ({}) | {:.3} ({}) |",
            c.controller,
            c.paper_variance_m2 * 1e6,
            i.variance_m2 * 1e6,
            pct(i.variance_residual),
            c.variance_m2 * 1e6,
            pct(c.variance_residual),
            a.variance_m2 * 1e6,
            pct(a.variance_residual),
        );
    }
}

/// The Markdown table and the parameters of a calibration.
pub fn markdown(c: &Calibration) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "# Calibration of the plant friction to §6\n");
    let _ = writeln!(
        s,
        "Experiment: {}; seed {}, at most {} Nelder–Mead iterations per fit.\n",
        c.experiment, c.config.seed, c.config.max_iters
    );
    let _ = writeln!(
        s,
        "Fitted: PD and PD+MBT (four numbers); PD+FMT low cost is predicted. Residuals are \
         (simulated − paper) / paper; the cost is Σ (r / tolerance)² with the goal's \
         tolerances, 10 % on an RMS and 25 % on a variance.\n"
    );
    let _ = writeln!(
        s,
        "| controller | metric | paper | ideal plant | calibrated (fit on 4, FMT predicted) | fit on all 6 |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|");
    rows(&mut s, &c.ideal, &c.calibrated, &c.calibrated_all);
    let _ = writeln!(
        s,
        "\n| parameter | unit | bounds | calibrated | fit on all 6 |\n|---|---|---|---|---|"
    );
    let (a, b) = (
        c.fit.parameters.to_vector(),
        c.fit_all.parameters.to_vector(),
    );
    for (i, p) in c.parameters.iter().enumerate() {
        let _ = writeln!(
            s,
            "| {} | {} | {} … {} | {:.4} | {:.4} |",
            p.name, p.unit, p.lower, p.upper, a[i], b[i]
        );
    }
    let _ = writeln!(
        s,
        "\nStribeck velocity fixed at {} rad/s. Cost Σ(r/tol)²: {:.4e} (4 numbers, {} evaluations, {}); \
         {:.4e} (6 numbers, {} evaluations, {}).\n",
        c.stribeck_velocity_rad_s,
        c.fit.cost,
        c.fit.evaluations,
        c.fit.termination,
        c.fit_all.cost,
        c.fit_all.evaluations,
        c.fit_all.termination
    );
    let sv = &c.sensitivity;
    let _ = writeln!(
        s,
        "Sensitivity (∂r/∂θ × range) at the calibrated point: singular values of the four \
         fitted rows {:?}, condition number {:.3e}; of all six rows {:?}, condition number \
         {:.3e}.",
        sv.fitted_singular_values
            .iter()
            .map(|v| format!("{v:.3e}"))
            .collect::<Vec<_>>(),
        sv.fitted_condition_number,
        sv.all_singular_values
            .iter()
            .map(|v| format!("{v:.3e}"))
            .collect::<Vec<_>>(),
        sv.all_condition_number
    );
    let _ = writeln!(
        s,
        "Least determined combination of the range-scaled parameters {:?}: {:?}.",
        sv.parameters,
        sv.fitted_weakest_direction
            .iter()
            .map(|v| format!("{v:+.3}"))
            .collect::<Vec<_>>()
    );
    s
}
