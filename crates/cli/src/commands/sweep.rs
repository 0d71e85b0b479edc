//! `fuzzymap sweep`: Monte-Carlo robustness sweeps (issue 12). Each run applies one sample of
//! every `--vary KEY=DIST` to the experiment, validates it as usual and simulates every
//! controller on it; `DIR/sweep.csv`, `DIR/sweep.json` and `DIR/sweep.html` are committed
//! together. `--shard K/N` runs the runs r with r mod N = K; `fuzzymap sweep merge` combines
//! the shards into exactly what one unsharded sweep writes.

mod merge;
mod runs;
mod table;

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{bail, Context, Result};
use fuzzymap_experiment::{self as experiment, ControllerId, Vary};
use fuzzymap_output::OutputDir;
use fuzzymap_report::SweepData;
use serde_json::{json, Value};

use crate::stdio::outln;
pub(crate) use runs::Setup;
use table::Row;

/// Arguments of `fuzzymap sweep`.
#[derive(Debug, clap::Args)]
#[command(args_conflicts_with_subcommands = true)]
pub(crate) struct Args {
    #[command(subcommand)]
    command: Option<Command>,
    #[command(flatten)]
    run: RunArgs,
}

#[derive(Debug, clap::Subcommand)]
enum Command {
    /// Combine the output directories of `--shard K/N` sweeps (all N of them) into what one
    /// unsharded sweep writes.
    Merge(merge::Args),
}

/// Arguments of a sweep.
#[derive(Debug, clap::Args)]
struct RunArgs {
    /// A varied key: KEY=normal:MEAN:STD | uniform:LO:HI | loguniform:LO:HI | choice:A|B|C |
    /// seq[:START] (the run index, e.g. plant.noise_seed=seq). A scalar sample of an array key
    /// (plant.coulomb_nm) goes to every element; KEY[i] varies one element. Repeatable.
    #[arg(long = "vary", value_name = "KEY=DIST")]
    vary: Vec<String>,
    /// Vary the perturbations of the experiment's `[robustness]` table (the sweep `reproduce`
    /// runs for its report, centred the same way), before any `--vary`.
    #[arg(long)]
    robustness: bool,
    /// Number of runs.
    #[arg(long, default_value_t = 100)]
    runs: usize,
    /// Seed: run r's samples depend on (seed, r) only.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Controllers, comma separated (pd, mbt, fmt_lowcost, fmt_accurate, fmt_structured, full).
    #[arg(long, value_delimiter = ',', default_value = "pd,mbt,fmt_lowcost")]
    controllers: Vec<String>,
    /// Experiment file (TOML); default: the paper's experiment embedded in the binary.
    #[arg(long)]
    experiment: Option<PathBuf>,
    /// Run only the runs r with r mod N = K (0 ≤ K < N), for a job array; merge the shards'
    /// directories with `fuzzymap sweep merge`.
    #[arg(long, value_name = "K/N")]
    shard: Option<String>,
    /// Output directory.
    #[arg(long)]
    out: Option<PathBuf>,
}

/// `K/N` with 0 ≤ K < N.
fn parse_shard(s: &str) -> Result<(usize, usize)> {
    let parse = || -> Option<(usize, usize)> {
        let (k, n) = s.split_once('/')?;
        Some((k.trim().parse().ok()?, n.trim().parse().ok()?))
    };
    match parse() {
        Some((k, n)) if n > 0 && k < n => Ok((k, n)),
        _ => bail!("--shard {s}: expected K/N with 0 ≤ K < N (e.g. --shard 0/4 … 3/4)"),
    }
}

fn controller_ids(keys: &[String]) -> Result<Vec<ControllerId>> {
    let known: Vec<&str> = experiment::CONTROLLERS
        .iter()
        .filter(|c| c.simulated)
        .map(|c| c.key)
        .collect();
    let mut ids: Vec<ControllerId> = Vec::new();
    for k in keys {
        match k.parse::<ControllerId>() {
            Ok(id) if known.contains(&id.key()) && !ids.contains(&id) => ids.push(id),
            Ok(_) if known.contains(&k.as_str()) => bail!("--controllers: `{k}` given twice"),
            _ => bail!(
                "--controllers: unknown `{k}`; expected some of {}",
                known.join(", ")
            ),
        }
    }
    if ids.is_empty() {
        bail!("--controllers: none given");
    }
    Ok(ids)
}

/// What a sweep (or a merge) writes.
#[derive(Debug)]
pub(crate) struct Outputs {
    arguments: Value,
    controllers: Vec<ControllerId>,
    keys: Vec<String>,
    rows: Vec<Row>,
}

/// A sweep's files, rendered: `sweep.csv`, `sweep.json` and the data of `sweep.html`.
#[derive(Debug)]
pub(crate) struct Rendered {
    /// `sweep.csv`.
    pub(crate) csv: Vec<u8>,
    /// `sweep.json`.
    pub(crate) json: String,
    /// What `sweep.html` and the report's robustness section show.
    pub(crate) data: SweepData,
}

