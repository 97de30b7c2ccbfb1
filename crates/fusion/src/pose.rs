//! The LiDAR's pose from the GNSS trajectory and the extrinsics.
//!
//! Frames: the sensor (Velodyne manual: x right, y forward, z up), the vehicle (x right,
//! y forward, z up), and the output CRS (x east or easting, y north or northing, z up). The
//! vehicle's attitude is the trajectory's heading (clockwise from grid north) and pitch (from
//! the track, see [`crate::attitude`]) and roll and pitch against the ground
//! ([`crate::level`]): `R_v = Rz(-heading) Rx(pitch) Ry(roll)`.
//! The boresight turns the sensor against the vehicle the same way
//! (`Rz(-yaw) Rx(pitch) Ry(roll)`). The LiDAR origin is the antenna minus the lever arm
//! (antenna minus LiDAR, vehicle frame). Horizontal offsets are scaled by the CRS's grid scale,
//! so a point 20 m away lands 20 m away on the ground, not 20 m of grid.

use nalgebra::{Matrix3, Rotation3, Vector3};

/// Sensor placement on the vehicle. The default is the thesis cart: LiDAR upright and looking
/// forward, the antenna 0.3 m above it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Extrinsics {
    /// Antenna phase centre minus LiDAR origin, vehicle frame, metres.
    pub lever_arm_m: [f64; 3],
    /// LiDAR against the vehicle: roll, pitch, yaw, degrees.
    pub boresight_deg: [f64; 3],
}

impl Extrinsics {
    /// The LiDAR's axes into the vehicle's (`boresight_deg` as a rotation).
    pub fn boresight(&self) -> Rotation3<f64> {
        let [roll, pitch, yaw] = self.boresight_deg.map(f64::to_radians);
        attitude(yaw, pitch, roll)
    }
}

impl Default for Extrinsics {
    fn default() -> Self {
        Extrinsics {
            lever_arm_m: [0.0, 0.0, 0.3],
            boresight_deg: [0.0; 3],
        }
    }
}

/// `Rz(-heading) Rx(pitch) Ry(roll)`: x right, y forward, z up into east, north, up
/// ([`gnss::export::vehicle_axes`], which the trajectory's own poses use too).
#[inline]
pub fn attitude(heading_rad: f64, pitch_rad: f64, roll_rad: f64) -> Rotation3<f64> {
    gnss::export::vehicle_axes(heading_rad, pitch_rad, roll_rad)
}

/// `m v`, written out: nalgebra's general matrix-vector product was a tenth of the run's time
/// in the loops over points.
#[inline]
pub(crate) fn mul(m: &Matrix3<f64>, v: &Vector3<f64>) -> Vector3<f64> {
    Vector3::new(
        m[(0, 0)] * v.x + m[(0, 1)] * v.y + m[(0, 2)] * v.z,
        m[(1, 0)] * v.x + m[(1, 1)] * v.y + m[(1, 2)] * v.z,
        m[(2, 0)] * v.x + m[(2, 1)] * v.y + m[(2, 2)] * v.z,
    )
}

/// An angle difference into (-pi, pi], radians.
pub(crate) fn wrap_rad(a: f64) -> f64 {
    let r = a.rem_euclid(std::f64::consts::TAU);
    if r > std::f64::consts::PI {
        r - std::f64::consts::TAU
    } else {
        r
    }
}

/// Where the LiDAR is and how it is turned at one instant, in the output CRS.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    /// LiDAR origin, CRS metres.
    pub origin_m: [f64; 3],
    /// Sensor axes into CRS axes, grid scale applied to the horizontal rows.
    pub sensor_to_crs: Matrix3<f64>,
}

impl Pose {
    /// The pose for an antenna position and the vehicle's heading (clockwise from grid north),
    /// pitch (nose up) and roll (right side down), radians.
    pub fn new(
        antenna_m: [f64; 3],
        [heading_rad, pitch_rad, roll_rad]: [f64; 3],
        grid_scale: f64,
        ext: &Extrinsics,
    ) -> Pose {
        let rv = attitude(heading_rad, pitch_rad, roll_rad);
        let rs = rv * ext.boresight();
        let scale = Matrix3::from_diagonal(&Vector3::new(grid_scale, grid_scale, 1.0));
        let lever = scale * (rv * Vector3::from(ext.lever_arm_m));
        let origin = Vector3::from(antenna_m) - lever;
        Pose {
            origin_m: origin.into(),
            sensor_to_crs: scale * rs.matrix(),
        }
    }

    /// The sensor's axes into the CRS's without the grid scale: `sensor_to_crs` with its
    /// horizontal rows brought back to unit length (the scale is theirs alone).
    pub fn axes(&self) -> Rotation3<f64> {
        let mut m = self.sensor_to_crs;
        for i in 0..2 {
            let norm = m.row(i).norm();
            if norm > 0.0 {
                m.row_mut(i).scale_mut(1.0 / norm);
            }
        }
        Rotation3::from_matrix_unchecked(m)
    }

