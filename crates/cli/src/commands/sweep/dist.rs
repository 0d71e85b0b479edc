//! `--vary KEY=DIST`: the distributions of a sweep and the counter-based generator that draws
//! them. Run r's sample of key j depends on (seed, r, j) only, so a run's values are the same
//! for any thread count, shard or order of evaluation.

use anyhow::{bail, Context, Result};
use fuzzymap_experiment::{Override, OverrideValue};

/// A distribution of one key.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Dist {
    /// `normal:mean:std` (std ≥ 0), Box–Muller.
    Normal { mean: f64, std: f64 },
    /// `uniform:lo:hi` (lo ≤ hi), on [lo, hi).
    Uniform { lo: f64, hi: f64 },
    /// `loguniform:lo:hi` (0 < lo ≤ hi): ln x uniform on [ln lo, ln hi).
    LogUniform { lo: f64, hi: f64 },
    /// `choice:a|b|c`: one of the values, each equally likely (integers, reals or text).
    Choice(Vec<String>),
    /// `seq` or `seq:START`: the run index (plus START), an integer (e.g. for `noise_seed`).
    Seq { start: i64 },
}

/// One `--vary KEY=DIST`.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Vary {
    /// The experiment key (`plant.mass_scale`, `plant.coulomb_nm[1]`).
    pub(crate) key: String,
    /// Its distribution.
    pub(crate) dist: Dist,
    /// The argument as given, for sweep.json.
    pub(crate) text: String,
}

fn number(what: &str, s: &str, arg: &str) -> Result<f64> {
    let v: f64 = s
        .parse()
        .with_context(|| format!("--vary {arg}: {what} `{s}` is not a number"))?;
    if !v.is_finite() {
        bail!("--vary {arg}: {what} `{s}` is not finite");
    }
    Ok(v)
}

impl Vary {
    /// Parses `KEY=normal:MEAN:STD | uniform:LO:HI | loguniform:LO:HI | choice:A|B|… | seq[:START]`.
    pub(crate) fn parse(arg: &str) -> Result<Self> {
        let expected = "KEY=normal:MEAN:STD, KEY=uniform:LO:HI, KEY=loguniform:LO:HI, \
                        KEY=choice:A|B|C or KEY=seq[:START]";
        let Some((key, spec)) = arg.split_once('=') else {
            bail!("--vary {arg}: expected {expected}");
        };
        let parts: Vec<&str> = spec.split(':').collect();
        let dist = match parts.as_slice() {
            ["normal", m, s] => {
                let (mean, std) = (number("mean", m, arg)?, number("std", s, arg)?);
                if std < 0.0 {
                    bail!("--vary {arg}: std {std} must be ≥ 0");
                }
                Dist::Normal { mean, std }
            }
            [kind @ ("uniform" | "loguniform"), l, h] => {
                let (lo, hi) = (number("lo", l, arg)?, number("hi", h, arg)?);
                if lo > hi {
                    bail!("--vary {arg}: lo {lo} must be ≤ hi {hi}");
                }
                if *kind == "uniform" {
                    Dist::Uniform { lo, hi }
                } else if lo > 0.0 {
                    Dist::LogUniform { lo, hi }
                } else {
                    bail!("--vary {arg}: loguniform needs lo > 0, got {lo}");
                }
            }
            ["choice", values] if values.split('|').all(|v| !v.is_empty()) => {
                Dist::Choice(values.split('|').map(str::to_owned).collect())
            }
            ["seq"] => Dist::Seq { start: 0 },
            ["seq", s] => Dist::Seq {
                start: s
                    .parse()
                    .with_context(|| format!("--vary {arg}: START `{s}` is not an integer"))?,
            },
            _ => bail!("--vary {arg}: expected {expected}"),
        };
        if key.is_empty() {
            bail!("--vary {arg}: empty key; expected {expected}");
        }
        Ok(Vary {
            key: key.to_owned(),
            dist,
            text: arg.to_owned(),
        })
    }

