//! The stages of the pipeline, one file each: what runs on the points between decoding and
//! writing, in the order the config gives.
//!
//! A stage works on a [`Chunk`], a run of consecutive sweeps. Sensor-frame stages (crop, range,
//! intensity, time window, sweep selection) filter the sweeps' sensor points before they are
//! placed; cloud stages (voxel, density, outliers) filter the placed points, in capture order,
//! keeping what they need between chunks (voxel maps), so accepted points are written as they
//! come. All sensor-frame stages run before the cloud stages.

use std::sync::Arc;

use serde::{Deserialize, Serialize};
use vlp16::Sweep;

use crate::place::Placed;

/// A run of consecutive sweeps going through the pipeline.
#[derive(Debug, Default)]
pub struct Chunk {
    /// The sweeps with their sensor-frame points, in capture order.
    pub sweeps: Vec<Sweep>,
    /// The placed sweeps, one per sweep once placed, in the same order.
    pub placed: Vec<Placed>,
}

impl Chunk {
    /// Sensor-frame points held.
    pub fn sensor_points(&self) -> u64 {
        self.sweeps.iter().map(|f| f.points.len() as u64).sum()
    }

    /// Placed points held.
    pub fn placed_points(&self) -> u64 {
        self.placed.iter().map(|p| p.points.len() as u64).sum()
    }
}

/// Which points a stage sees.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum StageFrame {
    /// The sweeps' points in the sensor frame, before placing.
    Sensor,
    /// The placed points in the output CRS.
    Cloud,
}

/// One step of the pipeline.
pub trait Stage: Send {
    /// Its name in reports.
    fn name(&self) -> &'static str;
    /// Which points it filters.
    fn frame(&self) -> StageFrame;
    /// Filters one chunk in place, keeping the order of what stays. A stage that needs a
    /// window of sweeps may hold some back and hand them out with a later chunk.
    fn process(&mut self, chunk: &mut Chunk);
    /// At the end of the input: hands out what the stage still holds (appended to `chunk`).
    fn finish(&mut self, _chunk: &mut Chunk) {}
    /// Points it marked (given a class) instead of removing, so far.
    fn marked(&self) -> u64 {
        0
    }
    /// For a sensor-frame stage that keeps or drops each point on its own, without state:
    /// its test. The pipeline runs such stages that open the list inside the decoder, on each
    /// point before it is stored (`crate::source::SweepSource`), instead of one pass over
    /// the chunk per stage.
    fn point_test(&self) -> Option<PointTest> {
        None
    }
}

/// A sensor-frame stage that keeps or drops each point on its own, with no state between
/// points (PDAL's `processOne`). [`PerPoint`] makes it a [`Stage`], run inside the decoder
/// when it opens the list. A new one is one file, `stages/laser.rs` here (the filter, its
/// options and their [`StageOptions`]), plus its line in the `stages!` list of
/// `stages/mod.rs`: `laser::LaserOptions as Laser,`.
///
/// ```
/// use lidarfuse_fusion::stages::{Anchor, Chunk, PerPoint, PointFilter, Stage, StageOptions};
/// use serde::{Deserialize, Serialize};
///
/// /// Keeps the points of one laser.
/// #[derive(Clone, Copy, Debug)]
/// struct Laser(u8);
///
/// impl PointFilter for Laser {
///     const NAME: &'static str = "laser";
///     fn keeps(&self, p: &vlp16::Point) -> bool {
///         p.laser_id == self.0
///     }
/// }
///
/// /// `[[stage]] kind = "laser"`: the laser id kept.
/// #[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
/// struct LaserOptions {
///     laser: u8,
/// }
///
/// impl StageOptions for LaserOptions {
///     const EXAMPLE: &'static str = "# Keep one laser's points.\n[[stage]]\nkind = \"laser\"\nlaser = 0\n";
///     fn build(&self, _at: &Anchor) -> lidarfuse_fusion::Result<Box<dyn Stage>> {
///         Ok(Box::new(PerPoint(Laser(self.laser))))
///     }
/// }
///
/// let point = |laser_id| vlp16::Point { laser_id, ..Default::default() };
/// let mut chunk = Chunk::default();
/// chunk.sweeps.push(vlp16::Sweep {
///     points: vec![point(3), point(5), point(3)],
///     ..Default::default()
/// });
/// let mut stage = LaserOptions { laser: 3 }.build(&Anchor::at([0.0; 3])).unwrap();
/// stage.process(&mut chunk);
/// assert_eq!(chunk.sensor_points(), 2);
/// assert_eq!(stage.name(), "laser");
/// assert!(stage.point_test().unwrap().keeps(&point(3)));
/// assert!(!stage.point_test().unwrap().keeps(&point(5)));
/// ```
pub trait PointFilter: Copy + std::fmt::Debug + Send + Sync + 'static {
    /// Its name in reports (the config's `kind`).
    const NAME: &'static str;
    /// Whether it keeps `p`, a sensor-frame point as decoded (time on the trajectory's base).
    fn keeps(&self, p: &vlp16::Point) -> bool;
}

