//! Integration tests of fuzzymap-mapping (one binary, STYLE.md convention 10).

mod common;
mod margins;
mod nd;
mod roundtrip;
mod training;
