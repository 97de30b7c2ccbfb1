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

/// Refuses, before any work, outputs that would destroy what the run reads or cannot be files:
/// an output that is one of `inputs` (the same file by device and inode, whatever the path or
/// link that names it), an existing output that is not a regular file (a device, a directory,
/// a FIFO: it would be replaced by one), and two outputs of one name.
///
/// ```
/// let dir = std::env::temp_dir().join(format!("lidarfuse-doc-check-{}", std::process::id()));
/// std::fs::create_dir_all(&dir).unwrap();
/// let log = dir.join("log.csv");
/// std::fs::write(&log, "t,lat,lon\n").unwrap();
/// let (out, linked) = (dir.join("out.csv"), dir.join("./log.csv"));
/// assert!(lidarfuse::output::check_outputs(&[&out], &[&log]).is_ok());
/// let e = lidarfuse::output::check_outputs(&[&linked], &[&log]).unwrap_err();
/// assert!(e.to_string().contains("is also an input"));
/// assert!(lidarfuse::output::check_outputs(&[&dir], &[]).is_err(), "a directory");
/// assert!(lidarfuse::output::check_outputs(&[&out, &out], &[]).is_err(), "twice");
/// # std::fs::remove_dir_all(&dir).unwrap();
/// ```
pub fn check_outputs(outputs: &[&Path], inputs: &[&Path]) -> anyhow::Result<()> {
    for (i, out) in outputs.iter().enumerate() {
        if let Ok(meta) = std::fs::metadata(out) {
            if !meta.is_file() {
                anyhow::bail!(
                    "{}: exists and is not a regular file; give another output",
                    out.display()
                );
            }
            if let Some(input) = inputs.iter().find(|input| same_meta(&meta, input)) {
                anyhow::bail!(
                    "{}: is also an input ({}); writing it would destroy it",
                    out.display(),
                    input.display()
                );
            }
        }
        let name = identity(out);
        if outputs[..i].iter().any(|o| identity(o) == name) {
            anyhow::bail!("{}: would be written twice by this run", out.display());
        }
    }
    Ok(())
}

/// Whether `a` and `b` name one existing file (by device and inode: a hard link or another
/// spelling of the path is the same file).
pub fn same_file(a: &Path, b: &Path) -> bool {
    std::fs::metadata(a).is_ok_and(|meta| same_meta(&meta, b))
}

/// Whether `path` names the file `meta` describes.
fn same_meta(meta: &std::fs::Metadata, path: &Path) -> bool {
    let Ok(other) = std::fs::metadata(path) else {
        return false;
    };
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        meta.dev() == other.dev() && meta.ino() == other.ino()
    }
    #[cfg(not(unix))]
    {
        let _ = (meta, other);
        false
    }
}

/// A path with its directory resolved (links, `.` and `..`), for comparing names of files
/// that may not exist yet.
fn identity(path: &Path) -> PathBuf {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    match (std::fs::canonicalize(dir), path.file_name()) {
        (Ok(d), Some(n)) => d.join(n),
        _ => path.to_path_buf(),
    }
}
