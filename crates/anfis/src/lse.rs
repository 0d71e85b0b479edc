//! MATLAB's consequent estimate: ridge least squares, solved stably without allocation.

use nalgebra::{Cholesky, DMatrix, DVector};

use crate::error::{AnfisError, Result};

/// MATLAB's ridge weight λ: its recursive LSE starts from S = γ I with γ = 1e6, which is
/// exactly min ‖A p − y‖² + ‖p‖²/γ (spec §4, step 1).
pub const RIDGE_LAMBDA: f64 = 1e-6;

/// How the consequent least-squares problem of each hybrid epoch is solved.
///
/// Both solve MATLAB's ridge problem min ‖A p − y‖² + 10⁻⁶ ‖p‖² (spec §4, step 1); they
/// differ only in rounding (≈ 10⁻¹⁰ relative), which matters on problems with a symmetric
/// saddle such as Jang's sinc (crate README, "sinc and the symmetric saddle").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Lse {
    /// [`RidgeSolver::solve`]: Cholesky of AᵀA + λI with one refinement step; accurate to
    /// rounding, the fastest (about half the epoch time of `Recursive` on Mackey–Glass),
    /// no allocation. On sinc the exact solve keeps training on the symmetric saddle path
    /// and the best training RMSE within 250 epochs is 0.0437, outside MATLAB's band.
    Ridge,
    /// Default. [`RidgeSolver::solve_recursive`]: MATLAB's own recursive least squares, row
    /// by row from S = 10⁶ I, with MATLAB's rounding behaviour: on sinc it breaks the
    /// symmetry as MATLAB does (best RMSE 0.0114 within 250 epochs, MATLAB 0.0108); costs
    /// 3·m·N² flops per epoch.
    #[default]
    Recursive,
}

/// Solves MATLAB's consequent problem min ‖A p − y‖² + λ ‖p‖², λ = [`RIDGE_LAMBDA`].
///
/// Method: the lower triangle of G = AᵀA + λI is accumulated from the rows of A (four rows
/// per pass; the learner uses the Kronecker structure of its rows instead), factored by nalgebra's in-place Cholesky, and the solution is improved by one
/// step of iterative refinement whose residual r = y − A p is computed from A itself
/// (corrected semi-normal equations). The ridge bounds κ(G) ≤ 1 + σ_max(A)²/λ, so G is
/// always numerically positive definite for data of order 1, and the refinement step
/// recovers the accuracy that forming AᵀA loses, to the level of a QR solve of the
/// augmented system [A; √λ I] (checked by a property test). QR of the augmented matrix would
/// cost 2(m + N)N² flops per epoch against mN² here (N²/2 for the triangle), and nalgebra's
/// dense products allocate packing buffers; this solver allocates nothing after
/// [`RidgeSolver::new`].
///
/// # Example
/// ```
/// use fuzzymap_anfis::RidgeSolver;
/// // y = 2x + 1 on three points, columns [x, 1].
/// let a = [0.0, 1.0, 1.0, 1.0, 2.0, 1.0];
/// let y = [1.0, 3.0, 5.0];
/// let mut p = [0.0; 2];
/// RidgeSolver::new(2).solve(&a, &y, &mut p)?;
/// assert!((p[0] - 2.0).abs() < 1e-5 && (p[1] - 1.0).abs() < 1e-5);
/// # Ok::<(), fuzzymap_anfis::AnfisError>(())
/// ```
#[derive(Debug, Clone)]
pub struct RidgeSolver {
    n: usize,
    g: Option<DMatrix<f64>>,
    rhs: DVector<f64>,
    dp: DVector<f64>,
    r: Vec<f64>,
    rec: Recursive,
}

