//! Integration tests of fuzzymap-control (one binary, one module per topic).

mod alloc_free;
mod baked;
mod common;
mod errors;
mod fmt_maps;
mod laws;
mod nd_bits;
mod nd_chain;
mod nd_fmt;
mod tracking;
