//! Fusion for lidarfuse: decoded LiDAR points and a GNSS trajectory made into a georeferenced
//! cloud: [`pose`] (extrinsics and the LiDAR's pose from a trajectory sample), [`mod@process`]
//! (frames placed point by point, cropped, range-limited) and [`writer`] (LAS 1.4 / LAZ). The
//! stage pipeline, density merge, time-offset handling and reports follow (issue 5).
//!
//! # Conventions
//!
//! Coordinates are metres in the output CRS (x east or easting, y north or northing, z up);
//! times are [`timebase::GpsTime`], written to LAS as adjusted standard GPS time.

mod error;
pub mod pose;
pub mod process;
pub mod writer;

pub use error::{Error, Result};
pub use pose::{Extrinsics, Pose};
pub use process::{process, CropBox, Motion, ProcessOptions, ProcessReport};
pub use writer::{LasOptions, LasSummary, LasWriter, OutPoint};
