//! The whole georeferencing flow behind one call: GNSS fixes and a capture in, a LAS/LAZ
//! cloud out, with the trajectory, the poses and what each step did.
//!
//! [`georeference`] estimates the trajectory from the fixes, runs the first pass
//! (`crate::poses::register_sweeps`: every sweep registered; the GNSS epochs it contradicts,
//! `crate::gate`, leave the trajectory, which is estimated again without them; then the chain
//! is solved with the GNSS; left out with `pose.estimator = false`), then the pipeline (`crate::pipeline::process`) into
//! the cloud, and writes the files beside it (the trajectory as CSV, GeoJSON and SBET, the
//! poses, the JSON report, the top view and the report page), all named together at the end
//! or not at all.

use std::path::Path;
use std::time::Instant;

use gnss::{Fix, Trajectory};
use vlp16::SweepReader;

use crate::pipeline::Progress;
pub use crate::poses::RejectedFix;
pub use crate::run::{Georeferenced, Inputs};
pub use crate::time_sync::TimeSync;
use crate::{Error, LasOptions, LasWriter, PipelineConfig, Result};

/// Refuses logs of another place: the sensor's own GPS (its first valid `$GPRMC`) must lie
/// within the fixes' extent, give or take [`gnss::EXTENT_SLACK_M`]. A capture without one
/// passes.
fn check_place(capture: &Path, detection: &vlp16::Detection, fixes: &[Vec<Fix>]) -> Result<()> {
    let extent = gnss::Extent::of_fixes(fixes.iter().flatten());
    let (Some([lat, lon]), Some(extent)) = (detection.gprmc_deg, extent) else {
        return Ok(());
    };
    if extent.outside_m(lat, lon) <= 0.0 {
        return Ok(());
    }
    Err(Error::FarFromCapture {
        capture: capture.to_path_buf(),
        lat_deg: lat,
        lon_deg: lon,
        km: extent.distance_m(lat, lon) / 1000.0,
        fix_lat_deg: extent.lat_deg,
        fix_lon_deg: extent.lon_deg,
        radius_km: extent.radius_m / 1000.0,
    })
}

/// Runs the whole flow: the trajectory from `inputs.logs`, the first pass, the pipeline into
/// `inputs.output` and the sidecars beside it. Every file is staged first and all get their
/// names together when the run succeeds, never a partial one; an output that is an input, or
/// a sidecar of another cloud still beside it, is refused before any work. `progress` is told
/// the share of the trajectory's time covered as the pipeline goes.
///
/// ```no_run
/// # fn main() -> Result<(), Box<dyn std::error::Error>> {
/// let logs = gnss::Logs::read(&[("rtk.nmea".as_ref(), Default::default())], false)?;
/// let run = lidarfuse_fusion::georeference::georeference(
///     lidarfuse_fusion::georeference::Inputs {
///         capture: "capture.pcap".as_ref(),
///         capture_opts: &Default::default(),
///         logs: &logs,
///         estimate: &Default::default(),
///         config: &lidarfuse_fusion::PipelineConfig::default(),
///         output: "cloud.laz".as_ref(),
///         system_identifier: "my tool",
///         force: false,
///         sidecars: true,
///     },
///     &|_| {},
/// )?;
/// println!("{} points written, and {:?}", run.report.written, run.sidecars);
/// # Ok(()) }
/// ```
pub fn georeference(
    inputs: Inputs<'_>,
    progress: &(dyn Fn(Progress) + Sync),
) -> Result<Georeferenced> {
    let started = Instant::now();
    crate::limits::check(inputs.config)?;
    let sidecars = crate::sidecars::paths(inputs.output);
    let mut targets = vec![inputs.output];
    if inputs.sidecars {
        crate::sidecars::refuse_foreign(inputs.output, &sidecars.report)?;
        targets.extend(sidecars.written(&inputs));
    }
    let mut read = vec![inputs.capture];
    read.extend(inputs.logs.paths());
    // Every file of the run is staged here and named together at the end, or not at all.
    let mut tx = outputs::Transaction::begin(&targets, &read)?;
    let mut run = flow(inputs, &mut tx, progress)?;
    if inputs.sidecars {
        let lap = Instant::now();
        let seconds = inputs.logs.seconds + started.elapsed().as_secs_f64();
        run.sidecars = crate::sidecars::write(&inputs, &run, seconds, &mut tx)?;
        run.phases.push(("sidecars", lap.elapsed().as_secs_f64()));
    }
    tx.commit()?;
    run.seconds = inputs.logs.seconds + started.elapsed().as_secs_f64();
    Ok(run)
}

