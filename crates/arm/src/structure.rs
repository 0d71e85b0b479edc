//! The exact structure of Jᵀ and B J⁻¹: a rotation by the end effector's angle times matrices
//! that depend on the radius alone (spec/experiment.md "Structure"; used by the `structured`
//! fuzzy maps and the `PdFmtStructured` controller).
//!
//! With p = r (cos θ, sin θ), θ = q1 + β, β = atan2(l2 sin q2, l1 + l2 cos q2) and γ = q2 − β,
//!
//! ```text
//! J      = R(θ) K(r),           K(r) = [[0, −l2 sin γ], [r, l2 cos γ]]
//! Jᵀ     = Kᵀ(r) R(−θ),         Kᵀ   = [[0, r], [kt21, kt22]],  kt21 = −l2 sin γ, kt22 = l2 cos γ
//! B J⁻¹  = BK(r) R(−θ),         BK   = B(q2(r)) K(r)⁻¹ = [[bk11, bk12], [bk21, bk22]]
//! R(−θ)  = [[c, s], [−s, c]],   c = x / r, s = y / r
//! ```
//!
//! On one elbow branch q2 is a function of r alone:
//! cos q2 = (r² − l1² − l2²) / (2 l1 l2), sin q2 = ±√(1 − cos² q2) (+ for [`Elbow::Positive`]),
//! and then, without any arctangent,
//! sin γ = l1 sin q2 / r, cos γ = (l1 cos q2 + l2) / r, det K = r l2 sin γ = l1 l2 sin q2 = det J.

use fuzzymap_real::Real;

use crate::arm::{Arm, Elbow, SINGULARITY_TOLERANCE};
use crate::error::{ArmError, Result};
use crate::linalg::Mat2;

/// The radius-dependent factors of Jᵀ and B J⁻¹ at one radius (see the module docs).
///
/// | Field | Unit | Meaning |
/// |---|---|---|
/// | `kt21` | m | −l2 sin γ(r), element (2, 1) of Kᵀ (element (1, 1) is 0, (1, 2) is r) |
/// | `kt22` | m | l2 cos γ(r), element (2, 2) of Kᵀ |
/// | `bk` | kg m | B(q2(r)) K(r)⁻¹; `bk.at(i, j)` is bk(i+1)(j+1) |
///
/// Jᵀ = [[0, r], [kt21, kt22]] · [[c, s], [−s, c]] and B J⁻¹ = bk · [[c, s], [−s, c]], with
/// (c, s) = p / ‖p‖ the unit vector towards the end effector.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StructuredFactors<R> {
    /// −l2 sin γ, m.
    pub kt21: R,
    /// l2 cos γ, m.
    pub kt22: R,
    /// B K⁻¹, kg m.
    pub bk: Mat2<R>,
}

impl<R: Real> StructuredFactors<R> {
    /// Kᵀ(r) = [[0, r], [kt21, kt22]], m, at the radius `radius`, m, these factors were made for.
    #[inline]
    pub fn k_transpose(&self, radius: R) -> Mat2<R> {
        Mat2::new(R::ZERO, radius, self.kt21, self.kt22)
    }

    /// Jᵀ = Kᵀ(r) R(−θ), m, from the radius, m, and the unit direction (c, s) = p / ‖p‖.
    #[inline]
    pub fn jacobian_transpose(&self, radius: R, c: R, s: R) -> Mat2<R> {
        self.k_transpose(radius) * rotation_neg(c, s)
    }

    /// B J⁻¹ = BK(r) R(−θ), kg m, from the unit direction (c, s) = p / ‖p‖.
    #[inline]
    pub fn b_jinv(&self, c: R, s: R) -> Mat2<R> {
        self.bk * rotation_neg(c, s)
    }
}

/// R(−θ) = [[c, s], [−s, c]] for the unit direction (c, s) = (cos θ, sin θ).
#[inline]
pub fn rotation_neg<R: Real>(c: R, s: R) -> Mat2<R> {
    Mat2::new(c, s, -s, c)
}

