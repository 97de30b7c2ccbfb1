//! Capture files: classic pcap (microsecond or nanosecond, either byte order) and pcapng
//! (several sections and interfaces, EPB and SPB), read through `pcap-parser`; and ROS
//! recordings (MCAP, rosbag2 SQLite, ROS 1 bags) through the `bags` crate.
//!
//! [`PacketReader`] streams UDP datagrams out of a capture held in memory (a memory-mapped file
//! or a buffer, zero-copy) or out of any [`std::io::Read`] (through a bounded 1 MiB buffer), and
//! the packets of a recording's LiDAR topic as datagrams to the data port.
//! Records that are not UDP over IPv4 are skipped and counted in [`ContainerStats`].

mod bag;
pub mod link;
mod resync;
pub mod write;

use std::io::Read;
use std::net::Ipv4Addr;
use std::ops::Range;
use std::path::{Path, PathBuf};

use pcap_parser::pcapng::Block;
use pcap_parser::traits::PcapReaderIterator;
use pcap_parser::{PcapBlockOwned, PcapError};
use timebase::UtcTime;

use crate::error::{Error, Result};
use resync::{Check, Framing, Scan};

/// Buffer size of the streaming reader: large enough for any record pcap tools write.
const STREAM_BUFFER: usize = 1 << 20;

/// One UDP datagram from the capture.
#[derive(Clone, Copy, Debug)]
pub struct Datagram<'a> {
    /// Index of the record in the capture (0-based, counting packet records only).
    pub record: u64,
    /// Byte offset of the record in the capture file.
    pub offset: u64,
    /// The capture host's clock when the frame was recorded (UTC); `None` for pcapng Simple
    /// Packet Blocks, which carry no time.
    pub capture_time: Option<UtcTime>,
    /// IPv4 source address.
    pub src_addr: Ipv4Addr,
    /// UDP source port.
    pub src_port: u16,
    /// UDP destination port.
    pub dst_port: u16,
    /// The UDP payload.
    pub payload: &'a [u8],
}

/// Records seen and skipped by the container and link layers.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub struct ContainerStats {
    /// Packet records (pcap records, pcapng EPB/SPB).
    pub records: u64,
    /// Records that are not IPv4 (ARP, IPv6, interfaces with unsupported link types).
    pub not_ipv4: u64,
    /// IPv4 records that are not UDP.
    pub not_udp: u64,
    /// IPv4 fragments (not reassembled).
    pub ip_fragments: u64,
    /// Records whose captured bytes end inside the headers or the UDP payload.
    pub truncated: u64,
    /// Bytes at the end of the file that do not form a whole record (a capture cut short).
    pub trailing_bytes: u64,
    /// Places in the file where records stopped holding together (a damaged length or
    /// header); reading resumed at the next intact record after each.
    pub damaged_spots: u64,
    /// Bytes skipped at those places (the records they held are lost).
    pub skipped_bytes: u64,
    /// Byte offset of the first damaged place.
    pub first_damage_offset: Option<u64>,
}

/// The container format of a capture; in JSON `pcap`, `pcapng`, `mcap`, `rosbag2-sqlite` or
/// `ros1`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Container {
    /// Classic libpcap.
    Pcap,
    /// pcapng.
    Pcapng,
    /// A ROS recording: MCAP, rosbag2 SQLite or a ROS 1 bag.
    Bag(bags::Format),
}

impl serde::Serialize for Container {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        match self {
            Container::Pcap => s.serialize_str("pcap"),
            Container::Pcapng => s.serialize_str("pcapng"),
            Container::Bag(b) => b.serialize(s),
        }
    }
}

impl std::fmt::Display for Container {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Container::Pcap => f.write_str("pcap"),
            Container::Pcapng => f.write_str("pcapng"),
            Container::Bag(b) => b.fmt(f),
        }
    }
}

/// Per-interface facts from a pcap header or a pcapng Interface Description Block.
#[derive(Clone, Copy, Debug)]
struct Interface {
    linktype: i32,
    /// Timestamp units per second.
    units_per_s: u64,
    /// Seconds added to every timestamp (pcap thiszone, pcapng if_tsoffset).
    offset_s: i64,
}

