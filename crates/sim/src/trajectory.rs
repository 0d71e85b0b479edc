//! Desired trajectories p_d(t) with analytic ṗ_d(t), p̈_d(t): Eq. 19, a circle, a straight
//! line with a quintic time law, and waypoints joined by a clamped cubic spline.

use core::f64::consts::PI;

use fuzzymap_arm::{ArmParams, Vec2};
use fuzzymap_control::TaskReference;

use crate::error::{Result, SimError};

/// A desired end-effector trajectory in the plane.
///
/// One required method, [`reference`](Trajectory::reference); the rest have defaults.
pub trait Trajectory {
    /// p_d (m), ṗ_d (m/s), p̈_d (m/s²) at time `t`, s.
    fn reference(&self, t: f64) -> TaskReference<f64>;
    /// The trajectory's natural duration, s (the simulation runs over [0, duration]).
    fn duration(&self) -> f64;
    /// Times (s) in (0, duration) where p_d, ṗ_d or p̈_d jump; the metrics also leave out a
    /// window after each. Default: none.
    fn jump_times(&self) -> Vec<f64> {
        Vec::new()
    }
    /// Which family of trajectory this is (for reports). Default: [`TrajectoryKind::Custom`].
    fn kind(&self) -> TrajectoryKind {
        TrajectoryKind::Custom
    }
}

/// The family of a desired trajectory: what a report may say about it (Eq. 19's facts hold for
/// [`TrajectoryKind::Eq19`] only).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash, serde::Serialize)]
#[non_exhaustive]
pub enum TrajectoryKind {
    /// Eq. 19 of the paper, as printed ([`Eq19`]).
    #[default]
    Eq19,
    /// A circle at constant speed ([`Circle`]).
    Circle,
    /// A straight line with a quintic time law ([`Line`]).
    Line,
    /// A clamped cubic spline through waypoints ([`crate::Waypoints`]).
    Waypoints,
    /// Any other implementation of [`Trajectory`].
    Custom,
}

impl TrajectoryKind {
    /// Is this the paper's trajectory (Eq. 19)?
    pub fn is_papers(self) -> bool {
        self == TrajectoryKind::Eq19
    }
}

impl<T: Trajectory + ?Sized> Trajectory for &T {
    fn reference(&self, t: f64) -> TaskReference<f64> {
        (**self).reference(t)
    }
    fn duration(&self) -> f64 {
        (**self).duration()
    }
    fn jump_times(&self) -> Vec<f64> {
        (**self).jump_times()
    }
    fn kind(&self) -> TrajectoryKind {
        (**self).kind()
    }
}

impl<T: Trajectory + ?Sized> Trajectory for Box<T> {
    fn reference(&self, t: f64) -> TaskReference<f64> {
        (**self).reference(t)
    }
    fn duration(&self) -> f64 {
        (**self).duration()
    }
    fn jump_times(&self) -> Vec<f64> {
        (**self).jump_times()
    }
    fn kind(&self) -> TrajectoryKind {
        (**self).kind()
    }
}

fn finite_positive(key: &'static str, v: f64) -> Result<()> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(SimError::InvalidSetting {
            key,
            value: fuzzymap_real::Num(v).to_string(),
            expected: "a finite number > 0",
        })
    }
}

fn finite(key: &'static str, v: f64) -> Result<()> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(SimError::InvalidSetting {
            key,
            value: fuzzymap_real::Num(v).to_string(),
            expected: "a finite number",
        })
    }
}

/// The paper's trajectory, Eq. 19, exactly as printed.
///
/// With ρ(τ) = 0.39 + 0.08 sin(πτ) m and φ(τ) = 0.039 π τ + π/18 rad:
/// f1(t) = ρ(t) (cos φ(t), sin φ(t)) for t ≤ 10 s, and f2(t) = ρ(τ) (sin φ(τ), cos φ(τ)) with
/// τ = t − 10 for 10 s < t ≤ 20 s (x and y swapped). ṗ_d and p̈_d are the analytic
/// derivatives of each branch. As printed, f2 does not start where f1 ends: at t = 10 s the
/// position jumps by 1.361 mm, the velocity by 0.0964 m/s, the acceleration by 0.123 m/s²
/// (spec/experiment.md), so [`jump_times`](Trajectory::jump_times) is `[10]`.
///
/// | Name | Default | Unit | Meaning |
/// |---|---|---|---|
/// | `duration` | 20 | s | end of the run (may be shorter, e.g. for tests) |
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Eq19 {
    duration: f64,
}

impl Eq19 {
    /// Switch time between f1 and f2, s.
    pub const SWITCH_S: f64 = 10.0;
    /// Mean radius, m.
    const R0: f64 = 0.39;
    /// Radial amplitude, m.
    const RA: f64 = 0.08;
    /// Radial angular frequency, rad/s.
    const W: f64 = PI;
    /// Angular rate of the polar angle, rad/s.
    const PHI_RATE: f64 = 0.039 * PI;
    /// Initial polar angle, rad.
    const PHI0: f64 = PI / 18.0;

