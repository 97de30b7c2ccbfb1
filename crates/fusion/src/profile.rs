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
    /// Horizontal position of each sample, CRS metres.
    xy: Vec<[f64; 2]>,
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
            xy,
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

    /// The samples that can answer [`Self::antenna_z_near`] within `reach_m` (metres) of
    /// `centre_m` (CRS metres), binned for one sweep.
    pub fn near(&self, centre_m: [f64; 2], reach_m: f64) -> GroundNear<'_> {
        // One cell of margin each side of the box the grid answers, and one more so that
        // the cells around a query on the box's edge exist.
        let half = reach_m + 2.0 * NEAR_TRACK_M;
        let cells = (2.0 * half / NEAR_TRACK_M).ceil() as usize + 1;
        let min_m = [centre_m[0] - half, centre_m[1] - half];
        let inner_m = [
            [centre_m[0] - reach_m, centre_m[1] - reach_m],
            [centre_m[0] + reach_m, centre_m[1] + reach_m],
        ];
        let mut near = GroundNear {
            ground: self,
            min_m,
            inner_m,
            dims: [cells, cells],
            head: vec![u32::MAX; cells * cells],
            next: Vec::new(),
            samples: Vec::new(),
        };
        if self.z_m.is_empty() {
            return near;
        }
        // Every sample in the grid's square lies within its half diagonal.
        let r = half * std::f64::consts::SQRT_2;
        let mut found = self
            .tree
            .within_unsorted::<SquaredEuclidean>(&centre_m, r * r);
        // Binned in the tree's item order, whatever order the search returned them in.
        found.sort_unstable_by_key(|n| n.item);
        for n in found {
            let p = self.xy[n.item as usize];
            let i = ((p[0] - min_m[0]) / NEAR_TRACK_M).floor();
            let j = ((p[1] - min_m[1]) / NEAR_TRACK_M).floor();
            if i < 0.0 || j < 0.0 || i >= cells as f64 || j >= cells as f64 {
                continue;
            }
            let cell = j as usize * cells + i as usize;
            near.next.push(near.head[cell]);
            near.head[cell] = near.samples.len() as u32;
            near.samples.push((p, self.z_m[n.item as usize]));
        }
        near
    }
}

/// The track samples within reach of one sweep's sensor, binned in a dense grid of cells
/// 0.75 m wide: [`TrackGround::antenna_z_near`]'s answer for the sweep's points from the 3 x 3
/// cells around each, instead of a tree search per point. Points beyond the reach are
/// answered by the tree, so the answers are the same everywhere.
pub struct GroundNear<'a> {
    ground: &'a TrackGround,
    /// South-west corner of the grid, CRS metres.
    min_m: [f64; 2],
    /// Queries inside this box are answered from the grid, CRS metres.
    inner_m: [[f64; 2]; 2],
    /// Cells east and north.
    dims: [usize; 2],
    /// First sample of each cell (`u32::MAX`: none), then the next in the same cell.
    head: Vec<u32>,
    next: Vec<u32>,
    /// The binned samples: horizontal position (CRS metres) and antenna height.
    samples: Vec<([f64; 2], f64)>,
}

impl GroundNear<'_> {
    /// As [`TrackGround::antenna_z_near`].
    #[inline]
    pub fn antenna_z_near(&self, xy: [f64; 2]) -> Option<f64> {
        let [lo, hi] = self.inner_m;
        let inside = (xy[0] >= lo[0]) & (xy[0] <= hi[0]) & (xy[1] >= lo[1]) & (xy[1] <= hi[1]);
        if !inside {
            return self.ground.antenna_z_near(xy);
        }
        // Inside the box, the 3 x 3 cells around `xy` exist and hold every sample within
        // NEAR_TRACK_M of it.
        let i = ((xy[0] - self.min_m[0]) / NEAR_TRACK_M) as usize;
        let j = ((xy[1] - self.min_m[1]) / NEAR_TRACK_M) as usize;
        let mut best: Option<(f64, f64)> = None;
        for row in j - 1..=j + 1 {
            for col in i - 1..=i + 1 {
                let mut k = self.head[row * self.dims[0] + col];
                while k != u32::MAX {
                    let (p, z) = self.samples[k as usize];
                    let (dx, dy) = (p[0] - xy[0], p[1] - xy[1]);
                    let d2 = dx * dx + dy * dy;
                    if best.is_none_or(|b| d2 < b.0) {
                        best = Some((d2, z));
                    }
                    k = self.next[k as usize];
                }
            }
        }
        best.and_then(|(d2, z)| (d2 <= NEAR_TRACK_M * NEAR_TRACK_M).then_some(z))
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

    /// The grid of one sweep answers exactly as the tree, inside its reach, on its edges and
    /// beyond it, on a track that loops back over itself (two passes near the same point).
    #[test]
    fn sweep_grid_answers_as_the_tree() {
        // A circle of 15 m radius walked at 1.2 m/s for 120 s: one and a half laps.
        let path = |t: f64| {
            let a = 1.2 * t / 15.0;
            [15.0 * a.sin(), 15.0 - 15.0 * a.cos(), 0.02 * t]
        };
        let ground = TrackGround::new(&crate::test_util::trajectory(120, path));
        let dx = crate::test_util::spread(7, 4000, 2);
        let dy = crate::test_util::spread(11, 4000, 2);
        for centre in [[0.0, 0.0], [15.0, 15.0], [-40.0, 3.0]] {
            let near = ground.near(centre, 10.0);
            let mut answered = 0;
            for (x, y) in dx.iter().zip(&dy) {
                // Up to 50 m from the centre, so inside and outside the 10 m reach.
                let q = [centre[0] + 5.0 * x, centre[1] + 5.0 * y];
                assert_eq!(near.antenna_z_near(q), ground.antenna_z_near(q), "{q:?}");
                answered += usize::from(near.antenna_z_near(q).is_some());
            }
            let edge = [centre[0] + 10.0, centre[1]];
            assert_eq!(near.antenna_z_near(edge), ground.antenna_z_near(edge));
            if centre[0] == 0.0 {
                assert!(answered > 100, "{answered}");
            }
        }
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
