//! Experiments on any serial arm read from URDF (issue 14 item 5): the schema behind
//! `[arm] urdf = "…"`, validated once into a [`ChainExperiment`].
//!
//! ```toml
//! [arm]
//! urdf = "urdf/ur5_robot.urdf"      # relative to the experiment file
//! tool = "tool0"                    # the tool frame's link
//! task = "position"                 # "position" (x, y, z) | "planar" (x, y, φ) | "pose"
//! locked = { wrist_1_joint = 0.0, wrist_2_joint = 0.0, wrist_3_joint = 0.0 }   # rad or m
//! gravity = [0.0, 0.0, -9.81]       # m/s², base frame
//! [arm.drives.shoulder_pan_joint]   # what URDF lacks; default ideal
//! rotor_inertia_kg_m2 = 0.0
//! gear_ratio = 1.0
//! viscous_nm_s_rad = 0.0
//! coulomb_nm = 0.0
//! ```

mod controllers;
mod load;
mod mapping;
mod path;
mod raw;

pub use controllers::{BoxedController, NdControllerId, NdControllerInfo, ND_CONTROLLERS};
pub use load::{is_chain_experiment, load_chain, parse_chain, SUPPORTED_JOINTS};
pub use mapping::ChainMapSettings;
pub use path::TaskPath;

use std::path::PathBuf;

use fuzzymap_chain::ChainSpec;
use fuzzymap_control::Gains;
pub use fuzzymap_manipulator::TaskKind;

/// How many leading task coordinates are positions in m (the rest are angles in rad): the
/// position-error norm of the metrics is over them.
pub fn position_coordinates(task: TaskKind) -> usize {
    match task {
        TaskKind::Planar => 2,
        _ => 3,
    }
}

/// The gains of each law for an n-joint arm (no defaults: they depend on the arm).
///
/// | Name | Unit | Meaning |
/// |---|---|---|
/// | `pd` | kp N/m, kd N s/m | τ = Jᵀ (kp p̃ + kd p̃̇) |
/// | `mbt` | kp 1/s, kd N s/m | Eq. 10: σ = p̃̇ + kp p̃, τ = Jᵀ kd σ + B J⁻¹ (p̈_d + kp p̃̇ − J̇q̇) + … |
/// | `full` | as `mbt` | the complete law |
/// | `fmt` | as `mbt` | PD+FMT (default: `mbt`'s) |
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChainGains {
    /// PD.
    pub pd: Gains<f64>,
    /// PD+MBT.
    pub mbt: Gains<f64>,
    /// The complete law.
    pub full: Gains<f64>,
    /// PD+FMT.
    pub fmt: Gains<f64>,
}

/// The loop settings of an n-joint run.
///
/// | Name | Default | Unit | Meaning |
/// |---|---|---|---|
/// | `control_rate_hz` | 1000 | Hz | zero-order-hold controller rate |
/// | `substeps` | 10 | – | RK4 steps per control period |
/// | `duration_s` | the trajectory's | s | run length |
/// | `error_bound_m` | 0.1 | m | a position error above it stops the run |
/// | `initial_q_guess_rad` | zeros (locked values aside) | rad | start of the inverse kinematics of p_d(0) |
/// | `max_condition` | 100 | – | largest condition number of J allowed along p_d |
#[derive(Debug, Clone, PartialEq)]
pub struct ChainSimSettings {
    /// Control rate, Hz.
    pub control_rate_hz: f64,
    /// RK4 substeps per control period.
    pub substeps: usize,
    /// Run length, s.
    pub duration_s: f64,
    /// Position-error bound, m.
    pub error_bound_m: f64,
    /// Initial guess of the inverse kinematics, one per moving joint, rad (or m).
    pub initial_q_guess: Vec<f64>,
    /// Largest condition number of the task Jacobian allowed along the trajectory.
    pub max_condition: f64,
}

/// A validated experiment on a URDF arm. Built by [`load_chain`] or [`parse_chain`] only.
#[derive(Debug, Clone)]
#[non_exhaustive]
pub struct ChainExperiment {
    /// Where it came from (a path).
    pub source: String,
    /// The URDF file (resolved against the experiment file's folder).
    pub urdf: PathBuf,
    /// The URDF's text (read once, at load).
    pub urdf_text: String,
    /// Tool, locked joints, gravity and drives.
    pub spec: ChainSpec,
    /// The task coordinates.
    pub task: TaskKind,
    /// The moving joints, base to tool (URDF names).
    pub joint_names: Vec<String>,
    /// Gains of the laws.
    pub gains: ChainGains,
    /// The desired task trajectory.
    pub trajectory: TaskPath,
    /// Loop settings.
    pub sim: ChainSimSettings,
    /// PD+FMT's map settings (`[mapping]`).
    pub mapping: ChainMapSettings,
    /// Human-readable settings, for summaries and reports.
    pub settings: Vec<(String, String)>,
}

impl ChainExperiment {
    /// The number of moving joints N.
    pub fn joints(&self) -> usize {
        self.joint_names.len()
    }
}
