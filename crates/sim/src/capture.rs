//! Writing the simulated sensor's traffic as a capture file, as tcpdump or Wireshark would on
//! the laptop: Ethernet, IPv4 and UDP around each packet, in pcap (microsecond) or pcapng, with
//! the laptop's clock (an offset and a jitter from the sensor's GPS time); or as a ROS 2 MCAP
//! recording, as `ros2 bag record` would of the velodyne driver and an NMEA driver.

use std::io::{self, Write};
use std::net::SocketAddrV4;

use vlp16::capture::write::{PcapngWriter, Resolution};

use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use timebase::{UtcTime, MICROS_PER_HOUR};
use vlp16::raw::layout;

use crate::lidar::Lidar;
use crate::rng::Rng;

/// Capture container.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum CaptureFormat {
    /// Classic pcap, microsecond timestamps.
    Pcap,
    /// pcapng, one interface, microsecond resolution.
    Pcapng,
    /// ROS 2 MCAP: `/velodyne_packets` (VelodyneScan, one rotation's packets per message, each
    /// packet stamped with the laptop's receive time), `/fix` (NavSatFix) and `/nmea_sentence`
    /// (nmea_msgs Sentence) from the RTK receiver, zstd chunks. No position packets: the
    /// velodyne driver does not record them.
    Mcap,
}

/// Capture settings.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CaptureOptions {
    /// Container.
    pub format: CaptureFormat,
    /// Laptop clock minus true UTC, seconds.
    pub host_offset_s: f64,
    /// One-sigma of the laptop's receive-time jitter, seconds (always late, never early).
    pub host_jitter_s: f64,
    /// Send position packets with `$GPRMC` and PPS locked (one per ten data packets).
    pub position_packets: bool,
}

impl Default for CaptureOptions {
    fn default() -> Self {
        CaptureOptions {
            format: CaptureFormat::Pcap,
            host_offset_s: 0.0,
            host_jitter_s: 0.0002,
            position_packets: true,
        }
    }
}

/// What was written.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct CaptureSummary {
    /// Data packets written.
    pub data_packets: u64,
    /// Data packets lost on purpose.
    pub lost_packets: u64,
    /// Position packets written.
    pub position_packets: u64,
}

const DATA_PORT: u16 = 2368;
const POSITION_PORT: u16 = 8308;
const SENSOR_IP: [u8; 4] = [192, 168, 1, 201];
const BROADCAST_IP: [u8; 4] = [255, 255, 255, 255];
/// Packets generated per parallel batch (about 1.3 s of single-return data).
const BATCH: u64 = 1024;

/// Where the antenna is at an instant: WGS84 latitude and longitude (degrees), ground speed
/// (m/s) and course (degrees), for the position packets' `$GPRMC`.
pub type AntennaAt<'f> = dyn Fn(f64) -> (f64, f64, f64, f64) + Sync + 'f;

/// Writes the whole drive's traffic as pcap or pcapng. `start` is the UTC instant of the
/// drive's t = 0; the sensor clock is UTC microseconds past the hour (as a GPS-synchronised
/// VLP-16's). `progress` is told the share of the drive's packets written (0 to 1).
pub fn write_capture(
    w: &mut impl Write,
    lidar: &Lidar<'_>,
    start: UtcTime,
    opts: &CaptureOptions,
    antenna: &AntennaAt<'_>,
    seed: u64,
    progress: &dyn Fn(f64),
) -> io::Result<CaptureSummary> {
    let mut summary = CaptureSummary::default();
    let mut out = Sink::new(w, opts.format)?;
    let period = lidar.packet_period_ns();
    let mut frame = Vec::with_capacity(1300);
    each_packet(lidar, start, progress, |k, sent, p| {
        if let Some(p) = p {
            let host = host_time(sent, opts, seed, 2 * k);
            udp_frame(&mut frame, DATA_PORT, &p[..]);
            out.frame(host, &frame)?;
            summary.data_packets += 1;
        } else {
            summary.lost_packets += 1;
        }
        if opts.position_packets && k % 10 == 5 {
            let t_s = (lidar.packet_time_ns(k) + period) as f64 * 1e-9;
            let payload = position_packet(sent, antenna(t_s));
            let host = host_time(sent, opts, seed, 2 * k + 1);
            udp_frame(&mut frame, POSITION_PORT, &payload);
            out.frame(host, &frame)?;
            summary.position_packets += 1;
        }
        Ok(())
    })?;
    Ok(summary)
}

/// A GNSS message of a recording: log time, topic (0 `/fix`, 1 `/nmea_sentence`), bytes.
pub type GnssMessage = (UtcTime, usize, Vec<u8>);

