//! Absolute time for every packet: which hour the sensor's microseconds-past-the-hour belong to,
//! and how the sensor clock relates to UTC.
//!
//! Sources, best first:
//! 1. [`TimeSource::GpsPps`]: a position packet with PPS locked and a valid `$GPRMC`. The
//!    sentence names the last whole second (it lags the packet by up to 1 s), so the hour is the
//!    whole hour nearest to `RMC time - packet timestamp`.
//! 2. [`TimeSource::CaptureHour`]: the sensor clock is taken to be UTC-synchronised and the hour
//!    is the one that puts each packet nearest to its pcap capture time.
//! 3. [`TimeSource::CaptureAligned`]: position packets show no GPS at all (no NMEA, no PPS), so
//!    the sensor clock counts from power-on; it is aligned to the capture clock by the smallest
//!    capture-minus-sensor difference seen (the packet with the least network delay). A ROS
//!    recording has no position packets to tell: there the sensor clock is taken as free-running
//!    when its minutes and seconds are more than [`FREE_RUNNING_S`] from the stamps' (a
//!    GPS-synchronised sensor and a recorder on NTP agree to milliseconds; a free-running clock
//!    is anywhere in the hour).
//! 4. [`TimeAnchor::Start`] / [`TimeAnchor::CaptureOffset`]: the user says.
//!
//! Every packet is then placed with `abs = base + sensor_us + k * 1 h`, `k` chosen to put it
//! nearest to its capture time plus the measured host offset (or to the previous packet when
//! the capture has no times), which handles the top of the hour and midnight inside a recording.

use timebase::{SensorMicros, UtcTime, NANOS_PER_SECOND};

use crate::nmea::Rmc;
use crate::raw::PpsStatus;

const HOUR_NS: i64 = 3600 * NANOS_PER_SECOND;

/// What the user says about time.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub enum TimeAnchor {
    /// Use the best source the capture offers.
    #[default]
    Auto,
    /// The first data packet's timestamp is at this UTC instant; the sensor clock runs from it.
    Start(UtcTime),
    /// UTC = capture clock + this many seconds; the sensor clock is aligned to that.
    CaptureOffset(f64),
}

/// Where the absolute time came from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum TimeSource {
    /// Position packets: `$GPRMC` with PPS locked.
    GpsPps,
    /// Capture times, choosing the hour of a UTC-synchronised sensor clock.
    CaptureHour,
    /// Capture times, aligning a free-running sensor clock (no GPS connected).
    CaptureAligned,
    /// The user's start time.
    UserStart,
    /// The user's offset to the capture clock.
    UserOffset,
}

impl std::fmt::Display for TimeSource {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            TimeSource::GpsPps => "GPS ($GPRMC with PPS locked)",
            TimeSource::CaptureHour => "capture clock (hour of a GPS-synchronised sensor clock)",
            TimeSource::CaptureAligned => "capture clock (free-running sensor clock, no GPS)",
            TimeSource::UserStart => "user start time",
            TimeSource::UserOffset => "user offset to the capture clock",
        })
    }
}

/// Why no absolute time could be found.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("no absolute time: the capture has no locked GPS time and no capture timestamps; give a start time")]
pub struct NoTime;

/// Seconds between a sensor clock's place in the hour and the recorder's beyond which a
/// recording without position packets is taken to come from a free-running sensor clock.
pub const FREE_RUNNING_S: i64 = 10;

/// Observations gathered before decoding starts (the first seconds of the capture).
#[derive(Clone, Debug, Default)]
pub struct ClockEvidence {
    /// The input cannot hold position packets (a ROS recording's packet topic).
    no_position_channel: bool,
    /// First data packet: sensor time and capture time.
    first_data: Option<(SensorMicros, Option<UtcTime>)>,
    /// Smallest capture-minus-sensor difference, ns, unwrapped against the first.
    min_capture_minus_sensor: Option<i64>,
    /// A position packet with PPS locked and a valid RMC: sensor time, capture time, RMC time.
    gps: Option<(SensorMicros, Option<UtcTime>, UtcTime)>,
    /// Position packets seen, and how many carried any NMEA or a non-absent PPS.
    positions: u64,
    positions_with_gps: u64,
}

