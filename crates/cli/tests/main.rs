//! Integration tests of the `fuzzymap` binary (one test binary, one module per subcommand).

mod anfis;
mod bench;
mod common;
mod eval;
mod export;
mod hostile;
mod ideal_plant;
mod issue_12_robustness;
mod issue_14_any_arm;
mod issue_14_ur5_pose_fmt;
mod messages;
mod outputs;
mod report_text;
mod reproduce;
mod simulate;
mod stability;
mod stdout;
mod sweep;
mod train;
