//! The capture decoder: datagrams in, sweeps of points with absolute times out.
//!
//! [`SweepReader`] reads a capture twice: a short first look (the first
//! [`PRESCAN_DATAGRAMS`] datagrams) detects the model and return mode and finds the time
//! anchor, then the stream is decoded from the start. Memory stays bounded by one sweep.

use std::net::Ipv4Addr;
use std::path::{Path, PathBuf};

use timebase::GpsTime;

use crate::calibration::Calibration;
use crate::capture::{ContainerStats, Datagram, PacketReader};
use crate::clock::{Clock, ClockEvidence, TimeAnchor, TimeSource};
use crate::error::{Error, Result};
use crate::geometry::Geometry;
use crate::nmea::{self, Rmc, Sentence};
use crate::point::Point;
use crate::point::SensorFrame;
use crate::raw::{layout, DataPacket, PositionPacket, PpsStatus, ReturnMode};
use crate::sweep::{Sweep, SweepSplitter};
use crate::Model;

/// How many datagrams the first look reads at most.
pub const PRESCAN_DATAGRAMS: usize = 20_000;
/// How many packets the first look reads of an input without position packets (a ROS
/// recording's packet topic): no GPS time to wait for, and each packet read twice is a
/// decompressed one (0.8 s of a VLP-16 gives the timing and the clock's alignment: the least
/// delayed of 600 packets).
pub const PRESCAN_WITHOUT_POSITIONS: usize = 600;
/// Data packets whose timing the model detection measures.
const TIMING_PACKETS: usize = 200;

/// What to decode and how; every field has a working default.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Options {
    /// UDP destination port of data packets (default 2368).
    pub data_port: u16,
    /// UDP destination port of position packets (default 8308).
    pub position_port: u16,
    /// Only packets from this IPv4 source (default: any).
    pub source_addr: Option<Ipv4Addr>,
    /// Force the sensor model instead of detecting it.
    pub model: Option<Model>,
    /// A VeloView XML calibration file overriding the factory laser table.
    pub calibration_xml: Option<PathBuf>,
    /// Axes of the output points (default: the Velodyne manual's frame).
    pub frame: SensorFrame,
    /// Azimuth at which sweeps are cut, 0.01 degree (default 0).
    pub cut_azimuth_cdeg: u16,
    /// How to find absolute time (default: the best source the capture offers).
    pub time: TimeAnchor,
    /// Interpolate the last block's azimuth toward the next packet (default true); false
    /// reuses the previous block's step, as VeloView does.
    pub interpolate_across_packets: bool,
    /// The topic of Velodyne packets in a ROS recording (default: its only one).
    pub lidar_topic: Option<String>,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            data_port: 2368,
            position_port: 8308,
            source_addr: None,
            model: None,
            calibration_xml: None,
            frame: SensorFrame::Velodyne,
            cut_azimuth_cdeg: 0,
            time: TimeAnchor::Auto,
            interpolate_across_packets: true,
            lidar_topic: None,
        }
    }
}

/// Counts of everything seen, skipped or lost while decoding.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub struct Stats {
    /// Container and link layer counts.
    pub container: ContainerStats,
    /// Data packets decoded.
    pub data_packets: u64,
    /// Position packets read.
    pub position_packets: u64,
    /// UDP datagrams to other ports.
    pub other_ports: u64,
    /// Datagrams from other source addresses (when a source filter is set).
    pub other_sources: u64,
    /// Datagrams to the data or position port with the wrong length.
    pub wrong_length: u64,
    /// Data packets with a bad block flag, azimuth, timestamp or return mode.
    pub bad_data_packets: u64,
    /// Data packets whose product id or return mode differs from the first packet's.
    pub foreign_data_packets: u64,
    /// Position packets with a bad timestamp.
    pub bad_position_packets: u64,
    /// Data packets missing, judged from time gaps between consecutive packets.
    pub dropped_packets: u64,
    /// Number of such gaps.
    pub time_gaps: u64,
    /// Data packets whose time is before the previous packet's.
    pub time_backwards: u64,
    /// Returns decoded (points).
    pub points: u64,
    /// NMEA sentences in position packets with a bad checksum or field.
    pub nmea_errors: u64,
    /// Steps of the sensor clock against the capture clock, found and repaired
    /// ([`crate::clock::Clock`]).
    pub clock_steps: u64,
    /// Their total correction, ns (a step back of 2 s is +2e9).
    pub clock_step_correction_ns: i64,
    /// Steps of the capture clock while the sensor clock held to the GPS, found and followed
    /// ([`crate::clock::Clock`]): the sensor's time is kept.
    pub capture_clock_steps: u64,
    /// Their total, ns (a capture clock put 2 h ahead is +7.2e12).
    pub capture_clock_step_ns: i64,
    /// Data packets not decoded because their time was doubtful (off the clock's usual
    /// offset while a step was being confirmed, or two clocks interleaved).
    pub clock_doubtful_packets: u64,
}

