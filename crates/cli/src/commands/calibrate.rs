//! `fuzzymap calibrate`: fits the plant's friction so that the simulated §6 metrics match the
//! paper's (fuzzymap-calibrate); writes `DIR/calibration.json`, `DIR/calibration.md` and
//! `DIR/experiment.toml` (the experiment with the calibrated `[plant]`, for
//! `reproduce --experiment`), committed together at the end (fuzzymap-output).

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result};
use fuzzymap_calibrate::{self as calibrate, CalibrationConfig, CalibrationObserver};
use fuzzymap_experiment as experiment;
use fuzzymap_output::OutputDir;
use indicatif::{ProgressBar, ProgressStyle};

use crate::stdio::{errln, outln};

/// Arguments of `fuzzymap calibrate`.
#[derive(Debug, clap::Args)]
pub(crate) struct Args {
    /// Experiment file (TOML) to calibrate; default: the paper's experiment embedded in the
    /// binary. Its `[plant]` friction keys are replaced; everything else is kept.
    #[arg(long)]
    experiment: Option<PathBuf>,
    /// Output directory: created if absent; an existing one must be empty or hold the outputs
    /// of an earlier `calibrate`.
    #[arg(long)]
    out: PathBuf,
    /// Seed of the start point (same seed, same result).
    #[arg(long, default_value_t = CalibrationConfig::default().seed)]
    seed: u64,
    /// Nelder–Mead iterations per fit.
    #[arg(long, default_value_t = CalibrationConfig::default().max_iters)]
    max_iters: u64,
}

/// The best cost so far on stderr (an indicatif spinner, drawn only on a terminal).
#[derive(Debug)]
struct Bar(ProgressBar);

impl CalibrationObserver for Bar {
    fn on_evaluation(&self, stage: &str, evaluations: usize, best_cost: f64) {
        self.0.set_message(format!(
            "{stage}: {evaluations} evaluations, best Σ(r/tol)² {best_cost:.4e}"
        ));
        self.0.tick();
    }
}

impl fuzzymap_mapping::Progress for Bar {
    fn on_map_trained(&self, setup: &str, element: fuzzymap_mapping::ElementId) {
        self.0.set_message(format!("trained {setup}/{element}"));
    }
}

fn bar() -> Bar {
    let b = ProgressBar::new_spinner();
    if let Ok(style) = ProgressStyle::with_template("calibrate {spinner} [{elapsed}] {msg}") {
        b.set_style(style);
    }
    Bar(b)
}

/// Runs `fuzzymap calibrate`.
pub(crate) fn run(args: Args) -> Result<ExitCode> {
    let (text, source) = match &args.experiment {
        None => (
            experiment::PAPER_TOML.to_string(),
            experiment::PAPER_SOURCE.to_string(),
        ),
        Some(p) => (
            std::fs::read_to_string(p).with_context(|| format!("reading {}", p.display()))?,
            p.display().to_string(),
        ),
    };
    let base = args.experiment.as_deref().and_then(|p| p.parent());
    let exp = experiment::parse(&text, &source, base)?;
    let inputs: Vec<&std::path::Path> = args.experiment.iter().map(PathBuf::as_path).collect();
    fuzzymap_output::check_distinct(&[&args.out], &inputs)?;
    let config = CalibrationConfig {
        seed: args.seed,
        max_iters: args.max_iters,
        ..CalibrationConfig::default()
    };
    config.validate()?;
    let mut out_dir = OutputDir::claim(&args.out, "calibrate")?;
    let progress = bar();
    let cal = calibrate::calibrate(&exp, &config, &progress, &progress)?;
    progress.0.finish_and_clear();

    let toml_text = calibrate::calibrated_experiment(&text, &source, &config, &cal.fit.parameters)?;
    // What we write must load: the same validation `reproduce --experiment` does.
    experiment::parse(&toml_text, "experiment.toml (written)", base)
        .context("the calibrated experiment does not load")?;
    let json = serde_json::to_string_pretty(&cal)? + "\n";
    out_dir.write("calibration.json", json.as_bytes())?;
    out_dir.write("calibration.md", calibrate::markdown(&cal).as_bytes())?;
    out_dir.write("experiment.toml", toml_text.as_bytes())?;
    out_dir.commit()?;

    for c in &cal.calibrated {
        outln!(
            "{}: RMS {:.3} mm ({:+.1} % of the paper's {:.2}), variance {:.3e} m² ({:+.1} % of {:.3e})",
            c.controller,
            c.rms_error_m * 1e3,
            100.0 * c.rms_residual,
            c.paper_rms_error_m * 1e3,
            c.variance_m2,
            100.0 * c.variance_residual,
            c.paper_variance_m2
        );
    }
    let p = &cal.fit.parameters;
    outln!(
        "calibrated: F_c = {:.4} / {:.4} N m, F_s/F_c = {:.4}, viscous scale {:.4} (Σ(r/tol)² {:.4e} on \
         PD, PD+MBT; condition number {:.3e})",
        p.coulomb_nm[0],
        p.coulomb_nm[1],
        p.static_ratio,
        p.viscous_scale,
        cal.fit.cost,
        cal.sensitivity.fitted_condition_number
    );
    errln!(
        "wrote {0}/calibration.json, {0}/calibration.md and {0}/experiment.toml",
        args.out.display()
    );
    Ok(ExitCode::SUCCESS)
}
