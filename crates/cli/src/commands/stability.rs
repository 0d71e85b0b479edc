//! `fuzzymap stability` (work in progress).

use std::process::ExitCode;

/// Arguments of `fuzzymap stability`.
#[derive(Debug, clap::Args)]
pub(crate) struct Args {}

/// Runs `fuzzymap stability`.
pub(crate) fn run(_args: Args) -> anyhow::Result<ExitCode> {
    anyhow::bail!("`fuzzymap stability` is not implemented yet")
}
