//! Specialised kernels of the compiled path for one- and two-input trimf grids (the paper's
//! fuzzy maps: one input, the angle or the radius; two inputs, angle and radius).
//!
//! Method: as in the general compiled path, each input's line is cut at the MF vertices into
//! segments, and in each segment only a fixed set of MFs can be non-zero. Here every segment
//! holds exactly `K` slots (a compile-time constant, padded with zero slots), each active MF
//! is one edge written as μ = (x − p)·k with the reciprocal k = 1/(b − a) (rising edge,
//! p = a) or k = −1/(c − b) (falling edge, p = c) precomputed at compile time, and the
//! K (one input) or K₀·K₁ (two inputs) rule combinations are unrolled. One evaluation then
//! costs one branch-free segment search per input, K subtractions and multiplications per
//! input for the degrees, one multiplication per two-input rule for w, the consequents, and a
//! single division Σ w z / Σ w.
//!
//! **Rounding.** Multiplying by a rounded reciprocal is not bit-identical to MATLAB's division
//! (x − a)/(b − a): each degree differs by at most about one ulp, so an output differs from
//! [`crate::Fis::evaluate`] (the MATLAB reference, bit-exact to `evalfis`'s formulas) by a few
//! ulps relative to the larger terms of the sums (well within the conformance tolerance of
//! 1e-12 relative in f64). The trade buys one division per active MF (4 of the 5 divisions of
//! a two-input map, 2 of 3 of a one-input map): divisions cost tens of cycles on the FPU-less
//! embedded cores the paper targets, and they bound the latency on desktop cores too.
//!
//! Degenerate pieces (a right shoulder whose only non-zero point is a segment's start, a
//! point MF, or an edge whose reciprocal overflows) mark their segment `exact`: there each
//! slot's degree is MATLAB's full `trimf`, so such segments stay bit-exact.

use alloc::vec::Vec;

use fuzzymap_real::Real;

use crate::mf::trimf;

/// Marks a padding slot in [`Seg::mf`].
pub(crate) const NONE: u8 = u8::MAX;

/// One segment of a trimf input's line, with exactly `K` slots.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Seg<R, const K: usize> {
    /// a (rising edge) or c (falling edge); 0 in padding slots.
    pub(crate) p: [R; K],
    /// 1/(b − a) (rising) or −1/(c − b) (falling), 1/unit of the input; 0 in padding slots.
    pub(crate) k: [R; K],
    /// The MF's offset in the combination index (MF index × stride); 0 in padding slots.
    pub(crate) off: [usize; K],
    /// The MF index per slot ([`NONE`] for padding), for `exact` segments.
    pub(crate) mf: [u8; K],
    /// Evaluate every slot with the full `trimf` (degenerate pieces in this segment).
    pub(crate) exact: bool,
}

/// A trimf input compiled to `K`-slot segments.
#[derive(Debug, Clone)]
pub(crate) struct Line<R, const K: usize> {
    /// Sorted distinct vertices; segment j is [breaks[j−1], breaks[j]).
    pub(crate) breaks: Vec<R>,
    /// breaks.len() + 1 segments.
    pub(crate) segs: Vec<Seg<R, K>>,
    /// The trimf parameters [a b c] per MF (for `exact` segments).
    pub(crate) abc: Vec<[R; 3]>,
}

/// An active MF of one segment, as the builder hands it over.
#[derive(Debug, Clone, Copy)]
pub(crate) struct PieceSpec {
    /// MF index (0-based).
    pub(crate) mf: usize,
    /// The MF's offset in the combination index.
    pub(crate) off: usize,
    /// Rising edge (x − a)/(b − a) if true, falling (c − x)/(c − b) if false.
    pub(crate) rising: bool,
    /// Needs the full `trimf`.
    pub(crate) degenerate: bool,
}

