//! SO(3) exponential and logarithm for the pose task's orientation coordinates: the rotation
//! vector θ = angle · axis (rad, |θ| ≤ π) of a rotation matrix, in base axes.

use fuzzymap_chain::{Mat3, Vec3};
use fuzzymap_real::Real;

/// Below this sin θ the logarithm uses its series (θ ≈ 0) or the symmetric part (θ ≈ π).
const SMALL_SINE: f64 = 1e-6;

fn norm<R: Real>(v: &Vec3<R>) -> R {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

/// A Bᵀ for 3 × 3 matrices.
pub(crate) fn mul_transpose<R: Real>(a: &Mat3<R>, b: &Mat3<R>) -> Mat3<R> {
    core::array::from_fn(|i| {
        core::array::from_fn(|j| a[i][0] * b[j][0] + a[i][1] * b[j][1] + a[i][2] * b[j][2])
    })
}

/// The rotation vector θ of R (log: R = exp([θ]×)), rad, angle in [0, π].
pub(crate) fn log<R: Real>(r: &Mat3<R>) -> Vec3<R> {
    let half = R::from_f64(0.5);
    // sin θ · axis, from the skew part.
    let w = [
        (r[2][1] - r[1][2]) * half,
        (r[0][2] - r[2][0]) * half,
        (r[1][0] - r[0][1]) * half,
    ];
    let s = norm(&w);
    let c = (r[0][0] + r[1][1] + r[2][2] - R::ONE) * half;
    let theta = s.atan2(c);
    if s > R::from_f64(SMALL_SINE) {
        let k = theta / s;
        return [w[0] * k, w[1] * k, w[2] * k];
    }
    if c > R::ZERO {
        // θ ≈ 0: θ / sin θ = 1 + θ²/6 + O(θ⁴).
        let k = R::ONE + s * s / R::from_f64(6.0);
        return [w[0] * k, w[1] * k, w[2] * k];
    }
    // θ ≈ π: a aᵀ = (sym(R) − cos θ I) / (1 − cos θ); the largest diagonal gives the axis.
    let d = R::ONE - c;
    let sym = |i: usize, j: usize| {
        let e = (r[i][j] + r[j][i]) * half;
        if i == j {
            (e - c) / d
        } else {
            e / d
        }
    };
    let k = (0..3).fold(
        0,
        |best, i| if sym(i, i) > sym(best, best) { i } else { best },
    );
    let mut axis: Vec3<R> = core::array::from_fn(|i| sym(i, k));
    let n = norm(&axis);
    axis = axis.map(|x| x / n);
    if axis[0] * w[0] + axis[1] * w[1] + axis[2] * w[2] < R::ZERO {
        axis = axis.map(|x| -x);
    }
    axis.map(|x| x * theta)
}

/// R = exp([θ]×) (Rodrigues: I + (sin θ/θ) [θ]× + ((1 − cos θ)/θ²) [θ]×²).
pub(crate) fn exp<R: Real>(theta: &Vec3<R>) -> Mat3<R> {
    let t2 = theta[0] * theta[0] + theta[1] * theta[1] + theta[2] * theta[2];
    let (a, b) = if t2 > R::from_f64(1e-12) {
        let t = t2.sqrt();
        let (s, c) = t.sin_cos();
        (s / t, (R::ONE - c) / t2)
    } else {
        // Series to O(θ⁴) (t² ≤ 1e-12: the dropped terms are below 1e-25).
        (
            R::ONE - t2 / R::from_f64(6.0),
            R::from_f64(0.5) - t2 / R::from_f64(24.0),
        )
    };
    let [x, y, z] = *theta;
    let k = [[R::ZERO, -z, y], [z, R::ZERO, -x], [-y, x, R::ZERO]];
    core::array::from_fn(|i| {
        core::array::from_fn(|j| {
            let k2 = k[i][0] * k[0][j] + k[i][1] * k[1][j] + k[i][2] * k[2][j];
            let id = if i == j { R::ONE } else { R::ZERO };
            id + a * k[i][j] + b * k2
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: &Vec3<f64>, b: &Vec3<f64>, tol: f64) -> bool {
        a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tol)
    }

    #[test]
    fn log_inverts_exp_from_zero_to_pi() {
        for &angle in &[0.0, 1e-9, 1e-4, 0.3, 1.5, 3.0, core::f64::consts::PI - 1e-7] {
            let axis = [0.48, -0.6, 0.64];
            let theta = axis.map(|a| a * angle);
            let back = log(&exp(&theta));
            assert!(
                close(&back, &theta, 1e-9),
                "angle {angle}: {back:?} vs {theta:?}"
            );
        }
    }

    #[test]
    fn log_of_a_half_turn_has_angle_pi() {
        let theta = [0.0, 0.0, core::f64::consts::PI];
        let back = log(&exp(&theta));
        assert!((norm(&back) - core::f64::consts::PI).abs() < 1e-12);
        assert!(back[0].abs() < 1e-9 && back[1].abs() < 1e-9);
    }
}
