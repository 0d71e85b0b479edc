//! Integration tests of fuzzymap-report (one binary).

mod report;
mod side_by_side;
mod synthetic;
