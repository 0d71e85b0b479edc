//! The arm: kinematics (Eq. 6), dynamics (Eq. 1, 4, 5, 7) and the operational-space terms
//! (Eq. 2–3) of the planar two-link SCARA.

use fuzzymap_real::Real;

use crate::error::{ArmError, Result};
use crate::linalg::{Mat2, Vec2};
use crate::params::{ArmParams, RotorModel};

/// Which inverse-kinematics branch.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Elbow {
    /// q2 > 0 (the paper's branch, spec/experiment.md).
    #[default]
    Positive,
    /// q2 < 0.
    Negative,
}

/// |det J| / (l1 l2) = |sin q2| at or below which J is treated as singular.
pub const SINGULARITY_TOLERANCE: f64 = 1e-9;

/// A validated arm with its derived constants.
///
/// Derived constants (Eq. 4): h = m2 l1 lc2 + (m3 + m4) l2 l1,
/// a2 = i2 + i3 + i4 + m2 lc2² + (m3 + m4) l2², a1 = a2 + i1 + (m2 + m3 + m4) l1² + m1 lc1² + j1 kr².
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Arm<R> {
    params: ArmParams<R>,
    /// h, kg m².
    h: R,
    /// Constant part of B11, kg m².
    b11: R,
    /// Constant part of B12 = B21, kg m².
    b12: R,
    /// B22, kg m².
    b22: R,
    /// The singularity threshold on |det J|, m²: [`SINGULARITY_TOLERANCE`] · l1 l2.
    det_tol: R,
}

impl<R: Real> Arm<R> {
    /// Validates the parameters and precomputes the constants of Eq. 4.
    ///
    /// # Errors
    /// [`ArmError::InvalidParameter`] naming the key.
    ///
    /// # Example
    /// ```
    /// use fuzzymap_arm::{Arm, ArmParams};
    /// let arm = Arm::new(ArmParams::table1())?;
    /// assert!((arm.mass_matrix([0.0, 0.0]).at(1, 1) - 1.341142).abs() < 1e-12);
    /// # Ok::<(), fuzzymap_arm::ArmError>(())
    /// ```
    pub fn new(params: ArmParams<R>) -> Result<Self> {
        params.validate()?;
        let p = &params;
        let h = p.m2 * p.l1 * p.lc2 + (p.m3 + p.m4) * p.l2 * p.l1;
        let a2 = p.i2 + p.i3 + p.i4 + p.m2 * p.lc2 * p.lc2 + (p.m3 + p.m4) * p.l2 * p.l2;
        let a1 = a2
            + p.i1
            + (p.m2 + p.m3 + p.m4) * p.l1 * p.l1
            + p.m1 * p.lc1 * p.lc1
            + p.j1 * p.kr * p.kr;
        let (extra11, extra12) = match p.rotor {
            RotorModel::Reflected => (R::ZERO, R::ZERO),
            RotorModel::Complete => (p.j2, p.kr * p.j2),
        };
        Ok(Arm {
            params,
            h,
            b11: a1 + extra11,
            b12: a2 + extra12,
            b22: a2 + p.j2 * p.kr * p.kr,
            det_tol: R::from_f64(SINGULARITY_TOLERANCE) * p.l1 * p.l2,
        })
    }

    /// The singularity threshold on |det J|, m²: [`SINGULARITY_TOLERANCE`] · l1 l2 (computed
    /// once, by [`Arm::new`]; the same bits as [`invert_jacobian`]'s threshold).
    pub fn singularity_tolerance(&self) -> R {
        self.det_tol
    }

    /// The parameters.
    pub fn params(&self) -> &ArmParams<R> {
        &self.params
    }

    /// h = m2 l1 lc2 + (m3 + m4) l2 l1, kg m² (Eq. 4–5).
    pub fn h(&self) -> R {
        self.h
    }

