//! What a trained n-joint map set is worth and what it costs: the error of every element on
//! the checking grid, rules/parameters/counted operations beside it, and §4's margins.

use std::collections::BTreeMap;

use fuzzymap_fis::{Evaluator, NoFirePolicy};
use fuzzymap_real::{Counted, OpCounts};
use nalgebra::DMatrix;

use crate::cost::MapCost;
use crate::error::{MappingError, Result};
use crate::nd::element::{NdElement, NdMatrix};
use crate::nd::mapset::{NdElementValue, NdMapSet};
use crate::nd::model::NdExact;
use crate::nd::train::NdTrainingSummary;

/// The error of one element over a set of points.
///
/// | Field | Unit | Meaning |
/// |---|---|---|
/// | `max_abs_error` | element's | max \|mapped − exact\| |
/// | `rms_error` | element's | √(mean (mapped − exact)²) |
/// | `max_rel_error`, `rms_rel_error` | – | both over the element's range (NaN for an element whose range is ≤ 1e-12 of its matrix's largest element) |
/// | `range` | element's | max − min of the exact element |
/// | `worst_q` | rad | the joint state of the largest error |
/// | `no_fire` | – | points where the map fired no rule |
#[derive(Debug, Clone, PartialEq)]
pub struct NdErrorStats {
    /// Maximum absolute error.
    pub max_abs_error: f64,
    /// RMS error.
    pub rms_error: f64,
    /// Maximum error over the range.
    pub max_rel_error: f64,
    /// RMS error over the range.
    pub rms_rel_error: f64,
    /// Range of the exact element.
    pub range: f64,
    /// Where the error is largest.
    pub worst_q: Vec<f64>,
    /// Points where no rule fired.
    pub no_fire: usize,
}

/// Accumulates one element's errors.
#[derive(Debug, Clone)]
struct Acc {
    max: f64,
    sq: f64,
    lo: f64,
    hi: f64,
    n: usize,
    worst: Vec<f64>,
    no_fire: usize,
}

impl Acc {
    fn new() -> Self {
        Acc {
            max: -1.0,
            sq: 0.0,
            lo: f64::INFINITY,
            hi: f64::NEG_INFINITY,
            n: 0,
            worst: Vec::new(),
            no_fire: 0,
        }
    }
    fn push(&mut self, mapped: f64, exact: f64, q: &[f64], no_fire: bool) {
        let e = (mapped - exact).abs();
        if e > self.max || e.is_nan() {
            self.max = if e.is_nan() { f64::INFINITY } else { e };
            self.worst = q.to_vec();
        }
        self.sq += e * e;
        self.lo = self.lo.min(exact);
        self.hi = self.hi.max(exact);
        self.n += 1;
        self.no_fire += usize::from(no_fire);
    }
    /// `scale`: the largest |element| of the element's matrix over the points.
    fn finish(self, scale: f64) -> NdErrorStats {
        let rms = (self.sq / self.n.max(1) as f64).sqrt();
        let range = self.hi - self.lo;
        let max = self.max.max(0.0);
        // An element constant to rounding (range ≤ 1e-12 of its matrix's largest element) has
        // no relative error.
        let rel = |v: f64| {
            if range > 1e-12 * scale {
                v / range
            } else {
                f64::NAN
            }
        };
        NdErrorStats {
            max_abs_error: max,
            rms_error: rms,
            max_rel_error: rel(max),
            rms_rel_error: rel(rms),
            range,
            worst_q: self.worst,
            no_fire: self.no_fire,
        }
    }
}

