//! The prologue shared by the SCARA's fuzzy laws: one [`ArmPosture`] (two `sin_cos` calls give
//! p, J, cos q2 and sin q2: the "careful" evaluation the fair baselines use; the same posture
//! the generic laws of [`crate::nd`] use through the `Manipulator` implementation of `Arm`).

use fuzzymap_arm::{Arm, Vec2};
use fuzzymap_manipulator::ArmPosture;
use fuzzymap_real::Real;

use crate::error::Result;
use crate::types::{check_inputs, JointState, TaskReference, TrackingError};

/// The shared prologue of the careful laws: the posture, p = FK(q), m, and the
/// tracking errors p̃, p̃̇ with ṗ = J q̇ from the measured q̇.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Tracking<R> {
    /// sin/cos of q1 and q1 + q2.
    pub(crate) posture: ArmPosture<R>,
    /// p = FK(q), m.
    pub(crate) p: Vec2<R>,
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
        arm: &Arm<R>,
        t: R,
        state: &JointState<R>,
        reference: &TaskReference<R>,
    ) -> Result<Self> {
        check_inputs(t, state, reference)?;
        let posture = ArmPosture::new(arm, state.q);
        let p = posture.position();
        let j = posture.jacobian();
        let e = TrackingError::new(reference, p, j.mul_vec(state.qd));
        Ok(Tracking { posture, p, e })
    }
}
