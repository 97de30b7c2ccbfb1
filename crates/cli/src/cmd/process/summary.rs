//! `process`'s terminal summary: the logs, the trajectory and poses, the capture, time sync,
//! sweeps, points, verdict, classes and self-consistency, and with `-v` the stages and times.

use lidarfuse::fusion;

use lidarfuse::gnss;

use super::Job;

/// The terminal summary.
pub(super) fn summarise(job: &Job, logs: &gnss::Logs, run: &fusion::Georeferenced, verbose: bool) {
    let r = &run.report;
    for (i, log) in logs.reports.iter().enumerate() {
        say!(
            "gnss {i}: {} ({} fixes, {} warnings)",
            log.path.display(),
            log.fixes,
            log.warning_count()
        );
        let source = run.estimate.sources.get(i);
        if let Some(lines) = source.and_then(crate::cmd::trajectory::rejected_lines) {
            say!("  rejected by the motion model: lines {lines}");
        }
        if let Some((_, p)) = &run.poses {
            let name = log.path.file_name().map(|n| n.to_string_lossy());
            let lines: Vec<String> = p
                .gnss_rejected_fixes
                .iter()
                .filter(|f| name.as_deref() == Some(f.log.as_str()))
                .map(|f| f.line.to_string())
                .collect();
            if !lines.is_empty() {
                let listed = p.gnss_rejected_fixes.len() as u64;
                let more = match p.gnss_rejected.saturating_sub(listed) {
                    0 => String::new(),
                    n => format!(" (and {n} more in all logs)"),
                };
                say!(
                    "  contradicted by the LiDAR and left out: lines {}{more}",
                    lines.join(", ")
                );
            }
        }
    }
    match &run.poses {
        Some((_, p)) => say!(
            "trajectory: {} epochs in {}; poses: {} sweeps, {} registered by LiDAR odometry ({} with directions the scene left weak, taken from the GNSS), {} not registered, {} without ground",
            run.estimate.epochs,
            run.estimate.crs,
            p.sweeps,
            p.registered,
            p.degenerate,
            p.unregistered,
            p.without_ground
        ),
        None => say!(
            "trajectory: {} epochs in {}; poses from the trajectory, the track attitude and the ground alone (no estimator)",
            run.estimate.epochs,
            run.estimate.crs
        ),
    }
    if let Some((_, p)) = &run.poses {
        scene_axes(p, &mut |line| say!("{line}"));
    }
    if let Some(note) = run.detection.sensors_note() {
        say!("capture: {note}");
    }
    let losses = run.capture.losses();
    if !losses.is_empty() {
        say!(
            "capture: {} data packets read; skipped or lost: {}",
            run.capture.data_packets,
            losses.join(", ")
        );
    }
    let ts = &run.time_sync;
    say!(
        "time: LiDAR from {}, offset {} s; overlap with the trajectory {:.1} s",
        ts.lidar_time_source,
        job.config.time.lidar_offset_s,
        ts.overlap_s.unwrap_or(0.0)
    );
    say!(
        "sweeps: {} read, {} outside the trajectory, {} dropped by stages, {} levelled against the ground",
        r.sweeps,
        r.sweeps_outside,
        r.sweeps_dropped,
        r.sweeps_levelled
    );
    say!(
        "points: {} in, {} written to {} ({:.1} s, {:.1} M input points/s)",
        r.points_in,
        r.written,
        job.output.display(),
        run.seconds,
        r.points_in as f64 / run.seconds.max(1e-9) * 1e-6
    );
    say!("verdict: {}", run.verdict.summary);
    let states: Vec<String> = run
        .verdict
        .by_rtk_state
        .iter()
        .map(|(k, s)| format!("{} {:.1} %", k.name(), s.share * 100.0))
        .collect();
    say!("  points by RTK state: {}", states.join(", "));
    let classes = &run.las.by_class;
    say!(
        "  classes: ground (2) {}, noise (7) {}, unclassified (0) {}",
        classes[2],
        classes[7],
        classes[0]
    );
    if let Some(copc) = &run.las.copc {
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
                let t = lidarfuse::timebase::GpsTime::from_seconds(s.start_gps_s);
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
    if let Some((_, p)) = run.poses.as_ref().filter(|(_, p)| p.loops_tried > 0) {
        say!(
            "loops: {} sweeps registered on a pass at least {} s before, {} of them tie the passes in the estimator ({} contradicted the chain and were left out)",
            p.loops_tried,
            fusion::report::REVISIT_MIN_APART_S,
            p.loops,
            p.loops_rejected
        );
    }
    let v = &r.revisits;
    if let (Some(median), Some(p90), Some(max)) = (v.median_m, v.p90_m, v.max_m) {
        let flagged: Vec<String> = v
            .spans
            .iter()
            .filter(|s| s.flagged)
            .map(|s| {
                let at = lidarfuse::timebase::GpsTime::from_seconds;
                format!(
                    "{} against {}",
                    at(s.start_gps_s).to_utc(),
                    at(s.earlier_gps_s[0]).to_utc()
                )
            })
            .collect();
        say!(
            "revisits (a place passed again at least {} s later, the sensor within {} m): {} compared, misaligned by median {:.3} m, p90 {:.3} m, max {:.3} m; {} of {} 5 s spans above {} m{}",
            fusion::report::REVISIT_MIN_APART_S,
            fusion::report::REVISIT_CELL_M,
            v.compared,
            median,
            p90,
            max,
            v.flagged_spans,
            v.spans.len(),
            fusion::report::REVISIT_FLAG_M,
            if flagged.is_empty() {
                String::new()
            } else {
                format!(" ({})", flagged.join("; "))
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
        let phases: Vec<String> = run
            .phases
            .iter()
            .map(|(k, v)| format!("{k} {v:.2}"))
            .collect();
        say!("phase seconds: {}", phases.join(", "));
    }
    for f in &run.sidecars {
        say!("wrote {}", f.display());
    }
}

/// The line on the axes the scene left weak: per axis the share of the registered sweeps, and
/// the first spans where it held, with their UTC times.
fn scene_axes(p: &fusion::report::PoseReport, say: &mut dyn FnMut(String)) {
    let shares = p.weak_shares_text();
    if shares.is_empty() && p.weak_spans.is_empty() {
        return;
    }
    let utc = |g: i64| lidarfuse::timebase::GpsTime::from_seconds(g).to_utc();
    let listed: Vec<String> = p
        .weak_spans
        .iter()
        .take(5)
        .map(|s| {
            let mut what: Vec<&str> = s.weak.iter().map(|a| a.name()).collect();
            if 2 * s.unregistered >= s.sweeps {
                what.push("not registered");
            }
            format!("{} ({})", utc(s.start_gps_s), what.join(", "))
        })
        .collect();
    let more = p.weak_spans.len().saturating_sub(listed.len());
    say(format!(
        "scene: axes left weak by the odometry (taken from the GNSS, the ground and the motion instead), share of registered sweeps: {}; {} 5 s spans{}{}",
        if shares.is_empty() { "none" } else { &shares },
        p.weak_spans.len(),
        if listed.is_empty() { String::new() } else { format!(", from {}", listed.join("; ")) },
        if more > 0 { format!(" and {more} more") } else { String::new() },
    ));
}
