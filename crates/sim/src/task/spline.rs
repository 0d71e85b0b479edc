//! Waypoints in task space joined by a clamped cubic spline per coordinate.

use super::{TaskPoint, TaskTrajectory};
use crate::error::{Result, SimError};
use crate::trajectory::TrajectoryKind;
use crate::waypoints::clamped_second_derivatives;

/// Waypoints (t_i, p_i) joined by a clamped cubic spline (zero velocity at the first and last
/// waypoint) per coordinate, as [`crate::Waypoints`] does for (x, y): p_d, ṗ_d, p̈_d continuous
/// on [t_0, t_n]; before t_0 and after t_n the reference rests at the end points.
#[derive(Debug, Clone, PartialEq)]
pub struct TaskWaypoints<const M: usize> {
    t: Vec<f64>,
    /// Knot values p_i.
    p: Vec<[f64; M]>,
    /// Second derivatives at the knots, per coordinate.
    m: Vec<[f64; M]>,
}

fn bad(message: String) -> SimError {
    SimError::Waypoints {
        line: None,
        message,
    }
}

impl<const M: usize> TaskWaypoints<M> {
    /// A spline through `points` = [(t, p)], t in s (strictly increasing, t_0 ≥ 0).
    ///
    /// # Errors
    /// [`SimError::Waypoints`] for fewer than 2 points, non-finite values, a negative t_0 or
    /// times that do not increase (naming the point, 1-based).
    pub fn new(points: &[(f64, [f64; M])]) -> Result<Self> {
        if points.len() < 2 {
            return Err(bad(format!("need at least 2 points, got {}", points.len())));
        }
        for (i, (t, p)) in points.iter().enumerate() {
            if !(t.is_finite() && p.iter().all(|v| v.is_finite())) {
                return Err(bad(format!("point {}: non-finite value", i + 1)));
            }
            if i == 0 && *t < 0.0 {
                return Err(bad(format!("point 1: t = {t} s, expected ≥ 0")));
            }
            if i > 0 && *t <= points[i - 1].0 {
                return Err(bad(format!("point {}: t = {t} s does not increase", i + 1)));
            }
        }
        let t: Vec<f64> = points.iter().map(|p| p.0).collect();
        let p: Vec<[f64; M]> = points.iter().map(|p| p.1).collect();
        let mut m = vec![[0.0; M]; t.len()];
        for axis in 0..M {
            let ys: Vec<f64> = p.iter().map(|v| v[axis]).collect();
            for (slot, v) in m.iter_mut().zip(clamped_second_derivatives(&t, &ys)) {
                slot[axis] = v;
            }
        }
        Ok(TaskWaypoints { t, p, m })
    }
}

impl<const M: usize> TaskTrajectory<M> for TaskWaypoints<M> {
    fn point(&self, t: f64) -> TaskPoint<M> {
        let n = self.t.len() - 1;
        let rest = |p: [f64; M]| TaskPoint {
            p,
            v: [0.0; M],
            a: [0.0; M],
        };
        if t <= self.t[0] {
            return rest(self.p[0]);
        }
        if t >= self.t[n] {
            return rest(self.p[n]);
        }
        let i = self
            .t
            .partition_point(|&tk| tk <= t)
            .saturating_sub(1)
            .min(n - 1);
        let h = self.t[i + 1] - self.t[i];
        let (a, b) = (self.t[i + 1] - t, t - self.t[i]);
        let mut out = rest([0.0; M]);
        for k in 0..M {
            let (y0, y1) = (self.p[i][k], self.p[i + 1][k]);
            let (m0, m1) = (self.m[i][k], self.m[i + 1][k]);
            let c0 = y0 / h - m0 * h / 6.0;
            let c1 = y1 / h - m1 * h / 6.0;
            out.p[k] = m0 * a * a * a / (6.0 * h) + m1 * b * b * b / (6.0 * h) + c0 * a + c1 * b;
            out.v[k] = -m0 * a * a / (2.0 * h) + m1 * b * b / (2.0 * h) - c0 + c1;
            out.a[k] = (m0 * a + m1 * b) / h;
        }
        out
    }
    fn duration(&self) -> f64 {
        self.t[self.t.len() - 1]
    }
    fn kind(&self) -> TrajectoryKind {
        TrajectoryKind::Waypoints
    }
}
