//! `lidarfuse decode`: sensor-frame points to CSV.

use std::io::Write;

use lidarfuse::fusion::writer::IntensityScale;
use lidarfuse::fusion::{LasOptions, LasWriter, OutPoint};
use lidarfuse::vlp16::{self, Point, SweepReader};

use crate::args::{DecodeArgs, Verbosity};

/// The CSV header; one row per point.
const HEADER: &str = "sweep,x_m,y_m,z_m,intensity,laser_id,azimuth_deg,return_number,number_of_returns,sensor_micros,gps_time_s\n";

/// The sensor frame as a WKT `LOCAL_CS`, for LAS output of undisplaced points.
const SENSOR_FRAME_WKT: &str = "LOCAL_CS[\"lidarfuse sensor frame (metres; Velodyne manual axes: x right, y forward, z up)\",LOCAL_DATUM[\"sensor\",0],UNIT[\"metre\",1],AXIS[\"X\",EAST],AXIS[\"Y\",NORTH],AXIS[\"Z\",UP]]";

/// Runs `lidarfuse decode`.
pub fn run(a: &DecodeArgs) -> anyhow::Result<()> {
    let started = std::time::Instant::now();
    let mut tx = lidarfuse::output::Transaction::begin(&[&a.output], &[&a.capture.capture])?;
    let options = vlp16::Options::try_from(&a.capture)?;
    let mut reader = SweepReader::open(&a.capture.capture, &options)?;
    let (first, end) = a.sweeps.unwrap_or((0, u64::MAX));
    let las = a
        .output
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("las") || e.eq_ignore_ascii_case("laz"));
    if las {
        return run_las(a, tx, &mut reader, first, end, started);
    }
    let (mut sweeps, mut points) = (0u64, 0u64);
    lidarfuse::output::fill(&mut tx, &a.output, |w| {
        w.write_all(HEADER.as_bytes())?;
        each_sweep(&mut reader, first, end, a.say, |sweep| {
            sweeps += 1;
            points += sweep.points.len() as u64;
            for p in &sweep.points {
                write_row(w, sweep.index, p)?;
            }
            Ok(())
        })
    })?;
    tx.commit()?;
    finished(a, &reader, points, sweeps, started);
    Ok(())
}

/// Writes the chosen sweeps as LAS/LAZ in the sensor frame: `sweep` = the sweep's index,
/// `vertical_angle_deg` = the laser's elevation (the model's table, or the return's own
/// elevation for a laser the table lacks).
fn run_las(
    a: &DecodeArgs,
    mut tx: lidarfuse::output::Transaction,
    reader: &mut SweepReader<'_>,
    first: u64,
    end: u64,
    started: std::time::Instant,
) -> anyhow::Result<()> {
    let opts = LasOptions {
        wkt: SENSOR_FRAME_WKT.to_string(),
        offset_m: [0.0; 3],
        file_source_id: 0,
        system_identifier: "Velodyne capture, sensor frame".into(),
        intensity: if a.raw_intensity {
            IntensityScale::Raw
        } else {
            IntensityScale::Full16
        },
        vlrs: Vec::new(),
    };
    let vertical = reader.detection().model.vertical_deg().to_vec();
    let mut w = LasWriter::staged(&mut tx, &a.output, &opts)?;
    let mut sweeps = 0u64;
    each_sweep(reader, first, end, a.say, |sweep| {
        sweeps += 1;
        for p in &sweep.points {
            let (x, y, z) = (f64::from(p.x_m), f64::from(p.y_m), f64::from(p.z_m));
            w.write(&OutPoint {
                xyz_m: [x, y, z],
                time: p.time,
                intensity: p.intensity,
                return_number: p.ret.number(),
                number_of_returns: p.ret.count(),
                laser_id: p.laser_id,
                vertical_angle_deg: match vertical.get(usize::from(p.laser_id)) {
                    Some(&d) => d as f32,
                    None => z.atan2(x.hypot(y)).to_degrees() as f32,
                },
                sweep: sweep.index,
                classification: 0,
            })?;
        }
        Ok(())
    })?;
    let s = w.finish()?;
    tx.commit()?;
    finished(a, reader, s.points, sweeps, started);
    Ok(())
}

/// Says what was written and what decoding skipped or lost (not with `-q`), and with `-v` how
/// long it took.
fn finished(
    a: &DecodeArgs,
    reader: &SweepReader<'_>,
    points: u64,
    sweeps: u64,
    started: std::time::Instant,
) {
    if a.say.quiet {
        return;
    }
    eprintln!(
        "wrote {points} points of {sweeps} sweeps to {}",
        a.output.display()
    );
    let losses = reader.stats().losses();
    if !losses.is_empty() {
        eprintln!(
            "lidarfuse: warning: {}: skipped or lost: {}",
            a.capture.capture.display(),
            losses.join(", ")
        );
    }
    if a.say.verbose {
        eprintln!("{:.2} s", started.elapsed().as_secs_f64());
    }
}

/// Calls `each` on the sweeps with index in `first..end`, in order, stopping at `end`; a
/// person watching sees the sweeps and points so far.
fn each_sweep(
    reader: &mut SweepReader<'_>,
    first: u64,
    end: u64,
    say: Verbosity,
    mut each: impl FnMut(&vlp16::Sweep) -> anyhow::Result<()>,
) -> anyhow::Result<()> {
    let spinner = crate::progress::spinner(crate::progress::shown(say), "decoding");
    let mut points = 0u64;
    while let Some(sweep) = reader.next_sweep()? {
        if sweep.index >= end {
            break;
        }
        if sweep.index >= first {
            each(&sweep)?;
            points += sweep.points.len() as u64;
            if let Some(s) = &spinner {
                s.set_message(format!("decoding: sweep {}, {points} points", sweep.index));
            }
        }
    }
    if let Some(s) = spinner {
        s.finish_and_clear();
    }
    Ok(())
}

fn write_row(w: &mut impl Write, sweep: u64, p: &Point) -> std::io::Result<()> {
    let ns = p.time.as_nanos();
    writeln!(
        w,
        "{sweep},{:.4},{:.4},{:.4},{},{},{:.2},{},{},{},{}.{:09}",
        p.x_m,
        p.y_m,
        p.z_m,
        p.intensity,
        p.laser_id,
        f64::from(p.azimuth_cdeg) / 100.0,
        p.ret.number(),
        p.ret.count(),
        p.sensor_micros.0,
        ns.div_euclid(1_000_000_000),
        ns.rem_euclid(1_000_000_000)
    )
}
