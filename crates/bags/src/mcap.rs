//! MCAP files (ROS 2's default storage since Iron), through the `mcap` crate's records.
//!
//! The summary section, when there is one, gives the channels and the chunk index; without one
//! (a recorder that died) the data section is walked once to find them. Chunks are read one at a
//! time with a seek, decompressed (zstd, lz4 or none), checked against their CRC and merged in
//! log-time order ([`crate::merge`]); message bytes are lent out of the decompressed chunk.

use std::collections::HashMap;
use std::io::{Read, Seek};
use std::path::Path;

use mcap::records::{op, Record};
use mcap::sans_io::summary_reader::{SummaryReadEvent, SummaryReader};

use crate::error::{Error, Result};
use crate::file::BagFile;
use crate::merge::{ChunkRef, Chunks, Entry, Slot};
use crate::{Place, Topic};

/// The MCAP magic, at both ends of the file.
pub(crate) const MAGIC: &[u8; 8] = b"\x89MCAP0\r\n";

/// The largest chunk (compressed or not) read into memory: recorders write a few MiB.
const MAX_CHUNK: u64 = 1 << 32;

/// Messages outside chunks are read in regions of about this many bytes.
const LOOSE_REGION: u64 = 16 << 20;

/// How a chunk is stored.
#[derive(Clone, Debug)]
pub(crate) struct Stored {
    /// Record length (after opcode and length).
    length: u64,
    /// `true` for a run of records outside chunks (no header, no compression).
    loose: bool,
}

/// An MCAP file being read.
pub(crate) struct McapSource {
    f: BagFile,
    /// Channel id to the source's topic number.
    channels: HashMap<u16, usize>,
    /// Schema id to type name.
    schemas: HashMap<u16, String>,
    pub(crate) topics: Vec<Topic>,
    wanted: Vec<bool>,
    raw: Vec<u8>,
    zstd: Option<zstd::bulk::Decompressor<'static>>,
    /// Whether the file had a summary with a chunk index.
    pub(crate) indexed: bool,
    /// Set once reading starts: a channel not known by then is an error, not a new topic.
    frozen: bool,
}

impl McapSource {
    /// Opens the file and finds its topics and chunks.
    pub(crate) fn open(path: &Path) -> Result<(Self, Vec<ChunkRef<Stored>>)> {
        let f = BagFile::open(path)?;
        let file_len = f.len;
        let mut s = McapSource {
            f,
            channels: HashMap::new(),
            schemas: HashMap::new(),
            topics: Vec::new(),
            wanted: Vec::new(),
            raw: Vec::new(),
            zstd: None,
            indexed: false,
            frozen: false,
        };
        let summary = s.summary();
        let chunks = match summary {
            Some(sum) if !sum.chunk_indexes.is_empty() => {
                s.indexed = true;
                let mut ids: Vec<_> = sum.schemas.keys().copied().collect();
                ids.sort_unstable();
                for id in ids {
                    s.schemas.insert(id, sum.schemas[&id].name.clone());
                }
                let mut ids: Vec<_> = sum.channels.keys().copied().collect();
                ids.sort_unstable();
                for id in ids {
                    let c = &sum.channels[&id];
                    let schema = c.schema.as_ref().map_or(0, |s| s.id);
                    s.channel(id, schema, &c.topic, &c.message_encoding);
                }
                if let Some(stats) = &sum.stats {
                    for (id, n) in &stats.channel_message_counts {
                        if let Some(&t) = s.channels.get(id) {
                            s.topics[t].messages = Some(*n);
                        }
                    }
                }
                let mut chunks = Vec::new();
                for c in &sum.chunk_indexes {
                    if c.chunk_start_offset.saturating_add(c.chunk_length) > file_len {
                        return Err(s.f.damaged(
                            "chunk index",
                            c.chunk_start_offset,
                            format!(
                                "names a chunk of {} bytes, past the end of the {file_len}-byte file",
                                c.chunk_length
                            ),
                        ));
                    }
                    chunks.push(ChunkRef {
                        start: c.message_start_time as i64,
                        offset: c.chunk_start_offset,
                        what: Stored {
                            length: c.chunk_length.saturating_sub(9),
                            loose: false,
                        },
                    });
                }
                chunks
            }
            _ => s.scan()?,
        };
        s.wanted = vec![true; s.topics.len()];
        Ok((s, chunks))
    }

