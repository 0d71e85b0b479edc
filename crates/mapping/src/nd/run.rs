//! The one call an experiment makes: train an arm's map set and return it with its error,
//! cost and margin tables.

use core::fmt::Write as _;
use std::collections::BTreeMap;

use crate::cost::MapCost;
use crate::error::Result;
use crate::nd::config::NdMapConfig;
use crate::nd::element::NdElement;
use crate::nd::mapset::{NdElementValue, NdMapSet};
use crate::nd::model::NdModel;
use crate::nd::report::{
    nd_costs, nd_margins, nd_matrix_errors, NdElementReport, NdErrorStats, NdMargin,
};
use crate::nd::saving::unreduced_step_cost;
use crate::nd::structure::{factorisation_residual, gravity_q1_residual};
use crate::nd::train::{exact_grid, train_nd_set, NdProgress};

/// A trained n-joint map set with everything the report needs.
///
/// | Field | Meaning |
/// |---|---|
/// | `maps` | the set (evaluate with [`NdMapSet::mapped`] or through `fuzzymap-control`) |
/// | `elements` | per element: inputs, rules, parameters, counted operations, training |
/// | `errors` | per element of the mapped Jᵀ, B J⁻¹ (and g) on the checking grid of the whole domain |
/// | `step_cost` | one evaluation of the whole set per controller step (inputs, maps, rotation), counted |
/// | `unreduced_step_cost` | the same step if every element were mapped from all the configured inputs (what pruning, constants and joint sums save) |
/// | `margins` | §4 over the checking grid |
/// | `trajectory_margins` | §4 along the given states (empty if none) |
/// | `factorisation_residual` | structured sets: max relative deviation from Jᵀ = Kᵀ S(q1)ᵀ, B J⁻¹ = B K⁻¹ S(q1)ᵀ on the checking grid |
/// | `gravity_q1_residual` | structured sets with g: max relative \|g(q) − g(0, q')\| on the checking grid |
/// | `check_points` | points of the checking grid |
#[derive(Debug, Clone)]
pub struct NdTrainedMaps {
    /// The maps.
    pub maps: NdMapSet,
    /// Per-element cost and training.
    pub elements: Vec<NdElementReport>,
    /// Errors of the mapped matrices.
    pub errors: BTreeMap<NdElement, NdErrorStats>,
    /// Cost of one step.
    pub step_cost: MapCost,
    /// Cost of one step without the dependence analysis.
    pub unreduced_step_cost: MapCost,
    /// Margins over the domain.
    pub margins: Vec<NdMargin>,
    /// Margins along the trajectory.
    pub trajectory_margins: Vec<NdMargin>,
    /// The structured factorisation's residual (Jᵀ and B J⁻¹).
    pub factorisation_residual: Option<f64>,
    /// Structured sets mapping g: max relative |g(q) − g(0, q')| on the checking grid (what
    /// mapping g without q1 neglects).
    pub gravity_q1_residual: Option<f64>,
    /// Checking-grid points.
    pub check_points: usize,
}

