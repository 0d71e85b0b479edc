//! The compiled fast path for grid-partitioned systems (the paper's fuzzy maps).
//!
//! Method: every trimf input's real line is cut at the vertices into segments; in each
//! segment only a fixed, precomputed set of MFs can be non-zero (for ordered, overlapping
//! MFs at most two). An evaluation locates each input's segment by binary search, computes
//! only the active degrees, and visits only the rule combinations they span, reading the
//! consequents from a table indexed by the combination (last input varying fastest). Inputs
//! with other MF types (gbellmf, gaussmf, …, never exactly zero) are "dense": all their MFs
//! are active, and the path saves only the rule decoding. With the rules in grid order the
//! sums run in the same order as in [`Fis::evaluate`], so both paths give bit-identical
//! results, except on the specialised kernels of `kernel.rs` (one or two trimf inputs, the
//! paper's low-cost and structured maps): they multiply by reciprocals precomputed at compile
//! time instead of dividing, and differ from [`Fis::evaluate`] by a few ulps; and gbellmf with a
//! non-integer b (the trained accurate maps), raised as exp(b ln t) instead of `powf`.

use alloc::vec;
use alloc::vec::Vec;

use fuzzymap_real::Real;

use crate::baked::BakedDenseMf;
use crate::error::{FisError, Result};
use crate::eval::{finish, Firing, NoFirePolicy};
use crate::grid_kernel::{dense_degrees, grid_segment, grid_sums, piece_degrees, GridSums};
use crate::kernel::{AnyLine, Kernel, PieceSpec};
use crate::model::{AndMethod, Connection, Consequent, Defuzz, Fis, MembershipFn};

/// Most inputs the compiled path handles.
pub const MAX_GRID_INPUTS: usize = 8;
/// Most MFs of one trimf input that may be non-zero at the same x.
pub const MAX_ACTIVE: usize = 4;
/// Most active MFs over all inputs together (a dense input counts all its MFs).
const MAX_TOTAL_ACTIVE: usize = 32;
/// Most rule combinations (size of the consequent table).
const MAX_COMBINATIONS: usize = 1 << 20;

/// How one active trimf is computed inside a segment: within a segment each trimf is a
/// single edge, and that edge's formula is exactly the value `trimf` returns there.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Edge {
    /// (x − a) / (b − a).
    Rising,
    /// (c − x) / (c − b).
    Falling,
    /// Degenerate (a right shoulder ending at the segment start, a point MF): full `trimf`.
    Full,
}

/// An active MF of a segment.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Piece<R> {
    pub(crate) edge: Edge,
    /// a (rising) or c (falling).
    pub(crate) p: R,
    /// +1 (rising) or −1 (falling): μ = ((x − p) · s) / d, where (x − c) · (−1) is exactly
    /// c − x (IEEE subtraction rounds symmetrically), so no branch on the edge is needed.
    pub(crate) s: R,
    /// b − a (rising) or c − b (falling), exactly as `trimf` computes it.
    pub(crate) d: R,
    /// The trimf parameters, for [`Edge::Full`].
    pub(crate) abc: [R; 3],
    /// MF index × stride: the MF's offset in the combination index.
    pub(crate) off: usize,
    /// The MF's index (None for padding).
    mf: Option<usize>,
}

/// The MFs that may be non-zero in one segment of a trimf input's line.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Segment<R> {
    pub(crate) len: u8,
    pub(crate) piece: [Piece<R>; MAX_ACTIVE],
}

