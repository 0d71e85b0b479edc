//! The general compiled grid path's arithmetic, over borrowed slices: the one copy that
//! [`CompiledGrid`](crate::CompiledGrid) (owned data) and a baked map's `BakedGrid` (static
//! data in flash) both call, so that the two give the same bits by construction.
//!
//! Method (see `compiled.rs`): each input writes its active degrees μ and their offsets in the
//! combination index into `mu`/`off`; the rule combinations they span are visited with the
//! last input varying fastest, w = Π μ (left to right), and Σ w z, Σ w summed in that order.

use fuzzymap_real::Real;

use crate::baked::BakedDenseMf;
use crate::compiled::MAX_GRID_INPUTS;
use crate::error::Result;
use crate::eval::linear;
use crate::mf::trimf;

impl<R: Real> BakedDenseMf<R> {
    /// The degree at `x`: for gbellmf b = 2 the very operations `gbellmf` performs, for other
    /// b t^b as exp(b ln t) (see [`CompiledGrid`](crate::CompiledGrid)), else the MF itself.
    #[inline(always)]
    pub(crate) fn eval(&self, x: R) -> R {
        match self {
            Self::Bell2 { a, c } => {
                let u = (x - *c) / *a;
                let t = u * u;
                R::ONE / (R::ONE + t * t)
            }
            Self::BellExp { a, b, c } => {
                let u = (x - *c) / *a;
                R::ONE / (R::ONE + (*b * (u * u).ln()).exp())
            }
            Self::Any(mf) => mf.eval(x),
        }
    }
}

/// A trimf input's active pieces in the segment of `x` into `mu` (degrees) and `off`
/// (offsets); returns how many. `piece` gives each piece's `(full, [p, s, d], abc, offset)`:
/// the degree is ((x − p)·s)/d (the edge's formula, exactly the value `trimf` returns there;
/// s = ±1, or 0 in padding), or the full `trimf` of `abc` when `full` (degenerate pieces).
#[inline]
pub(crate) fn piece_degrees<R: Real, P>(
    pieces: &[P],
    piece: impl Fn(&P) -> (bool, [R; 3], [R; 3], usize),
    x: R,
    mu: &mut [R],
    off: &mut [usize],
) -> usize {
    let mut n = 0;
    for ((pc, slot), o) in pieces.iter().zip(mu.iter_mut()).zip(off.iter_mut()) {
        let (full, [p, s, d], [a, b, c], offset) = piece(pc);
        *slot = if full {
            trimf(x, a, b, c)
        } else {
            ((x - p) * s) / d
        };
        *o = offset;
        n += 1;
    }
    n
}

/// The segment of `x` among sorted distinct `breaks` (how many are ≤ x): a branch-free count
/// for few vertices, a binary search for many (the same index).
#[inline(always)]
pub(crate) fn grid_segment<R: Real>(breaks: &[R], x: R) -> usize {
    if breaks.len() <= 16 {
        breaks.iter().map(|b| usize::from(*b <= x)).sum()
    } else {
        breaks.partition_point(|b| *b <= x)
    }
}

/// A dense input's degrees (every MF active) into `mu`, offsets m · `stride` into `off`;
/// returns how many.
#[inline]
pub(crate) fn dense_degrees<R: Real>(
    mfs: &[BakedDenseMf<R>],
    stride: usize,
    x: R,
    mu: &mut [R],
    off: &mut [usize],
) -> usize {
    let mut n = 0;
    for ((m, (slot, o)), mf) in mu.iter_mut().zip(off.iter_mut()).enumerate().zip(mfs) {
        *slot = mf.eval(x);
        *o = m * stride;
        n += 1;
    }
    n
}

/// The rule output z of combination `combo` at `x` from `table` (`width` coefficients per
/// combination: `[c]` or `[p1 … pn r]`; 0 past the table).
#[inline(always)]
fn combo_z<R: Real>(table: &[R], width: usize, combo: usize, x: &[R]) -> R {
    let o = combo * width;
    if width == 1 {
        table.get(o).copied().unwrap_or(R::ZERO)
    } else {
        table.get(o..o + width).map_or(R::ZERO, |p| linear(p, x))
    }
}

