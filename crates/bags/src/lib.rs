//! ROS recordings read without ROS: MCAP, rosbag2 SQLite (`.db3`) and ROS 1 `.bag` files.
//!
//! [`BagReader`] gives a recording's messages in log-time order, one topic or several, each
//! message's bytes lent out of the reader's buffer (a decompressed chunk or a fetched row) with
//! no copy; [`msg`] reads the messages a mobile-mapping rig records out of those bytes
//! (Velodyne scans, NavSatFix, NMEA sentences). Memory holds a few chunks, whatever the size of
//! the recording. [`BagWriter`] writes MCAP as `ros2 bag record` does.
//!
//! # Conventions
//!
//! * **Time.** Log times and header stamps are [`timebase::UtcTime`]: ROS time is the
//!   recording computer's clock, nanoseconds since the Unix epoch.
//! * **Errors.** Every [`Error`] names the file; damage names the record and its byte offset.
//!
//! ```
//! # fn main() -> Result<(), lidarfuse_bags::Error> {
//! # let path = std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"),
//! #     "/../../../shared/data/real/nebula-velodyne/vlp16/1673400471837873222"));
//! # if !path.exists() { return Ok(()); }
//! let mut bag = lidarfuse_bags::BagReader::open(path)?;
//! let lidar = bag.choose(None, lidarfuse_bags::msg::Kind::is_lidar, "LiDAR", "--lidar-topic")?;
//! assert_eq!(bag.topics()[lidar[0]].name, "/velodyne_packets");
//! bag.select(&lidar);
//! let mut packets = 0;
//! while let Some(m) = bag.next_message()? {
//!     let (mut scan, _) = lidarfuse_bags::msg::ScanCursor::new(m.data, m.topic.encoding_or_cdr(), m.topic.kind)
//!         .map_err(|e| bag.message_error(e))?;
//!     packets += scan.left();
//! }
//! assert_eq!(packets, 603);
//! # Ok(()) }
//! ```

mod error;
mod file;
mod mcap;
mod merge;
pub mod msg;
mod ros1;
mod sqlite;
mod wire;
mod write;

use std::path::{Path, PathBuf};

use timebase::UtcTime;

pub use error::{Error, Result, WireError};
use merge::Chunked;
pub use msg::Kind;
pub use wire::Encoding;
pub use write::{BagWriter, TopicId, WriteError};

/// The container of a recording.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Format {
    /// An MCAP file, alone or as rosbag2's storage.
    Mcap,
    /// rosbag2's SQLite storage (`.db3`).
    Rosbag2Sqlite,
    /// A ROS 1 bag (format 2.0).
    Ros1,
}

impl std::fmt::Display for Format {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Format::Mcap => "MCAP",
            Format::Rosbag2Sqlite => "rosbag2 SQLite",
            Format::Ros1 => "ROS 1 bag",
        })
    }
}

/// A topic of a recording.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct Topic {
    /// The topic name, `/velodyne_packets`.
    pub name: String,
    /// Its message type, ROS 2 spelling (`velodyne_msgs/msg/VelodyneScan`).
    pub type_name: String,
    /// What the type carries.
    pub kind: Kind,
    /// How its messages are serialised; `None` for encodings this crate does not read (JSON,
    /// protobuf).
    pub encoding: Option<Encoding>,
    /// Its message count where the container records one (an MCAP summary, a ROS 1 index, the
    /// SQLite table).
    pub messages: Option<u64>,
}

impl Topic {
    pub(crate) fn new(name: &str, type_name: &str, encoding: &str) -> Topic {
        Topic {
            name: name.to_string(),
            type_name: msg::ros2_type_name(type_name).into_owned(),
            kind: Kind::of_type(type_name),
            encoding: match encoding {
                "cdr" => Some(Encoding::Cdr),
                "ros1" => Some(Encoding::Ros1),
                _ => None,
            },
            messages: None,
        }
    }

    /// The number of topic `name` in a source's `topics`, added (and wanted) if it is new: the
    /// channels or connections of one topic share it.
    pub(crate) fn add(
        topics: &mut Vec<Topic>,
        wanted: &mut Vec<bool>,
        name: &str,
        type_name: &str,
        encoding: &str,
    ) -> usize {
        if let Some(t) = topics.iter().position(|t| t.name == name) {
            return t;
        }
        topics.push(Topic::new(name, type_name, encoding));
        wanted.push(true);
        topics.len() - 1
    }

