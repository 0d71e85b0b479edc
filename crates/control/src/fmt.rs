//! PD+FMT (paper Eq. 11): Eq. 10 with Jᵀ and B J⁻¹ replaced by eight fuzzy element maps.

use fuzzymap_arm::{Arm, Vec2};
use fuzzymap_fis::{Evaluator, NoFirePolicy, SugenoMap};
use fuzzymap_real::Real;

use crate::error::{ControlError, Result};
use crate::inputs::MapInputs;
use crate::posture::Tracking;
use crate::types::{check_torque, Controller, Gains, JointState, TaskReference};

/// Element names of the Jᵀ maps, in [`FmtMapSet::jt`] order.
pub(crate) const JT_NAMES: [&str; 4] = ["jt11", "jt12", "jt21", "jt22"];
/// Element names of the B J⁻¹ maps, in [`FmtMapSet::bjinv`] order.
pub(crate) const BJINV_NAMES: [&str; 4] = ["bjinv11", "bjinv12", "bjinv21", "bjinv22"];

/// The eight single-output Sugeno maps of PD+FMT, each element in order 11, 12, 21, 22
/// (row, column), each with its input variables; `M` is any [`SugenoMap`] (an [`Evaluator`],
/// a baked map in flash, …).
///
/// | Field | Unit | Meaning |
/// |---|---|---|
/// | `jt` | m | elements of Jᵀ (Table 3 maps them from the angle alone) |
/// | `jt_inputs` | – | each Jᵀ map's inputs ([`MapInputs`]) |
/// | `bjinv` | kg m | elements of B J⁻¹ (Tables 4–5, angle and radius) |
/// | `bjinv_inputs` | – | each B J⁻¹ map's inputs |
///
/// The angle is atan2(y, x), rad, and the radius ‖p‖, m, of p = FK(q_measured).
#[derive(Debug, Clone)]
pub struct FmtMapSet<M> {
    /// Jᵀ maps, elements 11, 12, 21, 22.
    pub jt: [M; 4],
    /// The inputs of each Jᵀ map.
    pub jt_inputs: [MapInputs; 4],
    /// B J⁻¹ maps, elements 11, 12, 21, 22.
    pub bjinv: [M; 4],
    /// The inputs of each B J⁻¹ map.
    pub bjinv_inputs: [MapInputs; 4],
}

/// The maps of PD+FMT as [`Evaluator`]s.
pub type FmtMaps<R> = FmtMapSet<Evaluator<R>>;

impl<M> FmtMapSet<M> {
    /// The eight maps with one [`MapInputs`] per setup (the four Jᵀ maps share `jt_inputs`,
    /// the four B J⁻¹ maps `bjinv_inputs`).
    ///
    /// # Errors
    /// [`ControlError::MapShape`] naming the first map whose number of inputs or outputs
    /// disagrees.
    pub fn new<R: Real>(
        jt: [M; 4],
        jt_inputs: MapInputs,
        bjinv: [M; 4],
        bjinv_inputs: MapInputs,
    ) -> Result<Self>
    where
        M: SugenoMap<R>,
    {
        let maps = FmtMapSet {
            jt,
            jt_inputs: [jt_inputs; 4],
            bjinv,
            bjinv_inputs: [bjinv_inputs; 4],
        };
        maps.check()?;
        Ok(maps)
    }

    /// The maps with their names and inputs, Jᵀ then B J⁻¹.
    pub(crate) fn named(&self) -> impl Iterator<Item = (&M, MapInputs, &'static str)> {
        let jt = self.jt.iter().zip(self.jt_inputs).zip(JT_NAMES);
        let bj = self.bjinv.iter().zip(self.bjinv_inputs).zip(BJINV_NAMES);
        jt.chain(bj).map(|((m, i), n)| (m, i, n))
    }

    /// Checks every map's shape against its inputs.
    ///
    /// # Errors
    /// [`ControlError::MapShape`] naming the first map that disagrees.
    pub fn check<R: Real>(&self) -> Result<()>
    where
        M: SugenoMap<R>,
    {
        for (map, inputs, name) in self.named() {
            check_map(map, name, inputs.count(), inputs.expected())?;
        }
        Ok(())
    }
}

