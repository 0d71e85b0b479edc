//! `fuzzymap reproduce --experiment FILE` for an arm read from URDF (issue 14 item 5): the
//! joint count chosen at run time is dispatched to a monomorphised N, every controller is
//! simulated by the n-joint loop on its own thread, and `summary.json`, one `log.csv` per
//! controller and the n-joint report are written atomically (fuzzymap-output's rules).

use std::path::Path;

use anyhow::{bail, Context, Result};
use fuzzymap_experiment::chain::{
    load_chain, position_coordinates, ChainExperiment, NdControllerId, SUPPORTED_JOINTS,
};
use fuzzymap_output::OutputDir;
use fuzzymap_report::{render_nd, NdReport, NdReportData, NdRun};
use fuzzymap_sim::{
    condition_along, start_on, NdConfig, NdCsvLog, NdRecording, NdRunOutput, NdSimulator,
    PathConditioning, TaskTrajectory,
};
use serde_json::{json, Value};

use crate::stdio::{out, outln};

/// Sampling of the desired path for the conditioning check, s.
const PATH_STEP_S: f64 = 0.01;
/// The start window the `excl` metrics leave out, s.
const EXCLUDE_START_S: f64 = 0.5;

/// One controller's run.
struct Done<const N: usize> {
    id: NdControllerId,
    label: &'static str,
    output: NdRunOutput<N, N>,
    recording: NdRecording<N, N>,
    csv: Vec<u8>,
}

/// Runs the n-joint experiment `path` into `out`; returns `summary.json`.
///
/// # Errors
/// A bad experiment or URDF, an unreachable or ill-conditioned path, a failed run, an output
/// directory that cannot be claimed or written.
pub(crate) fn run(path: &Path, out: &Path, print: bool) -> Result<Value> {
    let exp = load_chain(path)?;
    fuzzymap_output::check_distinct(&[out], &[path])?;
    match exp.joints() {
        3 => run_n::<3>(&exp, out, print),
        6 => run_n::<6>(&exp, out, print),
        n => bail!(
            "{}: {n} moving joints: expected one of {SUPPORTED_JOINTS:?}",
            exp.source
        ),
    }
}

fn run_n<const N: usize>(exp: &ChainExperiment, out: &Path, print: bool) -> Result<Value> {
    let out_dir = OutputDir::claim(out, "reproduce")?;
    let model = exp.model::<N>()?;
    let trajectory = exp.trajectory.build::<N>()?;
    let guess: [f64; N] = exp
        .sim
        .initial_q_guess
        .as_slice()
        .try_into()
        .context("simulation.initial_q_guess_rad")?;
    let start = start_on(&model, &*trajectory, &guess).context("the start of the trajectory")?;
    let conditioning = condition_along(
        &model,
        &*trajectory,
        &start.q,
        PATH_STEP_S,
        exp.sim.duration_s,
        exp.sim.max_condition,
    )
    .context("following the trajectory by inverse kinematics")?;
    let config = NdConfig {
        control_rate_hz: exp.sim.control_rate_hz,
        substeps: exp.sim.substeps,
        duration_s: exp.sim.duration_s,
        error_bound_m: exp.sim.error_bound_m,
        position_coordinates: position_coordinates(exp.task),
        exclude_start_s: EXCLUDE_START_S,
    };
    let sim = NdSimulator::new(model.clone(), config)?;
    let coordinates = exp.task.coordinate_names();
    let mut controllers = exp.controllers::<N>()?;
    let gravity = exp.gravity_acts::<N>()?;
    let states = path_states(&model, &*trajectory, &start.q, exp.sim.duration_s)?;
    let mut facts_fmt = Vec::new();
    let mut map_errors = fuzzymap_report::NdMapErrors::default();
    let mut map_tables = None;
    let mut report_tables = fuzzymap_report::NdMapTables::default();
    match super::nd_fmt::pd_fmt(exp, &model, &states, FMT_PATH_STEP_S, gravity) {
        Ok(fmt) => {
            controllers.push((NdControllerId::Fmt, fmt.law));
            facts_fmt = fmt.facts;
            map_errors = fmt.along;
            map_tables = Some(fmt.tables);
            report_tables = fmt.report_tables;
            if let (true, Some(f)) = (print, fmt.margin_failure) {
                outln!("WARNING: {f}");
            }
        }
        Err(e) => facts_fmt.push(format!("PD+FMT not simulated: its maps failed: {e}.")),
    }
    let traj: &(dyn TaskTrajectory<N> + Send + Sync) = &*trajectory;
    let done: Vec<Done<N>> = std::thread::scope(|scope| {
        let handles: Vec<_> = controllers
            .into_iter()
            .map(|(id, mut c)| {
                let sim = &sim;
                scope.spawn(move || -> Result<Done<N>> {
                    let mut log = NdCsvLog::new(Vec::new(), N, coordinates)?;
                    let mut recording = NdRecording::default();
                    let output = sim
                        .run(&mut *c, traj, start, &mut (&mut log, &mut recording))
                        .with_context(|| format!("simulating {}", id.info().label_for(gravity)))?;
                    Ok(Done {
                        id,
                        label: id.info().label_for(gravity),
                        output,
                        recording,
                        csv: log.finish()?,
                    })
                })
            })
            .collect();
        handles
            .into_iter()
            .map(|h| {
                h.join()
                    .map_err(|_| anyhow::anyhow!("a simulation thread panicked"))?
            })
            .collect::<Result<Vec<_>>>()
    })?;
    let mut data = report_data(exp, &conditioning, &start.q, &done);
    data.notes = facts_fmt;
    data.map_errors = map_errors;
    data.map_tables = report_tables;
    let report = render_nd(&data)?;
    let summary = summary(exp, &conditioning, &start, &done);
    write(out_dir, &summary, map_tables.as_ref(), &done, &report)?;
    if print {
        print_results(exp, &conditioning, &report, out)?;
    }
    Ok(summary)
}