impl<R: Real, const K: usize> Line<R, K> {
    /// Builds the line from the sorted vertices, the MFs' parameters and, per segment, its
    /// active pieces (at most `K`). `None` if a segment has more than `K` pieces or an MF
    /// index does not fit the slot type.
    pub(crate) fn new(
        breaks: Vec<R>,
        abc: Vec<[R; 3]>,
        segments: &[Vec<PieceSpec>],
    ) -> Option<Self> {
        if abc.len() >= usize::from(NONE) || segments.len() != breaks.len() + 1 {
            return None;
        }
        let mut segs = Vec::with_capacity(segments.len());
        for pieces in segments {
            if pieces.len() > K {
                return None;
            }
            let mut seg = Seg {
                p: [R::ZERO; K],
                k: [R::ZERO; K],
                off: [0; K],
                mf: [NONE; K],
                exact: false,
            };
            for (i, pc) in pieces.iter().enumerate() {
                let [a, b, c] = *abc.get(pc.mf)?;
                let (p, k) = if pc.rising {
                    (a, R::ONE / (b - a))
                } else {
                    (c, -(R::ONE / (c - b)))
                };
                seg.exact |= pc.degenerate || !k.is_finite();
                seg.p[i] = p;
                seg.k[i] = k;
                seg.off[i] = pc.off;
                seg.mf[i] = pc.mf as u8;
            }
            if seg.exact {
                // The slots are then evaluated by `trimf`; keep the edge data unused.
                seg.k = [R::ZERO; K];
                seg.p = [R::ZERO; K];
            }
            segs.push(seg);
        }
        Some(Self { breaks, segs, abc })
    }

    /// The K slot degrees μ and combination offsets at a finite `x` (all zero outside the
    /// support).
    #[inline(always)]
    fn degrees(&self, x: R) -> ([R; K], [usize; K]) {
        let (mu, off, _) = self.degrees_at(x);
        (mu, off)
    }

    /// As [`Line::degrees`], with the segment index.
    #[inline(always)]
    fn degrees_at(&self, x: R) -> ([R; K], [usize; K], usize) {
        let j = segment(&self.breaks, x);
        let Some(seg) = self.segs.get(j) else {
            return ([R::ZERO; K], [0; K], j);
        };
        (seg.slots().degrees(x, &self.abc), seg.off, j)
    }
}

impl<R, const K: usize> Seg<R, K> {
    /// This segment's slots, borrowed (the shared kernel's view).
    #[inline(always)]
    fn slots(&self) -> Slots<'_, R, K> {
        Slots {
            p: &self.p,
            k: &self.k,
            mf: &self.mf,
            exact: self.exact,
        }
    }
}

/// The segment of a finite `x` on a line with sorted distinct `breaks`: how many vertices are
/// ≤ x (segment j covers `[breaks[j − 1], breaks[j])`).
///
/// The same index either way: on Arm (no FPU or a slow compare, no branch predictor) a binary
/// search does log₂ n comparisons; elsewhere a branch-free count beats a binary search's
/// mispredictions for the few vertices of a map.
#[inline(always)]
pub(crate) fn segment<R: Real>(breaks: &[R], x: R) -> usize {
    if cfg!(target_arch = "arm") {
        breaks.partition_point(|b| *b <= x)
    } else {
        breaks.iter().map(|b| usize::from(*b <= x)).sum()
    }
}

/// The `K` slots of one segment, borrowed: the one trimf kernel of the compiled [`Line`] and of
/// a baked map's `KernelLine` (which hold the same data, owned or in flash).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Slots<'a, R, const K: usize> {
    /// a (rising edge) or c (falling edge) per slot.
    pub(crate) p: &'a [R; K],
    /// 1/(b − a) (rising) or −1/(c − b) (falling) per slot, 1/unit of the input.
    pub(crate) k: &'a [R; K],
    /// The MF index per slot ([`NONE`] for padding), for `exact` segments.
    pub(crate) mf: &'a [u8; K],
    /// Evaluate every slot with the full `trimf`.
    pub(crate) exact: bool,
}

impl<R: Real, const K: usize> Slots<'_, R, K> {
    /// The K degrees at a finite `x` in this segment: μ = (x − p)·k per slot, or MATLAB's
    /// `trimf` of `abc[mf]` where the segment is `exact` (0 in padding slots).
    #[inline(always)]
    pub(crate) fn degrees(&self, x: R, abc: &[[R; 3]]) -> [R; K] {
        let mut mu = [R::ZERO; K];
        if self.exact {
            for (m, &i) in mu.iter_mut().zip(self.mf) {
                if let Some(&[a, b, c]) = abc.get(usize::from(i)) {
                    *m = trimf(x, a, b, c);
                }
            }
        } else {
            for ((m, &p), &k) in mu.iter_mut().zip(self.p).zip(self.k) {
                *m = (x - p) * k;
            }
        }
        mu
    }
}

