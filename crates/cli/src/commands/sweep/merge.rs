//! `fuzzymap sweep merge DIR... --out DIR`: the shards of one sweep (`--shard K/N`, all N)
//! combined into exactly the files one unsharded sweep writes.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{bail, Context, Result};
use fuzzymap_experiment::ControllerId;
use serde_json::Value;

use super::table::{self, Row};
use super::Outputs;

/// Arguments of `fuzzymap sweep merge`.
#[derive(Debug, clap::Args)]
pub(crate) struct Args {
    /// The shards' output directories.
    #[arg(required = true)]
    dirs: Vec<PathBuf>,
    /// Output directory.
    #[arg(long)]
    out: PathBuf,
}

/// One shard: its arguments without `shard`, its (K, N), its rows.
struct Shard {
    arguments: Value,
    part: (usize, usize),
    rows: Vec<Row>,
}

fn strings(v: &Value, key: &str) -> Result<Vec<String>> {
    v.get(key)
        .and_then(Value::as_array)
        .map(|a| {
            a.iter()
                .filter_map(|s| s.as_str().map(str::to_owned))
                .collect()
        })
        .with_context(|| format!("sweep.json: no `arguments.{key}`"))
}

/// The keys of `--vary KEY=DIST` texts.
fn keys_of(arguments: &Value) -> Result<Vec<String>> {
    Ok(strings(arguments, "vary")?
        .iter()
        .map(|v| v.split_once('=').map_or(v.as_str(), |p| p.0).to_owned())
        .collect())
}

fn read_shard(dir: &Path, metrics: &[String]) -> Result<Shard> {
    let json = std::fs::read_to_string(dir.join("sweep.json"))
        .with_context(|| format!("reading {}/sweep.json", dir.display()))?;
    let v: Value = serde_json::from_str(&json)
        .with_context(|| format!("parsing {}/sweep.json", dir.display()))?;
    let mut arguments = v.get("arguments").cloned().unwrap_or(Value::Null);
    let part = arguments
        .as_object_mut()
        .and_then(|o| o.remove("shard"))
        .and_then(|s| s.as_str().map(super::parse_shard))
        .transpose()?
        .with_context(|| {
            format!(
                "{}: not a shard (its sweep.json has no `shard`)",
                dir.display()
            )
        })?;
    let keys = keys_of(&arguments)?;
    let csv = std::fs::read(dir.join("sweep.csv"))
        .with_context(|| format!("reading {}/sweep.csv", dir.display()))?;
    let rows = table::read_csv(&csv, &keys, metrics)
        .with_context(|| format!("{}/sweep.csv", dir.display()))?;
    Ok(Shard {
        arguments,
        part,
        rows,
    })
}

/// Checks that the shards are one sweep, all of it, each part once; returns the rows in the
/// order one sweep writes them.
fn combine(shards: Vec<Shard>, dirs: &[PathBuf], controllers: &[String]) -> Result<Vec<Row>> {
    let Some(first) = shards.first() else {
        bail!("no shard given");
    };
    let (n, first_args) = (first.part.1, first.arguments.clone());
    let nominal: Vec<Row> = first
        .rows
        .iter()
        .filter(|r| r.run.is_none())
        .cloned()
        .collect();
    let mut parts = BTreeSet::new();
    for (s, d) in shards.iter().zip(dirs) {
        if s.arguments != first_args {
            bail!(
                "{} is a shard of another sweep than {} (arguments differ)",
                d.display(),
                dirs[0].display()
            );
        }
        if s.part.1 != n || !parts.insert(s.part.0) {
            bail!(
                "{}: shard {}/{} given twice or of another split",
                d.display(),
                s.part.0,
                s.part.1
            );
        }
    }
    if parts.len() != n {
        let missing: Vec<String> = (0..n)
            .filter(|k| !parts.contains(k))
            .map(|k| format!("{k}/{n}"))
            .collect();
        bail!("shards missing: {}", missing.join(", "));
    }
    let mut runs: Vec<Row> = Vec::new();
    for (s, d) in shards.into_iter().zip(dirs) {
        let (nom, rest): (Vec<Row>, Vec<Row>) = s.rows.into_iter().partition(|r| r.run.is_none());
        if nom != nominal {
            bail!(
                "{}: its nominal rows differ from {}'s",
                d.display(),
                dirs[0].display()
            );
        }
        runs.extend(rest);
    }
    let order = |r: &Row| controllers.iter().position(|c| *c == r.controller);
    runs.sort_by_key(|r| (r.run, order(r)));
    let total = first_args.get("runs").and_then(Value::as_u64).unwrap_or(0) as usize;
    let expected = total * controllers.len();
    let complete = runs.len() == expected
        && runs.iter().enumerate().all(|(i, r)| {
            r.run == Some(i / controllers.len()) && order(r) == Some(i % controllers.len())
        });
    if !complete {
        bail!(
            "the shards hold {} rows, not one per run and controller ({expected})",
            runs.len()
        );
    }
    Ok(nominal.into_iter().chain(runs).collect())
}

/// Runs `fuzzymap sweep merge`.
pub(crate) fn run(args: Args) -> Result<ExitCode> {
    let metrics = table::metric_names()?;
    let shards = args
        .dirs
        .iter()
        .map(|d| read_shard(d, &metrics))
        .collect::<Result<Vec<_>>>()?;
    let arguments = shards[0].arguments.clone();
    let keys = keys_of(&arguments)?;
    let controller_keys = strings(&arguments, "controllers")?;
    let controllers = controller_keys
        .iter()
        .map(|k| {
            k.parse::<ControllerId>()
                .map_err(|_| anyhow::anyhow!("unknown controller `{k}` in sweep.json"))
        })
        .collect::<Result<Vec<_>>>()?;
    let rows = combine(shards, &args.dirs, &controller_keys)?;
    let outputs = Outputs {
        arguments,
        controllers,
        keys,
        rows,
    };
    let inputs: Vec<&Path> = args.dirs.iter().map(PathBuf::as_path).collect();
    outputs.write(&args.out, &inputs)?;
    Ok(ExitCode::SUCCESS)
}
