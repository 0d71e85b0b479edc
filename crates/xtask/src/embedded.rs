//! The `embedded` task: generate, build, run, trace, compare, write.

use std::collections::BTreeMap;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use anyhow::{bail, Context, Result};

use crate::law::Law;
use crate::markdown;
use crate::measure::{run_jobs, samples_symbol, verdict_ok, Job};
use crate::schema::{ControllerReport, EmbeddedReport, Method, TargetReport};
use crate::states::StateSet;
use crate::target::{Target, TARGETS};

/// Options of `xtask embedded`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Output directory: embedded.json, embedded.md, the ELFs, the generated states.
    #[arg(long)]
    pub out: PathBuf,
    /// States every firmware runs and the host compares bit for bit.
    #[arg(long, default_value_t = 250)]
    pub states: usize,
    /// Of those, how many the instruction trace measures (the first ones; the firmware's
    /// order spreads them over the trajectory).
    #[arg(long, default_value_t = 25)]
    pub traced: usize,
    /// Load the maps from this directory (a `fuzzymap train`/`reproduce` maps directory)
    /// instead of training them.
    #[arg(long)]
    pub maps: Option<PathBuf>,
    /// Rewrite the section `--section` of this Markdown file (between `<!-- section: NAME -->`
    /// and `<!-- end: NAME -->`) with the run's tables.
    #[arg(long, requires = "section")]
    pub readme: Option<PathBuf>,
    /// The section of `--readme` to rewrite.
    #[arg(long, requires = "readme")]
    pub section: Option<String>,
    /// Parallel QEMU runs.
    #[arg(long, default_value_t = 2)]
    pub jobs: usize,
    /// States every n-joint firmware runs (planar3, ur5-position, so100-position, ur5-pose).
    #[arg(long, default_value_t = 100)]
    pub nd_states: usize,
    /// Of those, how many the instruction trace measures.
    #[arg(long, default_value_t = 10)]
    pub nd_traced: usize,
}

/// The firmware's cargo profile, as reported.
const PROFILE: &str =
    "release: opt-level = 3, lto = \"fat\", codegen-units = 1, panic = \"abort\" (embedded/Cargo.toml)";
pub(crate) fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

pub(crate) fn progress(start: Instant, what: &str) {
    eprintln!("[{:6.1} s] {what}", start.elapsed().as_secs_f64());
}

