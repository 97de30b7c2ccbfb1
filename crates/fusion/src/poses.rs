//! The LiDAR's pose at every sweep: each sweep registered against the local map (LiDAR
//! odometry, [`crate::register`]), then the GNSS, the odometry and the ground solved together
//! ([`crate::estimator`]). The result, [`PoseTrack`], places every point of the second pass.
//!
//! The first pass reads the capture once (every third point): per sweep, its ground tilt
//! ([`crate::level`]), the seed pose from the GNSS trajectory, the track attitude and that
//! tilt, and its points thinned to one per 25 cm cube (one per 50 cm cube of those
//! registered). The sweep is then predicted from the last one (the trajectory's motion, with
//! the odometry's own turn rate), deskewed at that rate, registered against the map of the
//! sweeps before it and added to it. Sweeps are prepared in parallel, a batch ahead, and
//! registered in capture order, so the result does not depend on the thread count. What is
//! kept per sweep is a pose and a few factors, never its points: memory is a few hundred bytes
//! a sweep.

use std::sync::mpsc::sync_channel;

use gnss::Trajectory;
use nalgebra::{Matrix3, Matrix6, Rotation3, Vector3, Vector6};
use rayon::prelude::*;
use rustc_hash::FxHashSet;
use serde::{Deserialize, Serialize};
use timebase::GpsTime;
use vlp16::Sweep;

use crate::config::PipelineConfig;
use crate::estimator::{
    self, GnssFactor, GravityFactor, HeadingFactor, Knot, Problem, RelativeFactor,
};
use crate::level::{ground_tilt, Tilt};
use crate::local_map::LocalMap;
use crate::loops::{Loops, Seen};
use crate::place::Placer;
use crate::pose::Pose;
use crate::register::register;
use crate::source::SweepSource;
use crate::time_sync::LidarClock;
use crate::track::PoseTrack;
use crate::voxel::VoxelKey;
use crate::{Error, Result};

/// Every how many points the first pass decodes into its sweeps.
const POINT_STRIDE: u32 = 3;

/// Horizontal distance from the sensor of the points registered, metres: beyond the cart and
/// the people pushing it (olp's 2 m column), within the range where a VLP-16's rings are
/// still close enough to make surfaces.
const RANGE_M: [f64; 2] = [3.0, 60.0];

/// Side of the cubes a sweep's points are thinned to for the map (one point each), metres.
const THIN_CUBE_M: f64 = 0.25;

/// Side of the cubes of the points registered (one each), metres: about 2200 a sweep on a
/// street (one per 1 m cube halved the time and lost a centimetre in the woodland).
const REGISTER_CUBE_M: f64 = 0.5;

/// Sweeps decoded and prepared together.
const BATCH: usize = 16;

/// How far the odometry's relative pose over one step is doubted, in multiples of its
/// registration's own covariance: a share per step and a share per metre travelled.
/// Consecutive sweeps are registered on one local map and share its error, so the odometry's
/// error does not add up step by step: measured against the truth on three suite walks, its
/// relative error from 0.1 to 32 m stays 0.4-1.2 mrad of tilt and 3-17 mm across the ground,
/// while the per-step doubt it had (4 covariances a step) grows 17-fold over those 300 steps
/// (error over its sigma 1.0-1.8 at one step, 0.12-0.19 at 300); it grows with the distance
/// driven (a car at 18 m/s: 7 mm over 18 m, 53 mm over 177 m, as 2 covariances a metre do).
/// A chain of poses cannot hold an error shared over a map's life exactly (that takes the
/// map's error as a state of its own); a doubt by the metre keeps a car's drift through a
/// dropout as measured, and the small share by the step keeps a slow walk's or a stop's
/// many sweeps from counting as many independent registrations.
const ODOMETRY_DOUBT: (f64, f64) = (0.25, 2.0);

/// How far the odometry's relative pose over one step is doubted where an epoch is tested
/// against the seconds before it (the gate, `crate::gate`), in registration covariances: at
/// one step the relative error measured on five suite drives is 0.6-1.8 times this doubt's
/// sigma, before the shared error cancels; with the doubt by the metre the gate took 29
/// honest epochs of one walk as contradicted.
const ODOMETRY_STEP_DOUBT: f64 = 4.0;

/// Each registered sweep's own error, in its registration's covariances: half a step's doubt
/// ([`ODOMETRY_STEP_DOUBT`], which carries both ends' errors). The chain follows the
/// odometry from sweep to sweep and cannot smooth it out, so it is added to each pose's
/// covariance, which the verdict's sigmas read.
const ODOMETRY_OWN: f64 = ODOMETRY_STEP_DOUBT / 2.0;

/// Which doubt of the odometry a chain's factors carry.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Doubt {
    /// By the step ([`ODOMETRY_STEP_DOUBT`]): an epoch tested against the seconds before it.
    Step,
    /// By the metre and a little by the step ([`ODOMETRY_DOUBT`]): the chain solved over the
    /// drive.
    Drive,
}

/// Doubt of the GNSS trajectory's motion from one sweep to the next (rotation radians,
/// translation metres): the chain's fallback where a sweep is not registered.
const MOTION_SIGMA: (f64, f64) = (0.017, 0.05);

/// Doubt of the motion from one sweep to the next while the GNSS trajectory stands still
/// (rotation radians, translation metres): the zero-velocity factor, which holds the pose
/// through a stop even where the scene leaves the odometry weak (an open field).
const STANDING_SIGMA: (f64, f64) = (0.0003, 0.002);

/// Doubt of a sweep's roll and pitch against the ground it shows, radians (the ground's own
/// slope across the track is taken as zero); where a sweep shows no ground, of its roll taken
/// as zero. The pitch adds the doubt of the track's slope ([`crate::attitude::TrackAttitude::pitch_doubt`]).
const GRAVITY_SIGMA_RAD: (f64, f64) = (0.009, 0.05);

/// Doubt of the track's heading, radians (20 degrees): it only holds the heading where
/// nothing else does (standing still in an open field).
const HEADING_SIGMA_RAD: f64 = 0.35;

/// Doubt of the sideways and vertical motion of the vehicle from one sweep to the next, metres
/// (its wheels roll forward: the non-holonomic constraint; a cart's sway and a car's body
/// motion are millimetres a step), and how much it grows with the turn over the step, metres
/// per radian (the LiDAR's distance from the axle the vehicle turns about, a car's at most).
/// It ties the heading and the pitch to the GNSS track's direction where the scene holds
/// neither (an open field, a ramp seen as ground only).
const NON_HOLONOMIC_SIGMA: (f64, f64) = (0.01, 2.0);

/// Least doubt of a GNSS epoch, metres (horizontal, vertical).
const GNSS_FLOOR_M: (f64, f64) = (0.01, 0.02);

/// What the first pass did.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PoseReport {
    /// Sweeps given a pose.
    pub sweeps: u64,
    /// Sweeps registered against the local map.
    pub registered: u64,
    /// Of those, sweeps where the scene left some direction weak (a corridor, an open
    /// field): those directions came from the GNSS.
    pub degenerate: u64,
    /// Sweeps the odometry could not register (too little in view, the first sweep): their
    /// motion is the GNSS trajectory's.
    pub unregistered: u64,
    /// Sweeps skipped: their middle was not after the sweep before.
    pub skipped: u64,
    /// Sweeps that showed no ground (up from the track's pitch).
    pub without_ground: u64,
    /// Sweeps deskewed and registered a second time, at the turn rate the first found (where
    /// it changed within the step: in and out of turns), and placed closer to the map so.
    pub deskewed_again: u64,
    /// Sweep-to-sweep steps held still by the zero-velocity factor (the GNSS saw a stop).
    pub standing: u64,
    /// Gauss-Newton rounds of the estimator.
    pub rounds: usize,
    /// Seconds registering sweeps and growing the map (one thread, in capture order, while
    /// the next sweeps are prepared on the others).
    pub register_seconds: f64,
    /// Seconds solving the chain.
    pub solve_seconds: f64,
    /// GNSS fixes left out because the odometry, the ground and the rest of the drive
    /// contradict them (a fixed solution that is off; the gate of `gate.rs`).
    #[serde(default)]
    pub gnss_rejected: u64,
    /// The first of them (up to 50), by log, line and time.
    #[serde(default)]
    pub gnss_rejected_fixes: Vec<RejectedFix>,
    /// Per axis of the vehicle, the registered sweeps whose scene left it weak (more than half
    /// of it in the directions the normal equations do not pin): there the estimator took it
    /// from the GNSS, the ground and the motion model alone.
    #[serde(default)]
    pub weak_axes: AxisCounts,
    /// The 5 s spans of GPS time where some axis was weak in at least half the registered
    /// sweeps, or half the sweeps were not registered, in time order.
    #[serde(default)]
    pub weak_spans: Vec<WeakSpan>,
    /// Sweeps registered on an earlier pass of the same place, at least 30 s before, to tie
    /// the two passes (a loop, `loops.rs`).
    #[serde(default)]
    pub loops_tried: u64,
    /// Of those, the loops that tie the two passes in the estimator (the others found too
    /// little to register on, turned or slid further than the seeds could be off, or
    /// contradicted the chain's attitude).
    #[serde(default)]
    pub loops: u64,
    /// Loops registered but left out: they contradicted the chain solved without them by
    /// more than the chain's and the GNSS's sigmas allow.
    #[serde(default)]
    pub loops_rejected: u64,
}

