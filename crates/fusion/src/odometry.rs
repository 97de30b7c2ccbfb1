//! LiDAR odometry across GNSS gaps: where the RTK receiver drops out or only floats, the
//! trajectory is the phone's and the dynamics', off by decimetres and degrees. The sweeps see
//! the same walls from one to the next, so their relative motion is known to millimetres.
//! Here consecutive levelled sweeps are aligned (point-to-point ICP in the horizontal plane:
//! x, y and heading; kiddo's k-d tree for the neighbours), chained from the last good pose
//! before the gap, and the chain's mismatch with the first good pose after it is spread over
//! the gap in proportion to time. The result replaces the trajectory's horizontal position
//! and heading inside the gap ([`Bridge`]).
//!
//! Experimental (config `pose.odometry`, off by default): on clean views the alignment is
//! exact (tested), but on the simulated walk the chained heading drifts about 15 degrees
//! across each 20 s gap (0.07 degrees a step, also on straights), more than the end
//! correction should have to absorb, and the dropout's cloud gets worse (RMSE 0.32 -> 0.75 m).

use std::num::NonZero;

use kiddo::{ImmutableKdTree, SquaredEuclidean};
use rayon::prelude::*;
use timebase::GpsTime;

use crate::level::Tilt;

/// Points kept of each sweep for matching: non-ground, beyond the cart, first per cube.
const CUBE_M: f64 = 0.2;
/// Nearest and farthest horizontal distance of matching points, metres.
const RANGE_M: [f64; 2] = [2.5, 40.0];
/// Height above the fitted ground below which a point counts as ground, metres.
const ABOVE_GROUND_M: f64 = 0.3;
/// ICP rounds and the pairing distance of each, metres.
const ROUNDS: [f64; 12] = [1.0, 0.8, 0.6, 0.5, 0.4, 0.3, 0.3, 0.2, 0.2, 0.2, 0.2, 0.2];
/// Neighbours and their farthest distance for a surface normal, metres.
const NORMAL_NEIGHBOURS: usize = 8;
const NORMAL_RADIUS_M: f64 = 1.0;
/// A neighbourhood is a surface when its smaller spread is under this share of the larger.
const PLANARITY: f64 = 0.05;
/// Point-to-surface noise of a matched point, metres.
const POINT_SIGMA_M: f64 = 0.03;
/// Doubt of the trajectory's motion between two sweeps: metres, radians.
const PRIOR_SIGMA: (f64, f64) = (0.05, 0.02);
/// Fewest pairs for a trusted alignment.
const MIN_PAIRS: usize = 200;
/// Largest mismatch at a gap's end a bridge may absorb: metres, radians.
const MAX_MISMATCH: (f64, f64) = (2.0, 0.35);

/// A sweep reduced for matching: levelled points (x right, y forward, z up), metres.
#[derive(Clone, Debug)]
pub struct Keyframe {
    /// Middle of the sweep.
    pub mid: GpsTime,
    points: Vec<[f64; 3]>,
    /// Each point's time from the middle, seconds (for deskewing).
    tau_s: Vec<f64>,
}

impl Keyframe {
    /// The sweep's matching points, turned into the vehicle frame by the boresight
    /// `sensor_to_vehicle` and levelled with its ground tilt at the sweep's middle.
    pub fn new(
        points: &[vlp16::Point],
        sensor_to_vehicle: &nalgebra::Rotation3<f64>,
        tilt: &Tilt,
    ) -> Keyframe {
        let (roll, pitch) = tilt.at(tilt.mid);
        let level = crate::pose::attitude(0.0, pitch, roll) * sensor_to_vehicle;
        let mut seen = std::collections::HashSet::new();
        let mut out = Vec::new();
        let mut tau = Vec::new();
        for p in points {
            let v = level
                * nalgebra::Vector3::new(f64::from(p.x_m), f64::from(p.y_m), f64::from(p.z_m));
            let r2 = v.x * v.x + v.y * v.y;
            if !(RANGE_M[0] * RANGE_M[0]..=RANGE_M[1] * RANGE_M[1]).contains(&r2) {
                continue;
            }
            if v.z < tilt.ground_m + ABOVE_GROUND_M {
                continue;
            }
            if seen.insert(crate::voxel::VoxelKey::of([v.x, v.y, v.z], CUBE_M)) {
                out.push([v.x, v.y, v.z]);
                tau.push((p.time.as_nanos() - tilt.mid.as_nanos()) as f64 * 1e-9);
            }
        }
        Keyframe {
            mid: tilt.mid,
            points: out,
            tau_s: tau,
        }
    }
}

