//! Integration tests of fuzzymap-real, one binary.

mod common;
mod sin_cos;
mod special;
mod ulp;
