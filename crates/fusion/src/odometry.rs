//! LiDAR odometry across GNSS gaps and turns. Where the RTK receiver drops out or only
//! floats, the trajectory is the phone's and the dynamics', off by decimetres and by degrees of
//! heading (tens of degrees in a turn); in a turn whose curvature changes, the chord heading of
//! [`crate::attitude`] is off by degrees even with RTK fixed. The sweeps see the same walls from
//! one to the next, so their relative turn is known to hundredths of a degree. Here consecutive
//! levelled sweeps are aligned (point-to-plane against walls and point-to-point against poles
//! in the horizontal plane: x, y and heading; kiddo's k-d tree for the neighbours),
//! chained from the pose at the window's start (the last good fix before a gap, or a straight
//! before a turn: [`turn_windows`]), and the chain's heading mismatch with the pose at its end
//! is spread over the window in proportion to time. The result replaces the trajectory's
//! heading inside the window ([`Bridge`]).
//!
//! Inside the RTK gaps the chained position is used too, as a correction to the trajectory's
//! that is zero at the gap's ends: across the walls it is the LiDAR's, along a street of
//! parallel walls (which do not observe it) the trajectory's motion, which the alignment's
//! prior holds. Only points that stand in a column at least 0.5 m tall are matched: rings on
//! the ground or on a ramp ahead move with the sensor, and they made the chain overshoot.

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
/// ICP rounds and the pairing distance of each, metres. The prior is good to centimetres
/// (the trajectory's displacement and the last turn), so the widest pairing is half a
/// metre and the final one is reached in the third round.
const ROUNDS: [f64; 7] = [0.5, 0.3, 0.2, 0.2, 0.2, 0.2, 0.2];
/// Neighbours and their farthest distance for a surface normal, metres.
const NORMAL_NEIGHBOURS: usize = 8;
const NORMAL_RADIUS_M: f64 = 1.0;
/// A neighbourhood whose larger horizontal spread (one sigma) is under this is a pole, metres.
/// (0.3 m, to take trunks as poles too, made the suite's street scenarios worse: corners and
/// car ends became poles, street-dropout-60s 0.022 -> 0.044 m while RTK is fixed.)
const POLE_M: f64 = 0.1;
/// A neighbourhood is a surface when its smaller spread is under this share of the larger.
const PLANARITY: f64 = 0.05;
/// Side of the square columns (metres) whose points must span [`MIN_COLUMN_HEIGHT_M`] to be
/// kept: a wall, a pole or a car does, while a ring on the ground or on a ramp ahead lies at
/// one height and moves with the sensor rather than with the scene.
const COLUMN_M: f64 = 0.25;
const MIN_COLUMN_HEIGHT_M: f64 = 0.5;
/// Point-to-surface noise of a matched point, metres.
const POINT_SIGMA_M: f64 = 0.03;
/// Doubt of the trajectory's motion between two sweeps: metres, radians.
const PRIOR_SIGMA: (f64, f64) = (0.05, 0.02);
/// Every how many points of the second sweep are paired at most (the first's are all
/// searched): 1 in 6 leaves some 400 pairs, and the default walk's dropout scores the same as
/// with 1 in 3 (0.1416 m against 0.1417 m) for half the searches. A sparser sweep (trunks in a
/// wood) is paired more densely, down to every point, for about [`SOURCE_POINTS`].
const SOURCE_STRIDE: usize = 6;
const SOURCE_POINTS: usize = 400;
/// Fewest pairs for a trusted alignment.
const MIN_PAIRS: usize = 100;
/// Largest heading mismatch at a gap's end a bridge may absorb, radians (20 degrees).
const MAX_TURN_MISMATCH_RAD: f64 = 0.35;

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
        let candidates: Vec<_> = points
            .iter()
            .filter_map(|p| {
                let v = level
                    * nalgebra::Vector3::new(f64::from(p.x_m), f64::from(p.y_m), f64::from(p.z_m));
                let r2 = v.x * v.x + v.y * v.y;
                let near_far = RANGE_M[0] * RANGE_M[0]..=RANGE_M[1] * RANGE_M[1];
                (near_far.contains(&r2) && v.z >= tilt.ground_m + ABOVE_GROUND_M)
                    .then_some(([v.x, v.y, v.z], p.time))
            })
            .collect();
        let standing = standing(candidates.iter().map(|c| c.0));
        // Sized up front: growing by doubling rehashes every cube seen so far.
        let mut seen =
            rustc_hash::FxHashSet::with_capacity_and_hasher(candidates.len(), Default::default());
        let mut out = Vec::new();
        let mut tau = Vec::new();
        for ((v, time), keep) in candidates.into_iter().zip(standing) {
            if keep && seen.insert(crate::voxel::VoxelKey::of(v, CUBE_M)) {
                out.push(v);
                tau.push((time.as_nanos() - tilt.mid.as_nanos()) as f64 * 1e-9);
            }
        }
        Keyframe {
            mid: tilt.mid,
            points: out,
            tau_s: tau,
        }
    }
}

