//! The crate's error type.
//!
//! Errors own their context (file and line) so they can cross threads and outlive the input.
//! Problems that cost one line or one sentence (a bad checksum, a placemark row, a NaN field) are
//! not errors: they are counted in [`crate::ReadReport`] with the first few messages kept.

use std::path::{Path, PathBuf};

/// Everything that can stop reading a log, building a coordinate system or estimating a
/// trajectory.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A log could not be opened or read, or an export not written.
    #[error("{path}{}: {source}", at_line(.line))]
    Io {
        /// The file.
        path: PathBuf,
        /// The 1-based line a read failed on (`None`: opening or writing the file failed).
        line: Option<u64>,
        /// The operating system's error.
        #[source]
        source: std::io::Error,
    },
    /// A ROS recording could not be read (its message names the file and the place).
    #[error("{source}")]
    Bag {
        /// The recording.
        path: PathBuf,
        /// The bag reader's error.
        #[source]
        source: Box<bags::Error>,
    },
    /// A line that must be understood (a header) could not be.
    #[error("{path}:{line}: {message}")]
    Parse {
        /// The file.
        path: PathBuf,
        /// 1-based line number.
        line: u64,
        /// What was wrong.
        message: String,
    },
    /// The log's format could not be recognised from its content.
    #[error("{path}: unknown GNSS log format ({reason}); name one with --gnss-format or give a column mapping")]
    UnknownFormat {
        /// The file.
        path: PathBuf,
        /// What the first lines looked like.
        reason: String,
    },
    /// The log holds no usable fix.
    #[error("{path}: no usable GNSS fix in {lines} lines ({detail})")]
    NoFixes {
        /// The file.
        path: PathBuf,
        /// Lines read.
        lines: u64,
        /// Why lines were skipped, in short.
        detail: String,
    },
    /// Most of the log could not be read: more problems than fixes (a capture, or another
    /// kind of file, given as a GNSS log).
    #[error("{path}: {bad} of its {lines} lines could not be read ({detail}) against {fixes} fixes; is it a GNSS log?")]
    MostlyUnreadable {
        /// The file.
        path: PathBuf,
        /// Lines read.
        lines: u64,
        /// Lines skipped as problems.
        bad: u64,
        /// Fixes read.
        fixes: u64,
        /// The commonest problems, in short.
        detail: String,
    },
    /// An EPSG code that is not in the CRS table, or a definition the backend rejected.
    #[error("coordinate system {crs}: {reason}")]
    Crs {
        /// The coordinate system as the user named it.
        crs: String,
        /// What was wrong.
        reason: String,
    },
    /// A column mapping or option that cannot work.
    #[error("{0}")]
    Config(String),
    /// One log given twice (by two names, or a link to it).
    #[error("{path}: is the same file as {earlier}; give each GNSS log once")]
    SameLog {
        /// The second name.
        path: PathBuf,
        /// The first.
        earlier: PathBuf,
    },
    /// Two logs that cannot be of one drive: their fixes lie apart (see [`crate::Logs::read`]).
    #[error("{path}: its fixes lie {km:.1} km from those of {other} (within {radius_km:.1} and {other_radius_km:.1} km of their medians): logs of another drive or place (--force to fuse them anyway)")]
    LogsApart {
        /// The later log.
        path: PathBuf,
        /// The earlier one it is far from.
        other: PathBuf,
        /// Kilometres between the two logs' medians.
        km: f64,
        /// Kilometres around `path`'s median holding its fixes.
        radius_km: f64,
        /// The same for `other`.
        other_radius_km: f64,
    },
    /// Nothing to estimate a trajectory from.
    #[error("no GNSS fixes to estimate a trajectory from")]
    NoData,
    /// Fixes at fewer than two instants: no motion, no heading, a cloud of one instant.
    #[error("GNSS fixes at only {instants} instant(s): a trajectory needs fixes over the capture's time")]
    TooFewFixes {
        /// Distinct fix times.
        instants: usize,
    },
}

/// Result with this crate's [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    /// This error with `path` as the file of an [`Error::Io`]. The export writers
    /// ([`crate::export`]) write to any `impl Write` and so name only the kind of file
    /// ("trajectory.geojson"); their callers know the file.
    ///
    /// ```
    /// let e = lidarfuse_gnss::Error::Io {
    ///     path: "trajectory.geojson".into(),
    ///     line: None,
    ///     source: std::io::Error::other("no space left"),
    /// };
    /// assert_eq!(e.in_file("out/a.geojson".as_ref()).to_string(), "out/a.geojson: no space left");
    /// ```
    pub fn in_file(self, path: &Path) -> Error {
        match self {
            Error::Io { line, source, .. } => Error::Io {
                path: path.to_path_buf(),
                line,
                source,
            },
            e => e,
        }
    }
}

/// `":N"` after a file's name for a read that failed on line N, as a parse error says it.
fn at_line(line: &Option<u64>) -> String {
    line.map_or_else(String::new, |n| format!(":{n}"))
}
