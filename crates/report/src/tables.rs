//! The report's tables, as plain rows of text, rendered by both `html` and `markdown`.

use serde::Serialize;

use crate::context::DomainFacts;
use crate::data::{ControllerRun, MapTable, ReportData};
use crate::text::windows_left_out;

/// One table: a caption, a header and rows of already formatted cells.
#[derive(Debug, Clone, Serialize)]
pub struct Table {
    /// HTML anchor, e.g. `tab-tracking`.
    pub id: String,
    /// Caption (what the table shows and what it is compared with).
    pub caption: String,
    /// Column headings.
    pub header: Vec<String>,
    /// Rows of cells (each as long as `header`).
    pub rows: Vec<Vec<String>>,
}

fn strings<const N: usize>(cells: [&str; N]) -> Vec<String> {
    cells.iter().map(|s| (*s).to_owned()).collect()
}

fn mm(v: f64) -> String {
    format!("{:.3}", v * 1e3)
}

fn micro(v: f64) -> String {
    format!("{:.3}", v * 1e6)
}

fn opt(v: Option<f64>, f: fn(f64) -> String) -> String {
    v.map_or_else(|| "—".to_owned(), f)
}

/// The experiment settings used.
pub(crate) fn settings(data: &ReportData) -> Table {
    Table {
        id: "tab-settings".into(),
        caption: "Experiment settings used (`spec/experiment.md` readings of the paper)".into(),
        header: strings(["setting", "value"]),
        rows: data
            .experiment_settings
            .iter()
            .map(|(k, v)| vec![k.clone(), v.clone()])
            .collect(),
    }
}

/// §6.1: tracking metrics of every controller beside the paper's.
pub(crate) fn tracking(data: &ReportData) -> Table {
    let rows = data
        .controllers
        .iter()
        .map(|r| {
            let p = r.paper.as_ref();
            vec![
                r.label.clone(),
                mm(r.whole.rms_error_m),
                micro(r.whole.variance_m2),
                mm(r.whole.max_error_m),
                mm(r.excl.rms_error_m),
                micro(r.excl.variance_m2),
                mm(r.excl.max_error_m),
                opt(p.map(|p| p.rms_error_m), |v| format!("{:.2}", v * 1e3)),
                opt(p.map(|p| p.variance_m2), |v| format!("{:.2}", v * 1e6)),
            ]
        })
        .collect();
    Table {
        id: "tab-tracking".into(),
        caption: format!(
            "§6.1 — Tracking error of every controller (simulation) beside the paper's \
             measurements on its robot (reference data). RMS is the paper's \"quadratic \
             error\"; \"w/o jumps\" leaves out {}.",
            windows_left_out(&data.context.trajectory)
        ),
        header: strings([
            "controller",
            "RMS e (mm)",
            "var e (1e-6 m²)",
            "max e (mm)",
            "RMS w/o jumps (mm)",
            "var w/o jumps (1e-6 m²)",
            "max w/o jumps (mm)",
            "paper RMS (mm)",
            "paper var (1e-6 m²)",
        ]),
        rows,
    }
}

/// Control torques of every controller (whole run).
pub(crate) fn torques(runs: &[ControllerRun]) -> Table {
    let f = |v: f64| format!("{v:.2}");
    Table {
        id: "tab-torques".into(),
        caption: "Control torques over the whole run (Fig. 7 right)".into(),
        header: strings([
            "controller",
            "RMS τ1 (N m)",
            "RMS τ2 (N m)",
            "peak |τ1| (N m)",
            "peak |τ2| (N m)",
        ]),
        rows: runs
            .iter()
            .map(|r| {
                vec![
                    r.label.clone(),
                    f(r.whole.rms_torque_nm[0]),
                    f(r.whole.rms_torque_nm[1]),
                    f(r.whole.peak_torque_nm[0]),
                    f(r.whole.peak_torque_nm[1]),
                ]
            })
            .collect(),
    }
}

/// Tables 3–5: one mapping-error table per setup, with the paper's error where it has one.
pub(crate) fn map_table(m: &MapTable, domain: &DomainFacts) -> Table {
    let [na, nr] = domain.check_grid;
    let caption = match &m.paper_table {
        Some(t) => format!(
            "{} — mapping error on the {na} × {nr} checking grid (angle × radius, edges \
             included), beside the paper's {t} \"calculated error\" (reference data; not \
             defined there; the ANFIS Editor reports a root-mean-square error, so compare it \
             with the RMS column)",
            m.title
        ),
        None => format!(
            "{} — mapping error on the {na} × {nr} checking grid (no paper counterpart)",
            m.title
        ),
    };
    let g = |v: f64| format!("{v:.4}");
    Table {
        id: format!("tab-map-{}", m.setup),
        caption,
        header: strings([
            "element",
            "inputs",
            "MFs",
            "input MF",
            "output MF",
            "max |err|",
            "RMS err",
            "max |err| / range (%)",
            "paper",
        ]),
        rows: m
            .rows
            .iter()
            .map(|r| {
                vec![
                    r.element.clone(),
                    r.inputs.clone(),
                    r.mfs.clone(),
                    r.input_mf.clone(),
                    r.output_mf.clone(),
                    g(r.max_abs_error),
                    g(r.rms_error),
                    format!("{:.2}", r.max_rel_error * 100.0),
                    opt(r.paper_error, |v| format!("{v:.3}")),
                ]
            })
            .collect(),
    }
}

