//! The report's robustness section (issue 12, item 4): how the controllers compare when the
//! plant differs from their model, from the Monte-Carlo sweep of the experiment's
//! `[robustness]` table. Table, box plots and findings are computed from the sweep's data;
//! the findings reuse the sweep page's ([`crate::sweep_findings`]).

use serde::Serialize;

use crate::context::ControllerRole;
use crate::data::ReportData;
use crate::error::Result;
use crate::figures::Figure;
use crate::sweep::{self, plots, quantile, sorted, SweepController, SweepData};
use crate::tables::Table;
use crate::text::{and_list, compare, mm, Verdict, ALIKE};

/// The robustness sweep a report shows (`fuzzymap reproduce` with a `[robustness]` table).
#[derive(Debug, Clone, Default, Serialize)]
pub struct RobustnessData {
    /// The perturbations in a few words (`±20 % mass and inertia, 0–2 N·m Coulomb per joint`).
    pub description: String,
    /// The varied keys as `fuzzymap sweep` writes them (`plant.mass_scale=uniform:0.8:1.2`),
    /// then the keys that follow a sample (`plant.static_friction_nm[0] = 1.72 × …`).
    pub vary: Vec<String>,
    /// Monte-Carlo runs.
    pub runs: usize,
    /// Seed of the samples.
    pub seed: u64,
    /// Where the sweep's files are, relative to the report (`robustness/sweep.csv`, …).
    pub files: String,
    /// The command that runs a larger sweep of the same perturbations.
    pub larger_sweep: String,
    /// The sweep's data (the main metrics include `rms_error_m` and `max_error_m`).
    pub sweep: SweepData,
}

/// The section, computed.
#[derive(Debug, Clone)]
pub(crate) struct Section {
    /// Heading.
    pub(crate) title: String,
    /// What was run (paragraphs).
    pub(crate) intro: Vec<String>,
    /// Nominal, mean, p95 and worst of the RMS and maximum error per controller.
    pub(crate) table: Table,
    /// Box plots.
    pub(crate) figure: Figure,
    /// Findings computed from the data.
    pub(crate) findings: Vec<String>,
}

/// The columns of one metric: nominal, mean, p95, max (SI units).
fn columns(c: &SweepController, m: usize) -> [Option<f64>; 4] {
    let v = c.values.get(m).map_or_else(Vec::new, |v| sorted(v));
    let nominal = c.nominal.get(m).copied().flatten();
    if v.is_empty() {
        return [nominal, None, None, None];
    }
    [
        nominal,
        Some(sweep::mean(&v)),
        Some(quantile(&v, 0.95)),
        v.last().copied(),
    ]
}

fn table(r: &RobustnessData, metrics: &[usize]) -> Table {
    let mut header = vec!["controller".to_owned(), "runs ok".into(), "failed".into()];
    for &m in metrics {
        let name = if r.sweep.metrics[m] == "rms_error_m" {
            "RMS"
        } else {
            "max"
        };
        for s in ["nominal", "mean", "p95", "worst"] {
            header.push(format!("{name} {s} (mm)"));
        }
    }
    let rows = r
        .sweep
        .controllers
        .iter()
        .map(|c| {
            let mut row = vec![
                c.label.clone(),
                c.runs.len().to_string(),
                c.failures.to_string(),
            ];
            for &m in metrics {
                row.extend(
                    columns(c, m)
                        .iter()
                        .map(|v| v.map_or_else(|| "—".to_owned(), |x| format!("{:.3}", x * 1e3))),
                );
            }
            row
        })
        .collect();
    Table {
        id: "tab-robustness".into(),
        caption: format!(
            "Tracking error under the perturbations, {} runs: the nominal run (the unperturbed \
             experiment), the mean, the 95th percentile and the worst run",
            r.runs
        ),
        header,
        rows,
    }
}

/// The role of a sweep controller, from the report's controllers of the same name.
fn role(data: &ReportData, c: &SweepController) -> ControllerRole {
    data.controllers
        .iter()
        .find(|r| r.name == c.key)
        .map_or(ControllerRole::Other, |r| r.role)
}

