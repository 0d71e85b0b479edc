//! The identified plant parameters, their physical bounds, the bounded ↔ unbounded transform
//! the optimiser works in, and how they enter the plant and the experiment file.

use fuzzymap_sim::{Friction, Plant, PlantScales, Simulator};
use serde::Serialize;

use crate::error::{CalibrateError, Result};

/// Number of identified parameters.
pub const PARAMETER_COUNT: usize = 4;

/// The Stribeck velocity v_s used for both joints, rad/s (fixed, not identified: the §6
/// metrics are RMS values over a 20 s run in which the joints cross zero velocity only briefly,
/// so they cannot tell v_s apart from F_s − F_c; 0.02 rad/s at the joint is 2 rad/s at the
/// motor of kr = 100, the order Armstrong-Hélouvry et al. 1994, §2.1, report for servo drives).
pub const STRIBECK_VELOCITY_RAD_S: f64 = 0.02;

/// One identified parameter: name, unit, bounds and why.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ParameterInfo {
    /// Name, as in calibration.json.
    pub name: &'static str,
    /// Unit.
    pub unit: &'static str,
    /// Lower bound.
    pub lower: f64,
    /// Upper bound.
    pub upper: f64,
    /// Why these bounds.
    pub why: &'static str,
}

/// The identified parameters θ and their bounds, in the order of the parameter vector.
///
/// | Name | Bounds | Unit | Meaning |
/// |---|---|---|---|
/// | `coulomb_1_nm` | 0 … 5 | N m | F_c of joint 1 (joint side) |
/// | `coulomb_2_nm` | 0 … 5 | N m | F_c of joint 2 |
/// | `static_ratio` | 1 … 2 | – | F_s / F_c of both joints |
/// | `viscous_scale` | 0.5 … 2 | – | factor on Table 1's μ1, μ2 (`plant.friction_scale`) |
pub const PARAMETERS: [ParameterInfo; PARAMETER_COUNT] = [
    ParameterInfo {
        name: "coulomb_1_nm",
        unit: "N m",
        lower: 0.0,
        upper: 5.0,
        why: "Coulomb level of a harmonic-drive joint at the output: a few per cent of the \
              rated torque of the drive sizes that carry Table 1's links; 5 N m is about 10 % \
              of the 50 N m order of their peak torques (issue 12 sweeps 0-2 N m)",
    },
    ParameterInfo {
        name: "coulomb_2_nm",
        unit: "N m",
        lower: 0.0,
        upper: 5.0,
        why: "as joint 1",
    },
    ParameterInfo {
        name: "static_ratio",
        unit: "-",
        lower: 1.0,
        upper: 2.0,
        why: "F_s >= F_c (no negative Stribeck effect); breakaway torques of geared drives \
              are up to about twice the running torque (Armstrong-Hélouvry et al. 1994, §2)",
    },
    ParameterInfo {
        name: "viscous_scale",
        unit: "-",
        lower: 0.5,
        upper: 2.0,
        why: "factor on Table 1's viscous mu1, mu2: the viscous friction of a grease-lubricated \
              drive changes by about a factor of two with temperature (Armstrong-Hélouvry et \
              al. 1994, §2.4)",
    },
];

/// A point of the parameter space, in physical units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PlantParameters {
    /// F_c per joint, N m.
    pub coulomb_nm: [f64; 2],
    /// F_s / F_c, –.
    pub static_ratio: f64,
    /// Factor on μ1, μ2, –.
    pub viscous_scale: f64,
}

impl PlantParameters {
    /// From the parameter vector θ ([`PARAMETERS`] order).
    pub fn from_vector(theta: &[f64; PARAMETER_COUNT]) -> Self {
        PlantParameters {
            coulomb_nm: [theta[0], theta[1]],
            static_ratio: theta[2],
            viscous_scale: theta[3],
        }
    }

    /// The parameter vector θ.
    pub fn to_vector(&self) -> [f64; PARAMETER_COUNT] {
        [
            self.coulomb_nm[0],
            self.coulomb_nm[1],
            self.static_ratio,
            self.viscous_scale,
        ]
    }

