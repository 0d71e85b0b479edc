//! `fuzzymap export`: fuzzy maps as code for an embedded target.
//!
//! - `fuzzymap export MODEL.fis --lang rust|c --name NAME --out-dir DIR`: one map, as
//!   `DIR/NAME.rs` (statics `NAME_F64`, `NAME_F32` for `fuzzymap_fis::BakedMap`) or
//!   `DIR/NAME.c` + `DIR/NAME.h` (`NAME_eval`, `NAME_eval_f32`, C99 and `<math.h>` only).
//! - `fuzzymap export --maps DIR --lang rust|c --out-dir OUT`: every map of a `train` /
//!   `reproduce` map directory (`DIR/SETUP/ELEMENT.fis`): `OUT/NAME.rs` (NAME from `--name`,
//!   default `maps`) with one module per setup, or `OUT/SETUP_ELEMENT.c/.h` per map.
//!
//! Existing outputs are replaced atomically; an output that is one of the inputs is refused.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{bail, Context, Result};
use fuzzymap_fis::export::{c_map, check_name, rust_map, rust_map_set, Provenance, SetupMaps};
use fuzzymap_fis::read_fis_file;
use fuzzymap_mapping::{MapSet, SetupKind};

use crate::stdio::outln;

/// The language of the generated code.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub(crate) enum Lang {
    /// Rust: static data for `fuzzymap_fis::BakedMap` (f64 and f32), no heap.
    Rust,
    /// C99: `NAME_eval` (double) and `NAME_eval_f32` (float), needing only `<math.h>`.
    C,
}

/// Arguments of `fuzzymap export`.
#[derive(Debug, clap::Args)]
#[command(group(clap::ArgGroup::new("input").required(true).args(["model", "maps"])))]
pub(crate) struct Args {
    /// The MATLAB .fis file (Sugeno) to export (or use --maps).
    model: Option<PathBuf>,
    /// A map directory written by `fuzzymap train --out` or `reproduce` (DIR/SETUP/ELEMENT.fis).
    #[arg(long, value_name = "DIR")]
    maps: Option<PathBuf>,
    /// Language of the generated code.
    #[arg(long, value_enum)]
    lang: Lang,
    /// Name of the map (C functions NAME_eval, Rust statics NAME_F64): an identifier.
    /// Default: the model's file stem; with --maps, the Rust module file's name (`maps`).
    #[arg(long)]
    name: Option<String>,
    /// Directory for the generated files (created if missing).
    #[arg(long, value_name = "DIR")]
    out_dir: PathBuf,
}

/// Runs `fuzzymap export`.
pub(crate) fn run(args: Args) -> Result<ExitCode> {
    let files = match (&args.model, &args.maps) {
        (Some(model), None) => single(model, args.lang, args.name.as_deref())?,
        (None, Some(dir)) => directory(dir, args.lang, args.name.as_deref())?,
        _ => bail!("give either MODEL.fis or --maps DIR"),
    };
    let paths: Vec<PathBuf> = files.iter().map(|(n, _)| args.out_dir.join(n)).collect();
    let inputs = input_files(&args)?;
    let outs: Vec<&Path> = paths.iter().map(PathBuf::as_path).collect();
    let ins: Vec<&Path> = inputs.iter().map(PathBuf::as_path).collect();
    fuzzymap_output::check_distinct(&outs, &ins)
        .context("refusing to overwrite an input file (choose another --out-dir or --name)")?;
    std::fs::create_dir_all(&args.out_dir)
        .with_context(|| format!("creating the output directory {}", args.out_dir.display()))?;
    for (path, (_, text)) in paths.iter().zip(&files) {
        write_output(path, text)?;
        outln!("{}", path.display());
    }
    Ok(ExitCode::SUCCESS)
}

/// The one place outputs are written (atomically).
fn write_output(path: &Path, text: &str) -> Result<()> {
    Ok(fuzzymap_output::write_atomic(path, text.as_bytes())?)
}

/// The inputs: the model, or every file of the map directory.
fn input_files(args: &Args) -> Result<Vec<PathBuf>> {
    let mut out: Vec<PathBuf> = args.model.iter().cloned().collect();
    if let Some(dir) = &args.maps {
        out.extend(walk(dir)?);
    }
    Ok(out)
}

