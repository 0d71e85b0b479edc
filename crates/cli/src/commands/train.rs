//! `fuzzymap train` (work in progress).

use std::process::ExitCode;

/// Arguments of `fuzzymap train`.
#[derive(Debug, clap::Args)]
pub(crate) struct Args {}

/// Runs `fuzzymap train`.
pub(crate) fn run(_args: Args) -> anyhow::Result<ExitCode> {
    anyhow::bail!("`fuzzymap train` is not implemented yet")
}
