//! PD in operational space for n joints.

use core::marker::PhantomData;

use fuzzymap_manipulator::{mat_t_vec, Manipulator};
use fuzzymap_real::Real;

use super::{ExactGravity, GravityTerm, NoGravity, Tracking};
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
#[derive(Debug, Clone)]
pub struct Pd<A, R, const N: usize, G = NoGravity> {
    arm: A,
    gains: Gains<R>,
    gravity: G,
    joints: PhantomData<[R; N]>,
}

impl<A: Manipulator<R, N, N>, R: Real, const N: usize> Pd<A, R, N, NoGravity> {
    /// The law for `arm` with `gains` and no gravity term ([`NoGravity`]).
    ///
    /// # Errors
    /// [`crate::ControlError::InvalidGain`].
    pub fn new(arm: A, gains: Gains<R>) -> Result<Self> {
        Self::with_gravity(arm, gains, NoGravity)
    }
}

impl<A: Manipulator<R, N, N>, R: Real, const N: usize> Pd<A, R, N, ExactGravity> {
    /// The law for `arm` with `gains` plus the model's exact g(q) ([`ExactGravity`]).
    ///
    /// # Errors
    /// [`crate::ControlError::InvalidGain`].
    pub fn with_exact_gravity(arm: A, gains: Gains<R>) -> Result<Self> {
        Self::with_gravity(arm, gains, ExactGravity)
    }
}

impl<A: Manipulator<R, N, N>, R: Real, const N: usize, G: GravityTerm<R, N>> Pd<A, R, N, G> {
    /// PD for `arm` with `gains` (kp N/m, kd N s/m) and a gravity term.
    ///
    /// # Errors
    /// [`crate::ControlError::InvalidGain`].
    pub fn with_gravity(arm: A, gains: Gains<R>, gravity: G) -> Result<Self> {
        gains.validate()?;
        Ok(Pd {
            arm,
            gains,
            gravity,
            joints: PhantomData,
        })
    }

    /// The gains.
    pub fn gains(&self) -> Gains<R> {
        self.gains
    }

    /// The manipulator model.
    pub fn arm(&self) -> &A {
        &self.arm
    }
}

impl<A: Manipulator<R, N, N>, R: Real, const N: usize, G: GravityTerm<R, N>> Controller<R, N, N>
    for Pd<A, R, N, G>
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
