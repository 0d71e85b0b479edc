//! The simulated arm: the rigid-body model of `fuzzymap-arm` (Eq. 1, 4, 5, 7), optional
//! Coulomb + Stribeck friction and actuator lag ([`crate::friction`]), parameters that may
//! differ from the controller's, classic RK4.

use fuzzymap_arm::{Arm, ArmParams, Vec2};
use fuzzymap_control::JointState;

use crate::error::Result;
use crate::friction::{ActuatorLag, CoulombModel, Friction};
use crate::stage::{Pivot, StageInertia, TAYLOR_MAX_DELTA};

/// |q2 − pivot| (rad) at a step's start beyond which [`Plant::rk4_steps`] takes a new pivot:
/// half the Taylor range, so the step's stages (δ + up to dt |q̇2| more) stay inside it.
const REPIVOT_DELTA: f64 = 0.5 * TAYLOR_MAX_DELTA;

/// Scale factors that make the plant differ from the model the controller uses.
///
/// | Name | Default | Unit | Applies to |
/// |---|---|---|---|
/// | `mass` | 1 | – | m1 … m4 |
/// | `inertia` | 1 | – | i1 … i4 and the rotor inertias j1, j2 |
/// | `friction` | 1 | – | viscous μ1, μ2 (Eq. 7) |
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlantScales {
    /// Factor on the masses.
    pub mass: f64,
    /// Factor on the inertias.
    pub inertia: f64,
    /// Factor on the viscous friction.
    pub friction: f64,
}

impl Default for PlantScales {
    fn default() -> Self {
        PlantScales {
            mass: 1.0,
            inertia: 1.0,
            friction: 1.0,
        }
    }
}

impl PlantScales {
    /// The parameters with the factors applied (lengths, centres of mass and kr unchanged).
    pub fn apply(&self, p: &ArmParams<f64>) -> ArmParams<f64> {
        let (m, i, f) = (self.mass, self.inertia, self.friction);
        ArmParams {
            m1: p.m1 * m,
            m2: p.m2 * m,
            m3: p.m3 * m,
            m4: p.m4 * m,
            i1: p.i1 * i,
            i2: p.i2 * i,
            i3: p.i3 * i,
            i4: p.i4 * i,
            j1: p.j1 * i,
            j2: p.j2 * i,
            mu1: p.mu1 * f,
            mu2: p.mu2 * f,
            ..*p
        }
    }
}

/// The simulated arm.
///
/// q̈ = B⁻¹ (τ_a − C q̇ − F q̇ − τ_c(q̇)) with B, C, F from Eq. 4, 5, 7 of the plant's
/// parameters, τ_c the optional Coulomb + Stribeck friction ([`Friction`]) and τ_a the
/// commanded torque, or its lagged value with an [`ActuatorLag`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Plant {
    arm: Arm<f64>,
    friction: Friction,
    /// `friction.saturation_speed()`, rad/s (computed once).
    saturation_speed: f64,
    /// `!friction.has_stribeck()` (computed once): above the saturation speed τ_c = ±F_c.
    kinetic_only: bool,
    actuator: ActuatorLag,
}

impl Plant {
    /// A plant with these parameters, no Coulomb friction and no actuator lag.
    ///
    /// # Errors
    /// [`crate::SimError::Arm`] for invalid parameters.
    pub fn new(params: ArmParams<f64>) -> Result<Self> {
        Ok(Plant {
            arm: Arm::new(params)?,
            friction: Friction::default(),
            saturation_speed: Friction::default().saturation_speed(),
            kinetic_only: true,
            actuator: ActuatorLag::none(),
        })
    }

    /// Adds Coulomb friction f_c (N m per joint), no Stribeck term.
    ///
    /// # Errors
    /// [`crate::SimError::InvalidSetting`] for a negative or non-finite level, or a
    /// non-positive velocity scale.
    pub fn with_coulomb(self, level_nm: Vec2<f64>, model: CoulombModel) -> Result<Self> {
        self.with_friction(Friction::coulomb(level_nm, model))
    }