impl<R: Real> Segment<R> {
    /// The pieces of the segment [lo, hi) of a line of trimf MFs `tri` (`lo` None: the
    /// segment before the first vertex, where no MF is non-zero).
    fn new(tri: &[[R; 3]], lo: Option<R>, hi: Option<R>, stride: usize) -> Result<Self> {
        let empty = Piece {
            edge: Edge::Full,
            p: R::ZERO,
            s: R::ONE,
            d: R::ONE,
            abc: [R::ZERO; 3],
            off: 0,
            mf: None,
        };
        let mut seg = Segment {
            len: 0,
            piece: [empty; MAX_ACTIVE],
        };
        let Some(lo) = lo else {
            return Ok(seg);
        };
        for (m, &[a, b, c]) in tri.iter().enumerate() {
            // An MF can be non-zero in [lo, hi) iff a <= lo and either c > lo, or c == lo
            // with a right shoulder (b == c, value 1 at x = c).
            if !(a <= lo && (c > lo || (c == lo && b == c))) {
                continue;
            }
            let slot = seg
                .piece
                .get_mut(seg.len as usize)
                .ok_or(not_compilable("more than 4 MFs of one input overlap"))?;
            // In [lo, hi) with a <= lo < c: hi <= b means the rising edge (b is a vertex, so
            // the segment lies on one side of it), lo >= b falling.
            let (edge, p, d) = if c == lo || a == c {
                (Edge::Full, R::ZERO, R::ONE)
            } else if hi.is_some_and(|h| h <= b) {
                (Edge::Rising, a, b - a)
            } else {
                (Edge::Falling, c, c - b)
            };
            *slot = Piece {
                s: match edge {
                    Edge::Falling => -R::ONE,
                    _ => R::ONE,
                },
                edge,
                p,
                d,
                abc: [a, b, c],
                off: m * stride,
                mf: Some(m),
            };
            seg.len += 1;
        }
        Ok(seg)
    }

    /// Pads every segment to the same number of pieces with exact zeros (s = 0): the loops
    /// then have a fixed trip count (no mispredicted exits), and a zero degree adds exactly
    /// nothing to Σ w and Σ w z (finite inputs; others take the general path). Returns that
    /// number, the most MFs active at once.
    fn pad(segments: &mut [Self]) -> usize {
        let max_active = segments.iter().map(|s| s.len as usize).max().unwrap_or(0);
        for seg in segments {
            for pc in &mut seg.piece[seg.len as usize..max_active] {
                *pc = Piece {
                    edge: Edge::Rising,
                    p: R::ZERO,
                    s: R::ZERO,
                    d: R::ONE,
                    abc: [R::ZERO; 3],
                    off: 0,
                    mf: None,
                };
            }
            seg.len = max_active as u8;
        }
        max_active
    }
}

/// How an input finds its active MFs.
#[derive(Debug, Clone)]
pub(crate) enum Active<R> {
    /// trimf `[a b c]` per MF; sorted distinct vertices (segment j is
    /// [breaks[j−1], breaks[j])); breaks.len() + 1 segments.
    Segments {
        breaks: Vec<R>,
        segments: Vec<Segment<R>>,
    },
    /// Every MF is active.
    Dense(Vec<DenseMf<R>>),
    /// Every MF is active and a gbellmf with b = 2 (`a` and `c` per MF): a straight loop
    /// the compiler vectorises.
    Bell2 { a: Vec<R>, c: Vec<R> },
}

/// Whether `gbellmf` raises to `b` by repeated multiplication (an integer in 0..=16).
fn small_integer<R: Real>(b: R) -> bool {
    let bf = b.to_f64();
    (0.0..=16.0).contains(&bf) && (bf as u32) as f64 - bf == 0.0
}

/// An MF of a dense input: the baked map's type, so both paths share one `eval`
/// (`grid_kernel.rs`): gbellmf with b = 2 (grid-initialised ANFIS maps) as
/// 1 / (1 + (((x−c)/a)²)²), the very operations `gbellmf` performs for b = 2; gbellmf with any
/// other b > 0 (trained maps) as 1 / (1 + exp(b · ln(((x−c)/a)²))), t^b as exp(b ln t) instead
/// of `powf` (a few ulps apart; t = 0 gives exp(−∞) = 0 and μ = 1 exactly as `powf` does);
/// any other MF as itself.
pub(crate) type DenseMf<R> = BakedDenseMf<R>;

