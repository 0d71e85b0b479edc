//! Loading an experiment file into a validated [`Experiment`] (STYLE.md convention 5): raw
//! TOML is read once; errors name the file, the key path (`arm.m1`), the value and what was
//! expected. Every size is checked against its budget ([`crate::budget`]) before the
//! trajectory is sampled or anything is allocated.

use std::path::{Path, PathBuf};

use fuzzymap_arm::{ArmError, ArmParams, RotorModel};
use fuzzymap_control::{Gains, JointState};
use fuzzymap_fis::NoFirePolicy;
use fuzzymap_mapping::MappingConfig;
use fuzzymap_sim::{
    check_trajectory, Circle, CoulombModel, Eq19, Friction, InitialState, Line, Noise, Plant,
    PlantScales, SensorConfig, SimConfig, SimError, Simulator, Trajectory, VelocitySource,
    Waypoints,
};

use crate::budget;
use crate::error::{ExperimentError, Result};
use crate::raw::{
    RawArm, RawCoulomb, RawExperiment, RawGains, RawNoFire, RawPlant, RawRotor, RawSimulation,
    RawTrajectory, RawVelocity,
};
use crate::robustness::{self, Robustness};
use crate::{raw_mapping, settings, tomlerr};

/// The paper's experiment, as shipped in `experiments/paper.toml`.
pub const PAPER_TOML: &str = include_str!("../../../experiments/paper.toml");

/// The name [`load`] gives the embedded experiment.
pub const PAPER_SOURCE: &str = "experiments/paper.toml (embedded)";

/// The gains of each controller family (Table 2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ControllerGains {
    /// PD: kp N/m, kd N s/m.
    pub pd: Gains<f64>,
    /// PD+MBT (both forms): kp 1/s², kd 1/s.
    pub mbt: Gains<f64>,
    /// PD+FMT (all map setups).
    pub fmt: Gains<f64>,
    /// The complete model-based law.
    pub full: Gains<f64>,
}

/// A validated experiment: only these values reach the libraries. Built by [`load`] or
/// [`parse`] only.
#[non_exhaustive]
pub struct Experiment {
    /// Where it came from (a path, or [`PAPER_SOURCE`]).
    pub source: String,
    /// The arm the controllers know (Table 1).
    pub arm: ArmParams<f64>,
    /// Gains.
    pub gains: ControllerGains,
    /// What the fuzzy controllers do when no rule of a map fires.
    pub no_fire: NoFirePolicy,
    /// The plant and the loop settings.
    pub sim: Simulator,
    /// The desired trajectory.
    pub trajectory: Box<dyn Trajectory + Sync>,
    /// The trajectory in one line, from its settings (`circle about [0.3, 0.2] m, radius
    /// 0.05 m, period 4 s`); its family is `trajectory.kind()`.
    pub trajectory_description: String,
    /// The run length, s (`simulation.duration_s`, else the trajectory's).
    pub duration_s: f64,
    /// The fuzzy maps' configuration (section 5).
    pub mapping: MappingConfig,
    /// Human-readable settings, for summaries and reports.
    pub settings: Vec<(String, String)>,
    /// The `[robustness]` sweep `reproduce` runs for its report, if the file has the table.
    pub robustness: Option<Robustness>,
}

impl core::fmt::Debug for Experiment {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Experiment")
            .field("source", &self.source)
            .field("settings", &self.settings)
            .finish_non_exhaustive()
    }
}

impl Experiment {
    /// The desired positions p_d every `step_s` over the run, m (for margins and figures).
    /// Bounded by the budgets: at most [`budget::MAX_DURATION_S`] / `step_s` + 1 points.
    pub fn path(&self, step_s: f64) -> Vec<[f64; 2]> {
        let steps = (self.duration_s / step_s).round() as usize;
        (0..=steps)
            .map(|k| self.trajectory.reference(k as f64 * step_s).p)
            .collect()
    }
}

/// Loads `path`, or the embedded paper experiment when `None`.
///
/// # Errors
/// An unreadable file, a TOML or type error, an unknown key, an impossible value, a size over
/// its budget; the message names the file and the key.
pub fn load(path: Option<&Path>) -> Result<Experiment> {
    match path {
        None => parse(PAPER_TOML, PAPER_SOURCE, None),
        Some(p) => {
            let text = std::fs::read_to_string(p).map_err(|cause| ExperimentError::Read {
                path: p.to_path_buf(),
                cause,
            })?;
            parse(&text, &p.display().to_string(), p.parent())
        }
    }
}