/// A [`PointFilter`] as a pipeline [`Stage`].
#[derive(Clone, Copy, Debug)]
pub struct PerPoint<F>(pub F);

impl<F: PointFilter> Stage for PerPoint<F> {
    fn name(&self) -> &'static str {
        F::NAME
    }
    fn frame(&self) -> StageFrame {
        StageFrame::Sensor
    }
    fn process(&mut self, chunk: &mut Chunk) {
        use rayon::prelude::*;
        let filter = self.0;
        chunk
            .sweeps
            .par_iter_mut()
            .for_each(|f| f.points.retain(|p| filter.keeps(p)));
    }
    fn point_test(&self) -> Option<PointTest> {
        let filter = self.0;
        Some(PointTest(Arc::new(move |p| filter.keeps(p))))
    }
}

/// The test of a per-point sensor-frame stage ([`Stage::point_test`]).
#[derive(Clone)]
pub struct PointTest(Arc<dyn Fn(&vlp16::Point) -> bool + Send + Sync>);

impl std::fmt::Debug for PointTest {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("PointTest")
    }
}

impl PointTest {
    /// Whether the stage keeps `p`.
    #[inline]
    pub fn keeps(&self, p: &vlp16::Point) -> bool {
        (self.0)(p)
    }

    /// The index of the first of `tests` that drops `p`, `None` if all keep it.
    #[inline]
    pub fn first_failed(tests: &[PointTest], p: &vlp16::Point) -> Option<usize> {
        tests.iter().position(|t| !t.keeps(p))
    }
}

/// The settings of one kind of stage, as a `[[stage]]` table of the config file holds them.
pub trait StageOptions {
    /// Its entry in the file `lidarfuse config init` writes: comment lines (`# `) saying what
    /// it does, then its `[[stage]]` table with every key at its default.
    const EXAMPLE: &'static str;
    /// The stage, its settings checked, for a run anchored `at` (the LAS offset, the mount).
    fn build(&self, at: &Anchor) -> crate::Result<Box<dyn Stage>>;
}

/// What a run gives every stage it builds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Anchor {
    /// Where voxel grids are anchored: the LAS offset, CRS metres.
    pub origin_m: [f64; 3],
    /// Sensor axes into vehicle axes (the boresight; x right, y forward, z up), rows.
    pub sensor_to_vehicle: [[f64; 3]; 3],
}

impl Anchor {
    /// Anchored at `origin_m`, the sensor mounted level and facing forward.
    ///
    /// ```
    /// let a = lidarfuse_fusion::stages::Anchor::at([1.0, 2.0, 3.0]);
    /// assert_eq!(a.sensor_to_vehicle[1], [0.0, 1.0, 0.0]);
    /// ```
    pub fn at(origin_m: [f64; 3]) -> Anchor {
        Anchor {
            origin_m,
            sensor_to_vehicle: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        }
    }
}

