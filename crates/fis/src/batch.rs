//! Column-batched evaluation: many rows at once, one membership function over a whole column
//! of inputs at a time, so the degrees, the rule products and the sums run in tight loops
//! over [`BATCH_ROWS`] rows that the compiler can vectorise (the bell and Gaussian MFs, whose per-row
//! cost dominates [`crate::Evaluator`] on dense grids).
//!
//! Method: for a block of rows held column by column (`cols[i·BATCH_ROWS + r]` is input i of row
//! r), every MF's degree over the block is computed once into a table; each rule's firing
//! strength is the product of its antecedents' degree columns (input order) times the rule
//! weight; Σ w and Σ w z accumulate rule by rule. Per row these are the operations of
//! [`Fis::evaluate`] in the same order, so the outputs are bit-identical to it (MATLAB's
//! formulas; the MATLAB conformance sets hold to 1e-12 through either).
//!
//! Only AND rules with the product t-norm and no NOT are batched ([`BatchEvaluator::new`]
//! returns `None` otherwise: OR rules, `min`, negated antecedents take the row path).

use alloc::vec;
use alloc::vec::Vec;

use fuzzymap_real::Real;

use crate::eval::{finish, NoFirePolicy};
use crate::mf::{gaussmf, gbellmf};
use crate::model::{AndMethod, Connection, Consequent, Defuzz, Fis, MembershipFn};
use crate::FisError;

/// Rows per block: the column buffers a caller fills hold `BATCH_ROWS` values per input.
pub const BATCH_ROWS: usize = 128;

/// One rule, flattened: the degree-table rows of its antecedents and its consequents.
#[derive(Debug, Clone)]
struct BatchRule<R> {
    /// Index into the degree table (one per MF of every input) of each antecedent, in input
    /// order; don't-care antecedents are left out (× 1 is exact).
    degrees: Vec<usize>,
    weight: R,
    /// Per output: None (code 0, no output), or the consequent's index.
    outputs: Vec<Option<usize>>,
}

/// A system prepared for [`BatchEvaluator::evaluate_block`].
#[derive(Debug, Clone)]
pub struct BatchEvaluator<R> {
    /// Every MF of every input, in order, with its input.
    mfs: Vec<(usize, MembershipFn<R>)>,
    rules: Vec<BatchRule<R>>,
    /// Per output, its consequents: the linear coefficients `[p1 … pn r]` (constant: `[r]`).
    consequents: Vec<Vec<Vec<R>>>,
    defuzz: Defuzz,
    midpoints: Vec<R>,
    num_inputs: usize,
}

impl<R: Real> BatchEvaluator<R> {
    /// Prepares `fis` (validated by [`Fis::validate`] or [`crate::Evaluator::new`]), or `None`
    /// when it has an OR rule, the `min` t-norm, a negated antecedent or a malformed rule.
    pub fn new(fis: &Fis<R>) -> Option<Self> {
        let mut offsets = Vec::with_capacity(fis.inputs.len());
        let mut mfs = Vec::new();
        for (i, v) in fis.inputs.iter().enumerate() {
            offsets.push(mfs.len());
            mfs.extend(v.terms.iter().map(|t| (i, t.mf.clone())));
        }
        if fis.and_method != AndMethod::Prod {
            return None;
        }
        let mut rules = Vec::with_capacity(fis.rules.len());
        for rule in &fis.rules {
            if rule.connection != Connection::And
                || rule.antecedent.len() != fis.inputs.len()
                || rule.consequent.len() != fis.outputs.len()
            {
                return None;
            }
            let mut degrees = Vec::with_capacity(rule.antecedent.len());
            for (i, &code) in rule.antecedent.iter().enumerate() {
                let n = fis.inputs[i].terms.len();
                match usize::try_from(code) {
                    Ok(0) => {}
                    Ok(k) if k <= n => degrees.push(offsets[i] + k - 1),
                    _ => return None,
                }
            }
            let mut outputs = Vec::with_capacity(rule.consequent.len());
            for (k, &code) in rule.consequent.iter().enumerate() {
                match usize::try_from(code) {
                    Ok(0) => outputs.push(None),
                    Ok(c) if c <= fis.outputs[k].terms.len() => outputs.push(Some(c - 1)),
                    _ => return None,
                }
            }
            rules.push(BatchRule {
                degrees,
                weight: rule.weight,
                outputs,
            });
        }
        let n = fis.inputs.len();
        let mut consequents = Vec::with_capacity(fis.outputs.len());
        for o in &fis.outputs {
            let mut terms = Vec::with_capacity(o.terms.len());
            for t in &o.terms {
                match &t.consequent {
                    Consequent::Constant(r) => terms.push(vec![*r]),
                    Consequent::Linear(p) if p.len() == n + 1 => terms.push(p.clone()),
                    Consequent::Linear(_) => return None,
                }
            }
            consequents.push(terms);
        }
        let two = R::from_f64(2.0);
        Some(Self {
            mfs,
            rules,
            consequents,
            defuzz: fis.defuzz,
            midpoints: fis
                .outputs
                .iter()
                .map(|o| (o.range[0] + o.range[1]) / two)
                .collect(),
            num_inputs: n,
        })
    }

    /// Number of input variables.
    pub fn num_inputs(&self) -> usize {
        self.num_inputs
    }

    /// Number of output variables.
    pub fn num_outputs(&self) -> usize {
        self.midpoints.len()
    }

