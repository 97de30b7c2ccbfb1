//! `lidarfuse process`: capture + GNSS logs to a georeferenced LAS/LAZ cloud, with its
//! trajectory and a JSON report beside it.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::Context;
use lidarfuse::fusion::config::{AttitudeSource, Motion};
use lidarfuse::fusion::stages::range::RangeOptions;
use lidarfuse::fusion::stages::StageConfig;
use lidarfuse::fusion::{self, PipelineConfig};
use lidarfuse::gnss;
use lidarfuse::vlp16;

use crate::args::ProcessArgs;

/// Everything a run needs, decided from the flags (defaults < config file or `--thesis` <
/// flags).
pub struct Job {
    /// The capture.
    pub capture: PathBuf,
    /// How to read it.
    pub capture_opts: vlp16::Options,
    /// The GNSS flags (logs and how to read them).
    pub gnss: crate::args::GnssArgs,
    /// The trajectory estimate's settings.
    pub estimate: gnss::EstimateOptions,
    /// The pipeline.
    pub config: PipelineConfig,
    /// The cloud.
    pub output: PathBuf,
    /// Progress bar on standard error.
    pub progress: bool,
}

/// What a run produced.
pub struct Outcome {
    /// What the library's flow did ([`fusion::georeference::georeference`]).
    pub run: fusion::georeference::Georeferenced,
    /// The GNSS logs read.
    pub logs: Vec<gnss::ReadReport>,
    /// Files written beside the cloud.
    pub sidecars: Vec<PathBuf>,
    /// Wall-clock seconds of the whole run.
    pub seconds: f64,
    /// Wall-clock seconds of each phase, in order: the logs read, then the flow's own (see
    /// [`fusion::georeference::Georeferenced::phases`]), then the sidecars (the JSON report,
    /// written during that last one, lists the others).
    pub phases: Vec<(&'static str, f64)>,
}

/// Runs `lidarfuse process`.
pub fn run(a: &ProcessArgs) -> anyhow::Result<()> {
    let job = job(a)?;
    if let Some(n) = a.threads {
        // One global pool; the output does not depend on its size.
        rayon::ThreadPoolBuilder::new()
            .num_threads(n.max(1))
            .build_global()
            .context("starting the worker threads")?;
    }
    let out = execute(&job)?;
    if !a.quiet {
        summarise(&job, &out, a.verbose);
    }
    Ok(())
}

/// The flags made into a [`Job`].
fn job(a: &ProcessArgs) -> anyhow::Result<Job> {
    let ext = a
        .output
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    if !matches!(ext.as_deref(), Some("las" | "laz")) {
        anyhow::bail!(
            "{}: the output must end in .las, .laz or .copc.laz",
            a.output.display()
        );
    }
    let mut config = match (&a.config, a.thesis) {
        (Some(path), _) => {
            let text = crate::cmd::read_text(path)?;
            PipelineConfig::from_toml(&text, path)?
        }
        (None, true) => PipelineConfig::thesis(),
        (None, false) => PipelineConfig::default(),
    };
    if let Some(s) = a.lidar_time_offset {
        config.time.lidar_offset_s = s;
    }
    if let Some(m) = &a.motion_compensation {
        config.pose.motion = if m == "per-frame" {
            Motion::PerFrame
        } else {
            Motion::PerPoint
        };
    }
    if let Some(v) = &a.attitude {
        config.pose.attitude = match v.as_str() {
            "velocity" => AttitudeSource::Velocity,
            "latest-fix" => AttitudeSource::LatestFix,
            _ => AttitudeSource::Track,
        };
    }
    if let Some(l) = a.lever_arm {
        config.pose.lever_arm_m = l;
    }
    if let Some(b) = a.boresight {
        config.pose.boresight_deg = b;
    }
    if a.no_level {
        config.pose.level = false;
    }
    if a.no_estimator {
        config.pose.estimator = false;
    }
    if a.no_crop {
        config.stage.retain(|s| !matches!(s, StageConfig::Crop(_)));
    }
    if a.raw_intensity {
        config.output.intensity = fusion::writer::IntensityScale::Raw;
    }
    if a.no_ground_class {
        config.output.classify_ground = false;
    }
    if a.no_pictures {
        config.output.pictures = false;
    }
    if a.min_range.is_some() || a.max_range.is_some() {
        // The flags set the first range stage, or add one at the front.
        let idx = config
            .stage
            .iter()
            .position(|s| matches!(s, StageConfig::Range(_)));
        let mut r = match idx.map(|i| &config.stage[i]) {
            Some(StageConfig::Range(r)) => *r,
            _ => RangeOptions::default(),
        };
        r.min_m = a.min_range.unwrap_or(r.min_m);
        r.max_m = a.max_range.unwrap_or(r.max_m);
        match idx {
            Some(i) => config.stage[i] = StageConfig::Range(r),
            None => config.stage.insert(0, StageConfig::Range(r)),
        }
    }
    let mut estimate = a.gnss.estimate_options(a.crs, false)?;
    if a.thesis {
        // olp chose, per second, the source with the best accuracy instead of fusing.
        estimate.fusion = gnss::FusionMode::Select;
    }
    let mut gnss = a.gnss.clone();
    if gnss.gnss.is_empty() {
        // A ROS recording carries its GNSS topic beside the LiDAR's.
        if lidarfuse::bags::probe(&a.capture.capture).is_none() {
            anyhow::bail!(
                "{}: give the GNSS log with --gnss FILE (only a ROS recording carries its own GNSS topic)",
                a.capture.capture.display()
            );
        }
        gnss.gnss.push(a.capture.capture.clone());
    }
    Ok(Job {
        capture: a.capture.capture.clone(),
        capture_opts: vlp16::Options::try_from(&a.capture)?,
        gnss,
        estimate,
        config,
        output: a.output.clone(),
        // A bar only for a person watching: not with -q, not into a file or pipe.
        progress: !a.quiet && std::io::stderr().is_terminal(),
    })
}

/// Reads the logs, estimates the trajectory, runs the pipeline and writes the cloud and its
/// Runs `lidarfuse process`: reads the logs, runs the library's flow, writes the sidecars.
pub fn execute(job: &Job) -> anyhow::Result<Outcome> {
    let started = Instant::now();
    let sidecars = sidecar_paths(&job.output);
    // The poses CSV comes from the estimator alone.
    let outputs: Vec<&Path> = std::iter::once(job.output.as_path())
        .chain(sidecars.iter().map(PathBuf::as_path))
        .filter(|p| job.config.pose.estimator || *p != sidecars[3])
        .filter(|p| job.config.output.pictures || *p != sidecars[5])
        .collect();
    let inputs: Vec<&Path> = std::iter::once(job.capture.as_path())
        .chain(job.gnss.gnss.iter().map(PathBuf::as_path))
        .collect();
    refuse_foreign_sidecars(&job.output, &sidecars[4])?;
    // Every file of the run is staged here and named together at the end, or not at all.
    let mut tx = lidarfuse::output::Transaction::begin(&outputs, &inputs)?;
    let (fixes, logs) = crate::cmd::trajectory::read_logs(&job.gnss)?;
    let mut phases = vec![("logs", started.elapsed().as_secs_f64())];
    let bar = progress_bar(job.progress);
    let t0 = Instant::now();
    let tick = |p: fusion::report::Progress| {
        if let Some(b) = &bar {
            b.set_position((p.done * 1000.0) as u64);
            let rate = p.points_in as f64 / t0.elapsed().as_secs_f64().max(1e-3);
            b.set_message(format!("{:.1} M points/s", rate * 1e-6));
        }
    };
    let inputs = fusion::georeference::Inputs {
        capture: &job.capture,
        capture_opts: &job.capture_opts,
        fixes: &fixes,
        estimate: &job.estimate,
        config: &job.config,
        output: &job.output,
        system_identifier: "lidarfuse mobile LiDAR",
        force: job.gnss.force,
    };
    let run = fusion::georeference::georeference(inputs, &mut tx, &tick)?;
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    phases.extend(run.phases.iter().copied());
    let mut out = Outcome {
        run,
        logs,
        sidecars: Vec::new(),
        seconds: 0.0,
        phases,
    };
    let lap = Instant::now();
    out.sidecars = write_sidecars(job, &out, &fixes, &started, &mut tx)?;
    tx.commit()?;
    out.phases.push(("sidecars", lap.elapsed().as_secs_f64()));
    out.seconds = started.elapsed().as_secs_f64();
    Ok(out)
}

/// An indicatif bar of the trajectory's time covered, with points/s and ETA.
fn progress_bar(show: bool) -> Option<indicatif::ProgressBar> {
    show.then(|| {
        let b = indicatif::ProgressBar::new(1000);
        let style =
            indicatif::ProgressStyle::with_template("{bar:40} {percent:>3}%  {msg}  ETA {eta}")
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar());
        b.set_style(style);
        b
    })
}

