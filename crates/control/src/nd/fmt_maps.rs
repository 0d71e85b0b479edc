//! The maps of the n-joint PD+FMT: their inputs ([`NdInput`]), the structured maps' exact
//! rotation by q1 ([`NdRotation`]), the Jᵀ and B J⁻¹ element slots ([`NdFmtMaps`]) and the
//! mapped g ([`NdGravityMap`], a `GravityMap` of every n-joint law); no_std and
//! allocation-free. `fuzzymap-mapping` trains the maps with the same input and rotation types.

use fuzzymap_fis::{NoFirePolicy, SugenoMap, MAX_GRID_INPUTS};
use fuzzymap_real::Real;

use super::GravityMap;

use crate::error::{ControlError, Result};

/// One input of an n-joint map, from the measured q and the task position p = k(q).
///
/// | Variant | Unit | Value |
/// |---|---|---|
/// | `Joint(k)` | rad | q_{k+1} |
/// | `Task(k)` | m or rad | p_{k+1} |
/// | `Radius` | m | √(x² + y²) of p |
/// | `Angle` | rad | atan2(y, x) of p |
/// | `JointSum { first, last }` | rad | q_{first+1} + … + q_{last+1} (joints on parallel axes) |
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
    /// The sum of joint angles `first` ..= `last` (from 0): what an element of an arm with
    /// consecutive parallel axes depends on when it does not see the angles apart.
    JointSum {
        /// First joint of the sum, from 0.
        first: usize,
        /// Last joint of the sum, from 0 (≥ `first`).
        last: usize,
    },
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
            NdInput::JointSum { first, last } => {
                q[first + 1..=last].iter().fold(q[first], |s, &v| s + v)
            }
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
    /// The rotation in the law's scalar R, converted once (a law keeps it, so that a step
    /// runs no f64 operation when R = f32).
    #[inline]
    pub fn prepare<R: Real>(&self) -> PreparedRotation<R> {
        match *self {
            NdRotation::AboutZ { sign } => PreparedRotation::AboutZ {
                negative: sign < 0.0,
            },
            NdRotation::Axis { axis } => PreparedRotation::Axis {
                axis: axis.map(R::from_f64),
            },
        }
    }

    /// (sin, cos) of the rotation angle for joint angle q1 (one `sin_cos` per step).
    #[inline]
    pub fn sin_cos<R: Real>(&self, q1: R) -> (R, R) {
        self.prepare::<R>().sin_cos(q1)
    }

    /// row ← (S row)ᵀ for one row of Kᵀ or B K⁻¹ ([`PreparedRotation::rotate_row`]).
    #[inline]
    pub fn rotate_row<R: Real>(&self, sc: (R, R), row: &mut [R]) {
        self.prepare::<R>().rotate_row(sc, row);
    }
}

/// An [`NdRotation`] in the scalar R ([`NdRotation::prepare`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PreparedRotation<R> {
    /// About ±z.
    AboutZ {
        /// About −z.
        negative: bool,
    },
    /// About a unit axis (base coordinates).
    Axis {
        /// The unit axis.
        axis: [R; 3],
    },
}

impl<R: Real> PreparedRotation<R> {
    /// (sin, cos) of the rotation angle for joint angle q1 (one `sin_cos` per step).
    #[inline]
    pub fn sin_cos(&self, q1: R) -> (R, R) {
        let (s, c) = q1.sin_cos();
        match *self {
            PreparedRotation::AboutZ { negative: true } => (-s, c),
            _ => (s, c),
        }
    }

    /// row ← (S row)ᵀ for one row of Kᵀ or B K⁻¹, every 3-block (x, y, z) of it (the pose's
    /// linear and angular parts turn alike; the planar task's (x, y, φ) turns in x, y), given
    /// (s, c) from [`PreparedRotation::sin_cos`]: 4 multiplications and 2 additions per block
    /// about ±z.
    #[inline]
    pub fn rotate_row(&self, sc: (R, R), row: &mut [R]) {
        for block in row.chunks_exact_mut(3) {
            self.rotate_block(sc, block);
        }
    }

