//! PD+MBT (paper Eq. 10) for n joints.

use fuzzymap_manipulator::{mat_t_vec, Manipulator};
use fuzzymap_real::Real;

use super::law::{Eq10, TaskLaw};
use super::{GravityTerm, NoGravity, Tracking};
use crate::error::Result;
use crate::types::{check_torque, Controller, Gains, JointState, TaskReference};

/// PD+MBT, Eq. 10, for a square task: τ = Jᵀ kd σ + B (J⁻¹ p̈_r) [+ g(q)], with
/// σ = p̃̇ + kp p̃ and p̈_r = p̈_d + kp p̃̇ (issue 14: g exact or mapped where gravity acts).
///
/// One step: one posture; p, J from it; ṗ = J q̇; J factored once and J⁻¹ p̈_r solved (J⁻¹ is
/// never formed); B times that vector ([`Manipulator::mass_matrix_mul`]; B J⁻¹ is never
/// formed). Table 2's gains: [`Gains::mbt_table2`] (kp = 100 1/s, kd = 200 N s/m).
///
/// # Errors (per step)
/// A singular J ([`crate::ControlError::Arm`] carrying det J for the SCARA,
/// [`crate::ControlError::Manipulator`] otherwise); non-finite inputs; a failing gravity map.
pub type PdMbt<A, R, const N: usize, G = NoGravity> = TaskLaw<Eq10, A, R, N, G>;

impl<A: Manipulator<R, N, N>, R: Real, const N: usize, G: GravityTerm<R, N>> Controller<R, N, N>
    for TaskLaw<Eq10, A, R, N, G>
{
    fn torque(
        &mut self,
        t: R,
        state: &JointState<R, N>,
        reference: &TaskReference<R, N>,
    ) -> Result<[R; N]> {
        let Tracking { posture, p, j, e } = Tracking::new(&self.arm, t, state, reference)?;
        let Gains { kp, kd } = self.gains;
        let sigma = e.sigma(kp);
        let accel = e.accel_ref(reference, kp);
        let factor = self.arm.factor_task(&posture, &j)?;
        let qdd_r = self.arm.solve_factored(&factor, &j, &accel);
        let b_qdd = self.arm.mass_matrix_mul(&posture, &qdd_r);
        let jt_sigma = mat_t_vec(&j, &sigma);
        let tau: [R; N] = core::array::from_fn(|i| kd * jt_sigma[i] + b_qdd[i]);
        check_torque(self.gravity.add(&self.arm, &posture, &state.q, &p, tau)?)
    }
}