/// Σ w z and Σ w of a one-input map's `K` slots (degrees `mu`, consequents `[p, r]` per slot:
/// z = p·x + r when `linear`, else r).
#[inline(always)]
pub(crate) fn one_sums<R: Real, const K: usize>(
    mu: &[R; K],
    zs: &[[R; 2]; K],
    x: R,
    linear: bool,
) -> (R, R) {
    let (mut num, mut den) = (R::ZERO, R::ZERO);
    for (&w, &[p, r]) in mu.iter().zip(zs) {
        let z = if linear { p * x + r } else { r };
        den += w;
        num += w * z;
    }
    (num, den)
}

/// Σ w z and Σ w of a two-input map over its K0 × K1 active combinations (second input
/// fastest): w = μ0 μ1, z from `z[off0 + off1]` = `[p1, p2, r]` (p1 x0 + p2 x1 + r when
/// `linear`, else r; 0 past the table).
#[inline(always)]
pub(crate) fn two_sums<R: Real, const K0: usize, const K1: usize>(
    (mu0, off0): (&[R; K0], &[usize; K0]),
    (mu1, off1): (&[R; K1], &[usize; K1]),
    z: &[[R; 3]],
    (x0, x1): (R, R),
    linear: bool,
) -> (R, R) {
    let (mut num, mut den) = (R::ZERO, R::ZERO);
    for (&w0, &o0) in mu0.iter().zip(off0) {
        for (&w1, &o1) in mu1.iter().zip(off1) {
            let w = w0 * w1;
            let [p1, p2, r] = z.get(o0 + o1).copied().unwrap_or([R::ZERO; 3]);
            let z = if linear { p1 * x0 + p2 * x1 + r } else { r };
            den += w;
            num += w * z;
        }
    }
    (num, den)
}

/// A one-input map: Σ w z and Σ w over the `K` active MFs.
#[derive(Debug, Clone)]
pub(crate) struct One<R, const K: usize> {
    pub(crate) line: Line<R, K>,
    /// Per segment and slot `[p, r]` of the slot's MF: z = p·x + r (linear) or r
    /// (constant); zeros in padding slots.
    pub(crate) z: Vec<[[R; 2]; K]>,
    pub(crate) linear: bool,
}

impl<R: Real, const K: usize> One<R, K> {
    fn new(line: Line<R, K>, rows: &[[R; 2]], linear: bool) -> Self {
        let z = line
            .segs
            .iter()
            .map(|seg| {
                let mut zs = [[R::ZERO; 2]; K];
                for (slot, &mf) in zs.iter_mut().zip(&seg.mf) {
                    if let Some(row) = rows.get(usize::from(mf)) {
                        *slot = *row;
                    }
                }
                zs
            })
            .collect();
        Self { line, z, linear }
    }
}

impl<R: Real, const K: usize> One<R, K> {
    #[inline(always)]
    fn sums(&self, x: R) -> (R, R) {
        let (mu, _, j) = self.line.degrees_at(x);
        match self.z.get(j) {
            Some(zs) => one_sums(&mu, zs, x, self.linear),
            None => one_sums(&mu, &[[R::ZERO; 2]; K], x, self.linear),
        }
    }
}

/// A two-input map: Σ w z and Σ w over the K0 × K1 active combinations (second input fastest).
#[derive(Debug, Clone)]
pub(crate) struct Two<R, const K0: usize, const K1: usize> {
    pub(crate) l0: Line<R, K0>,
    pub(crate) l1: Line<R, K1>,
    /// Per combination `[p1, p2, r]`: z = p1 x1 + p2 x2 + r (linear) or r (constant).
    pub(crate) z: Vec<[R; 3]>,
    pub(crate) linear: bool,
}

impl<R: Real, const K0: usize, const K1: usize> Two<R, K0, K1> {
    #[inline(always)]
    fn sums(&self, x0: R, x1: R) -> (R, R) {
        let (mu0, off0) = self.l0.degrees(x0);
        let (mu1, off1) = self.l1.degrees(x1);
        two_sums((&mu0, &off0), (&mu1, &off1), &self.z, (x0, x1), self.linear)
    }
}

/// A compiled line of any supported slot count.
#[derive(Debug, Clone)]
pub(crate) enum AnyLine<R> {
    /// Two slots.
    K2(Line<R, 2>),
    /// Three slots.
    K3(Line<R, 3>),
    /// Four slots.
    K4(Line<R, 4>),
}