/// The terminal summary.
fn summarise(job: &Job, o: &Outcome, verbose: bool) {
    let r = &o.run.report;
    for (i, log) in o.logs.iter().enumerate() {
        say!(
            "gnss {i}: {} ({} fixes, {} warnings)",
            log.path.display(),
            log.fixes,
            log.warning_count()
        );
        let source = o.run.estimate.sources.get(i);
        if let Some(lines) = source.and_then(crate::cmd::trajectory::rejected_lines) {
            say!("  rejected by the motion model: lines {lines}");
        }
    }
    match &o.run.poses {
        Some((_, p)) => say!(
            "trajectory: {} epochs in {}; poses: {} sweeps, {} registered by LiDAR odometry ({} with directions the scene left weak, taken from the GNSS), {} not registered, {} without ground",
            o.run.estimate.epochs,
            o.run.estimate.crs,
            p.sweeps,
            p.registered,
            p.degenerate,
            p.unregistered,
            p.without_ground
        ),
        None => say!(
            "trajectory: {} epochs in {}; poses from the trajectory, the track attitude and the ground alone (no estimator)",
            o.run.estimate.epochs,
            o.run.estimate.crs
        ),
    }
    if let Some(note) = o.run.detection.sensors_note() {
        say!("capture: {note}");
    }
    let losses = o.run.capture.losses();
    if !losses.is_empty() {
        say!(
            "capture: {} data packets read; skipped or lost: {}",
            o.run.capture.data_packets,
            losses.join(", ")
        );
    }
    let ts = &o.run.time_sync;
    say!(
        "time: LiDAR from {}, offset {} s; overlap with the trajectory {:.1} s",
        ts.lidar_time_source,
        job.config.time.lidar_offset_s,
        ts.overlap_s.unwrap_or(0.0)
    );
    say!(
        "frames: {} read, {} outside the trajectory, {} dropped by stages, {} levelled against the ground",
        r.frames,
        r.frames_outside,
        r.frames_dropped,
        r.frames_levelled
    );
    say!(
        "points: {} in, {} written to {} ({:.1} s, {:.1} M input points/s)",
        r.points_in,
        r.written,
        job.output.display(),
        o.seconds,
        r.points_in as f64 / o.seconds.max(1e-9) * 1e-6
    );
    say!("verdict: {}", o.run.verdict.summary);
    let states: Vec<String> = o
        .run
        .verdict
        .by_rtk_state
        .iter()
        .map(|(k, s)| format!("{} {:.1} %", k.name(), s.share * 100.0))
        .collect();
    say!("  points by RTK state: {}", states.join(", "));
    let classes = &o.run.las.by_class;
    say!(
        "  classes: ground (2) {}, noise (7) {}, unclassified (0) {}",
        classes[2],
        classes[7],
        classes[0]
    );
    if let Some(copc) = &o.run.las.copc {
        say!(
            "  COPC: {} nodes, points per level {:?} (root first), root spacing {:.2} m",
            copc.nodes,
            copc.points_by_depth,
            copc.spacing_m
        );
    }
    let c = &r.consistency;
    if let (Some(moved), Some(moved_p90)) = (c.misalignment_median_m, c.misalignment_p90_m) {
        let flagged: Vec<String> = c
            .spans
            .iter()
            .filter(|s| s.flagged)
            .map(|s| {
                let t = lidarfuse::timebase::GpsTime::from_nanos(s.start_gps_s * 1_000_000_000);
                t.to_utc().to_string()
            })
            .collect();
        say!(
            "self-consistency (each sweep registered on the one {} s before): misaligned by median {:.3} m, p90 {:.3} m; surfaces {:.3} m thick (median); {} of {} 5 s spans above {} m{}",
            c.lag_s,
            moved,
            moved_p90,
            c.median_m.unwrap_or(f64::NAN),
            c.flagged_spans,
            c.spans.len(),
            fusion::report::FLAG_MISALIGNED_M,
            if flagged.is_empty() {
                String::new()
            } else {
                format!(" (from {})", flagged.join(", "))
            }
        );
    }
    if verbose {
        say!(
            "{:<12} {:>7} {:>12} {:>12} {:>8}",
            "stage",
            "frame",
            "in",
            "out",
            "s"
        );
        for s in &r.stages {
            say!(
                "{:<12} {:>7} {:>12} {:>12} {:>8.2}",
                s.name,
                s.frame,
                s.points_in,
                s.points_out,
                s.seconds
            );
        }
        say!(
            "busy seconds: decode {:.2}, place {:.2}, encode {:.2}, write {:.2}; {} points without a pose",
            r.decode_seconds,
            r.place_seconds,
            r.encode_seconds,
            r.write_seconds,
            r.unposed
        );
        let phases: Vec<String> = o
            .phases
            .iter()
            .map(|(k, v)| format!("{k} {v:.2}"))
            .collect();
        say!("phase seconds: {}", phases.join(", "));
    }
    for f in &o.sidecars {
        say!("wrote {}", f.display());
    }
}

/// Beside the cloud: its trajectory (CSV in the cloud's CRS, GeoJSON in WGS84, SBET) and a JSON report
/// of inputs, time sync, estimate, effective config, stages and counts. Returns the files.
fn write_sidecars(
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
fn refuse_foreign_sidecars(output: &Path, report: &Path) -> anyhow::Result<()> {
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
fn sidecar_paths(output: &Path) -> [PathBuf; 7] {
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
pub fn sidecar(output: &Path, suffix: &str) -> PathBuf {
    let mut stem = output.with_extension("");
    if lidarfuse::fusion::writer::is_copc(output) {
        stem = stem.with_extension("");
    }
    let mut s = stem.into_os_string();
    s.push(suffix);
    PathBuf::from(s)
}
