//! Voxel downsampling: keeps the first point that falls in each cube of a grid, so the cloud
//! holds at most one point per cube. Streaming, unlike a centroid filter: a kept point is
//! final the moment it arrives, and is a real measured point (with its time and intensity),
//! not an average of several.

use serde::{Deserialize, Serialize};

use super::{invalid, Chunk, Stage, StageFrame, StageOptions, Anchor};
use crate::voxel::VoxelMap;

/// The grid.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct VoxelOptions {
    /// Cube edge, metres (default 0.05).
    pub size_m: f64,
    /// Cubes farther than this from the sensor are forgotten, metres (default 150: the
    /// VLP-16's 100 m range and a margin); a place revisited after that is filled again.
    pub forget_beyond_m: f64,
}

impl Default for VoxelOptions {
    fn default() -> Self {
        VoxelOptions {
            size_m: 0.05,
            forget_beyond_m: 150.0,
        }
    }
}

/// The voxel downsampling stage.
#[derive(Clone, Debug)]
pub struct Voxel {
    occupied: VoxelMap<()>,
}

impl Voxel {
    /// A grid anchored at `origin_m` (the LAS offset, CRS metres).
    ///
    /// ```
    /// use lidarfuse_fusion::stages::voxel::{Voxel, VoxelOptions};
    /// assert!(Voxel::new(&VoxelOptions { size_m: 0.0, ..Default::default() }, [0.0; 3]).is_err());
    /// ```
    pub fn new(o: &VoxelOptions, origin_m: [f64; 3]) -> crate::Result<Voxel> {
        if !(o.size_m >= 1e-3 && o.forget_beyond_m > 0.0) {
            return Err(invalid(
                "voxel",
                "size_m must be at least 0.001 and forget_beyond_m positive",
            ));
        }
        Ok(Voxel {
            occupied: VoxelMap::new(o.size_m, origin_m, o.forget_beyond_m),
        })
    }
}

impl Stage for Voxel {
    fn name(&self) -> &'static str {
        "voxel"
    }
    fn frame(&self) -> StageFrame {
        StageFrame::Cloud
    }
    fn process(&mut self, chunk: &mut Chunk) {
        for f in &mut chunk.placed {
            if let Some(o) = f.origin_m {
                self.occupied.forget_far(o);
            }
            let map = &mut self.occupied;
            f.points.retain(|p| map.insert(map.key(p.xyz_m)));
        }
    }
}

impl StageOptions for VoxelOptions {
    const EXAMPLE: &'static str = r#"# Keep the first point in each cube of size_m metres.
[[stage]]
kind = "voxel"
size_m = 0.05
forget_beyond_m = 150.0
"#;
    fn build(&self, at: &Anchor) -> crate::Result<Box<dyn Stage>> {
        Ok(Box::new(Voxel::new(self, at.origin_m)?))
    }
}
