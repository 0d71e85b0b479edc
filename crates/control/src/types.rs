//! The controller interface: measured state, task-space reference, gains, the trait.

use fuzzymap_arm::Vec2;
use fuzzymap_real::Real;

use crate::error::{ControlError, Result};

/// The measured joint state at a sample instant.
///
/// | Field | Unit | Meaning |
/// |---|---|---|
/// | `q` | rad | joint angles (q1, q2) |
/// | `qd` | rad/s | joint velocities (q̇1, q̇2) |
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct JointState<R> {
    /// Joint angles q, rad.
    pub q: Vec2<R>,
    /// Joint velocities q̇, rad/s.
    pub qd: Vec2<R>,
}

/// The desired operational-space trajectory at a sample instant (paper Eq. 19 gives one).
///
/// | Field | Unit | Meaning |
/// |---|---|---|
/// | `p` | m | desired end-effector position p_d |
/// | `v` | m/s | desired velocity ṗ_d |
/// | `a` | m/s² | desired acceleration p̈_d |
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TaskReference<R> {
    /// p_d, m.
    pub p: Vec2<R>,
    /// ṗ_d, m/s.
    pub v: Vec2<R>,
    /// p̈_d, m/s².
    pub a: Vec2<R>,
}

/// The two gains of every controller here (paper Table 2).
///
/// | Name | PD default | PD+MBT / PD+FMT / full default | Unit | Meaning |
/// |---|---|---|---|---|
/// | `kp` | 20000 | 100 | PD: N/m; others: 1/s | PD: stiffness; others: σ = p̃̇ + kp p̃ |
/// | `kd` | 200 | 200 | N s/m | damping; PD+MBT: τ = Jᵀ kd σ + … |
///
/// Table 2 chose them so that all laws have the same equivalent PD action: kd·kp = 20000 N/m
/// and kd = 200 N s/m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gains<R> {
    /// kp (see the table).
    pub kp: R,
    /// kd, N s/m.
    pub kd: R,
}

impl<R: Real> Gains<R> {
    /// PD gains of Table 2: kp = 20000 N/m, kd = 200 N s/m.
    pub fn pd_table2() -> Self {
        Gains {
            kp: R::from_f64(20000.0),
            kd: R::from_f64(200.0),
        }
    }

    /// PD+MBT (and PD+FMT, full) gains of Table 2: kp = 100 1/s, kd = 200 N s/m.
    pub fn mbt_table2() -> Self {
        Gains {
            kp: R::from_f64(100.0),
            kd: R::from_f64(200.0),
        }
    }

    /// Checks that both gains are finite and > 0.
    ///
    /// # Errors
    /// [`ControlError::InvalidGain`] naming the gain.
    pub fn validate(&self) -> Result<()> {
        for (name, v) in [("kp", self.kp), ("kd", self.kd)] {
            if !v.is_finite() || v <= R::ZERO {
                return Err(ControlError::InvalidGain {
                    name,
                    value: v.to_f64(),
                });
            }
        }
        Ok(())
    }
}

/// A joint-torque controller sampled at discrete instants.
///
/// Implementations allocate nothing and hold any state they need themselves (`&mut self`).
pub trait Controller<R: Real> {
    /// Joint torques τ, N m, for this sample.
    ///
    /// `t` is the sample time, s; `state` the measured joint state; `reference` the desired
    /// operational-space trajectory at `t`.
    ///
    /// # Errors
    /// [`ControlError::NonFinite`] for a non-finite time, measurement or reference (and, as a
    /// last guard, a non-finite torque); a singular J where the law needs J⁻¹
    /// ([`ControlError::Arm`] carrying det J); a fuzzy map that fails or does not fire.
    fn torque(
        &mut self,
        t: R,
        state: &JointState<R>,
        reference: &TaskReference<R>,
    ) -> Result<Vec2<R>>;
}

impl<R: Real, C: Controller<R> + ?Sized> Controller<R> for &mut C {
    #[inline]
    fn torque(
        &mut self,
        t: R,
        state: &JointState<R>,
        reference: &TaskReference<R>,
    ) -> Result<Vec2<R>> {
        (**self).torque(t, state, reference)
    }
}

#[inline]
fn finite2<R: Real>(v: &Vec2<R>) -> bool {
    v[0].is_finite() && v[1].is_finite()
}

/// Rejects a non-finite time, measurement or reference.
#[inline]
pub(crate) fn check_inputs<R: Real>(
    t: R,
    state: &JointState<R>,
    reference: &TaskReference<R>,
) -> Result<()> {
    if !t.is_finite() {
        return Err(ControlError::NonFinite { what: "time" });
    }
    if !(finite2(&state.q) && finite2(&state.qd)) {
        return Err(ControlError::NonFinite {
            what: "joint state",
        });
    }
    if !(finite2(&reference.p) && finite2(&reference.v) && finite2(&reference.a)) {
        return Err(ControlError::NonFinite { what: "reference" });
    }
    Ok(())
}

/// Passes a finite torque through; a non-finite one (overflow in a map, …) is an error.
#[inline]
pub(crate) fn check_torque<R: Real>(tau: Vec2<R>) -> Result<Vec2<R>> {
    if finite2(&tau) {
        Ok(tau)
    } else {
        Err(ControlError::NonFinite { what: "torque" })
    }
}

/// The tracking errors p̃ = p_d − p, m, and p̃̇ = ṗ_d − ṗ, m/s.
#[derive(Debug, Clone, Copy)]
pub(crate) struct TrackingError<R> {
    /// p̃, m.
    pub(crate) p: Vec2<R>,
    /// p̃̇, m/s.
    pub(crate) v: Vec2<R>,
}

impl<R: Real> TrackingError<R> {
    #[inline]
    pub(crate) fn new(reference: &TaskReference<R>, p: Vec2<R>, pd: Vec2<R>) -> Self {
        TrackingError {
            p: [reference.p[0] - p[0], reference.p[1] - p[1]],
            v: [reference.v[0] - pd[0], reference.v[1] - pd[1]],
        }
    }

    /// σ = p̃̇ + kp p̃, m/s (the filtered tracking error of Eq. 9).
    #[inline]
    pub(crate) fn sigma(&self, kp: R) -> Vec2<R> {
        [self.v[0] + kp * self.p[0], self.v[1] + kp * self.p[1]]
    }

    /// p̈_r = p̈_d + kp p̃̇, m/s² (the derivative of ṗ_r = ṗ_d + kp p̃).
    #[inline]
    pub(crate) fn accel_ref(&self, reference: &TaskReference<R>, kp: R) -> Vec2<R> {
        [
            reference.a[0] + kp * self.v[0],
            reference.a[1] + kp * self.v[1],
        ]
    }
}
