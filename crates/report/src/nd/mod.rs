//! The report of an n-joint experiment (issue 14 item 5): figures that suit any arm — the
//! position-error norm over time, each task coordinate's error, each joint's torque — and the
//! tables of the metrics, all computed from [`NdReportData`]. No angle × radius heat maps:
//! those belong to the SCARA's (angle, radius) maps.

mod figures;
mod maps;

pub use maps::{NdCostRow, NdMapTables, NdMarginRow};

use core::fmt::Write as _;

use crate::error::Result;
use crate::figures::Figure;
use crate::html::{escape, escape_code, figure, table, CSS};
use crate::tables::Table;

/// One controller's run on an n-joint arm.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct NdRun {
    /// Key (`pd`, `mbt`, …; the log's folder).
    pub key: String,
    /// Label (`PD+MBT + exact g`).
    pub label: String,
    /// Sample times, s.
    pub t: Vec<f64>,
    /// Position-error norm e_k, m.
    pub error_m: Vec<f64>,
    /// Per task coordinate: p̃_i(t_k) (m or rad).
    pub coordinate_error: Vec<Vec<f64>>,
    /// Per joint: τ_j(t_k), N m.
    pub tau: Vec<Vec<f64>>,
    /// RMS, max, variance of e over the whole run (m, m, m²).
    pub rms_error_m: f64,
    /// Max of e, m.
    pub max_error_m: f64,
    /// Population variance of e, m².
    pub variance_m2: f64,
    /// RMS of e after the start window, m.
    pub rms_error_excl_m: f64,
    /// RMS of each coordinate's error (m or rad).
    pub rms_per_coordinate: Vec<f64>,
    /// Max of each coordinate's |error|.
    pub max_per_coordinate: Vec<f64>,
    /// RMS of each joint's torque, N m.
    pub rms_torque_nm: Vec<f64>,
    /// Max |τ| of each joint, N m.
    pub peak_torque_nm: Vec<f64>,
}

/// Everything the n-joint report shows, filled by the caller from its run.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct NdReportData {
    /// Page title.
    pub title: String,
    /// The experiment's settings (name, value).
    pub settings: Vec<(String, String)>,
    /// The moving joints, base to tool.
    pub joint_names: Vec<String>,
    /// The task coordinates (`x`, `y`, `z`, `phi`, …).
    pub coordinate_names: Vec<String>,
    /// How many leading coordinates are positions (m); the rest are angles (rad).
    pub position_coordinates: usize,
    /// Facts computed before the runs (conditioning of J along the path, the start), one
    /// sentence each.
    pub facts: Vec<String>,
    /// The runs, in report order.
    pub runs: Vec<NdRun>,
    /// Remarks (controllers not simulated and why, …).
    pub notes: Vec<String>,
    /// PD+FMT's mapping errors along the path (empty without PD+FMT).
    pub map_errors: NdMapErrors,
    /// PD+FMT's cost and margin tables (empty without PD+FMT).
    pub map_tables: NdMapTables,
}

/// The mapping errors of PD+FMT's maps along the path: at each time, for each mapped matrix
/// (Jᵀ, B J⁻¹, g), max |mapped − exact| over its elements divided by max |exact| (the
/// matrix's scale at that point), from the maps and the model at the path's joint states.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct NdMapErrors {
    /// Times of the path points, s.
    pub t: Vec<f64>,
    /// (matrix label, relative error at each time).
    pub series: Vec<(String, Vec<f64>)>,
}

/// The rendered n-joint report.
#[derive(Debug, Clone)]
pub struct NdReport {
    /// `report.html`, self-contained.
    pub html: String,
    /// `report.md`.
    pub markdown: String,
    /// The results table in Markdown (for the terminal and the README).
    pub results_markdown: String,
    /// The figures.
    pub figures: Vec<Figure>,
}

fn unit(data: &NdReportData, i: usize) -> (&'static str, f64) {
    if i < data.position_coordinates {
        ("mm", 1e3)
    } else {
        ("mrad", 1e3)
    }
}

fn fixed(v: f64, digits: usize) -> String {
    format!("{v:.digits$}")
}