    /// The encoding, taking an unknown one as CDR (whose header is checked when read).
    pub fn encoding_or_cdr(&self) -> Encoding {
        self.encoding.unwrap_or(Encoding::Cdr)
    }
}

/// Where a message is in its file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Place {
    /// A record outside any chunk, at this byte offset.
    File(u64),
    /// A record inside a chunk: the chunk record's byte offset, and the record's byte offset in
    /// the chunk's decompressed records.
    Chunk {
        /// Byte offset of the chunk record.
        chunk: u64,
        /// Byte offset in its records.
        record: u64,
    },
    /// A row of rosbag2's `messages` table.
    Row(i64),
}

impl Place {
    /// A byte offset to report (of the record, or of its chunk; 0 for a row).
    pub fn offset(self) -> u64 {
        match self {
            Place::File(o) => o,
            Place::Chunk { chunk, .. } => chunk,
            Place::Row(_) => 0,
        }
    }
}

impl std::fmt::Display for Place {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Place::File(o) => write!(f, "byte offset {o}"),
            Place::Chunk { chunk, record } => {
                write!(
                    f,
                    "chunk at byte offset {chunk}, byte {record} of its records"
                )
            }
            Place::Row(id) => write!(f, "row id {id} of table messages"),
        }
    }
}

/// One message, lent out of the reader.
#[derive(Clone, Copy, Debug)]
pub struct Message<'a> {
    /// Its topic.
    pub topic: &'a Topic,
    /// The topic's number in [`BagReader::topics`].
    pub topic_index: usize,
    /// When the recorder logged it (UTC, the recording computer's clock).
    pub log_time: UtcTime,
    /// Its serialised bytes.
    pub data: &'a [u8],
    /// Its number on its topic, from 0, in the order given.
    pub index: u64,
    /// Where it is.
    pub place: Place,
    /// The file it is in (a part of a split rosbag2 recording).
    pub file: &'a Path,
}

enum Source {
    Mcap(Box<Chunked<mcap::McapSource>>),
    Ros1(Box<Chunked<ros1::Ros1Source>>),
    Sqlite(Box<sqlite::SqliteSource>),
}

impl Source {
    fn topics(&self) -> &[Topic] {
        match self {
            Source::Mcap(s) => &s.topics,
            Source::Ros1(s) => &s.topics,
            Source::Sqlite(s) => &s.topics,
        }
    }

    fn select(&mut self, wanted: &[bool]) {
        match self {
            Source::Mcap(s) => s.select(wanted),
            Source::Ros1(s) => s.select(wanted),
            Source::Sqlite(s) => s.select(wanted),
        }
    }

    fn advance(&mut self) -> Result<bool> {
        match self {
            Source::Mcap(s) => s.advance(),
            Source::Ros1(s) => s.advance(),
            Source::Sqlite(s) => s.advance(),
        }
    }

    fn current(&self) -> Option<(usize, i64, &[u8], Place)> {
        match self {
            Source::Mcap(s) => s.current(),
            Source::Ros1(s) => s.current(),
            Source::Sqlite(s) => s.current(),
        }
    }

    /// Whether the container had an index of its chunks (a summary, a ROS 1 index).
    fn indexed(&self) -> bool {
        match self {
            Source::Mcap(s) => s.indexed,
            Source::Ros1(s) => s.indexed,
            Source::Sqlite(_) => true,
        }
    }
}

/// What a path holds, from its first bytes (a directory or its `metadata.yaml`: a rosbag2
/// recording, by its storage files), or `None`.
///
/// ```
/// assert_eq!(lidarfuse_bags::probe(std::path::Path::new("Cargo.toml")), None);
/// ```
pub fn probe(path: &Path) -> Option<Format> {
    let dir = if path.is_dir() {
        Some(path)
    } else if path.file_name().is_some_and(|n| n == "metadata.yaml") {
        path.parent()
    } else {
        None
    };
    if let Some(dir) = dir {
        let parts = parts_of(dir).ok()?;
        return parts.first().and_then(|p| probe_file(p));
    }
    probe_file(path)
}