/// Writes the drive as a ROS 2 MCAP recording ([`CaptureFormat::Mcap`]): the LiDAR's packets
/// stamped with the laptop's receive times (to the microsecond, as a pcap's), and `gnss`
/// messages (sorted by log time) between them.
pub fn write_bag<W: Write + io::Seek>(
    w: W,
    lidar: &Lidar<'_>,
    start: UtcTime,
    opts: &CaptureOptions,
    gnss: &[GnssMessage],
    seed: u64,
    progress: &dyn Fn(f64),
) -> io::Result<CaptureSummary> {
    use bags::msg::{self, Kind};
    let bad = |e: bags::WriteError| io::Error::other(e.to_string());
    let mut bag = bags::BagWriter::new(w).map_err(bad)?;
    let scans = bag
        .topic("/velodyne_packets", Kind::VelodyneScan)
        .map_err(bad)?;
    let topics = [
        bag.topic("/fix", Kind::NavSatFix).map_err(bad)?,
        bag.topic("/nmea_sentence", Kind::NmeaSentence)
            .map_err(bad)?,
    ];
    // The velodyne driver's scan: as many packets as one rotation takes.
    let per_scan = (60e9 / lidar.rpm() / lidar.packet_period_ns() as f64).ceil() as usize;
    let mut summary = CaptureSummary::default();
    type Scan = Vec<(i64, Box<[u8; layout::DATA_PACKET_LEN]>)>;
    let mut scan: Scan = Vec::with_capacity(per_scan);
    let mut next_gnss = 0;
    let mut flush = |bag: &mut bags::BagWriter<W>, scan: &mut Scan| -> io::Result<()> {
        let Some(&(last, _)) = scan.last() else {
            return Ok(());
        };
        let log = UtcTime::from_nanos(last);
        while let Some((t, topic, data)) = gnss.get(next_gnss).filter(|g| g.0 <= log) {
            bag.write(topics[*topic], *t, data).map_err(bad)?;
            next_gnss += 1;
        }
        let packets: Vec<(i64, &[u8])> = scan.iter().map(|(t, p)| (*t, &p[..])).collect();
        let m = msg::encode_packets(
            msg::Kind::VelodyneScan,
            bags::Encoding::Cdr,
            last,
            "velodyne",
            &packets,
        );
        bag.write(scans, log, &m).map_err(bad)?;
        scan.clear();
        Ok(())
    };
    each_packet(lidar, start, progress, |k, sent, p| {
        let Some(p) = p else {
            summary.lost_packets += 1;
            return Ok(());
        };
        let host = host_time(sent, opts, seed, 2 * k)
            .as_nanos()
            .div_euclid(1000)
            * 1000;
        scan.push((host, Box::new(*p)));
        summary.data_packets += 1;
        if scan.len() == per_scan {
            flush(&mut bag, &mut scan)?;
        }
        Ok(())
    })?;
    flush(&mut bag, &mut scan)?;
    for (t, topic, data) in &gnss[next_gnss..] {
        bag.write(topics[*topic], *t, data).map_err(bad)?;
    }
    bag.finish().map_err(bad)?;
    Ok(summary)
}

/// Calls `f` with each packet's index, send time (UTC) and bytes (`None` when it is lost),
/// generating the packets in parallel batches.
fn each_packet(
    lidar: &Lidar<'_>,
    start: UtcTime,
    progress: &dyn Fn(f64),
    mut f: impl FnMut(u64, UtcTime, Option<&[u8; layout::DATA_PACKET_LEN]>) -> io::Result<()>,
) -> io::Result<()> {
    let n = lidar.packet_count();
    let period = lidar.packet_period_ns();
    let mut k0 = 0;
    while k0 < n {
        let k1 = (k0 + BATCH).min(n);
        let packets: Vec<Option<Box<[u8; layout::DATA_PACKET_LEN]>>> = (k0..k1)
            .into_par_iter()
            .map(|k| {
                if lidar.lost(k) {
                    return None;
                }
                let mut p = Box::new([0u8; layout::DATA_PACKET_LEN]);
                let t = start.add_nanos(lidar.packet_time_ns(k));
                lidar.data_packet(k, micros_past_hour(t), &mut p, None);
                Some(p)
            })
            .collect();
        for (i, p) in packets.iter().enumerate() {
            let k = k0 + i as u64;
            let sent = start.add_nanos(lidar.packet_time_ns(k) + period);
            f(k, sent, p.as_deref())?;
        }
        k0 = k1;
        progress(k1 as f64 / n as f64);
    }
    Ok(())
}

/// Sensor clock: UTC microseconds past the hour.
pub fn micros_past_hour(t: UtcTime) -> u32 {
    (t.as_nanos()
        .div_euclid(1000)
        .rem_euclid(i64::from(MICROS_PER_HOUR))) as u32
}

fn host_time(sent: UtcTime, opts: &CaptureOptions, seed: u64, key: u64) -> UtcTime {
    let jitter = (Rng::keyed(seed ^ 0x7157, key).normal() * opts.host_jitter_s).abs();
    sent.add_nanos(((opts.host_offset_s + jitter) * 1e9).round() as i64)
}

