//! `lidarfuse process`: capture + GNSS logs to a georeferenced LAS/LAZ cloud, with its
//! trajectory and a JSON report beside it.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::Context;
use lidarfuse::fusion::{self, PipelineConfig};
use lidarfuse::gnss;
use lidarfuse::vlp16;

use crate::args::ProcessArgs;

mod job;
mod sidecars;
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
    let job = job::job(a)?;
    if let Some(n) = a.threads {
        // One global pool; the output does not depend on its size.
        rayon::ThreadPoolBuilder::new()
            .num_threads(n.max(1))
            .build_global()
            .context("starting the worker threads")?;
    }
    let out = execute(&job)?;
    if !a.say.quiet {
        summary::summarise(&job, &out, a.say.verbose);
    }
    Ok(())
}

/// Runs `lidarfuse process` on a [`Job`]: reads the logs, runs the library's flow, writes the
/// sidecars.
pub fn execute(job: &Job) -> anyhow::Result<Outcome> {
    let started = Instant::now();
    let sidecars = sidecars::sidecar_paths(&job.output);
    // The poses CSV comes from the estimator alone.
    let outputs: Vec<&Path> = std::iter::once(job.output.as_path())
        .chain(sidecars.iter().map(PathBuf::as_path))
        .filter(|p| job.config.pose.estimator || *p != sidecars[3])
        .filter(|p| job.config.output.pictures || *p != sidecars[5])
        .collect();
    let inputs: Vec<&Path> = std::iter::once(job.capture.as_path())
        .chain(job.gnss.gnss.iter().map(PathBuf::as_path))
        .collect();
    sidecars::refuse_foreign_sidecars(&job.output, &sidecars[4])?;
    // Every file of the run is staged here and named together at the end, or not at all.
    let mut tx = lidarfuse::output::Transaction::begin(&outputs, &inputs)?;
    let (fixes, logs) = crate::cmd::trajectory::read_logs(&job.gnss)?;
    let mut phases = vec![("logs", started.elapsed().as_secs_f64())];
    let bar = crate::progress::bar(job.progress, 1000);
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
    out.sidecars = sidecars::write_sidecars(job, &out, &fixes, &started, &mut tx)?;
    tx.commit()?;
    out.phases.push(("sidecars", lap.elapsed().as_secs_f64()));
    out.seconds = started.elapsed().as_secs_f64();
    Ok(out)
}
