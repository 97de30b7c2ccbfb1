//! How well the cloud agrees with itself, for users who have no truth: once a second, a
//! placed sweep is compared with the sweep placed one second earlier. Where both see the same
//! surface (a wall, the ground, a car's side), a right placement puts them on top of each
//! other to within the range noise; a wrong heading or position doubles the surface by its
//! error. Each comparison is the distance of the later sweep's points to planes fitted to the
//! earlier sweep's neighbours; the report gives its median and 90th percentile per 5 s span
//! of GPS time and flags the spans whose 90th percentile exceeds [`FLAG_P90_M`].

use std::num::NonZero;

use kiddo::{ImmutableKdTree, SquaredEuclidean};
use serde::{Deserialize, Serialize};
use timebase::GpsTime;

use crate::place::Placed;

/// A sweep is sampled when it spans a whole multiple of this much GPS time, nanoseconds.
const SAMPLE_EVERY_NS: i64 = 1_000_000_000;
/// The earlier sweep compared with: this long before, nanoseconds (the sampled sweep nearest
/// to it, within a third of a second).
const LAG_NS: i64 = 1_000_000_000;
/// Cube side of the voxel subsample of a sampled sweep, metres.
const CUBE_M: f64 = 0.25;
/// Points of a sampled sweep kept: this horizontal distance from the sensor, metres.
const RANGE_M: [f64; 2] = [3.0, 30.0];
/// Every how many of the later sweep's subsampled points are compared.
const QUERY_STRIDE: usize = 12;
/// Neighbours and their farthest distance for a plane, metres.
const NEIGHBOURS: usize = 8;
const NEIGHBOUR_RADIUS_M: f64 = 0.6;
/// A neighbourhood is a plane when its smallest spread (variance) is under this share of the
/// middle one, and spreads in two directions: its middle spread at least this share of the
/// largest (the points of one ring lie on a line, which has no normal).
const PLANARITY: f64 = 0.1;
const SPREAD: f64 = 0.15;
/// Span of GPS time each reported figure covers, seconds.
const SPAN_S: i64 = 5;
/// A span whose 90th percentile residual exceeds this is flagged, metres: a consistent
/// cloud from a VLP-16 (1-3 cm of range noise) stays well under it.
pub const FLAG_P90_M: f64 = 0.08;

/// One sampled sweep: its time and its subsample in the output CRS.
#[derive(Clone, Debug)]
pub struct Sample {
    /// Middle of the sweep.
    pub mid: GpsTime,
    /// Voxel subsample of its placed points, CRS metres.
    pub points: Vec<[f64; 3]>,
}

/// Whether a sweep fired from `first` to `last` is sampled: it spans a whole second of GPS
/// time (one sweep a second, whatever the thread count).
pub fn sampled(first: GpsTime, last: GpsTime) -> bool {
    first.as_nanos().div_euclid(SAMPLE_EVERY_NS) != last.as_nanos().div_euclid(SAMPLE_EVERY_NS)
}

impl Sample {
    /// The subsample of a placed sweep fired from `first` to `last`, if it is one of those
    /// sampled (it spans a whole second of GPS time). `points` are its placed points, CRS
    /// metres; `origin_m` the sensor's position at its first firing.
    pub fn of(
        first: GpsTime,
        last: GpsTime,
        origin_m: [f64; 3],
        points: impl Iterator<Item = [f64; 3]>,
    ) -> Option<Sample> {
        if !sampled(first, last) {
            return None;
        }
        let (a, b) = (first.as_nanos(), last.as_nanos());
        let mut seen = rustc_hash::FxHashSet::default();
        let [near, far] = RANGE_M.map(|r| r * r);
        let points = points
            .filter(|p| {
                let (dx, dy) = (p[0] - origin_m[0], p[1] - origin_m[1]);
                (near..=far).contains(&(dx * dx + dy * dy))
            })
            .filter(|&p| seen.insert(crate::voxel::VoxelKey::of(p, CUBE_M)))
            .collect();
        Some(Sample {
            mid: GpsTime::from_nanos(a + (b - a) / 2),
            points,
        })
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
    let tree: ImmutableKdTree<f64, 3> = ImmutableKdTree::new_from_slice(&earlier.points);
    let k = NonZero::new(NEIGHBOURS).unwrap_or(NonZero::<usize>::MIN);
    let r2 = NEIGHBOUR_RADIUS_M * NEIGHBOUR_RADIUS_M;
    later
        .points
        .iter()
        .step_by(QUERY_STRIDE)
        .filter_map(|q| {
            let nn = tree.nearest_n_within::<SquaredEuclidean>(q, r2, k, false);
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
            let e = nalgebra::SymmetricEigen::new(cov);
            let mut order = [0usize, 1, 2];
            order.sort_by(|&a, &b| e.eigenvalues[a].total_cmp(&e.eigenvalues[b]));
            let [lo, mid, hi] = order.map(|i| e.eigenvalues[i]);
            if !(lo <= PLANARITY * mid && mid >= SPREAD * hi) {
                return None;
            }
            let normal = e.eigenvectors.column(order[0]);
            Some((nalgebra::Vector3::from(*q) - c).dot(&normal).abs())
        })
        .collect()
}

/// The self-consistency of one span of GPS time.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Span {
    /// Start, GPS seconds since 1980-01-06 (a multiple of 5).
    pub start_gps_s: i64,
    /// Points compared.
    pub points: u64,
    /// Median distance to the earlier sweep's surfaces, metres.
    pub median_m: f64,
    /// 90th percentile, metres.
    pub p90_m: f64,
    /// Whether `p90_m` exceeds [`FLAG_P90_M`]: the cloud is likely doubled here.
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
    /// Spans flagged.
    pub flagged_spans: usize,
    /// The spans with compared points, in time order.
    pub spans: Vec<Span>,
}

