//! Outputs that must be refused before any work: one that is an input, one that exists and is
//! not a regular file, two of one name.

use std::fs::Metadata;
use std::path::{Path, PathBuf};

use crate::{Error, Result};

/// Refuses, before any work, outputs that would destroy what the run reads or cannot be files:
/// an output that is one of `inputs` (the same file by device and inode, whatever the path or
/// link that names it), an existing output that is not a regular file (a device, a directory,
/// a FIFO: it would be replaced by one), and two outputs of one name.
///
/// ```
/// let dir = tempfile::tempdir().unwrap();
/// let log = dir.path().join("log.csv");
/// std::fs::write(&log, "t,lat,lon\n").unwrap();
/// let (out, linked) = (dir.path().join("out.csv"), dir.path().join("./log.csv"));
/// assert!(lidarfuse_outputs::check_outputs(&[&out], &[&log]).is_ok());
/// let e = lidarfuse_outputs::check_outputs(&[&linked], &[&log]).unwrap_err();
/// assert!(e.to_string().contains("is also an input"));
/// assert!(lidarfuse_outputs::check_outputs(&[dir.path()], &[]).is_err(), "a directory");
/// assert!(lidarfuse_outputs::check_outputs(&[&out, &out], &[]).is_err(), "twice");
/// ```
pub fn check_outputs(outputs: &[&Path], inputs: &[&Path]) -> Result<()> {
    for (i, out) in outputs.iter().enumerate() {
        if let Ok(meta) = std::fs::metadata(out) {
            if !meta.is_file() {
                return Err(Error::NotRegular(out.to_path_buf()));
            }
            if let Some(input) = inputs.iter().find(|input| same_meta(&meta, input)) {
                return Err(Error::IsInput {
                    output: out.to_path_buf(),
                    input: input.to_path_buf(),
                });
            }
        }
        let name = identity(out);
        if outputs[..i].iter().any(|o| identity(o) == name) {
            return Err(Error::Twice(out.to_path_buf()));
        }
    }
    Ok(())
}

/// Whether `a` and `b` name one existing file (by device and inode: a hard link or another
/// spelling of the path is the same file).
///
/// ```
/// let dir = tempfile::tempdir().unwrap();
/// let a = dir.path().join("a");
/// std::fs::write(&a, "x").unwrap();
/// assert!(lidarfuse_outputs::same_file(&a, &dir.path().join(".").join("a")));
/// assert!(!lidarfuse_outputs::same_file(&a, &dir.path().join("b")));
/// ```
pub fn same_file(a: &Path, b: &Path) -> bool {
    std::fs::metadata(a).is_ok_and(|meta| same_meta(&meta, b))
}

/// Whether `path` names the file `meta` describes.
fn same_meta(meta: &Metadata, path: &Path) -> bool {
    std::fs::metadata(path).is_ok_and(|other| same_inode(meta, &other))
}

/// Whether two metadata describe one file.
pub(crate) fn same_inode(a: &Metadata, b: &Metadata) -> bool {
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        a.dev() == b.dev() && a.ino() == b.ino()
    }
    #[cfg(not(unix))]
    {
        let _ = (a, b);
        false
    }
}

/// A path with its directory resolved (links, `.` and `..`), for comparing names of files
/// that may not exist yet.
fn identity(path: &Path) -> PathBuf {
    match (
        std::fs::canonicalize(crate::names::dir_of(path)),
        path.file_name(),
    ) {
        (Ok(d), Some(n)) => d.join(n),
        _ => path.to_path_buf(),
    }
}
