//! PD+FMT for n joints (paper Eq. 11 with N × M element maps): τ = Ĵᵀ kd σ + (B J⁻¹)^ p̈_r
//! (+ g, exact or mapped), the maps evaluated at the measured joint state and task position,
//! allocation-free. The map inputs ([`NdInput`]) and the structured maps' exact rotation by q1
//! ([`NdRotation`]) live here, where the controller needs them without `std`;
//! `fuzzymap-mapping` trains the maps with the same two types.

use fuzzymap_fis::{NoFirePolicy, SugenoMap, MAX_GRID_INPUTS};
use fuzzymap_manipulator::{mat_vec, Manipulator};
use fuzzymap_real::Real;

use crate::error::{ControlError, Result};
use crate::types::{
    check_inputs, check_torque, Controller, Gains, JointState, TaskReference, TrackingError,
};

/// One input of an n-joint map, from the measured q and the task position p = k(q).
///
/// | Variant | Unit | Value |
/// |---|---|---|
/// | `Joint(k)` | rad | q_{k+1} |
/// | `Task(k)` | m or rad | p_{k+1} |
/// | `Radius` | m | √(x² + y²) of p |
/// | `Angle` | rad | atan2(y, x) of p |
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum NdInput {
    /// Joint angle q_{k+1}, k from 0.
    Joint(usize),
    /// Task coordinate p_{k+1}, k from 0.
    Task(usize),
    /// Cylindrical radius of the tool position, m.
    Radius,
    /// Cylindrical angle of the tool position, rad.
    Angle,
}

impl NdInput {
    /// The input's value at joint state `q` and task position `p` (`Radius`/`Angle` need
    /// p to have x and y first).
    #[inline]
    pub fn value<R: Real>(self, q: &[R], p: &[R]) -> R {
        match self {
            NdInput::Joint(k) => q[k],
            NdInput::Task(k) => p[k],
            NdInput::Radius => (p[0] * p[0] + p[1] * p[1]).sqrt(),
            NdInput::Angle => p[1].atan2(p[0]),
        }
    }
}

/// The rotation S(q1) of a 3-coordinate task by the first joint (structured maps:
/// Jᵀ = Kᵀ S(q1)ᵀ, B J⁻¹ = B K⁻¹ S(q1)ᵀ; see `fuzzymap_mapping::nd`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum NdRotation {
    /// About ±z: (x, y) turn by `sign` · q1, the third coordinate stays.
    AboutZ {
        /// +1 for +z, −1 for −z.
        sign: f64,
    },
    /// About a unit axis (position task; Rodrigues).
    Axis {
        /// The unit axis, base coordinates.
        axis: [f64; 3],
    },
}

impl NdRotation {
    /// (sin, cos) of the rotation angle for joint angle q1 (one `sin_cos` per step).
    #[inline]
    pub fn sin_cos<R: Real>(&self, q1: R) -> (R, R) {
        let (s, c) = q1.sin_cos();
        match *self {
            NdRotation::AboutZ { sign } if sign < 0.0 => (-s, c),
            _ => (s, c),
        }
    }

    /// row ← (S row)ᵀ for one row (x, y, z) of Kᵀ or B K⁻¹, given (s, c) from
    /// [`NdRotation::sin_cos`]: 4 multiplications and 2 additions about ±z.
    #[inline]
    pub fn rotate_row<R: Real>(&self, (s, c): (R, R), row: &mut [R]) {
        match *self {
            NdRotation::AboutZ { .. } => {
                let (x, y) = (row[0], row[1]);
                row[0] = c * x - s * y;
                row[1] = s * x + c * y;
            }
            NdRotation::Axis { axis } => {
                let k = axis.map(R::from_f64);
                let v = [row[0], row[1], row[2]];
                let kv = k[0] * v[0] + k[1] * v[1] + k[2] * v[2];
                let cross = [
                    k[1] * v[2] - k[2] * v[1],
                    k[2] * v[0] - k[0] * v[2],
                    k[0] * v[1] - k[1] * v[0],
                ];
                let one_c = R::ONE - c;
                for i in 0..3 {
                    row[i] = c * v[i] + s * cross[i] + one_c * kv * k[i];
                }
            }
        }
    }
}

/// What stands for one matrix element: a map of up to [`MAX_GRID_INPUTS`] inputs, or a
/// constant (an element that does not vary over the domain).
#[derive(Debug, Clone)]
pub enum NdSlot<E> {
    /// A one-output Sugeno map and its inputs (the first `count` of `inputs`).
    Map {
        /// The map.
        map: E,
        /// Its inputs, in the map's order.
        inputs: [NdInput; MAX_GRID_INPUTS],
        /// How many inputs.
        count: usize,
    },
    /// A constant in the element's units.
    Constant(f64),
}

