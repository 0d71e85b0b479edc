//! Task-space trajectories of M coordinates (issue 14): p_d(t), ṗ_d(t), p̈_d(t) in `[f64; M]`
//! for any serial arm — a circle in a plane, a straight line with a rest-to-rest quintic time
//! law, waypoints joined by a clamped cubic spline per coordinate. Units are those of the task
//! coordinates: m for positions, rad for an angle such as the planar φ.

mod circle;
mod line;
mod spline;

pub use circle::TaskCircle;
pub use line::TaskLine;
pub use spline::TaskWaypoints;

use crate::error::{Result, SimError};
use crate::trajectory::TrajectoryKind;

/// The desired task-space point at one instant: p_d, ṗ_d, p̈_d (units of the task coordinates
/// per s⁰, s⁻¹, s⁻²).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TaskPoint<const M: usize> {
    /// p_d.
    pub p: [f64; M],
    /// ṗ_d.
    pub v: [f64; M],
    /// p̈_d.
    pub a: [f64; M],
}

/// A desired trajectory of M task coordinates.
///
/// One required method besides [`duration`](TaskTrajectory::duration):
/// [`point`](TaskTrajectory::point); the rest have defaults.
pub trait TaskTrajectory<const M: usize> {
    /// p_d, ṗ_d, p̈_d at time `t`, s.
    fn point(&self, t: f64) -> TaskPoint<M>;
    /// The trajectory's natural duration, s.
    fn duration(&self) -> f64;
    /// Which family of trajectory this is (for reports). Default: [`TrajectoryKind::Custom`].
    fn kind(&self) -> TrajectoryKind {
        TrajectoryKind::Custom
    }
    /// Times (s) where p_d, ṗ_d or p̈_d jump (none for the three shapes here).
    fn jump_times(&self) -> Vec<f64> {
        Vec::new()
    }
}

impl<const M: usize, T: TaskTrajectory<M> + ?Sized> TaskTrajectory<M> for &T {
    fn point(&self, t: f64) -> TaskPoint<M> {
        (**self).point(t)
    }
    fn duration(&self) -> f64 {
        (**self).duration()
    }
    fn kind(&self) -> TrajectoryKind {
        (**self).kind()
    }
    fn jump_times(&self) -> Vec<f64> {
        (**self).jump_times()
    }
}

impl<const M: usize, T: TaskTrajectory<M> + ?Sized> TaskTrajectory<M> for Box<T> {
    fn point(&self, t: f64) -> TaskPoint<M> {
        (**self).point(t)
    }
    fn duration(&self) -> f64 {
        (**self).duration()
    }
    fn kind(&self) -> TrajectoryKind {
        (**self).kind()
    }
    fn jump_times(&self) -> Vec<f64> {
        (**self).jump_times()
    }
}

pub(crate) fn invalid(key: &'static str, v: f64, expected: &'static str) -> SimError {
    SimError::InvalidSetting {
        key,
        value: fuzzymap_real::Num(v).to_string(),
        expected,
    }
}

pub(crate) fn check_finite<const M: usize>(key: &'static str, v: &[f64; M]) -> Result<()> {
    match v.iter().find(|x| !x.is_finite()) {
        Some(&x) => Err(invalid(key, x, "finite numbers")),
        None => Ok(()),
    }
}

pub(crate) fn check_positive(key: &'static str, v: f64) -> Result<()> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(invalid(key, v, "a finite number > 0"))
    }
}

pub(crate) fn dot<const M: usize>(a: &[f64; M], b: &[f64; M]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// A SCARA [`crate::Trajectory`] (2 coordinates) seen as a [`TaskTrajectory`] of M = 2, so
/// that the paper's trajectories run through the n-joint loop too.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanarTask<T>(pub T);

impl<T: crate::Trajectory> TaskTrajectory<2> for PlanarTask<T> {
    fn point(&self, t: f64) -> TaskPoint<2> {
        let r = self.0.reference(t);
        TaskPoint {
            p: r.p,
            v: r.v,
            a: r.a,
        }
    }
    fn duration(&self) -> f64 {
        self.0.duration()
    }
    fn kind(&self) -> TrajectoryKind {
        self.0.kind()
    }
    fn jump_times(&self) -> Vec<f64> {
        self.0.jump_times()
    }
}
