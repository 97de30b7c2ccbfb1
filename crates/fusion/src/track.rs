//! The LiDAR's pose at each sweep, as the first pass ([`crate::poses`]) solved it, and between
//! sweeps by interpolation: what places every point of the second pass and writes the poses
//! CSV.

use nalgebra::{Matrix3, Matrix6, Rotation3, Vector3};
use timebase::GpsTime;

use crate::estimator::Knot;
use crate::level::Tilt;
use crate::pose::Pose;

/// How far before the first sweep or after the last a pose is extrapolated, nanoseconds.
const EDGE_NS: i64 = 100_000_000;

/// The LiDAR's pose at each sweep's middle, and between them by interpolation.
#[derive(Clone, Debug, Default)]
pub struct PoseTrack {
    pub(crate) times_ns: Vec<i64>,
    rotations: Vec<Rotation3<f64>>,
    origins_m: Vec<Vector3<f64>>,
    /// The CRS's grid scale at each knot (grid metres per metre).
    grid_scales: Vec<f64>,
    /// Vehicle axes into sensor axes (the boresight, inverted), for the vehicle's attitude.
    vehicle_to_sensor: Rotation3<f64>,
    /// The odometry's own heading of the vehicle at each knot (radians, its map's frame,
    /// which starts on the trajectory's): what the LiDAR alone says, for judging its drift.
    odometry_heading_rad: Vec<f64>,
    /// Each pose's covariance, `[δθ, δp]` (rad², m²; see [`crate::estimator`]).
    covariances: Vec<Matrix6<f64>>,
    /// Per knot: how the pose's errors move the points of its sweep off their surfaces
    /// ([`crate::register::Registration::surface`], turned into CRS axes), `None` where the
    /// sweep was not registered.
    surfaces: Vec<Option<Matrix6<f64>>>,
    /// The ground the first pass fitted, by sweep index (sorted): what classifies ground
    /// without fitting it again.
    pub(crate) ground: Vec<(u64, Tilt)>,
}

impl PoseTrack {
    /// From solved knots and their covariances. `odometry` is each knot's pose in the local
    /// map's frame, `surfaces` each registered sweep's surface sensitivity in that frame.
    pub(crate) fn new(
        knots: &[Knot],
        covariances: Vec<Matrix6<f64>>,
        grid_scales: Vec<f64>,
        boresight: &Rotation3<f64>,
        odometry: &[(Rotation3<f64>, Vector3<f64>)],
        surfaces: Vec<Option<Matrix6<f64>>>,
    ) -> PoseTrack {
        let vehicle_to_sensor = boresight.inverse();
        // The map's axes into the CRS's at each knot, for rotation and translation alike
        // (`residual_axes(r, r)` is both blocks turned by `rᵀ`, `rᵀ` here the map's axes into
        // the CRS's).
        let surfaces = surfaces
            .into_iter()
            .zip(knots.iter().zip(odometry))
            .map(|(m, (knot, odo))| {
                m.map(|m| {
                    let r = odo.0 * knot.rotation.inverse();
                    let b = crate::estimator::residual_axes(&r, &r);
                    b * m * b.transpose()
                })
            })
            .collect();
        PoseTrack {
            times_ns: knots.iter().map(|k| k.time.as_nanos()).collect(),
            rotations: knots.iter().map(|k| k.rotation).collect(),
            origins_m: knots.iter().map(|k| k.origin_m).collect(),
            grid_scales,
            odometry_heading_rad: odometry
                .iter()
                .map(|(r, _)| heading(&(r * vehicle_to_sensor)))
                .collect(),
            vehicle_to_sensor,
            covariances,
            surfaces,
            ground: Vec::new(),
        }
    }

    /// The ground the first pass fitted in sweep `sweep`, if it found some.
    pub(crate) fn ground_of(&self, sweep: u64) -> Option<Tilt> {
        let i = self.ground.binary_search_by_key(&sweep, |g| g.0).ok()?;
        Some(self.ground[i].1)
    }

    /// Knots held.
    pub fn len(&self) -> usize {
        self.times_ns.len()
    }

    /// Whether no knot is held.
    pub fn is_empty(&self) -> bool {
        self.times_ns.is_empty()
    }

