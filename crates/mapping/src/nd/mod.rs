//! Fuzzy maps of n inputs for serial arms read from URDF (issue 14 item 4): any subset of
//! joint angles, task or cylindrical coordinates as inputs; grid partitions checked against a
//! budget; every element costed (rules, parameters, counted operations) beside its error;
//! structured maps that factor out the first joint's rotation; §4's margins over the n-joint
//! domain and along a trajectory.
//!
//! The entry point is [`train_nd_maps`]`(model, config, trajectory, progress) ->
//! Result<NdTrainedMaps>`: `model` is a [`ChainModel`] (a `fuzzymap_chain::Chain<f64, N>` with
//! its [`NdTask`]), `config` an [`NdMapConfig`] (inputs, MF counts, domain, budget).

mod config;
mod domain;
mod element;
mod inputs;
mod json;
mod mapset;
mod model;
mod report;
mod run;
mod structure;
mod train;

pub use config::NdMapConfig;
pub use domain::{JointBox, NdBudget};
pub use element::{NdElement, NdMatrix};
pub use inputs::{input_name, parse_input, MapInput};
pub use mapset::{NdElementMap, NdElementValue, NdMapSet, NdMapped};
pub use model::{BaseAxis, ChainModel, NdExact, NdModel, NdTask};
pub use report::{nd_costs, nd_margins, nd_matrix_errors, NdElementReport, NdErrorStats, NdMargin};
pub use run::{train_nd_maps, NdTrainedMaps};
pub use structure::{base_rotation, factorisation_residual, gravity_q1_residual, BaseRotation};
pub use train::{train_nd_set, NdProgress, NdTrainingSummary};
