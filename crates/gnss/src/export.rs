//! Writing a trajectory: CSV in its CRS, or GeoJSON (WGS84 longitude/latitude, RFC 7946).

use std::io::{self, Write};

use crate::trajectory::{Sample, Trajectory};
use crate::Result;

/// CSV header of [`write_csv`]: GPS seconds (since 1980-01-06), UTC, CRS metres, sigmas, motion.
pub const CSV_HEADER: &str = "gps_time_s,utc,x_m,y_m,z_m,sigma_x_m,sigma_y_m,sigma_z_m,vx_mps,vy_mps,vz_mps,heading_deg,sigma_heading_deg,heading_held,pitch_deg,stationary,sources,confidence_pct\n";

/// Extra CSV columns of [`write_csv_with_attitude`]: the vehicle's roll, pitch and yaw and
/// their one-sigma doubts, degrees. Named `vehicle_*` apart from [`CSV_HEADER`]'s
/// `heading_deg` and `pitch_deg`, which are the track's (the antenna's motion).
pub const ATTITUDE_COLUMNS: &str = ",vehicle_roll_deg,vehicle_pitch_deg,vehicle_yaw_deg,sigma_vehicle_roll_deg,sigma_vehicle_pitch_deg,sigma_vehicle_yaw_deg";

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

/// Source bits as `0+1`.
fn source_list(bits: u32) -> String {
    (0..32)
        .filter(|i| bits & (1 << i) != 0)
        .map(|i| i.to_string())
        .collect::<Vec<_>>()
        .join("+")
}

/// Writes samples as CSV ([`CSV_HEADER`]).
pub fn write_csv(w: &mut impl Write, samples: &[Sample]) -> io::Result<()> {
    write_rows(w, samples, None)
}

/// Writes samples as CSV with the vehicle's attitude per sample ([`CSV_HEADER`] then
/// [`ATTITUDE_COLUMNS`]); a sample without one (`None`, outside the LiDAR's span) leaves
/// those fields empty. `attitude` holds one entry per sample.
///
/// ```
/// use gnss::export::{write_csv_with_attitude, Attitude};
/// let mut out = Vec::new();
/// write_csv_with_attitude(&mut out, &[], &[]).unwrap();
/// let header = String::from_utf8(out).unwrap();
/// assert!(header.trim_end().ends_with("sigma_vehicle_yaw_deg"));
/// # let _ = Attitude::default();
/// ```
pub fn write_csv_with_attitude(
    w: &mut impl Write,
    samples: &[Sample],
    attitude: &[Option<Attitude>],
) -> io::Result<()> {
    write_rows(w, samples, Some(attitude))
}

fn write_rows(
    w: &mut impl Write,
    samples: &[Sample],
    attitude: Option<&[Option<Attitude>]>,
) -> io::Result<()> {
    match attitude {
        Some(_) => writeln!(w, "{}{}", CSV_HEADER.trim_end(), ATTITUDE_COLUMNS)?,
        None => w.write_all(CSV_HEADER.as_bytes())?,
    }
    for (i, s) in samples.iter().enumerate() {
        let g = s.time.as_nanos();
        write!(
            w,
            "{}.{:09},{},{:.4},{:.4},{:.4},{:.4},{:.4},{:.4},{:.4},{:.4},{:.4},{:.3},{:.3},{},{:.3},{},{},{:.1}",
            g.div_euclid(1_000_000_000),
            g.rem_euclid(1_000_000_000),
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
            u8::from(s.stationary),
            source_list(s.sources),
            s.confidence_pct,
        )?;
        match attitude.map(|a| a.get(i).copied().flatten()) {
            None => {}
            Some(None) => write!(w, ",,,,,,")?,
            Some(Some(a)) => write!(
                w,
                ",{:.4},{:.4},{:.4},{:.4},{:.4},{:.4}",
                a.roll_deg, a.pitch_deg, a.yaw_deg, a.sigma_deg[0], a.sigma_deg[1], a.sigma_deg[2]
            )?,
        }
        writeln!(w)?;
    }
    Ok(())
}

/// Writes samples as a GeoJSON FeatureCollection: one LineString of the path and one Point per
/// sample with its time, sigmas, heading, sources and confidence as properties.
pub fn write_geojson(w: &mut impl Write, traj: &Trajectory, samples: &[Sample]) -> Result<()> {
    write_features(w, traj, samples, None)
}

/// [`write_geojson`] with the vehicle's attitude per sample as the Points' properties named
/// as [`ATTITUDE_COLUMNS`] (left out where a sample has none). `attitude` holds one entry per sample.
pub fn write_geojson_with_attitude(
    w: &mut impl Write,
    traj: &Trajectory,
    samples: &[Sample],
    attitude: &[Option<Attitude>],
) -> Result<()> {
    write_features(w, traj, samples, Some(attitude))
}

fn write_features(
    w: &mut impl Write,
    traj: &Trajectory,
    samples: &[Sample],
    attitude: Option<&[Option<Attitude>]>,
) -> Result<()> {
    let io = |e: io::Error| crate::Error::Io {
        path: "trajectory.geojson".into(),
        source: e,
    };
    let mut coords = Vec::with_capacity(samples.len());
    for s in samples {
        let g = traj.crs().inverse(s.position_m)?;
        coords.push([g.lon_deg, g.lat_deg, g.height_m]);
    }
    let line: Vec<String> = coords
        .iter()
        .map(|c| format!("[{:.9},{:.9},{:.3}]", c[0], c[1], c[2]))
        .collect();
    write!(
        w,
        "{{\"type\":\"FeatureCollection\",\"features\":[{{\"type\":\"Feature\",\"properties\":{{\"crs_of_csv\":{:?},\"start_utc\":\"{}\",\"end_utc\":\"{}\"}},\"geometry\":{{\"type\":\"LineString\",\"coordinates\":[{}]}}}}",
        traj.crs().name(),
        traj.start().to_utc(),
        traj.end().to_utc(),
        line.join(",")
    )
    .map_err(io)?;
    for (i, (s, c)) in samples.iter().zip(&coords).enumerate() {
        let att = match attitude.and_then(|a| a.get(i).copied().flatten()) {
            Some(a) => format!(
                ",\"vehicle_roll_deg\":{:.4},\"vehicle_pitch_deg\":{:.4},\"vehicle_yaw_deg\":{:.4},\"sigma_vehicle_roll_deg\":{:.4},\"sigma_vehicle_pitch_deg\":{:.4},\"sigma_vehicle_yaw_deg\":{:.4}",
                a.roll_deg, a.pitch_deg, a.yaw_deg, a.sigma_deg[0], a.sigma_deg[1], a.sigma_deg[2]
            ),
            None => String::new(),
        };
        write!(
            w,
            ",\n{{\"type\":\"Feature\",\"properties\":{{\"utc\":\"{}\",\"sigma_h_m\":{:.4},\"sigma_v_m\":{:.4},\"heading_deg\":{:.3},\"heading_held\":{},\"stationary\":{},\"sources\":\"{}\",\"confidence_pct\":{:.1}{}}},\"geometry\":{{\"type\":\"Point\",\"coordinates\":[{:.9},{:.9},{:.3}]}}}}",
            s.time.to_utc(),
            s.sigma_position_m[0].hypot(s.sigma_position_m[1]),
            s.sigma_position_m[2],
            s.heading_rad.to_degrees(),
            s.heading_held,
            s.stationary,
            source_list(s.sources),
            s.confidence_pct,
            att,
            c[0],
            c[1],
            c[2]
        )
        .map_err(io)?;
    }
    writeln!(w, "]}}").map_err(io)?;
    Ok(())
}
