//! Loops between the passes of a drive, found in the first pass ([`crate::poses`]): where the
//! drive comes back to a place it passed at least [`MIN_APART_S`] before (a second lap, the
//! way back along a street), a sweep of the later pass is registered on the earlier pass's
//! points, and the relative pose found ties the two knots in the estimator
//! ([`LoopFactor`]). A fixed solution's bias that stays for tens of seconds moves both passes
//! alike within each, so nothing a second apart sees it; tied, the two passes are made to
//! agree, each pulled towards the other by what the rest of the chain holds it to.
//!
//! The first [`GATHER_S`] of sweeps seen in each square of [`CELL_M`](crate::revisit::CELL_M) (by the seed's position)
//! are kept, gathered into the first sweep's frame by the odometry; a later sweep whose seed
//! stands within [`CELL_M`](crate::revisit::CELL_M) of a kept place is registered on it, at most once every
//! [`EVERY_S`]. Both poses start from the GNSS seed, so loops are sought only where the
//! trajectory's sigma leaves the registration within reach ([`MAX_SEED_SIGMA_M`]). Memory is
//! bounded by [`MAX_PLACES`] places of [`MAX_POINTS`] points (about 60 MB), not by the drive's
//! length. The revisit residual ([`crate::revisit`]) then measures, on the placed cloud, how
//! well the passes agree.

use nalgebra::{Matrix6, Rotation3, Vector3};
use rustc_hash::FxHashMap;
use timebase::GpsTime;

use crate::estimator::{residual_axes, LoopFactor, RelativeFactor};
use crate::local_map::LocalMap;
use crate::register::register;
use crate::revisit::{cell, nearest_earlier};

/// Least time between two passes tied, seconds (the revisit residual's): a pass crosses a
/// square in seconds, and its own sweeps are tied by the odometry.
pub const MIN_APART_S: i64 = crate::revisit::MIN_APART_S;

/// Seconds of sweeps kept per place: one VLP-16 sweep, thinned, leaves too few points on a
/// wall for the map's 1 m cubes; four give them their shape.
pub const GATHER_S: f64 = 0.4;

/// Horizontal reach of a place's points from its sensor, metres.
pub const KEEP_RANGE_M: f64 = 20.0;

/// Most points kept per place (12 bytes each).
pub const MAX_POINTS: usize = 12_000;

/// Sweeps of [`GATHER_S`] sharing a place's [`MAX_POINTS`].
const SWEEPS_PER_PLACE: usize = 4;

/// Most places kept: 400 squares of [`CELL_M`](crate::revisit::CELL_M) (2 km of new road) in at most 58 MB; a drive
/// that covers more ties its later passes to the first 400 squares only.
pub const MAX_PLACES: usize = 400;

/// Least time between two loops, seconds: one per second of the later pass (the sweeps of
/// one second share the place's points and the seed's error, so more would count them again).
pub const EVERY_S: f64 = 1.0;

/// Largest one-sigma horizontal error of the GNSS trajectory (per axis, metres) at which a
/// sweep is kept or tied: from a worse seed the registration may lock onto the wrong facade.
pub const MAX_SEED_SIGMA_M: f64 = 0.3;

/// Largest correction of the seeds a loop's registration may find: radians, metres. More
/// says the registration slid (a repeated facade), not that the seeds were that far off.
const MAX_CORRECTION: (f64, f64) = (0.05, 1.0);

/// Largest turn between the two passes' sensors tied, radians: a pole or a trunk seen from
/// the other side is fitted on its other face, a hand's width away.
pub const MAX_TURN_RAD: f64 = std::f64::consts::FRAC_PI_4;

/// Chi-square (6 degrees of freedom, p = 1e-5) over which a loop contradicts the chain solved
/// without loops, the GNSS's own sigma allowed at both ends (what a slow bias of the fixed
/// solution, which the loop is there to mend, may move a pass by): the registration slid
/// along a repeated facade or turned where the scene held the turn weakly.
pub const GATE_CHI2: f64 = 33.1;

/// Most registrations of one loop, each from where the last ended.
const REGISTRATIONS: usize = 3;

/// A registration that moves the pose less than this has settled: radians, metres.
const SETTLED: (f64, f64) = (5e-5, 5e-4);

/// The loop's information is the registration's divided by this, as the odometry's
/// ([`crate::poses`]): the registration's normal equations count each point as independent.
const INFLATE: f64 = 4.0;