    /// The pose at `t`: origin and grid scale interpolated linearly, rotation along the
    /// geodesic, between the knots around `t`; `None` before the first knot or after the last
    /// by more than 0.1 s.
    pub fn pose_at(&self, t: GpsTime) -> Option<Pose> {
        let (k, w, rotation) = self.between(t)?;
        let origin = self.origins_m[k] + (self.origins_m[k + 1] - self.origins_m[k]) * w;
        let grid_scale = self.grid_scales[k] + (self.grid_scales[k + 1] - self.grid_scales[k]) * w;
        let scale = Matrix3::from_diagonal(&Vector3::new(grid_scale, grid_scale, 1.0));
        Some(Pose {
            origin_m: origin.into(),
            sensor_to_crs: scale * rotation.matrix(),
        })
    }

    /// The knot `k` at or before `t`, the share `w` of the way to knot `k + 1`, and the rotation
    /// there along the geodesic between the two; `None` before the first knot or after the
    /// last by more than 0.1 s.
    fn between(&self, t: GpsTime) -> Option<(usize, f64, Rotation3<f64>)> {
        let n = self.times_ns.len();
        let t = t.as_nanos();
        if n < 2 || t < self.times_ns[0] - EDGE_NS || t > self.times_ns[n - 1] + EDGE_NS {
            return None;
        }
        let k = self.times_ns.partition_point(|&x| x <= t).clamp(1, n - 1) - 1;
        let (a, b) = (self.times_ns[k], self.times_ns[k + 1]);
        let w = (t - a) as f64 / (b - a).max(1) as f64;
        let turn = crate::estimator::log(&(self.rotations[k].inverse() * self.rotations[k + 1]));
        Some((k, w, self.rotations[k] * Rotation3::new(turn * w)))
    }

    /// The LiDAR's pose at each knot (a sweep's middle), CRS metres and axes: what the TUM
    /// and KITTI files carry.
    pub fn sensor_poses(&self) -> Vec<gnss::export::SensorPose> {
        (0..self.len())
            .map(|k| gnss::export::SensorPose {
                time: GpsTime::from_nanos(self.times_ns[k]),
                origin_m: self.origins_m[k].into(),
                axes: self.rotations[k],
            })
            .collect()
    }

    /// Writes the knots as CSV: GPS time (seconds), LiDAR origin (CRS metres), roll, pitch and
    /// heading of the vehicle (degrees), the one-sigma doubts of each, and the heading the
    /// odometry alone gives (degrees; it drifts, the estimate does not).
    pub fn write_csv(&self, mut out: impl std::io::Write) -> std::io::Result<()> {
        writeln!(
            out,
            "gps_time_s,x_m,y_m,z_m,roll_deg,pitch_deg,heading_deg,sd_x_m,sd_y_m,sd_z_m,sd_roll_deg,sd_pitch_deg,sd_heading_deg,odometry_heading_deg"
        )?;
        for k in 0..self.len() {
            let (a, sd) = self.attitude_at_knot(k);
            let p = self.origins_m[k];
            let c = &self.covariances[k];
            let t = GpsTime::from_nanos(self.times_ns[k]);
            writeln!(
                out,
                "{:.6},{:.4},{:.4},{:.4},{:.5},{:.5},{:.5},{:.4},{:.4},{:.4},{:.5},{:.5},{:.5},{:.5}",
                t.as_seconds_f64(),
                p.x,
                p.y,
                p.z,
                a[0].to_degrees(),
                a[1].to_degrees(),
                a[2].to_degrees(),
                c[(3, 3)].max(0.0).sqrt(),
                c[(4, 4)].max(0.0).sqrt(),
                c[(5, 5)].max(0.0).sqrt(),
                sd[0].to_degrees(),
                sd[1].to_degrees(),
                sd[2].to_degrees(),
                self.odometry_heading_rad[k].to_degrees(),
            )?;
        }
        Ok(())
    }

    /// The vehicle's attitude at `t`, as the trajectory files carry it: the rotation
    /// interpolated along the geodesic between the knots around `t` (as [`PoseTrack::pose_at`]),
    /// the doubts of the nearer knot; `None` farther than 0.1 s outside the knots.
    pub fn attitude_at(&self, t: GpsTime) -> Option<gnss::export::Attitude> {
        let (k, w, rotation) = self.between(t)?;
        let near = if w < 0.5 { k } else { k + 1 };
        let (angles, sd) = self.attitude(&rotation, &self.covariances[near]);
        Some(gnss::export::Attitude {
            roll_deg: angles[0].to_degrees(),
            pitch_deg: angles[1].to_degrees(),
            yaw_deg: angles[2].to_degrees(),
            sigma_deg: sd.map(f64::to_degrees),
        })
    }