/// Σ w z and Σ w over the active combinations of the `x.len()` inputs (odometer, last input
/// fastest): input j's degrees and offsets are `mu[start[j]..start[j + 1]]`, `off[…]`.
#[inline]
pub(crate) fn accumulate<R: Real, const N: usize>(
    (table, width): (&[R], usize),
    x: &[R],
    mu: &[R; N],
    off: &[usize; N],
    start: &[usize; MAX_GRID_INPUTS + 1],
) -> (R, R) {
    let n = x.len().min(MAX_GRID_INPUTS);
    let (mut num, mut den) = (R::ZERO, R::ZERO);
    if let [x0, x1] = *x {
        // The paper's maps: two nested loops, same order and products as the odometer, and
        // the consequent unrolled per width with `linear`'s operations in its order.
        return match width {
            1 => two_input_sums(mu, off, start, |c| table.get(c).copied().unwrap_or(R::ZERO)),
            3 => two_input_sums(mu, off, start, |c| {
                table
                    .get(3 * c..3 * c + 3)
                    .map_or(R::ZERO, |p| ((R::ZERO + p[0] * x0) + p[1] * x1) + p[2])
            }),
            _ => two_input_sums(mu, off, start, |c| combo_z(table, width, c, x)),
        };
    }
    // pos[j]: index into mu/off of input j's current MF (from start[j] to start[j+1]).
    let mut pos = *start;
    let mut pw = [R::ONE; MAX_GRID_INPUTS + 1];
    let mut po = [0usize; MAX_GRID_INPUTS + 1];
    let mut from = 0;
    loop {
        for j in from..n {
            let p = pos[j];
            pw[j + 1] = if j == 0 { mu[p] } else { pw[j] * mu[p] };
            po[j + 1] = po[j] + off[p];
        }
        let w = pw[n];
        den += w;
        num += w * combo_z(table, width, po[n], x);
        // Advance the odometer.
        let mut i = n;
        loop {
            if i == 0 {
                return (num, den);
            }
            i -= 1;
            pos[i] += 1;
            if pos[i] < start[i + 1] {
                break;
            }
            pos[i] = start[i];
        }
        from = i;
    }
}

/// Σ w z and Σ w over the two inputs' active combinations (second fastest), z of combination
/// c given by `z(c)`.
#[inline(always)]
fn two_input_sums<R: Real, const N: usize>(
    mu: &[R; N],
    off: &[usize; N],
    start: &[usize; MAX_GRID_INPUTS + 1],
    z: impl Fn(usize) -> R,
) -> (R, R) {
    let (mut num, mut den) = (R::ZERO, R::ZERO);
    for p0 in start[0]..start[1] {
        let (w0, o0) = (mu[p0], off[p0]);
        for p1 in start[1]..start[2] {
            let w = w0 * mu[p1];
            den += w;
            num += w * z(o0 + off[p1]);
        }
    }
    (num, den)
}

/// What the general grid path found at a point.
#[derive(Debug, Clone, Copy)]
pub(crate) enum GridSums<R> {
    /// Σ w z and Σ w over the active combinations.
    Sums(R, R),
    /// An input with no active MF: no rule fires.
    NoneActive,
    /// A non-finite input (met before any input without active MFs): the general path's
    /// semantics apply.
    NonFinite,
}

/// The general grid path at `inputs` (all lengths checked by the caller), with room for `N`
/// active MFs over all inputs: each input in turn gives its degrees through `degrees(i, x,
/// mu, off)` (how many), then [`accumulate`] sums the combinations.
///
/// # Errors
/// Those of `degrees` (inconsistent baked data).
#[inline]
pub(crate) fn grid_sums<R: Real, const N: usize>(
    inputs: &[R],
    table: (&[R], usize),
    mut degrees: impl FnMut(usize, R, &mut [R], &mut [usize]) -> Result<usize>,
) -> Result<GridSums<R>> {
    let mut mu = [R::ZERO; N];
    let mut off = [0usize; N];
    let mut start = [0usize; MAX_GRID_INPUTS + 1];
    for (i, &x) in inputs.iter().enumerate().take(MAX_GRID_INPUTS) {
        if !x.is_finite() {
            // NaN or ±∞: exactly the general path's semantics.
            return Ok(GridSums::NonFinite);
        }
        let s = start[i].min(N);
        let k = degrees(i, x, &mut mu[s..], &mut off[s..])?;
        if k == 0 {
            return Ok(GridSums::NoneActive);
        }
        start[i + 1] = s + k;
    }
    let (num, den) = accumulate(table, inputs, &mu, &off, &start);
    Ok(GridSums::Sums(num, den))
}