/// State of [`RidgeSolver::solve_recursive`]: the packed lower triangle of S and three
/// N-vectors.
#[derive(Debug, Clone)]
struct Recursive {
    /// Lower triangle of S, column by column: column j holds S[j..N, j].
    packed: Vec<f64>,
    /// s = S a_k of the current row.
    s: Vec<f64>,
    /// u = s / d, the gain of the current row (S after the update times a_k).
    u: Vec<f64>,
    /// S a_{k+1}, accumulated during the update.
    t: Vec<f64>,
}

impl Recursive {
    fn new(n: usize) -> Self {
        Self {
            packed: vec![0.0; n * (n + 1) / 2],
            s: vec![0.0; n],
            u: vec![0.0; n],
            t: vec![0.0; n],
        }
    }

    /// S = 10⁶ I.
    fn reset(&mut self, n: usize) {
        self.packed.fill(0.0);
        let mut off = 0;
        for j in 0..n {
            if let Some(d) = self.packed.get_mut(off) {
                *d = 1.0 / RIDGE_LAMBDA;
            }
            off += n - j;
        }
    }

    /// The recursion over the rows of A, on the widest vector unit the CPU has: the same
    /// code compiled twice (Rust never fuses or reorders floating-point operations, so both
    /// builds give the same bits).
    fn run(&mut self, n: usize, a: &[f64], y: &[f64], p: &mut [f64]) {
        #[cfg(target_arch = "x86_64")]
        if std::is_x86_feature_detected!("avx") {
            // SAFETY: the CPU supports AVX (checked just above).
            unsafe { self.run_avx(n, a, y, p) };
            return;
        }
        self.run_portable(n, a, y, p);
    }

    /// [`Recursive::run_portable`] compiled for AVX (256-bit vectors, no FMA).
    ///
    /// # Safety
    /// The CPU must support AVX.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx")]
    unsafe fn run_avx(&mut self, n: usize, a: &[f64], y: &[f64], p: &mut [f64]) {
        self.run_portable(n, a, y, p);
    }

    #[inline(always)]
    fn run_portable(&mut self, n: usize, a: &[f64], y: &[f64], p: &mut [f64]) {
        self.reset(n);
        p.fill(0.0);
        let mut rows = a.chunks_exact(n).zip(y).peekable();
        if let Some((row, _)) = rows.peek() {
            // S₀ a₀ with S₀ = 10⁶ I (exactly what the product gives).
            for (si, &ai) in self.s.iter_mut().zip(row.iter()) {
                *si = ai / RIDGE_LAMBDA;
            }
        }
        while let Some((row, &yk)) = rows.next() {
            let denom = 1.0 + dot(row, &self.s);
            let err = yk - dot(row, p);
            for ((ui, &si), pi) in self.u.iter_mut().zip(&self.s).zip(p.iter_mut()) {
                *ui = si / denom;
                *pi += *ui * err;
            }
            if let Some((next, _)) = rows.peek() {
                self.update_and_multiply(n, next);
                core::mem::swap(&mut self.s, &mut self.t);
            }
        }
    }

    /// S ← S − s uᵀ (lower triangle) and, in the same pass, t = S a (the updated S).
    #[inline(always)]
    fn update_and_multiply(&mut self, n: usize, a: &[f64]) {
        let (s, u, t) = (&self.s[..n], &self.u[..n], &mut self.t[..n]);
        t.fill(0.0);
        let mut rest = &mut self.packed[..];
        for j in 0..n {
            let (col, tail) = core::mem::take(&mut rest).split_at_mut(n - j);
            rest = tail;
            let (uj, aj) = (u[j], a[j]);
            let Some((diag, col)) = col.split_first_mut() else {
                break;
            };
            *diag -= s[j] * uj;
            let mut acc = [*diag * aj, 0.0, 0.0, 0.0];
            let (si, ai, ti) = (&s[j + 1..], &a[j + 1..], &mut t[j + 1..]);
            let mut cc = col.chunks_exact_mut(4);
            let mut sc = si.chunks_exact(4);
            let mut ac = ai.chunks_exact(4);
            let mut tc = ti.chunks_exact_mut(4);
            for (((c4, s4), a4), t4) in cc
                .by_ref()
                .zip(sc.by_ref())
                .zip(ac.by_ref())
                .zip(tc.by_ref())
            {
                let mut v = [0.0; 4];
                for ((vl, &cl), &sl) in v.iter_mut().zip(c4.iter()).zip(s4) {
                    *vl = cl - sl * uj;
                }
                c4.copy_from_slice(&v);
                for (tl, &vl) in t4.iter_mut().zip(&v) {
                    *tl += vl * aj;
                }
                for ((al, &vl), &xl) in acc.iter_mut().zip(&v).zip(a4) {
                    *al += vl * xl;
                }
            }
            let tail = cc
                .into_remainder()
                .iter_mut()
                .zip(sc.remainder())
                .zip(ac.remainder())
                .zip(tc.into_remainder());
            for (((c, &sv), &av), tv) in tail {
                let v = *c - sv * uj;
                *c = v;
                *tv += v * aj;
                acc[0] += v * av;
            }
            t[j] += (acc[0] + acc[1]) + (acc[2] + acc[3]);
        }
    }
}

