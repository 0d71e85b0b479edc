//! The report's figures: the analogues of the paper's Figs. 4–10, each one or more SVG panels
//! with a caption.

use serde::Serialize;

use crate::data::{ControllerRun, MapSurfaces, ReportData, Surface};
use crate::error::Result;
use crate::paper::paper_tracking;
use crate::plot::{
    bar_chart, heatmap, line_chart, palette, robust_range, trajectory, Line, Scale, YAxis,
};

/// Size of a full-width time chart (px).
const WIDE: (u32, u32) = (900, 320);
/// Size of a half-width time chart (px).
const HALF: (u32, u32) = (520, 300);
/// Size of a statistic bar chart (px).
const BAR: (u32, u32) = (340, 300);

/// One figure of the report.
#[derive(Debug, Clone, Serialize)]
pub struct Figure {
    /// HTML anchor, e.g. `fig6`.
    pub id: String,
    /// Heading, e.g. `Fig. 6 — Tracking errors`.
    pub title: String,
    /// What the figure shows and how it compares with the paper.
    pub caption: String,
    /// The SVG documents of its panels.
    pub svgs: Vec<String>,
}

/// A short name for bars and legends.
pub(crate) fn short_label(run: &ControllerRun) -> String {
    match run.name.as_str() {
        "pd" => "PD".into(),
        "mbt" => "PD+MBT".into(),
        "fmt_lowcost" => "FMT low cost".into(),
        "fmt_accurate" => "FMT accurate".into(),
        "fmt_structured" => "FMT structured".into(),
        "full" => "full model".into(),
        _ if !run.label.is_empty() => run.label.clone(),
        other => other.into(),
    }
}

/// A very short name for bar labels.
fn bar_label(run: &ControllerRun) -> String {
    match run.name.as_str() {
        "pd" => "PD".into(),
        "mbt" => "MBT".into(),
        "fmt_lowcost" => "FMT-lc".into(),
        "fmt_accurate" => "FMT-acc".into(),
        "fmt_structured" => "FMT-str".into(),
        "full" => "full".into(),
        _ => short_label(run),
    }
}

/// Draws every figure whose data is present, in the paper's order.
///
/// # Errors
/// [`crate::ReportError::BadData`] for an inconsistent surface grid, [`crate::ReportError::Draw`]
/// if plotters fails.
pub fn figures(data: &ReportData) -> Result<Vec<Figure>> {
    let mut out = Vec::new();
    if !data.exact_surfaces.is_empty() {
        out.push(fig4(&data.exact_surfaces)?);
    }
    if !data.trajectory.desired.is_empty() {
        out.push(Figure {
            id: "fig5".into(),
            title: "Fig. 5 — Task trajectory and mapping domain".into(),
            caption: "The desired path of Eq. 19 (blue) inside the mapping domain (shaded: \
                      first quadrant, 0.295–0.495 m), with the arm drawn at a few instants. \
                      The paper's Fig. 5 shows the same path. Eq. 19 as printed jumps at \
                      t = 10 s, where f2 starts 1.36 mm away from where f1 ends."
                .into(),
            svgs: vec![trajectory("fig5", &data.trajectory)?],
        });
    }
    if !data.controllers.is_empty() {
        out.push(fig6(&data.controllers)?);
        out.push(fig7(&data.controllers)?);
    }
    let (jt, bj): (Vec<&MapSurfaces>, Vec<&MapSurfaces>) =
        data.mapped_surfaces.iter().partition(|m| m.matrix == "jt");
    if !jt.is_empty() {
        out.push(fig_maps(
            "fig8",
            "Fig. 8 — Mapped elements of Jᵀ and their errors",
            "Each Jᵀ map setup: the mapped element (left, same colour scale as Fig. 4) and \
             the mapping error, mapped minus exact (right, blue negative, red positive). The \
             paper's Fig. 8 shows the mapped surfaces only. A map of the angle alone (Table 3) \
             cannot follow elements that also vary with the radius: their error shows as bands \
             along the radius axis.",
            &jt,
        )?);
    }
    if !bj.is_empty() {
        out.push(fig_maps(
            "fig9",
            "Fig. 9 — Mapped elements of B·J⁻¹ and their errors",
            "Each B·J⁻¹ map setup (accurate: [3 3] gbellmf, linear; low cost: trimf, constant; \
             structured: exact structure with maps of the radius only): mapped element and its \
             error, mapped minus exact. The paper's Fig. 9 shows the accurate (left) and low \
             cost (right) surfaces; compare the error ranges with Tables 4–5 below.",
            &bj,
        )?);
    }
    if let Some(f) = fig10(&data.controllers)? {
        out.push(f);
    }
    Ok(out)
}

