//! The sweep's pitch against the ground the track runs over. A chord of the track gives the
//! slope the cart climbs, but where the slope changes (the foot or the top of a ramp) a 10 m
//! chord smears the change over 10 m of travel, and the points ahead and behind land
//! decimetres high or low. The ground the sensor sees ahead of and behind the cart is ground
//! the antenna also passes over, at a height the trajectory knows to centimetres while RTK
//! is fixed: the pitch that lays the seen ground on the track's heights is the sensor's pitch
//! at the kink too.

use kiddo::{ImmutableKdTree, SquaredEuclidean};

use gnss::Trajectory;

/// Spacing of the track samples, metres of travel.
const STEP_M: f64 = 0.25;
/// Farthest a ground point may lie from the track, horizontally, metres.
const NEAR_TRACK_M: f64 = 0.75;
/// Fewest ground points near the track, and the smallest spread of their distance along the
/// vehicle (metres, one sigma), for a pitch.
const MIN_POINTS: usize = 40;
const MIN_ALONG_SPREAD_M: f64 = 2.0;
/// Largest vertical sigma of a track sample that is used, metres: RTK fixed, not float.
const MAX_SIGMA_Z_M: f64 = 0.05;
/// Largest correction taken, radians (6 degrees); a larger one is a failure.
const MAX_CORRECTION_RAD: f64 = 0.105;

/// The antenna's height along its track, found by horizontal position.
pub struct TrackGround {
    tree: ImmutableKdTree<f64, 2>,
    /// Antenna height of each sample, CRS metres.
    z_m: Vec<f64>,
}

impl TrackGround {
    /// Samples `trajectory` every 0.25 m of travel, where its height is good to 5 cm (RTK
    /// fixed).
    pub fn new(trajectory: &Trajectory) -> TrackGround {
        let (t0, t1) = (trajectory.start().as_nanos(), trajectory.end().as_nanos());
        let mut cursor = trajectory.cursor();
        let mut xy: Vec<[f64; 2]> = Vec::new();
        let mut z_m = Vec::new();
        // 20 Hz is 6 cm apart at a walk and 1 m at 20 m/s: keep one per STEP_M travelled.
        let mut t = t0;
        while t <= t1 {
            let sample = cursor.at(timebase::GpsTime::from_nanos(t));
            // Float or bridged heights are off by decimetres: the ground there is not known.
            if let Some(s) = sample.filter(|s| s.sigma_position_m[2] <= MAX_SIGMA_Z_M) {
                let p = s.position_m;
                let far = xy
                    .last()
                    .is_none_or(|q| (p[0] - q[0]).hypot(p[1] - q[1]) >= STEP_M);
                if far {
                    xy.push([p[0], p[1]]);
                    z_m.push(p[2]);
                }
            }
            t += 50_000_000;
        }
        TrackGround {
            tree: ImmutableKdTree::new_from_slice(&xy),
            z_m,
        }
    }

    /// The antenna's height where the track passes within 0.75 m of `xy` (CRS
    /// metres), if it does.
    pub fn antenna_z_near(&self, xy: [f64; 2]) -> Option<f64> {
        if self.z_m.is_empty() {
            return None;
        }
        let n = self.tree.nearest_one::<SquaredEuclidean>(&xy);
        (n.distance <= NEAR_TRACK_M * NEAR_TRACK_M).then(|| self.z_m[n.item as usize])
    }
}

/// The pitch to add (radians, nose up) so that ground points lie on the track: each pair is a
/// point's distance ahead of the sensor along the vehicle (metres, negative behind) and the
/// antenna's height on the track there less the point's height as placed (metres). The height
/// of the antenna above the ground is the fit's constant. `None` with too few points, too
/// short a spread, or an implausible result.
pub fn pitch_correction(pairs: &[(f64, f64)]) -> Option<f64> {
    if pairs.len() < MIN_POINTS {
        return None;
    }
    let n = pairs.len() as f64;
    let (ma, md) = pairs
        .iter()
        .fold((0.0, 0.0), |(a, d), p| (a + p.0 / n, d + p.1 / n));
    let (saa, sad) = pairs.iter().fold((0.0, 0.0), |(aa, ad), p| {
        (aa + (p.0 - ma).powi(2), ad + (p.0 - ma) * (p.1 - md))
    });
    if saa / n < MIN_ALONG_SPREAD_M * MIN_ALONG_SPREAD_M {
        return None;
    }
    // Raising the nose by a small angle lifts a point `a` ahead by `a` times it.
    let k = sad / saa;
    (k.abs() <= MAX_CORRECTION_RAD).then_some(k)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A walk north at 1.2 m/s onto a 10 % ramp after 20 m: the heights are found beside the
    /// track, not away from it, and not where the fixes are only good to decimetres.
    #[test]
    fn track_heights_where_the_antenna_passed() {
        let path = |t: f64| {
            let y = 1.2 * t;
            [0.0, y, 1.5 + 0.1 * (y - 20.0).max(0.0)]
        };
        let ground = TrackGround::new(&crate::test_util::trajectory(40, path));
        for y in [5.0, 19.0, 30.0, 45.0] {
            let z = ground.antenna_z_near([0.5, y]).unwrap();
            // The ENU frame is at the first fix.
            let want = path(y / 1.2)[2] - path(0.0)[2];
            assert!((z - want).abs() < 0.02, "at {y} m: {z}, not {want}");
        }
        assert_eq!(ground.antenna_z_near([1.0, 30.0]), None);
        let float = crate::test_util::trajectory_with_up_sigma(40, path, 0.3);
        assert_eq!(TrackGround::new(&float).antenna_z_near([0.0, 30.0]), None);
    }

    /// Ground 2 m below the antenna on the track; the sweep as placed is pitched 1 degree
    /// nose down, so the ground 10 m ahead lands 17 cm low: the correction is +1 degree.
    #[test]
    fn lays_the_seen_ground_on_the_track() {
        let tilt = 1f64.to_radians();
        let pairs: Vec<(f64, f64)> = (-60..=60)
            .filter(|i: &i32| i.abs() >= 10)
            .map(|i| {
                let a = f64::from(i) * 0.25;
                (a, 2.0 + a * tilt.sin())
            })
            .collect();
        let k = pitch_correction(&pairs).unwrap();
        assert!((k - tilt).abs() < 1e-4, "{k}");
        // All ahead and close together: no pitch.
        let near: Vec<_> = (0..100).map(|i| (4.0 + 0.01 * f64::from(i), 2.0)).collect();
        assert_eq!(pitch_correction(&near), None);
    }
}