/// An axis of the vehicle a registration may leave weak: the translations along its track,
/// across it and up, and the rotations about them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Axis {
    /// Translation along the vehicle's forward axis (a corridor, an open field).
    Along,
    /// Translation across it, level (an open field with no wall).
    Across,
    /// Translation up (no ground in view).
    Up,
    /// Rotation about the forward axis.
    Roll,
    /// Rotation about the across axis.
    Pitch,
    /// Rotation about the up axis (ground only: a field, a car park).
    Yaw,
}

impl Axis {
    /// Every axis, in the order of [`AxisCounts`] and of the bits of a sweep's mask.
    pub const ALL: [Axis; 6] = [
        Axis::Along,
        Axis::Across,
        Axis::Up,
        Axis::Roll,
        Axis::Pitch,
        Axis::Yaw,
    ];

    /// Its bit in a sweep's mask of weak axes.
    fn bit(self) -> u8 {
        1 << self as u8
    }

    /// Its name in `report.json` and on the summary line.
    pub fn name(self) -> &'static str {
        ["along", "across", "up", "roll", "pitch", "yaw"][self as usize]
    }
}

/// Sweeps per vehicle axis.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct AxisCounts {
    /// Translation along the track.
    pub along: u64,
    /// Translation across it.
    pub across: u64,
    /// Translation up.
    pub up: u64,
    /// Rotation about the track.
    pub roll: u64,
    /// Rotation about the across axis.
    pub pitch: u64,
    /// Rotation about the up axis.
    pub yaw: u64,
}

impl AxisCounts {
    /// Counts one sweep for each axis set in `mask` (bit `i` for [`Axis::ALL`]`[i]`).
    fn add(&mut self, mask: u8) {
        let counts = [
            &mut self.along,
            &mut self.across,
            &mut self.up,
            &mut self.roll,
            &mut self.pitch,
            &mut self.yaw,
        ];
        for (i, c) in counts.into_iter().enumerate() {
            *c += u64::from(mask >> i & 1);
        }
    }

    /// The count of `axis`.
    pub fn of(&self, axis: Axis) -> u64 {
        [
            self.along,
            self.across,
            self.up,
            self.roll,
            self.pitch,
            self.yaw,
        ][axis as usize]
    }
}

/// A 5 s span where the scene left the odometry weak.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WeakSpan {
    /// Start, GPS seconds since 1980-01-06 (a multiple of 5).
    pub start_gps_s: i64,
    /// Sweeps in it.
    pub sweeps: u64,
    /// Of those, sweeps not registered at all (every axis from the GNSS and the motion).
    pub unregistered: u64,
    /// The axes weak in at least half its registered sweeps.
    pub weak: Vec<Axis>,
}

/// A registration leaves an axis weak when more than this share of it lies in the directions
/// the scene does not pin.
const WEAK_SHARE: f64 = 0.5;

impl PoseReport {
    /// Each axis the scene left weak in at least 0.5 % of the registered sweeps, with that
    /// share in per cent.
    pub fn weak_shares(&self) -> Vec<(Axis, f64)> {
        Axis::ALL
            .into_iter()
            .filter(|&a| self.registered > 0 && 200 * self.weak_axes.of(a) >= self.registered)
            .map(|a| {
                (
                    a,
                    self.weak_axes.of(a) as f64 / self.registered as f64 * 100.0,
                )
            })
            .collect()
    }

    /// The spans `[start, end)`, GPS seconds, where the scene left the heading weak in at
    /// least half the registered sweeps, or half the sweeps were not registered, each widened
    /// by a span either side: the heading rests on the GNSS track and the motion model there,
    /// and it goes wrong while the scene is losing it (before half the sweeps have) and stays
    /// wrong until the track has turned it back ([`crate::verdict::Doubts::heading_weak_gps_s`]).
    pub fn heading_weak_spans(&self) -> Vec<[i64; 2]> {
        let span_s = crate::consistency::SPAN_S;
        self.weak_spans
            .iter()
            .filter(|s| s.weak.contains(&Axis::Yaw) || 2 * s.unregistered >= s.sweeps)
            .map(|s| [s.start_gps_s - span_s, s.start_gps_s + 2 * span_s])
            .collect()
    }

    /// The spans `[start, end)`, GPS seconds, where the scene left a horizontal direction of
    /// travel weak in at least half the registered sweeps: there the position rests on the
    /// GNSS and the motion model ([`crate::verdict::Doubts::position_weak_gps_s`]).
    pub fn position_weak_spans(&self) -> Vec<[i64; 2]> {
        self.weak_spans
            .iter()
            .filter(|s| {
                s.weak
                    .iter()
                    .any(|a| [Axis::Along, Axis::Across].contains(a))
            })
            .map(|s| [s.start_gps_s, s.start_gps_s + crate::consistency::SPAN_S])
            .collect()
    }

    /// [`PoseReport::weak_shares`] as text, `along 100 %, yaw 80 %` (empty with none).
    pub fn weak_shares_text(&self) -> String {
        let shares: Vec<String> = self
            .weak_shares()
            .into_iter()
            .map(|(a, share)| format!("{} {share:.0} %", a.name()))
            .collect();
        shares.join(", ")
    }
}

/// A GNSS fix left out because the LiDAR odometry and the rest of the drive contradict it.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RejectedFix {
    /// The log's file name.
    pub log: String,
    /// Its line in the log.
    pub line: u64,
    /// Its time, UTC.
    pub utc: String,
    /// Its GPS second (whole seconds since the GPS epoch), as the verdict counts them.
    pub gps_second: i64,
    /// How improbable: the smaller of the two directions' innovation distances, sigmas.
    pub sigmas: f64,
}

/// A sweep made ready for registration on a worker thread.
struct Prepared {
    /// The sweep's index in the capture.
    sweep: u64,
    mid: GpsTime,
    /// The seed pose at the sweep's middle (trajectory, track attitude, ground tilt).
    seed: Pose,
    tilt: Option<Tilt>,
    /// The doubt of the seed's pitch from the track: one-sigma (radians) and the seconds of
    /// track that share its error.
    pitch_doubt: (f64, f64),
    /// Points for the map, sensor frame (metres), with their firing time from the middle
    /// (seconds), for deskewing; those registered first.
    points: Vec<(Vector3<f64>, f64)>,
    /// How many of `points` are registered.
    registered: usize,
    /// The GNSS trajectory's horizontal sigma at the middle, metres (the larger axis).
    seed_sigma_m: f64,
}

/// A rate of motion in the sensor frame: turn (radians per second about the sensor axes)
/// and velocity (metres per second).
#[derive(Clone, Copy, Debug, Default)]
struct Rate {
    turn: Vector3<f64>,
    velocity: Vector3<f64>,
}

impl Rate {
    /// The motion from pose `a` to pose `b`, `dt_s` apart.
    fn between(
        a: &(Rotation3<f64>, Vector3<f64>),
        b: &(Rotation3<f64>, Vector3<f64>),
        dt_s: f64,
    ) -> Rate {
        let inv = a.0.inverse();
        Rate {
            turn: crate::estimator::log(&(inv * b.0)) / dt_s,
            velocity: inv * (b.1 - a.1) / dt_s,
        }
    }

