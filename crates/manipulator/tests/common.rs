//! Shared test helpers: fuzzymap-chain's reference arms and CSV reader (its
//! `tests/common.rs`, included so both crates read `crates/chain/tests/data`, Pinocchio 4.1
//! vectors, provenance in its README.md, one way), and the error measure of these tests.

#[allow(dead_code)] // the chain tests use more of it than these do
#[path = "../../chain/tests/common.rs"]
mod chain_common;

pub(crate) use chain_common::{vector, Case, PANDA, PLANAR3, SO100, SO100_ARM3, UR5, UR5_ARM3};

/// Largest |ours − reference| / max(1, ‖reference‖∞).
pub(crate) fn rel_error(ours: &[f64], reference: &[f64]) -> f64 {
    let scale = reference.iter().fold(1.0_f64, |m, v| m.max(v.abs()));
    ours.iter()
        .zip(reference)
        .fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()))
        / scale
}