/// The mapped terms at one state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NdMappedTerms<R, const N: usize, const M: usize> {
    /// Mapped Jᵀ, N × M.
    pub jt: [[R; M]; N],
    /// Mapped B J⁻¹, N × M.
    pub bjinv: [[R; M]; N],
    /// Mapped g (zeros when g is not mapped).
    pub g: [R; N],
}

/// The element maps of PD+FMT for N joints and M task coordinates (Jᵀ, B J⁻¹, optionally g),
/// plain or structured ([`NdRotation`]).
#[derive(Debug, Clone)]
pub struct NdFmtMaps<E, const N: usize, const M: usize> {
    /// Jᵀ elements (structured: Kᵀ).
    pub jt: [[NdSlot<E>; M]; N],
    /// B J⁻¹ elements (structured: B K⁻¹).
    pub bjinv: [[NdSlot<E>; M]; N],
    /// g elements, when mapped.
    pub g: Option<[NdSlot<E>; N]>,
    /// The exact rotation by q1 of structured maps.
    pub rotation: Option<NdRotation>,
}

#[inline]
fn eval_slot<R: Real, E: SugenoMap<R>>(
    slot: &NdSlot<E>,
    q: &[R],
    p: &[R],
    policy: NoFirePolicy,
    name: &'static str,
) -> Result<R> {
    match slot {
        NdSlot::Constant(c) => Ok(R::from_f64(*c)),
        NdSlot::Map { map, inputs, count } => {
            let mut x = [R::ZERO; MAX_GRID_INPUTS];
            let k = (*count).min(MAX_GRID_INPUTS);
            for (slot, input) in x.iter_mut().zip(&inputs[..k]) {
                *slot = input.value(q, p);
            }
            let mut y = [R::ZERO];
            map.evaluate(&x[..k], &mut y, policy)
                .map_err(|source| ControlError::Fis { map: name, source })?;
            Ok(y[0])
        }
    }
}

impl<E, const N: usize, const M: usize> NdFmtMaps<E, N, M> {
    /// Checks every map's shape: one output, `count` inputs (≤ 8), inputs within q and p;
    /// a rotation needs M = 3.
    ///
    /// # Errors
    /// [`ControlError::MapShape`] naming the matrix (`nd jt`, `nd bjinv`, `nd g`).
    pub fn check<R: Real>(&self) -> Result<()>
    where
        E: SugenoMap<R>,
    {
        if self.rotation.is_some() && M != 3 {
            return Err(ControlError::MapShape {
                map: "nd rotation",
                what: "task coordinates",
                found: M,
                expected: "3",
            });
        }
        let rows = self
            .jt
            .iter()
            .map(|r| ("nd jt", &r[..]))
            .chain(self.bjinv.iter().map(|r| ("nd bjinv", &r[..])));
        let g = self.g.iter().map(|g| ("nd g", &g[..]));
        for (name, row) in rows.chain(g) {
            for slot in row {
                let NdSlot::Map { map, inputs, count } = slot else {
                    continue;
                };
                let bad = |what, found, expected| ControlError::MapShape {
                    map: name,
                    what,
                    found,
                    expected,
                };
                if *count > MAX_GRID_INPUTS || map.num_inputs() != *count {
                    return Err(bad(
                        "inputs",
                        map.num_inputs(),
                        "as many as the slot lists (at most 8)",
                    ));
                }
                if map.num_outputs() != 1 {
                    return Err(bad("outputs", map.num_outputs(), "1"));
                }
                for i in &inputs[..*count] {
                    match *i {
                        NdInput::Joint(k) if k >= N => {
                            return Err(bad("joint input", k + 1, "a joint of the arm"))
                        }
                        NdInput::Task(k) if k >= M => {
                            return Err(bad("task input", k + 1, "a task coordinate"))
                        }
                        NdInput::Radius | NdInput::Angle if M < 2 => {
                            return Err(bad("task coordinates", M, "x and y for rho, theta"))
                        }
                        _ => {}
                    }
                }
            }
        }
        Ok(())
    }

    /// The mapped Jᵀ, B J⁻¹ (and g) at joint state q (rad) and task position p; structured
    /// maps are rotated by q1 exactly (one `sin_cos`). Allocates nothing.
    ///
    /// # Errors
    /// [`ControlError::Fis`] naming the matrix when a map fails (no rule fired under
    /// [`NoFirePolicy::Error`]).
    pub fn mapped<R: Real>(
        &self,
        q: &[R; N],
        p: &[R; M],
        policy: NoFirePolicy,
    ) -> Result<NdMappedTerms<R, N, M>>
    where
        E: SugenoMap<R>,
    {
        let mut out = NdMappedTerms {
            jt: [[R::ZERO; M]; N],
            bjinv: [[R::ZERO; M]; N],
            g: [R::ZERO; N],
        };
        for (name, slots, dst) in [
            ("nd jt", &self.jt, &mut out.jt),
            ("nd bjinv", &self.bjinv, &mut out.bjinv),
        ] {
            for (row, slot_row) in dst.iter_mut().zip(slots) {
                for (v, slot) in row.iter_mut().zip(slot_row) {
                    *v = eval_slot(slot, q, p, policy, name)?;
                }
            }
        }
        if let Some(g) = &self.g {
            for (v, slot) in out.g.iter_mut().zip(g) {
                *v = eval_slot(slot, q, p, policy, "nd g")?;
            }
        }
        if let (Some(rot), Some(&q1)) = (&self.rotation, q.first()) {
            let sc = rot.sin_cos(q1);
            for row in out.jt.iter_mut().chain(out.bjinv.iter_mut()) {
                rot.rotate_row(sc, row);
            }
        }
        Ok(out)
    }
}

