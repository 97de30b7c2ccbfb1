//! Writing output files safely: to a temporary name beside the target, renamed on success.

use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};

/// A file being written; it appears under its final name only after [`AtomicFile::commit`].
/// Dropped without commit, the temporary file is removed.
pub struct AtomicFile {
    target: PathBuf,
    temp: PathBuf,
    writer: Option<BufWriter<File>>,
}

impl AtomicFile {
    /// Creates `<target>.<pid>.tmp` for writing.
    ///
    /// ```
    /// use std::io::Write;
    /// let dir = std::env::temp_dir().join(format!("lidarfuse-doc-{}", std::process::id()));
    /// std::fs::create_dir_all(&dir).unwrap();
    /// let target = dir.join("out.txt");
    /// let mut f = lidarfuse::output::AtomicFile::create(&target).unwrap();
    /// f.writer().write_all(b"hello").unwrap();
    /// assert!(!target.exists());
    /// f.commit().unwrap();
    /// assert_eq!(std::fs::read(&target).unwrap(), b"hello");
    /// # std::fs::remove_dir_all(&dir).unwrap();
    /// ```
    pub fn create(target: &Path) -> std::io::Result<Self> {
        let name = target
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let temp = target.with_file_name(format!(".{name}.{}.tmp", std::process::id()));
        let file = File::create(&temp)?;
        Ok(AtomicFile {
            target: target.to_path_buf(),
            temp,
            writer: Some(BufWriter::with_capacity(1 << 20, file)),
        })
    }

    /// The buffered writer.
    pub fn writer(&mut self) -> &mut BufWriter<File> {
        self.writer.as_mut().expect("writer present until commit")
    }

    /// Flushes, syncs and renames the file to its target name.
    pub fn commit(mut self) -> std::io::Result<()> {
        let w = self.writer.take().expect("writer present until commit");
        let file = w.into_inner().map_err(|e| e.into_error())?;
        file.sync_all()?;
        drop(file);
        std::fs::rename(&self.temp, &self.target)
    }
}

impl Drop for AtomicFile {
    fn drop(&mut self) {
        if self.writer.take().is_some() {
            let _ = std::fs::remove_file(&self.temp);
        }
    }
}
