//! Measuring one firmware: run it in QEMU, compare its torques with the host's bit for bit,
//! trace its steps, read its sizes; and the checks on the result.

use std::collections::BTreeMap;
use std::fs;
use std::path::Path;
use std::sync::Mutex;
use std::time::Instant;

use anyhow::{bail, Context, Result};

use crate::elf::Elf;
use crate::embedded::{progress, repo_root};
use crate::run::{self, ulp_distance};
use crate::schema::{ControllerReport, FunctionShare};
use crate::target::Target;
use crate::trace::{self, Category};

/// How many functions `top_functions` lists.
const TOP: usize = 16;

/// One firmware to measure: its binary, the host's torques and the symbol of its states table.
pub(crate) struct Job<'a> {
    pub(crate) target: Target,
    pub(crate) bin: String,
    pub(crate) host: &'a [Vec<f32>],
    pub(crate) samples: String,
    pub(crate) traced: usize,
}

/// Results of [`measure_one`], keyed by (core key, binary).
pub(crate) type Results = BTreeMap<(&'static str, String), Result<ControllerReport>>;

/// Measures every job on `workers` threads (each a QEMU run at a time).
pub(crate) fn run_jobs(
    jobs: &[Job<'_>],
    out: &Path,
    workers: usize,
    start: Instant,
) -> Result<Results> {
    let results = Mutex::new(BTreeMap::new());
    let queue = Mutex::new(jobs.iter());
    std::thread::scope(|s| {
        for _ in 0..workers.max(1) {
            s.spawn(|| {
                while let Some(job) = queue.lock().ok().and_then(|mut q| q.next()) {
                    let r = measure_one(job, out, start);
                    if let Ok(mut m) = results.lock() {
                        m.insert((job.target.key, job.bin.clone()), r);
                    }
                }
            });
        }
    });
    results
        .into_inner()
        .map_err(|_| anyhow::anyhow!("a worker panicked"))
}

/// The symbol of the states table of an n-joint firmware (`nd_experiment!(arm, …)` in its
/// binary).
pub(crate) fn samples_symbol(bin: &str) -> String {
    format!("{bin}::arm::SAMPLES")
}

/// Where both boards' RAM starts (`embedded/firmware/memory/*.x`); the stack grows down to it.
const RAM_ORIGIN: u32 = 0x2000_0000;

/// Why a failed run did not fit the board, when it did not: QEMU's lockup dump with the stack
/// pointer (R13) below the RAM's start, i.e. the stack overflowed the board's RAM.
pub(crate) fn not_fitting(error: &str, ram_bytes: u32) -> Option<String> {
    if !error.contains("Lockup") {
        return None;
    }
    let at = error.find("R13=")? + 4;
    let sp = u32::from_str_radix(error.get(at..at + 8)?, 16).ok()?;
    (sp < RAM_ORIGIN).then(|| {
        format!(
            "the stack overflows the {} KiB of RAM (QEMU lockup with SP = 0x{sp:08x}, {} B below \
             the RAM's start)",
            ram_bytes / 1024,
            RAM_ORIGIN - sp
        )
    })
}

/// False (and a message) when a firmware's torques differ from the host's or it links an
/// allocation routine.
pub(crate) fn verdict_ok(r: &ControllerReport, bin: &str, target: &str) -> bool {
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

#[cfg(test)]
mod tests {
    use super::not_fitting;

    #[test]
    fn a_lockup_below_the_ram_is_a_stack_overflow() {
        let dump = "qemu: fatal: Lockup: can't escalate 3 to HardFault\nR12=00000000 \
                    R13=1fffb788 R14=fffffff9";
        let why = not_fitting(dump, 16 * 1024).expect("overflow");
        assert!(
            why.contains("16 KiB") && why.contains("18552 B below"),
            "{why}"
        );
        assert_eq!(
            not_fitting(&dump.replace("1fffb788", "20001000"), 16384),
            None
        );
        assert_eq!(not_fitting("MISMATCH R13=1fffb788", 16384), None);
    }
}
