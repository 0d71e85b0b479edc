//! `[mapping]` of a URDF experiment: the settings of PD+FMT's n-input maps (issue 14 item 4),
//! every key checked, unknown keys refused.

use fuzzymap_manipulator::TaskKind;
use fuzzymap_mapping::nd::{
    input_name, parse_input, sees_first_joint, JointBox, MapInput, NdBudget, NdMapConfig, NdTask,
};
use fuzzymap_mapping::{MfType, OutputType};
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
    inputs: Option<Vec<String>>,
    joint_sums: Option<bool>,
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
/// | `inputs` | see below | – | the maps' inputs: joints `"q2"`, sums of consecutive joints `"q2+q3"`, task coordinates (`"x"`, `"y"`, `"z"`, `"phi"`, `"rx"`, `"ry"`, `"rz"` as the task has them), the tool's cylindrical `"rho"`, `"theta"` (1–8 names, each once) |
/// | `joint_sums` | false | – | per element, joints it sees only through their sum (parallel axes) become one input `q2+q3`, found on the model (`fuzzymap_mapping::nd` dependence analysis) |
///
/// **Inputs and the q1-rotation structure.** Without `inputs`, the maps take q2 … qN and the
/// rotation by q1 is applied exactly (Jᵀ = Kᵀ(q2…) S(q1)ᵀ, B J⁻¹ = B K⁻¹(q2…) S(q1)ᵀ) when
/// the first axis allows it, else q1 … qN (plain). With `inputs`, the list decides:
/// - **no input turns with joint 1** (q2…, their sums, z, rho): structured maps, trained at
///   q1 = 0 and rotated by the measured q1; z and rho must then be invariant under joint 1
///   (a vertical first axis, through the base origin for rho), which training checks on the
///   model and refuses otherwise; an arm whose first joint cannot be factored out is refused
///   (its maps would not see q1);
/// - **some input turns with joint 1** (q1, theta, x, y, phi, rx, ry, rz, a sum with q1):
///   plain maps over the whole box, no rotation; theta stands for q1 on an arm with a
///   vertical first axis (theta = q1 + the tool's angle at q1 = 0).
///
/// Every element still drops the inputs it does not depend on (joints only) and becomes a
/// constant when it does not vary; the maps are evaluated at run time from the measured q and
/// the law's forward kinematics p(q).
#[derive(Debug, Clone, PartialEq)]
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
    /// The maps' inputs (`None`: q2 … qN structured, or q1 … qN plain).
    pub inputs: Option<Vec<MapInput>>,
    /// Merge joints an element sees only through their sum.
    pub joint_sums: bool,
}

impl ChainMapSettings {
    /// True when the inputs keep the q1-rotation structure (`None` and lists with no input that
    /// turns with joint 1).
    pub fn structured(&self, task: TaskKind) -> bool {
        let Ok(task) = NdTask::try_from(task) else {
            return false;
        };
        match &self.inputs {
            None => true,
            Some(l) => !l.iter().any(|&i| sees_first_joint(i, task)),
        }
    }

    /// The training configuration of PD+FMT's maps from these settings (what `reproduce` and
    /// the embedded measurement train): `inputs`, triangular MFs, ANFIS step size 0.01,
    /// pruning on, the default budgets.
    pub fn map_config(
        &self,
        inputs: Vec<MapInput>,
        structured: bool,
        gravity: bool,
        domain: JointBox,
    ) -> NdMapConfig {
        NdMapConfig {
            mfs: vec![self.mfs_per_input; inputs.len()],
            inputs,
            mf_type: MfType::Trimf,
            output_type: if self.linear_outputs {
                OutputType::Linear
            } else {
                OutputType::Constant
            },
            epochs: self.epochs,
            step_size: 0.01,
            structured,
            gravity,
            prune: true,
            joint_sums: self.joint_sums,
            domain,
            budget: NdBudget::default(),
        }
    }
}

impl Default for ChainMapSettings {
    fn default() -> Self {
        ChainMapSettings {
            mfs_per_input: 3,
            linear_outputs: true,
            epochs: 20,
            box_margin_rad: 0.1,
            points_per_joint: 7,
            inputs: None,
            joint_sums: false,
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

/// The input names of `[mapping] inputs` for an arm of `joints` joints and `task`, each once.
fn map_inputs(names: &[String], joints: usize, task: TaskKind) -> Result<Vec<MapInput>> {
    let expected = "1 to 8 distinct names among q1 … qN, sums of consecutive joints (q2+q3), \
                    the task's coordinates, rho and theta";
    let nd = NdTask::try_from(task)
        .map_err(|e| ExperimentError::invalid("arm.task", task.name(), e.to_string()))?;
    if names.is_empty() || names.len() > fuzzymap_fis::MAX_GRID_INPUTS {
        return Err(ExperimentError::invalid(
            "mapping.inputs",
            format!("{names:?}"),
            expected,
        ));
    }
    let mut out: Vec<MapInput> = Vec::with_capacity(names.len());
    for name in names {
        let i = parse_input(name, joints, nd).map_err(|_| {
            ExperimentError::invalid(
                "mapping.inputs",
                format!("\"{name}\""),
                format!(
                    "q1 … q{joints}, a sum of consecutive joints (q2+q3), {} , rho or theta",
                    task.coordinate_names().join(", ")
                ),
            )
        })?;
        if out.contains(&i) {
            return Err(ExperimentError::invalid(
                "mapping.inputs",
                format!("\"{}\" twice", input_name(i, nd)),
                expected,
            ));
        }
        out.push(i);
    }
    Ok(out)
}

/// Validates `[mapping]` (absent: the defaults) for an arm of `joints` joints and `task`.
///
/// # Errors
/// [`ExperimentError::Invalid`] naming the key, the value and what is accepted.
pub(crate) fn map_settings(
    raw: Option<RawChainMapping>,
    joints: usize,
    task: TaskKind,
) -> Result<ChainMapSettings> {
    let raw = raw.unwrap_or_default();
    let inputs = raw
        .inputs
        .as_deref()
        .map(|names| map_inputs(names, joints, task))
        .transpose()?;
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
        inputs,
        joint_sums: raw.joint_sums.unwrap_or(false),
    })
}
