//! The serde shapes of an experiment file: every key optional, unknown keys refused.

use fuzzymap_mapping::MappingConfig;
use serde::Deserialize;

/// The whole file.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawExperiment {
    pub(super) arm: Option<RawArm>,
    pub(super) controllers: Option<RawControllers>,
    pub(super) trajectory: Option<RawTrajectory>,
    pub(super) simulation: Option<RawSimulation>,
    pub(super) plant: Option<RawPlant>,
    pub(super) mapping: Option<MappingConfig>,
}

/// `[arm]`: Table 1.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawArm {
    pub(super) l1: Option<f64>,
    pub(super) l2: Option<f64>,
    pub(super) lc1: Option<f64>,
    pub(super) lc2: Option<f64>,
    pub(super) m1: Option<f64>,
    pub(super) m2: Option<f64>,
    pub(super) m3: Option<f64>,
    pub(super) m4: Option<f64>,
    pub(super) i1: Option<f64>,
    pub(super) i2: Option<f64>,
    pub(super) i3: Option<f64>,
    pub(super) i4: Option<f64>,
    pub(super) j1: Option<f64>,
    pub(super) j2: Option<f64>,
    pub(super) mu1: Option<f64>,
    pub(super) mu2: Option<f64>,
    pub(super) kr: Option<f64>,
    pub(super) rotor: Option<RawRotor>,
}

/// `rotor = "reflected" | "complete"`.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(rename_all = "lowercase")]
pub(super) enum RawRotor {
    Reflected,
    Complete,
}

/// `{ kp = …, kd = … }`.
#[derive(Debug, Default, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawGains {
    pub(super) kp: Option<f64>,
    pub(super) kd: Option<f64>,
}

/// `no_fire = "error" | "midpoint" | "nan"`.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(rename_all = "lowercase")]
pub(super) enum RawNoFire {
    Error,
    Midpoint,
    Nan,
}

/// `[controllers]`: Table 2.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawControllers {
    pub(super) pd: Option<RawGains>,
    pub(super) mbt: Option<RawGains>,
    pub(super) fmt: Option<RawGains>,
    pub(super) full: Option<RawGains>,
    pub(super) no_fire: Option<RawNoFire>,
}

/// `[trajectory]`, tagged by `kind`.
#[derive(Debug, Deserialize)]
#[serde(tag = "kind", rename_all = "lowercase", deny_unknown_fields)]
pub(super) enum RawTrajectory {
    Eq19 {
        duration_s: Option<f64>,
    },
    Circle {
        center_m: [f64; 2],
        radius_m: f64,
        period_s: f64,
        phase_rad: Option<f64>,
        duration_s: f64,
    },
    Line {
        start_m: [f64; 2],
        end_m: [f64; 2],
        move_time_s: f64,
        duration_s: Option<f64>,
    },
    Waypoints {
        file: String,
    },
}

/// `[simulation]`.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawSimulation {
    pub(super) control_rate_hz: Option<f64>,
    pub(super) substeps: Option<usize>,
    pub(super) duration_s: Option<f64>,
    pub(super) error_bound_m: Option<f64>,
    pub(super) exclude_after_jump_s: Option<f64>,
    pub(super) singularity_margin_m: Option<f64>,
    pub(super) initial_q_rad: Option<[f64; 2]>,
    pub(super) initial_qd_rad_s: Option<[f64; 2]>,
}

/// `coulomb_model = "tanh" | "sign"`.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(rename_all = "lowercase")]
pub(super) enum RawCoulomb {
    Tanh,
    Sign,
}

/// `velocity = "exact" | "finite_difference"`.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(rename_all = "snake_case")]
pub(super) enum RawVelocity {
    Exact,
    FiniteDifference,
}

/// `[plant]`: the non-idealities.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawPlant {
    pub(super) mass_scale: Option<f64>,
    pub(super) inertia_scale: Option<f64>,
    pub(super) friction_scale: Option<f64>,
    pub(super) rotor: Option<RawRotor>,
    pub(super) coulomb_nm: Option<[f64; 2]>,
    pub(super) coulomb_model: Option<RawCoulomb>,
    pub(super) coulomb_velocity_scale_rad_s: Option<f64>,
    pub(super) torque_limit_nm: Option<[f64; 2]>,
    pub(super) delay_samples: Option<usize>,
    pub(super) encoder_counts: Option<u32>,
    pub(super) velocity: Option<RawVelocity>,
    pub(super) velocity_cutoff_hz: Option<f64>,
    pub(super) noise_q_std_rad: Option<f64>,
    pub(super) noise_qd_std_rad_s: Option<f64>,
    pub(super) noise_seed: Option<u64>,
}
