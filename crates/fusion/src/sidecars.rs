//! The files [`crate::georeference()`] writes beside the cloud: the trajectory (CSV in the
//! cloud's CRS, GeoJSON in WGS84, SBET), the poses CSV (and TUM and KITTI files where asked),
//! the top view, the report page and the JSON report; and the check that the ones already
//! there do not belong to another cloud.

use std::io::Write;
use std::path::{Path, PathBuf};

use gnss::export;

use crate::run::{Georeferenced, Inputs};
use crate::{Error, Result};

/// Trajectory samples per second on the pictures and the page.
const PAGE_RATE_HZ: f64 = 2.0;

/// The files beside `output`: the trajectory CSV, GeoJSON and SBET, the poses CSV, TUM,
/// KITTI and KITTI's times, the report, the top view and the report page (`cloud.laz` or
/// `cloud.copc.laz` + `.report.json` = `cloud.report.json`).
pub(crate) fn paths(output: &Path) -> Sidecars {
    let [trajectory_csv, geojson, sbet, poses_csv, tum, kitti, kitti_times, report, picture, page] =
        [
            ".trajectory.csv",
            ".trajectory.geojson",
            ".trajectory.sbet",
            ".poses.csv",
            ".poses.tum",
            ".poses.kitti",
            ".poses.times",
            ".report.json",
            ".png",
            ".report.html",
        ]
        .map(|suffix| {
            let mut stem = output.with_extension("");
            if crate::writer::is_copc(output) {
                stem = stem.with_extension("");
            }
            let mut s = stem.into_os_string();
            s.push(suffix);
            PathBuf::from(s)
        });
    Sidecars {
        trajectory_csv,
        geojson,
        sbet,
        poses_csv,
        tum,
        kitti,
        kitti_times,
        report,
        picture,
        page,
    }
}

/// The paths of the files beside one cloud.
pub(crate) struct Sidecars {
    pub trajectory_csv: PathBuf,
    pub geojson: PathBuf,
    pub sbet: PathBuf,
    /// Only with the estimator.
    pub poses_csv: PathBuf,
    /// Only where asked (`output.tum`).
    pub tum: PathBuf,
    /// Only where asked (`output.kitti`), with `kitti_times`.
    pub kitti: PathBuf,
    pub kitti_times: PathBuf,
    pub report: PathBuf,
    /// Only with the pictures.
    pub picture: PathBuf,
    pub page: PathBuf,
}

impl Sidecars {
    /// The ones a run with `inputs` writes, in the order above.
    pub(crate) fn written(&self, inputs: &Inputs<'_>) -> Vec<&Path> {
        let c = inputs.config;
        [
            Some(&self.trajectory_csv),
            Some(&self.geojson),
            Some(&self.sbet),
            c.pose.estimator.then_some(&self.poses_csv),
            c.output.tum.then_some(&self.tum),
            c.output.kitti.then_some(&self.kitti),
            c.output.kitti.then_some(&self.kitti_times),
            Some(&self.report),
            c.output.pictures.then_some(&self.picture),
            Some(&self.page),
        ]
        .into_iter()
        .flatten()
        .map(PathBuf::as_path)
        .collect()
    }
}

/// Refuses to replace sidecars that belong to another cloud still beside them: `x.las`,
/// `x.laz` and `x.copc.laz` share `x.report.json` and the trajectory files, and a run of one
/// would leave the other described by its report.
pub(crate) fn refuse_foreign(output: &Path, report: &Path) -> Result<()> {
    let Ok(text) = std::fs::read_to_string(report) else {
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
        return Err(Error::Output {
            path: report.to_path_buf(),
            message: format!(
                "belongs to {}, which is still there; this run's sidecars would replace its own. Remove them or give another output name",
                owner_here.display()
            ),
        });
    }
    Ok(())
}

