//! `embedded.json`, typed: what `cargo run -p xtask -- embedded` writes and what a reader (the
//! CLI's `bench`, the report) can load with [`EmbeddedReport::read`]. Self-contained (serde
//! only) so that it can move into another crate unchanged.

use std::collections::BTreeMap;
use std::path::Path;

use serde::{Deserialize, Serialize};

/// The whole file: `{"targets": {"cortex-m4f" | "cortex-m0": …}, …}`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EmbeddedReport {
    /// Per core, keyed `cortex-m4f`, `cortex-m0`.
    pub targets: BTreeMap<String, TargetReport>,
    /// How the numbers were made.
    #[serde(default)]
    pub method: Method,
    /// The n-joint laws (issue 14 item 6), per URDF experiment (`planar3`, `ur5_position`,
    /// `so100_position`); absent in files from before them.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub nd: BTreeMap<String, NdExperimentReport>,
}

/// The n-joint laws of one URDF experiment on the cores.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct NdExperimentReport {
    /// The experiment file, relative to the repository.
    pub experiment: String,
    /// Joints N (= task coordinates).
    pub joints: usize,
    /// Whether gravity does work: PD+MBT and the full law add the exact g(q), PD+FMT a
    /// mapped ĝ(q).
    pub gravity: bool,
    /// PD+FMT's baked maps, in words.
    pub maps: String,
    /// States each firmware runs (and the host compares bit for bit).
    pub states: usize,
    /// Of those, the first states traced instruction by instruction.
    pub states_traced: usize,
    /// Where the states come from.
    pub states_source: String,
    /// Per core (`cortex-m4f`, `cortex-m0`), per law (`pd`, `mbt`, `fmt`, `full`).
    pub targets: BTreeMap<String, BTreeMap<String, ControllerReport>>,
    /// Per core, per law: why the firmware did not fit the board (it is not measured there).
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub not_fitting: BTreeMap<String, BTreeMap<String, String>>,
}

/// How the numbers were made.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Method {
    /// States each firmware runs (and the host compares bit for bit).
    pub states: usize,
    /// Of those, the first states traced instruction by instruction.
    pub states_traced: usize,
    /// Where the states come from.
    pub states_source: String,
    /// Rust optimisation settings of the firmware.
    pub profile: String,
    /// The cycle model's assumptions (embedded/CYCLES.md has the table).
    pub cycle_model: String,
    /// rustc version that built the firmware.
    pub rustc: String,
}

/// One core.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TargetReport {
    /// QEMU board.
    pub board: String,
    /// Rust target triple.
    #[serde(default)]
    pub triple: String,
    /// The core in words.
    #[serde(default)]
    pub describe: String,
    /// Per controller, keyed `pd`, `mbt`, `mbt_paper`, `fmt_lowcost`, `fmt_accurate`,
    /// `fmt_structured`, `full`.
    pub controllers: BTreeMap<String, ControllerReport>,
}

