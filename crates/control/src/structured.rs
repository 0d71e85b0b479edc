//! PD+FMT with structured maps (beyond the paper; spec/experiment.md "Structure").

use fuzzymap_arm::{Arm, ArmError, Vec2};
use fuzzymap_fis::{Evaluator, NoFirePolicy, SugenoMap};
use fuzzymap_real::Real;

use crate::error::Result;
use crate::fmt::{check_map, eval_map};
use crate::posture::Tracking;
use crate::types::{check_torque, Controller, Gains, JointState, TaskReference};

/// The six one-input (radius, m) maps of the radius-dependent factors
/// ([`fuzzymap_arm::StructuredFactors`]: kt21 = −l2 sin γ, kt22 = l2 cos γ, m; B K⁻¹, kg m);
/// `M` is any [`SugenoMap`] (an [`Evaluator`], a baked map in flash, …).
#[derive(Debug, Clone)]
pub struct StructuredMapSet<M> {
    /// kt21(r) = −l2 sin γ, m.
    pub kt21: M,
    /// kt22(r) = l2 cos γ, m.
    pub kt22: M,
    /// (B K⁻¹)11(r), kg m.
    pub bk11: M,
    /// (B K⁻¹)12(r), kg m.
    pub bk12: M,
    /// (B K⁻¹)21(r), kg m.
    pub bk21: M,
    /// (B K⁻¹)22(r), kg m.
    pub bk22: M,
}

/// The structured maps as [`Evaluator`]s.
pub type StructuredMaps<R> = StructuredMapSet<Evaluator<R>>;

impl<M> StructuredMapSet<M> {
    /// The six maps in order kt21, kt22, bk11, bk12, bk21, bk22 (the order of
    /// [`PdFmtStructured::mapped_factors`]).
    pub fn from_array([kt21, kt22, bk11, bk12, bk21, bk22]: [M; 6]) -> Self {
        StructuredMapSet {
            kt21,
            kt22,
            bk11,
            bk12,
            bk21,
            bk22,
        }
    }

    fn named(&self) -> [(&M, &'static str); 6] {
        [
            (&self.kt21, "kt21"),
            (&self.kt22, "kt22"),
            (&self.bk11, "bk11"),
            (&self.bk12, "bk12"),
            (&self.bk21, "bk21"),
            (&self.bk22, "bk22"),
        ]
    }
}

/// PD+FMT with structured maps: Eq. 11 with
///
/// ```text
/// Ĵᵀ       = [[0, r], [k̂t21(r), k̂t22(r)]] R(−θ)
/// (B J⁻¹)^ = B̂K(r) R(−θ),      R(−θ) = [[c, s], [−s, c]],  c = x / r, s = y / r
/// τ        = Ĵᵀ kd σ + (B J⁻¹)^ p̈_r
/// ```
///
/// where p = FK(q_measured), r = ‖p‖ and the six radius-only factors come from one-input
/// fuzzy maps. The rotation is exact and needs no `atan2`; Jᵀ's first row is exact (0, r).
/// ṗ = J q̇ from the measured q̇ with J from FK's sines and cosines (two multiplications).
/// Same no-fire policy as [`crate::PdFmt`] (default [`NoFirePolicy::Error`]).
///
/// # Errors (per step)
/// [`crate::ControlError::Fis`] naming the map; [`crate::ControlError::Arm`] with `Singular` when r = 0;
/// non-finite inputs or torque.
#[derive(Debug, Clone)]
pub struct PdFmtStructured<R, M = Evaluator<R>> {
    arm: Arm<R>,
    gains: Gains<R>,
    maps: StructuredMapSet<M>,
    policy: NoFirePolicy,
}

impl<R: Real, M: SugenoMap<R>> PdFmtStructured<R, M> {
    /// PD+FMT with structured `maps` for `arm` with `gains` ([`Gains::mbt_table2`]).
    ///
    /// # Errors
    /// [`crate::ControlError::InvalidGain`]; [`crate::ControlError::MapShape`] unless every map has one input
    /// and one output.
    pub fn new(arm: Arm<R>, gains: Gains<R>, maps: StructuredMapSet<M>) -> Result<Self> {
        gains.validate()?;
        for (map, name) in maps.named() {
            check_map(map, name, 1, "1 (radius)")?;
        }
        Ok(PdFmtStructured {
            arm,
            gains,
            maps,
            policy: NoFirePolicy::Error,
        })
    }

    /// Sets the no-fire policy of all six maps (default [`NoFirePolicy::Error`]).
    pub fn set_no_fire_policy(&mut self, policy: NoFirePolicy) {
        self.policy = policy;
    }

    /// The no-fire policy in use.
    pub fn no_fire_policy(&self) -> NoFirePolicy {
        self.policy
    }

    /// The maps.
    pub fn maps(&self) -> &StructuredMapSet<M> {
        &self.maps
    }

    /// The mapped factors [kt21, kt22, bk11, bk12, bk21, bk22] at `radius`, m.
    ///
    /// # Errors
    /// [`crate::ControlError::Fis`] naming the map.
    pub fn mapped_factors(&self, radius: R) -> Result<[R; 6]> {
        let mut out = [R::ZERO; 6];
        for (o, (map, name)) in out.iter_mut().zip(self.maps.named()) {
            *o = eval_map(map, name, &[radius], self.policy)?;
        }
        Ok(out)
    }
}

impl<R: Real, M: SugenoMap<R>> Controller<R> for PdFmtStructured<R, M> {
    fn torque(
        &mut self,
        t: R,
        state: &JointState<R>,
        reference: &TaskReference<R>,
    ) -> Result<Vec2<R>> {
        let Tracking { posture, p, e, .. } = Tracking::new(&self.arm, t, state, reference)?;
        let Gains { kp, kd } = self.gains;
        let sigma = e.sigma(kp);
        let accel = e.accel_ref(reference, kp);
        let radius = (p[0] * p[0] + p[1] * p[1]).sqrt();
        if radius <= R::ZERO {
            let a = self.arm.params();
            return Err(ArmError::Singular {
                q1: state.q[0].to_f64(),
                q2: state.q[1].to_f64(),
                det: (a.l1 * a.l2 * posture.sin_q2()).to_f64(),
            }
            .into());
        }
        let inv_r = R::ONE / radius;
        let (c, s) = (p[0] * inv_r, p[1] * inv_r);
        let [kt21, kt22, bk11, bk12, bk21, bk22] = self.mapped_factors(radius)?;
        // R(−θ) u for u = kd σ and for p̈_r, then the radius-only factors.
        let u = [kd * sigma[0], kd * sigma[1]];
        let ru = [c * u[0] + s * u[1], c * u[1] - s * u[0]];
        let ra = [c * accel[0] + s * accel[1], c * accel[1] - s * accel[0]];
        check_torque([
            radius * ru[1] + bk11 * ra[0] + bk12 * ra[1],
            kt21 * ru[0] + kt22 * ru[1] + bk21 * ra[0] + bk22 * ra[1],
        ])
    }
}
