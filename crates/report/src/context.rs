//! What the report must know about the experiment besides its results: the mapping domain, the
//! trajectory and its facts, the plant and sensors, the map setups and the paper's reference
//! numbers. All plain data, filled by `fuzzymap reproduce` from the experiment it ran, so that
//! every caption and finding is computed, never assumed.

use fuzzymap_sim::TrajectoryKind;
use serde::Serialize;

/// The experiment a report describes (everything but the results).
#[derive(Debug, Clone, Default, Serialize)]
pub struct ReportContext {
    /// The mapping domain.
    pub domain: DomainFacts,
    /// The desired trajectory and its computed facts.
    pub trajectory: TrajectoryFacts,
    /// The simulated plant and sensors.
    pub plant: PlantFacts,
    /// The map setups, in display order.
    pub setups: Vec<SetupFacts>,
    /// Simulated duration (s).
    pub duration_s: f64,
    /// The gains of each controller, by controller name (Table 2).
    pub gains: Vec<GainFacts>,
}

/// The PD gains of one controller (Table 2).
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct GainFacts {
    /// Controller name, as [`crate::ControllerRun::name`].
    pub controller: String,
    /// Proportional gain kp (N/m for PD, 1/s² for the model-based laws).
    pub kp: f64,
    /// Derivative gain kd (N s/m for PD, 1/s for the model-based laws).
    pub kd: f64,
}

impl ReportContext {
    /// The gains of the controller named `name`, if known.
    pub fn gains_of(&self, name: &str) -> Option<(f64, f64)> {
        self.gains
            .iter()
            .find(|g| g.controller == name)
            .map(|g| (g.kp, g.kd))
    }
}

/// The mapping domain (polar coordinates of the end effector).
#[derive(Debug, Clone, Copy, Default, Serialize)]
pub struct DomainFacts {
    /// Angle range θ (degrees).
    pub angle_deg: (f64, f64),
    /// Radius range r (m).
    pub radius_m: (f64, f64),
    /// Checking grid of the error tables and margins, `[angle, radius]` points.
    pub check_grid: [usize; 2],
    /// The arm's reach l1 + l2 (m): the stretched-arm singularity.
    pub reach_m: f64,
}

/// One discontinuity of the desired trajectory.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct Jump {
    /// When (s).
    pub t_s: f64,
    /// Size of the jump of p_d (m).
    pub position_m: f64,
    /// Size of the jump of ṗ_d (m/s).
    pub velocity_m_s: f64,
}

/// The desired trajectory and the facts the report states about it, computed from the
/// trajectory the simulator ran (not typed in).
#[derive(Debug, Clone, Default, Serialize)]
pub struct TrajectoryFacts {
    /// Which trajectory (the simulator's trajectory's [`fuzzymap_sim::Trajectory::kind`]).
    pub kind: TrajectoryKind,
    /// One line, e.g. `Eq. 19 as printed` or `circle about [0.3, 0.2] m, radius 0.05 m`.
    pub description: String,
    /// Whether the arm starts at rest.
    pub starts_at_rest: bool,
    /// |ṗ_d(0)| (m/s).
    pub start_speed_m_s: f64,
    /// The jumps of p_d or ṗ_d in (0, duration).
    pub jumps: Vec<Jump>,
    /// The window the "w/o jumps" metrics leave out after the start and each jump (s).
    pub exclude_after_jump_s: f64,
}

impl TrajectoryFacts {
    /// Does the run start with a velocity error (arm at rest, p_d moving)?
    pub fn starts_with_velocity_error(&self) -> bool {
        self.starts_at_rest && self.start_speed_m_s > 1e-9
    }
}

/// The simulated plant and sensors, against the controllers' model.
#[derive(Debug, Clone, Default, Serialize)]
pub struct PlantFacts {
    /// How the plant differs from the controllers' model (empty: identical, Table 1 as given),
    /// e.g. `masses × 1.1`, `Coulomb friction 2 / 1 N m`.
    pub model_differences: Vec<String>,
    /// The sensor and actuator non-idealities that are on (empty: exact measurements), e.g.
    /// `delay 2 samples`, `noise σq = 1e-5 rad`.
    pub sensor_nonidealities: Vec<String>,
    /// Whether measurement noise is on.
    pub noise: bool,
}

impl PlantFacts {
    /// Plant identical to the model and exact sensors.
    pub fn is_ideal(&self) -> bool {
        self.model_differences.is_empty() && self.sensor_nonidealities.is_empty()
    }
}

/// The matrices a map setup provides.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
#[non_exhaustive]
pub enum MapMatrices {
    /// Jᵀ only (Fig. 8).
    #[default]
    Jt,
    /// B·J⁻¹ only (Fig. 9).
    BJinv,
    /// Both, from structured factors.
    Both,
}

/// One map setup as configured.
#[derive(Debug, Clone, Default, Serialize)]
pub struct SetupFacts {
    /// Setup name as in the experiment file (`jt`, `bjinv_accurate`, …).
    pub name: String,
    /// Human label, e.g. `B·J⁻¹ accurate (Table 4)`.
    pub label: String,
    /// Which matrices it maps.
    pub matrices: MapMatrices,
    /// Inputs, MFs and rules, e.g. `angle and radius, [3 3] gbellmf, linear, 9 rules per element`.
    pub description: String,
}

/// What a controller is, for the comparisons the report makes.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
#[non_exhaustive]
pub enum ControllerRole {
    /// The PD law of Table 2 (the baseline).
    Pd,
    /// PD+MBT, Eq. 10: the model-based reference the fuzzy maps replace.
    ModelBased,
    /// PD+FMT, Eq. 11, with some map setup.
    Fuzzy,
    /// The complete model-based law (not in the paper).
    FullModel,
    /// Anything else.
    #[default]
    Other,
}

/// The paper's §6.1 result for one controller (measured on its robot), as data.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct PaperTracking {
    /// The paper's name of the controller, e.g. `PD+FMT`.
    pub label: String,
    /// "Quadratic error", read as the RMS of the position error (m).
    pub rms_error_m: f64,
    /// Variance of the position error (m²).
    pub variance_m2: f64,
}
