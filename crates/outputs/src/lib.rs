//! A run's output files as one transaction.
//!
//! A run that writes a cloud and its sidecars must leave either all of them from this run or
//! none: never a partial file under a final name, never a leftover temporary, never the files
//! of two runs mixed. [`Transaction`] gives that on one file system:
//!
//! * [`Transaction::begin`] refuses targets that are inputs, not regular files, or named twice
//!   ([`check`]), locks every target against a second run ([`lock`]), and creates each one's
//!   temporary file at once, exclusively and under an unpredictable name in the target's own
//!   directory (so a name the file system will not take fails before any work): the
//!   `tempfile` crate's `Builder` makes and names them, this crate adds the locks, the checks
//!   and the all-or-nothing rename;
//! * [`Transaction::commit`] syncs every file, renames them all to their names and syncs the
//!   directories;
//! * dropped uncommitted (an error anywhere), or on SIGINT, SIGTERM or SIGHUP once
//!   [`remove_temporaries_on_signals`] is installed, every temporary and lock file is removed
//!   and the existing outputs are untouched;
//! * killed by SIGKILL, a run leaves its temporaries and lock files; each names its writer
//!   ([`Owner`]: process id, start time, host), and the next transaction in that directory
//!   removes those whose writer has ended ([`sweep`], told through [`on_swept`]).
//!
//! ```
//! use std::io::Write;
//! let dir = tempfile::tempdir().unwrap();
//! let (cloud, report) = (dir.path().join("run.txt"), dir.path().join("run.json"));
//! let mut tx = lidarfuse_outputs::Transaction::begin(&[&cloud, &report], &[]).unwrap();
//! tx.file(&cloud).unwrap().write_all(b"points").unwrap();
//! tx.file(&report).unwrap().write_all(b"{}").unwrap();
//! assert!(!cloud.exists(), "nothing under a final name before the commit");
//! tx.commit().unwrap();
//! assert_eq!(std::fs::read(&cloud).unwrap(), b"points");
//! assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 2, "no temporary, no lock left");
//! ```

pub mod check;
pub mod lock;
mod names;
pub mod owner;
mod signals;
pub mod sweep;
mod transaction;

pub use check::{check_outputs, same_file};
pub use owner::Owner;
pub use signals::remove_temporaries_on_signals;
pub use sweep::{on_swept, Swept};
pub use transaction::{Staged, Transaction};

use std::path::PathBuf;

/// Why outputs could not be written.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// An output is one of the run's inputs.
    #[error("{output}: is also an input ({input}); writing it would destroy it")]
    IsInput {
        /// The output as given.
        output: PathBuf,
        /// The input it names.
        input: PathBuf,
    },
    /// An existing output is a directory, a device, a FIFO or a socket.
    #[error("{0}: exists and is not a regular file; give another output")]
    NotRegular(PathBuf),
    /// Two outputs of one run name one file.
    #[error("{0}: would be written twice by this run")]
    Twice(PathBuf),
    /// Another run holds the target's lock.
    #[error(
        "{path}: another run is writing it{holder}; wait for it to end or give another output"
    )]
    Locked {
        /// The target.
        path: PathBuf,
        /// ` (pid N)` where the lock file says, else empty.
        holder: String,
    },
    /// A target that was not declared to [`Transaction::begin`].
    #[error("{0}: not an output of this transaction")]
    Undeclared(PathBuf),
    /// The file system refused an operation on a target, its temporary or its lock.
    #[error("{path}: {source}")]
    Io {
        /// The target concerned.
        path: PathBuf,
        /// What the file system said.
        source: std::io::Error,
    },
}

/// Result of this crate.
pub type Result<T> = std::result::Result<T, Error>;
