//! A capture's summary, as `lidarfuse info` prints it.

use std::path::Path;

use crate::capture::Container;
use crate::clock::TimeSource;
use crate::error::Result;
use crate::reader::{Detection, Options, PositionSummary, Stats, SweepReader};

/// Sweep counts.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct SweepCounts {
    /// All sweeps.
    pub total: u64,
    /// Sweeps that began and ended at the cut angle without loss.
    pub complete: u64,
    /// The others (first, last, or with lost packets).
    pub partial: u64,
    /// Mean points per complete sweep.
    pub mean_points_complete: f64,
}

/// Absolute time of the capture.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct TimeInfo {
    /// Where it came from.
    pub source: TimeSource,
    /// First data packet, UTC, ISO 8601.
    pub first_utc: Option<String>,
    /// Last data packet, UTC, ISO 8601.
    pub last_utc: Option<String>,
    /// First data packet, GPS seconds since 1980-01-06.
    pub first_gps_s: Option<f64>,
    /// Last data packet, GPS seconds since 1980-01-06.
    pub last_gps_s: Option<f64>,
    /// Last minus first, seconds.
    pub duration_s: f64,
    /// Median of capture clock minus UTC, seconds.
    pub host_clock_minus_utc_s: Option<f64>,
    /// With GPS time: packet time minus the RMC second it carried, seconds.
    pub gps_lag_s: Option<f64>,
}

/// Everything `lidarfuse info` reports.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Info {
    /// The capture file.
    pub path: String,
    /// Model, return mode and timing.
    pub detection: Detection,
    /// Rotation rate, revolutions per minute.
    pub rpm: Option<f64>,
    /// Sweep counts.
    pub sweeps: SweepCounts,
    /// Points decoded.
    pub points: u64,
    /// Time.
    pub time: TimeInfo,
    /// Position packets.
    pub positions: PositionSummary,
    /// Everything counted, skipped or lost.
    pub stats: Stats,
    /// The container: pcap, pcapng, or a ROS recording's format.
    pub container: Container,
    /// A ROS recording's topics (empty for a pcap).
    pub topics: Vec<TopicInfo>,
}

/// One topic of a ROS recording, from reading every message.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct TopicInfo {
    /// The topic name.
    pub name: String,
    /// Its message type (ROS 2 spelling).
    pub type_name: String,
    /// What it carries: `velodyne-scan`, `nav-sat-fix`, ..., or `other`.
    pub kind: bags::Kind,
    /// Messages on it.
    pub messages: u64,
    /// Log time of its first message (UTC, the recording computer's clock).
    pub first_utc: Option<String>,
    /// Log time of its last message.
    pub last_utc: Option<String>,
    /// Seconds between them.
    pub duration_s: f64,
    /// Whether its packets are the ones decoded.
    pub decoded: bool,
}

/// Decodes the whole capture at `path` and summarises it, holding one sweep at a time.
///
/// ```
/// # let path = std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"),
/// #     "/../../../shared/data/real/mrpt-velodyne/sample_velodyne_vlp16_gps.pcap"));
/// # if !path.exists() { return; }
/// let info = lidarfuse_vlp16::info(path, &lidarfuse_vlp16::Options::default()).unwrap();
/// assert_eq!(info.stats.data_packets, 293);
/// assert_eq!(info.positions.pps_counts[2], 57); // all locked
/// ```
pub fn info(path: &Path, options: &Options) -> Result<Info> {
    let mut reader = SweepReader::open(path, options)?;
    let mut sweeps = SweepCounts::default();
    let mut complete_points = 0u64;
    while let Some(f) = reader.next_sweep()? {
        sweeps.total += 1;
        if f.complete {
            sweeps.complete += 1;
            complete_points += f.points.len() as u64;
        } else {
            sweeps.partial += 1;
        }
    }
    if sweeps.complete > 0 {
        sweeps.mean_points_complete = complete_points as f64 / sweeps.complete as f64;
    }
    let stats = reader.stats();
    let span = reader.time_span();
    let container = reader.container();
    let topics = match container {
        Container::Bag(_) => bags::inventory(path)?
            .1
            .into_iter()
            .map(|t| TopicInfo {
                decoded: reader.lidar_topic() == Some(t.topic.name.as_str()),
                name: t.topic.name,
                type_name: t.topic.type_name,
                kind: t.topic.kind,
                messages: t.messages,
                first_utc: t.span.map(|s| s.0.to_string()),
                last_utc: t.span.map(|s| s.1.to_string()),
                duration_s: t.span.map_or(0.0, |s| s.1.seconds_since(s.0)),
            })
            .collect(),
        _ => Vec::new(),
    };
    Ok(Info {
        path: path.display().to_string(),
        detection: reader.detection().clone(),
        rpm: reader.rpm(),
        sweeps,
        points: stats.points,
        time: TimeInfo {
            source: reader.time_source(),
            first_utc: span.map(|s| s.0.to_utc().to_string()),
            last_utc: span.map(|s| s.1.to_utc().to_string()),
            first_gps_s: span.map(|s| s.0.as_seconds_f64()),
            last_gps_s: span.map(|s| s.1.as_seconds_f64()),
            duration_s: span.map_or(0.0, |s| {
                s.1.as_nanos().saturating_sub(s.0.as_nanos()) as f64 * 1e-9
            }),
            host_clock_minus_utc_s: reader.host_clock_minus_utc_s(),
            gps_lag_s: reader.gps_lag_s(),
        },
        positions: reader.positions().clone(),
        stats,
        container,
        topics,
    })
}