impl RidgeSolver {
    /// A solver for N = `n_params` unknowns.
    pub fn new(n_params: usize) -> Self {
        Self {
            n: n_params,
            g: Some(DMatrix::zeros(n_params, n_params)),
            rhs: DVector::zeros(n_params),
            dp: DVector::zeros(n_params),
            r: Vec::new(),
            rec: Recursive::new(n_params),
        }
    }

    /// MATLAB's own algorithm: recursive least squares over the rows of A in order, from
    /// S = 10⁶ I and p = 0, no forgetting, each row k as MATLAB's learner computes it:
    /// s = S a_k, d = 1 + a_kᵀ s, S ← S − s sᵀ / d, p ← p + S a_k (y_k − a_kᵀ p).
    /// In exact arithmetic this is the ridge problem of [`RidgeSolver::solve`]; in floating
    /// point its rounding error is about 10⁻¹⁰ relative, which on problems with a symmetric
    /// saddle (sinc) decides where training goes once the step size has grown.
    ///
    /// Implementation (same recursion, fewer operations): S is symmetric, so only its lower
    /// triangle is kept (packed, column by column); the updated S a_k is s/d (no second
    /// product with S); the rank-1 update of row k and the product S a_{k+1} of the next row
    /// are one pass over the triangle; the last row's update of S is skipped (only p is
    /// returned). Cost per row: N²/2 stored entries, 6 flops each (3·m·N² flops per epoch);
    /// allocates nothing.
    ///
    /// # Errors
    /// [`AnfisError::DataShape`] if the slice lengths disagree; [`AnfisError::LeastSquares`]
    /// if the estimate is not finite.
    pub fn solve_recursive(&mut self, a: &[f64], y: &[f64], p: &mut [f64]) -> Result<()> {
        let (n, m) = (self.n, y.len());
        if a.len() != m * n || p.len() != n {
            return Err(AnfisError::DataShape {
                values: a.len(),
                n_inputs: n,
                targets: m,
            });
        }
        self.rec.run(n, a, y, p);
        if p.iter().all(|v| v.is_finite()) {
            Ok(())
        } else {
            Err(AnfisError::LeastSquares { epoch: 0 })
        }
    }

    /// Solves for `p` given A (`y.len()` rows × N columns, row-major) and `y`.
    ///
    /// Allocates only when the number of rows grows beyond any earlier call.
    ///
    /// # Errors
    /// [`AnfisError::LeastSquares`] (with `epoch: 0`) if G is not numerically positive
    /// definite (data many orders of magnitude from 1); [`AnfisError::DataShape`] if the
    /// slice lengths disagree.
    pub fn solve(&mut self, a: &[f64], y: &[f64], p: &mut [f64]) -> Result<()> {
        let n = self.n;
        self.solve_with(a, y, p, |g| normal_lower(a, n, g))
    }