/// Where PD+FMT's gravity term comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NdGravity {
    /// No gravity term (an arm in the horizontal plane).
    None,
    /// The model's exact g(q).
    Exact,
    /// The mapped g of the map set.
    Mapped,
}

/// PD+FMT for N joints and a square task (Eq. 11): τ = Ĵᵀ kd σ + (B J⁻¹)^ p̈_r + g, with
/// σ = p̃̇ + kp p̃, p̈_r = p̈_d + kp p̃̇, p and ṗ = J q̇ from the manipulator's exact kinematics
/// (the measured-velocity reading of the other laws), g per [`NdGravity`]. It computes neither
/// B nor J⁻¹. Default no-fire policy: [`NoFirePolicy::Error`].
#[derive(Debug, Clone)]
pub struct PdFmtNd<R, A, E, const N: usize> {
    arm: A,
    gains: Gains<R>,
    maps: NdFmtMaps<E, N, N>,
    gravity: NdGravity,
    policy: NoFirePolicy,
}

impl<R: Real, A: Manipulator<R, N, N>, E: SugenoMap<R>, const N: usize> PdFmtNd<R, A, E, N> {
    /// The law for `arm` with `gains`, `maps` and the gravity term `gravity`.
    ///
    /// # Errors
    /// [`ControlError::InvalidGain`]; [`NdFmtMaps::check`]'s; [`ControlError::MapShape`] for
    /// [`NdGravity::Mapped`] without g maps.
    pub fn new(
        arm: A,
        gains: Gains<R>,
        maps: NdFmtMaps<E, N, N>,
        gravity: NdGravity,
    ) -> Result<Self> {
        gains.validate()?;
        maps.check()?;
        if gravity == NdGravity::Mapped && maps.g.is_none() {
            return Err(ControlError::MapShape {
                map: "nd g",
                what: "maps",
                found: 0,
                expected: "N maps of g for mapped gravity",
            });
        }
        Ok(Self {
            arm,
            gains,
            maps,
            gravity,
            policy: NoFirePolicy::Error,
        })
    }

    /// Sets the no-fire policy of every map.
    pub fn set_no_fire_policy(&mut self, policy: NoFirePolicy) {
        self.policy = policy;
    }

    /// The maps.
    pub fn maps(&self) -> &NdFmtMaps<E, N, N> {
        &self.maps
    }
}

impl<R: Real, A: Manipulator<R, N, N>, E: SugenoMap<R>, const N: usize> Controller<R, N, N>
    for PdFmtNd<R, A, E, N>
{
    fn torque(
        &mut self,
        t: R,
        state: &JointState<R, N>,
        reference: &TaskReference<R, N>,
    ) -> Result<[R; N]> {
        check_inputs(t, state, reference)?;
        let posture = self.arm.posture(&state.q);
        let p = self.arm.task_position(&posture);
        let j = self.arm.task_jacobian(&posture);
        let pd = mat_vec(&j, &state.qd);
        // p̃ through the manipulator (planar φ wrapped, a pose's rotation error); p̃̇ = ṗ_d − J q̇.
        let e = TrackingError {
            p: self.arm.task_error(&posture, &reference.p, &p),
            v: core::array::from_fn(|i| reference.v[i] - pd[i]),
        };
        let Gains { kp, kd } = self.gains;
        let sigma = e.sigma(kp);
        let u: [R; N] = core::array::from_fn(|i| kd * sigma[i]);
        let accel = e.accel_ref(reference, kp);
        let m = self.maps.mapped(&state.q, &p, self.policy)?;
        let a = mat_vec(&m.jt, &u);
        let b = mat_vec(&m.bjinv, &accel);
        let mut tau: [R; N] = core::array::from_fn(|i| a[i] + b[i]);
        match self.gravity {
            NdGravity::None => {}
            NdGravity::Exact => {
                if self.arm.has_gravity() {
                    let g = self.arm.gravity(&posture);
                    tau.iter_mut().zip(g).for_each(|(t, g)| *t += g);
                }
            }
            NdGravity::Mapped => tau.iter_mut().zip(m.g).for_each(|(t, g)| *t += g),
        }
        check_torque(tau)
    }
}
