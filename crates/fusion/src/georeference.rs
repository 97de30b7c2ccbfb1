//! The whole georeferencing flow behind one call: GNSS fixes and a capture in, a LAS/LAZ
//! cloud out, with the trajectory, the poses and what each step did.
//!
//! [`georeference`] estimates the trajectory from the fixes, runs the first pass
//! (`crate::poses::estimate_poses`: every sweep registered and solved with the GNSS; left
//! out with `pose.estimator = false`), then the pipeline (`crate::pipeline::process`) into
//! the cloud. The sidecar files (trajectory CSV, report) are the caller's: everything they
//! need is in [`Georeferenced`].

use std::path::Path;
use std::time::Instant;

use gnss::{EstimateOptions, EstimateReport, Fix, Trajectory};
use vlp16::FrameReader;

use crate::pipeline::{ProcessReport, Progress};
use crate::poses::PoseReport;
pub use crate::time_sync::TimeSync;
use crate::track::PoseTrack;
use crate::{Error, LasOptions, LasWriter, PipelineConfig};
use crate::{LasSummary, Result};

/// What [`georeference`] is given.
#[derive(Clone, Copy, Debug)]
pub struct Inputs<'a> {
    /// The capture (pcap or pcapng).
    pub capture: &'a Path,
    /// How to read it.
    pub capture_opts: &'a vlp16::Options,
    /// The fixes of each GNSS source (as `gnss::read_log` gives them), in any order.
    pub fixes: &'a [Vec<Fix>],
    /// How the trajectory is estimated from them (CRS, motion model, fusion of sources).
    pub estimate: &'a EstimateOptions,
    /// The pipeline: time sync, extrinsics, the estimator, stages.
    pub config: &'a PipelineConfig,
    /// The cloud (LAS, or LAZ by its extension).
    pub output: &'a Path,
    /// The LAS header's system identifier.
    pub system_identifier: &'a str,
    /// Runs even where the capture's own GPS (`$GPRMC`) puts it far from every fix.
    pub force: bool,
}

/// What a run produced.
#[derive(Debug)]
pub struct Georeferenced {
    /// The GNSS trajectory (antenna), in the output CRS.
    pub trajectory: Trajectory,
    /// What the trajectory estimate did.
    pub estimate: EstimateReport,
    /// The pipeline's counts and times.
    pub report: ProcessReport,
    /// The cloud's header, as written.
    pub las: LasSummary,
    /// With the estimator: the pose of every sweep, and what the first pass did (sweeps
    /// registered, degenerate, not registered).
    pub poses: Option<(PoseTrack, PoseReport)>,
    /// How LiDAR and GNSS were put on one time base.
    pub time_sync: TimeSync,
    /// How much of the cloud is survey grade, by RTK state and trajectory sigma.
    pub verdict: crate::verdict::Verdict,
    /// What decoding the capture counted, skipped and lost (damaged places, dropped packets).
    pub capture: vlp16::Stats,
    /// What the capture's first look found (model, sensors, timing).
    pub detection: vlp16::Detection,
    /// Wall-clock seconds of each phase, in order: `gnss` (the trajectory estimated), `first
    /// pass` (with the estimator), `pipeline`.
    pub phases: Vec<(&'static str, f64)>,
}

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

/// Runs the whole flow: the trajectory from `inputs.fixes`, the first pass, the pipeline into
/// `inputs.output`, a target of `tx`: the cloud gets its name when the caller commits `tx`
/// with whatever else the run writes, and never a partial one. `progress` is told the share
/// of the trajectory's time covered as the pipeline goes.
///
/// ```no_run
/// # fn main() -> Result<(), Box<dyn std::error::Error>> {
/// let fixes = vec![gnss::read_log("rtk.nmea".as_ref(), &Default::default())?.fixes];
/// let cloud = std::path::Path::new("cloud.laz");
/// let mut tx = outputs::Transaction::begin(&[cloud], &["capture.pcap".as_ref()])?;
/// let run = lidarfuse_fusion::georeference::georeference(
///     lidarfuse_fusion::georeference::Inputs {
///         capture: "capture.pcap".as_ref(),
///         capture_opts: &Default::default(),
///         fixes: &fixes,
///         estimate: &Default::default(),
///         config: &lidarfuse_fusion::PipelineConfig::default(),
///         output: cloud,
///         system_identifier: "my tool",
///         force: false,
///     },
///     &mut tx,
///     &|_| {},
/// )?;
/// tx.commit()?;
/// println!("{} points written", run.report.written);
/// # Ok(()) }
/// ```
pub fn georeference(
    inputs: Inputs<'_>,
    tx: &mut outputs::Transaction,
    progress: &(dyn Fn(Progress) + Sync),
) -> Result<Georeferenced> {
    let Inputs {
        capture,
        capture_opts,
        config,
        ..
    } = inputs;
    let mut phases = Vec::new();
    let mut lap = Instant::now();
    let mut phase = |name, phases: &mut Vec<_>| {
        phases.push((name, lap.elapsed().as_secs_f64()));
        lap = Instant::now();
    };
    let open = || {
        FrameReader::open(capture, capture_opts).map_err(|e| Error::Input {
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
        check_place(capture, reader.detection(), inputs.fixes)?;
        checked = Some(reader);
    }
    let (trajectory, estimate) = gnss::estimate(inputs.fixes, inputs.estimate)?;
    phase("gnss", &mut phases);
    let mut estimated = None;
    if config.pose.estimator {
        let mut reader = match checked.take() {
            Some(r) => r,
            None => open()?,
        };
        let found = crate::poses::estimate_poses(&mut reader, &trajectory, config)
            .map_err(in_capture("estimating the poses of"))?;
        estimated = Some(found);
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
        report.frames_outside,
    );
    let verdict = crate::verdict::verdict(&las.by_second, &trajectory, inputs.fixes);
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
    })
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
