//! One epoch's arithmetic on preallocated buffers: memberships, firing strengths, the
//! consequent least squares, errors, and the premise gradient step (spec §4, steps 1, 2, 5).

use crate::dataset::Dataset;
use crate::error::{AnfisError, Result};
use crate::flat::{Ante, Flat};
use crate::lse::{dot, gram_kron, KronScratch, Lse, RidgeSolver};
use crate::mf::{self, Shape};

/// Per-data-set tables, allocated once.
#[derive(Debug)]
pub(crate) struct Tables<'a> {
    data: &'a Dataset,
    what: &'static str,
    /// m × M membership values.
    mu: Vec<f64>,
    /// m × P membership derivatives (training data only).
    dmu: Vec<f64>,
    /// m × R normalised firing strengths w̄.
    wbar: Vec<f64>,
    /// m sums Σ w.
    wsum: Vec<f64>,
    /// m outputs.
    out: Vec<f64>,
}

impl<'a> Tables<'a> {
    pub(crate) fn new(data: &'a Dataset, flat: &Flat, what: &'static str, grad: bool) -> Self {
        let m = data.len();
        Self {
            data,
            what,
            mu: vec![0.0; m * flat.shapes.len()],
            dmu: if grad {
                vec![0.0; m * flat.params.len()]
            } else {
                Vec::new()
            },
            wbar: vec![0.0; m * flat.n_rules()],
            wsum: vec![0.0; m],
            out: vec![0.0; m],
        }
    }

    /// Memberships (and derivatives, if allocated), then w̄ and Σw (spec §1).
    fn fire(&mut self, flat: &Flat, epoch: usize) -> Result<()> {
        let (n_mf, n_par, n_rules) = (flat.shapes.len(), flat.params.len(), flat.n_rules());
        let grad = !self.dmu.is_empty();
        for k in 0..self.data.len() {
            let x = self.data.input(k);
            let mu = &mut self.mu[k * n_mf..(k + 1) * n_mf];
            for (j, m) in mu.iter_mut().enumerate() {
                let range = flat.param_start[j]..flat.param_start[j + 1];
                let p = &flat.params[range.clone()];
                let xi = x[flat.mf_input[j]];
                *m = if grad {
                    let d = &mut self.dmu[k * n_par..(k + 1) * n_par][range];
                    mf::value_grad(flat.shapes[j], p, xi, d)
                } else {
                    mf::value(flat.shapes[j], p, xi)
                };
            }
            let wbar = &mut self.wbar[k * n_rules..(k + 1) * n_rules];
            let mut sum = 0.0;
            for (r, w) in wbar.iter_mut().enumerate() {
                let mut v = flat.weights[r];
                for ante in &flat.ante[r * flat.n..(r + 1) * flat.n] {
                    v *= factor(*ante, mu);
                }
                *w = v;
                sum += v;
            }
            if sum.is_nan() || sum <= 0.0 {
                return Err(AnfisError::NoRuleFires {
                    epoch,
                    pair: k + 1,
                    what: self.what,
                });
            }
            for w in wbar.iter_mut() {
                *w /= sum;
            }
            self.wsum[k] = sum;
        }
        Ok(())
    }

    /// o_k = Σ_r w̄_r z_r and the RMSE against the targets.
    fn outputs(&mut self, flat: &Flat, cons: &[f64]) -> f64 {
        let (n_rules, k_r) = (flat.n_rules(), flat.per_rule());
        let mut sse = 0.0;
        for k in 0..self.data.len() {
            let x = self.data.input(k);
            let wbar = &self.wbar[k * n_rules..(k + 1) * n_rules];
            let o: f64 = wbar
                .iter()
                .zip(cons.chunks_exact(k_r))
                .map(|(w, c)| w * rule_output(c, x, flat.linear))
                .sum();
            self.out[k] = o;
            let e = self.data.target(k) - o;
            sse += e * e;
        }
        (sse / self.data.len() as f64).sqrt()
    }
}

#[inline]
fn factor(ante: Ante, mu: &[f64]) -> f64 {
    match ante {
        Ante::DontCare => 1.0,
        Ante::Is(j) => mu[j],
        Ante::Not(j) => 1.0 - mu[j],
    }
}

/// z_r = Σ p_i x_i + r (linear) or c (constant).
#[inline]
fn rule_output(c: &[f64], x: &[f64], linear: bool) -> f64 {
    if linear {
        dot(&c[..x.len()], x) + c[x.len()]
    } else {
        c[0]
    }
}