impl Stats {
    /// What was skipped or lost, as `what count` phrases (none for a clean capture).
    ///
    /// ```
    /// let mut s = lidarfuse_vlp16::Stats::default();
    /// assert!(s.losses().is_empty());
    /// s.container.damaged_spots = 1;
    /// s.container.first_damage_offset = Some(4096);
    /// s.container.skipped_bytes = 1264;
    /// s.dropped_packets = 2;
    /// assert_eq!(s.losses(), ["damaged places 1 (first at byte 4096, 1264 bytes skipped)", "dropped packets 2"]);
    /// ```
    pub fn losses(&self) -> Vec<String> {
        let c = &self.container;
        let mut v = Vec::new();
        if self.clock_steps > 0 {
            v.push(format!(
                "sensor clock steps {} (repaired from the capture clock, {:+.3} s in all)",
                self.clock_steps,
                self.clock_step_correction_ns as f64 * 1e-9
            ));
        }
        if self.capture_clock_steps > 0 {
            v.push(format!(
                "capture clock steps {} (the sensor's GPS-locked time kept, {:+.3} s in all)",
                self.capture_clock_steps,
                self.capture_clock_step_ns as f64 * 1e-9
            ));
        }
        if c.damaged_spots > 0 {
            v.push(format!(
                "damaged places {} (first at byte {}, {} bytes skipped)",
                c.damaged_spots,
                c.first_damage_offset.unwrap_or(0),
                c.skipped_bytes
            ));
        }
        let counts = [
            ("not IPv4", c.not_ipv4),
            ("not UDP", c.not_udp),
            ("IP fragments", c.ip_fragments),
            ("truncated records", c.truncated),
            ("trailing bytes", c.trailing_bytes),
            ("other ports", self.other_ports),
            ("other sources", self.other_sources),
            ("wrong length", self.wrong_length),
            ("bad data packets", self.bad_data_packets),
            ("foreign data packets", self.foreign_data_packets),
            ("bad position packets", self.bad_position_packets),
            ("bad NMEA", self.nmea_errors),
            ("dropped packets", self.dropped_packets),
            ("time gaps", self.time_gaps),
            ("time went backwards", self.time_backwards),
            ("packets of doubtful time", self.clock_doubtful_packets),
        ];
        v.extend(
            counts
                .iter()
                .filter(|(_, n)| *n > 0)
                .map(|(k, n)| format!("{k} {n}")),
        );
        v
    }
}

/// What the first look found.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Detection {
    /// The model used.
    pub model: Model,
    /// How it was chosen.
    pub model_reason: String,
    /// The product-id byte of the first data packet.
    pub product_id: u8,
    /// The return mode of the first data packet.
    pub return_mode: ReturnMode,
    /// Median time between consecutive data packets, microseconds (sensor clock).
    pub packet_period_us: Option<f64>,
    /// Latitude and longitude (WGS84 degrees) of the first valid `$GPRMC` of the sensor's own
    /// GPS receiver, where the first look saw one: where the capture was made.
    pub gprmc_deg: Option<[f64; 2]>,
    /// The sensors seen: data packets by IPv4 source address, most first (counted over the
    /// whole capture when the first look saw several).
    pub sources: Vec<SensorSource>,
    /// When several were seen and no source was given: the one decoded (the one with most
    /// data packets), its time taken from its own position packets alone.
    pub chosen_source: Option<Ipv4Addr>,
}

