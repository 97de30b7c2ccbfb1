//! The files `process` writes beside the cloud: the trajectory (CSV, GeoJSON, SBET), the
//! poses CSV, the top view, the report page and the JSON report; and the check that they do
//! not belong to another cloud.

use std::path::{Path, PathBuf};
use std::time::Instant;

use lidarfuse::fusion;
use lidarfuse::gnss;

use super::{Job, Outcome};

/// Beside the cloud: its trajectory (CSV in the cloud's CRS, GeoJSON in WGS84, SBET) and a JSON report
/// of inputs, time sync, estimate, effective config, stages and counts. Returns the files.
pub(super) fn write_sidecars(
    job: &Job,
    o: &Outcome,
    fixes: &[Vec<gnss::Fix>],
    started: &Instant,
    tx: &mut lidarfuse::output::Transaction,
) -> anyhow::Result<Vec<PathBuf>> {
    let trajectory = &o.run.trajectory;
    let poses = o.run.poses.as_ref().map(|(track, _)| track);
    use gnss::export;
    use lidarfuse::output::fill;
    let samples = export::samples(trajectory, None);
    let [csv, geojson, sbet, poses_csv, report, picture, page] = sidecar_paths(&job.output);
    // With the estimator, each sample also carries the vehicle's roll, pitch and yaw.
    let attitude: Option<Vec<_>> =
        poses.map(|track| samples.iter().map(|s| track.attitude_at(s.time)).collect());
    let states = gnss::RtkStates::new(fixes.iter().flatten());
    let names = crate::cmd::trajectory::log_names(&job.gnss);
    let extras = export::Extras {
        attitude: attitude.as_deref(),
        states: Some(&states),
        source_names: &names,
    };
    fill(tx, &csv, |w| Ok(export::write_csv(w, &samples, &extras)?))?;
    fill(tx, &geojson, |w| {
        Ok(export::write_geojson(w, trajectory, &samples, &extras)?)
    })?;
    fill(tx, &sbet, |w| {
        Ok(export::write_sbet(
            w,
            trajectory,
            &samples,
            attitude.as_deref(),
        )?)
    })?;
    let mut files = vec![csv.clone(), geojson.clone(), sbet.clone()];
    match poses {
        Some(track) => {
            fill(tx, &poses_csv, |w| Ok(track.write_csv(w)?))?;
            files.push(poses_csv);
        }
        None if job.config.pose.estimator => tx.discard(&poses_csv)?,
        None => {}
    }
    // The pictures and the page sample the trajectory evenly (its knots are the fixes' epochs
    // and leave a dropout empty).
    let even = export::samples(trajectory, Some(PAGE_RATE_HZ));
    let track: Vec<([f64; 3], gnss::RtkState)> = even
        .iter()
        .map(|s| (s.position_m, states.at(s.time)))
        .collect();
    // The top view with the track over it, then the side view.
    let mut pngs = Vec::new();
    for (i, pic) in o.run.las.pictures.iter().enumerate() {
        let mut bytes = Vec::new();
        pic.write_png(&mut bytes, if i == 0 { &track } else { &[] })?;
        pngs.push(bytes);
    }
    match pngs.first() {
        Some(top) => {
            fill(tx, &picture, |w| Ok(std::io::Write::write_all(w, top)?))?;
            files.push(picture);
        }
        None if job.config.output.pictures => tx.discard(&picture)?,
        None => {}
    }
    let html = crate::page::html(&crate::page::Page {
        title: &job.output.file_name().unwrap_or_default().to_string_lossy(),
        verdict: &o.run.verdict,
        figures: figures(job, o),
        samples: &even,
        states: &states,
        top_png: pngs.first().map_or(&[][..], Vec::as_slice),
        side_png: pngs.get(1).map_or(&[][..], Vec::as_slice),
        stages: &o.run.report.stages,
        warnings: warnings(o),
    });
    fill(tx, &page, |w| {
        Ok(std::io::Write::write_all(w, html.as_bytes())?)
    })?;
    files.push(page);
    let las = &o.run.las;
    let classes: serde_json::Map<_, _> = las
        .by_class
        .iter()
        .enumerate()
        .filter(|(_, &n)| n > 0)
        .map(|(c, &n)| (c.to_string(), serde_json::json!(n)))
        .collect();
    let json = serde_json::json!({
        "capture_file": job.capture,
        "output": job.output,
        "crs": trajectory.crs().name(),
        "gnss": o.logs,
        "trajectory": o.run.estimate,
        "gnss_fusion": match job.estimate.fusion {
            gnss::FusionMode::Select => "select",
            _ => "fuse",
        },
        "poses": o.run.poses.as_ref().map(|(_, report)| report),
        "time_sync": o.run.time_sync,
        "capture": o.run.capture,
        "detection": o.run.detection,
        "config": job.config,
        "points": o.run.report,
        "cloud": {
            "points": las.points,
            "min_m": las.min_m,
            "max_m": las.max_m,
            "by_class": classes,
            "heights": trajectory.crs().heights(),
            "copc": las.copc,
        },
        "verdict": o.run.verdict,
        "seconds": started.elapsed().as_secs_f64(),
        "seconds_by_phase": o.phases.iter().map(|(k, v)| (k.to_string(), serde_json::json!(v))).collect::<serde_json::Map<_, _>>(),
    });
    let text = serde_json::to_string_pretty(&json)?;
    fill(tx, &report, |w| {
        Ok(std::io::Write::write_all(w, text.as_bytes())?)
    })?;
    files.push(report);
    Ok(files)
}

