//! Training the element maps with ANFIS (paper §5: MATLAB's ANFIS Editor, hybrid learning).

use fuzzymap_anfis::{genfis_grid, train, AnfisOptions, Dataset, Method, Termination};
use fuzzymap_arm::Arm;
use fuzzymap_fis::Fis;
use rayon::prelude::*;

use crate::config::{Algorithm, ElementSettings, InputVar, MappingConfig};
use crate::domain::{Domain, Polar};
use crate::element::{ExactPoint, SetupKind};
use crate::error::{MappingError, Result};
use crate::ids::ElementId;
use crate::mapset::{ElementMap, MapSet, TrainedSetup};

/// Watches the training of a map set. Every method has a no-op default; implemented for `()`.
/// Maps train in parallel, so the methods take `&self` and may be called from several threads.
pub trait Progress: Sync {
    /// Called once before training starts, with the number of maps to train.
    fn on_start(&self, maps: usize) {
        let _ = maps;
    }
    /// Called when the map of `setup`/`element` is trained.
    fn on_map_trained(&self, setup: &str, element: ElementId) {
        let _ = (setup, element);
    }
}

impl Progress for () {}

/// How the training of one element went.
#[derive(Debug, Clone, PartialEq)]
pub struct TrainingSummary {
    /// The setup.
    pub setup: String,
    /// The element.
    pub element: ElementId,
    /// Epochs run (GUI epochs in editor mode).
    pub epochs: usize,
    /// Why training ended.
    pub termination: Termination,
    /// (epoch, RMSE) of the training-best system on the training data.
    pub best_trn: (usize, f64),
    /// (epoch, RMSE) of the checking-best system on the checking data.
    pub best_chk: Option<(usize, f64)>,
    /// Training pairs.
    pub pairs: usize,
}

/// A trained map set and how each map's training went.
#[derive(Debug, Clone)]
pub struct TrainedMaps {
    /// The maps.
    pub maps: MapSet,
    /// One summary per map, in the order of the setups and their elements.
    pub summaries: Vec<TrainingSummary>,
}

/// The training or checking points of an element: the 2-D grid, or the radius line for the
/// structured (radius-only) factors.
fn points(domain: &Domain, kind: SetupKind, checking: bool) -> Vec<Polar> {
    if kind == SetupKind::Structured {
        let radii = if checking {
            domain.check_radii()
        } else {
            domain.train_radii()
        };
        radii.into_iter().map(|r| (domain.angle[0], r)).collect()
    } else if checking {
        domain.check_grid()
    } else {
        domain.train_grid()
    }
}

/// The data set of `element` on `points`: inputs projected on the map's inputs, target the
/// exact element.
fn dataset(
    arm: &Arm<f64>,
    domain: &Domain,
    kind: SetupKind,
    element: ElementId,
    inputs: &[InputVar],
    pts: &[Polar],
) -> Result<Dataset> {
    let mut x = Vec::with_capacity(pts.len() * inputs.len());
    let mut y = Vec::with_capacity(pts.len());
    for &(a, r) in pts {
        let e = ExactPoint::new(arm, domain.elbow, a, r)?;
        for v in inputs {
            x.push(match v {
                InputVar::Angle => a,
                InputVar::Radius => r,
            });
        }
        y.push(e.element(kind, element).unwrap_or(f64::NAN));
    }
    Dataset::new(inputs.len(), x, y).map_err(|source| MappingError::Anfis {
        setup: String::new(),
        element: element.name().to_string(),
        source,
    })
}