/// A registered sweep offered to the loops.
pub struct Seen<'a> {
    /// Its knot in the chain.
    pub knot: usize,
    /// Its middle.
    pub mid: GpsTime,
    /// The seed pose at its middle (GNSS position, track and ground attitude): sensor axes to
    /// CRS axes, LiDAR origin in CRS metres.
    pub seed: (Rotation3<f64>, Vector3<f64>),
    /// The GNSS trajectory's horizontal sigma there, metres (the larger axis).
    pub seed_sigma_m: f64,
    /// Its odometry pose (the local map's frame), which placed `points_m`.
    pub odometry: (Rotation3<f64>, Vector3<f64>),
    /// Its deskewed points placed with `odometry`, CRS metres; the first `registered` are the
    /// coarse subset registration uses.
    pub points_m: &'a [Vector3<f64>],
    /// How many of `points_m` registration uses.
    pub registered: usize,
}

/// A kept place: the knot and seed of its first sweep and the points of its first
/// [`GATHER_S`], in that sweep's sensor frame (metres, single precision: within
/// [`KEEP_RANGE_M`], a micrometre).
struct Place {
    knot: usize,
    seed_sigma_m: f64,
    mid: GpsTime,
    seed: (Rotation3<f64>, Vector3<f64>),
    odometry: (Rotation3<f64>, Vector3<f64>),
    points_m: Vec<[f32; 3]>,
}

/// A loop found, with the GNSS's doubt of the two seeds (their horizontal sigmas added in
/// quadrature, metres).
#[derive(Clone, Copy, Debug)]
pub struct Loop {
    /// The loop.
    pub factor: LoopFactor,
    /// The seeds' doubt, metres.
    pub seed_sigma_m: f64,
}

/// The kept places and the loops found so far.
#[derive(Default)]
pub struct Loops {
    places: FxHashMap<(i64, i64), Place>,
    last: Option<GpsTime>,
    /// The map of the place registered on last, by its square (a pass crosses a square in
    /// a few loops).
    cache: Option<((i64, i64), LocalMap)>,
    /// The loops, in the later knots' order.
    pub found: Vec<Loop>,
    /// Registrations tried on an earlier pass.
    pub tried: u64,
}

impl Loops {
    /// Ties `s` to an earlier pass where one is near and due, and keeps it where its square
    /// has no place yet (or adds it to the place its pass began).
    pub fn see(&mut self, s: &Seen<'_>) {
        if s.seed_sigma_m > MAX_SEED_SIGMA_M {
            return;
        }
        if let Some(f) = self.tie(s) {
            self.found.push(f);
        }
        self.keep(s);
    }

    /// Registers `s` on the nearest earlier pass, if one is due: the loop between the two
    /// knots.
    fn tie(&mut self, s: &Seen<'_>) -> Option<Loop> {
        let due = self
            .last
            .is_none_or(|t| (s.mid.as_nanos() - t.as_nanos()) as f64 * 1e-9 >= EVERY_S);
        if !due {
            return None;
        }
        let place = nearest_earlier(&self.places, &s.seed.1.into(), s.mid, |p| {
            (p.seed.1.into(), p.mid)
        })?;
        let (ra, pa) = place.seed;
        let (knot, seed_sigma_m) = (place.knot, place.seed_sigma_m);
        if (ra.inverse() * s.seed.0).angle() > MAX_TURN_RAD {
            return None;
        }
        let key = cell(&pa.into());
        if self.cache.as_ref().is_none_or(|(k, _)| *k != key) {
            let mut map = LocalMap::new(pa.into());
            let placed: Vec<Vector3<f64>> = place
                .points_m
                .iter()
                .map(|p| ra * Vector3::from(p.map(f64::from)) + pa)
                .collect();
            map.insert(&placed, pa.into());
            self.cache = Some((key, map));
        }
        // The later sweep in its sensor frame, registered from its own seed; again from where
        // that ended while it still moves (a seed's heading may be a degree off, more than
        // one registration's rounds close).
        let (ro, oo) = s.odometry;
        let sensor: Vec<Vector3<f64>> = s.points_m[..s.registered]
            .iter()
            .map(|q| ro.inverse() * (q - oo))
            .collect();
        self.last = Some(s.mid);
        self.tried += 1;
        let map = &self.cache.as_ref().expect("built above").1;
        let (mut rb, mut pb) = s.seed;
        let mut reg = None;
        for _ in 0..REGISTRATIONS {
            let points: Vec<Vector3<f64>> = sensor.iter().map(|v| rb * v + pb).collect();
            let r = register(map, &points, pb)?;
            (rb, pb) = (r.rotation * rb, pb + r.translation_m);
            let settled = r.rotation.angle() < SETTLED.0 && r.translation_m.norm() < SETTLED.1;
            reg = Some(r);
            if settled {
                break;
            }
        }
        let reg = reg?;
        let correction = (rb * s.seed.0.inverse()).angle();
        // A loop is a whole pose: where the scene left a direction weak, the registration held
        // it at the seeds and found nothing there.
        if reg.weak > 0
            || correction > MAX_CORRECTION.0
            || (pb - s.seed.1).norm() > MAX_CORRECTION.1
        {
            return None;
        }
        Some(Loop {
            factor: LoopFactor {
                relative: RelativeFactor::between(
                    knot,
                    (&ra, &pa),
                    (&rb, &pb),
                    &(reg.info / INFLATE),
                ),
                later: s.knot,
            },
            seed_sigma_m: seed_sigma_m.hypot(s.seed_sigma_m),
        })
    }