    /// [`RidgeSolver::solve`] with the lower triangle of AᵀA supplied by `gram` (column-major
    /// N × N, to be overwritten), for callers that know A's structure.
    pub(crate) fn solve_with(
        &mut self,
        a: &[f64],
        y: &[f64],
        p: &mut [f64],
        gram: impl FnOnce(&mut [f64]),
    ) -> Result<()> {
        let (n, m) = (self.n, y.len());
        if a.len() != m * n || p.len() != n {
            return Err(AnfisError::DataShape {
                values: a.len(),
                n_inputs: n,
                targets: m,
            });
        }
        if self.r.len() < m {
            self.r.resize(m, 0.0);
        }
        let mut g = self.g.take().unwrap_or_else(|| DMatrix::zeros(n, n));
        gram(g.as_mut_slice());
        for j in 0..n {
            g[(j, j)] += RIDGE_LAMBDA;
        }
        tr_mul_vec(a, n, y, self.rhs.as_mut_slice());
        let chol = Cholesky::new(g).ok_or(AnfisError::LeastSquares { epoch: 0 })?;
        chol.solve_mut(&mut self.rhs);
        p.copy_from_slice(self.rhs.as_slice());
        // One refinement step: dp = G⁻¹ (Aᵀ (y − A p) − λ p).
        let r = &mut self.r[..m];
        for (k, rk) in r.iter_mut().enumerate() {
            *rk = y[k] - dot(&a[k * n..(k + 1) * n], p);
        }
        tr_mul_vec(a, n, r, self.dp.as_mut_slice());
        for (d, &pj) in self.dp.iter_mut().zip(p.iter()) {
            *d -= RIDGE_LAMBDA * pj;
        }
        chol.solve_mut(&mut self.dp);
        for (pj, d) in p.iter_mut().zip(self.dp.iter()) {
            *pj += d;
        }
        self.g = Some(chol.unpack_dirty());
        if p.iter().all(|v| v.is_finite()) {
            Ok(())
        } else {
            Err(AnfisError::LeastSquares { epoch: 0 })
        }
    }
}

/// Lower triangle of AᵀA into column-major `g` (N × N), A row-major with N columns.
fn normal_lower(a: &[f64], n: usize, g: &mut [f64]) {
    g.fill(0.0);
    let mut rows = a.chunks_exact(4 * n);
    for block in rows.by_ref() {
        let (r0, rest) = block.split_at(n);
        let (r1, rest) = rest.split_at(n);
        let (r2, r3) = rest.split_at(n);
        for q in 0..n {
            let (c0, c1, c2, c3) = (r0[q], r1[q], r2[q], r3[q]);
            let col = &mut g[q * n + q..(q + 1) * n];
            let it = col
                .iter_mut()
                .zip(&r0[q..])
                .zip(&r1[q..])
                .zip(&r2[q..])
                .zip(&r3[q..]);
            for ((((gp, a0), a1), a2), a3) in it {
                *gp += c0 * a0 + c1 * a1 + c2 * a2 + c3 * a3;
            }
        }
    }
    for row in rows.remainder().chunks_exact(n) {
        for q in 0..n {
            let c = row[q];
            if c == 0.0 {
                continue;
            }
            let col = &mut g[q * n + q..(q + 1) * n];
            for (gp, ap) in col.iter_mut().zip(&row[q..]) {
                *gp += c * ap;
            }
        }
    }
}

/// Scratch buffers for [`gram_kron`].
#[derive(Debug, Clone)]
pub(crate) struct KronScratch {
    /// (K(K+1)/2) × (R(R+1)/2) accumulators Σ_k x̃_i x̃_j · w̄_r w̄_s.
    h: Vec<f64>,
    /// Four rows of pair products w̄_r w̄_s.
    u: Vec<f64>,
    /// Four rows of products x̃_i x̃_j.
    v: Vec<f64>,
}

