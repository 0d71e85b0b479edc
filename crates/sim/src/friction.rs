//! Joint friction as harmonic drives show it: Coulomb + Stribeck (the viscous term μ q̇ is the
//! arm's Eq. 7 F q̇), and a first-order actuator lag.
//!
//! The static friction map is the "Stribeck curve" of Armstrong-Hélouvry, Dupont & Canudas de
//! Wit (1994), *A survey of models, analysis tools and compensation methods for the control of
//! machines with friction*, Automatica 30(7), 1083–1138, Eq. (2) with the Gaussian exponent
//! δ_s = 2; Olsson, Åström, Canudas de Wit, Gäfvert & Lischinsky (1998), *Friction models and
//! friction compensation*, Eur. J. Control 4(3), 176–195, Eq. (5) and Fig. 3(d):
//!
//! τ_f(q̇) = μ q̇ + (F_c + (F_s − F_c) e^{−(q̇/v_s)²}) · sgn_ε(q̇)
//!
//! with F_c the Coulomb level, F_s ≥ F_c the static (breakaway) level, v_s the Stribeck
//! velocity and sgn_ε either tanh(q̇/ε) (smooth, what RK4 needs) or sign(q̇).
//!
//! F_s < F_c is refused: friction that rises from F_s at rest to F_c in motion is not the
//! Stribeck effect (the survey's §2.1: static friction is at least the Coulomb level) and would
//! give a plant that accelerates more easily from rest than the data sheets of any drive show.

use fuzzymap_arm::Vec2;

use crate::error::{Result, SimError};

/// How the sign of q̇ is shaped in the Coulomb and Stribeck terms.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CoulombModel {
    /// s(q̇) = tanh(q̇ / v_s): smooth, so RK4 keeps its order. `velocity_scale` ε in rad/s.
    Tanh {
        /// ε, rad/s (> 0).
        velocity_scale: f64,
    },
    /// s(q̇) = sign(q̇) (0 at q̇ = 0): the textbook discontinuous model. RK4 is only first order
    /// across velocity reversals and the arm chatters around q̇ = 0 instead of sticking.
    Sign,
}

impl Default for CoulombModel {
    fn default() -> Self {
        CoulombModel::Tanh {
            velocity_scale: 1e-3,
        }
    }
}

impl CoulombModel {
    /// sgn_ε(q̇): tanh(q̇/ε) or sign(q̇) (0 at 0), dimensionless in [−1, 1].
    #[inline]
    pub fn sign(&self, qd: f64) -> f64 {
        match *self {
            CoulombModel::Tanh { velocity_scale } => saturating_tanh_of_ratio(qd, velocity_scale),
            CoulombModel::Sign => {
                if qd > 0.0 {
                    1.0
                } else if qd < 0.0 {
                    -1.0
                } else {
                    0.0
                }
            }
        }
    }
}

/// |x| at and above which tanh x rounds to ±1 exactly (tanh 20 = 1 − 8.5·10⁻¹⁸, below half an
/// ulp under 1; libm then computes 1 − 2/(e^{2|x|} + 1) only to get 1).
pub(crate) const TANH_SATURATION: f64 = 20.0;

/// x² above which e^{−x²} rounds to +0 (e^{−745.1332…} is half the smallest subnormal
/// 2⁻¹⁰⁷⁴; 745.2 has a margin).
pub(crate) const GAUSSIAN_UNDERFLOW: f64 = 745.2;

/// tanh(q̇/ε) for ε > 0, with ±1 for |q̇/ε| ≥ [`TANH_SATURATION`] without calling libm (the
/// same bits: the Coulomb term of a joint that moves faster than 20 ε is F · sgn q̇ exactly),
/// the saturated value signed by q̇ itself (the quotient has q̇'s sign: ε > 0). Performance (issue 12):
/// the branch on |q̇/ε| is predicted, so in saturation the Coulomb term waits for q̇ only,
/// not for the division, which leaves the RK4 stages' velocity chain.
#[inline]
pub(crate) fn saturating_tanh_of_ratio(qd: f64, velocity_scale: f64) -> f64 {
    let x = qd / velocity_scale;
    if x.abs() >= TANH_SATURATION {
        1.0_f64.copysign(qd)
    } else {
        x.tanh()
    }
}

