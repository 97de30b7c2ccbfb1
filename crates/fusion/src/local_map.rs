//! The local map each sweep is registered against ([`crate::register`]): a voxel hash of the
//! registered points of the last tens of metres, as KISS-ICP keeps, where each cube holds the
//! mean and spread of its points and, from them, the shape of the surface it cuts: a plane
//! (a wall, the ground), a line (a pole, a trunk's edge) or a blob. A point is matched to the
//! cube it falls in, along the directions in which that cube's points are thin, so one
//! residual serves planes and poles alike.
//!
//! Coordinates are output-CRS metres (x east or easting, y north or northing, z up).

use nalgebra::{Matrix3, SymmetricEigen, Vector3};

use crate::voxel::{VoxelKey, VoxelMap};

/// Side of a cube, metres: a few rings of a VLP-16 on a wall 10 m away, and small enough that
/// the ground and a kerb, or a wall and the ground at its foot, rarely share one.
pub const VOXEL_M: f64 = 1.0;

/// Cubes farther than this from the sensor, horizontally, are forgotten, metres.
const FORGET_BEYOND_M: f64 = 60.0;

/// Share of a cube from a face within which the cube across it is tried too.
const NEAR_FACE: f64 = 0.2;

/// Fewest points for a cube to have a shape.
const MIN_POINTS: u32 = 6;

/// A cube's shape is fitted again when its points have grown by this share since the last fit.
const REFIT_GROWTH: f64 = 0.25;

/// Spread (one sigma, metres) below which a direction counts as thin: the surface's normal,
/// a pole's two across-directions. Wider directions (a plane's extent across a 0.5 m cube is
/// 0.14 m) give no constraint.
const THIN_M: f64 = 0.1;

/// Least spread a thin direction is trusted to, metres: the sensor's range noise and a
/// little of the registration's own error.
const FLOOR_M: f64 = 0.02;

/// A line (two thin directions) is a surface only when it stands within this angle of the
/// vertical (cosine): a pole, a trunk, a wall's edge. A line lying down is one laser's ring on
/// the ground or along a wall, which moves with the sensor, not with the scene.
const UPRIGHT_COS: f64 = std::f64::consts::FRAC_1_SQRT_2;

/// The spread of points with covariance `cov_m2` (m²): its three variances, smallest first,
/// and the direction of the smallest (a unit vector, the normal of a plane they lie on).
pub(crate) fn thinnest(cov_m2: Matrix3<f64>) -> ([f64; 3], Vector3<f64>) {
    let e = SymmetricEigen::new(cov_m2);
    let mut order = [0usize, 1, 2];
    order.sort_by(|&a, &b| e.eigenvalues[a].total_cmp(&e.eigenvalues[b]));
    (
        order.map(|i| e.eigenvalues[i]),
        e.eigenvectors.column(order[0]).into_owned(),
    )
}

/// The surface a cube's points lie on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Surface {
    /// Mean of the points, CRS metres.
    pub mean_m: Vector3<f64>,
    /// The thin directions (unit vectors, CRS axes), each divided by its spread (1/m): a
    /// point's offset from the mean, dotted with each, is its distance in sigmas. The second
    /// is zero for a plane.
    pub scaled_normals: [Vector3<f64>; 2],
    /// Thin directions: 1 for a plane, 2 for an upright line.
    pub thin: u8,
}

impl Surface {
    /// The surface of points with mean `mean_m` and covariance `cov_m2`: a plane (one thin
    /// direction) or an upright line (two, the third within 45 degrees of the vertical).
    /// `None` for anything else: a cube filled, not cut by a surface; a blob (too few points
    /// to tell); a line lying down.
    pub fn from_spread(mean_m: Vector3<f64>, cov_m2: Matrix3<f64>) -> Option<Surface> {
        let eig = SymmetricEigen::new(cov_m2);
        let mut scaled_normals = [Vector3::zeros(); 2];
        let mut thin = 0;
        let mut along = Vector3::zeros();
        for i in 0..3 {
            let var = eig.eigenvalues[i];
            let v = eig.eigenvectors.column(i).into_owned();
            if var < THIN_M * THIN_M {
                if thin < 2 {
                    scaled_normals[thin] = v / var.max(FLOOR_M * FLOOR_M).sqrt();
                }
                thin += 1;
            } else {
                along = v;
            }
        }
        let upright = along.z.abs() >= UPRIGHT_COS;
        (thin == 1 || (thin == 2 && upright)).then_some(Surface {
            mean_m,
            scaled_normals,
            thin: thin as u8,
        })
    }