    /// Evaluates `rows` ≤ [`BATCH_ROWS`] rows held column by column in `cols` (`cols[i·BATCH_ROWS + r]`
    /// is input i of row r; length `num_inputs · BATCH_ROWS`) into `out` (row-major, `rows ·
    /// num_outputs`), with [`Fis::evaluate`]'s semantics and numbers.
    ///
    /// # Errors
    /// A wrong buffer length ([`FisError::InputCount`], [`FisError::OutputCount`]; row 0; also
    /// `rows` > [`BATCH_ROWS`]), or, with
    /// [`NoFirePolicy::Error`], the first row (0-based, within the block) where no rule fired
    /// and [`FisError::NoRuleFired`].
    pub fn evaluate_block(
        &self,
        cols: &[R],
        rows: usize,
        out: &mut [R],
        policy: NoFirePolicy,
    ) -> Result<(), (usize, FisError)> {
        let m = self.num_outputs();
        if rows > BATCH_ROWS || cols.len() != self.num_inputs * BATCH_ROWS {
            let found = cols.len() / BATCH_ROWS;
            let expected = self.num_inputs;
            return Err((0, FisError::InputCount { expected, found }));
        }
        if out.len() != rows * m {
            let found = out.len() / rows.max(1);
            return Err((0, FisError::OutputCount { expected: m, found }));
        }
        let mut degree = vec![R::ZERO; self.mfs.len() * BATCH_ROWS];
        for (d, (i, mf)) in degree.chunks_exact_mut(BATCH_ROWS).zip(&self.mfs) {
            let x = &cols[i * BATCH_ROWS..i * BATCH_ROWS + rows];
            column(mf, x, &mut d[..rows]);
        }
        let mut den = [R::ZERO; BATCH_ROWS];
        let mut num = vec![R::ZERO; m * BATCH_ROWS];
        let mut w = [R::ZERO; BATCH_ROWS];
        let mut z = [R::ZERO; BATCH_ROWS];
        for rule in &self.rules {
            w[..rows].fill(R::ONE);
            for (n, &d) in rule.degrees.iter().enumerate() {
                let col = &degree[d * BATCH_ROWS..d * BATCH_ROWS + rows];
                if n == 0 {
                    w[..rows].copy_from_slice(col);
                } else {
                    for (wr, &mu) in w[..rows].iter_mut().zip(col) {
                        *wr *= mu;
                    }
                }
            }
            for wr in &mut w[..rows] {
                *wr *= rule.weight;
            }
            for (dr, &wr) in den[..rows].iter_mut().zip(&w[..rows]) {
                *dr += wr;
            }
            for (k, c) in rule.outputs.iter().enumerate() {
                let Some(c) = *c else { continue };
                let p = &self.consequents[k][c];
                self.consequent(p, cols, &mut z[..rows]);
                let acc = &mut num[k * BATCH_ROWS..k * BATCH_ROWS + rows];
                for ((a, &wr), &zr) in acc.iter_mut().zip(&w[..rows]).zip(&z[..rows]) {
                    *a += wr * zr;
                }
            }
        }
        let mut y = vec![R::ZERO; m];
        for (r, o) in out.chunks_exact_mut(m.max(1)).take(rows).enumerate() {
            for (k, yk) in y.iter_mut().enumerate() {
                *yk = num[k * BATCH_ROWS + r];
            }
            finish(&mut y, den[r], self.defuzz, policy, |k| self.midpoints[k])
                .map_err(|e| (r, e))?;
            o.copy_from_slice(&y);
        }
        Ok(())
    }

    /// z = Σ p_i x_i + r (MATLAB's order, as [`crate::eval`]'s `linear`) or the constant, over
    /// the block.
    fn consequent(&self, p: &[R], cols: &[R], z: &mut [R]) {
        let rows = z.len();
        if p.len() == 1 {
            z.fill(p[0]);
            return;
        }
        z.fill(R::ZERO);
        for (i, &pi) in p.iter().take(self.num_inputs).enumerate() {
            let x = &cols[i * BATCH_ROWS..i * BATCH_ROWS + rows];
            for (zr, &xr) in z.iter_mut().zip(x) {
                *zr += pi * xr;
            }
        }
        let r = p[self.num_inputs];
        for zr in z.iter_mut() {
            *zr += r;
        }
    }
}

/// The degrees of `mf` over the column `x`: the bell and Gaussian MFs in their own loops (no
/// per-row dispatch), the others through [`MembershipFn::eval`].
fn column<R: Real>(mf: &MembershipFn<R>, x: &[R], d: &mut [R]) {
    match *mf {
        // b = 1 or 2 (genfis1's default): `gbellmf`'s t^b is t or t·t there (its `powi`), with
        // no branch, so the loop vectorises.
        MembershipFn::Gbellmf([a, b, c]) if b == R::ONE || b == R::from_f64(2.0) => {
            let square = b != R::ONE;
            for (dr, &xr) in d.iter_mut().zip(x) {
                let u = (xr - c) / a;
                let t = u * u;
                let p = if square { t * t } else { t };
                *dr = R::ONE / (R::ONE + p);
            }
        }
        MembershipFn::Gbellmf([a, b, c]) => {
            for (dr, &xr) in d.iter_mut().zip(x) {
                *dr = gbellmf(xr, a, b, c);
            }
        }
        MembershipFn::Gaussmf([s, c]) => {
            for (dr, &xr) in d.iter_mut().zip(x) {
                *dr = gaussmf(xr, s, c);
            }
        }
        ref other => {
            for (dr, &xr) in d.iter_mut().zip(x) {
                *dr = other.eval(xr);
            }
        }
    }
}