    /// Pose `a` moved on at this rate for `dt_s` seconds.
    fn advance(
        &self,
        a: &(Rotation3<f64>, Vector3<f64>),
        dt_s: f64,
    ) -> (Rotation3<f64>, Vector3<f64>) {
        (
            a.0 * Rotation3::new(self.turn * dt_s),
            a.1 + a.0 * (self.velocity * dt_s),
        )
    }
}

/// Poses through a sweep at a constant rate, as exact knots every [`DESKEW_STEP_S`] with the
/// matrix and origin interpolated linearly between them (a rotation to 1e-6 over such a
/// step), so that deskewing a point costs a few multiply-adds, not an exponential.
struct Deskew {
    knots: Vec<(Matrix3<f64>, Vector3<f64>)>,
}

/// Spacing of the deskew knots, seconds, and how far they reach either side of the middle.
const DESKEW_STEP_S: f64 = 0.01;
const DESKEW_REACH_S: f64 = 0.08;

impl Deskew {
    fn new(rate: &Rate, mid: &(Rotation3<f64>, Vector3<f64>)) -> Deskew {
        let n = (2.0 * DESKEW_REACH_S / DESKEW_STEP_S).round() as usize + 1;
        let knots = (0..n)
            .map(|i| {
                let (r, o) = rate.advance(mid, i as f64 * DESKEW_STEP_S - DESKEW_REACH_S);
                (r.into_inner(), o)
            })
            .collect();
        Deskew { knots }
    }

    /// The sensor-frame point `v` fired `tau_s` from the middle, in the map frame.
    #[inline]
    fn apply(&self, v: &Vector3<f64>, tau_s: f64) -> Vector3<f64> {
        let x =
            ((tau_s + DESKEW_REACH_S) / DESKEW_STEP_S).clamp(0.0, (self.knots.len() - 1) as f64);
        let k = (x as usize).min(self.knots.len() - 2);
        let w = x - k as f64;
        let (a, b) = (&self.knots[k], &self.knots[k + 1]);
        let pa = crate::pose::mul(&a.0, v) + a.1;
        let pb = crate::pose::mul(&b.0, v) + b.1;
        pa + (pb - pa) * w
    }
}

/// The sensor rotation (without grid scale) and origin of a pose.
fn unscaled(p: &Pose) -> (Rotation3<f64>, Vector3<f64>) {
    let m = p.sensor_to_crs;
    let (k0, k1) = (m.row(0).norm(), m.row(1).norm());
    let mut u = m;
    u.row_mut(0).scale_mut(1.0 / k0);
    u.row_mut(1).scale_mut(1.0 / k1);
    (Rotation3::from_matrix(&u), Vector3::from(p.origin_m))
}

/// Runs the first pass over `sweeps` and solves the chain: the pose track every point is then
/// placed with. `trajectory` is the GNSS estimate, `config` the run's (time offset,
/// extrinsics, levelling).
pub fn register_sweeps<S>(
    sweeps: S,
    trajectory: &Trajectory,
    config: &PipelineConfig,
    progress: &(dyn Fn(crate::pipeline::Progress) + Sync),
) -> Result<Registered>
where
    S: SweepSource,
{
    let opts = config.pose_options();
    let level = opts.level.unwrap_or_default();
    let placer = Placer::new(trajectory, &opts, &[], None);
    let boresight = opts.extrinsics.boresight();
    let clock = LidarClock::new(config.time.lidar_offset_s);
    let span = (trajectory.start(), trajectory.end());
    let origin = trajectory
        .knot_samples()
        .next()
        .map_or([0.0; 3], |s| s.position_m);
    let prepare = |sweep: &Sweep| -> Option<Prepared> {
        let (a, b) = (sweep.first_time?, sweep.last_time?);
        if b < span.0 || a > span.1 {
            return None;
        }
        let mid = GpsTime::from_nanos(a.as_nanos() + (b.as_nanos() - a.as_nanos()) / 2);
        let tilt = ground_tilt(&sweep.points, &boresight, &level);
        let seed = placer.prior_pose(&mut trajectory.cursor(), mid, tilt.as_ref())?;
        let [r0, r1] = RANGE_M.map(|r| r * r);
        // Sized for the sweep up front: grown from empty, rehashing was a tenth of the pass.
        let set =
            || FxHashSet::with_capacity_and_hasher(sweep.points.len() / 2, Default::default());
        let (mut seen, mut coarse) = (set(), set());
        let (mut points, mut rest) = (Vec::new(), Vec::new());
        for p in &sweep.points {
            let v = Vector3::new(f64::from(p.x_m), f64::from(p.y_m), f64::from(p.z_m));
            let r2 = v.x * v.x + v.y * v.y;
            if !(r0..=r1).contains(&r2) || !seen.insert(VoxelKey::of(v.into(), THIN_CUBE_M)) {
                continue;
            }
            let tau = (p.time.as_nanos() - mid.as_nanos()) as f64 * 1e-9;
            if coarse.insert(VoxelKey::of(v.into(), REGISTER_CUBE_M)) {
                points.push((v, tau));
            } else {
                rest.push((v, tau));
            }
        }
        let registered = points.len();
        points.append(&mut rest);
        Some(Prepared {
            sweep: sweep.index,
            mid,
            seed,
            tilt,
            pitch_doubt: placer.pitch_doubt(mid),
            points,
            registered,
            seed_sigma_m: trajectory.cursor().at(mid).map_or(f64::INFINITY, |s| {
                s.sigma_position_m[0].max(s.sigma_position_m[1])
            }),
        })
    };
    let mut chain = Chain::new(origin, boresight);
    let decoded = std::sync::atomic::AtomicU64::new(0);
    std::thread::scope(|scope| -> Result<()> {
        let (tx, rx) = sync_channel::<vlp16::Result<Vec<Sweep>>>(2);
        let decoded = &decoded;
        scope.spawn(move || {
            let mut sweeps = sweeps;
            // Points decoded so far (every one, kept or not).
            let count = std::cell::Cell::new(0u64);
            let mut keep = |_: &vlp16::Point| {
                count.set(count.get() + 1);
                count.get().is_multiple_of(u64::from(POINT_STRIDE))
            };
            loop {
                let mut batch = Vec::with_capacity(BATCH);
                while batch.len() < BATCH {
                    match sweeps.next_sweep(&mut keep) {
                        Some(Ok(mut f)) => {
                            clock.sweep(&mut f);
                            batch.push(f);
                            decoded.store(count.get(), std::sync::atomic::Ordering::Relaxed);
                        }
                        Some(Err(e)) => {
                            let _ = tx.send(Err(e));
                            return;
                        }
                        None => break,
                    }
                }
                let last = batch.len() < BATCH;
                #[cfg(test)]
                crate::test_util::pace::wait(&crate::test_util::pace::DECODE_US);
                if (!batch.is_empty() && tx.send(Ok(batch)).is_err()) || last {
                    return;
                }
            }
        });
        // Each batch is prepared on the pool while the one before is registered (in capture
        // order, on this thread).
        let mut pending: Vec<Option<Prepared>> = Vec::new();
        let register_all = |chain: &mut Chain, batch: Vec<Option<Prepared>>| {
            let t = std::time::Instant::now();
            for p in batch.into_iter().flatten() {
                chain.push(p);
            }
            chain.report.register_seconds += t.elapsed().as_secs_f64();
        };
        for batch in rx {
            let batch = batch.map_err(|e| Error::Input {
                message: e.to_string(),
            })?;
            if let Some(t) = batch.last().and_then(|s| s.last_time) {
                progress(crate::pipeline::Progress {
                    pass: 1,
                    passes: 2,
                    points_in: decoded.load(std::sync::atomic::Ordering::Relaxed),
                    done: crate::pipeline::share(t, span),
                });
            }
            let (prepared, ()) = rayon::join(
                || batch.par_iter().map(prepare).collect::<Vec<_>>(),
                || register_all(&mut chain, std::mem::take(&mut pending)),
            );
            pending = prepared;
        }
        register_all(&mut chain, pending);
        Ok(())
    })?;
    Ok(Registered {
        chain,
        lever_arm_m: opts.extrinsics.lever_arm_m,
    })
}

/// The first pass done: every sweep registered, the chain's knots and odometry kept, to be
/// checked against the GNSS ([`Registered::contradicted`]) and solved with it
/// ([`Registered::solve`]).
pub struct Registered {
    chain: Chain,
    lever_arm_m: [f64; 3],
}