impl ClockEvidence {
    /// Records a data packet.
    pub fn data(&mut self, sensor: SensorMicros, capture: Option<UtcTime>) {
        if self.first_data.is_none() {
            self.first_data = Some((sensor, capture));
        }
        if let Some(c) = capture {
            let d = c.as_nanos().saturating_sub(sensor.as_nanos_past_hour());
            let d = match self.min_capture_minus_sensor {
                Some(m) => m.saturating_add(wrap_hour(d.saturating_sub(m))),
                None => d,
            };
            self.min_capture_minus_sensor =
                Some(self.min_capture_minus_sensor.map_or(d, |m| m.min(d)));
        }
    }

    /// Records a position packet.
    pub fn position(
        &mut self,
        sensor: SensorMicros,
        capture: Option<UtcTime>,
        pps: PpsStatus,
        rmc: Option<&Rmc>,
    ) {
        self.positions += 1;
        if rmc.is_some() || pps != PpsStatus::Absent {
            self.positions_with_gps += 1;
        }
        if self.gps.is_none() && pps == PpsStatus::Locked {
            if let Some(r) = rmc.filter(|r| r.valid) {
                self.gps = Some((sensor, capture, r.time));
            }
        }
    }

    /// Marks an input that cannot hold position packets (a ROS recording's packet topic).
    pub fn without_position_channel(&mut self) {
        self.no_position_channel = true;
    }

    /// Whether the capture clock's place in the hour is more than [`FREE_RUNNING_S`] from the
    /// sensor clock's.
    fn off_the_hour(&self) -> bool {
        const HOUR: i64 = 3_600 * NANOS_PER_SECOND;
        self.min_capture_minus_sensor.is_some_and(|d| {
            let r = d.rem_euclid(HOUR);
            r.min(HOUR - r) > FREE_RUNNING_S * NANOS_PER_SECOND
        })
    }

    /// True once the best possible source has been seen.
    pub fn has_gps(&self) -> bool {
        self.gps.is_some()
    }

    /// Decides the clock.
    pub fn resolve(&self, anchor: TimeAnchor) -> Result<Clock, NoTime> {
        let first = self.first_data;
        let aligned_base = self.min_capture_minus_sensor;
        let (source, base, offset) = match anchor {
            TimeAnchor::Start(t0) => {
                let (s, c) = first.ok_or(NoTime)?;
                let base = t0.as_nanos() - s.as_nanos_past_hour();
                (
                    TimeSource::UserStart,
                    base,
                    c.map(|c| t0.as_nanos().saturating_sub(c.as_nanos())),
                )
            }
            TimeAnchor::CaptureOffset(dt) => {
                let dt = (dt * 1e9).round() as i64;
                (
                    TimeSource::UserOffset,
                    aligned_base.ok_or(NoTime)? + dt,
                    Some(dt),
                )
            }
            TimeAnchor::Auto => {
                if let Some((s, c, rmc)) = self.gps {
                    let base = gps_hour_base(s, rmc);
                    let abs = base + s.as_nanos_past_hour();
                    (
                        TimeSource::GpsPps,
                        base,
                        c.map(|c| abs.saturating_sub(c.as_nanos())),
                    )
                } else if (self.positions > 0 && self.positions_with_gps == 0)
                    || (self.no_position_channel && self.positions == 0 && self.off_the_hour())
                {
                    (
                        TimeSource::CaptureAligned,
                        aligned_base.ok_or(NoTime)?,
                        Some(0),
                    )
                } else {
                    first.and_then(|f| f.1).ok_or(NoTime)?;
                    (TimeSource::CaptureHour, 0, Some(0))
                }
            }
        };
        Ok(Clock {
            source,
            base_ns: base,
            capture_offset_ns: offset,
            gps_lag_ns: self
                .gps
                .map(|(s, _, rmc)| gps_hour_base(s, rmc) + s.as_nanos_past_hour() - rmc.as_nanos()),
            steps: Steps::default(),
            last_sensor: None,
            resolved: 0,
            off_from: 0,
            gps_seen: None,
            gps_band: None,
        })
    }
}

