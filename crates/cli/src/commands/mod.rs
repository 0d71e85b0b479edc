//! One module per subcommand; each has `Args` (clap) and `run`.

pub(crate) mod anfis;
pub(crate) mod bench;
pub(crate) mod calibrate;
pub(crate) mod eval;
pub(crate) mod export;
pub(crate) mod reproduce;
pub(crate) mod simulate;
pub(crate) mod stability;
pub(crate) mod sweep;
pub(crate) mod train;
