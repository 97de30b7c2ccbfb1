//! Messages of chunked bags in log-time order, with a few chunks in memory.
//!
//! MCAP and ROS 1 bags store messages in compressed chunks, each with the span of log times it
//! holds; chunks written by several threads or recorders overlap. Chunks are opened in order of
//! their first time, and the earliest message of the open chunks is given next; a chunk is opened
//! as soon as its first time is not after that message, so the order is right whenever chunks
//! tell their spans truly. Equal times keep the order of chunks in the file, then of records in
//! a chunk, so the order never depends on anything but the file.
//!
//! [`Chunked`] reads and decompresses the chunks on a thread of its own, [`AHEAD`] chunks ahead
//! of the merge, so that decompression runs beside the decoding of what the merge gives.

use std::path::{Path, PathBuf};
use std::sync::mpsc::{channel, sync_channel, Receiver, Sender};

use crate::error::{Error, Result};
use crate::{Place, Topic};

/// Chunks read ahead of the merge.
pub(crate) const AHEAD: usize = 2;

/// One message inside a chunk's decompressed records.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Entry {
    /// Log time, ns since the Unix epoch.
    pub time: i64,
    /// The source's topic number.
    pub topic: usize,
    /// Where the message data starts in the chunk's records, and its length.
    pub start: usize,
    pub len: usize,
    /// Byte offset of the message record in the chunk's records.
    pub record: usize,
}

/// A decompressed chunk and its messages, sorted by time.
#[derive(Default)]
pub(crate) struct Slot {
    /// Byte offset of the chunk record in the file.
    pub offset: u64,
    /// `true` when the records are a region of the file itself (places are file offsets).
    pub loose: bool,
    pub buf: Vec<u8>,
    pub entries: Vec<Entry>,
    next: usize,
}

impl Slot {
    fn reset(&mut self, offset: u64) {
        self.buf.clear();
        self.entries.clear();
        self.next = 0;
        self.offset = offset;
    }

    /// Sorts the entries by time, keeping record order for equal times.
    pub fn sort(&mut self) {
        self.entries.sort_by_key(|e| e.time);
    }
}

/// A chunk known from an index or a scan.
#[derive(Clone, Debug)]
pub(crate) struct ChunkRef<T> {
    /// Earliest log time of its messages, ns since the Unix epoch.
    pub start: i64,
    /// Byte offset of its record in the file.
    pub offset: u64,
    /// What the loader needs to read it.
    pub what: T,
}

/// The merge over a bag's chunks.
pub(crate) struct Merger<T> {
    chunks: Vec<ChunkRef<T>>,
    next_chunk: usize,
    slots: Vec<Slot>,
    spare: Vec<Slot>,
    current: Option<(usize, usize)>,
}

impl<T> Merger<T> {
    pub fn new(mut chunks: Vec<ChunkRef<T>>) -> Self {
        chunks.sort_by_key(|c| (c.start, c.offset));
        Merger {
            chunks,
            next_chunk: 0,
            slots: Vec::new(),
            spare: Vec::new(),
            current: None,
        }
    }

    /// Moves to the next message; `load` fills a slot (records, then sorted entries) for a chunk.
    pub fn advance(
        &mut self,
        load: &mut dyn FnMut(&ChunkRef<T>, &mut Slot) -> Result<()>,
    ) -> Result<bool> {
        self.current = None;
        let mut i = 0;
        while i < self.slots.len() {
            if self.slots[i].next >= self.slots[i].entries.len() {
                let s = self.slots.remove(i);
                self.spare.push(s);
            } else {
                i += 1;
            }
        }
        loop {
            let min = self
                .slots
                .iter()
                .enumerate()
                .filter(|(_, s)| s.next < s.entries.len())
                .min_by_key(|(_, s)| (s.entries[s.next].time, s.offset))
                .map(|(i, s)| (i, s.entries[s.next].time));
            let due = self
                .chunks
                .get(self.next_chunk)
                .is_some_and(|c| min.is_none_or(|(_, t)| c.start <= t));
            if due {
                let mut slot = self.spare.pop().unwrap_or_default();
                let chunk = &self.chunks[self.next_chunk];
                slot.reset(chunk.offset);
                self.next_chunk += 1;
                load(chunk, &mut slot)?;
                if slot.entries.is_empty() {
                    self.spare.push(slot);
                } else {
                    self.slots.push(slot);
                }
                continue;
            }
            let Some((i, _)) = min else {
                return Ok(false);
            };
            let e = self.slots[i].next;
            self.slots[i].next += 1;
            self.current = Some((i, e));
            return Ok(true);
        }
    }

    /// The message moved to by the last [`Merger::advance`]: its chunk and entry.
    pub fn current(&self) -> Option<(&Slot, &Entry)> {
        let (i, e) = self.current?;
        let s = &self.slots[i];
        Some((s, &s.entries[e]))
    }
}

