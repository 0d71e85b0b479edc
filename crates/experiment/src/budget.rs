//! Budgets: every size an experiment makes is checked against a documented limit before
//! anything is allocated or looped over (issue 11). Each check is O(1) in the sizes; the
//! message gives the estimate (time steps, bytes) and the limit.
//!
//! | Size | Limit | Paper | Why |
//! |---|---|---|---|
//! | run length (`simulation.duration_s` or the trajectory's) | [`MAX_DURATION_S`] | 20 s | the trajectory is sampled every 10 ms for the margins and figures |
//! | control samples = duration × `control_rate_hz` | [`MAX_CONTROL_SAMPLES`] | 2e4 | `reproduce` records every sample of every controller |
//! | RK4 steps = samples × `substeps` | [`MAX_INTEGRATION_STEPS`] | 2e5 | run time |
//! | `plant.delay_samples` | [`MAX_DELAY_SAMPLES`] | 0 | the delay line holds that many states |
//! | `mapping.domain.train_points` (product), `radius_points_1d` | [`MAX_TRAIN_POINTS`] | 209, 41 | training data per map |
//! | `mapping.domain.eval_points` (product) | [`MAX_EVAL_POINTS`] | 4641 | exact and mapped values per point |
//! | consequent parameters of one map | [`MAX_CONSEQUENT_PARAMS`] | 27 | the least-squares matrix is params² |

use fuzzymap_mapping::{MappingConfig, OutputType, SetupConfig};
use fuzzymap_sim::Sample;

use crate::error::{ExperimentError, Result};

/// Longest run, s (180 × Eq. 19).
pub const MAX_DURATION_S: f64 = 3600.0;
/// Most control samples of one run (10 × Eq. 19 at 1 kHz).
pub const MAX_CONTROL_SAMPLES: f64 = 200_000.0;
/// Most RK4 steps of one run (100 × Eq. 19 with 10 substeps).
pub const MAX_INTEGRATION_STEPS: f64 = 20_000_000.0;
/// Longest sensor delay, control samples.
pub const MAX_DELAY_SAMPLES: usize = 100_000;
/// Most training points of one map (the 2-D grid's product, or the radius line).
pub const MAX_TRAIN_POINTS: usize = 100_000;
/// Most points of the dense evaluation grid.
pub const MAX_EVAL_POINTS: usize = 1_000_000;
/// Most consequent parameters of one map (rules × (inputs + 1), or rules for constant outputs).
pub const MAX_CONSEQUENT_PARAMS: usize = 4096;

/// Bytes kept per control sample and simulated controller by `reproduce`: the recorded
/// [`Sample`] and its `log.csv` row (18 numbers of ~20 characters).
const BYTES_PER_SAMPLE: f64 = (core::mem::size_of::<Sample>() + 360) as f64;

fn over(key: &str, estimate: String, limit: String) -> ExperimentError {
    ExperimentError::Budget {
        key: key.into(),
        estimate,
        limit,
    }
}

/// Checks the run's length, samples and RK4 steps (before the trajectory is sampled).
///
/// # Errors
/// [`ExperimentError::Budget`] naming the keys, with the estimate and the limit.
pub(crate) fn check_run(
    duration_key: &str,
    duration_s: f64,
    rate_hz: f64,
    substeps: usize,
) -> Result<()> {
    if duration_s > MAX_DURATION_S {
        return Err(over(
            duration_key,
            format!("a run of {duration_s:e} s"),
            format!("{MAX_DURATION_S} s"),
        ));
    }
    let samples = duration_s * rate_hz;
    if samples > MAX_CONTROL_SAMPLES {
        let bytes = samples * BYTES_PER_SAMPLE * 6.0;
        return Err(over(
            &format!("{duration_key} × simulation.control_rate_hz"),
            format!(
                "{samples:.3e} control samples ({duration_s:e} s × {rate_hz:e} Hz; \
                 ~{:.1e} bytes recorded by reproduce)",
                bytes
            ),
            format!("{MAX_CONTROL_SAMPLES:e} samples"),
        ));
    }
    let steps = samples * substeps as f64;
    if steps > MAX_INTEGRATION_STEPS {
        return Err(over(
            "simulation.substeps",
            format!("{steps:.3e} RK4 steps ({samples:.3e} samples × {substeps} substeps)"),
            format!("{MAX_INTEGRATION_STEPS:e} steps"),
        ));
    }
    Ok(())
}

