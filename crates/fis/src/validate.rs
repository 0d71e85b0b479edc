//! Structural checks of a system (done once, before evaluating), and scalar conversion.

use alloc::vec::Vec;

use fuzzymap_real::Real;

use crate::error::{FisError, Result, Var};
use crate::eval::{antecedent_code_error, consequent_code_error};
use crate::model::{Consequent, Fis, InputVariable, OutputTerm, OutputVariable, Rule, Term};

fn check_range<R: Real>(var: Var, range: [R; 2]) -> Result<()> {
    let [lo, hi] = range;
    if lo.is_finite() && hi.is_finite() && lo <= hi {
        Ok(())
    } else {
        Err(FisError::InvalidRange {
            var,
            min: lo.to_f64(),
            max: hi.to_f64(),
        })
    }
}

impl<R: Real> Fis<R> {
    /// Checks what [`Fis::evaluate`] relies on: at least one input and one output; finite
    /// ranges with min ≤ max; valid MF parameters (see [`crate::MembershipFn::check`]);
    /// finite constant outputs and linear outputs with one coefficient per input plus the
    /// constant; one antecedent code per input in −n..=n and one consequent code per output
    /// in 0..=m; finite weights ≥ 0.
    ///
    /// # Errors
    /// The first violation found, naming the variable, MF or rule (1-based).
    pub fn validate(&self) -> Result<()> {
        if self.inputs.is_empty() {
            return Err(FisError::Empty { what: "input" });
        }
        if self.outputs.is_empty() {
            return Err(FisError::Empty { what: "output" });
        }
        for i in 0..self.inputs.len() {
            self.validate_input(i)?;
        }
        for k in 0..self.outputs.len() {
            self.validate_output(k)?;
        }
        for r in 0..self.rules.len() {
            self.validate_rule(r)?;
        }
        Ok(())
    }

    /// Checks input `i` (0-based): its range and MF parameters.
    ///
    /// # Errors
    /// [`FisError::InvalidRange`] or [`FisError::InvalidMf`].
    pub fn validate_input(&self, i: usize) -> Result<()> {
        let Some(v) = self.inputs.get(i) else {
            return Ok(());
        };
        let var = Var::Input(i + 1);
        check_range(var, v.range)?;
        for (j, t) in v.terms.iter().enumerate() {
            t.mf.check().map_err(|expected| FisError::InvalidMf {
                var,
                mf: j + 1,
                mf_type: t.mf.type_name(),
                expected,
            })?;
        }
        Ok(())
    }

    /// Checks output `k` (0-based): its range and consequent parameters.
    ///
    /// # Errors
    /// [`FisError::InvalidRange`], [`FisError::NonFiniteConstant`] or
    /// [`FisError::LinearLength`].
    pub fn validate_output(&self, k: usize) -> Result<()> {
        let Some(v) = self.outputs.get(k) else {
            return Ok(());
        };
        let var = Var::Output(k + 1);
        check_range(var, v.range)?;
        let n = self.inputs.len();
        for (j, t) in v.terms.iter().enumerate() {
            match &t.consequent {
                Consequent::Constant(c) => {
                    if !c.is_finite() {
                        return Err(FisError::NonFiniteConstant { var, mf: j + 1 });
                    }
                }
                Consequent::Linear(p) => {
                    let finite = p.iter().filter(|c| c.is_finite()).count();
                    if p.len() != n + 1 || finite != p.len() {
                        return Err(FisError::LinearLength {
                            var,
                            mf: j + 1,
                            expected: n + 1,
                            found: finite,
                        });
                    }
                }
            }
        }
        Ok(())
    }

    /// Checks rule `r` (0-based): code counts and ranges, weight.
    ///
    /// # Errors
    /// [`FisError::RuleLength`], [`FisError::RuleCode`] or [`FisError::RuleWeight`].
    pub fn validate_rule(&self, r: usize) -> Result<()> {
        let Some(rule) = self.rules.get(r) else {
            return Ok(());
        };
        for (part, codes, expected) in [
            ("antecedent", &rule.antecedent, self.inputs.len()),
            ("consequent", &rule.consequent, self.outputs.len()),
        ] {
            if codes.len() != expected {
                return Err(FisError::RuleLength {
                    rule: r + 1,
                    part,
                    expected,
                    found: codes.len(),
                });
            }
        }
        for (i, (&code, v)) in rule.antecedent.iter().zip(&self.inputs).enumerate() {
            if code.unsigned_abs() as usize > v.terms.len() {
                return Err(antecedent_code_error(r, i, code, v.terms.len()));
            }
        }
        for (k, (&code, v)) in rule.consequent.iter().zip(&self.outputs).enumerate() {
            if code < 0 || code as usize > v.terms.len() {
                return Err(consequent_code_error(r, k, code, v.terms.len()));
            }
        }
        if !(rule.weight.is_finite() && rule.weight >= R::ZERO) {
            return Err(FisError::RuleWeight {
                rule: r + 1,
                weight: rule.weight.to_f64(),
            });
        }
        Ok(())
    }

    /// The same system with every number converted to the scalar `S` (e.g. `f64` → `f32`,
    /// rounding to nearest).
    pub fn cast<S: Real>(&self) -> Fis<S> {
        let c = |v: R| S::from_f64(v.to_f64());
        Fis {
            name: self.name.clone(),
            and_method: self.and_method,
            or_method: self.or_method,
            imp_method: self.imp_method.clone(),
            agg_method: self.agg_method.clone(),
            defuzz: self.defuzz,
            inputs: self
                .inputs
                .iter()
                .map(|v| InputVariable {
                    name: v.name.clone(),
                    range: v.range.map(c),
                    terms: v
                        .terms
                        .iter()
                        .map(|t| Term {
                            name: t.name.clone(),
                            mf: t.mf.cast(),
                        })
                        .collect(),
                })
                .collect(),
            outputs: self
                .outputs
                .iter()
                .map(|v| OutputVariable {
                    name: v.name.clone(),
                    range: v.range.map(c),
                    terms: v
                        .terms
                        .iter()
                        .map(|t| OutputTerm {
                            name: t.name.clone(),
                            consequent: match &t.consequent {
                                Consequent::Constant(k) => Consequent::Constant(c(*k)),
                                Consequent::Linear(p) => {
                                    Consequent::Linear(p.iter().map(|v| c(*v)).collect::<Vec<_>>())
                                }
                            },
                        })
                        .collect(),
                })
                .collect(),
            rules: self
                .rules
                .iter()
                .map(|r| Rule {
                    antecedent: r.antecedent.clone(),
                    consequent: r.consequent.clone(),
                    weight: c(r.weight),
                    connection: r.connection,
                })
                .collect(),
        }
    }

    /// The midpoint (min + max) / 2 of output `k`'s Range: MATLAB's value when no rule fires.
    pub fn output_midpoint(&self, k: usize) -> R {
        self.outputs
            .get(k)
            .map(|v| (v.range[0] + v.range[1]) / R::from_f64(2.0))
            .unwrap_or(R::ZERO)
    }
}