    /// Squared distance of `p_m` (CRS metres) to the surface, sigmas².
    #[inline]
    pub fn distance2(&self, p_m: &Vector3<f64>) -> f64 {
        let r = p_m - self.mean_m;
        let a = self.scaled_normals[0].dot(&r);
        let b = self.scaled_normals[1].dot(&r);
        a * a + b * b
    }

    /// Information of a point's offset from the mean, 1/m²: the inverse spread along the thin
    /// directions, zero along the others.
    #[cfg(test)]
    pub fn info(&self) -> Matrix3<f64> {
        self.scaled_normals
            .iter()
            .map(|n| n * n.transpose())
            .fold(Matrix3::zeros(), |a, b| a + b)
    }
}

/// One cube: running sums of its points (about the cube's first point, for precision; of the
/// squares only the upper triangle) and its last fitted surface.
#[derive(Clone, Debug, Default)]
struct Cell {
    count: u32,
    anchor_m: Vector3<f64>,
    sum: Vector3<f64>,
    sum_sq: Matrix3<f64>,
    fitted: u32,
    surface: Option<Surface>,
    /// Listed in [`LocalMap::touched`].
    queued: bool,
}

impl Cell {
    fn add(&mut self, p: Vector3<f64>) {
        if self.count == 0 {
            self.anchor_m = p;
        }
        let d = p - self.anchor_m;
        self.sum += d;
        // The outer product d dᵀ written out (its lower triangle is filled at the fit).
        let s = &mut self.sum_sq;
        s[(0, 0)] += d.x * d.x;
        s[(0, 1)] += d.x * d.y;
        s[(0, 2)] += d.x * d.z;
        s[(1, 1)] += d.y * d.y;
        s[(1, 2)] += d.y * d.z;
        s[(2, 2)] += d.z * d.z;
        self.count += 1;
    }

    fn refit(&mut self) {
        let n = f64::from(self.count);
        if self.count < MIN_POINTS || n < f64::from(self.fitted) * (1.0 + REFIT_GROWTH) {
            return;
        }
        let mean = self.sum / n;
        let mut sq = self.sum_sq;
        sq[(1, 0)] = sq[(0, 1)];
        sq[(2, 0)] = sq[(0, 2)];
        sq[(2, 1)] = sq[(1, 2)];
        let cov = sq / n - mean * mean.transpose();
        self.surface = Surface::from_spread(self.anchor_m + mean, cov);
        self.fitted = self.count;
    }
}

/// Registered points of the last tens of metres, as surfaces per cube.
#[derive(Clone, Debug)]
pub struct LocalMap {
    cells: VoxelMap<Cell>,
    /// Cubes that took points since their last fit.
    touched: Vec<VoxelKey>,
}

impl LocalMap {
    /// An empty map on a grid anchored at `origin_m` (CRS metres; any fixed point near the
    /// drive).
    pub fn new(origin_m: [f64; 3]) -> LocalMap {
        LocalMap {
            cells: VoxelMap::new(VOXEL_M, origin_m, FORGET_BEYOND_M),
            touched: Vec::new(),
        }
    }

    /// Adds a registered sweep's points (CRS metres) seen from `sensor_m`, fits the cubes
    /// they grew, and forgets cubes far from the sensor.
    pub fn insert(&mut self, points_m: &[Vector3<f64>], sensor_m: [f64; 3]) {
        for &p in points_m {
            let key = self.cells.key(p.into());
            let cell = self.cells.entry(key);
            cell.add(p);
            if !cell.queued {
                cell.queued = true;
                self.touched.push(key);
            }
        }
        for key in std::mem::take(&mut self.touched) {
            let cell = self.cells.entry(key);
            cell.queued = false;
            cell.refit();
        }
        self.cells.forget_far(sensor_m);
    }

    /// The surface of the cube holding `p_m` (CRS metres), if it has one.
    #[cfg(test)]
    pub fn surface(&self, p_m: Vector3<f64>) -> Option<&Surface> {
        self.cells.get(self.cells.key(p_m.into()))?.surface.as_ref()
    }