/// Checks the sensor delay line.
///
/// # Errors
/// [`ExperimentError::Budget`].
pub(crate) fn check_delay(delay_samples: usize) -> Result<()> {
    if delay_samples > MAX_DELAY_SAMPLES {
        let bytes = delay_samples as f64 * 32.0;
        return Err(over(
            "plant.delay_samples",
            format!("{delay_samples} samples of delay line (~{bytes:.1e} bytes)"),
            format!("{MAX_DELAY_SAMPLES} samples"),
        ));
    }
    Ok(())
}

/// Consequent parameters of a grid map with `mfs` MFs per input (saturating).
fn consequent_params(mfs: &[usize], output: OutputType) -> usize {
    let rules = mfs.iter().fold(1usize, |a, &n| a.saturating_mul(n));
    match output {
        OutputType::Constant => rules,
        OutputType::Linear => rules.saturating_mul(mfs.len() + 1),
    }
}

/// The distinct training points a map of `s` sees: the 2-D grid, or its angle or radius line.
fn distinct_points(m: &MappingConfig, s: &fuzzymap_mapping::ElementSettings) -> usize {
    use fuzzymap_mapping::InputVar;
    let [na, nr] = m.domain.train_points;
    match s.inputs.as_slice() {
        [InputVar::Angle] => na,
        [InputVar::Radius] if m.structured.inputs == s.inputs => m.domain.radius_points_1d,
        [InputVar::Radius] => nr,
        _ => na.saturating_mul(nr),
    }
}

fn check_setup(
    m: &MappingConfig,
    key: &str,
    kind: fuzzymap_mapping::SetupKind,
    s: &SetupConfig,
) -> Result<()> {
    for &name in kind.elements() {
        let e = s.element(name);
        let params = consequent_params(&e.mfs, e.output_type);
        let mfs_key = if s
            .elements
            .get(name.name())
            .and_then(|o| o.mfs.as_ref())
            .is_some()
        {
            format!("mapping.{key}.elements.{name}.mfs")
        } else {
            format!("mapping.{key}.mfs")
        };
        if params > MAX_CONSEQUENT_PARAMS {
            return Err(over(
                &mfs_key,
                format!(
                    "{params} consequent parameters for map {name} (a least-squares matrix of \
                     ~{:.1e} bytes)",
                    (params as f64).powi(2) * 8.0
                ),
                format!("{MAX_CONSEQUENT_PARAMS} parameters"),
            ));
        }
        let points = if kind == fuzzymap_mapping::SetupKind::Structured {
            m.domain.radius_points_1d
        } else {
            distinct_points(m, &e)
        };
        if params > points {
            return Err(ExperimentError::invalid(
                mfs_key,
                format!("{:?}", e.mfs),
                format!(
                    "at most {points} consequent parameters for map {name}: it has {params} \
                     ({} outputs) on {points} distinct training points, an underdetermined \
                     least-squares problem (`fuzzymap anfis` refuses it too); use fewer MFs{}, \
                     or more training points (`mapping.domain`)",
                    e.output_type.as_str(),
                    if e.output_type == OutputType::Linear {
                        " or constant outputs"
                    } else {
                        ""
                    }
                ),
            ));
        }
    }
    Ok(())
}

/// Checks the mapping grids and every map's parameter count (after the config is valid).
///
/// # Errors
/// [`ExperimentError::Budget`], or [`ExperimentError::Invalid`] for an underdetermined map.
pub(crate) fn check_mapping(m: &MappingConfig) -> Result<()> {
    let d = &m.domain;
    let train = d.train_points[0].saturating_mul(d.train_points[1]);
    if train > MAX_TRAIN_POINTS {
        return Err(over(
            "mapping.domain.train_points",
            format!("{train} training points per map ({:?})", d.train_points),
            format!("{MAX_TRAIN_POINTS} points"),
        ));
    }
    if d.radius_points_1d > MAX_TRAIN_POINTS {
        return Err(over(
            "mapping.domain.radius_points_1d",
            format!("{} training points", d.radius_points_1d),
            format!("{MAX_TRAIN_POINTS} points"),
        ));
    }
    let eval = d.eval_points[0].saturating_mul(d.eval_points[1]);
    if eval > MAX_EVAL_POINTS {
        return Err(over(
            "mapping.domain.eval_points",
            format!(
                "{eval} evaluation points ({:?}; ~{:.1e} bytes of exact values)",
                d.eval_points,
                eval as f64 * 200.0
            ),
            format!("{MAX_EVAL_POINTS} points"),
        ));
    }
    for (key, kind, s) in m.setups() {
        check_setup(m, key, kind, s)?;
    }
    Ok(())
}