/// The learner's state: the flat model, the data tables and every buffer of the epoch loop.
#[derive(Debug)]
pub(crate) struct Learner<'a> {
    pub(crate) flat: Flat,
    trn: Tables<'a>,
    chk: Option<Tables<'a>>,
    hybrid: bool,
    lse: Lse,
    /// m × N regression matrix (row-major).
    a: Vec<f64>,
    ridge: RidgeSolver,
    kron: KronScratch,
    /// Gradient over premise parameters (then consequents in backprop mode).
    grad: Vec<f64>,
    cmu: Vec<f64>,
    fac: Vec<f64>,
    pre: Vec<f64>,
}

impl<'a> Learner<'a> {
    /// `lse`: `Some(solver)` for hybrid learning, `None` for backpropagation only.
    pub(crate) fn new(
        flat: Flat,
        trn: &'a Dataset,
        chk: Option<&'a Dataset>,
        lse: Option<Lse>,
    ) -> Self {
        let hybrid = lse.is_some();
        let n_cons = flat.cons.len();
        let n_grad = flat.params.len() + if hybrid { 0 } else { n_cons };
        Self {
            trn: Tables::new(trn, &flat, "training", true),
            chk: chk.map(|c| Tables::new(c, &flat, "checking", false)),
            hybrid,
            lse: lse.unwrap_or_default(),
            a: vec![0.0; trn.len() * n_cons],
            ridge: RidgeSolver::new(n_cons),
            kron: KronScratch::new(flat.n, flat.n_rules()),
            grad: vec![0.0; n_grad],
            cmu: vec![0.0; flat.shapes.len()],
            fac: vec![0.0; flat.n],
            pre: vec![0.0; flat.n],
            flat,
        }
    }

    /// The training outputs of the last [`Learner::evaluate`].
    pub(crate) fn training_outputs(&self) -> &[f64] {
        &self.trn.out
    }

    /// Whether checking data are watched.
    pub(crate) fn has_chk(&self) -> bool {
        self.chk.is_some()
    }

    /// Steps 1–2: memberships, consequents by least squares (hybrid), errors.
    /// Returns (training RMSE, checking RMSE).
    pub(crate) fn evaluate(&mut self, epoch: usize) -> Result<(f64, Option<f64>)> {
        let flat = &mut self.flat;
        self.trn.fire(flat, epoch)?;
        self.fill_regression();
        let flat = &mut self.flat;
        if self.hybrid {
            let y = self.trn.data.targets();
            match self.lse {
                Lse::Ridge if flat.linear => {
                    let (wbar, x) = (&self.trn.wbar, self.trn.data.inputs());
                    let (n, r, kron) = (flat.n, flat.n_rules(), &mut self.kron);
                    self.ridge.solve_with(&self.a, y, &mut flat.cons, |g| {
                        gram_kron(wbar, x, n, r, kron, g);
                    })
                }
                Lse::Ridge => self.ridge.solve(&self.a, y, &mut flat.cons),
                Lse::Recursive => self.ridge.solve_recursive(&self.a, y, &mut flat.cons),
            }
            .map_err(|_| AnfisError::LeastSquares { epoch })?;
        }
        let trn = self.trn.outputs(flat, &flat.cons);
        if !trn.is_finite() {
            return Err(AnfisError::NonFiniteTraining {
                epoch,
                what: "training error",
            });
        }
        let chk = match &mut self.chk {
            Some(c) => {
                c.fire(flat, epoch)?;
                Some(c.outputs(flat, &flat.cons))
            }
            None => None,
        };
        Ok((trn, chk))
    }

    /// A row k: [w̄_1 x_1 … w̄_1 x_n, w̄_1, …] (linear) or [w̄_1 … w̄_R] (constant).
    fn fill_regression(&mut self) {
        let flat = &self.flat;
        let (n_rules, k_r) = (flat.n_rules(), flat.per_rule());
        let n_cons = n_rules * k_r;
        for k in 0..self.trn.data.len() {
            let x = self.trn.data.input(k);
            let wbar = &self.trn.wbar[k * n_rules..(k + 1) * n_rules];
            let row = &mut self.a[k * n_cons..(k + 1) * n_cons];
            if flat.linear {
                for (cell, &w) in row.chunks_exact_mut(k_r).zip(wbar) {
                    for (c, &xi) in cell.iter_mut().zip(x) {
                        *c = w * xi;
                    }
                    cell[flat.n] = w;
                }
            } else {
                row.copy_from_slice(wbar);
            }
        }
    }

