//! Levelling against the ground: the sensor's roll and pitch relative to the ground it stands
//! on, per sweep, from the sweep's own ground points.
//!
//! One antenna sees neither roll nor the cart's rocking on uneven ground (the thesis's
//! "resonance", about a degree at a couple of hertz), and a degree is 35 cm of height 20 m
//! away. The ground around the vehicle is seen in every sweep, though: in the vehicle frame it
//! is the plane `z = a x + b y + c`, and its tilt is the sensor's tilt against it (small angles:
//! roll = a, pitch = -b for `R = Rz(-heading) Rx(pitch) Ry(roll)`). Because the rocking moves
//! within the 100 ms sweep, `a` and `b` are fitted as linear in time. The fit is least squares
//! on the points near the plane, with the band narrowed over a few rounds, so walls, cars and
//! people fall out. What it measures is the tilt against the local ground: the ground's own
//! slope along the track comes from the trajectory ([`crate::attitude`]), and its slope across
//! the track is taken as zero (nothing without an IMU can see it).

use nalgebra::{Matrix5, Rotation3, Vector3, Vector5};
use timebase::GpsTime;
use vlp16::Point;

/// Where ground points are looked for and how many make a fit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LevelOptions {
    /// Nearest horizontal distance from the sensor, metres (keeps the cart and its pushers out).
    pub min_distance_m: f64,
    /// Farthest horizontal distance, metres (the ground nearby is the ground the wheels are on).
    pub max_distance_m: f64,
    /// Fewest ground points for a fit (of every third point); a sweep with fewer keeps the
    /// trajectory's attitude.
    pub min_points: usize,
    /// Largest tilt accepted, radians; a larger fit is taken for a failure (no ground in view).
    pub max_tilt_rad: f64,
}

impl Default for LevelOptions {
    /// Ground 2.5 m to 15 m away, at least 300 points, at most 5 degrees.
    fn default() -> Self {
        LevelOptions {
            min_distance_m: 2.5,
            max_distance_m: 15.0,
            min_points: 300,
            max_tilt_rad: 5f64.to_radians(),
        }
    }
}

/// The sensor's tilt against the ground through one sweep: roll and pitch, radians, linear in
/// time around the sweep's middle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tilt {
    /// Middle of the sweep.
    pub mid: GpsTime,
    /// Roll (right side down positive) at `mid`, and its rate per second.
    pub roll_rad: [f64; 2],
    /// Pitch (nose up positive) at `mid`, and its rate per second.
    pub pitch_rad: [f64; 2],
    /// The ground's height at the sensor in the vehicle frame, metres (negative: below it):
    /// the cart rocks about its wheels, this far below the sensor.
    pub ground_m: f64,
    /// Ground points the fit used.
    pub points: usize,
    /// RMS distance of those points to the fitted ground, metres.
    pub rms_m: f64,
}

impl Tilt {
    /// Roll and pitch at `t`, radians.
    #[inline]
    pub fn at(&self, t: GpsTime) -> (f64, f64) {
        let tau = (t.as_nanos() - self.mid.as_nanos()) as f64 * 1e-9;
        (
            self.roll_rad[0] + self.roll_rad[1] * tau,
            self.pitch_rad[0] + self.pitch_rad[1] * tau,
        )
    }
}

impl Tilt {
    /// Whether a point at `v` (vehicle frame, metres) fired at `t` is surely ground: inside
    /// the ring the fit looked at (`opts`'s distances) and within three times the fit's RMS of
    /// the fitted plane (at least 3 cm, at most 10 cm), so kerbs, grass tufts and feet stay
    /// unclassified.
    #[inline]
    pub fn is_ground(&self, v: [f64; 3], t: GpsTime, opts: &LevelOptions) -> bool {
        let r2 = v[0] * v[0] + v[1] * v[1];
        if r2 < opts.min_distance_m.powi(2) || r2 > opts.max_distance_m.powi(2) {
            return false;
        }
        let (roll, pitch) = self.at(t);
        let plane = roll * v[0] - pitch * v[1] + self.ground_m;
        (v[2] - plane).abs() <= (3.0 * self.rms_m).clamp(0.03, 0.10)
    }
}

