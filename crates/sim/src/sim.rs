//! The closed loop: a discrete controller with zero-order hold driving the RK4-integrated plant.

use fuzzymap_arm::{Elbow, Vec2};
use fuzzymap_control::{Controller, JointState, TaskReference};

use crate::error::{Result, SimError};
use crate::metrics::{Metrics, MetricsCollector};
use crate::observer::{Observer, Sample};
use crate::plant::Plant;
use crate::references::{sample_references, References, SamplingBasis};
use crate::sensor::{Sensor, SensorConfig};
use crate::trajectory::{sample_count, Trajectory};

/// Where the run starts.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum InitialState {
    /// At rest (q̇ = 0) at the inverse kinematics of p_d(0) on the q2 > 0 branch
    /// (spec/experiment.md: q0 = (−0.501598, 1.352261) rad for Eq. 19).
    #[default]
    RestAtReference,
    /// A given joint state.
    Given(JointState<f64>),
}

/// Settings of a run.
///
/// | Name | Default | Unit | Meaning |
/// |---|---|---|---|
/// | `control_rate_hz` | 1000 | Hz | controller rate 1/Ts |
/// | `substeps` | 10 | – | RK4 steps per control period (1e-4 s) |
/// | `duration_s` | `None` | s | run length; `None`: the trajectory's duration |
/// | `error_bound_m` | 0.1 | m | e above this stops the run ([`SimError::ErrorBound`]) |
/// | `exclude_after_jump_s` | 0.5 | s | window left out of `excl` after the start and each jump |
/// | `singularity_margin_m` | 0.01 | m | p_d must keep this distance from the singular radii |
/// | `torque_limit_nm` | `None` | N m | saturation of each joint's torque |
/// | `sensor` | off | – | [`SensorConfig`] |
/// | `initial` | rest at IK(p_d(0)) | – | [`InitialState`] |
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimConfig {
    /// Control rate, Hz.
    pub control_rate_hz: f64,
    /// RK4 substeps per control period.
    pub substeps: usize,
    /// Run length, s.
    pub duration_s: Option<f64>,
    /// Error bound, m.
    pub error_bound_m: f64,
    /// Transient window after the start and each jump, s.
    pub exclude_after_jump_s: f64,
    /// Margin to the singular radii |l1 − l2| and l1 + l2, m.
    pub singularity_margin_m: f64,
    /// Torque saturation per joint, N m.
    pub torque_limit_nm: Option<Vec2<f64>>,
    /// Measurement non-idealities.
    pub sensor: SensorConfig,
    /// Initial state.
    pub initial: InitialState,
}

impl Default for SimConfig {
    fn default() -> Self {
        SimConfig {
            control_rate_hz: 1000.0,
            substeps: 10,
            duration_s: None,
            error_bound_m: 0.1,
            exclude_after_jump_s: 0.5,
            singularity_margin_m: 0.01,
            torque_limit_nm: None,
            sensor: SensorConfig::default(),
            initial: InitialState::default(),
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

impl SimConfig {
    /// Checks every setting.
    ///
    /// # Errors
    /// [`SimError::InvalidSetting`] naming the key (as in the experiment file).
    pub fn validate(&self) -> Result<()> {
        let r = self.control_rate_hz;
        if !(r.is_finite() && r > 0.0) {
            return Err(invalid(
                "simulation.control_rate_hz",
                r,
                "a finite rate > 0 Hz",
            ));
        }
        if self.substeps == 0 {
            return Err(invalid("simulation.substeps", 0.0, "an integer ≥ 1"));
        }
        if let Some(d) = self.duration_s {
            if !(d.is_finite() && d > 0.0) {
                return Err(invalid(
                    "simulation.duration_s",
                    d,
                    "a finite duration > 0 s",
                ));
            }
        }
        if self.error_bound_m.is_nan() || self.error_bound_m <= 0.0 {
            return Err(invalid(
                "simulation.error_bound_m",
                self.error_bound_m,
                "a bound > 0 m",
            ));
        }
        let w = self.exclude_after_jump_s;
        if !(w.is_finite() && w >= 0.0) {
            return Err(invalid(
                "simulation.exclude_after_jump_s",
                w,
                "a finite time ≥ 0 s",
            ));
        }
        let m = self.singularity_margin_m;
        if !(m.is_finite() && m >= 0.0) {
            return Err(invalid(
                "simulation.singularity_margin_m",
                m,
                "a finite distance ≥ 0 m",
            ));
        }
        if let Some(lim) = self.torque_limit_nm {
            for v in lim {
                if v.is_nan() || v <= 0.0 {
                    return Err(invalid("plant.torque_limit_nm", v, "a limit > 0 N m"));
                }
            }
        }
        if let InitialState::Given(s) = self.initial {
            if let Some(&v) = s.q.iter().chain(s.qd.iter()).find(|v| !v.is_finite()) {
                return Err(invalid("simulation.initial", v, "a finite state"));
            }
        }
        self.sensor.validate()
    }

    /// The control period Ts = 1 / rate, s.
    pub fn period(&self) -> f64 {
        1.0 / self.control_rate_hz
    }
}

/// The outcome of a completed run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunOutput {
    /// Tracking and torque statistics.
    pub metrics: Metrics,
    /// Number of samples N + 1 (k = 0 … N).
    pub samples: usize,
    /// Final time t_N, s.
    pub t_end: f64,
    /// The plant's state at t_N.
    pub final_state: JointState<f64>,
    /// The start state.
    pub initial_state: JointState<f64>,
}

/// A validated plant and settings; [`run`](Simulator::run) it with any controller and
/// trajectory, as often as wanted (each run starts afresh and is deterministic).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Simulator {
    config: SimConfig,
    plant: Plant,
}

impl Simulator {
    /// A simulator of `plant` with `config`.
    ///
    /// # Errors
    /// [`SimError::InvalidSetting`] from [`SimConfig::validate`].
    pub fn new(config: SimConfig, plant: Plant) -> Result<Self> {
        config.validate()?;
        Ok(Simulator { config, plant })
    }