/// Parses and validates an experiment text; `base` resolves relative file names in it.
///
/// # Errors
/// See [`load`].
pub fn parse(text: &str, source: &str, base: Option<&Path>) -> Result<Experiment> {
    parse_checking(text, source, base, TrajectoryCheck::Sample)
}

/// Whether loading samples the trajectory to check it ([`check_trajectory`]: finite and
/// reachable at every control sample).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum TrajectoryCheck {
    /// Sample it (what [`parse`] does).
    Sample,
    /// Skip it: the caller knows it passes (a sweep run that varies none of the keys the
    /// check depends on, whose unvaried experiment was checked; the run's own reference
    /// sampling checks it again, `fuzzymap_sim::Simulator::run`).
    Known,
}

/// [`parse`], with the trajectory check as `check` says.
pub(crate) fn parse_checking(
    text: &str,
    source: &str,
    base: Option<&Path>,
    check: TrajectoryCheck,
) -> Result<Experiment> {
    let in_file = |cause: ExperimentError| ExperimentError::InFile {
        file: source.to_string(),
        cause: Box::new(cause),
    };
    let raw: RawExperiment = tomlerr::from_toml(text, source)?;
    validate(raw, source, text, base, check).map_err(in_file)
}

pub(crate) fn setting_error(e: SimError) -> ExperimentError {
    match e {
        SimError::InvalidSetting {
            key,
            value,
            expected,
        } => ExperimentError::invalid(key, value, expected),
        other => other.into(),
    }
}

fn arm_error(section: &str, e: ArmError) -> ExperimentError {
    match e {
        ArmError::InvalidParameter {
            key,
            value,
            expected,
        } => ExperimentError::invalid(format!("{section}.{key}"), value, expected),
        other => other.into(),
    }
}

fn rotor(r: RawRotor) -> RotorModel {
    match r {
        RawRotor::Reflected => RotorModel::Reflected,
        RawRotor::Complete => RotorModel::Complete,
    }
}

fn arm_params(a: RawArm) -> Result<ArmParams<f64>> {
    let d = ArmParams::table1();
    let p = ArmParams {
        l1: a.l1.unwrap_or(d.l1),
        l2: a.l2.unwrap_or(d.l2),
        lc1: a.lc1.unwrap_or(d.lc1),
        lc2: a.lc2.unwrap_or(d.lc2),
        m1: a.m1.unwrap_or(d.m1),
        m2: a.m2.unwrap_or(d.m2),
        m3: a.m3.unwrap_or(d.m3),
        m4: a.m4.unwrap_or(d.m4),
        i1: a.i1.unwrap_or(d.i1),
        i2: a.i2.unwrap_or(d.i2),
        i3: a.i3.unwrap_or(d.i3),
        i4: a.i4.unwrap_or(d.i4),
        j1: a.j1.unwrap_or(d.j1),
        j2: a.j2.unwrap_or(d.j2),
        mu1: a.mu1.unwrap_or(d.mu1),
        mu2: a.mu2.unwrap_or(d.mu2),
        kr: a.kr.unwrap_or(d.kr),
        rotor: a.rotor.map_or(d.rotor, rotor),
    };
    p.validate().map_err(|e| arm_error("arm", e))?;
    // Table 1's geometry: each link ends at the next joint (link 1 at the elbow, link 2 at the
    // tip, where m3 and m4 sit), and a link's own centre of mass lies on it.
    for (key, lc, l, link) in [
        ("arm.lc1", p.lc1, p.l1, "link 1 ends at the elbow"),
        ("arm.lc2", p.lc2, p.l2, "link 2 ends at the tip"),
    ] {
        if lc > l {
            return Err(ExperimentError::invalid(
                key,
                lc,
                format!(
                    "a centre-of-mass distance ≤ the link's length {l} m: a link's centre of \
                     mass beyond its end is not physical for Table 1's geometry ({link}; the \
                     masses beyond it are m3, m4 at the tip)"
                ),
            ));
        }
    }
    Ok(p)
}

