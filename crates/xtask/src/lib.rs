//! fuzzymap's developer tasks. `embedded` (issue 9) builds the Cortex-M firmware in
//! `embedded/`, runs every controller in QEMU, measures its cost per step and compares its
//! torques with the host's bit for bit; [`schema::EmbeddedReport`] reads what it writes.

pub mod cycles;
pub mod elf;
pub mod embedded;
pub mod law;
pub mod lockfile;
pub mod maps;
pub mod markdown;
pub mod markdown_nd;
mod measure;
pub mod nd;
pub mod run;
pub mod schema;
pub mod states;
pub mod target;
pub mod trace;
