//! The simulation part of `reproduce`: one closed-loop run per controller, recorded for the
//! report and logged as CSV.

use anyhow::{Context, Result};
use fuzzymap_arm::Arm;
use fuzzymap_control::Controller;
use fuzzymap_experiment::ControllerId;
use fuzzymap_report::{ArmPose, ControllerRun, TimeSeries};
use fuzzymap_sim::{CsvLog, Recording, RunOutput, Simulator, Trajectory};

/// One finished run.
#[derive(Debug)]
pub(super) struct Run {
    /// The controller.
    pub(super) id: ControllerId,
    /// Its key (`pd`, …): the directory and JSON key.
    pub(super) name: &'static str,
    /// Metrics and final state.
    pub(super) output: RunOutput,
    /// Every sample.
    pub(super) recording: Recording,
    /// `log.csv`, already formatted.
    pub(super) csv: Vec<u8>,
}

/// Simulates `controller` on `trajectory`, keeping every sample and the CSV log.
///
/// # Errors
/// The simulator's (unreachable trajectory, non-finite state, error bound, controller error).
pub(super) fn simulate(
    sim: &Simulator,
    trajectory: &(dyn Trajectory + Sync),
    id: ControllerId,
    controller: &mut dyn Controller<f64>,
) -> Result<Run> {
    let name = id.key();
    let mut obs = (Recording::default(), CsvLog::new(Vec::new())?);
    let output = sim
        .run(controller, trajectory, &mut obs)
        .with_context(|| format!("simulating {name}"))?;
    let (recording, log) = obs;
    Ok(Run {
        id,
        name,
        output,
        recording,
        csv: log.finish()?,
    })
}

/// The report's view of a run; `ideal`: the same controllers on the ideal plant, if run (the
/// one of `run`'s controller gives [`ControllerRun::ideal`]).
pub(super) fn controller_run(run: &Run, ideal: Option<&[Run]>) -> ControllerRun {
    let mut s = TimeSeries::default();
    for k in &run.recording.samples {
        s.t.push(k.t);
        s.e.push(k.error_m);
        s.x.push(k.p[0]);
        s.y.push(k.p[1]);
        s.xd.push(k.reference.p[0]);
        s.yd.push(k.reference.p[1]);
        s.tau1.push(k.tau[0]);
        s.tau2.push(k.tau[1]);
    }
    let f = super::context::controller(run.id);
    ControllerRun {
        name: run.name.into(),
        role: f.role,
        label: f.label.into(),
        short_label: f.short_label.into(),
        tag: f.tag.into(),
        paper: f.paper,
        series: s,
        whole: run.output.metrics.whole,
        excl: run.output.metrics.excl,
        ideal: ideal
            .and_then(|runs| runs.iter().find(|r| r.id == run.id))
            .map(|r| r.output.metrics.whole),
    }
}

/// The summary.json entry of a run: the metric keys of the issue, `excl` for the window
/// without the jumps.
pub(super) fn metrics_json(run: &Run) -> serde_json::Value {
    let w = |m: &fuzzymap_sim::WindowMetrics| {
        serde_json::json!({
            "rms_error_m": m.rms_error_m,
            "variance_m2": m.variance_m2,
            "max_error_m": m.max_error_m,
            "rms_torque_nm": m.rms_torque_nm,
            "peak_torque_nm": m.peak_torque_nm,
        })
    };
    let mut v = w(&run.output.metrics.whole);
    if let Some(o) = v.as_object_mut() {
        o.insert("excl".into(), w(&run.output.metrics.excl));
    }
    v
}

/// The arm at the recorded samples nearest to `times` (s), from the true joint angles.
pub(super) fn poses(arm: &Arm<f64>, rec: &Recording, times: &[f64]) -> Vec<ArmPose> {
    let l1 = arm.params().l1;
    times
        .iter()
        .filter_map(|&t| {
            let k = rec.samples.partition_point(|s| s.t < t);
            let s = rec.samples.get(k).or(rec.samples.last())?;
            let q1 = s.state.q[0];
            Some(ArmPose {
                t: s.t,
                elbow: (l1 * q1.cos(), l1 * q1.sin()),
                tip: (s.p[0], s.p[1]),
            })
        })
        .collect()
}