/// A GNSS epoch the rest of the chain contradicts ([`crate::gate`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Contradicted {
    /// The epoch (a knot of the trajectory).
    pub time: GpsTime,
    /// Squared Mahalanobis distance of its innovation, forward filter's.
    pub forward_d2: f64,
    /// The same, backward filter's.
    pub backward_d2: f64,
}

impl Registered {
    /// The chain's factors with `trajectory`'s epochs, and those epochs that the odometry, the
    /// ground and the other epochs contradict (see [`crate::gate`]), in time order.
    pub fn check(&self, trajectory: &Trajectory) -> Checked {
        let built = self.build(trajectory, Doubt::Drive);
        let contradicted =
            self.build(trajectory, Doubt::Step)
                .map_or_else(Vec::new, |(problem, ..)| {
                    let gated = crate::gate::gate(&problem);
                    problem
                        .gnss
                        .iter()
                        .enumerate()
                        .filter(|&(i, _)| gated.rejected[i])
                        .map(|(i, f)| Contradicted {
                            time: f.time,
                            forward_d2: gated.forward[i].d2,
                            backward_d2: gated.backward[i].d2,
                        })
                        .collect()
                });
        Checked {
            built,
            contradicted,
        }
    }

    /// The chain solved with the trajectory it was checked with.
    pub fn solve(self, checked: Checked) -> Result<(PoseTrack, PoseReport)> {
        self.chain.solve(checked.built)
    }

    /// The chain solved with `trajectory` (one estimated again without the contradicted
    /// fixes).
    pub fn solve_with(self, trajectory: &Trajectory) -> Result<(PoseTrack, PoseReport)> {
        let built = self.build(trajectory, Doubt::Drive);
        self.chain.solve(built)
    }

    /// The chain's factors with `trajectory`'s epochs and the odometry doubted so, if it has
    /// two knots or more.
    fn build(&self, trajectory: &Trajectory, doubt: Doubt) -> Option<(Problem, u64, u64)> {
        (self.chain.knots.len() >= 2)
            .then(|| self.chain.problem(trajectory, self.lever_arm_m, doubt))
    }
}

/// The chain's factors with one trajectory's epochs (and the steps held still and the sweeps
/// without ground among them; `None` with fewer than two knots), checked.
pub struct Checked {
    built: Option<(Problem, u64, u64)>,
    /// The epochs contradicted, in time order.
    pub contradicted: Vec<Contradicted>,
}

/// The first pass's state: the local map, the odometry's last pose and rate, and what each
/// sweep contributed to the chain.
struct Chain {
    map: LocalMap,
    knots: Vec<Knot>,
    /// Per knot: the registration's information over its correction, if the sweep was
    /// registered.
    registered: Vec<Option<Matrix6<f64>>>,
    /// Per knot: how the pose's errors move the registered points off their surfaces
    /// ([`crate::register::Registration::surface`], the map's axes), if it was registered.
    surfaces: Vec<Option<Matrix6<f64>>>,
    /// Odometry pose per knot (the map's frame): rotation and origin.
    odometry: Vec<(Rotation3<f64>, Vector3<f64>)>,
    /// The odometry's rate at the last knot (constant-velocity prediction and deskew).
    rate: Rate,
    /// Per knot: whether the sweep showed ground (its seed then holds the ground's roll and
    /// pitch).
    grounded: Vec<bool>,
    /// The ground fitted, by sweep index, in capture order.
    ground: Vec<(u64, Tilt)>,
    /// Per knot: the doubt of the seed's pitch from the track (see [`Prepared`]).
    pitch_doubts: Vec<(f64, f64)>,
    /// The CRS's grid scale at each knot.
    grid_scales: Vec<f64>,
    /// Per knot: the vehicle axes its registration left weak (bits of [`Axis::ALL`]), `None`
    /// where the sweep was not registered.
    weak_axes: Vec<Option<u8>>,
    /// The sensor-to-vehicle rotation.
    boresight: Rotation3<f64>,
    /// Places kept and loops found between passes.
    loops: Loops,
    report: PoseReport,
}

/// A registered sweep: the registration, the sweep's corrected pose at its middle (rotation,
/// origin in CRS metres) and its points placed with it.
struct Found {
    registration: crate::register::Registration,
    pose: (Rotation3<f64>, Vector3<f64>),
    points: Vec<Vector3<f64>>,
}

/// A sweep is deskewed and registered again where the turn rate its registration found for
/// the step differs from the one it was deskewed at by more than this, radians per second: at
/// the ends of a 0.1 s sweep, 5 mm on a point 20 m away.
const REDESKEW_TURN_RAD_S: f64 = 0.005;

/// Longest time between consecutive sweeps over which the odometry's rate is carried on,
/// seconds; after a longer gap the trajectory's motion seeds the next sweep.
const MAX_STEP_S: f64 = 0.3;

impl Chain {
    fn new(origin_m: [f64; 3], boresight: Rotation3<f64>) -> Chain {
        Chain {
            weak_axes: Vec::new(),
            boresight,
            loops: Loops::default(),
            map: LocalMap::new(origin_m),
            knots: Vec::new(),
            registered: Vec::new(),
            surfaces: Vec::new(),
            odometry: Vec::new(),
            rate: Rate::default(),
            grounded: Vec::new(),
            ground: Vec::new(),
            pitch_doubts: Vec::new(),
            grid_scales: Vec::new(),
            report: PoseReport::default(),
        }
    }

    /// `p`'s points deskewed at `rate` about the pose `around` (at the sweep's middle) and
    /// registered against the map: the registration, the corrected pose, and all the points
    /// placed with it (CRS metres).
    fn register_at(
        &self,
        p: &Prepared,
        rate: &Rate,
        around: (Rotation3<f64>, Vector3<f64>),
    ) -> Option<Found> {
        let deskew = Deskew::new(rate, &around);
        let deskewed: Vec<Vector3<f64>> = p
            .points
            .iter()
            .map(|&(v, tau)| deskew.apply(&v, tau))
            .collect();
        let pivot = around.1;
        let registration = register(&self.map, &deskewed[..p.registered], pivot)?;
        let m = registration.rotation.into_inner();
        let correct = |q: &Vector3<f64>| {
            crate::pose::mul(&m, &(q - pivot)) + pivot + registration.translation_m
        };
        Some(Found {
            pose: (
                registration.rotation * around.0,
                pivot + registration.translation_m,
            ),
            points: deskewed.iter().map(correct).collect(),
            registration,
        })
    }

