//! From one data packet to points: azimuth interpolation, per-laser calibration and exact
//! firing times (the decoder's hot path).
//!
//! Per the VLP-16 manual (section 9.5), the azimuth of a firing is the block's encoder azimuth
//! plus the block-to-block azimuth step times the firing's share of the block duration. The
//! step of the last block of a packet is taken from the next packet's first block when the two
//! packets are consecutive, else from the previous block. Steps larger than
//! [`MAX_AZIMUTH_STEP_CDEG`] (a field-of-view-limited sensor jumping over its blind sector) are
//! replaced by the nearest plausible step.

use timebase::{GpsTime, SensorMicros, MICROS_PER_HOUR};

use crate::calibration::Calibration;
use crate::point::{Point, ReturnInfo, SensorFrame};
use crate::raw::{layout, DataPacket, ReturnMode};
use crate::Model;

/// The largest believable azimuth step between consecutive firings, 0.01 degree: 3 degrees,
/// four times the VLP-16's step at its fastest 1200 rpm.
pub const MAX_AZIMUTH_STEP_CDEG: u16 = 300;

const CDEG_TO_RAD: f64 = std::f64::consts::PI / 18_000.0;

/// Precomputed per-channel tables for decoding one sensor's packets.
#[derive(Clone, Debug)]
pub struct Geometry {
    model: Model,
    frame: SensorFrame,
    unit_m: f32,
    cos_vert: [f32; 32],
    sin_vert: [f32; 32],
    vert_off_m: [f32; 32],
    horiz_off_m: [f32; 32],
    dist_off_m: [f32; 32],
    channel_offset_ns: [u32; 32],
    laser_id: [u8; 32],
    by_step: StepTable,
}

/// For each azimuth step a block can have (0 to [`MAX_AZIMUTH_STEP_CDEG`], 0.01 degree) and
/// each channel: the sine and cosine of the channel's azimuth past the block's (its share of
/// the step plus its calibration offset, radians), and its share of the step in 0.01 degree.
/// Steps are whole 0.01 degrees and a spinning sensor shows two or three of them, so this is
/// the per-point trigonometry done once, with the same operations and so the same values.
#[derive(Clone)]
struct StepTable(Vec<[[f32; 3]; 32]>);

/// The sine and cosine of a block azimuth (0.01 degree), computed in f64, as f32.
fn block_sin_cos(az_cdeg: u16) -> [f32; 2] {
    let (s, c) = (f64::from(az_cdeg) * CDEG_TO_RAD).sin_cos();
    [s as f32, c as f32]
}

/// [`block_sin_cos`] of every whole 0.01 degree azimuth a block can report (0 to 35 999),
/// computed once per process.
fn block_trig() -> &'static [[f32; 2]] {
    static TABLE: std::sync::OnceLock<Vec<[f32; 2]>> = std::sync::OnceLock::new();
    TABLE.get_or_init(|| (0..36_000u16).map(block_sin_cos).collect())
}

impl std::fmt::Debug for StepTable {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "StepTable({} steps x 32 channels)", self.0.len())
    }
}

