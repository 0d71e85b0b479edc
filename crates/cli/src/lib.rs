//! The `fuzzymap` command as a library: [`main`] is the whole command line (the binary's
//! `main.rs` calls it), and [`reproduce`] and [`train`] are the orchestration behind
//! `fuzzymap reproduce` and `fuzzymap train` (the Python binding's `reproduce` and `train_maps`
//! call them): one code path for the command and for the library, so their files and numbers
//! are the same.

#![forbid(unsafe_code)]
// Every write to stdout/stderr goes through `stdio` (a closed or full stdout is an error or a
// quiet end, never a panic): the printing macros of std are refused.
#![deny(clippy::print_stdout, clippy::print_stderr)]

use std::path::Path;
use std::process::ExitCode;

use anyhow::Result;
use clap::{Parser, Subcommand};
use fuzzymap_experiment::Experiment;
use fuzzymap_mapping::{MapSet, TrainingSummary};

mod commands;
mod embedded;
mod stdio;

pub use stdio::error_text;

/// fuzzymap: fuzzy mapping of dynamic functions to control robot manipulators in the
/// operational space.
#[derive(Debug, Parser)]
#[command(name = "fuzzymap", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Evaluate a MATLAB .fis Sugeno system on rows of inputs (like MATLAB's evalfis).
    Eval(commands::eval::Args),
    /// Train a Sugeno system with ANFIS hybrid learning (like MATLAB's anfis).
    Anfis(commands::anfis::Args),
    /// Train the paper's fuzzy maps of J^T and B J^-1 and report their errors and margins.
    Train(commands::train::Args),
    /// Recompute the section-4 stability margins of a directory of maps.
    Stability(commands::stability::Args),
    /// Simulate one controller on the paper's trajectory.
    Simulate(commands::simulate::Args),
    /// Reproduce the paper's section 6: maps, stability, all controllers, report.
    Reproduce(commands::reproduce::Args),
    /// Measure the computational load of every controller step.
    Bench(commands::bench::Args),
    /// Fit the plant's friction so the simulated section-6 metrics match the paper's.
    Calibrate(commands::calibrate::Args),
    /// Export fuzzy maps as code for an embedded target (Rust static data or C99).
    Export(commands::export::Args),
    /// Monte-Carlo robustness sweep: controllers over distributions of experiment keys.
    Sweep(commands::sweep::Args),
}

/// Runs the `fuzzymap` command line: parses the arguments, calls the subcommand and maps its
/// result to the exit code (0, or 1/2 with the error on stderr; a closed stdout is a quiet
/// end). `main.rs` is this one call.
pub fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Eval(a) => commands::eval::run(a),
        Command::Anfis(a) => commands::anfis::run(a),
        Command::Train(a) => commands::train::run(a),
        Command::Stability(a) => commands::stability::run(a),
        Command::Simulate(a) => commands::simulate::run(a),
        Command::Reproduce(a) => commands::reproduce::run(a),
        Command::Bench(a) => commands::bench::run(a),
        Command::Export(a) => commands::export::run(a),
        Command::Calibrate(a) => commands::calibrate::run(a),
        Command::Sweep(a) => commands::sweep::run(a),
    };
    // What is still buffered must reach stdout too: a failed final flush is a failed write.
    let result = result.and_then(|code| Ok(stdio::flush_out().map(|()| code)?));
    match result {
        Ok(code) => code,
        Err(e) => {
            let (code, message) = stdio::exit_for(&e);
            if let Some(m) = message {
                stdio::errln!("error: {m}");
            }
            code
        }
    }
}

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