/// Refuses to replace sidecars that belong to another cloud still beside them: `x.las`,
/// `x.laz` and `x.copc.laz` share `x.report.json` and the trajectory files, and a run of one would leave the
/// other described by its report.
pub(super) fn refuse_foreign_sidecars(output: &Path, report: &Path) -> anyhow::Result<()> {
    let Ok(text) = crate::cmd::read_text(report) else {
        return Ok(());
    };
    let Ok(json) = serde_json::from_str::<serde_json::Value>(&text) else {
        return Ok(());
    };
    let Some(owner) = json["output"].as_str().map(PathBuf::from) else {
        return Ok(());
    };
    let owner_here = output.with_file_name(owner.file_name().unwrap_or_default());
    if owner_here.file_name() != output.file_name() && owner_here.exists() {
        anyhow::bail!(
            "{}: belongs to {}, which is still there; this run's sidecars would replace its own. Remove them or give another output name",
            report.display(),
            owner_here.display()
        );
    }
    Ok(())
}

/// Trajectory samples per second on the pictures and the page.
const PAGE_RATE_HZ: f64 = 2.0;

/// The report page's figures.
fn figures(job: &Job, o: &Outcome) -> Vec<(String, String)> {
    let r = &o.run.report;
    let las = &o.run.las;
    let ts = &o.run.time_sync;
    let mut f = vec![
        ("capture".into(), job.capture.display().to_string()),
        (
            "GNSS logs".into(),
            crate::cmd::trajectory::log_names(&job.gnss).join(", "),
        ),
        ("CRS".into(), o.run.trajectory.crs().name()),
        (
            "time".into(),
            format!(
                "{} .. {} UTC",
                ts.capture_start_utc.as_deref().unwrap_or("?"),
                ts.capture_end_utc.as_deref().unwrap_or("?")
            ),
        ),
        ("LiDAR time from".into(), ts.lidar_time_source.clone()),
        ("sweeps read".into(), r.frames.to_string()),
        (
            "points in / written".into(),
            format!("{} / {}", r.points_in, r.written),
        ),
        (
            "classes".into(),
            format!(
                "ground (2) {}, noise (7) {}, unclassified (0) {}",
                las.by_class[2], las.by_class[7], las.by_class[0]
            ),
        ),
        (
            "seconds".into(),
            o.phases
                .iter()
                .map(|(k, v)| format!("{k} {v:.1}"))
                .collect::<Vec<_>>()
                .join(", "),
        ),
    ];
    if let Some(m) = r.consistency.misalignment_median_m {
        f.push((
            "self-consistency".into(),
            format!(
                "sweeps misaligned by median {m:.3} m; {} of {} 5 s spans flagged",
                r.consistency.flagged_spans,
                r.consistency.spans.len()
            ),
        ));
    }
    f
}

/// The report page's warnings: the logs', the capture's losses and the flagged spans.
fn warnings(o: &Outcome) -> Vec<String> {
    let mut w: Vec<String> = o.logs.iter().flat_map(|l| l.messages.clone()).collect();
    let losses = o.run.capture.losses();
    if !losses.is_empty() {
        w.push(format!("capture: skipped or lost: {}", losses.join(", ")));
    }
    if let Some(note) = o.run.detection.sensors_note() {
        w.push(format!("capture: {note}"));
    }
    for s in o.run.report.consistency.spans.iter().filter(|s| s.flagged) {
        let t = lidarfuse::timebase::GpsTime::from_nanos(s.start_gps_s * 1_000_000_000);
        w.push(format!(
            "self-consistency: the 5 s from {} misaligned beyond {} m",
            t.to_utc(),
            fusion::report::FLAG_MISALIGNED_M
        ));
    }
    w
}

/// The files written beside `output`: the trajectory CSV, GeoJSON and SBET, the poses CSV,
/// the report, the top view and the report page ([`sidecar`]).
pub(super) fn sidecar_paths(output: &Path) -> [PathBuf; 7] {
    [
        ".trajectory.csv",
        ".trajectory.geojson",
        ".trajectory.sbet",
        ".poses.csv",
        ".report.json",
        ".png",
        ".report.html",
    ]
    .map(|suffix| sidecar(output, suffix))
}

/// `cloud.laz` (or `cloud.copc.laz`) + `.report.json` = `cloud.report.json`.
pub(super) fn sidecar(output: &Path, suffix: &str) -> PathBuf {
    let mut stem = output.with_extension("");
    if lidarfuse::fusion::writer::is_copc(output) {
        stem = stem.with_extension("");
    }
    let mut s = stem.into_os_string();
    s.push(suffix);
    PathBuf::from(s)
}