/// The smallest v > 0 with fl(v/ε) ≥ [`TANH_SATURATION`] (ε > 0): fl(q̇/ε) is odd and
/// monotonic in q̇, so |q̇| ≥ v exactly when [`saturating_tanh_of_ratio`] returns ±1 without
/// libm. Found by stepping ulps from fl(20 ε); ∞ (never saturate by speed) if ε is not a
/// finite positive number or the boundary is not within 64 ulps.
pub(crate) fn tanh_saturation_speed(velocity_scale: f64) -> f64 {
    let saturates = |v: f64| v / velocity_scale >= TANH_SATURATION;
    let mut v = TANH_SATURATION * velocity_scale;
    if !(velocity_scale > 0.0 && v.is_finite() && v > 0.0) {
        return f64::INFINITY;
    }
    for _ in 0..64 {
        let down = f64::from_bits(v.to_bits() - 1);
        if !saturates(v) {
            v = f64::from_bits(v.to_bits() + 1);
        } else if saturates(down) {
            v = down;
        } else {
            return v;
        }
    }
    f64::INFINITY
}

/// e^{−x²}, with +0 for x² > [`GAUSSIAN_UNDERFLOW`] without calling libm (the same bits: the
/// Stribeck term of a joint faster than ≈ 27.3 v_s is exactly zero).
#[inline]
pub(crate) fn gaussian(x: f64) -> f64 {
    let x2 = x * x;
    if x2 > GAUSSIAN_UNDERFLOW {
        0.0
    } else {
        (-x2).exp()
    }
}

/// Coulomb and Stribeck friction of both joints (the viscous μ q̇ stays in the arm's Eq. 7).
///
/// | Name | Default | Unit | Meaning |
/// |---|---|---|---|
/// | `coulomb_nm` | [0, 0] | N m | F_c, Coulomb (kinetic) level per joint |
/// | `static_nm` | = `coulomb_nm` | N m | F_s ≥ F_c, breakaway level per joint |
/// | `stribeck_velocity_rad_s` | [0.01, 0.01] | rad/s | v_s, where F_s decays towards F_c |
/// | `sign` | tanh, ε = 1e-3 rad/s | – | [`CoulombModel`] |
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Friction {
    /// F_c per joint, N m.
    pub coulomb_nm: Vec2<f64>,
    /// F_s per joint, N m.
    pub static_nm: Vec2<f64>,
    /// v_s per joint, rad/s.
    pub stribeck_velocity_rad_s: Vec2<f64>,
    /// The sign function.
    pub sign: CoulombModel,
}

impl Default for Friction {
    fn default() -> Self {
        Friction {
            coulomb_nm: [0.0, 0.0],
            static_nm: [0.0, 0.0],
            stribeck_velocity_rad_s: [0.01, 0.01],
            sign: CoulombModel::default(),
        }
    }
}

fn invalid(key: &'static str, v: f64, expected: &'static str) -> SimError {
    SimError::InvalidSetting {
        key,
        value: fuzzymap_real::Num(v).to_string(),
        expected,
    }
}

impl Friction {
    /// Pure Coulomb friction F_c · sgn_ε(q̇) (F_s = F_c: no Stribeck term).
    pub fn coulomb(level_nm: Vec2<f64>, sign: CoulombModel) -> Self {
        Friction {
            coulomb_nm: level_nm,
            static_nm: level_nm,
            sign,
            ..Friction::default()
        }
    }

    /// Checks every level and velocity.
    ///
    /// # Errors
    /// [`SimError::InvalidSetting`] naming the key of the experiment file: a negative or
    /// non-finite F_c, an F_s below F_c or non-finite, a non-positive v_s or ε.
    pub fn validate(&self) -> Result<()> {
        for j in 0..2 {
            let (fc, fs, vs) = (
                self.coulomb_nm[j],
                self.static_nm[j],
                self.stribeck_velocity_rad_s[j],
            );
            if !(fc.is_finite() && fc >= 0.0) {
                return Err(invalid("plant.coulomb_nm", fc, "a finite number ≥ 0 (N m)"));
            }
            if !(fs.is_finite() && fs >= fc) {
                return Err(invalid(
                    "plant.static_friction_nm",
                    fs,
                    "a finite number ≥ the joint's plant.coulomb_nm (N m): static friction \
                     F_s is at least the Coulomb level F_c (Armstrong-Hélouvry et al. 1994)",
                ));
            }
            if !(vs.is_finite() && vs > 0.0) {
                return Err(invalid(
                    "plant.stribeck_velocity_rad_s",
                    vs,
                    "a finite number > 0 (rad/s)",
                ));
            }
        }
        if let CoulombModel::Tanh { velocity_scale } = self.sign {
            if !(velocity_scale.is_finite() && velocity_scale > 0.0) {
                return Err(invalid(
                    "plant.coulomb_velocity_scale_rad_s",
                    velocity_scale,
                    "a finite number > 0 (rad/s)",
                ));
            }
        }
        Ok(())
    }