/// The exact radius-dependent factors kt21, kt22 and B K⁻¹ at `radius`, m, on the `elbow`
/// branch (module docs: the functions the `structured` maps are trained on).
///
/// Works for any arm parameters and both rotor models (B is evaluated through
/// [`Arm::mass_matrix_from_cos`], so `RotorModel::Complete` is honoured).
///
/// # Errors
/// [`ArmError::NonFinite`] for a non-finite radius; [`ArmError::Unreachable`] outside
/// |l1 − l2| ≤ r ≤ l1 + l2 (with x = r, y = 0); [`ArmError::Singular`] when
/// |sin q2| ≤ [`SINGULARITY_TOLERANCE`] (q1 is reported as 0: the factors do not depend on it).
///
/// # Example
/// ```
/// use fuzzymap_arm::{structured_factors, Arm, ArmParams, Elbow};
/// let arm = Arm::new(ArmParams::table1())?;
/// let f = structured_factors(&arm, 0.4, Elbow::Positive)?;
/// // At θ = 0 (p on the x axis) Jᵀ = Kᵀ.
/// let q = arm.inverse_kinematics([0.4, 0.0], Elbow::Positive)?;
/// let jt = arm.jacobian(q).transpose();
/// assert!((jt.at(1, 0) - f.kt21).abs() < 1e-12 && (jt.at(1, 1) - f.kt22).abs() < 1e-12);
/// # Ok::<(), fuzzymap_arm::ArmError>(())
/// ```
pub fn structured_factors<R: Real>(
    arm: &Arm<R>,
    radius: R,
    elbow: Elbow,
) -> Result<StructuredFactors<R>> {
    if !radius.is_finite() {
        return Err(ArmError::NonFinite { what: "radius" });
    }
    let a = arm.params();
    let two = R::from_f64(2.0);
    let c2 = (radius * radius - a.l1 * a.l1 - a.l2 * a.l2) / (two * a.l1 * a.l2);
    let tol = R::from_f64(1e-12);
    if radius < R::ZERO || c2 > R::ONE + tol || c2 < -R::ONE - tol {
        return Err(ArmError::Unreachable {
            x: radius.to_f64(),
            y: 0.0,
            radius: radius.to_f64(),
            r_min: (a.l1 - a.l2).abs().to_f64(),
            r_max: (a.l1 + a.l2).to_f64(),
        });
    }
    let c2 = c2.min(R::ONE).max(-R::ONE);
    let mut s2 = (R::ONE - c2 * c2).max(R::ZERO).sqrt();
    if elbow == Elbow::Negative {
        s2 = -s2;
    }
    let det = a.l1 * a.l2 * s2;
    if s2.abs() <= R::from_f64(SINGULARITY_TOLERANCE) {
        return Err(ArmError::Singular {
            q1: 0.0,
            q2: s2.atan2(c2).to_f64(),
            det: det.to_f64(),
        });
    }
    // sin γ = l1 s2 / r, cos γ = (l1 c2 + l2) / r.
    let sin_g = a.l1 * s2 / radius;
    let cos_g = (a.l1 * c2 + a.l2) / radius;
    let kt21 = -a.l2 * sin_g;
    let kt22 = a.l2 * cos_g;
    // K⁻¹ = (1 / det K) [[l2 cos γ, l2 sin γ], [−r, 0]].
    let inv = R::ONE / det;
    let k_inv = Mat2::new(kt22 * inv, -kt21 * inv, -radius * inv, R::ZERO);
    let bk = arm.mass_matrix_from_cos(c2) * k_inv;
    Ok(StructuredFactors { kt21, kt22, bk })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::arm::to_polar;
    use crate::params::{ArmParams, RotorModel};
    use approx::assert_abs_diff_eq;

    fn check_reproduces(arm: &Arm<f64>, elbow: Elbow) {
        // The paper's mapping domain: angle 0–90°, radius 0.295–0.495 m, on a 41 × 41 grid.
        for i in 0..=40 {
            for k in 0..=40 {
                let angle = core::f64::consts::FRAC_PI_2 * f64::from(i) / 40.0;
                let radius = 0.295 + 0.2 * f64::from(k) / 40.0;
                let p = [radius * angle.cos(), radius * angle.sin()];
                let q = arm.inverse_kinematics(p, elbow).unwrap();
                let jt = arm.jacobian(q).transpose();
                let bjinv = arm.b_jinv(q).unwrap();
                let (_, r) = to_polar(p);
                let f = structured_factors(arm, r, elbow).unwrap();
                let (c, s) = (p[0] / r, p[1] / r);
                let jt_s = f.jacobian_transpose(r, c, s);
                let bj_s = f.b_jinv(c, s);
                for row in 0..2 {
                    for col in 0..2 {
                        assert_abs_diff_eq!(jt_s.at(row, col), jt.at(row, col), epsilon = 1e-12);
                        assert_abs_diff_eq!(bj_s.at(row, col), bjinv.at(row, col), epsilon = 1e-12);
                    }
                }
            }
        }
    }

    #[test]
    fn exact_factors_reproduce_jt_and_bjinv_over_the_domain() {
        let arm = Arm::new(ArmParams::table1()).unwrap();
        check_reproduces(&arm, Elbow::Positive);
        check_reproduces(&arm, Elbow::Negative);
    }

    #[test]
    fn exact_factors_with_complete_rotor_and_unequal_links() {
        let mut p = ArmParams::table1();
        p.rotor = RotorModel::Complete;
        p.l1 = 0.3;
        p.l2 = 0.22;
        let arm = Arm::new(p).unwrap();
        // Radius grid 0.295–0.495 lies inside 0.08–0.52 m.
        check_reproduces(&arm, Elbow::Positive);
    }

    #[test]
    fn errors_outside_annulus_and_at_singularity() {
        let arm = Arm::new(ArmParams::table1()).unwrap();
        assert!(matches!(
            structured_factors(&arm, 0.6, Elbow::Positive),
            Err(ArmError::Unreachable { .. })
        ));
        assert!(matches!(
            structured_factors(&arm, f64::NAN, Elbow::Positive),
            Err(ArmError::NonFinite { .. })
        ));
        match structured_factors(&arm, 0.5, Elbow::Positive) {
            Err(ArmError::Singular { det, .. }) => assert!(det.abs() < 1e-9),
            other => panic!("expected Singular, got {other:?}"),
        }
    }
}
