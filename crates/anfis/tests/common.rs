//! Shared helpers: the reference data in `tests/data/` (see each file's header).

use fuzzymap_anfis::{Dataset, EpochRecord, Observer};

pub(crate) const SINC: &str = include_str!("data/sinc_train.csv");
pub(crate) const MG_TRN: &str = include_str!("data/mg_train.csv");
pub(crate) const MG_CHK: &str = include_str!("data/mg_check.csv");
pub(crate) const SINC_CURVE: &str = include_str!("data/sinc_reference_curve.csv");
pub(crate) const MG_CURVE: &str = include_str!("data/mg_reference_curve.csv");

pub(crate) fn data(text: &str, name: &str) -> Dataset {
    Dataset::parse(text, name).unwrap()
}

/// One row of a reference curve: (epoch, trn, chk, step).
pub(crate) type CurveRow = (usize, f64, Option<f64>, f64);

pub(crate) fn curve(text: &str) -> Vec<CurveRow> {
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with("epoch"))
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            (
                f[0].parse().unwrap(),
                f[1].parse().unwrap(),
                f[2].parse().ok(),
                f[3].parse().unwrap(),
            )
        })
        .collect()
}

pub(crate) fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Asserts the first `n` epochs agree with a reference curve to `tol` (relative).
pub(crate) fn assert_curve(history: &[EpochRecord], reference: &[CurveRow], n: usize, tol: f64) {
    for (h, r) in history.iter().zip(reference).take(n) {
        assert_eq!(h.epoch, r.0);
        assert!(
            rel(h.trn_rmse, r.1) < tol,
            "epoch {}: trn {} vs {}",
            r.0,
            h.trn_rmse,
            r.1
        );
        if let (Some(c), Some(rc)) = (h.chk_rmse, r.2) {
            assert!(rel(c, rc) < tol, "epoch {}: chk {c} vs {rc}", r.0);
        }
        assert!(rel(h.step_size, r.3) < 1e-12, "epoch {}: step", r.0);
    }
}

/// Records every epoch and stops after `stop_after` epochs.
#[derive(Debug, Default)]
pub(crate) struct Recorder {
    pub(crate) seen: Vec<EpochRecord>,
    pub(crate) stop_after: Option<usize>,
}

impl Observer for Recorder {
    fn on_epoch(&mut self, record: &EpochRecord) -> fuzzymap_anfis::Control {
        self.seen.push(*record);
        match self.stop_after {
            Some(n) if self.seen.len() >= n => fuzzymap_anfis::Control::Stop,
            _ => fuzzymap_anfis::Control::Continue,
        }
    }
}
