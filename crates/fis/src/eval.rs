//! The general evaluator: MATLAB `evalfis` semantics for any Sugeno system of the model.

use fuzzymap_real::Real;

use crate::error::{FisError, Result, Var};
use crate::model::{AndMethod, Connection, Consequent, Defuzz, Fis, OrMethod, Rule};

/// What to return when no rule fires (Σ w_r = 0).
///
/// | Variant | Output | MATLAB |
/// |---|---|---|
/// | `Midpoint` (default) | (min + max) / 2 of each output's Range | `evalfis` (with a warning) |
/// | `Nan` | NaN | fuzzylite |
/// | `Error` | [`FisError::NoRuleFired`] | Octave's toolkit |
///
/// Whatever the policy, [`Firing::fired`] tells the caller that it was applied.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum NoFirePolicy {
    /// The midpoint of the output's Range (MATLAB).
    #[default]
    Midpoint,
    /// NaN.
    Nan,
    /// An error, [`FisError::NoRuleFired`].
    Error,
}

/// How an evaluation went.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Firing {
    /// `true` when Σ w_r > 0; `false` when no rule fired and the [`NoFirePolicy`] gave the
    /// outputs.
    pub fired: bool,
}

/// Applies the defuzzification (or the no-fire policy) to accumulated numerators.
///
/// `outputs[k]` holds Σ w_r z_rk on entry; `den` is Σ w_r.
#[inline]
pub(crate) fn finish<R: Real>(
    outputs: &mut [R],
    den: R,
    defuzz: Defuzz,
    policy: NoFirePolicy,
    midpoint: impl Fn(usize) -> R,
) -> Result<Firing> {
    if den == R::ZERO {
        match policy {
            NoFirePolicy::Midpoint => {
                for (k, o) in outputs.iter_mut().enumerate() {
                    *o = midpoint(k);
                }
            }
            NoFirePolicy::Nan => {
                for o in outputs.iter_mut() {
                    *o = R::from_f64(f64::NAN);
                }
            }
            NoFirePolicy::Error => return Err(FisError::NoRuleFired),
        }
        return Ok(Firing { fired: false });
    }
    if defuzz == Defuzz::WtAver {
        for o in outputs.iter_mut() {
            *o /= den;
        }
    }
    Ok(Firing { fired: true })
}

/// Σ p_i x_i + r for a linear consequent `[p1 … pn r]` (MATLAB's order of summation).
#[inline]
pub(crate) fn linear<R: Real>(p: &[R], x: &[R]) -> R {
    let mut z = R::ZERO;
    for (pi, xi) in p.iter().zip(x) {
        z += *pi * *xi;
    }
    z + p.get(x.len()).copied().unwrap_or(R::ZERO)
}

/// Up to this many membership degrees are computed once per evaluation and kept on the stack;
/// larger systems recompute them per rule.
const CACHE_MFS: usize = 64;
/// Up to this many inputs use the cache.
const CACHE_INPUTS: usize = 16;

/// Membership degrees of one evaluation, cached on the stack when the system is small enough.
struct Degrees<R> {
    values: [R; CACHE_MFS],
    offsets: [usize; CACHE_INPUTS],
    cached: bool,
}

impl<R: Real> Degrees<R> {
    #[inline]
    fn new(fis: &Fis<R>, x: &[R]) -> Self {
        let mut d = Degrees {
            values: [R::ZERO; CACHE_MFS],
            offsets: [0; CACHE_INPUTS],
            cached: false,
        };
        let total: usize = fis.inputs.iter().map(|v| v.terms.len()).sum();
        if fis.inputs.len() > CACHE_INPUTS || total > CACHE_MFS {
            return d;
        }
        let mut off = 0;
        for (i, (var, xi)) in fis.inputs.iter().zip(x).enumerate() {
            d.offsets[i] = off;
            for (slot, t) in d.values[off..].iter_mut().zip(&var.terms) {
                *slot = t.mf.eval(*xi);
            }
            off += var.terms.len();
        }
        d.cached = true;
        d
    }

