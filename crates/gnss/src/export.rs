//! Writing a trajectory: CSV in its CRS, GeoJSON (WGS84 longitude/latitude, RFC 7946), an
//! SBET (Applanix binary) for tools that georeference with one, or a sensor's poses in the
//! TUM and KITTI formats that SLAM tools (`evo`) compare.

use std::io::{self, Write};

use nalgebra::{Rotation3, UnitQuaternion};
use timebase::GpsTime;

use crate::trajectory::{Sample, Trajectory};
use crate::{Result, RtkStates};

/// CSV header of [`write_csv`]. Times: `gps_time_s` GPS seconds (since 1980-01-06),
/// `las_gps_time_s` the same as the LAS points hold it (adjusted standard GPS time, GPS
/// seconds minus 1e9), `utc`. Positions and their one-sigma doubts in CRS metres; velocity in
/// CRS metres per second; the track's heading and pitch (the antenna's motion), degrees; the
/// RTK state of the fixes around the sample ([`crate::RtkState`]); the sources of the nearest
/// knot by name; the vehicle's roll, pitch and yaw with their one-sigma doubts, degrees, where
/// an estimator gave them (empty otherwise); olp's confidence percentage last, as a legacy
/// figure (its 0.5 m = 100 % scale reads near 100 % through an RTK dropout).
pub const CSV_HEADER: &str = "gps_time_s,utc,x_m,y_m,z_m,sigma_x_m,sigma_y_m,sigma_z_m,vx_mps,vy_mps,vz_mps,heading_deg,sigma_heading_deg,heading_held,pitch_deg,sigma_pitch_deg,stationary,rtk_state,sources,las_gps_time_s,vehicle_roll_deg,vehicle_pitch_deg,vehicle_yaw_deg,sigma_vehicle_roll_deg,sigma_vehicle_pitch_deg,sigma_vehicle_yaw_deg,legacy_confidence_pct,point_sigma_m,grade\n";

/// The vehicle's attitude at a sample, as an estimator that also sees the LiDAR gives it
/// (a single antenna gives no roll): degrees, yaw clockwise from grid north (the CRS's), with
/// the one-sigma doubts of roll, pitch and yaw, degrees.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Attitude {
    /// Roll, right side down positive, degrees.
    pub roll_deg: f64,
    /// Pitch, nose up positive, degrees.
    pub pitch_deg: f64,
    /// Yaw (heading), clockwise from grid north, degrees.
    pub yaw_deg: f64,
    /// One-sigma of roll, pitch and yaw, degrees.
    pub sigma_deg: [f64; 3],
}

/// The verdict on the points of a sample's second, as a caller that placed them gives it: their
/// one-sigma distance off the true surface, metres, and a word for their grade (`survey`, or why not).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grade {
    /// A point's one-sigma distance off its true surface, metres.
    pub point_sigma_m: f64,
    /// `survey`, or the reason it is not (kebab case).
    pub grade: &'static str,
}

/// What a trajectory file carries besides its samples; each part may be left out.
#[derive(Clone, Copy, Debug, Default)]
pub struct Extras<'a> {
    /// The vehicle's attitude per sample (one entry per sample; `None` outside the LiDAR's
    /// span).
    pub attitude: Option<&'a [Option<Attitude>]>,
    /// The fixes' RTK states, for each sample's `rtk_state`.
    pub states: Option<&'a RtkStates>,
    /// The sources' names by index (the log files'); without them, sources are indices.
    pub source_names: &'a [String],
    /// The verdict per sample (one entry per sample; `None` where no point was placed).
    pub grades: Option<&'a [Option<Grade>]>,
}

impl Extras<'_> {
    fn attitude(&self, i: usize) -> Option<Attitude> {
        self.attitude.and_then(|a| a.get(i).copied().flatten())
    }

    fn grade(&self, i: usize) -> Option<Grade> {
        self.grades.and_then(|g| g.get(i).copied().flatten())
    }

    fn state(&self, s: &Sample) -> &'static str {
        self.states.map_or("", |st| st.at(s.time).name())
    }

    /// Source bits as `rtk.nmea+phone.csv` (or `0+1` without names).
    fn sources(&self, bits: u32) -> String {
        (0..32usize)
            .filter(|i| bits & (1 << i) != 0)
            .map(|i| match self.source_names.get(i) {
                Some(n) => n.clone(),
                None => i.to_string(),
            })
            .collect::<Vec<_>>()
            .join("+")
    }
}

