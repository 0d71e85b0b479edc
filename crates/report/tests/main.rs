//! Integration tests of fuzzymap-report (one binary).

mod nd_report;
mod report;
mod robustness;
mod side_by_side;
mod synthetic;