/// Whether each point (metres, z up) stands in a column of [`COLUMN_M`] whose points span at
/// least [`MIN_COLUMN_HEIGHT_M`] of height.
fn standing(points: impl ExactSizeIterator<Item = [f64; 3]> + Clone) -> Vec<bool> {
    let column = |v: &[f64; 3]| {
        let key = crate::voxel::VoxelKey::of([v[0], v[1], 0.0], COLUMN_M);
        (key.x, key.y)
    };
    let mut heights = rustc_hash::FxHashMap::<_, [f64; 2]>::with_capacity_and_hasher(
        points.len(),
        Default::default(),
    );
    for v in points.clone() {
        let h = heights.entry(column(&v)).or_insert([v[2], v[2]]);
        *h = [h[0].min(v[2]), h[1].max(v[2])];
    }
    points
        .map(|v| {
            let [lo, hi] = heights[&column(&v)];
            hi - lo >= MIN_COLUMN_HEIGHT_M
        })
        .collect()
}

/// What a matching point's neighbourhood is, seen from above.
#[derive(Clone, Copy, Debug)]
enum Feature {
    /// A vertical surface (a wall, a car's side): its unit normal in the horizontal plane,
    /// which constrains motion across it only.
    Surface([f64; 2]),
    /// A pole or a trunk, thinner than [`POLE_M`]: a point, which constrains both directions.
    Pole,
}