fn fig4(exact: &[Surface]) -> Result<Figure> {
    let svgs = exact
        .iter()
        .map(|s| heatmap("fig4", s, Scale::Sequential))
        .collect::<Result<Vec<_>>>()?;
    Ok(Figure {
        id: "fig4".into(),
        title: "Fig. 4 — Elements of Jᵀ and B·J⁻¹ over the mapping domain".into(),
        caption: "The exact elements of Jᵀ (m) and B·J⁻¹ (kg m) over the end effector's polar \
                  coordinates (angle 0–90°, radius 0.295–0.495 m), computed from the model \
                  (Eq. 4–7). The paper's Fig. 4 plots the same functions as 3-D surfaces; \
                  here each is a heat map with its colour bar. B·J⁻¹ grows steeply towards \
                  r = 0.5 m, the stretched-arm singularity, which dominates its colour scales."
            .into(),
        svgs,
    })
}

fn fig6(runs: &[ControllerRun]) -> Result<Figure> {
    let labels: Vec<String> = runs.iter().map(short_label).collect();
    let lines: Vec<Line<'_>> = runs
        .iter()
        .zip(&labels)
        .enumerate()
        .map(|(i, (r, l))| Line {
            label: l,
            x: &r.series.t,
            y: &r.series.e,
            color: palette(i),
            width: 1,
        })
        .collect();
    let whole = line_chart(
        "fig6",
        "Tracking error",
        ("t (s)", "e (mm)"),
        &lines,
        YAxis::linear(1e3),
        WIDE,
    )?;
    let log = YAxis {
        scale: 1e3,
        log: true,
        range: None,
    };
    let zoom = line_chart(
        "fig6",
        "Tracking error, logarithmic scale",
        ("t (s)", "e (mm)"),
        &lines,
        log,
        WIDE,
    )?;
    Ok(Figure {
        id: "fig6".into(),
        title: "Fig. 6 — Trajectory tracking errors".into(),
        caption: "Position error e(t) = ‖p_d − p‖ of every controller over the whole run \
                  (top), and on a logarithmic scale (bottom) where the errors of the complete \
                  model-based law, orders of magnitude smaller, become visible. The paper's Fig. 6 shows PD, PD+MBT \
                  and PD+FMT measured on the robot; as there, PD+MBT tracks much better than \
                  PD. The spikes at 0 s and 10 s are Eq. 19's start from rest and its jump."
            .into(),
        svgs: vec![whole, zoom],
    })
}

fn fig7(runs: &[ControllerRun]) -> Result<Figure> {
    let bars = |f: &dyn Fn(&ControllerRun) -> f64, p: &dyn Fn(&ControllerRun) -> Option<f64>| {
        runs.iter()
            .map(|r| (bar_label(r), f(r), p(r)))
            .collect::<Vec<_>>()
    };
    let rms = bars(&|r| r.whole.rms_error_m, &|r| {
        paper_tracking(&r.name).map(|p| p.rms_error_m)
    });
    let var = bars(&|r| r.whole.variance_m2, &|r| {
        paper_tracking(&r.name).map(|p| p.variance_m2)
    });
    let max = bars(&|r| r.whole.max_error_m, &|_| None);
    let labels: Vec<String> = runs.iter().map(short_label).collect();
    let tau = |k: usize| {
        runs.iter()
            .zip(&labels)
            .enumerate()
            .map(|(i, (r, l))| Line {
                label: l,
                x: &r.series.t,
                y: if k == 0 {
                    &r.series.tau1
                } else {
                    &r.series.tau2
                },
                color: palette(i),
                width: 1,
            })
            .collect::<Vec<_>>()
    };
    // The torque axes leave out the few samples of the start and jump transients (0.4 %).
    let torque_axis = |k: usize| YAxis {
        scale: 1.0,
        log: false,
        range: robust_range(
            runs.iter()
                .flat_map(|r| {
                    if k == 0 {
                        &r.series.tau1
                    } else {
                        &r.series.tau2
                    }
                })
                .copied(),
            0.002,
        ),
    };
    let svgs = vec![
        bar_chart("fig7", "RMS error", "mm", &rms, 1e3, BAR)?,
        bar_chart("fig7", "Variance", "1e-6 m²", &var, 1e6, BAR)?,
        bar_chart("fig7", "Max error", "mm", &max, 1e3, BAR)?,
        line_chart(
            "fig7",
            "Torque τ1",
            ("t (s)", "τ1 (N m)"),
            &tau(0),
            torque_axis(0),
            HALF,
        )?,
        line_chart(
            "fig7",
            "Torque τ2",
            ("t (s)", "τ2 (N m)"),
            &tau(1),
            torque_axis(1),
            HALF,
        )?,
    ];
    Ok(Figure {
        id: "fig7".into(),
        title: "Fig. 7 — Error statistics and control torques".into(),
        caption: "Top: RMS (the paper's \"quadratic error\"), population variance and maximum \
                  of e over the whole run; bars are fuzzymap's simulation, black diamonds the \
                  paper's measurements (Fig. 7 left, §6.1; the paper gives no maximum, and one \
                  PD+FMT value for both fuzzy setups; MBT = PD+MBT, FMT-lc/-acc/-str = PD+FMT with \
                  the low-cost, accurate and structured maps, full = complete model-based \
                  law). Bottom: joint torques τ1 and τ2 (Fig. 7 \
                  right; the axes are clipped to the central 99.6 % of the samples, so the start \
                  and jump transients run off the top or bottom — their peaks are in the torque \
                  table). The simulated ideal plant has no unmodelled friction, so its errors \
                  are smaller than the robot's; the ordering is what carries over."
            .into(),
        svgs,
    })
}

