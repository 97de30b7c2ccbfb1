//! The position packet view: the sensor clock, the PPS state and the NMEA sentence that the
//! sensor received from its GPS receiver (VLP-16 manual, section 9.4 "Position packet").

use timebase::SensorMicros;

use super::layout::*;
use super::{u16_le, u32_le};
use crate::error::PacketError;

/// The PPS synchronisation state reported in byte 202.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize)]
pub enum PpsStatus {
    /// 0: no PPS detected.
    Absent,
    /// 1: synchronizing to PPS.
    Synchronizing,
    /// 2: PPS locked: the sensor clock is disciplined to UTC.
    Locked,
    /// 3: error.
    Error,
    /// Any other byte value.
    Unknown(u8),
}

impl PpsStatus {
    /// The state of a status byte.
    ///
    /// ```
    /// assert_eq!(lidarfuse_vlp16::raw::PpsStatus::from_byte(2), lidarfuse_vlp16::raw::PpsStatus::Locked);
    /// ```
    pub fn from_byte(b: u8) -> Self {
        match b {
            0 => PpsStatus::Absent,
            1 => PpsStatus::Synchronizing,
            2 => PpsStatus::Locked,
            3 => PpsStatus::Error,
            x => PpsStatus::Unknown(x),
        }
    }
}

/// A view of one 512-byte position packet.
#[derive(Clone, Copy, Debug)]
pub struct PositionPacket<'a> {
    bytes: &'a [u8; POSITION_PACKET_LEN],
}

/// The HDL-32E's gyro, temperature and accelerometer words (bytes 14..38): three sets of
/// (gyro, temperature, accel x, accel y), each a 12-bit two's complement value.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Imu {
    /// Raw 12-bit signed words in wire order.
    pub raw: [i16; 12],
}

impl Imu {
    /// Gyro `k` (0..3) in degrees per second (HDL-32E manual: 0.09766 deg/s per count).
    pub fn gyro_deg_s(&self, k: usize) -> f64 {
        f64::from(self.raw[k * 4]) * 0.09766
    }
    /// Temperature `k` (0..3) in degrees Celsius (0.1453 C per count + 25 C).
    pub fn temperature_c(&self, k: usize) -> f64 {
        f64::from(self.raw[k * 4 + 1]) * 0.1453 + 25.0
    }
    /// Acceleration `k` (0..3), axis `a` (0 = x, 1 = y), in g (0.001221 g per count).
    pub fn accel_g(&self, k: usize, a: usize) -> f64 {
        f64::from(self.raw[k * 4 + 2 + a]) * 0.001221
    }
}

impl<'a> PositionPacket<'a> {
    /// Checks the length and the timestamp range.
    ///
    /// ```
    /// let p = [0u8; 512];
    /// let view = lidarfuse_vlp16::raw::PositionPacket::new(&p).unwrap();
    /// assert_eq!(view.nmea(), None);
    /// ```
    pub fn new(payload: &'a [u8]) -> Result<Self, PacketError> {
        let bytes: &[u8; POSITION_PACKET_LEN] =
            payload.try_into().map_err(|_| PacketError::Length {
                len: payload.len(),
                expected: POSITION_PACKET_LEN,
            })?;
        let ts = u32_le(bytes, POSITION_TIMESTAMP);
        if ts >= timebase::MICROS_PER_HOUR {
            return Err(PacketError::Timestamp(ts));
        }
        Ok(PositionPacket { bytes })
    }

    /// Sensor time at which the packet was sent, microseconds past the hour.
    pub fn timestamp(&self) -> SensorMicros {
        SensorMicros(u32_le(self.bytes, POSITION_TIMESTAMP))
    }

    /// The PPS state.
    pub fn pps(&self) -> PpsStatus {
        PpsStatus::from_byte(self.bytes[POSITION_PPS])
    }

    /// The NMEA sentence as text (up to its first NUL, CR or LF); `None` when the field is empty
    /// or not ASCII.
    pub fn nmea(&self) -> Option<&'a str> {
        let field = &self.bytes[POSITION_NMEA..POSITION_NMEA + POSITION_NMEA_LEN];
        let end = field
            .iter()
            .position(|&b| b == 0 || b == b'\r' || b == b'\n')
            .unwrap_or(field.len());
        let s = std::str::from_utf8(&field[..end]).ok()?;
        (s.starts_with('$') && s.is_ascii()).then_some(s)
    }

    /// The HDL-32E IMU words, or `None` when all are zero (VLP-16 and others).
    pub fn imu(&self) -> Option<Imu> {
        let mut raw = [0i16; 12];
        for (k, r) in raw.iter_mut().enumerate() {
            let w = u16_le(self.bytes, POSITION_IMU + 2 * k) & 0x0FFF;
            // Sign-extend the 12-bit value.
            *r = ((w << 4) as i16) >> 4;
        }
        raw.iter().any(|&w| w != 0).then_some(Imu { raw })
    }
}