impl<R: Real> AnyLine<R> {
    /// The line with the fewest slots (at least 2) that holds `max_active` pieces.
    pub(crate) fn new(
        breaks: Vec<R>,
        abc: Vec<[R; 3]>,
        segments: &[Vec<PieceSpec>],
        max_active: usize,
    ) -> Option<Self> {
        match max_active {
            0..=2 => Line::new(breaks, abc, segments).map(Self::K2),
            3 => Line::new(breaks, abc, segments).map(Self::K3),
            4 => Line::new(breaks, abc, segments).map(Self::K4),
            _ => None,
        }
    }
}

/// A specialised kernel: one or two trimf inputs.
#[derive(Debug, Clone)]
pub(crate) enum Kernel<R> {
    /// One input, 2 slots.
    One2(One<R, 2>),
    /// One input, 3 slots.
    One3(One<R, 3>),
    /// One input, 4 slots.
    One4(One<R, 4>),
    /// Two inputs, 2 × 2 slots.
    Two22(Two<R, 2, 2>),
    /// Two inputs, 2 × 3 slots.
    Two23(Two<R, 2, 3>),
    /// Two inputs, 3 × 2 slots.
    Two32(Two<R, 3, 2>),
    /// Two inputs, 3 × 3 slots.
    Two33(Two<R, 3, 3>),
}

impl<R: Real> Kernel<R> {
    /// The one-input kernel; `table` holds 1 (constant) or 2 (linear) coefficients per MF.
    pub(crate) fn one(line: AnyLine<R>, table: &[R], width: usize) -> Option<Self> {
        let linear = width == 2;
        let z = rows::<R, 2>(table, width)?;
        Some(match line {
            AnyLine::K2(line) => Self::One2(One::new(line, &z, linear)),
            AnyLine::K3(line) => Self::One3(One::new(line, &z, linear)),
            AnyLine::K4(line) => Self::One4(One::new(line, &z, linear)),
        })
    }

    /// The two-input kernel; `table` holds 1 (constant) or 3 (linear) coefficients per
    /// combination (second input fastest).
    pub(crate) fn two(l0: AnyLine<R>, l1: AnyLine<R>, table: &[R], width: usize) -> Option<Self> {
        let linear = width == 3;
        let z = rows::<R, 3>(table, width)?;
        Some(match (l0, l1) {
            (AnyLine::K2(l0), AnyLine::K2(l1)) => Self::Two22(Two { l0, l1, z, linear }),
            (AnyLine::K2(l0), AnyLine::K3(l1)) => Self::Two23(Two { l0, l1, z, linear }),
            (AnyLine::K3(l0), AnyLine::K2(l1)) => Self::Two32(Two { l0, l1, z, linear }),
            (AnyLine::K3(l0), AnyLine::K3(l1)) => Self::Two33(Two { l0, l1, z, linear }),
            _ => return None,
        })
    }

    /// Σ w z and Σ w at the finite inputs `x` (length checked by the caller).
    #[inline]
    pub(crate) fn sums(&self, x: &[R]) -> (R, R) {
        let x0 = x.first().copied().unwrap_or(R::ZERO);
        let x1 = x.get(1).copied().unwrap_or(R::ZERO);
        match self {
            Self::One2(k) => k.sums(x0),
            Self::One3(k) => k.sums(x0),
            Self::One4(k) => k.sums(x0),
            Self::Two22(k) => k.sums(x0, x1),
            Self::Two23(k) => k.sums(x0, x1),
            Self::Two32(k) => k.sums(x0, x1),
            Self::Two33(k) => k.sums(x0, x1),
        }
    }
}

