//! The scripted drive: segments of standing, straight driving and turning at given speeds,
//! following the scene's ground (so ramps give pitch and cross slopes roll), plus the cart's
//! roll and pitch oscillation on uneven ground (the thesis's "resonance").
//!
//! Vehicle frame: x right, y forward, z up, origin on the ground between the wheels. Attitude:
//! heading clockwise from north, pitch nose-up positive (about the vehicle x axis), roll right
//! side down positive (about the vehicle y axis); the vehicle-to-ENU rotation is
//! `R = Rz(-heading) * Rx(pitch) * Ry(roll)`.

use nalgebra::{Matrix3, Rotation3, Vector3};
use serde::{Deserialize, Serialize};

use crate::scene::Scene;
use crate::{Error, Result};

/// One piece of the drive.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum Segment {
    /// Stand still.
    Stop {
        /// Seconds.
        duration_s: f64,
    },
    /// Drive straight on.
    Straight {
        /// Metres.
        length_m: f64,
        /// Speed, m/s.
        speed_mps: f64,
    },
    /// Turn on a circle; positive angles turn right (clockwise seen from above).
    Turn {
        /// Degrees of heading change.
        angle_deg: f64,
        /// Radius, metres.
        radius_m: f64,
        /// Speed, m/s.
        speed_mps: f64,
    },
    /// A curvature-continuous turn, as roads and people steer: the curvature ramps linearly
    /// from zero to `1 / radius_m` over `ramp_m` of travel (a clothoid), holds, and ramps back
    /// to zero over the last `ramp_m`. Positive angles turn right. When the angle is too small
    /// for the ramps at that radius, the turn is all ramp and peaks at a smaller radius.
    Curve {
        /// Degrees of heading change.
        angle_deg: f64,
        /// Radius of the middle arc, metres.
        radius_m: f64,
        /// Travel over which the curvature ramps in (and again out), metres.
        ramp_m: f64,
        /// Speed, m/s.
        speed_mps: f64,
    },
}

/// How a segment's curvature (1/m, positive right) runs over its share of time `f` (0 to 1).
#[derive(Clone, Copy, Debug)]
enum Curvature {
    /// The same all through: straights, stops, circular turns.
    Constant(f64),
    /// Zero, ramping to `peak` over the first `ramp` share, holding, ramping back over the
    /// last `ramp` share.
    Ramped { peak: f64, ramp: f64 },
}

impl Curvature {
    fn at(&self, f: f64) -> f64 {
        match *self {
            Curvature::Constant(k) => k,
            Curvature::Ramped { peak, ramp } => {
                let edge = f.min(1.0 - f).max(0.0);
                if ramp > 0.0 && edge < ramp {
                    peak * edge / ramp
                } else {
                    peak
                }
            }
        }
    }
}

/// Length (metres) and curvature profile of a [`Segment::Curve`]: the arc between the ramps
/// has length `angle / k - ramp`; with no room for it, the ramps meet at a peak of
/// `angle / ramp`.
fn curve_plan(angle_rad: f64, radius_m: f64, ramp_m: f64) -> (f64, Curvature) {
    let k = 1.0 / radius_m;
    let sign = angle_rad.signum();
    let arc = angle_rad.abs() / k - ramp_m;
    if arc >= 0.0 {
        let len = arc + 2.0 * ramp_m;
        let ramp = if len > 0.0 { ramp_m / len } else { 0.0 };
        (
            len,
            Curvature::Ramped {
                peak: sign * k,
                ramp,
            },
        )
    } else {
        let peak = angle_rad.abs() / ramp_m;
        (
            2.0 * ramp_m,
            Curvature::Ramped {
                peak: sign * peak,
                ramp: 0.5,
            },
        )
    }
}

/// The oscillation of a cart on uneven ground: roll and pitch sinusoids whose amplitude grows
/// with speed (full amplitude at `reference_speed_mps`, none standing).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Resonance {
    /// Pitch amplitude, degrees.
    pub pitch_deg: f64,
    /// Pitch frequency, Hz.
    pub pitch_hz: f64,
    /// Roll amplitude, degrees.
    pub roll_deg: f64,
    /// Roll frequency, Hz.
    pub roll_hz: f64,
    /// Speed of full amplitude, m/s.
    pub reference_speed_mps: f64,
}

impl Default for Resonance {
    /// About a degree at 1.6 and 1.1 Hz at walking speed: a push cart on a new sidewalk.
    fn default() -> Self {
        Resonance {
            pitch_deg: 0.8,
            pitch_hz: 1.6,
            roll_deg: 0.6,
            roll_hz: 1.1,
            reference_speed_mps: 1.2,
        }
    }
}