/// The LiDAR's poses for the TUM and KITTI files: the estimator's, one per sweep; without
/// it, the seed's (the trajectory, the track attitude, no ground tilt) at each of the
/// trajectory's knots.
fn sensor_poses(inputs: &Inputs<'_>, run: &Georeferenced) -> Vec<export::SensorPose> {
    if let Some((track, _)) = &run.poses {
        return track.sensor_poses();
    }
    let trajectory = &run.trajectory;
    let opts = inputs.config.pose_options();
    let placer = crate::place::Placer::new(trajectory, &opts, &[], None);
    let mut cursor = trajectory.cursor();
    trajectory
        .knot_samples()
        .filter_map(|s| {
            let pose = placer.prior_pose(&mut cursor, s.time, None)?;
            Some(export::SensorPose {
                time: s.time,
                origin_m: pose.origin_m,
                axes: pose.axes(),
            })
        })
        .collect()
}

/// A write error of `path`.
fn io(path: &Path, e: impl std::fmt::Display) -> Error {
    Error::Output {
        path: path.to_path_buf(),
        message: format!("writing: {e}"),
    }
}

/// Writes every sidecar of `run` into `tx`; returns the files written. `seconds` is the run's
/// wall-clock time so far (the JSON report's `seconds`).
pub(crate) fn write(
    inputs: &Inputs<'_>,
    run: &Georeferenced,
    seconds: f64,
    tx: &mut outputs::Transaction,
) -> Result<Vec<PathBuf>> {
    let paths = paths(inputs.output);
    let trajectory = &run.trajectory;
    let poses = run.poses.as_ref().map(|(track, _)| track);
    let samples = export::samples(trajectory, None);
    // With the estimator, each sample also carries the vehicle's roll, pitch and yaw.
    let attitude: Option<Vec<_>> =
        poses.map(|track| samples.iter().map(|s| track.attitude_at(s.time)).collect());
    let states = gnss::RtkStates::new(inputs.logs.fixes.iter().flatten());
    let names = inputs.logs.names();
    // Each sample with the verdict of its second, as report.json and the page give it.
    let grades: Vec<Option<export::Grade>> = samples
        .iter()
        .map(|s| {
            run.verdict.second_of(s.time).map(|v| export::Grade {
                point_sigma_m: v.point_sigma_m,
                grade: v.not.map_or("survey", |r| r.name()),
            })
        })
        .collect();
    let extras = export::Extras {
        attitude: attitude.as_deref(),
        states: Some(&states),
        source_names: &names,
        grades: Some(&grades),
    };
    let p = &paths;
    tx.fill(&p.trajectory_csv, |w| {
        export::write_csv(w, &samples, &extras).map_err(|e| io(&p.trajectory_csv, e))
    })?;
    tx.fill(&p.geojson, |w| {
        export::write_geojson(w, trajectory, &samples, &extras)
            .map_err(|e| Error::from(e.in_file(&p.geojson)))
    })?;
    tx.fill(&p.sbet, |w| {
        export::write_sbet(w, trajectory, &samples, attitude.as_deref())
            .map_err(|e| Error::from(e.in_file(&p.sbet)))
    })?;
    let mut files = vec![p.trajectory_csv.clone(), p.geojson.clone(), p.sbet.clone()];
    if let Some(track) = poses {
        tx.fill(&p.poses_csv, |w| {
            track.write_csv(w).map_err(|e| io(&p.poses_csv, e))
        })?;
        files.push(p.poses_csv.clone());
    }
    let out = &inputs.config.output;
    if out.tum || out.kitti {
        type Writer = fn(&mut dyn Write, &[export::SensorPose]) -> std::io::Result<()>;
        let poses = sensor_poses(inputs, run);
        let mut fill = |path: &Path, f: Writer| {
            tx.fill(path, |w| f(w, &poses).map_err(|e| io(path, e)))?;
            files.push(path.to_path_buf());
            Ok::<(), Error>(())
        };
        if out.tum {
            fill(&p.tum, |w, poses| export::write_tum(w, poses))?;
        }
        if out.kitti {
            fill(&p.kitti, |w, poses| export::write_kitti(w, poses))?;
            fill(&p.kitti_times, |w, poses| export::write_times(w, poses))?;
        }
    }
    // The pictures and the page sample the trajectory evenly (its knots are the fixes' epochs
    // and leave a dropout empty).
    let even = export::samples(trajectory, Some(PAGE_RATE_HZ));
    let track: Vec<([f64; 3], gnss::RtkState)> = even
        .iter()
        .map(|s| (s.position_m, states.at(s.time)))
        .collect();
    // The top view with the track over it, then the side view; each with the CRS and the
    // time the LiDAR spans on the trajectory.
    let caption = crate::render::Caption {
        crs: trajectory.crs().name(),
        time: crate::render::Caption::span(trajectory.start(), trajectory.end()),
    };
    let mut pngs = Vec::new();
    for (i, pic) in run.las.pictures.iter().enumerate() {
        let mut bytes = Vec::new();
        pic.write_png(
            &mut bytes,
            if i == 0 { &track } else { &[] },
            Some(&caption),
        )
        .map_err(|e| io(&p.picture, e))?;
        pngs.push(bytes);
    }
    if let Some(top) = pngs.first() {
        tx.fill(&p.picture, |w| {
            w.write_all(top).map_err(|e| io(&p.picture, e))
        })?;
        files.push(p.picture.clone());
    }
    let crs = trajectory.crs().name();
    let html = crate::page::html(&crate::page::Page {
        title: &inputs
            .output
            .file_name()
            .unwrap_or_default()
            .to_string_lossy(),
        verdict: &run.verdict,
        figures: figures(inputs, run, &names),
        samples: &even,
        states: &states,
        top_png: pngs.first().map_or(&[][..], Vec::as_slice),
        side_png: pngs.get(1).map_or(&[][..], Vec::as_slice),
        view3d: run.las.sample.as_ref().map(|sample| {
            let context = crate::view3d::Context {
                track: &track,
                states: &states,
                verdict: &run.verdict,
                crs: &crs,
                state_rgb: gnss::RtkState::ALL.map(crate::page::state_rgb),
            };
            (sample, context)
        }),
        stages: &run.report.stages,
        warnings: warnings(inputs, run),
    });
    tx.fill(&p.page, |w| {
        w.write_all(html.as_bytes()).map_err(|e| io(&p.page, e))
    })?;
    files.push(p.page.clone());
    let text = serde_json::to_string_pretty(&report_json(inputs, run, seconds))
        .map_err(|e| io(&p.report, e))?;
    tx.fill(&p.report, |w| {
        w.write_all(text.as_bytes()).map_err(|e| io(&p.report, e))
    })?;
    files.push(p.report.clone());
    // Staged but not written (the estimator gave no poses, the run drew no picture): the
    // temporary goes, and a file of that name from an earlier run stays as it is.
    for staged in p.written(inputs) {
        if !files.iter().any(|f| f == staged) {
            tx.discard(staged)?;
        }
    }
    Ok(files)
}