/// §4: stability margins.
pub(crate) fn stability(data: &ReportData) -> Table {
    let f = |v: f64| format!("{v:.4}");
    Table {
        id: "tab-stability".into(),
        caption: "§4 — Stability preconditions Ψ > −I: the smallest eigenvalue of the \
                  symmetric part of I + Ψ over the domain and along the trajectory; it must \
                  stay above 0 (the paper states the condition but gives no numbers)."
            .into(),
        header: strings([
            "setup",
            "term",
            "margin, domain",
            "worst at",
            "margin, trajectory",
            "worst at",
            "holds",
        ]),
        rows: data
            .stability
            .iter()
            .map(|s| {
                let worst = s
                    .margin_trajectory
                    .map_or(s.margin_domain, |t| t.min(s.margin_domain));
                vec![
                    s.setup.clone(),
                    s.term.clone(),
                    f(s.margin_domain),
                    s.worst_domain.clone(),
                    opt(s.margin_trajectory, f),
                    s.worst_trajectory.clone(),
                    if worst > 0.0 { "yes" } else { "NO" }.to_owned(),
                ]
            })
            .collect(),
    }
}

/// The computational load, if measured.
pub(crate) fn load(data: &ReportData) -> Option<Table> {
    let l = data.load.as_ref()?;
    Some(Table {
        id: "tab-load".into(),
        caption: format!(
            "§6.2 — Computational load of one controller step ({})",
            l.method
        ),
        header: strings([
            "controller",
            "time per step (ns)",
            "flops per step",
            "remark",
        ]),
        rows: l
            .rows
            .iter()
            .map(|r| {
                vec![
                    r.controller.clone(),
                    format!("{:.1}", r.ns_per_step),
                    r.flops.map_or_else(|| "—".to_owned(), |f| f.to_string()),
                    r.remark.clone(),
                ]
            })
            .collect(),
    })
}

/// The compact results table for the repository's README: RMS and variance of every controller
/// beside the paper's.
pub(crate) fn results(runs: &[ControllerRun]) -> Table {
    Table {
        id: "tab-results".into(),
        caption: "Results".into(),
        header: strings([
            "controller",
            "RMS e (mm)",
            "var e (1e-6 m²)",
            "RMS w/o jumps (mm)",
            "paper RMS (mm)",
            "paper var (1e-6 m²)",
        ]),
        rows: runs
            .iter()
            .map(|r| {
                let p = r.paper.as_ref();
                vec![
                    r.short_label.clone(),
                    mm(r.whole.rms_error_m),
                    micro(r.whole.variance_m2),
                    mm(r.excl.rms_error_m),
                    opt(p.map(|p| p.rms_error_m), |v| format!("{:.2}", v * 1e3)),
                    opt(p.map(|p| p.variance_m2), |v| format!("{:.2}", v * 1e6)),
                ]
            })
            .collect(),
    }
}

/// Relative deviation of `sim` from the paper's `paper`, in percent, signed (`+12.3`); a dash
/// when the paper gives no (positive) number.
pub(crate) fn deviation_pct(sim: f64, paper: Option<f64>) -> String {
    opt(
        paper.filter(|&p| p > 0.0).map(|p| (sim - p) / p * 100.0),
        |v| format!("{v:+.1}"),
    )
}

/// §6.1 side by side, when the experiment's plant is not the ideal one: RMS and variance of
/// the position error on this experiment's plant and on the ideal plant (every `[plant]` key
/// at its default), each with its relative deviation from the paper's measurement. `None`
/// when no run has an ideal-plant counterpart (the plant is the ideal one).
pub(crate) fn side_by_side(data: &ReportData) -> Option<Table> {
    if data.controllers.iter().all(|r| r.ideal.is_none()) {
        return None;
    }
    let rows = data
        .controllers
        .iter()
        .map(|r| {
            let paper_rms = r.paper.as_ref().map(|p| p.rms_error_m);
            let paper_var = r.paper.as_ref().map(|p| p.variance_m2);
            let ideal = r.ideal.as_ref();
            let ideal_rms = ideal.map(|m| m.rms_error_m);
            let ideal_var = ideal.map(|m| m.variance_m2);
            vec![
                r.label.clone(),
                mm(r.whole.rms_error_m),
                deviation_pct(r.whole.rms_error_m, paper_rms),
                opt(ideal_rms, mm),
                ideal_rms.map_or_else(|| "—".to_owned(), |v| deviation_pct(v, paper_rms)),
                opt(paper_rms, |v| format!("{:.2}", v * 1e3)),
                micro(r.whole.variance_m2),
                deviation_pct(r.whole.variance_m2, paper_var),
                opt(ideal_var, micro),
                ideal_var.map_or_else(|| "—".to_owned(), |v| deviation_pct(v, paper_var)),
                opt(paper_var, |v| format!("{:.2}", v * 1e6)),
            ]
        })
        .collect();
    Some(Table {
        id: "tab-tracking-ideal".into(),
        caption: "§6.1 — This experiment's plant beside the ideal plant (every [plant] key at \
                  its default: the plant is the controllers' model) and the paper's \
                  measurements (reference data), whole run; Δ is the relative deviation from \
                  the paper's number (%)."
            .into(),
        header: strings([
            "controller",
            "RMS e, this plant (mm)",
            "Δ RMS (%)",
            "RMS e, ideal plant (mm)",
            "Δ RMS ideal (%)",
            "paper RMS (mm)",
            "var e, this plant (1e-6 m²)",
            "Δ var (%)",
            "var e, ideal plant (1e-6 m²)",
            "Δ var ideal (%)",
            "paper var (1e-6 m²)",
        ]),
        rows,
    })
}
