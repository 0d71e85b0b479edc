//! Integration tests of fuzzymap-chain (one binary, one module per topic).

mod common;
mod conformance;
mod coriolis_matrix;
mod posture;
mod properties;
mod urdf_errors;
