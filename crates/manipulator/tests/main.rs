//! Integration tests of fuzzymap-manipulator (one binary, one module per topic).

mod arm;
mod common;
mod task_chain;