/// Trains the map set of `model` as `config` says and measures it: errors on the checking
/// grid of the whole `config.domain`, counted costs, §4 margins over that grid and along
/// `trajectory` (joint states, rad, e.g. the inverse kinematics of the reference). Sizes are
/// checked against `config.budget` before anything is allocated.
///
/// # Errors
/// [`NdMapConfig::validate`]'s ([`crate::MappingError::Budget`] with the size and the limit),
/// training's, the model's (a singular state in the domain or on the trajectory).
///
/// # Example
/// ```no_run
/// use fuzzymap_chain::{ChainSpec, UrdfChain};
/// use fuzzymap_mapping::nd::{train_nd_maps, ChainModel, JointBox, NdBudget, NdMapConfig, NdTask, MapInput};
/// use fuzzymap_mapping::{MfType, OutputType};
/// let urdf = std::fs::read_to_string("planar3.urdf")?;
/// let chain = UrdfChain::<f64, 3>::from_str_named(&urdf, "planar3.urdf", &ChainSpec::new("tool"))?;
/// let model = ChainModel::new(chain.chain, NdTask::Planar)?;
/// let config = NdMapConfig {
///     inputs: vec![MapInput::Joint(1), MapInput::Joint(2)],
///     mfs: vec![3, 3],
///     mf_type: MfType::Gbellmf,
///     output_type: OutputType::Linear,
///     epochs: 50,
///     step_size: 0.01,
///     structured: true,
///     gravity: false,
///     prune: true,
///     joint_sums: false,
///     domain: JointBox { ranges: vec![[-0.5, 0.5], [0.6, 1.6], [0.4, 1.4]], points: vec![5, 9, 9] },
///     budget: NdBudget::default(),
/// };
/// let trained = train_nd_maps(&model, &config, &[], &())?;
/// println!("{}", trained.table());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn train_nd_maps(
    model: &dyn NdModel,
    config: &NdMapConfig,
    trajectory: &[Vec<f64>],
    progress: &dyn NdProgress,
) -> Result<NdTrainedMaps> {
    let (maps, summaries) = train_nd_set(model, config, progress)?;
    let check = exact_grid(model, &config.domain.check_grid())?;
    let errors = nd_matrix_errors(&maps, &check)?;
    let (costs, step_cost) = nd_costs(&maps, &check)?;
    let unreduced_step_cost = unreduced_step_cost(config, &maps, &check)?;
    let margins = nd_margins(&maps, &check)?;
    let along = exact_grid(model, trajectory)?;
    let trajectory_margins = nd_margins(&maps, &along)?;
    let factorisation_residual = match maps.rotation {
        Some(_) => Some(
            check
                .iter()
                .map(|e| factorisation_residual(model, &e.q, false))
                .try_fold(0.0_f64, |m, r| r.map(|r| m.max(r)))?,
        ),
        None => None,
    };
    let gravity_q1_residual = match (maps.rotation, config.gravity) {
        (Some(_), true) => Some(
            check
                .iter()
                .map(|e| gravity_q1_residual(model, &e.q))
                .try_fold(0.0_f64, |m, r| r.map(|r| m.max(r)))?,
        ),
        _ => None,
    };
    let elements = maps
        .elements
        .iter()
        .zip(costs)
        .zip(summaries)
        .map(|((m, cost), training)| NdElementReport {
            element: m.element,
            inputs: m
                .inputs
                .iter()
                .map(|&i| crate::nd::inputs::input_name(i, maps.task))
                .collect(),
            cost,
            training,
        })
        .collect();
    Ok(NdTrainedMaps {
        maps,
        elements,
        errors,
        step_cost,
        unreduced_step_cost,
        margins,
        trajectory_margins,
        factorisation_residual,
        gravity_q1_residual,
        check_points: check.len(),
    })
}

impl NdTrainedMaps {
    /// The cost table (one line per element map) and the error table (one line per element of
    /// the mapped matrices), Markdown, followed by the step cost and the margins.
    pub fn table(&self) -> String {
        let mut s = String::from("| map | inputs | rules | params | flops | div | transc | cmp |\n|---|---|---|---|---|---|---|---|\n");
        for (e, m) in self.elements.iter().zip(&self.maps.elements) {
            let c = &e.cost;
            let inputs = match m.value {
                NdElementValue::Constant(v) => format!("constant {v:.6}"),
                NdElementValue::Map(_) => e.inputs.join(", "),
            };
            let _ = writeln!(
                s,
                "| {} | {inputs} | {} | {} | {} | {} | {} | {} |",
                e.element,
                c.rules,
                c.params,
                c.flops,
                c.divisions,
                c.transcendentals,
                c.comparisons
            );
        }
        for (label, c) in [
            ("**step**", &self.step_cost),
            ("step, all inputs everywhere", &self.unreduced_step_cost),
        ] {
            let _ = writeln!(
                s,
                "| {label} | | {} | {} | {} | {} | {} | {} |",
                c.rules, c.params, c.flops, c.divisions, c.transcendentals, c.comparisons
            );
        }
        s.push('\n');
        s.push_str("| element | max abs | rms | max/range | rms/range |\n|---|---|---|---|---|\n");
        for (el, e) in &self.errors {
            let _ = writeln!(
                s,
                "| {el} | {:.3e} | {:.3e} | {:.3e} | {:.3e} |",
                e.max_abs_error, e.rms_error, e.max_rel_error, e.rms_rel_error
            );
        }
        for (label, ms) in [
            ("domain", &self.margins),
            ("trajectory", &self.trajectory_margins),
        ] {
            for m in ms {
                let _ = writeln!(
                    s,
                    "\nmargin {} over the {label} ({} points): λ_min(sym(I + Ψ)) = {:.4} at q = {:?}",
                    m.matrix.as_str(),
                    m.points,
                    m.min_eig,
                    m.worst_q
                );
            }
        }
        if let Some(r) = self.factorisation_residual {
            let _ = writeln!(
                s,
                "\nfactorisation J = S(q1) K(q2…) residual (relative): {r:.2e}"
            );
        }
        s
    }
}
