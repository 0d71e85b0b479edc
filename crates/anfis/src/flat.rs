//! The learner's flat representation of a trainable FIS, converted from/to [`Fis<f64>`].

use fuzzymap_fis::{AndMethod, Connection, Consequent, Defuzz, Fis, MembershipFn};

use crate::error::{AnfisError, Result};
use crate::mf::Shape;

/// One antecedent of a rule, resolved to a global MF index.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Ante {
    /// Code 0: contributes a factor 1.
    DontCare,
    /// Code k > 0: μ.
    Is(usize),
    /// Code k < 0: 1 − μ.
    Not(usize),
}

/// Premise and consequent parameters in flat arrays, plus the structure needed to evaluate.
#[derive(Debug, Clone)]
pub(crate) struct Flat {
    /// Inputs n.
    pub(crate) n: usize,
    /// Shape of each MF (global index, input-major).
    pub(crate) shapes: Vec<Shape>,
    /// Input of each MF (0-based).
    pub(crate) mf_input: Vec<usize>,
    /// 0-based index of each MF within its input.
    pub(crate) mf_local: Vec<usize>,
    /// First parameter of each MF in `params`; `param_start[M]` = P.
    pub(crate) param_start: Vec<usize>,
    /// Premise parameters.
    pub(crate) params: Vec<f64>,
    /// Rules × inputs antecedents.
    pub(crate) ante: Vec<Ante>,
    /// Rule weights.
    pub(crate) weights: Vec<f64>,
    /// Output term of each rule (0-based).
    pub(crate) out_term: Vec<usize>,
    /// Linear (n + 1 parameters per rule) or constant (1).
    pub(crate) linear: bool,
    /// Consequent parameters, rule by rule: `[p_1 … p_n, r]` or `[c]`.
    pub(crate) cons: Vec<f64>,
    template: Fis<f64>,
}

fn unsupported(reason: String) -> AnfisError {
    AnfisError::Unsupported { reason }
}

impl Flat {
    /// Number of rules R.
    pub(crate) fn n_rules(&self) -> usize {
        self.weights.len()
    }

    /// Consequent parameters per rule (n + 1 or 1).
    pub(crate) fn per_rule(&self) -> usize {
        if self.linear {
            self.n + 1
        } else {
            1
        }
    }

    /// Checks that `fis` is trainable and flattens it.
    pub(crate) fn from_fis(fis: &Fis<f64>) -> Result<Self> {
        if fis.outputs.len() != 1 {
            return Err(unsupported(format!(
                "{} outputs (ANFIS trains single-output systems)",
                fis.outputs.len()
            )));
        }
        if fis.defuzz != Defuzz::WtAver {
            return Err(unsupported("DefuzzMethod must be 'wtaver'".into()));
        }
        if fis.rules.is_empty() {
            return Err(unsupported("the system has no rules".into()));
        }
        let n = fis.inputs.len();
        if n == 0 {
            return Err(unsupported("the system has no inputs".into()));
        }
        let mut flat = Self {
            n,
            shapes: Vec::new(),
            mf_input: Vec::new(),
            mf_local: Vec::new(),
            param_start: vec![0],
            params: Vec::new(),
            ante: Vec::with_capacity(fis.rules.len() * n),
            weights: Vec::with_capacity(fis.rules.len()),
            out_term: Vec::with_capacity(fis.rules.len()),
            linear: false,
            cons: Vec::new(),
            template: fis.clone(),
        };
        let mut first_mf = Vec::with_capacity(n);
        for (i, input) in fis.inputs.iter().enumerate() {
            first_mf.push(flat.shapes.len());
            for (j, term) in input.terms.iter().enumerate() {
                let shape = check_mf(&term.mf, i, j)?;
                flat.shapes.push(shape);
                flat.mf_input.push(i);
                flat.mf_local.push(j);
                flat.params.extend_from_slice(term.mf.params());
                flat.param_start.push(flat.params.len());
            }
        }
        flat.flatten_rules(fis, &first_mf)?;
        Ok(flat)
    }