    /// Sets the Coulomb + Stribeck friction.
    ///
    /// # Errors
    /// [`crate::SimError::InvalidSetting`] from [`Friction::validate`].
    pub fn with_friction(mut self, friction: Friction) -> Result<Self> {
        friction.validate()?;
        self.friction = friction;
        self.saturation_speed = friction.saturation_speed();
        self.kinetic_only = !friction.has_stribeck();
        Ok(self)
    }

    /// Sets a first-order actuator lag of time constant T (s); `None`: none.
    ///
    /// # Errors
    /// [`crate::SimError::InvalidSetting`] for a non-positive or non-finite T.
    pub fn with_actuator_lag(mut self, time_constant_s: Option<f64>) -> Result<Self> {
        self.actuator = ActuatorLag::new(time_constant_s)?;
        Ok(self)
    }

    /// The plant's arm model.
    pub fn arm(&self) -> &Arm<f64> {
        &self.arm
    }

    /// The Coulomb + Stribeck friction model.
    pub fn friction(&self) -> &Friction {
        &self.friction
    }

    /// A fresh actuator (zero torque) for one run.
    pub fn actuator(&self) -> ActuatorLag {
        self.actuator
    }

    /// Coulomb + Stribeck friction torque τ_c(q̇), N m.
    #[inline]
    pub fn coulomb(&self, qd: Vec2<f64>) -> Vec2<f64> {
        self.friction
            .torque_saturating(qd, self.saturation_speed, self.kinetic_only)
    }

    /// Joint acceleration q̈, rad/s², under the joint torque τ, N m.
    ///
    /// # Errors
    /// [`crate::SimError::Arm`] when the state or torque is not finite.
    #[inline]
    pub fn acceleration(&self, q: Vec2<f64>, qd: Vec2<f64>, tau: Vec2<f64>) -> Result<Vec2<f64>> {
        // Performance (issue 12): with every Coulomb and static level zero, τ_c = 0 · s(q̇) = ±0
        // and τ − τ_c = τ, so the two tanh per stage are skipped.
        let tc = if self.friction.is_zero() {
            [0.0; 2]
        } else {
            self.coulomb(qd)
        };
        Ok(self
            .arm
            .forward_dynamics(q, qd, [tau[0] - tc[0], tau[1] - tc[1]])?)
    }

    /// One classic RK4 step of length `dt` (s) with the torque τ (N m) held constant.
    ///
    /// The stages evaluate [`acceleration`](Self::acceleration)'s model with one `sin_cos` of
    /// q2 per step and no division on the velocity chain (`crate::stage`, issue 12): the
    /// same q̈ up to rounding (a few ulp), not bit for bit. Finiteness is checked once per step,
    /// on its result (NaN and ±∞ propagate into it); a step whose result is not finite checks
    /// its start, torque and stages again, so a non-finite one gives the error that its
    /// `acceleration` gives.
    ///
    /// # Errors
    /// [`crate::SimError::Arm`] when the state, the torque or a stage is not finite.
    pub fn rk4_step(
        &self,
        s: &JointState<f64>,
        tau: Vec2<f64>,
        dt: f64,
    ) -> Result<JointState<f64>> {
        let (next, _) = self.rk4_step_from(s, tau, dt, Pivot::at(s.q[1]), 0.0)?;
        Ok(next)
    }

