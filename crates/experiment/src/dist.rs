//! The distributions of a Monte-Carlo sweep (`fuzzymap sweep --vary KEY=DIST` and the
//! experiment file's `[robustness]` table) and the counter-based generator that draws them.
//! Run r's sample of key j depends on (seed, r, j) only, so a run's values are the same for
//! any thread count, shard or order of evaluation.

use crate::error::{ExperimentError, Result};
use crate::overrides::{Override, OverrideValue};

/// A distribution of one key.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum Distribution {
    /// `normal:mean:std` (std ≥ 0), Box–Muller.
    Normal {
        /// Mean, in the key's unit.
        mean: f64,
        /// Standard deviation, in the key's unit.
        std: f64,
    },
    /// `uniform:lo:hi` (lo ≤ hi), on [lo, hi).
    Uniform {
        /// Lower end, in the key's unit.
        lo: f64,
        /// Upper end, in the key's unit.
        hi: f64,
    },
    /// `loguniform:lo:hi` (0 < lo ≤ hi): ln x uniform on [ln lo, ln hi).
    LogUniform {
        /// Lower end (> 0), in the key's unit.
        lo: f64,
        /// Upper end, in the key's unit.
        hi: f64,
    },
    /// `choice:a|b|c`: one of the values, each equally likely (integers, reals or text).
    Choice(Vec<String>),
    /// `seq` or `seq:START`: the run index (plus START), an integer (e.g. for `noise_seed`).
    Seq {
        /// The value of run 0.
        start: i64,
    },
}

/// The forms a distribution is written in, for error messages.
pub const DISTRIBUTION_FORMS: &str = "normal:MEAN:STD, uniform:LO:HI, loguniform:LO:HI, \
                                      choice:A|B|C or seq[:START]";

fn number(key: &str, what: &str, s: &str, expected: &str) -> Result<f64> {
    match s.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(ExperimentError::invalid(
            key,
            format!("{what} `{s}`"),
            format!("a finite number in {expected}"),
        )),
    }
}

impl Distribution {
    /// Parses `normal:MEAN:STD | uniform:LO:HI | loguniform:LO:HI | choice:A|B|… |
    /// seq[:START]`; `key` names the setting in errors (`--vary plant.mass_scale`,
    /// `robustness.mass_scale`).
    ///
    /// # Errors
    /// [`ExperimentError::Invalid`] naming `key`, the text and the accepted forms.
    ///
    /// # Example
    /// ```
    /// use fuzzymap_experiment::Distribution;
    /// let d = Distribution::parse("robustness.mass_scale", "uniform:0.8:1.2")?;
    /// assert_eq!(d, Distribution::Uniform { lo: 0.8, hi: 1.2 });
    /// assert_eq!(d.text(), "uniform:0.8:1.2");
    /// # Ok::<(), fuzzymap_experiment::ExperimentError>(())
    /// ```
    pub fn parse(key: &str, spec: &str) -> Result<Self> {
        let bad = |expected: String| ExperimentError::invalid(key, spec, expected);
        let parts: Vec<&str> = spec.split(':').collect();
        let num = |what: &str, s: &str| number(key, what, s, spec);
        Ok(match parts.as_slice() {
            ["normal", m, s] => {
                let (mean, std) = (num("mean", m)?, num("std", s)?);
                if std < 0.0 {
                    return Err(bad(format!("normal:MEAN:STD with STD ≥ 0, got {std}")));
                }
                Distribution::Normal { mean, std }
            }
            [kind @ ("uniform" | "loguniform"), l, h] => {
                let (lo, hi) = (num("lo", l)?, num("hi", h)?);
                if lo > hi {
                    return Err(bad(format!("{kind}:LO:HI with LO ≤ HI, got {lo} > {hi}")));
                }
                if *kind == "uniform" {
                    Distribution::Uniform { lo, hi }
                } else if lo > 0.0 {
                    Distribution::LogUniform { lo, hi }
                } else {
                    return Err(bad(format!("loguniform:LO:HI with LO > 0, got {lo}")));
                }
            }
            ["choice", values] if values.split('|').all(|v| !v.is_empty()) => {
                Distribution::Choice(values.split('|').map(str::to_owned).collect())
            }
            ["seq"] => Distribution::Seq { start: 0 },
            ["seq", s] => Distribution::Seq {
                start: s
                    .parse()
                    .map_err(|_| bad(format!("seq:START with an integer START, got `{s}`")))?,
            },
            _ => return Err(bad(format!("one of {DISTRIBUTION_FORMS}"))),
        })
    }

    /// The distribution as [`Distribution::parse`] reads it (reals in Rust's shortest
    /// round-trip form).
    pub fn text(&self) -> String {
        match self {
            Distribution::Normal { mean, std } => format!("normal:{mean}:{std}"),
            Distribution::Uniform { lo, hi } => format!("uniform:{lo}:{hi}"),
            Distribution::LogUniform { lo, hi } => format!("loguniform:{lo}:{hi}"),
            Distribution::Choice(v) => format!("choice:{}", v.join("|")),
            Distribution::Seq { start: 0 } => "seq".to_owned(),
            Distribution::Seq { start } => format!("seq:{start}"),
        }
    }