    /// F_s per joint, N m.
    pub fn static_nm(&self) -> [f64; 2] {
        [
            self.coulomb_nm[0] * self.static_ratio,
            self.coulomb_nm[1] * self.static_ratio,
        ]
    }

    /// The simulator of `base` (its settings, its plant's masses, inertias, rotor and sign
    /// model) with these friction parameters; `model_mu` is the viscous μ of the controllers'
    /// arm (Table 1), which `viscous_scale` multiplies.
    ///
    /// # Errors
    /// [`CalibrateError::Sim`] if the plant refuses (a value outside the bounds).
    pub fn simulator(&self, base: &Simulator, model_mu: [f64; 2]) -> Result<Simulator> {
        let plant = base.plant();
        // The base plant's masses, inertias and rotor model; μ from the model times the scale.
        let mut params = *plant.arm().params();
        params.mu1 = model_mu[0];
        params.mu2 = model_mu[1];
        let params = PlantScales {
            mass: 1.0,
            inertia: 1.0,
            friction: self.viscous_scale,
        }
        .apply(&params);
        let friction = Friction {
            coulomb_nm: self.coulomb_nm,
            static_nm: self.static_nm(),
            stribeck_velocity_rad_s: [STRIBECK_VELOCITY_RAD_S; 2],
            sign: plant.friction().sign,
        };
        let new = Plant::new(params)?
            .with_friction(friction)?
            .with_actuator_lag(plant.actuator().time_constant_s())?;
        Ok(Simulator::new(*base.config(), new)?)
    }

    /// `text` (an experiment file) with `[plant]`'s friction keys set to these values.
    ///
    /// # Errors
    /// [`CalibrateError::Toml`] when `text` is not a TOML table.
    pub fn rewrite_experiment(&self, text: &str) -> Result<String> {
        let mut doc: toml::Table =
            text.parse()
                .map_err(|e: toml::de::Error| CalibrateError::Toml {
                    message: e.to_string(),
                })?;
        let plant = doc
            .entry("plant")
            .or_insert_with(|| toml::Value::Table(toml::Table::new()));
        let toml::Value::Table(plant) = plant else {
            return Err(CalibrateError::Toml {
                message: "`plant` is not a table".into(),
            });
        };
        let pair = |v: [f64; 2]| toml::Value::Array(vec![v[0].into(), v[1].into()]);
        plant.insert("coulomb_nm".into(), pair(self.coulomb_nm));
        plant.insert("static_friction_nm".into(), pair(self.static_nm()));
        plant.insert(
            "stribeck_velocity_rad_s".into(),
            pair([STRIBECK_VELOCITY_RAD_S; 2]),
        );
        plant.insert("friction_scale".into(), self.viscous_scale.into());
        toml::to_string(&doc).map_err(|e| CalibrateError::Toml {
            message: e.to_string(),
        })
    }
}

/// θ_i = lo + (hi − lo)(1 + sin z_i)/2: the bounded-parameter transform of MINUIT (James &
/// Roos 1975), so the unbounded Nelder–Mead simplex never leaves the box.
pub fn to_bounded(z: &[f64]) -> [f64; PARAMETER_COUNT] {
    let mut theta = [0.0; PARAMETER_COUNT];
    for (i, p) in PARAMETERS.iter().enumerate() {
        theta[i] = p.lower + (p.upper - p.lower) * 0.5 * (1.0 + z[i].sin());
    }
    theta
}

/// The inverse of [`to_bounded`] on z ∈ [−π/2, π/2].
pub fn to_unbounded(theta: &[f64; PARAMETER_COUNT]) -> Vec<f64> {
    PARAMETERS
        .iter()
        .zip(theta)
        .map(|(p, &t)| {
            let u = (2.0 * (t - p.lower) / (p.upper - p.lower) - 1.0).clamp(-1.0, 1.0);
            u.asin()
        })
        .collect()
}
