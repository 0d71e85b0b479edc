//! PD+MBT (paper Eq. 10): τ = Jᵀ kd σ + B J⁻¹ p̈_r, in a careful and in the paper's form.

use fuzzymap_arm::{Arm, Vec2};
use fuzzymap_real::Real;

use crate::error::Result;
use crate::nd;
use crate::types::{
    check_inputs, check_torque, Controller, Gains, JointState, TaskReference, TrackingError,
};

/// PD+MBT, Eq. 10, evaluated carefully: τ = Jᵀ kd σ + B (J⁻¹ p̈_r), with σ = p̃̇ + kp p̃ and
/// p̈_r = p̈_d + kp p̃̇. The fair model-based baseline for operation counts.
///
/// One step: sin/cos of q1 and q1 + q2 (two `sin_cos`), p = FK(q) and J from them, ṗ = J q̇,
/// cos q2 = c1 c12 + s1 s12 for B (no third transcendental), J⁻¹ p̈_r by the adjugate and one
/// division (J⁻¹ is never formed), then B times that vector (B J⁻¹ is never formed).
/// The generic [`nd::PdMbt`] over the SCARA's `Manipulator` implementation computes it (the same
/// bits and operation counts as this law's own code had; `tests/nd_bits.rs`).
/// Table 2's gains: [`Gains::mbt_table2`] (kp = 100 1/s, kd = 200 N s/m).
///
/// # Errors (per step)
/// [`crate::ControlError::Arm`] with [`fuzzymap_arm::ArmError::Singular`] carrying det J, m²,
/// when |det J| ≤ [`fuzzymap_arm::SINGULARITY_TOLERANCE`] · l1 l2; non-finite inputs.
///
/// # Example
/// ```
/// use fuzzymap_arm::{Arm, ArmParams, Elbow};
/// use fuzzymap_control::{Controller, Gains, JointState, PdMbt, TaskReference};
/// let arm = Arm::new(ArmParams::table1())?;
/// let mut mbt = PdMbt::new(arm, Gains::mbt_table2())?;
/// let q = arm.inverse_kinematics([0.3, 0.2], Elbow::Positive)?;
/// let reference = TaskReference { p: [0.3, 0.2], v: [0.0, 0.0], a: [1.0, 0.0] };
/// let tau = mbt.torque(0.0, &fuzzymap_control::JointState { q, qd: [0.0; 2] }, &reference)?;
/// // On target and at rest: τ = B J⁻¹ p̈_d = B q̈.
/// let expected = arm.b_jinv(q)?.mul_vec([1.0, 0.0]);
/// assert!((tau[0] - expected[0]).abs() < 1e-9 && (tau[1] - expected[1]).abs() < 1e-9);
/// # Ok::<(), fuzzymap_control::ControlError>(())
/// ```
#[derive(Debug, Clone)]
pub struct PdMbt<R> {
    law: nd::PdMbt<Arm<R>, R, 2>,
}

impl<R: Real> PdMbt<R> {
    /// PD+MBT for `arm` with `gains`.
    ///
    /// # Errors
    /// [`crate::ControlError::InvalidGain`].
    pub fn new(arm: Arm<R>, gains: Gains<R>) -> Result<Self> {
        Ok(PdMbt {
            law: nd::PdMbt::new(arm, gains)?,
        })
    }
}

impl<R: Real> Controller<R> for PdMbt<R> {
    fn torque(
        &mut self,
        t: R,
        state: &JointState<R>,
        reference: &TaskReference<R>,
    ) -> Result<Vec2<R>> {
        self.law.torque(t, state, reference)
    }
}

/// PD+MBT, Eq. 10 exactly as the paper writes it: the matrices J, J⁻¹, B, kd Jᵀ and B J⁻¹ are
/// formed, each from its own model function (so sin/cos are recomputed), then
/// τ = (kd Jᵀ) σ + (B J⁻¹) p̈_r.
///
/// Numerically the same law as [`PdMbt`] (to rounding); it exists to count what the paper's
/// formulation costs. Same errors as [`PdMbt`].
#[derive(Debug, Clone)]
pub struct PdMbtPaper<R> {
    arm: Arm<R>,
    gains: Gains<R>,
}

impl<R: Real> PdMbtPaper<R> {
    /// PD+MBT in the paper's matrix form for `arm` with `gains`.
    ///
    /// # Errors
    /// [`crate::ControlError::InvalidGain`].
    pub fn new(arm: Arm<R>, gains: Gains<R>) -> Result<Self> {
        gains.validate()?;
        Ok(PdMbtPaper { arm, gains })
    }
}

impl<R: Real> Controller<R> for PdMbtPaper<R> {
    fn torque(
        &mut self,
        t: R,
        state: &JointState<R>,
        reference: &TaskReference<R>,
    ) -> Result<Vec2<R>> {
        check_inputs(t, state, reference)?;
        let q = state.q;
        let p = self.arm.forward_kinematics(q);
        let j = self.arm.jacobian(q);
        let j_inv = self.arm.jacobian_inverse(q)?;
        let b = self.arm.mass_matrix(q);
        let e = TrackingError::new(reference, p, j.mul_vec(state.qd));
        let Gains { kp, kd } = self.gains;
        let sigma = e.sigma(kp);
        let accel = e.accel_ref(reference, kp);
        let kd_jt = j.transpose().scale(kd);
        let b_jinv = b * j_inv;
        let u = kd_jt.mul_vec(sigma);
        let w = b_jinv.mul_vec(accel);
        check_torque([u[0] + w[0], u[1] + w[1]])
    }
}
