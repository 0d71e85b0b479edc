#![doc = include_str!("../README.md")]
#![forbid(unsafe_code)]
#![no_std]

#[cfg(feature = "std")]
extern crate std;

mod error;
mod fmt;
mod full;
mod inputs;
mod mbt;
pub mod nd;
mod pd;
mod posture;
mod structured;
mod types;

pub use error::{ControlError, Result};
pub use fmt::{FmtMapSet, FmtMaps, PdFmt};
pub use full::FullModel;
pub use fuzzymap_arm::{Mat2, Vec2};
pub use fuzzymap_fis::{Evaluator, NoFirePolicy, SugenoMap};
pub use fuzzymap_manipulator::{Manipulator, ManipulatorError};
pub use inputs::MapInputs;
pub use mbt::{PdMbt, PdMbtPaper};
pub use pd::Pd;
pub use structured::{PdFmtStructured, StructuredMapSet, StructuredMaps};
pub use types::{Controller, Gains, JointState, TaskReference};
