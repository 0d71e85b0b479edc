//! Per-sample observers of the n-joint loop: the sample, `()`, a recording, the CSV log.

use std::io::Write;

use fuzzymap_control::{JointState, TaskReference};

use crate::error::Result;

/// Everything known at one control sample t_k of an n-joint run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NdSample<const N: usize, const M: usize> {
    /// Sample index k.
    pub k: usize,
    /// t_k = k·Ts, s.
    pub t: f64,
    /// The true (and measured) joint state at t_k, before the torque is applied.
    pub state: JointState<f64, N>,
    /// The reference p_d, ṗ_d, p̈_d at t_k.
    pub reference: TaskReference<f64, M>,
    /// The task coordinates p = k(q) (m, rad).
    pub p: [f64; M],
    /// Their rates ṗ = J(q) q̇ (m/s, rad/s).
    pub p_dot: [f64; M],
    /// The task error p̃ = p_d − p (the model's `task_error`: angles wrapped, a rotation
    /// error for a pose task), m and rad.
    pub task_error: [f64; M],
    /// The position-error norm ‖p_d − p‖ over the position coordinates, m.
    pub error_m: f64,
    /// The torque held over [t_k, t_k + Ts), N m.
    pub tau: [f64; N],
}

impl<const N: usize, const M: usize> NdSample<N, M> {
    /// The row of [`nd_log_columns`]: t, q, q̇, τ, p, ṗ, e, p_d, ṗ_d, p̈_d.
    pub fn log_row(&self) -> Vec<f64> {
        let mut row = Vec::with_capacity(2 + 3 * N + 5 * M);
        row.push(self.t);
        row.extend_from_slice(&self.state.q);
        row.extend_from_slice(&self.state.qd);
        row.extend_from_slice(&self.tau);
        row.extend_from_slice(&self.p);
        row.extend_from_slice(&self.p_dot);
        row.push(self.error_m);
        row.extend_from_slice(&self.reference.p);
        row.extend_from_slice(&self.reference.v);
        row.extend_from_slice(&self.reference.a);
        row
    }
}

/// The columns of an n-joint `log.csv`: `t`, `q1…qN` (rad), `qd1…` (rad/s), `tau1…` (N m,
/// held over [t, t + Ts)), the task coordinates (`x`, `y`, `z`, `phi` as the task has them;
/// m, rad), their rates (`xd`, …; "d" for dot as in `qd`), `e` (the position-error norm, m),
/// and the reference: `ref_x…` = p_d, `ref_xd…` = ṗ_d, `ref_xdd…` = p̈_d.
pub fn nd_log_columns(joints: usize, coordinates: &[&str]) -> Vec<String> {
    let mut c = vec!["t".to_string()];
    for prefix in ["q", "qd", "tau"] {
        c.extend((1..=joints).map(|i| format!("{prefix}{i}")));
    }
    c.extend(coordinates.iter().map(|s| s.to_string()));
    c.extend(coordinates.iter().map(|s| format!("{s}d")));
    c.push("e".to_string());
    for suffix in ["", "d", "dd"] {
        c.extend(coordinates.iter().map(|s| format!("ref_{s}{suffix}")));
    }
    c
}

/// Called once per control sample; one provided method, so `()` is the no-op observer.
pub trait NdObserver<const N: usize, const M: usize> {
    /// Sees sample `s`.
    ///
    /// # Errors
    /// Any error stops the run and is returned by the simulator.
    fn on_sample(&mut self, s: &NdSample<N, M>) -> Result<()> {
        let _ = s;
        Ok(())
    }
}

impl<const N: usize, const M: usize> NdObserver<N, M> for () {}

impl<const N: usize, const M: usize, O: NdObserver<N, M> + ?Sized> NdObserver<N, M> for &mut O {
    fn on_sample(&mut self, s: &NdSample<N, M>) -> Result<()> {
        (**self).on_sample(s)
    }
}

impl<const N: usize, const M: usize, A: NdObserver<N, M>, B: NdObserver<N, M>> NdObserver<N, M>
    for (A, B)
{
    fn on_sample(&mut self, s: &NdSample<N, M>) -> Result<()> {
        self.0.on_sample(s)?;
        self.1.on_sample(s)
    }
}

/// Keeps every sample in memory (for the report's figures).
#[derive(Debug, Clone, Default)]
pub struct NdRecording<const N: usize, const M: usize> {
    /// The samples, in order.
    pub samples: Vec<NdSample<N, M>>,
}

impl<const N: usize, const M: usize> NdObserver<N, M> for NdRecording<N, M> {
    fn on_sample(&mut self, s: &NdSample<N, M>) -> Result<()> {
        self.samples.push(*s);
        Ok(())
    }
}

/// Writes one CSV row per sample with the header [`nd_log_columns`]; numbers in the shortest
/// form that reads back to the same f64.
#[derive(Debug)]
pub struct NdCsvLog<W: Write> {
    writer: csv::Writer<W>,
}

impl<W: Write> NdCsvLog<W> {
    /// A log writing to `w`, header first (`coordinates`: the task's coordinate names).
    ///
    /// # Errors
    /// [`crate::SimError::Log`] when the header cannot be written.
    pub fn new(w: W, joints: usize, coordinates: &[&str]) -> Result<Self> {
        let mut writer = csv::Writer::from_writer(w);
        writer.write_record(nd_log_columns(joints, coordinates))?;
        Ok(NdCsvLog { writer })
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

impl<W: Write, const N: usize, const M: usize> NdObserver<N, M> for NdCsvLog<W> {
    fn on_sample(&mut self, s: &NdSample<N, M>) -> Result<()> {
        self.writer
            .write_record(s.log_row().iter().map(|v| v.to_string()))?;
        Ok(())
    }
}