    /// μ of MF `k` (0-based) of input `i`.
    #[inline]
    fn get(&self, fis: &Fis<R>, x: &[R], i: usize, k: usize) -> R {
        if self.cached {
            self.values[self.offsets[i] + k]
        } else {
            fis.inputs[i].terms[k].mf.eval(x[i])
        }
    }
}

impl<R: Real> Fis<R> {
    /// Evaluates the system at `inputs` (one value per input variable, in its unit; not
    /// clamped to the Range) into `outputs` (one per output variable), with MATLAB `evalfis`
    /// semantics: w_r = AND/OR of the antecedent degrees × rule weight,
    /// z_r = constant or Σ p_i x_i + r, y = Σ w_r z_r / Σ w_r (`wtaver`) or Σ w_r z_r
    /// (`wtsum`). Allocates nothing.
    ///
    /// # Errors
    /// Wrong slice lengths, rule codes out of range or malformed consequents
    /// ([`Fis::validate`] rules these out once), and [`FisError::NoRuleFired`] with
    /// [`NoFirePolicy::Error`].
    ///
    /// # Example
    /// ```
    /// use fuzzymap_fis::{read_fis, NoFirePolicy};
    /// let text = "[System]\nType='sugeno'\nNumInputs=1\nNumOutputs=1\nNumRules=2\n\
    ///     [Input1]\nRange=[0 1]\nNumMFs=2\nMF1='lo':'trimf',[-1 0 1]\nMF2='hi':'trimf',[0 1 2]\n\
    ///     [Output1]\nRange=[0 1]\nNumMFs=2\nMF1='a':'constant',[0]\nMF2='b':'constant',[1]\n\
    ///     [Rules]\n1, 1 (1) : 1\n2, 2 (1) : 1\n";
    /// let (fis, _warnings) = read_fis(text)?;
    /// let mut y = [0.0];
    /// let firing = fis.evaluate(&[0.25], &mut y, NoFirePolicy::Midpoint)?;
    /// assert!(firing.fired);
    /// assert!((y[0] - 0.25).abs() < 1e-12);
    /// # Ok::<(), fuzzymap_fis::FisError>(())
    /// ```
    pub fn evaluate(
        &self,
        inputs: &[R],
        outputs: &mut [R],
        policy: NoFirePolicy,
    ) -> Result<Firing> {
        self.check_lengths(inputs, outputs)?;
        let degrees = Degrees::new(self, inputs);
        for o in outputs.iter_mut() {
            *o = R::ZERO;
        }
        let mut den = R::ZERO;
        for (r, rule) in self.rules.iter().enumerate() {
            let w = self.firing_strength(&degrees, inputs, r, rule)? * rule.weight;
            den += w;
            if rule.consequent.len() != outputs.len() {
                return Err(FisError::RuleLength {
                    rule: r + 1,
                    part: "consequent",
                    expected: outputs.len(),
                    found: rule.consequent.len(),
                });
            }
            for (k, (&code, o)) in rule.consequent.iter().zip(outputs.iter_mut()).enumerate() {
                if code == 0 {
                    continue;
                }
                *o += w * self.rule_output(inputs, r, k, code)?;
            }
        }
        finish(outputs, den, self.defuzz, policy, |k| {
            let [lo, hi] = self.outputs[k].range;
            (lo + hi) / R::from_f64(2.0)
        })
    }