impl Detection {
    /// When the capture holds several sensors: which were seen and which one is decoded, as
    /// a sentence; `None` for one sensor.
    pub fn sensors_note(&self) -> Option<String> {
        if self.sources.len() < 2 {
            return None;
        }
        let seen: Vec<String> = self
            .sources
            .iter()
            .map(|s| format!("{} ({} data packets)", s.addr, s.data_packets))
            .collect();
        let used = match self.chosen_source {
            Some(a) => format!("decoding {a}, the one with most packets (--source to choose)"),
            None => "decoding the one given by --source".into(),
        };
        Some(format!(
            "{} sensors: {}; {used}",
            seen.len(),
            seen.join(", ")
        ))
    }
}

/// One sensor in a capture, known by the address it sends from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub struct SensorSource {
    /// IPv4 source address.
    pub addr: Ipv4Addr,
    /// Its data packets among the first look's datagrams.
    pub data_packets: u64,
}

/// Position packet facts gathered during decoding.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize)]
pub struct PositionSummary {
    /// Position packets by PPS state: absent, synchronizing, locked, error, other.
    pub pps_counts: [u64; 5],
    /// Packets with a readable RMC sentence (any talker).
    pub rmc: u64,
    /// Packets with a readable GGA.
    pub gga: u64,
    /// The first readable RMC.
    pub first_rmc: Option<Rmc>,
    /// The last readable RMC.
    pub last_rmc: Option<Rmc>,
    /// Packets that carry HDL-32E gyro/accelerometer words.
    pub with_imu: u64,
}

/// Decodes a capture sweep by sweep.
pub struct SweepReader<'a> {
    reader: PacketReader<'a>,
    dec: Decoder,
}

/// Everything but the datagram source, so datagrams borrowed from the source can be handled.
struct Decoder {
    options: Options,
    geometry: Geometry,
    detection: Detection,
    clock: Clock,
    splitter: SweepSplitter,
    stats: Stats,
    positions: PositionSummary,
    pending: Option<Pending>,
    ready: std::collections::VecDeque<Sweep>,
    finished: bool,
    host_offset: Vec<i64>,
    first_time: Option<GpsTime>,
    last_time: Option<GpsTime>,
    azimuth_turns_cdeg: u64,
    azimuth_time_ns: u64,
    /// Sorted, disjoint time windows whose packets are decoded; empty: all.
    wanted: Vec<(GpsTime, GpsTime)>,
}

/// A data packet held back until the next one shows its azimuth.
struct Pending {
    bytes: [u8; layout::DATA_PACKET_LEN],
    time: GpsTime,
}

