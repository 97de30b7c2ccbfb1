//! Placing a sweep: each sensor-frame point into the output CRS with the LiDAR's pose at its
//! own firing time (motion compensation inside the 100 ms sweep), or, as olp did, every point
//! of the sweep with the pose at its first firing.
//!
//! The pose comes from the estimator's pose track ([`crate::poses`]) where there is one. Else,
//! and as the estimator's seed, from the trajectory (antenna position, grid scale), the track
//! attitude ([`crate::attitude`]: heading and pitch from chords of the track), the sweep's
//! tilt against the ground ([`crate::level`]: roll and the rocking in pitch) and the
//! extrinsics. olp's method is kept for comparison: the latest trajectory knot at or before
//! the sweep, heading and pitch from the difference to the knot before.

use gnss::{Sample, Trajectory};
use timebase::GpsTime;
use vlp16::Sweep;

use crate::attitude::{ChordOptions, TrackAttitude};
use crate::level::{ground_tilt, LevelOptions, Tilt};
use crate::pose::{Extrinsics, Pose, PoseInterval};
use crate::track::PoseTrack;
use crate::writer::{class, OutPoint};

/// One VLP-16 firing sequence, nanoseconds (manual: 55.296 µs). Where no interpolated pose
/// exists (the trajectory's ends), points of one sequence share an exact pose: its lasers fire
/// within 37 µs, under a millimetre of travel at 20 m/s.
const SEQUENCE_NS: i64 = 55_296;

/// Spacing of the exact poses a sweep is placed with, nanoseconds; each point's pose is
/// interpolated between the two around its firing time. In 1 ms a cart or car turns well
/// under a milliradian and its acceleration moves it by micrometres, so the interpolation
/// is exact to well under the file's millimetre; evaluating the trajectory, the attitude
/// and the tilt once per firing sequence (18 times as often) had been most of the
/// placing's cost.
const POSE_STEP_NS: i64 = 1_000_000;

/// Most exact poses per sweep; a longer sweep (a clock jump inside it) is posed sequence by
/// sequence instead.
const MAX_POSE_KNOTS: i64 = 4_096;

/// Exact poses every `step_ns` from a sweep's first firing past its last, kept as the
/// intervals between them: `None` where either end has no pose (off the trajectory).
struct SweepPoses {
    t0_ns: i64,
    per_ns: f64,
    intervals: Vec<Option<PoseInterval>>,
}

/// Where the last [`SweepPoses::at`] found its interval: points come in time order, so the
/// next is most likely in the same one.
#[derive(Clone, Copy, Default)]
struct Hint {
    k: usize,
    /// `k` as a float: the interval's start, in steps from the first knot.
    start: f64,
}

impl SweepPoses {
    fn new(sweep: &Sweep, step_ns: i64, mut pose: impl FnMut(GpsTime) -> Option<Pose>) -> Self {
        let mut s = SweepPoses {
            t0_ns: 0,
            per_ns: 1.0 / step_ns as f64,
            intervals: Vec::new(),
        };
        if let (Some(a), Some(b)) = (sweep.first_time, sweep.last_time) {
            let n = (b.as_nanos() - a.as_nanos()).max(0) / step_ns + 2;
            if n <= MAX_POSE_KNOTS {
                s.t0_ns = a.as_nanos();
                let knots: Vec<Option<Pose>> = (0..n)
                    .map(|k| pose(GpsTime::from_nanos(s.t0_ns + k * step_ns)))
                    .collect();
                s.intervals = knots
                    .windows(2)
                    .map(|w| match w {
                        [Some(a), Some(b)] => Some(PoseInterval::new(a, b)),
                        _ => None,
                    })
                    .collect();
            }
        }
        s
    }

    /// The pose at `t`, interpolated; `None` outside the knots or next to one without a pose.
    /// `hint`'s interval is tried first, and moved to `t`'s.
    #[inline]
    fn at(&self, t: GpsTime, hint: &mut Hint) -> Option<Pose> {
        let x = (t.as_nanos() - self.t0_ns) as f64 * self.per_ns;
        if !(x >= hint.start && x < hint.start + 1.0) {
            if x < 0.0 {
                return None;
            }
            let k = x as usize;
            *hint = Hint { k, start: k as f64 };
        }
        let interval = self.intervals.get(hint.k)?.as_ref()?;
        Some(interval.at(x - hint.start))
    }
}