/// Runs the task; `Ok(false)` when a torque differs from the host or heap is in use.
pub fn run(args: &Args) -> Result<bool> {
    let start = Instant::now();
    anyhow::ensure!(
        args.traced >= 1 && args.traced <= args.states,
        "--traced {} must be in 1..=--states {}",
        args.traced,
        args.states
    );
    anyhow::ensure!(
        args.nd_traced >= 1 && args.nd_traced <= args.nd_states,
        "--nd-traced {} must be in 1..=--nd-states {}",
        args.nd_traced,
        args.nd_states
    );
    let root = repo_root();
    crate::lockfile::check_same(
        &root.join("Cargo.lock"),
        &root.join("embedded/Cargo.lock"),
        "libm",
    )?;
    fs::create_dir_all(&args.out).with_context(|| format!("creating {}", args.out.display()))?;
    let out = fs::canonicalize(&args.out)?;
    let gen = out.join("gen");
    fs::create_dir_all(&gen)?;
    progress(start, "simulating PD+MBT on Eq. 19 to sample the states");
    let stride = (args.states / args.traced).max(1);
    let set = StateSet::along_eq19(args.states, stride)?;
    fs::write(gen.join("states.rs"), set.to_rust())?;
    progress(
        start,
        &match &args.maps {
            Some(d) => format!("loading the fuzzy maps from {}", d.display()),
            None => "training the fuzzy maps (the paper's setups)".to_string(),
        },
    );
    let maps_dir = out.join("maps");
    let maps = crate::maps::train_or_load(args.maps.as_deref(), &maps_dir)?;
    fs::write(
        gen.join("maps.rs"),
        crate::maps::to_rust(&maps, &maps_dir.display().to_string())?,
    )?;
    let host_maps = crate::maps::HostMaps::new(&maps)?;
    progress(start, "maps ready and baked (gen/maps.rs)");
    let host: BTreeMap<Law, Vec<Vec<f32>>> = Law::ALL
        .iter()
        .map(|&law| {
            let t = set.host_torques(law, &host_maps)?;
            Ok((law, t.iter().map(|v| v.to_vec()).collect()))
        })
        .collect::<Result<_>>()?;
    let nd_stride = (args.nd_states / args.nd_traced).max(1);
    let nd_sets = crate::nd::EXPERIMENTS
        .iter()
        .map(|&e| {
            progress(
                start,
                &format!(
                    "{}: PD+MBT closed loop for the states, PD+FMT's maps trained as reproduce does",
                    e.1
                ),
            );
            crate::nd::prepare(&root, e, args.nd_states, nd_stride, &gen)
        })
        .collect::<Result<Vec<_>>>()?;
    progress(start, "building the firmware for both targets (release)");
    build(&gen)?;
    let mut jobs: Vec<Job<'_>> = Vec::new();
    for &t in &TARGETS {
        for &law in &Law::ALL {
            jobs.push(Job {
                target: t,
                bin: law.name().to_string(),
                host: &host[&law],
                samples: "fuzzymap_firmware::states::SAMPLES".into(),
                traced: args.traced,
            });
        }
        for e in &nd_sets {
            for (law, torques) in &e.host {
                jobs.push(Job {
                    target: t,
                    bin: law.bin(e.key),
                    host: torques,
                    samples: samples_symbol(&law.bin(e.key)),
                    traced: args.nd_traced,
                });
            }
        }
    }
    let results = run_jobs(&jobs, &out, args.jobs, start)?;
    let mut report = EmbeddedReport {
        targets: BTreeMap::new(),
        method: Method {
            states: args.states,
            states_traced: args.traced,
            states_source: format!(
                "{} samples of the 20 s closed loop of PD+MBT (f64, ideal Table 1 plant, 1 kHz) on Eq. 19, \
                 evenly spaced in time, rounded to f32; run in stride-{stride} order so the traced ones \
                 span the trajectory",
                args.states
            ),
            profile: PROFILE.into(),
            cycle_model: "Cortex-M4/M0 TRM per-instruction timings, zero-wait-state memory; \
                          embedded/CYCLES.md"
                .into(),
            rustc: rustc_version(),
        },
        nd: BTreeMap::new(),
    };
    let mut ok = true;
    let mut checked = |t: &Target, bin: &str| -> Result<ControllerReport> {
        let r = results
            .get(&(t.key, bin.to_string()))
            .context("missing result")?
            .as_ref()
            .map_err(|e| anyhow::anyhow!("{bin} on {}: {e:#}", t.key))?;
        ok &= verdict_ok(r, bin, t.key);
        Ok(r.clone())
    };
    for e in &nd_sets {
        let mut targets = BTreeMap::new();
        let mut not_fitting: BTreeMap<String, BTreeMap<String, String>> = BTreeMap::new();
        for t in &TARGETS {
            let mut laws = BTreeMap::new();
            for (law, _) in &e.host {
                let bin = law.bin(e.key);
                let failed = match results.get(&(t.key, bin.clone())) {
                    Some(Err(err)) => crate::measure::not_fitting(&format!("{err:#}"), t.ram_bytes),
                    _ => None,
                };
                if let Some(why) = failed {
                    progress(start, &format!("{bin} does not fit {}: {why}", t.board));
                    not_fitting
                        .entry(t.key.to_string())
                        .or_default()
                        .insert(law.name().to_string(), why);
                    continue;
                }
                laws.insert(law.name().to_string(), checked(t, &bin)?);
            }
            targets.insert(t.key.to_string(), laws);
        }
        let mut r = e.report(args.nd_states, args.nd_traced, nd_stride, targets);
        r.not_fitting = not_fitting;
        report.nd.insert(e.key.to_string(), r);
    }
    for t in &TARGETS {
        let mut controllers = BTreeMap::new();
        for &law in &Law::ALL {
            controllers.insert(law.name().to_string(), checked(t, law.name())?);
        }
        report.targets.insert(
            t.key.to_string(),
            TargetReport {
                board: t.board.into(),
                triple: t.triple.into(),
                describe: t.describe.into(),
                controllers,
            },
        );
    }
    let json = serde_json::to_string_pretty(&report)?;
    write_atomic(&out.join("embedded.json"), &json)?;
    let md = markdown::render(&report);
    write_atomic(&out.join("embedded.md"), &md)?;
    write_atomic(
        &out.join("embedded-per-arm.md"),
        &crate::markdown_nd::per_arm(&report),
    )?;
    println!("{md}");
    if let (Some(readme), Some(section)) = (&args.readme, &args.section) {
        let text =
            fs::read_to_string(readme).with_context(|| format!("reading {}", readme.display()))?;
        let body = markdown::demote_headings(&md);
        let new = markdown::replace_section(&text, section, &body)
            .with_context(|| format!("{}", readme.display()))?;
        write_atomic(readme, &new)?;
        progress(
            start,
            &format!("rewrote section `{section}` of {}", readme.display()),
        );
    }
    progress(
        start,
        &format!(
            "wrote {} and embedded.md{}",
            out.join("embedded.json").display(),
            if ok { "" } else { " (FAILED: see above)" }
        ),
    );
    Ok(ok)
}

fn write_atomic(path: &Path, text: &str) -> Result<()> {
    let tmp = path.with_extension("tmp");
    fs::write(&tmp, text).with_context(|| format!("writing {}", tmp.display()))?;
    fs::rename(&tmp, path).with_context(|| format!("renaming to {}", path.display()))
}

fn rustc_version() -> String {
    Command::new("rustc")
        .arg("--version")
        .output()
        .ok()
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
        .unwrap_or_default()
}

/// One `cargo build` for both targets (the host-side build scripts and proc macros are built
/// once).
fn build(gen: &Path) -> Result<()> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut cmd = Command::new(cargo);
    cmd.current_dir(repo_root().join("embedded"))
        .args(["build", "--release", "--bins"])
        .env("FUZZYMAP_EMBEDDED_GEN", gen);
    for t in &TARGETS {
        cmd.args(["--target", t.triple]);
    }
    let status = cmd.status().context("running cargo build in embedded/")?;
    if !status.success() {
        let triples: Vec<_> = TARGETS.iter().map(|t| t.triple).collect();
        bail!(
            "building the firmware failed (are the targets installed? `rustup target add {}`)",
            triples.join(" ")
        );
    }
    Ok(())
}
