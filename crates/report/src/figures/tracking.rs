//! Figs. 6 and 7: tracking errors, error statistics and torques, as small multiples so that
//! every curve is visible.

use crate::context::ControllerRole;
use crate::data::{ControllerRun, ReportData};
use crate::error::Result;
use crate::figures::{run_color, Figure};
use crate::plot::{bar_chart, line_chart, robust_range, Chart, Line, YAxis};
use crate::text::{and_list, jump_times, mm, with_role};

/// A half-width time chart (chart units): two side by side in 1180 px, scaled down at 400 px.
pub(super) const HALF: (u32, u32) = (520, 300);
/// Size of a statistic bar chart (px).
const BAR: (u32, u32) = (380, 300);
/// Dash patterns that tell coinciding curves apart.
const DASHES: [&str; 5] = ["", "7 4", "2 3", "10 3 2 3", "4 2"];

fn line<'a>(runs: &[ControllerRun], r: &'a ControllerRun, y: &'a [f64], k: usize) -> Line<'a> {
    Line {
        label: &r.short_label,
        x: &r.series.t,
        y,
        color: run_color(runs, r),
        width: 1.4,
        dash: DASHES[k % DASHES.len()],
    }
}

/// `a − b` sample by sample.
fn minus(a: &[f64], b: &[f64]) -> Vec<f64> {
    a.iter().zip(b).map(|(x, y)| x - y).collect()
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0_f64, |m, x| m.max(x.abs()))
}

/// The PD+MBT family panel and the zoom on each PD+FMT's difference from PD+MBT, pushed on
/// `svgs`. Returns each difference's largest magnitude as text, and whether the PD+FMT curves
/// coincide with PD+MBT's (no difference beyond a tenth of its largest error).
fn family_panels(
    runs: &[ControllerRun],
    m: &ControllerRun,
    fuzzy: &[&ControllerRun],
    svgs: &mut Vec<String>,
) -> (Vec<String>, bool) {
    let family: Vec<&ControllerRun> = core::iter::once(m).chain(fuzzy.iter().copied()).collect();
    let lines: Vec<Line<'_>> = family
        .iter()
        .enumerate()
        .map(|(k, r)| line(runs, r, &r.series.e, k))
        .collect();
    let chart = Chart {
        y: YAxis::linear(1e3),
        ..Chart::new("The PD+MBT family", ("t (s)", "e (mm)"), HALF)
    };
    svgs.push(line_chart(&chart, &lines));
    let d: Vec<(&ControllerRun, Vec<f64>)> = fuzzy
        .iter()
        .map(|f| (*f, minus(&f.series.e, &m.series.e)))
        .collect();
    let lines: Vec<Line<'_>> = d
        .iter()
        .enumerate()
        .map(|(k, (r, v))| line(runs, r, v, k + 1))
        .collect();
    let zoom = Chart::new(
        "Zoom: PD+FMT error minus PD+MBT's",
        ("t (s)", "e − e_MBT (mm)"),
        HALF,
    );
    let zoom = Chart {
        y: YAxis::linear(1e3),
        ..zoom
    };
    svgs.push(line_chart(&zoom, &lines));
    let diffs = d
        .iter()
        .map(|(r, v)| format!("{} {}", r.short_label, mm(max_abs(v))))
        .collect();
    let largest = d.iter().map(|(_, v)| max_abs(v)).fold(0.0_f64, f64::max);
    (diffs, largest <= 0.1 * max_abs(&m.series.e))
}

/// The caption's sentence on the zoom panel.
fn zoom_sentence(diffs: &[String], coincide: bool) -> String {
    if diffs.is_empty() {
        return String::new();
    }
    let lie = if coincide {
        " The PD+FMT curves lie on PD+MBT's (no difference beyond a tenth of its largest \
         error), so"
    } else {
        ""
    };
    let the = if coincide { "the" } else { " The" };
    format!(
        "{lie}{the} third panel shows each PD+FMT's difference from PD+MBT, at most: {}.",
        and_list(diffs)
    )
}

/// The caption's sentence on the spikes: the start from rest and the trajectory's jumps.
fn spikes_sentence(t: &crate::context::TrajectoryFacts) -> String {
    let jumps = jump_times(t);
    match (t.starts_with_velocity_error(), jumps.is_empty()) {
        (true, false) => {
            format!(" The spikes at t = 0 and {jumps} are the start from rest and the jump.")
        }
        (true, true) => " The spike at t = 0 is the start from rest.".to_owned(),
        (false, false) => format!(" The spikes at {jumps} are the trajectory's jumps."),
        (false, true) => String::new(),
    }
}