/// The UTC start of the hour a sensor timestamp belongs to, given the RMC second it carried:
/// the whole hour nearest to `rmc - sensor` (the RMC lags by under a second).
fn gps_hour_base(sensor: SensorMicros, rmc: UtcTime) -> i64 {
    let t = rmc.as_nanos() - sensor.as_nanos_past_hour();
    (t as f64 / HOUR_NS as f64).round() as i64 * HOUR_NS
}

/// `d` reduced to -30 min..+30 min.
fn wrap_hour(d: i64) -> i64 {
    (d + HOUR_NS / 2).rem_euclid(HOUR_NS) - HOUR_NS / 2
}

/// How far a packet's capture time may lie from where the sensor clock puts it, beyond the
/// usual, before one of the clocks is suspected of a step, ns. Network delays on the sensor's
/// link are a few milliseconds.
const STEP_SUSPECT_NS: i64 = 50_000_000;

/// Packets in a row that must agree on a new offset for a step to be believed: 26 ms of data,
/// longer than any burst of delayed packets on a direct link.
const STEP_CONFIRM_PACKETS: u32 = 20;

/// Packets a step's confirmation may wait for a position packet to say which clock stepped
/// (they come every 13 ms): past this, the sensor clock is taken to have stepped.
const STEP_WAIT_PACKETS: u32 = 400;

/// A sensor clock that shows less than this since the last packet has not paused, whatever
/// the capture clock says, ns: data packets are 1.3 ms apart.
const CONTINUOUS_NS: i64 = NANOS_PER_SECOND;

/// How far the sensor clock may lie outside the lags behind the `$GPRMC` second seen so far
/// and still agree with the GPS, ns.
const GPS_SLACK_NS: i64 = 100_000_000;

/// Places sensor timestamps on the UTC time line.
///
/// It also watches the sensor clock against the capture clock: a packet whose capture time
/// lies more than 50 ms off the usual is doubtful; when 20 in a row agree on the new offset,
/// one of the clocks has stepped (not an hour rollover, which is placed as usual). Which one
/// the GPS tells where the sensor is locked to it: a sensor clock that still agrees with the
/// `$GPRMC` seconds of its position packets is kept and the capture clock's step is followed
/// (a laptop's clock corrected by NTP); one that no longer agrees, or a sensor without GPS,
/// has stepped, and every later timestamp is shifted back onto the time line it was on. A
/// step of whole hours without position packets can only be the capture clock's (the hour
/// is all a synchronised sensor clock takes from it). A sensor step of 2 s back mid-capture,
/// unrepaired, turned an RTK-fixed RMSE of 0.034 m into 0.55 m; a capture clock step of 2 h,
/// taken for the sensor's, dropped half the drive.
#[derive(Clone, Debug)]
pub struct Clock {
    source: TimeSource,
    /// UTC nanoseconds such that `base + sensor time` is an instant, up to whole hours.
    base_ns: i64,
    /// UTC minus capture clock, ns; `None` when the capture has no usable times.
    capture_offset_ns: Option<i64>,
    gps_lag_ns: Option<i64>,
    /// Steps found so far and their total, ns (added to every timestamp since).
    steps: Steps,
    /// The last packet placed (not doubtful): its sensor time (base and corrections added,
    /// before the hour) and its instant, ns.
    last_sensor: Option<(i64, i64)>,
    /// Data packets resolved so far.
    resolved: u64,
    /// The packet count at which the current run of doubtful packets began.
    off_from: u64,
    /// The last locked position packet with a valid `$GPRMC`: the packet count then, and
    /// whether the sensor clock agreed with the GPS second.
    gps_seen: Option<(u64, bool)>,
    /// The lags of the sensor clock behind the `$GPRMC` second seen while the clocks agreed,
    /// lowest and highest, ns.
    gps_band: Option<(i64, i64)>,
}

