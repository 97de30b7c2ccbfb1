//! Voxel hashing shared by the downsampling and density-merge stages: a [`VoxelKey`] per cube of
//! space, and a [`VoxelMap`] holding a value per occupied cube that forgets cubes far behind
//! the vehicle, so memory follows the area around the sensor, not the length of the drive.

use rustc_hash::FxHashMap;

/// A cube of space: its integer coordinates on a grid of `size_m` cubes anchored at a fixed
/// origin (the LAS offset, never the first point).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct VoxelKey {
    /// Cube index along x.
    pub x: i32,
    /// Cube index along y.
    pub y: i32,
    /// Cube index along z.
    pub z: i32,
}

impl VoxelKey {
    /// The cube holding `p_m` (metres, relative to the grid origin). `floor`, not a cast: a cast
    /// truncates toward zero and would make the cube at 0 twice as large.
    #[inline]
    pub fn of(p_m: [f64; 3], size_m: f64) -> VoxelKey {
        let k = |v: f64| {
            // floor without the library call (no SSE4.1 in the baseline target): truncate,
            // then one down where that went up (the negative side).
            let q = (v / size_m).clamp(i32::MIN as f64, i32::MAX as f64);
            let t = q as i32;
            t - i32::from(f64::from(t) > q)
        };
        VoxelKey {
            x: k(p_m[0]),
            y: k(p_m[1]),
            z: k(p_m[2]),
        }
    }
}

/// Occupied cubes with a value each, forgetting cubes farther than a radius from the sensor.
#[derive(Clone, Debug)]
pub struct VoxelMap<V> {
    size_m: f64,
    origin_m: [f64; 3],
    forget_beyond_m: f64,
    /// Where the sensor was at the last sweep of far cubes.
    last_forget_m: Option<[f64; 2]>,
    cells: FxHashMap<VoxelKey, V>,
}

impl<V: Default> VoxelMap<V> {
    /// Cubes of `size_m` on a grid anchored at `origin_m` (CRS metres). Cubes farther than
    /// `forget_beyond_m` horizontally from the sensor are dropped by [`VoxelMap::forget_far`].
    pub fn new(size_m: f64, origin_m: [f64; 3], forget_beyond_m: f64) -> VoxelMap<V> {
        VoxelMap {
            size_m,
            origin_m,
            forget_beyond_m,
            last_forget_m: None,
            cells: FxHashMap::default(),
        }
    }

    /// The key of a CRS point.
    #[inline]
    pub fn key(&self, p_m: [f64; 3]) -> VoxelKey {
        VoxelKey::of(
            [
                p_m[0] - self.origin_m[0],
                p_m[1] - self.origin_m[1],
                p_m[2] - self.origin_m[2],
            ],
            self.size_m,
        )
    }

    /// The CRS position of a cube's lowest corner, metres.
    #[inline]
    pub fn corner_m(&self, key: VoxelKey) -> [f64; 3] {
        [
            self.origin_m[0] + f64::from(key.x) * self.size_m,
            self.origin_m[1] + f64::from(key.y) * self.size_m,
            self.origin_m[2] + f64::from(key.z) * self.size_m,
        ]
    }

    /// The value of a cube, created empty on first use.
    #[inline]
    pub fn entry(&mut self, key: VoxelKey) -> &mut V {
        self.cells.entry(key).or_default()
    }

    /// The value of a cube, if it is held.
    #[inline]
    pub fn get(&self, key: VoxelKey) -> Option<&V> {
        self.cells.get(&key)
    }

    /// Marks a cube occupied; `true` if it was not.
    #[inline]
    pub fn insert(&mut self, key: VoxelKey) -> bool {
        match self.cells.entry(key) {
            std::collections::hash_map::Entry::Occupied(_) => false,
            std::collections::hash_map::Entry::Vacant(v) => {
                v.insert(V::default());
                true
            }
        }
    }

