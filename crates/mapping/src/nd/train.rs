//! Training an n-joint map set: the exact terms on the grid, the structure each element shows
//! there (what it depends on), and one ANFIS map per element that needs one.

use fuzzymap_anfis::{genfis_grid, train, AnfisOptions, Dataset, Method};
use fuzzymap_fis::{Evaluator, Fis};
use rayon::prelude::*;

use crate::error::{MappingError, Result};
use crate::nd::config::NdMapConfig;
use crate::nd::dependence::{merge_sums, moves, sum_blocks, Move};
use crate::nd::domain::JointBox;
use crate::nd::element::{NdElement, NdMatrix};
use crate::nd::inputs::input_name;
use crate::nd::inputs::MapInput;
use crate::nd::mapset::{NdElementMap, NdElementValue, NdMapSet};
use crate::nd::model::{NdExact, NdModel, NdTask};
use crate::nd::structure::{base_rotation, check_structured_inputs};

/// Relative tolerance under which an element counts as not varying with a joint (or with a
/// move of angle between two joints, tried at states of the training box): changes at most
/// this times the largest |element| of its matrix over the training grid.
pub const DEPENDENCE_TOLERANCE: f64 = 1e-9;

/// Watches the training of an n-joint map set (no-op defaults; implemented for `()`). Maps
/// train in parallel: the methods take `&self`.
pub trait NdProgress: Sync {
    /// Called once with the number of maps to train.
    fn on_start(&self, maps: usize) {
        let _ = maps;
    }
    /// Called when the map of `element` is trained.
    fn on_map_trained(&self, element: NdElement) {
        let _ = element;
    }
}

impl NdProgress for () {}

/// How one element's map was trained.
#[derive(Debug, Clone, PartialEq)]
pub struct NdTrainingSummary {
    /// The element.
    pub element: NdElement,
    /// The joints (from 0) the element varies with over the training grid.
    pub depends_on: Vec<usize>,
    /// Blocks of joints (first, last, from 0) it sees only through their sum (only searched
    /// with `joint_sums`).
    pub sums: Vec<(usize, usize)>,
    /// Training pairs.
    pub pairs: usize,
    /// (epoch, RMSE) of the checking-best system on the checking data; `None` for constants.
    pub best_chk: Option<(usize, f64)>,
}

/// The exact terms at every point of `grid` (in parallel).
///
/// # Errors
/// The model's errors (the first met).
pub(crate) fn exact_grid(model: &dyn NdModel, grid: &[Vec<f64>]) -> Result<Vec<NdExact>> {
    grid.par_iter().map(|q| model.exact(q)).collect()
}

/// The elements a set maps, row-major: Jᵀ, B J⁻¹ (or Kᵀ, B K⁻¹), then g.
pub(crate) fn set_elements(
    joints: usize,
    m: usize,
    structured: bool,
    gravity: bool,
) -> Vec<NdElement> {
    let (a, b) = if structured {
        (NdMatrix::Kt, NdMatrix::BK)
    } else {
        (NdMatrix::Jt, NdMatrix::BJinv)
    };
    let mut v = NdElement::all(a, joints, m);
    v.extend(NdElement::all(b, joints, m));
    if gravity {
        v.extend(NdElement::all(NdMatrix::Gravity, joints, 1));
    }
    v
}

/// The joints `values` (on `domain`'s training grid) vary with, beyond `tol`.
fn dependence(domain: &JointBox, values: &[f64], tol: f64) -> Vec<usize> {
    let strides = domain.strides();
    (0..domain.joints())
        .filter(|&j| domain.points[j] > 1)
        .filter(|&j| {
            values.iter().enumerate().any(|(idx, &v)| {
                let base = idx - ((idx / strides[j]) % domain.points[j]) * strides[j];
                (v - values[base]).abs() > tol
            })
        })
        .collect()
}

/// The data set of `inputs` → `element` on exact points.
fn dataset(element: NdElement, inputs: &[MapInput], pts: &[NdExact]) -> Result<Dataset> {
    let mut x = Vec::with_capacity(pts.len() * inputs.len());
    for e in pts {
        x.extend(inputs.iter().map(|i| i.value(&e.q, &e.p)));
    }
    let y = pts.iter().map(|e| element.of(e)).collect();
    Dataset::new(inputs.len(), x, y).map_err(|source| MappingError::Anfis {
        setup: "nd".into(),
        element: element.to_string(),
        source,
    })
}

/// One element to train: its inputs after pruning, or the constant that stands for it.
struct Job {
    element: NdElement,
    task: NdTask,
    inputs: Vec<MapInput>,
    mfs: Vec<usize>,
    depends_on: Vec<usize>,
    sums: Vec<(usize, usize)>,
    constant: Option<f64>,
}

fn plan(
    config: &NdMapConfig,
    task: NdTask,
    domain: &JointBox,
    elements: &[NdElement],
    trn: &[NdExact],
    moves: &[Move],
) -> Vec<Job> {
    let scale = |m: NdMatrix| {
        elements
            .iter()
            .filter(|e| e.matrix == m)
            .flat_map(|e| trn.iter().map(move |p| e.of(p).abs()))
            .fold(1e-300_f64, f64::max)
    };
    elements
        .iter()
        .map(|&element| {
            let values: Vec<f64> = trn.iter().map(|p| element.of(p)).collect();
            let tol = DEPENDENCE_TOLERANCE * scale(element.matrix);
            let depends_on = dependence(domain, &values, tol);
            let (inputs, mfs): (Vec<MapInput>, Vec<usize>) = config
                .inputs
                .iter()
                .zip(&config.mfs)
                .filter(|(i, _)| {
                    !config.prune || !matches!(i, MapInput::Joint(j) if !depends_on.contains(j))
                })
                .map(|(i, m)| (*i, *m))
                .unzip();
            let sums = if config.prune && config.joint_sums {
                sum_blocks(element, &depends_on, moves, tol)
            } else {
                Vec::new()
            };
            let (inputs, mfs) = merge_sums(&inputs, &mfs, &sums);
            let mean = values.iter().sum::<f64>() / values.len().max(1) as f64;
            let constant = if config.prune && depends_on.is_empty() {
                Some(values.first().copied().unwrap_or(0.0))
            } else {
                inputs.is_empty().then_some(mean)
            };
            Job {
                element,
                task,
                inputs,
                mfs,
                depends_on,
                sums,
                constant,
            }
        })
        .collect()
}