impl<R: Real> BakedDenseMf<R> {
    /// The dense form of `mf`.
    pub(crate) fn new(mf: &MembershipFn<R>) -> Self {
        match *mf {
            MembershipFn::Gbellmf([a, b, c]) if b == R::from_f64(2.0) => Self::Bell2 { a, c },
            // Small integer b: `gbellmf` multiplies (no transcendental); keep it.
            MembershipFn::Gbellmf([a, b, c]) if b > R::ZERO && !small_integer(b) => {
                Self::BellExp { a, b, c }
            }
            _ => Self::Any(mf.clone()),
        }
    }
}

/// One input of a compiled grid.
#[derive(Debug, Clone)]
pub(crate) struct GridInput<R> {
    pub(crate) active: Active<R>,
    /// Step of this input's MF index in the combination index.
    pub(crate) stride: usize,
    /// The most MFs active at once.
    pub(crate) max_active: usize,
}

fn not_compilable(reason: &'static str) -> FisError {
    FisError::NotCompilable { reason }
}

impl<R: Real> GridInput<R> {
    fn dense(mfs: &[MembershipFn<R>]) -> Active<R> {
        let dense: Vec<DenseMf<R>> = mfs.iter().map(DenseMf::new).collect();
        let bell: Option<(Vec<R>, Vec<R>)> = dense
            .iter()
            .map(|d| match d {
                DenseMf::Bell2 { a, c } => Some((*a, *c)),
                DenseMf::BellExp { .. } | DenseMf::Any(_) => None,
            })
            .collect();
        match bell {
            Some((a, c)) => Active::Bell2 { a, c },
            None => Active::Dense(dense),
        }
    }

    fn new(mfs: &[MembershipFn<R>], stride: usize) -> Result<Self> {
        let tri: Option<Vec<[R; 3]>> = mfs
            .iter()
            .map(|m| match m {
                MembershipFn::Trimf(p) => Some(*p),
                _ => None,
            })
            .collect();
        let Some(tri) = tri else {
            return Ok(Self {
                max_active: mfs.len(),
                active: Self::dense(mfs),
                stride,
            });
        };
        let mut breaks: Vec<R> = tri.iter().flat_map(|p| p.iter().copied()).collect();
        breaks.sort_by(|a, b| a.partial_cmp(b).unwrap_or(core::cmp::Ordering::Equal));
        breaks.dedup_by(|a, b| a == b);
        let mut segments = Vec::with_capacity(breaks.len() + 1);
        for j in 0..=breaks.len() {
            let lo = j.checked_sub(1).and_then(|k| breaks.get(k)).copied();
            let hi = breaks.get(j).copied();
            segments.push(Segment::new(&tri, lo, hi, stride)?);
        }
        let max_active = Segment::pad(&mut segments);
        Ok(Self {
            active: Active::Segments { breaks, segments },
            stride,
            max_active,
        })
    }

    /// This input as a [`AnyLine`] of the specialised kernels (trimf inputs only).
    fn line(&self, mfs: &[MembershipFn<R>]) -> Option<AnyLine<R>> {
        let Active::Segments { breaks, segments } = &self.active else {
            return None;
        };
        let abc: Vec<[R; 3]> = mfs
            .iter()
            .map(|m| match m {
                MembershipFn::Trimf(p) => Some(*p),
                _ => None,
            })
            .collect::<Option<_>>()?;
        let specs: Vec<Vec<PieceSpec>> = segments
            .iter()
            .map(|seg| {
                seg.piece[..seg.len as usize]
                    .iter()
                    .filter_map(|pc| {
                        pc.mf.map(|mf| PieceSpec {
                            mf,
                            off: pc.off,
                            rising: matches!(pc.edge, Edge::Rising),
                            degenerate: matches!(pc.edge, Edge::Full),
                        })
                    })
                    .collect()
            })
            .collect();
        AnyLine::new(breaks.clone(), abc, &specs, self.max_active)
    }