/// The spacing of the path's joint states (PD+FMT's training box, its errors along the path), s.
const FMT_PATH_STEP_S: f64 = 0.05;

/// The joint states along the path every [`FMT_PATH_STEP_S`], by inverse kinematics from `q0` (the training
/// box of PD+FMT's maps covers them).
fn path_states<const N: usize>(
    model: &fuzzymap_manipulator::TaskChain<f64, N, N>,
    trajectory: &(dyn TaskTrajectory<N> + Send + Sync),
    q0: &[f64; N],
    duration: f64,
) -> Result<Vec<Vec<f64>>> {
    let steps = (duration / FMT_PATH_STEP_S).round() as usize;
    let mut q = *q0;
    let mut out = Vec::with_capacity(steps + 1);
    for k in 0..=steps {
        let t = (k as f64 * FMT_PATH_STEP_S).min(duration);
        q = fuzzymap_sim::inverse_kinematics(model, &trajectory.point(t).p, &q, t)?;
        out.push(q.to_vec());
    }
    Ok(out)
}

fn conditioning_facts(exp: &ChainExperiment, c: &PathConditioning, q0: &[f64]) -> Vec<String> {
    let q0: Vec<String> = q0.iter().map(|v| format!("{v:.6}")).collect();
    let ranges: Vec<String> = exp
        .joint_names
        .iter()
        .zip(&c.joint_range)
        .map(|(n, (a, b))| format!("{n} [{a:.3}, {b:.3}]"))
        .collect();
    vec![
        format!(
            "Along the path ({} points, every {} s, by inverse kinematics): min |det J| = {:.4e} \
             at t = {:.2} s, max condition number of J = {:.2} at t = {:.2} s (limit {}).",
            c.points,
            PATH_STEP_S,
            c.min_abs_det,
            c.t_min_det,
            c.max_condition,
            c.t_max_condition,
            exp.sim.max_condition
        ),
        format!(
            "Task inertia Λ = J⁻ᵀ B J⁻¹ along the path: eigenvalues in [{:.4}, {:.4}] (kg, or \
             kg m² on an angle row); PD+MBT's kd = {} N s/m gives kd·Ts/Λ_min = {:.3} \
             (the sampled loop needs it well below 2).",
            c.task_inertia_eig.0,
            c.task_inertia_eig.1,
            exp.gains.mbt.kd,
            exp.gains.mbt.kd / exp.sim.control_rate_hz / c.task_inertia_eig.0
        ),
        format!(
            "The runs start on the reference: q0 = IK(p_d(0)) = [{}] rad, q̇0 = J⁻¹ ṗ_d(0).",
            q0.join(", ")
        ),
        format!("Joint ranges along the path (rad): {}.", ranges.join(", ")),
    ]
}

