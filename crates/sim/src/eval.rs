//! Scoring a point cloud against the scene it was made from: each point's distance to the
//! nearest surface (RMSE, median, 95th percentile, share within 5 and 10 cm), and per primitive
//! the points, their RMSE and the share of its surface covered.
//!
//! A [`Scorer`] takes points one at a time in bounded memory (a histogram for the percentiles,
//! a set of 0.5 m cells per primitive for coverage); scorers of separate chunks merge, in any
//! order, to the same result.

use std::collections::HashSet;

use serde::Serialize;

use crate::scene::{Cell, Scene};

/// Histogram bins: 0.1 mm up to 1 m, then 1 cm up to 100 m, then one overflow bin.
const FINE_M: f64 = 1e-4;
const FINE_BINS: usize = 10_000;
const COARSE_M: f64 = 1e-2;
const COARSE_BINS: usize = 9_900;

/// A point within this distance of a surface counts toward that surface's coverage, metres.
pub const COVERAGE_DISTANCE_M: f64 = 0.10;

/// Per-primitive figures.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PrimitiveScore {
    /// Primitive name.
    pub name: String,
    /// Points nearest to it.
    pub points: u64,
    /// Their RMS distance, metres (`None` without points).
    pub rmse_m: Option<f64>,
    /// Share of its surface's 0.5 m cells with a point within 10 cm, 0..1.
    pub coverage: f64,
}

/// Whole-cloud figures.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CloudScore {
    /// Points scored.
    pub points: u64,
    /// RMS distance to the nearest surface, metres.
    pub rmse_m: f64,
    /// Median distance, metres (to 0.1 mm below 1 m).
    pub median_m: f64,
    /// 95th percentile distance, metres.
    pub p95_m: f64,
    /// 99th percentile distance, metres: the doubled walls and smeared poles a user sees.
    pub p99_m: f64,
    /// Share of points within 5 cm.
    pub within_5cm: f64,
    /// Share of points within 10 cm.
    pub within_10cm: f64,
    /// Per primitive, in scene order.
    pub primitives: Vec<PrimitiveScore>,
}

/// Accumulates point distances.
#[derive(Clone, Debug)]
pub struct Scorer<'a> {
    scene: &'a Scene,
    hist: Vec<u64>,
    sq: f64,
    n: u64,
    within5: u64,
    within10: u64,
    prim_n: Vec<u64>,
    prim_sq: Vec<f64>,
    cells: HashSet<Cell>,
}

