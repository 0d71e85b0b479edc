//! Picks the board's memory layout from the target (as `../firmware/build.rs` does) and brings
//! in the generated n-joint files of every experiment: `chain_<exp>.rs` (the chain as literal
//! f32 bits), `nd_<exp>.rs` (states, gains, PD+FMT's slots, the law constructors) and
//! `nd_maps_<exp>.rs` (the baked maps, `fuzzymap export`'s Rust generator), all written by
//! `cargo run -p xtask -- embedded` into `$FUZZYMAP_EMBEDDED_GEN`.

use std::env;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

const GEN_VAR: &str = "FUZZYMAP_EMBEDDED_GEN";
const EXPERIMENTS: [&str; 4] = ["planar3", "ur5_position", "so100_position", "ur5_pose"];

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("fuzzymap-firmware-nd build: {message}");
            ExitCode::FAILURE
        }
    }
}

fn run() -> Result<(), String> {
    let out = PathBuf::from(env::var("OUT_DIR").map_err(|e| format!("OUT_DIR: {e}"))?);
    let target = env::var("TARGET").map_err(|e| format!("TARGET: {e}"))?;
    let memory = match target.as_str() {
        "thumbv7em-none-eabihf" => "../firmware/memory/mps2-an386.x",
        "thumbv6m-none-eabi" => "../firmware/memory/microbit.x",
        other => {
            return Err(format!(
                "target `{other}` has no board; expected thumbv7em-none-eabihf (mps2-an386) or thumbv6m-none-eabi (microbit)"
            ))
        }
    };
    copy(Path::new(memory), &out.join("memory.x"))?;
    println!("cargo:rustc-link-search={}", out.display());
    println!("cargo:rerun-if-changed={memory}");
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-env-changed={GEN_VAR}");
    let dir = env::var(GEN_VAR).map_err(|_| {
        format!(
            "{GEN_VAR} is not set: it names the directory with the generated n-joint files; \
             run `cargo run -p xtask -- embedded --out DIR` from the repository root \
             (it sets {GEN_VAR}=DIR/gen)"
        )
    })?;
    for exp in EXPERIMENTS {
        for name in [
            format!("chain_{exp}.rs"),
            format!("nd_{exp}.rs"),
            format!("nd_maps_{exp}.rs"),
        ] {
            let src = Path::new(&dir).join(&name);
            println!("cargo:rerun-if-changed={}", src.display());
            let text =
                fs::read_to_string(&src).map_err(|e| format!("reading {}: {e}", src.display()))?;
            // `include!` takes items only: drop the module's inner doc comments and attributes.
            let items: String = text
                .lines()
                .filter(|l| !(l.starts_with("//!") || l.starts_with("#![")))
                .map(|l| format!("{l}\n"))
                .collect();
            let to = out.join(&name);
            fs::write(&to, items).map_err(|e| format!("writing {}: {e}", to.display()))?;
        }
    }
    Ok(())
}

fn copy(from: &Path, to: &Path) -> Result<(), String> {
    let bytes = fs::read(from).map_err(|e| format!("reading {}: {e}", from.display()))?;
    fs::write(to, bytes).map_err(|e| format!("writing {}: {e}", to.display()))
}
