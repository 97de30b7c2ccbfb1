//! What a georeferencing run ([`crate::georeference()`]) is given and what it produced.

use std::path::{Path, PathBuf};

use gnss::{EstimateOptions, EstimateReport, Logs, Trajectory};

use crate::pipeline::ProcessReport;
use crate::poses::PoseReport;
use crate::time_sync::TimeSync;
use crate::track::PoseTrack;
use crate::{LasSummary, PipelineConfig};

/// What [`crate::georeference()`] is given.
#[derive(Clone, Copy, Debug)]
pub struct Inputs<'a> {
    /// The capture (pcap or pcapng).
    pub capture: &'a Path,
    /// How to read it.
    pub capture_opts: &'a vlp16::Options,
    /// The GNSS logs, read ([`gnss::Logs::read`]).
    pub logs: &'a Logs,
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
    /// Writes the files beside the cloud too (see the module doc); without them, the cloud
    /// alone.
    pub sidecars: bool,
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
    /// Wall-clock seconds of each phase, in order: `logs` (the logs' reading, as
    /// [`gnss::Logs::seconds`] says), `gnss` (the trajectory estimated), `first pass` (with the
    /// estimator), `pipeline`, `sidecars` (with them; the JSON report, written during it, lists
    /// the others).
    pub phases: Vec<(&'static str, f64)>,
    /// Wall-clock seconds of the whole run, the logs' reading included.
    pub seconds: f64,
    /// The files written beside the cloud.
    pub sidecars: Vec<PathBuf>,
}
