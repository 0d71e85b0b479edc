#![doc = include_str!("../README.md")]
#![forbid(unsafe_code)]

mod error;
mod friction;
mod metrics;
mod observer;
mod plant;
mod rng;
mod sensor;
mod sim;
mod stage;
mod trajectory;
mod waypoints;

pub use error::{Result, SimError};
pub use friction::{ActuatorLag, CoulombModel, Friction};
pub use metrics::{Metrics, MetricsCollector, WindowMetrics};
pub use observer::{CsvLog, Observer, Recording, Sample, LOG_COLUMNS};
pub use plant::{Plant, PlantScales};
pub use rng::NormalRng;
pub use sensor::{Noise, SensorConfig, VelocitySource};
pub use sim::{InitialState, RunOutput, SimConfig, Simulator};
pub use trajectory::{check_trajectory, Circle, Eq19, Line, Trajectory, TrajectoryKind};
pub use waypoints::Waypoints;
