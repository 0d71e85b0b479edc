#![doc = include_str!("../README.md")]
#![forbid(unsafe_code)]
#![no_std]

extern crate alloc;
#[cfg(feature = "std")]
extern crate std;

mod baked;
mod batch;
mod compiled;
mod error;
mod eval;
mod evaluator;
#[cfg(feature = "std")]
pub mod export;
#[cfg(feature = "std")]
mod fisfile;
mod kernel;
mod map;
mod mf;
mod model;
mod validate;

pub use baked::{
    BakedConsequent, BakedData, BakedDenseMf, BakedFis, BakedGrid, BakedMap, FastPath, GridInput,
    GridPiece, KernelLine, OneKernel, PieceEdge, StaticMap, TwoKernel,
};
pub use batch::{BatchEvaluator, BATCH_ROWS};
pub use compiled::{CompiledGrid, MAX_ACTIVE, MAX_GRID_INPUTS};
pub use error::{FisError, Result, Var};
pub use eval::{Firing, NoFirePolicy};
pub use evaluator::{EvalPath, Evaluator};
#[cfg(feature = "std")]
pub use fisfile::{read_fis, read_fis_file, write_fis, Warning};
pub use map::SugenoMap;
pub use model::{
    AndMethod, Connection, Consequent, Defuzz, Fis, InputVariable, MembershipFn, OrMethod,
    OutputTerm, OutputVariable, Rule, Term,
};

/// Errors of the `.fis` reader (the crate's single error type, [`FisError`]).
#[cfg(feature = "std")]
pub type ParseError = FisError;