impl<'a> Scorer<'a> {
    /// An empty scorer.
    ///
    /// ```
    /// use lidarfuse_sim::{default_scene, Scene, Scorer};
    /// let scene = Scene::new(default_scene()).unwrap();
    /// let mut s = Scorer::new(&scene);
    /// s.add([0.0, 5.0, 0.03]); // 3 cm above flat ground
    /// s.add([0.0, 6.0, -0.04]); // 4 cm below it
    /// let score = s.finish();
    /// assert!((score.rmse_m - (0.03f64.powi(2) / 2.0 + 0.04f64.powi(2) / 2.0).sqrt()).abs() < 1e-12);
    /// assert_eq!(score.within_5cm, 1.0);
    /// ```
    pub fn new(scene: &'a Scene) -> Scorer<'a> {
        let k = scene.file.primitives.len();
        Scorer {
            scene,
            hist: vec![0; FINE_BINS + COARSE_BINS + 1],
            sq: 0.0,
            n: 0,
            within5: 0,
            within10: 0,
            prim_n: vec![0; k],
            prim_sq: vec![0.0; k],
            cells: HashSet::new(),
        }
    }

    /// Scores one point, ENU metres in the scene's frame.
    pub fn add(&mut self, p: [f64; 3]) {
        let (d, prim, cell) = self.scene.nearest(p);
        if prim == usize::MAX {
            return;
        }
        let bin = if d < 1.0 {
            (d / FINE_M) as usize
        } else {
            (FINE_BINS + ((d - 1.0) / COARSE_M) as usize).min(FINE_BINS + COARSE_BINS)
        };
        self.hist[bin.min(FINE_BINS + COARSE_BINS)] += 1;
        self.sq += d * d;
        self.n += 1;
        self.within5 += u64::from(d <= 0.05);
        self.within10 += u64::from(d <= 0.10);
        self.prim_n[prim] += 1;
        self.prim_sq[prim] += d * d;
        if d <= COVERAGE_DISTANCE_M {
            if let Some(c) = cell {
                self.cells.insert(c);
            }
        }
    }

    /// Adds another scorer's points.
    pub fn merge(&mut self, o: Scorer<'_>) {
        for (a, b) in self.hist.iter_mut().zip(o.hist) {
            *a += b;
        }
        self.sq += o.sq;
        self.n += o.n;
        self.within5 += o.within5;
        self.within10 += o.within10;
        for i in 0..self.prim_n.len() {
            self.prim_n[i] += o.prim_n[i];
            self.prim_sq[i] += o.prim_sq[i];
        }
        self.cells.extend(o.cells);
    }

    fn percentile(&self, q: f64) -> f64 {
        if self.n == 0 {
            return f64::NAN;
        }
        let target = (q * self.n as f64).ceil().max(1.0) as u64;
        let mut acc = 0;
        for (i, &c) in self.hist.iter().enumerate() {
            acc += c;
            if acc >= target {
                return if i < FINE_BINS {
                    (i as f64 + 0.5) * FINE_M
                } else {
                    1.0 + ((i - FINE_BINS) as f64 + 0.5) * COARSE_M
                };
            }
        }
        f64::INFINITY
    }

    /// The figures.
    pub fn finish(&self) -> CloudScore {
        let total = self.scene.cells_per_primitive();
        let mut covered = vec![0usize; total.len()];
        let owners = self.scene.cell_owners();
        for c in &self.cells {
            covered[owners[c.item as usize]] += 1;
        }
        let share = |a: u64| {
            if self.n > 0 {
                a as f64 / self.n as f64
            } else {
                0.0
            }
        };
        CloudScore {
            points: self.n,
            rmse_m: if self.n > 0 {
                (self.sq / self.n as f64).sqrt()
            } else {
                f64::NAN
            },
            median_m: self.percentile(0.5),
            p95_m: self.percentile(0.95),
            p99_m: self.percentile(0.99),
            within_5cm: share(self.within5),
            within_10cm: share(self.within10),
            primitives: self
                .scene
                .file
                .primitives
                .iter()
                .enumerate()
                .map(|(i, p)| PrimitiveScore {
                    name: p.name.clone(),
                    points: self.prim_n[i],
                    rmse_m: (self.prim_n[i] > 0)
                        .then(|| (self.prim_sq[i] / self.prim_n[i] as f64).sqrt()),
                    coverage: if total[i] > 0 {
                        (covered[i] as f64 / total[i] as f64).min(1.0)
                    } else {
                        0.0
                    },
                })
                .collect(),
        }
    }
}

/// Points read and scored per batch from a LAS file (bounded memory).
const LAS_BATCH: u64 = 1 << 20;

/// Scores a LAS or LAZ cloud against `scene`: its coordinates are taken in the CRS its WKT
/// record names (see [`gnss::Crs::from_wkt`]), converted to the scene's ENU frame.
pub fn score_las(path: &std::path::Path, scene: &Scene) -> crate::Result<CloudScore> {
    score_las_near(path, scene, None)
}

/// Points within a horizontal distance of the drive: the truth path's samples in a grid of
/// cells as large as the distance, so a point needs only its 3 x 3 neighbouring cells.
#[derive(Clone, Debug)]
pub struct NearPath {
    radius_m: f64,
    cells: std::collections::HashMap<(i64, i64), Vec<[f64; 2]>>,
}

impl NearPath {
    /// Around the truth's LiDAR origin path (ENU), within `radius_m` horizontally.
    ///
    /// ```no_run
    /// let truth = lidarfuse_sim::Truth::read("sim-out/truth.csv".as_ref()).unwrap();
    /// let near = lidarfuse_sim::eval::NearPath::new(&truth, 20.0);
    /// assert!(near.contains([0.0, 5.0, 1.0]));
    /// ```
    pub fn new(truth: &Truth, radius_m: f64) -> NearPath {
        let r = radius_m.max(1e-3);
        let mut cells: std::collections::HashMap<(i64, i64), Vec<[f64; 2]>> = Default::default();
        let mut last: Option<[f64; 2]> = None;
        for p in &truth.enu {
            let q = [p[0], p[1]];
            // Samples a quarter metre apart are plenty for a radius of metres.
            if last.is_some_and(|l| (l[0] - q[0]).hypot(l[1] - q[1]) < 0.25) {
                continue;
            }
            last = Some(q);
            let key = ((q[0] / r).floor() as i64, (q[1] / r).floor() as i64);
            cells.entry(key).or_default().push(q);
        }
        NearPath { radius_m: r, cells }
    }

