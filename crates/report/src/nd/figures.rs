//! The n-joint report's figures: the position-error norm, each coordinate's error, each
//! joint's torque, every controller on each panel in its report colour.

use crate::error::{ReportError, Result};
use crate::figures::Figure;
use crate::plot::{line_chart, palette, Chart, Line, YAxis};

use super::{unit, NdReportData};

/// A half-width time chart (px), as the SCARA report's.
const HALF: (u32, u32) = (520, 300);
/// Dash patterns that tell coinciding curves apart.
const DASHES: [&str; 5] = ["", "7 4", "2 3", "10 3 2 3", "4 2"];

fn check(data: &NdReportData) -> Result<()> {
    for r in &data.runs {
        let n = r.t.len();
        let bad = r.error_m.len() != n
            || r.coordinate_error.len() != data.coordinate_names.len()
            || r.tau.len() != data.joint_names.len()
            || r.coordinate_error
                .iter()
                .chain(&r.tau)
                .any(|s| s.len() != n);
        if bad {
            return Err(ReportError::BadData {
                what: format!("the n-joint figures of run `{}`", r.key),
                message: format!(
                    "series of {} samples, {} coordinate and {} torque series for \
                     {} coordinates and {} joints",
                    n,
                    r.coordinate_error.len(),
                    r.tau.len(),
                    data.coordinate_names.len(),
                    data.joint_names.len()
                ),
            });
        }
    }
    Ok(())
}

/// One panel with a line per run, `series(run)` its ordinates.
fn panel<'a>(
    data: &'a NdReportData,
    title: &str,
    y_desc: &str,
    scale: f64,
    series: impl Fn(&'a super::NdRun) -> &'a [f64],
) -> String {
    let lines: Vec<Line<'_>> = data
        .runs
        .iter()
        .enumerate()
        .map(|(k, r)| Line {
            label: &r.label,
            x: &r.t,
            y: series(r),
            color: palette(k),
            width: 1.4,
            dash: DASHES[k % DASHES.len()],
        })
        .collect();
    let chart = Chart {
        y: YAxis::linear(scale),
        ..Chart::new(title, ("t (s)", y_desc), HALF)
    };
    line_chart(&chart, &lines)
}

/// The figures of `data` (none without runs).
///
/// # Errors
/// [`ReportError::BadData`] for series of inconsistent lengths.
pub(super) fn figures(data: &NdReportData) -> Result<Vec<Figure>> {
    check(data)?;
    if data.runs.is_empty() {
        return Ok(Vec::new());
    }
    let coords = data.coordinate_names.join(", ");
    let error = Figure {
        id: "fig-error".into(),
        title: "Position error over time".into(),
        caption: format!(
            "e(t) = ‖p_d − p‖ over the position coordinates of the task ({coords}), from the \
             true state at each control sample, for every controller."
        ),
        svgs: vec![panel(data, "Position-error norm", "e (mm)", 1e3, |r| {
            &r.error_m
        })],
        group: 1,
        block: 0,
    };
    let coordinate_svgs = data
        .coordinate_names
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let (u, s) = unit(data, i);
            panel(
                data,
                &format!("{c} error"),
                &format!("{c}_d − {c} ({u})"),
                s,
                move |r| &r.coordinate_error[i],
            )
        })
        .collect();
    let coordinates = Figure {
        id: "fig-coordinates".into(),
        title: "Error per task coordinate".into(),
        caption: format!(
            "Each task coordinate's error p_d,i − p_i ({coords}; angles wrapped as the task \
             defines them)."
        ),
        svgs: coordinate_svgs,
        group: 1,
        block: 0,
    };
    let torque_svgs = data
        .joint_names
        .iter()
        .enumerate()
        .map(|(j, name)| {
            panel(
                data,
                &format!("Torque of {name}"),
                &format!("τ{} (N m)", j + 1),
                1.0,
                move |r| &r.tau[j],
            )
        })
        .collect();
    let torques = Figure {
        id: "fig-torques".into(),
        title: "Joint torques".into(),
        caption: format!(
            "The torque of each joint ({}), held over each control period.",
            data.joint_names.join(", ")
        ),
        svgs: torque_svgs,
        group: 1,
        block: 0,
    };
    let mut out = vec![error, coordinates, torques];
    out.extend(map_error_figure(data)?);
    Ok(out)
}

/// PD+FMT's mapping errors along the path, one line per mapped matrix, in % of the matrix's
/// scale at each point (none without PD+FMT).
fn map_error_figure(data: &NdReportData) -> Result<Option<Figure>> {
    let m = &data.map_errors;
    if m.series.is_empty() || m.t.is_empty() {
        return Ok(None);
    }
    if let Some((label, _)) = m.series.iter().find(|(_, v)| v.len() != m.t.len()) {
        return Err(ReportError::BadData {
            what: "the mapping errors along the path".into(),
            message: format!("series `{label}` does not have {} points", m.t.len()),
        });
    }
    let lines: Vec<Line<'_>> = m
        .series
        .iter()
        .enumerate()
        .map(|(k, (label, y))| Line {
            label,
            x: &m.t,
            y,
            color: palette(k),
            width: 1.4,
            dash: DASHES[k % DASHES.len()],
        })
        .collect();
    let chart = Chart {
        y: YAxis::linear(100.0),
        ..Chart::new(
            "PD+FMT: mapping error along the path",
            ("t (s)", "error (% of scale)"),
            HALF,
        )
    };
    let worst: Vec<String> = m
        .series
        .iter()
        .map(|(label, y)| {
            let (k, v) = y
                .iter()
                .enumerate()
                .fold((0, 0.0_f64), |b, (k, &v)| if v > b.1 { (k, v) } else { b });
            format!("{label} {:.3} % at t = {:.2} s", 100.0 * v, m.t[k])
        })
        .collect();
    Ok(Some(Figure {
        id: "fig-map-errors".into(),
        title: "Mapping errors along the path".into(),
        caption: format!(
            "For each matrix PD+FMT maps: max |mapped − exact| over its elements divided by max \
             |exact| at the same point, at the path's joint states (inverse kinematics of the \
             reference every {:.2} s). Largest: {}.",
            if m.t.len() > 1 { m.t[1] - m.t[0] } else { 0.0 },
            worst.join("; ")
        ),
        svgs: vec![line_chart(&chart, &lines)],
        group: 1,
        block: 0,
    }))
}