    /// Keeps `s`'s points: a new place where its square has none, or more of the place whose
    /// first [`GATHER_S`] it falls in.
    fn keep(&mut self, s: &Seen<'_>) {
        let full = self.places.len() >= MAX_PLACES;
        let place = match self.places.entry(cell(&s.seed.1.into())) {
            std::collections::hash_map::Entry::Occupied(e) => {
                let p = e.into_mut();
                let young = (s.mid.as_nanos() - p.mid.as_nanos()) as f64 * 1e-9 <= GATHER_S;
                if !young || p.points_m.len() >= MAX_POINTS {
                    return;
                }
                p
            }
            std::collections::hash_map::Entry::Vacant(_) if full => return,
            std::collections::hash_map::Entry::Vacant(e) => e.insert(Place {
                knot: s.knot,
                seed_sigma_m: s.seed_sigma_m,
                mid: s.mid,
                seed: s.seed,
                odometry: s.odometry,
                points_m: Vec::new(),
            }),
        };
        // Into the place's sensor frame by the odometry, which holds over a fraction of a second.
        let (r, o) = place.odometry;
        let to_place = r.inverse();
        let r2 = KEEP_RANGE_M * KEEP_RANGE_M;
        let near: Vec<Vector3<f64>> = s
            .points_m
            .iter()
            .map(|q| q - o)
            .filter(|d| d.x * d.x + d.y * d.y <= r2)
            .collect();
        // Evenly through the sweep (its points come in firing order, round the sensor), each
        // sweep of the place its share.
        let budget = (MAX_POINTS / SWEEPS_PER_PLACE).min(MAX_POINTS - place.points_m.len());
        let stride = near.len().div_ceil(budget.max(1)).max(1);
        place.points_m.extend(
            near.iter()
                .step_by(stride)
                .take(budget)
                .map(|d| to_place * d)
                .map(|d| [d.x as f32, d.y as f32, d.z as f32]),
        );
    }
}

