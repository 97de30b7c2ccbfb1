//! Time window: keeps the points fired between two UTC instants (the part of a recording
//! that covers the site; the walk to it and back is dropped).

use serde::{Deserialize, Serialize};
use timebase::GpsTime;

use super::{invalid, PerPoint, PointFilter, Stage, StageOptions, Anchor};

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
    /// use lidarfuse_fusion::stages::time_window::{TimeWindow, TimeWindowOptions};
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

impl TimeWindow {}

impl PointFilter for TimeWindow {
    const NAME: &'static str = "time-window";
    #[inline]
    fn keeps(&self, p: &vlp16::Point) -> bool {
        p.time >= self.start && p.time <= self.end
    }
}

impl StageOptions for TimeWindowOptions {
    const EXAMPLE: &'static str = r#"# Keep a UTC time window (either side may be left out).
[[stage]]
kind = "time-window"
start_utc = "2019-10-14T18:41:00Z"
end_utc = "2019-10-14T18:43:00Z"
"#;
    fn build(&self, _at: &Anchor) -> crate::Result<Box<dyn Stage>> {
        Ok(Box::new(PerPoint(TimeWindow::new(self)?)))
    }
}
