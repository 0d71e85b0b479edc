//! What the three model laws of this module share: the arm, the gains, the gravity term and
//! their constructors. The law itself is the type parameter `K` ([`PdLaw`], [`Eq10`],
//! [`SlotineLi`]); [`super::Pd`], [`super::PdMbt`] and [`super::FullModel`] name the three.

use core::marker::PhantomData;

use fuzzymap_manipulator::Manipulator;
use fuzzymap_real::Real;

use super::{ExactGravity, GravityTerm, NoGravity};
use crate::error::Result;
use crate::types::Gains;

/// PD in operational space (the law of [`super::Pd`]).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct PdLaw;

/// PD+MBT, the paper's Eq. 10 (the law of [`super::PdMbt`]).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Eq10;

/// The complete Slotine–Li law (the law of [`super::FullModel`]).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct SlotineLi;

/// A task-space law `K` for the manipulator `A` (N joints, a square task) in the scalar `R`,
/// with the gravity term `G`. Use it through its names [`super::Pd`], [`super::PdMbt`] and
/// [`super::FullModel`].
#[derive(Debug, Clone)]
pub struct TaskLaw<K, A, R, const N: usize, G = NoGravity> {
    pub(super) arm: A,
    pub(super) gains: Gains<R>,
    pub(super) gravity: G,
    law: PhantomData<(K, [R; N])>,
}

impl<K, A: Manipulator<R, N, N>, R: Real, const N: usize> TaskLaw<K, A, R, N, NoGravity> {
    /// The law for `arm` with `gains` and no gravity term ([`NoGravity`]).
    ///
    /// # Errors
    /// [`crate::ControlError::InvalidGain`].
    pub fn new(arm: A, gains: Gains<R>) -> Result<Self> {
        Self::with_gravity(arm, gains, NoGravity)
    }
}

impl<K, A: Manipulator<R, N, N>, R: Real, const N: usize> TaskLaw<K, A, R, N, ExactGravity> {
    /// The law for `arm` with `gains` plus the model's exact g(q) ([`ExactGravity`]).
    ///
    /// # Errors
    /// [`crate::ControlError::InvalidGain`].
    pub fn with_exact_gravity(arm: A, gains: Gains<R>) -> Result<Self> {
        Self::with_gravity(arm, gains, ExactGravity)
    }
}

impl<K, A: Manipulator<R, N, N>, R: Real, const N: usize, G: GravityTerm<R, N>>
    TaskLaw<K, A, R, N, G>
{
    /// The law for `arm` with `gains` (kp, kd in the units of the law's type) and the gravity
    /// term `gravity`.
    ///
    /// # Errors
    /// [`crate::ControlError::InvalidGain`].
    pub fn with_gravity(arm: A, gains: Gains<R>, gravity: G) -> Result<Self> {
        gains.validate()?;
        Ok(TaskLaw {
            arm,
            gains,
            gravity,
            law: PhantomData,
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