/// The sensor clock's and the capture clock's steps against each other.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Steps {
    /// Steps of the sensor clock found and repaired.
    pub count: u64,
    /// Sum of the corrections applied, ns (a step back of 2 s is +2e9).
    pub correction_ns: i64,
    /// Steps of the capture clock found while the sensor clock held (its time kept).
    pub capture_count: u64,
    /// Sum of the capture clock's steps, ns (a clock put 2 h ahead is +7.2e12).
    pub capture_step_ns: i64,
    /// Packets whose time was doubtful (off the usual offset, before a step was confirmed,
    /// or never confirmed): not decoded.
    pub doubtful_packets: u64,
    /// The usual capture-minus-corrected-sensor offset, ns: the smallest seen lately.
    usual_ns: Option<i64>,
    /// A new offset being confirmed, and the packets in a row that showed it.
    candidate: Option<(i64, u32)>,
    /// Whether the last packet's time was doubtful.
    last_doubtful: bool,
}

/// What one packet's offset showed.
enum Seen {
    /// The usual offset (or the first).
    Usual,
    /// Off the usual by `step_ns`, the `run`-th packet in a row to show that offset.
    Off { run: u32, step_ns: i64 },
}

impl Steps {
    /// Takes the offset `gap` (capture time minus corrected sensor time, ns) of one packet;
    /// a packet off the usual is doubtful until the step is confirmed ([`Steps::repaired`]).
    fn observe(&mut self, gap: i64) -> Seen {
        self.last_doubtful = false;
        let Some(usual) = self.usual_ns else {
            self.usual_ns = Some(gap);
            return Seen::Usual;
        };
        if (gap - usual).abs() <= STEP_SUSPECT_NS {
            // The least-delayed packets tell the offset; it may drift slowly with the host clock.
            self.usual_ns = Some(if gap < usual {
                gap
            } else {
                usual + (gap - usual) / 1000
            });
            self.candidate = None;
            return Seen::Usual;
        }
        let (first, run) = match self.candidate {
            Some((g, n)) if (gap - g).abs() <= STEP_SUSPECT_NS => (g, n + 1),
            _ => (gap, 1),
        };
        self.candidate = Some((first, run));
        self.last_doubtful = true;
        self.doubtful_packets += 1;
        Seen::Off {
            run,
            step_ns: gap - usual,
        }
    }

    /// The step the last packet confirmed is repaired: that packet and the later ones are
    /// placed (the run's earlier packets stay dropped as doubtful).
    fn repaired(&mut self) {
        self.candidate = None;
        self.last_doubtful = false;
        self.doubtful_packets -= 1;
    }
}