/// One single-controller firmware on one core.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ControllerReport {
    /// Executed instructions per step, maximum over the traced states.
    pub instructions_per_step: u64,
    /// Executed instructions per step, mean over the traced states.
    pub instructions_per_step_mean: f64,
    /// Cycles per step from the TRM timing table, maximum over the traced states.
    pub cycles_per_step: u64,
    /// Cycles per step, mean.
    #[serde(default)]
    pub cycles_per_step_mean: f64,
    /// `.vector_table` + `.text`, bytes.
    pub text_bytes: u64,
    /// `.rodata` (constants, baked maps), bytes.
    #[serde(default)]
    pub rodata_bytes: u64,
    /// Of `rodata_bytes`, the test harness's table of states (not part of a controller),
    /// bytes.
    #[serde(default)]
    pub states_table_bytes: u64,
    /// `.data`, bytes.
    #[serde(default)]
    pub data_bytes: u64,
    /// `.bss` + `.uninit`, bytes.
    #[serde(default)]
    pub bss_bytes: u64,
    /// Flash: text + rodata + data, bytes.
    #[serde(default)]
    pub flash_bytes: u64,
    /// RAM: data + bss + stack, bytes.
    pub ram_bytes: u64,
    /// Stack high-water mark over the whole run, bytes.
    pub stack_bytes: u64,
    /// Heap, bytes (0: the allocator owns no memory and no allocation routine is linked).
    pub heap_bytes: u64,
    /// Whether an allocation routine (`__rust_alloc`, …) is linked into the ELF (it must not
    /// be: nothing may allocate).
    #[serde(default)]
    pub alloc_linked: bool,
    /// Largest distance of a target torque from the host's f32 torque, ulp.
    pub max_ulp_vs_host: u64,
    /// The firmware ELF (relative to the output directory).
    pub elf: String,
    /// Mean instructions per step by where they go (`maps`, `polar`, `trig`, `rest`; a routine
    /// counts for the category of its nearest categorised caller).
    #[serde(default)]
    pub instructions_by_category: BTreeMap<String, f64>,
    /// Mean cycles per step by category.
    #[serde(default)]
    pub cycles_by_category: BTreeMap<String, f64>,
    /// Executed mnemonics outside the timing table (counted as 1 cycle), with their counts
    /// over the traced steps; empty when the table covered everything.
    #[serde(default)]
    pub unclassified_mnemonics: BTreeMap<String, u64>,
    /// The functions with the most executed instructions (own instructions, mean per step).
    #[serde(default)]
    pub top_functions: Vec<FunctionShare>,
    /// Software-double routines executed in the step (`__aeabi_d*`, `__adddf3`, the f64
    /// instances of compiler_builtins' float code, …): own instructions, mean per step; absent
    /// when none ran.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub f64_routines: Vec<FunctionShare>,
}

/// True for a software-double routine (names as `check-no-f64.sh` matches them, demangled).
pub fn is_f64_routine(name: &str) -> bool {
    let last = name.rsplit("::").next().unwrap_or(name);
    let aeabi = last.strip_prefix("__aeabi_");
    aeabi.is_some_and(|a| a.starts_with('d') || a.ends_with("2d"))
        || [
            "df2", "df3", "sidf", "disf", "dfsi", "dfdi", "dfsf2", "sfdf2",
        ]
        .iter()
        .any(|s| last.starts_with("__") && last.ends_with(s))
        || (name.starts_with("compiler_builtins::") && name.contains("<f64>"))
}

/// A function's own executed instructions, mean per step.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FunctionShare {
    /// Demangled name.
    pub name: String,
    /// Mean instructions per step.
    pub instructions_per_step: f64,
}

/// Errors of [`EmbeddedReport::read`].
#[derive(Debug, thiserror::Error)]
pub enum ReadError {
    /// The file could not be read.
    #[error("reading {path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// Why.
        source: std::io::Error,
    },
    /// Not the schema.
    #[error("{path}: line {line}, column {column}: {message} (expected embedded.json as written by `cargo run -p xtask -- embedded`)")]
    Parse {
        /// The file.
        path: String,
        /// 1-based line.
        line: usize,
        /// 1-based column.
        column: usize,
        /// serde_json's message.
        message: String,
    },
}

impl EmbeddedReport {
    /// Reads and checks `embedded.json`.
    ///
    /// # Errors
    /// [`ReadError`] naming the file, line and column.
    pub fn read(path: &Path) -> Result<Self, ReadError> {
        let text = std::fs::read_to_string(path).map_err(|source| ReadError::Io {
            path: path.display().to_string(),
            source,
        })?;
        serde_json::from_str(&text).map_err(|e| ReadError::Parse {
            path: path.display().to_string(),
            line: e.line(),
            column: e.column(),
            message: e.to_string(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_issue_schema_reads() {
        let json = r#"{"targets": {"cortex-m0": {"board": "microbit", "controllers": {"pd":
            {"instructions_per_step": 10, "instructions_per_step_mean": 9.5, "cycles_per_step": 20,
             "text_bytes": 1, "ram_bytes": 2, "stack_bytes": 3, "heap_bytes": 0,
             "max_ulp_vs_host": 0, "elf": "x.elf"}}}}}"#;
        let r: EmbeddedReport = serde_json::from_str(json).unwrap();
        assert_eq!(r.targets["cortex-m0"].controllers["pd"].cycles_per_step, 20);
    }