impl<'a> SweepReader<'a> {
    /// Opens a capture file.
    pub fn open(path: &Path, options: &Options) -> Result<SweepReader<'static>> {
        let open =
            || PacketReader::open_topic(path, options.lidar_topic.as_deref(), options.data_port);
        let (options, detection, clock) = look(options, open)?;
        SweepReader::with(open()?, &options, detection, clock)
    }

    /// Decodes a capture held in memory (`name` labels errors).
    pub fn from_slice(name: impl AsRef<Path>, data: &'a [u8], options: &Options) -> Result<Self> {
        let (options, detection, clock) =
            look(options, || PacketReader::from_slice(name.as_ref(), data))?;
        SweepReader::with(
            PacketReader::from_slice(name, data)?,
            &options,
            detection,
            clock,
        )
    }

    fn with(
        reader: PacketReader<'a>,
        options: &Options,
        detection: Detection,
        clock: Clock,
    ) -> Result<Self> {
        let calibration = match &options.calibration_xml {
            Some(p) => Calibration::from_veloview_xml(detection.model, p)?,
            None => Calibration::factory(detection.model),
        };
        Ok(SweepReader {
            reader,
            dec: Decoder {
                options: options.clone(),
                geometry: Geometry::new(&calibration, options.frame),
                detection,
                clock,
                splitter: SweepSplitter::new(options.cut_azimuth_cdeg),
                stats: Stats::default(),
                positions: PositionSummary::default(),
                pending: None,
                ready: Default::default(),
                finished: false,
                host_offset: Vec::new(),
                first_time: None,
                last_time: None,
                azimuth_turns_cdeg: 0,
                azimuth_time_ns: 0,
                wanted: Vec::new(),
            },
        })
    }

    /// The capture's container (known once the first block has been read).
    pub fn container(&self) -> crate::capture::Container {
        self.reader.container()
    }

    /// The LiDAR topic read, for a ROS recording.
    pub fn lidar_topic(&self) -> Option<&str> {
        self.reader.lidar_topic()
    }

    /// The model, return mode and timing found by the first look.
    pub fn detection(&self) -> &Detection {
        &self.dec.detection
    }

    /// Where absolute time comes from.
    pub fn time_source(&self) -> TimeSource {
        self.dec.clock.source()
    }

    /// `$GPRMC` lag behind the packet clock when GPS time is used, seconds.
    pub fn gps_lag_s(&self) -> Option<f64> {
        self.dec.clock.gps_lag_s()
    }

    /// Counts so far.
    pub fn stats(&self) -> Stats {
        let steps = self.dec.clock.steps();
        Stats {
            container: self.reader.stats(),
            clock_steps: steps.count,
            clock_step_correction_ns: steps.correction_ns,
            capture_clock_steps: steps.capture_count,
            capture_clock_step_ns: steps.capture_step_ns,
            clock_doubtful_packets: steps.doubtful_packets,
            ..self.dec.stats
        }
    }

    /// Position packet summary so far.
    pub fn positions(&self) -> &PositionSummary {
        &self.dec.positions
    }

    /// Median of capture clock minus resolved UTC over the data packets so far, seconds.
    pub fn host_clock_minus_utc_s(&self) -> Option<f64> {
        let mut v = self.dec.host_offset.clone();
        if v.is_empty() {
            return None;
        }
        let mid = v.len() / 2;
        let (_, m, _) = v.select_nth_unstable(mid);
        Some(*m as f64 * 1e-9)
    }

    /// Time of the first and last decoded packets.
    pub fn time_span(&self) -> Option<(GpsTime, GpsTime)> {
        Some((self.dec.first_time?, self.dec.last_time?))
    }

    /// Rotation rate measured from the block azimuths, revolutions per minute.
    pub fn rpm(&self) -> Option<f64> {
        (self.dec.azimuth_time_ns > 0).then(|| {
            self.dec.azimuth_turns_cdeg as f64 / 36_000.0 / (self.dec.azimuth_time_ns as f64 * 1e-9)
                * 60.0
        })
    }

    /// From now on, decodes the points of only those data packets whose time (GPS, the
    /// sensor's synchronised clock) falls inside one of `windows`; the others still cut and
    /// time sweeps (`first_time`, `last_time`, `packets`) but add no points, at a fraction of
    /// the cost. For a first pass that needs a few sweeps of a long capture.
    ///
    /// ```no_run
    /// # fn main() -> lidarfuse_vlp16::Result<()> {
    /// use timebase::GpsTime;
    /// let mut reader = lidarfuse_vlp16::SweepReader::open("capture.pcap".as_ref(), &Default::default())?;
    /// let t = GpsTime::from_nanos(1_255_113_700_000_000_000);
    /// reader.decode_only(vec![(t, t.add_nanos(200_000_000))]);
    /// while let Some(sweep) = reader.next_sweep()? {
    ///     // Only the sweeps around t have points.
    ///     let _ = sweep.points.len();
    /// }
    /// # Ok(())
    /// # }
    /// ```
    pub fn decode_only(&mut self, mut windows: Vec<(GpsTime, GpsTime)>) {
        windows.sort();
        let mut merged: Vec<(GpsTime, GpsTime)> = Vec::with_capacity(windows.len());
        for w in windows {
            match merged.last_mut() {
                Some(last) if w.0 <= last.1 => last.1 = last.1.max(w.1),
                _ => merged.push(w),
            }
        }
        self.dec.wanted = merged;
    }

    /// The next sweep, or `None` after the last one.
    pub fn next_sweep(&mut self) -> Result<Option<Sweep>> {
        self.next_sweep_keeping(&mut |_| true)
    }

    /// The next sweep with only the points `keep` accepts, tested as they are decoded (see
    /// [`Geometry::decode`](crate::Geometry::decode)): a crop or range
    /// limit without a second pass over each sweep. Sweeps are decoded a packet ahead, so a
    /// call may test points of the sweep after the one it returns: pass the same test on
    /// every call. [`Stats::points`] counts the points decoded, kept or not.
    ///
    /// ```no_run
    /// # fn main() -> lidarfuse_vlp16::Result<()> {
    /// let path = std::path::Path::new("capture.pcap");
    /// let mut reader = lidarfuse_vlp16::SweepReader::open(path, &Default::default())?;
    /// let mut near = 0u64;
    /// let mut beyond_2m = |p: &lidarfuse_vlp16::Point| {
    ///     let far = p.x_m * p.x_m + p.y_m * p.y_m + p.z_m * p.z_m > 4.0;
    ///     near += u64::from(!far);
    ///     far
    /// };
    /// while let Some(sweep) = reader.next_sweep_keeping(&mut beyond_2m)? {
    ///     let _ = sweep.points.len();
    /// }
    /// # Ok(())
    /// # }
    /// ```
    pub fn next_sweep_keeping(
        &mut self,
        keep: &mut impl FnMut(&Point) -> bool,
    ) -> Result<Option<Sweep>> {
        loop {
            if let Some(f) = self.dec.ready.pop_front() {
                return Ok(Some(f));
            }
            if self.dec.finished {
                return Ok(None);
            }
            self.step(keep)?;
            self.check_clock()?;
        }
    }

    /// Refuses a capture whose data packets come from two clocks: past a thousand, more than
    /// one in ten of doubtful time (a single clock step costs twenty).
    fn check_clock(&self) -> Result<()> {
        let doubtful = self.dec.clock.steps().doubtful_packets;
        let packets = self.dec.stats.data_packets + doubtful;
        if doubtful > 1000 && doubtful * 10 > packets {
            return Err(Error::ClockDisagrees {
                path: self.reader.path().to_path_buf(),
                doubtful,
                packets,
            });
        }
        Ok(())
    }

    /// Reads one datagram (or ends the stream).
    fn step(&mut self, keep: &mut impl FnMut(&Point) -> bool) -> Result<()> {
        let Some(d) = self.reader.next_datagram()? else {
            self.dec.flush_pending(None, keep);
            self.dec.finished = true;
            let mut done = Vec::new();
            if let Some(f) = self.dec.splitter.finish() {
                done.push(f);
            }
            self.dec.ready.extend(done);
            return Ok(());
        };
        if self
            .dec
            .options
            .source_addr
            .is_some_and(|a| a != d.src_addr)
        {
            self.dec.stats.other_sources += 1;
            return Ok(());
        }
        if d.dst_port == self.dec.options.data_port {
            self.dec.on_data(d, keep);
        } else if d.dst_port == self.dec.options.position_port {
            self.dec.on_position(d);
        } else {
            self.dec.stats.other_ports += 1;
        }
        Ok(())
    }
}

