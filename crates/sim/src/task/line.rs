//! A straight line in task space with a rest-to-rest quintic time law.

use super::{check_finite, check_positive, invalid, TaskPoint, TaskTrajectory};
use crate::error::Result;
use crate::trajectory::TrajectoryKind;

/// p_d(t) = a + s(t/T) (b − a) with s(τ) = 10τ³ − 15τ⁴ + 6τ⁵ (zero velocity and acceleration
/// at both ends), then a rest at b until `duration`; before t = 0 it rests at a.
///
/// | Name | Unit | Meaning |
/// |---|---|---|
/// | `start`, `end` | task units | a, b |
/// | `move_time` | s | T > 0 |
/// | `duration` | s | length of the run, ≥ T |
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TaskLine<const M: usize> {
    start: [f64; M],
    end: [f64; M],
    move_time: f64,
    duration: f64,
}

impl<const M: usize> TaskLine<M> {
    /// A validated line.
    ///
    /// # Errors
    /// [`crate::SimError::InvalidSetting`] for non-finite points, T ≤ 0 or a duration < T.
    pub fn new(start: [f64; M], end: [f64; M], move_time: f64, duration: f64) -> Result<Self> {
        check_finite("trajectory.start", &start)?;
        check_finite("trajectory.end", &end)?;
        check_positive("trajectory.move_time_s", move_time)?;
        if !(duration.is_finite() && duration >= move_time) {
            return Err(invalid(
                "trajectory.duration_s",
                duration,
                "a finite duration ≥ trajectory.move_time_s",
            ));
        }
        Ok(TaskLine {
            start,
            end,
            move_time,
            duration,
        })
    }

    /// s(τ), ṡ (1/s), s̈ (1/s²) of the quintic law at time t.
    fn timing(&self, t: f64) -> (f64, f64, f64) {
        let tm = self.move_time;
        if t <= 0.0 {
            return (0.0, 0.0, 0.0);
        }
        if t >= tm {
            return (1.0, 0.0, 0.0);
        }
        let tau = t / tm;
        let t2 = tau * tau;
        (
            t2 * tau * (10.0 - 15.0 * tau + 6.0 * t2),
            30.0 * t2 * (1.0 - 2.0 * tau + t2) / tm,
            60.0 * tau * (1.0 - 3.0 * tau + 2.0 * t2) / (tm * tm),
        )
    }
}

impl<const M: usize> TaskTrajectory<M> for TaskLine<M> {
    fn point(&self, t: f64) -> TaskPoint<M> {
        let (s, sd, sdd) = self.timing(t);
        let mut out = TaskPoint {
            p: self.start,
            v: [0.0; M],
            a: [0.0; M],
        };
        for i in 0..M {
            let d = self.end[i] - self.start[i];
            out.p[i] += s * d;
            out.v[i] = sd * d;
            out.a[i] = sdd * d;
        }
        out
    }
    fn duration(&self) -> f64 {
        self.duration
    }
    fn kind(&self) -> TrajectoryKind {
        TrajectoryKind::Line
    }
}
