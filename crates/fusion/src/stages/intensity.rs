//! Intensity: keeps the points whose reflectivity (the VLP-16's 0..255 calibrated value) lies
//! within limits, e.g. to drop weak returns of rain or to keep only retro-reflectors.

use serde::{Deserialize, Serialize};

use super::{invalid, PerPoint, PointFilter, Stage, StageOptions, Anchor};

/// The limits, reflectivity 0..255, inclusive.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct IntensityOptions {
    /// Lowest kept (default 0).
    pub min: u8,
    /// Highest kept (default 255).
    pub max: u8,
}

impl Default for IntensityOptions {
    fn default() -> Self {
        IntensityOptions { min: 0, max: 255 }
    }
}

/// The intensity stage.
#[derive(Clone, Copy, Debug)]
pub struct Intensity(IntensityOptions);

impl Intensity {
    /// Checks the limits.
    ///
    /// ```
    /// use lidarfuse_fusion::stages::intensity::{Intensity, IntensityOptions};
    /// assert!(Intensity::new(&IntensityOptions { min: 9, max: 3 }).is_err());
    /// ```
    pub fn new(o: &IntensityOptions) -> crate::Result<Intensity> {
        if o.min > o.max {
            return Err(invalid("intensity", "needs min <= max"));
        }
        Ok(Intensity(*o))
    }
}

impl PointFilter for Intensity {
    const NAME: &'static str = "intensity";
    #[inline]
    fn keeps(&self, p: &vlp16::Point) -> bool {
        p.intensity >= self.0.min && p.intensity <= self.0.max
    }
}

impl StageOptions for IntensityOptions {
    const EXAMPLE: &'static str = r#"# Keep reflectivity min..max (0..255).
[[stage]]
kind = "intensity"
min = 0
max = 255
"#;
    fn build(&self, _at: &Anchor) -> crate::Result<Box<dyn Stage>> {
        Ok(Box::new(PerPoint(Intensity::new(self)?)))
    }
}
