//! Where a COPC file's records wait until the last point is in: on disk, grouped by cube of
//! the file's integer grid ([`CELL_SHIFT`]), so that the octree is built a part at a time
//! with bounded memory. Each block is compressed (its records' bytes gathered by their place
//! in the record, then zstd at a fast level), so that the spill takes less room than the
//! output. The file has no name once open (it goes with the process, whatever ends it) and is
//! written and read past the page cache where the file system allows (`O_DIRECT`, as the
//! plain LAS output: [`crate::append`]).

use std::fs::{File, OpenOptions};
use std::io;
use std::os::unix::fs::FileExt;
use std::path::{Path, PathBuf};

use rustc_hash::FxHashMap;

use crate::append::{open_direct, ALIGN};
use crate::record::RECORD_LEN;

/// A spill cell is 2^15 integer steps on a side (32.768 m at 1 mm): the finest part the
/// octree is built in.
pub(crate) const CELL_SHIFT: u32 = 15;

/// Records of one block: 256 KiB of whole records, compressed and padded to [`ALIGN`] on disk.
const BLOCK_RECORDS: usize = (256 << 10) / RECORD_LEN;

/// Cells with a block in memory at most; past it the least recently used half is written
/// out (`BLOCK_RECORDS` records each: 64 MiB in all).
const MAX_OPEN: usize = 256;

/// A cell's position: integer coordinates shifted right by [`CELL_SHIFT`].
pub(crate) type Cell = [i32; 3];

/// The cell of a record.
#[inline]
pub(crate) fn cell_of(rec: &[u8]) -> Cell {
    std::array::from_fn(|i| {
        i32::from_le_bytes(rec[4 * i..4 * i + 4].try_into().expect("4 bytes")) >> CELL_SHIFT
    })
}

/// The records of one cell gathered in memory, a block's worth at most, until they go to the
/// disk compressed (the compressed copy is what needs alignment: [`Aligned`]).
struct Block {
    buf: Vec<u8>,
    records: usize,
    used: u64,
}

impl Block {
    fn new() -> Block {
        Block {
            buf: vec![0u8; BLOCK_RECORDS * RECORD_LEN],
            records: 0,
            used: 0,
        }
    }
}

/// Level of the blocks' zstd compression: a negative one, faster than its fastest default.
/// With each block's bytes gathered by their place in the record ([`shuffle`]), blocks of the
/// 300 s walk's records come to a seventh of their size (7.3x, at 1.3 GB/s on one core; level
/// 1 on the records as they are gave 3.8x at 0.44 GB/s); COPC's own LAZ is 4.6x.
const ZSTD_LEVEL: i32 = -1;

/// `records` (whole records of [`RECORD_LEN`]) into `planes` by byte: the first byte of each
/// record, then the second, and so on. A block's records share most of their high bytes
/// (coordinates a few metres apart, times a second apart, few classes and flags), which the
/// planes put side by side for the compressor.
fn shuffle(records: &[u8], planes: &mut Vec<u8>) {
    let n = records.len() / RECORD_LEN;
    planes.resize(records.len(), 0);
    for (r, rec) in records.chunks_exact(RECORD_LEN).enumerate() {
        for (k, &b) in rec.iter().enumerate() {
            planes[k * n + r] = b;
        }
    }
}

/// The records of `planes` ([`shuffle`]'s) back into `records`, whose length is the same.
fn unshuffle(planes: &[u8], records: &mut [u8]) {
    let n = planes.len() / RECORD_LEN;
    for (r, rec) in records.chunks_exact_mut(RECORD_LEN).enumerate() {
        for (k, b) in rec.iter_mut().enumerate() {
            *b = planes[k * n + r];
        }
    }
}

/// Bytes on disk, at most, of a compressed block of [`BLOCK_RECORDS`].
fn packed_len() -> usize {
    zstd::zstd_safe::compress_bound(BLOCK_RECORDS * RECORD_LEN).div_ceil(ALIGN) * ALIGN
}

