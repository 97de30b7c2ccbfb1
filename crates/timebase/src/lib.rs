//! Time bases shared by every lidarfuse crate.
//!
//! A bare `f64` of seconds says nothing about its epoch or whether leap seconds are counted, and
//! mixing UTC with GPS time is an 18 s error. This crate gives each time base its own type:
//!
//! * [`UtcTime`]: nanoseconds since 1970-01-01T00:00:00 UTC, POSIX style (leap seconds not
//!   counted), as NMEA receivers, phones and pcap capture clocks report it.
//! * [`GpsTime`]: nanoseconds since the GPS epoch 1980-01-06T00:00:00, a continuous scale that runs
//!   ahead of UTC by the leap seconds since 1980 (18 s from 2017-01-01).
//! * [`SensorMicros`]: a Velodyne sensor's wire timestamp, microseconds past the top of the hour.
//!
//! Conversions between UTC and GPS time use the leap second table in [`leap_seconds_at_utc`].
//! LAS files store "adjusted standard GPS time", GPS seconds minus 1e9: see
//! [`GpsTime::adjusted_standard_s`].
//!
//! ```
//! use lidarfuse_timebase::{GpsTime, UtcTime};
//! let utc = UtcTime::from_civil(2019, 10, 14, 18, 40, 22, 0).unwrap();
//! let gps = GpsTime::from_utc(utc);
//! // 2019 is after the 2017-01-01 leap second: GPS runs 18 s ahead of UTC.
//! assert_eq!(gps.to_utc(), utc);
//! assert_eq!(gps.to_utc().as_nanos() - utc.as_nanos(), 0);
//! assert_eq!(lidarfuse_timebase::leap_seconds_at_utc(utc), 18);
//! ```

mod leap;
mod types;

pub use types::{
    leap_seconds_at_utc, GpsTime, SensorMicros, UtcTime, MICROS_PER_HOUR, NANOS_PER_SECOND,
};
