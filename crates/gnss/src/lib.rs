//! GNSS for lidarfuse: read the logs people have, put them in a real coordinate system, and
//! estimate where the antenna was at any instant with an honest uncertainty.
//!
//! *olp*, named in these docs, is the C++/PCL tool of the MSc thesis lidarfuse grew from (a
//! VLP-16 on a push cart with a Stonex RTK receiver and a phone); `lidarfuse process --thesis`
//! reproduces its method for comparison.
//!
//! # Conventions
//!
//! * Time is [`timebase::GpsTime`] (continuous, nanoseconds since 1980-01-06). Logs in UTC are
//!   converted with the leap second table when read; each [`Fix`] records the [`TimeBase`] its log
//!   used.
//! * Positions read from logs are WGS84 [`Geodetic`]: degrees, and ellipsoidal height in metres
//!   (a log's orthometric height has its geoid separation added).
//! * Uncertainties are one-sigma, metres, along the local east, north and up axes.
//! * The filter runs in a local East-North-Up frame at the first fix (metres). A [`Trajectory`]
//!   is expressed in its output [`Crs`]: x east (easting), y north (northing), z up
//!   (ellipsoidal height), metres; headings are radians clockwise from the CRS's grid north.
//!
//! # Example
//!
//! ```no_run
//! use lidarfuse_gnss::{estimate, read_log, CrsChoice, EstimateOptions, ReadOptions};
//! let rtk = read_log("rtk.nmea".as_ref(), &ReadOptions::default()).unwrap();
//! let phone = read_log("phone.csv".as_ref(), &ReadOptions { source: 1, ..Default::default() }).unwrap();
//! let opts = EstimateOptions { crs: CrsChoice::Epsg(23700), ..Default::default() };
//! let (trajectory, report) = estimate(&[rtk.fixes, phone.fixes], &opts).unwrap();
//! let sample = trajectory.at(trajectory.start().add_nanos(1_500_000_000)).unwrap();
//! println!("{:?} heading {} rad, {} sources fused", sample.position_m, sample.heading_rad, report.sources.len());
//! ```

mod accuracy;
mod angle;
mod area_of_use;
mod crs;
mod error;
mod estimate;
pub mod export;
mod extent;
mod filter;
mod fix;
pub mod formats;
mod geodesy;
mod geoid;
mod logs;
mod motion;
mod rtk_state;
mod stationary;
mod trajectory;

pub use accuracy::Uere;
pub use crs::{utm_epsg, Area, Backend, Crs, CrsChoice, Heights, AREA_SLACK_KM, MAX_SCALE_ERROR};
pub use error::{Error, Result};
pub use estimate::{
    estimate, Doppler, EstimateOptions, EstimateReport, FusionMode, SourceBias, SourceReport,
};
pub use extent::{Extent, EXTENT_SLACK_M};
pub use fix::{
    accuracy_percent, Dop, Fix, FixQuality, Reported, Sigma, SigmaOrigin, SourceId, TimeBase,
};
pub use formats::{
    detect, open, parse_iso8601, read_log, ColumnMap, FixReader, Format, Log, ReadOptions,
    ReadReport,
};
pub use geodesy::{geoid_height_m, EnuFrame, Geodetic};
pub use geoid::GeoidGrid;
pub use logs::Logs;
pub use motion::{Dynamics, MotionModel};
pub use rtk_state::{RtkState, RtkStates, STATE_REACH_S};
pub use trajectory::{Cursor, KnotBias, Sample, Trajectory};