    /// `steps` RK4 steps of length `dt` (s), step i under the torque `torque()` returns for it
    /// (N m, e.g. [`ActuatorLag::advance`]): [`rk4_step`](Self::rk4_step) `steps` times, the
    /// same arithmetic except that every step takes its stages' sines and cosines from one
    /// `sin_cos` of the first step's q2 (the pivot; |δ| ≤ (i + 1) dt |q̇2| for step i, a
    /// new pivot at a step's start once |δ| there exceeds half the Taylor range), so that a
    /// control period of 10 steps runs one `sin_cos`, beside the controller's step, instead
    /// of one per step; and a step's start δ is carried from the step before unrounded (see
    /// `rk4_step_from`), not recomputed from the rounded q2.
    ///
    /// # Errors
    /// As [`rk4_step`](Self::rk4_step), at the first failing step.
    pub fn rk4_steps(
        &self,
        s: &JointState<f64>,
        steps: usize,
        dt: f64,
        mut torque: impl FnMut() -> Vec2<f64>,
    ) -> Result<JointState<f64>> {
        let mut state = *s;
        let mut pivot = Pivot::at(state.q[1]);
        let mut delta = 0.0_f64;
        for _ in 0..steps {
            // NaN: no new pivot; rk4_step_from reports the non-finite state.
            if delta.abs() > REPIVOT_DELTA {
                pivot = Pivot::at(state.q[1]);
                delta = 0.0;
            }
            (state, delta) = self.rk4_step_from(&state, torque(), dt, pivot, delta)?;
        }
        Ok(state)
    }

    /// One RK4 step whose stage angles q2 + δ take their sine and cosine from `pivot`, `d0`
    /// being the start's δ (s.q2 − pivot up to rounding; +0: the pivot's own pair). Returns
    /// the next state and its δ.
    ///
    /// Performance (issue 12): each δ is written so that the previous stage's q̈2 enters by
    /// one product and one sum, e.g. δ₃ = (d0 + h/2 q̇2) + (h/2)² k₁ instead of
    /// d0 + h/2 (q̇2 + h/2 k₁), and the next step's δ = (d0 + h/6 (k₁ᵥ + 2 v₂ + 2 v₃ + q̇2)) +
    /// (h/6 · h) k₃ instead of fl(q2 + h/6 (…)) − pivot: the same angle to rounding (a few ulp
    /// of δ, |δ| < 2⁻⁷), with fewer operations between one stage's q̈ and the next stages'
    /// sine and cosine.
    #[inline(always)]
    fn rk4_step_from(
        &self,
        s: &JointState<f64>,
        tau: Vec2<f64>,
        dt: f64,
        pivot: Pivot,
        d0: f64,
    ) -> Result<(JointState<f64>, f64)> {
        let frictionless = self.friction.is_zero();
        let half = 0.5 * dt;
        let w = s.qd[1];
        let sc0 = pivot.sin_cos_at(d0);
        let k1a = self.stage(sc0, s.qd, tau, frictionless);
        // Stage i sits at q2 + h_i · (q̇2 of stage i − 1): δ₂, δ₃, δ₄.
        let d2 = d0 + half * w;
        let d3 = d2 + (half * half) * k1a[1];
        let v2 = add(s.qd, k1a, half);
        let k2a = self.stage(pivot.sin_cos_at(d2), v2, tau, frictionless);
        let d4 = (d0 + dt * w) + (dt * half) * k2a[1];
        let v3 = add(s.qd, k2a, half);
        let k3a = self.stage(pivot.sin_cos_at(d3), v3, tau, frictionless);
        let v4 = add(s.qd, k3a, dt);
        let k4a = self.stage(pivot.sin_cos_at(d4), v4, tau, frictionless);
        let h6 = dt / 6.0;
        let comb = |x: Vec2<f64>, a: Vec2<f64>, b: Vec2<f64>, c: Vec2<f64>, d: Vec2<f64>| {
            [
                x[0] + h6 * (a[0] + 2.0 * b[0] + 2.0 * c[0] + d[0]),
                x[1] + h6 * (a[1] + 2.0 * b[1] + 2.0 * c[1] + d[1]),
            ]
        };
        let d_next = (d0 + h6 * (w + 2.0 * v2[1] + 2.0 * v3[1] + w)) + (h6 * dt) * k3a[1];
        let next = JointState {
            q: comb(s.q, s.qd, v2, v3, v4),
            qd: comb(s.qd, k1a, k2a, k3a, k4a),
        };
        // NaN and ±∞ propagate through every stage into the result (no operation below turns
        // a non-finite operand into a finite value), so this one check stands for the checks of
        // the start, the torque and each stage; only a failing step re-evaluates them.
        if !all_finite(&[next.q, next.qd]) {
            self.check_stages(s, tau, dt)?;
        }
        Ok((next, d_next))
    }

