//! `fuzzymap bench` (work in progress).

use std::process::ExitCode;

/// Arguments of `fuzzymap bench`.
#[derive(Debug, clap::Args)]
pub(crate) struct Args {}

/// Runs `fuzzymap bench`.
pub(crate) fn run(_args: Args) -> anyhow::Result<ExitCode> {
    anyhow::bail!("`fuzzymap bench` is not implemented yet")
}