    /// Registers one prepared sweep and adds it to the map. A sweep whose middle is not after
    /// the last one's (a partial sweep, a clock step back) is skipped.
    fn push(&mut self, p: Prepared) {
        if self.knots.last().is_some_and(|k| k.time >= p.mid) {
            self.report.skipped += 1;
            return;
        }
        let seed = unscaled(&p.seed);
        // Seconds since the last sweep, if there is one.
        let dt = self
            .knots
            .last()
            .map(|last| (p.mid.as_nanos() - last.time.as_nanos()) as f64 * 1e-9);
        // The predicted pose: from the last sweep's odometry pose, the trajectory's motion
        // (GNSS translation, the ground's roll and pitch) with the odometry's own turn rate
        // about the sensor's z carried on (the track's heading lags where a turn tightens);
        // at the start, after a gap, and where the last sweep's scene left its yaw weak, the
        // trajectory's motion alone. A weak yaw is held at the prediction, so a rate carried
        // through ground-only sweeps carried itself: the odometry spun on at whatever rate
        // it had (27-48 degrees RMS per 10 s on the suite's fields; 2-4 with the track's).
        let (predicted, rate) = match (self.knots.last(), self.odometry.last(), dt) {
            (Some(last), Some(odo), Some(dt)) => {
                let mut rate = Rate::between(&(last.rotation, last.origin_m), &seed, dt);
                let yaw_pinned =
                    matches!(self.weak_axes.last(), Some(Some(m)) if m & Axis::Yaw.bit() == 0);
                if dt <= MAX_STEP_S && yaw_pinned {
                    rate.turn.z = self.rate.turn.z;
                }
                (rate.advance(odo, dt), rate)
            }
            _ => (seed, Rate::default()),
        };
        let first = self.register_at(&p, &rate, predicted);
        // Where the turn rate changed within the step (into and out of a turn), the rate the
        // registration found for the step is not the one the sweep was deskewed at: the sweep
        // is deskewed again at it and registered again, and the second kept where its points
        // then lie closer to the map's surfaces.
        let found = match (first, self.odometry.last(), dt) {
            (Some(a), Some(odo), Some(dt)) => {
                let mut again = rate;
                again.turn.z = Rate::between(odo, &a.pose, dt).turn.z;
                if (again.turn.z - rate.turn.z).abs() > REDESKEW_TURN_RAD_S {
                    match self.register_at(&p, &again, a.pose) {
                        Some(b)
                            if b.registration.rms_sigmas < a.registration.rms_sigmas
                                && b.registration.matched >= a.registration.matched =>
                        {
                            self.report.deskewed_again += 1;
                            Some(b)
                        }
                        _ => Some(a),
                    }
                } else {
                    Some(a)
                }
            }
            (first, ..) => first,
        };
        let (pose, points, info, surface) = match found {
            Some(f) => {
                self.loops.see(&Seen {
                    knot: self.knots.len(),
                    mid: p.mid,
                    seed,
                    seed_sigma_m: p.seed_sigma_m,
                    odometry: f.pose,
                    points_m: &f.points,
                    registered: p.registered,
                });
                self.report.registered += 1;
                if f.registration.weak > 0 {
                    self.report.degenerate += 1;
                }
                let mask = self.weak_mask(&f.registration, &f.pose.0);
                self.report.weak_axes.add(mask);
                self.weak_axes.push(Some(mask));
                (
                    f.pose,
                    f.points,
                    Some(f.registration.info),
                    Some(f.registration.surface),
                )
            }
            None => {
                self.report.unregistered += 1;
                self.weak_axes.push(None);
                let deskew = Deskew::new(&rate, &predicted);
                let points = p.points.iter().map(|&(v, tau)| deskew.apply(&v, tau));
                (predicted, points.collect(), None, None)
            }
        };
        self.map.insert(&points, pose.1.into());
        if let (Some(odo), Some(dt)) = (self.odometry.last(), dt) {
            self.rate = Rate::between(odo, &pose, dt);
        }
        self.odometry.push(pose);
        self.registered.push(info);
        self.surfaces.push(surface);
        self.knots.push(Knot {
            time: p.mid,
            rotation: seed.0,
            origin_m: seed.1,
        });
        self.grounded.push(p.tilt.is_some());
        if let Some(t) = p.tilt {
            self.ground.push((p.sweep, t));
        }
        self.pitch_doubts.push(p.pitch_doubt);
        self.grid_scales.push(p.seed.sensor_to_crs.row(0).norm());
        self.report.sweeps += 1;
    }

    /// The vehicle axes (bits of [`Axis::ALL`]) that `registration` of a sweep at sensor
    /// rotation `sensor_to_crs` left weak.
    fn weak_mask(
        &self,
        registration: &crate::register::Registration,
        sensor_to_crs: &Rotation3<f64>,
    ) -> u8 {
        if registration.weak == 0 {
            return 0;
        }
        let to_crs = sensor_to_crs * self.boresight.inverse();
        let axes = [Vector3::y(), Vector3::x(), Vector3::z()].map(|a| to_crs * a);
        let zero = Vector3::zeros();
        let shares = [
            registration.weak_share(&zero, &axes[0]),
            registration.weak_share(&zero, &axes[1]),
            registration.weak_share(&zero, &axes[2]),
            registration.weak_share(&axes[0], &zero),
            registration.weak_share(&axes[1], &zero),
            registration.weak_share(&axes[2], &zero),
        ];
        shares
            .iter()
            .enumerate()
            .filter(|(_, &w)| w > WEAK_SHARE)
            .fold(0u8, |m, (i, _)| m | 1 << i)
    }

    /// The 5 s spans where the scene left some axis weak in at least half the registered
    /// sweeps, or half the sweeps were not registered.
    fn weak_spans(&self) -> Vec<WeakSpan> {
        let mut spans: Vec<(WeakSpan, [u64; 6])> = Vec::new();
        for (knot, mask) in self.knots.iter().zip(&self.weak_axes) {
            let span_s = crate::consistency::SPAN_S;
            let start = knot
                .time
                .as_nanos()
                .div_euclid(1_000_000_000)
                .div_euclid(span_s)
                * span_s;
            if spans.last().is_none_or(|(s, _)| s.start_gps_s != start) {
                let span = WeakSpan {
                    start_gps_s: start,
                    sweeps: 0,
                    unregistered: 0,
                    weak: Vec::new(),
                };
                spans.push((span, [0; 6]));
            }
            let (span, counts) = spans.last_mut().expect("pushed above");
            span.sweeps += 1;
            match mask {
                None => span.unregistered += 1,
                Some(m) => (0..6).for_each(|i| counts[i] += u64::from(m >> i & 1)),
            }
        }
        spans
            .into_iter()
            .filter_map(|(mut span, counts)| {
                let registered = span.sweeps - span.unregistered;
                span.weak = Axis::ALL
                    .into_iter()
                    .zip(counts)
                    .filter(|&(_, c)| registered > 0 && 2 * c >= registered)
                    .map(|(a, _)| a)
                    .collect();
                (!span.weak.is_empty() || 2 * span.unregistered >= span.sweeps).then_some(span)
            })
            .collect()
    }

    /// The chain's factors with `trajectory`'s epochs, and the steps held still and the
    /// sweeps without ground among them.
    fn problem(
        &self,
        trajectory: &Trajectory,
        lever_arm_m: [f64; 3],
        doubt: Doubt,
    ) -> (Problem, u64, u64) {
        let boresight = &self.boresight;
        let n = self.knots.len();
        let (mut standing_steps, mut without_ground) = (0u64, 0u64);
        let mut problem = Problem {
            lever_sensor_m: boresight.inverse() * Vector3::from(lever_arm_m),
            ..Default::default()
        };
        // Information of a relative pose doubted by (rotation radians, translation metres).
        let info = |(r, t): (f64, f64)| {
            let (r, t) = (r.powi(-2), t.powi(-2));
            Matrix6::from_diagonal(&Vector6::new(r, r, r, t, t, t))
        };
        let (motion_info, standing_info) = (info(MOTION_SIGMA), info(STANDING_SIGMA));
        let (lateral, up) = (
            boresight.inverse() * Vector3::x(),
            boresight.inverse() * Vector3::z(),
        );
        let mut cursor = trajectory.cursor();
        let standing: Vec<bool> = self
            .knots
            .iter()
            .map(|k| cursor.at(k.time).is_some_and(|s| s.stationary))
            .collect();
        for k in 0..n - 1 {
            let (a, b) = (&self.knots[k], &self.knots[k + 1]);
            problem.relative.push(RelativeFactor {
                k,
                rotation: a.rotation.inverse() * b.rotation,
                translation_m: a.rotation.inverse() * (b.origin_m - a.origin_m),
                info: motion_info,
            });
            // The wheels roll forward: no motion sideways or up in the vehicle's axes.
            let turn = estimator::log(&(a.rotation.inverse() * b.rotation)).norm();
            let sd = NON_HOLONOMIC_SIGMA.0 + NON_HOLONOMIC_SIGMA.1 * turn;
            let mut rolling = Matrix6::zeros();
            rolling
                .fixed_view_mut::<3, 3>(3, 3)
                .copy_from(&((lateral * lateral.transpose() + up * up.transpose()) / (sd * sd)));
            problem.relative.push(RelativeFactor {
                k,
                rotation: Rotation3::identity(),
                translation_m: Vector3::zeros(),
                info: rolling,
            });
            if standing[k] && standing[k + 1] {
                standing_steps += 1;
                problem.relative.push(RelativeFactor {
                    k,
                    rotation: Rotation3::identity(),
                    translation_m: Vector3::zeros(),
                    info: standing_info,
                });
            }
            if let Some(h) = &self.registered[k + 1] {
                let ((ra, pa), (rb, pb)) = (self.odometry[k], self.odometry[k + 1]);
                problem.relative.push(RelativeFactor::between(
                    k,
                    (&ra, &pa),
                    (&rb, &pb),
                    &match doubt {
                        Doubt::Step => h / ODOMETRY_STEP_DOUBT,
                        Doubt::Drive => odometry_information(h, (pb - pa).norm()),
                    },
                ));
            }
        }
        let forward = boresight.inverse() * Vector3::y();
        let span_s = (self.knots[n - 1].time.as_nanos() - self.knots[0].time.as_nanos()) as f64;
        let knots_per_s = (n - 1) as f64 / (span_s * 1e-9).max(1e-9);
        for (k, knot) in self.knots.iter().enumerate() {
            // Up as the seed has it: roll from the ground the sweep saw, pitch from the ground
            // and the track's slope; without ground, the track's slope alone and no roll, doubted
            // more. The slope's error is shared by every sweep of its chord, so each of them
            // carries only its share of the chord's information.
            let ground = if self.grounded[k] {
                GRAVITY_SIGMA_RAD.0
            } else {
                without_ground += 1;
                GRAVITY_SIGMA_RAD.1
            };
            let (slope, shared_s) = self.pitch_doubts[k];
            let pitch2 = ground * ground + slope * slope * (shared_s * knots_per_s).max(1.0);
            let up_sensor = knot.rotation.inverse() * Vector3::z();
            problem.gravity.push(GravityFactor {
                k,
                up_sensor,
                info: (lateral * lateral.transpose() + up_sensor * up_sensor.transpose())
                    / (ground * ground)
                    + forward * forward.transpose() / pitch2,
            });
            let v = knot.rotation * forward;
            problem.heading.push(HeadingFactor {
                k,
                forward_sensor: forward,
                heading_rad: v.x.atan2(v.y),
                info: HEADING_SIGMA_RAD.powi(-2),
            });
        }
        let times: Vec<i64> = self.knots.iter().map(|k| k.time.as_nanos()).collect();
        for (s, info) in gnss_information(trajectory) {
            let t = s.time.as_nanos();
            let i = times.partition_point(|&x| x <= t);
            if i == 0 || i >= n {
                continue;
            }
            let k = i - 1;
            let w = (t - times[k]) as f64 / (times[k + 1] - times[k]).max(1) as f64;
            problem.gnss.push(GnssFactor {
                k,
                w,
                time: s.time,
                antenna_m: Vector3::from(s.position_m),
                info: Matrix3::from_diagonal(&info),
            });
        }
        problem.knots = self.knots.clone();
        (problem, standing_steps, without_ground)
    }

