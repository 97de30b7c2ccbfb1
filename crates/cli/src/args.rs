//! Command-line flags: what the user typed, validated, with no I/O. Each subcommand's flags
//! convert into the library's options in one place.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand};
use lidarfuse::timebase::UtcTime;
use lidarfuse::vlp16::{self, clock::TimeAnchor, Model, SensorFrame};

/// Georeferenced point clouds from a Velodyne capture and GNSS logs.
#[derive(Debug, Parser)]
#[command(name = "lidarfuse", version, about, propagate_version = true)]
pub struct Cli {
    /// The subcommand.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Summarise a capture: model, frames, points, time, position packets, what was skipped.
    Info(InfoArgs),
    /// Decode a capture's points (sensor frame) to CSV.
    Decode(DecodeArgs),
}

/// Flags that choose what to decode and how, shared by the capture commands.
#[derive(Debug, Args)]
pub struct CaptureArgs {
    /// The capture file (pcap or pcapng).
    pub capture: PathBuf,
    /// Sensor model instead of detecting it: vlp16, puck-hi-res, hdl32e, vlp32c.
    #[arg(long)]
    pub model: Option<Model>,
    /// VeloView XML calibration file overriding the factory laser table.
    #[arg(long, value_name = "XML")]
    pub calibration: Option<PathBuf>,
    /// UDP destination port of data packets.
    #[arg(long, default_value_t = 2368)]
    pub data_port: u16,
    /// UDP destination port of position packets.
    #[arg(long, default_value_t = 8308)]
    pub position_port: u16,
    /// Only packets from this IPv4 source address.
    #[arg(long, value_name = "IPV4")]
    pub source: Option<std::net::Ipv4Addr>,
    /// Azimuth in degrees at which frames are cut.
    #[arg(long, default_value_t = 0.0, value_name = "DEG")]
    pub cut_azimuth: f64,
    /// Emit points in the ROS frame (x forward, y left) instead of the Velodyne frame (y
    /// forward, x right).
    #[arg(long)]
    pub ros_frame: bool,
    /// UTC time of the first data packet (ISO 8601, e.g. 2019-10-14T18:40:22.5Z), when the
    /// capture has no GPS time.
    #[arg(long, value_name = "UTC", conflicts_with = "time_offset")]
    pub start_time: Option<String>,
    /// Seconds to add to the capture clock to get UTC (the sensor clock is aligned to it).
    #[arg(long, value_name = "SECONDS", allow_hyphen_values = true)]
    pub time_offset: Option<f64>,
    /// Reuse the previous block's azimuth step for a packet's last block (as VeloView does)
    /// instead of interpolating toward the next packet.
    #[arg(long)]
    pub no_cross_packet_interpolation: bool,
}

/// `lidarfuse info`.
#[derive(Debug, Args)]
pub struct InfoArgs {
    /// What to read.
    #[command(flatten)]
    pub capture: CaptureArgs,
    /// Print JSON instead of text.
    #[arg(long)]
    pub json: bool,
}

/// `lidarfuse decode`.
#[derive(Debug, Args)]
pub struct DecodeArgs {
    /// What to read.
    #[command(flatten)]
    pub capture: CaptureArgs,
    /// Output CSV file.
    #[arg(short, long)]
    pub output: PathBuf,
    /// Frames to write, `A..B` (B excluded), `A..` or `A`.
    #[arg(long, value_parser = parse_frames, value_name = "A..B")]
    pub frames: Option<(u64, u64)>,
}

fn parse_frames(s: &str) -> Result<(u64, u64), String> {
    let num = |t: &str| {
        t.trim()
            .parse::<u64>()
            .map_err(|_| format!("'{t}' is not a frame number"))
    };
    match s.split_once("..") {
        Some((a, "")) => Ok((num(a)?, u64::MAX)),
        Some((a, b)) => {
            let (a, b) = (num(a)?, num(b)?);
            if b <= a {
                return Err(format!("empty frame range {a}..{b}"));
            }
            Ok((a, b))
        }
        None => {
            let a = num(s)?;
            Ok((a, a + 1))
        }
    }
}

/// Parses `YYYY-MM-DDTHH:MM:SS[.fff][Z]` as UTC.
fn parse_utc(s: &str) -> Result<UtcTime, String> {
    let bad = || format!("'{s}' is not an ISO 8601 UTC time like 2019-10-14T18:40:22.5Z");
    let t = s.trim().trim_end_matches('Z');
    let (date, time) = t.split_once(['T', ' ']).ok_or_else(bad)?;
    let d: Vec<&str> = date.split('-').collect();
    let (hms, frac) = time.split_once('.').unwrap_or((time, ""));
    let h: Vec<&str> = hms.split(':').collect();
    if d.len() != 3 || h.len() != 3 || frac.len() > 9 || !frac.bytes().all(|b| b.is_ascii_digit()) {
        return Err(bad());
    }
    let n = |x: &str| x.parse::<u32>().map_err(|_| bad());
    let nanos = if frac.is_empty() {
        0
    } else {
        n(frac)? * 10u32.pow(9 - frac.len() as u32)
    };
    let year = d[0].parse::<i32>().map_err(|_| bad())?;
    UtcTime::from_civil(
        year,
        n(d[1])?,
        n(d[2])?,
        n(h[0])?,
        n(h[1])?,
        n(h[2])?,
        nanos,
    )
    .ok_or_else(bad)
}

impl TryFrom<&CaptureArgs> for vlp16::Options {
    type Error = anyhow::Error;

    fn try_from(a: &CaptureArgs) -> anyhow::Result<Self> {
        if !(0.0..360.0).contains(&a.cut_azimuth) {
            anyhow::bail!("--cut-azimuth {} is not in 0..360 degrees", a.cut_azimuth);
        }
        // Absolute time: the user's word wins over what the capture offers.
        let time = match (&a.start_time, a.time_offset) {
            (Some(s), _) => TimeAnchor::Start(parse_utc(s).map_err(anyhow::Error::msg)?),
            (None, Some(dt)) => TimeAnchor::CaptureOffset(dt),
            (None, None) => TimeAnchor::Auto,
        };
        Ok(vlp16::Options {
            data_port: a.data_port,
            position_port: a.position_port,
            source_addr: a.source,
            model: a.model,
            calibration_xml: a.calibration.clone(),
            frame: if a.ros_frame {
                SensorFrame::Ros
            } else {
                SensorFrame::Velodyne
            },
            cut_azimuth_cdeg: (a.cut_azimuth * 100.0).round() as u16 % 36_000,
            time,
            interpolate_across_packets: !a.no_cross_packet_interpolation,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frame_ranges() {
        assert_eq!(parse_frames("2..5"), Ok((2, 5)));
        assert_eq!(parse_frames("7"), Ok((7, 8)));
        assert_eq!(parse_frames("3.."), Ok((3, u64::MAX)));
        assert!(parse_frames("5..2").is_err());
        assert!(parse_frames("x").is_err());
    }

    #[test]
    fn utc_times() {
        let t = parse_utc("2019-10-14T18:40:22.5Z").unwrap();
        assert_eq!(t.to_string(), "2019-10-14T18:40:22.500000Z");
        assert!(parse_utc("2019-13-14T18:40:22").is_err());
        assert!(parse_utc("yesterday").is_err());
    }
}
