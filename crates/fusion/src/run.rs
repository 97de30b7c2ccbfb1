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

/// Share of the points a run may lose before it says so even when told to be quiet
/// ([`Georeferenced::lost`]).
pub const LOST_SAID_SHARE: f64 = 0.01;

/// What a run lost of what the capture held, whatever the reason.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Lost {
    /// Points lost (those of packets not decoded estimated at the capture's points per
    /// packet).
    pub points: u64,
    /// Points there were: decoded, and those of the packets not decoded.
    pub of: u64,
    /// Why, as `reason count` phrases, largest first.
    pub reasons: Vec<String>,
}

impl Lost {
    /// The share lost, 0 to 1.
    pub fn share(&self) -> f64 {
        self.points as f64 / self.of.max(1) as f64
    }
}

impl Georeferenced {
    /// The points this run lost: in packets it did not decode (of doubtful time, damaged,
    /// of the wrong length) and decoded but not placed (sweeps outside the trajectory,
    /// points without a pose). What the stages drop is asked for and not counted.
    pub fn lost(&self) -> Lost {
        let c = &self.capture;
        let r = &self.report;
        let per_packet = r.points_in as f64 / c.data_packets.max(1) as f64;
        let packets = |n: u64| (n as f64 * per_packet).round() as u64;
        let undecoded = [
            (c.clock_doubtful_packets, "in packets of doubtful time"),
            (c.bad_data_packets, "in damaged data packets"),
            (c.wrong_length, "in datagrams of the wrong length"),
        ]
        .map(|(n, why)| (packets(n), why));
        let not_decoded: u64 = undecoded.iter().map(|(n, _)| n).sum();
        let not_placed = [
            (r.points_outside, "in sweeps outside the trajectory"),
            (r.unposed, "without a pose"),
        ];
        let mut reasons: Vec<(u64, String)> = undecoded
            .into_iter()
            .chain(not_placed)
            .filter(|(n, _)| *n > 0)
            .map(|(n, why)| (n, format!("{n} {why}")))
            .collect();
        reasons.sort_by_key(|r| std::cmp::Reverse(r.0));
        let points = reasons.iter().map(|(n, _)| n).sum();
        Lost {
            points,
            of: r.points_in + not_decoded,
            reasons: reasons.into_iter().map(|(_, why)| why).collect(),
        }
    }
}