/// A buffer whose first byte is on an [`ALIGN`] boundary, for direct I/O.
struct Aligned {
    buf: Vec<u8>,
    start: usize,
}

impl Aligned {
    fn new(len: usize) -> Aligned {
        let buf = vec![0u8; len + ALIGN];
        let start = buf.as_ptr().align_offset(ALIGN);
        Aligned { buf, start }
    }

    fn bytes(&mut self, len: usize) -> &mut [u8] {
        &mut self.buf[self.start..self.start + len]
    }
}

/// Where a block is on disk: its offset, its records, its compressed bytes (the disk holds
/// them padded to [`ALIGN`]).
#[derive(Clone, Copy)]
struct Stored {
    at: u64,
    records: usize,
    bytes: usize,
}

/// Records on disk by cell.
pub(crate) struct Spill {
    /// The directory the file is in (a spill of a cell's records by finer cube goes beside).
    dir: PathBuf,
    direct: Option<File>,
    plain: File,
    /// Where the next block goes.
    end: u64,
    slots: Vec<(Cell, Block)>,
    slot_of: FxHashMap<Cell, usize>,
    /// Blocks on disk by cell.
    blocks: FxHashMap<Cell, Vec<Stored>>,
    tick: u64,
    zstd: zstd::bulk::Compressor<'static>,
    /// A block's bytes by place in the record ([`shuffle`]).
    planes: Vec<u8>,
    /// A block compressed, padded for the disk.
    packed: Aligned,
}

impl Spill {
    /// A spill in directory `dir` (the output's: the same file system, room the user chose).
    pub(crate) fn create(dir: &Path) -> io::Result<Spill> {
        let (plain, path) = tempfile::Builder::new()
            .prefix(".lidarfuse-copc-")
            .suffix(".spill")
            .tempfile_in(dir)?
            .into_parts();
        let direct = open_direct(&path, OpenOptions::new().read(true).write(true)).ok();
        // Unnamed from here on: the open handles keep it until the spill is dropped.
        drop(path);
        Ok(Spill {
            dir: dir.to_path_buf(),
            direct,
            plain,
            end: 0,
            slots: Vec::new(),
            slot_of: FxHashMap::default(),
            blocks: FxHashMap::default(),
            tick: 0,
            zstd: zstd::bulk::Compressor::new(ZSTD_LEVEL)?,
            planes: Vec::with_capacity(BLOCK_RECORDS * RECORD_LEN),
            packed: Aligned::new(packed_len()),
        })
    }

    /// Appends whole records, each to its cell ([`cell_of`]).
    pub(crate) fn write(&mut self, records: &[u8]) -> io::Result<()> {
        self.write_keyed(records, cell_of)
    }

    /// Appends whole records, each to the group `key` gives it.
    pub(crate) fn write_keyed(
        &mut self,
        records: &[u8],
        key: impl Fn(&[u8]) -> Cell,
    ) -> io::Result<()> {
        self.tick += 1;
        let mut last: Option<(Cell, usize)> = None;
        for rec in records.chunks_exact(RECORD_LEN) {
            let cell = key(rec);
            let slot = match last {
                Some((c, s)) if c == cell => s,
                _ => {
                    let s = self.slot(cell)?;
                    last = Some((cell, s));
                    s
                }
            };
            let (_, b) = &mut self.slots[slot];
            let at = b.records * RECORD_LEN;
            b.buf[at..at + RECORD_LEN].copy_from_slice(rec);
            b.records += 1;
            b.used = self.tick;
            if b.records == BLOCK_RECORDS {
                self.write_out(slot)?;
            }
        }
        Ok(())
    }