/// The JSON report: inputs, time sync, estimate, effective config, stages, counts and times.
fn report_json(inputs: &Inputs<'_>, run: &Georeferenced, seconds: f64) -> serde_json::Value {
    let las = &run.las;
    let trajectory = &run.trajectory;
    let lost = run.lost();
    let classes: serde_json::Map<_, _> = las
        .by_class
        .iter()
        .enumerate()
        .filter(|(_, &n)| n > 0)
        .map(|(c, &n)| (c.to_string(), serde_json::json!(n)))
        .collect();
    let phases: serde_json::Map<_, _> = run
        .phases
        .iter()
        .map(|(k, v)| (k.to_string(), serde_json::json!(v)))
        .collect();
    serde_json::json!({
        "capture_file": inputs.capture,
        "output": inputs.output,
        "crs": trajectory.crs().name(),
        "gnss": inputs.logs.reports,
        "trajectory": run.estimate,
        "gnss_fusion": match inputs.estimate.fusion {
            gnss::FusionMode::Select => "select",
            _ => "fuse",
        },
        "poses": run.poses.as_ref().map(|(_, report)| report),
        "time_sync": run.time_sync,
        "capture": run.capture,
        "detection": run.detection,
        "config": inputs.config,
        "points": run.report,
        "lost": {
            "points": lost.points,
            "of": lost.of,
            "share": lost.share(),
            "reasons": lost.reasons,
        },
        "cloud": {
            "points": las.points,
            "min_m": las.min_m,
            "max_m": las.max_m,
            "by_class": classes,
            "heights": trajectory.crs().heights(),
            "copc": las.copc,
        },
        "verdict": run.verdict,
        "seconds": seconds,
        "seconds_by_phase": phases,
    })
}