/// The loops of `loops` that agree with the chain solved without them (`knots`,
/// `covariance`: the [`crate::estimator::Solution`]'s) within [`GATE_CHI2`], and how many
/// were left out.
pub fn consistent(
    loops: &[Loop],
    knots: &[crate::estimator::Knot],
    covariance: &[Matrix6<f64>],
) -> (Vec<LoopFactor>, u64) {
    let kept: Vec<LoopFactor> = loops
        .iter()
        .filter(|l| {
            let f = &l.factor;
            let (a, b) = (f.relative.k, f.later);
            let (r, ..) = crate::estimator::relative_terms(&f.relative, &knots[a], &knots[b]);
            // The chain's doubt of the two poses in the residual's axes (rotation in the later
            // sensor's, translation in the earlier's), and the GNSS's own at both ends: the
            // chain averages many epochs as if independent, which a slow bias is not.
            let to = residual_axes(&knots[a].rotation, &knots[b].rotation);
            let mut doubt = to * (covariance[a] + covariance[b]) * to.transpose();
            for i in 3..6 {
                doubt[(i, i)] += l.seed_sigma_m * l.seed_sigma_m;
            }
            // (doubt + info⁻¹)⁻¹ = info (I + doubt info)⁻¹, defined where the scene left the
            // registration's information singular.
            let info = &f.relative.info;
            let gain = (Matrix6::identity() + doubt * info)
                .try_inverse()
                .unwrap_or_else(Matrix6::zeros);
            r.dot(&(info * gain * r)) <= GATE_CHI2
        })
        .map(|l| l.factor)
        .collect();
    let left_out = (loops.len() - kept.len()) as u64;
    (kept, left_out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::estimator::Knot;

    type Rigid = (Rotation3<f64>, Vector3<f64>);

    fn pose(yaw_rad: f64, origin_m: [f64; 3]) -> Rigid {
        (
            Rotation3::from_axis_angle(&Vector3::z_axis(), yaw_rad),
            Vector3::from(origin_m),
        )
    }

    /// The street of [`crate::test_util::street`] (its frame is the world's) closed by a wall
    /// across it at y = 15 m, seen by a sensor at `truth` and placed with `placed_by`; every
    /// `stride`-th point.
    fn seen(seed: u64, truth: &Rigid, placed_by: &Rigid, stride: usize) -> Vec<Vector3<f64>> {
        let across = (0..120).flat_map(|i| {
            (0..30).map(move |j| [-6.0 + 0.1 * i as f64, 15.0, -1.8 + 0.12 * j as f64])
        });
        crate::test_util::street(seed)
            .into_iter()
            .chain(across)
            .step_by(stride)
            .map(|p| placed_by.0 * (truth.0.inverse() * (Vector3::from(p) - truth.1)) + placed_by.1)
            .collect()
    }

    fn sweep<'a>(
        knot: usize,
        t_s: f64,
        seed: Rigid,
        odometry: Rigid,
        points: &'a [Vector3<f64>],
    ) -> Seen<'a> {
        Seen {
            knot,
            mid: GpsTime::from_nanos((t_s * 1e9) as i64),
            seed,
            seed_sigma_m: 0.02,
            odometry,
            points_m: points,
            registered: points.len(),
        }
    }

    /// A street passed twice a minute apart. The second pass's seed is 8 cm and 0.5° off (a
    /// fixed solution's slow bias, the track's heading) and its odometry metres and a degree
    /// adrift: the loop still gives the true relative pose of the two sensors, to a
    /// millimetre and 0.2 mrad, within what its information says. A pass the other way round is not tied (its facades are
    /// seen from the other side).
    #[test]
    fn a_second_pass_is_tied_to_the_first() {
        let mut loops = Loops::default();
        // The first pass stands for its first 0.4 s, the place gathers four sweeps.
        let a = pose(0.0, [0.0; 3]);
        for k in 0..4 {
            let first = seen(1 + k as u64, &a, &a, 1);
            loops.see(&sweep(k, 0.1 * k as f64, a, a, &first));
        }
        assert_eq!((loops.tried, loops.found.len()), (0, 0));
        let b = pose(0.004, [0.3, 1.5, 0.02]);
        let seed = pose(0.004 + 0.009, [0.38, 1.45, 0.05]);
        let drifted = pose(0.02, [3.0, -2.0, 0.1]);
        let second = seen(10, &b, &drifted, 4);
        loops.see(&sweep(600, 60.0, seed, drifted, &second));
        assert_eq!((loops.tried, loops.found.len()), (1, 1));
        let f = loops.found[0].factor;
        assert_eq!((f.relative.k, f.later), (0, 600));
        let turn = crate::estimator::log(&(f.relative.rotation.inverse() * (a.0.inverse() * b.0)));
        let t = a.0.inverse() * (b.1 - a.1);
        let off = f.relative.translation_m - t;
        let r = nalgebra::Vector6::new(turn.x, turn.y, turn.z, off.x, off.y, off.z);
        // Within what its (inflated) information says: chi-square, 6 degrees, p = 0.01.
        let d2 = r.dot(&(f.relative.info * r));
        assert!(d2 < 16.8, "{d2}");
        assert!(turn.norm() < 2e-4, "{turn}");
        assert!(off.norm() < 0.001, "{off}");
        // Within the same second: not due.
        loops.see(&sweep(601, 60.1, seed, drifted, &second));
        assert_eq!(loops.tried, 1);
        // The way back, turned round.
        let back = pose(std::f64::consts::PI, [0.3, 1.5, 0.0]);
        let points = seen(11, &back, &back, 4);
        loops.see(&sweep(900, 90.0, back, back, &points));
        assert_eq!((loops.tried, loops.found.len()), (1, 1));

        // The gate: the chain where the loop says (kept), and 0.5 m off it (left out).
        let knot = |p: &Rigid| Knot {
            time: GpsTime::from_nanos(0),
            rotation: p.0,
            origin_m: p.1,
        };
        let mut knots = vec![knot(&a); 601];
        knots[600] = knot(&b);
        let covariance = vec![Matrix6::identity() * 1e-6; 601];
        let (kept, left_out) = consistent(&loops.found, &knots, &covariance);
        assert_eq!((kept.len(), left_out), (1, 0));
        knots[600].origin_m.x += 0.5;
        let (kept, left_out) = consistent(&loops.found, &knots, &covariance);
        assert_eq!((kept.len(), left_out), (0, 1));
    }
}