    /// The summary section through the `mcap` crate, or `None` (no summary, or a damaged end:
    /// the data section is then walked instead).
    fn summary(&mut self) -> Option<mcap::Summary> {
        if !self.summary_is_sound() {
            return None;
        }
        let mut reader = SummaryReader::new();
        while let Some(event) = reader.next_event() {
            match event.ok()? {
                SummaryReadEvent::ReadRequest(need) => {
                    let n = self.f.file.read(reader.insert(need)).ok()?;
                    reader.notify_read(n);
                }
                SummaryReadEvent::SeekRequest(to) => {
                    let at = self.f.file.seek(to).ok()?;
                    reader.notify_seeked(at);
                }
            }
        }
        reader.finish()
    }

    /// Registers a channel (from the summary or from a record met while reading).
    fn channel(&mut self, id: u16, schema_id: u16, topic: &str, encoding: &str) {
        if self.frozen || self.channels.contains_key(&id) {
            return;
        }
        let type_name = self.schemas.get(&schema_id).cloned().unwrap_or_default();
        let t = Topic::add(
            &mut self.topics,
            &mut self.wanted,
            topic,
            &type_name,
            encoding,
        );
        self.channels.insert(id, t);
    }

    /// Whether the records from the footer's summary start up to the footer are framed end to
    /// end and hold no attachment, before the `mcap` crate parses them: the format puts no
    /// attachment in the summary section, and mcap 0.26 panics on an attachment record too
    /// short for its own header (slicing before its length check; found by `scripts/fuzz`)
    /// instead of returning an error. A file without a summary passes (the crate says so
    /// itself).
    fn summary_is_sound(&mut self) -> bool {
        // The footer record (opcode, length, summary start, summary offset start, CRC) and the
        // closing magic.
        const FOOTER_LEN: u64 = 1 + 8 + 8 + 8 + 4;
        let Some(footer_at) = self.f.len.checked_sub(FOOTER_LEN + MAGIC.len() as u64) else {
            return false;
        };
        let mut footer = [0u8; FOOTER_LEN as usize];
        if self.f.read_at(footer_at, &mut footer, "footer").is_err() || footer[0] != op::FOOTER {
            return false;
        }
        let le = |b: &[u8]| u64::from_le_bytes(b.try_into().expect("8 bytes"));
        let summary_start = le(&footer[9..17]);
        if summary_start == 0 {
            return true;
        }
        let mut pos = summary_start;
        let mut head = [0u8; 9];
        while pos < footer_at {
            if pos + 9 > footer_at || self.f.read_at(pos, &mut head, "record").is_err() {
                return false;
            }
            if head[0] == op::ATTACHMENT {
                return false;
            }
            match pos
                .checked_add(9)
                .and_then(|p| p.checked_add(le(&head[1..9])))
            {
                Some(end) if end <= footer_at => pos = end,
                _ => return false,
            }
        }
        pos == footer_at
    }

