//! The general path of a baked map: [`Fis::evaluate`](crate::Fis::evaluate)'s operations, in
//! its order, on flat static data.

use fuzzymap_real::Real;

use super::{BakedConsequent, BakedFis};
use crate::error::{FisError, Result};
use crate::eval::{finish, linear, Firing, NoFirePolicy};
use crate::model::{AndMethod, Connection, MembershipFn, OrMethod};

/// Membership degrees cached on the stack for systems of up to this many MFs (as the general
/// evaluator; the values are the same either way).
const CACHE_MFS: usize = 64;

pub(super) fn invalid(what: &'static str) -> FisError {
    FisError::InvalidBaked { what }
}

impl<R: Real> BakedFis<'_, R> {
    /// Number of inputs.
    pub fn num_inputs(&self) -> usize {
        self.mf_start.len().saturating_sub(1)
    }

    /// Number of outputs.
    pub fn num_outputs(&self) -> usize {
        self.midpoints.len()
    }

    /// The MFs of input `i`.
    fn input_mfs(&self, i: usize) -> Result<&[MembershipFn<R>]> {
        let lo = self.mf_start.get(i).copied().map(usize::from);
        let hi = self.mf_start.get(i + 1).copied().map(usize::from);
        lo.zip(hi)
            .and_then(|(lo, hi)| self.mfs.get(lo..hi))
            .ok_or_else(|| invalid("input MF ranges"))
    }

    /// Evaluates with [`Fis::evaluate`](crate::Fis::evaluate)'s semantics and operations.
    ///
    /// # Errors
    /// Wrong slice lengths; [`FisError::NoRuleFired`] with [`NoFirePolicy::Error`];
    /// [`FisError::InvalidBaked`] for inconsistent data.
    pub fn evaluate(
        &self,
        inputs: &[R],
        outputs: &mut [R],
        policy: NoFirePolicy,
    ) -> Result<Firing> {
        let (n, m) = (self.num_inputs(), self.num_outputs());
        if inputs.len() != n {
            return Err(FisError::InputCount {
                expected: n,
                found: inputs.len(),
            });
        }
        if outputs.len() != m {
            return Err(FisError::OutputCount {
                expected: m,
                found: outputs.len(),
            });
        }
        let mut cache = [R::ZERO; CACHE_MFS];
        let cached = self.mfs.len() <= CACHE_MFS;
        if cached {
            for (i, &x) in inputs.iter().enumerate() {
                let lo = usize::from(self.mf_start[i]);
                for (k, mf) in self.input_mfs(i)?.iter().enumerate() {
                    cache[lo + k] = mf.eval(x);
                }
            }
        }
        let degree = |i: usize, k: usize| -> Result<R> {
            let mfs = self.input_mfs(i)?;
            let mf = mfs.get(k).ok_or_else(|| invalid("antecedent code"))?;
            if cached {
                Ok(cache[usize::from(self.mf_start[i]) + k])
            } else {
                Ok(mf.eval(inputs[i]))
            }
        };
        for o in outputs.iter_mut() {
            *o = R::ZERO;
        }
        let rules = self.weights.len();
        if self.antecedents.len() != rules * n
            || self.consequents.len() != rules * m
            || self.connections.len() != rules
        {
            return Err(invalid("rule table lengths"));
        }
        let mut den = R::ZERO;
        for r in 0..rules {
            let codes = &self.antecedents[r * n..(r + 1) * n];
            let w = self.firing(codes, self.connections[r], &degree)? * self.weights[r];
            den += w;
            for (k, (&code, o)) in self.consequents[r * m..(r + 1) * m]
                .iter()
                .zip(outputs.iter_mut())
                .enumerate()
            {
                if code == 0 {
                    continue;
                }
                *o += w * self.rule_output(inputs, k, code)?;
            }
        }
        finish(outputs, den, self.defuzz, policy, |k| {
            self.midpoints.get(k).copied().unwrap_or(R::ZERO)
        })
    }

    /// The AND/OR combination of a rule's antecedent degrees, before its weight.
    #[inline]
    fn firing(
        &self,
        codes: &[i16],
        connection: Connection,
        degree: &impl Fn(usize, usize) -> Result<R>,
    ) -> Result<R> {
        let is_and = connection == Connection::And;
        let mut acc: Option<R> = None;
        for (i, &code) in codes.iter().enumerate() {
            let k = usize::from(code.unsigned_abs());
            let mu = if code == 0 {
                if is_and {
                    R::ONE
                } else {
                    R::ZERO
                }
            } else if code > 0 {
                degree(i, k - 1)?
            } else {
                R::ONE - degree(i, k - 1)?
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

    /// z of output MF `code` (1-based) of output `k` at `x`.
    #[inline]
    fn rule_output(&self, x: &[R], k: usize, code: i16) -> Result<R> {
        let lo = self.term_start.get(k).copied().map(usize::from);
        let hi = self.term_start.get(k + 1).copied().map(usize::from);
        let term = lo
            .zip(hi)
            .and_then(|(lo, hi)| self.terms.get(lo..hi))
            .and_then(|t| {
                usize::try_from(code)
                    .ok()
                    .and_then(|c| t.get(c.wrapping_sub(1)))
            })
            .ok_or_else(|| invalid("consequent code"))?;
        match *term {
            BakedConsequent::Constant(at) => self
                .coefs
                .get(at as usize)
                .copied()
                .ok_or_else(|| invalid("coefficients")),
            BakedConsequent::Linear(at) => {
                let at = at as usize;
                let p = self
                    .coefs
                    .get(at..at + x.len() + 1)
                    .ok_or_else(|| invalid("coefficients"))?;
                Ok(linear(p, x))
            }
        }
    }
}