/// Every this many points of a sweep is a ground candidate.
const CANDIDATE_STRIDE: usize = 3;

/// Bands of the successive fits around the current plane, metres.
const BANDS_M: [f64; 4] = [0.4, 0.2, 0.08, 0.05];

/// Fits the ground of one sweep. `sensor_to_vehicle` is the boresight rotation. `None` when
/// the sweep shows too little ground.
pub fn ground_tilt(
    points: &[Point],
    sensor_to_vehicle: &Rotation3<f64>,
    opts: &LevelOptions,
) -> Option<Tilt> {
    let (first, last) = (points.first()?.time, points.last()?.time);
    let mid_ns = first.as_nanos() + (last.as_nanos() - first.as_nanos()) / 2;
    let (r2_min, r2_max) = (opts.min_distance_m.powi(2), opts.max_distance_m.powi(2));
    // Candidates below the sensor in the vehicle frame: x, y, z (metres), time from mid (s).
    // Every third point is plenty (a sweep has thousands on the ground) and a third the cost.
    let level = *sensor_to_vehicle == Rotation3::identity();
    let mut cand: Vec<[f64; 4]> = Vec::with_capacity(points.len() / CANDIDATE_STRIDE + 1);
    for p in points.iter().step_by(CANDIDATE_STRIDE) {
        let s = Vector3::new(f64::from(p.x_m), f64::from(p.y_m), f64::from(p.z_m));
        let v = if level { s } else { sensor_to_vehicle * s };
        let r2 = v.x * v.x + v.y * v.y;
        if v.z < 0.0 && r2 >= r2_min && r2 <= r2_max {
            cand.push([v.x, v.y, v.z, (p.time.as_nanos() - mid_ns) as f64 * 1e-9]);
        }
    }
    if cand.len() < opts.min_points {
        return None;
    }
    // Start from a level plane at a low height: the ground is the lowest large surface.
    let k = cand.len() / 5;
    let mut zs: Vec<f64> = cand.iter().map(|c| c[2]).collect();
    let (_, &mut z20, _) = zs.select_nth_unstable_by(k, f64::total_cmp);
    let mut theta = Vector5::new(0.0, 0.0, 0.0, 0.0, z20);
    let model = |th: &Vector5<f64>, c: &[f64; 4]| {
        (th[0] + th[1] * c[3]) * c[0] + (th[2] + th[3] * c[3]) * c[1] + th[4]
    };
    let mut used = 0;
    let mut sq = 0.0;
    for band in BANDS_M {
        // The normal equations' upper triangle (`ata` is symmetric) and right-hand side.
        let mut upper = [0.0f64; 15];
        let mut atz = Vector5::<f64>::zeros();
        used = 0;
        for c in &cand {
            if (c[2] - model(&theta, c)).abs() > band {
                continue;
            }
            let row = [c[0], c[3] * c[0], c[1], c[3] * c[1], 1.0];
            let mut k = 0;
            for i in 0..5 {
                for j in i..5 {
                    upper[k] += row[i] * row[j];
                    k += 1;
                }
                atz[i] += row[i] * c[2];
            }
            used += 1;
        }
        let mut ata = Matrix5::<f64>::zeros();
        let mut k = 0;
        for i in 0..5 {
            for j in i..5 {
                ata[(i, j)] = upper[k];
                ata[(j, i)] = upper[k];
                k += 1;
            }
        }
        if used < opts.min_points {
            return None;
        }
        theta = ata.cholesky()?.solve(&atz);
        // Only the points of the last band remain candidates for the next.
        cand.retain(|c| (c[2] - model(&theta, c)).abs() <= band);
    }
    for c in &cand {
        sq += (c[2] - model(&theta, c)).powi(2);
    }
    let tilt = Tilt {
        mid: GpsTime::from_nanos(mid_ns),
        roll_rad: [theta[0], theta[1]],
        pitch_rad: [-theta[2], -theta[3]],
        ground_m: theta[4],
        points: used,
        rms_m: (sq / cand.len().max(1) as f64).sqrt(),
    };
    let worst = theta[0].abs().max(theta[2].abs());
    (worst.is_finite() && worst <= opts.max_tilt_rad.tan()).then_some(tilt)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A sweep of ground rocking in roll through the sweep (0.5 degrees at its middle, 8
    /// degrees per second) with a wall in view: the fit finds the roll, its rate and the
    /// ground's height, and ignores the wall.
    #[test]
    fn rocking_sweep_with_a_wall() {
        let (r0, r1) = (0.5f64.to_radians(), 8f64.to_radians());
        let n = 20_000;
        let mut points = Vec::new();
        for i in 0..n {
            let tau = (i as f64 / n as f64 - 0.5) * 0.1;
            let az = i as f64 / n as f64 * std::f64::consts::TAU;
            let r = 3.0 + (i % 7) as f64 * 1.5;
            let (x, y) = (r * az.sin(), r * az.cos());
            // Half the points with x > 6 m are on a wall, 0.3 m to 3.3 m above the ground.
            let z = if x > 6.0 && i % 2 == 0 {
                -0.9 + (i % 30) as f64 * 0.1
            } else {
                -1.2 + (r0 + r1 * tau) * x
            };
            points.push(Point {
                x_m: x as f32,
                y_m: y as f32,
                z_m: z as f32,
                time: GpsTime::from_nanos(1_000_000_000 + (tau * 1e9) as i64),
                ..Default::default()
            });
        }
        let t = ground_tilt(&points, &Rotation3::identity(), &LevelOptions::default()).unwrap();
        assert!((t.roll_rad[0] - r0).abs() < 0.01f64.to_radians(), "{:?}", t);
        assert!((t.roll_rad[1] - r1).abs() < 0.2f64.to_radians(), "{:?}", t);
        assert!(t.pitch_rad[0].abs() < 0.01f64.to_radians(), "{:?}", t);
        assert!((t.ground_m + 1.2).abs() < 0.005, "{:?}", t);
    }
}

/// The examples of the items above, run as tests (their module is private, so rustdoc cannot run them).
#[cfg(test)]
mod examples {
    /// `Tilt::is_ground`.
    #[test]
    fn tilt_is_ground() {
        use crate::level::{LevelOptions, Tilt};
        use timebase::GpsTime;
        let t = Tilt {
            mid: GpsTime::from_nanos(0),
            roll_rad: [0.0; 2],
            pitch_rad: [0.0; 2],
            ground_m: -1.2,
            points: 1000,
            rms_m: 0.01,
        };
        let o = LevelOptions::default();
        assert!(t.is_ground([5.0, 0.0, -1.21], GpsTime::from_nanos(0), &o));
        assert!(!t.is_ground([5.0, 0.0, -1.0], GpsTime::from_nanos(0), &o)); // 20 cm above
        assert!(!t.is_ground([30.0, 0.0, -1.2], GpsTime::from_nanos(0), &o)); // beyond the fit
    }

    /// `ground_tilt`.
    #[test]
    fn ground_tilt() {
        use crate::level::{ground_tilt, LevelOptions};
        use timebase::GpsTime;
        // A sensor 1.2 m above flat ground, pitched 1 degree nose up: the ground ahead (+y) is seen
        // lower, the ground behind higher.
        let pitch = 1f64.to_radians();
        let mut points = Vec::new();
        for i in 0..3000 {
            let az = i as f64 * 0.0314;
            let r = 3.0 + (i % 10) as f64;
            let (x, y) = (r * az.sin(), r * az.cos());
            let z = -1.2 - pitch * y;
            points.push(vlp16::Point {
                x_m: x as f32,
                y_m: y as f32,
                z_m: z as f32,
                time: GpsTime::from_nanos(i * 50_000),
                ..Default::default()
            });
        }
        let tilt = ground_tilt(
            &points,
            &nalgebra::Rotation3::identity(),
            &LevelOptions::default(),
        )
        .unwrap();
        let (roll, p) = tilt.at(GpsTime::from_nanos(50_000_000));
        assert!(roll.abs() < 1e-4 && (p - pitch).abs() < 1e-4);
    }
}
