//! The live sensor: [`record`] its UDP traffic to pcapng, and [`replay`] a capture's packets at
//! their recorded pace (so that a recorder can be tested without a sensor).
//!
//! ```
//! use std::sync::atomic::AtomicBool;
//! use lidarfuse_vlp16::live::{record, RecordOptions};
//! // Listen on free loopback ports for 0.2 s; nothing is sent, so nothing is recorded.
//! let opts = RecordOptions {
//!     bind: std::net::Ipv4Addr::LOCALHOST,
//!     data_port: 0,
//!     position_port: 0,
//!     duration: Some(std::time::Duration::from_millis(200)),
//!     split: None,
//! };
//! let stats = record(&opts, || {}, |_| Ok(Vec::new()), |_, file| {
//!     assert_eq!(file.len(), 28 + 32); // section header and interface only
//!     Ok(())
//! }, &AtomicBool::new(false), |_, _| {}).unwrap();
//! assert_eq!((stats.data_packets, stats.files), (0, 1));
//! ```

mod record;
mod replay;

pub use record::{record, RecordOptions, RecordStats, GAP_PERIODS};
pub use replay::{replay, ReplayOptions, ReplayStats};
