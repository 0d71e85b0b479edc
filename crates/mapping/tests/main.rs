//! Integration tests of fuzzymap-mapping (one binary, STYLE.md convention 10).

mod common;
mod config;
mod margins;
mod roundtrip;
mod training;
