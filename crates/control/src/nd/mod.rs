//! The laws for any [`Manipulator`] with a square task (M = N joints), issue 14 item 3: PD,
//! PD+MBT (Eq. 10) and the complete law, each with an optional gravity term g(q) (none, the
//! model's exact g, or a map). For the SCARA (`fuzzymap_arm::Arm`, N = 2) they give the bits
//! of [`crate::Pd`], [`crate::PdMbt`] and [`crate::FullModel`] (which delegate to them).

mod fmt;
mod fmt_maps;
mod full;
mod law;
mod mbt;
mod pd;

pub use fmt::PdFmt;
pub use fmt_maps::{NdFmtMaps, NdGravityMap, NdInput, NdMappedTerms, NdRotation, NdSlot};
pub use full::FullModel;
pub use law::{Eq10, PdLaw, SlotineLi, TaskLaw};
pub use mbt::PdMbt;
pub use pd::Pd;

use fuzzymap_manipulator::{mat_vec, Manipulator};
use fuzzymap_real::Real;

use crate::error::Result;
use crate::types::{check_inputs, JointState, TaskReference, TrackingError};

/// A map of the gravity torques ĝ(q) ≈ g(q), N·m (implemented by the fuzzy maps of issue 14).
///
/// Called once per step with the measured joint positions and the task position the law has
/// already computed, so that a map may take either as its inputs.
pub trait GravityMap<R: Real, const N: usize> {
    /// ĝ, N·m, at joint positions `q` (rad) and task position `p_task` (m, rad).
    ///
    /// # Errors
    /// Whatever the map's evaluation fails with (a map that does not fire, …).
    fn gravity_torque(&mut self, q: &[R; N], p_task: &[R; N]) -> Result<[R; N]>;
}

/// The gravity term a law adds to its torque, chosen by type: [`NoGravity`] (the paper's laws;
/// a zero-sized type, so the SCARA laws compile to exactly what they were), [`ExactGravity`]
/// (the model's g(q)), [`MappedGravity`] (a [`GravityMap`]), or [`GravityCompensation`] (one of
/// the three chosen at run time, e.g. by an experiment file).
pub trait GravityTerm<R: Real, const N: usize> {
    /// τ + the gravity term, N·m.
    ///
    /// # Errors
    /// A failing gravity map.
    fn add<A: Manipulator<R, N, N>>(
        &mut self,
        arm: &A,
        posture: &A::Posture,
        q: &[R; N],
        p_task: &[R; N],
        tau: [R; N],
    ) -> Result<[R; N]>;
}

/// No gravity term: τ unchanged, bit for bit.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct NoGravity;

/// The model's exact g(q) ([`Manipulator::gravity`]).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct ExactGravity;

/// A map's ĝ(q) ([`GravityMap`]).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct MappedGravity<G>(pub G);

#[inline]
fn plus<R: Real, const N: usize>(tau: [R; N], g: [R; N]) -> [R; N] {
    core::array::from_fn(|i| tau[i] + g[i])
}

impl<R: Real, const N: usize> GravityTerm<R, N> for NoGravity {
    #[inline]
    fn add<A: Manipulator<R, N, N>>(
        &mut self,
        _arm: &A,
        _posture: &A::Posture,
        _q: &[R; N],
        _p_task: &[R; N],
        tau: [R; N],
    ) -> Result<[R; N]> {
        Ok(tau)
    }
}

impl<R: Real, const N: usize> GravityTerm<R, N> for ExactGravity {
    #[inline]
    fn add<A: Manipulator<R, N, N>>(
        &mut self,
        arm: &A,
        posture: &A::Posture,
        _q: &[R; N],
        _p_task: &[R; N],
        tau: [R; N],
    ) -> Result<[R; N]> {
        Ok(plus(tau, arm.gravity(posture)))
    }
}

impl<R: Real, const N: usize, G: GravityMap<R, N>> GravityTerm<R, N> for MappedGravity<G> {
    #[inline]
    fn add<A: Manipulator<R, N, N>>(
        &mut self,
        _arm: &A,
        _posture: &A::Posture,
        q: &[R; N],
        p_task: &[R; N],
        tau: [R; N],
    ) -> Result<[R; N]> {
        Ok(plus(tau, self.0.gravity_torque(q, p_task)?))
    }
}

/// The placeholder map of [`GravityCompensation`] without a mapped term (never evaluated).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct NoGravityMap;

impl<R: Real, const N: usize> GravityMap<R, N> for NoGravityMap {
    fn gravity_torque(&mut self, _q: &[R; N], _p_task: &[R; N]) -> Result<[R; N]> {
        Ok([R::ZERO; N])
    }
}

/// The gravity term chosen at run time (one branch per step; the types [`NoGravity`],
/// [`ExactGravity`], [`MappedGravity`] choose it at compile time).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum GravityCompensation<G = NoGravityMap> {
    /// No term (the paper's laws: its SCARA moves in the horizontal plane).
    #[default]
    None,
    /// The model's exact g(q) ([`Manipulator::gravity`]).
    Exact,
    /// A map ĝ(q) ([`GravityMap`]).
    Mapped(G),
}

impl<R: Real, const N: usize, G: GravityMap<R, N>> GravityTerm<R, N> for GravityCompensation<G> {
    #[inline]
    fn add<A: Manipulator<R, N, N>>(
        &mut self,
        arm: &A,
        posture: &A::Posture,
        q: &[R; N],
        p_task: &[R; N],
        tau: [R; N],
    ) -> Result<[R; N]> {
        match self {
            GravityCompensation::None => Ok(tau),
            GravityCompensation::Exact => Ok(plus(tau, arm.gravity(posture))),
            GravityCompensation::Mapped(map) => Ok(plus(tau, map.gravity_torque(q, p_task)?)),
        }
    }
}

/// The shared prologue: the posture, p = k(q), J(q), and the tracking errors p̃ (the
/// manipulator's task error) and p̃̇ = ṗ_d − J q̇.
struct Tracking<P, R, const N: usize> {
    posture: P,
    p: [R; N],
    j: [[R; N]; N],
    e: TrackingError<R, N>,
}

impl<P, R: Real, const N: usize> Tracking<P, R, N> {
    /// Checks the inputs, evaluates one posture and the errors.
    ///
    /// # Errors
    /// [`crate::ControlError::NonFinite`] for a non-finite time, measurement or reference.
    #[inline]
    fn new<A: Manipulator<R, N, N, Posture = P>>(
        arm: &A,
        t: R,
        state: &JointState<R, N>,
        reference: &TaskReference<R, N>,
    ) -> Result<Self> {
        check_inputs(t, state, reference)?;
        let posture = arm.posture(&state.q);
        let p = arm.task_position(&posture);
        let j = arm.task_jacobian(&posture);
        let p_dot = mat_vec(&j, &state.qd);
        let e = TrackingError {
            p: arm.task_error(&posture, &reference.p, &p),
            v: core::array::from_fn(|i| reference.v[i] - p_dot[i]),
        };
        Ok(Tracking { posture, p, j, e })
    }
}
