//! Messages of chunked bags in log-time order, with a few chunks in memory.
//!
//! MCAP and ROS 1 bags store messages in compressed chunks, each with the span of log times it
//! holds; chunks written by several threads or recorders overlap. Chunks are opened in order of
//! their first time, and the earliest message of the open chunks is given next; a chunk is opened
//! as soon as its first time is not after that message, so the order is right whenever chunks
//! tell their spans truly. Equal times keep the order of chunks in the file, then of records in
//! a chunk, so the order never depends on anything but the file.

use crate::error::Result;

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
                slot.buf.clear();
                slot.entries.clear();
                slot.next = 0;
                let chunk = &self.chunks[self.next_chunk];
                slot.offset = chunk.offset;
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
