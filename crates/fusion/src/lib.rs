//! Fusion for lidarfuse: decoded LiDAR sweeps and a GNSS trajectory made into a georeferenced
//! cloud.
//!
//! *olp*, named in these docs, is the C++/PCL tool of the MSc thesis lidarfuse grew from (a
//! VLP-16 on a push cart with a Stonex RTK receiver and a phone); `lidarfuse process --thesis`
//! reproduces its method for comparison.
//!
//! One call does the whole job: [`georeference()`] takes a capture, the GNSS logs read
//! ([`gnss::Logs`]) and a [`PipelineConfig`], and writes the cloud and the files beside it
//! (trajectory, poses, report, pictures, page); it returns the trajectory, the poses and what
//! each step did (the CLI's `lidarfuse process` only parses flags, calls it and prints).
//!
//! The public API is six modules: [`georeference`](mod@georeference) (the entry point), [`config`] (its
//! settings), [`report`] (what a run did), [`stages`] (the point stages and the trait to add
//! one), [`writer`] (LAS/LAZ/COPC records) and [`cloud`] (reading and drawing a cloud already
//! written). The rest is the flow's inside, one file per step (`src/`):
//!
//! - the first pass, `poses.rs`: every sweep registered against a local map of the sweeps
//!   before it (`local_map.rs`, `register.rs`: LiDAR odometry, 6 degrees of freedom), and the
//!   LiDAR's pose at every sweep solved from the GNSS, the odometry and the ground together
//!   (`estimator.rs`);
//! - the second pass, `pipeline.rs`, which reads like the method: decode (`source.rs`), sync
//!   time, place each point with the pose at its firing time (`place.rs`; the estimator's
//!   seed, and without the estimator the pose itself: the trajectory, the track attitude of
//!   `attitude.rs`, the ground tilt of `level.rs` and the extrinsics of `pose.rs`), run the
//!   stages, write the cloud (`writer.rs`, `copc/`), and measure how well the placed sweeps
//!   agree with each other (`consistency.rs`) and how much of the cloud is survey grade
//!   (`verdict.rs`).
//!
//! ```no_run
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! use lidarfuse_fusion::georeference::{georeference, Inputs};
//! let logs = gnss::Logs::read(&[("rtk.nmea".as_ref(), Default::default())], false)?;
//! let inputs = Inputs {
//!     capture: "capture.pcap".as_ref(),
//!     capture_opts: &Default::default(),
//!     logs: &logs,
//!     estimate: &Default::default(),
//!     config: &lidarfuse_fusion::PipelineConfig::default(),
//!     output: "cloud.laz".as_ref(),
//!     system_identifier: "my tool",
//!     force: false,
//!     sidecars: true,
//! };
//! // The cloud and its sidecars appear together when the run succeeds, or not at all.
//! let run = georeference(inputs, &|_| {})?;
//! println!("{} points written", run.report.written);
//! # Ok(()) }
//! ```
//!
//! # Conventions
//!
//! Coordinates are metres in the output CRS (x east or easting, y north or northing, z up);
//! sensor-frame points are the Velodyne manual's frame (x right, y forward, z up); times are
//! [`timebase::GpsTime`], written to LAS as adjusted standard GPS time.

mod annotate;
mod append;
mod attitude;
mod cloud_info;
mod compare;
pub mod config;
mod consistency;
mod copc;
mod detach;
mod error;
mod estimator;
mod gate;
pub mod georeference;
mod level;
mod limits;
mod local_map;
mod loops;
mod merge;
mod page;
mod pipeline;
mod place;
mod pose;
mod poses;
mod record;
mod register;
mod render;
mod revisit;
mod run;
mod self_check;
mod sidecars;
mod source;
pub mod stages;
mod subsample;
#[cfg(test)]
mod test_util;
mod time_sync;
mod track;
mod verdict;
mod view3d;
mod voxel;
pub mod writer;

/// What a run did: the pipeline's counts and times, the verdict on the cloud (how much of it
/// is survey grade) and its self-consistency (how well overlapping sweeps agree).
pub mod report {
    pub use crate::consistency::{Consistency, Span as ConsistencySpan, FLAG_MISALIGNED_M};
    pub use crate::pipeline::{ProcessReport, Progress, StageReport};
    pub use crate::poses::{Axis, AxisCounts, PoseReport, WeakSpan};
    pub use crate::revisit::{
        sigma_floor_m as revisit_sigma_floor_m, RevisitSpan, Revisits, CELL_M as REVISIT_CELL_M,
        FLAG_M as REVISIT_FLAG_M, KEEP_RANGE_M as REVISIT_KEEP_RANGE_M,
        MAX_PLACES as REVISIT_MAX_PLACES, MIN_APART_S as REVISIT_MIN_APART_S,
    };
    pub use crate::time_sync::TimeSync;
    pub use crate::track::PoseTrack;
    pub use crate::verdict::{
        Doubts, Reason, Second, Share, Span, Verdict, POINT_RANGE_M, SIGMA_BANDS_M, SURVEY_GRADE_M,
    };
}

/// A cloud already written: its header and contents summarised (`lidarfuse info`), drawn
/// from above or the side (`lidarfuse render`) and measured against another cloud of the same
/// place (`lidarfuse compare`).
pub mod cloud {
    pub use crate::cloud_info::{read, CloudInfo, CopcInfo};
    pub use crate::compare::{
        compare, write_offset_map, Area, Comparison, Offsets, AREA_M, CELL_M,
    };
    pub use crate::merge::{merge, Merged, MergedDrive, DRIVES_RECORD_ID, DRIVES_USER_ID};
    pub use crate::render::{
        render_file, state_colour, Caption, Colour, Raster, View, MAX_SIDE_PX, MIN_CELL_M,
    };
    pub use crate::subsample::CloudSample;
}

/// The building blocks of the flow, for the crate's own benchmarks (`cargo bench -p
/// lidarfuse-fusion --features internals`); not a stable API.
#[cfg(feature = "internals")]
#[doc(hidden)]
pub mod internals {
    pub use crate::level::{ground_tilt, LevelOptions};
    pub use crate::local_map::LocalMap;
    pub use crate::place::{Placer, PoseOptions};
    pub use crate::register::register;
    pub use crate::writer::{Encoded, Encoder};
}

pub use config::PipelineConfig;
pub use error::{Error, Result};
pub use georeference::{georeference, Georeferenced, Inputs};
pub use run::{Lost, LOST_SAID_SHARE};
pub use writer::{LasOptions, LasSummary, LasWriter, OutPoint};
