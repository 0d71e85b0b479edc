//! The compiled paths of a baked map: [`CompiledGrid`](crate::CompiledGrid)'s operations, in
//! its order (the general grid path of `compiled.rs`, the kernels of `kernel.rs`).

use fuzzymap_real::Real;

use super::general::invalid;
use super::{
    BakedFis, BakedGrid, GridInput, GridPiece, KernelLine, OneKernel, PieceEdge, TwoKernel,
};
use crate::compiled::MAX_GRID_INPUTS;
use crate::error::{FisError, Result};
use crate::eval::{finish, Firing, NoFirePolicy};
use crate::grid_kernel::{dense_degrees, grid_segment, grid_sums, piece_degrees, GridSums};
use crate::kernel::{one_sums, segment, two_sums, Slots};

/// Most active MFs over all inputs (as the compiled path).
const MAX_TOTAL_ACTIVE: usize = 32;

/// The compiled path's length checks: `n` inputs, one output.
fn check<'o, R>(n: usize, inputs: &[R], outputs: &'o mut [R]) -> Result<&'o mut R> {
    if inputs.len() != n {
        return Err(FisError::InputCount {
            expected: n,
            found: inputs.len(),
        });
    }
    let found = outputs.len();
    match outputs {
        [out] => Ok(out),
        _ => Err(FisError::OutputCount { expected: 1, found }),
    }
}

fn done<R: Real>(
    fis: &BakedFis<'_, R>,
    out: &mut R,
    den: R,
    policy: NoFirePolicy,
) -> Result<Firing> {
    let midpoint = fis.midpoints.first().copied().unwrap_or(R::ZERO);
    finish(core::slice::from_mut(out), den, fis.defuzz, policy, |_| {
        midpoint
    })
}

impl<R: Real> BakedGrid<'_, R> {
    /// Input `gi`'s active degrees and offsets into `mu`/`off`; how many.
    #[inline]
    fn degrees(&self, gi: &GridInput, x: R, mu: &mut [R], off: &mut [usize]) -> Result<usize> {
        let n = match *gi {
            GridInput::Segments {
                at,
                breaks,
                piece_at,
                slots,
                ..
            } => {
                let (at, nb) = (at as usize, breaks as usize);
                let breaks = self
                    .breaks
                    .get(at..at + nb)
                    .ok_or_else(|| invalid("grid vertices"))?;
                let j = grid_segment(breaks, x);
                let slots = usize::from(slots);
                let from = piece_at as usize + j * slots;
                let pieces = self
                    .pieces
                    .get(from..from + slots)
                    .ok_or_else(|| invalid("grid pieces"))?;
                let piece = |pc: &GridPiece<R>| {
                    let full = matches!(pc.edge, PieceEdge::Full);
                    (full, [pc.p, pc.s, pc.d], pc.abc, pc.off as usize)
                };
                piece_degrees(pieces, piece, x, mu, off)
            }
            GridInput::Dense { at, len, stride } => {
                let (at, len) = (at as usize, len as usize);
                let mfs = self
                    .dense
                    .get(at..at + len)
                    .ok_or_else(|| invalid("dense MFs"))?;
                dense_degrees(mfs, stride as usize, x, mu, off)
            }
        };
        Ok(n)
    }
}

/// The general compiled grid path (as `CompiledGrid::evaluate_grid`).
pub(super) fn evaluate_grid<R: Real>(
    fis: &BakedFis<'_, R>,
    g: &BakedGrid<'_, R>,
    inputs: &[R],
    outputs: &mut [R],
    policy: NoFirePolicy,
) -> Result<Firing> {
    if g.inputs.len() > MAX_GRID_INPUTS {
        return Err(invalid("more than 8 grid inputs"));
    }
    let out = check(g.inputs.len(), inputs, outputs)?;
    // Room for the MFs active at once, no more: the arrays are zeroed on every call.
    let active: usize = g
        .inputs
        .iter()
        .map(|gi| match *gi {
            GridInput::Segments { slots, .. } => usize::from(slots),
            GridInput::Dense { len, .. } => len as usize,
        })
        .sum();
    let table = (g.table, g.width as usize);
    let degrees = |i: usize, x: R, mu: &mut [R], off: &mut [usize]| match g.inputs.get(i) {
        Some(gi) => g.degrees(gi, x, mu, off),
        None => Ok(0),
    };
    // Two sizes only: each is a copy of the grid path in flash.
    let sums = if active <= 8 {
        grid_sums::<R, 8>(inputs, table, degrees)?
    } else {
        grid_sums::<R, MAX_TOTAL_ACTIVE>(inputs, table, degrees)?
    };
    match sums {
        GridSums::Sums(num, den) => {
            *out = num;
            done(fis, out, den, policy)
        }
        GridSums::NoneActive => done(fis, out, R::ZERO, policy),
        GridSums::NonFinite => fis.evaluate(inputs, core::slice::from_mut(out), policy),
    }
}

