//! The crate's error type.

use std::path::PathBuf;

/// Everything that can stop a simulation.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A scene that cannot be built.
    #[error("scene: {0}")]
    Scene(String),
    /// A drive that cannot be driven.
    #[error("path: {0}")]
    Path(String),
    /// An output could not be staged or committed.
    #[error(transparent)]
    Outputs(#[from] outputs::Error),
    /// A file that could not be read, written or parsed.
    #[error("{path}: {message}")]
    File {
        /// The file.
        path: PathBuf,
        /// What went wrong.
        message: String,
    },
}

/// Result with this crate's [`Error`].
pub type Result<T> = std::result::Result<T, Error>;