    /// The settings.
    pub fn config(&self) -> &SimConfig {
        &self.config
    }

    /// The plant.
    pub fn plant(&self) -> &Plant {
        &self.plant
    }

    /// The start state for `trajectory` (see [`InitialState`]).
    ///
    /// # Errors
    /// [`SimError::Arm`] when p_d(0) is unreachable.
    pub fn initial_state<T: Trajectory + ?Sized>(&self, trajectory: &T) -> Result<JointState<f64>> {
        self.initial_state_at(trajectory.reference(0.0).p)
    }

    /// The start state with p_d(0) = `p0` (m).
    fn initial_state_at(&self, p0: [f64; 2]) -> Result<JointState<f64>> {
        match self.config.initial {
            InitialState::Given(s) => Ok(s),
            InitialState::RestAtReference => {
                let q = self.plant.arm().inverse_kinematics(p0, Elbow::Positive)?;
                Ok(JointState { q, qd: [0.0, 0.0] })
            }
        }
    }

    /// What [`References`] sampled by this simulator depend on besides the trajectory.
    fn sampling_basis(&self) -> SamplingBasis {
        let p = self.plant.arm().params();
        SamplingBasis {
            rate_hz: self.config.control_rate_hz,
            margin_m: self.config.singularity_margin_m,
            lengths_m: [p.l1, p.l2],
            duration_s: self.config.duration_s,
        }
    }

    /// `trajectory` sampled at this simulator's control times t_k = k·Ts, k = 0 … N (N =
    /// ⌊duration/Ts⌋), and checked: what [`run`](Self::run) does first. Any simulator with the
    /// same control rate, singularity margin, arm lengths and duration setting can
    /// [`run_on`](Self::run_on) it (a sweep over the plant's or the controllers' keys samples
    /// its trajectory once).
    ///
    /// # Errors
    /// [`SimError::Unreachable`] / [`SimError::NonFiniteReference`] naming the first bad time.
    pub fn references<T: Trajectory + ?Sized>(&self, trajectory: &T) -> Result<References> {
        let cfg = &self.config;
        let duration = cfg.duration_s.unwrap_or_else(|| trajectory.duration());
        let n = sample_count(duration, cfg.period());
        let samples = sample_references(
            trajectory,
            self.plant.arm().params(),
            cfg.singularity_margin_m,
            cfg.control_rate_hz,
            n,
        )?;
        let jumps = trajectory
            .jump_times()
            .into_iter()
            .filter(|&t| t < duration)
            .collect();
        Ok(References {
            samples,
            jumps,
            basis: self.sampling_basis(),
        })
    }

    /// Runs the closed loop over t_k = k·Ts, k = 0 … N (N = ⌊duration/Ts⌋): at each sample the
    /// controller sees the measurement, its torque (saturated) is held while the plant advances
    /// by `substeps` RK4 steps. `observer` sees every sample. [`references`](Self::references)
    /// then [`run_on`](Self::run_on).
    ///
    /// # Errors
    /// Before the run: [`SimError::Unreachable`] / [`SimError::NonFiniteReference`] for a bad
    /// trajectory (naming the time). During: [`SimError::NonFiniteState`],
    /// [`SimError::ErrorBound`], [`SimError::Control`] naming the time; an observer's error.
    pub fn run<C, T, O>(
        &self,
        controller: &mut C,
        trajectory: &T,
        observer: &mut O,
    ) -> Result<RunOutput>
    where
        C: Controller<f64> + ?Sized,
        T: Trajectory + ?Sized,
        O: Observer + ?Sized,
    {
        self.run_on(controller, &self.references(trajectory)?, observer)
    }