/// The samples a file gets: the knots, or every `1/rate_hz` seconds from the start.
pub fn samples(traj: &Trajectory, rate_hz: Option<f64>) -> Vec<Sample> {
    match rate_hz.filter(|r| *r > 0.0) {
        None => traj.knot_samples().collect(),
        Some(r) => {
            let step = (1e9 / r).round().max(1.0) as i64;
            let (a, b) = (traj.start().as_nanos(), traj.end().as_nanos());
            let mut c = traj.cursor();
            (0..=((b - a) / step))
                .filter_map(|i| c.at(traj.start().add_nanos(i * step)))
                .collect()
        }
    }
}

/// GPS nanoseconds as `seconds.nanoseconds`, exact.
fn seconds_text(ns: i64) -> String {
    format!(
        "{}.{:09}",
        ns.div_euclid(1_000_000_000),
        ns.rem_euclid(1_000_000_000)
    )
}

/// Writes samples as CSV ([`CSV_HEADER`]).
///
/// ```
/// let mut out = Vec::new();
/// lidarfuse_gnss::export::write_csv(&mut out, &[], &Default::default()).unwrap();
/// let header = String::from_utf8(out).unwrap();
/// assert!(header.starts_with("gps_time_s,utc,x_m,y_m,z_m,"));
/// assert!(header.contains(",rtk_state,sources,las_gps_time_s,vehicle_roll_deg,"));
/// ```
pub fn write_csv(w: &mut impl Write, samples: &[Sample], extras: &Extras<'_>) -> io::Result<()> {
    w.write_all(CSV_HEADER.as_bytes())?;
    for (i, s) in samples.iter().enumerate() {
        let g = s.time.as_nanos();
        write!(
            w,
            "{},{},{:.4},{:.4},{:.4},{:.4},{:.4},{:.4},{:.4},{:.4},{:.4},{:.3},{:.3},{},{:.3},{:.3},{},{},{},{},",
            seconds_text(g),
            s.time.to_utc(),
            s.position_m[0],
            s.position_m[1],
            s.position_m[2],
            s.sigma_position_m[0],
            s.sigma_position_m[1],
            s.sigma_position_m[2],
            s.velocity_mps[0],
            s.velocity_mps[1],
            s.velocity_mps[2],
            s.heading_rad.to_degrees(),
            s.sigma_heading_rad.to_degrees(),
            u8::from(s.heading_held),
            s.pitch_rad.to_degrees(),
            s.sigma_pitch_rad.to_degrees(),
            u8::from(s.stationary),
            extras.state(s),
            extras.sources(s.sources),
            seconds_text(g - 1_000_000_000_000_000_000),
        )?;
        match extras.attitude(i) {
            None => write!(w, ",,,,,,")?,
            Some(a) => write!(
                w,
                "{:.4},{:.4},{:.4},{:.4},{:.4},{:.4},",
                a.roll_deg, a.pitch_deg, a.yaw_deg, a.sigma_deg[0], a.sigma_deg[1], a.sigma_deg[2]
            )?,
        }
        write!(w, "{:.1},", s.confidence_pct)?;
        match extras.grade(i) {
            None => writeln!(w, ",")?,
            Some(g) => writeln!(w, "{:.4},{}", g.point_sigma_m, g.grade)?,
        }
    }
    Ok(())
}

/// Degrees rounded to 7 decimals (1.1 cm, RFC 7946's advice on precision), metres to 1 mm.
fn coordinate(c: [f64; 3]) -> serde_json::Value {
    let r = |v: f64, k: f64| (v * k).round() / k;
    serde_json::json!([r(c[0], 1e7), r(c[1], 1e7), r(c[2], 1e3)])
}

