//! The page of a Monte-Carlo robustness sweep (`fuzzymap sweep`, issue 12): box plots of each
//! main metric per controller, each metric against each varied key, a statistics table and
//! findings computed from the data. Self-contained HTML with inline SVG.

pub(crate) mod plots;

use core::fmt::Write as _;

use serde::Serialize;

use crate::error::Result;
use crate::html::escape;

/// One controller's runs.
#[derive(Debug, Clone, Default, Serialize)]
pub struct SweepController {
    /// Key (`mbt`, `fmt_lowcost`).
    pub key: String,
    /// Label for figures and tables.
    pub label: String,
    /// The value of each main metric on the unvaried experiment (`None`: the run failed).
    pub nominal: Vec<Option<f64>>,
    /// Run index of each successful run.
    pub runs: Vec<usize>,
    /// `values[m][i]`: main metric `m` in successful run `runs[i]`.
    pub values: Vec<Vec<f64>>,
    /// `samples[j][i]`: varied key `j` in successful run `runs[i]` (`NaN` for a non-numeric
    /// sample).
    pub samples: Vec<Vec<f64>>,
    /// Runs that failed (diverged, or a sample outside what the key accepts).
    pub failures: usize,
}

/// Everything the sweep page shows.
#[derive(Debug, Clone, Default, Serialize)]
pub struct SweepData {
    /// Page title.
    pub title: String,
    /// The sweep's arguments as (name, value) rows.
    pub arguments: Vec<(String, String)>,
    /// The main metrics' keys (`rms_error_m`, `excl.rms_error_m`, …), in SI units.
    pub metrics: Vec<String>,
    /// The varied keys (`plant.mass_scale`).
    pub keys: Vec<String>,
    /// One entry per controller.
    pub controllers: Vec<SweepController>,
}

/// Display unit and factor of a metric key from its SI suffix (`_m` → mm, `_m2` → 10⁻⁶ m²,
/// as the report's tracking table).
pub(crate) fn unit(metric: &str) -> (&'static str, f64) {
    let base = metric.split('[').next().unwrap_or(metric);
    if base.ends_with("_m2") {
        ("1e-6 m²", 1e6)
    } else if base.ends_with("_m") {
        ("mm", 1e3)
    } else if base.ends_with("_nm") {
        ("N m", 1.0)
    } else {
        ("", 1.0)
    }
}

/// Order statistic by linear interpolation between closest ranks (R type 7) of sorted `v`.
pub(crate) fn quantile(sorted: &[f64], p: f64) -> f64 {
    match sorted.len() {
        0 => f64::NAN,
        1 => sorted[0],
        n => {
            let h = (n - 1) as f64 * p;
            let lo = h.floor() as usize;
            let hi = (lo + 1).min(n - 1);
            sorted[lo] + (h - lo as f64) * (sorted[hi] - sorted[lo])
        }
    }
}

pub(crate) fn sorted(v: &[f64]) -> Vec<f64> {
    let mut s: Vec<f64> = v.iter().copied().filter(|x| !x.is_nan()).collect();
    s.sort_by(f64::total_cmp);
    s
}

pub(crate) fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len() as f64
}

/// Pearson correlation of the finite pairs of (x, y), `None` under 3 pairs or no spread.
fn correlation(x: &[f64], y: &[f64]) -> Option<f64> {
    let (xs, ys): (Vec<f64>, Vec<f64>) = x
        .iter()
        .zip(y)
        .filter(|(a, b)| a.is_finite() && b.is_finite())
        .map(|(a, b)| (*a, *b))
        .unzip();
    if xs.len() < 3 {
        return None;
    }
    let (mx, my) = (mean(&xs), mean(&ys));
    let (mut sxy, mut sxx, mut syy) = (0.0, 0.0, 0.0);
    for (a, b) in xs.iter().zip(&ys) {
        sxy += (a - mx) * (b - my);
        sxx += (a - mx) * (a - mx);
        syy += (b - my) * (b - my);
    }
    (sxx > 0.0 && syy > 0.0).then(|| sxy / (sxx * syy).sqrt())
}

