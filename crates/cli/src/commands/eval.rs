//! `fuzzymap eval` (work in progress).

use std::process::ExitCode;

/// Arguments of `fuzzymap eval`.
#[derive(Debug, clap::Args)]
pub(crate) struct Args {}

/// Runs `fuzzymap eval`.
pub(crate) fn run(_args: Args) -> anyhow::Result<ExitCode> {
    anyhow::bail!("`fuzzymap eval` is not implemented yet")
}