    /// Whether an ENU point is within the radius of the path, horizontally.
    pub fn contains(&self, p: [f64; 3]) -> bool {
        let (cx, cy) = (
            (p[0] / self.radius_m).floor() as i64,
            (p[1] / self.radius_m).floor() as i64,
        );
        (-1..=1).any(|dx| {
            (-1..=1).any(|dy| {
                self.cells.get(&(cx + dx, cy + dy)).is_some_and(|v| {
                    v.iter()
                        .any(|q| (q[0] - p[0]).hypot(q[1] - p[1]) <= self.radius_m)
                })
            })
        })
    }
}

/// As [`score_las`], scoring only the points `near` keeps.
pub fn score_las_near(
    path: &std::path::Path,
    scene: &Scene,
    near: Option<&NearPath>,
) -> crate::Result<CloudScore> {
    Ok(score_las_classified(path, scene, near, 1, 0, &|_| Some(0), &|_| {})?.all)
}

/// Scores of a cloud split by time: all points, and each class.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ClassifiedScore {
    /// Every scored point.
    pub all: CloudScore,
    /// The points of each class.
    pub classes: Vec<CloudScore>,
}

/// As [`score_las_near`], with the points split into `classes` scores by their time:
/// `classify` maps a point's GPS time (seconds since the GPS epoch) to its class, or `None` to
/// skip it (a class at or past `classes` counts in the whole only). Used to score the cloud
/// while RTK is fixed, floating or lost, or per time bin, in one pass. Only every `stride`-th
/// point of the file is scored (1 for all): a long drive's tens of millions of points give the
/// same figures to a few tenths of a millimetre from a tenth of them. `progress` is told the
/// share of the file's points read (0 to 1).
pub fn score_las_classified(
    path: &std::path::Path,
    scene: &Scene,
    near: Option<&NearPath>,
    stride: usize,
    classes: usize,
    classify: &(dyn Fn(f64) -> Option<usize> + Sync),
    progress: &dyn Fn(f64),
) -> crate::Result<ClassifiedScore> {
    use rayon::prelude::*;
    let err = |m: String| crate::Error::File {
        path: path.to_path_buf(),
        message: m,
    };
    let mut reader = las::Reader::from_path(path).map_err(|e| err(e.to_string()))?;
    let wkt = reader
        .header()
        .get_wkt_crs_bytes()
        .ok_or_else(|| err("no WKT coordinate system record (LASF_Projection 2112)".into()))?;
    let crs = gnss::Crs::from_wkt(&String::from_utf8_lossy(wkt)).map_err(|e| err(e.to_string()))?;
    // Adjusted standard GPS time is GPS seconds minus 1e9; week time cannot be classified.
    let adjusted = matches!(reader.header().gps_time_type(), las::GpsTimeType::Standard);
    let frame = gnss::EnuFrame::new(scene.file.origin);
    let count = reader.header().number_of_points().max(1) as f64;
    // One scorer per class, and the last for the whole.
    let mut total: Vec<Scorer<'_>> = (0..=classes).map(|_| Scorer::new(scene)).collect();
    let stride = stride.max(1) as u64;
    // Index in the file of the batch's first point.
    let mut first = 0u64;
    loop {
        let batch = reader
            .read_points(LAS_BATCH)
            .map_err(|e| err(e.to_string()))?;
        if batch.is_empty() {
            break;
        }
        let shift = if adjusted { 1e9 } else { 0.0 };
        let times: Vec<f64> = match batch.gps_time() {
            Some(t) => t.map(|t| t + shift).collect(),
            None => vec![f64::NAN; batch.len()],
        };
        let skip = (stride - first % stride) % stride;
        first += batch.len() as u64;
        progress(first as f64 / count);
        let xyzt: Vec<([f64; 3], f64)> = batch
            .x()
            .zip(batch.y())
            .zip(batch.z())
            .zip(times)
            .map(|(((x, y), z), t)| ([x, y, z], t))
            .skip(skip as usize)
            .step_by(stride as usize)
            .collect();
        let parts: Vec<crate::Result<Vec<Scorer<'_>>>> = xyzt
            .par_chunks(xyzt.len().div_ceil(8).max(16_384))
            .map(|chunk| {
                let mut s: Vec<Scorer<'_>> = (0..=classes).map(|_| Scorer::new(scene)).collect();
                for (p, t) in chunk {
                    let Some(class) = classify(*t) else {
                        continue;
                    };
                    let g = crs.inverse(*p).map_err(|e| err(e.to_string()))?;
                    let q = frame.to_enu(&g);
                    if near.is_none_or(|n| n.contains(q)) {
                        if class < classes {
                            s[class].add(q);
                        }
                        s[classes].add(q);
                    }
                }
                Ok(s)
            })
            .collect();
        for p in parts {
            for (t, s) in total.iter_mut().zip(p?) {
                t.merge(s);
            }
        }
    }
    let all = total.pop().map(|s| s.finish());
    Ok(ClassifiedScore {
        all: all.unwrap_or_else(|| Scorer::new(scene).finish()),
        classes: total.iter().map(Scorer::finish).collect(),
    })
}

