//! What the load measurement runs: the experiment's controllers, their fuzzy maps in each
//! scalar type, and the sequence of measured states along the experiment's trajectory.

use fuzzymap_arm::{Arm, ArmParams, Elbow};
use fuzzymap_control::{Evaluator, FmtMaps, Gains, JointState, StructuredMaps, TaskReference};
use fuzzymap_fis::Fis;
use fuzzymap_mapping::{train_setups, MapSet, TrainedSetup};
use fuzzymap_real::Real;

use crate::error::{ExperimentError, Result, ResultExt};
use crate::ids::{ControllerId, SetupId};
use crate::load::{ControllerGains, Experiment};
use fuzzymap_mapping::{ElementId, Factor};

/// The setups the FMT controllers need.
pub(crate) const SETUPS: [SetupId; 4] = [
    SetupId::Jt,
    SetupId::BjinvLowcost,
    SetupId::BjinvAccurate,
    SetupId::Structured,
];

/// Trains the four setups the FMT controllers need with the experiment's `[mapping]`.
///
/// # Errors
/// A training failure.
pub fn train_maps(exp: &Experiment) -> Result<MapSet> {
    let arm = Arm::new(exp.arm)?;
    let names: Vec<&str> = SETUPS.iter().map(|s| s.key()).collect();
    let trained = train_setups(&arm, &exp.mapping, &names, &())
        .context_with(|| "training the fuzzy maps for the FMT controllers".into())?;
    Ok(trained.maps)
}

/// The maps of every FMT controller in scalar type `R`.
#[derive(Debug, Clone)]
pub(crate) struct ControllerMaps<R> {
    /// Jᵀ (Table 3) and low-cost B J⁻¹ (Table 5).
    pub(crate) lowcost: FmtMaps<R>,
    /// Jᵀ (Table 3) and accurate B J⁻¹ (Table 4).
    pub(crate) accurate: FmtMaps<R>,
    /// The six radius-only maps.
    pub(crate) structured: StructuredMaps<R>,
}

fn setup(maps: &MapSet, id: SetupId) -> Result<&TrainedSetup> {
    maps.setup(id.key()).ok_or_else(|| {
        let needed: Vec<&str> = SETUPS.iter().map(|s| s.key()).collect();
        ExperimentError::invalid(
            "maps",
            format!("no setup `{id}`"),
            format!("the setups {needed:?}"),
        )
    })
}

fn evaluator<R: Real>(setup: &TrainedSetup, element: ElementId) -> Result<Evaluator<R>> {
    let map = setup.element_map(element).ok_or_else(|| {
        ExperimentError::invalid(
            format!("maps.{}", setup.name),
            format!("no map `{element}`"),
            format!("a map `{element}.fis`"),
        )
    })?;
    let fis: Fis<R> = map.fis().cast::<R>();
    Evaluator::new(fis).context_with(|| format!("map {}/{element}", setup.name))
}

fn four<R: Real>(setup: &TrainedSetup) -> Result<[Evaluator<R>; 4]> {
    let [a, b, c, d] = ElementId::MATRIX;
    Ok([
        evaluator(setup, a)?,
        evaluator(setup, b)?,
        evaluator(setup, c)?,
        evaluator(setup, d)?,
    ])
}

/// The eight PD+FMT maps of Jᵀ setup `jt` and B J⁻¹ setup `bj`, with their inputs.
fn fmt<R: Real>(jt: &TrainedSetup, bj: &TrainedSetup) -> Result<FmtMaps<R>> {
    Ok(FmtMaps {
        jt: four(jt)?,
        jt_inputs: crate::maps::element_inputs(jt)?,
        bjinv: four(bj)?,
        bjinv_inputs: crate::maps::element_inputs(bj)?,
    })
}

impl<R: Real> ControllerMaps<R> {
    /// Casts the trained maps to `R` (the systems' parameters rounded to `R`).
    pub(crate) fn new(maps: &MapSet) -> Result<Self> {
        let jt = setup(maps, SetupId::Jt)?;
        let s = setup(maps, SetupId::Structured)?;
        let f = |x: Factor| evaluator(s, ElementId::Factor(x));
        Ok(ControllerMaps {
            lowcost: fmt(jt, setup(maps, SetupId::BjinvLowcost)?)?,
            accurate: fmt(jt, setup(maps, SetupId::BjinvAccurate)?)?,
            structured: StructuredMaps {
                kt21: f(Factor::Kt21)?,
                kt22: f(Factor::Kt22)?,
                bk11: f(Factor::Bk11)?,
                bk12: f(Factor::Bk12)?,
                bk21: f(Factor::Bk21)?,
                bk22: f(Factor::Bk22)?,
            },
        })
    }
}

/// One controller input: sample time t (s), measured state, reference.
pub(crate) type Sample<R> = (R, JointState<R>, TaskReference<R>);