    /// The checks of a step whose result is not finite (cold path): the start state and
    /// torque, then each stage's state as RK4 forms it, by [`acceleration`](Self::acceleration),
    /// so that the error names what first went non-finite. `Ok` when all of them are finite
    /// (the result overflowed): the caller returns it and the next check reports it.
    #[cold]
    #[inline(never)]
    fn check_stages(&self, s: &JointState<f64>, tau: Vec2<f64>, dt: f64) -> Result<()> {
        let half = 0.5 * dt;
        let k1 = self.acceleration(s.q, s.qd, tau)?;
        let (q2, v2) = (add(s.q, s.qd, half), add(s.qd, k1, half));
        let k2 = self.acceleration(q2, v2, tau)?;
        let (q3, v3) = (add(s.q, v2, half), add(s.qd, k2, half));
        let k3 = self.acceleration(q3, v3, tau)?;
        self.acceleration(add(s.q, v3, dt), add(s.qd, k3, dt), tau)?;
        Ok(())
    }
}

impl Plant {
    /// One RK4 stage: q̈ at the stage's (sin q2, cos q2) and q̇ under τ − τ_c(q̇) (with every
    /// Coulomb level zero τ itself, τ − 0 = τ, so no tanh).
    #[inline(always)]
    fn stage(
        &self,
        sc: (f64, f64),
        qd: Vec2<f64>,
        tau: Vec2<f64>,
        frictionless: bool,
    ) -> Vec2<f64> {
        let net = if frictionless {
            tau
        } else {
            let tc = self.coulomb(qd);
            [tau[0] - tc[0], tau[1] - tc[1]]
        };
        StageInertia::new(&self.arm, sc).acceleration(&self.arm, qd, net)
    }
}

/// a + h b, per joint (an RK4 stage's state).
#[inline(always)]
fn add(a: Vec2<f64>, b: Vec2<f64>, h: f64) -> Vec2<f64> {
    [a[0] + h * b[0], a[1] + h * b[1]]
}

