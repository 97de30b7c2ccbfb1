//! `lidarfuse trajectory`: GNSS logs to one smoothed trajectory file and a per-source summary.

use lidarfuse::gnss::{self, export};

use crate::args::TrajectoryArgs;

/// Runs `lidarfuse trajectory`.
pub fn run(a: &TrajectoryArgs) -> anyhow::Result<()> {
    let geojson = match a
        .output
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
    {
        Some(e) if e == "geojson" || e == "json" => true,
        Some(e) if e == "csv" => false,
        _ => anyhow::bail!(
            "{}: the output must end in .csv or .geojson",
            a.output.display()
        ),
    };
    if a.gnss.gnss.is_empty() {
        anyhow::bail!("give the GNSS logs with --gnss FILE");
    }
    let inputs: Vec<&std::path::Path> = a.gnss.gnss.iter().map(|p| p.as_path()).collect();
    let mut tx = lidarfuse::output::Transaction::begin(&[&a.output], &inputs)?;
    let opts = a.gnss.estimate_options(a.crs, a.proj)?;
    let (fixes, logs) = read_logs(&a.gnss)?;
    let (trajectory, report) = gnss::estimate(&fixes, &opts)?;

    let samples = export::samples(&trajectory, a.rate);
    let names = log_names(&a.gnss);
    let states = gnss::RtkStates::new(fixes.iter().flatten());
    let extras = export::Extras {
        attitude: None,
        states: Some(&states),
        source_names: &names,
    };
    lidarfuse::output::fill(&mut tx, &a.output, |w| {
        match geojson {
            true => export::write_geojson(w, &trajectory, &samples, &extras)?,
            false => export::write_csv(w, &samples, &extras)?,
        }
        Ok(())
    })?;
    tx.commit()?;

    if a.json {
        let summary = serde_json::json!({
            "output": a.output,
            "samples": samples.len(),
            "start_utc": trajectory.start().to_utc().to_string(),
            "end_utc": trajectory.end().to_utc().to_string(),
            "logs": logs,
            "estimate": report,
        });
        say!("{}", serde_json::to_string_pretty(&summary)?);
    } else {
        print_summary(&logs, &report, &trajectory);
        say!("wrote {} samples to {}", samples.len(), a.output.display());
    }
    Ok(())
}

/// The `--gnss` logs' file names, by source index (the trajectory files' `sources`).
pub fn log_names(g: &crate::args::GnssArgs) -> Vec<String> {
    g.gnss
        .iter()
        .map(|p| match p.file_name() {
            Some(n) => n.to_string_lossy().into_owned(),
            None => p.display().to_string(),
        })
        .collect()
}

/// Reads every `--gnss` log: the fixes of each, and what reading found.
pub fn read_logs(
    g: &crate::args::GnssArgs,
) -> anyhow::Result<(Vec<Vec<gnss::Fix>>, Vec<gnss::ReadReport>)> {
    let mut fixes = Vec::new();
    let mut reports = Vec::new();
    for (i, path) in g.gnss.iter().enumerate() {
        // The same log twice would be fused as two receivers agreeing perfectly.
        if let Some(earlier) = g.gnss[..i]
            .iter()
            .find(|e| lidarfuse::outputs::same_file(e, path))
        {
            anyhow::bail!(
                "{}: is the same file as {}; give each GNSS log once",
                path.display(),
                earlier.display()
            );
        }
        let log = gnss::read_log(path, &g.read_options(i)?)?;
        fixes.push(log.fixes);
        reports.push(log.report);
    }
    if !g.force {
        logs_of_one_place(&g.gnss, &fixes)?;
    }
    Ok((fixes, reports))
}

/// Refuses logs that cannot be of one drive: two whose fixes' extents lie apart by more than
/// [`gnss::EXTENT_SLACK_M`] (a log of another day or town given by mistake would be fused in).
fn logs_of_one_place(paths: &[std::path::PathBuf], fixes: &[Vec<gnss::Fix>]) -> anyhow::Result<()> {
    let extents: Vec<Option<gnss::Extent>> = fixes.iter().map(gnss::Extent::of_fixes).collect();
    for (j, b) in extents.iter().enumerate() {
        for (i, a) in extents[..j].iter().enumerate() {
            if let (Some(a), Some(b)) = (a, b) {
                if !a.meets(b) {
                    anyhow::bail!(
                        "{}: its fixes lie {:.1} km from those of {} (within {:.1} and {:.1} km of their medians): logs of another drive or place (--force to fuse them anyway)",
                        paths[j].display(),
                        a.distance_m(b.lat_deg, b.lon_deg) / 1000.0,
                        paths[i].display(),
                        b.radius_m / 1000.0,
                        a.radius_m / 1000.0,
                    );
                }
            }
        }
    }
    Ok(())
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