/// Unit normals in the horizontal plane of `points` where their neighbourhood is a vertical
/// surface (a wall, a car's side, a trunk), else `None`.
fn normals(points: &[[f64; 3]], tree: &ImmutableKdTree<f64, 3>) -> Vec<Option<[f64; 2]>> {
    let k = NonZero::new(NORMAL_NEIGHBOURS).unwrap_or(NonZero::<usize>::MIN);
    points
        .iter()
        .map(|p| {
            let nn = tree.nearest_n::<SquaredEuclidean>(p, k);
            if nn.len() < 5
                || nn
                    .iter()
                    .any(|n| n.distance > NORMAL_RADIUS_M * NORMAL_RADIUS_M)
            {
                return None;
            }
            let m = nn.len() as f64;
            let (mut mx, mut my) = (0.0, 0.0);
            for n in &nn {
                let q = points[n.item as usize];
                mx += q[0] / m;
                my += q[1] / m;
            }
            let (mut a, mut b, mut c) = (0.0, 0.0, 0.0);
            for n in &nn {
                let q = points[n.item as usize];
                let (dx, dy) = (q[0] - mx, q[1] - my);
                a += dx * dx;
                b += dx * dy;
                c += dy * dy;
            }
            // Eigen of [[a, b], [b, c]]: the normal is the smaller one's vector.
            let tr = a + c;
            let disc = ((a - c).powi(2) + 4.0 * b * b).sqrt();
            let (hi, lo) = (0.5 * (tr + disc), 0.5 * (tr - disc));
            if hi <= 0.0 || lo > PLANARITY * hi {
                return None;
            }
            let (nx, ny) = if b.abs() > 1e-12 {
                (lo - c, b)
            } else if a < c {
                (1.0, 0.0)
            } else {
                (0.0, 1.0)
            };
            let l = nx.hypot(ny);
            Some([nx / l, ny / l])
        })
        .collect()
}

