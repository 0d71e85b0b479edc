#![doc = include_str!("../README.md")]
#![forbid(unsafe_code)]

mod config;
mod cost;
mod domain;
mod element;
mod error;
mod ids;
mod mapset;
mod metrics;
mod report;
mod stability;
mod train;

pub mod nd;

pub use config::{
    Algorithm, DomainConfig, ElbowChoice, ElementOverride, ElementSettings, InputVar,
    MappingConfig, MfType, OutputType, SetupConfig,
};
pub use cost::MapCost;
pub use domain::{Domain, Polar};
pub use element::{ExactPoint, Matrix, SetupKind};
pub use error::{MappingError, Result};
pub use ids::{Element, ElementId, Factor};
pub use mapset::{ElementMap, MapLayout, MapSet, MapValue, TrainedSetup};
pub use metrics::{element_errors, ErrorStats, ExactGrid};
pub use report::{MappingReport, ReferenceErrors, SetupReport};
pub use stability::{i_plus_psi, margin_along, setup_margins, Margin};
pub use train::{train_all, train_element, train_setups, Progress, TrainedMaps, TrainingSummary};