    /// A sensor-frame point in the CRS.
    #[inline]
    pub fn apply(&self, p: [f64; 3]) -> [f64; 3] {
        let q = mul(&self.sensor_to_crs, &Vector3::from(p));
        [
            self.origin_m[0] + q.x,
            self.origin_m[1] + q.y,
            self.origin_m[2] + q.z,
        ]
    }
}

/// The poses between two exact ones a short time apart, origin and matrix interpolated
/// linearly: the first pose and the difference to the second are kept, so that each pose in
/// between is one multiply-add per element. For poses a millisecond apart (a milliradian of
/// turn at most) the matrix stays a rotation to within 1e-6, 0.02 mm at 20 m.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PoseInterval {
    start: Pose,
    /// The second pose's origin less the first's, CRS metres.
    origin_m: [f64; 3],
    /// The second pose's matrix less the first's.
    matrix: Matrix3<f64>,
}

impl PoseInterval {
    /// From pose `a` to pose `b`.
    pub fn new(a: &Pose, b: &Pose) -> PoseInterval {
        PoseInterval {
            start: *a,
            origin_m: std::array::from_fn(|i| b.origin_m[i] - a.origin_m[i]),
            matrix: b.sensor_to_crs - a.sensor_to_crs,
        }
    }

    /// The pose a share `w` (0 to 1) of the way through.
    #[inline]
    pub fn at(&self, w: f64) -> Pose {
        let o = |i: usize| self.start.origin_m[i] + w * self.origin_m[i];
        Pose {
            origin_m: [o(0), o(1), o(2)],
            sensor_to_crs: self.start.sensor_to_crs + self.matrix * w,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
        ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
    }

    /// Rigid transforms keep distances (grid scale 1), a grid scale shrinks only horizontal
    /// ones, and the sensor origin maps to the antenna minus the rotated lever arm.
    #[test]
    fn properties() {
        let ext = Extrinsics {
            lever_arm_m: [0.1, -0.2, 0.35],
            boresight_deg: [0.5, -1.0, 2.0],
        };
        let pts = [[1.0, 2.0, 3.0], [-4.0, 0.5, -1.0], [10.0, -7.0, 0.2]];
        for (h, p) in [(0.3, 0.05), (2.0, -0.1), (-2.9, 0.0)] {
            let pose = Pose::new([1000.0, 2000.0, 100.0], [h, p, 0.0], 1.0, &ext);
            for a in pts {
                for b in pts {
                    assert!((dist(pose.apply(a), pose.apply(b)) - dist(a, b)).abs() < 1e-9);
                }
            }
            let rv = attitude(h, p, 0.0);
            let o = Vector3::new(1000.0, 2000.0, 100.0) - rv * Vector3::new(0.1, -0.2, 0.35);
            assert!(dist(pose.apply([0.0; 3]), o.into()) < 1e-12);
            let k = 0.9996;
            let scaled = Pose::new([0.0; 3], [h, p, 0.0], k, &ext);
            let unit = Pose::new([0.0; 3], [h, p, 0.0], 1.0, &ext);
            let (a, b) = (scaled.apply([3.0, 4.0, 5.0]), unit.apply([3.0, 4.0, 5.0]));
            let (oa, ob) = (scaled.apply([0.0; 3]), unit.apply([0.0; 3]));
            assert!(((a[0] - oa[0]) - k * (b[0] - ob[0])).abs() < 1e-12);
            assert!(((a[2] - oa[2]) - (b[2] - ob[2])).abs() < 1e-12);
        }
    }
}

/// The examples of the items above, run as tests (their module is private, so rustdoc cannot run them).
#[cfg(test)]
mod examples {
    /// `Pose::new`.
    #[test]
    fn pose_new() {
        use crate::pose::{Extrinsics, Pose};
        // Antenna at (100, 200, 50) heading east, level: the LiDAR is 0.3 m below it and a point
        // 10 m ahead of the sensor lies 10 m east.
        let p = Pose::new(
            [100.0, 200.0, 50.0],
            [std::f64::consts::FRAC_PI_2, 0.0, 0.0],
            1.0,
            &Extrinsics::default(),
        );
        let q = p.apply([0.0, 10.0, 0.0]);
        assert!(
            (q[0] - 110.0).abs() < 1e-9
                && (q[1] - 200.0).abs() < 1e-9
                && (q[2] - 49.7).abs() < 1e-9
        );
    }

    /// `PoseInterval::new`.
    #[test]
    fn poseinterval_new() {
        use crate::pose::{Extrinsics, Pose, PoseInterval};
        let e = Extrinsics::default();
        let a = Pose::new([0.0, 0.0, 10.0], [0.0, 0.0, 0.0], 1.0, &e);
        let b = Pose::new([0.002, 0.0, 10.0], [0.001, 0.0, 0.0], 1.0, &e);
        let mid = PoseInterval::new(&a, &b).at(0.5);
        let exact = Pose::new([0.001, 0.0, 10.0], [0.0005, 0.0, 0.0], 1.0, &e);
        let (p, q) = (mid.apply([0.0, 20.0, 0.0]), exact.apply([0.0, 20.0, 0.0]));
        assert!((0..3).all(|i| (p[i] - q[i]).abs() < 1e-5));
    }
}
