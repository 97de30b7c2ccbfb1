//! The crate's error type.

use std::path::PathBuf;

/// Everything that can stop writing a cloud.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// The output could not be created, written or renamed.
    #[error("{path}: {message}")]
    Output {
        /// The file.
        path: PathBuf,
        /// What went wrong.
        message: String,
    },
    /// An output could not be staged or committed (an input, locked by another run, a name
    /// the file system refuses, a full disk).
    #[error(transparent)]
    Outputs(#[from] outputs::Error),
    /// The capture could not be read.
    #[error("{message}")]
    Input {
        /// The decoder's error, naming the file and offset.
        message: String,
    },
    /// A setting is out of its range, or the config file cannot be read.
    #[error("{message}")]
    Config {
        /// What is wrong, naming the setting (and the file and line, for a config file).
        message: String,
    },
    /// The GNSS trajectory could not be estimated from the fixes.
    #[error(transparent)]
    Gnss(#[from] gnss::Error),
    /// No frame of the capture falls inside the trajectory.
    #[error("no time overlap: none of the capture's {frames} frames lies between the trajectory's start {start} and end {end} (check the GNSS logs belong to this capture, or give the LiDAR time offset)")]
    NoOverlap {
        /// Frames in the capture.
        frames: u64,
        /// Trajectory start, UTC.
        start: String,
        /// Trajectory end, UTC.
        end: String,
    },
}

/// Result with this crate's [`Error`].
pub type Result<T> = std::result::Result<T, Error>;