fn report_data<const N: usize>(
    exp: &ChainExperiment,
    c: &PathConditioning,
    q0: &[f64; N],
    done: &[Done<N>],
) -> NdReportData {
    let runs = done
        .iter()
        .map(|d| {
            let s = &d.recording.samples;
            let m = &d.output.metrics;
            NdRun {
                key: d.id.info().key.into(),
                label: d.label.into(),
                t: s.iter().map(|s| s.t).collect(),
                error_m: s.iter().map(|s| s.error_m).collect(),
                coordinate_error: (0..N)
                    .map(|i| s.iter().map(|s| s.task_error[i]).collect())
                    .collect(),
                tau: (0..N)
                    .map(|j| s.iter().map(|s| s.tau[j]).collect())
                    .collect(),
                rms_error_m: m.whole.rms_error_m,
                max_error_m: m.whole.max_error_m,
                variance_m2: m.whole.variance_m2,
                rms_error_excl_m: m.excl.rms_error_m,
                rms_per_coordinate: m.whole.rms_per_coordinate.clone(),
                max_per_coordinate: m.whole.max_per_coordinate.clone(),
                rms_torque_nm: m.whole.rms_torque_nm.clone(),
                peak_torque_nm: m.whole.peak_torque_nm.clone(),
            }
        })
        .collect();
    let name = exp
        .urdf
        .file_stem()
        .map_or_else(String::new, |s| s.to_string_lossy().into_owned());
    NdReportData {
        title: format!("fuzzymap — {name}: the paper's controllers on a {N}-joint arm"),
        settings: core::iter::once(("experiment file".to_owned(), exp.source.clone()))
            .chain(exp.settings.iter().cloned())
            .collect(),
        joint_names: exp.joint_names.clone(),
        coordinate_names: exp
            .task
            .coordinate_names()
            .iter()
            .map(|s| s.to_string())
            .collect(),
        position_coordinates: position_coordinates(exp.task),
        facts: conditioning_facts(exp, c, q0),
        runs,
        notes: Vec::new(),
        map_errors: fuzzymap_report::NdMapErrors::default(),
        map_tables: fuzzymap_report::NdMapTables::default(),
    }
}

fn summary<const N: usize>(
    exp: &ChainExperiment,
    c: &PathConditioning,
    start: &fuzzymap_control::JointState<f64, N>,
    done: &[Done<N>],
) -> Value {
    let mut experiment: serde_json::Map<String, Value> = exp
        .settings
        .iter()
        .map(|(k, v)| (k.clone(), Value::String(v.clone())))
        .collect();
    experiment.insert("source".into(), Value::String(exp.source.clone()));
    let controllers: serde_json::Map<String, Value> = done
        .iter()
        .map(|d| {
            let info = d.id.info();
            (
                info.key.to_string(),
                json!({
                    "label": d.label,
                    "samples": d.output.samples,
                    "t_end_s": d.output.t_end,
                    "whole": d.output.metrics.whole,
                    "excl": d.output.metrics.excl,
                }),
            )
        })
        .collect();
    json!({
        "experiment": experiment,
        "joints": exp.joint_names,
        "task_coordinates": exp.task.coordinate_names(),
        "initial_state": { "q_rad": start.q.to_vec(), "qd_rad_s": start.qd.to_vec() },
        "conditioning": c,
        "controllers": controllers,
    })
}

fn write<const N: usize>(
    mut out: OutputDir,
    summary: &Value,
    map_tables: Option<&Value>,
    done: &[Done<N>],
    report: &NdReport,
) -> Result<()> {
    let text = serde_json::to_string_pretty(summary)?;
    out.write("summary.json", (text + "\n").as_bytes())?;
    if let Some(t) = map_tables {
        let text = serde_json::to_string_pretty(t)?;
        out.write("fmt/maps.json", (text + "\n").as_bytes())?;
    }
    for d in done {
        out.write(Path::new(d.id.info().key).join("log.csv"), &d.csv)?;
    }
    out.write("report.html", report.html.as_bytes())?;
    out.write("report.md", report.markdown.as_bytes())?;
    out.commit()?;
    Ok(())
}

fn print_results(
    exp: &ChainExperiment,
    c: &PathConditioning,
    report: &NdReport,
    dir: &Path,
) -> Result<()> {
    outln!(
        "{}: {} joints ({}), task {} ({})",
        exp.source,
        exp.joints(),
        exp.joint_names.join(", "),
        exp.task.name(),
        exp.task.coordinate_names().join(", ")
    );
    outln!(
        "Along the path: min |det J| = {:.4e} (t = {:.2} s), max condition number {:.2} \
         (t = {:.2} s), task inertia eigenvalues [{:.4}, {:.4}]\n",
        c.min_abs_det,
        c.t_min_det,
        c.max_condition,
        c.t_max_condition,
        c.task_inertia_eig.0,
        c.task_inertia_eig.1
    );
    out!("{}", report.results_markdown);
    outln!(
        "Wrote {0}/report.html, {0}/report.md, {0}/summary.json and the logs.",
        dir.display()
    );
    Ok(())
}