fn train_job(
    config: &NdMapConfig,
    job: &Job,
    trn: &[NdExact],
    chk: &[NdExact],
) -> Result<(NdElementMap, NdTrainingSummary)> {
    let summary = |best_chk| NdTrainingSummary {
        element: job.element,
        depends_on: job.depends_on.clone(),
        sums: job.sums.clone(),
        pairs: trn.len(),
        best_chk,
    };
    if let Some(c) = job.constant {
        let map = NdElementMap {
            element: job.element,
            inputs: Vec::new(),
            value: NdElementValue::Constant(c),
        };
        return Ok((map, summary(None)));
    }
    let wrap = |source| MappingError::Anfis {
        setup: "nd".into(),
        element: job.element.to_string(),
        source,
    };
    let d_trn = dataset(job.element, &job.inputs, trn)?;
    let d_chk = dataset(job.element, &job.inputs, chk)?;
    let init = genfis_grid(&d_trn, &job.mfs, config.mf_type, config.output_type).map_err(wrap)?;
    let options = AnfisOptions {
        epochs: config.epochs,
        initial_step: config.step_size,
        method: Method::Hybrid,
        ..AnfisOptions::default()
    };
    let t = train(&init, &d_trn, Some(&d_chk), &options, &mut ()).map_err(wrap)?;
    let mut fis: Fis<f64> = t.check_fis.unwrap_or(t.fis);
    fis.name = job.element.to_string();
    for (var, i) in fis.inputs.iter_mut().zip(&job.inputs) {
        var.name = input_name(*i, job.task);
    }
    if let Some(o) = fis.outputs.first_mut() {
        o.name = job.element.to_string();
    }
    let ev = Evaluator::new(fis).map_err(|source| MappingError::Fis {
        setup: "nd".into(),
        element: job.element.to_string(),
        source,
    })?;
    let map = NdElementMap {
        element: job.element,
        inputs: job.inputs.clone(),
        value: NdElementValue::Map(Box::new(ev)),
    };
    Ok((map, summary(t.best_chk)))
}

/// Trains the map set of `model` as `config` says: the grid over `config.domain` (joint 1
/// held at 0 for structured maps), one map per element (constants where an element does not
/// vary), deterministic (ANFIS is, and results are collected in element order).
///
/// # Errors
/// [`NdMapConfig::validate`]'s errors, [`base_rotation`]'s for structured maps, the
/// model's, and [`MappingError::Anfis`] when a map cannot be trained.
pub fn train_nd_set(
    model: &dyn NdModel,
    config: &NdMapConfig,
    progress: &dyn NdProgress,
) -> Result<(NdMapSet, Vec<NdTrainingSummary>)> {
    let n = model.joints();
    config.validate(n)?;
    let m = model.task().dimension();
    if let Some(i) = config
        .inputs
        .iter()
        .find(|i| matches!(i, MapInput::Task(k) if *k >= m))
    {
        return Err(MappingError::Config {
            key: "inputs".into(),
            value: format!("{i:?}"),
            expected: "a coordinate of the arm's task",
        });
    }
    let rotation = config
        .structured
        .then(|| base_rotation(model))
        .transpose()?;
    if config.structured {
        check_structured_inputs(model, config)?;
    }
    let domain = if config.structured {
        config.domain.with_first_held()
    } else {
        config.domain.clone()
    };
    let trn = exact_grid(model, &domain.train_grid())?;
    let chk = exact_grid(model, &domain.check_grid())?;
    let elements = set_elements(
        n,
        model.task().dimension(),
        config.structured,
        config.gravity,
    );
    let moves = if config.prune && config.joint_sums {
        moves(model, &domain)?
    } else {
        Vec::new()
    };
    let jobs = plan(config, model.task(), &domain, &elements, &trn, &moves);
    progress.on_start(jobs.iter().filter(|j| j.constant.is_none()).count());
    let trained: Vec<(NdElementMap, NdTrainingSummary)> = jobs
        .par_iter()
        .map(|job| {
            let r = train_job(config, job, &trn, &chk);
            if job.constant.is_none() {
                progress.on_map_trained(job.element);
            }
            r
        })
        .collect::<Result<_>>()?;
    let (elements, summaries) = trained.into_iter().unzip();
    let set = NdMapSet {
        joints: n,
        task: model.task(),
        rotation,
        elements,
    };
    Ok((set, summaries))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dependence_finds_the_varying_joints() {
        let domain = JointBox {
            ranges: vec![[0.0, 1.0], [0.0, 1.0], [0.0, 1.0]],
            points: vec![2, 3, 2],
        };
        let values: Vec<f64> = domain
            .train_grid()
            .iter()
            .map(|q| q[0] + 2.0 * q[2])
            .collect();
        assert_eq!(dependence(&domain, &values, 1e-12), vec![0, 2]);
        let constant = vec![1.5; values.len()];
        assert!(dependence(&domain, &constant, 1e-12).is_empty());
    }
}