impl Outputs {
    /// Renders sweep.csv, sweep.json and the page's data.
    pub(crate) fn render(&self) -> Result<Rendered> {
        let metrics = table::metric_names()?;
        let csv = table::write_csv(&self.rows, &self.keys, &metrics)?;
        let keys: Vec<String> = self.controllers.iter().map(|c| c.key().into()).collect();
        let json = table::summary_json(&self.arguments, &keys, &self.rows, &metrics)?;
        let labels: Vec<(String, String)> = self
            .controllers
            .iter()
            .map(|c| (c.key().into(), c.info().label.into()))
            .collect();
        let args: Vec<(String, String)> = self
            .arguments
            .as_object()
            .map(|o| o.iter().map(|(k, v)| (k.clone(), v.to_string())).collect())
            .unwrap_or_default();
        let data = table::html_data(
            "fuzzymap sweep: robustness of the controllers".into(),
            args,
            &labels,
            &self.keys,
            &self.rows,
            &metrics,
        );
        Ok(Rendered { csv, json, data })
    }

    /// Writes sweep.csv, sweep.json and sweep.html into `out`, committed together.
    fn write(&self, out: &Path, inputs: &[&Path]) -> Result<()> {
        fuzzymap_output::check_distinct(&[out], inputs)?;
        let r = self.render()?;
        let html = fuzzymap_report::sweep_html(&r.data)?;
        let mut dir = OutputDir::claim(out, "sweep")?;
        dir.write("sweep.csv", &r.csv)?;
        dir.write("sweep.json", r.json.as_bytes())?;
        dir.write("sweep.html", html.as_bytes())?;
        dir.commit()?;
        for f in fuzzymap_report::sweep_findings(&r.data) {
            outln!("{f}");
        }
        outln!(
            "wrote {0}/sweep.csv, {0}/sweep.json and {0}/sweep.html",
            out.display()
        );
        Ok(())
    }
}

/// Sweeps `setup` (its maps trained) over `vary`: the nominal rows, then runs `0..runs` (those
/// of `shard` only, if given), with the arguments sweep.json records.
pub(crate) fn sweep(
    setup: &Setup<'_>,
    vary: &[Vary],
    runs: usize,
    seed: u64,
    shard: Option<(usize, usize)>,
) -> Outputs {
    let chosen: Vec<usize> = (0..runs)
        .filter(|r| shard.map_or(true, |(k, n)| r % n == k))
        .collect();
    let mut rows = setup.nominal();
    let shared = setup.shared_references();
    rows.extend(setup.sweep(vary, seed, &chosen, shared.as_ref()));
    let mut arguments = json!({
        "experiment": setup.source,
        "runs": runs,
        "seed": seed,
        "controllers": setup.controllers.iter().map(|c| c.key()).collect::<Vec<_>>(),
        "vary": vary.iter().map(|v| v.text.clone()).collect::<Vec<_>>(),
    });
    let follow: Vec<String> = vary.iter().flat_map(Vary::follower_texts).collect();
    if let Some(o) = arguments.as_object_mut() {
        if !follow.is_empty() {
            o.insert("follow".into(), follow.into());
        }
        if let Some((k, n)) = shard {
            o.insert("shard".into(), format!("{k}/{n}").into());
        }
    }
    Outputs {
        arguments,
        controllers: setup.controllers.clone(),
        keys: vary.iter().map(|v| v.key.clone()).collect(),
        rows,
    }
}

/// Runs `fuzzymap sweep` (or `fuzzymap sweep merge`).
pub(crate) fn run(args: Args) -> Result<ExitCode> {
    if let Some(Command::Merge(m)) = args.command {
        return merge::run(m);
    }
    let a = args.run;
    let out = a.out.as_deref().context("--out DIR is required")?;
    let mut vary = a
        .vary
        .iter()
        .map(|v| Vary::parse(v))
        .collect::<Result<Vec<_>, _>>()?;
    let controllers = controller_ids(&a.controllers)?;
    let shard = a.shard.as_deref().map(parse_shard).transpose()?;
    let (text, source) = match &a.experiment {
        Some(p) => (
            std::fs::read_to_string(p).with_context(|| format!("reading {}", p.display()))?,
            p.display().to_string(),
        ),
        None => (
            experiment::PAPER_TOML.into(),
            experiment::PAPER_SOURCE.into(),
        ),
    };
    let base = a.experiment.as_deref().and_then(Path::parent);
    // The unvaried experiment must load: a typo is an error, not N failed rows.
    let exp = experiment::parse(&text, &source, base)?;
    if a.robustness {
        let Some(r) = &exp.robustness else {
            bail!("--robustness: {source} has no [robustness] table");
        };
        vary.splice(0..0, r.vary.iter().cloned());
    }
    runs::check_map_keys(&vary, &controllers)?;
    // Each key must be one the experiment knows: checked on run 0's sample.
    experiment::apply_overrides(&text, &experiment::sweep_overrides(&vary, a.seed, 0))
        .with_context(|| format!("{source}: --vary"))?;
    let mut setup = Setup {
        text,
        source,
        base,
        controllers,
        maps: Default::default(),
    };
    setup.train()?;
    let outputs = sweep(&setup, &vary, a.runs, a.seed, shard);
    let inputs: Vec<&Path> = a.experiment.iter().map(PathBuf::as_path).collect();
    outputs.write(out, &inputs)?;
    Ok(ExitCode::SUCCESS)
}
