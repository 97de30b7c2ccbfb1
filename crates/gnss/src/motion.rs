//! The motion model of the Kalman filter: constant velocity driven by white acceleration noise.

use serde::{Deserialize, Serialize};

/// Process noise of the constant-velocity model, and what the filter assumes before it has seen
/// motion. The acceleration noise is a power spectral density, m²/s³: over a step of `dt`
/// seconds the velocity random-walks by `sqrt(psd * dt)` m/s.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MotionModel {
    /// Horizontal acceleration PSD, m²/s³, per axis.
    pub accel_psd_horizontal: f64,
    /// Vertical acceleration PSD, m²/s³.
    pub accel_psd_vertical: f64,
    /// Initial one-sigma velocity per axis, m/s (the filter starts at rest with this doubt).
    pub initial_speed_sigma_mps: f64,
}

impl MotionModel {
    /// A pushed survey cart or a walker: gentle accelerations (velocity wanders about
    /// 0.3 m/s in a second).
    pub const CART: MotionModel = MotionModel {
        accel_psd_horizontal: 0.1,
        accel_psd_vertical: 0.05,
        initial_speed_sigma_mps: 3.0,
    };

    /// A car: braking and turning at 2 to 3 m/s².
    pub const CAR: MotionModel = MotionModel {
        accel_psd_horizontal: 4.0,
        accel_psd_vertical: 0.5,
        initial_speed_sigma_mps: 30.0,
    };

    /// `cart` or `car`.
    pub fn by_name(name: &str) -> Option<MotionModel> {
        match name {
            "cart" => Some(MotionModel::CART),
            "car" => Some(MotionModel::CAR),
            _ => None,
        }
    }

    /// The PSD of axis 0 (east), 1 (north) or 2 (up).
    pub(crate) fn psd(&self, axis: usize) -> f64 {
        if axis == 2 {
            self.accel_psd_vertical
        } else {
            self.accel_psd_horizontal
        }
    }
}

impl Default for MotionModel {
    /// [`MotionModel::CART`], the thesis rig.
    fn default() -> Self {
        MotionModel::CART
    }
}
