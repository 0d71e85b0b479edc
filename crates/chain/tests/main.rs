//! Integration tests of fuzzymap-chain (one binary, one module per topic).

mod common;
mod conformance;
mod posture;
mod properties;
mod urdf_errors;