impl Clock {
    /// The UTC instant of a sensor timestamp seen at `capture` on the host clock.
    ///
    /// ```
    /// use timebase::{SensorMicros, UtcTime};
    /// use lidarfuse_vlp16::clock::{ClockEvidence, TimeAnchor};
    /// let cap = UtcTime::from_civil(2012, 12, 11, 22, 59, 59, 900_000_000).unwrap();
    /// let mut ev = ClockEvidence::default();
    /// ev.data(SensorMicros(3_599_800_000), Some(cap));
    /// let mut clock = ev.resolve(TimeAnchor::Auto).unwrap();
    /// let t = clock.resolve(SensorMicros(3_599_800_000), Some(cap));
    /// assert_eq!(t.to_string(), "2012-12-11T22:59:59.800000Z");
    /// // After the top of the hour the sensor restarts from 0: the next hour is chosen.
    /// let t = clock.resolve(SensorMicros(100_000), Some(cap.add_nanos(300_000_000)));
    /// assert_eq!(t.to_string(), "2012-12-11T23:00:00.100000Z");
    /// ```
    pub fn resolve(&mut self, sensor: SensorMicros, capture: Option<UtcTime>) -> UtcTime {
        self.resolved += 1;
        let t = self
            .base_ns
            .saturating_add(sensor.as_nanos_past_hour())
            .saturating_add(self.steps.correction_ns);
        let captured = match (capture, self.capture_offset_ns) {
            (Some(c), Some(off)) => Some(c.as_nanos().saturating_add(off)),
            _ => None,
        };
        // A sensor clock that ran on from the last packet keeps its hour; else the hour is the
        // one nearest the capture time (or the last packet, without capture times).
        let continuous = self.last_sensor.and_then(|(t0, abs0)| {
            let d = wrap_hour(t.saturating_sub(t0));
            (d.abs() < CONTINUOUS_NS).then(|| abs0.saturating_add(d))
        });
        let last_ns = self.last_sensor.map(|(_, abs)| abs);
        let mut abs = match (continuous, captured.or(last_ns)) {
            (Some(a), _) => a,
            (None, Some(p)) => {
                let hours = (p as f64 - t as f64) / HOUR_NS as f64;
                t.saturating_add((hours.round() as i64).saturating_mul(HOUR_NS))
            }
            (None, None) => t,
        };
        // A sensor step confirmed here moves this packet and the sensor's time line alike.
        let mut shift = 0;
        if let Some(p) = captured {
            if let Seen::Off { run, step_ns } = self.steps.observe(p.saturating_sub(abs)) {
                if run == 1 {
                    self.off_from = self.resolved;
                }
                shift = self.confirm(run, step_ns);
                abs = abs.saturating_add(shift);
            }
        }
        if !self.steps.last_doubtful {
            self.last_sensor = Some((t.saturating_add(shift), abs));
        }
        UtcTime::from_nanos(abs)
    }

    /// Decides, on the `run`-th packet in a row off the usual offset by `step_ns`, whether a
    /// step is confirmed and whose it is; the shift of this packet's instant, ns.
    fn confirm(&mut self, run: u32, step_ns: i64) -> i64 {
        if run < STEP_CONFIRM_PACKETS {
            return 0;
        }
        let gps_says = self
            .gps_seen
            .filter(|&(at, _)| at >= self.off_from)
            .map(|(_, agrees)| agrees);
        let whole_hours =
            (step_ns.rem_euclid(HOUR_NS) + STEP_SUSPECT_NS) % HOUR_NS <= 2 * STEP_SUSPECT_NS;
        let capture_stepped = match self.source {
            TimeSource::GpsPps => match gps_says {
                Some(agrees) => agrees,
                None if run < STEP_WAIT_PACKETS => return 0,
                None => false,
            },
            TimeSource::CaptureHour => whole_hours,
            _ => false,
        };
        self.steps.repaired();
        if capture_stepped {
            self.steps.capture_count += 1;
            self.steps.capture_step_ns += step_ns;
            if let Some(off) = self.capture_offset_ns.as_mut() {
                *off -= step_ns;
            }
            0
        } else {
            self.steps.correction_ns += step_ns;
            self.steps.count += 1;
            step_ns
        }
    }

    /// Takes a position packet: with PPS locked and a valid `$GPRMC`, whether the sensor
    /// clock (as corrected) still agrees with the GPS second, which tells a capture clock's
    /// step from the sensor's.
    pub fn position(&mut self, sensor: SensorMicros, pps: PpsStatus, rmc: Option<&Rmc>) {
        if pps != PpsStatus::Locked {
            return;
        }
        let Some(r) = rmc.filter(|r| r.valid) else {
            return;
        };
        let t = sensor
            .as_nanos_past_hour()
            .saturating_add(self.steps.correction_ns);
        let lag = wrap_hour(t.saturating_sub(r.time.as_nanos()));
        // The sentence names the second of the last pulse and arrives some time L after it,
        // so the lag sweeps L to 1 s + L through each second: the band learnt while the clocks
        // agreed, once it has seen a whole second of it, else a latency of up to half a second.
        let (lo, hi) = self
            .gps_band
            .filter(|(lo, hi)| hi - lo >= NANOS_PER_SECOND * 9 / 10)
            .unwrap_or((0, NANOS_PER_SECOND * 3 / 2));
        let agrees = (lo - GPS_SLACK_NS..=hi + GPS_SLACK_NS).contains(&lag);
        if !self.steps.last_doubtful {
            self.gps_band = Some(match self.gps_band {
                Some((lo, hi)) => (lo.min(lag), hi.max(lag)),
                None => (lag, lag),
            });
        }
        self.gps_seen = Some((self.resolved, agrees));
    }