/// Which law degrades most from its nominal error (the sweep page says which least).
fn degrades_most(s: &SweepData) -> Option<String> {
    let ratios = sweep::degradation(s);
    let (c, r, n) = ratios.iter().max_by(|a, b| a.1.total_cmp(&b.1))?;
    let metric = s.metrics.first()?;
    Some(format!(
        "Degrades most from its nominal {metric}: {} (mean {r:.3}× its nominal {}).",
        c.label,
        sweep::fmt_value(metric, *n)
    ))
}

/// Whether the fuzzy maps keep PD+MBT's robustness: how much each PD+FMT setup's RMS error
/// grows from its nominal value (worst / nominal and mean / nominal) against how much
/// PD+MBT's does, with the report's verdict thresholds; the worst cases beside.
fn fuzzy_against_model(data: &ReportData, r: &RobustnessData) -> Option<String> {
    let growth = |c: &SweepController, mean: f64, max: f64| {
        let n = c.nominal.first().copied().flatten().filter(|n| *n > 0.0)?;
        Some((max / n, mean / n))
    };
    let stats = sweep::first_metric_stats(&r.sweep);
    let mut mbt = None;
    let mut fuzzy = Vec::new();
    for (c, mean, max, _) in stats {
        let g = growth(c, mean, max);
        match (role(data, c), g) {
            (ControllerRole::ModelBased, Some(g)) if mbt.is_none() => mbt = Some((c, g, max)),
            (ControllerRole::Fuzzy, Some(g)) => fuzzy.push((c, g, max)),
            _ => {}
        }
    }
    let (mbt, (mbt_worst, mbt_mean), mbt_max) = mbt?;
    if fuzzy.is_empty() {
        return None;
    }
    let mut worse = Vec::new();
    let mut each = Vec::new();
    for (c, (worst, mean), max) in &fuzzy {
        let (vw, _) = compare(*worst, mbt_worst);
        let (vm, _) = compare(*mean, mbt_mean);
        let (_, phrase) = compare(*max, mbt_max);
        each.push(format!(
            "{} {worst:.3}× and {mean:.3}× (worst {}, {phrase} {}'s)",
            c.label,
            mm(*max),
            mbt.label
        ));
        if vw == Verdict::Worse || vm == Verdict::Worse {
            worse.push(c.label.clone());
        }
    }
    let verdict = if worse.is_empty() {
        format!(
            "the fuzzy maps keep {}'s robustness: no map setup's RMS error grows from its \
             nominal value by a factor more than {:.0} % above {}'s",
            mbt.label,
            ALIKE * 100.0,
            mbt.label
        )
    } else {
        format!(
            "the fuzzy maps do not keep {}'s robustness with {}: its RMS error grows from its \
             nominal value by a factor more than {:.0} % above {}'s",
            mbt.label,
            and_list(&worse),
            ALIKE * 100.0,
            mbt.label
        )
    };
    Some(format!(
        "PD+FMT against PD+MBT under the perturbations: {verdict} (worst / nominal and mean / \
         nominal: {} {mbt_worst:.3}× and {mbt_mean:.3}× (worst {}); {}).",
        mbt.label,
        mm(mbt_max),
        each.join("; ")
    ))
}

/// The varied key that drives each law's RMS error most, grouped by key.
fn driving_keys(s: &SweepData) -> Option<String> {
    let strongest = sweep::strongest_keys(s);
    let mut keys: Vec<&str> = strongest.iter().map(|(_, k, _)| *k).collect();
    keys.sort_unstable();
    keys.dedup();
    let mut groups: Vec<(usize, String)> = keys
        .iter()
        .map(|k| {
            let mine: Vec<_> = strongest.iter().filter(|(_, key, _)| key == k).collect();
            let labels: Vec<String> = mine.iter().map(|(c, ..)| c.label.clone()).collect();
            let rs: Vec<f64> = mine.iter().map(|(.., r)| *r).collect();
            let lo = rs.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = rs.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let r = if format!("{lo:.2}") == format!("{hi:.2}") {
                format!("r = {lo:.2}")
            } else {
                format!("r = {lo:.2} to {hi:.2}")
            };
            (mine.len(), format!("{k} for {} ({r})", and_list(&labels)))
        })
        .collect();
    if groups.is_empty() {
        return None;
    }
    groups.sort_by_key(|g| core::cmp::Reverse(g.0));
    let parts: Vec<String> = groups.into_iter().map(|(_, g)| g).collect();
    Some(format!(
        "The varied key that drives the RMS error most (largest |Pearson r| over the runs): {}.",
        parts.join("; ")
    ))
}

