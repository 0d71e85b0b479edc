//! Kinematics shared inside one controller step: one `sin_cos` of q1 and one of q1 + q2 give
//! p, J, J̇, cos q2 and sin q2 (the "careful" evaluation the fair baselines use).

use fuzzymap_arm::{ArmError, ArmParams, Mat2, Vec2, SINGULARITY_TOLERANCE};
use fuzzymap_real::Real;

use crate::error::Result;
use crate::types::{check_inputs, JointState, TaskReference, TrackingError};

/// sin/cos of q1 and q1 + q2 and what follows from them by a few flops.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Posture<R> {
    s1: R,
    c1: R,
    s12: R,
    c12: R,
    /// l1, m.
    l1: R,
    /// l2, m.
    l2: R,
}

impl<R: Real> Posture<R> {
    /// Two transcendental calls (sin_cos of q1 and of q1 + q2).
    #[inline]
    pub(crate) fn new(params: &ArmParams<R>, q: Vec2<R>) -> Self {
        let (s1, c1) = q[0].sin_cos();
        let (s12, c12) = (q[0] + q[1]).sin_cos();
        Posture {
            s1,
            c1,
            s12,
            c12,
            l1: params.l1,
            l2: params.l2,
        }
    }

    /// p = FK(q), m (Eq. 6's kinematics).
    #[inline]
    pub(crate) fn position(&self) -> Vec2<R> {
        [
            self.l1 * self.c1 + self.l2 * self.c12,
            self.l1 * self.s1 + self.l2 * self.s12,
        ]
    }

    /// J(q), m/rad, from the same sines and cosines: J = [[−y, −l2 s12], [x, l2 c12]].
    #[inline]
    pub(crate) fn jacobian_at(&self, p: Vec2<R>) -> Mat2<R> {
        Mat2::new(-p[1], -self.l2 * self.s12, p[0], self.l2 * self.c12)
    }

    /// cos q2 = c1 c12 + s1 s12.
    #[inline]
    pub(crate) fn cos_q2(&self) -> R {
        self.c1 * self.c12 + self.s1 * self.s12
    }

    /// sin q2 = s12 c1 − c12 s1.
    #[inline]
    pub(crate) fn sin_q2(&self) -> R {
        self.s12 * self.c1 - self.c12 * self.s1
    }

    /// J̇ v for the joint velocity q̇ and a joint vector v, m/s²:
    /// J̇ = [[−l1 c1 q̇1 − l2 c12 w, −l2 c12 w], [−l1 s1 q̇1 − l2 s12 w, −l2 s12 w]], w = q̇1 + q̇2,
    /// so J̇ v = (−l1 q̇1 v1) (c1, s1) − l2 w (v1 + v2) (c12, s12).
    #[inline]
    pub(crate) fn jacobian_dot_mul(&self, qd: Vec2<R>, v: Vec2<R>) -> Vec2<R> {
        let a = self.l1 * qd[0] * v[0];
        let b = self.l2 * (qd[0] + qd[1]) * (v[0] + v[1]);
        [-(a * self.c1) - b * self.c12, -(a * self.s1) - b * self.s12]
    }
}

/// 1 / det J after the singularity check of [`fuzzymap_arm::invert_jacobian`]
/// (|det J| ≤ `tol`, m², or a non-finite det is singular).
#[inline]
pub(crate) fn inverse_det<R: Real>(
    det: R,
    tol: R,
    q: Vec2<R>,
) -> core::result::Result<R, ArmError> {
    if !det.is_finite() || det.abs() <= tol {
        return Err(ArmError::Singular {
            q1: q[0].to_f64(),
            q2: q[1].to_f64(),
            det: det.to_f64(),
        });
    }
    Ok(R::ONE / det)
}

/// J⁻¹ v without forming J⁻¹: adj(J) v · (1 / det J), with `inv_det` from [`inverse_det`].
#[inline]
pub(crate) fn adj_solve<R: Real>(j: &Mat2<R>, inv_det: R, v: Vec2<R>) -> Vec2<R> {
    let m = &j.0;
    [
        (m[1][1] * v[0] - m[0][1] * v[1]) * inv_det,
        (m[0][0] * v[1] - m[1][0] * v[0]) * inv_det,
    ]
}

/// Jᵀ v, N m from N (or any vector).
#[inline]
pub(crate) fn mul_transpose<R: Real>(j: &Mat2<R>, v: Vec2<R>) -> Vec2<R> {
    let m = &j.0;
    [
        m[0][0] * v[0] + m[1][0] * v[1],
        m[0][1] * v[0] + m[1][1] * v[1],
    ]
}

/// The shared prologue of the careful laws: the posture, p = FK(q), m, J(q), m/rad, and the
/// tracking errors p̃, p̃̇ with ṗ = J q̇ from the measured q̇.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Tracking<R> {
    /// sin/cos of q1 and q1 + q2.
    pub(crate) posture: Posture<R>,
    /// p = FK(q), m.
    pub(crate) p: Vec2<R>,
    /// J(q), m/rad.
    pub(crate) j: Mat2<R>,
    /// p̃ = p_d − p, m, and p̃̇ = ṗ_d − J q̇, m/s.
    pub(crate) e: TrackingError<R>,
}

impl<R: Real> Tracking<R> {
    /// Checks the inputs, then two `sin_cos` calls give p and J, and ṗ = J q̇ gives the errors.
    ///
    /// # Errors
    /// [`crate::ControlError::NonFinite`] for a non-finite time, measurement or reference.
    #[inline]
    pub(crate) fn new(
        params: &ArmParams<R>,
        t: R,
        state: &JointState<R>,
        reference: &TaskReference<R>,
    ) -> Result<Self> {
        check_inputs(t, state, reference)?;
        let posture = Posture::new(params, state.q);
        let p = posture.position();
        let j = posture.jacobian_at(p);
        let e = TrackingError::new(reference, p, j.mul_vec(state.qd));
        Ok(Tracking { posture, p, j, e })
    }
}

/// The singularity threshold on |det J|, m²: [`SINGULARITY_TOLERANCE`] · l1 l2.
pub(crate) fn det_tolerance<R: Real>(params: &ArmParams<R>) -> R {
    R::from_f64(SINGULARITY_TOLERANCE) * params.l1 * params.l2
}