/// What a packet record is, with its frame as a range of [`Blocks::window`].
struct Meta {
    interface: usize,
    /// Whole seconds and nanoseconds of the capture time, before the interface offset.
    time: Option<(i64, u32)>,
    /// Raw 64-bit pcapng timestamp (interface units), when the record is an EPB.
    ng_ts: Option<u64>,
    offset: u64,
    frame: Range<usize>,
}

enum Source<'a> {
    Slice {
        data: &'a [u8],
        pos: usize,
        kind: SliceKind,
    },
    Stream {
        reader: Box<dyn PcapReaderIterator + Send + 'a>,
        consume: usize,
    },
}

#[derive(Clone, Copy)]
enum SliceKind {
    LegacyLe,
    LegacyBe,
    LegacyModified,
    Ng { big_endian: bool },
}

/// Facts gathered from header blocks.
struct State {
    path: PathBuf,
    container: Container,
    interfaces: Vec<Interface>,
    /// How records are framed, once a header has said (none for the rare modified pcap).
    framing: Option<Framing>,
    /// Capture second of the last classic pcap record, for telling damage from records.
    last_s: Option<u32>,
}

impl State {
    fn damaged(&self, offset: u64, reason: impl Into<String>) -> Error {
        Error::Container {
            path: self.path.clone(),
            offset,
            reason: reason.into(),
        }
    }

    fn legacy_header(&mut self, h: &pcap_parser::PcapHeader) -> Result<()> {
        self.container = Container::Pcap;
        if !link::SUPPORTED_LINKTYPES.contains(&h.network.0) {
            return Err(Error::UnsupportedLinkType {
                path: self.path.clone(),
                linktype: h.network.0,
                offset: 20,
            });
        }
        self.interfaces = vec![Interface {
            linktype: h.network.0,
            units_per_s: if h.is_nanosecond_precision() {
                1_000_000_000
            } else {
                1_000_000
            },
            offset_s: i64::from(h.thiszone),
        }];
        self.framing = (!h.is_modified_format()).then_some(Framing::Legacy {
            big_endian: h.is_bigendian(),
            nanos: h.is_nanosecond_precision(),
            snaplen: h.snaplen,
        });
        Ok(())
    }

    /// Digests one block; returns the record's meta when it is a packet. `base` is the address
    /// that frame ranges are relative to.
    fn digest(
        &mut self,
        block: &PcapBlockOwned<'_>,
        offset: u64,
        base: usize,
    ) -> Result<Option<Meta>> {
        let range = |d: &[u8]| {
            let start = d.as_ptr() as usize - base;
            start..start + d.len()
        };
        Ok(match block {
            PcapBlockOwned::LegacyHeader(h) => {
                self.legacy_header(h)?;
                None
            }
            PcapBlockOwned::Legacy(b) => {
                let nanos = self.interfaces.first().map(|i| i.units_per_s) == Some(1_000_000_000);
                let ns = if nanos {
                    b.ts_usec
                } else {
                    b.ts_usec.saturating_mul(1000)
                };
                let caplen = (b.caplen as usize).min(b.data.len());
                self.last_s = Some(b.ts_sec);
                Some(Meta {
                    interface: 0,
                    time: Some((i64::from(b.ts_sec), ns)),
                    ng_ts: None,
                    offset,
                    frame: range(&b.data[..caplen]),
                })
            }
            PcapBlockOwned::NG(Block::SectionHeader(shb)) => {
                self.container = Container::Pcapng;
                self.interfaces.clear();
                self.framing = Some(Framing::Ng {
                    big_endian: shb.big_endian(),
                });
                None
            }
            PcapBlockOwned::NG(Block::InterfaceDescription(idb)) => {
                let units_per_s = idb
                    .ts_resolution()
                    .filter(|&u| u > 0)
                    .ok_or_else(|| self.damaged(offset, "interface has an invalid if_tsresol"))?;
                self.interfaces.push(Interface {
                    linktype: idb.linktype.0,
                    units_per_s,
                    offset_s: idb.ts_offset(),
                });
                None
            }
            PcapBlockOwned::NG(Block::EnhancedPacket(epb)) => {
                let caplen = (epb.caplen as usize).min(epb.data.len());
                Some(Meta {
                    interface: epb.if_id as usize,
                    time: None,
                    ng_ts: Some((u64::from(epb.ts_high) << 32) | u64::from(epb.ts_low)),
                    offset,
                    frame: range(&epb.data[..caplen]),
                })
            }
            PcapBlockOwned::NG(Block::SimplePacket(spb)) => {
                let caplen = (spb.origlen as usize).min(spb.data.len());
                Some(Meta {
                    interface: 0,
                    time: None,
                    ng_ts: None,
                    offset,
                    frame: range(&spb.data[..caplen]),
                })
            }
            PcapBlockOwned::NG(_) => None,
        })
    }
}