    /// Step 5: p ← p − ss · g/‖g‖ with g = ∂E/∂p, E = Σ (y − o)² (consequents too in
    /// backprop mode), then trimf/trapmf vertices projected back into order.
    pub(crate) fn step(&mut self, epoch: usize, ss: f64) -> Result<()> {
        self.gradient();
        let norm = self.grad.iter().map(|g| g * g).sum::<f64>().sqrt();
        if !norm.is_finite() {
            return Err(AnfisError::NonFiniteTraining {
                epoch,
                what: "gradient",
            });
        }
        if norm == 0.0 {
            return Ok(());
        }
        let scale = ss / norm;
        let n_par = self.flat.params.len();
        for (p, g) in self.flat.params.iter_mut().zip(&self.grad) {
            *p -= scale * g;
        }
        if !self.hybrid {
            for (c, g) in self.flat.cons.iter_mut().zip(&self.grad[n_par..]) {
                *c -= scale * g;
            }
        }
        self.check_premise(epoch)
    }

    fn check_premise(&mut self, epoch: usize) -> Result<()> {
        let flat = &mut self.flat;
        for j in 0..flat.shapes.len() {
            let p = &mut flat.params[flat.param_start[j]..flat.param_start[j + 1]];
            let bad = match flat.shapes[j] {
                _ if p.iter().any(|v| !v.is_finite()) => Some("a non-finite parameter"),
                Shape::Gbell | Shape::Gauss if p[0] == 0.0 => Some("zero width"),
                Shape::Tri | Shape::Trap => {
                    mf::project_ordered(p);
                    None
                }
                _ => None,
            };
            if let Some(reason) = bad {
                return Err(AnfisError::DegenerateMf {
                    epoch,
                    input: flat.mf_input[j] + 1,
                    mf: flat.mf_local[j] + 1,
                    reason,
                });
            }
        }
        Ok(())
    }

    /// ∂E/∂θ = Σ_k −2 e_k Σ_r (z_r − o_k)/Σw · ∂w_r/∂μ · ∂μ/∂θ (analytic MF derivatives).
    fn gradient(&mut self) {
        let flat = &self.flat;
        let (n, n_rules, k_r) = (flat.n, flat.n_rules(), flat.per_rule());
        let (n_mf, n_par) = (flat.shapes.len(), flat.params.len());
        let n_cons = flat.cons.len();
        self.grad.fill(0.0);
        let (g_prem, g_cons) = self.grad.split_at_mut(n_par);
        for k in 0..self.trn.data.len() {
            let x = self.trn.data.input(k);
            let o = self.trn.out[k];
            let de_do = -2.0 * (self.trn.data.target(k) - o);
            if !self.hybrid {
                let row = &self.a[k * n_cons..(k + 1) * n_cons];
                for (g, &a) in g_cons.iter_mut().zip(row) {
                    *g += de_do * a;
                }
            }
            let mu = &self.trn.mu[k * n_mf..(k + 1) * n_mf];
            let fac = de_do / self.trn.wsum[k];
            for r in 0..n_rules {
                let z = rule_output(&flat.cons[r * k_r..(r + 1) * k_r], x, flat.linear);
                let g_r = fac * (z - o) * flat.weights[r];
                if g_r == 0.0 {
                    continue;
                }
                let ante = &flat.ante[r * n..(r + 1) * n];
                // Products of the other factors: prefix in `pre`, suffix running.
                let mut run = 1.0;
                for ((f, p), &an) in self.fac.iter_mut().zip(self.pre.iter_mut()).zip(ante) {
                    *f = factor(an, mu);
                    *p = run;
                    run *= *f;
                }
                let mut suf = 1.0;
                for i in (0..n).rev() {
                    let others = self.pre[i] * suf;
                    suf *= self.fac[i];
                    match ante[i] {
                        Ante::Is(j) => self.cmu[j] += g_r * others,
                        Ante::Not(j) => self.cmu[j] -= g_r * others,
                        Ante::DontCare => {}
                    }
                }
            }
            let dmu = &self.trn.dmu[k * n_par..(k + 1) * n_par];
            for j in 0..n_mf {
                let c = core::mem::take(&mut self.cmu[j]);
                if c == 0.0 {
                    continue;
                }
                let range = flat.param_start[j]..flat.param_start[j + 1];
                for (g, d) in g_prem[range.clone()].iter_mut().zip(&dmu[range]) {
                    *g += c * d;
                }
            }
        }
    }

    /// ∂E/∂θ at the current parameters (after [`Learner::evaluate`]): premise first.
    pub(crate) fn gradient_now(&mut self) -> &[f64] {
        self.gradient();
        &self.grad
    }
}