/// The pose for a point fired at `t`: the `cached` one if it is of the same firing sequence
/// (within [`SEQUENCE_NS`]), else `pose()`, which is then cached.
fn sequence_pose(
    cached: &mut Option<(i64, Pose)>,
    t: GpsTime,
    pose: impl FnOnce() -> Option<Pose>,
) -> Option<Pose> {
    let t_ns = t.as_nanos();
    match *cached {
        Some((t0, p)) if (t_ns - t0).abs() < SEQUENCE_NS => Some(p),
        _ => {
            let p = pose()?;
            *cached = Some((t_ns, p));
            Some(p)
        }
    }
}

/// How poses follow the motion.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Motion {
    /// The pose at each point's firing time.
    #[default]
    PerPoint,
    /// One pose per sweep, at its first firing (olp's method, for comparison); `per-frame`,
    /// its old name, still reads.
    #[serde(alias = "per-frame")]
    PerSweep,
}

/// Where the vehicle's heading and pitch come from.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum AttitudeSource {
    /// Chords of the track (`crate::attitude`).
    #[default]
    Track,
    /// The trajectory's velocity at the instant.
    Velocity,
    /// olp: the latest knot at or before the instant for the position too (no interpolation),
    /// heading and pitch from its difference to the knot before.
    LatestFix,
}

/// Settings of the pose.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PoseOptions {
    /// Sensor placement.
    pub extrinsics: Extrinsics,
    /// Per point or per sweep.
    pub motion: Motion,
    /// Heading and pitch.
    pub attitude: AttitudeSource,
    /// Chord lengths for [`AttitudeSource::Track`].
    pub chords: ChordOptions,
    /// Levelling against the ground; `None` leaves roll at zero.
    pub level: Option<LevelOptions>,
}

impl Default for PoseOptions {
    /// Per point, track attitude, levelled against the ground, the thesis cart's extrinsics.
    fn default() -> Self {
        PoseOptions {
            extrinsics: Extrinsics::default(),
            motion: Motion::PerPoint,
            attitude: AttitudeSource::Track,
            chords: ChordOptions::default(),
            level: Some(LevelOptions::default()),
        }
    }
}

/// One placed sweep.
#[derive(Clone, Debug, Default)]
pub struct Placed {
    /// Its points in the output CRS, in firing order.
    pub points: Vec<OutPoint>,
    /// Points without a pose (fired outside the trajectory).
    pub unposed: u64,
    /// The ground tilt used, when levelling found ground.
    pub tilt: Option<Tilt>,
    /// The LiDAR origin at the sweep's first firing, CRS metres.
    pub origin_m: Option<[f64; 3]>,
}

/// Places sweeps with one trajectory; shared by all threads.
pub struct Placer<'a> {
    trajectory: &'a Trajectory,
    opts: PoseOptions,
    track: Option<TrackAttitude>,
    /// Knot times (ns) and samples, for [`AttitudeSource::LatestFix`].
    knots: Vec<Sample>,
    /// Vertical angle per laser id, degrees (the LAS extra bytes `vertical_angle_deg`).
    vertical_deg: Vec<f32>,
    /// The estimated poses, which replace all the rest.
    poses: Option<&'a PoseTrack>,
    /// Where ground is fitted to classify it (class 2), if it is.
    classify_ground: Option<LevelOptions>,
}

impl<'a> Placer<'a> {
    /// A placer for `trajectory`, with every pose from `poses` (the estimator's) where given.
    /// `vertical_deg` holds each laser's vertical angle (the sensor's calibration), written as
    /// the LAS extra bytes `vertical_angle_deg`.
    pub fn new(
        trajectory: &'a Trajectory,
        opts: &PoseOptions,
        vertical_deg: &[f64],
        poses: Option<&'a PoseTrack>,
    ) -> Self {
        Placer {
            trajectory,
            opts: *opts,
            track: (opts.attitude == AttitudeSource::Track)
                .then(|| TrackAttitude::new(trajectory, &opts.chords)),
            knots: if opts.attitude == AttitudeSource::LatestFix {
                trajectory.knot_samples().collect()
            } else {
                Vec::new()
            },
            vertical_deg: vertical_deg.iter().map(|&d| d as f32).collect(),
            poses,
            classify_ground: None,
        }
    }

    /// Marks the points of each sweep's fitted ground class 2 ([`Tilt::is_ground`]), with the
    /// levelling's settings (the defaults without levelling).
    pub fn classify_ground(mut self, on: bool) -> Self {
        self.classify_ground = on.then(|| self.opts.level.unwrap_or_default());
        self
    }