    /// Walks the data section's records (a file without a summary): chunks are read to find
    /// the channels in them; runs of messages outside chunks become regions.
    fn scan(&mut self) -> Result<Vec<ChunkRef<Stored>>> {
        let mut chunks = Vec::new();
        let mut pos = MAGIC.len() as u64;
        let mut loose: Option<(u64, u64, i64)> = None;
        let mut head = [0u8; 9 + 26];
        while pos + 9 <= self.f.len {
            self.f.read_at(pos, &mut head[..9], "record")?;
            let opcode = head[0];
            let len = u64::from_le_bytes(head[1..9].try_into().expect("8 bytes"));
            let end = pos.checked_add(9).and_then(|p| p.checked_add(len));
            let Some(end) = end.filter(|&e| e <= self.f.len) else {
                return Err(self.f.damaged(
                    "record",
                    pos,
                    format!("opcode {opcode:#04x} claims {len} bytes, past the end of the file"),
                ));
            };
            let is_loose = matches!(opcode, op::MESSAGE | op::SCHEMA | op::CHANNEL);
            if !is_loose || loose.is_some_and(|(a, _, _)| end - a > LOOSE_REGION) {
                if let Some((a, b, t)) = loose.take() {
                    chunks.push(self.loose_region(a, b, t));
                }
            }
            match opcode {
                op::CHUNK => {
                    let length = len;
                    let c = ChunkRef {
                        start: 0,
                        offset: pos,
                        what: Stored {
                            length,
                            loose: false,
                        },
                    };
                    let mut slot = Slot::default();
                    self.read_chunk(&c, &mut slot)?;
                    let start = slot.entries.first().map_or(0, |e| e.time);
                    chunks.push(ChunkRef { start, ..c });
                }
                op::MESSAGE | op::SCHEMA | op::CHANNEL => {
                    let mut t = i64::MAX;
                    if opcode == op::MESSAGE {
                        let n = (len as usize).min(26);
                        self.f.read_at(pos + 9, &mut head[9..9 + n], "message")?;
                        if n >= 22 {
                            t = u64::from_le_bytes(head[15..23].try_into().expect("8 bytes"))
                                as i64;
                        }
                    } else {
                        let mut body = vec![0; len as usize];
                        self.f.read_at(pos + 9, &mut body, "record")?;
                        self.record(opcode, &body, pos)?;
                    }
                    let (a, _, t0) = loose.unwrap_or((pos, end, i64::MAX));
                    loose = Some((a, end, t0.min(t)));
                }
                op::DATA_END | op::FOOTER => break,
                _ => {}
            }
            pos = end;
        }
        if let Some((a, b, t)) = loose.take() {
            chunks.push(self.loose_region(a, b, t));
        }
        Ok(chunks)
    }

    fn loose_region(&self, a: u64, b: u64, t: i64) -> ChunkRef<Stored> {
        ChunkRef {
            start: if t == i64::MAX { 0 } else { t },
            offset: a,
            what: Stored {
                length: b - a,
                loose: true,
            },
        }
    }

    /// A schema or channel record; others are ignored.
    fn record(&mut self, opcode: u8, body: &[u8], at: u64) -> Result<()> {
        if opcode != op::SCHEMA && opcode != op::CHANNEL {
            return Ok(());
        }
        match mcap::parse_record(opcode, body) {
            Ok(Record::Schema { header, .. }) => {
                self.schemas.insert(header.id, header.name);
            }
            Ok(Record::Channel(c)) => {
                self.channel(c.id, c.schema_id, &c.topic, &c.message_encoding)
            }
            Ok(_) => {}
            Err(e) => return Err(self.f.damaged("record", at, e.to_string())),
        }
        Ok(())
    }

    /// Reads a chunk (or a loose region) into a slot: decompressed, CRC-checked, its messages
    /// indexed and sorted.
    fn read_chunk(&mut self, c: &ChunkRef<Stored>, slot: &mut Slot) -> Result<()> {
        let at = c.offset;
        slot.loose = c.what.loose;
        let mut raw = std::mem::take(&mut self.raw);
        if c.what.length > MAX_CHUNK {
            return Err(self
                .f
                .damaged("chunk", at, format!("{} bytes long", c.what.length)));
        }
        raw.resize(c.what.length as usize, 0);
        let start = if c.what.loose { at } else { at + 9 };
        let r = self.f.read_at(start, &mut raw, "chunk");
        let r = r.and_then(|()| {
            if c.what.loose {
                slot.buf.clear();
                slot.buf.extend_from_slice(&raw);
                Ok(())
            } else {
                self.decompress(at, &raw, &mut slot.buf)
            }
        });
        self.raw = raw;
        r?;
        let base = if c.what.loose { at } else { 0 };
        self.index(slot, at, base)?;
        slot.sort();
        Ok(())
    }

