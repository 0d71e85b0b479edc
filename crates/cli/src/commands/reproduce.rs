//! `fuzzymap reproduce` (work in progress).

use std::process::ExitCode;

/// Arguments of `fuzzymap reproduce`.
#[derive(Debug, clap::Args)]
pub(crate) struct Args {}

/// Runs `fuzzymap reproduce`.
pub(crate) fn run(_args: Args) -> anyhow::Result<ExitCode> {
    anyhow::bail!("`fuzzymap reproduce` is not implemented yet")
}
