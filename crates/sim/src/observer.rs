//! Per-sample observers: a no-op `()`, pairs, an in-memory recording and a CSV log.

use std::io::Write;

use fuzzymap_arm::Vec2;
use fuzzymap_control::{JointState, TaskReference};

use crate::error::Result;

/// Everything known at one control sample t_k.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Sample index k.
    pub k: usize,
    /// t_k = k·Ts, s.
    pub t: f64,
    /// The plant's true state at t_k (before the torque is applied).
    pub state: JointState<f64>,
    /// What the controller saw (after delay, quantisation, noise, velocity estimate).
    pub measured: JointState<f64>,
    /// The reference at t_k.
    pub reference: TaskReference<f64>,
    /// True end-effector position p = FK(q), m.
    pub p: Vec2<f64>,
    /// True end-effector velocity ṗ = J(q) q̇, m/s.
    pub p_dot: Vec2<f64>,
    /// Tracking error e_k = ‖p_d − p‖, m.
    pub error_m: f64,
    /// Torque the controller asked for, N m.
    pub tau_command: Vec2<f64>,
    /// Torque applied (after saturation), held over [t_k, t_k + Ts), N m.
    pub tau: Vec2<f64>,
}

impl Sample {
    /// The row of [`LOG_COLUMNS`]: `t,q1,q2,qd1,qd2,tau1,tau2,x,y,xd,yd,e` (s, rad, rad/s,
    /// N m applied, m, m/s, m), then the reference `ref_x,ref_y,ref_xd,ref_yd,ref_xdd,ref_ydd`
    /// (p_d m, ṗ_d m/s, p̈_d m/s²), as [`CsvLog`] writes it.
    pub fn log_row(&self) -> [f64; LOG_COLUMNS.len()] {
        [
            self.t,
            self.state.q[0],
            self.state.q[1],
            self.state.qd[0],
            self.state.qd[1],
            self.tau[0],
            self.tau[1],
            self.p[0],
            self.p[1],
            self.p_dot[0],
            self.p_dot[1],
            self.error_m,
            self.reference.p[0],
            self.reference.p[1],
            self.reference.v[0],
            self.reference.v[1],
            self.reference.a[0],
            self.reference.a[1],
        ]
    }
}

/// Called once per control sample; one provided method, so `()` is the no-op observer.
pub trait Observer {
    /// Sees sample `s`.
    ///
    /// # Errors
    /// Any error stops the run and is returned by the simulator.
    fn on_sample(&mut self, s: &Sample) -> Result<()> {
        let _ = s;
        Ok(())
    }
}

impl Observer for () {}

impl<O: Observer + ?Sized> Observer for &mut O {
    fn on_sample(&mut self, s: &Sample) -> Result<()> {
        (**self).on_sample(s)
    }
}

impl<A: Observer, B: Observer> Observer for (A, B) {
    fn on_sample(&mut self, s: &Sample) -> Result<()> {
        self.0.on_sample(s)?;
        self.1.on_sample(s)
    }
}

/// Keeps every sample in memory (for plots).
#[derive(Debug, Clone, Default)]
pub struct Recording {
    /// The samples, in order.
    pub samples: Vec<Sample>,
}

impl Observer for Recording {
    fn on_sample(&mut self, s: &Sample) -> Result<()> {
        self.samples.push(*s);
        Ok(())
    }
}

/// The columns of [`CsvLog`].
pub const LOG_COLUMNS: [&str; 18] = [
    "t", "q1", "q2", "qd1", "qd2", "tau1", "tau2", "x", "y", "xd", "yd", "e", "ref_x", "ref_y",
    "ref_xd", "ref_yd", "ref_xdd", "ref_ydd",
];

/// Writes one CSV row per sample: `t,q1,q2,qd1,qd2,tau1,tau2,x,y,xd,yd,e` — t in s, the true
/// joint state (rad, rad/s) at t before the torque is applied, the applied torque (N m) held
/// over [t, t + Ts), the true tip position (m) and velocity ṗ = J q̇ (m/s; `xd`, `yd` are
/// time derivatives, not desired values), and e = ‖p_d − p‖ (m) — then the reference at t:
/// `ref_x,ref_y` = p_d (m), `ref_xd,ref_yd` = ṗ_d (m/s), `ref_xdd,ref_ydd` = p̈_d (m/s²)
/// (issue 14 item 5). Numbers are printed in the shortest form that reads back to the same f64.
#[derive(Debug)]
pub struct CsvLog<W: Write> {
    writer: csv::Writer<W>,
}

impl<W: Write> CsvLog<W> {
    /// A log writing to `w`, header first.
    ///
    /// # Errors
    /// [`crate::SimError::Log`] when the header cannot be written.
    pub fn new(w: W) -> Result<Self> {
        let mut writer = csv::Writer::from_writer(w);
        writer.write_record(LOG_COLUMNS)?;
        Ok(CsvLog { writer })
    }

    /// Flushes and returns the writer.
    ///
    /// # Errors
    /// [`crate::SimError::Log`] when flushing fails.
    pub fn finish(self) -> Result<W> {
        self.writer
            .into_inner()
            .map_err(|e| csv::Error::from(e.into_error()).into())
    }
}

impl<W: Write> Observer for CsvLog<W> {
    fn on_sample(&mut self, s: &Sample) -> Result<()> {
        self.writer
            .write_record(s.log_row().iter().map(|v| v.to_string()))?;
        Ok(())
    }
}
