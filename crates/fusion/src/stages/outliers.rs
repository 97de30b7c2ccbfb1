//! Statistical outliers (PCL's test): a point whose mean distance to its nearest neighbours is
//! more than a number of standard deviations above the mean of that figure is marked noise
//! (ASPRS class 7), or removed with `drop = true`: lone returns of dust, rain, glass and mixed
//! pixels at edges. Marked, they stay in the cloud for a user to see or filter (PDAL's
//! `filters.outlier` marks the same way).
//!
//! Neighbours are searched with kiddo's k-d tree inside windows of whole seconds of GPS time
//! (every point of a window against every other), so memory is bounded by one window and the
//! result does not depend on how the pipeline cuts its chunks.

use std::num::NonZero;

use kiddo::{ImmutableKdTree, SquaredEuclidean};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use super::{invalid, Chunk, Stage, StageFrame, StageOptions, Anchor};
use crate::place::Placed;
use crate::record::class;

/// The test.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct OutlierOptions {
    /// Neighbours per point (default 8).
    pub neighbours: usize,
    /// Standard deviations above the mean that make an outlier (default 3).
    pub std_ratio: f64,
    /// Window, whole seconds of GPS time (default 2).
    pub window_s: u32,
    /// Remove outliers instead of marking them class 7 (default false).
    pub drop: bool,
}

impl Default for OutlierOptions {
    fn default() -> Self {
        OutlierOptions {
            neighbours: 8,
            std_ratio: 3.0,
            window_s: 2,
            drop: false,
        }
    }
}

/// The outlier stage.
#[derive(Debug)]
pub struct Outliers {
    opts: OutlierOptions,
    /// Sweeps of the window being filled, and its index.
    held: Vec<Placed>,
    window: Option<i64>,
    /// Points marked noise so far.
    marked: u64,
}

impl Outliers {
    /// Checks the settings.
    ///
    /// ```
    /// use lidarfuse_fusion::stages::outliers::{Outliers, OutlierOptions};
    /// assert!(Outliers::new(&OutlierOptions { neighbours: 0, ..Default::default() }).is_err());
    /// ```
    pub fn new(o: &OutlierOptions) -> crate::Result<Outliers> {
        if o.neighbours == 0 || o.window_s == 0 || o.std_ratio.is_nan() || o.std_ratio <= 0.0 {
            return Err(invalid(
                "outliers",
                "neighbours, std_ratio and window_s must be positive",
            ));
        }
        Ok(Outliers {
            opts: *o,
            held: Vec::new(),
            window: None,
            marked: 0,
        })
    }

    fn window_of(&self, p: &Placed) -> Option<i64> {
        let t = p.points.first()?.time.as_nanos();
        Some(t.div_euclid(i64::from(self.opts.window_s) * 1_000_000_000))
    }

    /// Filters the held window and hands it out.
    fn flush(&mut self) -> Vec<Placed> {
        let mut sweeps = std::mem::take(&mut self.held);
        let Some(origin) = sweeps
            .iter()
            .find_map(|s| s.points.first())
            .map(|p| p.xyz_m)
        else {
            return sweeps;
        };
        let xyz: Vec<[f64; 3]> = sweeps
            .iter()
            .flat_map(|s| s.points.iter())
            .map(|p| std::array::from_fn(|i| p.xyz_m[i] - origin[i]))
            .collect();
        let k = self.opts.neighbours;
        if xyz.len() <= k {
            return sweeps;
        }
        // Fails only past u32::MAX points in one window, which the window's own memory (about
        // 150 GB held) rules out first; such a window is left unmarked.
        let Ok(tree) = ImmutableKdTree::<f64, 3>::new_from_slice(&xyz) else {
            return sweeps;
        };
        let qty = NonZero::new(k + 1).unwrap_or(NonZero::<usize>::MIN);
        let mean_d: Vec<f64> = xyz
            .par_iter()
            .map(|q| {
                let nn = tree
                    .query(q)
                    .nearest_n::<SquaredEuclidean<f64>>(qty)
                    .execute();
                // The nearest is the point itself.
                nn.iter().skip(1).map(|n| n.distance.sqrt()).sum::<f64>() / k as f64
            })
            .collect();
        let n = mean_d.len() as f64;
        let mean = mean_d.iter().sum::<f64>() / n;
        let var = mean_d.iter().map(|d| (d - mean).powi(2)).sum::<f64>() / n;
        let limit = mean + self.opts.std_ratio * var.sqrt();
        let mut outlying = mean_d.iter().map(|&d| d > limit);
        for s in &mut sweeps {
            if self.opts.drop {
                s.points.retain(|_| !outlying.next().unwrap_or(false));
                continue;
            }
            for p in &mut s.points {
                if outlying.next().unwrap_or(false) {
                    p.classification = class::NOISE;
                    self.marked += 1;
                }
            }
        }
        sweeps
    }
}

impl Stage for Outliers {
    fn name(&self) -> &'static str {
        "outliers"
    }
    fn frame(&self) -> StageFrame {
        StageFrame::Cloud
    }
    fn process(&mut self, chunk: &mut Chunk) {
        let mut out = Vec::new();
        for sweep in chunk.placed.drain(..) {
            let w = self.window_of(&sweep);
            if w.is_some() && w != self.window && self.window.is_some() {
                out.extend(self.flush());
            }
            if w.is_some() {
                self.window = w;
            }
            self.held.push(sweep);
        }
        chunk.placed = out;
    }

    fn finish(&mut self, chunk: &mut Chunk) {
        chunk.placed.extend(self.flush());
    }

    fn marked(&self) -> u64 {
        self.marked
    }
}

impl StageOptions for OutlierOptions {
    const EXAMPLE: &'static str = r#"# Statistical outliers: mark as noise (class 7) the points whose mean distance to their
# neighbours is std_ratio standard deviations above the mean, in windows of window_s seconds;
# drop = true removes them instead.
[[stage]]
kind = "outliers"
neighbours = 8
std_ratio = 3.0
window_s = 2
drop = false
"#;
    fn build(&self, _at: &Anchor) -> crate::Result<Box<dyn Stage>> {
        Ok(Box::new(Outliers::new(self)?))
    }
}