    #[inline]
    fn rotate_block(&self, (s, c): (R, R), row: &mut [R]) {
        match *self {
            PreparedRotation::AboutZ { .. } => {
                let (x, y) = (row[0], row[1]);
                row[0] = c * x - s * y;
                row[1] = s * x + c * y;
            }
            PreparedRotation::Axis { axis: k } => {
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
}

/// The element maps of PD+FMT for N joints and M task coordinates (Jᵀ and B J⁻¹), plain or
/// structured ([`NdRotation`]); g is mapped apart ([`NdGravityMap`]).
#[derive(Debug, Clone)]
pub struct NdFmtMaps<E, const N: usize, const M: usize> {
    /// Jᵀ elements (structured: Kᵀ).
    pub jt: [[NdSlot<E>; M]; N],
    /// B J⁻¹ elements (structured: B K⁻¹).
    pub bjinv: [[NdSlot<E>; M]; N],
    /// The exact rotation by q1 of structured maps.
    pub rotation: Option<NdRotation>,
}

#[inline]
fn eval_slot<R: Real, E: SugenoMap<R>>(
    slot: &NdSlot<E>,
    constant: R,
    q: &[R],
    p: &[R],
    policy: NoFirePolicy,
    name: &'static str,
) -> Result<R> {
    match slot {
        NdSlot::Constant(_) => Ok(constant),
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

/// Checks one slot's map: one output, `count` inputs (≤ 8) within q (N) and p (M).
fn check_slot<R: Real, E: SugenoMap<R>, const N: usize, const M: usize>(
    name: &'static str,
    slot: &NdSlot<E>,
) -> Result<()> {
    let NdSlot::Map { map, inputs, count } = slot else {
        return Ok(());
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
            NdInput::JointSum { first, last } if first > last || last >= N => {
                return Err(bad("joint sum", last + 1, "joints first ≤ last of the arm"))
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
    Ok(())
}

/// What [`NdFmtMaps`] need in the law's scalar R, converted from f64 once
/// ([`NdFmtMaps::prepare`]): the constant slots' values and the rotation. A law that keeps it
/// runs no f64 operation in a step when R = f32 (software doubles on a Cortex-M).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NdPrepared<R, const N: usize, const M: usize> {
    /// The constant slots of Jᵀ (0 where a map stands).
    jt: [[R; M]; N],
    /// The constant slots of B J⁻¹ (0 where a map stands).
    bjinv: [[R; M]; N],
    /// The rotation of structured maps.
    rotation: Option<PreparedRotation<R>>,
}

/// A slot's constant in R (zero for a map).
fn constant_of<R: Real, E>(slot: &NdSlot<E>) -> R {
    match slot {
        NdSlot::Constant(c) => R::from_f64(*c),
        NdSlot::Map { .. } => R::ZERO,
    }
}

impl<E, const N: usize, const M: usize> NdFmtMaps<E, N, M> {
    /// The constants and the rotation in R ([`NdPrepared`]).
    pub fn prepare<R: Real>(&self) -> NdPrepared<R, N, M> {
        let of = |m: &[[NdSlot<E>; M]; N]| m.each_ref().map(|r| r.each_ref().map(constant_of));
        NdPrepared {
            jt: of(&self.jt),
            bjinv: of(&self.bjinv),
            rotation: self.rotation.map(|r| r.prepare()),
        }
    }

    /// Checks every map's shape: one output, `count` inputs (≤ 8), inputs within q and p;
    /// a rotation needs M = 3 or 6.
    ///
    /// # Errors
    /// [`ControlError::MapShape`] naming the matrix (`nd jt`, `nd bjinv`).
    pub fn check<R: Real>(&self) -> Result<()>
    where
        E: SugenoMap<R>,
    {
        if self.rotation.is_some() && M % 3 != 0 {
            return Err(ControlError::MapShape {
                map: "nd rotation",
                what: "task coordinates",
                found: M,
                expected: "3 or 6",
            });
        }
        let jt = self.jt.iter().flatten().map(|s| ("nd jt", s));
        let bj = self.bjinv.iter().flatten().map(|s| ("nd bjinv", s));
        for (name, slot) in jt.chain(bj) {
            check_slot::<R, E, N, M>(name, slot)?;
        }
        Ok(())
    }

    /// The mapped Jᵀ and B J⁻¹ at joint state q (rad) and task position p; structured maps are
    /// rotated by q1 exactly (one `sin_cos`). Allocates nothing. (Converts the constants from
    /// f64 each call: a law calls [`NdFmtMaps::mapped_prepared`].)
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
        self.mapped_prepared(&self.prepare(), q, p, policy)
    }

    /// [`NdFmtMaps::mapped`] with the constants and rotation of `prepared`
    /// ([`NdFmtMaps::prepare`] of these maps): the same bits, no f64 operation.
    ///
    /// # Errors
    /// As [`NdFmtMaps::mapped`].
    pub fn mapped_prepared<R: Real>(
        &self,
        prepared: &NdPrepared<R, N, M>,
        q: &[R; N],
        p: &[R; M],
        policy: NoFirePolicy,
    ) -> Result<NdMappedTerms<R, N, M>>
    where
        E: SugenoMap<R>,
    {
        let mut out = NdMappedTerms {
            jt: prepared.jt,
            bjinv: prepared.bjinv,
        };
        for (name, slots, dst) in [
            ("nd jt", &self.jt, &mut out.jt),
            ("nd bjinv", &self.bjinv, &mut out.bjinv),
        ] {
            for (row, slot_row) in dst.iter_mut().zip(slots) {
                for (v, slot) in row.iter_mut().zip(slot_row) {
                    *v = eval_slot(slot, *v, q, p, policy, name)?;
                }
            }
        }
        if let (Some(rot), Some(&q1)) = (&prepared.rotation, q.first()) {
            let sc = rot.sin_cos(q1);
            for row in out.jt.iter_mut().chain(out.bjinv.iter_mut()) {
                rot.rotate_row(sc, row);
            }
        }
        Ok(out)
    }
}

/// The mapped gravity torques ĝ(q) in the scalar R: one slot per joint, a [`GravityMap`] for
/// every n-joint law (`nd::PdMbt`, `nd::FullModel`, [`super::PdFmt`] with `MappedGravity(map)`
/// or `GravityCompensation::Mapped(map)`). The constant slots are converted to R once, in
/// [`NdGravityMap::new`].
#[derive(Debug, Clone)]
pub struct NdGravityMap<E, const N: usize, R = f64> {
    /// The slot of each g_i, N·m.
    slots: [NdSlot<E>; N],
    /// The constant slots' values in R (0 where a map stands).
    constants: [R; N],
    /// The no-fire policy (default in [`NdGravityMap::new`]: [`NoFirePolicy::Error`]).
    pub policy: NoFirePolicy,
}

impl<E: SugenoMap<R>, const N: usize, R: Real> NdGravityMap<E, N, R> {
    /// The map of g from its N slots, no-fire policy [`NoFirePolicy::Error`].
    ///
    /// # Errors
    /// [`ControlError::MapShape`] (`nd g`) for a map of the wrong shape.
    pub fn new(slots: [NdSlot<E>; N]) -> Result<Self> {
        for slot in &slots {
            check_slot::<R, E, N, N>("nd g", slot)?;
        }
        let constants = slots.each_ref().map(constant_of);
        Ok(Self {
            slots,
            constants,
            policy: NoFirePolicy::Error,
        })
    }

    /// The slots, one per joint.
    pub fn slots(&self) -> &[NdSlot<E>; N] {
        &self.slots
    }
}

impl<R: Real, E: SugenoMap<R>, const N: usize> GravityMap<R, N> for NdGravityMap<E, N, R> {
    fn gravity_torque(&mut self, q: &[R; N], p_task: &[R; N]) -> Result<[R; N]> {
        let mut g = self.constants;
        for (v, slot) in g.iter_mut().zip(&self.slots) {
            *v = eval_slot(slot, *v, q, p_task, self.policy, "nd g")?;
        }
        Ok(g)
    }
}