    /// The factors of the chain (built by [`Chain::problem`]), solved.
    fn solve(mut self, built: Option<(Problem, u64, u64)>) -> Result<(PoseTrack, PoseReport)> {
        let Some((problem, standing, without_ground)) = built else {
            return Ok((PoseTrack::default(), self.report));
        };
        self.report.weak_spans = self.weak_spans();
        self.report.standing += standing;
        self.report.loops_tried = self.loops.tried;
        self.report.without_ground += without_ground;
        self.knots = Vec::new();
        let t = std::time::Instant::now();
        let mut problem = problem;
        let mut solution = estimator::solve(&problem)?;
        let (kept, left_out) =
            crate::loops::consistent(&self.loops.found, &solution.knots, &solution.covariance);
        self.report.loops = kept.len() as u64;
        self.report.loops_rejected = left_out;
        if !kept.is_empty() {
            problem.knots = std::mem::take(&mut solution.knots);
            problem.loops = kept;
            let rounds = solution.rounds;
            solution = estimator::solve(&problem)?;
            solution.rounds += rounds;
        }
        self.report.solve_seconds = t.elapsed().as_secs_f64();
        self.report.rounds = solution.rounds;
        for (c, h) in solution.covariance.iter_mut().zip(&self.registered) {
            if let Some(h) = h {
                *c += own_covariance(h);
            }
        }
        let mut track = PoseTrack::new(
            &solution.knots,
            solution.covariance,
            self.grid_scales,
            &self.boresight,
            &self.odometry,
            self.surfaces,
        );
        self.ground.sort_unstable_by_key(|g| g.0);
        track.ground = self.ground;
        Ok((track, self.report))
    }
}

/// Each GNSS knot with the information of its position for the chain, per CRS axis (1/m²): the
/// white part of its variance as it is (at least [`GNSS_FLOOR_M`]), its bias part (a phone's,
/// an RTK float solution's; [`gnss::Trajectory::knot_biases`]) shared by the knots within the
/// bias's correlation time that carry it, so that each holds only its share: a minute of
/// phone fixes anchors the chain as one phone fix does, not as sixty.
fn gnss_information(trajectory: &Trajectory) -> Vec<(gnss::Sample, Vector3<f64>)> {
    let knots: Vec<_> = trajectory
        .knot_samples()
        .zip(trajectory.knot_biases())
        .collect();
    // The running sum of each knot's share of its variance that is a bias (a phone's knot
    // about one, an RTK fixed knot next to none).
    let mut biased = Vec::with_capacity(knots.len() + 1);
    biased.push(0.0);
    for (s, bias) in &knots {
        let var: f64 = s.sigma_position_m.iter().map(|x| x * x).sum();
        let b: f64 = bias.sigma_m.iter().map(|x| x * x).sum();
        biased.push(biased[biased.len() - 1] + if var > 0.0 { b / var } else { 0.0 });
    }
    let times: Vec<i64> = knots.iter().map(|(s, _)| s.time.as_nanos()).collect();
    let floors = [GNSS_FLOOR_M.0, GNSS_FLOOR_M.0, GNSS_FLOOR_M.1];
    knots
        .iter()
        .map(|(s, bias)| {
            let (t, tau_ns) = (s.time.as_nanos(), (bias.tau_s * 1e9) as i64);
            let a = times.partition_point(|&x| x < t - tau_ns);
            let b = times.partition_point(|&x| x <= t + tau_ns);
            let shared = (biased[b] - biased[a]).max(1.0);
            let info = Vector3::from_fn(|axis, _| {
                let (var, b) = (s.sigma_position_m[axis].powi(2), bias.sigma_m[axis].powi(2));
                ((var - b).max(floors[axis].powi(2)) + b * shared).recip()
            });
            (*s, info)
        })
        .collect()
}

/// The information of the odometry's relative pose over a step of `step_m` metres whose
/// registration had information `h` (over `[δθ, δp]`, 1/rad² and 1/m²): see
/// [`ODOMETRY_DOUBT`].
fn odometry_information(h: &Matrix6<f64>, step_m: f64) -> Matrix6<f64> {
    h / (ODOMETRY_DOUBT.0 + ODOMETRY_DOUBT.1 * step_m)
}