/// The motion from one keyframe to the next in the first's frame: `[dx, dy]` metres and the
/// turn `dtheta` (counter-clockwise, radians), maps the second's points onto the first's.
/// Point-to-plane Gauss-Newton from `prior` (the trajectory's motion), which also holds the
/// directions the scene does not constrain (along a corridor of walls). `None` with too
/// little to match.
fn align(
    from: &Keyframe,
    to: &Keyframe,
    prior: ([f64; 2], f64),
    dt_s: f64,
) -> Option<([f64; 2], f64)> {
    if from.points.len() < MIN_PAIRS || to.points.len() < MIN_PAIRS || dt_s.is_nan() || dt_s <= 0.0
    {
        return None;
    }
    // Both sweeps deskewed to their middles: the first with the trajectory's motion, the
    // second with the current estimate, each as a constant velocity and turn rate.
    let deskew = |k: &Keyframe, (d, th): ([f64; 2], f64)| -> Vec<[f64; 3]> {
        k.points
            .iter()
            .zip(&k.tau_s)
            .map(|(p, &tau)| {
                let f = tau / dt_s;
                let (c, s) = ((th * f).cos(), (th * f).sin());
                [
                    c * p[0] - s * p[1] + d[0] * f,
                    s * p[0] + c * p[1] + d[1] * f,
                    p[2],
                ]
            })
            .collect()
    };
    let target = deskew(from, prior);
    let tree: ImmutableKdTree<f64, 3> = ImmutableKdTree::new_from_slice(&target);
    let normal = normals(&target, &tree);
    let one = NonZero::<usize>::MIN;
    let (mut d, mut th) = prior;
    let mut pairs = 0;
    for limit in ROUNDS {
        let source = deskew(to, (d, th));
        let (c, s) = (th.cos(), th.sin());
        let mut h = nalgebra::Matrix3::<f64>::zeros();
        let mut g = nalgebra::Vector3::<f64>::zeros();
        pairs = 0;
        for p in &source {
            let q = [c * p[0] - s * p[1] + d[0], s * p[0] + c * p[1] + d[1], p[2]];
            let nn = tree.nearest_n::<SquaredEuclidean>(&q, one);
            let Some(n) = nn.first() else { continue };
            let Some(nv) = normal[n.item as usize] else {
                continue;
            };
            if n.distance > limit * limit {
                continue;
            }
            let m = target[n.item as usize];
            let r = nv[0] * (q[0] - m[0]) + nv[1] * (q[1] - m[1]);
            let dq = [-s * p[0] - c * p[1], c * p[0] - s * p[1]];
            let j = nalgebra::Vector3::new(nv[0], nv[1], nv[0] * dq[0] + nv[1] * dq[1]);
            h += j * j.transpose();
            g += j * r;
            pairs += 1;
        }
        if pairs < MIN_PAIRS {
            return None;
        }
        // The prior, weak against a few hundred surface points, holds what they leave free.
        let w = nalgebra::Vector3::new(
            1.0 / (PRIOR_SIGMA.0 * PRIOR_SIGMA.0),
            1.0 / (PRIOR_SIGMA.0 * PRIOR_SIGMA.0),
            1.0 / (PRIOR_SIGMA.1 * PRIOR_SIGMA.1),
        ) * (POINT_SIGMA_M * POINT_SIGMA_M);
        let x = nalgebra::Vector3::new(d[0] - prior.0[0], d[1] - prior.0[1], th - prior.1);
        let hp = h + nalgebra::Matrix3::from_diagonal(&w);
        let gp = g + w.component_mul(&x);
        let step = hp.try_inverse()? * gp;
        d = [d[0] - step[0], d[1] - step[1]];
        th -= step[2];
    }
    (pairs >= MIN_PAIRS).then_some((d, th))
}

/// Horizontal position (CRS metres, of the LiDAR) and heading (radians, clockwise from grid
/// north) of the sensor at the keyframes of a gap.
#[derive(Clone, Debug, Default)]
pub struct Bridge {
    /// Per gap, its keyframes' times, positions and headings, in time order.
    spans: Vec<Vec<(GpsTime, [f64; 2], f64)>>,
}

