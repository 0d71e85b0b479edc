//! The closed loop for any arm behind [`Manipulator`] (issue 14 item 5): a discrete controller
//! at the control rate with zero-order hold, the plant integrated by classic RK4 substeps of
//! the model's forward dynamics (for a URDF chain: B q̈ + C q̇ + g + friction of the drives
//! = τ). The measurement is the true state (no sensor non-idealities on this path).
//!
//! The SCARA's [`crate::Simulator`] is kept as it is for the paper's numbers; this loop is the
//! general one.

mod log;
mod metrics;
mod start;

pub use log::{nd_log_columns, NdCsvLog, NdObserver, NdRecording, NdSample};
pub use metrics::{NdMetrics, NdWindow};
pub use start::{condition_along, inverse_kinematics, start_on, task_velocity, PathConditioning};

use fuzzymap_control::{Controller, JointState, TaskReference};
use fuzzymap_manipulator::{mat_vec, Manipulator};

use crate::error::{Result, SimError};
use crate::task::TaskTrajectory;
use crate::trajectory::sample_count;

/// Settings of an n-joint run.
///
/// | Name | Default | Unit | Meaning |
/// |---|---|---|---|
/// | `control_rate_hz` | 1000 | Hz | controller rate 1/Ts |
/// | `substeps` | 10 | – | RK4 steps per control period |
/// | `duration_s` | 20 | s | run length |
/// | `error_bound_m` | 0.1 | m | a position-error norm above it stops the run |
/// | `position_coordinates` | M | – | how many leading task coordinates are positions (m): the error norm e = ‖p_d − p‖ is over them |
/// | `exclude_start_s` | 0.5 | s | window left out of the `excl` metrics after t = 0 |
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NdConfig {
    /// Control rate, Hz.
    pub control_rate_hz: f64,
    /// RK4 substeps per control period.
    pub substeps: usize,
    /// Run length, s.
    pub duration_s: f64,
    /// Error bound on the position-error norm, m.
    pub error_bound_m: f64,
    /// Leading task coordinates that are positions.
    pub position_coordinates: usize,
    /// Start window left out of `excl`, s.
    pub exclude_start_s: f64,
}

impl NdConfig {
    /// Checks the settings.
    ///
    /// # Errors
    /// [`SimError::InvalidSetting`] naming the key.
    pub fn validate(&self) -> Result<()> {
        let bad = |key, v: f64, expected| SimError::InvalidSetting {
            key,
            value: fuzzymap_real::Num(v).to_string(),
            expected,
        };
        let pos = |v: f64| v.is_finite() && v > 0.0;
        if !pos(self.control_rate_hz) {
            return Err(bad(
                "simulation.control_rate_hz",
                self.control_rate_hz,
                "> 0",
            ));
        }
        if self.substeps == 0 {
            return Err(bad("simulation.substeps", 0.0, "an integer ≥ 1"));
        }
        if !pos(self.duration_s) {
            return Err(bad("simulation.duration_s", self.duration_s, "> 0"));
        }
        if !pos(self.error_bound_m) {
            return Err(bad("simulation.error_bound_m", self.error_bound_m, "> 0"));
        }
        if !(self.exclude_start_s.is_finite() && self.exclude_start_s >= 0.0) {
            return Err(bad(
                "simulation.exclude_start_s",
                self.exclude_start_s,
                "≥ 0",
            ));
        }
        Ok(())
    }
}

/// What an n-joint run returns.
#[derive(Debug, Clone, PartialEq)]
pub struct NdRunOutput<const N: usize, const M: usize> {
    /// Tracking metrics.
    pub metrics: NdMetrics<N, M>,
    /// Control samples taken.
    pub samples: usize,
    /// Time of the last sample, s.
    pub t_end: f64,
    /// The state the run started in.
    pub initial_state: JointState<f64, N>,
    /// The state at the last sample.
    pub final_state: JointState<f64, N>,
}

/// The n-joint closed loop over the plant model `A` (N joints, a square task of N coordinates).
#[derive(Debug, Clone)]
pub struct NdSimulator<A> {
    plant: A,
    config: NdConfig,
}

fn to_reference<const M: usize>(p: crate::task::TaskPoint<M>) -> TaskReference<f64, M> {
    TaskReference {
        p: p.p,
        v: p.v,
        a: p.a,
    }
}

impl<A> NdSimulator<A> {
    /// A simulator of `plant` with `config`.
    ///
    /// # Errors
    /// [`SimError::InvalidSetting`] from [`NdConfig::validate`].
    pub fn new(plant: A, config: NdConfig) -> Result<Self> {
        config.validate()?;
        Ok(NdSimulator { plant, config })
    }
    /// The settings.
    pub fn config(&self) -> &NdConfig {
        &self.config
    }
    /// The plant model.
    pub fn plant(&self) -> &A {
        &self.plant
    }
}

