//! Integration tests of fuzzymap-report (one binary).

mod report;
mod synthetic;