impl Geometry {
    /// Tables for `calibration`, emitting points in `frame`.
    ///
    /// ```
    /// use lidarfuse_vlp16::{Calibration, Geometry, Model, SensorFrame};
    /// let g = Geometry::new(&Calibration::factory(Model::Vlp16), SensorFrame::Velodyne);
    /// assert_eq!(g.model(), Model::Vlp16);
    /// ```
    pub fn new(calibration: &Calibration, frame: SensorFrame) -> Self {
        let model = calibration.model;
        let mut g = Geometry {
            model,
            frame,
            unit_m: calibration.distance_unit_m as f32,
            cos_vert: [0.0; 32],
            sin_vert: [0.0; 32],
            vert_off_m: [0.0; 32],
            horiz_off_m: [0.0; 32],
            dist_off_m: [0.0; 32],
            channel_offset_ns: [0; 32],
            laser_id: [0; 32],
            by_step: StepTable(Vec::new()),
        };
        // Share of the block's azimuth step at each channel's firing.
        let mut step_share = [0f32; 32];
        // Calibration azimuth offset of each channel, radians.
        let mut az_off_rad = [0f32; 32];
        // A calibration azimuth offset too large for the series expansion.
        let mut exact_trig = false;
        for c in 0..layout::CHANNELS {
            let l = model.laser_of_channel(c);
            let cal = calibration.lasers.get(l).copied().unwrap_or_default();
            g.cos_vert[c] = cal.vertical_rad.cos() as f32;
            g.sin_vert[c] = cal.vertical_rad.sin() as f32;
            g.vert_off_m[c] = cal.vertical_offset_m as f32;
            g.horiz_off_m[c] = cal.horizontal_offset_m as f32;
            g.dist_off_m[c] = cal.distance_offset_m as f32;
            az_off_rad[c] = cal.azimuth_offset_rad as f32;
            g.channel_offset_ns[c] = model.channel_offset_ns(c);
            step_share[c] = model.channel_offset_ns(c) as f32 / model.block_period_ns() as f32;
            g.laser_id[c] = l as u8;
            if cal.azimuth_offset_rad.abs() > 0.3 {
                exact_trig = true;
            }
        }
        g.by_step = StepTable(
            (0..=MAX_AZIMUTH_STEP_CDEG)
                .map(|step| {
                    let step_rad = (f64::from(step) * CDEG_TO_RAD) as f32;
                    let step_cdeg = f32::from(step);
                    std::array::from_fn(|c| {
                        let theta = step_rad * step_share[c] + az_off_rad[c];
                        let (sin_t, cos_t) = if exact_trig {
                            theta.sin_cos()
                        } else {
                            small_sin_cos(theta)
                        };
                        [sin_t, cos_t, step_cdeg * step_share[c]]
                    })
                })
                .collect(),
        );
        g
    }

    /// The model whose layout these tables follow.
    pub fn model(&self) -> Model {
        self.model
    }

    /// The output frame.
    pub fn frame(&self) -> SensorFrame {
        self.frame
    }

    /// The azimuth step (0.01 degree) used for each block of `packet`: to the next firing's
    /// block, across to `next_azimuth_cdeg` (the first block of the following packet) for the
    /// last firing, and implausible steps replaced (see the module docs).
    pub fn azimuth_steps(
        &self,
        packet: &DataPacket<'_>,
        next_azimuth_cdeg: Option<u16>,
    ) -> [u16; 12] {
        let per = packet.return_mode().blocks_per_firing();
        let az: [u16; 12] = std::array::from_fn(|i| packet.block(i).azimuth_cdeg());
        let diff = |a: u16, b: u16| ((b as i32 - a as i32).rem_euclid(36_000)) as u16;
        let mut step: [Option<u16>; 12] = [None; 12];
        for i in 0..12 {
            let s = if i + per < 12 {
                Some(diff(az[i], az[i + per]))
            } else {
                next_azimuth_cdeg.map(|n| diff(az[i], n))
            };
            step[i] = s.filter(|&s| s <= MAX_AZIMUTH_STEP_CDEG);
        }
        // Fill the gaps: the previous plausible step, else the next one, else zero.
        let mut out = [0u16; 12];
        let mut last: Option<u16> = None;
        for i in 0..12 {
            if step[i].is_some() {
                last = step[i];
            }
            out[i] = match step[i].or(last) {
                Some(s) => s,
                None => step[i..].iter().flatten().next().copied().unwrap_or(0),
            };
        }
        out
    }

