//! Crop: removes the points inside a box around the sensor, in the vehicle's axes (the sensor
//! frame turned by the boresight, so that a column stays upright under a pitched or rolled
//! mount), by default olp's 2 m x 2 m column (the people pushing the cart, the cart itself).

use serde::{Deserialize, Serialize};

use super::{invalid, PerPoint, PointFilter, Stage, StageOptions, Anchor};

/// The box about the sensor's origin in the vehicle's axes (x right, y forward, z up; the
/// sensor frame where the boresight is zero), metres. An axis left out is unbounded.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CropOptions {
    /// Lowest and highest x, metres (default -1, 1).
    #[serde(default = "unit")]
    pub x_m: [f64; 2],
    /// Lowest and highest y, metres (default -1, 1).
    #[serde(default = "unit")]
    pub y_m: [f64; 2],
    /// Lowest and highest z, metres (default: all heights).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub z_m: Option<[f64; 2]>,
    /// Keep the inside and remove the rest instead (default false).
    #[serde(default)]
    pub keep_inside: bool,
}

fn unit() -> [f64; 2] {
    [-1.0, 1.0]
}

impl Default for CropOptions {
    /// olp's column: 2 m x 2 m around the sensor, all heights, removed.
    fn default() -> Self {
        CropOptions {
            x_m: unit(),
            y_m: unit(),
            z_m: None,
            keep_inside: false,
        }
    }
}

/// The crop stage.
#[derive(Clone, Copy, Debug)]
pub struct Crop {
    min: [f32; 3],
    max: [f32; 3],
    keep_inside: bool,
    /// Sensor axes into vehicle axes, rows; `None` for a level, forward mount.
    turn: Option<[[f32; 3]; 3]>,
}

impl Crop {
    /// Checks the box; `at` gives the mount.
    ///
    /// ```
    /// use lidarfuse_fusion::stages::{crop::{Crop, CropOptions}, Anchor};
    /// let at = Anchor::at([0.0; 3]);
    /// assert!(Crop::new(&CropOptions { x_m: [1.0, -1.0], ..Default::default() }, &at).is_err());
    /// ```
    pub fn new(o: &CropOptions, at: &Anchor) -> crate::Result<Crop> {
        let z = o.z_m.unwrap_or([f64::NEG_INFINITY, f64::INFINITY]);
        for (axis, [lo, hi]) in [("x_m", o.x_m), ("y_m", o.y_m), ("z_m", z)] {
            if lo.is_nan() || hi.is_nan() || lo > hi {
                return Err(invalid("crop", format!("{axis} must be [low, high]")));
            }
        }
        let level = Anchor::at(at.origin_m).sensor_to_vehicle;
        let turn = (at.sensor_to_vehicle != level)
            .then(|| at.sensor_to_vehicle.map(|row| row.map(|v| v as f32)));
        Ok(Crop {
            min: [o.x_m[0] as f32, o.y_m[0] as f32, z[0] as f32],
            max: [o.x_m[1] as f32, o.y_m[1] as f32, z[1] as f32],
            keep_inside: o.keep_inside,
            turn,
        })
    }
}

impl PointFilter for Crop {
    const NAME: &'static str = "crop";
    #[inline]
    fn keeps(&self, p: &vlp16::Point) -> bool {
        let [x, y, z] = match &self.turn {
            None => [p.x_m, p.y_m, p.z_m],
            Some(m) => m.map(|r| r[0] * p.x_m + r[1] * p.y_m + r[2] * p.z_m),
        };
        let inside = x >= self.min[0]
            && x <= self.max[0]
            && y >= self.min[1]
            && y <= self.max[1]
            && z >= self.min[2]
            && z <= self.max[2];
        inside == self.keep_inside
    }
}

impl StageOptions for CropOptions {
    const EXAMPLE: &'static str = r#"# Remove a box about the sensor in the vehicle's axes (x right, y forward, z up), metres: the
# people pushing the cart. z_m = [low, high] limits the heights; keep_inside = true keeps the
# box instead.
[[stage]]
kind = "crop"
x_m = [-1.0, 1.0]
y_m = [-1.0, 1.0]
"#;
    fn build(&self, at: &Anchor) -> crate::Result<Box<dyn Stage>> {
        Ok(Box::new(PerPoint(Crop::new(self, at)?)))
    }
}
