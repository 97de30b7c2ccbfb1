//! How well the cloud agrees with itself, for users who have no truth: once a second, the
//! placed sweeps of the last 0.4 s before a whole second of GPS time (five at 600 rpm, a
//! *group*) are compared with the group of the second before. Where both see the same
//! surface (a wall, the ground, a car's side), a right placement puts them on top of each
//! other to within the range noise; a wrong heading or position doubles the surface by its
//! error.
//!
//! Two figures come of each comparison:
//! - the *misalignment*: the later sweep is registered against the earlier one
//!   ([`crate::register`], point-to-plane, the directions the scene leaves free held still),
//!   and the RMS distance that correction moves its points across the surfaces they lie on
//!   (along the normals: how far the surfaces are doubled, not how far the points slide along
//!   them, which doubles nothing and is the least pinned part of a registration) is how far
//!   apart the two placements are, metres. Rough surfaces (leaves, grass) add noise to it but no bias, so it measures
//!   the placement and not the scene; the report flags the 5 s spans of GPS time where it
//!   exceeds [`FLAG_MISALIGNED_M`];
//! - the *residuals*: the distances of the later sweep's points to planes fitted to the
//!   earlier sweep's neighbours, whose median and 90th percentile say how thick the surfaces
//!   are (noise, roughness and misalignment together).
//!
//! A placement error that stays the same for seconds (a constant offset of the GNSS, a wrong
//! boresight on a straight) moves both sweeps alike and is not seen; what is seen is what
//! changes within a second, as in turns, at the ends of RTK gaps, and at a bad fix.

use std::num::NonZero;

use kiddo::{ImmutableKdTree, SquaredEuclidean};
use serde::{Deserialize, Serialize};
use timebase::GpsTime;

use crate::place::Placed;

/// Groups end at whole multiples of this much GPS time, nanoseconds.
const SAMPLE_EVERY_NS: i64 = 1_000_000_000;
/// A sweep is in the group of a whole second when it spans that second or ends less than this
/// before it, nanoseconds: one sweep of a VLP-16 draws 16 rings, too sparse to fit surfaces
/// to; a few together draw them.
const GROUP_NS: i64 = 400_000_000;
/// The earlier group compared with: this long before, nanoseconds.
const LAG_NS: i64 = 1_000_000_000;
/// Cube side of the voxel subsample of a sampled sweep, and of its group (the sweeps of a
/// group see mostly the same cubes), metres.
const CUBE_M: f64 = 0.25;
/// Cube side of the thinning of a group's points registered on the earlier group, metres (as
/// the odometry's; the earlier group's surfaces are fitted to all of its points).
const REGISTER_CUBE_M: f64 = 0.5;
/// Points of a sampled sweep kept: this horizontal distance from the sensor, metres.
const RANGE_M: [f64; 2] = [3.0, 30.0];
/// Every how many of the later group's subsampled points are compared with planes of the
/// earlier group (a thousand or so a group: enough for a median and a 90th percentile).
const QUERY_STRIDE: usize = 48;
/// Every how many of a sampled sweep's points are tried for its subsample: a VLP-16 puts tens
/// of points in each near cube, and hashing them all was a tenth of a run's work.
const POINT_STRIDE: usize = 2;
/// Neighbours and their farthest distance for a plane, metres.
const NEIGHBOURS: usize = 8;
const NEIGHBOUR_RADIUS_M: f64 = 0.6;
/// A neighbourhood is a plane when its smallest spread (variance) is under this share of the
/// middle one, and spreads in two directions: its middle spread at least this share of the
/// largest (the points of one ring lie on a line, which has no normal).
const PLANARITY: f64 = 0.1;
const SPREAD: f64 = 0.15;
/// Span of GPS time each reported figure covers, seconds.
pub(crate) const SPAN_S: i64 = 5;
/// A span where two sweeps a second apart are misaligned by more than this is flagged,
/// metres: surfaces doubled by 5 cm stand out of a VLP-16's 1-3 cm of range noise.
pub const FLAG_MISALIGNED_M: f64 = 0.05;