    /// Forward kinematics p = (x, y), m, of joint angles q, rad.
    #[inline]
    pub fn forward_kinematics(&self, q: Vec2<R>) -> Vec2<R> {
        let (s1, c1) = q[0].sin_cos();
        let (s12, c12) = (q[0] + q[1]).sin_cos();
        let p = &self.params;
        [p.l1 * c1 + p.l2 * c12, p.l1 * s1 + p.l2 * s12]
    }

    /// Forward kinematics p, m, and the Jacobian J (Eq. 6), m/rad, from one pair of `sin_cos`:
    /// the expressions of [`forward_kinematics`](Self::forward_kinematics) and
    /// [`jacobian`](Self::jacobian), so the same bits, for half the transcendentals.
    #[inline]
    pub fn forward_kinematics_and_jacobian(&self, q: Vec2<R>) -> (Vec2<R>, Mat2<R>) {
        let (s1, c1) = q[0].sin_cos();
        let (s12, c12) = (q[0] + q[1]).sin_cos();
        let p = &self.params;
        (
            [p.l1 * c1 + p.l2 * c12, p.l1 * s1 + p.l2 * s12],
            Mat2::new(
                -p.l1 * s1 - p.l2 * s12,
                -p.l2 * s12,
                p.l1 * c1 + p.l2 * c12,
                p.l2 * c12,
            ),
        )
    }

    /// Inverse kinematics on the chosen elbow branch: q, rad, with forward_kinematics(q) = p.
    ///
    /// # Errors
    /// [`ArmError::Unreachable`] outside |l1 − l2| ≤ ‖p‖ ≤ l1 + l2; [`ArmError::NonFinite`].
    pub fn inverse_kinematics(&self, p_task: Vec2<R>, elbow: Elbow) -> Result<Vec2<R>> {
        if !(p_task[0].is_finite() && p_task[1].is_finite()) {
            return Err(ArmError::NonFinite { what: "position" });
        }
        let a = &self.params;
        let r2 = p_task[0] * p_task[0] + p_task[1] * p_task[1];
        let two = R::from_f64(2.0);
        let c2 = (r2 - a.l1 * a.l1 - a.l2 * a.l2) / (two * a.l1 * a.l2);
        let tol = R::from_f64(1e-12);
        if c2 > R::ONE + tol || c2 < -R::ONE - tol {
            return Err(ArmError::Unreachable {
                x: p_task[0].to_f64(),
                y: p_task[1].to_f64(),
                radius: r2.to_f64().sqrt(),
                r_min: (a.l1 - a.l2).abs().to_f64(),
                r_max: (a.l1 + a.l2).to_f64(),
            });
        }
        let c2 = c2.min(R::ONE).max(-R::ONE);
        let mut s2 = (R::ONE - c2 * c2).max(R::ZERO).sqrt();
        if elbow == Elbow::Negative {
            s2 = -s2;
        }
        let q2 = s2.atan2(c2);
        let q1 = p_task[1].atan2(p_task[0]) - (a.l2 * s2).atan2(a.l1 + a.l2 * c2);
        Ok([q1, q2])
    }

    /// The Jacobian J(q) = ∂p/∂q (Eq. 6), m/rad.
    #[inline]
    pub fn jacobian(&self, q: Vec2<R>) -> Mat2<R> {
        let (s1, c1) = q[0].sin_cos();
        let (s12, c12) = (q[0] + q[1]).sin_cos();
        let p = &self.params;
        Mat2::new(
            -p.l1 * s1 - p.l2 * s12,
            -p.l2 * s12,
            p.l1 * c1 + p.l2 * c12,
            p.l2 * c12,
        )
    }

    /// J⁻¹(q), rad/m.
    ///
    /// # Errors
    /// [`ArmError::Singular`] carrying det J when |sin q2| ≤ [`SINGULARITY_TOLERANCE`].
    pub fn jacobian_inverse(&self, q: Vec2<R>) -> Result<Mat2<R>> {
        invert_jacobian(&self.params, q, self.jacobian(q))
    }

