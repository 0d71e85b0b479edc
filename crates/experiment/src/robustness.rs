//! `[robustness]`: the Monte-Carlo robustness question of issue 12 as data. `fuzzymap
//! reproduce` runs it when the table is present (its sweep is `fuzzymap sweep`'s, with the
//! perturbations below as the varied keys) and the report states the answer.
//!
//! | Key | Default | Unit | Meaning |
//! |---|---|---|---|
//! | `runs` | — (required) | – | Monte-Carlo runs, 1 … [`MAX_RUNS`] (a larger sweep: `fuzzymap sweep --robustness`) |
//! | `seed` | 1 | – | run r's samples depend on (seed, r) only |
//! | `controllers` | every simulated one | – | controller keys (`pd`, `mbt`, `fmt_lowcost`, …) |
//! | `mass_scale` | not varied | × | distribution of a factor on `plant.mass_scale` |
//! | `inertia_scale` | not varied | × | distribution of a factor on `plant.inertia_scale` |
//! | `coulomb_nm` | not varied | N m | `uniform:LO:HI`: the Coulomb level F_c of each joint, independently |
//!
//! Where the perturbations are centred (the experiment's plant, e.g. a calibrated one):
//! - `mass_scale`, `inertia_scale`: the sample multiplies the plant's scale (`[plant]
//!   mass_scale = 1.1` and `uniform:0.8:1.2` vary it on [0.88, 1.32)); the distribution is
//!   scaled by it (mean and std, or both ends).
//! - `coulomb_nm`: a joint whose plant has no Coulomb friction takes the interval as written;
//!   a joint with F_c > 0 (a fitted friction) takes an interval of the same width centred on
//!   F_c, moved up to start at 0 if it would reach below (F_c = 1.89 N m and `uniform:0:2`:
//!   [0.89, 2.89) N m). When the file gives `plant.static_friction_nm` (Stribeck, Eq. of
//!   issue 12 item 1), F_s follows each sample so that F_s / F_c stays the plant's (the
//!   calibration's `static_ratio`); with F_c = 0 the difference F_s − F_c stays instead.
//!   `plant.coulomb_nm` must be in the file (`[0.0, 0.0]` for none): each run sets one of its
//!   elements.

use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::dist::{Distribution, Follower, Vary};
use crate::error::{ExperimentError, Result};
use crate::ids::ControllerId;
use crate::raw::RawPlant;

/// The most runs `[robustness]` accepts (`fuzzymap sweep` has no such limit).
pub const MAX_RUNS: usize = 10_000;

/// `[robustness]` as written.
#[derive(Debug, Default, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawRobustness {
    pub(crate) runs: Option<usize>,
    pub(crate) seed: Option<u64>,
    pub(crate) controllers: Option<Vec<String>>,
    pub(crate) mass_scale: Option<String>,
    pub(crate) inertia_scale: Option<String>,
    pub(crate) coulomb_nm: Option<String>,
}

/// A validated `[robustness]` table: the sweep `reproduce` runs for the report.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct Robustness {
    /// Monte-Carlo runs.
    pub runs: usize,
    /// Seed of the samples.
    pub seed: u64,
    /// The controllers, in the report's order.
    pub controllers: Vec<ControllerId>,
    /// The varied keys, centred on the experiment's plant (see the module documentation), in
    /// the order mass, inertia, Coulomb joint 1, joint 2.
    pub vary: Vec<Vary>,
    /// The experiment text each run overrides.
    pub text: String,
    /// Where relative file names in it resolve.
    pub base: Option<PathBuf>,
}

impl Robustness {
    /// The perturbations in a few words, from the distributions (`±20 % mass and inertia,
    /// 0–2 N·m Coulomb per joint`).
    pub fn description(&self) -> String {
        let find = |k: &str| self.vary.iter().find(|v| v.key == k).map(|v| &v.dist);
        let mut parts = Vec::new();
        match (find("plant.mass_scale"), find("plant.inertia_scale")) {
            (Some(m), Some(i)) if m == i => parts.push(format!("{} mass and inertia", relative(m))),
            (m, i) => {
                parts.extend(m.map(|m| format!("{} mass", relative(m))));
                parts.extend(i.map(|i| format!("{} inertia", relative(i))));
            }
        }
        let c: Vec<&Distribution> = (0..2)
            .filter_map(|j| find(&format!("plant.coulomb_nm[{j}]")))
            .collect();
        match c.as_slice() {
            [a, b] if a == b => parts.push(format!("{} N·m Coulomb per joint", range(a))),
            [a, b] => parts.push(format!("{} / {} N·m Coulomb", range(a), range(b))),
            _ => {}
        }
        parts.join(", ")
    }
}

/// `±20 %` for `uniform:0.8:1.2` (a factor about 1), else the range.
fn relative(d: &Distribution) -> String {
    match d {
        Distribution::Uniform { lo, hi } if ((lo + hi) / 2.0 - 1.0).abs() < 1e-12 => {
            format!("±{} %", round3(100.0 * (hi - lo) / 2.0))
        }
        Distribution::Normal { mean, std } if (mean - 1.0).abs() < 1e-12 => {
            format!("σ {} %", round3(100.0 * std))
        }
        other => format!("× {}", range(other)),
    }
}

/// `0–2` for a uniform or log-uniform range, `N(μ, σ)` for a normal one.
fn range(d: &Distribution) -> String {
    match d {
        Distribution::Uniform { lo, hi } | Distribution::LogUniform { lo, hi } => {
            format!("{}–{}", round3(*lo), round3(*hi))
        }
        Distribution::Normal { mean, std } => format!("N({}, {})", round3(*mean), round3(*std)),
        other => other.text(),
    }
}