    /// The chunk record's header, then its records decompressed into `out`.
    fn decompress(&mut self, at: u64, raw: &[u8], out: &mut Vec<u8>) -> Result<()> {
        let bad = |reason: String| Error::Damaged {
            path: self.f.path.clone(),
            record: "chunk".into(),
            offset: at,
            reason,
        };
        let header = match mcap::parse_record(op::CHUNK, raw) {
            Ok(Record::Chunk { header, .. }) => header,
            Ok(_) => unreachable!("parse_record(CHUNK) gives a chunk"),
            Err(e) => return Err(bad(format!("header: {e}"))),
        };
        let data_start = 8 + 8 + 8 + 4 + 4 + header.compression.len() + 8;
        let data = raw
            .get(data_start..)
            .and_then(|d| d.get(..header.compressed_size as usize))
            .ok_or_else(|| {
                bad(format!(
                    "{} compressed bytes claimed, past the record",
                    header.compressed_size
                ))
            })?;
        let size = header.uncompressed_size;
        if size > MAX_CHUNK {
            return Err(bad(format!("claims {size} bytes uncompressed")));
        }
        let size = size as usize;
        out.clear();
        out.try_reserve(size)
            .map_err(|_| bad(format!("cannot hold {size} bytes")))?;
        match header.compression.as_str() {
            "" => out.extend_from_slice(data),
            "zstd" => {
                let d = match &mut self.zstd {
                    Some(d) => d,
                    None => self.zstd.insert(
                        zstd::bulk::Decompressor::new().map_err(|e| bad(format!("zstd: {e}")))?,
                    ),
                };
                d.decompress_to_buffer(data, out)
                    .map_err(|e| bad(format!("zstd: {e}")))?;
            }
            "lz4" => {
                let mut d = lz4::Decoder::new(data).map_err(|e| bad(format!("lz4: {e}")))?;
                (&mut d)
                    .take(size as u64 + 1)
                    .read_to_end(out)
                    .map_err(|e| bad(format!("lz4: {e}")))?;
            }
            other => {
                return Err(bad(format!(
                    "compression {other:?} is not zstd, lz4 or none"
                )))
            }
        }
        if out.len() != size {
            return Err(bad(format!(
                "decompresses to {} bytes, not the {size} its header says",
                out.len()
            )));
        }
        if header.uncompressed_crc != 0 {
            let crc = crc32fast::hash(out);
            if crc != header.uncompressed_crc {
                return Err(bad(format!(
                    "CRC {crc:#010x} of its records is not the {:#010x} its header says",
                    header.uncompressed_crc
                )));
            }
        }
        Ok(())
    }