impl Decoder {
    fn on_data(&mut self, d: Datagram<'_>, keep: &mut impl FnMut(&Point) -> bool) {
        if d.payload.len() != layout::DATA_PACKET_LEN {
            self.stats.wrong_length += 1;
            return;
        }
        let packet = match DataPacket::new(d.payload) {
            Ok(p) => p,
            Err(_) => {
                self.stats.bad_data_packets += 1;
                return;
            }
        };
        if packet.return_mode() != self.detection.return_mode
            || packet.product_id() != self.detection.product_id
        {
            self.stats.foreign_data_packets += 1;
            return;
        }
        let utc = self.clock.resolve(packet.timestamp(), d.capture_time);
        if self.clock.last_doubtful() {
            return;
        }
        if let Some(c) = d.capture_time {
            if self.host_offset.len() < 100_000 {
                self.host_offset
                    .push(c.as_nanos().saturating_sub(utc.as_nanos()));
            }
        }
        let time = GpsTime::from_utc(utc);
        self.stats.data_packets += 1;
        let next_az = packet.block(0).azimuth_cdeg();
        self.flush_pending(Some((time, next_az)), keep);
        self.first_time.get_or_insert(time);
        self.last_time = Some(time);
        self.pending = Some(Pending {
            bytes: *packet.bytes(),
            time,
        });
    }

