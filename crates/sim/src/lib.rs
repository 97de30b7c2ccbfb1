//! A ground-truth simulator for mobile LiDAR mapping: the files a VLP-16 and GNSS rig records,
//! made from an analytic scene and a scripted drive, with the truth they were made from.
//!
//! *olp*, named in these docs, is the C++/PCL tool of the MSc thesis lidarfuse grew from (a
//! VLP-16 on a push cart with a Stonex RTK receiver and a phone); `lidarfuse process --thesis`
//! reproduces its method for comparison.
//!
//! # Conventions
//!
//! * The world is a local ENU frame (metres, x east, y north, z up) whose origin is a WGS84
//!   position ([`SceneFile::origin`]).
//! * The vehicle frame is x right, y forward, z up; the LiDAR's is the Velodyne manual's (x right,
//!   y forward, z up); attitude conventions are in [`path`].
//! * Time is nanoseconds from the start of the drive inside the simulator, UTC (or GPS time)
//!   in what it writes. Every random draw comes from a seeded stream keyed by what it is for,
//!   so output is the same for any thread count.
//!
//! ```
//! use lidarfuse_sim::{default_path, default_scene, Lidar, LidarOptions, Mount, Path, Scene};
//! let scene = Scene::new(default_scene()).unwrap();
//! let path = Path::new(default_path()).unwrap();
//! let mount = Mount::default();
//! let lidar = Lidar::new(&scene, &path, &mount, LidarOptions::default(), 7);
//! let mut packet = [0u8; 1206];
//! let mut returns = Vec::new();
//! lidar.data_packet(0, 0, &mut packet, Some(&mut returns));
//! assert!(returns.len() > 100); // most lasers hit something
//! ```

pub mod capture;
mod defaults;
mod error;
pub mod eval;
pub mod lidar;
pub mod logs;
pub mod mount;
pub mod path;
pub mod rng;
pub mod run;
pub mod scene;
pub mod suite;

pub use capture::{write_capture, CaptureFormat, CaptureOptions, CaptureSummary};
pub use defaults::{default_path, default_scene};
pub use error::{Error, Result};
pub use eval::{CloudScore, PoseScore, PrimitiveScore, Scorer, TrajectoryScore, Truth};
pub use lidar::{Lidar, LidarOptions, Return};
pub use mount::Mount;
pub use path::{Path, PathFile, Pose, Resonance, Segment};
pub use run::{simulate, SimConfig, SimReport};
pub use scene::{Hit, Primitive, Scene, SceneFile, Shape};
