//! Writing a trajectory: CSV in its CRS, or GeoJSON (WGS84 longitude/latitude, RFC 7946).

use std::io::{self, Write};

use crate::trajectory::{Sample, Trajectory};
use crate::Result;

/// CSV header of [`write_csv`]: GPS seconds (since 1980-01-06), UTC, CRS metres, sigmas, motion.
pub const CSV_HEADER: &str = "gps_time_s,utc,x_m,y_m,z_m,sigma_x_m,sigma_y_m,sigma_z_m,vx_mps,vy_mps,vz_mps,heading_deg,sigma_heading_deg,heading_held,pitch_deg,stationary,sources,confidence_pct\n";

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
    w.write_all(CSV_HEADER.as_bytes())?;
    for s in samples {
        let g = s.time.as_nanos();
        writeln!(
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
    }
    Ok(())
}

/// Writes samples as a GeoJSON FeatureCollection: one LineString of the path and one Point per
/// sample with its time, sigmas, heading, sources and confidence as properties.
pub fn write_geojson(w: &mut impl Write, traj: &Trajectory, samples: &[Sample]) -> Result<()> {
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
    for (s, c) in samples.iter().zip(&coords) {
        write!(
            w,
            ",\n{{\"type\":\"Feature\",\"properties\":{{\"utc\":\"{}\",\"sigma_h_m\":{:.4},\"sigma_v_m\":{:.4},\"heading_deg\":{:.3},\"heading_held\":{},\"stationary\":{},\"sources\":\"{}\",\"confidence_pct\":{:.1}}},\"geometry\":{{\"type\":\"Point\",\"coordinates\":[{:.9},{:.9},{:.3}]}}}}",
            s.time.to_utc(),
            s.sigma_position_m[0].hypot(s.sigma_position_m[1]),
            s.sigma_position_m[2],
            s.heading_rad.to_degrees(),
            s.heading_held,
            s.stationary,
            source_list(s.sources),
            s.confidence_pct,
            c[0],
            c[1],
            c[2]
        )
        .map_err(io)?;
    }
    writeln!(w, "]}}").map_err(io)?;
    Ok(())
}
