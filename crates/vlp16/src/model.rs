//! Sensor models: laser tables and firing timing from the Velodyne manuals.
//!
//! Each model fixes how the 32 channels of a block map to lasers, when each laser fires
//! relative to the packet timestamp, and the factory laser angles. A [`crate::Calibration`]
//! built from a model can then be overridden by a VeloView XML file.

use crate::raw::ReturnMode;

/// A Velodyne sensor model; in JSON by its `--model` name ([`Model::name`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Model {
    /// VLP-16 / Puck LITE (product id 0x22; 0x21 on early firmware): 16 lasers, +-15 degrees.
    Vlp16,
    /// Puck Hi-Res (0x24): 16 lasers, +-10 degrees, VLP-16 timing.
    PuckHiRes,
    /// HDL-32E (0x21): 32 lasers, -30.67..+10.67 degrees, one laser every 1.152 us.
    Hdl32e,
    /// VLP-32C (0x28): 32 lasers in 16 simultaneous pairs, -25..+15 degrees.
    Vlp32c,
}

/// VLP-16 manual, table 9-1: vertical angle by laser id, degrees.
const VLP16_VERTICAL_DEG: [f64; 16] = [
    -15.0, 1.0, -13.0, 3.0, -11.0, 5.0, -9.0, 7.0, -7.0, 9.0, -5.0, 11.0, -3.0, 13.0, -1.0, 15.0,
];
/// VLP-16 manual, table 9-1: vertical offset correction by laser id, millimetres.
const VLP16_VERTICAL_OFFSET_MM: [f64; 16] = [
    11.2, -0.7, 9.7, -2.2, 8.1, -3.7, 6.6, -5.1, 5.1, -6.6, 3.7, -8.1, 2.2, -9.7, 0.7, -11.2,
];
/// Puck Hi-Res manual, table 9-1: vertical angle by laser id, degrees.
const HIRES_VERTICAL_DEG: [f64; 16] = [
    -10.0, 0.67, -8.67, 2.0, -7.33, 3.33, -6.0, 4.67, -4.67, 6.0, -3.33, 7.33, -2.0, 8.67, -0.67,
    10.0,
];
/// Puck Hi-Res manual, table 9-1: vertical offset correction by laser id, millimetres.
const HIRES_VERTICAL_OFFSET_MM: [f64; 16] = [
    7.4, -0.9, 6.5, -1.8, 5.5, -2.7, 4.6, -3.7, 3.7, -4.6, 2.7, -5.5, 1.8, -6.5, 0.9, -7.4,
];
/// HDL-32E manual, appendix: vertical angle by laser id, degrees.
const HDL32E_VERTICAL_DEG: [f64; 32] = [
    -30.67, -9.33, -29.33, -8.0, -28.0, -6.67, -26.67, -5.33, -25.33, -4.0, -24.0, -2.67, -22.67,
    -1.33, -21.33, 0.0, -20.0, 1.33, -18.67, 2.67, -17.33, 4.0, -16.0, 5.33, -14.67, 6.67, -13.33,
    8.0, -12.0, 9.33, -10.67, 10.67,
];
/// VLP-32C manual, table 9-1: vertical angle by laser id, degrees.
const VLP32C_VERTICAL_DEG: [f64; 32] = [
    -25.0, -1.0, -1.667, -15.639, -11.31, 0.0, -0.667, -8.843, -7.254, 0.333, -0.333, -6.148,
    -5.333, 1.333, 0.667, -4.0, -4.667, 1.667, 1.0, -3.667, -3.333, 3.333, 2.333, -2.667, -3.0,
    7.0, 4.667, -2.333, -2.0, 15.0, 10.333, -1.333,
];
/// VLP-32C manual, table 9-1: azimuth offset by laser id, degrees (added to the encoder angle).
const VLP32C_AZIMUTH_OFFSET_DEG: [f64; 32] = [
    1.4, -4.2, 1.4, -1.4, 1.4, -1.4, 4.2, -1.4, 1.4, -4.2, 1.4, -1.4, 4.2, -1.4, 4.2, -1.4, 1.4,
    -4.2, 1.4, -4.2, 4.2, -1.4, 1.4, -1.4, 1.4, -1.4, 1.4, -4.2, 4.2, -1.4, 1.4, -1.4,
];

