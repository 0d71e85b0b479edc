//! The `summary.json` of one simulated run: what `fuzzymap simulate` writes and what the
//! Python binding's `simulate` returns as `metrics` (one builder, so the two are the same JSON).

use fuzzymap_sim::RunOutput;
use serde_json::{Map, Value};

use crate::ids::ControllerId;
use crate::load::Experiment;

/// The summary of `kind`'s run `out` in `exp`: the metrics (issue 5's keys: `whole`, `excl`
/// for the window without the trajectory's jumps, each with `rms_error_m` m, `variance_m2`
/// m², `max_error_m` m, `rms_torque_nm` N m, …), `controller` (its key), `t_end_s` (s),
/// `experiment_source` and `experiment` (the settings as text).
///
/// # Errors
/// A metric that serde_json cannot represent (never for finite metrics).
pub fn run_summary(
    kind: ControllerId,
    exp: &Experiment,
    out: &RunOutput,
) -> serde_json::Result<Value> {
    let mut v = serde_json::to_value(out.metrics)?;
    let settings: Map<String, Value> = exp
        .settings
        .iter()
        .map(|(k, s)| (k.clone(), Value::String(s.clone())))
        .collect();
    if let Some(o) = v.as_object_mut() {
        o.insert("controller".into(), kind.key().into());
        o.insert("t_end_s".into(), out.t_end.into());
        o.insert("experiment_source".into(), exp.source.clone().into());
        o.insert("experiment".into(), Value::Object(settings));
    }
    Ok(v)
}