/// The error of every element of the mapped Jᵀ, B J⁻¹ (and g) that `set` gives, over exact
/// points (for structured sets: the rebuilt matrices), by element `jt_ij`, `bjinv_ij`, `g_i`.
///
/// # Errors
/// [`MappingError::Fis`].
pub fn nd_matrix_errors(
    set: &NdMapSet,
    points: &[NdExact],
) -> Result<BTreeMap<NdElement, NdErrorStats>> {
    let n = set.joints;
    let mut elements = NdElement::all(NdMatrix::Jt, n, set.task.dimension());
    elements.extend(NdElement::all(NdMatrix::BJinv, n, set.task.dimension()));
    if set.maps_gravity() {
        elements.extend(NdElement::all(NdMatrix::Gravity, n, 1));
    }
    let evs = set.evaluators::<f64>()?;
    let mut acc = vec![Acc::new(); elements.len()];
    for e in points {
        let m = set.mapped_with(&evs, &e.q, &e.p)?;
        let values = m.jt.iter().chain(&m.bjinv).chain(&m.g);
        for ((a, el), &v) in acc.iter_mut().zip(&elements).zip(values) {
            a.push(v, el.of(e), &e.q, m.no_fire > 0);
        }
    }
    let scale = |m: NdMatrix| {
        elements
            .iter()
            .zip(&acc)
            .filter(|(e, _)| e.matrix == m)
            .fold(0.0_f64, |s, (_, a)| s.max(a.hi.abs()).max(a.lo.abs()))
    };
    let scales: Vec<f64> = elements.iter().map(|e| scale(e.matrix)).collect();
    Ok(elements
        .into_iter()
        .zip(acc.into_iter().zip(scales).map(|(a, s)| a.finish(s)))
        .collect())
}

/// The counted cost of each element of `set` (mean over `points`; constants cost nothing) and
/// of one whole evaluation of the set as a controller step needs it (inputs, maps, the
/// rotation of structured sets), counted by running the code on [`Counted`].
///
/// # Errors
/// [`MappingError::Fis`].
pub fn nd_costs(set: &NdMapSet, points: &[NdExact]) -> Result<(Vec<MapCost>, MapCost)> {
    let evs = set.evaluators::<Counted>()?;
    let to_counted = |v: &[f64]| v.iter().map(|&x| Counted(x)).collect::<Vec<_>>();
    let mut per = vec![OpCounts::default(); set.elements.len()];
    let mut step = OpCounts::default();
    for e in points {
        let (q, p) = (to_counted(&e.q), to_counted(&e.p));
        for (k, (el, ev)) in set.elements.iter().zip(&evs).enumerate() {
            let Some(ev) = ev else { continue };
            let x: Vec<Counted> = el
                .inputs
                .iter()
                .map(|i| Counted(i.value(&e.q, &e.p)))
                .collect();
            OpCounts::reset();
            ev.evaluate(&x, &mut [Counted(0.0)], NoFirePolicy::Midpoint)
                .map_err(|source| MappingError::Fis {
                    setup: "nd".into(),
                    element: el.element.to_string(),
                    source,
                })?;
            add(&mut per[k], OpCounts::read());
        }
        OpCounts::reset();
        set.mapped_with(&evs, &q, &p)?;
        add(&mut step, OpCounts::read());
    }
    let n = points.len().max(1) as u64;
    let costs = set
        .elements
        .iter()
        .zip(&per)
        .map(|(el, c)| {
            let (rules, params) = match &el.value {
                NdElementValue::Map(ev) => structure_size(ev),
                NdElementValue::Constant(_) => (0, 1),
            };
            mean_cost(rules, params, c, n)
        })
        .collect::<Vec<_>>();
    let total = costs.iter().fold(MapCost::default(), |a, &c| a + c);
    Ok((costs, mean_cost(total.rules, total.params, &step, n)))
}

fn add(a: &mut OpCounts, c: OpCounts) {
    a.additions += c.additions;
    a.multiplications += c.multiplications;
    a.divisions += c.divisions;
    a.transcendentals += c.transcendentals;
    a.comparisons += c.comparisons;
}

fn mean_cost(rules: usize, params: usize, c: &OpCounts, n: u64) -> MapCost {
    let mean = |v: u64| v.div_ceil(n);
    MapCost {
        rules,
        params,
        flops: mean(c.additions + c.multiplications),
        divisions: mean(c.divisions),
        transcendentals: mean(c.transcendentals),
        comparisons: mean(c.comparisons),
    }
}

