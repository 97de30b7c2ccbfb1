//! ROS 1 bags (format 2.0): records of `name=value` header fields and data, messages in chunks
//! stored plain, bz2 or lz4 (frame format, as roslz4 writes it).
//!
//! The index at the end (connections, then one chunk-info record per chunk with its time span)
//! gives the topics and chunks; a bag without one (a recorder that died before `rosbag
//! reindex`) is walked once instead. Chunks are merged in log-time order ([`crate::merge`]).

use std::collections::HashMap;
use std::io::Read;
use std::path::Path;

use crate::error::Result;
use crate::file::BagFile;
use crate::merge::{ChunkRef, Chunks, Entry, Slot};
use crate::{Place, Topic};

/// The first line of a version 2.0 bag.
pub(crate) const MAGIC: &[u8; 13] = b"#ROSBAG V2.0\n";

/// The largest record read into memory.
const MAX_RECORD: u64 = 1 << 32;

const OP_MESSAGE: u8 = 0x02;
const OP_BAG_HEADER: u8 = 0x03;
const OP_CHUNK: u8 = 0x05;
const OP_CHUNK_INFO: u8 = 0x06;
const OP_CONNECTION: u8 = 0x07;

/// The fields of a record header.
struct Fields<'a>(Vec<(&'a str, &'a [u8])>);

impl<'a> Fields<'a> {
    fn parse(b: &'a [u8]) -> std::result::Result<Self, String> {
        let mut out = Vec::new();
        let mut pos = 0;
        while pos < b.len() {
            let len = b
                .get(pos..pos + 4)
                .map(|l| u32::from_le_bytes(l.try_into().expect("4 bytes")) as usize)
                .ok_or("a header field length is cut short")?;
            let f = b
                .get(pos + 4..)
                .and_then(|r| r.get(..len))
                .ok_or_else(|| format!("a header field of {len} bytes runs past the header"))?;
            let eq = f
                .iter()
                .position(|&c| c == b'=')
                .ok_or("a header field has no '='")?;
            let name =
                std::str::from_utf8(&f[..eq]).map_err(|_| "a header field name is not UTF-8")?;
            out.push((name, &f[eq + 1..]));
            pos += 4 + len;
        }
        Ok(Fields(out))
    }

    fn get(&self, name: &str) -> std::result::Result<&'a [u8], String> {
        self.0
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, v)| *v)
            .ok_or_else(|| format!("no {name} field"))
    }

    fn op(&self) -> std::result::Result<u8, String> {
        match self.get("op")? {
            [o] => Ok(*o),
            _ => Err("the op field is not one byte".into()),
        }
    }

    fn int<const N: usize>(&self, name: &str) -> std::result::Result<[u8; N], String> {
        self.get(name)?
            .try_into()
            .map_err(|_| format!("the {name} field is not {N} bytes"))
    }

    fn u32(&self, name: &str) -> std::result::Result<u32, String> {
        self.int(name).map(u32::from_le_bytes)
    }

    fn u64(&self, name: &str) -> std::result::Result<u64, String> {
        self.int(name).map(u64::from_le_bytes)
    }

    /// A ROS 1 `time` field (`u32` seconds, `u32` nanoseconds) as ns since the Unix epoch.
    fn time(&self, name: &str) -> std::result::Result<i64, String> {
        let b: [u8; 8] = self.int(name)?;
        let s = u32::from_le_bytes(b[..4].try_into().expect("4 bytes"));
        let ns = u32::from_le_bytes(b[4..].try_into().expect("4 bytes"));
        Ok(i64::from(s) * 1_000_000_000 + i64::from(ns))
    }

    fn str(&self, name: &str) -> std::result::Result<&'a str, String> {
        std::str::from_utf8(self.get(name)?).map_err(|_| format!("the {name} field is not UTF-8"))
    }
}

/// A record read from a buffer: header fields and data, and the record's length.
fn record_in(b: &[u8]) -> std::result::Result<(Fields<'_>, &[u8], usize), String> {
    let word = |at: usize| {
        b.get(at..at + 4)
            .map(|l| u32::from_le_bytes(l.try_into().expect("4 bytes")) as usize)
    };
    let hlen = word(0).ok_or("the record ends inside its header length")?;
    let header = b
        .get(4..)
        .and_then(|r| r.get(..hlen))
        .ok_or_else(|| format!("a header of {hlen} bytes runs past the end"))?;
    let dlen = word(4 + hlen).ok_or("the record ends inside its data length")?;
    let data = b
        .get(8 + hlen..)
        .and_then(|r| r.get(..dlen))
        .ok_or_else(|| format!("data of {dlen} bytes run past the end"))?;
    Ok((Fields::parse(header)?, data, 8 + hlen + dlen))
}