/// A container of chunks: what [`Chunked`] needs of MCAP and ROS 1 bags.
pub(crate) trait Chunks: Send + 'static {
    /// What locates a chunk.
    type What: Clone + Send + 'static;
    /// Limits the messages indexed to these topics.
    fn select(&mut self, wanted: &[bool]);
    /// No more topics may be added (reading has started on another thread).
    fn freeze(&mut self);
    /// Reads a chunk into `slot` (its offset set): records, then sorted entries.
    fn load(&mut self, c: &ChunkRef<Self::What>, slot: &mut Slot) -> Result<()>;
    /// Where an entry of a slot is.
    fn place(slot: &Slot, e: &Entry) -> Place;
}

/// Chunks read on another thread, in the merge's order.
struct Ahead {
    rx: Receiver<Result<Slot>>,
    back: Sender<Slot>,
    path: PathBuf,
}

impl Ahead {
    fn start<L: Chunks>(mut loader: L, chunks: Vec<ChunkRef<L::What>>, path: PathBuf) -> Ahead {
        let (tx, rx) = sync_channel(AHEAD);
        let (back, spare) = channel::<Slot>();
        std::thread::spawn(move || {
            for c in &chunks {
                let mut slot = spare.try_recv().unwrap_or_default();
                slot.reset(c.offset);
                let r = loader.load(c, &mut slot).map(|()| slot);
                let failed = r.is_err();
                if tx.send(r).is_err() || failed {
                    return;
                }
            }
        });
        Ahead { rx, back, path }
    }

    /// Puts the next chunk read into `slot`, and sends the slot's old buffers back for reuse.
    fn fill<T>(&mut self, c: &ChunkRef<T>, slot: &mut Slot) -> Result<()> {
        let mut got = self.rx.recv().map_err(|_| Error::Damaged {
            path: self.path.clone(),
            record: "chunk".into(),
            offset: c.offset,
            reason: "the chunk reader stopped".into(),
        })??;
        debug_assert_eq!(got.offset, c.offset, "chunks are read in the merge's order");
        std::mem::swap(slot, &mut got);
        let _ = self.back.send(got);
        Ok(())
    }
}

/// A chunked container's messages in log-time order, chunks read ahead on a thread.
pub(crate) struct Chunked<L: Chunks> {
    /// The container's topics.
    pub topics: Vec<Topic>,
    /// Whether the container had an index of its chunks.
    pub indexed: bool,
    path: PathBuf,
    loader: Option<L>,
    merger: Merger<L::What>,
    ahead: Option<Ahead>,
}

impl<L: Chunks> Chunked<L> {
    pub fn new(
        path: &Path,
        loader: L,
        chunks: Vec<ChunkRef<L::What>>,
        topics: Vec<Topic>,
        indexed: bool,
    ) -> Self {
        Chunked {
            topics,
            indexed,
            path: path.to_path_buf(),
            loader: Some(loader),
            merger: Merger::new(chunks),
            ahead: None,
        }
    }

    /// Limits the messages given to these topics (before the first [`Chunked::advance`]).
    pub fn select(&mut self, wanted: &[bool]) {
        if let Some(l) = &mut self.loader {
            l.select(wanted);
        }
    }

    /// Moves to the next message in log-time order.
    pub fn advance(&mut self) -> Result<bool> {
        if let Some(mut loader) = self.loader.take() {
            loader.freeze();
            self.ahead = Some(Ahead::start(
                loader,
                self.merger.chunks.clone(),
                self.path.clone(),
            ));
        }
        let Some(ahead) = &mut self.ahead else {
            return Ok(false);
        };
        self.merger.advance(&mut |c, slot| ahead.fill(c, slot))
    }

    /// The current message: topic, log time (ns), bytes and place.
    pub fn current(&self) -> Option<(usize, i64, &[u8], Place)> {
        let (slot, e) = self.merger.current()?;
        Some((
            e.topic,
            e.time,
            &slot.buf[e.start..e.start + e.len],
            L::place(slot, e),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Three overlapping chunks whose messages interleave; the merge gives them in time order,
    /// equal times in file order.
    #[test]
    fn overlapping_chunks_come_out_in_time_order() {
        let chunks: Vec<Vec<i64>> = vec![
            vec![10, 40, 70],
            vec![5, 20, 40, 90],
            vec![100, 110],
            vec![],
        ];
        let refs: Vec<ChunkRef<usize>> = chunks
            .iter()
            .enumerate()
            .map(|(i, c)| ChunkRef {
                start: c.iter().copied().min().unwrap_or(0),
                offset: 100 * i as u64,
                what: i,
            })
            .collect();
        let mut m = Merger::new(refs);
        let mut out = Vec::new();
        let mut opened = Vec::new();
        let mut load = |c: &ChunkRef<usize>, s: &mut Slot| {
            opened.push(c.what);
            for (k, &t) in chunks[c.what].iter().enumerate() {
                s.entries.push(Entry {
                    time: t,
                    topic: c.what,
                    start: k,
                    len: 0,
                    record: 0,
                });
            }
            s.sort();
            Ok(())
        };
        while m.advance(&mut load).unwrap() {
            let (s, e) = m.current().unwrap();
            out.push((e.time, s.offset));
        }
        assert_eq!(
            out,
            vec![
                (5, 100),
                (10, 0),
                (20, 100),
                (40, 0),
                (40, 100),
                (70, 0),
                (90, 100),
                (100, 200),
                (110, 200)
            ]
        );
        assert_eq!(opened, vec![3, 1, 0, 2]);
    }
}
