//! The cooked point: metres in a named sensor frame, an absolute firing time, and the wire
//! fields a user may want to keep (laser, reflectivity, return).

use timebase::{GpsTime, SensorMicros};

/// Which axes a point's coordinates use. Both are right-handed with z up along the spin axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default, serde::Serialize)]
pub enum SensorFrame {
    /// The Velodyne manual's frame: +Y at azimuth 0 (away from the cable), +X to the right,
    /// azimuth clockwise seen from above. VeloView uses it.
    #[default]
    Velodyne,
    /// The ROS frame (REP 103): +X at azimuth 0 (forward), +Y to the left. Equals the
    /// Velodyne frame rotated 90 degrees about z: `x_ros = y_vel`, `y_ros = -x_vel`.
    Ros,
}

/// Return number, number of returns and which echo a point is, packed into one byte.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default, serde::Serialize)]
pub struct ReturnInfo(u8);

impl ReturnInfo {
    const STRONGEST: u8 = 1 << 4;
    const LAST: u8 = 1 << 5;
    const IDENTICAL: u8 = 1 << 6;

    /// A return `number` (1-based, in order of distance) of `count` returns for the firing, and
    /// whether the sensor reported it as the strongest and/or the last echo.
    pub fn new(number: u8, count: u8, strongest: bool, last: bool) -> Self {
        let mut b = (number & 3) | ((count & 3) << 2);
        if strongest {
            b |= Self::STRONGEST;
        }
        if last {
            b |= Self::LAST;
        }
        ReturnInfo(b)
    }

    /// Dual return mode where both echoes were the same point: one point, flagged identical,
    /// both strongest and last, return 1 of 1.
    pub fn identical() -> Self {
        ReturnInfo(1 | (1 << 2) | Self::STRONGEST | Self::LAST | Self::IDENTICAL)
    }

    /// Return number, 1-based (nearest echo first).
    pub fn number(self) -> u8 {
        self.0 & 3
    }
    /// Number of returns of this firing (1 or 2).
    pub fn count(self) -> u8 {
        (self.0 >> 2) & 3
    }
    /// The sensor reported this echo as the strongest.
    pub fn is_strongest(self) -> bool {
        self.0 & Self::STRONGEST != 0
    }
    /// The sensor reported this echo as the last.
    pub fn is_last(self) -> bool {
        self.0 & Self::LAST != 0
    }
    /// Dual mode, and the strongest and the last echo were the same point.
    pub fn is_identical(self) -> bool {
        self.0 & Self::IDENTICAL != 0
    }
    /// The packed byte.
    pub fn bits(self) -> u8 {
        self.0
    }
}

/// One return of one laser firing.
#[derive(Clone, Copy, Debug, PartialEq, Default, serde::Serialize)]
pub struct Point {
    /// Position in the chosen [`SensorFrame`], metres.
    pub x_m: f32,
    /// Position in the chosen [`SensorFrame`], metres.
    pub y_m: f32,
    /// Position in the chosen [`SensorFrame`], metres (up along the spin axis).
    pub z_m: f32,
    /// Absolute time of this laser's firing (packet time plus the manual's firing offset).
    pub time: GpsTime,
    /// The same instant on the sensor clock: whole microseconds past the hour.
    pub sensor_micros: SensorMicros,
    /// Encoder azimuth at the firing, interpolated between blocks, 0.01 degree (0..36000),
    /// without the per-laser azimuth offset.
    pub azimuth_cdeg: u16,
    /// Calibrated reflectivity (0-100 diffuse, 101-255 retro-reflective).
    pub intensity: u8,
    /// Laser id (0..16 or 0..32), as in the manual's tables.
    pub laser_id: u8,
    /// Return number and kind.
    pub ret: ReturnInfo,
}