    /// The slot holding `cell`'s block, made (and others written out first if too many are
    /// held).
    fn slot(&mut self, cell: Cell) -> io::Result<usize> {
        if let Some(&s) = self.slot_of.get(&cell) {
            return Ok(s);
        }
        if self.slots.len() >= MAX_OPEN {
            let mut ticks: Vec<u64> = self.slots.iter().map(|(_, b)| b.used).collect();
            ticks.sort_unstable();
            let cut = ticks[ticks.len() / 2];
            for s in 0..self.slots.len() {
                if self.slots[s].1.used <= cut {
                    self.write_out(s)?;
                }
            }
            self.slots.retain(|(_, b)| b.records > 0);
            self.slot_of = (self.slots.iter().enumerate())
                .map(|(s, (c, _))| (*c, s))
                .collect();
        }
        self.slots.push((cell, Block::new()));
        self.slot_of.insert(cell, self.slots.len() - 1);
        Ok(self.slots.len() - 1)
    }

    /// Writes the block of `slot`, compressed, to the end of the file and empties it.
    fn write_out(&mut self, slot: usize) -> io::Result<()> {
        let Spill {
            slots,
            zstd,
            planes,
            packed,
            direct,
            plain,
            blocks,
            end,
            ..
        } = self;
        let (cell, b) = &mut slots[slot];
        if b.records == 0 {
            return Ok(());
        }
        shuffle(&b.buf[..b.records * RECORD_LEN], planes);
        let room = packed_len();
        let bytes = zstd.compress_to_buffer(&planes[..], packed.bytes(room))?;
        let n = bytes.div_ceil(ALIGN) * ALIGN;
        let out = packed.bytes(n);
        out[bytes..].fill(0);
        let done = match direct.as_ref() {
            Some(f) => match f.write_all_at(out, *end) {
                Err(e) if e.kind() == io::ErrorKind::InvalidInput => false,
                r => r.map(|_| true)?,
            },
            None => false,
        };
        if !done {
            *direct = None;
            plain.write_all_at(out, *end)?;
        }
        blocks.entry(*cell).or_default().push(Stored {
            at: *end,
            records: b.records,
            bytes,
        });
        *end += n as u64;
        b.records = 0;
        Ok(())
    }

    /// Writes out what is held and gives the records back by cell.
    pub(crate) fn finish(mut self) -> io::Result<Cells> {
        for s in 0..self.slots.len() {
            self.write_out(s)?;
        }
        let counts = (self.blocks.iter())
            .map(|(c, b)| (*c, b.iter().map(|s| s.records as u64).sum()))
            .collect();
        Ok(Cells {
            dir: self.dir,
            direct: self.direct,
            plain: self.plain,
            blocks: self.blocks,
            counts,
        })
    }
}

/// The spilled records, read back a cell at a time.
pub(crate) struct Cells {
    pub(crate) dir: PathBuf,
    direct: Option<File>,
    plain: File,
    blocks: FxHashMap<Cell, Vec<Stored>>,
    /// Records of each cell.
    pub(crate) counts: FxHashMap<Cell, u64>,
}

impl Cells {
    /// Appends the records of `cell` to `out` (in the order they came).
    pub(crate) fn read(&self, cell: Cell, out: &mut Vec<u8>) -> io::Result<()> {
        self.for_each_block(cell, |records| {
            out.extend_from_slice(records);
            Ok(())
        })
    }