/// Writes samples as a GeoJSON FeatureCollection (RFC 7946: WGS84 longitude, latitude and
/// ellipsoidal height): one LineString of the path, then one Point per sample with its
/// times, sigmas, heading, RTK state, sources, the vehicle's attitude where known and olp's
/// legacy confidence as properties. Written with serde_json, so any text is quoted right.
pub fn write_geojson(
    w: &mut impl Write,
    traj: &Trajectory,
    samples: &[Sample],
    extras: &Extras<'_>,
) -> Result<()> {
    let mut coords = Vec::with_capacity(samples.len());
    for s in samples {
        let g = traj.crs().inverse(s.position_m)?;
        coords.push([g.lon_deg, g.lat_deg, g.height_m]);
    }
    let mut features = vec![serde_json::json!({
        "type": "Feature",
        "properties": {
            "crs_of_csv": traj.crs().name(),
            "start_utc": traj.start().to_utc().to_string(),
            "end_utc": traj.end().to_utc().to_string(),
        },
        "geometry": {
            "type": "LineString",
            "coordinates": coords.iter().map(|&c| coordinate(c)).collect::<Vec<_>>(),
        },
    })];
    for (i, (s, &c)) in samples.iter().zip(&coords).enumerate() {
        let g = s.time.as_nanos();
        let mut props = serde_json::json!({
            "utc": s.time.to_utc().to_string(),
            "las_gps_time_s": (g - 1_000_000_000_000_000_000) as f64 * 1e-9,
            "sigma_h_m": s.sigma_position_m[0].hypot(s.sigma_position_m[1]),
            "sigma_v_m": s.sigma_position_m[2],
            "heading_deg": s.heading_rad.to_degrees(),
            "heading_held": s.heading_held,
            "stationary": s.stationary,
            "rtk_state": extras.state(s),
            "sources": extras.sources(s.sources),
            "legacy_confidence_pct": s.confidence_pct,
        });
        if let Some(a) = extras.attitude(i) {
            let m = props.as_object_mut().expect("an object");
            for (k, v) in [
                ("vehicle_roll_deg", a.roll_deg),
                ("vehicle_pitch_deg", a.pitch_deg),
                ("vehicle_yaw_deg", a.yaw_deg),
                ("sigma_vehicle_roll_deg", a.sigma_deg[0]),
                ("sigma_vehicle_pitch_deg", a.sigma_deg[1]),
                ("sigma_vehicle_yaw_deg", a.sigma_deg[2]),
            ] {
                m.insert(k.into(), serde_json::json!(v));
            }
        }
        if let Some(g) = extras.grade(i) {
            let m = props.as_object_mut().expect("an object");
            m.insert("point_sigma_m".into(), serde_json::json!(g.point_sigma_m));
            m.insert("grade".into(), serde_json::json!(g.grade));
        }
        features.push(serde_json::json!({
            "type": "Feature",
            "properties": props,
            "geometry": { "type": "Point", "coordinates": coordinate(c) },
        }));
    }
    let doc = serde_json::json!({ "type": "FeatureCollection", "features": features });
    serde_json::to_writer(&mut *w, &doc).map_err(|e| crate::Error::Io {
        path: "trajectory.geojson".into(),
        line: None,
        source: e.into(),
    })?;
    writeln!(w).map_err(|e| crate::Error::Io {
        path: "trajectory.geojson".into(),
        line: None,
        source: e,
    })
}

/// Bytes of one SBET record: 17 little-endian f64.
pub const SBET_RECORD_LEN: usize = 17 * 8;

