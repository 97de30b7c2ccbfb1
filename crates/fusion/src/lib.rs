//! Fusion for lidarfuse: decoded LiDAR points and a GNSS trajectory made into a georeferenced
//! cloud. This first part holds the LAS/LAZ writer; time sync, poses, motion compensation and
//! the stages follow (issue 5).
//!
//! # Conventions
//!
//! Coordinates are metres in the output CRS (x east or easting, y north or northing, z up);
//! times are [`timebase::GpsTime`], written to LAS as adjusted standard GPS time.

mod error;
pub mod writer;

pub use error::{Error, Result};
pub use writer::{LasOptions, LasSummary, LasWriter, OutPoint};
