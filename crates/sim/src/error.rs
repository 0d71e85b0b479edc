//! Errors of the simulator.

use fuzzymap_real::Num;

use fuzzymap_arm::ArmError;
use fuzzymap_control::ControlError;

/// What can go wrong when building or running a simulation.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum SimError {
    /// A setting is out of range (key as in the experiment file, e.g. `simulation.substeps`).
    #[error("setting `{key}` = {value}: expected {expected}")]
    InvalidSetting {
        /// The setting's key path.
        key: &'static str,
        /// The value given (as text).
        value: String,
        /// What was expected.
        expected: &'static str,
    },
    /// The trajectory leaves the reachable annulus (or comes within the margin of a singular
    /// radius) at time `t`.
    #[error(
        "trajectory at t = {} s: p_d = ({}, {}) m at radius {} m is unreachable or too \
         close to a singularity: expected {} m ≤ r ≤ {} m",
        Num(*.t), Num(*.x), Num(*.y), Num(*.radius), Num(*.r_min), Num(*.r_max)
    )]
    Unreachable {
        /// Time, s.
        t: f64,
        /// x_d, m.
        x: f64,
        /// y_d, m.
        y: f64,
        /// ‖p_d‖, m.
        radius: f64,
        /// Smallest allowed radius (|l1 − l2| + margin), m.
        r_min: f64,
        /// Largest allowed radius (l1 + l2 − margin), m.
        r_max: f64,
    },
    /// The trajectory is not finite at time `t`.
    #[error("trajectory at t = {} s: non-finite {what}", Num(*.t))]
    NonFiniteReference {
        /// Time, s.
        t: f64,
        /// Which quantity (position, velocity, acceleration).
        what: &'static str,
    },
    /// A waypoint file or list is malformed.
    #[error("waypoints{}: {message}", line.map(|l| format!(" line {l}")).unwrap_or_default())]
    Waypoints {
        /// 1-based line (record) number, when known.
        line: Option<u64>,
        /// What is wrong.
        message: String,
    },
    /// The plant state became NaN or infinite.
    #[error("non-finite plant state at t = {} s ({what})", Num(*.t))]
    NonFiniteState {
        /// Time, s.
        t: f64,
        /// Which quantity.
        what: &'static str,
    },
    /// The tracking error exceeded the bound: the run is considered diverged.
    #[error(
        "tracking error {} m at t = {} s exceeds the bound {} m",
        Num(*.error_m), Num(*.t), Num(*.bound_m)
    )]
    ErrorBound {
        /// Time, s.
        t: f64,
        /// e = ‖p_d − p‖, m.
        error_m: f64,
        /// The bound, m.
        bound_m: f64,
    },
    /// The controller failed at time `t`.
    #[error("controller failed at t = {} s: {source}", Num(*.t))]
    Control {
        /// Time, s.
        t: f64,
        /// The controller's error.
        #[source]
        source: ControlError,
    },
    /// The n-joint model failed at time `t` (forward dynamics, a singular task Jacobian).
    #[error("the arm model failed at t = {} s: {source}", Num(*.t))]
    Model {
        /// Time, s.
        t: f64,
        /// The model's error (boxed: a chain's errors are large).
        #[source]
        source: Box<fuzzymap_manipulator::ManipulatorError>,
    },
    /// The inverse kinematics of p_d(t) did not converge: out of reach or at a singularity.
    #[error(
        "inverse kinematics of p_d at t = {} s did not converge in {steps} Newton steps \
         (residual {} in task units): expected a reachable point away from singularities",
        Num(*.t), Num(*.residual)
    )]
    InverseKinematics {
        /// Time, s.
        t: f64,
        /// Largest remaining |p_d − k(q)|.
        residual: f64,
        /// Newton steps taken.
        steps: usize,
    },
    /// The task Jacobian is too ill-conditioned along the path.
    #[error(
        "task Jacobian at t = {} s has condition number {}: expected ≤ {} \
         (simulation.max_condition; move the path away from the singularity)",
        Num(*.t), Num(*.condition), Num(*.limit)
    )]
    Conditioning {
        /// Time, s.
        t: f64,
        /// σ_max / σ_min.
        condition: f64,
        /// The limit.
        limit: f64,
    },
    /// The arm model refused (bad parameters, unreachable start).
    #[error(transparent)]
    Arm(#[from] ArmError),
    /// Writing the log failed.
    #[error("writing the log: {source}")]
    Log {
        /// The CSV writer's error.
        #[from]
        source: csv::Error,
    },
    /// An observer asked to stop the run at time `t`.
    #[error("stopped by the observer at t = {} s: {message}", Num(*.t))]
    Stopped {
        /// Time, s.
        t: f64,
        /// Why.
        message: String,
    },
}

/// Result alias of the simulator.
pub type Result<T> = core::result::Result<T, SimError>;