    /// J̇(q, q̇) = dJ/dt, m/(rad s).
    #[inline]
    pub fn jacobian_dot(&self, q: Vec2<R>, qd: Vec2<R>) -> Mat2<R> {
        let (s1, c1) = q[0].sin_cos();
        let (s12, c12) = (q[0] + q[1]).sin_cos();
        let p = &self.params;
        let w12 = qd[0] + qd[1];
        Mat2::new(
            -p.l1 * c1 * qd[0] - p.l2 * c12 * w12,
            -p.l2 * c12 * w12,
            -p.l1 * s1 * qd[0] - p.l2 * s12 * w12,
            -p.l2 * s12 * w12,
        )
    }

    /// The inertia matrix B(q) (Eq. 4), kg m².
    #[inline]
    pub fn mass_matrix(&self, q: Vec2<R>) -> Mat2<R> {
        self.mass_matrix_from_cos(q[1].cos())
    }

    /// The inertia matrix B (Eq. 4), kg m², from cos q2 (B depends on q2 only).
    ///
    /// For callers that already have cos q2, e.g. as c1 c12 + s1 s12 from the sines and
    /// cosines of forward kinematics, which saves a transcendental call.
    #[inline]
    pub fn mass_matrix_from_cos(&self, cos_q2: R) -> Mat2<R> {
        let hc = self.h * cos_q2;
        let two = R::from_f64(2.0);
        let b12 = self.b12 + hc;
        Mat2::new(self.b11 + two * hc, b12, b12, self.b22)
    }

    /// The Coriolis and centrifugal matrix C(q, q̇) (Eq. 5), kg m²/s.
    #[inline]
    pub fn coriolis(&self, q: Vec2<R>, qd: Vec2<R>) -> Mat2<R> {
        self.coriolis_from_sin(q[1].sin(), qd)
    }

    /// C (Eq. 5) from sin q2 (C depends on q2 and q̇ only).
    #[inline]
    fn coriolis_from_sin(&self, sin_q2: R, qd: Vec2<R>) -> Mat2<R> {
        let hs = self.h * sin_q2;
        Mat2::new(-hs * qd[1], -hs * (qd[0] + qd[1]), hs * qd[0], R::ZERO)
    }

    /// The viscous friction matrix F = diag(μ1, μ2) (Eq. 7), N m s/rad.
    #[inline]
    pub fn friction(&self) -> Mat2<R> {
        Mat2::diag(self.params.mu1, self.params.mu2)
    }

    /// Forward dynamics (Eq. 1 with g = 0): q̈ = B⁻¹ (τ − C q̇ − F q̇), rad/s².
    ///
    /// # Errors
    /// [`ArmError::NonFinite`] when the state or torque is not finite.
    pub fn forward_dynamics(&self, q: Vec2<R>, qd: Vec2<R>, tau_joint: Vec2<R>) -> Result<Vec2<R>> {
        if !q.iter().chain(qd.iter()).all(|v| v.is_finite()) {
            return Err(ArmError::NonFinite {
                what: "joint state",
            });
        }
        if !tau_joint.iter().all(|v| v.is_finite()) {
            return Err(ArmError::NonFinite {
                what: "joint torque",
            });
        }
        // One `sin_cos` of q2 for B and C (the same bits as `cos` and `sin` apart).
        let (s2, c2) = q[1].sin_cos();
        let b = self.mass_matrix_from_cos(c2);
        let cqd = self.coriolis_from_sin(s2, qd).mul_vec(qd);
        let rhs = [
            tau_joint[0] - cqd[0] - self.params.mu1 * qd[0],
            tau_joint[1] - cqd[1] - self.params.mu2 * qd[1],
        ];
        // B is symmetric positive definite (det ≥ a small positive bound for valid params).
        let det = b.det();
        let m = &b.0;
        Ok([
            (m[1][1] * rhs[0] - m[0][1] * rhs[1]) / det,
            (m[0][0] * rhs[1] - m[1][0] * rhs[0]) / det,
        ])
    }

    /// Kinetic energy ½ q̇ᵀ B q̇, J.
    pub fn kinetic_energy(&self, q: Vec2<R>, qd: Vec2<R>) -> R {
        let bqd = self.mass_matrix(q).mul_vec(qd);
        R::from_f64(0.5) * (qd[0] * bqd[0] + qd[1] * bqd[1])
    }