/// The simulator's truth trajectory (`truth.csv`): the LiDAR origin's position and attitude.
#[derive(Clone, Debug)]
pub struct Truth {
    /// GPS time of each sample, nanoseconds.
    t_ns: Vec<i64>,
    /// LiDAR origin, ENU metres.
    enu: Vec<[f64; 3]>,
    /// Sensor heading, pitch, roll, radians (heading unwrapped).
    hpr: Vec<[f64; 3]>,
}

impl Truth {
    /// Reads a `truth.csv` written by [`crate::simulate`].
    pub fn read(path: &std::path::Path) -> crate::Result<Truth> {
        let err = |line: usize, m: &str| crate::Error::File {
            path: path.to_path_buf(),
            message: format!("line {line}: {m}"),
        };
        // A day at 100 Hz is 1 GB; more is not a truth file (`/dev/zero` grew without end).
        const LIMIT_BYTES: u64 = 1 << 30;
        let mut text = String::new();
        use std::io::Read;
        std::fs::File::open(path)
            .map_err(|e| err(0, &e.to_string()))?
            .take(LIMIT_BYTES + 1)
            .read_to_string(&mut text)
            .map_err(|e| err(0, &e.to_string()))?;
        if text.len() as u64 > LIMIT_BYTES {
            return Err(err(0, "larger than 1 GB; not a truth file"));
        }
        let mut t = Truth {
            t_ns: Vec::new(),
            enu: Vec::new(),
            hpr: Vec::new(),
        };
        let mut last_h = 0.0f64;
        for (i, line) in text.lines().enumerate().skip(1) {
            let f: Vec<&str> = line.split(',').collect();
            if f.len() < 12 {
                return Err(err(i + 1, "expected 13 columns"));
            }
            let (s, ns) = f[2].split_once('.').unwrap_or((f[2], "0"));
            let secs: i64 = s.parse().map_err(|_| err(i + 1, "gps_time_s"))?;
            let nanos: i64 = format!("{ns:0<9}")[..9]
                .parse()
                .map_err(|_| err(i + 1, "gps_time_s"))?;
            let num = |k: usize| f[k].parse::<f64>().map_err(|_| err(i + 1, "number"));
            let mut h = num(9)?.to_radians();
            // Unwrap the heading so interpolation never goes the long way round.
            while h - last_h > std::f64::consts::PI {
                h -= std::f64::consts::TAU;
            }
            while h - last_h < -std::f64::consts::PI {
                h += std::f64::consts::TAU;
            }
            last_h = h;
            t.t_ns.push(secs * 1_000_000_000 + nanos);
            t.enu.push([num(3)?, num(4)?, num(5)?]);
            t.hpr
                .push([h, num(10)?.to_radians(), num(11)?.to_radians()]);
        }
        if t.t_ns.len() < 2 {
            return Err(err(0, "fewer than two samples"));
        }
        Ok(t)
    }