impl Model {
    /// Every supported model.
    pub const ALL: [Model; 4] = [Model::Vlp16, Model::PuckHiRes, Model::Hdl32e, Model::Vlp32c];

    /// The model a product-id byte names; 0x21 is HDL-32E here ([`crate::SweepReader`] tells the
    /// early-firmware VLP-16 that also reports it apart by its packet timing).
    ///
    /// ```
    /// assert_eq!(lidarfuse_vlp16::Model::from_product_id(0x28), Some(lidarfuse_vlp16::Model::Vlp32c));
    /// assert_eq!(lidarfuse_vlp16::Model::from_product_id(0x99), None);
    /// ```
    pub fn from_product_id(id: u8) -> Option<Model> {
        match id {
            0x21 => Some(Model::Hdl32e),
            0x22 => Some(Model::Vlp16),
            0x24 => Some(Model::PuckHiRes),
            0x28 => Some(Model::Vlp32c),
            _ => None,
        }
    }

    /// The short name used on the command line (`vlp16`, `puck-hi-res`, `hdl32e`, `vlp32c`).
    pub fn name(self) -> &'static str {
        match self {
            Model::Vlp16 => "vlp16",
            Model::PuckHiRes => "puck-hi-res",
            Model::Hdl32e => "hdl32e",
            Model::Vlp32c => "vlp32c",
        }
    }

    /// Parses [`Model::name`] (case-insensitive, `-`/`_` optional).
    ///
    /// ```
    /// assert_eq!("VLP-16".parse::<lidarfuse_vlp16::Model>(), Ok(lidarfuse_vlp16::Model::Vlp16));
    /// ```
    pub fn from_name(s: &str) -> Option<Model> {
        let k: String = s
            .chars()
            .filter(|c| c.is_ascii_alphanumeric())
            .map(|c| c.to_ascii_lowercase())
            .collect();
        match k.as_str() {
            "vlp16" | "pucklite" | "puck" => Some(Model::Vlp16),
            "puckhires" | "hires" | "vlp16hires" => Some(Model::PuckHiRes),
            "hdl32e" | "hdl32" => Some(Model::Hdl32e),
            "vlp32c" | "vlp32" => Some(Model::Vlp32c),
            _ => None,
        }
    }

    /// Number of lasers.
    pub fn lasers(self) -> usize {
        match self {
            Model::Vlp16 | Model::PuckHiRes => 16,
            Model::Hdl32e | Model::Vlp32c => 32,
        }
    }

    /// Distance unit of the wire counts, metres (2 mm; 4 mm on the VLP-32C, whose manual
    /// reports distance in 4 mm granularity).
    pub fn distance_unit_m(self) -> f64 {
        match self {
            Model::Vlp32c => 0.004,
            _ => 0.002,
        }
    }

    /// Firing sequences per block: two on the 16-laser models (channels 16..32 are the second
    /// sequence), one otherwise.
    pub fn sequences_per_block(self) -> usize {
        match self {
            Model::Vlp16 | Model::PuckHiRes => 2,
            Model::Hdl32e | Model::Vlp32c => 1,
        }
    }

    /// Laser id of channel `c` (0..32) of a block.
    pub fn laser_of_channel(self, c: usize) -> usize {
        c % self.lasers()
    }

    /// Duration of one block's firings in nanoseconds: 110 592 ns (2 x 55.296 us) on the
    /// 16-laser models, 46 080 ns on the HDL-32E, 55 296 ns on the VLP-32C.
    pub fn block_period_ns(self) -> u32 {
        match self {
            Model::Vlp16 | Model::PuckHiRes => 110_592,
            Model::Hdl32e => 46_080,
            Model::Vlp32c => 55_296,
        }
    }

    /// Firing time of channel `c` after the start of its block, nanoseconds (manuals: VLP-16
    /// lasers 2.304 us apart in 55.296 us sequences; HDL-32E 1.152 us apart; VLP-32C pairs
    /// 2.304 us apart).
    pub fn channel_offset_ns(self, c: usize) -> u32 {
        let c = c as u32;
        match self {
            Model::Vlp16 | Model::PuckHiRes => (c / 16) * 55_296 + (c % 16) * 2_304,
            Model::Hdl32e => c * 1_152,
            Model::Vlp32c => (c / 2) * 2_304,
        }
    }

    /// Time from one packet's timestamp to the next packet's, nanoseconds, in `mode`.
    ///
    /// ```
    /// use lidarfuse_vlp16::{Model, raw::ReturnMode};
    /// assert_eq!(Model::Vlp16.packet_period_ns(ReturnMode::Strongest), 1_327_104);
    /// assert_eq!(Model::Hdl32e.packet_period_ns(ReturnMode::Strongest), 552_960);
    /// ```
    pub fn packet_period_ns(self, mode: ReturnMode) -> u32 {
        self.block_period_ns() * (12 / mode.blocks_per_firing()) as u32
    }

    /// Factory vertical angles, degrees, by laser id.
    pub fn vertical_deg(self) -> &'static [f64] {
        match self {
            Model::Vlp16 => &VLP16_VERTICAL_DEG,
            Model::PuckHiRes => &HIRES_VERTICAL_DEG,
            Model::Hdl32e => &HDL32E_VERTICAL_DEG,
            Model::Vlp32c => &VLP32C_VERTICAL_DEG,
        }
    }

    /// Factory vertical offset corrections, millimetres, by laser id (zero where the manual
    /// gives none).
    pub fn vertical_offset_mm(self, laser: usize) -> f64 {
        match self {
            Model::Vlp16 => VLP16_VERTICAL_OFFSET_MM[laser],
            Model::PuckHiRes => HIRES_VERTICAL_OFFSET_MM[laser],
            _ => 0.0,
        }
    }

    /// Factory azimuth offsets, degrees, by laser id (added to the encoder azimuth).
    pub fn azimuth_offset_deg(self, laser: usize) -> f64 {
        match self {
            Model::Vlp32c => VLP32C_AZIMUTH_OFFSET_DEG[laser],
            _ => 0.0,
        }
    }
}

