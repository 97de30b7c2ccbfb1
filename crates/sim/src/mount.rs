//! How the sensors sit on the vehicle: the LiDAR's position and boresight, the GNSS antenna's
//! lever arm. Vehicle frame: x right, y forward, z up (see [`crate::path`]).

use nalgebra::{Rotation3, Vector3};
use serde::{Deserialize, Serialize};

use crate::path::vehicle_rotation;

/// Sensor placement. The default is the thesis cart: the LiDAR upright looking forward (its +Y
/// along the direction of travel), 1.2 m above the ground, the antenna 0.3 m above it.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Mount {
    /// LiDAR origin in the vehicle frame, metres.
    pub lidar_m: [f64; 3],
    /// LiDAR boresight against the vehicle: roll, pitch, yaw, degrees (same conventions as the
    /// vehicle attitude).
    pub boresight_deg: [f64; 3],
    /// GNSS antenna phase centre minus LiDAR origin, in the vehicle frame, metres.
    pub lever_arm_m: [f64; 3],
}

impl Default for Mount {
    fn default() -> Self {
        Mount {
            lidar_m: [0.0, 0.0, 1.2],
            boresight_deg: [0.0; 3],
            lever_arm_m: [0.0, 0.0, 0.3],
        }
    }
}

impl Mount {
    /// Sensor-to-vehicle rotation.
    pub fn sensor_rotation(&self) -> Rotation3<f64> {
        let [roll, pitch, yaw] = self.boresight_deg.map(f64::to_radians);
        vehicle_rotation(yaw, pitch, roll)
    }

    /// LiDAR origin in the vehicle frame.
    pub fn lidar(&self) -> Vector3<f64> {
        Vector3::from(self.lidar_m)
    }

    /// The lever arm in the LiDAR's own frame (rotated by the inverse boresight), metres: what
    /// to add to the LiDAR origin, in sensor axes, to reach the antenna.
    pub fn lever_arm_sensor_m(&self) -> [f64; 3] {
        let v = self.sensor_rotation().inverse() * Vector3::from(self.lever_arm_m);
        [v.x, v.y, v.z]
    }

    /// Antenna phase centre in the vehicle frame.
    pub fn antenna(&self) -> Vector3<f64> {
        Vector3::from(self.lidar_m) + Vector3::from(self.lever_arm_m)
    }
}
