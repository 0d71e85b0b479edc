//! The `embedded` task: generate, build, run, trace, compare, write.

use std::collections::BTreeMap;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::Mutex;
use std::time::Instant;

use anyhow::{bail, Context, Result};

use crate::elf::Elf;
use crate::law::Law;
use crate::markdown;
use crate::run::{self, ulp_distance};
use crate::schema::{ControllerReport, EmbeddedReport, FunctionShare, Method, TargetReport};
use crate::states::StateSet;
use crate::target::{Target, TARGETS};
use crate::trace::{self, Category};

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
    /// States every n-joint firmware runs (planar3, ur5-position, so100-position).
    #[arg(long, default_value_t = 100)]
    pub nd_states: usize,
    /// Of those, how many the instruction trace measures.
    #[arg(long, default_value_t = 10)]
    pub nd_traced: usize,
}

/// One firmware to measure: its binary, the host's torques and the symbol of its states table.
struct Job<'a> {
    target: Target,
    bin: String,
    host: &'a [Vec<f32>],
    samples: String,
    traced: usize,
}

/// The firmware's cargo profile, as reported.
const PROFILE: &str =
    "release: opt-level = 3, lto = \"fat\", codegen-units = 1, panic = \"abort\" (embedded/Cargo.toml)";
/// How many functions `top_functions` lists.
const TOP: usize = 16;

fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn progress(start: Instant, what: &str) {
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
    let mut nd_sets = Vec::new();
    for e in crate::nd::EXPERIMENTS {
        progress(
            start,
            &format!(
                "{}: PD+MBT closed loop for the states, PD+FMT's maps trained as reproduce does",
                e.1
            ),
        );
        nd_sets.push(crate::nd::prepare(
            &root,
            e,
            args.nd_states,
            nd_stride,
            &gen,
        )?);
    }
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
    let results = Mutex::new(BTreeMap::new());
    let queue = Mutex::new(jobs.iter());
    std::thread::scope(|s| {
        for _ in 0..args.jobs.max(1) {
            s.spawn(|| {
                while let Some(job) = queue.lock().ok().and_then(|mut q| q.next()) {
                    let r = measure_one(job, &out, start);
                    if let Ok(mut m) = results.lock() {
                        m.insert((job.target.key, job.bin.clone()), r);
                    }
                }
            });
        }
    });
    let results = results
        .into_inner()
        .map_err(|_| anyhow::anyhow!("a worker panicked"))?;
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
        for t in &TARGETS {
            let mut laws = BTreeMap::new();
            for (law, _) in &e.host {
                laws.insert(law.name().to_string(), checked(t, &law.bin(e.key))?);
            }
            targets.insert(t.key.to_string(), laws);
        }
        report.nd.insert(
            e.key.to_string(),
            crate::schema::NdExperimentReport {
                experiment: e.file.to_string(),
                joints: crate::nd::N,
                gravity: e.gravity,
                maps: e.maps_described.clone(),
                states: args.nd_states,
                states_traced: args.nd_traced,
                states_source: format!(
                    "{} samples of the experiment's closed loop of PD+MBT (f64, {} g, the \
                     experiment's plant and rate), evenly spaced in time, rounded to f32; run \
                     in stride-{nd_stride} order",
                    args.nd_states,
                    if e.gravity { "exact" } else { "no" }
                ),
                targets,
            },
        );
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

/// The symbol of the states table of an n-joint firmware (`nd_experiment!(arm, …)` in its
/// binary).
fn samples_symbol(bin: &str) -> String {
    format!("{bin}::arm::SAMPLES")
}

/// False (and a message) when a firmware's torques differ from the host's or it links an
/// allocation routine.
fn verdict_ok(r: &ControllerReport, bin: &str, target: &str) -> bool {
    let mut ok = true;
    if r.max_ulp_vs_host != 0 {
        eprintln!(
            "MISMATCH: {bin} on {target}: torques differ from the host by up to {} ulp",
            r.max_ulp_vs_host
        );
        ok = false;
    }
    if r.heap_bytes != 0 || r.alloc_linked {
        eprintln!(
            "HEAP: {bin} on {target} links an allocation routine ({} heap bytes)",
            r.heap_bytes
        );
        ok = false;
    }
    ok
}

fn measure_one(job: &Job<'_>, out: &Path, start: Instant) -> Result<ControllerReport> {
    let (t, name, host, traced) = (&job.target, job.bin.as_str(), job.host, job.traced);
    let built = repo_root()
        .join("embedded/target")
        .join(t.triple)
        .join("release")
        .join(name);
    let rel = format!("elf/{}/{}.elf", t.key, name);
    let elf_path = out.join(&rel);
    fs::create_dir_all(elf_path.parent().context("elf dir")?)?;
    fs::copy(&built, &elf_path).with_context(|| format!("copying {}", built.display()))?;
    let elf = Elf::read(&elf_path)?;
    let plain = run::run(t, &elf_path)?;
    if plain.torques.len() != host.len() {
        bail!(
            "the firmware printed {} torques, the host has {}",
            plain.torques.len(),
            host.len()
        );
    }
    let max_ulp = plain
        .torques
        .iter()
        .zip(host)
        .flat_map(|(a, b)| {
            let width = if a.len() == b.len() { 0 } else { u64::MAX };
            a.iter()
                .zip(b)
                .map(|(x, y)| ulp_distance(*x, *y))
                .chain([width])
                .collect::<Vec<_>>()
        })
        .max()
        .unwrap_or(0);
    progress(
        start,
        &format!(
            "{} on {}: ran {} states, max {} ulp from the host; tracing {traced}",
            name,
            t.key,
            host.len(),
            max_ulp
        ),
    );
    let m = trace::measure(t, &elf_path, &elf, traced)?;
    let n = m.steps.len() as f64;
    let mean = |f: &dyn Fn(&trace::Step) -> u64| m.steps.iter().map(f).sum::<u64>() as f64 / n;
    let per_cat = |map: &BTreeMap<Category, u64>| {
        Category::ALL
            .iter()
            .map(|c| {
                (
                    c.key().to_string(),
                    map.get(c).copied().unwrap_or(0) as f64 / n,
                )
            })
            .collect()
    };
    let f64_routines = m
        .by_function
        .iter()
        .filter(|(name, _)| crate::schema::is_f64_routine(name))
        .map(|(name, &c)| FunctionShare {
            name: name.clone(),
            instructions_per_step: c as f64 / n,
        })
        .collect();
    let mut top: Vec<_> = m.by_function.iter().collect();
    top.sort_by(|a, b| b.1.cmp(a.1));
    if !m.unclassified.is_empty() {
        eprintln!(
            "note: {} on {}: mnemonics outside the timing table (1 cycle each): {:?}",
            name, t.key, m.unclassified
        );
    }
    let s = elf.sections;
    // An allocation routine in the ELF means something could allocate.
    let alloc_linked = [
        "__rust_alloc",
        "__rg_alloc",
        "__rust_realloc",
        "NoHeap as core::alloc",
    ]
    .iter()
    .any(|p| elf.has_symbol_containing(p));
    Ok(ControllerReport {
        instructions_per_step: m.steps.iter().map(|s| s.instructions).max().unwrap_or(0),
        instructions_per_step_mean: mean(&|s| s.instructions),
        cycles_per_step: m.steps.iter().map(|s| s.cycles).max().unwrap_or(0),
        cycles_per_step_mean: mean(&|s| s.cycles),
        text_bytes: s.text,
        rodata_bytes: s.rodata,
        states_table_bytes: elf.objects.get(&job.samples).copied().map_or(0, u64::from),
        data_bytes: s.data,
        bss_bytes: s.bss,
        flash_bytes: s.text + s.rodata + s.data,
        ram_bytes: s.data + s.bss + plain.stack_bytes,
        stack_bytes: plain.stack_bytes,
        heap_bytes: 0,
        alloc_linked,
        max_ulp_vs_host: max_ulp,
        elf: rel,
        instructions_by_category: per_cat(&m.by_category),
        cycles_by_category: per_cat(&m.cycles_by_category),
        unclassified_mnemonics: m.unclassified.clone(),
        top_functions: top
            .into_iter()
            .take(TOP)
            .map(|(name, &c)| FunctionShare {
                name: name.clone(),
                instructions_per_step: c as f64 / n,
            })
            .collect(),
        f64_routines,
    })
}
