//! `lidarfuse trajectory`: GNSS logs to one smoothed trajectory file and a per-source summary.

use lidarfuse::gnss::{self, export};

use crate::args::TrajectoryArgs;

/// Runs `lidarfuse trajectory`.
pub fn run(a: &TrajectoryArgs) -> anyhow::Result<()> {
    let format = Format::of(&a.output)?;
    if a.gnss.gnss.is_empty() {
        anyhow::bail!("give the GNSS logs with --gnss FILE");
    }
    let inputs: Vec<&std::path::Path> = a.gnss.gnss.iter().map(|p| p.as_path()).collect();
    let times = a.output.with_extension("times");
    let mut targets = vec![a.output.as_path()];
    if format == Format::Kitti {
        targets.push(&times);
    }
    let mut tx = lidarfuse::output::Transaction::begin(&targets, &inputs)?;
    let opts = a.gnss.estimate_options(a.crs, a.proj)?;
    let logs = a.gnss.read_logs()?;
    let (trajectory, report) = gnss::estimate(&logs.fixes, &opts)?;

    let samples = export::samples(&trajectory, a.rate);
    let names = logs.names();
    let states = gnss::RtkStates::new(logs.fixes.iter().flatten());
    let extras = export::Extras {
        attitude: None,
        states: Some(&states),
        source_names: &names,
        grades: None,
    };
    // The track's poses, for the TUM and KITTI files.
    let poses = match format {
        Format::Tum | Format::Kitti => export::track_poses(&samples),
        _ => Vec::new(),
    };
    lidarfuse::output::fill(&mut tx, &a.output, |w| {
        match format {
            Format::GeoJson => export::write_geojson(w, &trajectory, &samples, &extras)
                .map_err(|e| e.in_file(&a.output))?,
            Format::Csv => export::write_csv(w, &samples, &extras)?,
            Format::Sbet => export::write_sbet(w, &trajectory, &samples, None)
                .map_err(|e| e.in_file(&a.output))?,
            Format::Tum => export::write_tum(w, &poses)?,
            Format::Kitti => export::write_kitti(w, &poses)?,
        }
        Ok(())
    })?;
    if format == Format::Kitti {
        lidarfuse::output::fill(&mut tx, &times, |w| Ok(export::write_times(w, &poses)?))?;
    }
    tx.commit()?;

    if a.json {
        let summary = serde_json::json!({
            "output": a.output,
            "samples": samples.len(),
            "start_utc": trajectory.start().to_utc().to_string(),
            "end_utc": trajectory.end().to_utc().to_string(),
            "logs": logs.reports,
            "estimate": report,
        });
        say!("{}", serde_json::to_string_pretty(&summary)?);
    } else {
        print_summary(&logs.reports, &report, &trajectory);
        say!("wrote {} samples to {}", samples.len(), a.output.display());
    }
    Ok(())
}

/// The trajectory file's format, by its extension.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Format {
    Csv,
    GeoJson,
    Sbet,
    /// The track's poses (time, position, quaternion).
    Tum,
    /// The track's poses (`[R | t]` rows), their times in `<name>.times`.
    Kitti,
}

impl Format {
    fn of(path: &std::path::Path) -> anyhow::Result<Format> {
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase);
        Ok(match ext.as_deref() {
            Some("csv") => Format::Csv,
            Some("geojson" | "json") => Format::GeoJson,
            Some("sbet" | "out") => Format::Sbet,
            Some("tum") => Format::Tum,
            Some("kitti") => Format::Kitti,
            _ => anyhow::bail!(
                "{}: the output must end in .csv, .geojson, .sbet, .tum or .kitti",
                path.display()
            ),
        })
    }
}

/// The lines of a source's fixes the gate rejected, as `12, 40, ...` (`None` when none were).
pub fn rejected_lines(s: &gnss::SourceReport) -> Option<String> {
    if s.rejected == 0 {
        return None;
    }
    let shown: Vec<String> = s.rejected_lines.iter().map(u64::to_string).collect();
    let more = s.rejected - s.rejected_lines.len();
    Some(match more {
        0 => shown.join(", "),
        _ => format!("{} and {more} more", shown.join(", ")),
    })
}

fn print_summary(logs: &[gnss::ReadReport], r: &gnss::EstimateReport, t: &gnss::Trajectory) {
    for (i, (log, s)) in logs.iter().zip(&r.sources).enumerate() {
        let format = log.format.map_or("?", |f| f.name());
        say!(
            "source {i}: {} ({format}): {} fixes read, {} used, {} rejected, {} gaps (longest {:.1} s), sigma_h median {:.3} m p95 {:.3} m, {} warnings",
            log.path.display(),
            s.fixes,
            s.used,
            s.rejected,
            s.gaps,
            s.longest_gap_s,
            s.sigma_h_median_m,
            s.sigma_h_p95_m,
            log.warning_count(),
        );
        for m in log.messages.iter().take(5) {
            say!("  warning: {m}");
        }
        if let Some(lines) = rejected_lines(s) {
            say!(
                "  rejected by the motion model: {} lines {lines}",
                log.path.display()
            );
        }
    }
    say!(
        "trajectory: {} epochs, {} standing, {} filter restarts, {} to {} UTC, CRS {}",
        r.epochs,
        r.stationary_epochs,
        r.restarts,
        t.start().to_utc(),
        t.end().to_utc(),
        r.crs
    );
}
