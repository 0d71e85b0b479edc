//! `fuzzymap reproduce`: the paper's section 6 in one command — train the maps, check the
//! section-4 preconditions, simulate every controller, write the logs, summary.json and the
//! report, all atomically.

mod context;
mod maps;
mod nd;
mod nd_fmt;
mod output;
mod progress;
mod robustness;
mod runs;

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context, Result};
use fuzzymap_arm::Arm;
use fuzzymap_experiment::bench::embedded::EmbeddedFile;
use fuzzymap_experiment::bench::{self, LoadOptions, LoadTable};
use fuzzymap_experiment::{self as experiment, ControllerId};
use fuzzymap_mapping::{train_all, Domain, MapSet, MappingReport, TrainedMaps};
use fuzzymap_report::{render, ReportData, TrajectoryFigure};

use self::progress::Progress;
use self::runs::Run;
use crate::stdio::errln;

/// Arguments of `fuzzymap reproduce`.
#[derive(Debug, clap::Args)]
pub(crate) struct Args {
    /// Output directory: created if absent; an existing one must be empty or hold the outputs
    /// of an earlier `reproduce` (its files are replaced only when everything succeeded;
    /// files fuzzymap did not write are kept).
    #[arg(long, default_value = "out")]
    out: PathBuf,
    /// Experiment file (TOML); default: the paper's experiment embedded in the binary.
    #[arg(long)]
    experiment: Option<PathBuf>,
    /// `embedded.json` of `cargo run -p xtask -- embedded --out DIR`: the report's load
    /// section shows the controllers measured on Cortex-M4F and Cortex-M0 (QEMU) and the
    /// verdict from those numbers, instead of the assumed-cycle estimates.
    #[arg(long, value_name = "FILE")]
    embedded: Option<PathBuf>,
}

/// Instants at which Fig. 5 draws the arm (s); those past the run's end are dropped.
const POSE_TIMES: [f64; 4] = [0.0, 3.5, 7.0, 12.0];
/// Sampling of the desired path for Fig. 5 and the trajectory margins (s).
const PATH_STEP_S: f64 = 0.01;

/// Simulates every controller on `sim` (the experiment's, or its ideal plant's), each in its
/// own thread (the runs are independent and deterministic), in report order.
///
/// # Errors
/// The first controller that cannot be built or whose run fails.
fn simulate_all(
    exp: &experiment::Experiment,
    sim: &fuzzymap_sim::Simulator,
    maps: &MapSet,
) -> Result<Vec<Run>> {
    let controllers = ControllerId::simulated()
        .map(|k| Ok((k, experiment::controller(exp, k, maps)?)))
        .collect::<Result<Vec<_>>>()?;
    let trajectory: &(dyn fuzzymap_sim::Trajectory + Sync) = &*exp.trajectory;
    std::thread::scope(|scope| {
        let handles: Vec<_> = controllers
            .into_iter()
            .map(|(k, mut c)| scope.spawn(move || runs::simulate(sim, trajectory, k, &mut *c)))
            .collect();
        handles
            .into_iter()
            .map(|h| {
                h.join()
                    .map_err(|_| anyhow::anyhow!("a simulation thread panicked"))?
            })
            .collect()
    })
}

/// The report's view of the computational load ([`fuzzymap_report::LoadTable`]); with
/// `estimates`, the remarks give the assumed-cycle estimate (labelled as one).
fn load_report(t: &LoadTable, estimates: bool) -> fuzzymap_report::LoadTable {
    fuzzymap_report::LoadTable {
        method: t.method.clone(),
        rows: t
            .rows
            .iter()
            .map(|r| fuzzymap_report::LoadRow {
                controller: r.kind.info().load_label.to_string(),
                ns_per_step: r.ns_f64,
                flops: Some(r.counts.flops()),
                remark: t.remark(r, estimates),
            })
            .collect(),
    }
}

