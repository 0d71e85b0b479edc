//! The `fuzzymap` command. Parses arguments, calls the subcommand, maps errors to an exit code.

#![forbid(unsafe_code)]
// Every write to stdout/stderr goes through `stdio` (a closed or full stdout is an error or a
// quiet end, never a panic): the printing macros of std are refused.
#![deny(clippy::print_stdout, clippy::print_stderr)]

use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod commands;
mod embedded;
mod stdio;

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

fn main() -> ExitCode {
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
