//! Loading an experiment for a URDF arm: the TOML read once, the URDF read and cut into a
//! chain once (to count and name its joints and catch every URDF error at load), the task and
//! the trajectory checked against the joint count.

use std::path::Path;

use fuzzymap_chain::{ChainError, ChainSpec, JointDrive, UrdfChain};
use fuzzymap_control::Gains;

use super::raw::{
    RawChainControllers, RawChainExperiment, RawChainSimulation, RawDrive, RawTask,
    RawTaskTrajectory,
};
use super::{ChainExperiment, ChainGains, ChainSimSettings, TaskKind, TaskPath};
use crate::budget;
use crate::error::{ExperimentError, Result};
use crate::raw::RawGains;
use crate::tomlerr;

/// Joint counts N the n-joint path is compiled for (each a monomorphised `Chain<f64, N>`).
pub const SUPPORTED_JOINTS: [usize; 2] = [3, 6];

/// Is this experiment text one for a URDF arm (`[arm]` has a `urdf` key)?
pub fn is_chain_experiment(text: &str) -> bool {
    text.parse::<toml::Table>().is_ok_and(|t| {
        t.get("arm")
            .and_then(|a| a.as_table())
            .is_some_and(|a| a.contains_key("urdf"))
    })
}

/// Loads an experiment file for a URDF arm.
///
/// # Errors
/// An unreadable file, and those of [`parse_chain`].
pub fn load_chain(path: &Path) -> Result<ChainExperiment> {
    let text = std::fs::read_to_string(path).map_err(|cause| ExperimentError::Read {
        path: path.to_path_buf(),
        cause,
    })?;
    parse_chain(&text, &path.display().to_string(), path.parent())
}

/// Parses and validates an experiment text for a URDF arm; `base` resolves the URDF path.
///
/// # Errors
/// TOML and type errors and unknown keys (key, line, column); a URDF that cannot be read or
/// cut into a chain (unsupported joint, unknown tool link, unknown locked joint, …: file, line,
/// name); a joint count not in [`SUPPORTED_JOINTS`]; a task dimension other than the joint
/// count (a redundant arm); missing gains; a trajectory of the wrong dimension or invalid.
/// Every message is prefixed by the experiment file.
pub fn parse_chain(text: &str, source: &str, base: Option<&Path>) -> Result<ChainExperiment> {
    let in_file = |cause: ExperimentError| ExperimentError::InFile {
        file: source.to_string(),
        cause: Box::new(cause),
    };
    let raw: RawChainExperiment = tomlerr::from_toml(text, source)?;
    validate(raw, source, base).map_err(in_file)
}

fn task(t: RawTask) -> TaskKind {
    match t {
        RawTask::Position => TaskKind::Position,
        RawTask::Planar => TaskKind::Planar,
        RawTask::Pose => TaskKind::Pose,
    }
}

fn drive(joint: &str, d: RawDrive) -> Result<JointDrive<f64>> {
    let ideal = JointDrive::<f64>::default();
    let out = JointDrive {
        rotor_inertia: d.rotor_inertia_kg_m2.unwrap_or(ideal.rotor_inertia),
        gear_ratio: d.gear_ratio.unwrap_or(ideal.gear_ratio),
        viscous: d.viscous_nm_s_rad.unwrap_or(ideal.viscous),
        coulomb: d.coulomb_nm.unwrap_or(ideal.coulomb),
    };
    for (key, v, positive) in [
        ("rotor_inertia_kg_m2", out.rotor_inertia, false),
        ("gear_ratio", out.gear_ratio, true),
        ("viscous_nm_s_rad", out.viscous, false),
        ("coulomb_nm", out.coulomb, false),
    ] {
        let ok = v.is_finite() && if positive { v > 0.0 } else { v >= 0.0 };
        if !ok {
            return Err(ExperimentError::invalid(
                format!("arm.drives.{joint}.{key}"),
                v,
                if positive {
                    "a finite number > 0"
                } else {
                    "a finite number ≥ 0"
                },
            ));
        }
    }
    Ok(out)
}

