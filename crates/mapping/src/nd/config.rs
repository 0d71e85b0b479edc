//! The configuration of an n-joint map set (the `[mapping]` section of a URDF experiment,
//! read by `fuzzymap-experiment`; plain typed values here).

use fuzzymap_anfis::{MfType, OutputType};

use crate::error::{MappingError, Result};
use crate::nd::domain::{checked_product, JointBox, NdBudget};
use crate::nd::inputs::MapInput;

/// How the maps of an n-joint arm are built and trained.
///
/// | Name | Example | Unit | Meaning |
/// |---|---|---|---|
/// | `inputs` | `["q2", "q3"]` | – | map inputs ([`MapInput`]); structured maps take none that sees joint 1 ([`crate::nd::sees_first_joint`]) |
/// | `mfs` | `[3, 3]` | – | MFs per input (≥ 2 each) |
/// | `mf_type` | `trimf` | – | input MF shape |
/// | `output_type` | `linear` | – | consequent order |
/// | `epochs` | 100 | – | ANFIS epochs (hybrid, step size adapted) |
/// | `step_size` | 0.01 | – | initial step size |
/// | `structured` | true | – | map Kᵀ and B K⁻¹ of q2… and rotate by q1 exactly ([`crate::nd::base_rotation`]) |
/// | `gravity` | false | – | also map g(q) |
/// | `prune` | true | – | drop the inputs an element does not depend on over the grid; constants need no map |
/// | `joint_sums` | false | – | with `prune`: joints an element sees only through their sum (parallel axes) become one input `q2+q3` (`crate::nd::train_nd_set`) |
/// | `domain` | – | rad | the joint box and its training grid ([`JointBox`]) |
/// | `budget` | – | – | size limits ([`NdBudget`]) |
#[derive(Debug, Clone, PartialEq)]
pub struct NdMapConfig {
    /// Map inputs.
    pub inputs: Vec<MapInput>,
    /// MFs per input.
    pub mfs: Vec<usize>,
    /// Input MF shape.
    pub mf_type: MfType,
    /// Consequent order.
    pub output_type: OutputType,
    /// Training epochs.
    pub epochs: usize,
    /// Initial step size.
    pub step_size: f64,
    /// Structured maps.
    pub structured: bool,
    /// Map g(q) too.
    pub gravity: bool,
    /// Drop inputs an element does not depend on.
    pub prune: bool,
    /// Merge joints an element sees only through their sum into one input (with `prune`).
    pub joint_sums: bool,
    /// The domain.
    pub domain: JointBox,
    /// Size limits.
    pub budget: NdBudget,
}

/// Rules and parameters of one grid-partition map with `mfs` MFs per input.
pub(crate) fn grid_size(mfs: &[usize], mf_type: MfType, output: OutputType) -> (usize, usize) {
    let rules = checked_product(mfs.iter().copied()).unwrap_or(usize::MAX);
    let per_mf = match mf_type {
        MfType::Gbellmf | MfType::Trimf => 3,
        MfType::Gaussmf => 2,
        MfType::Trapmf => 4,
    };
    let premise: usize = mfs.iter().map(|m| m * per_mf).sum();
    let per_rule = match output {
        OutputType::Constant => 1,
        OutputType::Linear => mfs.len() + 1,
    };
    (
        rules,
        premise.saturating_add(rules.saturating_mul(per_rule)),
    )
}

impl NdMapConfig {
    /// Checks the configuration for an arm of `joints` joints, before anything is allocated.
    ///
    /// # Errors
    /// [`MappingError::Config`] naming the key; [`MappingError::Budget`] when a map's rules
    /// (the product of its MF counts) or parameters, or the grid, exceed the budget.
    pub fn validate(&self, joints: usize) -> Result<()> {
        let bad = |key: &str, value: String, expected| MappingError::Config {
            key: key.into(),
            value,
            expected,
        };
        if self.inputs.is_empty() || self.mfs.len() != self.inputs.len() {
            return Err(bad(
                "mfs",
                format!("{} counts for {} inputs", self.mfs.len(), self.inputs.len()),
                "at least one input and one MF count per input",
            ));
        }
        if let Some(&m) = self.mfs.iter().find(|&&m| m < 2) {
            return Err(bad("mfs", m.to_string(), "at least 2 MFs per input"));
        }
        for (k, i) in self.inputs.iter().enumerate() {
            if self.inputs[..k].contains(i) {
                return Err(bad("inputs", format!("{i:?}"), "each input once"));
            }
            let beyond = match *i {
                MapInput::Joint(j) => j >= joints,
                MapInput::JointSum { first, last } => first >= last || last >= joints,
                _ => false,
            };
            if beyond {
                return Err(bad("inputs", format!("{i:?}"), "a joint of the arm"));
            }
            let sees_q1 = matches!(
                i,
                MapInput::Joint(0) | MapInput::JointSum { first: 0, .. } | MapInput::Angle
            );
            if self.structured && sees_q1 {
                return Err(bad(
                    "inputs",
                    format!("{i:?}"),
                    "no input that turns with joint 1 (q1, theta, a sum with q1) for \
                     structured maps: q1 is applied exactly as a rotation",
                ));
            }
        }
        if self.epochs == 0 || !(self.step_size.is_finite() && self.step_size > 0.0) {
            return Err(bad(
                "epochs",
                format!("{} epochs, step size {}", self.epochs, self.step_size),
                "at least 1 epoch and a finite step size > 0",
            ));
        }
        self.domain.validate(joints, &self.budget)?;
        let (rules, params) = grid_size(&self.mfs, self.mf_type, self.output_type);
        let over = |what: &str, value: usize, limit: usize| MappingError::Budget {
            what: format!("{what} of one map with MFs {:?}", self.mfs),
            value,
            limit,
            hint: "rules grow as the product of the MF counts: use fewer inputs or MFs".into(),
        };
        if rules > self.budget.max_rules {
            return Err(over("rules", rules, self.budget.max_rules));
        }
        if params > self.budget.max_params {
            return Err(over("parameters", params, self.budget.max_params));
        }
        Ok(())
    }
}