/// Every component finite (no short circuit: one branch for all).
#[inline]
fn all_finite(vs: &[Vec2<f64>]) -> bool {
    vs.iter().flatten().fold(true, |ok, v| ok & v.is_finite())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::SimError;
    use fuzzymap_real::Real;

    fn plant() -> Plant {
        Plant::new(ArmParams::table1()).unwrap()
    }

    fn state(q: Vec2<f64>, qd: Vec2<f64>) -> JointState<f64> {
        JointState { q, qd }
    }

    /// The one check of a step's result reports what the per-stage checks reported: the
    /// error of `acceleration` at the start (state, then torque) or at the first non-finite
    /// stage.
    #[test]
    fn a_non_finite_start_torque_or_stage_gives_acceleration_s_error() {
        let p = plant();
        let ok = state([-0.5, 1.35], [0.1, -0.2]);
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            for j in 0..2 {
                let mut s = ok;
                s.q[j] = bad;
                let want = p.acceleration(s.q, s.qd, [1.0, 1.0]).unwrap_err();
                let got = p.rk4_step(&s, [1.0, 1.0], 1e-4).unwrap_err();
                assert_eq!(got.to_string(), want.to_string(), "q[{j}] = {bad}");
                let mut s = ok;
                s.qd[j] = bad;
                let want = p.acceleration(s.q, s.qd, [1.0, 1.0]).unwrap_err();
                let got = p.rk4_step(&s, [1.0, 1.0], 1e-4).unwrap_err();
                assert_eq!(got.to_string(), want.to_string(), "qd[{j}] = {bad}");
                let mut tau = [1.0, 1.0];
                tau[j] = bad;
                let want = p.acceleration(ok.q, ok.qd, tau).unwrap_err();
                let got = p.rk4_steps(&ok, 3, 1e-4, || tau).unwrap_err();
                assert_eq!(got.to_string(), want.to_string(), "tau[{j}] = {bad}");
            }
        }
        // Finite start and torque whose stages overflow: a stage's velocity is ∞.
        let huge = state([0.0, 1.0], [1e300, 1e300]);
        let err = p.rk4_step(&huge, [0.0, 0.0], 1e-4).unwrap_err();
        assert!(matches!(err, SimError::Arm(_)), "{err}");
        assert!(p.acceleration(huge.q, huge.qd, [0.0; 2]).is_ok());
    }

    proptest::proptest! {
        /// The stage's shortcut for kinetic friction beyond the saturation speed is the
        /// general τ − τ_c(q̇), bit for bit, around the threshold and far from it, with and
        /// without a Stribeck term and for both sign models.
        #[test]
        fn the_kinetic_shortcut_is_the_friction_model_bit_for_bit(
            ulps in -3_i64..3,
            base in proptest::sample::select(vec![0.0, 0.5, 1.0, 1.0, 40.0]),
            signs in proptest::sample::select(vec![[1.0, 1.0], [1.0, -1.0], [-1.0, -1.0]]),
            other in -2.0..2.0_f64,
            fc in 0.0..2.0_f64,
            stribeck in proptest::bool::ANY,
            sign_model in proptest::bool::ANY,
            q2 in -3.0..3.0_f64,
            t0 in -50.0..50.0_f64,
            t1 in -50.0..50.0_f64,
        ) {
            let sign = if sign_model {
                CoulombModel::Sign
            } else {
                CoulombModel::Tanh { velocity_scale: 1e-3 }
            };
            let friction = Friction {
                coulomb_nm: [fc, 0.5 * fc],
                static_nm: if stribeck { [1.5 * fc + 0.1, fc] } else { [fc, 0.5 * fc] },
                sign,
                ..Friction::default()
            };
            let p = plant().with_friction(friction).unwrap();
            let sat = friction.saturation_speed();
            let at = if sat.is_finite() { sat } else { 1.0 };
            let v = f64::from_bits(((base * at).to_bits() as i64 + ulps).max(0) as u64);
            let qd = [signs[0] * v, signs[1] * (v + other.abs() * at)];
            let tau = [t0, t1];
            let sc = Real::sin_cos(q2);
            let got = p.stage(sc, qd, tau, false);
            let tc = p.coulomb(qd);
            let want = StageInertia::new(&p.arm, sc)
                .acceleration(&p.arm, qd, [tau[0] - tc[0], tau[1] - tc[1]]);
            proptest::prop_assert_eq!(
                [got[0].to_bits(), got[1].to_bits()],
                [want[0].to_bits(), want[1].to_bits()]
            );
        }
    }

    /// A finite step passes the check: the result is what ten single steps give.
    #[test]
    fn finite_steps_pass_and_ten_steps_stay_within_rounding_of_single_steps() {
        let p = plant();
        let s0 = state([-0.501598, 1.352261], [0.3, -0.4]);
        let tau = [2.0, 1.0];
        let many = p.rk4_steps(&s0, 10, 1e-4, || tau).unwrap();
        let mut one = s0;
        for _ in 0..10 {
            one = p.rk4_step(&one, tau, 1e-4).unwrap();
        }
        for (a, b) in many
            .q
            .iter()
            .chain(&many.qd)
            .zip(one.q.iter().chain(&one.qd))
        {
            assert!((a - b).abs() <= 1e-13 * b.abs().max(1.0), "{a} vs {b}");
        }
    }
}
