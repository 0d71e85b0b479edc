//! Tracking and torque statistics (paper section 6, spec/experiment.md "Simulation and
//! metrics").

use fuzzymap_arm::Vec2;

/// Statistics of one window of samples.
///
/// e_k = ‖p_d(t_k) − p(t_k)‖ at the control samples t_k = k·Ts. The paper's "quadratic error"
/// is [`rms_error_m`](Self::rms_error_m), its "variance" the population variance.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct WindowMetrics {
    /// RMS of e_k, m.
    pub rms_error_m: f64,
    /// Population variance of e_k, m².
    pub variance_m2: f64,
    /// max e_k, m.
    pub max_error_m: f64,
    /// Mean of e_k, m.
    pub mean_error_m: f64,
    /// RMS of the error along x and y, m.
    pub rms_error_axis_m: [f64; 2],
    /// RMS of the applied joint torques τ1, τ2, N m.
    pub rms_torque_nm: [f64; 2],
    /// max |τ| of each joint, N m.
    pub peak_torque_nm: [f64; 2],
    /// Number of samples in the window.
    pub samples: usize,
}

/// The whole run and the window without the transients after the start and each jump.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct Metrics {
    /// Every sample k = 0 … N.
    #[serde(flatten)]
    pub whole: WindowMetrics,
    /// Samples outside [0, w) and (t_j, t_j + w) for each jump time t_j (w =
    /// `exclude_after_jump_s`, 0.5 s by default).
    pub excl: WindowMetrics,
}

/// Running sums of one window (Welford for mean and variance of e).
#[derive(Debug, Clone, Copy, Default)]
struct Accumulator {
    n: usize,
    mean: f64,
    m2: f64,
    sum_sq: f64,
    max: f64,
    sum_sq_axis: [f64; 2],
    sum_sq_tau: [f64; 2],
    peak_tau: [f64; 2],
}

impl Accumulator {
    fn push(&mut self, err: Vec2<f64>, e: f64, tau: Vec2<f64>) {
        self.n += 1;
        let d = e - self.mean;
        self.mean += d / self.n as f64;
        self.m2 += d * (e - self.mean);
        self.sum_sq += e * e;
        self.max = self.max.max(e);
        for j in 0..2 {
            self.sum_sq_axis[j] += err[j] * err[j];
            self.sum_sq_tau[j] += tau[j] * tau[j];
            self.peak_tau[j] = self.peak_tau[j].max(tau[j].abs());
        }
    }

    fn finish(&self) -> WindowMetrics {
        if self.n == 0 {
            return WindowMetrics::default();
        }
        let n = self.n as f64;
        let rms = |s: f64| (s / n).sqrt();
        WindowMetrics {
            rms_error_m: rms(self.sum_sq),
            variance_m2: self.m2 / n,
            max_error_m: self.max,
            mean_error_m: self.mean,
            rms_error_axis_m: [rms(self.sum_sq_axis[0]), rms(self.sum_sq_axis[1])],
            rms_torque_nm: [rms(self.sum_sq_tau[0]), rms(self.sum_sq_tau[1])],
            peak_torque_nm: self.peak_tau,
            samples: self.n,
        }
    }
}

/// Collects [`Metrics`] sample by sample.
#[derive(Debug, Clone, Default)]
pub struct MetricsCollector {
    whole: Accumulator,
    excl: Accumulator,
    jumps: Vec<f64>,
    window: f64,
}

impl MetricsCollector {
    /// A collector that leaves out [0, `window_s`) and (t_j, t_j + `window_s`) for each of
    /// `jump_times` (s) from the `excl` window.
    pub fn new(jump_times: Vec<f64>, window_s: f64) -> Self {
        MetricsCollector {
            jumps: jump_times,
            window: window_s,
            ..Self::default()
        }
    }

    /// Whether a sample at `t` (s) belongs to the `excl` window.
    pub fn in_excl_window(&self, t: f64) -> bool {
        let w = self.window;
        !(t < w || self.jumps.iter().any(|&tj| t > tj && t < tj + w))
    }

    /// Adds the sample at `t`: position error p_d − p (m) and applied torque τ (N m).
    pub fn push(&mut self, t: f64, err: Vec2<f64>, tau: Vec2<f64>) {
        self.push_with_norm(t, err, err[0].hypot(err[1]), tau);
    }

    /// [`push`](Self::push) with e = ‖p_d − p‖ (m) already computed by the caller (the
    /// simulator's error-bound check has it, as √(Δx² + Δy²)), so no second norm.
    pub fn push_with_norm(&mut self, t: f64, err: Vec2<f64>, error_m: f64, tau: Vec2<f64>) {
        self.whole.push(err, error_m, tau);
        if self.in_excl_window(t) {
            self.excl.push(err, error_m, tau);
        }
    }

    /// The statistics so far.
    pub fn finish(&self) -> Metrics {
        Metrics {
            whole: self.whole.finish(),
            excl: self.excl.finish(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn statistics_of_known_samples() {
        let mut c = MetricsCollector::new(vec![10.0], 0.5);
        let errs = [[3.0, 4.0], [0.0, 1.0], [0.0, 0.0]];
        for (k, e) in errs.iter().enumerate() {
            c.push(k as f64, *e, [1.0, -2.0 * k as f64]);
        }
        let m = c.finish();
        assert_relative_eq!(m.whole.rms_error_m, (26.0f64 / 3.0).sqrt(), epsilon = 1e-15);
        assert_relative_eq!(m.whole.variance_m2, 26.0 / 3.0 - 4.0, epsilon = 1e-12);
        assert_relative_eq!(m.whole.max_error_m, 5.0);
        assert_relative_eq!(m.whole.peak_torque_nm[1], 4.0);
        assert_eq!(m.excl.samples, 2);
    }

    #[test]
    fn windows() {
        let c = MetricsCollector::new(vec![10.0], 0.5);
        assert!(!c.in_excl_window(0.0));
        assert!(!c.in_excl_window(0.499));
        assert!(c.in_excl_window(0.5));
        assert!(c.in_excl_window(10.0));
        assert!(!c.in_excl_window(10.001));
        assert!(!c.in_excl_window(10.499));
        assert!(c.in_excl_window(10.5));
    }
}
