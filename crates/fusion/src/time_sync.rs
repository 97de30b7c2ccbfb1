//! Where the LiDAR's time meets the trajectory's: the one offset between them (the config's
//! `time.lidar_offset_s`, on top of the capture's own sync), applied to sweeps, points and
//! spans in one place, and the report of how the two were put on one time base.

use gnss::Trajectory;
use serde::Serialize;
use timebase::GpsTime;
use vlp16::{Point, Sweep, SweepReader};

/// The LiDAR's clock on the trajectory's time base: GPS time of a LiDAR point plus a fixed
/// offset, whole nanoseconds.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct LidarClock {
    offset_ns: i64,
}

impl LidarClock {
    /// The clock of `offset_s` seconds added to every LiDAR time (rounded to the nanosecond).
    pub(crate) fn new(offset_s: f64) -> LidarClock {
        LidarClock {
            offset_ns: (offset_s * 1e9).round() as i64,
        }
    }

    /// Whether LiDAR times are taken as they are.
    pub(crate) fn is_identity(self) -> bool {
        self.offset_ns == 0
    }

    /// A LiDAR time on the trajectory's time base.
    #[inline]
    pub(crate) fn time(self, t: GpsTime) -> GpsTime {
        GpsTime::from_nanos(t.as_nanos() + self.offset_ns)
    }

    /// A decoded point with its time on the trajectory's time base.
    #[inline]
    pub(crate) fn point(self, p: &Point) -> Point {
        Point {
            time: self.time(p.time),
            ..*p
        }
    }

    /// Moves a sweep's times (its span and every point's) onto the trajectory's time base.
    pub(crate) fn sweep(self, sweep: &mut Sweep) {
        if self.is_identity() {
            return;
        }
        sweep.first_time = sweep.first_time.map(|t| self.time(t));
        sweep.last_time = sweep.last_time.map(|t| self.time(t));
        for p in &mut sweep.points {
            p.time = self.time(p.time);
        }
    }
}

/// How LiDAR and GNSS were put on one time base (UTC times as RFC 3339 text).
#[derive(Clone, Debug, Serialize)]
pub struct TimeSync {
    /// Where the sweeps' times came from (GPS with PPS, the capture's clock, ...).
    pub lidar_time_source: String,
    /// Seconds the sensor's GPRMC time lags the packets', when it told.
    pub gps_lag_s: Option<f64>,
    /// The capture host's clock minus UTC, seconds, when it told.
    pub capture_clock_minus_utc_s: Option<f64>,
    /// Seconds added to the LiDAR's times.
    pub lidar_offset_s: f64,
    /// The capture's first and last point, UTC.
    pub capture_start_utc: Option<String>,
    /// See `capture_start_utc`.
    pub capture_end_utc: Option<String>,
    /// The trajectory's first and last instant, UTC.
    pub trajectory_start_utc: String,
    /// See `trajectory_start_utc`.
    pub trajectory_end_utc: String,
    /// Seconds both cover, after the offset.
    pub overlap_s: Option<f64>,
    /// Sweeps outside the trajectory (not placed).
    pub sweeps_outside: u64,
}

impl TimeSync {
    /// How `reader`'s capture and `trajectory` were put on one time base with `offset_s`
    /// seconds added to the LiDAR's times (reported as configured); `sweeps_outside` sweeps
    /// fell outside the trajectory.
    pub(crate) fn measure(
        reader: &SweepReader<'_>,
        offset_s: f64,
        trajectory: &Trajectory,
        sweeps_outside: u64,
    ) -> TimeSync {
        let clock = LidarClock::new(offset_s);
        let span = reader.time_span();
        let utc = |t: GpsTime| t.to_utc().to_string();
        let overlap_s = span.map(|(a, b)| {
            let lo = clock.time(a).max(trajectory.start());
            let hi = clock.time(b).min(trajectory.end());
            ((hi.as_nanos() - lo.as_nanos()) as f64 * 1e-9).max(0.0)
        });
        TimeSync {
            lidar_time_source: reader.time_source().to_string(),
            gps_lag_s: reader.gps_lag_s(),
            capture_clock_minus_utc_s: reader.host_clock_minus_utc_s(),
            lidar_offset_s: offset_s,
            capture_start_utc: span.map(|s| utc(s.0)),
            capture_end_utc: span.map(|s| utc(s.1)),
            trajectory_start_utc: utc(trajectory.start()),
            trajectory_end_utc: utc(trajectory.end()),
            overlap_s,
            sweeps_outside,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An offset moves a sweep's span and points alike, to the nanosecond; none leaves them.
    #[test]
    fn offsets_move_sweeps_and_points() {
        let t = GpsTime::from_nanos(1_000_000_000_000);
        let mut f = Sweep {
            first_time: Some(t),
            last_time: Some(t),
            points: vec![Point {
                time: t,
                ..Default::default()
            }],
            ..Default::default()
        };
        let clock = LidarClock::new(-0.0125);
        clock.sweep(&mut f);
        let want = GpsTime::from_nanos(1_000_000_000_000 - 12_500_000);
        assert_eq!(
            (f.first_time, f.last_time, f.points[0].time),
            (Some(want), Some(want), want)
        );
        assert_eq!(
            clock
                .point(&Point {
                    time: t,
                    ..Default::default()
                })
                .time,
            want
        );
        let none = LidarClock::new(0.0);
        assert!(none.is_identity());
        none.sweep(&mut f);
        assert_eq!(f.points[0].time, want);
    }
}
