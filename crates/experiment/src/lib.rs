#![doc = include_str!("../README.md")]
#![forbid(unsafe_code)]

pub mod bench;
pub mod budget;
pub mod chain;
mod dist;
mod error;
mod ideal;
mod ids;
mod load;
mod maps;
mod overrides;
mod paper;
mod raw;
mod raw_mapping;
mod robustness;
mod settings;
mod summary;
mod tomlerr;

pub use dist::{
    sample_text, sweep_overrides, unit, Distribution, Follower, Vary, DISTRIBUTION_FORMS,
};
pub use error::{ErrorLocation, ExperimentError, Result};
/// The typed matrix elements and structured factors are the mapping crate's.
pub use fuzzymap_mapping::{Element, ElementId, Factor};
pub use ids::{ControllerId, ControllerInfo, SetupId, SetupInfo, CONTROLLERS, SETUPS};
pub use load::{load, parse, ControllerGains, Experiment, PAPER_SOURCE, PAPER_TOML};
pub use maps::{controller, maps_for};
pub use overrides::{
    apply_overrides, known_keys, parse_varied, parse_with_overrides, trajectory_unvaried, Override,
    OverrideValue,
};
pub use paper::{
    map_reference, paper_map_error, PaperMapErrors, PaperTracking, PAPER_MAP_ERRORS, PAPER_TRACKING,
};
pub use robustness::{Robustness, MAX_RUNS};
pub use summary::run_summary;
