//! A circle in a plane of the task space, at constant speed.

use core::f64::consts::PI;

use super::{check_finite, check_positive, dot, invalid, TaskPoint, TaskTrajectory};
use crate::error::Result;
use crate::trajectory::TrajectoryKind;

/// p_d(t) = c + ρ (cos θ u + sin θ w), θ = ω t + φ0, ω = 2π / T: a circle of radius ρ about c
/// in the plane spanned by u and w (u normalised, w made orthonormal to it by Gram–Schmidt), at
/// constant speed ρω. Coordinates off the plane stay at c's values (for a planar (x, y, φ) task
/// with u = (1, 0, 0), w = (0, 1, 0): φ_d = c₃).
///
/// | Name | Unit | Meaning |
/// |---|---|---|
/// | `center` | task units | centre c |
/// | `u`, `w` | – | two directions spanning the plane (not parallel) |
/// | `radius` | m | ρ > 0 |
/// | `period` | s | T > 0 |
/// | `phase` | rad | φ0 |
/// | `duration` | s | length of the run, > 0 |
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TaskCircle<const M: usize> {
    center: [f64; M],
    u: [f64; M],
    w: [f64; M],
    radius: f64,
    omega: f64,
    phase: f64,
    duration: f64,
}

impl<const M: usize> TaskCircle<M> {
    /// A validated circle.
    ///
    /// # Errors
    /// [`crate::SimError::InvalidSetting`] for non-finite values, u = 0, w parallel to u, or a
    /// radius, period or duration that is not > 0.
    pub fn new(
        center: [f64; M],
        plane: [[f64; M]; 2],
        radius: f64,
        period: f64,
        phase: f64,
        duration: f64,
    ) -> Result<Self> {
        check_finite("trajectory.center", &center)?;
        check_finite("trajectory.plane", &plane[0])?;
        check_finite("trajectory.plane", &plane[1])?;
        check_positive("trajectory.radius_m", radius)?;
        check_positive("trajectory.period_s", period)?;
        check_positive("trajectory.duration_s", duration)?;
        if !phase.is_finite() {
            return Err(invalid("trajectory.phase_rad", phase, "a finite number"));
        }
        let nu = dot(&plane[0], &plane[0]).sqrt();
        if nu <= 0.0 {
            return Err(invalid(
                "trajectory.plane",
                nu,
                "a first direction of length > 0",
            ));
        }
        let u = plane[0].map(|x| x / nu);
        let along = dot(&plane[1], &u);
        let mut w = plane[1];
        for (wi, ui) in w.iter_mut().zip(&u) {
            *wi -= along * ui;
        }
        let nw = dot(&w, &w).sqrt();
        let n1 = dot(&plane[1], &plane[1]).sqrt();
        if nw.is_nan() || nw <= 1e-9 * n1.max(f64::MIN_POSITIVE) {
            return Err(invalid(
                "trajectory.plane",
                nw,
                "a second direction not parallel to the first",
            ));
        }
        Ok(TaskCircle {
            center,
            u,
            w: w.map(|x| x / nw),
            radius,
            omega: 2.0 * PI / period,
            phase,
            duration,
        })
    }
}

impl<const M: usize> TaskTrajectory<M> for TaskCircle<M> {
    fn point(&self, t: f64) -> TaskPoint<M> {
        let (s, c) = (self.omega * t + self.phase).sin_cos();
        let (r, om) = (self.radius, self.omega);
        let mut out = TaskPoint {
            p: self.center,
            v: [0.0; M],
            a: [0.0; M],
        };
        for i in 0..M {
            let (u, w) = (self.u[i], self.w[i]);
            out.p[i] += r * (c * u + s * w);
            out.v[i] = r * om * (-s * u + c * w);
            out.a[i] = -r * om * om * (c * u + s * w);
        }
        out
    }
    fn duration(&self) -> f64 {
        self.duration
    }
    fn kind(&self) -> TrajectoryKind {
        TrajectoryKind::Circle
    }
}