impl KronScratch {
    pub(crate) fn new(n_inputs: usize, n_rules: usize) -> Self {
        let k = n_inputs + 1;
        let (nij, npairs) = (k * (k + 1) / 2, n_rules * (n_rules + 1) / 2);
        Self {
            h: vec![0.0; nij * npairs],
            u: vec![0.0; 4 * npairs],
            v: vec![0.0; 4 * nij],
        }
    }
}

/// Unique products of one regression row: u = (w̄_r w̄_s)_{r≥s}, v = (x̃_i x̃_j)_{i≥j}.
fn row_products(w: &[f64], x: &[f64], u: &mut [f64], v: &mut [f64]) {
    let mut q = 0;
    for (r, &wr) in w.iter().enumerate() {
        for (uq, &ws) in u[q..=q + r].iter_mut().zip(&w[..=r]) {
            *uq = wr * ws;
        }
        q += r + 1;
    }
    let n = x.len();
    let xt = |i: usize| if i < n { x[i] } else { 1.0 };
    let mut q = 0;
    for i in 0..=n {
        for j in 0..=i {
            v[q] = xt(i) * xt(j);
            q += 1;
        }
    }
}

/// Lower triangle of AᵀA for the linear-consequent regression A_k = w̄_k ⊗ [x_k, 1]:
/// G[(r,i),(s,j)] = Σ_k (w̄_r w̄_s)_k (x̃_i x̃_j)_k, accumulated over the unique products
/// (R(R+1)/2 · K(K+1)/2 per row instead of N(N+1)/2, four rows per pass), then scattered
/// into `g`.
pub(crate) fn gram_kron(
    wbar: &[f64],
    x: &[f64],
    n: usize,
    n_rules: usize,
    s: &mut KronScratch,
    g: &mut [f64],
) {
    let k = n + 1;
    let (nij, npairs) = (k * (k + 1) / 2, n_rules * (n_rules + 1) / 2);
    s.h.fill(0.0);
    let m = wbar.len() / n_rules.max(1);
    let mut row = 0;
    while row < m {
        let rows = (m - row).min(4);
        for t in 0..rows {
            let kk = row + t;
            row_products(
                &wbar[kk * n_rules..(kk + 1) * n_rules],
                &x[kk * n..(kk + 1) * n],
                &mut s.u[t * npairs..(t + 1) * npairs],
                &mut s.v[t * nij..(t + 1) * nij],
            );
        }
        let (u, v) = (&s.u, &s.v);
        for (ij, h) in s.h.chunks_exact_mut(npairs).enumerate() {
            if rows == 4 {
                let (c0, c1, c2, c3) = (v[ij], v[nij + ij], v[2 * nij + ij], v[3 * nij + ij]);
                let (u0, rest) = u.split_at(npairs);
                let (u1, rest) = rest.split_at(npairs);
                let (u2, u3) = rest.split_at(npairs);
                let it = h.iter_mut().zip(u0).zip(u1).zip(u2).zip(&u3[..npairs]);
                for ((((hq, a0), a1), a2), a3) in it {
                    *hq += c0 * a0 + c1 * a1 + c2 * a2 + c3 * a3;
                }
            } else {
                for t in 0..rows {
                    let c = v[t * nij + ij];
                    for (hq, &uq) in h.iter_mut().zip(&u[t * npairs..(t + 1) * npairs]) {
                        *hq += c * uq;
                    }
                }
            }
        }
        row += rows;
    }
    let big_n = n_rules * k;
    let sym = |i: usize, j: usize| {
        if i >= j {
            i * (i + 1) / 2 + j
        } else {
            j * (j + 1) / 2 + i
        }
    };
    for r in 0..n_rules {
        for sr in 0..=r {
            let pair = r * (r + 1) / 2 + sr;
            for i in 0..k {
                let jmax = if r == sr { i + 1 } else { k };
                for j in 0..jmax {
                    let (row, col) = (r * k + i, sr * k + j);
                    g[col * big_n + row] = s.h[sym(i, j) * npairs + pair];
                }
            }
        }
    }
}