pub(crate) fn fmt_value(metric: &str, v: f64) -> String {
    let (u, f) = unit(metric);
    format!("{:.4} {u}", v * f).trim_end().to_owned()
}

/// The statistics of the first main metric per controller that finished runs: (controller,
/// mean, max, run of the max).
pub(crate) fn first_metric_stats(data: &SweepData) -> Vec<(&SweepController, f64, f64, usize)> {
    data.controllers
        .iter()
        .filter_map(|c| {
            let v = c.values.first()?;
            let s = sorted(v);
            let (imax, max) = v
                .iter()
                .enumerate()
                .max_by(|a, b| a.1.total_cmp(b.1))
                .map(|(i, x)| (i, *x))?;
            (!s.is_empty()).then(|| (c, mean(&s), max, c.runs.get(imax).copied().unwrap_or(0)))
        })
        .collect()
}

/// The mean of the first main metric over its nominal value per controller (nominal > 0):
/// (controller, ratio, nominal).
pub(crate) fn degradation(data: &SweepData) -> Vec<(&SweepController, f64, f64)> {
    first_metric_stats(data)
        .into_iter()
        .filter_map(|(c, m, _, _)| {
            let n = c.nominal.first().copied().flatten()?;
            (n > 0.0).then_some((c, m / n, n))
        })
        .collect()
}

/// Per controller, the varied key whose samples correlate most (|Pearson r|) with the first
/// main metric, and r.
pub(crate) fn strongest_keys(data: &SweepData) -> Vec<(&SweepController, &str, f64)> {
    data.controllers
        .iter()
        .filter_map(|c| {
            let v = c.values.first()?;
            data.keys
                .iter()
                .zip(&c.samples)
                .filter_map(|(k, x)| Some((k.as_str(), correlation(x, v)?)))
                .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
                .map(|(k, r)| (c, k, r))
        })
        .collect()
}

/// Findings on the first main metric, stated from the data: lowest mean, least degradation
/// from the nominal value, the worst case, failures, the most influential key.
pub fn sweep_findings(data: &SweepData) -> Vec<String> {
    let mut out = overview_findings(data);
    if let Some(metric) = data.metrics.first() {
        for (c, k, r) in strongest_keys(data) {
            out.push(format!(
                "{}: {metric} follows {k} most (Pearson r = {r:.2}).",
                c.label
            ));
        }
    }
    out
}

/// The findings of [`sweep_findings`] but the per-controller keys.
pub(crate) fn overview_findings(data: &SweepData) -> Vec<String> {
    let Some(metric) = data.metrics.first() else {
        return Vec::new();
    };
    let mut out = Vec::new();
    let stats = first_metric_stats(data);
    if let Some((c, m, _, _)) = stats.iter().min_by(|a, b| a.1.total_cmp(&b.1)) {
        out.push(format!(
            "Lowest mean {metric}: {} ({}).",
            c.label,
            fmt_value(metric, *m)
        ));
    }
    let ratios = degradation(data);
    if let Some((c, r, n)) = ratios.iter().min_by(|a, b| a.1.total_cmp(&b.1)) {
        let others: Vec<String> = ratios
            .iter()
            .filter(|o| o.0.key != c.key)
            .map(|(o, r, _)| format!("{} {:.3}×", o.label, r))
            .collect();
        out.push(format!(
            "Degrades least from its nominal {metric}: {} (mean {:.3}× its nominal {}{}).",
            c.label,
            r,
            fmt_value(metric, *n),
            if others.is_empty() {
                String::new()
            } else {
                format!("; others: {}", others.join(", "))
            }
        ));
    }
    if let Some((c, _, max, run)) = stats.iter().max_by(|a, b| a.2.total_cmp(&b.2)) {
        out.push(format!(
            "Worst case over all runs: {} in run {run}, {metric} = {}.",
            c.label,
            fmt_value(metric, *max)
        ));
    }
    if let Some((c, _, max, _)) = stats.iter().min_by(|a, b| a.2.total_cmp(&b.2)) {
        out.push(format!(
            "Best worst case: {} (max {} over its runs).",
            c.label,
            fmt_value(metric, *max)
        ));
    }
    let failed: Vec<String> = data
        .controllers
        .iter()
        .filter(|c| c.failures > 0)
        .map(|c| format!("{} {}", c.label, c.failures))
        .collect();
    out.push(if failed.is_empty() {
        "No run failed.".to_owned()
    } else {
        format!("Failed runs: {}.", failed.join(", "))
    });
    out
}