/// Writes samples as an SBET (Applanix "smoothed best estimate of trajectory", as PDAL's
/// `readers.sbet` and TerraScan read it): per sample 17 little-endian f64, in this order:
/// GPS seconds of the week; latitude and longitude, radians (WGS84); ellipsoidal height,
/// metres; velocity north, east and down, metres per second (true north: the local-level
/// frame with wander angle 0); roll, pitch and true heading, radians (the vehicle's where
/// `attitude` gives it, else roll 0 and the track's pitch and heading); the wander angle (0);
/// body accelerations and angular rates (0: no IMU).
pub fn write_sbet(
    w: &mut impl Write,
    traj: &Trajectory,
    samples: &[Sample],
    attitude: Option<&[Option<Attitude>]>,
) -> Result<()> {
    let io = |e: io::Error| crate::Error::Io {
        path: "trajectory.sbet".into(),
        line: None,
        source: e,
    };
    const WEEK_NS: i64 = 604_800_000_000_000;
    for (i, s) in samples.iter().enumerate() {
        let g = traj.crs().inverse(s.position_m)?;
        let (convergence, scale) = traj.crs().grid_at(&g)?;
        // Grid velocity to true: turn by the convergence (true = grid heading - convergence),
        // grid metres to true ones.
        let [ve, vn, vu] = s.velocity_mps;
        let (sin, cos) = convergence.sin_cos();
        let (east, north) = ((ve * cos - vn * sin) / scale, (vn * cos + ve * sin) / scale);
        let (roll, pitch, grid_heading) = match attitude.and_then(|a| a.get(i).copied().flatten()) {
            Some(a) => (
                a.roll_deg.to_radians(),
                a.pitch_deg.to_radians(),
                a.yaw_deg.to_radians(),
            ),
            None => (0.0, s.pitch_rad, s.heading_rad),
        };
        let heading = (grid_heading - convergence).rem_euclid(std::f64::consts::TAU);
        let record = [
            s.time.as_nanos().rem_euclid(WEEK_NS) as f64 * 1e-9,
            g.lat_deg.to_radians(),
            g.lon_deg.to_radians(),
            g.height_m,
            north,
            east,
            -vu,
            roll,
            pitch,
            heading,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
        ];
        let mut bytes = [0u8; SBET_RECORD_LEN];
        for (k, v) in record.iter().enumerate() {
            bytes[k * 8..k * 8 + 8].copy_from_slice(&v.to_le_bytes());
        }
        w.write_all(&bytes).map_err(io)?;
    }
    Ok(())
}

/// A sensor's pose at one instant, for the trajectory files SLAM tools read ([`write_tum`],
/// [`write_kitti`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SensorPose {
    /// The instant.
    pub time: GpsTime,
    /// The sensor's origin, CRS metres.
    pub origin_m: [f64; 3],
    /// The sensor's axes into the CRS's (x east or easting, y north or northing, z up): a
    /// rotation, no grid scale.
    pub axes: Rotation3<f64>,
}

/// Writes `poses` in the TUM RGB-D benchmark's trajectory format, as `evo` reads it: a line
/// per pose, `timestamp tx ty tz qx qy qz qw` separated by spaces; the timestamp GPS seconds
/// (since 1980-01-06), the position CRS metres, the axes as a unit quaternion (w last, w >= 0).
///
/// ```
/// use lidarfuse_gnss::export::{write_tum, SensorPose};
/// use nalgebra::{Rotation3, Vector3};
/// // Turned 90 degrees to the left about up: q = (0, 0, sin 45, cos 45).
/// let pose = SensorPose {
///     time: timebase::GpsTime::from_nanos(1_250_000_000_500_000_000),
///     origin_m: [650_000.25, 240_000.5, 110.0],
///     axes: Rotation3::from_axis_angle(&Vector3::z_axis(), std::f64::consts::FRAC_PI_2),
/// };
/// let mut out = Vec::new();
/// write_tum(&mut out, &[pose]).unwrap();
/// assert_eq!(
///     String::from_utf8(out).unwrap(),
///     "1250000000.500000000 650000.2500 240000.5000 110.0000 0.000000000 0.000000000 0.707106781 0.707106781\n"
/// );
/// ```
pub fn write_tum(mut w: impl Write, poses: &[SensorPose]) -> io::Result<()> {
    for p in poses {
        let q = UnitQuaternion::from_rotation_matrix(&p.axes);
        // q and -q are the same turn: the one with w >= 0.
        let q = if q.w < 0.0 {
            -q.into_inner()
        } else {
            q.into_inner()
        };
        let [x, y, z] = p.origin_m;
        writeln!(
            w,
            "{} {x:.4} {y:.4} {z:.4} {:.9} {:.9} {:.9} {:.9}",
            seconds_text(p.time.as_nanos()),
            q.i,
            q.j,
            q.k,
            q.w
        )?;
    }
    Ok(())
}

