//! Tracking metrics of an n-joint run, as the SCARA's: over the position-error norm
//! e_k = ‖p_d(t_k) − p(t_k)‖ (m) and per task coordinate and per joint.

use serde::Serialize;

use super::log::NdSample;

/// The metrics over one window of samples.
///
/// | Field | Unit | Meaning |
/// |---|---|---|
/// | `samples` | – | samples in the window |
/// | `rms_error_m`, `mean_error_m`, `max_error_m` | m | RMS, mean, max of e_k |
/// | `variance_m2` | m² | population variance of e_k |
/// | `rms_per_coordinate`, `max_per_coordinate` | m or rad | RMS and max of \|p_d,i − p_i\| per task coordinate |
/// | `rms_torque_nm`, `peak_torque_nm` | N m | RMS and max \|τ_j\| per joint |
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NdWindow {
    /// Samples in the window.
    pub samples: usize,
    /// RMS of e_k, m.
    pub rms_error_m: f64,
    /// Population variance of e_k, m².
    pub variance_m2: f64,
    /// Max of e_k, m.
    pub max_error_m: f64,
    /// Mean of e_k, m.
    pub mean_error_m: f64,
    /// RMS of each coordinate's error.
    pub rms_per_coordinate: Vec<f64>,
    /// Max of each coordinate's absolute error.
    pub max_per_coordinate: Vec<f64>,
    /// RMS of each joint's torque, N m.
    pub rms_torque_nm: Vec<f64>,
    /// Max of each joint's absolute torque, N m.
    pub peak_torque_nm: Vec<f64>,
}

/// The metrics of a run: the whole run and `excl`, without [0, w) after the start.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NdMetrics<const N: usize, const M: usize> {
    /// Over every sample.
    pub whole: NdWindow,
    /// Without the start window.
    pub excl: NdWindow,
}

/// Sums of one window.
#[derive(Debug, Clone)]
struct Sums<const N: usize, const M: usize> {
    n: usize,
    e: f64,
    e2: f64,
    e_max: f64,
    c2: [f64; M],
    c_max: [f64; M],
    t2: [f64; N],
    t_max: [f64; N],
}

impl<const N: usize, const M: usize> Sums<N, M> {
    fn new() -> Self {
        Sums {
            n: 0,
            e: 0.0,
            e2: 0.0,
            e_max: 0.0,
            c2: [0.0; M],
            c_max: [0.0; M],
            t2: [0.0; N],
            t_max: [0.0; N],
        }
    }
    fn push(&mut self, s: &NdSample<N, M>) {
        self.n += 1;
        self.e += s.error_m;
        self.e2 += s.error_m * s.error_m;
        self.e_max = self.e_max.max(s.error_m);
        for i in 0..M {
            let d = s.task_error[i];
            self.c2[i] += d * d;
            self.c_max[i] = self.c_max[i].max(d.abs());
        }
        for (j, tau) in s.tau.iter().enumerate() {
            self.t2[j] += tau * tau;
            self.t_max[j] = self.t_max[j].max(tau.abs());
        }
    }
    fn finish(&self) -> NdWindow {
        let n = self.n.max(1) as f64;
        let mean = self.e / n;
        let ms = self.e2 / n;
        NdWindow {
            samples: self.n,
            rms_error_m: ms.sqrt(),
            variance_m2: (ms - mean * mean).max(0.0),
            max_error_m: self.e_max,
            mean_error_m: mean,
            rms_per_coordinate: self.c2.iter().map(|v| (v / n).sqrt()).collect(),
            max_per_coordinate: self.c_max.to_vec(),
            rms_torque_nm: self.t2.iter().map(|v| (v / n).sqrt()).collect(),
            peak_torque_nm: self.t_max.to_vec(),
        }
    }
}

/// Accumulates both windows.
#[derive(Debug, Clone)]
pub(crate) struct Collector<const N: usize, const M: usize> {
    exclude_s: f64,
    whole: Sums<N, M>,
    excl: Sums<N, M>,
}

impl<const N: usize, const M: usize> Collector<N, M> {
    pub(crate) fn new(exclude_s: f64) -> Self {
        Collector {
            exclude_s,
            whole: Sums::new(),
            excl: Sums::new(),
        }
    }
    pub(crate) fn push(&mut self, s: &NdSample<N, M>) {
        self.whole.push(s);
        if s.t >= self.exclude_s {
            self.excl.push(s);
        }
    }
    pub(crate) fn finish(&self) -> NdMetrics<N, M> {
        NdMetrics {
            whole: self.whole.finish(),
            excl: self.excl.finish(),
        }
    }
}