/// `v` with at most 3 decimals, trailing zeros dropped.
fn round3(v: f64) -> String {
    let s = format!("{v:.3}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".to_owned()
    } else {
        s.to_owned()
    }
}

fn controllers(raw: Option<&[String]>) -> Result<Vec<ControllerId>> {
    let known: Vec<ControllerId> = ControllerId::simulated().collect();
    let Some(keys) = raw else {
        return Ok(known);
    };
    let names: Vec<&str> = known.iter().map(|c| c.key()).collect();
    let expected = format!("a list of distinct controllers of {}", names.join(", "));
    let mut ids = Vec::new();
    for k in keys {
        match k.parse::<ControllerId>() {
            Ok(id) if known.contains(&id) && !ids.contains(&id) => ids.push(id),
            _ => {
                return Err(ExperimentError::invalid(
                    "robustness.controllers",
                    format!("`{k}`"),
                    expected,
                ))
            }
        }
    }
    if ids.is_empty() {
        return Err(ExperimentError::invalid(
            "robustness.controllers",
            "[]",
            expected,
        ));
    }
    Ok(ids)
}

/// A scale's distribution, centred on the plant's scale `s`.
fn scale(key: &str, spec: &str, s: f64) -> Result<Distribution> {
    let name = format!("robustness.{key}");
    let d = Distribution::parse(&name, spec)?;
    Ok(match d {
        Distribution::Normal { mean, std } => Distribution::Normal {
            mean: mean * s,
            std: std * s,
        },
        Distribution::Uniform { lo, hi } if lo > 0.0 => Distribution::Uniform {
            lo: lo * s,
            hi: hi * s,
        },
        Distribution::LogUniform { lo, hi } => Distribution::LogUniform {
            lo: lo * s,
            hi: hi * s,
        },
        _ => {
            return Err(ExperimentError::invalid(
                name,
                spec,
                "a distribution of a factor > 0: uniform:LO:HI with LO > 0, loguniform:LO:HI \
                 or normal:MEAN:STD (e.g. uniform:0.8:1.2 for ±20 %)",
            ))
        }
    })
}

/// The Coulomb perturbation of each joint, centred on the plant's friction.
fn coulomb(spec: &str, plant: &RawPlant) -> Result<Vec<Vary>> {
    let key = "robustness.coulomb_nm";
    let (lo, hi) = match Distribution::parse(key, spec)? {
        Distribution::Uniform { lo, hi } if lo >= 0.0 => (lo, hi),
        _ => {
            return Err(ExperimentError::invalid(
                key,
                spec,
                "uniform:LO:HI with 0 ≤ LO ≤ HI, N m (each joint's Coulomb level, drawn \
                 independently)",
            ))
        }
    };
    let Some(c) = plant.coulomb_nm else {
        return Err(ExperimentError::invalid(
            key,
            spec,
            "`plant.coulomb_nm = [F1, F2]` in the file as well ([0.0, 0.0] for none): each \
             run sets one element of it",
        ));
    };
    let width = hi - lo;
    Ok((0..2)
        .map(|j| {
            let (lo_j, hi_j) = if c[j] > 0.0 {
                let lo_j = (c[j] - width / 2.0).max(0.0);
                (lo_j, lo_j + width)
            } else {
                (lo, hi)
            };
            let mut v = Vary::new(
                &format!("plant.coulomb_nm[{j}]"),
                Distribution::Uniform { lo: lo_j, hi: hi_j },
            );
            if let Some(s) = plant.static_friction_nm {
                let (factor, offset) = if c[j] > 0.0 {
                    (s[j] / c[j], 0.0)
                } else {
                    (1.0, s[j])
                };
                v.followers.push(Follower {
                    key: format!("plant.static_friction_nm[{j}]"),
                    factor,
                    offset,
                });
            }
            v
        })
        .collect())
}

/// Validates `[robustness]` against the experiment's `[plant]`; `text` is the experiment.
pub(crate) fn validate(
    raw: RawRobustness,
    plant: &RawPlant,
    text: &str,
    base: Option<&Path>,
) -> Result<Robustness> {
    let runs = raw.runs.ok_or_else(|| {
        ExperimentError::invalid(
            "robustness.runs",
            "absent",
            format!("a number of runs, 1 … {MAX_RUNS}"),
        )
    })?;
    if !(1..=MAX_RUNS).contains(&runs) {
        return Err(ExperimentError::invalid(
            "robustness.runs",
            runs,
            format!("1 … {MAX_RUNS} runs (a larger sweep: `fuzzymap sweep --robustness`)"),
        ));
    }
    let mut vary = Vec::new();
    for (key, spec, s) in [
        ("mass_scale", &raw.mass_scale, plant.mass_scale),
        ("inertia_scale", &raw.inertia_scale, plant.inertia_scale),
    ] {
        if let Some(spec) = spec {
            let d = scale(key, spec, s.unwrap_or(1.0))?;
            vary.push(Vary::new(&format!("plant.{key}"), d));
        }
    }
    if let Some(spec) = &raw.coulomb_nm {
        vary.extend(coulomb(spec, plant)?);
    }
    if vary.is_empty() {
        return Err(ExperimentError::invalid(
            "robustness",
            "no perturbation",
            "at least one of mass_scale, inertia_scale, coulomb_nm",
        ));
    }
    Ok(Robustness {
        runs,
        seed: raw.seed.unwrap_or(1),
        controllers: controllers(raw.controllers.as_deref())?,
        vary,
        text: text.to_owned(),
        base: base.map(Path::to_path_buf),
    })
}
