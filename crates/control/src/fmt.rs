//! PD+FMT (paper Eq. 11): Eq. 10 with Jᵀ and B J⁻¹ replaced by eight fuzzy element maps.

use fuzzymap_arm::{Arm, Vec2};
use fuzzymap_fis::{Evaluator, NoFirePolicy};
use fuzzymap_real::Real;

use crate::error::{ControlError, Result};
use crate::posture::Tracking;
use crate::types::{check_torque, Controller, Gains, JointState, TaskReference};

/// Element names of the Jᵀ maps, in [`FmtMaps::jt`] order.
pub(crate) const JT_NAMES: [&str; 4] = ["jt11", "jt12", "jt21", "jt22"];
/// Element names of the B J⁻¹ maps, in [`FmtMaps::bjinv`] order.
pub(crate) const BJINV_NAMES: [&str; 4] = ["bjinv11", "bjinv12", "bjinv21", "bjinv22"];

/// The eight single-output Sugeno maps of PD+FMT, each element in order 11, 12, 21, 22
/// (row, column).
///
/// | Field | Inputs | Output unit | Meaning |
/// |---|---|---|---|
/// | `jt` | (angle rad) or (angle rad, radius m) | m | elements of Jᵀ (Table 3 uses angle only) |
/// | `bjinv` | (angle rad, radius m) | kg m | elements of B J⁻¹ (Tables 4–5) |
///
/// The angle is atan2(y, x), rad, and the radius ‖p‖, m, of p = FK(q_measured).
#[derive(Debug, Clone)]
pub struct FmtMaps<R> {
    /// Jᵀ maps, elements 11, 12, 21, 22.
    pub jt: [Evaluator<R>; 4],
    /// B J⁻¹ maps, elements 11, 12, 21, 22.
    pub bjinv: [Evaluator<R>; 4],
}

/// Checks that `map` has one output and a number of inputs in `min..=max`.
pub(crate) fn check_map<R: Real>(
    map: &Evaluator<R>,
    name: &'static str,
    min: usize,
    max: usize,
    expected: &'static str,
) -> Result<()> {
    let n = map.num_inputs();
    if n < min || n > max {
        return Err(ControlError::MapShape {
            map: name,
            what: "inputs",
            found: n,
            expected,
        });
    }
    if map.num_outputs() != 1 {
        return Err(ControlError::MapShape {
            map: name,
            what: "outputs",
            found: map.num_outputs(),
            expected: "1",
        });
    }
    Ok(())
}

/// Evaluates a one-output map, naming it in the error.
#[inline]
pub(crate) fn eval_map<R: Real>(
    map: &Evaluator<R>,
    name: &'static str,
    inputs: &[R],
    policy: NoFirePolicy,
) -> Result<R> {
    map.eval1(inputs, policy)
        .map_err(|source| ControlError::Fis { map: name, source })
}

/// PD+FMT, Eq. 11: τ = Ĵᵀ kd σ + (B J⁻¹)^ p̈_r, with σ = p̃̇ + kp p̃, p̈_r = p̈_d + kp p̃̇ and the
/// eight matrix elements given by fuzzy maps evaluated at the polar coordinates (angle, radius)
/// of p = FK(q_measured).
///
/// It computes neither J⁻¹ nor B. It does compute the exact J, but only for ṗ = J q̇ (the
/// same measured-velocity reading as the other laws): with the two `sin_cos` calls FK needs,
/// J = [[−y, −l2 s12], [x, l2 c12]] costs two multiplications. The polar coordinates cost one
/// `atan2` and one `sqrt`.
///
/// **No-fire policy.** Each map is evaluated with a [`NoFirePolicy`], by default
/// [`NoFirePolicy::Error`] (not MATLAB's midpoint): a controller must not silently apply a
/// torque made from the output range's midpoint when the measured posture leaves the maps'
/// support. Set another with [`PdFmt::set_no_fire_policy`].
///
/// # Errors (per step)
/// [`ControlError::Fis`] naming the map (no rule fired, …); non-finite inputs or torque.
#[derive(Debug, Clone)]
pub struct PdFmt<R> {
    arm: Arm<R>,
    gains: Gains<R>,
    maps: FmtMaps<R>,
    policy: NoFirePolicy,
}

impl<R: Real> PdFmt<R> {
    /// PD+FMT for `arm` with `gains` (Table 2: [`Gains::mbt_table2`]) and the eight `maps`.
    ///
    /// # Errors
    /// [`ControlError::InvalidGain`]; [`ControlError::MapShape`] when a Jᵀ map has other than
    /// 1 or 2 inputs, a B J⁻¹ map other than 2, or any map other than 1 output.
    pub fn new(arm: Arm<R>, gains: Gains<R>, maps: FmtMaps<R>) -> Result<Self> {
        gains.validate()?;
        for (map, name) in maps.jt.iter().zip(JT_NAMES) {
            check_map(map, name, 1, 2, "1 (angle) or 2 (angle, radius)")?;
        }
        for (map, name) in maps.bjinv.iter().zip(BJINV_NAMES) {
            check_map(map, name, 2, 2, "2 (angle, radius)")?;
        }
        Ok(PdFmt {
            arm,
            gains,
            maps,
            policy: NoFirePolicy::Error,
        })
    }

    /// Sets the no-fire policy of all eight maps (default [`NoFirePolicy::Error`]).
    pub fn set_no_fire_policy(&mut self, policy: NoFirePolicy) {
        self.policy = policy;
    }

    /// The no-fire policy in use.
    pub fn no_fire_policy(&self) -> NoFirePolicy {
        self.policy
    }

    /// The maps.
    pub fn maps(&self) -> &FmtMaps<R> {
        &self.maps
    }

    /// The mapped Jᵀ and B J⁻¹ (row-major element arrays) at polar coordinates (angle, rad;
    /// radius, m).
    ///
    /// # Errors
    /// [`ControlError::Fis`] naming the map.
    pub fn mapped_terms(&self, angle: R, radius: R) -> Result<([R; 4], [R; 4])> {
        let both = [angle, radius];
        let mut jt = [R::ZERO; 4];
        for ((out, map), name) in jt.iter_mut().zip(&self.maps.jt).zip(JT_NAMES) {
            let inputs = if map.num_inputs() == 1 {
                &both[..1]
            } else {
                &both[..]
            };
            *out = eval_map(map, name, inputs, self.policy)?;
        }
        let mut bj = [R::ZERO; 4];
        for ((out, map), name) in bj.iter_mut().zip(&self.maps.bjinv).zip(BJINV_NAMES) {
            *out = eval_map(map, name, &both, self.policy)?;
        }
        Ok((jt, bj))
    }
}

impl<R: Real> Controller<R> for PdFmt<R> {
    fn torque(
        &mut self,
        t: R,
        state: &JointState<R>,
        reference: &TaskReference<R>,
    ) -> Result<Vec2<R>> {
        let Tracking { p, e, .. } = Tracking::new(self.arm.params(), t, state, reference)?;
        let Gains { kp, kd } = self.gains;
        let sigma = e.sigma(kp);
        let u = [kd * sigma[0], kd * sigma[1]];
        let accel = e.accel_ref(reference, kp);
        let angle = p[1].atan2(p[0]);
        let radius = (p[0] * p[0] + p[1] * p[1]).sqrt();
        let (jt, bj) = self.mapped_terms(angle, radius)?;
        check_torque([
            jt[0] * u[0] + jt[1] * u[1] + bj[0] * accel[0] + bj[1] * accel[1],
            jt[2] * u[0] + jt[3] * u[1] + bj[2] * accel[0] + bj[3] * accel[1],
        ])
    }
}