    /// Decodes the held-back packet now that the next packet's time and first azimuth (if any)
    /// are known.
    fn flush_pending(
        &mut self,
        next: Option<(GpsTime, u16)>,
        keep: &mut impl FnMut(&Point) -> bool,
    ) {
        let Some(p) = self.pending.take() else {
            return;
        };
        let packet = DataPacket::new(&p.bytes).expect("validated when stored");
        let mode = packet.return_mode();
        let period = i64::from(self.geometry.model().packet_period_ns(mode));
        let mut next_az = None;
        if let Some((t, az)) = next {
            let dt = t.as_nanos().saturating_sub(p.time.as_nanos());
            if dt < 0 {
                self.stats.time_backwards += 1;
            } else if dt * 2 > period * 3 {
                let lost = ((dt as f64 / period as f64).round() as i64 - 1).max(1) as u64;
                self.stats.dropped_packets += lost;
                self.stats.time_gaps += 1;
                // Counted on the sweep the next packet starts in.
                self.splitter
                    .note_dropped(lost.min(u64::from(u32::MAX)) as u32);
            } else {
                next_az = Some(az);
                let a0 = packet.block(0).azimuth_cdeg();
                let turn = (i32::from(az) - i32::from(a0)).rem_euclid(36_000) as u64;
                if turn < 3_000 {
                    self.azimuth_turns_cdeg += turn;
                    self.azimuth_time_ns += dt as u64;
                }
            }
        }
        if !self.options.interpolate_across_packets {
            next_az = None;
        }
        let wanted = self.wanted.is_empty() || {
            let k = self.wanted.partition_point(|w| w.1 < p.time);
            self.wanted.get(k).is_some_and(|w| w.0 <= p.time)
        };
        let sweep = self.splitter.current();
        let before = sweep.points.len();
        let mut starts = [before; 12];
        let mut last = [None; 12];
        let mut decoded = 0u64;
        if wanted {
            let mut counted = |q: &Point| {
                decoded += 1;
                keep(q)
            };
            self.geometry.decode(
                &packet,
                p.time,
                next_az,
                &mut sweep.points,
                &mut starts,
                &mut last,
                &mut counted,
            );
        }
        self.stats.points += decoded;
        let az: [u16; 12] = std::array::from_fn(|b| packet.block(b).azimuth_cdeg());
        let per = mode.blocks_per_firing();
        let block_ns = i64::from(self.geometry.model().block_period_ns());
        let times: [GpsTime; 12] =
            std::array::from_fn(|b| p.time.add_nanos((b / per) as i64 * block_ns));
        let mut done = Vec::new();
        self.splitter
            .push_packet(&az, &starts, &times, &last, &mut done);
        self.ready.extend(done);
    }

    fn on_position(&mut self, d: Datagram<'_>) {
        if d.payload.len() != layout::POSITION_PACKET_LEN {
            self.stats.wrong_length += 1;
            return;
        }
        let Ok(p) = PositionPacket::new(d.payload) else {
            self.stats.bad_position_packets += 1;
            return;
        };
        self.stats.position_packets += 1;
        let slot = match p.pps() {
            PpsStatus::Absent => 0,
            PpsStatus::Synchronizing => 1,
            PpsStatus::Locked => 2,
            PpsStatus::Error => 3,
            PpsStatus::Unknown(_) => 4,
        };
        self.positions.pps_counts[slot] += 1;
        if p.imu().is_some() {
            self.positions.with_imu += 1;
        }
        let mut rmc = None;
        if let Some(s) = p.nmea() {
            match nmea::parse(s) {
                Ok(Sentence::Rmc(r)) => {
                    self.positions.rmc += 1;
                    self.positions.first_rmc.get_or_insert(r);
                    self.positions.last_rmc = Some(r);
                    rmc = Some(r);
                }
                Ok(Sentence::Gga(_)) => self.positions.gga += 1,
                Err(nmea::NmeaError::Unsupported(_)) => {}
                Err(_) => self.stats.nmea_errors += 1,
            }
        }
        self.clock.position(p.timestamp(), p.pps(), rmc.as_ref());
    }
}