    /// Eq. 19 over [0, 20] s.
    pub fn paper() -> Self {
        Eq19 { duration: 20.0 }
    }

    /// Eq. 19 over [0, duration] s.
    ///
    /// # Errors
    /// [`SimError::InvalidSetting`] unless 0 < duration ≤ 20 s (Eq. 19 is defined up to 20 s).
    pub fn with_duration(duration: f64) -> Result<Self> {
        if !(duration.is_finite() && duration > 0.0 && duration <= 20.0) {
            return Err(SimError::InvalidSetting {
                key: "trajectory.duration_s",
                value: fuzzymap_real::Num(duration).to_string(),
                expected: "0 < duration ≤ 20 s (Eq. 19 is defined on [0, 20] s)",
            });
        }
        Ok(Eq19 { duration })
    }

    /// ρ(τ) (cos φ, sin φ) and its derivatives (before the f2 swap).
    fn branch(tau: f64) -> TaskReference<f64> {
        let (sw, cw) = (Self::W * tau).sin_cos();
        let rho = Self::R0 + Self::RA * sw;
        let rho_d = Self::RA * Self::W * cw;
        let rho_dd = -Self::RA * Self::W * Self::W * sw;
        let phi = Self::PHI_RATE * tau + Self::PHI0;
        let w = Self::PHI_RATE;
        let (s, c) = phi.sin_cos();
        TaskReference {
            p: [rho * c, rho * s],
            v: [rho_d * c - rho * w * s, rho_d * s + rho * w * c],
            a: [
                rho_dd * c - 2.0 * rho_d * w * s - rho * w * w * c,
                rho_dd * s + 2.0 * rho_d * w * c - rho * w * w * s,
            ],
        }
    }
}

impl Default for Eq19 {
    fn default() -> Self {
        Self::paper()
    }
}

impl Trajectory for Eq19 {
    fn kind(&self) -> TrajectoryKind {
        TrajectoryKind::Eq19
    }
    fn reference(&self, t: f64) -> TaskReference<f64> {
        if t <= Self::SWITCH_S {
            Self::branch(t)
        } else {
            let r = Self::branch(t - Self::SWITCH_S);
            let swap = |v: Vec2<f64>| [v[1], v[0]];
            TaskReference {
                p: swap(r.p),
                v: swap(r.v),
                a: swap(r.a),
            }
        }
    }
    fn duration(&self) -> f64 {
        self.duration
    }
    fn jump_times(&self) -> Vec<f64> {
        if self.duration > Self::SWITCH_S {
            vec![Self::SWITCH_S]
        } else {
            Vec::new()
        }
    }
}

/// A circle at constant angular speed: p_d = c + ρ (cos(ωt + φ0), sin(ωt + φ0)), ω = 2π/T.
///
/// | Name | Unit | Meaning |
/// |---|---|---|
/// | `center` | m | centre c |
/// | `radius` | m | radius ρ > 0 |
/// | `period` | s | period T > 0 (negative: clockwise is not offered; use `phase`) |
/// | `phase` | rad | φ0 |
/// | `duration` | s | length of the run |
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Circle {
    center: Vec2<f64>,
    radius: f64,
    omega: f64,
    phase: f64,
    duration: f64,
}

impl Circle {
    /// A validated circle.
    ///
    /// # Errors
    /// [`SimError::InvalidSetting`] for a non-finite centre or phase, or a radius, period or
    /// duration that is not > 0.
    pub fn new(
        center: Vec2<f64>,
        radius: f64,
        period: f64,
        phase: f64,
        duration: f64,
    ) -> Result<Self> {
        finite("trajectory.center_m", center[0])?;
        finite("trajectory.center_m", center[1])?;
        finite_positive("trajectory.radius_m", radius)?;
        finite_positive("trajectory.period_s", period)?;
        finite("trajectory.phase_rad", phase)?;
        finite_positive("trajectory.duration_s", duration)?;
        Ok(Circle {
            center,
            radius,
            omega: 2.0 * PI / period,
            phase,
            duration,
        })
    }
}

impl Trajectory for Circle {
    fn kind(&self) -> TrajectoryKind {
        TrajectoryKind::Circle
    }
    fn reference(&self, t: f64) -> TaskReference<f64> {
        let (s, c) = (self.omega * t + self.phase).sin_cos();
        let (r, w) = (self.radius, self.omega);
        TaskReference {
            p: [self.center[0] + r * c, self.center[1] + r * s],
            v: [-r * w * s, r * w * c],
            a: [-r * w * w * c, -r * w * w * s],
        }
    }
    fn duration(&self) -> f64 {
        self.duration
    }
}

/// A straight line from `start` to `end` with the quintic time law
/// s(τ) = 10τ³ − 15τ⁴ + 6τ⁵, τ = t / T (zero velocity and acceleration at both ends), then a
/// rest at `end` until `duration`.
///
/// | Name | Unit | Meaning |
/// |---|---|---|
/// | `start`, `end` | m | end points |
/// | `move_time` | s | T > 0 |
/// | `duration` | s | length of the run, ≥ T |
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Line {
    start: Vec2<f64>,
    end: Vec2<f64>,
    move_time: f64,
    duration: f64,
}