    fn flatten_rules(&mut self, fis: &Fis<f64>, first_mf: &[usize]) -> Result<()> {
        let out = &fis.outputs[0];
        let mut used = vec![false; out.terms.len()];
        let mut kind: Option<bool> = None;
        for (r, rule) in fis.rules.iter().enumerate() {
            let rn = r + 1;
            if rule.connection != Connection::And {
                return Err(unsupported(format!("rule {rn} is an OR rule")));
            }
            if fis.and_method != AndMethod::Prod {
                return Err(unsupported("AndMethod must be 'prod'".into()));
            }
            if rule.antecedent.len() != self.n || rule.consequent.len() != 1 {
                return Err(unsupported(format!(
                    "rule {rn} has the wrong number of codes"
                )));
            }
            if !(rule.weight.is_finite() && rule.weight >= 0.0) {
                return Err(unsupported(format!("rule {rn} has weight {}", rule.weight)));
            }
            for (i, &code) in rule.antecedent.iter().enumerate() {
                let count = fis.inputs[i].terms.len();
                let k = code.unsigned_abs() as usize;
                if k > count {
                    return Err(unsupported(format!(
                        "rule {rn} uses MF {k} of input {}, which has {count}",
                        i + 1
                    )));
                }
                self.ante.push(match code {
                    0 => Ante::DontCare,
                    c if c > 0 => Ante::Is(first_mf[i] + k - 1),
                    _ => Ante::Not(first_mf[i] + k - 1),
                });
            }
            let c = rule.consequent[0];
            let t = usize::try_from(c).unwrap_or(0);
            if t == 0 || t > out.terms.len() {
                return Err(unsupported(format!("rule {rn} has output code {c}")));
            }
            if core::mem::replace(&mut used[t - 1], true) {
                return Err(unsupported(format!(
                    "output MF {t} is shared by several rules (each rule needs its own)"
                )));
            }
            let linear = match &out.terms[t - 1].consequent {
                Consequent::Constant(v) => {
                    self.cons.push(*v);
                    false
                }
                Consequent::Linear(p) if p.len() == self.n + 1 => {
                    self.cons.extend_from_slice(p);
                    true
                }
                Consequent::Linear(p) => {
                    return Err(unsupported(format!(
                        "output MF {t} has {} coefficients for {} inputs",
                        p.len(),
                        self.n
                    )))
                }
            };
            if *kind.get_or_insert(linear) != linear {
                return Err(unsupported(
                    "output MFs must be all linear or all constant".into(),
                ));
            }
            self.weights.push(rule.weight);
            self.out_term.push(t - 1);
        }
        self.linear = kind.unwrap_or(true);
        if let Some(v) = self.cons.iter().find(|v| !v.is_finite()) {
            return Err(unsupported(format!("a consequent parameter is {v}")));
        }
        Ok(())
    }

    /// The FIS with the given premise and consequent parameters.
    pub(crate) fn to_fis(&self, params: &[f64], cons: &[f64]) -> Fis<f64> {
        let mut fis = self.template.clone();
        let mut g = 0;
        for input in &mut fis.inputs {
            for term in &mut input.terms {
                let dst = term.mf.params_mut();
                dst.copy_from_slice(&params[self.param_start[g]..self.param_start[g + 1]]);
                g += 1;
            }
        }
        let k = self.per_rule();
        let terms = &mut fis.outputs[0].terms;
        for (r, &t) in self.out_term.iter().enumerate() {
            let src = &cons[r * k..(r + 1) * k];
            terms[t].consequent = if self.linear {
                Consequent::Linear(src.to_vec())
            } else {
                Consequent::Constant(src[0])
            };
        }
        fis
    }
}

fn check_mf(mf: &MembershipFn<f64>, i: usize, j: usize) -> Result<Shape> {
    let at = || format!("input {}, MF {} ({})", i + 1, j + 1, mf.type_name());
    let shape = match mf {
        MembershipFn::Gbellmf(_) => Shape::Gbell,
        MembershipFn::Gaussmf(_) => Shape::Gauss,
        MembershipFn::Trimf(_) => Shape::Tri,
        MembershipFn::Trapmf(_) => Shape::Trap,
        _ => {
            return Err(unsupported(format!(
                "{}: only gbellmf, gaussmf, trimf and trapmf inputs are trained",
                at()
            )))
        }
    };
    let p = mf.params();
    if p.iter().any(|v| !v.is_finite()) {
        return Err(unsupported(format!("{}: a non-finite parameter", at())));
    }
    match shape {
        Shape::Gbell | Shape::Gauss if p[0] == 0.0 => {
            Err(unsupported(format!("{}: zero width", at())))
        }
        Shape::Tri | Shape::Trap if p.windows(2).any(|w| w[0] > w[1]) => {
            Err(unsupported(format!("{}: vertices not in order", at())))
        }
        _ => Ok(shape),
    }
}