    /// GPS times of the first and last samples.
    pub fn span(&self) -> (timebase::GpsTime, timebase::GpsTime) {
        let t = |ns: i64| timebase::GpsTime::from_nanos(ns);
        (t(self.t_ns[0]), t(self.t_ns[self.t_ns.len() - 1]))
    }

    /// The LiDAR origin (ENU) and the sensor's rotation at GPS time `t`, interpolated; `None`
    /// outside the truth.
    pub fn at(&self, t: timebase::GpsTime) -> Option<([f64; 3], nalgebra::Rotation3<f64>)> {
        let ns = t.as_nanos();
        let k = self.t_ns.partition_point(|&x| x <= ns);
        if k == 0 || (k == self.t_ns.len() && ns > self.t_ns[k - 1]) {
            return None;
        }
        let (a, b) = (k - 1, k.min(self.t_ns.len() - 1));
        let w = if b > a {
            (ns - self.t_ns[a]) as f64 / (self.t_ns[b] - self.t_ns[a]) as f64
        } else {
            0.0
        };
        let lerp = |x: [f64; 3], y: [f64; 3]| std::array::from_fn(|i| x[i] + w * (y[i] - x[i]));
        let p = lerp(self.enu[a], self.enu[b]);
        let [h, pi, r] = lerp(self.hpr[a], self.hpr[b]);
        Some((p, crate::path::vehicle_rotation(h, pi, r)))
    }
}

/// One pose of the LiDAR to score: GPS time, its origin (ENU metres, the scene's frame) and the
/// vehicle's rotation (vehicle axes into ENU, as [`crate::path::vehicle_rotation`]).
pub type PoseSample = (timebase::GpsTime, [f64; 3], nalgebra::Rotation3<f64>);

/// How far poses are from the truth, and what that does to a point.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct PoseScore {
    /// Poses compared (inside the truth's time span).
    pub samples: u64,
    /// RMS 3-D error of the LiDAR origin, metres.
    pub position_rmse_m: f64,
    /// RMS error of the vehicle's roll, pitch and heading, degrees (the rotation error's
    /// components about its forward, right and up axes).
    pub roll_pitch_heading_rmse_deg: [f64; 3],
    /// RMS error per axis of a point at [`POSE_POINT_RANGE_M`] that these poses place, metres:
    /// `√((|δp|² + (δh² + (δr² + δp²) / 2) r²) / 3)`, the truth's counterpart of the verdict's
    /// point sigma (which weighs the pose covariance the same way).
    pub point_rmse_m: f64,
}

/// The horizontal range at which a pose's attitude error is turned into a point's, metres (the
/// verdict's `POINT_RANGE_M`).
pub const POSE_POINT_RANGE_M: f64 = 10.0;