/// The flow into `tx`: the trajectory, the first pass, the pipeline.
fn flow(
    inputs: Inputs<'_>,
    tx: &mut outputs::Transaction,
    progress: &(dyn Fn(Progress) + Sync),
) -> Result<Georeferenced> {
    let fixes = &inputs.logs.fixes[..];
    let Inputs {
        capture,
        capture_opts,
        config,
        ..
    } = inputs;
    let mut phases = vec![("logs", inputs.logs.seconds)];
    let mut lap = Instant::now();
    let mut phase = |name, phases: &mut Vec<_>| {
        phases.push((name, lap.elapsed().as_secs_f64()));
        lap = Instant::now();
    };
    let open = || {
        SweepReader::open(capture, capture_opts).map_err(|e| Error::Input {
            message: e.to_string(),
        })
    };
    // A decoder's error gains the step and the capture; the others keep their variant (a
    // caller may match `Error::NoOverlap`).
    let in_capture = |what: &str| {
        let what = what.to_owned();
        move |e: Error| match e {
            Error::Input { message } => Error::Input {
                message: format!("{what} {}: {message}", capture.display()),
            },
            other => other,
        }
    };
    // The reader opened for the place check (its first look) serves the first pass too.
    let mut checked = None;
    if !inputs.force {
        let reader = open()?;
        check_place(capture, reader.detection(), fixes)?;
        checked = Some(reader);
    }
    let (mut trajectory, mut estimate) = gnss::estimate(fixes, inputs.estimate)?;
    phase("gnss", &mut phases);
    let mut estimated = None;
    let mut rejected: Vec<RejectedFix> = Vec::new();
    if config.pose.estimator {
        let mut reader = match checked.take() {
            Some(r) => r,
            None => open()?,
        };
        let registered = crate::poses::register_sweeps(&mut reader, &trajectory, config, progress)
            .map_err(in_capture("estimating the poses of"))?;
        // Fixes the LiDAR contradicts leave the trajectory, which is estimated again
        // without them; the chain is solved with that one.
        let checked = registered.check(&trajectory);
        let (kept, dropped) = if checked.contradicted.is_empty() {
            (Vec::new(), Vec::new())
        } else {
            without_contradicted(fixes, &checked.contradicted, &inputs.logs.names())
        };
        let solved = if dropped.is_empty() {
            registered.solve(checked)
        } else {
            (trajectory, estimate) = gnss::estimate(&kept, inputs.estimate)?;
            rejected = dropped;
            registered.solve_with(&trajectory)
        };
        let (track, mut report) = solved.map_err(in_capture("estimating the poses of"))?;
        report.gnss_rejected = rejected.len() as u64;
        report.gnss_rejected_fixes = rejected.iter().take(REJECTED_LISTED).cloned().collect();
        estimated = Some((track, report));
        phase("first pass", &mut phases);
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
        system_identifier: inputs.system_identifier.into(),
        intensity: config.output.intensity,
        vlrs: Vec::new(),
    };
    let mut reader = open()?;
    let vertical = reader.detection().model.vertical_deg().to_vec();
    let mut writer = LasWriter::staged(tx, inputs.output, &las)?;
    if config.output.pictures {
        let (lo, hi) = picture_box(&trajectory, config);
        for view in [crate::render::View::Top, crate::render::View::Side] {
            writer.draw(crate::render::Raster::new(
                lo,
                hi,
                view,
                crate::render::Colour::Height,
            ));
        }
        if config.output.view_points > 0 {
            writer.sample(config.output.view_points as usize);
        }
    }
    let report = crate::pipeline::process(
        &mut reader,
        &trajectory,
        estimated.as_ref().map(|(track, _)| track),
        config,
        &vertical,
        &mut writer,
        progress,
    )
    .map_err(in_capture("processing"))?;
    let las = writer.finish()?;
    phase("pipeline", &mut phases);
    let time_sync = TimeSync::measure(
        &reader,
        config.time.lidar_offset_s,
        &trajectory,
        report.sweeps_outside,
    );
    let doubts = crate::verdict::Doubts {
        rejected_gps_s: rejected.iter().map(|r| r.gps_second).collect(),
        flagged_gps_s: report
            .consistency
            .spans
            .iter()
            .filter(|s| s.flagged)
            .map(|s| [s.start_gps_s, s.start_gps_s + crate::consistency::SPAN_S])
            .collect(),
        revisits: report.revisits.disagreements(),
        heading_weak_gps_s: estimated
            .as_ref()
            .map(|(_, poses)| poses.heading_weak_spans())
            .unwrap_or_default(),
        position_weak_gps_s: estimated
            .as_ref()
            .map(|(_, poses)| poses.position_weak_spans())
            .unwrap_or_default(),
    };
    let verdict = crate::verdict::verdict(
        &las.by_second,
        &trajectory,
        estimated.as_ref().map(|(track, _)| track),
        fixes,
        &doubts,
    );
    Ok(Georeferenced {
        trajectory,
        estimate,
        report,
        las,
        poses: estimated,
        time_sync,
        verdict,
        capture: reader.stats(),
        detection: reader.detection().clone(),
        phases,
        seconds: 0.0,
        sidecars: Vec::new(),
    })
}

