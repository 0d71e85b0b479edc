//! Plain-array linear algebra for the laws: every sum runs in index order starting from the
//! first product, so that N = 2 gives exactly the bits of `fuzzymap_arm::Mat2`.

use fuzzymap_real::Real;

/// A v for an M × N matrix A (row-major `a[row][col]`) and an N-vector v.
#[inline]
pub fn mat_vec<R: Real, const N: usize, const M: usize>(a: &[[R; N]; M], v: &[R; N]) -> [R; M] {
    core::array::from_fn(|i| {
        let row = &a[i];
        let mut s = row[0] * v[0];
        for k in 1..N {
            s += row[k] * v[k];
        }
        s
    })
}

/// Aᵀ v for an M × N matrix A and an M-vector v (an N-vector).
#[inline]
pub fn mat_t_vec<R: Real, const N: usize, const M: usize>(a: &[[R; N]; M], v: &[R; M]) -> [R; N] {
    core::array::from_fn(|j| {
        let mut s = a[0][j] * v[0];
        for k in 1..M {
            s += a[k][j] * v[k];
        }
        s
    })
}

/// a + b, element-wise.
#[inline]
pub fn add<R: Real, const N: usize>(a: &[R; N], b: &[R; N]) -> [R; N] {
    core::array::from_fn(|i| a[i] + b[i])
}

/// a − b, element-wise.
#[inline]
pub fn sub<R: Real, const N: usize>(a: &[R; N], b: &[R; N]) -> [R; N] {
    core::array::from_fn(|i| a[i] - b[i])
}

/// s a.
#[inline]
pub fn scale<R: Real, const N: usize>(s: R, a: &[R; N]) -> [R; N] {
    core::array::from_fn(|i| s * a[i])
}

#[cfg(test)]
mod tests {
    use super::*;
    use fuzzymap_arm::Mat2;

    #[test]
    fn two_by_two_products_are_mat2_bits() {
        let m = Mat2::new(0.1_f64, -0.7, 1.3e-3, 2.9);
        let v = [0.31_f64, -1.7e2];
        let bits = |a: [f64; 2]| a.map(f64::to_bits);
        assert_eq!(bits(mat_vec(&m.0, &v)), bits(m.mul_vec(v)));
        assert_eq!(bits(mat_t_vec(&m.0, &v)), bits(m.transpose().mul_vec(v)));
    }

    #[test]
    fn rectangular_products() {
        let a = [[1.0_f64, 2.0, 3.0], [4.0, 5.0, 6.0]];
        assert!(mat_vec(&a, &[1.0, 0.0, -1.0])
            .iter()
            .all(|x| (x + 2.0).abs() < 1e-15));
        assert!(mat_t_vec(&a, &[1.0, -1.0])
            .iter()
            .all(|x| (x + 3.0).abs() < 1e-15));
    }
}