fn stats_table(out: &mut String, data: &SweepData, m: usize) {
    let metric = &data.metrics[m];
    let (u, f) = unit(metric);
    let _ = write!(
        out,
        "<table><caption>{} ({})</caption><tr><th>controller</th><th>runs ok</th>\
         <th>failed</th><th>nominal</th><th>mean</th><th>std</th><th>p5</th><th>p50</th>\
         <th>p95</th><th>max</th></tr>",
        escape(metric),
        escape(u)
    );
    for c in &data.controllers {
        let v = c.values.get(m).map_or_else(Vec::new, |v| sorted(v));
        let n = v.len();
        let mu = mean(&v);
        let sd = if n > 1 {
            (v.iter().map(|x| (x - mu) * (x - mu)).sum::<f64>() / (n - 1) as f64).sqrt()
        } else {
            0.0
        };
        let cell = |x: f64| format!("{:.4}", x * f);
        let nominal = c
            .nominal
            .get(m)
            .copied()
            .flatten()
            .map_or_else(|| "failed".to_owned(), cell);
        let _ = write!(
            out,
            "<tr><td>{}</td><td>{n}</td><td>{}</td><td>{nominal}</td><td>{}</td><td>{}</td>\
             <td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            escape(&c.label),
            c.failures,
            cell(mu),
            cell(sd),
            cell(quantile(&v, 0.05)),
            cell(quantile(&v, 0.5)),
            cell(quantile(&v, 0.95)),
            cell(v.last().copied().unwrap_or(f64::NAN)),
        );
    }
    out.push_str("</table>\n");
}

const CSS: &str = "body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em}\
    table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:3px 8px;\
    text-align:right}th{background:#eee}caption{font-weight:bold;text-align:left}\
    figure{display:inline-block;margin:0.5em}";

/// Renders the sweep page.
///
/// # Errors
/// [`crate::ReportError::Draw`] if plotters fails.
///
/// # Example
/// ```
/// let html = fuzzymap_report::sweep_html(&fuzzymap_report::SweepData::default())?;
/// assert!(html.starts_with("<!DOCTYPE html>"));
/// # Ok::<(), fuzzymap_report::ReportError>(())
/// ```
pub fn sweep_html(data: &SweepData) -> Result<String> {
    let title = escape(&data.title);
    let mut out = format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\
         <title>{title}</title><style>{CSS}</style></head><body>\n<h1>{title}</h1>\n"
    );
    out.push_str("<h2>Findings</h2>\n<ul>");
    for f in sweep_findings(data) {
        let _ = write!(out, "<li>{}</li>", escape(&f));
    }
    out.push_str("</ul>\n<h2>Statistics</h2>\n");
    for m in 0..data.metrics.len() {
        stats_table(&mut out, data, m);
    }
    out.push_str("<h2>Distributions per controller</h2>\n");
    for m in 0..data.metrics.len() {
        let svg = plots::box_plot(data, m)?;
        let _ = write!(out, "<figure>{svg}</figure>");
    }
    out.push_str("\n<h2>Metrics against the varied keys</h2>\n");
    for m in 0..data.metrics.len().min(2) {
        for j in 0..data.keys.len() {
            if let Some(svg) = plots::scatter(data, m, j)? {
                let _ = write!(out, "<figure>{svg}</figure>");
            }
        }
    }
    out.push_str("\n<h2>Arguments</h2>\n<table>");
    for (k, v) in &data.arguments {
        let _ = write!(
            out,
            "<tr><th>{}</th><td style=\"text-align:left\">{}</td></tr>",
            escape(k),
            escape(v)
        );
    }
    out.push_str("</table>\n</body></html>\n");
    Ok(out)
}
