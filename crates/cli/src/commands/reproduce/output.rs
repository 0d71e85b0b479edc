//! The outputs of `reproduce`: staged inside the claimed output directory and moved into
//! place at the end, so a failed run leaves the previous outputs (or nothing) behind.

use std::path::Path;

use anyhow::Result;
use fuzzymap_mapping::{MapSet, MappingReport};
use fuzzymap_output::OutputDir;
use fuzzymap_report::Report;
use serde_json::{json, Map, Value};

use super::runs::Run;
use crate::stdio::{out, outln, StdoutError};
use fuzzymap_experiment::Experiment;

/// Everything that goes into the output directory.
#[derive(Debug)]
pub(super) struct Outputs<'a> {
    pub(super) setup: &'a Experiment,
    pub(super) maps: &'a MapSet,
    pub(super) mapping: &'a MappingReport,
    pub(super) runs: &'a [Run],
    /// The same controllers on the ideal plant, when the experiment's plant is not ideal.
    pub(super) ideal_runs: Option<&'a [Run]>,
    pub(super) report: &'a Report,
    /// The `[robustness]` sweep's sweep.csv and sweep.json, if the experiment has the table.
    pub(super) robustness: Option<&'a crate::commands::sweep::Rendered>,
}

/// `summary.json`: `{"experiment", "controllers", "maps", "stability"}` (issue 5's schema;
/// `maps` and `stability` as in `mapping.json`), and `"ideal_plant": {"controllers"}` (same
/// metrics, the runs on the ideal plant) when the experiment's plant is not the ideal one.
pub(super) fn summary(o: &Outputs<'_>) -> Value {
    let mut experiment: Map<String, Value> = o
        .setup
        .settings
        .iter()
        .map(|(k, v)| (k.clone(), Value::String(v.clone())))
        .collect();
    experiment.insert("source".into(), Value::String(o.setup.source.clone()));
    let by_name = |runs: &[Run]| -> Map<String, Value> {
        runs.iter()
            .map(|r| (r.name.to_owned(), super::runs::metrics_json(r)))
            .collect()
    };
    let controllers = by_name(o.runs);
    let mut maps = o.mapping.to_json();
    let stability = maps
        .as_object_mut()
        .and_then(|m| m.remove("stability"))
        .unwrap_or(Value::Null);
    let mut summary = json!({
        "experiment": experiment,
        "controllers": controllers,
        "maps": maps,
        "stability": stability,
    });
    if let (Some(ideal), Some(s)) = (o.ideal_runs, summary.as_object_mut()) {
        s.insert(
            "ideal_plant".into(),
            json!({ "controllers": by_name(ideal) }),
        );
    }
    summary
}

/// Writes every output into the claimed directory `out` and commits it: the previous
/// outputs are replaced only when everything was written (see fuzzymap-output).
///
/// # Errors
/// Any I/O error; the directory is then left as it was.
pub(super) fn write_dir(mut out: OutputDir, o: &Outputs<'_>) -> Result<()> {
    let summary = serde_json::to_string_pretty(&summary(o))?;
    out.write("summary.json", (summary + "\n").as_bytes())?;
    for r in o.runs {
        out.write(Path::new(r.name).join("log.csv"), &r.csv)?;
    }
    let maps = Path::new("maps");
    for (rel, text) in o.maps.fis_files() {
        out.write(maps.join(rel), text.as_bytes())?;
    }
    let mapping = serde_json::to_string_pretty(&o.mapping.to_json())?;
    out.write(maps.join("mapping.json"), (mapping + "\n").as_bytes())?;
    out.write("report.html", o.report.html.as_bytes())?;
    out.write("report.md", o.report.markdown.as_bytes())?;
    if let Some(r) = o.robustness {
        out.write(Path::new("robustness").join("sweep.csv"), &r.csv)?;
        out.write(
            Path::new("robustness").join("sweep.json"),
            r.json.as_bytes(),
        )?;
    }
    out.commit()?;
    Ok(())
}

/// Prints fuzzymap's numbers beside the paper's on stdout.
pub(super) fn print(o: &Outputs<'_>, dir: &Path) -> Result<(), StdoutError> {
    outln!("Tracking (section 6.1): simulation beside the paper's measurements\n");
    out!("{}", o.report.results_markdown);
    outln!(
        "{}",
        o.mapping.error_tables(&fuzzymap_experiment::map_reference)
    );
    outln!("{}", o.mapping.stability_table());
    outln!(
        "Wrote {0}/report.html, {0}/report.md, {0}/summary.json, the logs and the maps.",
        dir.display()
    );
    Ok(())
}