    /// The one-sigma distance of a point seen at `t` off the true surface it lies on, along
    /// the surface's normal, metres (the RMS over the sweep's points): the pose's covariance
    /// `C` carried through the surfaces the registration of the sweep nearest `t` matched,
    /// `sqrt(trace(C · mean(JᵀJ)))` with `J` a point's distance off its surface per pose
    /// parameter, so that a heading error counts on what stands up from the ground and a tilt
    /// error on the ground farther off. The position's part is held at least at `position_floor_m`, a 3-D
    /// one-sigma (what the GNSS can anchor it to), shared evenly by the three axes. Where
    /// that sweep was not registered, a point at a horizontal range of `range_m` in no
    /// particular direction (the position's sigma per axis; a heading error moves it by the
    /// range times the angle, a tilt error half as much on average). `None` outside the
    /// track.
    ///
    /// ```
    /// let track = lidarfuse_fusion::report::PoseTrack::default();
    /// assert!(track.point_sigma_m(timebase::GpsTime::from_nanos(0), 10.0, 0.0).is_none());
    /// ```
    pub fn point_sigma_m(&self, t: GpsTime, range_m: f64, position_floor_m: f64) -> Option<f64> {
        let (k, w, _) = self.between(t)?;
        let near = if w < 0.5 { k } else { k + 1 };
        let c = &self.covariances[near];
        let floor2 = position_floor_m * position_floor_m / 3.0;
        let cp = c.fixed_view::<3, 3>(3, 3);
        let variance = match self.surfaces.get(near).copied().flatten() {
            Some(m) => {
                let mp = m.fixed_view::<3, 3>(3, 3);
                let position = (cp * mp).trace().max(floor2 * mp.trace());
                let turn = (c.fixed_view::<3, 3>(0, 0) * m.fixed_view::<3, 3>(0, 0)).trace()
                    + 2.0 * (c.fixed_view::<3, 3>(0, 3) * m.fixed_view::<3, 3>(3, 0)).trace();
                position + turn
            }
            None => {
                let position = (cp.trace() / 3.0).max(floor2);
                let turn = (c[(2, 2)] + (c[(0, 0)] + c[(1, 1)]) / 2.0) * range_m * range_m / 3.0;
                position + turn
            }
        };
        Some(variance.max(0.0).sqrt())
    }

    /// Roll, pitch and heading of the vehicle at knot `k` (radians; heading clockwise from
    /// grid north, `Rz(-heading) Rx(pitch) Ry(roll)` as `crate::pose::attitude`) and their
    /// one-sigma doubts.
    pub fn attitude_at_knot(&self, k: usize) -> ([f64; 3], [f64; 3]) {
        self.attitude(&self.rotations[k], &self.covariances[k])
    }

    /// Roll, pitch and heading of the vehicle whose sensor has `rotation` (sensor axes into
    /// CRS axes), and their doubts from the pose covariance `c`, radians.
    fn attitude(&self, rotation: &Rotation3<f64>, c: &Matrix6<f64>) -> ([f64; 3], [f64; 3]) {
        let vehicle = rotation * self.vehicle_to_sensor;
        let m = vehicle.matrix();
        // Columns: sensor x (right), y (forward), z (up) in CRS axes.
        let (fwd, right) = (m.column(1), m.column(0));
        let heading = fwd.x.atan2(fwd.y);
        let pitch = fwd.z.clamp(-1.0, 1.0).asin();
        let roll = (-right.z).clamp(-1.0, 1.0).asin();
        // Small angles: heading about -z, pitch about the right axis, roll about forward.
        let sd = |axis: Vector3<f64>| {
            let a = axis.normalize();
            (a.transpose() * c.fixed_view::<3, 3>(0, 0) * a)[0]
                .max(0.0)
                .sqrt()
        };
        let up = Vector3::z();
        (
            [roll, pitch, heading],
            [sd(fwd.into_owned()), sd(right.into_owned()), sd(up)],
        )
    }
}

/// Heading of a rotation's y axis (the vehicle's forward), radians clockwise from grid north.
fn heading(r: &Rotation3<f64>) -> f64 {
    let f = r.matrix().column(1);
    f.x.atan2(f.y)
}
