//! What `reproduce` runs: arm, maps' configuration, simulator, trajectory and controllers.

use anyhow::{bail, Context, Result};
use fuzzymap_arm::{Arm, ArmParams};
use fuzzymap_control::{
    Controller, FmtMaps, FullModel, Gains, Pd, PdFmt, PdFmtStructured, PdMbt, StructuredMaps,
};
use fuzzymap_fis::Evaluator;
use fuzzymap_mapping::{MapSet, MappingConfig, TrainedSetup};
use fuzzymap_sim::{Eq19, Plant, SimConfig, Simulator, Trajectory};

/// The experiment, validated.
pub(super) struct Setup {
    /// The arm the controllers know (Table 1).
    pub(super) arm: ArmParams<f64>,
    /// The fuzzy maps' configuration (Tables 3–5 and the extra setups).
    pub(super) mapping: MappingConfig,
    /// Plant and simulation settings.
    pub(super) sim: Simulator,
    /// The desired trajectory (Eq. 19).
    pub(super) trajectory: Box<dyn Trajectory + Sync>,
    /// PD gains (Table 2).
    pub(super) pd: Gains<f64>,
    /// PD+MBT / PD+FMT / full gains (Table 2).
    pub(super) mbt: Gains<f64>,
    /// The settings, for the report and summary.json.
    pub(super) settings: Vec<(String, String)>,
}

impl core::fmt::Debug for Setup {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Setup")
            .field("settings", &self.settings)
            .finish_non_exhaustive()
    }
}

/// The experiment of `path` (None: the paper's).
///
/// # Errors
/// An unreadable or invalid experiment.
pub(super) fn load(path: Option<&std::path::Path>) -> Result<Setup> {
    if let Some(p) = path {
        bail!(
            "{}: experiment files are not supported by this build of `reproduce` yet",
            p.display()
        );
    }
    let arm = ArmParams::table1();
    let mapping = MappingConfig::default();
    let config = SimConfig::default();
    let sim = Simulator::new(config, Plant::new(arm)?)?;
    let trajectory: Box<dyn Trajectory + Sync> = Box::new(Eq19::paper());
    let (pd, mbt) = (Gains::pd_table2(), Gains::mbt_table2());
    let settings = settings(&config, trajectory.duration(), &pd, &mbt, &mapping);
    Ok(Setup {
        arm,
        mapping,
        sim,
        trajectory,
        pd,
        mbt,
        settings,
    })
}

fn settings(
    c: &SimConfig,
    duration: f64,
    pd: &Gains<f64>,
    mbt: &Gains<f64>,
    m: &MappingConfig,
) -> Vec<(String, String)> {
    let d = &m.domain;
    vec![
        (
            "arm".into(),
            "Table 1 (rotor inertia reflected on each joint's diagonal)".into(),
        ),
        (
            "trajectory".into(),
            format!("Eq. 19 as printed, {duration} s"),
        ),
        (
            "control rate".into(),
            format!("{} Hz, zero-order hold", c.control_rate_hz),
        ),
        (
            "integration".into(),
            format!("RK4, {} substeps per period", c.substeps),
        ),
        (
            "start".into(),
            "at rest at the inverse kinematics of p_d(0), elbow q2 > 0".into(),
        ),
        ("PD gains".into(), format!("kp = {}, kd = {}", pd.kp, pd.kd)),
        (
            "PD+MBT / PD+FMT / full gains".into(),
            format!("kp = {}, kd = {}", mbt.kp, mbt.kd),
        ),
        (
            "metrics window".into(),
            format!(
                "whole run, and without {} s after each jump",
                c.exclude_after_jump_s
            ),
        ),
        (
            "mapping domain".into(),
            format!(
                "angle {}–{}°, radius {}–{} m; training grid {:?}, checking grid {:?}",
                d.angle_min_deg,
                d.angle_max_deg,
                d.radius_min_m,
                d.radius_max_m,
                d.train_points,
                d.eval_points
            ),
        ),
        (
            "sensor".into(),
            "ideal (no delay, quantisation, filter or noise)".into(),
        ),
    ]
}

fn evaluators(s: &TrainedSetup, names: &[&str]) -> Result<Vec<Evaluator<f64>>> {
    names
        .iter()
        .map(|n| {
            s.map(n)
                .map(|m| m.evaluator().clone())
                .with_context(|| format!("setup {} has no map {n}", s.name))
        })
        .collect()
}

fn four(v: Vec<Evaluator<f64>>) -> Result<[Evaluator<f64>; 4]> {
    v.try_into()
        .map_err(|_| anyhow::anyhow!("expected four element maps"))
}

fn setup<'a>(maps: &'a MapSet, name: &str) -> Result<&'a TrainedSetup> {
    maps.setup(name)
        .with_context(|| format!("the maps have no setup `{name}`"))
}

/// The controller `name` (one of [`super::runs::CONTROLLERS`]) with its maps from `maps`.
///
/// # Errors
/// An unknown name, a missing map, or a controller that refuses its parameters.
pub(super) fn controller(s: &Setup, name: &str, maps: &MapSet) -> Result<Box<dyn Controller<f64>>> {
    let arm = Arm::new(s.arm)?;
    let elements = ["11", "12", "21", "22"];
    let fmt = |bjinv: &str| -> Result<Box<dyn Controller<f64>>> {
        let m = FmtMaps {
            jt: four(evaluators(setup(maps, "jt")?, &elements)?)?,
            bjinv: four(evaluators(setup(maps, bjinv)?, &elements)?)?,
        };
        Ok(Box::new(PdFmt::new(arm, s.mbt, m)?))
    };
    Ok(match name {
        "pd" => Box::new(Pd::new(arm, s.pd)?),
        "mbt" => Box::new(PdMbt::new(arm, s.mbt)?),
        "full" => Box::new(FullModel::new(arm, s.mbt)?),
        "fmt_lowcost" => fmt("bjinv_lowcost")?,
        "fmt_accurate" => fmt("bjinv_accurate")?,
        "fmt_structured" => {
            let st = setup(maps, "structured")?;
            let mut e =
                evaluators(st, &["kt21", "kt22", "bk11", "bk12", "bk21", "bk22"])?.into_iter();
            let mut next = || e.next().context("expected six structured maps");
            let m = StructuredMaps {
                kt21: next()?,
                kt22: next()?,
                bk11: next()?,
                bk12: next()?,
                bk21: next()?,
                bk22: next()?,
            };
            Box::new(PdFmtStructured::new(arm, s.mbt, m)?)
        }
        other => bail!("unknown controller `{other}`"),
    })
}
