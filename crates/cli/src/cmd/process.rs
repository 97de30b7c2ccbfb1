//! `lidarfuse process`: capture + GNSS logs to a georeferenced LAS/LAZ cloud, with its
//! trajectory and a JSON report beside it.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::Context;
use lidarfuse::fusion::stages::range::RangeOptions;
use lidarfuse::fusion::stages::StageConfig;
use lidarfuse::fusion::{self, AttitudeSource, LasOptions, LasWriter, Motion, PipelineConfig};
use lidarfuse::gnss;
use lidarfuse::vlp16::{self, FrameReader};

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
    /// The pipeline's counts and times.
    pub report: fusion::ProcessReport,
    /// The time sync, as written to the report.
    pub time_sync: serde_json::Value,
    /// The trajectory's summary.
    pub estimate: gnss::EstimateReport,
    /// The GNSS logs read.
    pub logs: Vec<gnss::ReadReport>,
    /// Fixes moved to take the cart's rocking out.
    pub unrocked: usize,
    /// RTK gaps and turns bridged by LiDAR odometry.
    pub bridged_gaps: usize,
    /// Sweep-to-sweep steps in the bridged windows, and those the odometry could not register.
    pub registrations: (usize, usize),
    /// What the estimator's first pass did, when it ran.
    pub poses: Option<fusion::poses::PoseReport>,
    /// Files written beside the cloud.
    pub sidecars: Vec<PathBuf>,
    /// Wall-clock seconds of the whole run.
    pub seconds: f64,
    /// Wall-clock seconds of each phase, in order: GNSS (logs read, trajectory estimated),
    /// first pass (the capture read for sweep tilts at the fixes and the sweeps in RTK
    /// gaps, the trajectory estimated again), pipeline, odometry (the gaps bridged, on a thread
    /// of its own while the pipeline runs), sidecars (the JSON report, written during that
    /// last one, lists the others).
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
            "{}: the output must end in .las or .laz",
            a.output.display()
        );
    }
    let mut config = match (&a.config, a.thesis) {
        (Some(path), _) => {
            let text = std::fs::read_to_string(path)
                .with_context(|| format!("reading {}", path.display()))?;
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
    if a.no_odometry {
        config.pose.odometry = false;
    }
    if a.no_estimator {
        config.pose.estimator = false;
    }
    if a.no_crop {
        config.stage.retain(|s| !matches!(s, StageConfig::Crop(_)));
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
    Ok(Job {
        capture: a.capture.capture.clone(),
        capture_opts: vlp16::Options::try_from(&a.capture)?,
        gnss: a.gnss.clone(),
        estimate,
        config,
        output: a.output.clone(),
        // A bar only for a person watching: not with -q, not into a file or pipe.
        progress: !a.quiet && std::io::stderr().is_terminal(),
    })
}

/// Reads the logs, estimates the trajectory, runs the pipeline and writes the cloud and its
/// sidecars. Nothing is left under the output's names on an error.
pub fn execute(job: &Job) -> anyhow::Result<Outcome> {
    let started = Instant::now();
    let mut phases = Vec::new();
    let mut lap = Instant::now();
    let mut phase = |name, phases: &mut Vec<_>| {
        phases.push((name, lap.elapsed().as_secs_f64()));
        lap = Instant::now();
    };
    let (mut fixes, logs) = crate::cmd::trajectory::read_logs(&job.gnss)?;
    let (mut trajectory, mut estimate) = gnss::estimate(&fixes, &job.estimate)?;
    phase("gnss", &mut phases);
    let pose = &job.config.pose;
    let mut unrocked = 0;
    // The RTK gaps' keyframes, and the bridge across the gaps to come from them.
    let mut keyframes = Vec::new();
    let mut bridge = None;
    // The RTK gaps, where the odometry's positions are used too.
    let mut gaps = Vec::new();
    let unrock = pose.level && pose.unrock && !pose.estimator;
    // The estimator's first pass: every sweep registered, solved with the GNSS.
    let mut estimated = None;
    if pose.estimator {
        let mut reader = FrameReader::open(&job.capture, &job.capture_opts)?;
        let (track, report) = fusion::poses::estimate_poses(&mut reader, &trajectory, &job.config)
            .with_context(|| format!("estimating the poses of {}", job.capture.display()))?;
        estimated = Some((track, report));
        phase("first pass", &mut phases);
    } else if unrock || pose.odometry {
        // A first pass finds the sweeps' tilt at each fix worth unrocking (the fixes lose the
        // rocking and the trajectory is estimated again) and keeps the sweeps inside RTK gaps
        // for odometry. Tilts at the fixes only for unrocking; odometry needs only the gaps'.
        let mut times: Vec<_> = if unrock {
            fixes
                .iter()
                .flatten()
                .filter(|f| fusion::level::worth_unrocking(f))
                .map(|f| f.time)
                .collect()
        } else {
            Vec::new()
        };
        times.sort();
        times.dedup();
        // Odometry bridges the RTK gaps and, with `pose.odometry_turns`, every turn.
        gaps = fusion::odometry::rtk_gaps(&fixes);
        let windows = if pose.odometry {
            if pose.odometry_turns {
                let chords = job.config.pose_options().chords;
                let track = fusion::attitude::TrackAttitude::new(&trajectory, &chords);
                let turns = fusion::odometry::turn_windows(&trajectory, &track);
                fusion::odometry::merge_windows(&gaps, &turns)
            } else {
                gaps.clone()
            }
        } else {
            Vec::new()
        };
        let mut reader = FrameReader::open(&job.capture, &job.capture_opts)?;
        reader.decode_only(fusion::level::TiltSeries::wanted(
            &times,
            &windows,
            job.config.time.lidar_offset_s,
        ));
        let frames = std::iter::from_fn(|| reader.next_frame().transpose());
        let [r, p, y] = pose.boresight_deg.map(f64::to_radians);
        let (tilts, keys) = fusion::level::TiltSeries::survey(
            frames,
            &times,
            &windows,
            job.config.time.lidar_offset_s,
            &fusion::pose::attitude(y, p, r),
            &Default::default(),
        )
        .with_context(|| format!("levelling {}", job.capture.display()))?;
        let opts = job.config.pose_options();
        if unrock {
            let track = fusion::attitude::TrackAttitude::new(&trajectory, &opts.chords);
            let (t0, t1) = (trajectory.start(), trajectory.end());
            let at = |t| (t >= t0 && t <= t1).then(|| track.at(t));
            for f in &mut fixes {
                unrocked += fusion::level::unrock_fixes(f, &tilts, pose.lever_arm_m, at);
            }
            (trajectory, estimate) = gnss::estimate(&fixes, &job.estimate)?;
        }
        phase("first pass", &mut phases);
        if pose.odometry {
            keyframes = keys;
            bridge = Some(fusion::odometry::PendingBridge::new(&windows));
        }
    }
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
    let mut reader = FrameReader::open(&job.capture, &job.capture_opts)?;
    let vertical = reader.detection().model.vertical_deg().to_vec();
    let mut writer = LasWriter::create(&job.output, &las)?;
    let bar = progress_bar(job.progress);
    let (report, odometry_s) = std::thread::scope(|scope| -> anyhow::Result<_> {
        // The gaps are bridged beside the pipeline, which waits for it only at a gap.
        let bridging = bridge.as_ref().map(|pending| {
            let (trajectory, keys, gaps) = (&trajectory, std::mem::take(&mut keyframes), &gaps);
            let chords = job.config.pose_options().chords;
            scope.spawn(move || {
                let t = Instant::now();
                // Anchors: the LiDAR's horizontal position and heading where RTK holds.
                let track = fusion::attitude::TrackAttitude::new(trajectory, &chords);
                let at = fusion::odometry::lidar_track(trajectory, &track, pose.lever_arm_m);
                // One window at a time, in time order: the pipeline waits only for the next.
                for (i, window) in keys.into_iter().enumerate() {
                    pending.set(i, fusion::odometry::Bridge::new(vec![window], gaps, &at));
                }
                t.elapsed().as_secs_f64()
            })
        });
        let t0 = Instant::now();
        let tick = |p: fusion::Progress| {
            if let Some(b) = &bar {
                b.set_position((p.done * 1000.0) as u64);
                let rate = p.points_in as f64 / t0.elapsed().as_secs_f64().max(1e-3);
                b.set_message(format!("{:.1} M points/s", rate * 1e-6));
            }
        };
        let odometry = match (&estimated, &bridge) {
            (Some((track, _)), _) => fusion::Odometry::Poses(track),
            (None, Some(b)) => fusion::Odometry::Bridge(b),
            (None, None) => fusion::Odometry::None,
        };
        let report = fusion::process(
            &mut reader,
            &trajectory,
            odometry,
            &job.config,
            &vertical,
            &mut writer,
            &tick,
        )
        .with_context(|| format!("processing {}", job.capture.display()));
        let odometry_s = bridging.map(|h| h.join().unwrap_or(0.0));
        Ok((report?, odometry_s))
    })?;
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    writer.finish()?;
    phase("pipeline", &mut phases);
    if let Some(s) = odometry_s {
        phases.push(("odometry, beside the pipeline", s));
    }
    let time_sync = time_sync(&reader, &job.config, &trajectory, &report);
    let mut out = Outcome {
        report,
        time_sync,
        estimate,
        logs,
        unrocked: 0,
        bridged_gaps: 0,
        registrations: (0, 0),
        poses: None,
        sidecars: Vec::new(),
        seconds: 0.0,
        phases: Vec::new(),
    };
    out.unrocked = unrocked;
    out.bridged_gaps = bridge.as_ref().map_or(0, |b| b.gaps());
    out.registrations = bridge.as_ref().map_or((0, 0), |b| b.registrations());
    if let Some((_, r)) = &estimated {
        out.registrations = (r.sweeps as usize, r.unregistered as usize);
        out.poses = Some(r.clone());
    }
    out.phases = phases;
    let track = estimated.as_ref().map(|(t, _)| t);
    out.sidecars = write_sidecars(job, &trajectory, track, &out, &started)?;
    phase("sidecars", &mut out.phases);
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

/// How LiDAR and GNSS were put on one time base, for the report.
fn time_sync(
    reader: &FrameReader<'_>,
    config: &PipelineConfig,
    trajectory: &gnss::Trajectory,
    r: &fusion::ProcessReport,
) -> serde_json::Value {
    let span = reader.time_span();
    let utc = |t: lidarfuse::timebase::GpsTime| t.to_utc().to_string();
    let overlap_s = span.map(|(a, b)| {
        let off = (config.time.lidar_offset_s * 1e9) as i64;
        let lo = (a.as_nanos() + off).max(trajectory.start().as_nanos());
        let hi = (b.as_nanos() + off).min(trajectory.end().as_nanos());
        ((hi - lo) as f64 * 1e-9).max(0.0)
    });
    serde_json::json!({
        "lidar_time_source": reader.time_source().to_string(),
        "gps_lag_s": reader.gps_lag_s(),
        "capture_clock_minus_utc_s": reader.host_clock_minus_utc_s(),
        "lidar_offset_s": config.time.lidar_offset_s,
        "capture_start_utc": span.map(|s| utc(s.0)),
        "capture_end_utc": span.map(|s| utc(s.1)),
        "trajectory_start_utc": utc(trajectory.start()),
        "trajectory_end_utc": utc(trajectory.end()),
        "overlap_s": overlap_s,
        "frames_outside": r.frames_outside,
    })
}

/// The terminal summary.
fn summarise(job: &Job, o: &Outcome, verbose: bool) {
    let r = &o.report;
    for (i, log) in o.logs.iter().enumerate() {
        say!(
            "gnss {i}: {} ({} fixes, {} warnings)",
            log.path.display(),
            log.fixes,
            log.warning_count()
        );
    }
    say!(
        "trajectory: {} epochs in {}; {} fixes freed of the cart's rocking; {} RTK gaps and turns bridged by LiDAR odometry ({} of {} sweep steps registered)",
        o.estimate.epochs,
        o.estimate.crs,
        o.unrocked,
        o.bridged_gaps,
        o.registrations.0 - o.registrations.1,
        o.registrations.0
    );
    let ts = &o.time_sync;
    say!(
        "time: LiDAR from {}, offset {} s; overlap with the trajectory {:.1} s",
        ts["lidar_time_source"].as_str().unwrap_or("?"),
        job.config.time.lidar_offset_s,
        ts["overlap_s"].as_f64().unwrap_or(0.0)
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
    let c = &r.consistency;
    if let (Some(m), Some(p90)) = (c.median_m, c.p90_m) {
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
            "self-consistency (each sweep against the one {} s before): median {:.3} m, p90 {:.3} m; {} of {} 5 s spans above {} m{}",
            c.lag_s,
            m,
            p90,
            c.flagged_spans,
            c.spans.len(),
            fusion::consistency::FLAG_P90_M,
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

/// Beside the cloud: its trajectory (CSV in the cloud's CRS, GeoJSON in WGS84) and a JSON report
/// of inputs, time sync, estimate, effective config, stages and counts. Returns the files.
fn write_sidecars(
    job: &Job,
    trajectory: &gnss::Trajectory,
    poses: Option<&fusion::poses::PoseTrack>,
    o: &Outcome,
    started: &Instant,
) -> anyhow::Result<Vec<PathBuf>> {
    use gnss::export;
    use lidarfuse::output::AtomicFile;
    let name = |suffix: &str| sidecar(&job.output, suffix);
    let samples = export::samples(trajectory, None);
    let (csv, geojson, report) = (
        name(".trajectory.csv"),
        name(".trajectory.geojson"),
        name(".report.json"),
    );
    // With the estimator, each sample also carries the vehicle's roll, pitch and yaw.
    let attitude: Option<Vec<_>> =
        poses.map(|track| samples.iter().map(|s| track.attitude_at(s.time)).collect());
    let mut f = AtomicFile::create(&csv).with_context(|| format!("writing {}", csv.display()))?;
    match &attitude {
        Some(a) => export::write_csv_with_attitude(f.writer(), &samples, a)?,
        None => export::write_csv(f.writer(), &samples)?,
    }
    f.commit()?;
    let mut f =
        AtomicFile::create(&geojson).with_context(|| format!("writing {}", geojson.display()))?;
    match &attitude {
        Some(a) => export::write_geojson_with_attitude(f.writer(), trajectory, &samples, a)?,
        None => export::write_geojson(f.writer(), trajectory, &samples)?,
    }
    f.commit()?;
    let mut files = vec![csv.clone(), geojson.clone()];
    if let Some(track) = poses {
        let path = name(".poses.csv");
        let mut f =
            AtomicFile::create(&path).with_context(|| format!("writing {}", path.display()))?;
        track.write_csv(f.writer())?;
        f.commit()?;
        files.push(path);
    }
    let json = serde_json::json!({
        "capture": job.capture,
        "output": job.output,
        "crs": trajectory.crs().name(),
        "gnss": o.logs,
        "trajectory": o.estimate,
        "gnss_fusion": match job.estimate.fusion {
            gnss::FusionMode::Select => "select",
            _ => "fuse",
        },
        "unrocked_fixes": o.unrocked,
        "odometry_bridged_gaps": o.bridged_gaps,
        "odometry_steps": o.registrations.0,
        "odometry_steps_unregistered": o.registrations.1,
        "poses": o.poses,
        "time_sync": o.time_sync,
        "config": job.config,
        "points": o.report,
        "seconds": started.elapsed().as_secs_f64(),
        "seconds_by_phase": o.phases.iter().map(|(k, v)| (k.to_string(), serde_json::json!(v))).collect::<serde_json::Map<_, _>>(),
    });
    let mut f =
        AtomicFile::create(&report).with_context(|| format!("writing {}", report.display()))?;
    std::io::Write::write_all(f.writer(), serde_json::to_string_pretty(&json)?.as_bytes())?;
    f.commit()?;
    files.push(report);
    Ok(files)
}

/// `cloud.laz` + `.report.json` = `cloud.report.json`.
pub fn sidecar(output: &Path, suffix: &str) -> PathBuf {
    let mut s = output.with_extension("").into_os_string();
    s.push(suffix);
    PathBuf::from(s)
}
