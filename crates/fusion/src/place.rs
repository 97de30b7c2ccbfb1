//! Placing a sweep: each sensor-frame point into the output CRS with the LiDAR's pose at its
//! own firing time (motion compensation inside the 100 ms sweep), or, as olp did, every point
//! of the sweep with the pose at its first firing.
//!
//! The pose comes from the trajectory (antenna position, grid scale), the track attitude
//! ([`crate::attitude`]: heading and pitch from chords of the track), the sweep's tilt against
//! the ground ([`crate::level`]: roll and the rocking in pitch) and the extrinsics. olp's
//! method is kept for comparison: the latest trajectory knot at or before the sweep, heading
//! and pitch from the difference to the knot before.

use gnss::{Sample, Trajectory};
use timebase::GpsTime;
use vlp16::Frame;

use crate::attitude::{ChordOptions, TrackAttitude};
use crate::level::{ground_tilt, LevelOptions, Tilt};
use crate::odometry::Bridge;
use crate::pose::{attitude, Extrinsics, Pose};
use crate::writer::OutPoint;

/// One VLP-16 firing sequence, nanoseconds (manual: 55.296 µs). Points of one sequence share a
/// pose: its lasers fire within 37 µs, under a millimetre of travel at 20 m/s.
const SEQUENCE_NS: i64 = 55_296;

/// How poses follow the motion.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Motion {
    /// The pose at each point's firing time.
    #[default]
    PerPoint,
    /// One pose per sweep, at its first firing (olp's method, for comparison).
    PerFrame,
}

/// Where the vehicle's heading and pitch come from.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum AttitudeSource {
    /// Chords of the track ([`crate::attitude`]).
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
    /// The trajectory is of the antenna without the rocking (its fixes moved by
    /// [`crate::level::unrock_fixes`]), so levelled sweeps rock about the ground.
    pub unrocked: bool,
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
            unrocked: false,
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
    /// Vertical angle per laser id, degrees (the LAS scan angle).
    vertical_deg: Vec<f32>,
    /// LiDAR odometry inside GNSS gaps.
    bridge: Option<&'a Bridge>,
}

impl<'a> Placer<'a> {
    /// A placer for `trajectory`. `vertical_deg` holds each laser's vertical angle (the
    /// sensor's calibration), written as the LAS scan angle.
    pub fn new(
        trajectory: &'a Trajectory,
        opts: &PoseOptions,
        vertical_deg: &[f64],
        bridge: Option<&'a Bridge>,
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
            bridge,
        }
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
        let mut hp = match &self.track {
            Some(track) => {
                let (h, p) = track.at(t);
                [h, p]
            }
            None => [s.heading_rad, s.pitch_rad],
        };
        if let Some(h) = self.bridge.and_then(|b| b.heading_at(t)) {
            // Inside a GNSS gap: the odometry's heading.
            hp[0] = h;
        }
        Some((s, hp))
    }

    /// Places one sweep's (sensor-frame) points.
    pub fn place(&self, frame: &Frame) -> Placed {
        let mut out = Placed {
            points: Vec::with_capacity(frame.points.len()),
            ..Default::default()
        };
        let ext = &self.opts.extrinsics;
        let [roll_b, pitch_b, yaw_b] = ext.boresight_deg.map(f64::to_radians);
        let boresight = attitude(yaw_b, pitch_b, roll_b);
        out.tilt = self
            .opts
            .level
            .and_then(|o| ground_tilt(&frame.points, &boresight, &o));
        let mut cursor = self.trajectory.cursor();
        let pose_at = |cursor: &mut gnss::Cursor<'_>, t: GpsTime| {
            let (s, [h, p]) = self.vehicle_at(cursor, t)?;
            Some(match out.tilt {
                Some(tilt) if self.opts.unrocked => {
                    let (roll, dp) = tilt.at(t);
                    Pose::rocking(
                        s.position_m,
                        [h, p],
                        [roll, dp],
                        tilt.ground_m,
                        s.grid_scale,
                        ext,
                    )
                }
                Some(tilt) => {
                    let (roll, dp) = tilt.at(t);
                    Pose::new(s.position_m, [h, p + dp, roll], s.grid_scale, ext)
                }
                None => Pose::new(s.position_m, [h, p, 0.0], s.grid_scale, ext),
            })
        };
        let frame_pose = match (self.opts.motion, frame.first_time) {
            (Motion::PerFrame, Some(t)) => {
                let t = t.max(self.trajectory.start());
                match pose_at(&mut cursor, t) {
                    Some(p) => Some(p),
                    None => {
                        out.unposed = frame.points.len() as u64;
                        return out;
                    }
                }
            }
            _ => None,
        };
        let mut cached: Option<(i64, Pose)> = None;
        for p in &frame.points {
            let t_ns = p.time.as_nanos();
            let pose = match (frame_pose, cached) {
                (Some(pose), _) => pose,
                (None, Some((t0, pose))) if (t_ns - t0).abs() < SEQUENCE_NS => pose,
                (None, _) => match pose_at(&mut cursor, p.time) {
                    Some(pose) => {
                        cached = Some((t_ns, pose));
                        pose
                    }
                    None => {
                        out.unposed += 1;
                        continue;
                    }
                },
            };
            let s = [f64::from(p.x_m), f64::from(p.y_m), f64::from(p.z_m)];
            if out.origin_m.is_none() {
                out.origin_m = Some(pose.origin_m);
            }
            let scan_angle_deg = match self.vertical_deg.get(usize::from(p.laser_id)) {
                Some(&d) => d,
                None => s[2].atan2(s[0].hypot(s[1])).to_degrees() as f32,
            };
            out.points.push(OutPoint {
                xyz_m: pose.apply(s),
                time: p.time,
                intensity: p.intensity,
                return_number: p.ret.number(),
                number_of_returns: p.ret.count(),
                laser_id: p.laser_id,
                scan_angle_deg,
                point_source_id: (frame.index % 65_536) as u16,
            });
        }
        out
    }
}
