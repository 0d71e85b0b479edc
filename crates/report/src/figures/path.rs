//! Fig. 10: one PD+FMT run in detail: the x–y path over the desired one, the error vector
//! magnified, x(t), y(t) and e(t).

use crate::context::ControllerRole;
use crate::data::{ReportData, TimeSeries};
use crate::figures::tracking::HALF;
use crate::figures::Figure;
use crate::plot::{line_chart, palette, Chart, Line, YAxis};
use crate::text::{mm, paper_mm};
use plotters::style::RGBColor;

/// Size of the x–y panels (px).
const SQUARE: (u32, u32) = (440, 440);

/// A line of `width` px, solid.
fn line<'a>(label: &'a str, x: &'a [f64], y: &'a [f64], color: RGBColor, width: f64) -> Line<'a> {
    Line {
        label,
        x,
        y,
        color,
        width,
        dash: "",
    }
}

/// The desired (wide, light grey) and simulated (thin) curves.
const DESIRED: RGBColor = RGBColor(185, 185, 185);

/// The panels of Fig. 10 for one run: the x–y path, a zoom on the error vector, x and y
/// against time, and the position error.
fn fig10_panels(s: &TimeSeries) -> Vec<String> {
    let sim = palette(3);
    let path = [
        line("desired p_d", &s.xd, &s.yd, DESIRED, 5.0),
        line("simulated p", &s.x, &s.y, sim, 1.0),
    ];
    let ex: Vec<f64> = s.x.iter().zip(&s.xd).map(|(a, b)| (a - b) * 1e3).collect();
    let ey: Vec<f64> = s.y.iter().zip(&s.yd).map(|(a, b)| (a - b) * 1e3).collect();
    let err = [line("", &ex, &ey, sim, 1.0)];
    let over_time = |title: &str, y_desc: &str, a: &[f64], b: &[f64]| {
        let lines = [
            line("desired", &s.t, b, DESIRED, 5.0),
            line("simulated", &s.t, a, sim, 1.0),
        ];
        line_chart(&Chart::new(title, ("t (s)", y_desc), HALF), &lines)
    };
    let e = [line("", &s.t, &s.e, sim, 1.2)];
    let zoom = Chart::new(
        "Zoom: error vector p − p_d",
        ("x − x_d (mm)", "y − y_d (mm)"),
        SQUARE,
    );
    vec![
        line_chart(
            &Chart {
                path: true,
                ..Chart::new("x–y path", ("x (m)", "y (m)"), SQUARE)
            },
            &path,
        ),
        line_chart(&Chart { path: true, ..zoom }, &err),
        over_time("x and x_d", "x (m)", &s.x, &s.xd),
        over_time("y and y_d", "y (m)", &s.y, &s.yd),
        line_chart(
            &Chart {
                y: YAxis::linear(1e3),
                ..Chart::new("Tracking error", ("t (s)", "e (mm)"), HALF)
            },
            &e,
        ),
    ]
}

pub(super) fn fig10(data: &ReportData) -> Option<Figure> {
    let runs = &data.controllers;
    let fuzzy = || runs.iter().filter(|r| r.role == ControllerRole::Fuzzy);
    let run = fuzzy()
        .find(|r| r.paper.is_some())
        .or_else(|| fuzzy().next())?;
    let svgs = fig10_panels(&run.series);
    let paper = run
        .paper
        .as_ref()
        .map(|p| {
            format!(
                " The paper reports for {} an RMS error of {} (variance {:.2}e-6 m², reference \
                 data, measured on its robot); this simulated run gives {} ({:.3}e-6 m²).",
                p.label,
                paper_mm(p.rms_error_m),
                p.variance_m2 * 1e6,
                mm(run.whole.rms_error_m),
                run.whole.variance_m2 * 1e6
            )
        })
        .unwrap_or_default();
    Some(Figure {
        id: "fig10".into(),
        title: format!("Fig. 10 — Performance of {} (simulated)", run.label),
        caption: format!(
            "The simulated end-effector path of {} (thin red) over the desired one (wide light grey), \
             the error vector p − p_d magnified (in mm, largest {}), x and y against time, and \
             the position error, like the paper's Fig. 10.{paper}",
            run.label,
            mm(run.whole.max_error_m)
        ),
        svgs,
        group: 1,
        block: 0,
    })
}
