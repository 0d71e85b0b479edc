//! The serde shapes of an experiment file: every key optional, unknown keys refused.

use crate::raw_mapping::RawMapping;
use serde::Deserialize;

/// The whole file.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawExperiment {
    pub(crate) arm: Option<RawArm>,
    pub(crate) controllers: Option<RawControllers>,
    pub(crate) trajectory: Option<RawTrajectory>,
    pub(crate) simulation: Option<RawSimulation>,
    pub(crate) plant: Option<RawPlant>,
    pub(crate) mapping: Option<RawMapping>,
    pub(crate) robustness: Option<crate::robustness::RawRobustness>,
}

/// `[arm]`: Table 1.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawArm {
    pub(crate) l1: Option<f64>,
    pub(crate) l2: Option<f64>,
    pub(crate) lc1: Option<f64>,
    pub(crate) lc2: Option<f64>,
    pub(crate) m1: Option<f64>,
    pub(crate) m2: Option<f64>,
    pub(crate) m3: Option<f64>,
    pub(crate) m4: Option<f64>,
    pub(crate) i1: Option<f64>,
    pub(crate) i2: Option<f64>,
    pub(crate) i3: Option<f64>,
    pub(crate) i4: Option<f64>,
    pub(crate) j1: Option<f64>,
    pub(crate) j2: Option<f64>,
    pub(crate) mu1: Option<f64>,
    pub(crate) mu2: Option<f64>,
    pub(crate) kr: Option<f64>,
    pub(crate) rotor: Option<RawRotor>,
}

/// `rotor = "reflected" | "complete"`.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(rename_all = "lowercase")]
pub(crate) enum RawRotor {
    Reflected,
    Complete,
}

/// `{ kp = …, kd = … }`.
#[derive(Debug, Default, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawGains {
    pub(crate) kp: Option<f64>,
    pub(crate) kd: Option<f64>,
}

/// `no_fire = "error" | "midpoint" | "nan"`.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(rename_all = "lowercase")]
pub(crate) enum RawNoFire {
    Error,
    Midpoint,
    Nan,
}

/// `[controllers]`: Table 2.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawControllers {
    pub(crate) pd: Option<RawGains>,
    pub(crate) mbt: Option<RawGains>,
    pub(crate) fmt: Option<RawGains>,
    pub(crate) full: Option<RawGains>,
    pub(crate) no_fire: Option<RawNoFire>,
}

/// `[trajectory]`, tagged by `kind`.
#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "kind", rename_all = "lowercase", deny_unknown_fields)]
pub(crate) enum RawTrajectory {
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
pub(crate) struct RawSimulation {
    pub(crate) control_rate_hz: Option<f64>,
    pub(crate) substeps: Option<usize>,
    pub(crate) duration_s: Option<f64>,
    pub(crate) error_bound_m: Option<f64>,
    pub(crate) exclude_after_jump_s: Option<f64>,
    pub(crate) singularity_margin_m: Option<f64>,
    pub(crate) initial_q_rad: Option<[f64; 2]>,
    pub(crate) initial_qd_rad_s: Option<[f64; 2]>,
}

/// `coulomb_model = "tanh" | "sign"`.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(rename_all = "lowercase")]
pub(crate) enum RawCoulomb {
    Tanh,
    Sign,
}

/// `velocity = "exact" | "finite_difference"`.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(rename_all = "snake_case")]
pub(crate) enum RawVelocity {
    Exact,
    FiniteDifference,
}

/// `[plant]`: the non-idealities.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawPlant {
    pub(crate) mass_scale: Option<f64>,
    pub(crate) inertia_scale: Option<f64>,
    pub(crate) friction_scale: Option<f64>,
    pub(crate) rotor: Option<RawRotor>,
    pub(crate) coulomb_nm: Option<[f64; 2]>,
    pub(crate) coulomb_model: Option<RawCoulomb>,
    pub(crate) coulomb_velocity_scale_rad_s: Option<f64>,
    pub(crate) static_friction_nm: Option<[f64; 2]>,
    pub(crate) stribeck_velocity_rad_s: Option<[f64; 2]>,
    pub(crate) actuator_lag_s: Option<f64>,
    pub(crate) torque_limit_nm: Option<[f64; 2]>,
    pub(crate) delay_samples: Option<usize>,
    pub(crate) encoder_counts: Option<u32>,
    pub(crate) velocity: Option<RawVelocity>,
    pub(crate) velocity_cutoff_hz: Option<f64>,
    pub(crate) noise_q_std_rad: Option<f64>,
    pub(crate) noise_qd_std_rad_s: Option<f64>,
    pub(crate) noise_seed: Option<u64>,
}
