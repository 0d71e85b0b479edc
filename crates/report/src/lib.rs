#![doc = include_str!("../README.md")]

mod context;
mod data;
mod embedded;
mod error;
mod figures;
mod findings;
mod html;
mod ideal;
mod markdown;
mod nd;
mod plot;
mod robustness;
mod sweep;
mod tables;
mod text;

pub use context::{
    ControllerRole, DomainFacts, GainFacts, Jump, MapMatrices, PaperTracking, PlantFacts,
    ReportContext, SetupFacts, TrajectoryFacts,
};
pub use data::{
    ArmPose, ControllerRun, LoadRow, LoadTable, MapRow, MapSurfaces, MapTable, ReportData,
    StabilityRow, Surface, TimeSeries, TrajectoryFigure,
};
pub use embedded::{EmbeddedCore, EmbeddedLoad, EmbeddedLoadRow, EmbeddedRole};
pub use error::{ReportError, Result};
pub use figures::{figures, Figure};
pub use html::escape;
pub use nd::{
    render_nd, NdCostRow, NdMapErrors, NdMapTables, NdMarginRow, NdReport, NdReportData, NdRun,
};
pub use robustness::RobustnessData;
pub use sweep::{sweep_findings, sweep_html, SweepController, SweepData};
pub use tables::Table;

/// How the report is made and remade (stated at its top and under the results table).
pub const REGENERATE: &str = "Produced by `fuzzymap reproduce`; regenerate with \
    `cargo run --release -- reproduce` (add `--experiment FILE` for a variant, `--out DIR` for \
    another directory than `out/`).";

/// The rendered report.
#[derive(Debug, Clone)]
pub struct Report {
    /// `report.html`: self-contained (inline CSS and SVG, no URL).
    pub html: String,
    /// `report.md`: the same tables and comparison in Markdown.
    pub markdown: String,
    /// The README's results table (Markdown): RMS and variance of each controller beside the
    /// paper's.
    pub results_markdown: String,
    /// The figures (their SVGs are also inlined in `html`).
    pub figures: Vec<Figure>,
}

/// Draws the figures and renders the HTML and Markdown reports of `data`.
///
/// Figures whose data is absent (e.g. no surfaces) are left out; tables are always present.
///
/// # Errors
/// [`ReportError::BadData`] for inconsistent surface grids, [`ReportError::Draw`] if plotters
/// fails.
///
/// # Example
/// ```
/// let data = fuzzymap_report::ReportData {
///     title: "empty".into(),
///     ..Default::default()
/// };
/// let report = fuzzymap_report::render(&data)?;
/// assert!(report.html.starts_with("<!DOCTYPE html>"));
/// # Ok::<(), fuzzymap_report::ReportError>(())
/// ```
pub fn render(data: &ReportData) -> Result<Report> {
    let figures = figures::figures(data)?;
    let side_by_side = tables::side_by_side(data);
    let tracking: Vec<Table> = core::iter::once(tables::tracking(data))
        .chain(side_by_side.clone())
        .chain(core::iter::once(tables::torques(&data.controllers)))
        .collect();
    let maps: Vec<Table> = data
        .maps
        .iter()
        .map(|m| tables::map_table(m, &data.context.domain))
        .collect();
    let stability = tables::stability(data);
    let load = tables::load(data);
    let embedded = data
        .embedded_load
        .as_ref()
        .map_or_else(Vec::new, embedded::EmbeddedLoad::tables);
    let embedded_verdict = data
        .embedded_load
        .as_ref()
        .map_or_else(Vec::new, embedded::EmbeddedLoad::verdict);
    let settings = tables::settings(data);
    let findings = findings::findings(data);
    let robustness = robustness::section(data)?;
    let parts = html::Parts {
        data,
        figures: &figures,
        tracking: &tracking,
        maps: &maps,
        stability: &stability,
        load: load.as_ref(),
        embedded: &embedded,
        embedded_verdict: &embedded_verdict,
        settings: &settings,
        findings: &findings,
        robustness: robustness.as_ref(),
    };
    let html = html::render(&parts);
    let markdown = markdown::render(&parts);
    let mut results_markdown = String::new();
    markdown::table(&mut results_markdown, &tables::results(&data.controllers));
    if let Some(t) = &side_by_side {
        results_markdown.push('\n');
        markdown::table(&mut results_markdown, t);
    }
    results_markdown.push_str(REGENERATE);
    results_markdown.push('\n');
    Ok(Report {
        html,
        markdown,
        results_markdown,
        figures,
    })
}