impl<A> NdSimulator<A> {
    /// Runs `controller` from `initial` along `trajectory`, calling `observer` at every sample
    /// t_k = k Ts, k = 0 … ⌊duration / Ts⌋; the torque of sample k is held over [t_k, t_k + Ts).
    ///
    /// # Errors
    /// [`SimError::Control`] (the controller failed at t), [`SimError::NonFiniteState`],
    /// [`SimError::ErrorBound`], [`SimError::Model`] (forward dynamics failed), an observer's
    /// error.
    pub fn run<const N: usize, C, T, O>(
        &self,
        controller: &mut C,
        trajectory: &T,
        initial: JointState<f64, N>,
        observer: &mut O,
    ) -> Result<NdRunOutput<N, N>>
    where
        A: Manipulator<f64, N, N>,
        C: Controller<f64, N, N> + ?Sized,
        T: TaskTrajectory<N> + ?Sized,
        O: NdObserver<N, N> + ?Sized,
    {
        let cfg = &self.config;
        let ts = 1.0 / cfg.control_rate_hz;
        let n = sample_count(cfg.duration_s, ts);
        let dt = ts / cfg.substeps as f64;
        let mut metrics = metrics::Collector::new(cfg.exclude_start_s);
        let mut state = initial;
        let mut t = 0.0;
        for k in 0..=n {
            t = k as f64 / cfg.control_rate_hz;
            let sample = self.sample(k, t, &state, controller, trajectory)?;
            metrics.push(&sample);
            observer.on_sample(&sample)?;
            if k < n {
                for _ in 0..cfg.substeps {
                    state = self.rk4_step(t, &state, &sample.tau, dt)?;
                }
            }
        }
        Ok(NdRunOutput {
            metrics: metrics.finish(),
            samples: n + 1,
            t_end: t,
            initial_state: initial,
            final_state: state,
        })
    }

    /// Evaluates the task, checks the error and asks the controller at sample k.
    fn sample<const N: usize, C, T>(
        &self,
        k: usize,
        t: f64,
        state: &JointState<f64, N>,
        controller: &mut C,
        trajectory: &T,
    ) -> Result<NdSample<N, N>>
    where
        A: Manipulator<f64, N, N>,
        C: Controller<f64, N, N> + ?Sized,
        T: TaskTrajectory<N> + ?Sized,
    {
        if !state.q.iter().chain(state.qd.iter()).all(|v| v.is_finite()) {
            return Err(SimError::NonFiniteState {
                t,
                what: "joint state",
            });
        }
        let reference = to_reference(trajectory.point(t));
        let posture = self.plant.posture(&state.q);
        let p = self.plant.task_position(&posture);
        let p_dot = mat_vec(&self.plant.task_jacobian(&posture), &state.qd);
        let task_error = self.plant.task_error(&posture, &reference.p, &p);
        let error_m = position_error(&task_error, self.config.position_coordinates);
        if error_m.is_nan() || error_m > self.config.error_bound_m {
            return Err(SimError::ErrorBound {
                t,
                error_m,
                bound_m: self.config.error_bound_m,
            });
        }
        let tau = controller
            .torque(t, state, &reference)
            .map_err(|source| SimError::Control { t, source })?;
        if !tau.iter().all(|v| v.is_finite()) {
            return Err(SimError::NonFiniteState {
                t,
                what: "controller torque",
            });
        }
        Ok(NdSample {
            k,
            t,
            state: *state,
            reference,
            p,
            p_dot,
            task_error,
            error_m,
            tau,
        })
    }

    /// One classic RK4 step of (q, q̇) under the held torque τ over dt.
    fn rk4_step<const N: usize>(
        &self,
        t: f64,
        s: &JointState<f64, N>,
        tau: &[f64; N],
        dt: f64,
    ) -> Result<JointState<f64, N>>
    where
        A: Manipulator<f64, N, N>,
    {
        let acc = |q: &[f64; N], qd: &[f64; N]| {
            self.plant
                .forward_dynamics(q, qd, tau)
                .map_err(|source| SimError::Model {
                    t,
                    source: Box::new(source),
                })
        };
        let axpy = |x: &[f64; N], h: f64, y: &[f64; N]| core::array::from_fn(|i| x[i] + h * y[i]);
        let k1a = acc(&s.q, &s.qd)?;
        let (q2, v2) = (axpy(&s.q, 0.5 * dt, &s.qd), axpy(&s.qd, 0.5 * dt, &k1a));
        let k2a = acc(&q2, &v2)?;
        let (q3, v3) = (axpy(&s.q, 0.5 * dt, &v2), axpy(&s.qd, 0.5 * dt, &k2a));
        let k3a = acc(&q3, &v3)?;
        let (q4, v4) = (axpy(&s.q, dt, &v3), axpy(&s.qd, dt, &k3a));
        let k4a = acc(&q4, &v4)?;
        let h6 = dt / 6.0;
        Ok(JointState {
            q: core::array::from_fn(|i| {
                s.q[i] + h6 * (s.qd[i] + 2.0 * v2[i] + 2.0 * v3[i] + v4[i])
            }),
            qd: core::array::from_fn(|i| {
                s.qd[i] + h6 * (k1a[i] + 2.0 * k2a[i] + 2.0 * k3a[i] + k4a[i])
            }),
        })
    }
}

/// ‖p̃‖ over the first `k` coordinates (the positions), m.
pub(crate) fn position_error<const M: usize>(e: &[f64; M], k: usize) -> f64 {
    e.iter().take(k).map(|v| v * v).sum::<f64>().sqrt()
}