/// Writes `poses` in the KITTI odometry benchmark's format, as `evo` reads it: a line per pose,
/// the 3 x 4 matrix `[R | t]` row by row (12 numbers separated by spaces), `R` the axes and `t`
/// the origin in CRS metres (not relative to the first pose, as KITTI's camera poses are);
/// no time: [`write_times`] gives KITTI's `times.txt` beside it.
///
/// ```
/// use lidarfuse_gnss::export::{write_kitti, SensorPose};
/// let pose = SensorPose {
///     time: timebase::GpsTime::from_nanos(0),
///     origin_m: [1.0, 2.0, 3.0],
///     axes: nalgebra::Rotation3::identity(),
/// };
/// let mut out = Vec::new();
/// write_kitti(&mut out, &[pose]).unwrap();
/// let numbers: Vec<f64> = String::from_utf8(out).unwrap().split_whitespace().map(|v| v.parse().unwrap()).collect();
/// assert_eq!(numbers, [1.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 2.0, 0.0, 0.0, 1.0, 3.0]);
/// ```
pub fn write_kitti(mut w: impl Write, poses: &[SensorPose]) -> io::Result<()> {
    for p in poses {
        let r = p.axes.matrix();
        let row = |i: usize| {
            format!(
                "{:.9} {:.9} {:.9} {:.4}",
                r[(i, 0)],
                r[(i, 1)],
                r[(i, 2)],
                p.origin_m[i]
            )
        };
        writeln!(w, "{} {} {}", row(0), row(1), row(2))?;
    }
    Ok(())
}

/// Writes each pose's time on a line, GPS seconds (since 1980-01-06): KITTI's `times.txt`
/// for the poses of [`write_kitti`].
pub fn write_times(mut w: impl Write, poses: &[SensorPose]) -> io::Result<()> {
    for p in poses {
        writeln!(w, "{}", seconds_text(p.time.as_nanos()))?;
    }
    Ok(())
}

/// The track's own poses at `samples`: the antenna's position, and axes with y along the motion
/// (the track's heading, clockwise from grid north, and pitch), x to its right and z up, no
/// roll (a single antenna cannot see it): the trajectory's poses where no LiDAR turned them.
///
/// ```
/// let s = lidarfuse_gnss::Sample { heading_rad: std::f64::consts::FRAC_PI_2, ..Default::default() };
/// let poses = lidarfuse_gnss::export::track_poses(&[s]);
/// // Heading east: the motion's axis (y) is the CRS's x.
/// let y = poses[0].axes * nalgebra::Vector3::y();
/// assert!((y - nalgebra::Vector3::x()).norm() < 1e-12);
/// ```
pub fn track_poses(samples: &[Sample]) -> Vec<SensorPose> {
    samples
        .iter()
        .map(|s| SensorPose {
            time: s.time,
            origin_m: s.position_m,
            axes: vehicle_axes(s.heading_rad, s.pitch_rad, 0.0),
        })
        .collect()
}

/// A vehicle's axes (x right, y forward, z up) into the CRS's (east, north, up) for its
/// heading (clockwise from grid north), pitch (nose up) and roll (right side down), radians:
/// `Rz(-heading) Rx(pitch) Ry(roll)`.
///
/// ```
/// use lidarfuse_gnss::export::vehicle_axes;
/// // Heading east, level: forward (y) is east (x).
/// let r = vehicle_axes(std::f64::consts::FRAC_PI_2, 0.0, 0.0);
/// assert!((r * nalgebra::Vector3::y() - nalgebra::Vector3::x()).norm() < 1e-12);
/// ```
#[inline]
pub fn vehicle_axes(heading_rad: f64, pitch_rad: f64, roll_rad: f64) -> Rotation3<f64> {
    use nalgebra::Vector3;
    Rotation3::from_axis_angle(&Vector3::z_axis(), -heading_rad)
        * Rotation3::from_axis_angle(&Vector3::x_axis(), pitch_rad)
        * Rotation3::from_axis_angle(&Vector3::y_axis(), roll_rad)
}