/// Everything `reproduce` computed, for [`report_data`].
struct Results<'a> {
    setup: &'a experiment::Experiment,
    arm: &'a Arm<f64>,
    domain: &'a Domain,
    trained: &'a TrainedMaps,
    mapping: &'a MappingReport,
    runs: &'a [Run],
    /// The same runs on the ideal plant, when the experiment's plant is not the ideal one.
    ideal_runs: Option<&'a [Run]>,
    path: &'a [[f64; 2]],
    load: Option<fuzzymap_report::LoadTable>,
    embedded_load: Option<fuzzymap_report::EmbeddedLoad>,
    notes: Vec<String>,
    robustness: Option<fuzzymap_report::RobustnessData>,
}

/// The report's data: filled here, in one place, from the experiment and the results.
fn report_data(r: Results<'_>) -> Result<ReportData> {
    let (exact_surfaces, mapped_surfaces) = maps::surfaces(r.arm, r.domain, &r.trained.maps)?;
    let poses = r.runs.first().map_or_else(Vec::new, |run| {
        let end = run.output.t_end;
        let times: Vec<f64> = POSE_TIMES.iter().copied().filter(|&t| t <= end).collect();
        runs::poses(r.arm, &run.recording, &times)
    });
    let d = &r.setup.mapping.domain;
    let mut map_tables = maps::map_tables(&r.trained.maps, r.mapping);
    context::annotate_maps(&mut map_tables);
    Ok(ReportData {
        title: "fuzzymap — the paper's experiment (§6), reproduced in simulation".into(),
        context: context::context(r.setup, &r.trained.maps, r.setup.duration_s),
        experiment_settings: core::iter::once((
            "experiment file".to_owned(),
            r.setup.source.clone(),
        ))
        .chain(r.setup.settings.iter().cloned())
        .collect(),
        controllers: r
            .runs
            .iter()
            .map(|run| runs::controller_run(run, r.ideal_runs))
            .collect(),
        maps: map_tables,
        stability: maps::stability_rows(r.mapping),
        exact_surfaces,
        mapped_surfaces,
        trajectory: TrajectoryFigure {
            desired: r.path.iter().map(|p| (p[0], p[1])).collect(),
            domain_angle_deg: (d.angle_min_deg, d.angle_max_deg),
            domain_radius_m: (d.radius_min_m, d.radius_max_m),
            poses,
        },
        load: r.load,
        embedded_load: r.embedded_load,
        notes: r.notes,
        robustness: r.robustness,
    })
}

/// The load of every controller step (quick), or a note saying why it could not be measured.
fn measure_load(
    setup: &experiment::Experiment,
    maps: &MapSet,
    estimates: bool,
    notes: &mut Vec<String>,
) -> Option<fuzzymap_report::LoadTable> {
    match bench::measure(setup, maps, &LoadOptions::quick()) {
        Ok(t) => Some(load_report(&t, estimates)),
        Err(e) => {
            notes.push(format!(
                "The computational load could not be measured: {e}."
            ));
            None
        }
    }
}

/// Runs `fuzzymap reproduce`.
pub(crate) fn run(args: Args) -> Result<ExitCode> {
    if let Some(path) = args.experiment.as_deref() {
        let text =
            std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
        if experiment::chain::is_chain_experiment(&text) {
            if args.embedded.is_some() {
                anyhow::bail!(
                    "--embedded: the measured Cortex-M load is for the paper's SCARA; an \
                     experiment for a URDF arm ({}) takes no embedded.json",
                    path.display()
                );
            }
            nd::run(path, &args.out, true)?;
            return Ok(ExitCode::SUCCESS);
        }
    }
    let setup = experiment::load(args.experiment.as_deref())?;
    let paths = Paths {
        out: &args.out,
        experiment: args.experiment.as_deref(),
        embedded: args.embedded.as_deref(),
    };
    reproduce(&setup, &paths, true)?;
    Ok(ExitCode::SUCCESS)
}