/// The first look, and a second one at the chosen sensor alone where it saw several and no
/// source was given: the options to decode with, what was detected, the clock.
fn look<'a>(
    options: &Options,
    open: impl Fn() -> Result<PacketReader<'a>>,
) -> Result<(Options, Detection, Clock)> {
    let (detection, clock) = first_look_at(open()?, options)?;
    if options.source_addr.is_some() || detection.sources.len() < 2 {
        return Ok((options.clone(), detection, clock));
    }
    // The first look's share of packets says little (sensors start apart); count them all.
    let mut reader = open()?;
    let mut sources = Vec::new();
    while let Some(d) = reader.next_datagram()? {
        if d.dst_port == options.data_port && d.payload.len() == layout::DATA_PACKET_LEN {
            tally(&mut sources, d.src_addr);
        }
    }
    sort_sources(&mut sources);
    let chosen = sources[0].addr;
    let options = Options {
        source_addr: Some(chosen),
        ..options.clone()
    };
    let (mut own, clock) = first_look_at(open()?, &options)?;
    own.sources = sources;
    own.chosen_source = Some(chosen);
    Ok((options, own, clock))
}

/// Counts one data packet from `addr`.
fn tally(sources: &mut Vec<SensorSource>, addr: Ipv4Addr) {
    match sources.iter_mut().find(|s| s.addr == addr) {
        Some(s) => s.data_packets += 1,
        None => sources.push(SensorSource {
            addr,
            data_packets: 1,
        }),
    }
}

/// Most data packets first; ties by address.
fn sort_sources(sources: &mut [SensorSource]) {
    sources.sort_by(|a, b| {
        b.data_packets
            .cmp(&a.data_packets)
            .then(a.addr.cmp(&b.addr))
    });
}

/// The first look: model, return mode, timing and the time anchor.
fn first_look_at(mut reader: PacketReader<'_>, options: &Options) -> Result<(Detection, Clock)> {
    let path = reader.path().to_path_buf();
    let mut evidence = ClockEvidence::default();
    let mut prescan = PRESCAN_DATAGRAMS;
    if matches!(reader.container(), crate::capture::Container::Bag(_)) {
        evidence.without_position_channel();
        prescan = PRESCAN_WITHOUT_POSITIONS;
    }
    let mut first: Option<(u8, ReturnMode, u64, u64)> = None;
    let mut deltas: Vec<i64> = Vec::new();
    let mut last_ts: Option<i64> = None;
    let mut seen = 0usize;
    let mut gprmc_deg = None;
    let mut sources: Vec<SensorSource> = Vec::new();
    while let Some(d) = reader.next_datagram()? {
        seen += 1;
        if d.dst_port == options.data_port && d.payload.len() == layout::DATA_PACKET_LEN {
            tally(&mut sources, d.src_addr);
        }
        if options.source_addr.is_some_and(|a| a != d.src_addr) {
            continue;
        }
        if d.dst_port == options.data_port {
            let Ok(p) = DataPacket::new(d.payload) else {
                continue;
            };
            let (pid, mode) = (p.product_id(), p.return_mode());
            let f = *first.get_or_insert((pid, mode, d.record, d.offset));
            if (f.0, f.1) != (pid, mode) {
                continue;
            }
            evidence.data(p.timestamp(), d.capture_time);
            let ts = i64::from(p.timestamp().0);
            if let Some(prev) = last_ts {
                let dt = ts - prev;
                if dt > 0 && dt < 10_000 && deltas.len() < TIMING_PACKETS {
                    deltas.push(dt);
                }
            }
            last_ts = Some(ts);
        } else if d.dst_port == options.position_port {
            let Ok(p) = PositionPacket::new(d.payload) else {
                continue;
            };
            let rmc = p.nmea().and_then(|s| match nmea::parse(s) {
                Ok(Sentence::Rmc(r)) => Some(r),
                _ => None,
            });
            evidence.position(p.timestamp(), d.capture_time, p.pps(), rmc.as_ref());
            if let Some(r) = rmc.filter(|r| r.valid && r.lat_deg.is_finite()) {
                gprmc_deg.get_or_insert([r.lat_deg, r.lon_deg]);
            }
        }
        let enough_timing = deltas.len() >= TIMING_PACKETS;
        if (evidence.has_gps() && enough_timing) || seen >= prescan {
            break;
        }
    }
    let records = reader.stats().records;
    sort_sources(&mut sources);
    let Some((product_id, return_mode, packet_index, offset)) = first else {
        let skipped = reader.stats().skipped_bytes;
        return Err(Error::NoVelodyneData {
            path,
            data_port: options.data_port,
            records,
            damage: match skipped {
                0 => String::new(),
                n => format!(", and {n} bytes damaged beyond reading"),
            },
        });
    };
    let period_us = median(&mut deltas);
    let (model, model_reason) = choose_model(product_id, return_mode, period_us, options.model)
        .map_err(|seen| match options.model {
            Some(forced) => Error::ModelMismatch {
                path: path.clone(),
                forced: forced.to_string(),
                seen,
                packet: packet_index,
                offset,
            },
            None => Error::UnknownModel {
                path: path.clone(),
                product_id,
                packet: packet_index,
                offset,
            },
        })?;
    let clock = evidence
        .resolve(options.time)
        .map_err(|e| Error::Container {
            path: path.clone(),
            offset: 0,
            reason: e.to_string(),
        })?;
    Ok((
        Detection {
            model,
            model_reason,
            product_id,
            return_mode,
            packet_period_us: period_us,
            gprmc_deg,
            sources,
            chosen_source: None,
        },
        clock,
    ))
}