fn gains(key: &str, raw: Option<RawGains>, default: Gains<f64>) -> Result<Gains<f64>> {
    let r = raw.unwrap_or_default();
    let g = Gains {
        kp: r.kp.unwrap_or(default.kp),
        kd: r.kd.unwrap_or(default.kd),
    };
    for (name, v) in [("kp", g.kp), ("kd", g.kd)] {
        if !(v.is_finite() && v > 0.0) {
            return Err(ExperimentError::invalid(
                format!("controllers.{key}.{name}"),
                v,
                "a finite gain > 0",
            ));
        }
    }
    Ok(g)
}

fn positive(key: &str, v: f64) -> Result<f64> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(ExperimentError::invalid(key, v, "a finite number > 0"))
    }
}

pub(crate) fn plant(arm: &ArmParams<f64>, raw: &RawPlant) -> Result<Plant> {
    let scales = PlantScales {
        mass: positive("plant.mass_scale", raw.mass_scale.unwrap_or(1.0))?,
        inertia: positive("plant.inertia_scale", raw.inertia_scale.unwrap_or(1.0))?,
        friction: positive("plant.friction_scale", raw.friction_scale.unwrap_or(1.0))?,
    };
    let mut params = scales.apply(arm);
    if let Some(r) = raw.rotor {
        params.rotor = rotor(r);
    }
    let model = match raw.coulomb_model.unwrap_or(RawCoulomb::Tanh) {
        RawCoulomb::Tanh => CoulombModel::Tanh {
            velocity_scale: raw.coulomb_velocity_scale_rad_s.unwrap_or(1e-3),
        },
        RawCoulomb::Sign => CoulombModel::Sign,
    };
    let coulomb_nm = raw.coulomb_nm.unwrap_or([0.0, 0.0]);
    let friction = Friction {
        coulomb_nm,
        // Absent: F_s = F_c, no Stribeck term.
        static_nm: raw.static_friction_nm.unwrap_or(coulomb_nm),
        stribeck_velocity_rad_s: raw
            .stribeck_velocity_rad_s
            .unwrap_or(Friction::default().stribeck_velocity_rad_s),
        sign: model,
    };
    // 0 = no lag, like the other "0: none" keys of [plant].
    let lag = raw.actuator_lag_s.filter(|&t| t != 0.0);
    Plant::new(params)
        .map_err(setting_error)?
        .with_friction(friction)
        .map_err(setting_error)?
        .with_actuator_lag(lag)
        .map_err(setting_error)
}

/// Settings that would be silently ignored are errors (issue 11, item 10): each names the
/// setting that makes it ineffective.
fn refuse_ignored(raw: &RawPlant) -> Result<()> {
    let velocity = raw.velocity.unwrap_or(RawVelocity::Exact);
    if let (RawVelocity::FiniteDifference, Some(s)) = (velocity, raw.noise_qd_std_rad_s) {
        if s != 0.0 {
            return Err(ExperimentError::invalid(
                "plant.noise_qd_std_rad_s",
                s,
                "no velocity noise with `plant.velocity` = \"finite_difference\" (the velocity \
                 is differenced from the noisy angles, so this setting would have no effect): \
                 remove it, or set `velocity = \"exact\"`",
            ));
        }
    }
    if let (RawVelocity::Exact, Some(f)) = (velocity, raw.velocity_cutoff_hz) {
        if f != 0.0 {
            return Err(ExperimentError::invalid(
                "plant.velocity_cutoff_hz",
                f,
                "no cutoff with exact velocity (the filter acts only on a differenced \
                 velocity, so this setting would have no effect): remove it, or set \
                 `velocity = \"finite_difference\"`",
            ));
        }
    }
    Ok(())
}

pub(crate) fn sensor(raw: &RawPlant) -> Result<SensorConfig> {
    refuse_ignored(raw)?;
    let delay_samples = raw.delay_samples.unwrap_or(0);
    budget::check_delay(delay_samples)?;
    let cutoff = raw.velocity_cutoff_hz.unwrap_or(0.0);
    let (q_std, qd_std) = (
        raw.noise_q_std_rad.unwrap_or(0.0),
        raw.noise_qd_std_rad_s.unwrap_or(0.0),
    );
    Ok(SensorConfig {
        delay_samples,
        encoder_counts: raw.encoder_counts.filter(|&c| c != 0),
        velocity: match raw.velocity.unwrap_or(RawVelocity::Exact) {
            RawVelocity::Exact => VelocitySource::Exact,
            RawVelocity::FiniteDifference => VelocitySource::FiniteDifference {
                // 0 = no filter; anything else (also a negative value) is validated.
                cutoff_hz: (cutoff != 0.0).then_some(cutoff),
            },
        },
        noise: (q_std != 0.0 || qd_std != 0.0).then_some(Noise {
            q_std_rad: q_std,
            qd_std_rad_s: qd_std,
            seed: raw.noise_seed.unwrap_or(1),
        }),
    })
}

