//! Range: keeps the points whose distance from the sensor lies within limits (the VLP-16's
//! returns under half a metre are mostly the cart; past 100 m they are sparse and noisy).

use serde::{Deserialize, Serialize};

use super::{invalid, PerPoint, PointFilter, Stage, StageOptions, Anchor};

/// The limits, metres.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RangeOptions {
    /// Shortest range kept, metres (default 0.5).
    pub min_m: f64,
    /// Longest range kept, metres (default 100, the VLP-16's rated range).
    pub max_m: f64,
}

impl Default for RangeOptions {
    fn default() -> Self {
        RangeOptions {
            min_m: 0.5,
            max_m: 100.0,
        }
    }
}

/// The range stage.
#[derive(Clone, Copy, Debug)]
pub struct Range {
    min2: f32,
    max2: f32,
}

impl Range {
    /// Checks the limits.
    ///
    /// ```
    /// use lidarfuse_fusion::stages::range::{Range, RangeOptions};
    /// assert!(Range::new(&RangeOptions { min_m: 5.0, max_m: 1.0 }).is_err());
    /// ```
    pub fn new(o: &RangeOptions) -> crate::Result<Range> {
        if !(o.min_m >= 0.0 && o.max_m > o.min_m) {
            return Err(invalid("range", "needs 0 <= min_m < max_m"));
        }
        Ok(Range {
            min2: (o.min_m * o.min_m) as f32,
            max2: (o.max_m * o.max_m) as f32,
        })
    }
}

impl PointFilter for Range {
    const NAME: &'static str = "range";
    #[inline]
    fn keeps(&self, p: &vlp16::Point) -> bool {
        let r2 = p.x_m * p.x_m + p.y_m * p.y_m + p.z_m * p.z_m;
        r2 >= self.min2 && r2 <= self.max2
    }
}

impl StageOptions for RangeOptions {
    const EXAMPLE: &'static str = r#"# Keep ranges from the sensor between min_m and max_m, metres.
[[stage]]
kind = "range"
min_m = 0.5
max_m = 100.0
"#;
    fn build(&self, _at: &Anchor) -> crate::Result<Box<dyn Stage>> {
        Ok(Box::new(PerPoint(Range::new(self)?)))
    }
}
