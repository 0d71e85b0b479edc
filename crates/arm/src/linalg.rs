//! 2-vectors and 2×2 matrices: all the linear algebra a planar two-link arm needs, no_std and
//! allocation-free, generic over [`Real`].

use core::ops::{Add, Mul, Sub};

use fuzzymap_real::Real;

/// A 2-vector `[x, y]` (metres, radians, N m, … depending on the space it lives in).
pub type Vec2<R> = [R; 2];

/// A 2×2 matrix, row-major: `m.0[row][col]`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Mat2<R>(pub [[R; 2]; 2]);

impl<R: Real> Mat2<R> {
    /// The matrix `[[a, b], [c, d]]`.
    #[inline]
    pub fn new(a: R, b: R, c: R, d: R) -> Self {
        Mat2([[a, b], [c, d]])
    }
    /// The identity.
    #[inline]
    pub fn identity() -> Self {
        Self::new(R::ONE, R::ZERO, R::ZERO, R::ONE)
    }
    /// The diagonal matrix diag(a, d).
    #[inline]
    pub fn diag(a: R, d: R) -> Self {
        Self::new(a, R::ZERO, R::ZERO, d)
    }
    /// Element (row, col), 0-based.
    #[inline]
    pub fn at(&self, row: usize, col: usize) -> R {
        self.0[row][col]
    }
    /// The transpose.
    #[inline]
    pub fn transpose(&self) -> Self {
        let m = &self.0;
        Self::new(m[0][0], m[1][0], m[0][1], m[1][1])
    }
    /// The determinant.
    #[inline]
    pub fn det(&self) -> R {
        let m = &self.0;
        m[0][0] * m[1][1] - m[0][1] * m[1][0]
    }
    /// The inverse, `None` when the determinant is exactly zero or not finite.
    #[inline]
    pub fn inverse(&self) -> Option<Self> {
        let d = self.det();
        if d == R::ZERO || !d.is_finite() {
            return None;
        }
        let m = &self.0;
        let inv = R::ONE / d;
        Some(Self::new(
            m[1][1] * inv,
            -m[0][1] * inv,
            -m[1][0] * inv,
            m[0][0] * inv,
        ))
    }
    /// The matrix times a vector.
    #[inline]
    pub fn mul_vec(&self, v: Vec2<R>) -> Vec2<R> {
        let m = &self.0;
        [
            m[0][0] * v[0] + m[0][1] * v[1],
            m[1][0] * v[0] + m[1][1] * v[1],
        ]
    }
    /// The matrix times a scalar.
    #[inline]
    pub fn scale(&self, s: R) -> Self {
        let m = &self.0;
        Self::new(m[0][0] * s, m[0][1] * s, m[1][0] * s, m[1][1] * s)
    }
    /// The smallest eigenvalue of the symmetric part (M + Mᵀ)/2 (closed form).
    pub fn sym_min_eigenvalue(&self) -> R {
        let m = &self.0;
        let half = R::from_f64(0.5);
        let a = m[0][0];
        let d = m[1][1];
        let b = (m[0][1] + m[1][0]) * half;
        let mean = (a + d) * half;
        let dev = (a - d) * half;
        mean - (dev * dev + b * b).sqrt()
    }
    /// True when every element is finite.
    pub fn is_finite(&self) -> bool {
        self.0.iter().flatten().all(|x| x.is_finite())
    }
}

impl<R: Real> Mul for Mat2<R> {
    type Output = Mat2<R>;
    #[inline]
    fn mul(self, o: Mat2<R>) -> Mat2<R> {
        let a = &self.0;
        let b = &o.0;
        Mat2::new(
            a[0][0] * b[0][0] + a[0][1] * b[1][0],
            a[0][0] * b[0][1] + a[0][1] * b[1][1],
            a[1][0] * b[0][0] + a[1][1] * b[1][0],
            a[1][0] * b[0][1] + a[1][1] * b[1][1],
        )
    }
}

impl<R: Real> Add for Mat2<R> {
    type Output = Mat2<R>;
    #[inline]
    fn add(self, o: Mat2<R>) -> Mat2<R> {
        let a = &self.0;
        let b = &o.0;
        Mat2::new(
            a[0][0] + b[0][0],
            a[0][1] + b[0][1],
            a[1][0] + b[1][0],
            a[1][1] + b[1][1],
        )
    }
}

impl<R: Real> Sub for Mat2<R> {
    type Output = Mat2<R>;
    #[inline]
    fn sub(self, o: Mat2<R>) -> Mat2<R> {
        let a = &self.0;
        let b = &o.0;
        Mat2::new(
            a[0][0] - b[0][0],
            a[0][1] - b[0][1],
            a[1][0] - b[1][0],
            a[1][1] - b[1][1],
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn inverse_times_matrix_is_identity() {
        let m = Mat2::new(2.0_f64, 1.0, -0.5, 3.0);
        let i = m * m.inverse().unwrap();
        assert_relative_eq!(i.at(0, 0), 1.0, epsilon = 1e-15);
        assert_relative_eq!(i.at(0, 1), 0.0, epsilon = 1e-15);
        assert_relative_eq!(i.at(1, 1), 1.0, epsilon = 1e-15);
    }

    #[test]
    fn min_eigenvalue_of_symmetric_part() {
        let m = Mat2::new(2.0_f64, 1.0, 1.0, 2.0);
        assert_relative_eq!(m.sym_min_eigenvalue(), 1.0, epsilon = 1e-15);
        assert!(Mat2::new(1.0_f64, 2.0, 3.0, 4.0).inverse().is_some());
        assert!(Mat2::new(1.0_f64, 2.0, 2.0, 4.0).inverse().is_none());
    }
}
