//! Integration tests of fuzzymap-arm (one binary, one module per topic).

mod conformance;
mod energy;
mod errors;
mod properties;
mod rotor;
