//! `lidarfuse process`: capture + GNSS logs to a georeferenced LAS/LAZ cloud, with its
//! trajectory and a JSON report beside it ([`fusion::georeference()`] does the work).

use std::path::PathBuf;
use std::time::Instant;

use anyhow::Context;
use lidarfuse::fusion::{self, PipelineConfig};
use lidarfuse::gnss;
use lidarfuse::vlp16;

use crate::args::ProcessArgs;

mod job;
mod summary;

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

/// Runs `lidarfuse process`.
pub fn run(a: &ProcessArgs) -> anyhow::Result<()> {
    let job = job::job(a)?;
    if let Some(n) = a.threads {
        // One global pool; the output does not depend on its size.
        rayon::ThreadPoolBuilder::new()
            .num_threads(n.max(1))
            .build_global()
            .context("starting the worker threads")?;
    }
    let (logs, run) = execute(&job)?;
    if !a.say.quiet {
        summary::summarise(&job, &logs, &run, a.say.verbose);
    }
    // Repaired, but a sign of a rig whose clocks need a look: said even with --quiet.
    let c = &run.capture;
    if c.capture_clock_steps > 0 {
        eprintln!(
            "lidarfuse: warning: {}: the capture clock stepped {} time(s), {:+.3} s in all, while the sensor's clock held to its GPS; the sensor's time was kept",
            job.capture.display(),
            c.capture_clock_steps,
            c.capture_clock_step_ns as f64 * 1e-9
        );
    }
    if c.clock_steps > 0 {
        eprintln!(
            "lidarfuse: warning: {}: the sensor clock stepped {} time(s), {:+.3} s in all; repaired from the capture clock",
            job.capture.display(),
            c.clock_steps,
            c.clock_step_correction_ns as f64 * 1e-9
        );
    }
    let lost = run.lost();
    if lost.share() > fusion::LOST_SAID_SHARE {
        let said = format!(
            "{} lost {:.1} % of the capture's points ({} of {}: {})",
            job.output.display(),
            lost.share() * 100.0,
            lost.points,
            lost.of,
            lost.reasons.join(", ")
        );
        if a.strict {
            anyhow::bail!("{said}; the files are written, but --strict allows at most 1 %");
        }
        eprintln!("lidarfuse: warning: {said}");
    }
    Ok(())
}

/// Runs `lidarfuse process` on a [`Job`]: reads the logs and runs the library's flow, with a
/// progress bar.
pub fn execute(job: &Job) -> anyhow::Result<(gnss::Logs, fusion::Georeferenced)> {
    let logs = job.gnss.read_logs()?;
    let bar = crate::progress::bar(job.progress, 1000);
    // The pass under way and when it began, for its rate.
    let pass = std::sync::Mutex::new((0u8, Instant::now()));
    let tick = |p: fusion::report::Progress| {
        if let Some(b) = &bar {
            b.set_position((p.overall() * 1000.0) as u64);
            let mut pass = pass
                .lock()
                .unwrap_or_else(std::sync::PoisonError::into_inner);
            if pass.0 != p.pass {
                *pass = (p.pass, Instant::now());
            }
            let rate = p.points_in as f64 / pass.1.elapsed().as_secs_f64().max(1e-3);
            let what = match (p.pass, p.passes) {
                (1, 2) => "the poses",
                _ => "the cloud",
            };
            b.set_message(format!(
                "pass {} of {}, {what}: {:.1} M points/s",
                p.pass,
                p.passes,
                rate * 1e-6
            ));
        }
    };
    let inputs = fusion::Inputs {
        capture: &job.capture,
        capture_opts: &job.capture_opts,
        logs: &logs,
        estimate: &job.estimate,
        config: &job.config,
        output: &job.output,
        system_identifier: "lidarfuse mobile LiDAR",
        force: job.gnss.force,
        sidecars: true,
    };
    let run = fusion::georeference(inputs, &tick)?;
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    Ok((logs, run))
}