/// The container layer: blocks in, packet records (as ranges of a window) out.
struct Blocks<'a> {
    state: State,
    source: Source<'a>,
    trailing_bytes: u64,
    /// Passing damage.
    resync: Resync,
}

/// Damage met so far, and where a scan past it stands.
#[derive(Clone, Copy, Default)]
struct Resync {
    spots: u64,
    skipped_bytes: u64,
    first_offset: Option<u64>,
    /// While passing damage: scan for the next intact record from this many bytes on.
    from: Option<usize>,
}

/// What to do at a place, after checking that records hold together there.
enum Step {
    /// Parse the record.
    Parse,
    /// Skip this many bytes and look again.
    Skip(usize),
    /// Read more first.
    Refill,
}

impl Resync {
    /// Checks the bytes `b` (at file offset `at`) before they are parsed: damage starts or
    /// continues a scan for the next intact record.
    fn step(&mut self, state: &State, b: &[u8], at: u64, exhausted: bool) -> Step {
        let Some(f) = state.framing else {
            return Step::Parse;
        };
        let start = match self.from {
            Some(k) => k,
            None => match f.check_one(b, exhausted) {
                Check::Good => return Step::Parse,
                Check::NeedMore => return Step::Refill,
                Check::Bad => {
                    self.spots += 1;
                    self.first_offset.get_or_insert(at);
                    f.step()
                }
            },
        };
        let (k, done) = match f.scan(b, exhausted, state.last_s, start) {
            Scan::At(k) => (k, true),
            Scan::More(k) => (k, false),
        };
        self.from = (!done).then_some(0);
        self.skipped_bytes += k as u64;
        match (k, done) {
            (0, false) => Step::Refill,
            _ => Step::Skip(k),
        }
    }

    /// A record the parser refused although its framing held: damage from here. Without a
    /// framing (modified pcap) it stays an error.
    fn refused(&mut self, state: &State, at: u64) -> bool {
        let Some(f) = state.framing else {
            return false;
        };
        self.spots += 1;
        self.first_offset.get_or_insert(at);
        self.from = Some(f.step());
        true
    }
}

impl<'a> Blocks<'a> {
    /// The bytes that [`Meta::frame`] ranges index into (valid until the next `advance`).
    fn window(&self) -> &[u8] {
        match &self.source {
            Source::Slice { data, .. } => data,
            Source::Stream { reader, .. } => reader.data(),
        }
    }