impl Bridge {
    /// Chains the keyframes of each gap (sorted, consecutive sweeps) from the pose `at` gives
    /// at its first keyframe to the one at its last, spreading the mismatch over time. A gap
    /// whose alignment fails somewhere, or whose mismatch is implausible, is left to the
    /// trajectory. `at` gives the LiDAR's horizontal position and heading.
    pub fn new(
        gaps: Vec<Vec<Keyframe>>,
        at: impl Fn(GpsTime) -> Option<([f64; 2], f64)> + Sync,
    ) -> Bridge {
        let spans = gaps
            .into_par_iter()
            .filter_map(|keys| {
                if keys.len() < 3 {
                    return None;
                }
                // The trajectory's motion between the sweeps, in the first one's frame.
                let poses: Option<Vec<_>> = keys.iter().map(|k| at(k.mid)).collect();
                let poses = poses?;
                let all: Vec<_> = keys
                    .windows(2)
                    .zip(poses.windows(2))
                    .map(|(k, p)| {
                        let ((pa, ha), (pb, hb)) = (p[0], p[1]);
                        // Grid to sensor: the inverse turn, to_grid at minus the heading.
                        let d = crate::pose::to_grid(-ha, [pb[0] - pa[0], pb[1] - pa[1]]);
                        let prior = (d, -crate::pose::wrap_rad(hb - ha));
                        // Too little to match (an open field, a passing truck's shadow):
                        // the trajectory's motion for this step.
                        let dt = (k[1].mid.as_nanos() - k[0].mid.as_nanos()) as f64 * 1e-9;
                        align(&k[0], &k[1], prior, dt).unwrap_or(prior)
                    })
                    .collect();
                let steps = all;
                let (start, end) = (keys[0].mid, keys[keys.len() - 1].mid);
                let ((p0, h0), (p1, h1)) = (at(start)?, at(end)?);
                let mut chain = vec![(start, p0, h0)];
                let (mut p, mut h) = (p0, h0);
                for (k, (d, th)) in steps.iter().enumerate() {
                    let g = crate::pose::to_grid(h, *d);
                    p = [p[0] + g[0], p[1] + g[1]];
                    h -= th;
                    chain.push((keys[k + 1].mid, p, h));
                }
                let dp = [p1[0] - p[0], p1[1] - p[1]];
                let dh = crate::pose::wrap_rad(h1 - h);
                if dp[0].hypot(dp[1]) > MAX_MISMATCH.0 || dh.abs() > MAX_MISMATCH.1 {
                    return None;
                }
                let span = (end.as_nanos() - start.as_nanos()) as f64;
                for c in &mut chain {
                    let w = (c.0.as_nanos() - start.as_nanos()) as f64 / span;
                    c.1 = [c.1[0] + w * dp[0], c.1[1] + w * dp[1]];
                    c.2 += w * dh;
                }
                Some(chain)
            })
            .collect();
        Bridge { spans }
    }

    /// Gaps bridged.
    pub fn gaps(&self) -> usize {
        self.spans.len()
    }

    /// The LiDAR's horizontal position and heading at `t`, if `t` is inside a bridged gap.
    pub fn at(&self, t: GpsTime) -> Option<([f64; 2], f64)> {
        let span = self
            .spans
            .iter()
            .find(|s| s[0].0 <= t && t <= s[s.len() - 1].0)?;
        let k = span.partition_point(|x| x.0 <= t).clamp(1, span.len() - 1);
        let (a, b) = (&span[k - 1], &span[k]);
        let w = ((t.as_nanos() - a.0.as_nanos()) as f64
            / (b.0.as_nanos() - a.0.as_nanos()).max(1) as f64)
            .clamp(0.0, 1.0);
        Some((
            [
                a.1[0] + w * (b.1[0] - a.1[0]),
                a.1[1] + w * (b.1[1] - a.1[1]),
            ],
            a.2 + w * crate::pose::wrap_rad(b.2 - a.2),
        ))
    }
}

/// Spans without an RTK fixed solution for over 1.5 s in `fixes` (all sources), from the last
/// fixed fix before to the first after (dropouts and float stretches), in time order: the
/// windows [`crate::level::TiltSeries::survey`] keeps keyframes for.
pub fn rtk_gaps(fixes: &[Vec<gnss::Fix>]) -> Vec<(GpsTime, GpsTime)> {
    let mut t: Vec<_> = fixes
        .iter()
        .flatten()
        .filter(|f| f.quality == gnss::FixQuality::RtkFixed)
        .map(|f| f.time)
        .collect();
    t.sort();
    t.windows(2)
        .filter(|w| w[1].as_nanos() - w[0].as_nanos() > 1_500_000_000)
        .map(|w| (w[0], w[1]))
        .collect()
}

