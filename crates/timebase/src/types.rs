//! The time types: [`UtcTime`], [`GpsTime`] and [`SensorMicros`].

use std::fmt;

use serde::{Deserialize, Serialize};

/// Nanoseconds in one second.
pub const NANOS_PER_SECOND: i64 = 1_000_000_000;
/// Microseconds in one hour: the period of a Velodyne sensor clock.
pub const MICROS_PER_HOUR: u32 = 3_600_000_000;

/// Seconds from 1970-01-01 (UNIX epoch) to 1980-01-06 (GPS epoch), both as UTC.
const GPS_EPOCH_UNIX_S: i64 = 315_964_800;

/// An instant in UTC: nanoseconds since 1970-01-01T00:00:00 UTC, leap seconds not counted (POSIX).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
pub struct UtcTime(i64);

/// An instant in GPS time: nanoseconds since the GPS epoch 1980-01-06T00:00:00 (continuous, no
/// leap seconds). The default is the epoch itself.
#[derive(
    Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize,
)]
pub struct GpsTime(i64);

/// A Velodyne wire timestamp: microseconds past the top of the hour, `0..3_600_000_000`.
///
/// Which hour, and whether the sensor clock is disciplined to UTC by a GPS receiver at all, is
/// not known from the value itself; lidarfuse resolves it against position packets or a clock.
#[derive(
    Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Default, Serialize, Deserialize,
)]
pub struct SensorMicros(pub u32);

impl UtcTime {
    /// From nanoseconds since the UNIX epoch.
    pub const fn from_nanos(ns: i64) -> Self {
        UtcTime(ns)
    }

    /// From whole seconds since the UNIX epoch.
    pub const fn from_unix_seconds(s: i64) -> Self {
        UtcTime(s * NANOS_PER_SECOND)
    }

    /// From fractional seconds since the UNIX epoch, rounded to the nearest nanosecond.
    ///
    /// ```
    /// let t = lidarfuse_timebase::UtcTime::from_unix_seconds_f64(1.5);
    /// assert_eq!(t.as_nanos(), 1_500_000_000);
    /// ```
    pub fn from_unix_seconds_f64(s: f64) -> Self {
        UtcTime((s * 1e9).round() as i64)
    }

    /// From a civil date and time of day in UTC; `None` when the fields are out of range.
    ///
    /// ```
    /// let t = lidarfuse_timebase::UtcTime::from_civil(1970, 1, 2, 0, 0, 1, 5).unwrap();
    /// assert_eq!(t.as_nanos(), 86_401_000_000_005);
    /// assert!(lidarfuse_timebase::UtcTime::from_civil(2021, 2, 30, 0, 0, 0, 0).is_none());
    /// ```
    pub fn from_civil(
        year: i32,
        month: u32,
        day: u32,
        hour: u32,
        minute: u32,
        second: u32,
        nanos: u32,
    ) -> Option<Self> {
        let dt = chrono::NaiveDate::from_ymd_opt(year, month, day)?
            .and_hms_nano_opt(hour, minute, second, nanos)?;
        let utc = dt.and_utc();
        Some(UtcTime(
            utc.timestamp()
                .checked_mul(NANOS_PER_SECOND)?
                .checked_add(i64::from(utc.timestamp_subsec_nanos()))?,
        ))
    }

    /// Nanoseconds since the UNIX epoch.
    pub const fn as_nanos(self) -> i64 {
        self.0
    }

    /// Seconds since the UNIX epoch as `f64` (about 0.2 µs resolution today).
    pub fn as_unix_seconds_f64(self) -> f64 {
        self.0 as f64 * 1e-9
    }

    /// The start of the UTC hour that contains this instant.
    ///
    /// ```
    /// let t = lidarfuse_timebase::UtcTime::from_civil(2012, 12, 11, 22, 6, 34, 5).unwrap();
    /// let h = lidarfuse_timebase::UtcTime::from_civil(2012, 12, 11, 22, 0, 0, 0).unwrap();
    /// assert_eq!(t.floor_hour(), h);
    /// ```
    pub fn floor_hour(self) -> Self {
        const HOUR_NS: i64 = 3600 * NANOS_PER_SECOND;
        UtcTime(self.0.div_euclid(HOUR_NS) * HOUR_NS)
    }