fn probe_file(path: &Path) -> Option<Format> {
    use std::io::Read;
    // Only a regular file: opening a FIFO without a writer would wait for one.
    if !std::fs::metadata(path).is_ok_and(|m| m.is_file()) {
        return None;
    }
    let mut head = [0u8; 16];
    let mut f = std::fs::File::open(path).ok()?;
    let n = f.read(&mut head).ok()?;
    let head = &head[..n];
    if head.starts_with(mcap::MAGIC) {
        Some(Format::Mcap)
    } else if head.starts_with(ros1::MAGIC) {
        Some(Format::Ros1)
    } else if head.starts_with(sqlite::MAGIC) {
        Some(Format::Rosbag2Sqlite)
    } else {
        None
    }
}

/// The storage files of a rosbag2 directory (`name_0.db3`, `name_1.db3`, ... or `.mcap`), in
/// split order.
fn parts_of(dir: &Path) -> Result<Vec<PathBuf>> {
    let io = |source| Error::Io {
        path: dir.to_path_buf(),
        offset: None,
        source,
    };
    let mut parts = Vec::new();
    let mut compressed = None;
    for e in std::fs::read_dir(dir).map_err(io)? {
        let p = e.map_err(io)?.path();
        let name = p.file_name().and_then(|n| n.to_str()).unwrap_or("");
        if name.ends_with(".db3") || name.ends_with(".mcap") {
            parts.push(p);
        } else if name.ends_with(".db3.zstd") || name.ends_with(".mcap.zstd") {
            compressed = Some(p);
        }
    }
    if parts.is_empty() {
        let reason = match compressed {
            Some(c) => format!(
                "its storage {} is compressed as a whole (rosbag2 FILE mode); `ros2 bag decompress` it, or `zstd -d` the file",
                c.display()
            ),
            None => "a directory without .db3 or .mcap files".into(),
        };
        return Err(Error::NotABag {
            path: dir.to_path_buf(),
            reason,
        });
    }
    let split = |p: &PathBuf| -> (String, u64) {
        let stem = p.file_stem().and_then(|s| s.to_str()).unwrap_or("");
        match stem
            .rsplit_once('_')
            .and_then(|(a, n)| Some((a, n.parse().ok()?)))
        {
            Some((a, n)) => (a.to_string(), n),
            None => (stem.to_string(), 0),
        }
    };
    parts.sort_by_key(|p| split(p));
    Ok(parts)
}

/// Reads a recording's messages in log-time order.
pub struct BagReader {
    path: PathBuf,
    format: Format,
    parts: Vec<PathBuf>,
    sources: Vec<Source>,
    /// For each part, its topic numbers in [`BagReader::topics`].
    maps: Vec<Vec<usize>>,
    part: usize,
    topics: Vec<Topic>,
    wanted: Vec<bool>,
    delivered: Vec<u64>,
    current: Option<(usize, u64)>,
}

impl BagReader {
    /// Opens a recording: an `.mcap`, `.db3` or `.bag` file, or a rosbag2 directory (its
    /// `metadata.yaml` beside split storage files, read in split order).
    pub fn open(path: &Path) -> Result<BagReader> {
        let meta = std::fs::metadata(path).map_err(|source| Error::Io {
            path: path.to_path_buf(),
            offset: None,
            source,
        })?;
        let dir = if meta.is_dir() {
            Some(path)
        } else if path.file_name().is_some_and(|n| n == "metadata.yaml") {
            path.parent()
        } else {
            None
        };
        let parts = match dir {
            Some(d) => parts_of(d)?,
            None => vec![path.to_path_buf()],
        };
        let mut sources = Vec::new();
        let mut format = None;
        for p in &parts {
            let f = probe_file(p).ok_or_else(|| Error::NotABag {
                path: p.clone(),
                reason: "no MCAP, ROS 1 bag or SQLite magic at byte offset 0".into(),
            })?;
            if format.is_some_and(|g| g != f) {
                return Err(Error::NotABag {
                    path: p.clone(),
                    reason: "the parts of one recording are of different formats".into(),
                });
            }
            format = Some(f);
            sources.push(match f {
                Format::Mcap => {
                    let (s, chunks) = mcap::McapSource::open(p)?;
                    let (topics, indexed) = (s.topics.clone(), s.indexed);
                    Source::Mcap(Box::new(Chunked::new(p, s, chunks, topics, indexed)))
                }
                Format::Ros1 => {
                    let (s, chunks) = ros1::Ros1Source::open(p)?;
                    let (topics, indexed) = (s.topics.clone(), s.indexed);
                    Source::Ros1(Box::new(Chunked::new(p, s, chunks, topics, indexed)))
                }
                Format::Rosbag2Sqlite => Source::Sqlite(Box::new(sqlite::SqliteSource::open(p)?)),
            });
        }
        let mut topics: Vec<Topic> = Vec::new();
        let mut maps = Vec::new();
        for s in &sources {
            let mut map = Vec::new();
            for t in s.topics() {
                let g = match topics.iter().position(|g| g.name == t.name) {
                    Some(g) => {
                        if let (Some(a), Some(b)) = (&mut topics[g].messages, t.messages) {
                            *a += b;
                        }
                        g
                    }
                    None => {
                        topics.push(t.clone());
                        topics.len() - 1
                    }
                };
                map.push(g);
            }
            maps.push(map);
        }
        let n = topics.len();
        Ok(BagReader {
            path: path.to_path_buf(),
            format: format.expect("at least one part"),
            parts,
            sources,
            maps,
            part: 0,
            topics,
            wanted: vec![true; n],
            delivered: vec![0; n],
            current: None,
        })
    }

