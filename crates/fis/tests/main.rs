//! Integration tests of fuzzymap-fis (one binary).

mod baked;
mod baked_alloc;
mod baked_fixtures;
mod batch;
mod conformance;
mod export_c;
mod properties;
mod reader;
