//! PD in operational space for n joints.

use fuzzymap_manipulator::{mat_t_vec, Manipulator};
use fuzzymap_real::Real;

use super::law::{PdLaw, TaskLaw};
use super::{GravityTerm, NoGravity, Tracking};
use crate::error::Result;
use crate::types::{check_torque, Controller, Gains, JointState, TaskReference};

/// PD in operational space: τ = Jᵀ (kp p̃ + kd p̃̇) [+ g(q)], p̃ the task error, p̃̇ = ṗ_d − J q̇.
///
/// Table 2's gains: [`Gains::pd_table2`] (kp = 20000 N/m, kd = 200 N s/m).
///
/// # Example
/// ```
/// use fuzzymap_arm::{Arm, ArmParams, Elbow};
/// use fuzzymap_control::{nd, Controller, Gains, JointState, TaskReference};
/// let arm = Arm::new(ArmParams::table1())?;
/// let mut pd = nd::Pd::new(arm, Gains::pd_table2())?;
/// let q = arm.inverse_kinematics([0.3, 0.2], Elbow::Positive)?;
/// let reference = TaskReference { p: [0.3, 0.2], v: [0.0; 2], a: [0.0; 2] };
/// let tau = pd.torque(0.0, &JointState { q, qd: [0.0; 2] }, &reference)?;
/// assert!(tau[0].abs() < 1e-9 && tau[1].abs() < 1e-9);
/// # Ok::<(), fuzzymap_control::ControlError>(())
/// ```
pub type Pd<A, R, const N: usize, G = NoGravity> = TaskLaw<PdLaw, A, R, N, G>;

impl<A: Manipulator<R, N, N>, R: Real, const N: usize, G: GravityTerm<R, N>> Controller<R, N, N>
    for TaskLaw<PdLaw, A, R, N, G>
{
    fn torque(
        &mut self,
        t: R,
        state: &JointState<R, N>,
        reference: &TaskReference<R, N>,
    ) -> Result<[R; N]> {
        let Tracking { posture, p, j, e } = Tracking::new(&self.arm, t, state, reference)?;
        let Gains { kp, kd } = self.gains;
        let f: [R; N] = core::array::from_fn(|i| kp * e.p[i] + kd * e.v[i]);
        let tau = mat_t_vec(&j, &f);
        check_torque(self.gravity.add(&self.arm, &posture, &state.q, &p, tau)?)
    }
}
