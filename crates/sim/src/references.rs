//! The desired trajectory at every control sample of a run, evaluated once and checked before
//! the run starts.
//!
//! Performance (issue 12): [`Simulator::run`](crate::Simulator::run) used to check the
//! trajectory with [`check_trajectory`](crate::check_trajectory) (one evaluation per sample)
//! and then evaluate it again at every sample; now it evaluates each sample once, keeps the
//! values, checks them the same way and runs on them. The run sees the same bits as before.

use fuzzymap_arm::ArmParams;
use fuzzymap_control::TaskReference;

use crate::error::Result;
use crate::trajectory::{check_finite, check_radius, Trajectory};

/// p_d (m), ṗ_d (m/s), p̈_d (m/s²) at t_k = k / `rate_hz`, k = 0 … `n`, the times of a run.
///
/// Checked as [`check_trajectory`](crate::check_trajectory) checks (at the run's own times
/// instead of k · period, which may differ from them by an ulp): every value finite and
/// |l1 − l2| + margin ≤ ‖p_d‖ ≤ l1 + l2 − margin, at each sample and just after each jump
/// (t_j + 10⁻⁹ s).
///
/// # Errors
/// [`SimError::NonFiniteReference`] or [`SimError::Unreachable`] naming the first bad time.
pub(crate) fn sample_references<T: Trajectory + ?Sized>(
    trajectory: &T,
    arm: &ArmParams<f64>,
    margin_m: f64,
    rate_hz: f64,
    n: usize,
) -> Result<Vec<TaskReference<f64>>> {
    let r_min = (arm.l1 - arm.l2).abs() + margin_m;
    let r_max = arm.l1 + arm.l2 - margin_m;
    // ‖p_d‖² well inside [r_min², r_max²] (by 10⁻⁹ relative, far beyond the few ulp between
    // √(x² + y²) and `hypot`) passes without `hypot`; near a bound the test is `hypot`'s.
    let (lo2, hi2) = (
        (r_min * (1.0 + 1e-9)).powi(2),
        if r_max > 0.0 {
            (r_max * (1.0 - 1e-9)).powi(2)
        } else {
            -1.0
        },
    );
    let check = |t: f64, r: &TaskReference<f64>| -> Result<()> {
        check_finite(t, r)?;
        let r2 = r.p[0] * r.p[0] + r.p[1] * r.p[1];
        if r2 >= lo2 && r2 <= hi2 {
            return Ok(());
        }
        check_radius(t, r, r_min, r_max)
    };
    let mut refs = Vec::with_capacity(n + 1);
    for k in 0..=n {
        let t = k as f64 / rate_hz;
        let r = trajectory.reference(t);
        check(t, &r)?;
        refs.push(r);
    }
    for t in trajectory.jump_times().into_iter().map(|t| t + 1e-9) {
        check(t, &trajectory.reference(t))?;
    }
    Ok(refs)
}

/// A trajectory sampled for runs ([`Simulator::references`](crate::Simulator::references)):
/// p_d, ṗ_d, p̈_d at every control sample t_k = k / rate, checked as
/// [`check_trajectory`](crate::check_trajectory) checks a trajectory, with the jump times
/// inside the run, for the settings that sampled it.
/// [`Simulator::run_on`](crate::Simulator::run_on) runs on it, so that the runs of a sweep
/// that share one trajectory and rate sample it once (performance, issue 12: 20,001
/// evaluations of Eq. 19 and their checks, about 7 % of a run).
#[derive(Debug, Clone, PartialEq)]
pub struct References {
    /// The samples, k = 0 … N.
    pub(crate) samples: Vec<TaskReference<f64>>,
    /// Jump times before the run's end, s.
    pub(crate) jumps: Vec<f64>,
    /// What the samples and their check depend on besides the trajectory.
    pub(crate) basis: SamplingBasis,
}

/// The settings a [`References`] was sampled and checked for (compared bit for bit).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct SamplingBasis {
    /// Control rate, Hz.
    pub(crate) rate_hz: f64,
    /// Singularity margin, m.
    pub(crate) margin_m: f64,
    /// The plant's l1 and l2, m.
    pub(crate) lengths_m: [f64; 2],
    /// The configured run length, s (`None`: the trajectory's).
    pub(crate) duration_s: Option<f64>,
}

impl References {
    /// The number of samples N + 1.
    pub fn len(&self) -> usize {
        self.samples.len()
    }

    /// Whether there is no sample (never, for a sampled trajectory).
    pub fn is_empty(&self) -> bool {
        self.samples.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{check_trajectory, Circle, Eq19};

    #[test]
    fn the_samples_are_the_trajectory_at_the_run_times_bit_for_bit() {
        let arm = ArmParams::table1();
        let refs = sample_references(&Eq19::paper(), &arm, 0.01, 1000.0, 20_000).unwrap();
        assert_eq!(refs.len(), 20_001);
        for k in [0, 1, 3, 999, 10_000, 13_337, 20_000] {
            let want = Eq19::paper().reference(k as f64 / 1000.0);
            assert_eq!(format!("{:?}", refs[k]), format!("{want:?}"), "k = {k}");
        }
    }

    #[test]
    fn an_unreachable_trajectory_is_refused_as_check_trajectory_refuses_it() {
        let arm = ArmParams::table1();
        // A circle reaching past l1 + l2 − margin.
        let c = Circle::new([0.0, 0.0], arm.l1 + arm.l2, 1.0, 0.0, 2.0).unwrap();
        let got = sample_references(&c, &arm, 0.01, 1000.0, 2000).unwrap_err();
        let want = check_trajectory(&c, &arm, 0.01, 1e-3, 2.0).unwrap_err();
        assert_eq!(got.to_string(), want.to_string());
    }

    #[test]
    fn at_the_bound_the_test_is_check_trajectorys() {
        let arm = ArmParams::table1();
        let r_max = arm.l1 + arm.l2 - 0.01;
        for ulps in -3_i64..=3 {
            let radius = f64::from_bits((r_max.to_bits() as i64 + ulps) as u64);
            let c = Circle::new([0.0, 0.0], radius, 1.0, 0.3, 1.0).unwrap();
            let got = sample_references(&c, &arm, 0.01, 1000.0, 1000).map(|_| ());
            let want = check_trajectory(&c, &arm, 0.01, 1e-3, 1.0);
            assert_eq!(format!("{got:?}"), format!("{want:?}"), "{ulps}");
        }
    }
}