    /// The firing strength of one rule: the AND/OR combination of its antecedent degrees
    /// (NOT k → 1 − μ_k; don't care → 1 in AND, 0 in OR), before the rule weight.
    ///
    /// # Errors
    /// Antecedent length or code out of range.
    pub fn rule_firing(&self, inputs: &[R], rule: usize) -> Result<R> {
        let Some(rl) = self.rules.get(rule) else {
            return Err(FisError::RuleCode {
                rule: rule + 1,
                part: "rule",
                position: 0,
                code: 0,
                expected: alloc::format!("a rule index up to {}", self.rules.len()),
            });
        };
        if inputs.len() != self.inputs.len() {
            return Err(FisError::InputCount {
                expected: self.inputs.len(),
                found: inputs.len(),
            });
        }
        let degrees = Degrees {
            values: [R::ZERO; CACHE_MFS],
            offsets: [0; CACHE_INPUTS],
            cached: false,
        };
        self.firing_strength(&degrees, inputs, rule, rl)
    }

    fn check_lengths(&self, inputs: &[R], outputs: &[R]) -> Result<()> {
        if inputs.len() != self.inputs.len() {
            return Err(FisError::InputCount {
                expected: self.inputs.len(),
                found: inputs.len(),
            });
        }
        if outputs.len() != self.outputs.len() {
            return Err(FisError::OutputCount {
                expected: self.outputs.len(),
                found: outputs.len(),
            });
        }
        Ok(())
    }

    #[inline]
    fn firing_strength(&self, d: &Degrees<R>, x: &[R], r: usize, rule: &Rule<R>) -> Result<R> {
        if rule.antecedent.len() != self.inputs.len() {
            return Err(FisError::RuleLength {
                rule: r + 1,
                part: "antecedent",
                expected: self.inputs.len(),
                found: rule.antecedent.len(),
            });
        }
        let is_and = rule.connection == Connection::And;
        let mut acc: Option<R> = None;
        for (i, &code) in rule.antecedent.iter().enumerate() {
            let n = self.inputs[i].terms.len();
            let k = code.unsigned_abs() as usize;
            if k > n {
                return Err(antecedent_code_error(r, i, code, n));
            }
            let mu = if code == 0 {
                if is_and {
                    R::ONE
                } else {
                    R::ZERO
                }
            } else if code > 0 {
                d.get(self, x, i, k - 1)
            } else {
                R::ONE - d.get(self, x, i, k - 1)
            };
            acc = Some(match acc {
                None => mu,
                Some(a) => match (is_and, self.and_method, self.or_method) {
                    (true, AndMethod::Prod, _) => a * mu,
                    (true, AndMethod::Min, _) => a.min(mu),
                    (false, _, OrMethod::Max) => a.max(mu),
                    (false, _, OrMethod::Probor) => a + mu - a * mu,
                },
            });
        }
        Ok(acc.unwrap_or(if is_and { R::ONE } else { R::ZERO }))
    }

    #[inline]
    fn rule_output(&self, x: &[R], r: usize, k: usize, code: i32) -> Result<R> {
        let terms = &self.outputs[k].terms;
        let term = usize::try_from(code)
            .ok()
            .and_then(|c| terms.get(c.wrapping_sub(1)))
            .ok_or_else(|| consequent_code_error(r, k, code, terms.len()))?;
        match &term.consequent {
            Consequent::Constant(c) => Ok(*c),
            Consequent::Linear(p) => {
                if p.len() != x.len() + 1 {
                    return Err(FisError::LinearLength {
                        var: Var::Output(k + 1),
                        mf: code.unsigned_abs() as usize,
                        expected: x.len() + 1,
                        found: p.len(),
                    });
                }
                Ok(linear(p, x))
            }
        }
    }
}

pub(crate) fn antecedent_code_error(r: usize, i: usize, code: i32, n: usize) -> FisError {
    FisError::RuleCode {
        rule: r + 1,
        part: "antecedent",
        position: i + 1,
        code,
        expected: alloc::format!("-{n}..={n} (Input{} has {n} MFs)", i + 1),
    }
}

pub(crate) fn consequent_code_error(r: usize, k: usize, code: i32, n: usize) -> FisError {
    FisError::RuleCode {
        rule: r + 1,
        part: "consequent",
        position: k + 1,
        code,
        expected: alloc::format!("0..={n} (Output{} has {n} MFs)", k + 1),
    }
}
