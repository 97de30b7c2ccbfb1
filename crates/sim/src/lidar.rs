//! The simulated VLP-16: every laser fired at its exact time (VLP-16 manual, section 9: 16
//! lasers 2.304 µs apart, two 55.296 µs firing sequences per data block, twelve blocks per
//! packet), cast from the sensor's pose at that instant into the scene, with range noise, the
//! 2 mm distance quantum and no return beyond range or into the sky; encoded into data packets
//! with the decoder's own layout table.
//!
//! Sensor frame (Velodyne manual): x right, y forward, z up. A laser at vertical angle `ω`
//! fired at azimuth `α` (clockwise from +y) points along `(cos ω sin α, cos ω cos α, sin ω)`
//! and starts from its vertical offset `vo` along `(-sin ω sin α, -sin ω cos α, cos ω)`
//! (manual, table 9-1). A block's lasers fire at azimuths interpolated between its reported
//! azimuth and the next block's, in proportion to their firing time: the sensor reports
//! quantised block azimuths, and the lasers point where interpolation says.

use nalgebra::{UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};
use vlp16::raw::layout;
use vlp16::Model;

use crate::mount::Mount;
use crate::path::{Path, Pose};
use crate::rng::Rng;
use crate::scene::{Hit, Scene};

/// VLP-16 distance quantum, metres (manual: 2 mm).
const DISTANCE_UNIT_M: f64 = 0.002;
/// Nanoseconds of one data block (two firing sequences).
const BLOCK_NS: i64 = 110_592;
/// Return mode bytes (manual, table 9-2) and the VLP-16 product id.
const MODE_STRONGEST: u8 = 0x37;
const MODE_DUAL: u8 = 0x39;
const PRODUCT_VLP16: u8 = 0x22;

/// How the simulated sensor behaves.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LidarOptions {
    /// Rotation rate, revolutions per minute (300..1200; 600 is 10 Hz).
    pub rpm: f64,
    /// Azimuth at the start, degrees.
    pub start_azimuth_deg: f64,
    /// One-sigma range noise, metres (0 for exact ranges).
    pub range_noise_m: f64,
    /// Farthest return, metres (manual: 100 m).
    pub max_range_m: f64,
    /// Nearest return, metres.
    pub min_range_m: f64,
    /// Dual return mode: each firing written twice (last and strongest echo; one surface gives
    /// identical echoes).
    pub dual_return: bool,
    /// Share of data packets lost, 0..1.
    pub packet_loss: f64,
    /// The person pushing the cart, moving with it: `None` for none.
    pub operator: Option<Operator>,
}

/// A box riding with the vehicle (the person pushing the cart), in the vehicle frame (x right,
/// y forward, z up), metres. Its returns belong to no scene primitive.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Operator {
    /// Lowest corner.
    pub min_m: [f64; 3],
    /// Highest corner.
    pub max_m: [f64; 3],
    /// Reflectivity the sensor reports for it.
    pub reflectivity: u8,
}

impl Default for Operator {
    /// A person 0.5 m wide, 0.35 m deep and 1.8 m tall, a metre behind the LiDAR.
    fn default() -> Self {
        Operator {
            min_m: [-0.25, -1.175, 0.0],
            max_m: [0.25, -0.825, 1.8],
            reflectivity: 30,
        }
    }
}

impl Operator {
    /// Entry distance of a vehicle-frame ray into the box.
    fn intersect(&self, o: Vector3<f64>, d: Vector3<f64>) -> Option<f64> {
        let (mut t0, mut t1) = (1e-9f64, f64::INFINITY);
        for i in 0..3 {
            if d[i].abs() < 1e-15 {
                if o[i] < self.min_m[i] || o[i] > self.max_m[i] {
                    return None;
                }
                continue;
            }
            let (a, b) = ((self.min_m[i] - o[i]) / d[i], (self.max_m[i] - o[i]) / d[i]);
            t0 = t0.max(a.min(b));
            t1 = t1.min(a.max(b));
        }
        (t0 <= t1).then_some(t0)
    }
}

/// The primitive index [`Return::primitive`] gives the operator's returns.
pub const OPERATOR: usize = usize::MAX;