pub(super) fn fig6(data: &ReportData) -> Figure {
    let runs = &data.controllers;
    let pd = with_role(runs, ControllerRole::Pd).next();
    let mbt = with_role(runs, ControllerRole::ModelBased).next();
    let fuzzy: Vec<&ControllerRun> = with_role(runs, ControllerRole::Fuzzy).collect();
    let mut svgs = Vec::new();
    let mut said = Vec::new();
    let chart = |title: &'static str, y| Chart {
        y,
        ..Chart::new(title, ("t (s)", "e (mm)"), HALF)
    };
    let first: Vec<&ControllerRun> = pd.into_iter().chain(mbt).collect();
    if !first.is_empty() {
        let lines: Vec<Line<'_>> = first
            .iter()
            .enumerate()
            .map(|(k, r)| line(runs, r, &r.series.e, k))
            .collect();
        let title = if first.len() == 2 {
            "PD against PD+MBT"
        } else {
            "Tracking error"
        };
        svgs.push(line_chart(&chart(title, YAxis::linear(1e3)), &lines));
        said.push(format!(
            "{} ({})",
            and_list(&first.iter().map(|r| r.label.clone()).collect::<Vec<_>>()),
            "linear scale"
        ));
    }
    let (diffs, coincide) = match (mbt, fuzzy.is_empty()) {
        (Some(m), false) => family_panels(runs, m, &fuzzy, &mut svgs),
        _ => (Vec::new(), false),
    };
    let all: Vec<Line<'_>> = runs
        .iter()
        .enumerate()
        .map(|(k, r)| line(runs, r, &r.series.e, k))
        .collect();
    svgs.push(line_chart(
        &chart("Every controller, logarithmic scale", YAxis::log(1e3)),
        &all,
    ));
    let zoom = zoom_sentence(&diffs, coincide);
    let spikes = spikes_sentence(&data.context.trajectory);
    Figure {
        id: "fig6".into(),
        title: "Fig. 6 — Trajectory tracking errors".into(),
        caption: format!(
            "Position error e(t) = ‖p_d − p‖ (simulated): {}, then the PD+MBT family, the \
             difference of each PD+FMT from PD+MBT, and every controller on a logarithmic \
             scale (from the 0.5 % quantile of the positive errors; smaller values, as e(0) = \
             0, are drawn at the bottom).{zoom}{spikes} The paper's Fig. 6 shows PD, PD+MBT \
             and PD+FMT measured on its robot.",
            said.join(", ")
        ),
        svgs,
        group: 1,
        block: 0,
    }
}

/// τ1 (k = 0) or τ2 of a run.
fn tau(r: &ControllerRun, k: usize) -> &[f64] {
    if k == 0 {
        &r.series.tau1
    } else {
        &r.series.tau2
    }
}

/// The torque panels of Fig. 7.
/// A time-series chart whose y axis is clipped to `range` (the data's when `None`).
fn clipped<'a>(title: &'a str, y_desc: &'a str, range: Option<(f64, f64)>) -> Chart<'a> {
    Chart {
        y: YAxis {
            scale: 1.0,
            log: false,
            range,
        },
        ..Chart::new(title, ("t (s)", y_desc), HALF)
    }
}

/// τ1 and τ2 of the controllers other than PD+FMT, clipped to their central 99.6 %.
fn clipped_torques(runs: &[ControllerRun], base: &[&ControllerRun], svgs: &mut Vec<String>) {
    for (k, title) in [
        (0, "τ1, central 99.6 % of samples"),
        (1, "τ2, central 99.6 % of samples"),
    ] {
        let lines: Vec<Line<'_>> = base
            .iter()
            .enumerate()
            .map(|(i, r)| line(runs, r, tau(r, k), i))
            .collect();
        let range = robust_range(base.iter().flat_map(|r| tau(r, k)).copied(), 0.002);
        let y_desc = if k == 0 { "τ1 (N m)" } else { "τ2 (N m)" };
        svgs.push(line_chart(&clipped(title, y_desc, range), &lines));
    }
}

/// Each PD+FMT's τ1 minus PD+MBT's, if there are both.
fn torque_differences(runs: &[ControllerRun], svgs: &mut Vec<String>) {
    let Some(m) = with_role(runs, ControllerRole::ModelBased).next() else {
        return;
    };
    let d: Vec<(&ControllerRun, Vec<f64>)> = with_role(runs, ControllerRole::Fuzzy)
        .map(|f| (f, minus(&f.series.tau1, &m.series.tau1)))
        .collect();
    if d.is_empty() {
        return;
    }
    let lines: Vec<Line<'_>> = d
        .iter()
        .enumerate()
        .map(|(i, (r, v))| line(runs, r, v, i + 1))
        .collect();
    let range = robust_range(d.iter().flat_map(|(_, v)| v.iter().copied()), 0.002);
    let title = "PD+FMT τ1 minus PD+MBT's (central 99.6 %)";
    svgs.push(line_chart(&clipped(title, "Δτ1 (N m)", range), &lines));
}