    /// End-effector velocity ṗ = J q̇, m/s.
    #[inline]
    pub fn task_velocity(&self, q: Vec2<R>, qd: Vec2<R>) -> Vec2<R> {
        self.jacobian(q).mul_vec(qd)
    }

    /// B J⁻¹ (the matrix the paper maps, Eq. 10), kg m.
    ///
    /// # Errors
    /// [`ArmError::Singular`].
    pub fn b_jinv(&self, q: Vec2<R>) -> Result<Mat2<R>> {
        Ok(self.mass_matrix(q) * self.jacobian_inverse(q)?)
    }

    /// Operational-space inertia B̄ = J⁻ᵀ B J⁻¹ (Eq. 2–3), kg.
    ///
    /// # Errors
    /// [`ArmError::Singular`].
    pub fn task_inertia(&self, q: Vec2<R>) -> Result<Mat2<R>> {
        let jinv = self.jacobian_inverse(q)?;
        Ok(jinv.transpose() * self.mass_matrix(q) * jinv)
    }

    /// Operational-space Coriolis matrix C̄ = J⁻ᵀ (C − B J⁻¹ J̇) J⁻¹ (Eq. 2–3), kg/s.
    ///
    /// (Eq. 2 as printed writes the pre-factor as Jᵀ and drops J̇; this is the exact form, with
    /// q̈ = J⁻¹ (p̈ − J̇ q̇).)
    ///
    /// # Errors
    /// [`ArmError::Singular`].
    pub fn task_coriolis(&self, q: Vec2<R>, qd: Vec2<R>) -> Result<Mat2<R>> {
        let jinv = self.jacobian_inverse(q)?;
        let b = self.mass_matrix(q);
        let inner = self.coriolis(q, qd) - b * jinv * self.jacobian_dot(q, qd);
        Ok(jinv.transpose() * inner * jinv)
    }

    /// Operational-space friction F̄ = J⁻ᵀ F J⁻¹ (Eq. 2–3), kg/s.
    ///
    /// # Errors
    /// [`ArmError::Singular`].
    pub fn task_friction(&self, q: Vec2<R>) -> Result<Mat2<R>> {
        let jinv = self.jacobian_inverse(q)?;
        Ok(jinv.transpose() * self.friction() * jinv)
    }
}

/// J⁻¹ from an already computed J (shared by controllers that have J at hand).
///
/// # Errors
/// [`ArmError::Singular`] carrying det J when |det J| ≤ [`SINGULARITY_TOLERANCE`] · l1 l2.
#[inline]
pub fn invert_jacobian<R: Real>(params: &ArmParams<R>, q: Vec2<R>, j: Mat2<R>) -> Result<Mat2<R>> {
    let det = j.det();
    let tol = R::from_f64(SINGULARITY_TOLERANCE) * params.l1 * params.l2;
    if !det.is_finite() || det.abs() <= tol {
        return Err(ArmError::Singular {
            q1: q[0].to_f64(),
            q2: q[1].to_f64(),
            det: det.to_f64(),
        });
    }
    let m = &j.0;
    let inv = R::ONE / det;
    Ok(Mat2::new(
        m[1][1] * inv,
        -m[0][1] * inv,
        -m[1][0] * inv,
        m[0][0] * inv,
    ))
}

/// Polar coordinates (angle, rad, in (−π, π]; radius, m) of a point of the plane.
#[inline]
pub fn to_polar<R: Real>(p_task: Vec2<R>) -> (R, R) {
    (
        p_task[1].atan2(p_task[0]),
        (p_task[0] * p_task[0] + p_task[1] * p_task[1]).sqrt(),
    )
}

/// The point (x, y), m, at polar coordinates (angle, rad; radius, m).
#[inline]
pub fn from_polar<R: Real>(angle: R, radius: R) -> Vec2<R> {
    let (s, c) = angle.sin_cos();
    [radius * c, radius * s]
}
