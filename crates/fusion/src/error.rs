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
    /// The sensor's own GPS puts the capture far from every GNSS fix.
    #[error("{capture}: its own GPS ($GPRMC at {lat_deg:.4}, {lon_deg:.4}) is {km:.1} km from the GNSS logs' fixes, which lie within {radius_km:.1} km of {fix_lat_deg:.4}, {fix_lon_deg:.4}: the logs are of another drive or place (--force to run anyway)")]
    FarFromCapture {
        /// The capture.
        capture: PathBuf,
        /// The `$GPRMC` position, degrees.
        lat_deg: f64,
        /// The `$GPRMC` position, degrees.
        lon_deg: f64,
        /// Its distance from the fixes' median, kilometres.
        km: f64,
        /// The median of the fixes, degrees.
        fix_lat_deg: f64,
        /// The median of the fixes, degrees.
        fix_lon_deg: f64,
        /// The largest distance of a fix from their median, kilometres.
        radius_km: f64,
    },
    /// No sweep of the capture falls inside the trajectory.
    #[error("no time overlap: none of the capture's {sweeps} sweeps lies between the trajectory's start {start} and end {end} (check the GNSS logs belong to this capture, or give the LiDAR time offset)")]
    NoOverlap {
        /// Sweeps in the capture.
        sweeps: u64,
        /// Trajectory start, UTC.
        start: String,
        /// Trajectory end, UTC.
        end: String,
    },
}

/// Result with this crate's [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

/// A wrapped error's text with each wrapper's name said once: the LAZ writer wraps an I/O
/// error twice ("IoError: IoError: No space left on device (os error 28)"), which reads as
/// the cause alone.
pub(crate) fn said_once(text: &str) -> String {
    let mut rest = text;
    while let Some(inner) = rest.strip_prefix("IoError: ") {
        rest = inner;
    }
    rest.to_string()
}