/// Declares the stages a config file can name, one line each: the stage's file (a public
/// module), the [`StageOptions`] it defines, and its variant of [`StageConfig`] (the config's
/// `kind` is the variant's name in kebab case).
macro_rules! stages {
    ($($module:ident::$options:ident as $variant:ident,)*) => {
        $(pub mod $module;)*

        /// A stage as written in the config file (`[[stage]]` tables with a `kind`).
        #[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
        #[serde(tag = "kind", rename_all = "kebab-case")]
        pub enum StageConfig {
            $(
                #[doc = concat!("[`", stringify!($module), "::", stringify!($options), "`].")]
                $variant($module::$options),
            )*
        }

        impl StageConfig {
            /// The stage. `origin_m` anchors voxel grids (the LAS offset, CRS metres).
            pub fn build(&self, at: &Anchor) -> crate::Result<Box<dyn Stage>> {
                match self {
                    $(StageConfig::$variant(o) => o.build(at),)*
                }
            }

            /// Every kind's [`StageOptions::EXAMPLE`], in the order declared.
            pub(crate) const EXAMPLES: &[&str] = &[$(<$module::$options as StageOptions>::EXAMPLE),*];
        }
    };
}

stages! {
    crop::CropOptions as Crop,
    range::RangeOptions as Range,
    intensity::IntensityOptions as Intensity,
    time_window::TimeWindowOptions as TimeWindow,
    sweeps::SweepOptions as Sweeps,
    voxel::VoxelOptions as Voxel,
    density::DensityOptions as Density,
    outliers::OutlierOptions as Outliers,
}