fn fig_maps(id: &str, title: &str, caption: &str, setups: &[&MapSurfaces]) -> Result<Figure> {
    let mut svgs = Vec::new();
    for m in setups {
        for (mapped, exact) in &m.elements {
            let mut shown = mapped.clone();
            shown.title = format!("{}: {}", m.label, mapped.title);
            svgs.push(heatmap(id, &shown, Scale::Sequential)?);
            let err = Surface {
                title: format!("{}: error {}", m.label, mapped.title),
                z: mapped.z.iter().zip(&exact.z).map(|(a, b)| a - b).collect(),
                ..mapped.clone()
            };
            if exact.z.len() != mapped.z.len() {
                return Err(crate::ReportError::BadData {
                    what: format!("{id}: {}", err.title),
                    message: "mapped and exact grids differ".into(),
                });
            }
            svgs.push(heatmap(id, &err, Scale::Diverging)?);
        }
    }
    Ok(Figure {
        id: id.into(),
        title: title.into(),
        caption: caption.into(),
        svgs,
    })
}

fn fig10(runs: &[ControllerRun]) -> Result<Option<Figure>> {
    let Some(run) = runs
        .iter()
        .find(|r| r.name == "fmt_lowcost")
        .or_else(|| runs.iter().find(|r| r.name.starts_with("fmt")))
    else {
        return Ok(None);
    };
    let s = &run.series;
    let pair = |axis: &str, measured: &[f64], desired: &[f64]| -> Result<String> {
        let (ld, lm) = (format!("desired {axis}_d"), format!("measured {axis}"));
        let lines = [
            Line {
                label: &ld,
                x: &s.t,
                y: desired,
                color: palette(7),
                width: 2,
            },
            Line {
                label: &lm,
                x: &s.t,
                y: measured,
                color: palette(3),
                width: 1,
            },
        ];
        let title = format!("{axis} and {axis}_d");
        line_chart(
            "fig10",
            &title,
            ("t (s)", &format!("{axis} (m)")),
            &lines,
            YAxis::linear(1.0),
            HALF,
        )
    };
    let e = [Line {
        label: "e",
        x: &s.t,
        y: &s.e,
        color: palette(2),
        width: 1,
    }];
    let svgs = vec![
        pair("x", &s.x, &s.xd)?,
        pair("y", &s.y, &s.yd)?,
        line_chart(
            "fig10",
            "Tracking error",
            ("t (s)", "e (mm)"),
            &e,
            YAxis::linear(1e3),
            WIDE,
        )?,
    ];
    let paper = paper_tracking(&run.name)
        .map(|p| {
            format!(
                " The paper reports an RMS error of {:.2} mm (variance {:.2}e-6 m²) for PD+FMT; \
                 this run gives {:.3} mm ({:.3}e-6 m²).",
                p.rms_error_m * 1e3,
                p.variance_m2 * 1e6,
                run.whole.rms_error_m * 1e3,
                run.whole.variance_m2 * 1e6
            )
        })
        .unwrap_or_default();
    Ok(Some(Figure {
        id: "fig10".into(),
        title: format!("Fig. 10 — Performance of {}", run.label),
        caption: format!(
            "End-effector x and y of {} against the desired x_d, y_d (grey, Eq. 19), and the \
             position error, as in the paper's Fig. 10.{paper}",
            run.label
        ),
        svgs,
    }))
}