    /// (F_c + (F_s − F_c) e^{−(q̇/v_s)²}) · sgn_ε(q̇) of one joint, N m. With F_s = F_c exactly
    /// F_c · sgn_ε(q̇).
    #[inline]
    pub fn joint(&self, j: usize, qd: f64) -> f64 {
        self.level(j, qd) * self.sign.sign(qd)
    }

    /// F_c + (F_s − F_c) e^{−(q̇/v_s)²} of joint j, N m (F_c when F_s = F_c).
    #[inline]
    fn level(&self, j: usize, qd: f64) -> f64 {
        let (fc, fs) = (self.coulomb_nm[j], self.static_nm[j]);
        if fs > fc {
            let x = qd / self.stribeck_velocity_rad_s[j];
            fc + (fs - fc) * gaussian(x)
        } else {
            fc
        }
    }

    /// [`torque`](Self::torque), bit for bit, given `saturation_speed` =
    /// [`tanh_saturation_speed`] of the tanh model's ε (∞ for the sign model): a joint at
    /// |q̇| ≥ it has sgn_ε(q̇) = ±1 (the sign of q̇) without the division q̇/ε, which leaves
    /// the RK4 stages' velocity chain (performance, issue 12). `kinetic_only` =
    /// `!has_stribeck()` (computed once): then both joints at that speed or above take ±F_c
    /// at once, without the per-joint Stribeck test (the common case of a friction sweep).
    #[inline(always)]
    pub(crate) fn torque_saturating(
        &self,
        qd: Vec2<f64>,
        saturation_speed: f64,
        kinetic_only: bool,
    ) -> Vec2<f64> {
        if kinetic_only && qd[0].abs() >= saturation_speed && qd[1].abs() >= saturation_speed {
            // level = F_c without a Stribeck term: what `joint` below returns, bit for bit.
            let fc = self.coulomb_nm;
            return [fc[0].copysign(qd[0]), fc[1].copysign(qd[1])];
        }
        let joint = |j: usize| {
            let v = qd[j];
            // level ≥ 0 finite: level · (±1) is ±level exactly, −0 included.
            if v.abs() >= saturation_speed {
                self.level(j, v).copysign(v)
            } else {
                self.level(j, v) * self.sign.sign(v)
            }
        };
        [joint(0), joint(1)]
    }

    /// The speed (rad/s) at and above which this model's sgn_ε is ±1 exactly:
    /// [`tanh_saturation_speed`] of ε for the tanh model, ∞ for the sign model.
    pub(crate) fn saturation_speed(&self) -> f64 {
        match self.sign {
            CoulombModel::Tanh { velocity_scale } => tanh_saturation_speed(velocity_scale),
            CoulombModel::Sign => f64::INFINITY,
        }
    }

    /// The Coulomb + Stribeck torque of both joints, N m.
    #[inline]
    pub fn torque(&self, qd: Vec2<f64>) -> Vec2<f64> {
        [self.joint(0, qd[0]), self.joint(1, qd[1])]
    }

    /// Whether a joint has a Stribeck term (F_s > F_c).
    pub fn has_stribeck(&self) -> bool {
        (0..2).any(|j| self.static_nm[j] > self.coulomb_nm[j])
    }

    /// No Coulomb or Stribeck friction at all.
    #[inline]
    pub fn is_zero(&self) -> bool {
        self.coulomb_nm
            .iter()
            .chain(&self.static_nm)
            .all(|&v| v == 0.0)
    }
}