impl Line {
    /// A validated line.
    ///
    /// # Errors
    /// [`SimError::InvalidSetting`] for non-finite points, a move time ≤ 0, or a duration
    /// shorter than the move time.
    pub fn new(start: Vec2<f64>, end: Vec2<f64>, move_time: f64, duration: f64) -> Result<Self> {
        for v in start.iter().chain(end.iter()) {
            finite("trajectory.start_m / end_m", *v)?;
        }
        finite_positive("trajectory.move_time_s", move_time)?;
        if !(duration.is_finite() && duration >= move_time) {
            return Err(SimError::InvalidSetting {
                key: "trajectory.duration_s",
                value: fuzzymap_real::Num(duration).to_string(),
                expected: "a finite duration ≥ trajectory.move_time_s",
            });
        }
        Ok(Line {
            start,
            end,
            move_time,
            duration,
        })
    }
}

impl Trajectory for Line {
    fn kind(&self) -> TrajectoryKind {
        TrajectoryKind::Line
    }
    fn reference(&self, t: f64) -> TaskReference<f64> {
        let tm = self.move_time;
        let tau = (t / tm).clamp(0.0, 1.0);
        let (s, sd, sdd) = if t <= 0.0 || t >= tm {
            (tau, 0.0, 0.0)
        } else {
            let t2 = tau * tau;
            let t3 = t2 * tau;
            (
                t3 * (10.0 - 15.0 * tau + 6.0 * t2),
                30.0 * t2 * (1.0 - 2.0 * tau + t2) / tm,
                60.0 * tau * (1.0 - 3.0 * tau + 2.0 * t2) / (tm * tm),
            )
        };
        let d = [self.end[0] - self.start[0], self.end[1] - self.start[1]];
        TaskReference {
            p: [self.start[0] + s * d[0], self.start[1] + s * d[1]],
            v: [sd * d[0], sd * d[1]],
            a: [sdd * d[0], sdd * d[1]],
        }
    }
    fn duration(&self) -> f64 {
        self.duration
    }
}

/// Checks that p_d(t) stays finite and inside |l1 − l2| + margin ≤ ‖p_d‖ ≤ l1 + l2 − margin at
/// every sample t_k = k·`period`, k = 0 … ⌊duration/period⌋, and just after each jump.
///
/// # Errors
/// [`SimError::Unreachable`] or [`SimError::NonFiniteReference`] naming the first bad time.
pub fn check_trajectory<T: Trajectory + ?Sized>(
    trajectory: &T,
    arm: &ArmParams<f64>,
    margin_m: f64,
    period: f64,
    duration: f64,
) -> Result<()> {
    let r_min = (arm.l1 - arm.l2).abs() + margin_m;
    let r_max = arm.l1 + arm.l2 - margin_m;
    let n = sample_count(duration, period);
    let after_jumps = trajectory.jump_times().into_iter().map(|t| t + 1e-9);
    for t in (0..=n).map(|k| k as f64 * period).chain(after_jumps) {
        let r = trajectory.reference(t);
        check_finite(t, &r)?;
        check_radius(t, &r, r_min, r_max)?;
    }
    Ok(())
}

/// p_d, ṗ_d and p̈_d at time `t` (s) all finite.
///
/// # Errors
/// [`SimError::NonFiniteReference`] naming `t` and the first non-finite quantity.
pub(crate) fn check_finite(t: f64, r: &TaskReference<f64>) -> Result<()> {
    for (what, v) in [("position", r.p), ("velocity", r.v), ("acceleration", r.a)] {
        if !(v[0].is_finite() && v[1].is_finite()) {
            return Err(SimError::NonFiniteReference { t, what });
        }
    }
    Ok(())
}

/// `r_min` ≤ ‖p_d‖ ≤ `r_max` (m) at time `t` (s), ‖p_d‖ by `hypot`.
///
/// # Errors
/// [`SimError::Unreachable`] with the point, its radius and the bounds.
pub(crate) fn check_radius(t: f64, r: &TaskReference<f64>, r_min: f64, r_max: f64) -> Result<()> {
    let radius = r.p[0].hypot(r.p[1]);
    if !(radius >= r_min && radius <= r_max) {
        return Err(SimError::Unreachable {
            t,
            x: r.p[0],
            y: r.p[1],
            radius,
            r_min,
            r_max,
        });
    }
    Ok(())
}

/// The index N of the last sample t_N = N·period ≤ duration (with a 1e-9 relative slack).
pub(crate) fn sample_count(duration: f64, period: f64) -> usize {
    let n = duration / period;
    // Rounding: 20 s at 1 ms is 20000 samples even if the division lands at 19999.999….
    (n + 1e-9 * n.max(1.0)).floor().max(0.0) as usize
}