    /// What this struct writes, `fuzzymap bench --embedded` reads
    /// (`fuzzymap_experiment::bench::embedded`): the reader's fixture (a real run of this
    /// xtask), read here, written back and read by the reader, keeps every number it shows.
    #[test]
    fn what_the_xtask_writes_the_cli_reads() {
        let fixture = include_str!("../../experiment/tests/data/embedded.json");
        let mut r: EmbeddedReport = serde_json::from_str(fixture).unwrap();
        // With the n-joint rows too: the reader shows the SCARA rows and ignores them.
        let scara = r.targets["cortex-m4f"].controllers["mbt"].clone();
        r.nd.insert(
            "planar3".into(),
            NdExperimentReport {
                experiment: "experiments/planar3.toml".into(),
                joints: 3,
                gravity: false,
                maps: "test".into(),
                states: 1,
                states_traced: 1,
                states_source: "test".into(),
                targets: [(
                    "cortex-m4f".to_string(),
                    [("mbt".to_string(), scara)].into_iter().collect(),
                )]
                .into_iter()
                .collect(),
                not_fitting: [(
                    "cortex-m0".to_string(),
                    [("fmt".to_string(), "the stack overflows".to_string())]
                        .into_iter()
                        .collect(),
                )]
                .into_iter()
                .collect(),
            },
        );
        let written = serde_json::to_value(&r).unwrap();
        let back: EmbeddedReport = serde_json::from_value(written.clone()).unwrap();
        assert_eq!(back, r, "the n-joint rows round-trip");
        let path = Path::new("embedded.json");
        let read =
            fuzzymap_experiment::bench::embedded::EmbeddedFile::from_value(path, &written).unwrap();
        assert_eq!(read.targets.len(), r.targets.len());
        for t in &read.targets {
            let ours = &r.targets[&t.key];
            assert_eq!(t.board, ours.board);
            assert_eq!(t.rows.len(), ours.controllers.len(), "{}", t.key);
            for row in &t.rows {
                let c = &ours.controllers[row.kind.key()];
                assert_eq!(row.cycles_max, c.cycles_per_step);
                assert_eq!(row.instructions_max, c.instructions_per_step);
                assert_eq!(row.ram_bytes, c.ram_bytes);
                assert_eq!(row.max_ulp_vs_host, c.max_ulp_vs_host);
                assert!((row.cycles_mean - c.cycles_per_step_mean).abs() < 1e-9);
            }
        }
    }

    #[test]
    fn f64_routines_are_told_from_f32_ones() {
        for f64 in [
            "__aeabi_dadd",
            "__aeabi_f2d",
            "compiler_builtins::float::add::__adddf3",
            "compiler_builtins::float::add::add::<f64>",
            "__extendsfdf2",
        ] {
            assert!(is_f64_routine(f64), "{f64}");
        }
        for f32 in [
            "__aeabi_fadd",
            "compiler_builtins::float::add::add::<f32>",
            "__addsf3",
            "fuzzymap_control::nd::fmt::torque",
        ] {
            assert!(!is_f64_routine(f32), "{f32}");
        }
    }

    #[test]
    fn a_bad_file_names_line_and_column() {
        let dir = std::env::temp_dir().join("xtask-schema-test.json");
        std::fs::write(&dir, "{\"targets\": 3}").unwrap();
        let e = EmbeddedReport::read(&dir).unwrap_err().to_string();
        assert!(e.contains("line 1"), "{e}");
        let _ = std::fs::remove_file(&dir);
    }
}