impl<R: Real> KernelLine<'_, R> {
    /// Segment `j`'s `K` slots and offsets, borrowed from the flat arrays (no copy).
    #[inline(always)]
    fn slots<const K: usize>(&self, j: usize) -> Option<(Slots<'_, R, K>, &[u32; K])> {
        let (lo, hi) = (j * K, j * K + K);
        Some((
            Slots {
                p: self.p.get(lo..hi)?.try_into().ok()?,
                k: self.k.get(lo..hi)?.try_into().ok()?,
                mf: self.mf.get(lo..hi)?.try_into().ok()?,
                exact: *self.exact.get(j)?,
            },
            self.off.get(lo..hi)?.try_into().ok()?,
        ))
    }

    /// The `K` slot degrees, offsets and the segment index at a finite `x` (as
    /// `Line::degrees_at`, through the same kernel).
    #[inline(always)]
    fn degrees_at<const K: usize>(&self, x: R) -> Result<([R; K], [usize; K], usize)> {
        let j = segment(self.breaks, x);
        let (slots, off) = self
            .slots::<K>(j)
            .ok_or_else(|| invalid("kernel segments"))?;
        Ok((slots.degrees(x, self.abc), off.map(|o| o as usize), j))
    }
}

/// The one-input kernel (as `One::sums`), the general path for a non-finite input.
pub(super) fn evaluate_one<R: Real>(
    fis: &BakedFis<'_, R>,
    kernel: &OneKernel<'_, R>,
    inputs: &[R],
    outputs: &mut [R],
    policy: NoFirePolicy,
) -> Result<Firing> {
    let out = check(1, inputs, outputs)?;
    let x = inputs[0];
    if !x.is_finite() {
        return fis.evaluate(inputs, core::slice::from_mut(out), policy);
    }
    let (num, den) = match kernel.line.slots {
        2 => one::<R, 2>(kernel, x)?,
        3 => one::<R, 3>(kernel, x)?,
        4 => one::<R, 4>(kernel, x)?,
        _ => return Err(invalid("kernel slots other than 2, 3 or 4")),
    };
    *out = num;
    done(fis, out, den, policy)
}

/// Σ w z and Σ w of a one-input kernel with `K` slots.
#[inline(always)]
fn one<R: Real, const K: usize>(kernel: &OneKernel<'_, R>, x: R) -> Result<(R, R)> {
    let (mu, _, j) = kernel.line.degrees_at::<K>(x)?;
    let zs: &[[R; 2]; K] = kernel
        .z
        .get(j * K..j * K + K)
        .and_then(|z| z.try_into().ok())
        .ok_or_else(|| invalid("kernel consequents"))?;
    Ok(one_sums(&mu, zs, x, kernel.linear))
}

/// The two-input kernel (as `Two::sums`), the general path for non-finite inputs.
pub(super) fn evaluate_two<R: Real>(
    fis: &BakedFis<'_, R>,
    kernel: &TwoKernel<'_, R>,
    inputs: &[R],
    outputs: &mut [R],
    policy: NoFirePolicy,
) -> Result<Firing> {
    let out = check(2, inputs, outputs)?;
    let (x0, x1) = (inputs[0], inputs[1]);
    if !(x0.is_finite() && x1.is_finite()) {
        return fis.evaluate(inputs, core::slice::from_mut(out), policy);
    }
    let x = (x0, x1);
    let (num, den) = match (kernel.l0.slots, kernel.l1.slots) {
        (2, 2) => two::<R, 2, 2>(kernel, x)?,
        (2, 3) => two::<R, 2, 3>(kernel, x)?,
        (3, 2) => two::<R, 3, 2>(kernel, x)?,
        (3, 3) => two::<R, 3, 3>(kernel, x)?,
        _ => return Err(invalid("two-input kernel slots other than 2 or 3")),
    };
    *out = num;
    done(fis, out, den, policy)
}

/// Σ w z and Σ w of a two-input kernel with K0 × K1 slots.
#[inline(always)]
fn two<R: Real, const K0: usize, const K1: usize>(
    kernel: &TwoKernel<'_, R>,
    (x0, x1): (R, R),
) -> Result<(R, R)> {
    let (mu0, off0, _) = kernel.l0.degrees_at::<K0>(x0)?;
    let (mu1, off1, _) = kernel.l1.degrees_at::<K1>(x1)?;
    Ok(two_sums(
        (&mu0, &off0),
        (&mu1, &off1),
        kernel.z,
        (x0, x1),
        kernel.linear,
    ))
}
