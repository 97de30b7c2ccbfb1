//! `lidarfuse process`: capture + GNSS logs to a georeferenced LAS/LAZ cloud.

use lidarfuse::fusion::{self, CropBox, Extrinsics, LasOptions, LasWriter, Motion, ProcessOptions};
use lidarfuse::vlp16::{self, FrameReader};

use crate::args::ProcessArgs;

/// Runs `lidarfuse process`.
pub fn run(a: &ProcessArgs) -> anyhow::Result<()> {
    let ext = a
        .output
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    if !matches!(ext.as_deref(), Some("las" | "laz")) {
        anyhow::bail!(
            "{}: the output must end in .las or .laz",
            a.output.display()
        );
    }
    if !(a.min_range >= 0.0 && a.max_range > a.min_range) {
        anyhow::bail!("--min-range must be at least 0 and below --max-range");
    }
    let started = std::time::Instant::now();
    let capture_opts = vlp16::Options::try_from(&a.capture)?;
    let estimate_opts = a.gnss.estimate_options(a.crs, false)?;
    let (logs, trajectory, report) =
        crate::cmd::trajectory::read_and_estimate(&a.gnss, &estimate_opts)?;
    let opts = ProcessOptions {
        extrinsics: Extrinsics {
            lever_arm_m: a.lever_arm,
            boresight_deg: a.boresight,
        },
        motion: if a.motion_compensation == "per-frame" {
            Motion::PerFrame
        } else {
            Motion::PerPoint
        },
        crop: (!a.no_crop).then(CropBox::default),
        range_m: [a.min_range, a.max_range],
    };
    let first = trajectory
        .knot_samples()
        .next()
        .map(|s| s.position_m)
        .unwrap_or([0.0; 3]);
    let las = LasOptions {
        wkt: trajectory.crs().wkt(),
        offset_m: first,
        file_source_id: 1,
        system_identifier: "lidarfuse mobile LiDAR".into(),
    };
    let mut reader = FrameReader::open(&a.capture.capture, &capture_opts)?;
    let mut writer = LasWriter::create(&a.output, &las)?;
    let frames = std::iter::from_fn(|| reader.next_frame().transpose());
    let r = fusion::process(frames, &trajectory, &opts, &mut writer)?;
    let summary = writer.finish()?;
    let written = write_sidecars(a, &trajectory, &logs, &report, &r, &started)?;
    for (i, log) in logs.iter().enumerate() {
        say!(
            "gnss {i}: {} ({} fixes, {} warnings)",
            log.path.display(),
            log.fixes,
            log.warning_count()
        );
    }
    say!("trajectory: {} epochs in {}", report.epochs, report.crs);
    say!(
        "frames: {} read, {} outside the trajectory; points: {} in, {} cropped, {} out of range, {} without a pose, {} written to {}",
        r.frames, r.frames_outside, r.points_in, r.cropped, r.out_of_range, r.unposed, summary.points, a.output.display()
    );
    for f in written {
        say!("wrote {}", f.display());
    }
    Ok(())
}

/// Beside the cloud: its trajectory (CSV in the cloud's CRS, GeoJSON in WGS84) and a JSON report
/// of inputs, estimate and counts. Returns the files written.
fn write_sidecars(
    a: &ProcessArgs,
    trajectory: &lidarfuse::gnss::Trajectory,
    logs: &[lidarfuse::gnss::ReadReport],
    estimate: &lidarfuse::gnss::EstimateReport,
    counts: &fusion::ProcessReport,
    started: &std::time::Instant,
) -> anyhow::Result<Vec<std::path::PathBuf>> {
    use anyhow::Context;
    use lidarfuse::gnss::export;
    use lidarfuse::output::AtomicFile;
    let stem = a.output.with_extension("");
    let name = |suffix: &str| {
        let mut s = stem.clone().into_os_string();
        s.push(suffix);
        std::path::PathBuf::from(s)
    };
    let samples = export::samples(trajectory, None);
    let (csv, geojson, report) = (
        name(".trajectory.csv"),
        name(".trajectory.geojson"),
        name(".report.json"),
    );
    let mut f = AtomicFile::create(&csv).with_context(|| format!("writing {}", csv.display()))?;
    export::write_csv(f.writer(), &samples)?;
    f.commit()?;
    let mut f =
        AtomicFile::create(&geojson).with_context(|| format!("writing {}", geojson.display()))?;
    export::write_geojson(f.writer(), trajectory, &samples)?;
    f.commit()?;
    let json = serde_json::json!({
        "capture": a.capture.capture,
        "output": a.output,
        "crs": trajectory.crs().name(),
        "gnss": logs,
        "trajectory": estimate,
        "points": counts,
        "seconds": started.elapsed().as_secs_f64(),
    });
    let mut f =
        AtomicFile::create(&report).with_context(|| format!("writing {}", report.display()))?;
    std::io::Write::write_all(f.writer(), serde_json::to_string_pretty(&json)?.as_bytes())?;
    f.commit()?;
    Ok(vec![csv, geojson, report])
}
