//! Fusion for lidarfuse: decoded LiDAR sweeps and a GNSS trajectory made into a georeferenced
//! cloud.
//!
//! One call does the whole job: [`georeference::georeference`] takes a capture, the fixes of
//! each GNSS log and a [`PipelineConfig`], and writes the cloud; it returns the trajectory,
//! the poses and what each step did (the CLI's `lidarfuse process` only parses flags, calls
//! it and writes the sidecars).
//!
//! Inside, two passes over the capture. The first ([`poses::estimate_poses`]) registers every
//! sweep against a local map of the sweeps before it ([`local_map`], [`register`]: LiDAR
//! odometry, 6 degrees of freedom) and solves the LiDAR's pose at every sweep from the GNSS,
//! the odometry and the ground together ([`estimator`]). The second, the pipeline
//! ([`pipeline::process`]), reads like the method: decode ([`source`]), sync time, place each
//! point with the pose at its firing time ([`place`]; the estimator's seed, and without the
//! estimator the pose itself: the trajectory, the track attitude of [`attitude`], the ground
//! tilt of [`level`] and the extrinsics of [`pose`]), run the [`stages`] the [`config`]
//! lists, write LAS/LAZ ([`writer`]), and measure how well the placed sweeps agree with each
//! other ([`consistency`]).
//!
//! ```no_run
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! use fusion::georeference::{georeference, Inputs};
//! let fixes = vec![gnss::read_log("rtk.nmea".as_ref(), &Default::default())?.fixes];
//! let inputs = Inputs {
//!     capture: "capture.pcap".as_ref(),
//!     capture_opts: &Default::default(),
//!     fixes: &fixes,
//!     estimate: &Default::default(),
//!     config: &fusion::PipelineConfig::default(),
//!     output: "cloud.laz".as_ref(),
//!     system_identifier: "my tool",
//!     force: false,
//! };
//! // The cloud is staged in a transaction and named only when it commits.
//! let mut tx = outputs::Transaction::begin(&[inputs.output], &[inputs.capture])?;
//! let run = georeference(inputs, &mut tx, &|_| {})?;
//! tx.commit()?;
//! println!("{} points written", run.report.written);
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
pub mod cloud_info;
pub mod config;
pub mod consistency;
pub mod copc;
mod detach;
mod error;
pub mod estimator;
pub mod georeference;
pub mod level;
pub mod local_map;
pub mod pipeline;
pub mod place;
pub mod pose;
pub mod poses;
pub mod register;
pub mod render;
pub mod source;
pub mod stages;
#[cfg(test)]
mod test_util;
pub mod verdict;
pub mod voxel;
pub mod writer;

pub use config::PipelineConfig;
pub use error::{Error, Result};
pub use pipeline::{process, ProcessReport, Progress, StageReport};
pub use place::{AttitudeSource, Motion, PoseOptions};
pub use pose::{Extrinsics, Pose};
pub use writer::{LasOptions, LasSummary, LasWriter, OutPoint};
