//! `lidarfuse decode`: sensor-frame points to CSV.

use std::io::Write;

use anyhow::Context;
use lidarfuse::output::AtomicFile;
use lidarfuse::vlp16::{self, FrameReader, Point};

use crate::args::DecodeArgs;

/// The CSV header; one row per point.
const HEADER: &str = "frame,x_m,y_m,z_m,intensity,laser_id,azimuth_deg,return_number,number_of_returns,sensor_micros,gps_time_s\n";

/// Runs `lidarfuse decode`.
pub fn run(a: &DecodeArgs) -> anyhow::Result<()> {
    let options = vlp16::Options::try_from(&a.capture)?;
    let mut reader = FrameReader::open(&a.capture.capture, &options)?;
    let (first, end) = a.frames.unwrap_or((0, u64::MAX));
    let out_err = || format!("writing {}", a.output.display());
    let mut file = AtomicFile::create(&a.output).with_context(out_err)?;
    let w = file.writer();
    w.write_all(HEADER.as_bytes()).with_context(out_err)?;
    let (mut frames, mut points) = (0u64, 0u64);
    while let Some(frame) = reader.next_frame()? {
        if frame.index >= end {
            break;
        }
        if frame.index < first {
            continue;
        }
        frames += 1;
        points += frame.points.len() as u64;
        for p in &frame.points {
            write_row(w, frame.index, p).with_context(out_err)?;
        }
    }
    file.commit().with_context(out_err)?;
    eprintln!(
        "wrote {points} points of {frames} frames to {}",
        a.output.display()
    );
    Ok(())
}

fn write_row(w: &mut impl Write, frame: u64, p: &Point) -> std::io::Result<()> {
    let ns = p.time.as_nanos();
    writeln!(
        w,
        "{frame},{:.4},{:.4},{:.4},{},{},{:.2},{},{},{},{}.{:09}",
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
