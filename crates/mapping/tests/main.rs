//! Integration tests of fuzzymap-mapping (one binary, STYLE.md convention 10).

mod common;
mod margins;
mod nd;
mod nd_dependence;
mod roundtrip;
mod training;
