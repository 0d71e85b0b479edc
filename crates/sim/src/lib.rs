#![doc = include_str!("../README.md")]
#![forbid(unsafe_code)]

mod error;
mod friction;
mod metrics;
mod nd;
mod observer;
mod plant;
mod references;
mod rng;
mod sensor;
mod sim;
mod stage;
mod task;
mod trajectory;
mod waypoints;

pub use error::{Result, SimError};
pub use friction::{ActuatorLag, CoulombModel, Friction};
pub use metrics::{Metrics, MetricsCollector, WindowMetrics};
pub use nd::{
    condition_along, inverse_kinematics, nd_log_columns, start_on, task_velocity, NdConfig,
    NdCsvLog, NdMetrics, NdObserver, NdRecording, NdRunOutput, NdSample, NdSimulator, NdWindow,
    PathConditioning,
};
pub use observer::{CsvLog, Observer, Recording, Sample, LOG_COLUMNS};
pub use plant::{Plant, PlantScales};
pub use references::References;
pub use rng::NormalRng;
pub use sensor::{Noise, SensorConfig, VelocitySource};
pub use sim::{InitialState, RunOutput, SimConfig, Simulator};
pub use task::{PlanarTask, TaskCircle, TaskLine, TaskPoint, TaskTrajectory, TaskWaypoints};
pub use trajectory::{check_trajectory, Circle, Eq19, Line, Trajectory, TrajectoryKind};
pub use waypoints::Waypoints;
