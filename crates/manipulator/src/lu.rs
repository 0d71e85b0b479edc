//! LU factorisation with partial pivoting of a square task Jacobian (J⁻¹ v for chains).

use fuzzymap_real::Real;

use crate::error::{ManipulatorError, Result};

/// P J = L U, packed: U on and above the diagonal, L (unit diagonal) below; `perm[i]` is the
/// row of J that became row i.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TaskLu<R, const N: usize> {
    lu: [[R; N]; N],
    perm: [usize; N],
}

/// Factors J; a pivot |u_kk| ≤ `relative_tol` · max |J_ij| (or a non-finite one) is singular.
pub(crate) fn lu_factor<R: Real, const N: usize>(
    j: &[[R; N]; N],
    relative_tol: R,
) -> Result<TaskLu<R, N>> {
    let scale = j.iter().flatten().fold(R::ZERO, |m, x| m.max(x.abs()));
    let tol = relative_tol * scale;
    let mut lu = *j;
    let mut perm: [usize; N] = core::array::from_fn(|i| i);
    let mut det = R::ONE;
    for k in 0..N {
        let p = (k..N).fold(k, |best, i| {
            if lu[i][k].abs() > lu[best][k].abs() {
                i
            } else {
                best
            }
        });
        let pivot = lu[p][k];
        if !pivot.is_finite() || pivot.abs() <= tol {
            return Err(ManipulatorError::Singular {
                dim: N,
                column: k,
                pivot: pivot.to_f64(),
                tolerance: tol.to_f64(),
                det: (det * pivot).to_f64(),
            });
        }
        if p != k {
            lu.swap(p, k);
            perm.swap(p, k);
            det = -det;
        }
        det *= pivot;
        let pivot_row = lu[k];
        for row in lu.iter_mut().skip(k + 1) {
            let l = row[k] / pivot;
            row[k] = l;
            for (x, u) in row.iter_mut().zip(&pivot_row).skip(k + 1) {
                *x -= l * *u;
            }
        }
    }
    Ok(TaskLu { lu, perm })
}

/// Solves J x = v with the factorisation.
pub(crate) fn lu_solve<R: Real, const N: usize>(f: &TaskLu<R, N>, v: &[R; N]) -> [R; N] {
    let mut x: [R; N] = core::array::from_fn(|i| v[f.perm[i]]);
    for i in 0..N {
        for k in 0..i {
            let t = f.lu[i][k] * x[k];
            x[i] -= t;
        }
    }
    for i in (0..N).rev() {
        for k in i + 1..N {
            let t = f.lu[i][k] * x[k];
            x[i] -= t;
        }
        x[i] /= f.lu[i][i];
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_system_that_needs_pivoting() {
        let j = [[0.0, 2.0, 1.0], [1.0, 1.0, 0.0], [3.0, 0.0, 1.0]];
        let f = lu_factor(&j, 1e-9).unwrap();
        let x = lu_solve(&f, &[3.0, 2.0, 4.0]);
        for (xi, e) in x.iter().zip([1.0, 1.0, 1.0]) {
            assert!((xi - e).abs() < 1e-14, "{x:?}");
        }
    }

    #[test]
    fn a_rank_deficient_matrix_is_singular() {
        let j = [[1.0, 2.0, 3.0], [2.0, 4.0, 6.0], [0.0, 1.0, 1.0]];
        assert!(matches!(
            lu_factor(&j, 1e-9),
            Err(ManipulatorError::Singular { dim: 3, .. })
        ));
    }
}