    /// This instant shifted by a signed number of nanoseconds (saturating at the range ends).
    pub const fn add_nanos(self, ns: i64) -> Self {
        UtcTime(self.0.saturating_add(ns))
    }

    /// `self - other` in seconds.
    pub fn seconds_since(self, other: UtcTime) -> f64 {
        (self.0 - other.0) as f64 * 1e-9
    }

    /// The year and the day of the year (1 = 1 January) of this instant's UTC date, as a LAS
    /// header's creation day holds them.
    ///
    /// ```
    /// let t = lidarfuse_timebase::UtcTime::from_civil(2024, 3, 1, 23, 59, 59, 0).unwrap();
    /// assert_eq!(t.year_and_day(), (2024, 61)); // a leap year: 31 + 29 + 1
    /// ```
    pub fn year_and_day(self) -> (i32, u32) {
        use chrono::Datelike;
        let secs = self.0.div_euclid(NANOS_PER_SECOND);
        chrono::DateTime::from_timestamp(secs, 0).map_or((1970, 1), |dt| (dt.year(), dt.ordinal()))
    }
}

impl fmt::Display for UtcTime {
    /// ISO 8601 with microseconds and a `Z`, e.g. `2016-01-21T08:18:02.340595Z`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let secs = self.0.div_euclid(NANOS_PER_SECOND);
        let nanos = self.0.rem_euclid(NANOS_PER_SECOND) as u32;
        match chrono::DateTime::from_timestamp(secs, nanos) {
            Some(dt) => write!(f, "{}", dt.format("%Y-%m-%dT%H:%M:%S%.6fZ")),
            None => write!(f, "{}ns", self.0),
        }
    }
}

impl GpsTime {
    /// From nanoseconds since the GPS epoch.
    pub const fn from_nanos(ns: i64) -> Self {
        GpsTime(ns)
    }

    /// From whole seconds since the GPS epoch (the GPS seconds reports count spans in).
    ///
    /// ```
    /// use lidarfuse_timebase::GpsTime;
    /// assert_eq!(GpsTime::from_seconds(2).as_nanos(), 2_000_000_000);
    /// ```
    pub const fn from_seconds(s: i64) -> Self {
        GpsTime(s * 1_000_000_000)
    }

    /// Nanoseconds since the GPS epoch.
    pub const fn as_nanos(self) -> i64 {
        self.0
    }

    /// Seconds since the GPS epoch.
    pub fn as_seconds_f64(self) -> f64 {
        self.0 as f64 * 1e-9
    }

    /// LAS "adjusted standard GPS time": GPS seconds since the epoch minus 1e9.
    ///
    /// ```
    /// let t = lidarfuse_timebase::GpsTime::from_nanos(1_000_000_001_500_000_000);
    /// assert_eq!(t.adjusted_standard_s(), 1.5);
    /// ```
    pub fn adjusted_standard_s(self) -> f64 {
        (self.0 - 1_000_000_000 * NANOS_PER_SECOND) as f64 * 1e-9
    }

    /// This instant shifted by a signed number of nanoseconds (saturating at the range ends).
    pub const fn add_nanos(self, ns: i64) -> Self {
        GpsTime(self.0.saturating_add(ns))
    }

    /// The GPS time of a UTC instant (adds the leap seconds in force then).
    ///
    /// ```
    /// use lidarfuse_timebase::{GpsTime, UtcTime};
    /// // 2016-01-21 was between the 2015 and 2017 leap seconds: GPS - UTC = 17 s.
    /// let utc = UtcTime::from_civil(2016, 1, 21, 8, 18, 2, 0).unwrap();
    /// let gps = GpsTime::from_utc(utc);
    /// let epoch = UtcTime::from_civil(1980, 1, 6, 0, 0, 0, 0).unwrap();
    /// assert_eq!(gps.as_nanos(), utc.as_nanos() - epoch.as_nanos() + 17_000_000_000);
    /// ```
    pub fn from_utc(t: UtcTime) -> Self {
        let leaps = leap_seconds_at_utc(t);
        GpsTime(
            t.0.saturating_sub(GPS_EPOCH_UNIX_S * NANOS_PER_SECOND)
                .saturating_add(leaps * NANOS_PER_SECOND),
        )
    }