/// A first-order actuator lag T τ̇_a = τ − τ_a per joint (current loop and drive compliance
/// lumped), integrated exactly over each substep under the held command τ.
///
/// | Name | Default | Unit | Meaning |
/// |---|---|---|---|
/// | `time_constant_s` | none | s | T; none: τ_a = τ |
#[derive(Debug, Clone, Copy)]
pub struct ActuatorLag {
    time_constant_s: Option<f64>,
    tau_nm: Vec2<f64>,
    /// The substep the factors below belong to (bits of dt, s; NaN bits: none yet).
    step_bits: u64,
    /// e^{−dt/T} and (T/dt)(1 − e^{−dt/T}) for that substep.
    decay: f64,
    mean: f64,
}

/// No substep cached yet (the bits of a NaN, which no dt has).
const NO_STEP: u64 = 0x7ff8_dead_0000_0000;

/// Equal time constants and lagged torques (the cached substep factors are not state).
impl PartialEq for ActuatorLag {
    fn eq(&self, other: &Self) -> bool {
        self.time_constant_s == other.time_constant_s && self.tau_nm == other.tau_nm
    }
}

impl ActuatorLag {
    /// No lag: τ_a = τ.
    pub fn none() -> Self {
        ActuatorLag {
            time_constant_s: None,
            tau_nm: [0.0, 0.0],
            step_bits: NO_STEP,
            decay: f64::NAN,
            mean: f64::NAN,
        }
    }

    /// A lag of time constant T (s), starting from zero torque; `None`: no lag.
    ///
    /// # Errors
    /// [`SimError::InvalidSetting`] for a non-positive or non-finite T.
    pub fn new(time_constant_s: Option<f64>) -> Result<Self> {
        if let Some(t) = time_constant_s {
            if !(t.is_finite() && t > 0.0) {
                return Err(invalid(
                    "plant.actuator_lag_s",
                    t,
                    "a finite time constant > 0 s (leave the key out for no lag)",
                ));
            }
        }
        Ok(ActuatorLag {
            time_constant_s,
            ..ActuatorLag::none()
        })
    }

    /// The time constant T, s (`None`: no lag).
    pub fn time_constant_s(&self) -> Option<f64> {
        self.time_constant_s
    }

