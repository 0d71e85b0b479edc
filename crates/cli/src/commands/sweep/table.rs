//! The sweep's rows and what is made of them: `sweep.csv` (one row per run and controller,
//! plus one `nominal` row per controller), `sweep.json` (statistics per controller) and the
//! data of `sweep.html`. Every value is kept as the text the CSV holds (reals in Rust's
//! shortest round-trip form), so a merge of shards computes from exactly what one unsharded
//! run computes from.

use anyhow::{bail, Context, Result};
use fuzzymap_report::{SweepController, SweepData};
use serde_json::{json, Map, Value};

/// The metrics `sweep.html` plots and tables (keys of `metric_names`).
pub(crate) const MAIN_METRICS: [&str; 4] = [
    "rms_error_m",
    "excl.rms_error_m",
    "max_error_m",
    "variance_m2",
];

/// One row of `sweep.csv`.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Row {
    /// The run index; `None` for the nominal (unvaried) run.
    pub(crate) run: Option<usize>,
    /// Controller key.
    pub(crate) controller: String,
    /// `nominal`, `ok`, `failed` (the simulation stopped) or `invalid` (a sample the
    /// experiment refuses).
    pub(crate) status: String,
    /// The sampled value of each varied key (empty in nominal rows).
    pub(crate) samples: Vec<String>,
    /// Every metric of summary.json, in [`metric_names`] order (empty when failed).
    pub(crate) metrics: Vec<String>,
    /// Why the run failed.
    pub(crate) reason: String,
}

impl Row {
    /// Whether the row carries metrics.
    pub(crate) fn has_metrics(&self) -> bool {
        !self.metrics.is_empty()
    }

    fn metric(&self, k: usize) -> Option<f64> {
        self.metrics.get(k).and_then(|s| s.parse().ok())
    }
}

fn flatten(prefix: &str, v: &Value, out: &mut Vec<(String, f64)>) {
    match v {
        Value::Object(o) => {
            for (k, x) in o {
                let key = if prefix.is_empty() {
                    k.clone()
                } else {
                    format!("{prefix}.{k}")
                };
                flatten(&key, x, out);
            }
        }
        Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                flatten(&format!("{prefix}[{i}]"), x, out);
            }
        }
        Value::Number(n) => out.push((prefix.to_owned(), n.as_f64().unwrap_or(f64::NAN))),
        _ => {}
    }
}

/// The metrics of a run flattened (`excl.rms_torque_nm[1]`), as summary.json has them.
pub(crate) fn flat_metrics(m: &fuzzymap_sim::Metrics) -> Result<Vec<(String, f64)>> {
    let mut out = Vec::new();
    flatten("", &serde_json::to_value(m)?, &mut out);
    Ok(out)
}

/// The metric column names.
pub(crate) fn metric_names() -> Result<Vec<String>> {
    Ok(flat_metrics(&fuzzymap_sim::Metrics::default())?
        .into_iter()
        .map(|(k, _)| k)
        .collect())
}

/// The header of `sweep.csv`.
fn header(keys: &[String], metrics: &[String]) -> Vec<String> {
    let mut h = vec!["run".to_owned(), "controller".into(), "status".into()];
    h.extend(keys.iter().cloned());
    h.extend(metrics.iter().cloned());
    h.push("reason".into());
    h
}

/// `v` padded with empty cells to `n`.
fn pad(v: &[String], n: usize) -> impl Iterator<Item = String> + '_ {
    (0..n).map(move |i| v.get(i).cloned().unwrap_or_default())
}

/// `sweep.csv`.
pub(crate) fn write_csv(rows: &[Row], keys: &[String], metrics: &[String]) -> Result<Vec<u8>> {
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record(header(keys, metrics))?;
    for r in rows {
        let mut rec = vec![
            r.run.map_or_else(String::new, |k| k.to_string()),
            r.controller.clone(),
            r.status.clone(),
        ];
        rec.extend(pad(&r.samples, keys.len()));
        rec.extend(pad(&r.metrics, metrics.len()));
        rec.push(r.reason.clone());
        w.write_record(rec)?;
    }
    w.into_inner().context("writing sweep.csv")
}

/// Reads `sweep.csv` written with these keys and metrics.
pub(crate) fn read_csv(text: &[u8], keys: &[String], metrics: &[String]) -> Result<Vec<Row>> {
    let mut r = csv::Reader::from_reader(text);
    let want = header(keys, metrics);
    let got: Vec<String> = r.headers()?.iter().map(str::to_owned).collect();
    if got != want {
        bail!("sweep.csv has the columns {got:?}, expected {want:?}");
    }
    let (nk, nm) = (keys.len(), metrics.len());
    let mut rows = Vec::new();
    for rec in r.records() {
        let rec = rec?;
        let f: Vec<&str> = rec.iter().collect();
        let run = match f[0] {
            "" => None,
            s => Some(
                s.parse()
                    .with_context(|| format!("run `{s}` in sweep.csv"))?,
            ),
        };
        let samples: Vec<String> = f[3..3 + nk].iter().map(|s| (*s).to_owned()).collect();
        let metric_cells = &f[3 + nk..3 + nk + nm];
        let metrics = if metric_cells.iter().all(|s| s.is_empty()) {
            Vec::new()
        } else {
            metric_cells.iter().map(|s| (*s).to_owned()).collect()
        };
        rows.push(Row {
            run,
            controller: f[1].to_owned(),
            status: f[2].to_owned(),
            samples: if run.is_none() { Vec::new() } else { samples },
            metrics,
            reason: f[3 + nk + nm].to_owned(),
        });
    }
    Ok(rows)
}