/// Rejected fixes listed in the report (the count is of all).
const REJECTED_LISTED: usize = 50;

/// A fix's horizontal one-sigma (per axis) below which it is one the trajectory rests on, and
/// so one a contradicted epoch is blamed on, metres (an RTK or DGPS receiver's, not a phone's).
const SHARP_SIGMA_M: f64 = 0.3;

/// How far from a contradicted epoch a fix is taken as that epoch's, seconds.
const SAME_EPOCH_S: f64 = 0.05;

/// `fixes` without the sharp fixes of the contradicted epochs, and those fixes named (file of
/// `names`, line, time).
fn without_contradicted(
    fixes: &[Vec<Fix>],
    contradicted: &[crate::poses::Contradicted],
    names: &[String],
) -> (Vec<Vec<Fix>>, Vec<RejectedFix>) {
    let times: Vec<i64> = contradicted.iter().map(|c| c.time.as_nanos()).collect();
    let window = (SAME_EPOCH_S * 1e9) as i64;
    let mut dropped = Vec::new();
    let kept = fixes
        .iter()
        .enumerate()
        .map(|(log, list)| {
            list.iter()
                .filter(|f| {
                    let t = f.time.as_nanos();
                    let i = times.partition_point(|&x| x < t - window);
                    let hit = times.get(i).is_some_and(|&x| x <= t + window);
                    let sharp = f.sigma.east_m.max(f.sigma.north_m) < SHARP_SIGMA_M;
                    if hit && sharp {
                        let c = &contradicted[i];
                        dropped.push(RejectedFix {
                            log: names.get(log).cloned().unwrap_or_default(),
                            line: f.line,
                            utc: f.time.to_utc().to_string(),
                            gps_second: t.div_euclid(1_000_000_000),
                            sigmas: c.forward_d2.min(c.backward_d2).max(0.0).sqrt(),
                        });
                    }
                    !(hit && sharp)
                })
                .cloned()
                .collect()
        })
        .collect();
    dropped.sort_by_key(|r| r.gps_second);
    (kept, dropped)
}

