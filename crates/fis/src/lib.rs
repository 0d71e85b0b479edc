#![doc = include_str!("../README.md")]
#![no_std]

extern crate alloc;
#[cfg(feature = "std")]
extern crate std;

mod model;

pub use model::{
    AndMethod, Connection, Consequent, Defuzz, Fis, InputVariable, MembershipFn, OrMethod,
    OutputTerm, OutputVariable, Rule, Term,
};
