//! Integration tests of fuzzymap-fis (one binary).

mod conformance;
mod properties;
mod reader;