/// The report page's figures.
fn figures(
    inputs: &Inputs<'_>,
    run: &Georeferenced,
    log_names: &[String],
) -> Vec<(String, String)> {
    let r = &run.report;
    let las = &run.las;
    let ts = &run.time_sync;
    let mut f = vec![
        ("capture".into(), inputs.capture.display().to_string()),
        ("GNSS logs".into(), log_names.join(", ")),
        ("CRS".into(), run.trajectory.crs().name()),
        (
            "time".into(),
            format!(
                "{} .. {} UTC",
                ts.capture_start_utc.as_deref().unwrap_or("?"),
                ts.capture_end_utc.as_deref().unwrap_or("?")
            ),
        ),
        ("LiDAR time from".into(), ts.lidar_time_source.clone()),
        ("sweeps read".into(), r.sweeps.to_string()),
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
            run.phases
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
    if let Some((_, p)) = &run.poses {
        let weak = p.weak_shares_text();
        if !weak.is_empty() {
            f.push((
                "scene".into(),
                format!(
                    "axes the odometry left to the GNSS and the motion (share of registered sweeps): {}; {} 5 s spans",
                    weak,
                    p.weak_spans.len()
                ),
            ));
        }
        if p.loops_tried > 0 {
            f.push((
                "loops".into(),
                format!(
                    "{} sweeps registered on a pass {} s or more before; {} tie the passes in the estimator, {} left out (they contradicted the chain)",
                    p.loops_tried,
                    crate::loops::MIN_APART_S,
                    p.loops,
                    p.loops_rejected
                ),
            ));
        }
    }
    let v = &r.revisits;
    if let Some(m) = v.median_m {
        f.push((
            "revisits".into(),
            format!(
                "{} groups compared with a pass {} s or more before, misaligned by median {m:.3} m; {} of {} 5 s spans flagged",
                v.compared,
                crate::revisit::MIN_APART_S,
                v.flagged_spans,
                v.spans.len()
            ),
        ));
    }
    f
}

/// The report page's warnings: the logs', the capture's losses and the flagged spans.
fn warnings(inputs: &Inputs<'_>, run: &Georeferenced) -> Vec<String> {
    let mut w: Vec<String> = inputs
        .logs
        .reports
        .iter()
        .flat_map(|l| l.messages.clone())
        .collect();
    let losses = run.capture.losses();
    if !losses.is_empty() {
        w.push(format!("capture: skipped or lost: {}", losses.join(", ")));
    }
    if let Some(note) = run.detection.sensors_note() {
        w.push(format!("capture: {note}"));
    }
    for s in run.report.consistency.spans.iter().filter(|s| s.flagged) {
        let t = timebase::GpsTime::from_seconds(s.start_gps_s);
        w.push(format!(
            "self-consistency: the 5 s from {} misaligned beyond {} m",
            t.to_utc(),
            crate::consistency::FLAG_MISALIGNED_M
        ));
    }
    for s in run.report.revisits.spans.iter().filter(|s| s.flagged) {
        let at = |g: i64| timebase::GpsTime::from_seconds(g).to_utc();
        w.push(format!(
            "revisit: the 5 s from {} disagree with the pass at {} by {:.3} m",
            at(s.start_gps_s),
            at(s.earlier_gps_s[0]),
            s.misalignment_m
        ));
    }
    w
}