/// The table as fixed rows of `N` (linear: all `N` coefficients, `width == N`; constant:
/// `width == 1`, the constant last and zeros before it).
fn rows<R: Real, const N: usize>(table: &[R], width: usize) -> Option<Vec<[R; N]>> {
    if width == N {
        Some(
            table
                .chunks_exact(N)
                .map(|c| {
                    let mut row = [R::ZERO; N];
                    row.copy_from_slice(c);
                    row
                })
                .collect(),
        )
    } else if width == 1 {
        Some(
            table
                .iter()
                .map(|&c| {
                    let mut row = [R::ZERO; N];
                    row[N - 1] = c;
                    row
                })
                .collect(),
        )
    } else {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(mf: usize, rising: bool, degenerate: bool) -> PieceSpec {
        PieceSpec {
            mf,
            off: mf,
            rising,
            degenerate,
        }
    }

    /// Two MFs [0 1 2], [1 2 2] (a right shoulder): vertices 0, 1, 2; segments (−∞, 0),
    /// [0, 1), [1, 2), [2, ∞) where the last holds the shoulder's end point only.
    fn line() -> Line<f64, 2> {
        let abc = alloc::vec![[0.0, 1.0, 2.0], [1.0, 2.0, 2.0]];
        let segments = alloc::vec![
            alloc::vec![],
            alloc::vec![spec(0, true, false)],
            alloc::vec![spec(0, false, false), spec(1, true, false)],
            alloc::vec![spec(1, false, true)],
        ];
        Line::new(alloc::vec![0.0, 1.0, 2.0], abc, &segments).unwrap()
    }

    #[test]
    fn degrees_match_trimf_on_every_segment() {
        let l = line();
        for k in -40..=40 {
            let x = f64::from(k) * 0.0625;
            let (mu, off) = l.degrees(x);
            let want = [trimf(x, 0.0, 1.0, 2.0), trimf(x, 1.0, 2.0, 2.0)];
            // Slots hold the segment's active MFs in order; sum over MFs per offset.
            let mut got = [0.0; 2];
            for (m, o) in mu.iter().zip(off) {
                got[o] += m;
            }
            for (g, w) in got.iter().zip(want) {
                assert!((g - w).abs() <= 1e-15, "x = {x}: {got:?} vs {want:?}");
            }
        }
        // The shoulder's end point is exact (the `exact` segment): 1, and 0 beyond it.
        assert_eq!(l.degrees(2.0).0[0].to_bits(), 1.0f64.to_bits());
        assert!(l.degrees(2.5).0.iter().all(|m| m.to_bits() == 0));
    }

    #[test]
    fn more_pieces_than_slots_or_vertices_mismatch_do_not_build() {
        let abc = alloc::vec![[0.0, 1.0, 2.0]; 3];
        let three = alloc::vec![
            spec(0, true, false),
            spec(1, true, false),
            spec(2, true, false)
        ];
        let segments = alloc::vec![alloc::vec![], three];
        assert!(Line::<f64, 2>::new(alloc::vec![0.0], abc.clone(), &segments).is_none());
        assert!(Line::<f64, 3>::new(alloc::vec![0.0], abc.clone(), &segments).is_some());
        assert!(Line::<f64, 3>::new(alloc::vec![0.0, 1.0], abc, &segments).is_none());
    }

    #[test]
    fn a_subnormal_edge_width_takes_the_exact_trimf() {
        // b − a subnormal: 1/(b − a) overflows, so the segment is evaluated by `trimf`.
        let b = 1e-310;
        let abc = alloc::vec![[0.0, b, 1.0]];
        let segments = alloc::vec![
            alloc::vec![],
            alloc::vec![spec(0, true, false)],
            alloc::vec![spec(0, false, false)],
            alloc::vec![],
        ];
        let l = Line::<f64, 2>::new(alloc::vec![0.0, b, 1.0], abc, &segments).unwrap();
        let x = 0.5e-310;
        assert_eq!(l.degrees(x).0[0].to_bits(), trimf(x, 0.0, b, 1.0).to_bits());
    }

    #[test]
    fn constant_rows_put_the_constant_last() {
        let r = rows::<f64, 3>(&[1.0, 2.0], 1).unwrap();
        let bits =
            |r: &[[f64; 3]]| -> Vec<u64> { r.iter().flatten().map(|v| v.to_bits()).collect() };
        assert_eq!(bits(&r), bits(&[[0.0, 0.0, 1.0], [0.0, 0.0, 2.0]]));
        let r = rows::<f64, 2>(&[1.0, 2.0, 3.0, 4.0], 2).unwrap();
        let flat: Vec<u64> = r.iter().flatten().map(|v| v.to_bits()).collect();
        assert_eq!(flat, [1.0f64, 2.0, 3.0, 4.0].map(f64::to_bits));
        assert!(rows::<f64, 3>(&[1.0, 2.0], 2).is_none());
    }
}