    /// The next packet record, or `None` at the end.
    fn advance(&mut self) -> Result<Option<Meta>> {
        let state = &mut self.state;
        let resync = &mut self.resync;
        loop {
            match &mut self.source {
                Source::Slice { data, pos, kind } => {
                    let data: &'a [u8] = data;
                    if *pos >= data.len() {
                        return Ok(None);
                    }
                    let at = *pos;
                    let rest = &data[at..];
                    match resync.step(state, rest, at as u64, true) {
                        Step::Parse | Step::Refill => {}
                        Step::Skip(k) => {
                            *pos += k;
                            continue;
                        }
                    }
                    let parsed = match *kind {
                        SliceKind::LegacyLe => pcap_parser::pcap::parse_pcap_frame(rest)
                            .map(|(r, b)| (r, PcapBlockOwned::Legacy(b))),
                        SliceKind::LegacyBe => pcap_parser::pcap::parse_pcap_frame_be(rest)
                            .map(|(r, b)| (r, PcapBlockOwned::Legacy(b))),
                        SliceKind::LegacyModified => {
                            pcap_parser::pcap::parse_pcap_frame_modified(rest)
                                .map(|(r, b)| (r, PcapBlockOwned::Legacy(b)))
                        }
                        SliceKind::Ng { big_endian: true } => {
                            pcap_parser::pcapng::parse_block_be(rest)
                                .map(|(r, b)| (r, PcapBlockOwned::NG(b)))
                        }
                        SliceKind::Ng { big_endian: false } => {
                            pcap_parser::pcapng::parse_block_le(rest)
                                .map(|(r, b)| (r, PcapBlockOwned::NG(b)))
                        }
                    };
                    match parsed {
                        Ok((remaining, block)) => {
                            *pos = data.len() - remaining.len();
                            if let PcapBlockOwned::NG(Block::SectionHeader(shb)) = &block {
                                *kind = SliceKind::Ng {
                                    big_endian: shb.big_endian(),
                                };
                            }
                            if let Some(meta) =
                                state.digest(&block, at as u64, data.as_ptr() as usize)?
                            {
                                return Ok(Some(meta));
                            }
                        }
                        Err(nom::Err::Incomplete(_)) => {
                            self.trailing_bytes = rest.len() as u64;
                            *pos = data.len();
                            return Ok(None);
                        }
                        Err(_) => {
                            if !resync.refused(state, at as u64) {
                                return Err(state.damaged(
                                    at as u64,
                                    "not a valid pcap record or pcapng block",
                                ));
                            }
                        }
                    }
                }
                Source::Stream { reader, consume } => {
                    if *consume > 0 {
                        reader.consume(*consume);
                        *consume = 0;
                    }
                    let at = reader.consumed() as u64;
                    // `next` parses from the start of `data()` and does not move the buffer.
                    let base = reader.data().as_ptr() as usize;
                    let read_failed = |state: &State| Error::ReadFailed {
                        path: state.path.clone(),
                        offset: at,
                    };
                    let exhausted = reader.reader_exhausted();
                    match resync.step(state, reader.data(), at, exhausted) {
                        Step::Parse => {}
                        Step::Skip(k) => {
                            reader.consume(k);
                            continue;
                        }
                        Step::Refill if exhausted => {}
                        Step::Refill => {
                            reader.refill().map_err(|_| read_failed(state))?;
                            continue;
                        }
                    }
                    match reader.next() {
                        Ok((n, block)) => {
                            let meta = state.digest(&block, at, base);
                            *consume = n;
                            if let Some(m) = meta? {
                                return Ok(Some(m));
                            }
                        }
                        Err(PcapError::Eof) => return Ok(None),
                        Err(PcapError::Incomplete(_)) => {
                            if reader.reader_exhausted() {
                                self.trailing_bytes = reader.data().len() as u64;
                                return Ok(None);
                            }
                            reader.refill().map_err(|_| read_failed(state))?;
                        }
                        Err(PcapError::UnexpectedEof) => {
                            self.trailing_bytes = reader.data().len() as u64;
                            return Ok(None);
                        }
                        Err(PcapError::BufferTooSmall) => {
                            return Err(state.damaged(at, "record larger than 1 MiB"));
                        }
                        Err(PcapError::ReadError) => return Err(read_failed(state)),
                        Err(_) => {
                            if !resync.refused(state, at) {
                                return Err(
                                    state.damaged(at, "not a valid pcap record or pcapng block")
                                );
                            }
                        }
                    }
                }
            }
        }
    }
}

/// Streams UDP datagrams out of a pcap or pcapng capture, or the packets of a recording's
/// LiDAR topic.
pub struct PacketReader<'a> {
    input: Input<'a>,
    stats: ContainerStats,
}

enum Input<'a> {
    Capture(Blocks<'a>),
    Bag(Box<bag::BagPackets>, PathBuf),
}

