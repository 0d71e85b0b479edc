#![doc = include_str!("../README.md")]
#![forbid(unsafe_code)]
#![no_std]

#[cfg(feature = "std")]
extern crate std;

mod arm;
mod error;
mod linalg;
mod lu;
mod manipulator;
mod rotation;
mod task_chain;

pub use arm::ArmPosture;
pub use error::{ManipulatorError, Result};
pub use linalg::{add, mat_t_vec, mat_vec, scale, sub};
pub use lu::TaskLu;
pub use manipulator::{Manipulator, JOINT_LABELS};
pub use task_chain::{TaskChain, TaskKind, PIVOT_TOLERANCE};
