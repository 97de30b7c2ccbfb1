//! Fusion for lidarfuse: decoded LiDAR sweeps and a GNSS trajectory made into a georeferenced
//! cloud.
//!
//! The pipeline ([`pipeline::process`]) reads like the method: decode ([`source`]), sync time, place each
//! point with the pose at its firing time ([`place`]: the trajectory, the track attitude of
//! [`attitude`], the ground tilt of [`level`], the extrinsics of [`pose`], the LiDAR
//! [`odometry`] through turns and RTK gaps), run the [`stages`] the [`config`] lists, write
//! LAS/LAZ ([`writer`]), and measure how well the placed sweeps agree with each other
//! ([`consistency`]).
//!
//! ```no_run
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! use fusion::{LasOptions, LasWriter, PipelineConfig};
//! let fixes = gnss::read_log("rtk.nmea".as_ref(), &Default::default())?.fixes;
//! let (trajectory, _) = gnss::estimate(&[fixes], &Default::default())?;
//! let mut reader = vlp16::FrameReader::open("capture.pcap".as_ref(), &Default::default())?;
//! let las = LasOptions { wkt: trajectory.crs().wkt(), offset_m: [0.0; 3], file_source_id: 1, system_identifier: "me".into() };
//! let mut out = LasWriter::create("cloud.laz".as_ref(), &las)?;
//! let vertical: Vec<f64> = reader.detection().model.vertical_deg().to_vec();
//! // Without unrocking the GNSS fixes first (see `level::unrock_fixes`), keep `pose.unrock` off.
//! let mut config = PipelineConfig::default();
//! config.pose.unrock = false;
//! let report = fusion::process(&mut reader, &trajectory, None, &config, &vertical, &mut out, &|_| {})?;
//! out.finish()?;
//! println!("{} points written", report.written);
//! # Ok(()) }
//! ```
//!
//! # Conventions
//!
//! Coordinates are metres in the output CRS (x east or easting, y north or northing, z up);
//! sensor-frame points are the Velodyne manual's frame (x right, y forward, z up); times are
//! [`timebase::GpsTime`], written to LAS as adjusted standard GPS time.

mod append;
pub mod attitude;
pub mod config;
pub mod consistency;
mod error;
pub mod level;
pub mod odometry;
pub mod pipeline;
pub mod place;
pub mod pose;
pub mod profile;
pub mod source;
pub mod stages;
#[cfg(test)]
mod test_util;
pub mod voxel;
pub mod writer;

pub use config::PipelineConfig;
pub use error::{Error, Result};
pub use pipeline::{process, ProcessReport, Progress, StageReport};
pub use place::{AttitudeSource, Motion, PoseOptions};
pub use pose::{Extrinsics, Pose};
pub use writer::{LasOptions, LasSummary, LasWriter, OutPoint};