impl Default for LidarOptions {
    fn default() -> Self {
        LidarOptions {
            rpm: 600.0,
            start_azimuth_deg: 0.0,
            range_noise_m: 0.01,
            max_range_m: 100.0,
            min_range_m: 0.4,
            dual_return: false,
            packet_loss: 0.0,
            operator: Some(Operator::default()),
        }
    }
}

/// One return as the simulator meant it: for tests and the truth.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Return {
    /// Firing time, nanoseconds from the start of the drive.
    pub time_ns: i64,
    /// Laser id 0..16.
    pub laser: u8,
    /// The point the packet encodes (quantised range), sensor frame, metres.
    pub sensor_m: [f64; 3],
    /// The exact surface point hit, ENU metres.
    pub world_m: [f64; 3],
    /// Index of the primitive hit ([`OPERATOR`] for the operator).
    pub primitive: usize,
}

/// The simulated sensor on its drive.
pub struct Lidar<'a> {
    scene: &'a Scene,
    path: &'a Path,
    mount: &'a Mount,
    opts: LidarOptions,
    seed: u64,
    vertical: [(f64, f64, f64); 16],
}

impl<'a> Lidar<'a> {
    /// The sensor of `mount` riding `path` through `scene`, drawing noise from `seed`.
    pub fn new(
        scene: &'a Scene,
        path: &'a Path,
        mount: &'a Mount,
        opts: LidarOptions,
        seed: u64,
    ) -> Lidar<'a> {
        let model = Model::Vlp16;
        let vertical = std::array::from_fn(|l| {
            let w = model.vertical_deg()[l].to_radians();
            (w.sin(), w.cos(), model.vertical_offset_mm(l) / 1000.0)
        });
        Lidar {
            scene,
            path,
            mount,
            opts,
            seed,
            vertical,
        }
    }

    /// Rotation rate, revolutions per minute.
    pub fn rpm(&self) -> f64 {
        self.opts.rpm
    }

    /// Nanoseconds between packets.
    pub fn packet_period_ns(&self) -> i64 {
        if self.opts.dual_return {
            6 * BLOCK_NS
        } else {
            12 * BLOCK_NS
        }
    }

    /// Packets in the drive.
    pub fn packet_count(&self) -> u64 {
        ((self.path.duration_s() * 1e9) as i64 / self.packet_period_ns()).max(0) as u64
    }

    /// Whether packet `k` is lost (seeded).
    pub fn lost(&self, k: u64) -> bool {
        self.opts.packet_loss > 0.0
            && Rng::keyed(self.seed ^ 0x1055, k).uniform() < self.opts.packet_loss
    }

    /// Start time of packet `k`, nanoseconds from the start of the drive.
    pub fn packet_time_ns(&self, k: u64) -> i64 {
        k as i64 * self.packet_period_ns()
    }

    /// Reported block azimuth at `t_ns`, 0.01 degree.
    fn azimuth_cdeg(&self, t_ns: i64) -> u16 {
        let deg = self.opts.start_azimuth_deg + 360.0 * self.opts.rpm / 60.0 * t_ns as f64 * 1e-9;
        ((deg * 100.0).round() as i64).rem_euclid(36_000) as u16
    }

    /// The sensor's pose (sensor-to-ENU rotation and origin) at `t_s`.
    fn sensor_pose(&self, pose: &Pose) -> (UnitQuaternion<f64>, Vector3<f64>) {
        let r = pose.rotation * self.mount.sensor_rotation();
        let o = pose.position_m + pose.rotation * self.mount.lidar();
        (UnitQuaternion::from_rotation_matrix(&r), o)
    }

    /// Encodes data packet `k` into `out` (1206 bytes) with its sensor timestamp
    /// `timestamp_us` (µs past the hour), appending what each channel returned to `returns`.
    pub fn data_packet(
        &self,
        k: u64,
        timestamp_us: u32,
        out: &mut [u8; layout::DATA_PACKET_LEN],
        mut returns: Option<&mut Vec<Return>>,
    ) {
        let t0 = self.packet_time_ns(k);
        let per = if self.opts.dual_return { 2 } else { 1 };
        let mut rng = Rng::keyed(self.seed, k);
        out.fill(0);
        let firings = layout::BLOCKS / per;
        for f in 0..firings {
            let tb = t0 + f as i64 * BLOCK_NS;
            let az_q = self.azimuth_cdeg(tb);
            let step = (i64::from(self.azimuth_cdeg(tb + BLOCK_NS)) - i64::from(az_q))
                .rem_euclid(36_000) as f64;
            // Exact poses at the block's start and end; between them the motion over 110 µs is
            // linear to well under a micrometre.
            let pa = self.path.pose(self.scene, tb as f64 * 1e-9);
            let pb = self.path.pose(self.scene, (tb + BLOCK_NS) as f64 * 1e-9);
            let (qa, oa) = self.sensor_pose(&pa);
            let (qb, ob) = self.sensor_pose(&pb);
            // The vehicle at the block start, for the operator, who moves with it (over 110 µs
            // the difference is far below the 2 mm quantum).
            let veh_inv = UnitQuaternion::from_rotation_matrix(&pa.rotation).inverse();
            let veh_o = pa.position_m;
            let mut counts = [0u16; layout::CHANNELS];
            let mut refl = [0u8; layout::CHANNELS];
            for (c, (count, r)) in counts.iter_mut().zip(refl.iter_mut()).enumerate() {
                let laser = c % 16;
                let off_ns = Model::Vlp16.channel_offset_ns(c) as i64;
                let w = off_ns as f64 / BLOCK_NS as f64;
                let alpha = ((f64::from(az_q) + step * w) / 100.0).to_radians();
                let (sa, ca) = alpha.sin_cos();
                let (sw, cw, vo) = self.vertical[laser];
                let dir = Vector3::new(cw * sa, cw * ca, sw);
                let offset = Vector3::new(-vo * sw * sa, -vo * sw * ca, vo * cw);
                let q = qa.slerp(&qb, w);
                let o = oa + (ob - oa) * w;
                let (wo, wd) = (o + q * offset, q * dir);
                let scene_hit = self.scene.intersect(wo.into(), wd.into());
                let op_hit = self.opts.operator.and_then(|op| {
                    let (lo, ld) = (veh_inv * (wo - veh_o), veh_inv * wd);
                    op.intersect(lo, ld).map(|t| Hit {
                        range_m: t,
                        primitive: OPERATOR,
                    })
                });
                let hit = match (scene_hit, op_hit) {
                    (Some(s), Some(o)) => {
                        if o.range_m < s.range_m {
                            o
                        } else {
                            s
                        }
                    }
                    (s, o) => match s.or(o) {
                        Some(h) => h,
                        None => continue,
                    },
                };
                let noisy = hit.range_m + self.opts.range_noise_m * rng.normal();
                if !(self.opts.min_range_m..=self.opts.max_range_m).contains(&noisy) {
                    continue;
                }
                let n = (noisy / DISTANCE_UNIT_M).round();
                if !(1.0..=65_535.0).contains(&n) {
                    continue;
                }
                *count = n as u16;
                *r = match hit.primitive {
                    OPERATOR => self.opts.operator.map_or(0, |o| o.reflectivity),
                    p => self.scene.file.primitives[p].reflectivity,
                };
                if let Some(v) = returns.as_deref_mut() {
                    let s = dir * (n * DISTANCE_UNIT_M) + offset;
                    let world = wo + wd * hit.range_m;
                    v.push(Return {
                        time_ns: tb + off_ns,
                        laser: laser as u8,
                        sensor_m: s.into(),
                        world_m: world.into(),
                        primitive: hit.primitive,
                    });
                }
            }
            for copy in 0..per {
                let b = f * per + copy;
                let base = b * layout::BLOCK_LEN;
                out[base..base + 2].copy_from_slice(&layout::BLOCK_FLAG.to_le_bytes());
                out[base + layout::BLOCK_AZIMUTH..base + layout::BLOCK_AZIMUTH + 2]
                    .copy_from_slice(&az_q.to_le_bytes());
                for c in 0..layout::CHANNELS {
                    let o = base + layout::BLOCK_CHANNELS + c * layout::CHANNEL_LEN;
                    out[o..o + 2].copy_from_slice(&counts[c].to_le_bytes());
                    out[o + 2] = refl[c];
                }
            }
        }
        out[layout::TIMESTAMP..layout::TIMESTAMP + 4].copy_from_slice(&timestamp_us.to_le_bytes());
        out[layout::RETURN_MODE] = if self.opts.dual_return {
            MODE_DUAL
        } else {
            MODE_STRONGEST
        };
        out[layout::PRODUCT_ID] = PRODUCT_VLP16;
    }
}
