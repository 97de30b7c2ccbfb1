//! Time window: keeps the points fired between two UTC instants (the part of a recording
//! that covers the site; the walk to it and back is dropped).

use serde::{Deserialize, Serialize};
use timebase::GpsTime;

use super::{invalid, retain_sensor, Chunk, PointTest, Stage, StageFrame};

/// The window, ISO 8601 UTC (e.g. `2019-10-14T18:41:00Z`); a side left out is open.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TimeWindowOptions {
    /// First instant kept, UTC.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub start_utc: Option<String>,
    /// Last instant kept, UTC.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub end_utc: Option<String>,
}

/// The time window stage.
#[derive(Clone, Copy, Debug)]
pub struct TimeWindow {
    start: GpsTime,
    end: GpsTime,
}

impl TimeWindow {
    /// Parses the instants.
    ///
    /// ```
    /// use fusion::stages::time_window::{TimeWindow, TimeWindowOptions};
    /// let o = TimeWindowOptions { start_utc: Some("2019-10-14T18:41:00Z".into()), end_utc: None };
    /// assert!(TimeWindow::new(&o).is_ok());
    /// assert!(TimeWindow::new(&TimeWindowOptions { start_utc: Some("18:41".into()), end_utc: None }).is_err());
    /// ```
    pub fn new(o: &TimeWindowOptions) -> crate::Result<TimeWindow> {
        let parse = |s: &Option<String>, open: GpsTime| match s {
            None => Ok(open),
            Some(s) => gnss::parse_iso8601(s)
                .map(GpsTime::from_utc)
                .ok_or_else(|| {
                    invalid("time-window", format!("'{s}' is not an ISO 8601 UTC time"))
                }),
        };
        let w = TimeWindow {
            start: parse(&o.start_utc, GpsTime::from_nanos(i64::MIN))?,
            end: parse(&o.end_utc, GpsTime::from_nanos(i64::MAX))?,
        };
        if w.start > w.end {
            return Err(invalid("time-window", "start_utc is after end_utc"));
        }
        Ok(w)
    }
}

impl TimeWindow {
    /// Whether `p` is kept.
    #[inline]
    pub fn keeps(&self, p: &vlp16::Point) -> bool {
        p.time >= self.start && p.time <= self.end
    }
}

impl Stage for TimeWindow {
    fn name(&self) -> &'static str {
        "time-window"
    }
    fn frame(&self) -> StageFrame {
        StageFrame::Sensor
    }
    fn process(&mut self, chunk: &mut Chunk) {
        let me = *self;
        retain_sensor(chunk, move |p| me.keeps(p));
    }
    fn point_test(&self) -> Option<PointTest> {
        Some(PointTest::TimeWindow(*self))
    }
}