    /// Cubes held.
    #[cfg(test)]
    pub fn len(&self) -> usize {
        self.cells.len()
    }

    /// Whether no cube is held.
    pub fn is_empty(&self) -> bool {
        self.cells.is_empty()
    }

    /// Drops the cubes whose centre is farther than the radius from `sensor_m` (CRS metres,
    /// horizontally). The sensor cannot see them any more; if it comes back, they start anew.
    /// The map is swept only when the sensor has moved a tenth of the radius since the last
    /// sweep, so calling this per sweep costs nothing most of the time.
    pub fn forget_far(&mut self, sensor_m: [f64; 3]) {
        let here = [sensor_m[0], sensor_m[1]];
        let step = 0.1 * self.forget_beyond_m;
        match self.last_forget_m {
            Some(l) if (l[0] - here[0]).hypot(l[1] - here[1]) < step => return,
            None => {
                self.last_forget_m = Some(here);
                return;
            }
            _ => self.last_forget_m = Some(here),
        }
        let (s, r2) = (self.size_m, self.forget_beyond_m.powi(2));
        let (cx, cy) = (
            sensor_m[0] - self.origin_m[0],
            sensor_m[1] - self.origin_m[1],
        );
        self.cells.retain(|k, _| {
            let dx = (f64::from(k.x) + 0.5) * s - cx;
            let dy = (f64::from(k.y) + 0.5) * s - cy;
            dx * dx + dy * dy <= r2
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Keys are floors: negative coordinates go to the cube below, and every point of a cube
    /// shares its key.
    #[test]
    fn keys_floor() {
        assert_eq!(
            VoxelKey::of([-0.001, 0.0, 0.999], 1.0),
            VoxelKey { x: -1, y: 0, z: 0 }
        );
        assert_eq!(
            VoxelKey::of([2.5, -2.5, 0.0], 0.5),
            VoxelKey { x: 5, y: -5, z: 0 }
        );
        let mut m: VoxelMap<u32> = VoxelMap::new(1.0, [100.0, 200.0, 0.0], 10.0);
        *m.entry(m.key([100.2, 200.7, 0.1])) += 1;
        *m.entry(m.key([100.9, 200.1, 0.9])) += 1;
        *m.entry(m.key([150.0, 200.0, 0.0])) += 1;
        assert_eq!(m.len(), 2);
        m.forget_far([100.0, 200.0, 0.0]);
        assert_eq!(m.len(), 2, "the first call only notes where the sensor is");
        m.forget_far([100.5, 200.0, 0.0]);
        assert_eq!(m.len(), 2, "moved less than a tenth of the radius");
        m.forget_far([101.5, 200.0, 0.0]);
        assert_eq!(m.len(), 1);
        assert_eq!(*m.entry(m.key([100.5, 200.5, 0.5])), 2);
    }

    /// The key is `floor` on whole cubes, exact multiples, both signs and the clamped ends
    /// (a seeded spread of 1e5 values).
    #[test]
    fn keys_match_floor() {
        let mut v = vec![0.0, -0.0, 1.0, -1.0, -0.2, 0.2, 4e9, -4e9, f64::NAN];
        v.extend(crate::test_util::spread(0x2545_F491_4F6C_DD1D, 100_000, 8));
        for &a in &v {
            let want = (a / 0.2).floor().clamp(i32::MIN as f64, i32::MAX as f64) as i32;
            assert_eq!(VoxelKey::of([a, 0.0, 0.0], 0.2).x, want, "{a}");
        }
    }
}

/// The examples of the items above, run as tests (their module is private, so rustdoc cannot run them).
#[cfg(test)]
mod examples {
    /// `VoxelKey::of`.
    #[test]
    fn voxelkey_of() {
        use crate::voxel::VoxelKey;
        assert_eq!(
            VoxelKey::of([0.5, -0.5, 1.0], 1.0),
            VoxelKey { x: 0, y: -1, z: 1 }
        );
    }
}