/// Scores poses against the truth (whose rotation is the sensor's: `boresight`, sensor to
/// vehicle axes, turns a pose's vehicle into it): all of them, and with `bins` (the drive's
/// start and a width in seconds) per bin, as `(bin start in seconds from the start, score)`.
pub fn score_poses(
    samples: &[PoseSample],
    truth: &Truth,
    boresight: &nalgebra::Rotation3<f64>,
    bins: Option<(timebase::GpsTime, f64)>,
) -> (PoseScore, Vec<(f64, PoseScore)>) {
    #[derive(Default)]
    struct Sums {
        n: u64,
        position: f64,
        angles: [f64; 3],
        point: f64,
    }
    let done = |s: &Sums| {
        let n = s.n.max(1) as f64;
        PoseScore {
            samples: s.n,
            position_rmse_m: (s.position / n).sqrt(),
            roll_pitch_heading_rmse_deg: s.angles.map(|a| (a / n).sqrt().to_degrees()),
            point_rmse_m: (s.point / n).sqrt(),
        }
    };
    let mut all = Sums::default();
    let mut binned: std::collections::BTreeMap<i64, Sums> = Default::default();
    let r2 = POSE_POINT_RANGE_M * POSE_POINT_RANGE_M;
    for (t, origin, rotation) in samples {
        let Some((o, truth_rotation)) = truth.at(*t) else {
            continue;
        };
        let dp = nalgebra::Vector3::from(*origin) - nalgebra::Vector3::from(o);
        // In vehicle axes: x right (pitch), y forward (roll), z up (heading).
        let turn = boresight * (truth_rotation.inverse() * rotation * boresight).scaled_axis();
        let [roll, pitch, heading] = [turn.y, turn.x, turn.z].map(|a| a * a);
        let point = (dp.norm_squared() + (heading + (roll + pitch) / 2.0) * r2) / 3.0;
        let sums = std::iter::once(&mut all).chain(bins.and_then(|(t0, w)| {
            let s = (t.as_nanos() - t0.as_nanos()) as f64 * 1e-9;
            (s >= 0.0).then(|| binned.entry((s / w) as i64).or_default())
        }));
        for x in sums {
            x.n += 1;
            x.position += dp.norm_squared();
            x.angles[0] += roll;
            x.angles[1] += pitch;
            x.angles[2] += heading;
            x.point += point;
        }
    }
    let w = bins.map_or(0.0, |b| b.1);
    (
        done(&all),
        binned
            .iter()
            .map(|(&k, s)| (k as f64 * w, done(s)))
            .collect(),
    )
}

/// Horizontal and vertical error of a trajectory against the truth.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TrajectoryScore {
    /// Samples compared (inside the truth's time span).
    pub samples: u64,
    /// Horizontal RMS error, metres.
    pub horizontal_rmse_m: f64,
    /// Horizontal 95th percentile error, metres.
    pub horizontal_p95_m: f64,
    /// Largest horizontal error, metres.
    pub horizontal_max_m: f64,
    /// Vertical RMS error, metres.
    pub vertical_rmse_m: f64,
    /// Largest vertical error, metres.
    pub vertical_max_m: f64,
}

/// Scores trajectory samples (GPS time, ENU position in the scene frame) against the truth. The
/// samples are of the point `offset_m` from the LiDAR origin in the sensor frame: zero for a
/// LiDAR trajectory, the lever arm (rotated by the boresight) for an antenna trajectory.
pub fn score_trajectory(
    samples: &[(timebase::GpsTime, [f64; 3])],
    truth: &Truth,
    offset_m: [f64; 3],
) -> TrajectoryScore {
    let mut h = Vec::new();
    let mut v = Vec::new();
    for (t, p) in samples {
        let Some((o, r)) = truth.at(*t) else { continue };
        let q = nalgebra::Vector3::from(o) + r * nalgebra::Vector3::from(offset_m);
        h.push((p[0] - q.x).hypot(p[1] - q.y));
        v.push((p[2] - q.z).abs());
    }
    let rms = |x: &[f64]| {
        if x.is_empty() {
            f64::NAN
        } else {
            (x.iter().map(|a| a * a).sum::<f64>() / x.len() as f64).sqrt()
        }
    };
    let max = |x: &[f64]| x.iter().copied().fold(f64::NAN, f64::max);
    let mut sorted = h.clone();
    sorted.sort_by(f64::total_cmp);
    let p95 = if sorted.is_empty() {
        f64::NAN
    } else {
        sorted[((sorted.len() - 1) as f64 * 0.95).round() as usize]
    };
    TrajectoryScore {
        samples: h.len() as u64,
        horizontal_rmse_m: rms(&h),
        horizontal_p95_m: p95,
        horizontal_max_m: max(&h),
        vertical_rmse_m: rms(&v),
        vertical_max_m: max(&v),
    }
}