fn sim_config(s: &RawSimulation, p: &RawPlant) -> Result<SimConfig> {
    let d = SimConfig::default();
    let initial = match (s.initial_q_rad, s.initial_qd_rad_s) {
        (None, None) => InitialState::RestAtReference,
        (Some(q), qd) => InitialState::Given(JointState {
            q,
            qd: qd.unwrap_or([0.0, 0.0]),
        }),
        (None, Some(qd)) => {
            return Err(ExperimentError::invalid(
                "simulation.initial_qd_rad_s",
                format!("{qd:?}"),
                "`simulation.initial_q_rad` as well (or neither: start at rest at IK(p_d(0)))",
            ))
        }
    };
    let cfg = SimConfig {
        control_rate_hz: s.control_rate_hz.unwrap_or(d.control_rate_hz),
        substeps: s.substeps.unwrap_or(d.substeps),
        duration_s: s.duration_s.or(d.duration_s),
        error_bound_m: s.error_bound_m.unwrap_or(d.error_bound_m),
        exclude_after_jump_s: s.exclude_after_jump_s.unwrap_or(d.exclude_after_jump_s),
        singularity_margin_m: s.singularity_margin_m.unwrap_or(d.singularity_margin_m),
        torque_limit_nm: p.torque_limit_nm,
        sensor: sensor(p)?,
        initial,
    };
    cfg.validate().map_err(setting_error)?;
    Ok(cfg)
}

type BoxedTrajectory = Box<dyn Trajectory + Sync>;

fn trajectory_text(raw: &RawTrajectory) -> String {
    match raw {
        RawTrajectory::Eq19 { .. } => "Eq. 19 as printed".to_string(),
        RawTrajectory::Circle {
            center_m,
            radius_m,
            period_s,
            ..
        } => format!("circle about {center_m:?} m, radius {radius_m} m, period {period_s} s"),
        RawTrajectory::Line {
            start_m,
            end_m,
            move_time_s,
            ..
        } => format!("line {start_m:?} → {end_m:?} m in {move_time_s} s (quintic)"),
        RawTrajectory::Waypoints { file } => {
            format!("waypoints from {file} (clamped cubic spline)")
        }
    }
}

/// The trajectory's own duration as given in the file, if it states one (waypoints: `None`).
fn stated_duration(raw: &RawTrajectory) -> Option<(&'static str, f64)> {
    let key = "trajectory.duration_s";
    match raw {
        RawTrajectory::Eq19 { duration_s } => Some((key, duration_s.unwrap_or(20.0))),
        RawTrajectory::Circle { duration_s, .. } => Some((key, *duration_s)),
        RawTrajectory::Line {
            move_time_s,
            duration_s,
            ..
        } => Some((key, duration_s.unwrap_or(*move_time_s))),
        RawTrajectory::Waypoints { .. } => None,
    }
}

fn trajectory(raw: RawTrajectory, base: Option<&Path>) -> Result<BoxedTrajectory> {
    Ok(match raw {
        RawTrajectory::Eq19 { duration_s } => Box::new(match duration_s {
            None => Eq19::paper(),
            Some(d) => Eq19::with_duration(d).map_err(setting_error)?,
        }),
        RawTrajectory::Circle {
            center_m,
            radius_m,
            period_s,
            phase_rad,
            duration_s,
        } => Box::new(
            Circle::new(
                center_m,
                radius_m,
                period_s,
                phase_rad.unwrap_or(0.0),
                duration_s,
            )
            .map_err(setting_error)?,
        ),
        RawTrajectory::Line {
            start_m,
            end_m,
            move_time_s,
            duration_s,
        } => Box::new(
            Line::new(
                start_m,
                end_m,
                move_time_s,
                duration_s.unwrap_or(move_time_s),
            )
            .map_err(setting_error)?,
        ),
        RawTrajectory::Waypoints { file } => {
            let path: PathBuf = base.map_or_else(|| PathBuf::from(&file), |b| b.join(&file));
            Box::new(
                Waypoints::from_csv_path(&path)
                    .map_err(|e| ExperimentError::from(e).context("`trajectory.file`"))?,
            )
        }
    })
}

