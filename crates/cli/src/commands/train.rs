//! `fuzzymap train`: trains the fuzzy maps of Jᵀ and B J⁻¹ (paper §5, Tables 3–5, and the
//! structured maps), writes them as MATLAB `.fis` files with `mapping.json`, prints the tables.

use std::io::IsTerminal as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

use crate::stdio::{errln, outln};
use anyhow::Context as _;
use fuzzymap_arm::{Arm, Vec2};
use fuzzymap_experiment::{map_reference, paper_map_error};
use fuzzymap_mapping::{train_all, Domain, MappingConfig, MappingReport, TrainingSummary};
use fuzzymap_output::OutputDir;
use indicatif::{ProgressBar, ProgressStyle};

/// Arguments of `fuzzymap train`.
#[derive(Debug, clap::Args)]
pub(crate) struct Args {
    /// Experiment file (TOML); its `[arm]` and `[mapping]` sections set the arm, the domain and
    /// the setups, its `[trajectory]` the positions along which margins are also checked.
    /// Default: the paper's experiment embedded in the binary.
    #[arg(long, value_name = "FILE")]
    experiment: Option<PathBuf>,
    /// Output directory: DIR/SETUP/ELEMENT.fis, DIR/mapping.json, DIR/mapping_details.json.
    /// Created if absent; an existing one must be empty or hold the outputs of an earlier
    /// `train` (files fuzzymap did not write are kept).
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    /// Print nothing but errors.
    #[arg(long)]
    quiet: bool,
}

/// What `train` and `stability` need of an experiment.
pub(crate) struct Experiment {
    /// The arm the maps are made for (`[arm]`, Table 1).
    pub(crate) arm: Arm<f64>,
    /// The `[mapping]` section.
    pub(crate) mapping: MappingConfig,
    /// The desired trajectory sampled every 10 ms (p_d, m): the positions along which the
    /// margins are also reported.
    pub(crate) positions: Vec<Vec2<f64>>,
}

/// Loads the experiment file, or the paper's embedded one when `None`.
pub(crate) fn load_experiment(path: Option<&Path>) -> anyhow::Result<Experiment> {
    Experiment::new(&fuzzymap_experiment::load(path)?)
}

impl Experiment {
    /// What `train` and `stability` need of `exp`.
    pub(crate) fn new(exp: &fuzzymap_experiment::Experiment) -> anyhow::Result<Self> {
        let arm = Arm::new(exp.arm)?;
        // Over the run (bounded by the experiment's budgets), not the trajectory's own length.
        let positions = exp.path(0.01);
        Ok(Experiment {
            arm,
            mapping: exp.mapping.clone(),
            positions,
        })
    }
}

/// Progress of the training on stderr (an indicatif bar when stderr is a terminal).
#[derive(Debug)]
struct Bar(Option<ProgressBar>);

impl fuzzymap_mapping::Progress for Bar {
    fn on_start(&self, maps: usize) {
        if let Some(b) = &self.0 {
            b.set_length(maps as u64);
        }
    }
    fn on_map_trained(&self, setup: &str, element: fuzzymap_mapping::ElementId) {
        if let Some(b) = &self.0 {
            b.set_message(format!("{setup}/{element}"));
            b.inc(1);
        }
    }
}

fn bar(quiet: bool) -> Bar {
    Bar((!quiet && std::io::stderr().is_terminal()).then(|| {
        let b = ProgressBar::new(0);
        if let Ok(style) =
            ProgressStyle::with_template("training maps [{bar:30}] {pos}/{len} {msg}")
        {
            b.set_style(style.progress_chars("=> "));
        }
        b
    }))
}

/// Writes `value` as pretty JSON to `rel` in the claimed output directory.
fn write_json(out: &mut OutputDir, rel: &str, value: &serde_json::Value) -> anyhow::Result<()> {
    let text = serde_json::to_string_pretty(value)? + "\n";
    out.write(rel, text.as_bytes())?;
    Ok(())
}

/// What [`train`] computed: the maps, `mapping.json` and `mapping_details.json`, the tables.
#[derive(Debug)]
pub(crate) struct Trained {
    /// The trained maps and one summary per map.
    pub(crate) trained: fuzzymap_mapping::TrainedMaps,
    /// `mapping.json`: errors and margins (returned by [`crate::train`]).
    pub(crate) mapping: serde_json::Value,
    /// `mapping_details.json`, with the training summaries under `training` (as `mapping`).
    pub(crate) details: serde_json::Value,
    /// Whether every section-4 precondition holds.
    pub(crate) holds: bool,
    /// The error, stability and checking tables, as `train` prints them.
    pub(crate) tables: String,
}