    /// Indexes the messages of a slot's records; `base` is the file offset of the records for a
    /// loose region (0 for a chunk, whose places are offsets in its records).
    fn index(&mut self, slot: &mut Slot, chunk: u64, base: u64) -> Result<()> {
        let buf = std::mem::take(&mut slot.buf);
        let mut pos = 0usize;
        let place = |pos: usize| {
            if base == 0 {
                format!("chunk at byte {chunk}, records byte {pos}")
            } else {
                format!("byte {}", base + pos as u64)
            }
        };
        let result = (|| {
            while pos < buf.len() {
                let head = buf.get(pos..pos + 9).ok_or_else(|| {
                    self.f.damaged(
                        "chunk",
                        chunk,
                        format!("records end inside a record header ({})", place(pos)),
                    )
                })?;
                let opcode = head[0];
                let len = u64::from_le_bytes(head[1..9].try_into().expect("8 bytes"));
                let body_start = pos + 9;
                let body = usize::try_from(len)
                    .ok()
                    .and_then(|l| buf.get(body_start..body_start.checked_add(l)?))
                    .ok_or_else(|| {
                        self.f.damaged(
                            "chunk",
                            chunk,
                            format!(
                                "a record of {len} bytes runs past the records ({})",
                                place(pos)
                            ),
                        )
                    })?;
                if opcode == op::MESSAGE {
                    if body.len() < 22 {
                        return Err(self.f.damaged(
                            "chunk",
                            chunk,
                            format!("a message record of {} bytes ({})", body.len(), place(pos)),
                        ));
                    }
                    let channel = u16::from_le_bytes([body[0], body[1]]);
                    let time = u64::from_le_bytes(body[6..14].try_into().expect("8 bytes"));
                    let Some(&topic) = self.channels.get(&channel) else {
                        return Err(self.f.damaged(
                            "chunk",
                            chunk,
                            format!("a message on channel {channel}, which no channel record defines ({})", place(pos)),
                        ));
                    };
                    if self.wanted.get(topic).copied().unwrap_or(true) {
                        slot.entries.push(Entry {
                            time: time as i64,
                            topic,
                            start: body_start + 22,
                            len: body.len() - 22,
                            record: pos,
                        });
                    }
                } else {
                    let at = if base == 0 { chunk } else { base + pos as u64 };
                    let body = body.to_vec();
                    self.record(opcode, &body, at)?;
                }
                pos = body_start + body.len();
            }
            Ok(())
        })();
        slot.buf = buf;
        result
    }
}

impl Chunks for McapSource {
    type What = Stored;

    fn select(&mut self, wanted: &[bool]) {
        self.wanted = wanted.to_vec();
    }

    fn freeze(&mut self) {
        self.frozen = true;
    }

    fn load(&mut self, c: &ChunkRef<Stored>, slot: &mut Slot) -> Result<()> {
        self.read_chunk(c, slot)
    }

    fn place(slot: &Slot, e: &Entry) -> Place {
        if slot.loose {
            Place::File(slot.offset + e.record as u64)
        } else {
            Place::Chunk {
                chunk: slot.offset,
                record: e.record as u64,
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `scripts/fuzz`'s bag target found this file (2026-12-22): a footer whose summary
    /// starts at an attachment record of 47 bytes, too short for the header it claims; mcap
    /// 0.26's summary reader panicked slicing it. It is now read as a file whose summary cannot
    /// be used: the data section is walked, and its damage is an error naming the place.
    #[test]
    fn an_attachment_in_the_summary_is_an_error_not_a_panic() {
        let bytes: [u8; 106] = [
            137, 77, 67, 65, 80, 48, 13, 10, 1, 0, 0, 0, 0, 0, 0, 11, 0, 0, 9, 47, 0, 0, 0, 0, 0,
            0, 0, 0, 0, 0, 0, 0, 7, 0, 0, 0, 0, 0, 0, 0, 0, 0, 32, 2, 0, 0, 0, 0, 0, 10, 0, 0, 0,
            0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 2, 2, 0, 0, 34, 2, 61, 45, 6, 0, 18, 0, 0,
            0, 0, 0, 0, 0, 0, 128, 0, 0, 61, 128, 142, 100, 247, 251, 189, 59, 137, 77, 67, 65, 80,
            48, 13, 10,
        ];
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("fuzzed.mcap");
        std::fs::write(&path, bytes).unwrap();
        let e = McapSource::open(&path).err().map(|e| e.to_string());
        assert_eq!(
            e.as_deref(),
            Some(format!(
                "{}: damaged record at byte offset 8: opcode 0x01 claims 3096224743817216 bytes, past the end of the file",
                path.display()
            ))
            .as_deref()
        );
    }
}
