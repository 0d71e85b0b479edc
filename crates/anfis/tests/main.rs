//! Integration tests of fuzzymap-anfis (one binary; one module per topic).

mod common;
mod degenerate;
mod editor;
mod genfis;
mod gradients;
mod jang_example2;
mod mackey_glass;
mod ridge;
mod sinc;