/// The run length: `simulation.duration_s`, which Eq. 19 bounds by its 20 s like
/// `trajectory.duration_s` (issue 11, item 4), or the trajectory's.
fn run_duration(config: &SimConfig, raw: &RawTrajectory, traj: &dyn Trajectory) -> Result<f64> {
    let Some(d) = config.duration_s else {
        return Ok(traj.duration());
    };
    if let RawTrajectory::Eq19 { .. } = raw {
        if d > traj.duration() {
            return Err(ExperimentError::invalid(
                "simulation.duration_s",
                d,
                format!(
                    "at most the Eq. 19 trajectory's {} s (Eq. 19 is defined on [0, 20] s; \
                     set `trajectory.duration_s` as well to shorten both)",
                    traj.duration()
                ),
            ));
        }
    }
    Ok(d)
}

fn no_fire(c: Option<RawNoFire>) -> NoFirePolicy {
    match c.unwrap_or(RawNoFire::Error) {
        RawNoFire::Error => NoFirePolicy::Error,
        RawNoFire::Midpoint => NoFirePolicy::Midpoint,
        RawNoFire::Nan => NoFirePolicy::Nan,
    }
}

fn validate(
    raw: RawExperiment,
    source: &str,
    text: &str,
    base: Option<&Path>,
    check: TrajectoryCheck,
) -> Result<Experiment> {
    let arm = arm_params(raw.arm.unwrap_or_default())?;
    let c = raw.controllers.unwrap_or_default();
    let gains = ControllerGains {
        pd: gains("pd", c.pd, Gains::pd_table2())?,
        mbt: gains("mbt", c.mbt, Gains::mbt_table2())?,
        fmt: gains("fmt", c.fmt, Gains::mbt_table2())?,
        full: gains("full", c.full, Gains::mbt_table2())?,
    };
    let plant_raw = raw.plant.unwrap_or_default();
    let robustness = raw
        .robustness
        .map(|r| robustness::validate(r, &plant_raw, text, base))
        .transpose()?;
    let sim_raw = raw.simulation.unwrap_or_default();
    let config = sim_config(&sim_raw, &plant_raw)?;
    let traj_raw = raw
        .trajectory
        .unwrap_or(RawTrajectory::Eq19 { duration_s: None });
    // Budgets first, from the numbers alone: nothing below may loop over a run too long.
    if let Some((key, d)) = stated_duration(&traj_raw) {
        budget::check_run(key, d, config.control_rate_hz, config.substeps)?;
    }
    if let Some(d) = config.duration_s {
        budget::check_run(
            "simulation.duration_s",
            d,
            config.control_rate_hz,
            config.substeps,
        )?;
    }
    let mapping = raw.mapping.unwrap_or_default().merge();
    raw_mapping::validate(&mapping)?;
    crate::maps::check_inputs(&mapping)?;
    budget::check_mapping(&mapping)?;

    let sim = Simulator::new(config, plant(&arm, &plant_raw)?).map_err(setting_error)?;
    let traj_text = trajectory_text(&traj_raw);
    let trajectory = trajectory(traj_raw.clone(), base)?;
    if stated_duration(&traj_raw).is_none() {
        // Waypoints: the duration is the file's.
        budget::check_run(
            "trajectory.file",
            trajectory.duration(),
            config.control_rate_hz,
            config.substeps,
        )?;
    }
    let duration = run_duration(&config, &traj_raw, &*trajectory)?;
    if check == TrajectoryCheck::Sample {
        check_trajectory(
            &*trajectory,
            sim.plant().arm().params(),
            config.singularity_margin_m,
            config.period(),
            duration,
        )
        .map_err(|e| ExperimentError::from(e).context("`trajectory`"))?;
    }
    let settings = settings::settings(
        &arm,
        &gains,
        &sim,
        &*trajectory,
        &traj_text,
        duration,
        &mapping,
    );
    Ok(Experiment {
        source: source.to_string(),
        arm,
        gains,
        no_fire: no_fire(c.no_fire),
        sim,
        trajectory,
        trajectory_description: traj_text,
        duration_s: duration,
        mapping,
        settings,
        robustness,
    })
}
