//! PD+FMT for n joints (paper Eq. 11 with N × M element maps): τ = Ĵᵀ kd σ + (B J⁻¹)^ p̈_r
//! (+ g: none, exact, or mapped by an [`NdGravityMap`]), the maps ([`NdFmtMaps`]) evaluated at
//! the measured joint state and task position, allocation-free.

use fuzzymap_fis::{NoFirePolicy, SugenoMap};
use fuzzymap_manipulator::{mat_vec, Manipulator};
use fuzzymap_real::Real;

#[cfg(doc)]
use super::fmt_maps::NdGravityMap;
use super::fmt_maps::{NdFmtMaps, NdPrepared};
use super::{ExactGravity, GravityTerm, NoGravity, Tracking};

use crate::error::Result;
use crate::types::{check_torque, Controller, Gains, JointState, TaskReference};

/// PD+FMT for N joints and a square task (Eq. 11): τ = Ĵᵀ kd σ + (B J⁻¹)^ p̈_r [+ g], with
/// σ = p̃̇ + kp p̃, p̈_r = p̈_d + kp p̃̇, p, p̃ (the manipulator's task error) and ṗ = J q̇ from
/// the manipulator's exact kinematics (the measured-velocity reading of the other laws), g per
/// the [`GravityTerm`] `G` (`NoGravity`, `ExactGravity`, `MappedGravity(NdGravityMap)`, or the
/// run-time `GravityCompensation`). It computes neither B nor J⁻¹.
/// Default no-fire policy: [`NoFirePolicy::Error`].
#[derive(Debug, Clone)]
pub struct PdFmt<A, R, const N: usize, E, G = NoGravity> {
    arm: A,
    gains: Gains<R>,
    maps: NdFmtMaps<E, N, N>,
    /// The maps' constants and rotation in R, converted once (no f64 in a step).
    prepared: NdPrepared<R, N, N>,
    gravity: G,
    policy: NoFirePolicy,
}

impl<A: Manipulator<R, N, N>, R: Real, const N: usize, E: SugenoMap<R>> PdFmt<A, R, N, E> {
    /// The law for `arm` with `gains` and `maps`, no gravity term ([`NoGravity`]).
    ///
    /// # Errors
    /// As [`PdFmt::with_gravity`].
    pub fn new(arm: A, gains: Gains<R>, maps: NdFmtMaps<E, N, N>) -> Result<Self> {
        Self::with_gravity(arm, gains, maps, NoGravity)
    }
}

impl<A: Manipulator<R, N, N>, R: Real, const N: usize, E: SugenoMap<R>>
    PdFmt<A, R, N, E, ExactGravity>
{
    /// The law plus the model's exact g(q) ([`ExactGravity`]).
    ///
    /// # Errors
    /// As [`PdFmt::with_gravity`].
    pub fn with_exact_gravity(arm: A, gains: Gains<R>, maps: NdFmtMaps<E, N, N>) -> Result<Self> {
        Self::with_gravity(arm, gains, maps, ExactGravity)
    }
}

impl<A, R, const N: usize, E, G> PdFmt<A, R, N, E, G>
where
    A: Manipulator<R, N, N>,
    R: Real,
    E: SugenoMap<R>,
    G: GravityTerm<R, N>,
{
    /// The law for `arm` with `gains`, `maps` and the gravity term `gravity` (e.g.
    /// `MappedGravity(NdGravityMap)`).
    ///
    /// # Errors
    /// [`crate::ControlError::InvalidGain`]; [`NdFmtMaps::check`]'s.
    pub fn with_gravity(
        arm: A,
        gains: Gains<R>,
        maps: NdFmtMaps<E, N, N>,
        gravity: G,
    ) -> Result<Self> {
        gains.validate()?;
        maps.check()?;
        Ok(Self {
            arm,
            gains,
            prepared: maps.prepare(),
            maps,
            gravity,
            policy: NoFirePolicy::Error,
        })
    }

    /// Sets the no-fire policy of the Jᵀ and B J⁻¹ maps (a gravity map has its own).
    pub fn set_no_fire_policy(&mut self, policy: NoFirePolicy) {
        self.policy = policy;
    }

    /// The maps.
    pub fn maps(&self) -> &NdFmtMaps<E, N, N> {
        &self.maps
    }
}

impl<A, R, const N: usize, E, G> Controller<R, N, N> for PdFmt<A, R, N, E, G>
where
    A: Manipulator<R, N, N>,
    R: Real,
    E: SugenoMap<R>,
    G: GravityTerm<R, N>,
{
    fn torque(
        &mut self,
        t: R,
        state: &JointState<R, N>,
        reference: &TaskReference<R, N>,
    ) -> Result<[R; N]> {
        let Tracking { posture, p, e, .. } = Tracking::new(&self.arm, t, state, reference)?;
        let Gains { kp, kd } = self.gains;
        let sigma = e.sigma(kp);
        let u: [R; N] = core::array::from_fn(|i| kd * sigma[i]);
        let accel = e.accel_ref(reference, kp);
        let m = self
            .maps
            .mapped_prepared(&self.prepared, &state.q, &p, self.policy)?;
        let a = mat_vec(&m.jt, &u);
        let b = mat_vec(&m.bjinv, &accel);
        let tau: [R; N] = core::array::from_fn(|i| a[i] + b[i]);
        let tau = self.gravity.add(&self.arm, &posture, &state.q, &p, tau)?;
        check_torque(tau)
    }
}