/// out = Aᵀ v, A row-major with N columns.
fn tr_mul_vec(a: &[f64], n: usize, v: &[f64], out: &mut [f64]) {
    out.fill(0.0);
    for (row, &vk) in a.chunks_exact(n).zip(v) {
        for (o, &x) in out.iter_mut().zip(row) {
            *o += vk * x;
        }
    }
}

/// Σ a_i b_i.
#[inline]
pub(crate) fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The row-by-row recursion as MATLAB's learner writes it (full S, S a twice per row).
    fn recursive_reference(a: &[f64], y: &[f64], n: usize) -> Vec<f64> {
        let mut s = vec![0.0; n * n];
        for j in 0..n {
            s[j * n + j] = 1.0 / RIDGE_LAMBDA;
        }
        let mut p = vec![0.0; n];
        let mul = |s: &[f64], row: &[f64]| -> Vec<f64> {
            (0..n)
                .map(|i| (0..n).map(|j| s[i * n + j] * row[j]).sum())
                .collect()
        };
        for (row, &yk) in a.chunks_exact(n).zip(y) {
            let sa = mul(&s, row);
            let denom = 1.0 + dot(row, &sa);
            for i in 0..n {
                for j in 0..n {
                    s[i * n + j] -= sa[i] * sa[j] / denom;
                }
            }
            let err = yk - dot(row, &p);
            for (pj, v) in p.iter_mut().zip(mul(&s, row)) {
                *pj += v * err;
            }
        }
        p
    }

    #[test]
    fn packed_recursion_equals_the_reference_recursion() {
        let mut state = 987654321u64;
        let mut rnd = || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        for (m, n) in [(1, 1), (3, 5), (40, 7), (121, 48), (200, 13)] {
            let a: Vec<f64> = (0..m * n).map(|_| 2.0 * rnd() - 1.0).collect();
            let y: Vec<f64> = (0..m).map(|_| rnd()).collect();
            let mut p = vec![0.0; n];
            let mut solver = RidgeSolver::new(n);
            // Twice: the state is reset between calls.
            for _ in 0..2 {
                solver.solve_recursive(&a, &y, &mut p).unwrap();
                let reference = recursive_reference(&a, &y, n);
                let scale = reference.iter().fold(1.0f64, |acc, v| acc.max(v.abs()));
                for (got, want) in p.iter().zip(&reference) {
                    assert!(
                        (got - want).abs() <= 1e-9 * scale,
                        "m {m} n {n}: {got} vs {want}"
                    );
                }
            }
        }
    }

    #[test]
    fn kronecker_gram_equals_the_dense_one() {
        let (m, n, r) = (37, 3, 5);
        let k = n + 1;
        let mut state = 12345u64;
        let mut rnd = || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        let x: Vec<f64> = (0..m * n).map(|_| 4.0 * rnd() - 2.0).collect();
        let wbar: Vec<f64> = (0..m * r).map(|_| rnd()).collect();
        let big_n = r * k;
        let mut a = vec![0.0; m * big_n];
        for row in 0..m {
            for q in 0..r {
                for i in 0..n {
                    a[row * big_n + q * k + i] = wbar[row * r + q] * x[row * n + i];
                }
                a[row * big_n + q * k + n] = wbar[row * r + q];
            }
        }
        let mut dense = vec![0.0; big_n * big_n];
        normal_lower(&a, big_n, &mut dense);
        let mut kron = vec![0.0; big_n * big_n];
        gram_kron(&wbar, &x, n, r, &mut KronScratch::new(n, r), &mut kron);
        for col in 0..big_n {
            for row in col..big_n {
                let (d, g) = (dense[col * big_n + row], kron[col * big_n + row]);
                assert!(
                    (d - g).abs() <= 1e-12 * (1.0 + d.abs()),
                    "({row},{col}): {d} vs {g}"
                );
            }
        }
    }
}
