//! The complete model-based law (Slotine–Li in operational space), spec/experiment.md "full".

use fuzzymap_arm::{Arm, Vec2};
use fuzzymap_real::Real;

use crate::error::Result;
use crate::nd;
use crate::types::{Controller, Gains, JointState, TaskReference};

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
/// one division and never formed. The generic [`nd::FullModel`] over the SCARA's `Manipulator`
/// implementation computes it (the same bits and operation counts as this law's own code had;
/// `tests/nd_bits.rs`). Table 2's gains: [`Gains::mbt_table2`].
///
/// # Errors (per step)
/// Singular J ([`crate::ControlError::Arm`] carrying det J, m²); non-finite inputs.
#[derive(Debug, Clone)]
pub struct FullModel<R> {
    law: nd::FullModel<Arm<R>, R, 2>,
}

impl<R: Real> FullModel<R> {
    /// The complete model-based law for `arm` with `gains`.
    ///
    /// # Errors
    /// [`crate::ControlError::InvalidGain`].
    pub fn new(arm: Arm<R>, gains: Gains<R>) -> Result<Self> {
        Ok(FullModel {
            law: nd::FullModel::new(arm, gains)?,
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
        self.law.torque(t, state, reference)
    }
}