/// A ROS 1 bag being read.
pub(crate) struct Ros1Source {
    f: BagFile,
    /// Connection id to the source's topic number.
    connections: HashMap<u32, usize>,
    pub(crate) topics: Vec<Topic>,
    wanted: Vec<bool>,
    raw: Vec<u8>,
    /// Whether the bag had an index.
    pub(crate) indexed: bool,
    /// Set once reading starts: a connection not known by then is an error, not a new topic.
    frozen: bool,
}

impl Ros1Source {
    /// Opens the bag and finds its topics and chunks.
    pub(crate) fn open(path: &Path) -> Result<(Self, Vec<ChunkRef<u64>>)> {
        let f = BagFile::open(path)?;
        let file_len = f.len;
        let mut s = Ros1Source {
            f,
            connections: HashMap::new(),
            topics: Vec::new(),
            wanted: Vec::new(),
            raw: Vec::new(),
            indexed: false,
            frozen: false,
        };
        let at = MAGIC.len() as u64;
        let (buf, _) = s.read_record(at, "bag header")?;
        let (index_pos, chunk_count) = {
            let (f, _, _) = record_in(&buf).map_err(|r| s.f.damaged("bag header", at, r))?;
            let head = (|| {
                if f.op()? != OP_BAG_HEADER {
                    return Err("the first record is not a bag header".to_string());
                }
                Ok((f.u64("index_pos")?, f.u32("chunk_count")?))
            })();
            head.map_err(|r| s.f.damaged("bag header", at, r))?
        };
        let chunks = if index_pos > at && index_pos < file_len {
            s.indexed = true;
            s.index(index_pos, chunk_count)?
        } else {
            s.scan(at)?
        };
        s.wanted = vec![true; s.topics.len()];
        Ok((s, chunks))
    }

    /// Reads the whole record at `at`; returns its bytes and the offset after it.
    fn read_record(&mut self, at: u64, what: &str) -> Result<(Vec<u8>, u64)> {
        let mut lens = [0u8; 4];
        self.f.read_at(at, &mut lens, what)?;
        let hlen = u64::from(u32::from_le_bytes(lens));
        self.f.read_at(at + 4 + hlen, &mut lens, what)?;
        let dlen = u64::from(u32::from_le_bytes(lens));
        let total = 8 + hlen + dlen;
        if at + total > self.f.len || total > MAX_RECORD {
            return Err(self.f.damaged(
                what,
                at,
                format!(
                    "a record of {total} bytes runs past the end of the {}-byte file",
                    self.f.len
                ),
            ));
        }
        let mut buf = std::mem::take(&mut self.raw);
        buf.resize(total as usize, 0);
        self.f.read_at(at, &mut buf, what)?;
        Ok((buf, at + total))
    }

    /// Registers a connection from its header fields and connection header.
    fn connection(&mut self, f: &Fields<'_>, data: &[u8]) -> std::result::Result<(), String> {
        let conn = f.u32("conn")?;
        if self.frozen || self.connections.contains_key(&conn) {
            return Ok(());
        }
        let topic = f.str("topic")?;
        let conn_header = Fields::parse(data)?;
        let type_name = conn_header.str("type")?;
        let t = Topic::add(&mut self.topics, &mut self.wanted, topic, type_name, "ros1");
        self.connections.insert(conn, t);
        Ok(())
    }

    /// The index section: connection records, then chunk-info records.
    fn index(&mut self, mut at: u64, chunk_count: u32) -> Result<Vec<ChunkRef<u64>>> {
        let mut chunks = Vec::new();
        while at < self.f.len {
            let (buf, next) = self.read_record(at, "index record")?;
            let r = (|| {
                let (f, data, _) = record_in(&buf)?;
                match f.op()? {
                    OP_CONNECTION => self.connection(&f, data)?,
                    OP_CHUNK_INFO => {
                        let pos = f.u64("chunk_pos")?;
                        if pos >= self.f.len {
                            return Err(format!(
                                "names a chunk at byte {pos}, past the end of the file"
                            ));
                        }
                        chunks.push(ChunkRef {
                            start: f.time("start_time")?,
                            offset: pos,
                            what: pos,
                        });
                        let counts = data.chunks_exact(8);
                        for c in counts {
                            let conn = u32::from_le_bytes(c[..4].try_into().expect("4 bytes"));
                            let n = u32::from_le_bytes(c[4..].try_into().expect("4 bytes"));
                            if let Some(&t) = self.connections.get(&conn) {
                                *self.topics[t].messages.get_or_insert(0) += u64::from(n);
                            }
                        }
                    }
                    _ => {}
                }
                Ok(())
            })();
            self.raw = buf;
            r.map_err(|reason| self.f.damaged("index record", at, reason))?;
            at = next;
        }
        if chunks.len() != chunk_count as usize {
            return Err(self.f.damaged(
                "bag header",
                MAGIC.len() as u64,
                format!(
                    "says {chunk_count} chunks, the index lists {}",
                    chunks.len()
                ),
            ));
        }
        Ok(chunks)
    }