/// Trains the maps of `exp` and, with `out`, writes them there (DIR/SETUP/ELEMENT.fis,
/// DIR/mapping.json, DIR/mapping_details.json, committed together); `inputs` are the files
/// read (the output may not be one of them).
///
/// # Errors
/// An output directory that cannot be claimed or written, a training failure.
pub(crate) fn train(
    exp: &Experiment,
    inputs: &[&Path],
    out: Option<&Path>,
    progress: &dyn fuzzymap_mapping::Progress,
) -> anyhow::Result<Trained> {
    let out_dir = match out {
        Some(dir) => {
            fuzzymap_output::check_distinct(&[dir], inputs)?;
            Some(OutputDir::claim(dir, "train")?)
        }
        None => None,
    };
    let trained = train_all(&exp.arm, &exp.mapping, progress).context("training the maps")?;
    let domain = Domain::new(&exp.mapping.domain);
    let report = MappingReport::compute(&exp.arm, &domain, &trained.maps, Some(&exp.positions))?;
    let mut details = report.details_json();
    if let serde_json::Value::Object(o) = &mut details {
        o.insert("training".into(), training_json(&trained.summaries));
    }
    let mapping = report.to_json();
    if let Some(mut dir) = out_dir {
        for (rel, text) in trained.maps.fis_files() {
            dir.write(rel, text.as_bytes())?;
        }
        write_json(&mut dir, "mapping.json", &mapping)?;
        write_json(&mut dir, "mapping_details.json", &details)?;
        dir.commit()?;
    }
    let tables = format!(
        "{}\n{}\n{}",
        report.error_tables(&map_reference),
        report.stability_table(),
        checking_table(&trained.summaries)
    );
    Ok(Trained {
        holds: report.holds(),
        trained,
        mapping,
        details,
        tables,
    })
}

/// Runs `fuzzymap train`.
pub(crate) fn run(args: Args) -> anyhow::Result<ExitCode> {
    let exp = load_experiment(args.experiment.as_deref())?;
    let inputs: Vec<&Path> = args.experiment.as_deref().into_iter().collect();
    let progress = bar(args.quiet);
    let start = Instant::now();
    let result = train(&exp, &inputs, Some(&args.out), &progress)?;
    let seconds = start.elapsed().as_secs_f64();
    if let Some(b) = &progress.0 {
        b.finish_and_clear();
    }
    if !args.quiet {
        outln!("{}", result.tables);
        outln!(
            "trained {} maps in {seconds:.2} s; wrote {}",
            result.trained.summaries.len(),
            args.out.display()
        );
    }
    if !result.holds {
        errln!("warning: a stability precondition of section 4 fails (see the table)");
    }
    Ok(ExitCode::SUCCESS)
}

/// Per map: epochs, termination and the best training/checking RMSE of ANFIS.
fn training_json(summaries: &[TrainingSummary]) -> serde_json::Value {
    let mut top = serde_json::Map::new();
    for s in summaries {
        let entry = top
            .entry(s.setup.clone())
            .or_insert_with(|| serde_json::Value::Object(serde_json::Map::new()));
        if let serde_json::Value::Object(o) = entry {
            o.insert(
                s.element.name().to_owned(),
                serde_json::json!({
                    "epochs": s.epochs,
                    "termination": format!("{:?}", s.termination),
                    "pairs": s.pairs,
                    "best_trn_epoch": s.best_trn.0,
                    "best_trn_rmse": s.best_trn.1,
                    "best_chk_epoch": s.best_chk.map(|c| c.0),
                    "best_chk_rmse": s.best_chk.map(|c| c.1),
                }),
            );
        }
    }
    serde_json::Value::Object(top)
}

/// The checking RMSE of each map (what the ANFIS Editor shows as the testing error) beside
/// the paper's "calculated error".
fn checking_table(summaries: &[TrainingSummary]) -> String {
    let mut t = String::from(
        "ANFIS checking RMSE (offset grid; the ANFIS Editor's testing error) beside the paper\n",
    );
    for s in summaries {
        let Some((epoch, rmse)) = s.best_chk else {
            continue;
        };
        let paper =
            paper_map_error(&s.setup, s.element.name()).map_or("-".into(), |v| format!("{v:.3}"));
        t.push_str(&format!(
            "  {:<15} {:<5} {rmse:>11.4e} (epoch {epoch:>4})  paper {paper}\n",
            s.setup, s.element
        ));
    }
    t
}