    /// The surface nearest `p_m` (CRS metres), in sigmas, among its cube's and those of the
    /// cubes across the faces it is near (within a fifth of a cube; not looked at when the
    /// point is within a sigma of its own cube's surface): a point just across a cube's face
    /// from the wall it belongs to still finds the wall. With the squared distance in sigmas.
    pub fn nearest_surface(&self, p_m: Vector3<f64>) -> Option<(&Surface, f64)> {
        let key = self.cells.key(p_m.into());
        let at = |k: VoxelKey| {
            let s = self.cells.get(k)?.surface.as_ref()?;
            Some((s, s.distance2(&p_m)))
        };
        let mut best = at(key);
        // A point within a sigma of its own cube's surface is matched there.
        if best.is_some_and(|(_, e)| e < 1.0) {
            return best;
        }
        let corner = self.cells.corner_m(key);
        for axis in 0..3 {
            let frac = (p_m[axis] - corner[axis]) / VOXEL_M;
            let step = if frac < NEAR_FACE {
                -1
            } else if frac > 1.0 - NEAR_FACE {
                1
            } else {
                continue;
            };
            let mut k = key;
            match axis {
                0 => k.x += step,
                1 => k.y += step,
                _ => k.z += step,
            }
            if let Some((s, e)) = at(k) {
                if best.is_none_or(|(_, b)| e < b) {
                    best = Some((s, e));
                }
            }
        }
        best
    }

    /// Whether the map holds no cube.
    pub fn is_empty(&self) -> bool {
        self.cells.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A pole (points on a 10 cm circle, 0.4 m of it) is a line: thin across, free along; the
    /// same line lying down, and a cube filled evenly, have no surface.
    #[test]
    fn shapes() {
        let mut map = LocalMap::new([0.0; 3]);
        let pole: Vec<_> = (0..40)
            .map(|i| {
                let a = f64::from(i % 8) * std::f64::consts::TAU / 8.0;
                Vector3::new(
                    3.25 + 0.05 * a.cos(),
                    3.25 + 0.05 * a.sin(),
                    f64::from(i / 8) * 0.1,
                )
            })
            .collect();
        map.insert(&pole, [0.0; 3]);
        let s = map.surface(Vector3::new(3.25, 3.25, 0.2)).unwrap();
        assert!((s.mean_m - Vector3::new(3.25, 3.25, 0.2)).norm() < 1e-9);
        assert_eq!(s.thin, 2);
        let along = Vector3::z();
        assert!((s.info() * along).norm() < 1e-9 * s.info().norm());
        let lying: Vec<_> = pole
            .iter()
            .map(|p| Vector3::new(p.z + 20.0, p.y, p.x - 3.0))
            .collect();
        map.insert(&lying, [0.0; 3]);
        assert!(map.surface(Vector3::new(20.2, 3.25, 0.25)).is_none());
        let blob: Vec<_> = (0..64)
            .map(|i| {
                let u = |k: u32| f64::from((i >> (2 * k)) & 3) * 0.15;
                Vector3::new(10.0 + u(0), 10.0 + u(1), u(2))
            })
            .collect();
        map.insert(&blob, [0.0; 3]);
        assert!(map.surface(Vector3::new(10.2, 10.2, 0.2)).is_none());
    }
}

/// The examples of the items above, run as tests (their module is private, so rustdoc cannot run them).
#[cfg(test)]
mod examples {
    /// `Surface::from_spread`.
    #[test]
    fn surface_from_spread() {
        use crate::local_map::Surface;
        use nalgebra::{Matrix3, Vector3};
        // Points spread over a wall (x and z), 1 cm thick (y): a plane whose normal is y.
        let cov = Matrix3::from_diagonal(&Vector3::new(0.02, 0.0001, 0.02));
        let s = Surface::from_spread(Vector3::zeros(), cov).unwrap();
        assert_eq!(s.thin, 1);
        let off = Vector3::new(0.2, 0.04, -0.1); // 4 cm off the wall: 2 sigmas of 2 cm
        assert!((s.distance2(&off) - 4.0).abs() < 1e-9);
    }

    /// `LocalMap::insert`.
    #[test]
    fn localmap_insert() {
        use crate::local_map::LocalMap;
        use nalgebra::Vector3;
        // A wall at y = 5 m, 2 m wide and 2 m high, points every 5 cm.
        let wall: Vec<_> = (0..1600)
            .map(|i| Vector3::new((i % 40) as f64 * 0.05, 5.0, (i / 40) as f64 * 0.05))
            .collect();
        let mut map = LocalMap::new([0.0; 3]);
        map.insert(&wall, [0.0; 3]);
        let s = map.surface(Vector3::new(0.7, 5.03, 0.6)).unwrap();
        assert_eq!(s.thin, 1);
        assert!((s.mean_m.y - 5.0).abs() < 1e-9);
    }
}