    /// The path given to [`BagReader::open`].
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The container.
    pub fn format(&self) -> Format {
        self.format
    }

    /// Whether every part had an index of its chunks; a file without one (a recording cut
    /// short) was read once more to find its chunks and topics.
    pub fn indexed(&self) -> bool {
        self.sources.iter().all(Source::indexed)
    }

    /// The topics of every part.
    pub fn topics(&self) -> &[Topic] {
        &self.topics
    }

    /// Limits the messages given to these topics (numbers in [`BagReader::topics`]); call it
    /// before the first message.
    pub fn select(&mut self, topics: &[usize]) {
        self.wanted = (0..self.topics.len())
            .map(|t| topics.contains(&t))
            .collect();
        for (s, map) in self.sources.iter_mut().zip(&self.maps) {
            let local: Vec<bool> = map.iter().map(|&g| self.wanted[g]).collect();
            s.select(&local);
        }
    }

    /// The topics of kinds `want` accepts, or the one named: one topic where there is one,
    /// else an error that lists them and names the option (`flag`) that chooses.
    pub fn choose(
        &self,
        name: Option<&str>,
        want: impl Fn(Kind) -> bool,
        what: &str,
        flag: &str,
    ) -> Result<Vec<usize>> {
        let list = |ts: &[&Topic]| {
            ts.iter()
                .map(|t| format!("{} ({})", t.name, t.type_name))
                .collect::<Vec<_>>()
                .join(", ")
        };
        let of_kind: Vec<usize> = (0..self.topics.len())
            .filter(|&t| want(self.topics[t].kind))
            .collect();
        if let Some(name) = name {
            let Some(t) = self.topics.iter().position(|t| t.name == name) else {
                let all: Vec<&Topic> = self.topics.iter().collect();
                return Err(Error::Topic {
                    path: self.path.clone(),
                    reason: format!("no topic {name}; the topics are {}", list(&all)),
                });
            };
            if !want(self.topics[t].kind) {
                return Err(Error::Topic {
                    path: self.path.clone(),
                    reason: format!(
                        "topic {name} is {}, not a {what} type this reader decodes",
                        self.topics[t].type_name
                    ),
                });
            }
            return Ok(vec![t]);
        }
        if of_kind.len() > 1 {
            let ts: Vec<&Topic> = of_kind.iter().map(|&t| &self.topics[t]).collect();
            return Err(Error::Topic {
                path: self.path.clone(),
                reason: format!(
                    "{} {what} topics: {}; choose one with {flag}",
                    ts.len(),
                    list(&ts)
                ),
            });
        }
        Ok(of_kind)
    }

    /// Moves to the next message of the selected topics; `false` at the end.
    pub fn advance(&mut self) -> Result<bool> {
        self.current = None;
        while self.part < self.sources.len() {
            if self.sources[self.part].advance()? {
                let (t, _, _, _) = self.sources[self.part].current().expect("advanced");
                let g = self.maps[self.part][t];
                let index = self.delivered[g];
                self.delivered[g] += 1;
                self.current = Some((g, index));
                return Ok(true);
            }
            self.part += 1;
        }
        Ok(false)
    }