fn walk(dir: &Path) -> Result<Vec<PathBuf>> {
    let mut out = Vec::new();
    for entry in std::fs::read_dir(dir).with_context(|| format!("reading {}", dir.display()))? {
        let path = entry?.path();
        if path.is_dir() {
            out.extend(walk(&path)?);
        } else {
            out.push(path);
        }
    }
    Ok(out)
}

/// The name for `--name`, or `default`, checked.
fn name_or(name: Option<&str>, default: &str, what: &str) -> Result<String> {
    let n = name.unwrap_or(default);
    check_name(n).with_context(|| format!("{what} (set it with --name NAME)"))?;
    Ok(n.to_string())
}

/// One map: (file name, contents) of the generated files.
fn single(model: &Path, lang: Lang, name: Option<&str>) -> Result<Vec<(String, String)>> {
    let (fis, _warnings) = read_fis_file(model)
        .with_context(|| format!("{}: expected a MATLAB .fis Sugeno system", model.display()))?;
    let stem = model
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let name = name_or(
        name,
        &stem,
        &format!("{}: the export name", model.display()),
    )?;
    let from = Provenance {
        source: model.display().to_string(),
        setup: None,
        inputs: fis.inputs.iter().map(|v| v.name.clone()).collect(),
    };
    let context = || format!("{}: exporting as `{name}`", model.display());
    Ok(match lang {
        Lang::Rust => vec![(
            format!("{name}.rs"),
            rust_map(&name, &fis, &from).with_context(context)?,
        )],
        Lang::C => {
            let c = c_map(&name, &fis, &from).with_context(context)?;
            vec![
                (format!("{name}.h"), c.header),
                (format!("{name}.c"), c.source),
            ]
        }
    })
}

/// What order a setup's maps are in, for the generated docs.
fn order(kind: SetupKind) -> &'static str {
    match kind {
        SetupKind::Jt => "Jᵀ maps in `FmtMapSet::jt` order (elements 11, 12, 21, 22)",
        SetupKind::BJinv => "B J⁻¹ maps in `FmtMapSet::bjinv` order (elements 11, 12, 21, 22)",
        SetupKind::Structured => {
            "radius maps in `StructuredMapSet::from_array` order (kt21, kt22, bk11, bk12, bk21, bk22)"
        }
    }
}

/// Every map of a map directory.
fn directory(dir: &Path, lang: Lang, name: Option<&str>) -> Result<Vec<(String, String)>> {
    let set = MapSet::load_dir(dir).with_context(|| {
        format!(
            "{}: expected a map directory of `fuzzymap train --out` (SETUP/ELEMENT.fis)",
            dir.display()
        )
    })?;
    let provenance =
        |setup: &str, element: &str, inputs: &[fuzzymap_mapping::InputVar]| Provenance {
            source: dir
                .join(setup)
                .join(format!("{element}.fis"))
                .display()
                .to_string(),
            setup: Some(setup.to_string()),
            inputs: inputs.iter().map(|v| v.as_str().to_string()).collect(),
        };
    match lang {
        Lang::Rust => {
            let name = name_or(name, "maps", "the module name")?;
            let setups: Vec<SetupMaps<'_>> = set
                .setups
                .iter()
                .map(|s| SetupMaps {
                    name: &s.name,
                    order: order(s.kind),
                    maps: s
                        .maps
                        .iter()
                        .map(|m| {
                            (
                                m.element.name(),
                                m.fis(),
                                provenance(&s.name, m.element.name(), &m.inputs),
                            )
                        })
                        .collect(),
                })
                .collect();
            let text = rust_map_set(&dir.display().to_string(), &setups)
                .with_context(|| format!("{}: exporting the maps", dir.display()))?;
            Ok(vec![(format!("{name}.rs"), text)])
        }
        Lang::C => {
            if name.is_some() {
                bail!("--name is not used with --maps --lang c (files are SETUP_ELEMENT.c/.h)");
            }
            let mut files = Vec::new();
            for s in &set.setups {
                for m in &s.maps {
                    let n = format!("{}_{}", s.name, m.element);
                    let from = provenance(&s.name, m.element.name(), &m.inputs);
                    let c = c_map(&n, m.fis(), &from)
                        .with_context(|| format!("{}: exporting as `{n}`", from.source))?;
                    files.push((format!("{n}.h"), c.header));
                    files.push((format!("{n}.c"), c.source));
                }
            }
            Ok(files)
        }
    }
}