/// The moving joints of the chain `spec` cuts out of the URDF (any URDF error on the way).
fn joint_names(text: &str, file: &str, spec: &ChainSpec) -> Result<Vec<String>> {
    match UrdfChain::<f64, 1>::from_str_named(text, file, spec) {
        Ok(c) => Ok(c.joint_names),
        Err(ChainError::JointCount { joints, found, .. }) => {
            let names: Vec<String> = joints.split(", ").map(str::to_string).collect();
            debug_assert_eq!(names.len(), found);
            Ok(names)
        }
        Err(e) => Err(e.into()),
    }
}

fn gains(raw: Option<RawChainControllers>) -> Result<ChainGains> {
    let raw = raw.unwrap_or_default();
    let need = |name: &str, g: Option<RawGains>| -> Result<Gains<f64>> {
        let missing = |part: &str| {
            ExperimentError::invalid(
                format!("controllers.{name}.{part}"),
                "missing",
                "a gain > 0 (an n-joint arm has no default gains: choose them for the arm \
                 and say why in a comment)",
            )
        };
        let g = g.ok_or_else(|| missing("kp"))?;
        let out = Gains {
            kp: g.kp.ok_or_else(|| missing("kp"))?,
            kd: g.kd.ok_or_else(|| missing("kd"))?,
        };
        out.validate().map_err(|e| {
            ExperimentError::invalid(format!("controllers.{name}"), e, "finite gains > 0")
        })?;
        Ok(out)
    };
    let mbt = need("mbt", raw.mbt)?;
    Ok(ChainGains {
        pd: need("pd", raw.pd)?,
        full: need("full", raw.full)?,
        fmt: match raw.fmt {
            Some(g) => need("fmt", Some(g))?,
            None => mbt,
        },
        mbt,
    })
}

fn path(raw: RawTaskTrajectory) -> TaskPath {
    match raw {
        RawTaskTrajectory::Circle {
            center,
            plane,
            radius_m,
            period_s,
            phase_rad,
            duration_s,
        } => TaskPath::Circle {
            center,
            plane,
            radius_m,
            period_s,
            phase_rad: phase_rad.unwrap_or(0.0),
            duration_s,
        },
        RawTaskTrajectory::Line {
            start,
            end,
            move_time_s,
            duration_s,
        } => TaskPath::Line {
            start,
            end,
            move_time_s,
            duration_s: duration_s.unwrap_or(move_time_s),
        },
        RawTaskTrajectory::Waypoints { points } => TaskPath::Waypoints {
            points: points
                .into_iter()
                .map(|row| {
                    (
                        row.first().copied().unwrap_or(f64::NAN),
                        row.iter().skip(1).copied().collect(),
                    )
                })
                .collect(),
        },
    }
}

fn positive(key: &str, v: f64) -> Result<f64> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(ExperimentError::invalid(key, v, "a finite number > 0"))
    }
}

fn sim_settings(
    raw: Option<RawChainSimulation>,
    path: &TaskPath,
    n: usize,
) -> Result<ChainSimSettings> {
    let raw = raw.unwrap_or_default();
    let control_rate_hz = positive(
        "simulation.control_rate_hz",
        raw.control_rate_hz.unwrap_or(1000.0),
    )?;
    let substeps = raw.substeps.unwrap_or(10);
    if substeps == 0 {
        return Err(ExperimentError::invalid(
            "simulation.substeps",
            0,
            "an integer ≥ 1",
        ));
    }
    let duration_s = positive(
        "simulation.duration_s",
        raw.duration_s.unwrap_or(path.duration_s()),
    )?;
    budget::check_run(
        "simulation.duration_s",
        duration_s,
        control_rate_hz,
        substeps,
    )?;
    let initial_q_guess = raw.initial_q_guess_rad.unwrap_or_else(|| vec![0.0; n]);
    if initial_q_guess.len() != n || initial_q_guess.iter().any(|v| !v.is_finite()) {
        return Err(ExperimentError::invalid(
            "simulation.initial_q_guess_rad",
            format!("{:?}", initial_q_guess),
            format!("{n} finite numbers, one per moving joint"),
        ));
    }
    Ok(ChainSimSettings {
        control_rate_hz,
        substeps,
        duration_s,
        error_bound_m: positive("simulation.error_bound_m", raw.error_bound_m.unwrap_or(0.1))?,
        initial_q_guess,
        max_condition: positive(
            "simulation.max_condition",
            raw.max_condition.unwrap_or(100.0),
        )?,
    })
}

