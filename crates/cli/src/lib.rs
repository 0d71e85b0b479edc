//! The orchestration behind `fuzzymap train` and `fuzzymap reproduce`, as a library (the
//! Python binding's `train_maps` and `reproduce` call it): one code path for the command and
//! for the library, so their files and numbers are the same.
//!
//! The binary (`main.rs`) keeps its own module tree; this library compiles the modules of the
//! two commands it exposes, and the output helpers they use.

#![forbid(unsafe_code)]
// As in main.rs: every write to stdout/stderr goes through `stdio`.
#![deny(clippy::print_stdout, clippy::print_stderr)]

use std::path::Path;

use anyhow::Result;
use fuzzymap_experiment::Experiment;
use fuzzymap_mapping::{MapSet, TrainingSummary};

// The command modules, shared with the binary (which also calls their `Args` and `run`).
#[allow(dead_code)]
mod commands {
    pub(crate) mod reproduce;
    pub(crate) mod train;
}
// Shared with the binary, which uses the rest of them (exit codes, `bench --json`).
#[allow(dead_code)]
mod embedded;
#[allow(dead_code)]
mod stdio;

/// Reproduces the paper's section 6 with `experiment` into the directory `out`, as
/// `fuzzymap reproduce --out OUT [--experiment FILE] [--embedded JSON]` does: trains the
/// maps, checks the section-4 preconditions, simulates every controller, measures the load,
/// writes the logs, `summary.json` and the report (all committed together), prints the result
/// tables on stdout and the progress on stderr. Returns `summary.json`.
///
/// `experiment_file` is the file `experiment` was read from, if any (the outputs may not
/// overwrite it); `embedded` is `embedded.json` of `cargo run -p xtask -- embedded`.
///
/// # Errors
/// An output directory that cannot be claimed or written ([`fuzzymap_output::OutputError`]),
/// an unreadable `embedded.json`, a failed training, simulation or report.
pub fn reproduce(
    experiment: &Experiment,
    experiment_file: Option<&Path>,
    out: &Path,
    embedded: Option<&Path>,
) -> Result<serde_json::Value> {
    let paths = commands::reproduce::Paths {
        out,
        experiment: experiment_file,
        embedded,
    };
    commands::reproduce::reproduce(experiment, &paths, true)
}

/// What [`train`] computed.
#[derive(Debug)]
#[non_exhaustive]
pub struct TrainOutput {
    /// The trained maps (`jt`, `bjinv_accurate`, … with their `.fis` systems).
    pub maps: MapSet,
    /// How each map's ANFIS training went, in the order of the setups and their elements.
    pub summaries: Vec<TrainingSummary>,
    /// `mapping.json`: the mapping errors and the section-4 stability margins.
    pub mapping: serde_json::Value,
    /// `mapping_details.json`, with the training summaries under `training`.
    pub details: serde_json::Value,
    /// Whether every section-4 precondition holds.
    pub holds: bool,
    /// The error, stability and checking tables, as `fuzzymap train` prints them.
    pub tables: String,
}

/// Trains the fuzzy maps of Jᵀ and B J⁻¹ of `experiment` (paper §5, Tables 3–5, and the
/// structured maps) as `fuzzymap train` does, and with `out` writes them there as
/// `fuzzymap train --out OUT` does (`SETUP/ELEMENT.fis`, `mapping.json`,
/// `mapping_details.json`, committed together). Prints nothing; `progress` sees each map.
///
/// `experiment_file` is the file `experiment` was read from, if any.
///
/// # Errors
/// An output directory that cannot be claimed or written, a training failure.
pub fn train(
    experiment: &Experiment,
    experiment_file: Option<&Path>,
    out: Option<&Path>,
    progress: &dyn fuzzymap_mapping::Progress,
) -> Result<TrainOutput> {
    let exp = commands::train::Experiment::new(experiment)?;
    let inputs: Vec<&Path> = experiment_file.into_iter().collect();
    let t = commands::train::train(&exp, &inputs, out, progress)?;
    Ok(TrainOutput {
        maps: t.trained.maps,
        summaries: t.trained.summaries,
        mapping: t.mapping,
        details: t.details,
        holds: t.holds,
        tables: t.tables,
    })
}