    /// Whether the last resolved timestamp is doubtful (off the sensor clock's usual offset to
    /// the capture clock, a step not yet confirmed): its packet is better not decoded.
    pub fn last_doubtful(&self) -> bool {
        self.steps.last_doubtful
    }

    /// The sensor clock's steps found and repaired so far.
    pub fn steps(&self) -> Steps {
        self.steps
    }

    /// Where the time came from.
    pub fn source(&self) -> TimeSource {
        self.source
    }

    /// For [`TimeSource::GpsPps`]: packet time minus the RMC second it carried, seconds (the
    /// NMEA lag, expected in 0..1 s).
    pub fn gps_lag_s(&self) -> Option<f64> {
        self.gps_lag_ns.map(|n| n as f64 * 1e-9)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rmc(t: UtcTime) -> Rmc {
        Rmc {
            time: t,
            valid: true,
            lat_deg: 0.0,
            lon_deg: 0.0,
            speed_kn: 0.0,
            course_deg: None,
        }
    }

    #[test]
    fn gps_anchor_survives_a_host_clock_half_an_hour_off() {
        // Sensor at 08:18:02.34 UTC; the host clock is 29 min fast.
        let rmc_t = UtcTime::from_civil(2016, 1, 21, 8, 18, 2, 0).unwrap();
        let host = rmc_t.add_nanos(29 * 60 * NANOS_PER_SECOND);
        let mut ev = ClockEvidence::default();
        let s = SensorMicros(18 * 60_000_000 + 2_340_000);
        ev.data(s, Some(host));
        ev.position(s, Some(host), PpsStatus::Locked, Some(&rmc(rmc_t)));
        let mut c = ev.resolve(TimeAnchor::Auto).unwrap();
        assert_eq!(c.source(), TimeSource::GpsPps);
        assert_eq!(
            c.resolve(s, Some(host)).to_string(),
            "2016-01-21T08:18:02.340000Z"
        );
        assert!((c.gps_lag_s().unwrap() - 0.34).abs() < 1e-9);
    }

    #[test]
    fn free_running_clock_is_aligned_to_the_capture() {
        let host = UtcTime::from_civil(2014, 11, 4, 2, 46, 49, 0).unwrap();
        let mut ev = ClockEvidence::default();
        ev.data(SensorMicros(1_378_980_077), Some(host.add_nanos(5_000_000)));
        ev.data(SensorMicros(1_378_981_404), Some(host.add_nanos(1_327_000)));
        ev.position(
            SensorMicros(1_378_987_175),
            Some(host),
            PpsStatus::Absent,
            None,
        );
        let mut c = ev.resolve(TimeAnchor::Auto).unwrap();
        assert_eq!(c.source(), TimeSource::CaptureAligned);
        // Aligned by the least-delayed packet (the second): 1_327_000 - 1_378_981_404 us later.
        let t = c.resolve(SensorMicros(1_378_981_404), Some(host));
        assert_eq!(t, host.add_nanos(1_327_000));
    }

    /// Without position packets (a ROS recording of a synchronised sensor), a capture clock
    /// put an hour on mid-recording is the capture clock's step: the sensor's time runs on.
    #[test]
    fn an_hour_step_of_the_capture_clock_keeps_the_sensor_time() {
        let host = UtcTime::from_civil(2024, 5, 6, 10, 20, 30, 0).unwrap();
        let past_hour = |k: i64| SensorMicros(((20 * 60 + 30) * 1_000_000 + k * 1_327) as u32);
        let capture = |k: i64| {
            let jump = if k >= 100 { HOUR_NS } else { 0 };
            Some(host.add_nanos(k * 1_327_000 + 200_000 + jump))
        };
        let mut ev = ClockEvidence::default();
        ev.without_position_channel();
        ev.data(past_hour(0), capture(0));
        let mut c = ev.resolve(TimeAnchor::Auto).unwrap();
        assert_eq!(c.source(), TimeSource::CaptureHour);
        let mut placed = Vec::new();
        for k in 0..300 {
            let t = c.resolve(past_hour(k), capture(k));
            if !c.last_doubtful() {
                placed.push((k, t));
            }
        }
        for (k, t) in &placed {
            assert_eq!(*t, host.add_nanos(k * 1_327_000), "packet {k}");
        }
        assert_eq!(placed.len(), 300 - 19);
        let steps = c.steps();
        assert_eq!(
            (steps.capture_count, steps.capture_step_ns, steps.count),
            (1, HOUR_NS, 0)
        );
    }

    /// A PPS-locked sensor whose `$GPRMC` arrives 0.3 s after each pulse (lags 0.3 to 1.3 s
    /// behind the sentence's second): a capture clock step of 10 s at 4.25 s, where the lag is
    /// 1.25 s, is the capture clock's; a sensor step of 2 s at the same moment is the
    /// sensor's.
    #[test]
    fn the_gps_tells_whose_step_it_is() {
        let t0 = UtcTime::from_civil(2024, 5, 6, 10, 20, 30, 0).unwrap();
        let run = |capture_step_s: i64, sensor_step_s: i64| {
            let at = |k: i64| k * 1_327_000; // ns after t0
            let stepped = |k: i64| at(k) >= 4_250_000_000;
            let sensor = |k: i64| {
                let s = if stepped(k) { sensor_step_s } else { 0 } * NANOS_PER_SECOND;
                SensorMicros((((20 * 60 + 30) * NANOS_PER_SECOND + at(k) + s) / 1000) as u32)
            };
            let capture = |k: i64| {
                let s = if stepped(k) { capture_step_s } else { 0 } * NANOS_PER_SECOND;
                Some(t0.add_nanos(at(k) + 300_000 + s))
            };
            // The sentence in force: the last second whose pulse was 0.3 s ago or more.
            let sentence = |k: i64| {
                let whole = (at(k) - 300_000_000).div_euclid(NANOS_PER_SECOND);
                rmc(t0.add_nanos(whole * NANOS_PER_SECOND))
            };
            let mut ev = ClockEvidence::default();
            ev.data(sensor(0), capture(0));
            ev.position(sensor(0), capture(0), PpsStatus::Locked, Some(&sentence(0)));
            let mut c = ev.resolve(TimeAnchor::Auto).unwrap();
            assert_eq!(c.source(), TimeSource::GpsPps);
            let mut last = None;
            for k in 0..6000 {
                let t = c.resolve(sensor(k), capture(k));
                if !c.last_doubtful() {
                    last = Some((k, t));
                }
                if k % 10 == 0 {
                    c.position(sensor(k), PpsStatus::Locked, Some(&sentence(k)));
                }
            }
            let (k, t) = last.unwrap();
            assert_eq!(
                t,
                t0.add_nanos(at(k)),
                "the last packet placed at its true time"
            );
            c.steps()
        };
        let steps = run(10, 0);
        assert_eq!(
            (steps.capture_count, steps.capture_step_ns, steps.count),
            (1, 10 * NANOS_PER_SECOND, 0)
        );
        let steps = run(0, 2);
        assert_eq!(
            (steps.capture_count, steps.count, steps.correction_ns),
            (0, 1, -2 * NANOS_PER_SECOND)
        );
    }
}
