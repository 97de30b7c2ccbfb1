//! lidarfuse: georeferenced point clouds from a Velodyne capture and GNSS logs.
//!
//! *olp*, named in these docs, is the C++/PCL tool of the MSc thesis lidarfuse grew from (a
//! VLP-16 on a push cart with a Stonex RTK receiver and a phone); `lidarfuse process --thesis`
//! reproduces its method for comparison.
//!
//! This crate is the `lidarfuse` command and, for library users, one dependency that re-exports
//! the workspace's crates:
//!
//! * [`vlp16`]: zero-copy Velodyne capture decoding (pcap/pcapng, sweeps, absolute time).
//! * [`fusion`]: from points and a trajectory to a georeferenced cloud; the LAS/LAZ writer.
//! * [`gnss`]: GNSS logs, coordinate systems, the Kalman filter and smoother, trajectories.
//! * [`sim`]: the ground-truth simulator (scene, drive, VLP-16 packets, captures).
//! * [`timebase`]: UTC, GPS time and sensor-clock types.
//! * [`outputs`]: a run's output files as one transaction (temporaries, locks, signals).
//!
//! ```
//! use lidarfuse::vlp16::{Model, raw::ReturnMode};
//! assert_eq!(Model::Vlp16.packet_period_ns(ReturnMode::Dual), 663_552);
//! ```

pub use bags;
pub use fusion;
pub use gnss;
pub use outputs;
pub use sim;
pub use timebase;
pub use vlp16;

pub mod output;
