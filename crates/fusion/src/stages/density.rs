//! Density-limited merge: olp's rule, keep a point while its neighbourhood holds fewer than a
//! set number of kept points, with voxel hashing instead of olp's per-point radius search.
//!
//! The neighbourhood is the point's cube on a grid whose cubes have the volume of olp's sphere
//! (edge `radius * (4 pi / 3)^(1/3)`, 4.84 m for 3 m), so the cap means the same density: O(1)
//! per point. An optional minimum spacing also refuses a point whose small cell (of that edge)
//! already holds a kept point, spreading the kept points instead of keeping the first ones
//! to arrive. Accepted points are final at once and written as they come.

use serde::{Deserialize, Serialize};

use super::{invalid, Chunk, Stage, StageFrame, StageOptions, Anchor};
use crate::voxel::VoxelMap;

/// The limit.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DensityOptions {
    /// Radius of olp's neighbourhood, metres (default 3).
    pub radius_m: f64,
    /// Kept points per neighbourhood (default 500, olp's).
    pub max_points: u32,
    /// Smallest distance between kept points, as cells of this edge, metres (default 0: off,
    /// olp's rule alone).
    pub min_spacing_m: f64,
    /// Cubes farther than this from the sensor are forgotten, metres (default 150).
    pub forget_beyond_m: f64,
}

impl Default for DensityOptions {
    fn default() -> Self {
        DensityOptions {
            radius_m: 3.0,
            max_points: 500,
            min_spacing_m: 0.0,
            forget_beyond_m: 150.0,
        }
    }
}

/// The density-limited merge stage.
#[derive(Clone, Debug)]
pub struct Density {
    max_points: u32,
    counts: VoxelMap<u32>,
    spacing: Option<VoxelMap<()>>,
}

impl Density {
    /// Grids anchored at `origin_m` (the LAS offset, CRS metres).
    ///
    /// ```
    /// use lidarfuse_fusion::stages::density::{Density, DensityOptions};
    /// assert!(Density::new(&DensityOptions::default(), [0.0; 3]).is_ok());
    /// assert!(Density::new(&DensityOptions { radius_m: -1.0, ..Default::default() }, [0.0; 3]).is_err());
    /// ```
    pub fn new(o: &DensityOptions, origin_m: [f64; 3]) -> crate::Result<Density> {
        if !(o.radius_m > 0.0
            && o.max_points > 0
            && o.min_spacing_m >= 0.0
            && o.forget_beyond_m > 0.0)
        {
            return Err(invalid(
                "density",
                "radius_m, max_points and forget_beyond_m must be positive, min_spacing_m at least 0",
            ));
        }
        let edge = o.radius_m * (4.0 * std::f64::consts::PI / 3.0).cbrt();
        Ok(Density {
            max_points: o.max_points,
            counts: VoxelMap::new(edge, origin_m, o.forget_beyond_m),
            spacing: (o.min_spacing_m > 0.0)
                .then(|| VoxelMap::new(o.min_spacing_m, origin_m, o.forget_beyond_m)),
        })
    }
}

impl Stage for Density {
    fn name(&self) -> &'static str {
        "density"
    }
    fn frame(&self) -> StageFrame {
        StageFrame::Cloud
    }
    fn process(&mut self, chunk: &mut Chunk) {
        for f in &mut chunk.placed {
            if let Some(o) = f.origin_m {
                self.counts.forget_far(o);
                if let Some(s) = &mut self.spacing {
                    s.forget_far(o);
                }
            }
            let (counts, spacing, cap) = (&mut self.counts, &mut self.spacing, self.max_points);
            f.points.retain(|p| {
                let key = counts.key(p.xyz_m);
                let n = counts.entry(key);
                if *n >= cap {
                    return false;
                }
                if let Some(s) = spacing.as_mut() {
                    if !s.insert(s.key(p.xyz_m)) {
                        return false;
                    }
                }
                *n += 1;
                true
            });
        }
    }
}

impl StageOptions for DensityOptions {
    const EXAMPLE: &'static str = r#"# olp's density-limited merge: keep a point while fewer than max_points kept points lie in its
# neighbourhood of radius_m metres; min_spacing_m > 0 also keeps kept points that far apart.
[[stage]]
kind = "density"
radius_m = 3.0
max_points = 500
min_spacing_m = 0.0
forget_beyond_m = 150.0
"#;
    fn build(&self, at: &Anchor) -> crate::Result<Box<dyn Stage>> {
        Ok(Box::new(Density::new(self, at.origin_m)?))
    }
}