/// One sampled sweep, or the group of them a whole second ends: the second and the subsample
/// in the output CRS.
#[derive(Clone, Debug)]
pub struct Sample {
    /// The whole second of GPS time the group ends at.
    pub mid: GpsTime,
    /// The sensor at the first firing of the group's last sweep, CRS metres.
    pub origin_m: [f64; 3],
    /// Voxel subsample of each sweep's placed points, CRS metres.
    pub points: Vec<[f64; 3]>,
}

/// The whole second of GPS time (nanoseconds) whose group a sweep fired from `first` to
/// `last` is in, if any: the first at or after `first`, when the sweep ends less than
/// [`GROUP_NS`] before it or spans it (the same sweeps whatever the thread count).
fn group_of(first: GpsTime, last: GpsTime) -> Option<i64> {
    let second = -(-first.as_nanos()).div_euclid(SAMPLE_EVERY_NS) * SAMPLE_EVERY_NS;
    (last.as_nanos() + GROUP_NS >= second).then_some(second)
}

/// Whether a sweep fired from `first` to `last` is sampled (in the group of a whole second).
pub fn sampled(first: GpsTime, last: GpsTime) -> bool {
    group_of(first, last).is_some()
}

impl Sample {
    /// The subsample of a placed sweep fired from `first` to `last`, if it is one of those
    /// sampled (in the group of a whole second of GPS time). `points` are its placed points,
    /// CRS metres; `origin_m` the sensor's position at its first firing.
    pub fn of(
        first: GpsTime,
        last: GpsTime,
        origin_m: [f64; 3],
        points: impl Iterator<Item = [f64; 3]>,
    ) -> Option<Sample> {
        let second = group_of(first, last)?;
        let mut seen = rustc_hash::FxHashSet::default();
        let [near, far] = RANGE_M.map(|r| r * r);
        let points = points
            .step_by(POINT_STRIDE)
            .filter(|p| {
                let (dx, dy) = (p[0] - origin_m[0], p[1] - origin_m[1]);
                (near..=far).contains(&(dx * dx + dy * dy))
            })
            .filter(|&p| seen.insert(crate::voxel::VoxelKey::of(p, CUBE_M)))
            .collect();
        Some(Sample {
            mid: GpsTime::from_nanos(second),
            origin_m,
            points,
        })
    }

    /// A group's points with one per cube of [`CUBE_M`] (each sweep's subsample has one per
    /// cube, the group up to one per sweep).
    fn thinned(mut self) -> Sample {
        let mut seen = rustc_hash::FxHashSet::default();
        self.points
            .retain(|&p| seen.insert(crate::voxel::VoxelKey::of(p, CUBE_M)));
        self
    }

    /// Whether `placed` (fired from `first` to `last`) is sampled: [`Sample::of`] its points.
    pub fn of_placed(first: GpsTime, last: GpsTime, placed: &Placed) -> Option<Sample> {
        Sample::of(
            first,
            last,
            placed.origin_m?,
            placed.points.iter().map(|p| p.xyz_m),
        )
    }
}

/// The distances (metres) of `later`'s points to planes fitted to `earlier`'s, where a plane
/// is found within reach.
pub fn residuals(earlier: &Sample, later: &Sample) -> Vec<f64> {
    if earlier.points.len() < NEIGHBOURS {
        return Vec::new();
    }
    // Fails only past u32::MAX points, far beyond a sample's size.
    let Ok(tree) = ImmutableKdTree::<f64, 3>::new_from_slice(&earlier.points) else {
        return Vec::new();
    };
    let k = NonZero::new(NEIGHBOURS).unwrap_or(NonZero::<usize>::MIN);
    let r2 = NEIGHBOUR_RADIUS_M * NEIGHBOUR_RADIUS_M;
    later
        .points
        .iter()
        .step_by(QUERY_STRIDE)
        .filter_map(|q| {
            let nn = tree
                .query(q)
                .nearest_n::<SquaredEuclidean<f64>>(k)
                .within(r2)
                .execute();
            if nn.len() < NEIGHBOURS - 2 {
                return None;
            }
            let m = nn.len() as f64;
            let mut c = nalgebra::Vector3::zeros();
            for n in &nn {
                c += nalgebra::Vector3::from(earlier.points[n.item as usize]) / m;
            }
            let mut cov = nalgebra::Matrix3::zeros();
            for n in &nn {
                let d = nalgebra::Vector3::from(earlier.points[n.item as usize]) - c;
                cov += d * d.transpose();
            }
            let ([lo, mid, hi], normal) = crate::local_map::thinnest(cov);
            if !(lo <= PLANARITY * mid && mid >= SPREAD * hi) {
                return None;
            }
            Some((nalgebra::Vector3::from(*q) - c).dot(&normal).abs())
        })
        .collect()
}