    /// Decodes the returns of `packet` that `keep` accepts into `out` (appending), in block then
    /// channel order; pass `&mut |_| true` for every return. Filtering here runs while each point
    /// is in a register instead of as a pass over the sweep after.
    ///
    /// `packet_time` is the absolute time of the packet's timestamp; `next_azimuth_cdeg` is the
    /// first block azimuth of the next packet when it directly follows this one. `block_start`
    /// receives, for each block, the index in `out` of its first point, so callers can split
    /// sweeps between blocks; `block_last` receives each block's last return time, kept or not
    /// (`None` for a block without returns), so that a sweep's time span does not depend on the
    /// filter. Channels with distance 0 (no return) are skipped; in dual return
    /// mode a strongest echo equal to the last echo is emitted once, flagged identical.
    ///
    /// ```
    /// use lidarfuse_vlp16::{Calibration, Geometry, Model, SensorFrame};
    /// let mut payload = [0u8; 1206];
    /// for b in 0..12 {
    ///     payload[b * 100..b * 100 + 2].copy_from_slice(&[0xFF, 0xEE]);
    ///     payload[b * 100 + 2..b * 100 + 4].copy_from_slice(&(9000u16 + 40 * b as u16).to_le_bytes());
    /// }
    /// // Block 0, channel 1 (laser 1, +1 degree): 5000 counts = 10 m.
    /// payload[4 + 3..4 + 5].copy_from_slice(&5000u16.to_le_bytes());
    /// payload[1204] = 0x37;
    /// payload[1205] = 0x22;
    /// let packet = lidarfuse_vlp16::raw::DataPacket::new(&payload).unwrap();
    /// let mut cal = Calibration::factory(Model::Vlp16);
    /// cal.lasers[1].vertical_offset_m = 0.0;
    /// let g = Geometry::new(&cal, SensorFrame::Velodyne);
    /// let (mut pts, mut starts, mut last) = (Vec::new(), [0; 12], [None; 12]);
    /// let t0 = timebase::GpsTime::from_nanos(0);
    /// g.decode(&packet, t0, None, &mut pts, &mut starts, &mut last, &mut |_| true);
    /// assert_eq!(pts.len(), 1);
    /// // Azimuth 90 degrees plus 2.304/110.592 of the 0.4 degree step: nearly along +X.
    /// let az = (90.0f64 + 0.4 * 2.304 / 110.592).to_radians();
    /// assert!((pts[0].x_m as f64 - 10.0 * 1f64.to_radians().cos() * az.sin()).abs() < 1e-5);
    /// assert!((pts[0].z_m as f64 - 10.0 * 1f64.to_radians().sin()).abs() < 1e-5);
    /// assert_eq!(pts[0].time.as_nanos(), 2_304);
    /// // Through a filter that drops it, the block still reports its last return's time.
    /// let mut kept = Vec::new();
    /// g.decode(&packet, t0, None, &mut kept, &mut starts, &mut last, &mut |_| false);
    /// assert!(kept.is_empty());
    /// assert_eq!(last[0].unwrap().as_nanos(), 2_304);
    /// ```
    #[allow(clippy::too_many_arguments)]
    #[inline]
    pub fn decode(
        &self,
        packet: &DataPacket<'_>,
        packet_time: GpsTime,
        next_azimuth_cdeg: Option<u16>,
        out: &mut Vec<Point>,
        block_start: &mut [usize; 12],
        block_last: &mut [Option<GpsTime>; 12],
        keep: &mut impl FnMut(&Point) -> bool,
    ) {
        let mode = packet.return_mode();
        let per = mode.blocks_per_firing();
        let steps = self.azimuth_steps(packet, next_azimuth_cdeg);
        let packet_us = packet.timestamp().0;
        let block_ns = self.model.block_period_ns();
        out.reserve(layout::BLOCKS * layout::CHANNELS);
        let trig = block_trig();
        for (b, (start, last)) in block_start.iter_mut().zip(block_last).enumerate() {
            *start = out.len();
            *last = None;
            let block = packet.block(b);
            let az_cdeg = block.azimuth_cdeg();
            // Past 359.99 degrees (a damaged azimuth), decoded as it reads.
            let [sin_b, cos_b] = trig
                .get(usize::from(az_cdeg))
                .copied()
                .unwrap_or_else(|| block_sin_cos(az_cdeg));
            // Steps are at most MAX_AZIMUTH_STEP_CDEG (`azimuth_steps`).
            let by_channel = &self.by_step.0[usize::from(steps[b])];
            let firing_ns = (b / per) as u32 * block_ns;
            let ch = block.channel_bytes();
            // Dual mode: blocks 2k (last echo) and 2k+1 (strongest echo) share a firing.
            let partner = match mode {
                ReturnMode::Dual => Some(packet.block(b ^ 1).channel_bytes()),
                _ => None,
            };
            for (c, &[sin_t, cos_t, share_cdeg]) in by_channel.iter().enumerate() {
                let o = c * layout::CHANNEL_LEN;
                let counts = u16::from_le_bytes([ch[o], ch[o + 1]]);
                if counts == 0 {
                    continue;
                }
                let ret = match partner {
                    None if mode == ReturnMode::Last => ReturnInfo::new(1, 1, false, true),
                    None => ReturnInfo::new(1, 1, true, false),
                    Some(p) => {
                        let other = u16::from_le_bytes([p[o], p[o + 1]]);
                        let is_last_block = b % 2 == 0;
                        if other == counts && p[o + 2] == ch[o + 2] {
                            if !is_last_block {
                                continue;
                            }
                            ReturnInfo::identical()
                        } else if other == 0 {
                            ReturnInfo::new(1, 1, !is_last_block, is_last_block)
                        } else {
                            let nearer = counts < other;
                            ReturnInfo::new(
                                if nearer { 1 } else { 2 },
                                2,
                                !is_last_block,
                                is_last_block,
                            )
                        }
                    }
                };
                let sin_a = sin_b * cos_t + cos_b * sin_t;
                let cos_a = cos_b * cos_t - sin_b * sin_t;
                let r = f32::from(counts) * self.unit_m + self.dist_off_m[c];
                let xy = r * self.cos_vert[c] - self.vert_off_m[c] * self.sin_vert[c];
                let xv = xy * sin_a - self.horiz_off_m[c] * cos_a;
                let yv = xy * cos_a + self.horiz_off_m[c] * sin_a;
                let z = r * self.sin_vert[c] + self.vert_off_m[c] * self.cos_vert[c];
                let (x, y) = match self.frame {
                    SensorFrame::Velodyne => (xv, yv),
                    SensorFrame::Ros => (yv, -xv),
                };
                let offset_ns = firing_ns + self.channel_offset_ns[c];
                let micros = packet_us + offset_ns / 1000;
                let azimuth = (f32::from(az_cdeg) + share_cdeg) as u32;
                let p = Point {
                    x_m: x,
                    y_m: y,
                    z_m: z,
                    time: packet_time.add_nanos(i64::from(offset_ns)),
                    sensor_micros: SensorMicros(micros % MICROS_PER_HOUR),
                    azimuth_cdeg: (azimuth % 36_000) as u16,
                    intensity: ch[o + 2],
                    laser_id: self.laser_id[c],
                    ret,
                };
                *last = Some(p.time);
                if keep(&p) {
                    out.push(p);
                }
            }
        }
    }
}

/// sin and cos of a small angle (|x| < 0.3 rad) by their Taylor series; the error is below
/// 1e-9, far under f32 resolution.
#[inline(always)]
fn small_sin_cos(x: f32) -> (f32, f32) {
    let x2 = x * x;
    let s = x * (1.0 - x2 * (1.0 / 6.0 - x2 * (1.0 / 120.0 - x2 * (1.0 / 5040.0))));
    let c = 1.0 - x2 * (0.5 - x2 * (1.0 / 24.0 - x2 * (1.0 / 720.0)));
    (s, c)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn series_matches_libm() {
        for k in -300..=300 {
            let x = k as f32 * 0.001;
            let (s, c) = small_sin_cos(x);
            assert!(
                (s - x.sin()).abs() < 2e-7 && (c - x.cos()).abs() < 2e-7,
                "{x}"
            );
        }
    }
}
