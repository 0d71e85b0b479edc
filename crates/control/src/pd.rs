//! The PD law in operational space.

use fuzzymap_arm::{Arm, Vec2};
use fuzzymap_real::Real;

use crate::error::Result;
use crate::nd;
use crate::types::{Controller, Gains, JointState, TaskReference};

/// PD in operational space: τ = Jᵀ (kp p̃ + kd p̃̇), with p̃ = p_d − p and p̃̇ = ṗ_d − ṗ.
///
/// p = FK(q) and ṗ = J q̇ come from the measured q and q̇, J from the same two `sin_cos` calls as
/// FK. The generic [`nd::Pd`] over the SCARA's `Manipulator` implementation computes it (the
/// same bits and operation counts as this law's own code had; `tests/nd_bits.rs`). Table 2's gains: [`Gains::pd_table2`] (kp = 20000 N/m, kd = 200 N s/m).
///
/// # Example
/// ```
/// use fuzzymap_arm::{Arm, ArmParams, Elbow};
/// use fuzzymap_control::{Controller, Gains, JointState, Pd, TaskReference};
/// let arm = Arm::new(ArmParams::table1())?;
/// let mut pd = Pd::new(arm, Gains::pd_table2())?;
/// let q = arm.inverse_kinematics([0.3, 0.2], Elbow::Positive)?;
/// let state = JointState { q, qd: [0.0, 0.0] };
/// let reference = TaskReference { p: [0.3, 0.2], v: [0.0, 0.0], a: [0.0, 0.0] };
/// let tau = pd.torque(0.0, &state, &reference)?;
/// assert!(tau[0].abs() < 1e-9 && tau[1].abs() < 1e-9); // on target, at rest: no torque
/// # Ok::<(), fuzzymap_control::ControlError>(())
/// ```
#[derive(Debug, Clone)]
pub struct Pd<R> {
    law: nd::Pd<Arm<R>, R, 2>,
}

impl<R: Real> Pd<R> {
    /// A PD controller for `arm` with `gains` (kp N/m, kd N s/m).
    ///
    /// # Errors
    /// [`crate::ControlError::InvalidGain`].
    pub fn new(arm: Arm<R>, gains: Gains<R>) -> Result<Self> {
        Ok(Pd {
            law: nd::Pd::new(arm, gains)?,
        })
    }

    /// The gains.
    pub fn gains(&self) -> Gains<R> {
        self.law.gains()
    }
}

impl<R: Real> Controller<R> for Pd<R> {
    fn torque(
        &mut self,
        t: R,
        state: &JointState<R>,
        reference: &TaskReference<R>,
    ) -> Result<Vec2<R>> {
        self.law.torque(t, state, reference)
    }
}