/// A position packet (VLP-16 manual, section 9.3): timestamp, PPS locked, `$GPRMC` of the
/// last whole UTC second.
fn position_packet(
    sent: UtcTime,
    (lat, lon, speed_mps, course_deg): (f64, f64, f64, f64),
) -> Vec<u8> {
    let mut p = vec![0u8; layout::POSITION_PACKET_LEN];
    p[layout::POSITION_TIMESTAMP..layout::POSITION_TIMESTAMP + 4]
        .copy_from_slice(&micros_past_hour(sent).to_le_bytes());
    p[layout::POSITION_PPS] = 2;
    let whole = UtcTime::from_nanos(sent.as_nanos().div_euclid(1_000_000_000) * 1_000_000_000);
    let text = whole.to_string(); // 2019-10-14T18:40:22.000000Z
    let (date, time) = (&text[..10], &text[11..19]);
    let hhmmss = time.replace(':', "");
    let ddmmyy = format!("{}{}{}", &date[8..10], &date[5..7], &date[2..4]);
    let body = format!(
        "GPRMC,{hhmmss},A,{},{},{:.1},{:.1},{ddmmyy},,,A",
        nmea_angle(lat, 2, ['N', 'S']),
        nmea_angle(lon, 3, ['E', 'W']),
        speed_mps * 3600.0 / 1852.0,
        course_deg.rem_euclid(360.0),
    );
    let sentence = format!("${body}*{:02X}\r\n", body.bytes().fold(0u8, |a, b| a ^ b));
    let n = sentence.len().min(layout::POSITION_NMEA_LEN);
    p[layout::POSITION_NMEA..layout::POSITION_NMEA + n].copy_from_slice(&sentence.as_bytes()[..n]);
    p
}

/// `ddmm.mmmmm,N` (or `dddmm.mmmmm,E`).
pub fn nmea_angle(deg: f64, width: usize, hemi: [char; 2]) -> String {
    let h = if deg < 0.0 { hemi[1] } else { hemi[0] };
    let a = deg.abs();
    let mut d = a.floor();
    let mut m = (a - d) * 60.0;
    if (m * 1e7).round() >= 600_000_000.0 {
        d += 1.0;
        m = 0.0;
    }
    format!("{:0width$}{:010.7},{h}", d as u32, m, width = width)
}

/// Ethernet + IPv4 + UDP around `payload`, from the sensor to broadcast.
fn udp_frame(out: &mut Vec<u8>, port: u16, payload: &[u8]) {
    let from = SocketAddrV4::new(SENSOR_IP.into(), port);
    let to = SocketAddrV4::new(BROADCAST_IP.into(), port);
    vlp16::capture::write::udp_frame(out, from, to, payload);
}

/// Where the frames go: a classic pcap (microseconds) written here, or pcapng through
/// vlp16's writer (microsecond interface, as tcpdump writes).
enum Sink<'w, W: Write> {
    Pcap(&'w mut W),
    Pcapng(PcapngWriter<&'w mut W>),
}

impl<'w, W: Write> Sink<'w, W> {
    /// Writes the file header.
    fn new(w: &'w mut W, f: CaptureFormat) -> io::Result<Self> {
        match f {
            CaptureFormat::Pcap => {
                w.write_all(&0xA1B2_C3D4u32.to_le_bytes())?;
                w.write_all(&2u16.to_le_bytes())?;
                w.write_all(&4u16.to_le_bytes())?;
                w.write_all(&[0; 8])?;
                w.write_all(&65_535u32.to_le_bytes())?;
                w.write_all(&1u32.to_le_bytes())?;
                Ok(Sink::Pcap(w))
            }
            CaptureFormat::Pcapng => Ok(Sink::Pcapng(PcapngWriter::with_resolution(
                w,
                Resolution::Micros,
            )?)),
            CaptureFormat::Mcap => Err(io::Error::other(
                "an MCAP recording is written by write_bag",
            )),
        }
    }

    /// Writes one frame captured at `t` (UTC, to the microsecond).
    fn frame(&mut self, t: UtcTime, frame: &[u8]) -> io::Result<()> {
        match self {
            Sink::Pcap(w) => {
                let us = t.as_nanos().div_euclid(1000);
                w.write_all(&(us.div_euclid(1_000_000) as u32).to_le_bytes())?;
                w.write_all(&(us.rem_euclid(1_000_000) as u32).to_le_bytes())?;
                w.write_all(&(frame.len() as u32).to_le_bytes())?;
                w.write_all(&(frame.len() as u32).to_le_bytes())?;
                w.write_all(frame)
            }
            Sink::Pcapng(w) => w.frame(t, frame),
        }
    }
}
