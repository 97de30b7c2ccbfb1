//! Zero-copy decoding of Velodyne VLP-16, Puck Hi-Res, HDL-32E and VLP-32C captures.
//!
//! # Conventions
//!
//! * **Frame.** Points are in the Velodyne manual's sensor frame unless
//!   [`SensorFrame::Ros`] is chosen: +Y at azimuth 0, +X to the right, +Z up the spin axis;
//!   azimuth grows clockwise seen from above. `x = r cos(w) sin(a)`, `y = r cos(w) cos(a)`,
//!   `z = r sin(w)`, with per-laser offsets from the calibration.
//! * **Units.** Coordinates in metres (`f32`), angles in radians in cooked types, wire integers
//!   (0.01 degree, distance counts) in [`raw`] views.
//! * **Time.** The wire carries [`timebase::SensorMicros`] (microseconds past the hour). Every
//!   point also carries its absolute firing time as [`timebase::GpsTime`], resolved by
//!   [`clock`] from position packets, capture times or the user, and reported with its
//!   [`clock::TimeSource`].
//! * **Errors.** Fatal problems are [`Error`]s naming the file and byte offset; skippable ones
//!   (a bad packet, a stray datagram) are counted in [`Stats`].
//!
//! # Layers
//!
//! [`capture`] (pcap/pcapng to UDP datagrams) → [`raw`] (packet views) → [`Geometry`]
//! (points) → [`SweepSplitter`] (rotations), tied together by [`SweepReader`].
//!
//! ```
//! # fn main() -> Result<(), lidarfuse_vlp16::Error> {
//! # let path = std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"),
//! #     "/../../../shared/data/real/mrpt-velodyne/sample_velodyne_vlp16_gps.pcap"));
//! # if !path.exists() { return Ok(()); }
//! let mut reader = lidarfuse_vlp16::SweepReader::open(path, &lidarfuse_vlp16::Options::default())?;
//! let mut sweeps = 0;
//! while let Some(sweep) = reader.next_sweep()? {
//!     sweeps += 1;
//!     for p in &sweep.points {
//!         assert!(p.x_m.is_finite());
//!     }
//! }
//! assert_eq!(reader.detection().model, lidarfuse_vlp16::Model::Vlp16);
//! assert_eq!(reader.time_source(), lidarfuse_vlp16::clock::TimeSource::GpsPps);
//! assert_eq!(sweeps, 5);
//! # Ok(()) }
//! ```

pub mod calibration;
pub mod capture;
pub mod clock;
mod error;
pub mod geometry;
mod info;
pub mod live;
mod model;
pub mod nmea;
mod point;
pub mod raw;
mod reader;
pub mod sweep;

pub use calibration::{Calibration, LaserCalibration};
pub use error::{Error, PacketError, Result};
pub use geometry::Geometry;
pub use info::{info, Info, SweepCounts, TimeInfo, TopicInfo};
pub use model::Model;
pub use point::{Point, ReturnInfo, SensorFrame};
pub use reader::{Detection, Options, PositionSummary, Stats, SweepReader, PRESCAN_DATAGRAMS};
pub use sweep::{Sweep, SweepSplitter};