/// The tracking table: RMS, max, variance of e and each coordinate's RMS error.
fn tracking(data: &NdReportData) -> Table {
    let mut header = vec![
        "controller".to_string(),
        "RMS e (mm)".to_string(),
        "RMS e after start (mm)".to_string(),
        "max e (mm)".to_string(),
        "variance (mm²)".to_string(),
    ];
    for (i, c) in data.coordinate_names.iter().enumerate() {
        header.push(format!("RMS {c} error ({})", unit(data, i).0));
    }
    let rows = data
        .runs
        .iter()
        .map(|r| {
            let mut row = vec![
                r.label.clone(),
                fixed(r.rms_error_m * 1e3, 4),
                fixed(r.rms_error_excl_m * 1e3, 4),
                fixed(r.max_error_m * 1e3, 4),
                format!("{:.3e}", r.variance_m2 * 1e6),
            ];
            for (i, v) in r.rms_per_coordinate.iter().enumerate() {
                row.push(fixed(v * unit(data, i).1, 4));
            }
            row
        })
        .collect();
    Table {
        id: "tab-tracking".into(),
        caption: "Tracking: the position-error norm e = ‖p_d − p‖ over the position \
                  coordinates (whole run and without the first 0.5 s), and each task \
                  coordinate's RMS error."
            .into(),
        header,
        rows,
    }
}

/// The torque table: RMS and peak per joint.
fn torques(data: &NdReportData) -> Table {
    let mut header = vec!["controller".to_string()];
    for j in &data.joint_names {
        header.push(format!("{j} RMS / peak (N m)"));
    }
    let rows = data
        .runs
        .iter()
        .map(|r| {
            core::iter::once(r.label.clone())
                .chain(
                    r.rms_torque_nm
                        .iter()
                        .zip(&r.peak_torque_nm)
                        .map(|(a, b)| format!("{} / {}", fixed(*a, 3), fixed(*b, 3))),
                )
                .collect()
        })
        .collect();
    Table {
        id: "tab-torques".into(),
        caption: "Joint torques applied (held over each control period).".into(),
        header,
        rows,
    }
}

fn settings(data: &NdReportData) -> Table {
    Table {
        id: "tab-settings".into(),
        caption: "The experiment, as loaded.".into(),
        header: vec!["setting".into(), "value".into()],
        rows: data
            .settings
            .iter()
            .map(|(k, v)| vec![k.clone(), v.clone()])
            .collect(),
    }
}

fn md_table(out: &mut String, t: &Table) {
    crate::markdown::table(out, t);
}

/// Draws the figures and renders the HTML and Markdown reports of an n-joint run.
///
/// # Errors
/// [`crate::ReportError::BadData`] when a run's series do not match the joint or coordinate
/// count.
pub fn render_nd(data: &NdReportData) -> Result<NdReport> {
    let figures = figures::figures(data)?;
    let tables = [tracking(data), torques(data)];
    let settings = settings(data);
    let title = escape(&data.title);
    let mut html = String::with_capacity(1 << 20);
    let _ = write!(
        html,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\
         <title>{title}</title><style>{CSS}</style></head><body>\n<h1>{title}</h1>\n<p>{}</p>\n",
        escape_code(crate::REGENERATE)
    );
    html.push_str("<h2 id=\"results\">Tracking</h2>\n");
    for t in &tables {
        table(&mut html, t);
    }
    html.push_str("<h2 id=\"facts\">Before the runs</h2>\n<ul>");
    for f in data.facts.iter().chain(&data.notes) {
        let _ = write!(html, "<li>{}</li>", escape_code(f));
    }
    html.push_str("</ul>\n");
    let map_tables = maps::tables(&data.map_tables);
    if !map_tables.is_empty() {
        html.push_str("<h2 id=\"maps\">PD+FMT's maps</h2>\n");
        for t in &map_tables {
            table(&mut html, t);
        }
    }
    html.push_str("<h2 id=\"figures\">Figures</h2>\n");
    for f in &figures {
        figure(&mut html, f);
    }
    html.push_str("<h2 id=\"settings\">Experiment settings</h2>\n");
    table(&mut html, &settings);
    html.push_str("</body></html>\n");

    let mut markdown = format!(
        "# {}\n\n{}\n\n## Tracking\n\n",
        data.title,
        crate::REGENERATE
    );
    for t in &tables {
        md_table(&mut markdown, t);
        markdown.push('\n');
    }
    markdown.push_str("## Before the runs\n\n");
    for f in data.facts.iter().chain(&data.notes) {
        let _ = writeln!(markdown, "- {f}");
    }
    if !map_tables.is_empty() {
        markdown.push_str("\n## PD+FMT's maps\n\n");
        for t in &map_tables {
            md_table(&mut markdown, t);
            markdown.push('\n');
        }
    }
    markdown.push_str("\n## Figures\n\nThe figures are in report.html: ");
    let names: Vec<&str> = figures.iter().map(|f| f.title.as_str()).collect();
    let _ = writeln!(
        markdown,
        "{}.\n\n## Experiment settings\n",
        names.join("; ")
    );
    md_table(&mut markdown, &settings);
    let mut results_markdown = String::new();
    md_table(&mut results_markdown, &tables[0]);
    Ok(NdReport {
        html,
        markdown,
        results_markdown,
        figures,
    })
}