    /// The antenna position and vehicle heading, pitch, roll at `t`, before levelling.
    fn vehicle_at(&self, cursor: &mut gnss::Cursor<'_>, t: GpsTime) -> Option<(Sample, [f64; 2])> {
        if self.opts.attitude == AttitudeSource::LatestFix {
            let k = self.knots.partition_point(|s| s.time <= t);
            let s = *self.knots.get(k.checked_sub(1)?)?;
            let prev = if k >= 2 { self.knots[k - 2] } else { s };
            let d = [
                s.position_m[0] - prev.position_m[0],
                s.position_m[1] - prev.position_m[1],
                s.position_m[2] - prev.position_m[2],
            ];
            let flat = d[0].hypot(d[1]);
            let (h, p) = if flat > 0.0 {
                (d[0].atan2(d[1]), d[2].atan2(flat))
            } else {
                (s.heading_rad, 0.0)
            };
            return Some((s, [h, p]));
        }
        let s = cursor.at(t)?;
        let hp = match &self.track {
            Some(track) => {
                let (h, p) = track.at(t);
                [h, p]
            }
            None => [s.heading_rad, s.pitch_rad],
        };
        Some((s, hp))
    }

    /// The doubt of [`Placer::prior_pose`]'s pitch from the track at `t`: one-sigma, radians,
    /// and the seconds of track sharing its error ([`TrackAttitude::pitch_doubt`]).
    pub(crate) fn pitch_doubt(&self, t: GpsTime) -> (f64, f64) {
        self.track
            .as_ref()
            .map_or((0.05, 0.0), |track| track.pitch_doubt(t))
    }

    /// The pose at `t` from the trajectory, the track attitude and, where given, the sweep's
    /// ground tilt: the seed of the LiDAR odometry ([`crate::poses`]), and the pose itself
    /// without the estimator.
    pub(crate) fn prior_pose(
        &self,
        cursor: &mut gnss::Cursor<'_>,
        t: GpsTime,
        tilt: Option<&Tilt>,
    ) -> Option<Pose> {
        let (s, [h, p]) = self.vehicle_at(cursor, t)?;
        let (roll, dp) = tilt.map_or((0.0, 0.0), |tilt| tilt.at(t));
        Some(Pose::new(
            s.position_m,
            [h, p + dp, roll],
            s.grid_scale,
            &self.opts.extrinsics,
        ))
    }

    /// Places one sweep's (sensor-frame) points.
    pub fn place(&self, sweep: &Sweep) -> Placed {
        let mut points = Vec::with_capacity(sweep.points.len());
        let mut out = self.place_each(sweep, |p| points.push(*p));
        out.points = points;
        out
    }