    /// Advances the lag by `dt` (s) under the command τ (N m) and returns the mean applied
    /// torque over the step, τ + (τ_a − τ)(T/dt)(1 − e^{−dt/T}) (exact for the held τ). Without
    /// a lag: τ itself, bit for bit.
    #[inline]
    pub fn advance(&mut self, tau: Vec2<f64>, dt: f64) -> Vec2<f64> {
        let Some(t) = self.time_constant_s else {
            return tau;
        };
        // dt is constant over a run: e^{−dt/T} once, not per substep (the same bits).
        if dt.to_bits() != self.step_bits {
            self.decay = (-dt / t).exp();
            self.mean = t / dt * (1.0 - self.decay);
            self.step_bits = dt.to_bits();
        }
        let (decay, mean) = (self.decay, self.mean);
        let mut applied = [0.0; 2];
        for j in 0..2 {
            let d = self.tau_nm[j] - tau[j];
            applied[j] = tau[j] + d * mean;
            self.tau_nm[j] = tau[j] + d * decay;
        }
        applied
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The floats next to x (one ulp down and up).
    fn around(x: f64) -> [f64; 3] {
        [
            f64::from_bits(x.to_bits() - 1),
            x,
            f64::from_bits(x.to_bits() + 1),
        ]
    }

    #[test]
    fn saturating_tanh_is_libm_tanh_on_both_sides_of_the_threshold() {
        for eps in [1e-3, 1.0, 0.37, 3e-7] {
            for t in [
                TANH_SATURATION,
                19.0,
                19.5,
                21.0,
                22.0,
                25.0,
                1e3,
                f64::INFINITY,
            ] {
                for x in around(t * eps).into_iter().chain(around(-t * eps)) {
                    let want = (x / eps).tanh();
                    let got = saturating_tanh_of_ratio(x, eps);
                    assert_eq!(got.to_bits(), want.to_bits(), "{x} / {eps}");
                }
            }
            let got = saturating_tanh_of_ratio(-0.0, eps);
            assert_eq!(got.to_bits(), (-0.0_f64).to_bits());
            assert!(saturating_tanh_of_ratio(f64::NAN, eps).is_nan());
        }
        // The threshold is not vacuous: below ≈ 19 libm's tanh is not 1.
        assert!(18.0_f64.tanh() < 1.0);
    }

    #[test]
    fn the_saturation_speed_is_the_first_float_that_saturates() {
        for eps in [1e-3, 1.0, 0.37, 3e-7, 1e-2, 0.1, 7.3e-4] {
            let v = tanh_saturation_speed(eps);
            let down = f64::from_bits(v.to_bits() - 1);
            assert!(
                v / eps >= TANH_SATURATION && down / eps < TANH_SATURATION,
                "{eps}"
            );
        }
        assert!(tanh_saturation_speed(f64::MAX).is_infinite());
    }

    proptest::proptest! {
        #[test]
        fn torque_saturating_is_torque_bit_for_bit(
            ulps in -4_i64..4,
            base in proptest::sample::select(vec![0.0, 0.5, 2.0, 30.0]),
            at_threshold in proptest::bool::ANY,
            sign in proptest::sample::select(vec![1.0, -1.0]),
            eps in proptest::sample::select(vec![1e-3, 0.37, 1e-2]),
            fc in 0.0..2.0_f64,
            stribeck in proptest::bool::ANY,
        ) {
            let f = Friction {
                coulomb_nm: [fc, 0.5 * fc],
                static_nm: if stribeck { [1.5 * fc, fc] } else { [fc, 0.5 * fc] },
                sign: CoulombModel::Tanh { velocity_scale: eps },
                ..Friction::default()
            };
            // Around the threshold (≈ 20 ε) and elsewhere.
            let t = tanh_saturation_speed(eps);
            let v = if at_threshold { t } else { base * 20.0 * eps };
            let v = sign * f64::from_bits((v.to_bits() as i64 + ulps).max(0) as u64);
            let qd = [v, -0.7 * v];
            let (got, want) = (f.torque_saturating(qd, t, !f.has_stribeck()), f.torque(qd));
            for j in 0..2 {
                proptest::prop_assert_eq!(got[j].to_bits(), want[j].to_bits(), "{} {}", v, j);
            }
            let sign_model = Friction { sign: CoulombModel::Sign, ..f };
            let got = sign_model.torque_saturating(
                qd,
                sign_model.saturation_speed(),
                !sign_model.has_stribeck(),
            );
            let want = sign_model.torque(qd);
            proptest::prop_assert_eq!(got[0].to_bits(), want[0].to_bits());
        }

        #[test]
        fn saturating_tanh_of_ratio_is_libm_tanh_bit_for_bit(
            qd in -50.0..50.0_f64,
            eps in 1e-6..1.0_f64,
        ) {
            let want = (qd / eps).tanh();
            proptest::prop_assert_eq!(saturating_tanh_of_ratio(qd, eps).to_bits(), want.to_bits());
        }
    }

    #[test]
    fn gaussian_is_libm_exp_on_both_sides_of_the_underflow() {
        for x2 in [GAUSSIAN_UNDERFLOW, 745.13, 745.14, 746.0, 1e4] {
            let x = x2.sqrt();
            for y in around(x).into_iter().chain(around(-x)) {
                assert_eq!(gaussian(y).to_bits(), (-y * y).exp().to_bits(), "{y}");
            }
        }
        assert_eq!(gaussian(f64::INFINITY).to_bits(), 0.0_f64.to_bits());
        assert!(gaussian(f64::NAN).is_nan());
        // The threshold is not vacuous: just below it e^{−x²} is a subnormal, not 0.
        assert!((-745.13_f64).exp() > 0.0);
    }

    #[test]
    fn actuator_lag_caches_its_factors_per_substep_bit_for_bit() {
        let t = 0.002;
        let mut lag = ActuatorLag::new(Some(t)).unwrap();
        let (mut tau_a, cmd) = ([0.0_f64; 2], [1.5, -0.7]);
        for dt in [1e-4, 1e-4, 2e-4, 1e-4] {
            // The uncached formula.
            let decay = (-dt / t).exp();
            let mean = t / dt * (1.0 - decay);
            let want: Vec<f64> = (0..2)
                .map(|j| cmd[j] + (tau_a[j] - cmd[j]) * mean)
                .collect();
            tau_a = [0, 1].map(|j| cmd[j] + (tau_a[j] - cmd[j]) * decay);
            let got = lag.advance(cmd, dt);
            assert_eq!(
                got.map(f64::to_bits).to_vec(),
                want.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
            );
        }
        assert!(lag.advance(cmd, f64::NAN).iter().all(|v| v.is_nan()));
    }
}