impl<'a> PacketReader<'a> {
    /// Reads a capture held in memory, borrowing it (zero-copy). `name` labels errors.
    ///
    /// ```
    /// let err = lidarfuse_vlp16::capture::PacketReader::from_slice("x.pcap", b"not a capture").err().unwrap();
    /// assert!(err.to_string().contains("x.pcap"));
    /// ```
    pub fn from_slice(name: impl AsRef<Path>, data: &'a [u8]) -> Result<Self> {
        let path = name.as_ref().to_path_buf();
        let not = |reason: &str| Error::NotACapture {
            path: path.clone(),
            reason: reason.into(),
        };
        let magic = data
            .get(..4)
            .map(|m| u32::from_le_bytes([m[0], m[1], m[2], m[3]]))
            .ok_or_else(|| not("shorter than a capture header"))?;
        let mut state = State {
            path: path.clone(),
            container: Container::Pcap,
            interfaces: Vec::new(),
            framing: None,
            last_s: None,
        };
        let (kind, pos) = match magic {
            0x0A0D_0D0A => (SliceKind::Ng { big_endian: false }, 0),
            0xA1B2_C3D4 | 0xA1B2_3C4D | 0xD4C3_B2A1 | 0x4D3C_B2A1 | 0xA1B2_CD34 => {
                let (_, header) = pcap_parser::pcap::parse_pcap_header(data)
                    .map_err(|_| not("truncated pcap header"))?;
                state.legacy_header(&header)?;
                let kind = if header.is_modified_format() {
                    SliceKind::LegacyModified
                } else if header.is_bigendian() {
                    SliceKind::LegacyBe
                } else {
                    SliceKind::LegacyLe
                };
                (kind, 24)
            }
            _ => return Err(not("no pcap or pcapng magic number")),
        };
        Ok(PacketReader {
            input: Input::Capture(Blocks {
                state,
                source: Source::Slice { data, pos, kind },
                trailing_bytes: 0,
                resync: Resync::default(),
            }),
            stats: ContainerStats::default(),
        })
    }

    /// Reads a capture from any reader through a bounded buffer. `name` labels errors.
    pub fn from_reader(name: impl AsRef<Path>, reader: impl Read + Send + 'a) -> Result<Self> {
        let path = name.as_ref().to_path_buf();
        let reader = pcap_parser::create_reader(STREAM_BUFFER, reader).map_err(|e| match e {
            PcapError::ReadError => Error::ReadFailed {
                path: path.clone(),
                offset: 0,
            },
            PcapError::Eof => Error::NotACapture {
                path: path.clone(),
                reason: "the file is empty".into(),
            },
            _ => Error::NotACapture {
                path: path.clone(),
                reason: "no pcap or pcapng magic number".into(),
            },
        })?;
        Ok(PacketReader {
            input: Input::Capture(Blocks {
                state: State {
                    path,
                    container: Container::Pcap,
                    interfaces: Vec::new(),
                    framing: None,
                    last_s: None,
                },
                source: Source::Stream { reader, consume: 0 },
                trailing_bytes: 0,
                resync: Resync::default(),
            }),
            stats: ContainerStats::default(),
        })
    }

