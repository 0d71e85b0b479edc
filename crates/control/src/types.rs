//! The controller interface: measured state, task-space reference, gains, the trait.

use fuzzymap_real::Real;

use crate::error::{ControlError, Result};

/// The measured joint state at a sample instant, for `N` joints (default 2: the SCARA).
///
/// | Field | Unit | Meaning |
/// |---|---|---|
/// | `q` | rad (m for a prismatic joint) | joint positions (q1, …, qN) |
/// | `qd` | rad/s (m/s) | joint velocities (q̇1, …, q̇N) |
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointState<R, const N: usize = 2> {
    /// Joint angles q, rad.
    pub q: [R; N],
    /// Joint velocities q̇, rad/s.
    pub qd: [R; N],
}

impl<R: Real, const N: usize> Default for JointState<R, N> {
    /// At rest at q = 0.
    fn default() -> Self {
        JointState {
            q: [R::ZERO; N],
            qd: [R::ZERO; N],
        }
    }
}

/// The desired operational-space trajectory at a sample instant (paper Eq. 19 gives one), for
/// an `M`-dimensional task (default 2: the SCARA's (x, y)).
///
/// | Field | Unit | Meaning |
/// |---|---|---|
/// | `p` | m (rad for an angle) | desired task coordinates p_d |
/// | `v` | m/s (rad/s) | desired velocity ṗ_d |
/// | `a` | m/s² (rad/s²) | desired acceleration p̈_d |
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TaskReference<R, const M: usize = 2> {
    /// p_d, m.
    pub p: [R; M],
    /// ṗ_d, m/s.
    pub v: [R; M],
    /// p̈_d, m/s².
    pub a: [R; M],
}

impl<R: Real, const M: usize> Default for TaskReference<R, M> {
    /// At rest at p = 0.
    fn default() -> Self {
        TaskReference {
            p: [R::ZERO; M],
            v: [R::ZERO; M],
            a: [R::ZERO; M],
        }
    }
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

/// A joint-torque controller sampled at discrete instants, for `N` joints and an
/// `M`-dimensional task (defaults 2 and 2: the SCARA, so `Controller<R>` is the paper's).
///
/// Implementations allocate nothing and hold any state they need themselves (`&mut self`).
pub trait Controller<R: Real, const N: usize = 2, const M: usize = 2> {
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
        state: &JointState<R, N>,
        reference: &TaskReference<R, M>,
    ) -> Result<[R; N]>;
}

impl<R: Real, const N: usize, const M: usize, C: Controller<R, N, M> + ?Sized> Controller<R, N, M>
    for &mut C
{
    #[inline]
    fn torque(
        &mut self,
        t: R,
        state: &JointState<R, N>,
        reference: &TaskReference<R, M>,
    ) -> Result<[R; N]> {
        (**self).torque(t, state, reference)
    }
}

#[inline]
fn finite<R: Real, const N: usize>(v: &[R; N]) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// Rejects a non-finite time, measurement or reference.
#[inline]
pub(crate) fn check_inputs<R: Real, const N: usize, const M: usize>(
    t: R,
    state: &JointState<R, N>,
    reference: &TaskReference<R, M>,
) -> Result<()> {
    if !t.is_finite() {
        return Err(ControlError::NonFinite { what: "time" });
    }
    if !(finite(&state.q) && finite(&state.qd)) {
        return Err(ControlError::NonFinite {
            what: "joint state",
        });
    }
    if !(finite(&reference.p) && finite(&reference.v) && finite(&reference.a)) {
        return Err(ControlError::NonFinite { what: "reference" });
    }
    Ok(())
}

/// Passes a finite torque through; a non-finite one (overflow in a map, …) is an error.
#[inline]
pub(crate) fn check_torque<R: Real, const N: usize>(tau: [R; N]) -> Result<[R; N]> {
    if finite(&tau) {
        Ok(tau)
    } else {
        Err(ControlError::NonFinite { what: "torque" })
    }
}

/// The tracking errors p̃ = p_d − p, m, and p̃̇ = ṗ_d − ṗ, m/s.
#[derive(Debug, Clone, Copy)]
pub(crate) struct TrackingError<R, const M: usize = 2> {
    /// p̃, m.
    pub(crate) p: [R; M],
    /// p̃̇, m/s.
    pub(crate) v: [R; M],
}

impl<R: Real, const M: usize> TrackingError<R, M> {
    #[inline]
    pub(crate) fn new(reference: &TaskReference<R, M>, p: [R; M], pd: [R; M]) -> Self {
        TrackingError {
            p: core::array::from_fn(|i| reference.p[i] - p[i]),
            v: core::array::from_fn(|i| reference.v[i] - pd[i]),
        }
    }

    /// σ = p̃̇ + kp p̃, m/s (the filtered tracking error of Eq. 9).
    #[inline]
    pub(crate) fn sigma(&self, kp: R) -> [R; M] {
        core::array::from_fn(|i| self.v[i] + kp * self.p[i])
    }

    /// p̈_r = p̈_d + kp p̃̇, m/s² (the derivative of ṗ_r = ṗ_d + kp p̃).
    #[inline]
    pub(crate) fn accel_ref(&self, reference: &TaskReference<R, M>, kp: R) -> [R; M] {
        core::array::from_fn(|i| reference.a[i] + kp * self.v[i])
    }
}