/// R type 7 quantile of sorted values.
fn quantile(s: &[f64], p: f64) -> f64 {
    if s.len() == 1 {
        return s[0];
    }
    let h = (s.len() - 1) as f64 * p;
    let lo = h.floor() as usize;
    let hi = (lo + 1).min(s.len() - 1);
    s[lo] + (h - lo as f64) * (s[hi] - s[lo])
}

/// mean, std (n − 1), p5, p50, p95, max of `v`; `null` when empty.
fn stats(v: &[f64]) -> Value {
    let mut s: Vec<f64> = v.to_vec();
    s.sort_by(f64::total_cmp);
    let Some(max) = s.last().copied() else {
        return Value::Null;
    };
    let n = s.len() as f64;
    let mean = s.iter().sum::<f64>() / n;
    let std = if s.len() > 1 {
        (s.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / (n - 1.0)).sqrt()
    } else {
        0.0
    };
    json!({
        "mean": mean, "std": std, "p5": quantile(&s, 0.05), "p50": quantile(&s, 0.5),
        "p95": quantile(&s, 0.95), "max": max,
    })
}

/// `sweep.json`: the arguments, then per controller (in `controllers` order) the run and
/// failure counts, the nominal metrics and the statistics of each metric over the runs that
/// finished.
pub(crate) fn summary_json(
    arguments: &Value,
    controllers: &[String],
    rows: &[Row],
    metrics: &[String],
) -> Result<String> {
    let per: Vec<Value> = controllers
        .iter()
        .map(|c| {
            let mine: Vec<&Row> = rows.iter().filter(|r| &r.controller == c).collect();
            let runs: Vec<&&Row> = mine.iter().filter(|r| r.run.is_some()).collect();
            let ok: Vec<&&Row> = runs.iter().copied().filter(|r| r.has_metrics()).collect();
            let nominal = mine.iter().find(|r| r.run.is_none());
            let mut nom = Map::new();
            let mut st = Map::new();
            for (k, m) in metrics.iter().enumerate() {
                let n = nominal.and_then(|r| r.metric(k));
                nom.insert(m.clone(), n.map_or(Value::Null, Value::from));
                let v: Vec<f64> = ok.iter().filter_map(|r| r.metric(k)).collect();
                st.insert(m.clone(), stats(&v));
            }
            json!({
                "controller": c, "runs": runs.len(), "failures": runs.len() - ok.len(),
                "nominal": nom, "metrics": st,
            })
        })
        .collect();
    let v = json!({ "arguments": arguments, "controllers": per });
    Ok(serde_json::to_string_pretty(&v)? + "\n")
}

/// The data of `sweep.html`.
pub(crate) fn html_data(
    title: String,
    arguments: Vec<(String, String)>,
    controllers: &[(String, String)],
    keys: &[String],
    rows: &[Row],
    metrics: &[String],
) -> SweepData {
    let index: Vec<usize> = MAIN_METRICS
        .iter()
        .filter_map(|m| metrics.iter().position(|x| x == m))
        .collect();
    let per = controllers
        .iter()
        .map(|(key, label)| {
            let mine: Vec<&Row> = rows.iter().filter(|r| &r.controller == key).collect();
            let ok: Vec<&&Row> = mine
                .iter()
                .filter(|r| r.run.is_some() && r.has_metrics())
                .collect();
            let nominal = mine.iter().find(|r| r.run.is_none());
            SweepController {
                key: key.clone(),
                label: label.clone(),
                nominal: index
                    .iter()
                    .map(|&k| nominal.and_then(|r| r.metric(k)))
                    .collect(),
                runs: ok.iter().filter_map(|r| r.run).collect(),
                values: index
                    .iter()
                    .map(|&k| ok.iter().map(|r| r.metric(k).unwrap_or(f64::NAN)).collect())
                    .collect(),
                samples: (0..keys.len())
                    .map(|j| {
                        ok.iter()
                            .map(|r| r.samples[j].parse().unwrap_or(f64::NAN))
                            .collect()
                    })
                    .collect(),
                failures: mine
                    .iter()
                    .filter(|r| r.run.is_some() && !r.has_metrics())
                    .count(),
            }
        })
        .collect();
    SweepData {
        title,
        arguments,
        metrics: index.iter().map(|&k| metrics[k].clone()).collect(),
        keys: keys.to_vec(),
        controllers: per,
    }
}
