//! The complete model-based law (Slotine–Li in operational space) for n joints.

use fuzzymap_manipulator::{mat_t_vec, Manipulator};
use fuzzymap_real::Real;

use super::law::{SlotineLi, TaskLaw};
use super::{GravityTerm, NoGravity, Tracking};
use crate::error::Result;
use crate::types::{check_torque, Controller, Gains, JointState, TaskReference};

/// The complete Slotine–Li law for a square task:
///
/// ```text
/// ṗ_r = ṗ_d + kp p̃,   p̈_r = p̈_d + kp p̃̇,   σ = p̃̇ + kp p̃
/// q̇_r = J⁻¹ ṗ_r,      q̈_r = J⁻¹ (p̈_r − J̇ q̇_r)
/// τ   = Jᵀ kd σ + B q̈_r + C(q, q̇) q̇_r + F q̇_r [+ g(q)]
/// ```
///
/// C in Pinocchio's convention (Ḃ − 2C skew-symmetric), so that with the exact model and
/// exact g the closed loop is the Slotine–Li one. J is factored once per step and applied
/// twice. Table 2's gains: [`Gains::mbt_table2`].
///
/// # Errors (per step)
/// A singular J; non-finite inputs; a failing gravity map.
pub type FullModel<A, R, const N: usize, G = NoGravity> = TaskLaw<SlotineLi, A, R, N, G>;

impl<A: Manipulator<R, N, N>, R: Real, const N: usize, G: GravityTerm<R, N>> Controller<R, N, N>
    for TaskLaw<SlotineLi, A, R, N, G>
{
    fn torque(
        &mut self,
        t: R,
        state: &JointState<R, N>,
        reference: &TaskReference<R, N>,
    ) -> Result<[R; N]> {
        let Tracking { posture, p, j, e } = Tracking::new(&self.arm, t, state, reference)?;
        let qd = &state.qd;
        let Gains { kp, kd } = self.gains;
        let arm = &self.arm;
        let sigma = e.sigma(kp);
        let accel = e.accel_ref(reference, kp);
        let v_r: [R; N] = core::array::from_fn(|i| reference.v[i] + kp * e.p[i]);
        let factor = arm.factor_task(&posture, &j)?;
        let qd_r = arm.solve_factored(&factor, &j, &v_r);
        let jdot_qd_r = arm.task_jacobian_dot_mul(&posture, qd, &qd_r);
        let a_r: [R; N] = core::array::from_fn(|i| accel[i] - jdot_qd_r[i]);
        let qdd_r = arm.solve_factored(&factor, &j, &a_r);
        let b_qdd = arm.mass_matrix_mul(&posture, &qdd_r);
        let c_qd_r = arm.coriolis_mul(&posture, qd, &qd_r);
        let f_qd_r = arm.viscous(&qd_r);
        let jt_sigma = mat_t_vec(&j, &sigma);
        let tau: [R; N] =
            core::array::from_fn(|i| kd * jt_sigma[i] + b_qdd[i] + c_qd_r[i] + f_qd_r[i]);
        check_torque(self.gravity.add(arm, &posture, &state.q, &p, tau)?)
    }
}