    /// Writes the active degrees μ and their combination offsets into `mu`/`off`; returns
    /// how many.
    #[inline]
    fn degrees(&self, x: R, mu: &mut [R], off: &mut [usize]) -> usize {
        match &self.active {
            Active::Segments { breaks, segments } => {
                let j = grid_segment(breaks, x);
                let Some(seg) = segments.get(j) else {
                    return 0;
                };
                let pieces = &seg.piece[..seg.len as usize];
                let piece = |pc: &Piece<R>| {
                    let full = matches!(pc.edge, Edge::Full);
                    (full, [pc.p, pc.s, pc.d], pc.abc, pc.off)
                };
                piece_degrees(pieces, piece, x, mu, off)
            }
            Active::Bell2 { a, c } => {
                let k = a.len().min(c.len()).min(mu.len()).min(off.len());
                for ((slot, &a), &c) in mu[..k].iter_mut().zip(&a[..k]).zip(&c[..k]) {
                    let u = (x - c) / a;
                    let t = u * u;
                    *slot = R::ONE / (R::ONE + t * t);
                }
                for (m, o) in off[..k].iter_mut().enumerate() {
                    *o = m * self.stride;
                }
                k
            }
            Active::Dense(mfs) => dense_degrees(mfs, self.stride, x, mu, off),
        }
    }
}

/// A grid-partitioned Sugeno system compiled for fast evaluation.
///
/// Applies to: one output; every combination of input MFs present exactly once as a rule (any
/// order, any consequent code incl. 0 and shared output MFs); AND rules with `prod` (any
/// connection for one input); all weights 1; constant and/or linear output MFs; at most
/// [`MAX_GRID_INPUTS`] inputs. trimf inputs (at most [`MAX_ACTIVE`] MFs overlapping at any
/// x) are evaluated through their active MFs only; inputs of other MF types have all their MFs
/// active (at most 32 active MFs over all inputs). Gives the same numbers as
/// [`Fis::evaluate`] and allocates nothing per evaluation.
///
/// **Rounding.** Systems of one or two trimf inputs (at most 4, resp. 3, MFs overlapping)
/// take a specialised kernel: fixed-size state, unrolled rule combinations, and each degree
/// computed as (x − a)·(1/(b − a)) or (x − c)·(−1/(c − b)) with the reciprocal precomputed at
/// compile time, so one evaluation performs a single division (Σ w z / Σ w). Its results
/// differ from MATLAB's divisions in [`Fis::evaluate`] (the reference) by a few ulps (the
/// conformance sets agree within 1e-12 relative in f64); segments with degenerate pieces
/// (shoulder end points, point MFs) use the full `trimf` and stay exact. A gbellmf with a
/// non-integer b > 0 computes t^b as exp(b · ln t), once per MF (a transcendental pair instead
/// of `powf`, which the software `libm` computes several times slower; a few ulps apart).
/// Every other layout is bit-identical to [`Fis::evaluate`] when the rules are in grid order
/// (last input varying fastest).
#[derive(Debug, Clone)]
pub struct CompiledGrid<R> {
    pub(crate) inputs: Vec<GridInput<R>>,
    /// Per combination: `[c]` (constant mode) or `[p1 … pn r]` (linear mode).
    pub(crate) table: Vec<R>,
    /// Coefficients per combination: 1 or n + 1.
    pub(crate) width: usize,
    defuzz: Defuzz,
    midpoint: R,
    fis: Fis<R>,
    /// The specialised one- or two-input trimf kernel, when it applies.
    pub(crate) kernel: Option<Kernel<R>>,
}

impl<R: Real> CompiledGrid<R> {
    /// Compiles `fis` (which must be valid and of the form described on the type).
    ///
    /// # Errors
    /// [`Fis::validate`]'s errors, and [`FisError::NotCompilable`] with the reason when the
    /// system is not of the compiled form (then use [`Fis::evaluate`], or [`crate::Evaluator`]
    /// which chooses).
    pub fn compile(fis: &Fis<R>) -> Result<Self> {
        fis.validate()?;
        if fis.outputs.len() != 1 {
            return Err(not_compilable("more than one output"));
        }
        let combos = Self::combinations(fis)?;
        let mut inputs = Vec::with_capacity(fis.inputs.len());
        let mut stride = combos;
        for v in &fis.inputs {
            stride /= v.terms.len();
            let mfs: Vec<MembershipFn<R>> = v.terms.iter().map(|t| t.mf.clone()).collect();
            inputs.push(GridInput::new(&mfs, stride)?);
        }
        if inputs.iter().map(|g| g.max_active).sum::<usize>() > MAX_TOTAL_ACTIVE {
            return Err(not_compilable("more than 32 MFs active at once"));
        }
        let (table, width) = Self::table(fis, &inputs, combos)?;
        let kernel = Self::kernel(fis, &inputs, &table, width);
        Ok(Self {
            inputs,
            table,
            width,
            defuzz: fis.defuzz,
            midpoint: fis.output_midpoint(0),
            fis: fis.clone(),
            kernel,
        })
    }