/// The drive as described: a start point and heading, segments, speed changes, resonance.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PathFile {
    /// Start, ENU x/y metres.
    pub start_m: [f64; 2],
    /// Start heading, degrees clockwise from north.
    pub heading_deg: f64,
    /// Segments in order.
    pub segments: Vec<Segment>,
    /// Seconds over which speed changes at a segment boundary (linear ramp).
    #[serde(default = "default_ramp_s")]
    pub speed_change_s: f64,
    /// Roll and pitch oscillation.
    #[serde(default)]
    pub resonance: Resonance,
    /// Length of the drive, seconds: shorter cuts it, longer has the vehicle stand at the end;
    /// `None` is the segments' own length.
    #[serde(default)]
    pub duration_s: Option<f64>,
}

fn default_ramp_s() -> f64 {
    2.0
}

/// The vehicle's pose at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    /// Vehicle origin, ENU metres.
    pub position_m: Vector3<f64>,
    /// Vehicle-to-ENU rotation.
    pub rotation: Rotation3<f64>,
    /// Heading, radians clockwise from north.
    pub heading_rad: f64,
    /// Pitch, radians, nose up.
    pub pitch_rad: f64,
    /// Roll, radians, right side down.
    pub roll_rad: f64,
    /// Speed, m/s.
    pub speed_mps: f64,
}

/// Sample spacing of the precomputed path, seconds.
const STEP_S: f64 = 0.001;

/// The drive, sampled every millisecond and interpolated between samples.
#[derive(Clone, Debug)]
pub struct Path {
    /// The description.
    pub file: PathFile,
    /// x, y, heading, speed at each sample.
    samples: Vec<[f64; 4]>,
}

impl Path {
    /// Integrates the segments on a 1 ms grid.
    ///
    /// ```
    /// use lidarfuse_sim::{Path, PathFile, Segment};
    /// let file = PathFile {
    ///     segments: vec![Segment::Straight { length_m: 12.0, speed_mps: 1.2 }],
    ///     speed_change_s: 0.0,
    ///     ..lidarfuse_sim::default_path()
    /// };
    /// let path = Path::new(file).unwrap();
    /// assert!((path.duration_s() - 10.0).abs() < 1e-3);
    /// ```
    pub fn new(file: PathFile) -> Result<Path> {
        // Per segment: duration and target speed.
        let mut plan = Vec::new();
        for (i, s) in file.segments.iter().enumerate() {
            let bad = |w: &str| Error::Path(format!("segment {i}: {w}"));
            match *s {
                Segment::Stop { duration_s } if duration_s > 0.0 => {
                    plan.push((duration_s, 0.0, Curvature::Constant(0.0)))
                }
                Segment::Straight {
                    length_m,
                    speed_mps,
                } if length_m > 0.0 && speed_mps > 0.0 => {
                    plan.push((length_m / speed_mps, speed_mps, Curvature::Constant(0.0)))
                }
                Segment::Turn {
                    angle_deg,
                    radius_m,
                    speed_mps,
                } if radius_m > 0.0 && speed_mps > 0.0 => {
                    let len = angle_deg.abs().to_radians() * radius_m;
                    let k = Curvature::Constant(angle_deg.signum() / radius_m);
                    plan.push((len / speed_mps, speed_mps, k))
                }
                Segment::Curve {
                    angle_deg,
                    radius_m,
                    ramp_m,
                    speed_mps,
                } if radius_m > 0.0 && speed_mps > 0.0 && ramp_m > 0.0 && angle_deg != 0.0 => {
                    let (len, k) = curve_plan(angle_deg.to_radians(), radius_m, ramp_m);
                    plan.push((len / speed_mps, speed_mps, k))
                }
                _ => return Err(bad("durations, lengths, radii and speeds must be positive")),
            }
        }
        if plan.is_empty() {
            return Err(Error::Path("no segments".into()));
        }
        let planned: f64 = plan.iter().map(|p| p.0).sum();
        // Past the last segment the vehicle brakes and stands.
        plan.push((f64::INFINITY, 0.0, Curvature::Constant(0.0)));
        let total = match file.duration_s {
            Some(d) if d > 0.0 => d,
            Some(_) => return Err(Error::Path("duration must be positive".into())),
            None => planned,
        };
        let n = (total / STEP_S).ceil() as usize + 1;
        let mut samples = Vec::with_capacity(n);
        let (mut x, mut y, mut h) = (
            file.start_m[0],
            file.start_m[1],
            file.heading_deg.to_radians(),
        );
        let (mut seg, mut seg_start, mut prev_speed) = (0usize, 0.0f64, 0.0f64);
        for k in 0..n {
            let t = k as f64 * STEP_S;
            while seg + 1 < plan.len() && t >= seg_start + plan[seg].0 {
                prev_speed = plan[seg].1;
                seg_start += plan[seg].0;
                seg += 1;
            }
            let (duration, target, profile) = plan[seg];
            let into = t - seg_start;
            let curvature = profile.at(into / duration);
            // The speed ramps from the previous segment's over `speed_change_s` (the segment's
            // time is its length at the target speed; the ramp's lost or gained distance is
            // small and only shifts where the drive ends).
            let speed = if file.speed_change_s > 0.0 && into < file.speed_change_s {
                prev_speed + (target - prev_speed) * into / file.speed_change_s
            } else {
                target
            };
            samples.push([x, y, h, speed]);
            x += speed * h.sin() * STEP_S;
            y += speed * h.cos() * STEP_S;
            h += speed * curvature * STEP_S;
        }
        Ok(Path { file, samples })
    }