impl std::fmt::Display for Model {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Model::Vlp16 => "VLP-16",
            Model::PuckHiRes => "Puck Hi-Res",
            Model::Hdl32e => "HDL-32E",
            Model::Vlp32c => "VLP-32C",
        })
    }
}

impl std::str::FromStr for Model {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        Model::from_name(s).ok_or_else(|| {
            format!("unknown sensor model '{s}' (expected vlp16, puck-hi-res, hdl32e or vlp32c)")
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// JSON names a model as the `--model` flag does, and the flag reads it back.
    #[test]
    fn json_names_are_flag_names() {
        for m in Model::ALL {
            let json = serde_json::to_string(&m).unwrap();
            assert_eq!(json, format!("\"{}\"", m.name()));
            assert_eq!(Model::from_name(m.name()), Some(m));
        }
    }

    #[test]
    fn timing_tables_fit_their_blocks() {
        for m in Model::ALL {
            let last = m.channel_offset_ns(31);
            assert!(last < m.block_period_ns(), "{m}");
            assert_eq!(m.vertical_deg().len(), m.lasers());
        }
        // VLP-16 manual: the 16th laser of the second sequence fires 55.296 + 15 x 2.304 us in.
        assert_eq!(Model::Vlp16.channel_offset_ns(31), 55_296 + 15 * 2_304);
    }
}