fn median(v: &mut [i64]) -> Option<f64> {
    if v.is_empty() {
        return None;
    }
    v.sort_unstable();
    Some(v[v.len() / 2] as f64)
}

/// Chooses the model: forced (checked against the packet timing), or from the product id,
/// with 0x21 decided by timing (early VLP-16 firmware reports the HDL-32E's id).
fn choose_model(
    product_id: u8,
    mode: ReturnMode,
    period_us: Option<f64>,
    forced: Option<Model>,
) -> std::result::Result<(Model, String), String> {
    let fits = |m: Model| {
        period_us.is_none_or(|p| {
            let want = f64::from(m.packet_period_ns(mode)) * 1e-3;
            (p - want).abs() < 0.1 * want
        })
    };
    let timing = |p: Option<f64>| p.map_or("unmeasured".to_string(), |p| format!("{p:.1} us"));
    if let Some(m) = forced {
        if fits(m) {
            return Ok((
                m,
                format!("forced; packet period {} fits", timing(period_us)),
            ));
        }
        let seen = Model::ALL
            .into_iter()
            .find(|&c| fits(c))
            .map_or("an unknown sensor".to_string(), |c| c.to_string());
        return Err(format!(
            "{seen} (packets every {}, a {m} sends every {:.1} us in {mode:?} mode)",
            timing(period_us),
            f64::from(m.packet_period_ns(mode)) * 1e-3
        ));
    }
    match Model::from_product_id(product_id) {
        Some(Model::Hdl32e) if !fits(Model::Hdl32e) && fits(Model::Vlp16) => Ok((
            Model::Vlp16,
            format!(
                "product id 0x21 with VLP-16 timing (packet period {}): early VLP-16 firmware",
                timing(period_us)
            ),
        )),
        Some(m) => Ok((m, format!("product id 0x{product_id:02X}"))),
        None => Model::ALL
            .into_iter()
            .find(|&c| fits(c) && period_us.is_some())
            .map(|m| {
                (
                    m,
                    format!(
                        "unknown product id 0x{product_id:02X}; packet period {} fits {m}",
                        timing(period_us)
                    ),
                )
            })
            .ok_or_else(|| format!("unknown product id 0x{product_id:02X}")),
    }
}