/// A configuration error of a stage.
pub(crate) fn invalid(stage: &str, message: impl Into<String>) -> crate::Error {
    crate::Error::Config {
        message: format!("stage {stage}: {}", message.into()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::writer::OutPoint;
    use timebase::GpsTime;

    /// One placed sweep per list of points, sensor at the origin.
    fn chunk(sweeps: Vec<Vec<[f64; 3]>>, t0_s: f64) -> Chunk {
        let placed = sweeps
            .into_iter()
            .enumerate()
            .map(|(k, pts)| Placed {
                points: pts
                    .into_iter()
                    .map(|p| OutPoint {
                        xyz_m: p,
                        time: GpsTime::from_nanos(((t0_s + 0.1 * k as f64) * 1e9) as i64),
                        ..Default::default()
                    })
                    .collect(),
                origin_m: Some([0.0; 3]),
                ..Default::default()
            })
            .collect();
        Chunk {
            sweeps: Vec::new(),
            placed,
        }
    }

    /// olp's rule: in one neighbourhood-sized cube no more than `max_points` are kept, whatever
    /// how many arrive; with a minimum spacing, no two kept points share a spacing cell.
    #[test]
    fn density_caps_each_neighbourhood() {
        let mut rng = 12345u64;
        let mut next = || {
            rng ^= rng << 13;
            rng ^= rng >> 7;
            rng ^= rng << 17;
            (rng >> 11) as f64 / (1u64 << 53) as f64
        };
        // 10 000 points inside one 4.84 m cube (radius 3 m), in 10 sweeps.
        let sweeps: Vec<Vec<[f64; 3]>> = (0..10)
            .map(|_| {
                (0..1000)
                    .map(|_| [4.0 * next(), 4.0 * next(), 4.0 * next()])
                    .collect()
            })
            .collect();
        let mut d = density::Density::new(&density::DensityOptions::default(), [0.0; 3]).unwrap();
        let mut c = chunk(sweeps.clone(), 0.0);
        d.process(&mut c);
        assert_eq!(c.placed_points(), 500);
        let o = density::DensityOptions {
            min_spacing_m: 1.0,
            max_points: 10_000,
            ..Default::default()
        };
        let mut d = density::Density::new(&o, [0.0; 3]).unwrap();
        let mut c = chunk(sweeps, 0.0);
        d.process(&mut c);
        // 4 x 4 x 4 cells of 1 m: at most one kept point each.
        let mut cells = std::collections::HashSet::new();
        for p in c.placed.iter().flat_map(|s| &s.points) {
            assert!(cells.insert(crate::voxel::VoxelKey::of(p.xyz_m, 1.0)));
        }
        assert_eq!(c.placed_points(), 64);
    }

    /// Voxel downsampling keeps the first point of each cube, in order.
    #[test]
    fn voxel_keeps_first_per_cube() {
        let line: Vec<[f64; 3]> = (0..1000).map(|i| [i as f64 * 0.001, 0.01, 0.01]).collect();
        let mut v = voxel::Voxel::new(&voxel::VoxelOptions::default(), [0.0; 3]).unwrap();
        let mut c = chunk(vec![line.clone(), line], 0.0);
        v.process(&mut c);
        let kept: Vec<f64> = c
            .placed
            .iter()
            .flat_map(|s| &s.points)
            .map(|p| p.xyz_m[0])
            .collect();
        assert_eq!(kept.len(), 20);
        assert!((kept[1] - 0.05).abs() < 1e-9 && c.placed[1].points.is_empty());
    }

    /// A point far from a dense plane is an outlier; the plane stays. Sweeps held back for a
    /// window come out at `finish`.
    #[test]
    fn outliers_leave_the_plane() {
        let mut plane: Vec<[f64; 3]> = (0..2500)
            .map(|i| [(i % 50) as f64 * 0.05, (i / 50) as f64 * 0.05, 0.0])
            .collect();
        plane.push([1.0, 1.0, 3.0]);
        plane.push([-2.0, 0.5, 1.0]);
        let drop = outliers::OutlierOptions {
            drop: true,
            ..Default::default()
        };
        let mut o = outliers::Outliers::new(&drop).unwrap();
        let mut c = chunk(vec![plane.clone()], 0.0);
        o.process(&mut c);
        assert!(c.placed.is_empty(), "held until its window ends");
        o.finish(&mut c);
        let kept = &c.placed[0].points;
        assert!(kept.iter().all(|p| p.xyz_m[2] == 0.0));
        assert!(kept.len() >= 2400, "{}", kept.len());
        // By default the same points are marked noise (class 7) and all stay, in order.
        let mut o = outliers::Outliers::new(&outliers::OutlierOptions::default()).unwrap();
        let mut c = chunk(vec![plane], 0.0);
        o.process(&mut c);
        o.finish(&mut c);
        let all = &c.placed[0].points;
        assert_eq!(all.len(), 2502);
        let clean: Vec<_> = all.iter().filter(|p| p.classification == 0).collect();
        assert_eq!(clean.len(), kept.len());
        assert!(clean.iter().zip(kept).all(|(a, b)| a.xyz_m == b.xyz_m));
        assert!(all[2500..]
            .iter()
            .all(|p| p.classification == crate::record::class::NOISE));
        assert_eq!(o.marked(), 2502 - kept.len() as u64);
    }

    /// The first sweep starting in each second is kept.
    #[test]
    fn sweeps_first_of_each_second() {
        let mut s = sweeps::Sweeps::new(&sweeps::SweepOptions::default()).unwrap();
        let sweeps = (0..25)
            .map(|k| Sweep {
                index: k,
                first_time: Some(GpsTime::from_nanos(
                    1_000_000_000_000 + k as i64 * 100_000_000,
                )),
                ..Default::default()
            })
            .collect();
        let mut c = Chunk {
            sweeps,
            placed: Vec::new(),
        };
        s.process(&mut c);
        let kept: Vec<u64> = c.sweeps.iter().map(|f| f.index).collect();
        assert_eq!(kept, vec![0, 10, 20]);
    }
}
