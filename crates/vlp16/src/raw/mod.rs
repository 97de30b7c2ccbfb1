//! Zero-copy views over Velodyne UDP payloads.
//!
//! The views borrow the payload bytes and decode fields on access; their accessors return the
//! integers on the wire (azimuth in 0.01 degree, distance in sensor counts, timestamps in
//! microseconds past the hour). Converting to metres and radians is the job of
//! [`crate::Geometry`]. The layout below is the one table that both the decoder and the
//! simulator's encoder use (VLP-16 user manual, section 9 "Sensor data"; HDL-32E and VLP-32C
//! manuals share it).

mod data;
mod position;

pub use data::{Block, DataPacket, ReturnMode};
pub use position::{Imu, PositionPacket, PpsStatus};

/// Layout of the 1206-byte data packet payload (little-endian throughout).
pub mod layout {
    /// Payload length of a data packet.
    pub const DATA_PACKET_LEN: usize = 1206;
    /// Data blocks per packet.
    pub const BLOCKS: usize = 12;
    /// Bytes per data block: flag (2), azimuth (2), 32 channels x 3.
    pub const BLOCK_LEN: usize = 100;
    /// Channels (distance + reflectivity pairs) per block.
    pub const CHANNELS: usize = 32;
    /// The block flag as a little-endian `u16` (bytes `FF EE`).
    pub const BLOCK_FLAG: u16 = 0xEEFF;
    /// Offset of the azimuth inside a block.
    pub const BLOCK_AZIMUTH: usize = 2;
    /// Offset of the first channel inside a block.
    pub const BLOCK_CHANNELS: usize = 4;
    /// Bytes per channel: distance u16, reflectivity u8.
    pub const CHANNEL_LEN: usize = 3;
    /// Offset of the u32 timestamp (microseconds past the hour).
    pub const TIMESTAMP: usize = 1200;
    /// Offset of the return-mode factory byte.
    pub const RETURN_MODE: usize = 1204;
    /// Offset of the product-id factory byte.
    pub const PRODUCT_ID: usize = 1205;

    /// Payload length of a position packet.
    pub const POSITION_PACKET_LEN: usize = 512;
    /// Offset of the HDL-32E gyro/temperature/accelerometer words in a position packet.
    pub const POSITION_IMU: usize = 14;
    /// Offset of the u32 timestamp in a position packet.
    pub const POSITION_TIMESTAMP: usize = 198;
    /// Offset of the PPS status byte in a position packet.
    pub const POSITION_PPS: usize = 202;
    /// Offset of the NMEA sentence in a position packet.
    pub const POSITION_NMEA: usize = 206;
    /// Maximum length of the NMEA field in a position packet.
    pub const POSITION_NMEA_LEN: usize = 306;
}

#[inline]
pub(crate) fn u16_le(b: &[u8], at: usize) -> u16 {
    u16::from_le_bytes([b[at], b[at + 1]])
}

#[inline]
pub(crate) fn u32_le(b: &[u8], at: usize) -> u32 {
    u32::from_le_bytes([b[at], b[at + 1], b[at + 2], b[at + 3]])
}