/// The anchors of a [`Bridge`]: the LiDAR's horizontal position (the trajectory's antenna less
/// the lever arm, CRS metres) and the track heading at `t`.
pub fn lidar_track<'a>(
    trajectory: &'a gnss::Trajectory,
    track: &'a crate::attitude::TrackAttitude,
    lever_arm_m: [f64; 3],
) -> impl Fn(GpsTime) -> Option<([f64; 2], f64)> + Sync + 'a {
    move |t| {
        let s = trajectory.at(t)?;
        let (h, _) = track.at(t);
        let l = crate::pose::to_grid(h, [lever_arm_m[0], lever_arm_m[1]]);
        Some((
            [
                s.position_m[0] - l[0] * s.grid_scale,
                s.position_m[1] - l[1] * s.grid_scale,
            ],
            h,
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Points of a room (walls 12 m and 9 m away, two pillars) seen from a sensor at `o`
    /// (metres) turned `th` (counter-clockwise, radians): the sensor frame's coordinates.
    fn seen(o: [f64; 2], th: f64) -> Keyframe {
        let mut world = Vec::new();
        for i in 0..400 {
            let u = -15.0 + i as f64 * 0.075;
            for z in [0.0, 0.5, 1.0] {
                world.push([u, 12.0, z]);
                world.push([u, -12.0, z]);
                world.push([9.0, u, z]);
                world.push([-9.0, u, z]);
            }
        }
        for k in 0..60 {
            let a = k as f64 * std::f64::consts::TAU / 60.0;
            for (cx, cy) in [(4.0, 5.0), (-3.0, -6.0)] {
                world.push([cx + 0.4 * a.cos(), cy + 0.4 * a.sin(), 0.5]);
            }
        }
        let (c, s) = (th.cos(), th.sin());
        let points: Vec<[f64; 3]> = world
            .iter()
            .map(|w| {
                let (dx, dy) = (w[0] - o[0], w[1] - o[1]);
                [c * dx + s * dy, -s * dx + c * dy, w[2]]
            })
            .filter(|p| p[0].hypot(p[1]) > RANGE_M[0] && p[0].hypot(p[1]) < RANGE_M[1])
            .collect();
        Keyframe {
            mid: GpsTime::from_nanos(0),
            tau_s: vec![0.0; points.len()],
            points,
        }
    }

    /// A walk of 20 steps north through the room, the trajectory right at both ends and 30 cm
    /// off in between: the bridge puts the middle where the sensor was.
    #[test]
    fn bridge_follows_the_views() {
        let keys: Vec<Keyframe> = (0..21)
            .map(|k| {
                let mut f = seen([0.0, 0.12 * k as f64], 0.0);
                f.mid = GpsTime::from_nanos(k * 100_000_000);
                f
            })
            .collect();
        let at = |t: GpsTime| {
            let k = t.as_nanos() as f64 / 1e8;
            let off = if k > 0.5 && k < 19.5 { 0.3 } else { 0.0 };
            Some(([off, 0.12 * k], 0.0))
        };
        let b = Bridge::new(vec![keys], at);
        assert_eq!(b.gaps(), 1);
        let (p, h) = b.at(GpsTime::from_nanos(1_000_000_000)).unwrap();
        assert!(
            p[0].abs() < 0.01 && (p[1] - 1.2).abs() < 0.01 && h.abs() < 1e-3,
            "{p:?} {h}"
        );
        assert!(b.at(GpsTime::from_nanos(2_500_000_000)).is_none());
    }

    /// Two views 12 cm and 1.2 degrees apart: the alignment finds the motion from a prior
    /// that is 5 cm and half a degree off.
    #[test]
    fn align_recovers_a_step() {
        let (a, b) = (seen([0.0, 0.0], 0.0), seen([0.03, 0.12], 0.021));
        let (d, th) = align(&a, &b, ([0.0, 0.07], 0.012), 0.1).unwrap();
        assert!(
            (d[0] - 0.03).abs() < 2e-3 && (d[1] - 0.12).abs() < 2e-3,
            "{d:?}"
        );
        assert!((th - 0.021).abs() < 2e-4, "{th}");
    }
}
