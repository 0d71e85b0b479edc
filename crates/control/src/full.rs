//! The complete model-based law (Slotine–Li in operational space), spec/experiment.md "full".

use fuzzymap_arm::{Arm, Vec2};
use fuzzymap_real::Real;

use crate::error::Result;
use crate::posture::{adj_solve, det_tolerance, inverse_det, mul_transpose, Tracking};
use crate::types::{check_torque, Controller, Gains, JointState, TaskReference};

/// The complete Slotine–Li law in operational space (an extra reference beyond the paper):
///
/// ```text
/// ṗ_r = ṗ_d + kp p̃,   p̈_r = p̈_d + kp p̃̇,   σ = p̃̇ + kp p̃
/// q̇_r = J⁻¹ ṗ_r,      q̈_r = J⁻¹ (p̈_r − J̇ q̇_r)
/// τ   = Jᵀ kd σ + B q̈_r + C(q, q̇) q̇_r + F q̇_r
/// ```
///
/// equivalently Jᵀ (kd σ + B̄ p̈_r + C̄ ṗ_r + F̄ ṗ_r) with Eq. 2–3's terms. It drops nothing that
/// Eq. 10 drops (J̇, C, F), so it shows what the paper's simplification costs.
/// J, J̇, sin q2 and cos q2 come from two `sin_cos` calls; J⁻¹ is applied by the adjugate with
/// one division and never formed. Table 2's gains: [`Gains::mbt_table2`].
///
/// # Errors (per step)
/// Singular J ([`crate::ControlError::Arm`] carrying det J, m²); non-finite inputs.
#[derive(Debug, Clone)]
pub struct FullModel<R> {
    arm: Arm<R>,
    gains: Gains<R>,
    /// Singularity threshold on |det J|, m².
    det_tol: R,
}

impl<R: Real> FullModel<R> {
    /// The complete model-based law for `arm` with `gains`.
    ///
    /// # Errors
    /// [`crate::ControlError::InvalidGain`].
    pub fn new(arm: Arm<R>, gains: Gains<R>) -> Result<Self> {
        gains.validate()?;
        let det_tol = det_tolerance(arm.params());
        Ok(FullModel {
            arm,
            gains,
            det_tol,
        })
    }
}

impl<R: Real> Controller<R> for FullModel<R> {
    fn torque(
        &mut self,
        t: R,
        state: &JointState<R>,
        reference: &TaskReference<R>,
    ) -> Result<Vec2<R>> {
        let Tracking { posture, j, e, .. } = Tracking::new(self.arm.params(), t, state, reference)?;
        let (q, qd) = (state.q, state.qd);
        let Gains { kp, kd } = self.gains;
        let sigma = e.sigma(kp);
        let accel = e.accel_ref(reference, kp);
        let v_r = [reference.v[0] + kp * e.p[0], reference.v[1] + kp * e.p[1]];
        let inv_det = inverse_det(j.det(), self.det_tol, q)?;
        let qd_r = adj_solve(&j, inv_det, v_r);
        let jdot_qd_r = posture.jacobian_dot_mul(qd, qd_r);
        let qdd_r = adj_solve(
            &j,
            inv_det,
            [accel[0] - jdot_qd_r[0], accel[1] - jdot_qd_r[1]],
        );
        let b_qdd = self
            .arm
            .mass_matrix_from_cos(posture.cos_q2())
            .mul_vec(qdd_r);
        // C(q, q̇) q̇_r with C = h sin q2 [[−q̇2, −(q̇1 + q̇2)], [q̇1, 0]] (Eq. 5).
        let hs = self.arm.h() * posture.sin_q2();
        let c_qd_r = [
            -(hs * (qd[1] * qd_r[0] + (qd[0] + qd[1]) * qd_r[1])),
            hs * qd[0] * qd_r[0],
        ];
        let a = self.arm.params();
        let jt_sigma = mul_transpose(&j, sigma);
        check_torque([
            kd * jt_sigma[0] + b_qdd[0] + c_qd_r[0] + a.mu1 * qd_r[0],
            kd * jt_sigma[1] + b_qdd[1] + c_qd_r[1] + a.mu2 * qd_r[1],
        ])
    }
}