/// How far apart the placements of `earlier` and `later` are: the RMS distance (metres) that
/// registering `later`'s points on `earlier`'s surfaces moves them across those surfaces
/// ([`crate::register::Registration::surface`]). `None` where the two share too little
/// surface to register.
pub fn misalignment(earlier: &Sample, later: &Sample) -> Option<f64> {
    let (r, _, _) = register_on(earlier, later)?;
    let turn = crate::estimator::log(&r.rotation);
    let x = nalgebra::Vector6::new(
        turn.x,
        turn.y,
        turn.z,
        r.translation_m.x,
        r.translation_m.y,
        r.translation_m.z,
    );
    Some((x.transpose() * r.surface * x)[(0, 0)].max(0.0).sqrt())
}

/// How far registering `later`'s points on `earlier`'s surfaces moves them, in all (along the
/// surfaces too): RMS, metres. Two passes over one place a minute apart carry offsets of their
/// own that the surfaces alone do not show ([`crate::revisit`]). `None` where the two share
/// too little surface to register.
pub fn displacement(earlier: &Sample, later: &Sample) -> Option<f64> {
    let (r, points, pivot) = register_on(earlier, later)?;
    let moved2: f64 = points
        .iter()
        .map(|q| (r.rotation * (q - pivot) + pivot + r.translation_m - q).norm_squared())
        .sum();
    Some((moved2 / points.len() as f64).sqrt())
}

/// `later`'s points (thinned) registered on `earlier`'s surfaces: the registration, the
/// points and the pivot (the later sensor), CRS metres.
fn register_on(
    earlier: &Sample,
    later: &Sample,
) -> Option<(
    crate::register::Registration,
    Vec<nalgebra::Vector3<f64>>,
    nalgebra::Vector3<f64>,
)> {
    let vec = |p: &[f64; 3]| nalgebra::Vector3::from(*p);
    let mut map = crate::local_map::LocalMap::new(earlier.origin_m);
    let points: Vec<_> = earlier.points.iter().map(vec).collect();
    map.insert(&points, earlier.origin_m);
    let mut seen = rustc_hash::FxHashSet::default();
    let points: Vec<_> = later
        .points
        .iter()
        .filter(|&&p| seen.insert(crate::voxel::VoxelKey::of(p, REGISTER_CUBE_M)))
        .map(vec)
        .collect();
    let pivot = vec(&later.origin_m);
    let r = crate::register::register(&map, &points, pivot)?;
    Some((r, points, pivot))
}

/// What comparisons of sweeps with those a second before found: residuals and
/// misalignments, metres.
#[derive(Clone, Debug, Default)]
struct Compared {
    residuals: Vec<f64>,
    misalignments_m: Vec<f64>,
}

/// The self-consistency of one span of GPS time.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Span {
    /// Start, GPS seconds since 1980-01-06 (a multiple of 5).
    pub start_gps_s: i64,
    /// Points compared.
    pub points: u64,
    /// Median distance to the earlier sweep's surfaces, metres (`None` where no plane was
    /// found).
    pub median_m: Option<f64>,
    /// 90th percentile, metres.
    pub p90_m: Option<f64>,
    /// The largest misalignment of the span's sweeps against those a second before, metres
    /// (`None` where none could be registered).
    pub misalignment_m: Option<f64>,
    /// Whether `misalignment_m` exceeds [`FLAG_MISALIGNED_M`]: the cloud is likely doubled
    /// here.
    pub flagged: bool,
}

