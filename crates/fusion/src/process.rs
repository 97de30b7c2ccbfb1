//! The main job, first version: decoded frames placed with the trajectory, point by point,
//! cropped and range-limited, written to LAS/LAZ.
//!
//! Each point gets the pose at its own firing sequence (`Motion::PerPoint`, motion
//! compensation inside the sweep), or, as olp did, every point of a frame the pose at the frame's first
//! firing (`Motion::PerFrame`). Frames outside the trajectory's time span are dropped and
//! counted, never placed at a stale pose; with no overlap at all, processing is an error.

use gnss::Trajectory;
use timebase::GpsTime;
use vlp16::Frame;

use crate::pose::{Extrinsics, Pose};
use crate::writer::{LasWriter, OutPoint};
use crate::{Error, Result};

/// One VLP-16 firing sequence, nanoseconds (manual: 55.296 µs).
const SEQUENCE_NS: i64 = 55_296;

/// How poses follow the motion.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Motion {
    /// The pose at each point's firing time.
    #[default]
    PerPoint,
    /// One pose per frame, at its first firing (olp's method, for comparison).
    PerFrame,
}

/// A box in the sensor frame, metres: points inside are removed (the people pushing the cart).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CropBox {
    /// Lowest corner, sensor frame.
    pub min_m: [f64; 3],
    /// Highest corner, sensor frame.
    pub max_m: [f64; 3],
}

impl Default for CropBox {
    /// olp's 2 m x 2 m column around the sensor, all heights.
    fn default() -> Self {
        CropBox {
            min_m: [-1.0, -1.0, f64::NEG_INFINITY],
            max_m: [1.0, 1.0, f64::INFINITY],
        }
    }
}

impl CropBox {
    fn contains(&self, p: [f64; 3]) -> bool {
        (0..3).all(|i| p[i] >= self.min_m[i] && p[i] <= self.max_m[i])
    }
}

/// Settings of [`process`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ProcessOptions {
    /// Sensor placement.
    pub extrinsics: Extrinsics,
    /// Per point or per frame.
    pub motion: Motion,
    /// Points to remove, sensor frame; `None` keeps all.
    pub crop: Option<CropBox>,
    /// Shortest and longest range kept, metres.
    pub range_m: [f64; 2],
}

impl Default for ProcessOptions {
    fn default() -> Self {
        ProcessOptions {
            extrinsics: Extrinsics::default(),
            motion: Motion::PerPoint,
            crop: Some(CropBox::default()),
            range_m: [0.5, 100.0],
        }
    }
}

/// What processing did, in counts.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub struct ProcessReport {
    /// Frames read.
    pub frames: u64,
    /// Frames dropped because the trajectory does not cover them.
    pub frames_outside: u64,
    /// Points in the frames used.
    pub points_in: u64,
    /// Points removed by the crop box.
    pub cropped: u64,
    /// Points removed by the range limits.
    pub out_of_range: u64,
    /// Points without a pose (a firing outside the trajectory in a frame straddling its end).
    pub unposed: u64,
    /// Points written.
    pub written: u64,
}

/// Places every frame's points with `trajectory` and writes them through `out`.
pub fn process(
    frames: impl IntoIterator<Item = vlp16::Result<Frame>>,
    trajectory: &Trajectory,
    opts: &ProcessOptions,
    out: &mut LasWriter,
) -> Result<ProcessReport> {
    let mut r = ProcessReport::default();
    let mut cursor = trajectory.cursor();
    let (start, end) = (trajectory.start(), trajectory.end());
    let pose_at = |s: &gnss::Sample| {
        Pose::new(
            s.position_m,
            s.heading_rad,
            s.pitch_rad,
            s.grid_scale,
            &opts.extrinsics,
        )
    };
    for frame in frames {
        let frame = frame.map_err(|e| Error::Input {
            message: e.to_string(),
        })?;
        r.frames += 1;
        let (Some(first), Some(last)) = (frame.first_time, frame.last_time) else {
            continue;
        };
        if last < start || first > end {
            r.frames_outside += 1;
            continue;
        }
        r.points_in += frame.points.len() as u64;
        let frame_pose = match opts.motion {
            Motion::PerFrame => cursor.at(first.max(start)).map(|s| pose_at(&s)),
            Motion::PerPoint => None,
        };
        // Per point, the pose is queried once per firing sequence (the lasers of one sequence
        // fire within 37 µs: at 20 m/s that is under a millimetre of travel).
        let mut cached: Option<(GpsTime, Pose)> = None;
        for p in &frame.points {
            let s = [f64::from(p.x_m), f64::from(p.y_m), f64::from(p.z_m)];
            if opts.crop.is_some_and(|c| c.contains(s)) {
                r.cropped += 1;
                continue;
            }
            let range = (s[0] * s[0] + s[1] * s[1] + s[2] * s[2]).sqrt();
            if range < opts.range_m[0] || range > opts.range_m[1] {
                r.out_of_range += 1;
                continue;
            }
            let pose = match (frame_pose, cached) {
                (Some(p), _) => p,
                (None, Some((t, pose)))
                    if (p.time.as_nanos() - t.as_nanos()).abs() < SEQUENCE_NS =>
                {
                    pose
                }
                (None, _) => match cursor.at(p.time) {
                    Some(sample) => {
                        let pose = pose_at(&sample);
                        cached = Some((p.time, pose));
                        pose
                    }
                    None => {
                        r.unposed += 1;
                        continue;
                    }
                },
            };
            out.write(&OutPoint {
                xyz_m: pose.apply(s),
                time: p.time,
                intensity: p.intensity,
                return_number: p.ret.number(),
                number_of_returns: p.ret.count(),
                laser_id: p.laser_id,
                scan_angle_deg: s[2].atan2(s[0].hypot(s[1])).to_degrees() as f32,
                point_source_id: (frame.index % 65_536) as u16,
            })?;
            r.written += 1;
        }
    }
    if r.frames > 0 && r.frames_outside == r.frames {
        return Err(Error::NoOverlap {
            frames: r.frames,
            start: start.to_utc().to_string(),
            end: end.to_utc().to_string(),
        });
    }
    Ok(r)
}