/// `n` samples equally spaced over the experiment's run (t_k = T k / n s).
///
/// At each t the reference is the trajectory's p_d, ṗ_d, p̈_d; the measured state is the
/// inverse kinematics (q2 > 0) of p_d offset by a tracking error of up to 1 mm, and the joint
/// velocity J⁻¹ of ṗ_d offset by up to 1 cm/s, so that p̃ and p̃̇ are not zero (a closed loop
/// never tracks exactly). The offsets are deterministic.
pub(crate) fn samples(arm: &Arm<f64>, exp: &Experiment, n: usize) -> Result<Vec<Sample<f64>>> {
    let traj = &exp.trajectory;
    let n = n.max(1);
    (0..n)
        .map(|k| {
            let t = exp.duration_s * k as f64 / n as f64;
            let r = traj.reference(t);
            let dp = [1e-3 * (7.0 * t).sin(), 1e-3 * (5.0 * t).cos()];
            let dv = [1e-2 * (3.0 * t).cos(), 1e-2 * (11.0 * t).sin()];
            let p = [r.p[0] + dp[0], r.p[1] + dp[1]];
            let q = arm
                .inverse_kinematics(p, Elbow::Positive)
                .context_with(|| format!("inverse kinematics of the trajectory at t = {t} s"))?;
            let jinv = arm.jacobian_inverse(q)?;
            let qd = jinv.mul_vec([r.v[0] + dv[0], r.v[1] + dv[1]]);
            Ok((t, JointState { q, qd }, r))
        })
        .collect()
}

/// The samples in scalar type `R` (values rounded to `R`).
pub(crate) fn cast_samples<R: Real>(s: &[Sample<f64>]) -> Vec<Sample<R>> {
    let v = |x: [f64; 2]| [R::from_f64(x[0]), R::from_f64(x[1])];
    s.iter()
        .map(|(t, st, r)| {
            (
                R::from_f64(*t),
                JointState {
                    q: v(st.q),
                    qd: v(st.qd),
                },
                TaskReference {
                    p: v(r.p),
                    v: v(r.v),
                    a: v(r.a),
                },
            )
        })
        .collect()
}

/// The experiment's arm in scalar type `R`.
pub(crate) fn arm<R: Real>(params: &ArmParams<f64>) -> Result<Arm<R>> {
    Ok(Arm::new(params.cast::<R>())?)
}

/// The experiment's gains in scalar type `R`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct CastGains<R> {
    pub(crate) pd: Gains<R>,
    pub(crate) mbt: Gains<R>,
    pub(crate) fmt: Gains<R>,
    pub(crate) full: Gains<R>,
}

impl<R: Real> CastGains<R> {
    pub(crate) fn new(g: &ControllerGains) -> Self {
        let c = |g: Gains<f64>| Gains {
            kp: R::from_f64(g.kp),
            kd: R::from_f64(g.kd),
        };
        CastGains {
            pd: c(g.pd),
            mbt: c(g.mbt),
            fmt: c(g.fmt),
            full: c(g.full),
        }
    }
}

/// Builds the controller `$kind` in the scalar type of `$arm` with the experiment's gains
/// `$gains` (a [`CastGains`]) as `$c` and evaluates `$body` with it; each arm is monomorphic,
/// so the timed loop has no dynamic dispatch.
macro_rules! with_controller {
    ($kind:expr, $arm:expr, $gains:expr, $maps:expr, |$c:ident| $body:expr) => {{
        use fuzzymap_control::{FullModel, Pd, PdFmt, PdFmtStructured, PdMbt, PdMbtPaper};
        use $crate::ids::ControllerId as Id;
        let arm = $arm;
        let maps = $maps;
        let g = $gains;
        match $kind {
            Id::Pd => {
                let mut $c = Pd::new(arm, g.pd)?;
                $body
            }
            Id::Mbt => {
                let mut $c = PdMbt::new(arm, g.mbt)?;
                $body
            }
            Id::MbtPaper => {
                let mut $c = PdMbtPaper::new(arm, g.mbt)?;
                $body
            }
            Id::FmtLowcost => {
                let mut $c = PdFmt::new(arm, g.fmt, maps.lowcost.clone())?;
                $body
            }
            Id::FmtAccurate => {
                let mut $c = PdFmt::new(arm, g.fmt, maps.accurate.clone())?;
                $body
            }
            Id::FmtStructured => {
                let mut $c = PdFmtStructured::new(arm, g.fmt, maps.structured.clone())?;
                $body
            }
            Id::Full => {
                let mut $c = FullModel::new(arm, g.full)?;
                $body
            }
        }
    }};
}

pub(crate) use with_controller;

/// The controllers measured, in table order.
pub(crate) const MEASURED: [ControllerId; 7] = ControllerId::ALL;
