//! `fuzzymap anfis` (work in progress).

use std::process::ExitCode;

/// Arguments of `fuzzymap anfis`.
#[derive(Debug, clap::Args)]
pub(crate) struct Args {}

/// Runs `fuzzymap anfis`.
pub(crate) fn run(_args: Args) -> anyhow::Result<ExitCode> {
    anyhow::bail!("`fuzzymap anfis` is not implemented yet")
}