    /// Places one sweep's points and hands each to `emit` in firing order, instead of
    /// collecting them (the returned [`Placed`] has no points): a sweep with no stage after
    /// placing goes straight into records.
    pub fn place_each(&self, sweep: &Sweep, mut emit: impl FnMut(&OutPoint)) -> Placed {
        let mut out = Placed::default();
        let ext = &self.opts.extrinsics;
        let boresight = ext.boresight();
        out.tilt = match self.poses {
            Some(_) => None,
            None => self
                .opts
                .level
                .and_then(|o| ground_tilt(&sweep.points, &boresight, &o)),
        };
        // The ground to classify: the estimator's first pass fitted it, or the levelling did;
        // else a fit of its own.
        let ground = self.classify_ground.and_then(|o| {
            let fit = match (self.poses, out.tilt) {
                (Some(track), _) => track.ground_of(sweep.index),
                (None, Some(t)) => Some(t),
                (None, None) if self.opts.level.is_none() => {
                    ground_tilt(&sweep.points, &boresight, &o)
                }
                (None, None) => None,
            };
            fit.map(|t| (t, o))
        });
        let mut cursor = self.trajectory.cursor();
        let pose_at = |cursor: &mut gnss::Cursor<'_>, t: GpsTime| match self.poses {
            Some(track) => track.pose_at(t),
            None => self.prior_pose(cursor, t, out.tilt.as_ref()),
        };
        let sweep_pose = match (self.opts.motion, sweep.first_time) {
            (Motion::PerSweep, Some(t)) => {
                let t = t.max(self.trajectory.start());
                match pose_at(&mut cursor, t) {
                    Some(p) => Some(p),
                    None => {
                        out.unposed = sweep.points.len() as u64;
                        return out;
                    }
                }
            }
            _ => None,
        };
        let poses = sweep_pose
            .is_none()
            .then(|| SweepPoses::new(sweep, POSE_STEP_NS, |t| pose_at(&mut cursor, t)));
        // A sensor mounted level needs no turn into the vehicle frame to classify.
        let level_mount = boresight == nalgebra::Rotation3::identity();
        let mut cached: Option<(i64, Pose)> = None;
        let mut hint = Hint::default();
        for p in &sweep.points {
            // Interpolated; exact by firing sequence at the trajectory's ends.
            let interpolated = || poses.as_ref().and_then(|s| s.at(p.time, &mut hint));
            let pose = sweep_pose
                .or_else(interpolated)
                .or_else(|| sequence_pose(&mut cached, p.time, || pose_at(&mut cursor, p.time)));
            let Some(pose) = pose else {
                out.unposed += 1;
                continue;
            };
            let s = [f64::from(p.x_m), f64::from(p.y_m), f64::from(p.z_m)];
            if out.origin_m.is_none() {
                out.origin_m = Some(pose.origin_m);
            }
            let vertical_angle_deg = match self.vertical_deg.get(usize::from(p.laser_id)) {
                Some(&d) => d,
                None => s[2].atan2(s[0].hypot(s[1])).to_degrees() as f32,
            };
            let classification = match &ground {
                Some((tilt, o)) => {
                    let v = if level_mount {
                        s
                    } else {
                        let v = boresight * nalgebra::Vector3::from(s);
                        [v.x, v.y, v.z]
                    };
                    if tilt.is_ground(v, p.time, o) {
                        class::GROUND
                    } else {
                        class::NEVER_CLASSIFIED
                    }
                }
                None => class::NEVER_CLASSIFIED,
            };
            emit(&OutPoint {
                xyz_m: pose.apply(s),
                time: p.time,
                intensity: p.intensity,
                return_number: p.ret.number(),
                number_of_returns: p.ret.count(),
                laser_id: p.laser_id,
                vertical_angle_deg,
                sweep: sweep.index,
                classification,
            });
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pose::Extrinsics;

    /// On a cart turning at 1 rad/s while pitching and rocking, at 1.5 m/s, the pose
    /// interpolated between exact ones 1 ms apart places a point 20 m away within 0.05 mm of
    /// the exact pose, all through a sweep; before the first knot, and next to a knot with no
    /// pose, there is none.
    #[test]
    fn interpolated_poses_match_exact_ones() {
        let ext = Extrinsics::default();
        let t0 = 1_300_000_000_000_000_000i64;
        let exact = |t: GpsTime| {
            let s = (t.as_nanos() - t0) as f64 * 1e-9;
            let at = [1.5 * s.sin(), 1.5 * s, 50.0 + 0.1 * s];
            let hpr = [s, 0.05 * (3.0 * s).sin(), 0.01 * (7.0 * s).cos()];
            Some(Pose::new(at, hpr, 0.9996, &ext))
        };
        let sweep = Sweep {
            first_time: Some(GpsTime::from_nanos(t0)),
            last_time: Some(GpsTime::from_nanos(t0 + 99_999_000)),
            ..Default::default()
        };
        let poses = SweepPoses::new(&sweep, POSE_STEP_NS, exact);
        let mut worst: f64 = 0.0;
        let mut hint = Hint::default();
        let times: Vec<GpsTime> = (0..2000)
            .map(|k| GpsTime::from_nanos(t0 + k * 49_999 + 7))
            .collect();
        for &t in &times {
            let (a, b) = (poses.at(t, &mut hint).unwrap(), exact(t).unwrap());
            let (p, q) = (a.apply([3.0, 20.0, -1.0]), b.apply([3.0, 20.0, -1.0]));
            worst = worst.max((0..3).map(|i| (p[i] - q[i]).abs()).fold(0.0, f64::max));
        }
        assert!(worst < 5e-5, "{worst} m");
        // Out of order (a time going back), the hint is only a guess: the same poses as
        // found from no hint, bit for bit.
        for &t in times.iter().rev().step_by(7) {
            let fresh = poses.at(t, &mut Hint::default());
            assert_eq!(poses.at(t, &mut hint), fresh);
        }
        assert!(poses.at(GpsTime::from_nanos(t0 - 1), &mut hint).is_none());
        let holed = SweepPoses::new(&sweep, POSE_STEP_NS, |t| {
            (t.as_nanos() < t0 + 50_000_000).then(|| exact(t)).flatten()
        });
        let mut hint = Hint::default();
        assert!(holed
            .at(GpsTime::from_nanos(t0 + 49_500_000), &mut hint)
            .is_none());
        assert!(holed
            .at(GpsTime::from_nanos(t0 + 48_500_000), &mut hint)
            .is_some());
    }
}
