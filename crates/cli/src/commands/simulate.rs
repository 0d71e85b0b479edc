//! `fuzzymap simulate`: one controller on the experiment's trajectory; writes `DIR/log.csv`
//! (one row per control sample) and `DIR/summary.json` (the metrics), committed together at
//! the end (see fuzzymap-output).

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context, Result};
use fuzzymap_mapping::Progress;
use fuzzymap_output::OutputDir;
use fuzzymap_sim::CsvLog;

use fuzzymap_experiment::{self as experiment, ControllerId};

use crate::stdio::{errln, outln};

/// `--controller`: a simulated controller's key ([`fuzzymap_experiment::CONTROLLERS`]).
fn controller_arg() -> impl clap::builder::TypedValueParser<Value = ControllerId> {
    let keys: Vec<&'static str> = experiment::CONTROLLERS
        .iter()
        .filter(|c| c.simulated)
        .map(|c| c.key)
        .collect();
    use clap::builder::TypedValueParser as _;
    clap::builder::PossibleValuesParser::new(keys).map(|k| {
        k.parse::<ControllerId>().unwrap_or(
            ControllerId::Pd, /* unreachable: the keys come from the table */
        )
    })
}

/// Arguments of `fuzzymap simulate`.
#[derive(Debug, clap::Args)]
pub(crate) struct Args {
    /// The controller.
    #[arg(long, value_parser = controller_arg())]
    controller: ControllerId,
    /// Directory of trained maps (as written by `fuzzymap train` or `reproduce`: `jt/`,
    /// `bjinv_lowcost/`, …); without it the FMT controllers train their maps first. The
    /// model-based controllers use no maps (a warning says so).
    #[arg(long)]
    maps: Option<PathBuf>,
    /// Experiment file (TOML); default: the paper's experiment embedded in the binary.
    #[arg(long)]
    experiment: Option<PathBuf>,
    /// Output directory: created if absent; an existing one must be empty or hold the outputs
    /// of an earlier `simulate` (files fuzzymap did not write are kept).
    #[arg(long)]
    out: PathBuf,
}

/// Reports each trained map on stderr.
#[derive(Debug)]
struct StderrProgress;

impl Progress for StderrProgress {
    fn on_start(&self, maps: usize) {
        errln!("training {maps} fuzzy maps…");
    }
    fn on_map_trained(&self, setup: &str, element: &str) {
        errln!("  trained {setup}/{element}");
    }
}

/// Runs `fuzzymap simulate`.
pub(crate) fn run(args: Args) -> Result<ExitCode> {
    let exp = experiment::load(args.experiment.as_deref())?;
    let inputs: Vec<&Path> = args
        .experiment
        .iter()
        .chain(&args.maps)
        .map(PathBuf::as_path)
        .collect();
    fuzzymap_output::check_distinct(&[&args.out], &inputs)?;
    let mut out_dir = OutputDir::claim(&args.out, "simulate")?;
    let kind = args.controller;
    if let (false, Some(dir)) = (kind.has_maps(), &args.maps) {
        // A warning, not an error: a script may pass the same --maps to every controller.
        errln!(
            "warning: `--maps {}` is ignored: {} uses no fuzzy maps",
            dir.display(),
            kind.info().label
        );
    }
    let maps = experiment::maps_for(&exp, kind, args.maps.as_deref(), &StderrProgress)?;
    let mut controller = experiment::controller(&exp, kind, &maps)?;

    let mut log_file = out_dir.create("log.csv")?;
    let mut log = CsvLog::new(log_file.writer())?;
    let out = exp
        .sim
        .run(&mut *controller, &*exp.trajectory, &mut log)
        .with_context(|| format!("simulating {}", kind.key()))?;
    log.finish()?;
    let summary = serde_json::to_string_pretty(&experiment::run_summary(kind, &exp, &out)?)? + "\n";
    log_file.finish()?;
    out_dir.write("summary.json", summary.as_bytes())?;
    out_dir.commit()?;

    let (w, x) = (out.metrics.whole, out.metrics.excl);
    outln!(
        "{}: RMS error {:.4} mm (variance {:.3e} m², max {:.4} mm); without the jumps {:.4} mm; \
         RMS torque {:.3} / {:.3} N m",
        kind.key(),
        w.rms_error_m * 1e3,
        w.variance_m2,
        w.max_error_m * 1e3,
        x.rms_error_m * 1e3,
        w.rms_torque_nm[0],
        w.rms_torque_nm[1],
    );
    outln!(
        "wrote {0}/log.csv ({1} samples) and {0}/summary.json",
        args.out.display(),
        out.samples
    );
    Ok(ExitCode::SUCCESS)
}