/// Checks that `map` has one output and `inputs` inputs.
pub(crate) fn check_map<R: Real, M: SugenoMap<R>>(
    map: &M,
    name: &'static str,
    inputs: usize,
    expected: &'static str,
) -> Result<()> {
    let n = map.num_inputs();
    if n != inputs {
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
pub(crate) fn eval_map<R: Real, M: SugenoMap<R>>(
    map: &M,
    name: &'static str,
    inputs: &[R],
    policy: NoFirePolicy,
) -> Result<R> {
    map.eval1(inputs, policy)
        .map_err(|source| ControlError::Fis { map: name, source })
}

/// PD+FMT, Eq. 11: τ = Ĵᵀ kd σ + (B J⁻¹)^ p̈_r, with σ = p̃̇ + kp p̃, p̈_r = p̈_d + kp p̃̇ and the
/// eight matrix elements given by fuzzy maps evaluated at the polar coordinates (angle, radius)
/// of p = FK(q_measured), each map fed the variables its [`MapInputs`] names.
///
/// It computes neither J⁻¹ nor B. It does compute the exact J, but only for ṗ = J q̇ (the
/// same measured-velocity reading as the other laws): with the two `sin_cos` calls FK needs,
/// J = [[−y, −l2 s12], [x, l2 c12]] costs two multiplications. The polar coordinates cost one
/// `atan2` and one `sqrt`.
///
/// The maps are any [`SugenoMap`]: [`Evaluator`]s (the default) or baked maps in flash
/// (`fuzzymap_fis::BakedMap`), which give bit-identical torques.
///
/// **No-fire policy.** Each map is evaluated with a [`NoFirePolicy`], by default
/// [`NoFirePolicy::Error`] (not MATLAB's midpoint): a controller must not silently apply a
/// torque made from the output range's midpoint when the measured posture leaves the maps'
/// support. Set another with [`PdFmt::set_no_fire_policy`].
///
/// # Errors (per step)
/// [`ControlError::Fis`] naming the map (no rule fired, …); non-finite inputs or torque.
#[derive(Debug, Clone)]
pub struct PdFmt<R, M = Evaluator<R>> {
    arm: Arm<R>,
    gains: Gains<R>,
    maps: FmtMapSet<M>,
    policy: NoFirePolicy,
}

impl<R: Real, M: SugenoMap<R>> PdFmt<R, M> {
    /// PD+FMT for `arm` with `gains` (Table 2: [`Gains::mbt_table2`]) and the eight `maps`.
    ///
    /// # Errors
    /// [`ControlError::InvalidGain`]; [`ControlError::MapShape`] when a map's number of inputs
    /// disagrees with its [`MapInputs`] or a map has other than 1 output.
    pub fn new(arm: Arm<R>, gains: Gains<R>, maps: FmtMapSet<M>) -> Result<Self> {
        gains.validate()?;
        maps.check()?;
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
    pub fn maps(&self) -> &FmtMapSet<M> {
        &self.maps
    }

    /// The mapped Jᵀ and B J⁻¹ (row-major element arrays) at polar coordinates (angle, rad;
    /// radius, m).
    ///
    /// # Errors
    /// [`ControlError::Fis`] naming the map.
    pub fn mapped_terms(&self, angle: R, radius: R) -> Result<([R; 4], [R; 4])> {
        let mut out = [R::ZERO; 8];
        for (o, (map, inputs, name)) in out.iter_mut().zip(self.maps.named()) {
            let x = inputs.values(angle, radius);
            let x = x.get(..inputs.count()).unwrap_or(&x);
            *o = eval_map(map, name, x, self.policy)?;
        }
        let [a, b, c, d, e, f, g, h] = out;
        Ok(([a, b, c, d], [e, f, g, h]))
    }
}

impl<R: Real, M: SugenoMap<R>> Controller<R> for PdFmt<R, M> {
    fn torque(
        &mut self,
        t: R,
        state: &JointState<R>,
        reference: &TaskReference<R>,
    ) -> Result<Vec2<R>> {
        let Tracking { p, e, .. } = Tracking::new(&self.arm, t, state, reference)?;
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
