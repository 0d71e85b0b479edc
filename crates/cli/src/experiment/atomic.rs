//! Atomic outputs: write a temporary file in the target's directory, then rename it over the
//! target, so a failed run never leaves a half-written file.

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

use anyhow::{Context, Result};

/// A file being written at a temporary path beside its target; [`AtomicFile::commit`] renames
/// it into place, dropping it without commit removes it.
#[derive(Debug)]
pub(crate) struct AtomicFile {
    target: PathBuf,
    tmp: PathBuf,
    writer: BufWriter<File>,
    committed: bool,
}

impl AtomicFile {
    /// Starts writing `target` (its directory must exist).
    ///
    /// # Errors
    /// When the temporary file cannot be created.
    pub(crate) fn create(target: &Path) -> Result<Self> {
        let name = target
            .file_name()
            .map_or_else(|| "out".into(), |n| n.to_string_lossy().into_owned());
        let tmp = target.with_file_name(format!(".{name}.tmp{}", std::process::id()));
        let f = File::create(&tmp).with_context(|| format!("creating {}", tmp.display()))?;
        Ok(AtomicFile {
            target: target.to_path_buf(),
            tmp,
            writer: BufWriter::new(f),
            committed: false,
        })
    }

    /// The writer.
    pub(crate) fn writer(&mut self) -> &mut BufWriter<File> {
        &mut self.writer
    }

    /// Flushes, syncs and renames the file into place.
    ///
    /// # Errors
    /// Any I/O error (the temporary file is then removed when `self` drops).
    pub(crate) fn commit(mut self) -> Result<()> {
        let tmp = self.tmp.clone();
        let ctx = || format!("writing {}", tmp.display());
        self.writer.flush().with_context(ctx)?;
        self.writer.get_ref().sync_all().with_context(ctx)?;
        std::fs::rename(&self.tmp, &self.target).with_context(|| {
            format!(
                "renaming {} to {}",
                self.tmp.display(),
                self.target.display()
            )
        })?;
        self.committed = true;
        Ok(())
    }
}

impl Drop for AtomicFile {
    fn drop(&mut self) {
        if !self.committed {
            let _ = std::fs::remove_file(&self.tmp);
        }
    }
}

/// Writes `contents` to `target` atomically (temporary file in the same directory + rename).
///
/// # Errors
/// Any I/O error; `target` is then untouched.
pub(crate) fn write_atomic(target: &Path, contents: &[u8]) -> Result<()> {
    let mut f = AtomicFile::create(target)?;
    f.writer()
        .write_all(contents)
        .with_context(|| format!("writing {}", target.display()))?;
    f.commit()
}