/// The run's self-consistency: per span, and overall.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Consistency {
    /// Seconds between the sweeps compared.
    pub lag_s: f64,
    /// Median over all compared points, metres (`None` with none).
    pub median_m: Option<f64>,
    /// 90th percentile over all compared points, metres.
    pub p90_m: Option<f64>,
    /// Median misalignment over all compared sweeps, metres.
    pub misalignment_median_m: Option<f64>,
    /// 90th percentile of the misalignments, metres.
    pub misalignment_p90_m: Option<f64>,
    /// Spans flagged.
    pub flagged_spans: usize,
    /// The spans with compared points, in time order.
    pub spans: Vec<Span>,
}

/// Gathers sampled sweeps in capture order into groups, and compares each group with the
/// group a second before; holds the group being gathered and the last two seconds' groups.
#[derive(Debug, Default)]
pub struct Tracker {
    /// The group being gathered: sweeps of one second come in order, maybe across runs.
    gathering: Option<Sample>,
    done: Comparisons,
}

/// The comparisons made so far, and the groups held as partners for those to come.
#[derive(Debug, Default)]
struct Comparisons {
    recent: std::collections::VecDeque<Sample>,
    /// Per span start (GPS seconds), what its comparisons found.
    by_span: std::collections::BTreeMap<i64, Compared>,
}

/// The sample `all[i]` is compared with: the one of `all[..i]` nearest to a lag before it,
/// within a third of the lag.
fn partner(all: &[&Sample], i: usize) -> Option<usize> {
    let want = all[i].mid.as_nanos() - LAG_NS;
    (0..i)
        .filter(|&j| (all[j].mid.as_nanos() - want).abs() < LAG_NS / 3)
        .min_by_key(|&j| (all[j].mid.as_nanos() - want).abs())
}

impl Comparisons {
    /// Records `later`'s residuals and keeps it as a partner for those to come. Samples must
    /// come in time order.
    fn push(&mut self, later: Sample, found: Compared) {
        let span = (later.mid.as_nanos().div_euclid(1_000_000_000)).div_euclid(SPAN_S) * SPAN_S;
        if !found.residuals.is_empty() || !found.misalignments_m.is_empty() {
            let c = self.by_span.entry(span).or_default();
            c.residuals.extend(found.residuals);
            c.misalignments_m.extend(found.misalignments_m);
        }
        let keep_from = later.mid.as_nanos() - 2 * LAG_NS;
        while self
            .recent
            .front()
            .is_some_and(|s| s.mid.as_nanos() < keep_from)
        {
            self.recent.pop_front();
        }
        self.recent.push_back(later);
    }

    /// Compares each of `samples` (whole groups, in time order, after those compared before)
    /// with its partner among the held groups and those before it.
    fn compare(&mut self, samples: Vec<Sample>) {
        use rayon::prelude::*;
        let held = self.recent.len();
        let all: Vec<&Sample> = self.recent.iter().chain(&samples).collect();
        let found: Vec<Compared> = (held..all.len())
            .into_par_iter()
            .map(|i| {
                partner(&all, i).map_or_else(Compared::default, |j| Compared {
                    residuals: residuals(all[j], all[i]),
                    misalignments_m: misalignment(all[j], all[i]).into_iter().collect(),
                })
            })
            .collect();
        for (s, r) in samples.into_iter().zip(found) {
            self.push(s, r);
        }
    }