    /// Walks the records of a bag without an index, reading each chunk for its connections and
    /// first time.
    fn scan(&mut self, mut at: u64) -> Result<Vec<ChunkRef<u64>>> {
        let mut chunks = Vec::new();
        while at < self.f.len {
            let (buf, next) = self.read_record(at, "record")?;
            let op = record_in(&buf)
                .and_then(|(f, _, _)| f.op())
                .map_err(|r| self.f.damaged("record", at, r))?;
            self.raw = buf;
            if op == OP_CHUNK {
                let c = ChunkRef {
                    start: 0,
                    offset: at,
                    what: at,
                };
                let mut slot = Slot::default();
                self.read_chunk(&c, &mut slot)?;
                let start = slot.entries.first().map_or(0, |e| e.time);
                chunks.push(ChunkRef { start, ..c });
            }
            at = next;
        }
        Ok(chunks)
    }

    /// Reads a chunk into a slot: decompressed, its connections registered, its messages
    /// indexed and sorted.
    fn read_chunk(&mut self, c: &ChunkRef<u64>, slot: &mut Slot) -> Result<()> {
        let at = c.what;
        slot.loose = false;
        let (buf, _) = self.read_record(at, "chunk")?;
        let r = (|| {
            let (f, data, _) = record_in(&buf)?;
            if f.op()? != OP_CHUNK {
                return Err("not a chunk record".to_string());
            }
            let size = f.u32("size")? as usize;
            slot.buf.clear();
            slot.buf
                .try_reserve(size)
                .map_err(|_| format!("cannot hold {size} bytes"))?;
            match f.str("compression")? {
                "none" => slot.buf.extend_from_slice(data),
                "bz2" => {
                    bzip2::read::BzDecoder::new(data)
                        .take(size as u64 + 1)
                        .read_to_end(&mut slot.buf)
                        .map_err(|e| format!("bz2: {e}"))?;
                }
                "lz4" => {
                    let d = lz4::Decoder::new(data).map_err(|e| format!("lz4: {e}"))?;
                    d.take(size as u64 + 1)
                        .read_to_end(&mut slot.buf)
                        .map_err(|e| format!("lz4: {e}"))?;
                }
                other => return Err(format!("compression {other:?} is not none, bz2 or lz4")),
            }
            if slot.buf.len() != size {
                return Err(format!(
                    "decompresses to {} bytes, not the {size} its header says",
                    slot.buf.len()
                ));
            }
            Ok(())
        })();
        self.raw = buf;
        r.map_err(|reason| self.f.damaged("chunk", at, reason))?;
        let records = std::mem::take(&mut slot.buf);
        let r = self.index_chunk(&records, slot);
        slot.buf = records;
        r.map_err(|reason| self.f.damaged("chunk", at, reason))?;
        slot.sort();
        Ok(())
    }

    fn index_chunk(&mut self, b: &[u8], slot: &mut Slot) -> std::result::Result<(), String> {
        let mut pos = 0;
        while pos < b.len() {
            let (f, data, len) =
                record_in(&b[pos..]).map_err(|r| format!("{r} (records byte {pos})"))?;
            match f.op()? {
                OP_CONNECTION => self.connection(&f, data)?,
                OP_MESSAGE => {
                    let conn = f.u32("conn")?;
                    let time = f.time("time")?;
                    let &topic = self.connections.get(&conn).ok_or_else(|| {
                        format!("a message on connection {conn}, which no connection record defines (records byte {pos})")
                    })?;
                    if self.wanted.get(topic).copied().unwrap_or(true) {
                        let start = data.as_ptr() as usize - b.as_ptr() as usize;
                        slot.entries.push(Entry {
                            time,
                            topic,
                            start,
                            len: data.len(),
                            record: pos,
                        });
                    }
                }
                _ => {}
            }
            pos += len;
        }
        Ok(())
    }
}

impl Chunks for Ros1Source {
    type What = u64;

    fn select(&mut self, wanted: &[bool]) {
        self.wanted = wanted.to_vec();
    }

    fn freeze(&mut self) {
        self.frozen = true;
    }

    fn load(&mut self, c: &ChunkRef<u64>, slot: &mut Slot) -> Result<()> {
        self.read_chunk(c, slot)
    }

    fn place(slot: &Slot, e: &Entry) -> Place {
        Place::Chunk {
            chunk: slot.offset,
            record: e.record as u64,
        }
    }
}
