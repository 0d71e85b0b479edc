//! Helpers shared by the test modules of the `fuzzymap` binary.

use std::path::PathBuf;

/// An empty scratch directory `CARGO_TARGET_TMPDIR/<name>` (removed and created afresh).
pub(crate) fn scratch(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}