/// The unclipped torques in a window after the start and around each jump (the peaks).
fn unclipped_torques(data: &ReportData, base: &[&ControllerRun], svgs: &mut Vec<String>) {
    let runs = &data.controllers;
    let peaks: Vec<Line<'_>> = base
        .iter()
        .flat_map(|r| [(r, 0), (r, 1)])
        .map(|(r, k)| Line {
            label: if k == 0 { "" } else { &r.short_label },
            dash: if k == 0 { "" } else { "5 3" },
            ..line(runs, r, tau(r, k), 0)
        })
        .collect();
    let t = &data.context.trajectory;
    let w = t.exclude_after_jump_s.max(0.05);
    let mut windows = vec![(
        0.0,
        w,
        format!("Unclipped, t = 0–{w} s: τ1 (solid), τ2 (dashed)"),
    )];
    windows.extend(t.jumps.iter().map(|j| {
        (
            j.t_s - 0.1 * w,
            j.t_s + w,
            format!("Unclipped, around the jump at {} s", j.t_s),
        )
    }));
    for (a, b, title) in &windows {
        svgs.push(line_chart(
            &Chart {
                x_range: Some((*a, *b)),
                ..Chart::new(title, ("t (s)", "τ (N m)"), HALF)
            },
            &peaks,
        ));
    }
}

/// Fig. 7's torque panels: clipped torques, the PD+FMT differences, the unclipped peaks.
fn torque_panels(data: &ReportData) -> Vec<String> {
    let runs = &data.controllers;
    let base: Vec<&ControllerRun> = runs
        .iter()
        .filter(|r| r.role != ControllerRole::Fuzzy)
        .collect();
    let mut svgs = Vec::new();
    clipped_torques(runs, &base, &mut svgs);
    torque_differences(runs, &mut svgs);
    unclipped_torques(data, &base, &mut svgs);
    svgs
}

pub(super) fn fig7(data: &ReportData) -> Result<Figure> {
    let runs = &data.controllers;
    let bars = |f: &dyn Fn(&ControllerRun) -> f64, p: &dyn Fn(&ControllerRun) -> Option<f64>| {
        runs.iter()
            .map(|r| (r.tag.clone(), f(r), p(r)))
            .collect::<Vec<_>>()
    };
    let rms = bars(&|r| r.whole.rms_error_m, &|r| {
        r.paper.as_ref().map(|p| p.rms_error_m)
    });
    let var = bars(&|r| r.whole.variance_m2, &|r| {
        r.paper.as_ref().map(|p| p.variance_m2)
    });
    let max = bars(&|r| r.whole.max_error_m, &|_| None);
    let mut svgs = vec![
        bar_chart("fig7", "RMS error", "mm", &rms, 1e3, BAR)?,
        bar_chart("fig7", "Variance", "1e-6 m²", &var, 1e6, BAR)?,
        bar_chart("fig7", "Max error", "mm", &max, 1e3, BAR)?,
    ];
    svgs.extend(torque_panels(data));
    let tags: Vec<String> = runs
        .iter()
        .map(|r| format!("{} = {}", r.tag, r.label))
        .collect();
    let papers: Vec<String> = runs
        .iter()
        .filter_map(|r| {
            r.paper
                .as_ref()
                .map(|p| format!("{} for {}", p.label, r.tag))
        })
        .collect();
    let paper = if papers.is_empty() {
        String::new()
    } else {
        format!(
            "; black diamonds are the paper's measurements (reference data, Fig. 7 left, \
             §6.1: {}; it gives no maximum)",
            and_list(&papers)
        )
    };
    let peaks = crate::findings::torque_peaks(data).unwrap_or_default();
    Ok(Figure {
        id: "fig7".into(),
        title: "Fig. 7 — Error statistics and control torques".into(),
        caption: format!(
            "Top: RMS (the paper's \"quadratic error\"), population variance and maximum of e \
             over the whole run; bars are fuzzymap's simulation{paper} ({}). Then the joint \
             torques (Fig. 7 right) of the controllers other than PD+FMT, on axes clipped to \
             the central 99.6 % of their samples; the PD+FMT torques minus PD+MBT's; and \
             the unclipped torques, which show the peaks. {peaks}",
            tags.join(", ")
        ),
        svgs,
        group: 1,
        block: 0,
    })
}