/// The [`Feature`] of point `i` of `points`, or `None` where its neighbourhood is neither.
fn feature(points: &[[f64; 3]], tree: &ImmutableKdTree<f64, 3>, i: usize) -> Option<Feature> {
    let k = NonZero::new(NORMAL_NEIGHBOURS).unwrap_or(NonZero::<usize>::MIN);
    let r2 = NORMAL_RADIUS_M * NORMAL_RADIUS_M;
    let nn = tree.nearest_n_within::<SquaredEuclidean>(&points[i], r2, k, false);
    if nn.len() < NORMAL_NEIGHBOURS {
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
    if hi < POLE_M * POLE_M {
        return Some(Feature::Pole);
    }
    if lo > PLANARITY * hi {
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
    Some(Feature::Surface([nx / l, ny / l]))
}

/// The motion from one keyframe to the next in the first's frame: `[dx, dy]` metres and the
/// turn `dtheta` (counter-clockwise, radians), maps the second's points onto the first's.
/// Point-to-plane (point-to-point at poles) Gauss-Newton from `prior` (the trajectory's
/// displacement and the last step's turn), which also holds the directions the scene does not
/// constrain (along a corridor of walls). `None` with too little to match.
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
    let deskew = |points: &[([f64; 3], f64)], (d, th): ([f64; 2], f64)| -> Vec<[f64; 3]> {
        points
            .iter()
            .map(|&(p, tau)| {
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
    let with_tau = |k: &Keyframe, stride: usize| -> Vec<([f64; 3], f64)> {
        k.points
            .iter()
            .copied()
            .zip(k.tau_s.iter().copied())
            .step_by(stride)
            .collect()
    };
    let target = deskew(&with_tau(from, 1), prior);
    // Only every stride-th source point is paired, so only those are deskewed.
    let to = with_tau(
        to,
        (to.points.len() / SOURCE_POINTS).clamp(1, SOURCE_STRIDE),
    );
    let tree: ImmutableKdTree<f64, 3> = ImmutableKdTree::new_from_slice(&target);
    // Features are found only for the target points that get matched, once each.
    let mut features: Vec<Option<Option<Feature>>> = vec![None; target.len()];
    let (mut d, mut th) = prior;
    let mut pairs = 0;
    for limit in ROUNDS {
        let source = deskew(&to, (d, th));
        let (c, s) = (th.cos(), th.sin());
        let mut h = nalgebra::Matrix3::<f64>::zeros();
        let mut g = nalgebra::Vector3::<f64>::zeros();
        pairs = 0;
        for p in &source {
            let q = [c * p[0] - s * p[1] + d[0], s * p[0] + c * p[1] + d[1], p[2]];
            let n = tree.nearest_one::<SquaredEuclidean>(&q);
            if n.distance > limit * limit {
                continue;
            }
            let i = n.item as usize;
            let Some(feature) = *features[i].get_or_insert_with(|| feature(&target, &tree, i))
            else {
                continue;
            };
            let m = target[i];
            let dq = [-s * p[0] - c * p[1], c * p[0] - s * p[1]];
            // One residual along a surface's normal, or two (east and north) at a pole.
            let mut row = |nv: [f64; 2]| {
                let r = nv[0] * (q[0] - m[0]) + nv[1] * (q[1] - m[1]);
                let j = nalgebra::Vector3::new(nv[0], nv[1], nv[0] * dq[0] + nv[1] * dq[1]);
                h += j * j.transpose();
                g += j * r;
            };
            match feature {
                Feature::Surface(nv) => row(nv),
                Feature::Pole => {
                    row([1.0, 0.0]);
                    row([0.0, 1.0]);
                }
            }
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
        // Converged at the final pairing distance: under 0.5 mm and 0.003 degrees.
        if limit <= ROUNDS[ROUNDS.len() - 1]
            && step[0].hypot(step[1]) < 5e-4
            && step[2].abs() < 5e-5
        {
            break;
        }
    }
    (pairs >= MIN_PAIRS).then_some((d, th))
}

/// The sensor's pose from LiDAR odometry at the keyframes of each bridged window: its heading
/// (radians, clockwise from grid north) everywhere in the window, and inside the RTK gaps its
/// horizontal position as a correction to the trajectory's.
#[derive(Clone, Debug, Default)]
pub struct Bridge {
    /// Per window, its keyframes in time order.
    spans: Vec<Vec<Knot>>,
    /// Steps between consecutive keyframes, and those of them the odometry could not
    /// register (too little to match: the trajectory's motion stands in).
    steps: usize,
    unregistered: usize,
}

/// One keyframe of a bridged window.
#[derive(Clone, Copy, Debug)]
struct Knot {
    time: GpsTime,
    /// Heading, radians clockwise from grid north.
    heading_rad: f64,
    /// The odometry's LiDAR position minus the trajectory's, CRS metres (east, north); zero
    /// outside the RTK gaps.
    correction_m: [f64; 2],
}

impl Bridge {
    /// Chains the keyframes of each window (sorted, consecutive sweeps) from the pose `at`
    /// gives at its first keyframe to the one at its last, spreading the heading mismatch over
    /// time. `at` gives the LiDAR's horizontal position (CRS metres) and heading. Inside each
    /// of `rtk_gaps` (sorted) the chained positions are kept too, as a correction to the
    /// trajectory's that is zero at the gap's ends and spread linearly between them. A window
    /// whose chained heading misses the last anchor by more than 20 degrees, or more than half
    /// of whose steps the odometry could not register, is left to the trajectory.
    pub fn new(
        windows: Vec<Vec<Keyframe>>,
        rtk_gaps: &[(GpsTime, GpsTime)],
        at: impl Fn(GpsTime) -> Option<([f64; 2], f64)> + Sync,
    ) -> Bridge {
        let chains: Vec<Chain> = windows
            .into_par_iter()
            .filter_map(|keys| chain(&keys, rtk_gaps, &at))
            .collect();
        Bridge {
            steps: chains.iter().map(|c| c.steps).sum(),
            unregistered: chains.iter().map(|c| c.unregistered).sum(),
            spans: chains.into_iter().map(|c| c.knots).collect(),
        }
    }

    /// Windows bridged.
    pub fn gaps(&self) -> usize {
        self.spans.len()
    }

    /// Sweep-to-sweep steps in the bridged windows, and how many of them the odometry could
    /// not register (the trajectory's motion was used there).
    pub fn registrations(&self) -> (usize, usize) {
        (self.steps, self.unregistered)
    }

    /// The LiDAR's heading (radians, clockwise from grid north) at `t`, and the correction
    /// (CRS metres, east and north) to add to the trajectory's position there, if `t` is inside
    /// a bridged window.
    pub fn pose_at(&self, t: GpsTime) -> Option<(f64, [f64; 2])> {
        let span = self
            .spans
            .iter()
            .find(|s| s[0].time <= t && t <= s[s.len() - 1].time)?;
        let k = span
            .partition_point(|x| x.time <= t)
            .clamp(1, span.len() - 1);
        let (a, b) = (&span[k - 1], &span[k]);
        let w = ((t.as_nanos() - a.time.as_nanos()) as f64
            / (b.time.as_nanos() - a.time.as_nanos()).max(1) as f64)
            .clamp(0.0, 1.0);
        let c = std::array::from_fn(|i| {
            a.correction_m[i] + w * (b.correction_m[i] - a.correction_m[i])
        });
        Some((
            a.heading_rad + w * crate::pose::wrap_rad(b.heading_rad - a.heading_rad),
            c,
        ))
    }
}

/// One window's chain (see [`Bridge::new`]).
fn chain(
    keys: &[Keyframe],
    rtk_gaps: &[(GpsTime, GpsTime)],
    at: &(impl Fn(GpsTime) -> Option<([f64; 2], f64)> + Sync),
) -> Option<Chain> {
    if keys.len() < 3 {
        return None;
    }
    let poses: Vec<_> = keys.iter().map(|k| at(k.mid)).collect::<Option<_>>()?;
    let (start, end) = (keys[0].mid, keys[keys.len() - 1].mid);
    let (h0, h1) = (poses[0].1, poses[poses.len() - 1].1);
    // Headings and steps (metres, in the earlier sweep's frame) from one sweep to the next.
    let mut headings = vec![h0];
    let mut steps = Vec::with_capacity(keys.len());
    let mut h = h0;
    // The turn of the step before (a constant turn rate), radians.
    let mut turn = 0.0;
    let mut unregistered = 0;
    for (k, pos) in keys.windows(2).zip(poses.windows(2)) {
        // Prior: the trajectory's displacement, which is good to centimetres between sweeps,
        // turned into the chain's own frame, and the last step's turn. The trajectory's track
        // heading is not used: it jumps by degrees where its line fit changes side at a turn.
        let (pa, pb) = (pos[0].0, pos[1].0);
        let d = crate::pose::to_grid(-h, [pb[0] - pa[0], pb[1] - pa[1]]);
        let prior = (d, turn);
        let dt = (k[1].mid.as_nanos() - k[0].mid.as_nanos()) as f64 * 1e-9;
        // Too little to match (a passing truck's shadow): the prior, counted. (Not the track's
        // turn: its heading jumps by degrees where its line fit changes side at a turn.)
        let registered = align(&k[0], &k[1], prior, dt);
        unregistered += usize::from(registered.is_none());
        let (step, th) = registered.unwrap_or(prior);
        h -= th;
        turn = th;
        headings.push(h);
        steps.push(step);
    }
    let dh = crate::pose::wrap_rad(h1 - h);
    // Mostly unregistered (an open field: little to hold on to) or far off at its end: the
    // window is left to the trajectory.
    if dh.abs() > MAX_TURN_MISMATCH_RAD || unregistered * 2 > keys.len() - 1 {
        return None;
    }
    let span = (end.as_nanos() - start.as_nanos()) as f64;
    let share = |t: GpsTime| (t.as_nanos() - start.as_nanos()) as f64 / span;
    for (h, k) in headings.iter_mut().zip(keys) {
        *h += dh * share(k.mid);
    }
    // Positions chained with the corrected headings, from the trajectory's at the start.
    let mut p = poses[0].0;
    let mut chained = vec![p];
    for (step, h) in steps.iter().zip(&headings) {
        let g = crate::pose::to_grid(*h, *step);
        p = [p[0] + g[0], p[1] + g[1]];
        chained.push(p);
    }
    let mut knots: Vec<Knot> = keys
        .iter()
        .zip(&headings)
        .map(|(k, &heading_rad)| Knot {
            time: k.mid,
            heading_rad,
            correction_m: [0.0; 2],
        })
        .collect();
    // Inside each RTK gap: the chain's offset from the trajectory, less the line through its
    // values at the gap's ends (where RTK holds the trajectory).
    let offset = |i: usize| [chained[i][0] - poses[i].0[0], chained[i][1] - poses[i].0[1]];
    for &(g0, g1) in rtk_gaps {
        let inside: Vec<usize> = (0..knots.len())
            .filter(|&i| knots[i].time >= g0 && knots[i].time <= g1)
            .collect();
        let (Some(&a), Some(&b)) = (inside.first(), inside.last()) else {
            continue;
        };
        if b <= a {
            continue;
        }
        let (oa, ob) = (offset(a), offset(b));
        let (ta, tb) = (knots[a].time.as_nanos(), knots[b].time.as_nanos());
        for (i, knot) in knots.iter_mut().enumerate().take(b + 1).skip(a) {
            let w = (knot.time.as_nanos() - ta) as f64 / (tb - ta) as f64;
            let o = offset(i);
            knot.correction_m = std::array::from_fn(|c| o[c] - (oa[c] + w * (ob[c] - oa[c])));
        }
    }
    Some(Chain {
        knots,
        steps: keys.len() - 1,
        unregistered,
    })
}

/// One window's chain: its keyframes, and how many of the steps between them the odometry
/// registered.
struct Chain {
    knots: Vec<Knot>,
    steps: usize,
    unregistered: usize,
}

/// A [`Bridge`] that another thread may still be computing when the pipeline starts, one
/// window at a time in time order. Only sweeps near a window need it: the pipeline waits for
/// that window (on its own thread, never on a worker of the pool the bridge may be computed
/// on) before it places such a sweep, so the sweeps before it are placed meanwhile. The output
/// is the same as with the bridge ready beforehand.
#[derive(Debug, Default)]
pub struct PendingBridge {
    /// The windows the keyframes were kept for, a second wider each side (keyframes reach
    /// 0.25 s past them).
    near: Vec<(GpsTime, GpsTime)>,
    /// Each window's bridge, once computed.
    windows: Vec<std::sync::OnceLock<Bridge>>,
}

impl PendingBridge {
    /// A bridge to come for `windows` (as given to [`crate::level::TiltSeries::survey`]).
    ///
    /// ```
    /// use fusion::odometry::{Bridge, PendingBridge};
    /// use timebase::GpsTime;
    /// let t = |s: i64| GpsTime::from_nanos(1_300_000_000_000_000_000 + s * 1_000_000_000);
    /// let p = PendingBridge::new(&[(t(60), t(80))]);
    /// assert_eq!(p.pose_at(t(10)), None, "far from the window: not waited for");
    /// p.wait_near(t(10), t(11)); // nothing to wait for
    /// // p.wait_near(t(59), t(60)) would block here until window 0 is set.
    /// p.set(0, Bridge::default());
    /// assert_eq!(p.gaps(), 0);
    /// ```
    pub fn new(windows: &[(GpsTime, GpsTime)]) -> PendingBridge {
        let s = |t: GpsTime, d: i64| GpsTime::from_nanos(t.as_nanos() + d);
        PendingBridge {
            near: windows
                .iter()
                .map(|&(a, b)| (s(a, -1_000_000_000), s(b, 1_000_000_000)))
                .collect(),
            windows: windows.iter().map(|_| std::sync::OnceLock::new()).collect(),
        }
    }

    /// Hands over window `i`'s bridge (the first call counts).
    pub fn set(&self, i: usize, bridge: Bridge) {
        if let Some(w) = self.windows.get(i) {
            let _ = w.set(bridge);
        }
    }

    /// The windows a sweep fired from `first` to `last` needs.
    fn near(&self, first: GpsTime, last: GpsTime) -> impl Iterator<Item = usize> + '_ {
        (0..self.near.len()).filter(move |&i| first <= self.near[i].1 && last >= self.near[i].0)
    }

    /// Blocks until the windows a sweep fired from `first` to `last` needs are set.
    pub fn wait_near(&self, first: GpsTime, last: GpsTime) {
        for i in self.near(first, last) {
            self.windows[i].wait();
        }
    }

    /// [`Bridge::pose_at`]; away from the windows `None` without waiting.
    pub fn pose_at(&self, t: GpsTime) -> Option<(f64, [f64; 2])> {
        self.near(t, t)
            .find_map(|i| self.windows[i].wait().pose_at(t))
    }

    /// [`Bridge::gaps`] over all windows (blocks until all are set).
    pub fn gaps(&self) -> usize {
        self.windows.iter().map(|w| w.wait().gaps()).sum()
    }

    /// [`Bridge::registrations`] over all windows (blocks until all are set).
    pub fn registrations(&self) -> (usize, usize) {
        self.windows.iter().fold((0, 0), |(s, u), w| {
            let (a, b) = w.wait().registrations();
            (s + a, u + b)
        })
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

/// Heading change per metre of travel above which the track counts as turning, radians
/// (0.5 degrees a metre: a radius under 115 m). The chord heading of a turn is off by
/// degrees wherever the turn's curvature changes; on a straight it is good to a tenth.
const TURNING_RAD_PER_M: f64 = 0.5 * std::f64::consts::PI / 180.0;
/// Travel a turn's window reaches past it on either side, metres: half the heading chord,
/// so that its anchors' chords lie on the straights.
const TURN_MARGIN_M: f64 = 5.0;
/// Step of the turn search along the trajectory, seconds.
const TURN_STEP_S: f64 = 0.1;

/// Spans where the track turns (heading changing faster than 0.5 degrees a metre, between
/// samples of the chord heading `track` one metre of travel apart), widened by 5 m of travel
/// each side: the windows odometry bridges besides the RTK gaps, anchored on the straights
/// either side. Times in the trajectory's time base, in time order, not overlapping.
pub fn turn_windows(
    trajectory: &gnss::Trajectory,
    track: &crate::attitude::TrackAttitude,
) -> Vec<(GpsTime, GpsTime)> {
    let (t0, t1) = (trajectory.start().as_nanos(), trajectory.end().as_nanos());
    let step = (TURN_STEP_S * 1e9) as i64;
    let mut cursor = trajectory.cursor();
    // (time, travel from the start in metres, heading) every step.
    let mut along: Vec<(i64, f64, f64)> = Vec::new();
    let mut t = t0;
    let mut last: Option<[f64; 3]> = None;
    while t <= t1 {
        if let Some(s) = cursor.at(GpsTime::from_nanos(t)) {
            let p = s.position_m;
            let ds = last.map_or(0.0, |q| (p[0] - q[0]).hypot(p[1] - q[1]));
            let d = along.last().map_or(0.0, |&(_, d, _)| d) + ds;
            last = Some(p);
            along.push((t, d, track.at(GpsTime::from_nanos(t)).0));
        }
        t += step;
    }
    let mut windows: Vec<(GpsTime, GpsTime)> = Vec::new();
    let mut j = 0;
    for i in 0..along.len() {
        while j + 1 < along.len() && along[j].1 < along[i].1 + 1.0 {
            j += 1;
        }
        let ds = along[j].1 - along[i].1;
        if ds < 0.5 {
            continue;
        }
        let dh = crate::pose::wrap_rad(along[j].2 - along[i].2).abs();
        if dh / ds <= TURNING_RAD_PER_M {
            continue;
        }
        // Widen by the margin of travel each side.
        let lo = along[..=i].partition_point(|a| a.1 < along[i].1 - TURN_MARGIN_M);
        let hi = along[j..].partition_point(|a| a.1 <= along[j].1 + TURN_MARGIN_M) + j - 1;
        let w = (
            GpsTime::from_nanos(along[lo].0),
            GpsTime::from_nanos(along[hi].0),
        );
        push_merged(&mut windows, w);
    }
    windows
}

/// Appends `w` to `windows` (sorted by start, not overlapping), joined with the last one where
/// they overlap. `w` must not start before the last one does.
fn push_merged(windows: &mut Vec<(GpsTime, GpsTime)>, w: (GpsTime, GpsTime)) {
    match windows.last_mut() {
        Some(last) if last.1 >= w.0 => last.1 = last.1.max(w.1),
        _ => windows.push(w),
    }
}

/// `a` and `b` (each sorted, not overlapping) merged into one such list.
pub fn merge_windows(
    a: &[(GpsTime, GpsTime)],
    b: &[(GpsTime, GpsTime)],
) -> Vec<(GpsTime, GpsTime)> {
    let mut all: Vec<_> = a.iter().chain(b).copied().collect();
    all.sort();
    let mut out: Vec<(GpsTime, GpsTime)> = Vec::new();
    for w in all {
        push_merged(&mut out, w);
    }
    out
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
        // The sensor walks 12 cm and turns 0.6 degrees left per sweep; the trajectory's
        // positions are right, but its heading jumps 17 degrees in the middle of the gap (a
        // track line changing side), as on the simulated walk.
        let turn = 0.6f64.to_radians();
        let keys: Vec<Keyframe> = (0..21)
            .map(|k| {
                let mut f = seen([0.0, 0.12 * k as f64], turn * k as f64);
                f.mid = GpsTime::from_nanos(k * 100_000_000);
                f
            })
            .collect();
        let at = |t: GpsTime| {
            let k = t.as_nanos() as f64 / 1e8;
            let jump = if k > 8.5 && k < 12.5 { 0.3 } else { 0.0 };
            Some(([0.0, 0.12 * k], -turn * k + jump))
        };
        let b = Bridge::new(vec![keys], &[], at);
        assert_eq!(b.gaps(), 1);
        for k in [1, 10, 15] {
            let (h, _) = b.pose_at(GpsTime::from_nanos(k * 100_000_000)).unwrap();
            assert!((h + turn * k as f64).abs() < 1e-3, "sweep {k}: {h}");
        }
        assert!(b.pose_at(GpsTime::from_nanos(2_500_000_000)).is_none());
    }

    /// The same walk inside an RTK gap, the trajectory's heading right but its position 30 cm
    /// east in the middle (a phone's error): the bridge's correction takes it back, and is
    /// zero where the gap ends.
    #[test]
    fn bridge_corrects_positions_in_a_gap() {
        let turn = 0.6f64.to_radians();
        let t = |k: i64| GpsTime::from_nanos(k * 100_000_000);
        let keys: Vec<Keyframe> = (0..21)
            .map(|k| {
                let mut f = seen([0.0, 0.12 * k as f64], turn * k as f64);
                f.mid = t(k);
                f
            })
            .collect();
        let off = |k: f64| if k > 8.5 && k < 12.5 { 0.3 } else { 0.0 };
        let at = |time: GpsTime| {
            let k = time.as_nanos() as f64 / 1e8;
            Some(([off(k), 0.12 * k], -turn * k))
        };
        let b = Bridge::new(vec![keys], &[(t(0), t(20))], at);
        for k in [0, 4, 10, 16, 20] {
            let (h, c) = b.pose_at(t(k)).unwrap();
            assert!((h + turn * k as f64).abs() < 1e-3, "sweep {k}: {h}");
            let want = -off(k as f64);
            assert!(
                (c[0] - want).abs() < 0.02 && c[1].abs() < 0.02,
                "sweep {k}: {c:?}"
            );
        }
        let (steps, unregistered) = b.registrations();
        assert_eq!((steps, unregistered), (20, 0));
    }

    /// Rings on a ramp rising ahead lie at one height per column and are dropped; a wall and
    /// a pole are kept.
    #[test]
    fn only_standing_points_match() {
        let mut points = Vec::new();
        // Sixteen rings' hits on a 10 % ramp ahead: ranges 6 to 21 m, 0.2 degrees apart.
        for ring in 0..16 {
            let r = 6.0 + ring as f64;
            for i in 0..300 {
                let a = (i as f64 * 0.2 - 30.0).to_radians();
                points.push([r * a.sin(), r * a.cos(), 0.1 * r * a.cos()]);
            }
        }
        let ramp = points.len();
        for z in 0..10 {
            for i in 0..40 {
                // A wall 8 m to the right and a pole 5 m to the left, rings 0.3 m apart.
                points.push([8.0, -4.0 + 0.2 * i as f64, 0.3 * z as f64]);
            }
            points.push([-5.0, 2.0, 0.3 * z as f64]);
        }
        let keep = standing(points.iter().copied());
        assert!(keep[..ramp].iter().all(|k| !k));
        assert!(keep[ramp..].iter().all(|&k| k));
    }

    /// North for 30 s at 1.2 m/s, a 90 degree right turn of 5 m radius, east: one window, from
    /// about 5 m of travel before the turn (4 s) to 5 m after it; none on the straights.
    #[test]
    fn turn_windows_cover_the_turn() {
        use crate::attitude::{ChordOptions, TrackAttitude};
        let (v, t_turn, r) = (1.2, 30.0, 5.0);
        let t_end = t_turn + std::f64::consts::FRAC_PI_2 * r / v;
        let traj = crate::test_util::trajectory(70, |t| {
            if t <= t_turn {
                [0.0, v * t, 0.0]
            } else if t <= t_end {
                let a = v * (t - t_turn) / r;
                [r * (1.0 - a.cos()), v * t_turn + r * a.sin(), 0.0]
            } else {
                [r + v * (t - t_end), v * t_turn + r, 0.0]
            }
        });
        let track = TrackAttitude::new(&traj, &ChordOptions::default());
        let w = turn_windows(&traj, &track);
        let s = |t: GpsTime| (t.as_nanos() - traj.start().as_nanos()) as f64 * 1e-9;
        assert_eq!(w.len(), 1, "{w:?}");
        let (a, b) = (s(w[0].0), s(w[0].1));
        // The chord heading starts turning half a chord (4 m) before the turn.
        assert!(a > t_turn - 10.0 && a < t_turn - 4.0, "from {a} s");
        assert!(b > t_end + 4.0 && b < t_end + 12.0, "to {b} s");
        let at = |t: f64| GpsTime::from_nanos(traj.start().as_nanos() + (t * 1e9) as i64);
        let merged = merge_windows(&w, &[(at(10.0), at(12.0)), (at(a - 1.0), at(a + 1.0))]);
        assert_eq!(merged, vec![(at(10.0), at(12.0)), (at(a - 1.0), w[0].1)]);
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
