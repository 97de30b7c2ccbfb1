//! The data packet view: 12 blocks of 32 returns, a timestamp and two factory bytes.

use timebase::{SensorMicros, MICROS_PER_HOUR};

use super::layout::*;
use super::{u16_le, u32_le};
use crate::error::PacketError;

/// Which returns the sensor reports (factory byte at offset 1204).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize)]
pub enum ReturnMode {
    /// 0x37: the strongest return of each firing.
    Strongest,
    /// 0x38: the last (farthest) return of each firing.
    Last,
    /// 0x39: both; blocks come in pairs with the same azimuth (last, then strongest).
    Dual,
}

impl ReturnMode {
    /// The mode of a factory byte; an error for anything but 0x37, 0x38, 0x39.
    ///
    /// ```
    /// use lidarfuse_vlp16::raw::ReturnMode;
    /// assert_eq!(ReturnMode::new(0x39), Ok(ReturnMode::Dual));
    /// assert!(ReturnMode::new(0x00).is_err());
    /// ```
    pub fn new(byte: u8) -> Result<Self, PacketError> {
        match byte {
            0x37 => Ok(ReturnMode::Strongest),
            0x38 => Ok(ReturnMode::Last),
            0x39 => Ok(ReturnMode::Dual),
            b => Err(PacketError::ReturnMode(b)),
        }
    }

    /// The factory byte of this mode.
    pub fn byte(self) -> u8 {
        match self {
            ReturnMode::Strongest => 0x37,
            ReturnMode::Last => 0x38,
            ReturnMode::Dual => 0x39,
        }
    }

    /// Blocks per firing: 2 in dual mode (the same firing reported twice), else 1.
    pub fn blocks_per_firing(self) -> usize {
        if self == ReturnMode::Dual {
            2
        } else {
            1
        }
    }
}

/// A validated view of one 1206-byte data packet.
#[derive(Clone, Copy, Debug)]
pub struct DataPacket<'a> {
    bytes: &'a [u8; DATA_PACKET_LEN],
}

impl<'a> DataPacket<'a> {
    /// Checks the length, every block flag and azimuth, the timestamp and the return mode.
    ///
    /// ```
    /// let mut payload = [0u8; 1206];
    /// assert!(lidarfuse_vlp16::raw::DataPacket::new(&payload).is_err()); // no block flags
    /// for b in 0..12 { payload[b * 100] = 0xFF; payload[b * 100 + 1] = 0xEE; }
    /// payload[1204] = 0x37;
    /// payload[1205] = 0x22;
    /// let p = lidarfuse_vlp16::raw::DataPacket::new(&payload).unwrap();
    /// assert_eq!(p.product_id(), 0x22);
    /// ```
    pub fn new(payload: &'a [u8]) -> Result<Self, PacketError> {
        let bytes: &[u8; DATA_PACKET_LEN] =
            payload.try_into().map_err(|_| PacketError::Length {
                len: payload.len(),
                expected: DATA_PACKET_LEN,
            })?;
        for block in 0..BLOCKS {
            let flag = u16_le(bytes, block * BLOCK_LEN);
            if flag != BLOCK_FLAG {
                return Err(PacketError::BlockFlag { block, flag });
            }
            let azimuth_cdeg = u16_le(bytes, block * BLOCK_LEN + BLOCK_AZIMUTH);
            if azimuth_cdeg > 36000 {
                return Err(PacketError::Azimuth {
                    block,
                    azimuth_cdeg,
                });
            }
        }
        let ts = u32_le(bytes, TIMESTAMP);
        if ts >= MICROS_PER_HOUR {
            return Err(PacketError::Timestamp(ts));
        }
        ReturnMode::new(bytes[RETURN_MODE])?;
        Ok(DataPacket { bytes })
    }

    /// The raw payload.
    pub fn bytes(&self) -> &'a [u8; DATA_PACKET_LEN] {
        self.bytes
    }

    /// Block `i` (0..12).
    #[inline]
    pub fn block(&self, i: usize) -> Block<'a> {
        let start = i * BLOCK_LEN;
        Block {
            bytes: self.bytes[start..start + BLOCK_LEN]
                .try_into()
                .expect("block slice is 100 bytes"),
        }
    }

    /// Time of the first firing in the packet, microseconds past the hour (sensor clock).
    #[inline]
    pub fn timestamp(&self) -> SensorMicros {
        SensorMicros(u32_le(self.bytes, TIMESTAMP))
    }

    /// The return mode (validated in [`DataPacket::new`]).
    #[inline]
    pub fn return_mode(&self) -> ReturnMode {
        match self.bytes[RETURN_MODE] {
            0x38 => ReturnMode::Last,
            0x39 => ReturnMode::Dual,
            _ => ReturnMode::Strongest,
        }
    }

    /// The product-id factory byte (0x21 HDL-32E or early VLP-16, 0x22 VLP-16, 0x24 Puck Hi-Res,
    /// 0x28 VLP-32C).
    #[inline]
    pub fn product_id(&self) -> u8 {
        self.bytes[PRODUCT_ID]
    }
}

/// A view of one 100-byte data block.
#[derive(Clone, Copy, Debug)]
pub struct Block<'a> {
    bytes: &'a [u8; BLOCK_LEN],
}

impl<'a> Block<'a> {
    /// Encoder azimuth of the block's first firing, 0.01 degree, clockwise from +Y: 0..=36000,
    /// since real sensors occasionally send 36000 for 0 (seen in the VeloView VLP-16 and
    /// HDL-32E test captures).
    #[inline]
    pub fn azimuth_cdeg(&self) -> u16 {
        u16_le(self.bytes, BLOCK_AZIMUTH)
    }

    /// Distance of channel `c` (0..32) in sensor counts (2 mm on VLP-16/HDL-32E); 0 = no return.
    #[inline]
    pub fn distance_counts(&self, c: usize) -> u16 {
        u16_le(self.bytes, BLOCK_CHANNELS + c * CHANNEL_LEN)
    }

    /// Calibrated reflectivity of channel `c` (0..32): 0-100 diffuse, 101-255 retro-reflective.
    #[inline]
    pub fn reflectivity(&self, c: usize) -> u8 {
        self.bytes[BLOCK_CHANNELS + c * CHANNEL_LEN + 2]
    }

    /// The 96 channel bytes (distance u16 LE, reflectivity u8, 32 times).
    #[inline]
    pub fn channel_bytes(&self) -> &'a [u8; CHANNELS * CHANNEL_LEN] {
        self.bytes[BLOCK_CHANNELS..]
            .try_into()
            .expect("channel slice is 96 bytes")
    }
}