    /// One sample: run `run`'s value of the key at position `index` among the varied keys.
    pub fn sample(&self, seed: u64, run: usize, index: usize) -> OverrideValue {
        let u = |draw: u64| unit(seed, run as u64, index as u64, draw);
        match self {
            Distribution::Normal { mean, std } => {
                // Box–Muller: u1 in (0, 1] keeps ln finite.
                let (u1, u2) = (1.0 - u(0), u(1));
                let z = libm::sqrt(-2.0 * libm::log(u1)) * libm::cos(core::f64::consts::TAU * u2);
                OverrideValue::Float(mean + std * z)
            }
            Distribution::Uniform { lo, hi } => OverrideValue::Float(lo + (hi - lo) * u(0)),
            Distribution::LogUniform { lo, hi } => {
                let (a, b) = (libm::log(*lo), libm::log(*hi));
                OverrideValue::Float(libm::exp(a + (b - a) * u(0)))
            }
            Distribution::Choice(values) => {
                let k = ((u(0) * values.len() as f64) as usize).min(values.len() - 1);
                OverrideValue::from_text(&values[k])
            }
            Distribution::Seq { start } => OverrideValue::Int(start.saturating_add(run as i64)),
        }
    }
}

/// A key set from another key's sample in every run: `factor × sample + offset` (the static
/// friction F_s following a varied Coulomb level F_c, `[robustness]`).
#[derive(Debug, Clone, PartialEq)]
pub struct Follower {
    /// The experiment key (`plant.static_friction_nm[0]`).
    pub key: String,
    /// Factor on the sample (dimensionless).
    pub factor: f64,
    /// Offset, in the key's unit.
    pub offset: f64,
}

/// One varied key of a sweep (`--vary KEY=DIST`, or one perturbation of `[robustness]`).
#[derive(Debug, Clone, PartialEq)]
pub struct Vary {
    /// The experiment key (`plant.mass_scale`, `plant.coulomb_nm[1]`).
    pub key: String,
    /// Its distribution.
    pub dist: Distribution,
    /// `KEY=DIST` as given (or as a `--vary` would give it), for sweep.json.
    pub text: String,
    /// Keys set from the sample (none for a `--vary`).
    pub followers: Vec<Follower>,
}

impl Vary {
    /// Parses `KEY=DIST` (the forms of [`Distribution::parse`]).
    ///
    /// # Errors
    /// [`ExperimentError::Invalid`] with the key `--vary` for a missing `=` or key, else
    /// naming `--vary KEY` and the accepted forms.
    pub fn parse(arg: &str) -> Result<Self> {
        let expected = format!("KEY=DIST, DIST one of {DISTRIBUTION_FORMS}");
        match arg.split_once('=') {
            Some((key, spec)) if !key.is_empty() => Ok(Vary {
                key: key.to_owned(),
                dist: Distribution::parse(&format!("--vary {key}"), spec)?,
                text: arg.to_owned(),
                followers: Vec::new(),
            }),
            _ => Err(ExperimentError::invalid("--vary", arg, expected)),
        }
    }

    /// `key` varied by `dist`, written as `--vary` writes it.
    pub fn new(key: &str, dist: Distribution) -> Self {
        Vary {
            key: key.to_owned(),
            text: format!("{key}={}", dist.text()),
            dist,
            followers: Vec::new(),
        }
    }

    /// The followers as sentences (`plant.static_friction_nm[0] = 1.72 × plant.coulomb_nm[0]`).
    pub fn follower_texts(&self) -> Vec<String> {
        self.followers
            .iter()
            .map(|f| {
                if f.offset == 0.0 {
                    format!("{} = {} × {}", f.key, f.factor, self.key)
                } else {
                    format!("{} = {} × {} + {}", f.key, f.factor, self.key, f.offset)
                }
            })
            .collect()
    }
}

/// The overrides of run `run`: each varied key's sample, then its followers.
pub fn sweep_overrides(vary: &[Vary], seed: u64, run: usize) -> Vec<Override> {
    let mut out = Vec::with_capacity(vary.len());
    for (j, v) in vary.iter().enumerate() {
        let value = v.dist.sample(seed, run, j);
        let x = match value {
            OverrideValue::Float(x) => Some(x),
            _ => None,
        };
        out.push(Override {
            key: v.key.clone(),
            value,
        });
        out.extend(x.into_iter().flat_map(|x| {
            v.followers.iter().map(move |f| Override {
                key: f.key.clone(),
                value: OverrideValue::Float(f.factor * x + f.offset),
            })
        }));
    }
    out
}

/// A sample as sweep.csv writes it: reals in Rust's shortest round-trip form.
pub fn sample_text(v: &OverrideValue) -> String {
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
pub fn unit(seed: u64, run: u64, key: u64, draw: u64) -> f64 {
    let h = mix(mix(mix(mix(seed) ^ run) ^ key) ^ draw);
    (h >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_every_distribution_and_refuses_bad_ones() {
        let v = Vary::parse("plant.mass_scale=uniform:0.8:1.2").unwrap();
        assert_eq!(v.dist, Distribution::Uniform { lo: 0.8, hi: 1.2 });
        let v = Vary::parse("plant.coulomb_model=choice:tanh|sign").unwrap();
        assert_eq!(
            v.dist,
            Distribution::Choice(vec!["tanh".into(), "sign".into()])
        );
        assert_eq!(
            Vary::parse("plant.noise_seed=seq:5").unwrap().dist,
            Distribution::Seq { start: 5 }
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
        let a = v.dist.sample(7, 3, 0);
        assert_eq!(a, v.dist.sample(7, 3, 0));
        assert_ne!(a, v.dist.sample(7, 4, 0));
        assert_ne!(a, v.dist.sample(8, 3, 0));
        assert_ne!(a, v.dist.sample(7, 3, 1));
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
                .map(|r| match v.dist.sample(1, r, 0) {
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
        assert_eq!(s.dist.sample(9, 41, 0), OverrideValue::Int(42));
    }
}