    /// The number of MF combinations of `fis`'s inputs, which must equal its rule count.
    fn combinations(fis: &Fis<R>) -> Result<usize> {
        if fis.inputs.len() > MAX_GRID_INPUTS {
            return Err(not_compilable("more than 8 inputs"));
        }
        let mut combos = 1usize;
        for v in &fis.inputs {
            if v.terms.is_empty() {
                return Err(not_compilable("an input without MFs"));
            }
            combos = combos
                .checked_mul(v.terms.len())
                .filter(|&c| c <= MAX_COMBINATIONS)
                .ok_or(not_compilable("more than 2^20 rule combinations"))?;
        }
        if fis.rules.len() != combos {
            return Err(not_compilable(
                "the rules are not the full grid (one per MF combination)",
            ));
        }
        Ok(combos)
    }

    /// The consequent table (one row per combination, last input fastest) and its width.
    fn table(fis: &Fis<R>, inputs: &[GridInput<R>], combos: usize) -> Result<(Vec<R>, usize)> {
        let n = inputs.len();
        let out = &fis.outputs[0];
        let all_constant = out
            .terms
            .iter()
            .all(|t| matches!(t.consequent, Consequent::Constant(_)));
        let width = if all_constant { 1 } else { n + 1 };
        let mut table = vec![R::ZERO; combos * width];
        let mut seen = vec![false; combos];
        for rule in &fis.rules {
            if rule.weight != R::ONE {
                return Err(not_compilable("a rule weight other than 1"));
            }
            if n > 1 && (rule.connection != Connection::And || fis.and_method != AndMethod::Prod) {
                return Err(not_compilable("a rule that is not AND with prod"));
            }
            let mut combo = 0;
            for (&code, gi) in rule.antecedent.iter().zip(inputs) {
                if code <= 0 {
                    return Err(not_compilable("a NOT or don't-care antecedent"));
                }
                combo += (code as usize - 1) * gi.stride;
            }
            if core::mem::replace(&mut seen[combo], true) {
                return Err(not_compilable("two rules with the same antecedent"));
            }
            let row = &mut table[combo * width..(combo + 1) * width];
            let code = rule.consequent.first().copied().unwrap_or(0);
            if let Some(t) = usize::try_from(code - 1)
                .ok()
                .and_then(|c| out.terms.get(c))
            {
                match &t.consequent {
                    Consequent::Constant(c) => row[width - 1] = *c,
                    Consequent::Linear(p) => row.copy_from_slice(p),
                }
            }
        }
        Ok((table, width))
    }

    /// The specialised kernel for one or two trimf inputs (None otherwise).
    fn kernel(
        fis: &Fis<R>,
        inputs: &[GridInput<R>],
        table: &[R],
        width: usize,
    ) -> Option<Kernel<R>> {
        let mfs = |i: usize| -> Option<Vec<MembershipFn<R>>> {
            Some(
                fis.inputs
                    .get(i)?
                    .terms
                    .iter()
                    .map(|t| t.mf.clone())
                    .collect(),
            )
        };
        match inputs {
            [g0] => Kernel::one(g0.line(&mfs(0)?)?, table, width),
            [g0, g1] => Kernel::two(g0.line(&mfs(0)?)?, g1.line(&mfs(1)?)?, table, width),
            _ => None,
        }
    }

    /// The system this was compiled from.
    pub fn fis(&self) -> &Fis<R> {
        &self.fis
    }

