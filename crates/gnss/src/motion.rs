//! The motion model of the Kalman filter: constant velocity driven by white acceleration noise,
//! or constant acceleration driven by white jerk noise.

use serde::{Deserialize, Serialize};

/// Which derivative of position the model holds constant between fixes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Dynamics {
    /// State: position and velocity; white acceleration noise. Between knots the trajectory is
    /// the cubic Hermite curve of positions and velocities.
    #[default]
    ConstantVelocity,
    /// State: position, velocity and acceleration; white jerk noise. Between knots the
    /// trajectory is the quintic Hermite curve of positions, velocities and accelerations.
    ConstantAcceleration,
}

/// Process noise of the motion model, and what the filter assumes before it has seen motion.
/// Noise levels are power spectral densities: with constant velocity, of acceleration (m²/s³:
/// over `dt` seconds the velocity random-walks by `sqrt(psd * dt)` m/s); with constant
/// acceleration, of jerk (m²/s⁵: the acceleration random-walks by `sqrt(psd * dt)` m/s²).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MotionModel {
    /// Constant velocity or constant acceleration.
    pub dynamics: Dynamics,
    /// Horizontal acceleration PSD, m²/s³, per axis (constant velocity).
    pub accel_psd_horizontal: f64,
    /// Vertical acceleration PSD, m²/s³ (constant velocity).
    pub accel_psd_vertical: f64,
    /// Horizontal jerk PSD, m²/s⁵, per axis (constant acceleration).
    pub jerk_psd_horizontal: f64,
    /// Vertical jerk PSD, m²/s⁵ (constant acceleration).
    pub jerk_psd_vertical: f64,
    /// Initial one-sigma velocity per axis, m/s (the filter starts at rest with this doubt).
    pub initial_speed_sigma_mps: f64,
    /// Initial one-sigma acceleration per axis, m/s² (constant acceleration only).
    pub initial_accel_sigma_mps2: f64,
}

impl MotionModel {
    /// A pushed survey cart or a walker: gentle accelerations (velocity wanders about
    /// 0.3 m/s in a second), and gentler still vertically (0.07 m/s in a second: it follows
    /// the ground, so a phone's height noise through an RTK gap is not taken for motion).
    pub const CART: MotionModel = MotionModel {
        dynamics: Dynamics::ConstantVelocity,
        accel_psd_horizontal: 0.1,
        accel_psd_vertical: 0.005,
        jerk_psd_horizontal: 0.1,
        jerk_psd_vertical: 0.02,
        initial_speed_sigma_mps: 3.0,
        initial_accel_sigma_mps2: 1.0,
    };

    /// A car: braking and turning at 2 to 3 m/s².
    pub const CAR: MotionModel = MotionModel {
        dynamics: Dynamics::ConstantVelocity,
        accel_psd_horizontal: 4.0,
        accel_psd_vertical: 0.5,
        jerk_psd_horizontal: 2.0,
        jerk_psd_vertical: 0.2,
        initial_speed_sigma_mps: 30.0,
        initial_accel_sigma_mps2: 3.0,
    };

    /// `cart` or `car`.
    pub fn by_name(name: &str) -> Option<MotionModel> {
        match name {
            "cart" => Some(MotionModel::CART),
            "car" => Some(MotionModel::CAR),
            _ => None,
        }
    }

    /// The model with other dynamics.
    pub fn with_dynamics(self, dynamics: Dynamics) -> MotionModel {
        MotionModel { dynamics, ..self }
    }

    /// The driving noise PSD of axis 0 (east), 1 (north) or 2 (up): of acceleration (m²/s³) or
    /// jerk (m²/s⁵), as the dynamics say.
    pub(crate) fn psd(&self, axis: usize) -> f64 {
        match (self.dynamics, axis) {
            (Dynamics::ConstantVelocity, 2) => self.accel_psd_vertical,
            (Dynamics::ConstantVelocity, _) => self.accel_psd_horizontal,
            (Dynamics::ConstantAcceleration, 2) => self.jerk_psd_vertical,
            (Dynamics::ConstantAcceleration, _) => self.jerk_psd_horizontal,
        }
    }

    /// Variance of a position axis between two known states `big_t` seconds apart, at `s`
    /// (0..1) of the way, per unit of the axis's PSD: `T³ s³ (1-s)³ / 3` for constant velocity,
    /// `T⁵ s⁵ (1-s)⁵ / 20` for constant acceleration (the Gaussian bridge of the integrated
    /// white noise, from the model's transition and noise matrices).
    pub(crate) fn bridge_variance_per_psd(&self, big_t: f64, s: f64) -> f64 {
        let u = s * (1.0 - s);
        match self.dynamics {
            Dynamics::ConstantVelocity => (big_t * u).powi(3) / 3.0,
            Dynamics::ConstantAcceleration => (big_t * u).powi(5) / 20.0,
        }
    }
}

impl Default for MotionModel {
    /// [`MotionModel::CART`], the thesis rig.
    fn default() -> Self {
        MotionModel::CART
    }
}