/// Label size of the box plots (px at full width; ≥ 10 px at a 400 px phone's width).
const FONT_PX: u32 = 17;

/// `s` with each controller's key replaced by its short tag (`FMT-lc`), for the plots' axis.
fn tagged(data: &ReportData, s: &SweepData) -> SweepData {
    let mut t = s.clone();
    for c in &mut t.controllers {
        if let Some(r) = data.controllers.iter().find(|r| r.name == c.key) {
            c.key.clone_from(&r.tag);
        }
    }
    t
}

/// The first main metric of `s` over each controller's nominal value (controllers without a
/// nominal value > 0 are left out).
fn relative(s: &SweepData) -> SweepData {
    let metric = s.metrics.first().cloned().unwrap_or_default();
    SweepData {
        metrics: vec![format!("{metric} / nominal")],
        controllers: s
            .controllers
            .iter()
            .filter_map(|c| {
                let n = c.nominal.first().copied().flatten().filter(|n| *n > 0.0)?;
                Some(SweepController {
                    nominal: vec![Some(1.0)],
                    values: vec![c.values.first()?.iter().map(|v| v / n).collect()],
                    ..c.clone()
                })
            })
            .collect(),
        ..s.clone()
    }
}

/// The section, when the report has a robustness sweep whose metrics include the RMS error.
///
/// # Errors
/// [`crate::ReportError::Draw`] if plotters fails.
pub(crate) fn section(data: &ReportData) -> Result<Option<Section>> {
    let Some(r) = &data.robustness else {
        return Ok(None);
    };
    let metrics: Vec<usize> = ["rms_error_m", "max_error_m"]
        .iter()
        .filter_map(|k| r.sweep.metrics.iter().position(|m| m == k))
        .collect();
    if r.sweep.metrics.first().map(String::as_str) != Some("rms_error_m") {
        return Ok(None);
    }
    let tagged = tagged(data, &r.sweep);
    let mut svgs = metrics
        .iter()
        .map(|&m| plots::box_plot_sized(&tagged, m, FONT_PX))
        .collect::<Result<Vec<_>>>()?;
    svgs.push(plots::box_plot_sized(&relative(&tagged), 0, FONT_PX)?);
    let figure = Figure {
        id: "fig-robustness".into(),
        title: "Robustness — the error of each controller over the runs".into(),
        caption: format!(
            "{} runs per controller: box p25–p75, line p50, whiskers p5–p95, dots beyond, × the \
             nominal run (the unperturbed experiment). The third panel divides each run's RMS \
             error by the controller's nominal one: how much each law degrades.",
            r.runs
        ),
        svgs,
        group: 1,
        block: 0,
    };
    let mut findings = sweep::overview_findings(&r.sweep);
    findings.extend(degrades_most(&r.sweep));
    findings.extend(fuzzy_against_model(data, r));
    findings.extend(driving_keys(&r.sweep));
    let intro = vec![
        format!(
            "{} Monte-Carlo runs (seed {}) of every controller, each on the experiment's plant \
             with: {}. Run r's samples depend on (seed, r) only. The run count is the \
             experiment file's `[robustness] runs`; a larger sweep of the same perturbations \
             is `{}`.",
            r.runs,
            r.seed,
            r.vary
                .iter()
                .map(|v| format!("`{v}`"))
                .collect::<Vec<_>>()
                .join(", "),
            r.larger_sweep
        ),
        format!("Every run and controller: {}.", r.files),
    ];
    Ok(Some(Section {
        title: format!("Robustness: {}", r.description),
        intro,
        table: table(r, &metrics),
        figure,
        findings,
    }))
}