/// The box the pictures show: the trajectory's, widened by the farthest range the stages keep
/// (100 m without a range stage), CRS metres.
fn picture_box(trajectory: &Trajectory, config: &PipelineConfig) -> ([f64; 3], [f64; 3]) {
    let reach = config
        .stage
        .iter()
        .find_map(|s| match s {
            crate::stages::StageConfig::Range(r) => Some(r.max_m),
            _ => None,
        })
        .unwrap_or(100.0);
    let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    for s in trajectory.knot_samples() {
        for k in 0..3 {
            lo[k] = lo[k].min(s.position_m[k] - reach);
            hi[k] = hi[k].max(s.position_m[k] + reach);
        }
    }
    // Heights: a range sphere's worth below and above is mostly sky; half of it shows a street.
    lo[2] += reach / 2.0;
    hi[2] -= reach / 2.0;
    (lo, hi)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_util::pace;
    use std::sync::atomic::Ordering;

    /// Runs the whole flow on `sim`'s drive into `out` with `threads` rayon threads.
    fn run(sim: &Path, out: &Path, threads: usize) -> Vec<(String, Vec<u8>)> {
        let logs = gnss::Logs::read(
            &[(sim.join("rtk.nmea").as_path(), Default::default())],
            false,
        )
        .unwrap();
        let mut config = PipelineConfig::default();
        config.run.chunk_sweeps = 3;
        std::fs::create_dir_all(out.parent().unwrap()).unwrap();
        let inputs = Inputs {
            capture: &sim.join("capture.pcap"),
            capture_opts: &Default::default(),
            logs: &logs,
            estimate: &Default::default(),
            config: &config,
            output: out,
            system_identifier: "test",
            force: false,
            sidecars: true,
        };
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| georeference(inputs, &|_| {})).unwrap();
        // Every file the run wrote but the report, which holds the run's timings.
        let mut files: Vec<(String, Vec<u8>)> = std::fs::read_dir(out.parent().unwrap())
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| !p.to_string_lossy().contains(".report."))
            .map(|p| {
                let name = p.file_name().unwrap().to_string_lossy().into_owned();
                (name, std::fs::read(&p).unwrap())
            })
            .collect();
        files.sort();
        files
    }

    /// However the threads keep pace (one rayon thread or two; the decoders of both passes,
    /// or the write thread, far slower than the rest), a seeded drive gives the same bytes in
    /// the cloud, the trajectory, the poses and the pictures, as LAS and as COPC.
    #[test]
    fn the_same_bytes_whatever_the_pace() {
        let dir = std::env::temp_dir().join(format!("fusion-pace-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let sim = dir.join("sim");
        let mut path = sim::default_path();
        path.duration_s = Some(3.0);
        let config = sim::SimConfig::default();
        sim::simulate(sim::default_scene(), path, &config, &sim, &|_| {}).unwrap();
        for cloud in ["cloud.las", "cloud.copc.laz"] {
            let mut runs = Vec::new();
            for (k, (threads, decode_us, write_us)) in
                [(2, 0, 0), (1, 0, 0), (2, 20_000, 0), (2, 0, 40_000)]
                    .into_iter()
                    .enumerate()
            {
                pace::DECODE_US.store(decode_us, Ordering::Relaxed);
                pace::WRITE_US.store(write_us, Ordering::Relaxed);
                runs.push(run(&sim, &dir.join(format!("run{k}")).join(cloud), threads));
                pace::DECODE_US.store(0, Ordering::Relaxed);
                pace::WRITE_US.store(0, Ordering::Relaxed);
            }
            assert!(
                runs[0].len() >= 6,
                "{:?}",
                runs[0].iter().map(|f| &f.0).collect::<Vec<_>>()
            );
            assert!(runs[0].iter().any(|(n, b)| n == cloud && b.len() > 100_000));
            for (k, other) in runs.iter().enumerate().skip(1) {
                for ((a, x), (b, y)) in runs[0].iter().zip(other) {
                    assert_eq!(a, b);
                    assert!(x == y, "{cloud}: {a} differs in run {k}");
                }
            }
            for k in 0..4 {
                std::fs::remove_dir_all(dir.join(format!("run{k}"))).unwrap();
            }
        }
        let _ = std::fs::remove_dir_all(&dir);
    }
}
