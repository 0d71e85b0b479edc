//! The desired task trajectory of an n-joint experiment, validated for its task dimension
//! and built for a compile-time M.

use fuzzymap_sim::{TaskCircle, TaskLine, TaskTrajectory, TaskWaypoints};

use crate::error::{ExperimentError, Result};
use crate::load::setting_error;

/// A task trajectory's settings, lengths already checked against the task dimension.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum TaskPath {
    /// [`TaskCircle`]: centre, two directions spanning its plane, radius m, period s, phase
    /// rad, duration s.
    Circle {
        /// Centre c.
        center: Vec<f64>,
        /// Two directions spanning the plane.
        plane: [Vec<f64>; 2],
        /// Radius, m.
        radius_m: f64,
        /// Period, s.
        period_s: f64,
        /// Phase, rad.
        phase_rad: f64,
        /// Duration, s.
        duration_s: f64,
    },
    /// [`TaskLine`]: start, end, move time s, duration s.
    Line {
        /// Start point.
        start: Vec<f64>,
        /// End point.
        end: Vec<f64>,
        /// Move time T, s.
        move_time_s: f64,
        /// Duration, s.
        duration_s: f64,
    },
    /// [`TaskWaypoints`]: (t s, point) rows.
    Waypoints {
        /// The points.
        points: Vec<(f64, Vec<f64>)>,
    },
}

fn array<const M: usize>(key: &str, v: &[f64]) -> Result<[f64; M]> {
    <[f64; M]>::try_from(v).map_err(|_| {
        ExperimentError::invalid(
            key,
            format!("{} numbers", v.len()),
            format!("{M} numbers (one per task coordinate)"),
        )
    })
}

impl TaskPath {
    /// Checks that every point has `m` coordinates (key paths as in the file).
    ///
    /// # Errors
    /// [`ExperimentError::Invalid`] naming the key and the length.
    pub(crate) fn check_dim(&self, m: usize, coordinates: &str) -> Result<()> {
        let check = |key: String, v: &[f64]| {
            if v.len() == m {
                Ok(())
            } else {
                Err(ExperimentError::invalid(
                    key,
                    format!("{} numbers", v.len()),
                    format!("{m} numbers, one per task coordinate ({coordinates})"),
                ))
            }
        };
        match self {
            TaskPath::Circle { center, plane, .. } => {
                check("trajectory.center".into(), center)?;
                check("trajectory.plane[0]".into(), &plane[0])?;
                check("trajectory.plane[1]".into(), &plane[1])
            }
            TaskPath::Line { start, end, .. } => {
                check("trajectory.start".into(), start)?;
                check("trajectory.end".into(), end)
            }
            TaskPath::Waypoints { points } => points
                .iter()
                .enumerate()
                .try_for_each(|(i, (_, p))| check(format!("trajectory.points[{i}] (after t)"), p)),
        }
    }

    /// The run length this trajectory asks for, s.
    pub fn duration_s(&self) -> f64 {
        match self {
            TaskPath::Circle { duration_s, .. } | TaskPath::Line { duration_s, .. } => *duration_s,
            TaskPath::Waypoints { points } => points.last().map_or(0.0, |p| p.0),
        }
    }

    /// The trajectory for M task coordinates.
    ///
    /// # Errors
    /// A length other than M, and the shapes' own validation (radius, times, …).
    pub fn build<const M: usize>(&self) -> Result<Box<dyn TaskTrajectory<M> + Send + Sync>> {
        Ok(match self {
            TaskPath::Circle {
                center,
                plane,
                radius_m,
                period_s,
                phase_rad,
                duration_s,
            } => Box::new(
                TaskCircle::new(
                    array("trajectory.center", center)?,
                    [
                        array("trajectory.plane[0]", &plane[0])?,
                        array("trajectory.plane[1]", &plane[1])?,
                    ],
                    *radius_m,
                    *period_s,
                    *phase_rad,
                    *duration_s,
                )
                .map_err(setting_error)?,
            ),
            TaskPath::Line {
                start,
                end,
                move_time_s,
                duration_s,
            } => Box::new(
                TaskLine::new(
                    array("trajectory.start", start)?,
                    array("trajectory.end", end)?,
                    *move_time_s,
                    *duration_s,
                )
                .map_err(setting_error)?,
            ),
            TaskPath::Waypoints { points } => {
                let pts = points
                    .iter()
                    .map(|(t, p)| Ok((*t, array("trajectory.points", p)?)))
                    .collect::<Result<Vec<_>>>()?;
                Box::new(TaskWaypoints::new(&pts)?)
            }
        })
    }

    /// The trajectory in one line, from its settings.
    pub fn description(&self) -> String {
        let v = |x: &[f64]| {
            let parts: Vec<String> = x
                .iter()
                .map(|v| fuzzymap_real::Num(*v).to_string())
                .collect();
            format!("[{}]", parts.join(", "))
        };
        let n = |x: f64| fuzzymap_real::Num(x).to_string();
        match self {
            TaskPath::Circle {
                center,
                radius_m,
                period_s,
                ..
            } => format!(
                "circle about {}, radius {} m, period {} s",
                v(center),
                n(*radius_m),
                n(*period_s)
            ),
            TaskPath::Line {
                start,
                end,
                move_time_s,
                ..
            } => format!(
                "line from {} to {} in {} s (quintic, rest to rest)",
                v(start),
                v(end),
                n(*move_time_s)
            ),
            TaskPath::Waypoints { points } => {
                format!("{} waypoints, clamped cubic spline", points.len())
            }
        }
    }
}