    /// [`run`](Self::run) on a trajectory already sampled, by this simulator or one with the
    /// same control rate, singularity margin, arm lengths and duration setting: the same run,
    /// bit for bit.
    ///
    /// # Errors
    /// [`SimError::InvalidSetting`] (key `references`) for references sampled under other
    /// settings; then those of [`run`](Self::run) during the run.
    pub fn run_on<C, O>(
        &self,
        controller: &mut C,
        references: &References,
        observer: &mut O,
    ) -> Result<RunOutput>
    where
        C: Controller<f64> + ?Sized,
        O: Observer + ?Sized,
    {
        if references.basis != self.sampling_basis() {
            return Err(SimError::InvalidSetting {
                key: "references",
                value: format!("{:?}", references.basis),
                expected: "references sampled with this simulator's control rate, singularity \
                           margin, arm lengths and duration",
            });
        }
        self.run_samples(
            controller,
            &references.samples,
            references.jumps.clone(),
            observer,
        )
    }

    /// The closed loop of [`run_on`](Self::run_on) over `samples` (k = 0 … N), `jumps` the
    /// jump times before the end.
    fn run_samples<C, O>(
        &self,
        controller: &mut C,
        samples: &[TaskReference<f64>],
        jumps: Vec<f64>,
        observer: &mut O,
    ) -> Result<RunOutput>
    where
        C: Controller<f64> + ?Sized,
        O: Observer + ?Sized,
    {
        let cfg = &self.config;
        let ts = cfg.period();
        let arm = self.plant.arm();
        let n = samples.len() - 1;
        let mut sensor = Sensor::new(cfg.sensor, arm.params().kr, ts);
        let mut metrics = MetricsCollector::new(jumps, cfg.exclude_after_jump_s);
        let initial_state = self.initial_state_at(samples[0].p)?;
        let mut state = initial_state;
        let dt = ts / cfg.substeps as f64;
        let mut t = 0.0;
        let mut actuator = self.plant.actuator();
        for (k, &reference) in samples.iter().enumerate() {
            t = k as f64 / cfg.control_rate_hz;
            let sample = self.sample(k, t, &state, controller, reference, &mut sensor)?;
            metrics.push_with_norm(
                t,
                [
                    sample.reference.p[0] - sample.p[0],
                    sample.reference.p[1] - sample.p[1],
                ],
                sample.error_m,
                sample.tau,
            );
            observer.on_sample(&sample)?;
            if k < n {
                let torque = || actuator.advance(sample.tau, dt);
                state = self
                    .plant
                    .rk4_steps(&state, cfg.substeps, dt, torque)
                    .map_err(|_| SimError::NonFiniteState {
                        t,
                        what: "RK4 stage",
                    })?;
            }
        }
        Ok(RunOutput {
            metrics: metrics.finish(),
            samples: n + 1,
            t_end: t,
            final_state: state,
            initial_state,
        })
    }

    /// Measures, checks and asks the controller at sample k.
    fn sample<C>(
        &self,
        k: usize,
        t: f64,
        state: &JointState<f64>,
        controller: &mut C,
        reference: TaskReference<f64>,
        sensor: &mut Sensor,
    ) -> Result<Sample>
    where
        C: Controller<f64> + ?Sized,
    {
        if !state.q.iter().chain(state.qd.iter()).all(|v| v.is_finite()) {
            return Err(SimError::NonFiniteState {
                t,
                what: "joint state",
            });
        }
        let arm = self.plant.arm();
        // p and ṗ = J q̇ from one evaluation of the sines and cosines.
        let (p, jacobian) = arm.forward_kinematics_and_jacobian(state.q);
        let p_dot = jacobian.mul_vec(state.qd);
        // e = √(Δx² + Δy²), within an ulp of `hypot` without its scaling (performance,
        // issue 12): p and p_d lie within l1 + l2 of the origin, so nothing overflows.
        let (dx, dy) = (reference.p[0] - p[0], reference.p[1] - p[1]);
        let error_m = (dx * dx + dy * dy).sqrt();
        if error_m.is_nan() || error_m > self.config.error_bound_m {
            return Err(SimError::ErrorBound {
                t,
                error_m,
                bound_m: self.config.error_bound_m,
            });
        }
        let measured = sensor.measure(state);
        let tau_command = controller
            .torque(t, &measured, &reference)
            .map_err(|source| SimError::Control { t, source })?;
        if !(tau_command[0].is_finite() && tau_command[1].is_finite()) {
            return Err(SimError::NonFiniteState {
                t,
                what: "controller torque",
            });
        }
        let tau = match self.config.torque_limit_nm {
            None => tau_command,
            Some(lim) => [
                tau_command[0].clamp(-lim[0], lim[0]),
                tau_command[1].clamp(-lim[1], lim[1]),
            ],
        };
        Ok(Sample {
            k,
            t,
            state: *state,
            measured,
            reference,
            p,
            p_dot,
            error_m,
            tau_command,
            tau,
        })
    }
}
