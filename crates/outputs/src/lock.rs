//! One writer per target: a lock file `.<name>.lock` beside the target, held with `flock` for
//! the whole run and removed when the run ends; it holds its writer ([`crate::owner::Owner`]).
//! The lock is the kernel's, so a run killed by SIGKILL leaves at most a stale file that the
//! next run on that target takes over, or any later run in that directory removes
//! ([`crate::sweep`]).

use std::fs::{File, OpenOptions};
use std::io::{Read, Write};
use std::path::{Path, PathBuf};

use crate::{signals, Error, Result};

/// A held lock on one target.
#[derive(Debug)]
pub struct Lock {
    path: PathBuf,
    _file: File,
}

/// Tries this often when the lock file is replaced between opening and locking it.
const ATTEMPTS: usize = 8;

impl Lock {
    /// Takes the lock of `target`, or fails at once with [`Error::Locked`] naming the holder's
    /// process id when another run holds it.
    ///
    /// ```
    /// let dir = tempfile::tempdir().unwrap();
    /// let target = dir.path().join("cloud.las");
    /// let held = lidarfuse_outputs::lock::Lock::acquire(&target).unwrap();
    /// let e = lidarfuse_outputs::lock::Lock::acquire(&target).unwrap_err();
    /// assert!(e.to_string().contains("another run is writing it"), "{e}");
    /// drop(held);
    /// assert!(lidarfuse_outputs::lock::Lock::acquire(&target).is_ok());
    /// ```
    pub fn acquire(target: &Path) -> Result<Lock> {
        let path = crate::names::dir_of(target).join(crate::names::lock_name(target));
        let io = |source| Error::Io {
            path: target.to_path_buf(),
            source,
        };
        for _ in 0..ATTEMPTS {
            let mut list = signals::live();
            let mut file = open(&path, true).map_err(io)?;
            match file.try_lock() {
                Ok(()) => {}
                Err(std::fs::TryLockError::WouldBlock) => {
                    let holder = match holder_pid(&mut file) {
                        Some(pid) => format!(" (pid {pid})"),
                        None => String::new(),
                    };
                    return Err(Error::Locked {
                        path: target.to_path_buf(),
                        holder,
                    });
                }
                Err(std::fs::TryLockError::Error(e)) => return Err(io(e)),
            }
            // The holder before us removes the file as it lets go; a file locked after that
            // is no longer the one under the name.
            if !still_named(&path, &file).map_err(io)? {
                continue;
            }
            file.set_len(0).map_err(io)?;
            writeln!(file, "{}", crate::owner::Owner::this()).map_err(io)?;
            signals::register(&mut list, &path);
            return Ok(Lock { path, _file: file });
        }
        Err(io(std::io::Error::other(
            "its lock file keeps being replaced by other runs",
        )))
    }
}

/// The process id the holder of the lock wrote into `file`: it writes it right after taking
/// the lock, so a file still empty is read again for up to [`PID_WAIT_MS`].
fn holder_pid(file: &mut File) -> Option<u32> {
    use std::io::Seek;
    for _ in 0..PID_WAIT_MS {
        let mut text = String::new();
        let _ = file.rewind();
        let _ = (&mut *file).take(32).read_to_string(&mut text);
        // `PID-START-HOST` ([`crate::owner::Owner`]), or a bare id as earlier versions wrote.
        if let Some(Ok(pid)) = text.trim().split('-').next().map(str::parse::<u32>) {
            return Some(pid);
        }
        std::thread::sleep(std::time::Duration::from_millis(1));
    }
    None
}

/// How long a refused run waits for the holder's process id, milliseconds.
const PID_WAIT_MS: u32 = 50;

/// Whether `file` is still the one under `path` (a holder before removed it as it let go,
/// and another may have made a new one since).
pub(crate) fn still_named(path: &Path, file: &File) -> std::io::Result<bool> {
    let held = file.metadata()?;
    Ok(std::fs::symlink_metadata(path).is_ok_and(|named| crate::check::same_inode(&named, &held)))
}

/// Opens the lock file (creating it with `create`), never through a link planted at its name.
pub(crate) fn open(path: &Path, create: bool) -> std::io::Result<File> {
    let mut options = OpenOptions::new();
    options
        .read(true)
        .write(true)
        .create(create)
        .truncate(false);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        options.custom_flags(libc::O_NOFOLLOW);
    }
    options.open(path)
}

impl Drop for Lock {
    /// Removes the lock file while still holding it, then lets go.
    fn drop(&mut self) {
        let mut list = signals::live();
        let _ = std::fs::remove_file(&self.path);
        signals::forget(&mut list, &self.path);
    }
}