/// The files of a [`reproduce`] run.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Paths<'a> {
    /// The output directory (`--out`).
    pub(crate) out: &'a Path,
    /// The experiment file `setup` was read from, if any (`--experiment`).
    pub(crate) experiment: Option<&'a Path>,
    /// `embedded.json` (`--embedded`).
    pub(crate) embedded: Option<&'a Path>,
}

/// Reproduces section 6 with `setup` into `paths.out`; returns `summary.json`. With
/// `print_tables`, prints the result tables on stdout as `fuzzymap reproduce` does.
///
/// # Errors
/// An unreadable `embedded.json`, an output directory that cannot be claimed or written, a
/// failed training, simulation or report.
pub(crate) fn reproduce(
    setup: &experiment::Experiment,
    paths: &Paths<'_>,
    print_tables: bool,
) -> Result<serde_json::Value> {
    // Read before anything is computed: a bad file fails at once.
    let embedded_load = paths
        .embedded
        .map(EmbeddedFile::read)
        .transpose()?
        .map(|e| crate::embedded::to_report(&e));
    let inputs: Vec<&Path> = paths.experiment.into_iter().chain(paths.embedded).collect();
    fuzzymap_output::check_distinct(&[paths.out], &inputs)?;
    let out_dir = fuzzymap_output::OutputDir::claim(paths.out, "reproduce")?;
    let ideal_sim = if setup.plant_is_ideal()? {
        None
    } else {
        Some(setup.ideal_simulator()?)
    };
    let steps = 5 + u64::from(ideal_sim.is_some()) + u64::from(setup.robustness.is_some());
    let progress = Progress::new(steps);
    let arm = Arm::new(setup.arm)?;

    progress.step("training the fuzzy maps");
    let trained = train_all(&arm, &setup.mapping, &progress).context("training the maps")?;
    progress.done();

    progress.step("mapping errors and stability margins");
    let domain = Domain::new(&setup.mapping.domain);
    let path = setup.path(PATH_STEP_S);
    let mapping = MappingReport::compute(&arm, &domain, &trained.maps, Some(&path))
        .context("computing the mapping errors and margins")?;
    progress.done();

    let keys: Vec<&str> = ControllerId::simulated().map(ControllerId::key).collect();
    progress.step(&format!("simulating {}", keys.join(", ")));
    let done = simulate_all(setup, &setup.sim, &trained.maps)?;
    progress.done();
    let ideal_runs = match &ideal_sim {
        Some(sim) => {
            progress.step(&format!(
                "simulating {} on the ideal plant",
                keys.join(", ")
            ));
            let r = simulate_all(setup, sim, &trained.maps).context("the ideal plant")?;
            progress.done();
            Some(r)
        }
        None => None,
    };

    let robust = match &setup.robustness {
        Some(r) => {
            progress.step(&format!("robustness: {} runs of [robustness]", r.runs));
            let done = robustness::run(setup, &trained.maps)?;
            progress.done();
            done
        }
        None => None,
    };

    progress.step("counting and timing one step of every controller");
    let mut notes = Vec::new();
    let load = measure_load(setup, &trained.maps, embedded_load.is_none(), &mut notes);
    progress.done();

    progress.step("drawing the report");
    let data = report_data(Results {
        setup,
        arm: &arm,
        domain: &domain,
        trained: &trained,
        mapping: &mapping,
        runs: &done,
        ideal_runs: ideal_runs.as_deref(),
        path: &path,
        load,
        embedded_load,
        notes,
        robustness: robust.as_ref().map(|r| r.data.clone()),
    })?;
    let report = render(&data)?;
    let out = output::Outputs {
        setup,
        maps: &trained.maps,
        mapping: &mapping,
        runs: &done,
        ideal_runs: ideal_runs.as_deref(),
        report: &report,
        robustness: robust.as_ref().map(|r| &r.files),
    };
    output::write_dir(out_dir, &out)?;
    progress.done();
    progress.finish();

    if print_tables {
        output::print(&out, paths.out)?;
    }
    if !mapping.holds() {
        errln!("warning: a section-4 stability precondition fails (see the stability table)");
    }
    Ok(output::summary(&out))
}
