//! Integration tests of fuzzymap-anfis (one binary; one module per topic).

mod allocation;
mod common;
mod degenerate;
mod editor;
mod genfis;
mod gradients;
mod jang_example2;
mod mackey_glass;
mod methods;
mod ridge;
mod sinc;