/// Trains the map of one element of a setup.
///
/// The initial system is MATLAB's grid partition (`genfis1`) of the training data; ANFIS
/// hybrid learning then runs with checking data on the offset grid, and the map is the
/// checking-best system (MATLAB's `chkFis`; in `editor` mode the checking-best of the last GUI
/// epoch, which is what the ANFIS Editor returns with checking data loaded). The training-best
/// system overfits the steep region near the outer radius, where B J⁻¹ grows like 1/sin q2.
/// Inputs are renamed `angle`/`radius`, the output after the element (`jt_11`, `bjinv_21`,
/// `kt21`, …), the system `<setup>_<element>`.
///
/// # Errors
/// [`MappingError::Arm`] for a domain point outside the arm's reach,
/// [`MappingError::Anfis`] when initialisation or training fails.
pub fn train_element(
    arm: &Arm<f64>,
    domain: &Domain,
    setup: &str,
    kind: SetupKind,
    element: ElementId,
    s: &ElementSettings,
) -> Result<(ElementMap, TrainingSummary)> {
    let wrap = |source| MappingError::Anfis {
        setup: setup.to_string(),
        element: element.name().to_string(),
        source,
    };
    let relabel = |e: MappingError| match e {
        MappingError::Anfis { source, .. } => wrap(source),
        other => other,
    };
    let trn = dataset(
        arm,
        domain,
        kind,
        element,
        &s.inputs,
        &points(domain, kind, false),
    )
    .map_err(relabel)?;
    let chk = dataset(
        arm,
        domain,
        kind,
        element,
        &s.inputs,
        &points(domain, kind, true),
    )
    .map_err(relabel)?;
    let init = genfis_grid(&trn, &s.mfs, s.mf_type, s.output_type).map_err(wrap)?;
    let options = AnfisOptions {
        epochs: s.epochs,
        initial_step: s.step_size,
        method: Method::Hybrid,
        editor_mode: s.algorithm == Algorithm::Editor,
        ..AnfisOptions::default()
    };
    let t = train(&init, &trn, Some(&chk), &options, &mut ()).map_err(wrap)?;
    let mut fis: Fis<f64> = t.check_fis.unwrap_or(t.fis);
    fis.name = format!("{setup}_{element}");
    for (var, v) in fis.inputs.iter_mut().zip(&s.inputs) {
        var.name = v.as_str().to_string();
    }
    if let Some(o) = fis.outputs.first_mut() {
        o.name = match kind {
            SetupKind::Jt => format!("jt_{element}"),
            SetupKind::BJinv => format!("bjinv_{element}"),
            SetupKind::Structured => element.name().to_string(),
        };
    }
    let map = ElementMap::new(setup, element, s.inputs.clone(), fis)?;
    let summary = TrainingSummary {
        setup: setup.to_string(),
        element,
        epochs: t.history.len(),
        termination: t.termination,
        best_trn: t.best_trn,
        best_chk: t.best_chk,
        pairs: trn.len(),
    };
    Ok((map, summary))
}

/// Trains every element of every setup in `config` (in parallel over the elements).
///
/// # Errors
/// [`train_element`]'s errors (the first one met).
///
/// # Example
/// ```no_run
/// use fuzzymap_arm::{Arm, ArmParams};
/// use fuzzymap_mapping::{train_all, MappingConfig};
/// let arm = Arm::new(ArmParams::table1())?;
/// let trained = train_all(&arm, &MappingConfig::default(), &())?;
/// assert_eq!(trained.maps.setups.len(), 5);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn train_all(
    arm: &Arm<f64>,
    config: &MappingConfig,
    progress: &dyn Progress,
) -> Result<TrainedMaps> {
    train_setups(arm, config, &config.setups().map(|(n, _, _)| n), progress)
}

/// Trains the named setups of `config` (`"jt"`, `"bjinv_lowcost"`, …) in the given order.
///
/// # Errors
/// [`MappingError::Config`] for an unknown name; [`train_element`]'s errors.
pub fn train_setups(
    arm: &Arm<f64>,
    config: &MappingConfig,
    names: &[&str],
    progress: &dyn Progress,
) -> Result<TrainedMaps> {
    config.validate()?;
    let domain = Domain::new(&config.domain);
    let all = config.setups();
    let mut jobs = Vec::new();
    for &name in names {
        let Some(&(setup, kind, sc)) = all.iter().find(|(n, _, _)| *n == name) else {
            return Err(MappingError::Config {
                key: "setups".into(),
                value: name.to_string(),
                expected: "jt, jt_2d, bjinv_accurate, bjinv_lowcost or structured",
            });
        };
        for &element in kind.elements() {
            jobs.push((setup, kind, element, sc.element(element)));
        }
    }
    progress.on_start(jobs.len());
    let trained: Vec<(ElementMap, TrainingSummary)> = jobs
        .par_iter()
        .map(|(setup, kind, element, s)| {
            let r = train_element(arm, &domain, setup, *kind, *element, s);
            progress.on_map_trained(setup, *element);
            r
        })
        .collect::<Result<_>>()?;
    let mut setups: Vec<TrainedSetup> = Vec::new();
    let mut summaries = Vec::new();
    for ((setup, kind, _, _), (map, summary)) in jobs.iter().zip(trained) {
        match setups.iter_mut().find(|s| s.name == *setup) {
            Some(s) => s.maps.push(map),
            None => setups.push(TrainedSetup {
                name: setup.to_string(),
                kind: *kind,
                maps: vec![map],
            }),
        }
        summaries.push(summary);
    }
    Ok(TrainedMaps {
        maps: MapSet { setups },
        summaries,
    })
}