    /// Number of inputs.
    pub fn num_inputs(&self) -> usize {
        self.inputs.len()
    }

    /// Evaluates like [`Fis::evaluate`] (same arguments, units and result), visiting only the
    /// rules whose MFs are active. A non-finite input (NaN, ±∞) is handed to the general
    /// path.
    ///
    /// # Errors
    /// Wrong slice lengths; [`FisError::NoRuleFired`] with [`NoFirePolicy::Error`].
    #[inline]
    pub fn evaluate(
        &self,
        inputs: &[R],
        outputs: &mut [R],
        policy: NoFirePolicy,
    ) -> Result<Firing> {
        let n = self.inputs.len();
        if inputs.len() != n {
            return Err(FisError::InputCount {
                expected: n,
                found: inputs.len(),
            });
        }
        let [out] = outputs else {
            return Err(FisError::OutputCount {
                expected: 1,
                found: outputs.len(),
            });
        };
        if let Some(kernel) = &self.kernel {
            if inputs.iter().all(|x| x.is_finite()) {
                let (num, den) = kernel.sums(inputs);
                *out = num;
                return finish(core::slice::from_mut(out), den, self.defuzz, policy, |_| {
                    self.midpoint
                });
            }
        }
        self.evaluate_grid(inputs, out, policy)
    }

    /// The single output y at `inputs`, like [`CompiledGrid::evaluate`] without the output
    /// slice (the no-fire case follows `policy` and is not otherwise reported).
    ///
    /// # Errors
    /// As [`CompiledGrid::evaluate`].
    #[inline]
    pub fn eval1(&self, inputs: &[R], policy: NoFirePolicy) -> Result<R> {
        let mut y = R::ZERO;
        self.evaluate(inputs, core::slice::from_mut(&mut y), policy)?;
        Ok(y)
    }

    /// The grid path for layouts without a specialised kernel and for non-finite inputs
    /// (out of line: its stack arrays stay off the kernels' path).
    #[inline(never)]
    fn evaluate_grid(&self, inputs: &[R], out: &mut R, policy: NoFirePolicy) -> Result<Firing> {
        let degrees = |i: usize, x: R, mu: &mut [R], off: &mut [usize]| {
            Ok(self.inputs.get(i).map_or(0, |gi| gi.degrees(x, mu, off)))
        };
        let table = (self.table.as_slice(), self.width);
        let den = match grid_sums::<R, MAX_TOTAL_ACTIVE>(inputs, table, degrees)? {
            GridSums::Sums(num, den) => {
                *out = num;
                den
            }
            GridSums::NoneActive => R::ZERO,
            GridSums::NonFinite => {
                return self
                    .fis
                    .evaluate(inputs, core::slice::from_mut(out), policy)
            }
        };
        finish(core::slice::from_mut(out), den, self.defuzz, policy, |_| {
            self.midpoint
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mf::gbellmf;

    #[test]
    fn bell_exp_is_gbellmf_within_ulps_and_exact_at_the_centre() {
        let (a, b, c) = (0.7f64, 2.37, 0.2);
        let mf = DenseMf::new(&MembershipFn::Gbellmf([a, b, c]));
        assert!(matches!(mf, DenseMf::BellExp { .. }));
        assert_eq!(mf.eval(c).to_bits(), 1.0f64.to_bits());
        for k in -200..=200 {
            let x = f64::from(k) * 0.05;
            let (got, want) = (mf.eval(x), gbellmf(x, a, b, c));
            assert!(
                (got - want).abs() <= 1e-14 * want,
                "x = {x}: {got} vs {want}"
            );
        }
        // Small integer b keeps `gbellmf`'s multiplications; b = 2 its own loop.
        let three = DenseMf::new(&MembershipFn::Gbellmf([a, 3.0, c]));
        assert!(matches!(three, DenseMf::Any(_)));
        let two = DenseMf::new(&MembershipFn::Gbellmf([a, 2.0, c]));
        assert!(matches!(two, DenseMf::Bell2 { .. }));
    }
}
