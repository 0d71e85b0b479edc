//! `[mapping]` of a URDF experiment: the settings of PD+FMT's n-input maps (issue 14 item 4),
//! every key checked, unknown keys refused.

use serde::Deserialize;

use crate::error::{ExperimentError, Result};

/// The serde shape of `[mapping]`.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawChainMapping {
    mfs_per_input: Option<usize>,
    output: Option<String>,
    epochs: Option<usize>,
    box_margin_rad: Option<f64>,
    points_per_joint: Option<usize>,
}

/// PD+FMT's map settings for a URDF arm.
///
/// | Key | Default | Unit | Meaning |
/// |---|---|---|---|
/// | `mfs_per_input` | 3 | – | triangular MFs per map input (2–7); rules per map = this to the power of the inputs |
/// | `output` | `"linear"` | – | Sugeno consequents: `"linear"` or `"constant"` |
/// | `epochs` | 20 | – | ANFIS hybrid-learning epochs (1–1000) |
/// | `box_margin_rad` | 0.1 | rad | margin of the training box around the path's joint states (0 < m ≤ 1) |
/// | `points_per_joint` | 7 | – | training grid points per joint (2–50) |
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChainMapSettings {
    /// Triangular MFs per input.
    pub mfs_per_input: usize,
    /// Linear (true) or constant consequents.
    pub linear_outputs: bool,
    /// ANFIS epochs.
    pub epochs: usize,
    /// Training box margin, rad.
    pub box_margin_rad: f64,
    /// Grid points per joint.
    pub points_per_joint: usize,
}

impl Default for ChainMapSettings {
    fn default() -> Self {
        ChainMapSettings {
            mfs_per_input: 3,
            linear_outputs: true,
            epochs: 20,
            box_margin_rad: 0.1,
            points_per_joint: 7,
        }
    }
}

fn in_range(key: &str, v: usize, lo: usize, hi: usize) -> Result<usize> {
    if (lo..=hi).contains(&v) {
        Ok(v)
    } else {
        Err(ExperimentError::invalid(
            key,
            v,
            format!("an integer from {lo} to {hi}"),
        ))
    }
}

/// Validates `[mapping]` (absent: the defaults).
///
/// # Errors
/// [`ExperimentError::Invalid`] naming the key, the value and what is accepted.
pub(crate) fn map_settings(raw: Option<RawChainMapping>) -> Result<ChainMapSettings> {
    let raw = raw.unwrap_or_default();
    let d = ChainMapSettings::default();
    let linear_outputs = match raw.output.as_deref() {
        None | Some("linear") => true,
        Some("constant") => false,
        Some(other) => {
            return Err(ExperimentError::invalid(
                "mapping.output",
                format!("\"{other}\""),
                "\"linear\" or \"constant\"",
            ))
        }
    };
    let box_margin_rad = raw.box_margin_rad.unwrap_or(d.box_margin_rad);
    if !(box_margin_rad.is_finite() && box_margin_rad > 0.0 && box_margin_rad <= 1.0) {
        return Err(ExperimentError::invalid(
            "mapping.box_margin_rad",
            box_margin_rad,
            "a number of radians in (0, 1]",
        ));
    }
    Ok(ChainMapSettings {
        mfs_per_input: in_range(
            "mapping.mfs_per_input",
            raw.mfs_per_input.unwrap_or(d.mfs_per_input),
            2,
            7,
        )?,
        linear_outputs,
        epochs: in_range("mapping.epochs", raw.epochs.unwrap_or(d.epochs), 1, 1000)?,
        box_margin_rad,
        points_per_joint: in_range(
            "mapping.points_per_joint",
            raw.points_per_joint.unwrap_or(d.points_per_joint),
            2,
            50,
        )?,
    })
}