    /// The message moved to by the last [`BagReader::advance`].
    pub fn current(&self) -> Option<Message<'_>> {
        let (g, index) = self.current?;
        let (_, time, data, place) = self.sources[self.part].current()?;
        Some(Message {
            topic: &self.topics[g],
            topic_index: g,
            log_time: UtcTime::from_nanos(time),
            data,
            index,
            place,
            file: &self.parts[self.part],
        })
    }

    /// [`BagReader::advance`], then [`BagReader::current`].
    pub fn next_message(&mut self) -> Result<Option<Message<'_>>> {
        Ok(if self.advance()? {
            self.current()
        } else {
            None
        })
    }

    /// An error about the current message's bytes, naming the file, the message and its place.
    pub fn message_error(&self, e: WireError) -> Error {
        match self.current() {
            Some(m) => Error::Message {
                path: m.file.to_path_buf(),
                index: m.index,
                topic: m.topic.name.clone(),
                at: m.place.to_string(),
                reason: e.0,
            },
            None => Error::NotABag {
                path: self.path.clone(),
                reason: e.0,
            },
        }
    }
}

/// A topic with its messages counted and its log-time span, from reading every message.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TopicSpan {
    /// The topic.
    pub topic: Topic,
    /// Messages read.
    pub messages: u64,
    /// Log times of its first and last message (UTC).
    pub span: Option<(UtcTime, UtcTime)>,
}

/// Reads every message of a recording (headers only are looked at) and lists its topics with
/// their message counts and log-time spans, in the order of [`BagReader::topics`].
///
/// ```
/// # let path = std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"),
/// #     "/../../../shared/data/real/nebula-velodyne/vlp32/1713492677464078412"));
/// # if !path.exists() { return; }
/// let (format, topics) = lidarfuse_bags::inventory(path).unwrap();
/// assert_eq!(format, lidarfuse_bags::Format::Rosbag2Sqlite);
/// assert_eq!(topics[0].messages, 5);
/// ```
pub fn inventory(path: &Path) -> Result<(Format, Vec<TopicSpan>)> {
    let mut bag = BagReader::open(path)?;
    let mut out: Vec<TopicSpan> = bag
        .topics()
        .iter()
        .map(|t| TopicSpan {
            topic: t.clone(),
            messages: 0,
            span: None,
        })
        .collect();
    while let Some(m) = bag.next_message()? {
        let t = &mut out[m.topic_index];
        t.messages += 1;
        let first = t.span.map_or(m.log_time, |s| s.0.min(m.log_time));
        let last = t.span.map_or(m.log_time, |s| s.1.max(m.log_time));
        t.span = Some((first, last));
    }
    Ok((bag.format(), out))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Split parts in split order (`_10` after `_9`); a directory whose storage is compressed as
    /// a whole is refused saying what to do; one with no storage is not a bag.
    #[test]
    fn rosbag2_directories() {
        let dir = tempfile::tempdir().unwrap();
        for n in [10, 9, 0] {
            std::fs::write(dir.path().join(format!("drive_{n}.db3")), b"").unwrap();
        }
        std::fs::write(dir.path().join("metadata.yaml"), b"").unwrap();
        let parts = parts_of(dir.path()).unwrap();
        let names: Vec<_> = parts
            .iter()
            .map(|p| p.file_name().unwrap().to_str().unwrap())
            .collect();
        assert_eq!(names, ["drive_0.db3", "drive_9.db3", "drive_10.db3"]);

        let zipped = tempfile::tempdir().unwrap();
        std::fs::write(zipped.path().join("drive_0.db3.zstd"), b"").unwrap();
        let e = BagReader::open(zipped.path()).err().unwrap().to_string();
        assert!(
            e.contains("compressed as a whole") && e.contains("ros2 bag decompress"),
            "{e}"
        );
        assert_eq!(probe(zipped.path()), None);

        let empty = tempfile::tempdir().unwrap();
        let e = BagReader::open(empty.path()).err().unwrap().to_string();
        assert!(e.contains("without .db3 or .mcap files"), "{e}");
    }

    /// A file of another kind is not a recording, and says what its first bytes were not.
    #[test]
    fn other_files_are_not_bags() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("x.bag");
        std::fs::write(&p, b"#ROSBAG V1.2\n").unwrap();
        assert_eq!(probe(&p), None);
        let e = BagReader::open(&p).err().unwrap().to_string();
        assert!(e.contains("x.bag") && e.contains("byte offset 0"), "{e}");
    }
}