    /// The UTC instant of this GPS time (inverse of [`GpsTime::from_utc`]).
    pub fn to_utc(self) -> UtcTime {
        let gps_unix = self.0.saturating_add(GPS_EPOCH_UNIX_S * NANOS_PER_SECOND);
        let leaps = crate::leap::leap_seconds_at_gps_unix_nanos(gps_unix);
        UtcTime(gps_unix.saturating_sub(leaps * NANOS_PER_SECOND))
    }

    /// From a GPS week number (continuous, not modulo 1024) and seconds of the week.
    ///
    /// ```
    /// let t = lidarfuse_timebase::GpsTime::from_week_seconds(1, 0.5);
    /// assert_eq!(t.as_nanos(), 604_800_500_000_000);
    /// ```
    pub fn from_week_seconds(week: u32, seconds_of_week: f64) -> Self {
        GpsTime(
            i64::from(week) * 604_800 * NANOS_PER_SECOND + (seconds_of_week * 1e9).round() as i64,
        )
    }
}

impl fmt::Display for GpsTime {
    /// The UTC rendering of this instant followed by ` (GPS)`, e.g. `2016-01-21T08:18:02.340595Z (GPS)`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} (GPS)", self.to_utc())
    }
}

impl SensorMicros {
    /// The wire value as a duration past the hour, in nanoseconds.
    pub const fn as_nanos_past_hour(self) -> i64 {
        self.0 as i64 * 1000
    }
}

/// GPS - UTC in whole seconds at the given UTC instant (0 before 1981-07-01, 18 from
/// 2017-01-01).
///
/// ```
/// use lidarfuse_timebase::{leap_seconds_at_utc, UtcTime};
/// assert_eq!(leap_seconds_at_utc(UtcTime::from_unix_seconds(1_483_228_799)), 17);
/// assert_eq!(leap_seconds_at_utc(UtcTime::from_unix_seconds(1_483_228_800)), 18);
/// ```
pub fn leap_seconds_at_utc(t: UtcTime) -> i64 {
    crate::leap::leap_seconds_at_utc_nanos(t.as_nanos())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gps_epoch_is_zero() {
        let epoch = UtcTime::from_civil(1980, 1, 6, 0, 0, 0, 0).unwrap();
        assert_eq!(GpsTime::from_utc(epoch).as_nanos(), 0);
    }

    #[test]
    fn utc_gps_round_trip_across_leap_seconds() {
        // Every second around the 2016-12-31 leap second, and far from it.
        let base = UtcTime::from_civil(2016, 12, 31, 23, 59, 50, 123).unwrap();
        for k in 0..20 {
            let t = base.add_nanos(k * NANOS_PER_SECOND);
            assert_eq!(GpsTime::from_utc(t).to_utc(), t, "k = {k}");
        }
        // Known value: 2017-01-01T00:00:00 UTC is GPS week 1930, 18 s into the week... (week
        // starts Sunday 2017-01-01 00:00:00 GPS): GPS seconds = 1167264018.
        let t = UtcTime::from_civil(2017, 1, 1, 0, 0, 0, 0).unwrap();
        assert_eq!(
            GpsTime::from_utc(t).as_nanos(),
            1_167_264_018 * NANOS_PER_SECOND
        );
        assert_eq!(GpsTime::from_week_seconds(1930, 18.0), GpsTime::from_utc(t));
    }

    #[test]
    fn display_is_iso8601() {
        let t = UtcTime::from_civil(2016, 1, 21, 8, 18, 2, 340_595_000).unwrap();
        assert_eq!(t.to_string(), "2016-01-21T08:18:02.340595Z");
    }
}