    /// Run `run`'s value of this key (`index`: the key's position among the `--vary`s).
    pub(crate) fn sample(&self, seed: u64, run: usize, index: usize) -> OverrideValue {
        let u = |draw: u64| unit(seed, run as u64, index as u64, draw);
        match &self.dist {
            Dist::Normal { mean, std } => {
                // Box–Muller: u1 in (0, 1] keeps ln finite.
                let (u1, u2) = (1.0 - u(0), u(1));
                let z = libm::sqrt(-2.0 * libm::log(u1)) * libm::cos(core::f64::consts::TAU * u2);
                OverrideValue::Float(mean + std * z)
            }
            Dist::Uniform { lo, hi } => OverrideValue::Float(lo + (hi - lo) * u(0)),
            Dist::LogUniform { lo, hi } => {
                let (a, b) = (libm::log(*lo), libm::log(*hi));
                OverrideValue::Float(libm::exp(a + (b - a) * u(0)))
            }
            Dist::Choice(values) => {
                let k = ((u(0) * values.len() as f64) as usize).min(values.len() - 1);
                OverrideValue::from_text(&values[k])
            }
            Dist::Seq { start } => OverrideValue::Int(start.saturating_add(run as i64)),
        }
    }
}

/// The overrides of run `run`.
pub(crate) fn overrides(vary: &[Vary], seed: u64, run: usize) -> Vec<Override> {
    vary.iter()
        .enumerate()
        .map(|(j, v)| Override {
            key: v.key.clone(),
            value: v.sample(seed, run, j),
        })
        .collect()
}

/// A value as the CSV writes it: reals in Rust's shortest round-trip form.
pub(crate) fn value_text(v: &OverrideValue) -> String {
    match v {
        OverrideValue::Float(f) => format!("{f}"),
        OverrideValue::Int(i) => format!("{i}"),
        OverrideValue::Text(s) => s.clone(),
    }
}

/// SplitMix64's finaliser (Steele, Lea and Flood 2014): a bijective 64-bit mix.
fn mix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// A uniform number on [0, 1) from the counter (seed, run, key, draw): 53 bits of the mixed
/// counter.
pub(crate) fn unit(seed: u64, run: u64, key: u64, draw: u64) -> f64 {
    let h = mix(mix(mix(mix(seed) ^ run) ^ key) ^ draw);
    (h >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_every_distribution_and_refuses_bad_ones() {
        let v = Vary::parse("plant.mass_scale=uniform:0.8:1.2").unwrap();
        assert_eq!(v.dist, Dist::Uniform { lo: 0.8, hi: 1.2 });
        let v = Vary::parse("plant.coulomb_model=choice:tanh|sign").unwrap();
        assert_eq!(v.dist, Dist::Choice(vec!["tanh".into(), "sign".into()]));
        assert_eq!(
            Vary::parse("plant.noise_seed=seq:5").unwrap().dist,
            Dist::Seq { start: 5 }
        );
        for bad in [
            "x",
            "plant.m=normal:1",
            "plant.m=normal:1:-1",
            "plant.m=uniform:2:1",
            "plant.m=loguniform:0:1",
            "plant.m=choice:",
            "plant.m=poisson:1",
            "=seq",
        ] {
            assert!(Vary::parse(bad).is_err(), "{bad} accepted");
        }
    }

    #[test]
    fn samples_depend_on_seed_run_and_key_only() {
        let v = Vary::parse("k=uniform:0.8:1.2").unwrap();
        let a = v.sample(7, 3, 0);
        assert_eq!(a, v.sample(7, 3, 0));
        assert_ne!(a, v.sample(7, 4, 0));
        assert_ne!(a, v.sample(8, 3, 0));
        assert_ne!(a, v.sample(7, 3, 1));
        let OverrideValue::Float(x) = a else {
            panic!("{a:?}")
        };
        assert!((0.8..1.2).contains(&x));
    }

    #[test]
    fn uniform_and_normal_have_their_moments() {
        let n = 20_000;
        let mean = |v: &Vary| {
            (0..n)
                .map(|r| match v.sample(1, r, 0) {
                    OverrideValue::Float(x) => x,
                    _ => f64::NAN,
                })
                .sum::<f64>()
                / n as f64
        };
        let u = Vary::parse("k=uniform:0:2").unwrap();
        assert!((mean(&u) - 1.0).abs() < 0.02, "{}", mean(&u));
        let g = Vary::parse("k=normal:3:0.5").unwrap();
        assert!((mean(&g) - 3.0).abs() < 0.02, "{}", mean(&g));
        let s = Vary::parse("k=seq:1").unwrap();
        assert_eq!(s.sample(9, 41, 0), OverrideValue::Int(42));
    }
}