fn structure_size(ev: &Evaluator<f64>) -> (usize, usize) {
    let fis = ev.fis();
    let premise: usize = fis
        .inputs
        .iter()
        .flat_map(|v| &v.terms)
        .map(|t| t.mf.params().len())
        .sum();
    let consequent: usize = fis
        .outputs
        .iter()
        .flat_map(|o| &o.terms)
        .map(|t| match &t.consequent {
            fuzzymap_fis::Consequent::Constant(_) => 1,
            fuzzymap_fis::Consequent::Linear(p) => p.len(),
        })
        .sum();
    (fis.rules.len(), premise + consequent)
}

/// §4's margin of one mapped matrix over a set of points.
///
/// | Field | Unit | Meaning |
/// |---|---|---|
/// | `matrix` | – | `Jt` (Ψ2, Eq. 13) or `BJinv` (Ψ1, Eq. 12) |
/// | `min_eig` | – | min over the points of λ_min(sym(I + Ψ)); > 0 means Ψ > −I holds |
/// | `worst_q` | rad | where it is smallest |
/// | `points` | – | points checked |
#[derive(Debug, Clone, PartialEq)]
pub struct NdMargin {
    /// Which matrix.
    pub matrix: NdMatrix,
    /// Smallest eigenvalue of sym(I + Ψ).
    pub min_eig: f64,
    /// Where.
    pub worst_q: Vec<f64>,
    /// Points checked.
    pub points: usize,
}

impl NdMargin {
    /// True when Ψ > −I at every point checked.
    pub fn holds(&self) -> bool {
        self.min_eig > 0.0
    }
}

/// λ_min(sym(exact⁻¹ · mapped)) for N × N row-major `mapped` (I + Ψ, Eq. 12–13).
fn margin_at(exact: &DMatrix<f64>, mapped: &[f64], q: &[f64], name: &'static str) -> Result<f64> {
    let n = exact.nrows();
    let inv = exact
        .clone()
        .try_inverse()
        .ok_or_else(|| MappingError::SingularAtState {
            matrix: name,
            q: q.to_vec(),
        })?;
    let m = DMatrix::from_row_slice(n, n, mapped);
    let ipsi = inv * m;
    let sym = (&ipsi + ipsi.transpose()) * 0.5;
    let e = sym.symmetric_eigenvalues().min();
    Ok(if e.is_nan() { f64::NEG_INFINITY } else { e })
}

/// The margins of the mapped Jᵀ (Ψ2) and B J⁻¹ (Ψ1) of `set` over exact `points` (a sampled
/// n-dimensional domain, or the states along a trajectory); empty for no points.
///
/// # Errors
/// [`MappingError::Fis`], [`MappingError::SingularAtState`].
pub fn nd_margins(set: &NdMapSet, points: &[NdExact]) -> Result<Vec<NdMargin>> {
    let evs = set.evaluators::<f64>()?;
    let mut out: Vec<NdMargin> = Vec::new();
    for e in points {
        let m = set.mapped_with(&evs, &e.q, &e.p)?;
        let pairs = [
            (NdMatrix::Jt, &e.jt, &m.jt, "Jᵀ"),
            (NdMatrix::BJinv, &e.bjinv, &m.bjinv, "B J⁻¹"),
        ];
        for (k, (matrix, exact, mapped, name)) in pairs.into_iter().enumerate() {
            let v = margin_at(exact, mapped, &e.q, name)?;
            match out.get_mut(k) {
                None => out.push(NdMargin {
                    matrix,
                    min_eig: v,
                    worst_q: e.q.clone(),
                    points: 1,
                }),
                Some(b) => {
                    b.points += 1;
                    if v < b.min_eig {
                        b.min_eig = v;
                        b.worst_q = e.q.clone();
                    }
                }
            }
        }
    }
    Ok(out)
}

/// One element's line of the cost/error table: its map, what it costs, how it trained.
#[derive(Debug, Clone, PartialEq)]
pub struct NdElementReport {
    /// The element.
    pub element: NdElement,
    /// Input names (empty for a constant).
    pub inputs: Vec<String>,
    /// Cost of one evaluation.
    pub cost: MapCost,
    /// How it trained.
    pub training: NdTrainingSummary,
}