    /// Hands the records of `cell` to `f` a block at a time (in the order they came).
    pub(crate) fn for_each_block(
        &self,
        cell: Cell,
        mut f: impl FnMut(&[u8]) -> io::Result<()>,
    ) -> io::Result<()> {
        let Some(stored) = self.blocks.get(&cell) else {
            return Ok(());
        };
        let mut packed = Aligned::new(packed_len());
        let mut raw = vec![0u8; BLOCK_RECORDS * RECORD_LEN];
        let mut planes = vec![0u8; BLOCK_RECORDS * RECORD_LEN];
        let mut unzstd = zstd::bulk::Decompressor::new()?;
        for s in stored {
            let buf = packed.bytes(s.bytes.div_ceil(ALIGN) * ALIGN);
            match &self.direct {
                Some(f) => f.read_exact_at(buf, s.at)?,
                None => self.plain.read_exact_at(buf, s.at)?,
            }
            let n = unzstd.decompress_to_buffer(&buf[..s.bytes], &mut planes[..])?;
            if n != s.records * RECORD_LEN {
                return Err(io::Error::new(
                    io::ErrorKind::InvalidData,
                    "COPC spill: a block came back short",
                ));
            }
            unshuffle(&planes[..n], &mut raw[..n]);
            f(&raw[..n])?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Gathering a block's bytes by place in the record and back gives the records again,
    /// for any number of records; the planes hold each place's bytes in record order.
    #[test]
    fn shuffle_and_back() {
        for n in [0usize, 1, 2, 7, 1000] {
            let records: Vec<u8> = (0..n * RECORD_LEN).map(|i| (i * 31 % 251) as u8).collect();
            let mut planes = Vec::new();
            shuffle(&records, &mut planes);
            assert_eq!(planes.len(), records.len());
            for r in 0..n {
                assert_eq!(planes[3 * n + r], records[r * RECORD_LEN + 3]);
            }
            let mut back = vec![0u8; records.len()];
            unshuffle(&planes, &mut back);
            assert!(back == records, "{n} records");
        }
    }

    /// Records of a street (coordinates within a few metres, intensity and time varying
    /// slowly) take under a fifth of their bytes on disk, and come back the same.
    #[test]
    fn blocks_are_compressed() {
        let dir = tempfile::tempdir().unwrap();
        let mut s = Spill::create(dir.path()).unwrap();
        let mut records = Vec::new();
        for i in 0..100_000u32 {
            let mut rec = [0u8; RECORD_LEN];
            let xyz = [i % 4000, (i / 4000) * 100, 1500 + i % 37];
            for (k, v) in xyz.iter().enumerate() {
                rec[4 * k..4 * k + 4].copy_from_slice(&v.to_le_bytes());
            }
            rec[12..14].copy_from_slice(&((i % 200) as u16).to_le_bytes());
            rec[22..30].copy_from_slice(&(1e5 + f64::from(i) * 1e-5).to_le_bytes());
            records.extend_from_slice(&rec);
        }
        s.write(&records).unwrap();
        for slot in 0..s.slots.len() {
            s.write_out(slot).unwrap();
        }
        assert!(s.end * 5 < records.len() as u64, "{} bytes on disk", s.end);
        let cells = s.finish().unwrap();
        let mut got = Vec::new();
        cells.read([0, 0, 0], &mut got).unwrap();
        assert!(got == records);
    }

    /// Records of many cells, more than fit in memory at once and more than a block per
    /// cell, come back cell by cell in the order they went in, and the spill leaves no file.
    #[test]
    fn records_come_back_by_cell() {
        let dir = tempfile::tempdir().unwrap();
        let mut s = Spill::create(dir.path()).unwrap();
        let mut want: FxHashMap<Cell, Vec<u8>> = FxHashMap::default();
        let mut x: u64 = 0x2545_F491_4F6C_DD1D;
        let mut next = || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            x
        };
        for _ in 0..40 {
            let mut run = Vec::new();
            for _ in 0..5_000 {
                let mut rec = [0u8; RECORD_LEN];
                let r = next();
                let c = [(r % 300) as i32 - 150, ((r >> 20) % 3) as i32, 0];
                for i in 0..3 {
                    let v = (c[i] << CELL_SHIFT) + ((r >> (8 * i)) & 0x7fff) as i32;
                    rec[4 * i..4 * i + 4].copy_from_slice(&v.to_le_bytes());
                }
                rec[30..38.min(RECORD_LEN)].copy_from_slice(&r.to_le_bytes()[..RECORD_LEN - 30]);
                want.entry(cell_of(&rec))
                    .or_default()
                    .extend_from_slice(&rec);
                run.extend_from_slice(&rec);
            }
            s.write(&run).unwrap();
        }
        let cells = s.finish().unwrap();
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
        assert_eq!(cells.counts.len(), want.len());
        for (c, w) in &want {
            let mut got = Vec::new();
            cells.read(*c, &mut got).unwrap();
            assert_eq!(cells.counts[c] as usize * RECORD_LEN, w.len());
            assert!(got == *w, "cell {c:?}");
        }
    }
}