    /// The figures.
    fn figures(&self) -> Consistency {
        let q = |v: &mut Vec<f64>, p: f64| {
            v.sort_by(f64::total_cmp);
            (!v.is_empty()).then(|| v[((v.len() - 1) as f64 * p).round() as usize])
        };
        let spans: Vec<Span> = self
            .by_span
            .iter()
            .map(|(&start, c)| {
                let mut r = c.residuals.clone();
                let misalignment_m = c.misalignments_m.iter().copied().reduce(f64::max);
                Span {
                    start_gps_s: start,
                    points: r.len() as u64,
                    p90_m: q(&mut r, 0.9),
                    median_m: q(&mut r, 0.5),
                    misalignment_m,
                    flagged: misalignment_m.is_some_and(|m| m > FLAG_MISALIGNED_M),
                }
            })
            .collect();
        let mut all: Vec<f64> = self
            .by_span
            .values()
            .flat_map(|c| &c.residuals)
            .copied()
            .collect();
        let mut moved: Vec<f64> = self
            .by_span
            .values()
            .flat_map(|c| &c.misalignments_m)
            .copied()
            .collect();
        Consistency {
            lag_s: LAG_NS as f64 * 1e-9,
            median_m: q(&mut all, 0.5),
            p90_m: q(&mut all, 0.9),
            misalignment_median_m: q(&mut moved, 0.5),
            misalignment_p90_m: q(&mut moved, 0.9),
            flagged_spans: spans.iter().filter(|s| s.flagged).count(),
            spans,
        }
    }
}

impl Tracker {
    /// Adds a run of sampled sweeps (in time order, after those added before). Each group
    /// they complete is compared with its partner (the group a lag before it), the groups of
    /// the run on the worker threads (the pipeline goes through `crate::self_check`).
    #[cfg(test)]
    pub fn add_all(&mut self, sweeps: Vec<Sample>) {
        let groups = self.gather(sweeps);
        self.compare(groups);
    }

    /// The figures, once the last group is compared.
    #[cfg(test)]
    pub fn finish(&mut self) -> Consistency {
        let last = self.flush();
        self.compare(last);
        self.figures()
    }

    /// Gathers a run of sampled sweeps (in time order, after those added before) into their
    /// groups: those completed, thinned, to be [`Tracker::compare`]d.
    pub fn gather(&mut self, sweeps: Vec<Sample>) -> Vec<Sample> {
        let mut groups = Vec::new();
        for s in sweeps {
            match &mut self.gathering {
                Some(g) if g.mid == s.mid => {
                    g.points.extend(s.points);
                    g.origin_m = s.origin_m;
                }
                gathering => groups.extend(gathering.replace(s).map(Sample::thinned)),
            }
        }
        groups
    }

    /// The group still being gathered, thinned: the last, once every sweep is in.
    pub fn flush(&mut self) -> Vec<Sample> {
        self.gathering
            .take()
            .map(Sample::thinned)
            .into_iter()
            .collect()
    }

    /// Compares each of `groups` (from [`Tracker::gather`], in time order) with its partner,
    /// on the worker threads.
    pub fn compare(&mut self, groups: Vec<Sample>) {
        self.done.compare(groups);
    }