    /// Opens a capture file for streaming.
    ///
    /// Only a regular file: a capture is read more than once (a first look, then the
    /// passes), which a pipe or a device cannot give, and opening a FIFO without a writer
    /// would hang.
    pub fn open(path: &Path) -> Result<PacketReader<'static>> {
        PacketReader::open_topic(path, None, 2368)
    }

    /// Opens a capture file, or a ROS recording (a file, or a rosbag2 directory) whose LiDAR
    /// topic is `topic` (or its only one); the topic's packets come as datagrams to `data_port`
    /// from 0.0.0.0 port 0.
    pub fn open_topic(
        path: &Path,
        topic: Option<&str>,
        data_port: u16,
    ) -> Result<PacketReader<'static>> {
        let io = |source| Error::Io {
            path: path.to_path_buf(),
            source,
        };
        let meta = std::fs::metadata(path).map_err(io)?;
        if bags::probe(path).is_some() {
            return Ok(PacketReader {
                input: Input::Bag(
                    Box::new(bag::BagPackets::open(path, topic, data_port)?),
                    path.to_path_buf(),
                ),
                stats: ContainerStats::default(),
            });
        }
        if !meta.is_file() {
            return Err(Error::NotAFile {
                path: path.to_path_buf(),
            });
        }
        let file = std::fs::File::open(path).map_err(io)?;
        PacketReader::from_reader(path, std::io::BufReader::with_capacity(1 << 16, file))
    }

    /// The file name given at construction.
    pub fn path(&self) -> &Path {
        match &self.input {
            Input::Capture(b) => &b.state.path,
            Input::Bag(_, path) => path,
        }
    }

    /// The container format (known once the first block has been read).
    pub fn container(&self) -> Container {
        match &self.input {
            Input::Capture(b) => b.state.container,
            Input::Bag(b, _) => Container::Bag(b.format()),
        }
    }

    /// The LiDAR topic read, for a ROS recording.
    pub fn lidar_topic(&self) -> Option<&str> {
        match &self.input {
            Input::Capture(_) => None,
            Input::Bag(b, _) => Some(&b.topic),
        }
    }

    /// What has been skipped so far.
    pub fn stats(&self) -> ContainerStats {
        let Input::Capture(blocks) = &self.input else {
            return self.stats;
        };
        let r = blocks.resync;
        ContainerStats {
            trailing_bytes: blocks.trailing_bytes,
            damaged_spots: r.spots,
            skipped_bytes: r.skipped_bytes,
            first_damage_offset: r.first_offset,
            ..self.stats
        }
    }

    /// The next UDP datagram, or `None` at the end of the capture.
    ///
    /// A record cut short at the very end of the file (a capture still being written, or
    /// truncated by a copy) ends the stream and is counted in [`ContainerStats::trailing_bytes`];
    /// damage in the middle of a file is an [`Error::Container`] naming its byte offset.
    pub fn next_datagram(&mut self) -> Result<Option<Datagram<'_>>> {
        let blocks = match &mut self.input {
            Input::Capture(b) => b,
            Input::Bag(bag, _) => {
                let d = bag.next()?;
                self.stats.records += u64::from(d.is_some());
                return Ok(d);
            }
        };
        let (meta, udp_range, src_addr, src_port, dst_port) = loop {
            let Some(meta) = blocks.advance()? else {
                return Ok(None);
            };
            self.stats.records += 1;
            let Some(iface) = blocks.state.interfaces.get(meta.interface).copied() else {
                return Err(blocks.state.damaged(
                    meta.offset,
                    format!(
                        "packet names interface {}, which no block describes",
                        meta.interface
                    ),
                ));
            };
            let window = blocks.window();
            let frame = &window[meta.frame.clone()];
            match link::udp_of_frame(iface.linktype, frame) {
                Ok(u) => {
                    let start = u.payload.as_ptr() as usize - window.as_ptr() as usize;
                    break (
                        meta,
                        start..start + u.payload.len(),
                        u.src_addr,
                        u.src_port,
                        u.dst_port,
                    );
                }
                Err(link::Skip::NotIpv4) => self.stats.not_ipv4 += 1,
                Err(link::Skip::NotUdp) => self.stats.not_udp += 1,
                Err(link::Skip::Fragment) => self.stats.ip_fragments += 1,
                Err(link::Skip::Truncated) => self.stats.truncated += 1,
            }
        };
        let iface = blocks.state.interfaces[meta.interface];
        // In i128 so that damaged timestamps or offsets cannot overflow; a time beyond the
        // range of `UtcTime` (year 2262) is treated as absent.
        let nanos: Option<i128> = match (meta.time, meta.ng_ts) {
            (Some((s, ns)), _) => {
                Some((i128::from(s) + i128::from(iface.offset_s)) * 1_000_000_000 + i128::from(ns))
            }
            (None, Some(ts)) => {
                let u = u128::from(iface.units_per_s);
                let ts = u128::from(ts);
                let secs = (ts / u) as i128 + i128::from(iface.offset_s);
                let ns = (ts % u * 1_000_000_000 / u) as i128;
                Some(secs * 1_000_000_000 + ns)
            }
            (None, None) => None,
        };
        let capture_time = nanos
            .and_then(|n| i64::try_from(n).ok())
            .map(UtcTime::from_nanos);
        let record = self.stats.records - 1;
        Ok(Some(Datagram {
            record,
            offset: meta.offset,
            capture_time,
            src_addr,
            src_port,
            dst_port,
            payload: &blocks.window()[udp_range],
        }))
    }
}
