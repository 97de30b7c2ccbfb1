//! Sweeps: keeps only the first sweep that starts in each period (olp used the first sweep of
//! each second, about one in ten at 600 rpm; kept for the `--thesis` comparison).

use serde::{Deserialize, Serialize};

use super::{invalid, Chunk, Stage, StageFrame, StageOptions, Anchor};

/// The period.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SweepOptions {
    /// Length of a period, seconds of GPS time (default 1).
    pub every_s: f64,
}

impl Default for SweepOptions {
    fn default() -> Self {
        SweepOptions { every_s: 1.0 }
    }
}

/// The sweep selection stage.
#[derive(Clone, Copy, Debug)]
pub struct Sweeps {
    period_ns: i64,
    last_period: Option<i64>,
}

impl Sweeps {
    /// Checks the period.
    ///
    /// ```
    /// use lidarfuse_fusion::stages::sweeps::{Sweeps, SweepOptions};
    /// assert!(Sweeps::new(&SweepOptions { every_s: 0.0 }).is_err());
    /// ```
    pub fn new(o: &SweepOptions) -> crate::Result<Sweeps> {
        if !(o.every_s >= 1e-3 && o.every_s.is_finite()) {
            return Err(invalid("sweeps", "every_s must be at least 0.001 s"));
        }
        Ok(Sweeps {
            period_ns: (o.every_s * 1e9).round() as i64,
            last_period: None,
        })
    }
}

impl Stage for Sweeps {
    fn name(&self) -> &'static str {
        "sweeps"
    }
    fn frame(&self) -> StageFrame {
        StageFrame::Sensor
    }
    fn process(&mut self, chunk: &mut Chunk) {
        let (period, last) = (self.period_ns, &mut self.last_period);
        chunk.sweeps.retain(|f| {
            let Some(t) = f.first_time else { return false };
            let k = t.as_nanos().div_euclid(period);
            let keep = *last != Some(k);
            *last = Some(k);
            keep
        });
    }
}

impl StageOptions for SweepOptions {
    const EXAMPLE: &'static str = r#"# Keep only the first sweep of each period of every_s seconds (olp: 1 s).
[[stage]]
kind = "sweeps"
every_s = 1.0
"#;
    fn build(&self, _at: &Anchor) -> crate::Result<Box<dyn Stage>> {
        Ok(Box::new(Sweeps::new(self)?))
    }
}
