//! The serde shapes of an experiment file for a URDF arm (`[arm] urdf = …`): every key
//! checked, unknown keys refused.

use std::collections::BTreeMap;

use serde::Deserialize;

use crate::raw::RawGains;

/// The whole file.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawChainExperiment {
    pub(crate) arm: RawChainArm,
    pub(crate) controllers: Option<RawChainControllers>,
    pub(crate) trajectory: RawTaskTrajectory,
    pub(crate) simulation: Option<RawChainSimulation>,
    /// The n-input fuzzy maps of PD+FMT (issue 14 item 4).
    pub(crate) mapping: Option<super::mapping::RawChainMapping>,
}

/// `[arm]`: a URDF and what it lacks.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawChainArm {
    pub(crate) urdf: String,
    pub(crate) tool: String,
    pub(crate) task: RawTask,
    pub(crate) locked: Option<BTreeMap<String, f64>>,
    pub(crate) gravity: Option<[f64; 3]>,
    pub(crate) drives: Option<BTreeMap<String, RawDrive>>,
}

/// `task = "position" | "planar" | "pose"`.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(rename_all = "lowercase")]
pub(crate) enum RawTask {
    Position,
    Planar,
    Pose,
}

/// `[arm.drives.<joint>]`: a joint's drive (URDF has none of these).
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawDrive {
    pub(crate) rotor_inertia_kg_m2: Option<f64>,
    pub(crate) gear_ratio: Option<f64>,
    pub(crate) viscous_nm_s_rad: Option<f64>,
    pub(crate) coulomb_nm: Option<f64>,
}

/// `[controllers]`: the gains of each law; no default (they depend on the arm).
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawChainControllers {
    pub(crate) pd: Option<RawGains>,
    pub(crate) mbt: Option<RawGains>,
    pub(crate) fmt: Option<RawGains>,
    pub(crate) full: Option<RawGains>,
}

/// `[trajectory]` in task coordinates, tagged by `kind`.
#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "kind", rename_all = "lowercase", deny_unknown_fields)]
pub(crate) enum RawTaskTrajectory {
    Circle {
        center: Vec<f64>,
        plane: [Vec<f64>; 2],
        radius_m: f64,
        period_s: f64,
        phase_rad: Option<f64>,
        duration_s: f64,
    },
    Line {
        start: Vec<f64>,
        end: Vec<f64>,
        move_time_s: f64,
        duration_s: Option<f64>,
    },
    Waypoints {
        /// Rows `[t, p1, …, pM]`.
        points: Vec<Vec<f64>>,
    },
}

/// `[simulation]`.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawChainSimulation {
    pub(crate) control_rate_hz: Option<f64>,
    pub(crate) substeps: Option<usize>,
    pub(crate) duration_s: Option<f64>,
    pub(crate) error_bound_m: Option<f64>,
    pub(crate) initial_q_guess_rad: Option<Vec<f64>>,
    pub(crate) max_condition: Option<f64>,
}