/// A registered sweep's own error ([`ODOMETRY_OWN`]) from its registration's information `h`
/// (over `[δθ, δp]`, CRS axes): its inverse where the scene pinned the pose, nothing in the
/// directions it left weak (the GNSS holds those, and the chain's covariance has them).
fn own_covariance(h: &Matrix6<f64>) -> Matrix6<f64> {
    let eig = nalgebra::SymmetricEigen::new(*h);
    let top = eig.eigenvalues.max();
    let mut c = Matrix6::zeros();
    for (i, &l) in eig.eigenvalues.iter().enumerate() {
        if l > top * 1e-9 {
            let v = eig.eigenvectors.column(i);
            c += v * v.transpose() * (ODOMETRY_OWN / l);
        }
    }
    c
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A sweep fired while the turn quickens (0.6 rad/s at its middle, 4 rad/s² more, as a
    /// car entering a corner) in a room whose walls and floor are already mapped, with the
    /// chain's last rate the step before's (0.2 rad/s slower): deskewed at that rate, its
    /// registration's heading is off (1.2 mrad); deskewed again at the rate that registration
    /// found for the step, it is nearer the truth (0.7 mrad: that rate is the step's, still
    /// half a step behind), and the report counts it.
    #[test]
    fn a_quickening_turn_is_deskewed_again() {
        let t0 = 1_300_000_000_000_000_000i64;
        let (w_mid, accel) = (0.6, 4.0);
        let yaw = |tau: f64| w_mid * tau + 0.5 * accel * tau * tau;
        let turn = |tau: f64| Rotation3::from_axis_angle(&Vector3::z_axis(), yaw(tau));
        let mut room = Vec::new();
        for i in 0..400 {
            let u = -10.0 + 0.05 * i as f64;
            for j in 0..40 {
                let z = -1.5 + 0.1 * j as f64;
                room.extend([[u, 10.0, z], [u, -10.0, z], [10.0, u, z], [-10.0, u, z]]);
            }
            for k in 0..40 {
                room.push([u, -10.0 + 0.5 * k as f64, -1.5]);
            }
        }
        // Off-centre boxes so that the room's symmetry does not hide a turn.
        for i in 0..60 {
            for j in 0..20 {
                let (a, z) = (0.05 * i as f64, -1.5 + 0.1 * j as f64);
                room.extend([[3.0 + a, 5.0, z], [3.0, 5.0 + a, z], [-6.0, -4.0 + a, z]]);
            }
        }
        let mut chain = Chain::new([0.0; 3], Rotation3::identity());
        let map_points: Vec<Vector3<f64>> = room.iter().map(|&p| p.into()).collect();
        chain.map.insert(&map_points, [0.0; 3]);
        // The sweep: each point fired when the beam, turning at 10 Hz, faces it.
        let points: Vec<(Vector3<f64>, f64)> = room
            .iter()
            .step_by(3)
            .map(|&p| {
                let q = Vector3::from(p);
                let tau = (q.x.atan2(q.y) / std::f64::consts::TAU) * 0.1;
                (turn(tau).inverse() * q, tau)
            })
            .collect();
        let before = -0.1;
        let last = (turn(before), Vector3::zeros());
        registered_before(&mut chain, t0, last, 0);
        // The last step's rate: at its middle, 0.05 s before this step's.
        chain.rate.turn.z = w_mid + accel * (before - 0.05);
        let seed = Pose {
            origin_m: [0.0; 3],
            sensor_to_crs: *turn(0.0).matrix(),
        };
        let prepared = Prepared {
            sweep: 0,
            mid: GpsTime::from_nanos(t0),
            seed,
            tilt: None,
            pitch_doubt: (0.01, 1.0),
            registered: points.len(),
            points,
            seed_sigma_m: 0.02,
        };
        let lagging = Rate {
            turn: Vector3::new(0.0, 0.0, chain.rate.turn.z),
            velocity: Vector3::zeros(),
        };
        let first = chain
            .register_at(&prepared, &lagging, lagging.advance(&last, 0.1))
            .unwrap();
        let err = |r: &Rotation3<f64>| crate::estimator::log(&(turn(0.0).inverse() * r)).norm();
        chain.push(prepared);
        assert_eq!(chain.report.deskewed_again, 1);
        let (once, twice) = (err(&first.pose.0), err(&chain.odometry[1].0));
        assert!(
            twice < 0.7 * once && once > 1e-4,
            "heading off by {once} rad deskewed once, {twice} rad twice"
        );
    }

    /// Gives `chain` a registered sweep 0.1 s before `t0_ns` at odometry pose `pose`, its
    /// seed the same, whose scene left the axes of `weak` (bits of [`Axis::bit`]) weak.
    fn registered_before(
        chain: &mut Chain,
        t0_ns: i64,
        pose: (Rotation3<f64>, Vector3<f64>),
        weak: u8,
    ) {
        chain.knots.push(Knot {
            time: GpsTime::from_nanos(t0_ns - 100_000_000),
            rotation: pose.0,
            origin_m: pose.1,
        });
        chain.odometry.push(pose);
        chain.registered.push(Some(Matrix6::identity()));
        chain.weak_axes.push(Some(weak));
    }

    /// A sweep of ground alone after another: the scene cannot pin its yaw, which is held at
    /// the prediction, so the prediction turns as the trajectory does (here not at all), not
    /// at the rate the last step's odometry had (0.5 rad/s, itself held): carried on, that
    /// rate turned this sweep by 0.05 rad and every later one alike.
    #[test]
    fn ground_alone_turns_as_the_track_does() {
        let t0 = 1_300_000_000_000_000_000i64;
        let mut ground = Vec::new();
        for i in 0..160 {
            for j in 0..160 {
                let (x, y) = (-20.0 + 0.25 * i as f64, -20.0 + 0.25 * j as f64);
                if x.hypot(y) > 3.0 {
                    ground.push(Vector3::new(x, y, -1.5));
                }
            }
        }
        let mut chain = Chain::new([0.0; 3], Rotation3::identity());
        chain.map.insert(&ground, [0.0; 3]);
        let last = (Rotation3::identity(), Vector3::zeros());
        let ground_only = Axis::Yaw.bit() | Axis::Along.bit() | Axis::Across.bit();
        registered_before(&mut chain, t0, last, ground_only);
        chain.rate.turn.z = 0.5;
        let points: Vec<(Vector3<f64>, f64)> = ground
            .iter()
            .step_by(2)
            .map(|&q| (q, (q.x.atan2(q.y) / std::f64::consts::TAU) * 0.1))
            .collect();
        chain.push(Prepared {
            sweep: 1,
            mid: GpsTime::from_nanos(t0),
            seed: Pose {
                origin_m: [0.0; 3],
                sensor_to_crs: Matrix3::identity(),
            },
            tilt: None,
            pitch_doubt: (0.01, 1.0),
            registered: points.len(),
            points,
            seed_sigma_m: 0.02,
        });
        assert_eq!(chain.report.registered, 1);
        let yaw = crate::estimator::log(&chain.odometry[1].0).z;
        assert!(
            yaw.abs() < 0.005,
            "the ground-only sweep turned by {yaw} rad"
        );
    }

    /// RTK for 20 s, then a phone alone: the RTK knots keep their own information; a minute
    /// of phone knots, long after the RTK (the bias learned under it forgotten), together
    /// anchors the chain about as one phone knot's bias does (0.4-1.5x of it; counted as
    /// independent, 95x), so the odometry, not the phone's bias, shapes that minute.
    #[test]
    fn a_phone_minute_counts_as_one_fix() {
        let trajectory = crate::test_util::rtk_then_phone(240, 20);
        let knots = gnss_information(&trajectory);
        let biases: Vec<_> = trajectory.knot_biases().collect();
        let t0 = trajectory.start().as_nanos();
        let at = |s: &gnss::Sample| (s.time.as_nanos() - t0) as f64 * 1e-9;
        for (s, info) in knots.iter().filter(|(s, _)| at(s) < 15.0) {
            let want = s.sigma_position_m[2].max(GNSS_FLOOR_M.1).powi(-2);
            assert!((info.z / want - 1.0).abs() < 0.05, "{} {want}", info.z);
        }
        let tail: Vec<usize> = (0..knots.len())
            .filter(|&i| (150.0..210.0).contains(&at(&knots[i].0)))
            .collect();
        assert_eq!(tail.len(), 60);
        let mid = tail[tail.len() / 2];
        let one = biases[mid].sigma_m[2].powi(-2);
        let sum: f64 = tail.iter().map(|&i| knots[i].1.z).sum();
        let naive: f64 = tail
            .iter()
            .map(|&i| knots[i].0.sigma_position_m[2].powi(-2))
            .sum();
        assert!(
            (0.4..1.5).contains(&(sum / one)) && naive > 20.0 * sum,
            "a minute of phone knots: {sum} 1/m², one knot's bias {one}, as independent {naive}"
        );
    }

    /// The odometry's doubt grows with the distance travelled, not with the sweeps: 60 m
    /// between two GNSS fixes, walked in 600 steps of 0.1 m or driven in 60 of 1 m (each
    /// registration 1 cm), leaves the middle as doubted as the steps' summed doubts say for a
    /// chain pinned at both ends (a quarter of their sum: 270 and 135 registration
    /// covariances), so the walk is doubted 1.4 times the drive; by the step alike it was 3.2.
    #[test]
    fn the_odometry_drifts_by_the_metre() {
        let mid_sigma = |steps: usize, step_m: f64| {
            let knots: Vec<Knot> = (0..=steps)
                .map(|k| Knot {
                    time: GpsTime::from_nanos(k as i64 * 100_000_000),
                    rotation: Rotation3::identity(),
                    origin_m: Vector3::new(0.0, k as f64 * step_m, 0.0),
                })
                .collect();
            let h = Matrix6::from_diagonal(&Vector6::new(1e10, 1e10, 1e10, 1e4, 1e4, 1e4));
            let info = odometry_information(&h, step_m);
            let relative = (0..steps)
                .map(|k| RelativeFactor {
                    k,
                    rotation: Rotation3::identity(),
                    translation_m: Vector3::new(0.0, step_m, 0.0),
                    info,
                })
                .collect();
            let fix = |k: usize, w: f64| GnssFactor {
                k,
                w,
                time: knots[k].time,
                antenna_m: knots[k].origin_m + Vector3::new(0.0, w * step_m, 0.0),
                info: Matrix3::identity() * 1e10,
            };
            let problem = Problem {
                gnss: vec![fix(0, 0.0), fix(steps - 1, 1.0)],
                relative,
                gravity: vec![GravityFactor {
                    k: 0,
                    up_sensor: Vector3::z(),
                    info: Matrix3::identity() * 1e10,
                }],
                heading: vec![HeadingFactor {
                    k: 0,
                    forward_sensor: Vector3::y(),
                    heading_rad: 0.0,
                    info: 1e10,
                }],
                knots,
                ..Default::default()
            };
            let solution = estimator::solve(&problem).unwrap();
            let c = solution.covariance[steps / 2];
            let summed = steps as f64 * (ODOMETRY_DOUBT.0 + ODOMETRY_DOUBT.1 * step_m) * 1e-4;
            for axis in [3, 4, 5] {
                let ratio = c[(axis, axis)] / (summed / 4.0);
                assert!(
                    (ratio - 1.0).abs() < 0.02,
                    "{steps} steps, axis {axis}: {ratio}"
                );
            }
            c[(4, 4)].sqrt()
        };
        let (walked, driven) = (mid_sigma(600, 0.1), mid_sigma(60, 1.0));
        assert!(
            (walked / driven - 2f64.sqrt()).abs() < 0.03,
            "walked {walked} m, driven {driven} m"
        );
    }

    /// A sweep's own error is its registration's covariance taken [`ODOMETRY_OWN`] times where
    /// the scene pinned it, and nothing along a corridor it left free (the chain's covariance
    /// carries that direction).
    #[test]
    fn a_sweeps_own_error_leaves_its_weak_direction_to_the_chain() {
        let along = Vector6::new(0.0, 0.0, 0.0, 0.6, 0.8, 0.0);
        let h = Matrix6::from_diagonal(&Vector6::new(4e6, 4e6, 1e6, 1e4, 1e4, 2.5e3))
            - along * along.transpose() * 1e4;
        let c = own_covariance(&h);
        assert!((c * along).norm() < 1e-12, "{c}");
        let across = Vector6::new(0.0, 0.0, 0.0, -0.8, 0.6, 0.0);
        assert!(((across.transpose() * c * across)[0] - ODOMETRY_OWN * 1e-4).abs() < 1e-12);
        assert!((c[(5, 5)] - ODOMETRY_OWN / 2.5e3).abs() < 1e-12);
        assert!((c[(2, 2)] - ODOMETRY_OWN * 1e-6).abs() < 1e-15);
    }

    /// A registration that leaves one translation free along `axis` (CRS axes), as a corridor
    /// does.
    fn corridor_along(axis: Vector3<f64>) -> crate::register::Registration {
        let e = Vector6::new(0.0, 0.0, 0.0, axis.x, axis.y, axis.z);
        crate::register::Registration {
            rotation: Rotation3::identity(),
            translation_m: Vector3::zeros(),
            info: Matrix6::identity() - e * e.transpose(),
            weak: 1,
            weak_projector: e * e.transpose(),
            matched: 1000,
            rms_sigmas: 1.0,
            surface: Matrix6::identity(),
        }
    }

    /// A corridor along the CRS's x, the sensor facing north: with the sensor square on the
    /// vehicle, x is across the track; with it yawed 90 degrees on the vehicle (the vehicle
    /// then drives east), along it; and a corridor tilted 30 degrees up from x is still mostly
    /// along (cos² 30 = 0.75 of it).
    #[test]
    fn the_weak_axis_is_named_in_the_vehicle_frame() {
        let facing_north = Rotation3::identity();
        let square = Chain::new([0.0; 3], Rotation3::identity());
        let along_x = corridor_along(Vector3::x());
        assert_eq!(
            square.weak_mask(&along_x, &facing_north),
            1 << Axis::Across as u8
        );
        let yawed = Chain::new(
            [0.0; 3],
            crate::pose::attitude(90f64.to_radians(), 0.0, 0.0),
        );
        assert_eq!(
            yawed.weak_mask(&along_x, &facing_north),
            1 << Axis::Along as u8
        );
        let (c, s) = (30f64.to_radians().cos(), 30f64.to_radians().sin());
        let tilted = corridor_along(Vector3::new(c, 0.0, s));
        assert_eq!(
            yawed.weak_mask(&tilted, &facing_north),
            1 << Axis::Along as u8
        );
    }

    /// Spans of 5 s list the axes weak in at least half their registered sweeps, and spans
    /// mostly unregistered; the others are left out.
    #[test]
    fn weak_spans_name_their_axes() {
        let mut chain = Chain::new([0.0; 3], Rotation3::identity());
        let t0 = 1_300_000_000i64;
        let yaw = 1u8 << Axis::Yaw as u8;
        let along = 1u8 << Axis::Along as u8;
        // 0-5 s: all fine; 5-10 s: yaw weak in 30 of 50, along in 20; 10-15 s: 30 of 50 not
        // registered.
        for k in 0..150i64 {
            chain.knots.push(Knot {
                time: GpsTime::from_nanos((t0 + k / 10) * 1_000_000_000 + (k % 10) * 100_000_000),
                rotation: Rotation3::identity(),
                origin_m: Vector3::zeros(),
            });
            chain.weak_axes.push(match (k / 50, k % 50) {
                (1, i) if i < 20 => Some(yaw | along),
                (1, i) if i < 30 => Some(yaw),
                (2, i) if i < 30 => None,
                _ => Some(0),
            });
        }
        let spans = chain.weak_spans();
        assert_eq!(spans.len(), 2, "{spans:?}");
        assert_eq!(
            (spans[0].start_gps_s, spans[0].sweeps, spans[0].unregistered),
            (t0 + 5, 50, 0)
        );
        assert_eq!(spans[0].weak, vec![Axis::Yaw]);
        assert_eq!((spans[1].start_gps_s, spans[1].unregistered), (t0 + 10, 30));
        assert!(spans[1].weak.is_empty());
    }

    fn track() -> PoseTrack {
        let t = |k: i64| GpsTime::from_nanos(1_300_000_000_000_000_000 + k * 100_000_000);
        let knots: Vec<Knot> = (0..3)
            .map(|k| Knot {
                time: t(k),
                rotation: Rotation3::from_axis_angle(&Vector3::z_axis(), -0.1 * k as f64),
                origin_m: Vector3::new(0.0, 0.15 * k as f64, 2.0),
            })
            .collect();
        let odometry: Vec<_> = knots.iter().map(|k| (k.rotation, k.origin_m)).collect();
        PoseTrack::new(
            &knots,
            vec![Matrix6::identity() * 1e-4; 3],
            vec![1.0, 1.0, 0.9996],
            &Rotation3::identity(),
            &odometry,
            vec![None; 3],
        )
    }

    /// At a knot the pose is the knot's; halfway, the turn and the travel are halved (the
    /// geodesic, not a blend of matrices), with the grid scale in the horizontal rows; past
    /// the ends by more than 0.1 s there is none. The CSV gives the vehicle's heading
    /// clockwise from north (a turn of -0.1 rad about up is 0.1 rad clockwise).
    #[test]
    fn poses_between_knots() {
        let tr = track();
        let t0 = tr.times_ns[0];
        let at = |dt_ms: i64| tr.pose_at(GpsTime::from_nanos(t0 + dt_ms * 1_000_000));
        let p = at(100).unwrap();
        assert!((Vector3::from(p.origin_m) - Vector3::new(0.0, 0.15, 2.0)).norm() < 1e-12);
        let mid = at(50).unwrap();
        let want = Rotation3::from_axis_angle(&Vector3::z_axis(), -0.05);
        assert!((mid.sensor_to_crs - want.matrix()).norm() < 1e-12);
        let late = at(150).unwrap();
        assert!((late.sensor_to_crs.row(0).norm() - 0.9998).abs() < 1e-9);
        assert!(late.sensor_to_crs.row(2).norm() - 1.0 < 1e-12);
        assert!(at(-99).is_some() && at(-101).is_none() && at(301).is_none());
        let (att, sd) = tr.attitude_at_knot(2);
        assert!((att[2] - 0.2).abs() < 1e-12 && att[0].abs() < 1e-12 && att[1].abs() < 1e-12);
        assert!(sd.iter().all(|&s| (s - 0.01).abs() < 1e-9));
        let mut csv = Vec::new();
        tr.write_csv(&mut csv).unwrap();
        let text = String::from_utf8(csv).unwrap();
        let last: Vec<&str> = text.lines().nth(3).unwrap().split(',').collect();
        assert_eq!(last[6], "11.45916");
        assert_eq!(last[13], "11.45916");
    }
}
