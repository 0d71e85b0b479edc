#![doc = include_str!("../README.md")]
#![forbid(unsafe_code)]
#![no_std]

#[cfg(feature = "std")]
extern crate std;

mod dynamics;
mod error;
mod inertia;
mod kinematics;
mod model;
mod posture;
mod spatial;
#[cfg(feature = "std")]
mod urdf;

pub use dynamics::{cholesky, cholesky_solve};
pub use error::{ChainError, Result};
pub use inertia::SpatialInertia;
pub use model::{Chain, JointDrive, JointKind, JointLimits, Link};
pub use posture::ChainPosture;
pub use spatial::{Mat3, Placement, Vec3};
#[cfg(feature = "std")]
pub use urdf::{ChainSpec, UrdfChain};