/// Gathers sampled sweeps in capture order and their residuals against the sweeps a second
/// before; holds only the last second or so of samples.
#[derive(Debug, Default)]
pub struct Tracker {
    recent: std::collections::VecDeque<Sample>,
    /// Per span start (GPS seconds), the residuals in it.
    by_span: std::collections::BTreeMap<i64, Vec<f64>>,
}

/// The sample `all[i]` is compared with: the one of `all[..i]` nearest to a lag before it,
/// within a third of the lag.
fn partner(all: &[&Sample], i: usize) -> Option<usize> {
    let want = all[i].mid.as_nanos() - LAG_NS;
    (0..i)
        .filter(|&j| (all[j].mid.as_nanos() - want).abs() < LAG_NS / 3)
        .min_by_key(|&j| (all[j].mid.as_nanos() - want).abs())
}

impl Tracker {
    /// Records `later`'s residuals and keeps it as a partner for those to come. Samples must
    /// come in time order.
    fn push(&mut self, later: Sample, residuals: Vec<f64>) {
        let span = (later.mid.as_nanos().div_euclid(1_000_000_000)).div_euclid(SPAN_S) * SPAN_S;
        if !residuals.is_empty() {
            self.by_span.entry(span).or_default().extend(residuals);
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

    /// Adds a run of samples (in time order, after those added before), each compared with
    /// its partner (the sample nearest a lag before it) among the held samples and those before it in the run, on the worker
    /// threads.
    pub fn add_all(&mut self, samples: Vec<Sample>) {
        use rayon::prelude::*;
        let held = self.recent.len();
        let all: Vec<&Sample> = self.recent.iter().chain(&samples).collect();
        let found: Vec<Vec<f64>> = (held..all.len())
            .into_par_iter()
            .map(|i| partner(&all, i).map_or_else(Vec::new, |j| residuals(all[j], all[i])))
            .collect();
        for (s, r) in samples.into_iter().zip(found) {
            self.push(s, r);
        }
    }

    /// The figures.
    pub fn finish(&self) -> Consistency {
        let q = |v: &mut Vec<f64>, p: f64| {
            v.sort_by(f64::total_cmp);
            v[((v.len() - 1) as f64 * p).round() as usize]
        };
        let spans: Vec<Span> = self
            .by_span
            .iter()
            .map(|(&start, r)| {
                let mut r = r.clone();
                let p90 = q(&mut r, 0.9);
                Span {
                    start_gps_s: start,
                    points: r.len() as u64,
                    median_m: q(&mut r, 0.5),
                    p90_m: p90,
                    flagged: p90 > FLAG_P90_M,
                }
            })
            .collect();
        let mut all: Vec<f64> = self.by_span.values().flatten().copied().collect();
        Consistency {
            lag_s: LAG_NS as f64 * 1e-9,
            median_m: (!all.is_empty()).then(|| q(&mut all, 0.5)),
            p90_m: (!all.is_empty()).then(|| q(&mut all, 0.9)),
            flagged_spans: spans.iter().filter(|s| s.flagged).count(),
            spans,
        }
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
        assert!(right.len() > 100);
        assert!(median(right) < 0.01);
        let turned = residuals(&view(0.0), &view(1f64.to_radians()));
        let m = median(turned);
        assert!(m > 0.05 && m < 0.3, "{m}");
    }

    /// Spans are 5 s of GPS time; the tracker keeps two seconds of samples and pairs each with
    /// the one a second before.
    #[test]
    fn tracker_pairs_and_bins() {
        let s = |t_ms: i64| Sample {
            mid: GpsTime::from_nanos(t_ms * 1_000_000),
            points: Vec::new(),
        };
        let mut t = Tracker::default();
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
            t.push(later, vec![0.01 * (i + 1) as f64]);
        }
        let c = t.finish();
        assert_eq!(
            c.spans.iter().map(|s| s.start_gps_s).collect::<Vec<_>>(),
            [1000]
        );
        assert_eq!(c.spans[0].points, 4);
        assert!(t.recent.len() <= 3);
    }
}
