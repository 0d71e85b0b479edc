//! Fuzzy maps of n inputs for serial arms read from URDF (issue 14 item 4): any subset of
//! joint angles, sums of consecutive joints, task or cylindrical coordinates as inputs; grid
//! partitions checked against a budget; every element costed (rules, parameters, counted
//! operations) beside its error, and against the same set without the dependence analysis;
//! structured maps that factor out the first joint's rotation (their inputs must not turn with
//! joint 1: [`check_structured_inputs`]); per element, the inputs it does not vary with dropped,
//! constants unmapped and, with `joint_sums`, joints it sees only through their sum merged into
//! one input (`dependence`); §4's margins over the n-joint domain and along a trajectory.
//!
//! The entry point:
//!
//! ```text
//! train_nd_maps(model: &dyn NdModel, config: &NdMapConfig, trajectory: &[Vec<f64>],
//!               progress: &dyn NdProgress) -> Result<NdTrainedMaps>
//! ```
//!
//! `model` is a `fuzzymap_manipulator::TaskChain<f64, N, M>` with a square task (position or
//! planar, N = M = 3; pose, N = M = 6) or a [`ChainModel`]; `config` an [`NdMapConfig`]
//! (inputs from [`parse_input`], MF counts, domain [`JointBox`] — e.g. [`JointBox::covering`]
//! the trajectory — and [`NdBudget`]); `trajectory` the joint states (rad) for the margins.
//! The result's `maps.to_fmt_maps::<R, N>()` and `maps.to_gravity_map::<R, N>()` feed
//! `fuzzymap_control::nd::PdFmt` and any n-joint law's `MappedGravity`; `table()` and
//! `to_json()` give the error, cost and margin tables.

mod config;
mod dependence;
mod domain;
mod element;
mod inputs;
mod json;
mod mapset;
mod model;
mod report;
mod run;
mod saving;
mod structure;
mod train;

pub use config::NdMapConfig;
pub use dependence::SAMPLES as SUM_TEST_SAMPLES;
pub use domain::{JointBox, NdBudget};
pub use element::{NdElement, NdMatrix};
pub use inputs::{input_name, parse_input, sees_first_joint, MapInput};
pub use mapset::{NdElementMap, NdElementValue, NdMapSet, NdMapped};
pub use model::{BaseAxis, ChainModel, NdExact, NdModel, NdTask};
pub use report::{nd_costs, nd_margins, nd_matrix_errors, NdElementReport, NdErrorStats, NdMargin};
pub use run::{train_nd_maps, NdTrainedMaps};
pub use structure::{
    base_rotation, check_structured_inputs, factorisation_residual, gravity_q1_residual,
    BaseRotation,
};
pub use train::{train_nd_set, NdProgress, NdTrainingSummary, DEPENDENCE_TOLERANCE};
