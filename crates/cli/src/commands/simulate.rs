//! `fuzzymap simulate` (work in progress).

use std::process::ExitCode;

/// Arguments of `fuzzymap simulate`.
#[derive(Debug, clap::Args)]
pub(crate) struct Args {}

/// Runs `fuzzymap simulate`.
pub(crate) fn run(_args: Args) -> anyhow::Result<ExitCode> {
    anyhow::bail!("`fuzzymap simulate` is not implemented yet")
}