    /// The figures of the groups compared so far.
    pub fn figures(&self) -> Consistency {
        self.done.figures()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A room's walls and floor seen twice: placed right, the residuals are the noise;
    /// with the second view turned 1 degree about the sensor, walls 10 m away are 17 cm off
    /// and the residuals say so.
    #[test]
    fn a_turned_view_shows() {
        let mut rng = 12345u64;
        let mut noise = || {
            rng ^= rng << 13;
            rng ^= rng >> 7;
            rng ^= rng << 17;
            ((rng >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 0.02
        };
        let mut room = Vec::new();
        for i in 0..200 {
            let u = -10.0 + 0.1 * i as f64;
            for j in 0..20 {
                let z = 0.1 * j as f64;
                room.push([u, 10.0 + noise(), z]);
                room.push([10.0 + noise(), u, z]);
            }
        }
        let view = |turn_rad: f64| Sample {
            mid: GpsTime::from_nanos(0),
            origin_m: [0.0; 3],
            points: {
                let (c, s) = (turn_rad.cos(), turn_rad.sin());
                let mut seen = std::collections::HashSet::new();
                room.iter()
                    .map(|p| [c * p[0] - s * p[1], s * p[0] + c * p[1], p[2]])
                    .filter(|&p| seen.insert(crate::voxel::VoxelKey::of(p, CUBE_M)))
                    .collect()
            },
        };
        let median = |mut v: Vec<f64>| {
            v.sort_by(f64::total_cmp);
            v[v.len() / 2]
        };
        let right = residuals(&view(0.0), &view(0.0));
        assert!(right.len() > 30, "{}", right.len());
        assert!(median(right) < 0.01);
        let turned = residuals(&view(0.0), &view(1f64.to_radians()));
        let m = median(turned);
        assert!(m > 0.05 && m < 0.3, "{m}");
    }

    /// A street seen twice from 1.5 m apart: walls and ground, and a hedge along one side
    /// whose leaves scatter the points over 12 cm, differently in each view. Placed right, the
    /// misalignment stays under a centimetre although the hedge makes the surfaces thick; the
    /// second view 6 cm off sideways and turned 0.4 degrees is misaligned by the distance that
    /// moves its points across their surfaces (computed here from the points themselves: none
    /// of it on the ground) to within a quarter, well under the distance it moves them in all:
    /// the street's length is weak (few cross walls), and the part of the turn that couples
    /// with it is held still.
    #[test]
    fn misalignment_sees_the_placement_not_the_roughness() {
        let view = |seed: u64, origin: [f64; 3], shift: [f64; 3], turn_rad: f64| {
            let (c, s) = (turn_rad.cos(), turn_rad.sin());
            let points = crate::test_util::street(seed)
                .iter()
                .map(|p| {
                    let (x, y) = (p[0] - origin[0], p[1] - origin[1]);
                    [
                        origin[0] + c * x - s * y + shift[0],
                        origin[1] + s * x + c * y + shift[1],
                        p[2] + shift[2],
                    ]
                })
                .collect::<Vec<_>>();
            Sample::of(
                GpsTime::from_nanos(0),
                GpsTime::from_nanos(1_000_000_000),
                origin,
                points.into_iter(),
            )
            .unwrap()
        };
        let earlier = view(1, [0.0; 3], [0.0; 3], 0.0);
        let right = view(2, [0.0, 1.5, 0.0], [0.0; 3], 0.0);
        let mut thick = residuals(&earlier, &right);
        thick.sort_by(f64::total_cmp);
        let p90 = thick[thick.len() * 9 / 10];
        assert!(
            p90 > 0.025,
            "the hedge makes the surfaces thick: p90 {p90} m"
        );
        let m = misalignment(&earlier, &right).unwrap();
        assert!(m < 0.01, "right placement misaligned by {m} m");
        let (turn, shift) = (0.4f64.to_radians(), 0.06);
        let wrong = view(2, [0.0, 1.5, 0.0], [shift, 0.0, 0.0], turn);
        let (across, moved) = {
            // The points thinned as the registration takes them.
            let mut seen = rustc_hash::FxHashSet::default();
            let pts: Vec<_> = right
                .points
                .iter()
                .filter(|&&p| seen.insert(crate::voxel::VoxelKey::of(p, REGISTER_CUBE_M)))
                .collect();
            let (c, s) = (turn.cos(), turn.sin());
            let sum = pts
                .iter()
                .map(|p| {
                    let (x, y) = (p[0], p[1] - 1.5);
                    let (dx, dy) = (c * x - s * y - x + shift, s * x + c * y - y);
                    // Across each point's surface: none on the ground, along the street on
                    // a door recess's sides, across it on the wall and the hedge.
                    let across = if (p[2] + 1.8).abs() < 0.05 {
                        0.0
                    } else if p[0] < -6.05 {
                        dy * dy
                    } else {
                        dx * dx
                    };
                    [across, dx * dx + dy * dy]
                })
                .fold([0.0; 2], |a, b| [a[0] + b[0], a[1] + b[1]]);
            let [across, all] = sum.map(|s| (s / pts.len() as f64).sqrt());
            (across, all)
        };
        let m = misalignment(&earlier, &wrong).unwrap();
        assert!(
            (m - across).abs() < 0.25 * across && m < 0.75 * moved,
            "misaligned by {m} m, moved across the surfaces by {across} m, in all by {moved} m"
        );
        assert!(m > FLAG_MISALIGNED_M, "{m}");
    }

    /// At 600 rpm the group of a whole second is the four sweeps ending in the 0.4 s before it
    /// and the one spanning it; `add_all` gathers them into one sample across runs, and the
    /// sweeps between groups are not sampled.
    #[test]
    fn groups_are_the_sweeps_before_each_second() {
        let ms = |t: i64| GpsTime::from_nanos(t * 1_000_000);
        let sweeps: Vec<(i64, i64)> = (0..30).map(|k| (k * 100 + 5, k * 100 + 104)).collect();
        let grouped: Vec<(i64, Option<i64>)> = sweeps
            .iter()
            .map(|&(a, b)| (a, group_of(ms(a), ms(b))))
            .collect();
        let in_second = |s: i64| {
            grouped
                .iter()
                .filter(|g| g.1 == Some(s * 1_000_000_000))
                .map(|g| g.0)
                .collect::<Vec<_>>()
        };
        assert_eq!(in_second(1), [505, 605, 705, 805, 905]);
        assert_eq!(in_second(2), [1505, 1605, 1705, 1805, 1905]);
        assert_eq!(grouped.iter().filter(|g| g.1.is_none()).count(), 30 - 15);
        let mut t = Tracker::default();
        let sample = |(a, b): (i64, i64)| {
            Sample::of(
                ms(a),
                ms(b),
                [0.0, 0.0, a as f64],
                [[5.0, a as f64 * 0.01, 0.0]].into_iter(),
            )
        };
        let all: Vec<Sample> = sweeps.iter().filter_map(|&w| sample(w)).collect();
        let (first, rest) = all.split_at(7);
        t.add_all(first.to_vec());
        t.add_all(rest.to_vec());
        let c = t.finish();
        assert!(c.spans.is_empty(), "one point a group pins nothing");
        let held = &t.done.recent;
        assert_eq!(held.len(), 3);
        let last = held.back().unwrap();
        assert_eq!(last.mid, ms(3000));
        assert_eq!(
            last.points.len(),
            5,
            "one point from each sweep of the group"
        );
        assert_eq!(last.origin_m[2], 2905.0, "the group's last sweep");
    }

    /// Spans are 5 s of GPS time; the tracker keeps two seconds of samples and pairs each with
    /// the one a second before.
    #[test]
    fn tracker_pairs_and_bins() {
        let s = |t_ms: i64| Sample {
            mid: GpsTime::from_nanos(t_ms * 1_000_000),
            origin_m: [0.0; 3],
            points: Vec::new(),
        };
        let mut t = Comparisons::default();
        for (i, ms) in [1_000_050i64, 1_001_050, 1_002_050, 1_003_050]
            .iter()
            .enumerate()
        {
            let later = s(*ms);
            let all: Vec<&Sample> = t.recent.iter().chain([&later]).collect();
            let found = partner(&all, all.len() - 1).map(|j| all[j].mid);
            assert_eq!(found.is_some(), i > 0);
            if let Some(mid) = found {
                assert_eq!(
                    mid.as_nanos(),
                    (*ms - 1000) * 1_000_000,
                    "the one a second before"
                );
            }
            t.push(
                later,
                Compared {
                    residuals: vec![0.01 * (i + 1) as f64],
                    misalignments_m: vec![0.02 * i as f64],
                },
            );
        }
        let c = t.figures();
        assert_eq!(
            c.spans.iter().map(|s| s.start_gps_s).collect::<Vec<_>>(),
            [1000]
        );
        assert_eq!(c.spans[0].points, 4);
        assert_eq!(c.spans[0].misalignment_m, Some(0.06), "the span's worst");
        assert!(c.spans[0].flagged, "0.06 m > {FLAG_MISALIGNED_M} m");
        assert_eq!(c.misalignment_median_m, Some(0.04));
        assert!(t.recent.len() <= 3);
    }
}