fn validate(raw: RawChainExperiment, source: &str, base: Option<&Path>) -> Result<ChainExperiment> {
    let arm = raw.arm;
    let urdf = base.map_or_else(|| Path::new(&arm.urdf).to_path_buf(), |b| b.join(&arm.urdf));
    let urdf_text = std::fs::read_to_string(&urdf).map_err(|cause| {
        ExperimentError::Read {
            path: urdf.clone(),
            cause,
        }
        .context("arm.urdf")
    })?;
    let mut spec = ChainSpec::new(&arm.tool);
    if let Some(g) = arm.gravity {
        if g.iter().any(|v| !v.is_finite()) {
            return Err(ExperimentError::invalid(
                "arm.gravity",
                format!("{g:?}"),
                "finite m/s²",
            ));
        }
        spec = spec.with_gravity(g);
    }
    for (name, v) in arm.locked.unwrap_or_default() {
        if !v.is_finite() {
            return Err(ExperimentError::invalid(
                format!("arm.locked.{name}"),
                v,
                "a finite position, rad or m",
            ));
        }
        spec = spec.lock(&name, v);
    }
    for (name, d) in arm.drives.unwrap_or_default() {
        spec = spec.drive(&name, drive(&name, d)?);
    }
    let file = urdf.display().to_string();
    let names = joint_names(&urdf_text, &file, &spec)?;
    let task = task(arm.task);
    let (n, m) = (names.len(), task.dimension());
    if n != m {
        return Err(ExperimentError::invalid(
            "arm.task",
            format!(
                "\"{}\" ({m} coordinates) for {n} moving joints ({})",
                task.name(),
                names.join(", ")
            ),
            format!(
                "a task of {n} coordinates (a square task Jacobian): PD+MBT and PD+FMT need J⁻¹, \
                 and no null-space term is implemented for a redundant arm; lock {} joint(s) \
                 in `arm.locked`",
                n.saturating_sub(m)
            ),
        ));
    }
    if !SUPPORTED_JOINTS.contains(&n) {
        return Err(ExperimentError::invalid(
            "arm.urdf",
            format!("{n} moving joints ({})", names.join(", ")),
            format!("one of {SUPPORTED_JOINTS:?} moving joints (the counts the n-joint simulator is compiled for)"),
        ));
    }
    let trajectory = path(raw.trajectory);
    check_model(&names, &urdf_text, &file, &spec, task)?;
    trajectory.check_dim(m, &task.coordinate_names().join(", "))?;
    let sim = sim_settings(raw.simulation, &trajectory, n)?;
    let gains = gains(raw.controllers)?;
    let mapping = super::mapping::map_settings(raw.mapping, n, task)?;
    let settings = vec![
        ("urdf".to_string(), file),
        ("tool".to_string(), spec.tool.clone()),
        ("joints".to_string(), names.join(", ")),
        (
            "task".to_string(),
            format!("{} ({})", task.name(), task.coordinate_names().join(", ")),
        ),
        ("trajectory".to_string(), trajectory.description()),
    ];
    Ok(ChainExperiment {
        source: source.to_string(),
        urdf,
        urdf_text,
        spec,
        task,
        joint_names: names,
        gains,
        trajectory,
        sim,
        mapping,
        settings,
    })
}

/// Builds the task model once for the joint count, so that a task the chain cannot serve
/// (a planar task on non-vertical axes) is refused at load.
fn check_model(
    names: &[String],
    text: &str,
    file: &str,
    spec: &ChainSpec,
    task: TaskKind,
) -> Result<()> {
    fn build<const N: usize>(
        text: &str,
        file: &str,
        spec: &ChainSpec,
        task: TaskKind,
    ) -> Result<()> {
        let chain = UrdfChain::<f64, N>::from_str_named(text, file, spec)?.chain;
        fuzzymap_manipulator::TaskChain::<f64, N, N>::new(chain, task)
            .map(|_| ())
            .map_err(|e| {
                ExperimentError::invalid("arm.task", format!("\"{}\"", task.name()), e.to_string())
            })
    }
    match names.len() {
        3 => build::<3>(text, file, spec, task),
        6 => build::<6>(text, file, spec, task),
        _ => Ok(()),
    }
}