    /// Duration of the drive, seconds.
    pub fn duration_s(&self) -> f64 {
        (self.samples.len() - 1) as f64 * STEP_S
    }

    /// The vehicle's horizontal position at `t_s` seconds from the start (clamped), ENU metres:
    /// what a scene is laid out around (see [`crate::suite`]).
    pub fn position_xy(&self, t_s: f64) -> [f64; 2] {
        let [x, y, ..] = self.planar(t_s);
        [x, y]
    }

    /// Horizontal state at `t_s` seconds from the start (clamped): x, y, heading, speed.
    fn planar(&self, t_s: f64) -> [f64; 4] {
        let f = (t_s / STEP_S).clamp(0.0, (self.samples.len() - 1) as f64);
        let i = (f.floor() as usize).min(self.samples.len() - 2);
        let w = f - i as f64;
        let (a, b) = (self.samples[i], self.samples[i + 1]);
        std::array::from_fn(|k| a[k] + w * (b[k] - a[k]))
    }

    /// The vehicle pose at `t_s` seconds from the start, on the scene's ground.
    ///
    /// ```
    /// use lidarfuse_sim::{default_path, default_scene, Path, Scene};
    /// let scene = Scene::new(default_scene()).unwrap();
    /// let path = Path::new(default_path()).unwrap();
    /// // 20 s in: walking north at 1.2 m/s, on flat ground.
    /// let pose = path.pose(&scene, 20.0);
    /// assert!(pose.heading_rad.abs() < 1e-9 && (pose.speed_mps - 1.2).abs() < 1e-9);
    /// assert_eq!(pose.position_m.z, 0.0);
    /// ```
    pub fn pose(&self, scene: &Scene, t_s: f64) -> Pose {
        let [x, y, heading, speed] = self.planar(t_s);
        let ground = |x: f64, y: f64| scene.ground_height(x, y).unwrap_or(0.0);
        let z = ground(x, y);
        // Slopes along and across the heading, over the wheelbase scale (0.5 m either side).
        let (s, c) = heading.sin_cos();
        let d = 0.5;
        let along = (ground(x + d * s, y + d * c) - ground(x - d * s, y - d * c)) / (2.0 * d);
        let across = (ground(x + d * c, y - d * s) - ground(x - d * c, y + d * s)) / (2.0 * d);
        let r = &self.file.resonance;
        let amp = if r.reference_speed_mps > 0.0 {
            (speed / r.reference_speed_mps).min(2.0)
        } else {
            0.0
        };
        let tau = std::f64::consts::TAU;
        let pitch = along.atan() + amp * r.pitch_deg.to_radians() * (tau * r.pitch_hz * t_s).sin();
        let roll =
            -across.atan() + amp * r.roll_deg.to_radians() * (tau * r.roll_hz * t_s + 1.0).sin();
        let rotation = vehicle_rotation(heading, pitch, roll);
        Pose {
            position_m: Vector3::new(x, y, z),
            rotation,
            heading_rad: heading,
            pitch_rad: pitch,
            roll_rad: roll,
            speed_mps: speed,
        }
    }
}

/// `Rz(-heading) * Rx(pitch) * Ry(roll)`: vehicle (x right, y forward, z up) to ENU.
pub fn vehicle_rotation(heading_rad: f64, pitch_rad: f64, roll_rad: f64) -> Rotation3<f64> {
    let rz = Rotation3::from_axis_angle(&Vector3::z_axis(), -heading_rad);
    let rx = Rotation3::from_axis_angle(&Vector3::x_axis(), pitch_rad);
    let ry = Rotation3::from_axis_angle(&Vector3::y_axis(), roll_rad);
    rz * rx * ry
}

/// The rotation's matrix, for callers that want plain numbers.
pub fn matrix(r: &Rotation3<f64>) -> Matrix3<f64> {
    *r.matrix()
}
