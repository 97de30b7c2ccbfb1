//! The cloud's subsample for the report page's 3-D view ([`crate::view3d`]): chosen evenly in
//! space as the records go out (one point per cube, the cube grown whenever the sample
//! outgrows its bound, so memory stays bounded on a drive of any length), and its bytes for
//! the page.
//!
//! The sample keeps written records as they are (millimetre integers off the file's offset),
//! so a point picked in the view is a point of the file, to the millimetre.

use std::io::Write;

use crate::record::{adjusted_gps_s, class, xyz_mm, SCALE_M};

/// One record in this many is a candidate: a 5-minute drive still offers 4 million points for a
/// sample of a million, at a sixteenth of the cost in the write thread (as the pictures).
pub const STRIDE: usize = 16;

/// Candidates whose table reads go out together (see [`Sampler::add_batch`]).
const BATCH: usize = 64;

/// The first cube's edge, millimetres: finer than the sensor's own spacing at a few metres, so
/// a short drive keeps every candidate.
const FIRST_CELL_MM: i64 = 10;

/// The view's subsample of a cloud being written.
#[derive(Clone, Debug)]
pub struct Sampler {
    /// About how many points the sample may hold: it thins at 1.5 times this.
    target: usize,
    /// The cube's edge, millimetres (record units).
    cell_mm: i64,
    /// Cubes that hold a point: bit `slot(key)` of this table is set for each taken cube.
    /// Two cubes may share a bit (one in twenty at the fullest), which leaves a candidate out
    /// as if its cube were taken: the sample stays even, a few per cent thinner, and a check
    /// is one read of a table a fifth the size of a set of keys (a set cost 7 % of the job).
    taken: Vec<u64>,
    /// log2 of the table's bits: 16 or more bits per point the sample may hold.
    bits_log2: u32,
    /// The sample, in the order the records went out.
    points: Vec<Kept>,
    /// Records seen, for the stride.
    seen: u64,
}

/// One sampled record.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Kept {
    /// x, y, z, millimetres off the file's offset (the record's integers).
    xyz: [i32; 3],
    /// The record's intensity (0..65535).
    intensity: u16,
    /// GPS time, seconds since the GPS epoch (the record's adjusted standard time plus 1e9).
    gps_s: f64,
}

/// A finished sample: what the page draws. Its points are at most 1.5 times the target, and
/// over half of it where the cloud had that many cubes' worth.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct CloudSample {
    /// The file's offset, CRS metres: a point is `xyz_mm * 0.001 + offset_m`.
    pub offset_m: [f64; 3],
    /// The last cube's edge, metres: no two points of the sample share a cube this size.
    pub cell_m: f64,
    /// x, y, z of each point, millimetres off `offset_m`.
    pub xyz_mm: Vec<[i32; 3]>,
    /// Each point's intensity, the record's (0..65535).
    pub intensity: Vec<u16>,
    /// Each point's GPS time, seconds since the GPS epoch.
    pub gps_s: Vec<f64>,
}

impl Sampler {
    /// A sampler of about `target` points (at most 1.5 times that).
    pub fn new(target: usize) -> Sampler {
        let bits_log2 = (target.max(1) * 24)
            .next_power_of_two()
            .trailing_zeros()
            .max(12);
        Sampler {
            target: target.max(1),
            cell_mm: FIRST_CELL_MM,
            taken: vec![0; 1 << (bits_log2 - 6)],
            bits_log2,
            points: Vec::with_capacity(target.max(1) * 3 / 2 + 1),
            seen: 0,
        }
    }

    /// Offers every [`STRIDE`]th of `bytes`, records of `record_len` bytes as
    /// [`crate::record`] lays them out; noise (class 7) is left out.
    pub fn add_records(&mut self, bytes: &[u8], record_len: usize) {
        let records = bytes.len() / record_len;
        // The first record of these that is a candidate: records seen so far count on.
        let first = (STRIDE - (self.seen % STRIDE as u64) as usize) % STRIDE;
        self.seen += records as u64;
        let mut batch = Vec::with_capacity(BATCH);
        for r in bytes.chunks_exact(record_len).skip(first).step_by(STRIDE) {
            if r[16] == class::NOISE {
                continue;
            }
            let p = Kept {
                xyz: xyz_mm(r),
                intensity: u16::from_le_bytes([r[12], r[13]]),
                gps_s: adjusted_gps_s(r) + 1e9,
            };
            batch.push((self.slot(cube(p.xyz, self.cell_mm)), p));
            if batch.len() == BATCH {
                self.add_batch(&batch);
                batch.clear();
            }
        }
        self.add_batch(&batch);
    }

    /// Adds `batch` (each candidate with its cube's bit) in order, having first read each
    /// candidate's word of the table: those reads do not wait on each other, so the memory
    /// serves them together instead of one miss after another (the table is larger than the
    /// caches; this halves the sampling).
    fn add_batch(&mut self, batch: &[(u64, Kept)]) {
        let touched = batch
            .iter()
            .fold(0, |acc, (slot, _)| acc ^ self.taken[(slot >> 6) as usize]);
        std::hint::black_box(touched);
        for (k, &(slot, p)) in batch.iter().enumerate() {
            if self.take(slot) {
                self.points.push(p);
                if self.points.len() > self.target + self.target / 2 {
                    self.thin();
                    // The cube grew: the rest of the batch goes by the new one.
                    let rest: Vec<_> = batch[k + 1..]
                        .iter()
                        .map(|&(_, p)| (self.slot(cube(p.xyz, self.cell_mm)), p))
                        .collect();
                    return self.add_batch(&rest);
                }
            }
        }
    }

    /// The bit of the table for the cube of `key`: MurmurHash3's finaliser, whose top bits
    /// are even for any keys (a multiply alone maps the lattice of a floor's cubes onto a
    /// fifth of the bits).
    fn slot(&self, key: u64) -> u64 {
        let mut h = key ^ key >> 33;
        h = h.wrapping_mul(0xff51_afd7_ed55_8ccd);
        h ^= h >> 33;
        h = h.wrapping_mul(0xc4ce_b9fe_1a85_ec53);
        h ^= h >> 33;
        h >> (64 - self.bits_log2)
    }

    /// Marks bit `slot` of the table taken; false if it was (its cube, or one sharing its
    /// bit, holds a point).
    fn take(&mut self, slot: u64) -> bool {
        let (word, bit) = (&mut self.taken[(slot >> 6) as usize], 1u64 << (slot & 63));
        let free = *word & bit == 0;
        *word |= bit;
        free
    }

    /// Grows the cube by two fifths until the sample is within its target, keeping the first
    /// point of each cube in the order they came. On surfaces one step halves the sample, so
    /// it grows back a long way before the next (each step re-inserts the whole sample).
    fn thin(&mut self) {
        while self.points.len() > self.target {
            self.cell_mm += (self.cell_mm * 2 + 4) / 5;
            self.taken.fill(0);
            let mut points = std::mem::take(&mut self.points);
            points.retain(|p| self.take(self.slot(cube(p.xyz, self.cell_mm))));
            self.points = points;
        }
    }

    /// The sample, with the file's offset (CRS metres).
    pub fn finish(self, offset_m: [f64; 3]) -> CloudSample {
        CloudSample {
            offset_m,
            cell_m: self.cell_mm as f64 * SCALE_M,
            xyz_mm: self.points.iter().map(|p| p.xyz).collect(),
            intensity: self.points.iter().map(|p| p.intensity).collect(),
            gps_s: self.points.iter().map(|p| p.gps_s).collect(),
        }
    }
}

/// The key of the cube holding `xyz` (millimetres), of edge `cell_mm`: its three indices,
/// 21 bits each, in one word (a third of the set's memory and misses of three words). Cubes
/// 2^21 edges apart (21 km at the first edge) share a key, so in a cloud that wide a point
/// may be left out where a far one was kept: the sample stays even, if a little thinner.
fn cube(xyz: [i32; 3], cell_mm: i64) -> u64 {
    const MASK: u64 = (1 << 21) - 1;
    let [x, y, z] = xyz.map(|v| i64::from(v).div_euclid(cell_mm) as u64 & MASK);
    x | y << 21 | z << 42
}

impl CloudSample {
    /// Points in the sample.
    pub fn len(&self) -> usize {
        self.xyz_mm.len()
    }

    /// Whether the sample is empty.
    pub fn is_empty(&self) -> bool {
        self.xyz_mm.is_empty()
    }

    /// The bytes the page's script reads, gzip-compressed: for `n` points, x, y and z as
    /// little-endian i32 millimetres off the offset (n each, planes one after the other), each
    /// point's second from `first_s` as little-endian u16 (n; 65535 for one before it or over
    /// 18 hours after it), then the intensity's high byte (n). Each plane starts aligned to its
    /// type, for the script's typed arrays.
    pub fn payload(&self, first_s: i64) -> Vec<u8> {
        let n = self.len();
        let mut raw = Vec::with_capacity(n * 15);
        for k in 0..3 {
            for p in &self.xyz_mm {
                raw.extend_from_slice(&p[k].to_le_bytes());
            }
        }
        for &t in &self.gps_s {
            let s = t.floor() as i64 - first_s;
            let s = u16::try_from(s).unwrap_or(u16::MAX);
            raw.extend_from_slice(&s.to_le_bytes());
        }
        raw.extend(self.intensity.iter().map(|i| (i >> 8) as u8));
        let mut gz = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::fast());
        // Writing to a Vec cannot fail.
        let _ = gz.write_all(&raw);
        gz.finish().unwrap_or_default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::record::RECORD_LEN;

    /// A record at `xyz` millimetres, of class `c`.
    fn record(xyz: [i32; 3], c: u8) -> [u8; RECORD_LEN] {
        let mut r = [0u8; RECORD_LEN];
        for k in 0..3 {
            r[4 * k..4 * k + 4].copy_from_slice(&xyz[k].to_le_bytes());
        }
        r[12..14].copy_from_slice(&0x1234u16.to_le_bytes());
        r[16] = c;
        r[22..30].copy_from_slice(&400_000_000.25f64.to_le_bytes());
        r
    }

    /// Four million records strewn over a floor of 200 x 200 m (seeded), sampled to about
    /// 10 000 points, are spread evenly over it: each of its 100 squares of 20 m holds its
    /// hundredth within a fifth; the records come back as written, and noise never enters.
    #[test]
    fn a_floor_is_sampled_evenly() {
        let mut s = Sampler::new(10_000);
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = |m: u64| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state % m) as i32
        };
        let mut bytes = Vec::new();
        for i in 0..4_000_000u32 {
            let c = if i % 97 == 0 { class::NOISE } else { 2 };
            let (x, y) = (next(200_000), next(200_000));
            bytes.extend_from_slice(&record([x, y, x % 7], c));
            if bytes.len() > 1 << 20 {
                s.add_records(&bytes, RECORD_LEN);
                bytes.clear();
            }
        }
        s.add_records(&bytes, RECORD_LEN);
        let sample = s.finish([10.0, 20.0, 0.0]);
        let n = sample.len();
        assert!((6_000..=15_000).contains(&n), "{n} points");
        let mut squares = [0usize; 100];
        for p in &sample.xyz_mm {
            squares[(p[1] / 20_000 * 10 + p[0] / 20_000) as usize] += 1;
        }
        for (k, &c) in squares.iter().enumerate() {
            let share = c as f64 / n as f64 * 100.0;
            assert!((0.8..1.2).contains(&share), "square {k}: {share:.2} %");
        }
        assert!(sample.intensity.iter().all(|&v| v == 0x1234));
        assert!(sample.gps_s.iter().all(|&t| t == 1_400_000_000.25));
        assert!(sample.xyz_mm.iter().all(|p| p[2] == p[0] % 7));
        let cubes: rustc_hash::FxHashSet<u64> = sample
            .xyz_mm
            .iter()
            .map(|&p| cube(p, (sample.cell_m / SCALE_M).round() as i64))
            .collect();
        assert_eq!(cubes.len(), n, "two points in one cube");
    }

    /// The sample is the same however the records are cut into chunks (1, 15, 16, 17 or 1000
    /// at a time, and all at once); with room for all it is each 16th record, in order, but
    /// for the few whose cube shares a bit of the table with a taken one.
    #[test]
    fn chunks_do_not_change_the_sample() {
        let bytes: Vec<u8> = (0..5_000i32)
            .flat_map(|k| record([k * 37 % 4_000 * 100, k * 100, 0], 2))
            .collect();
        let sample_in = |chunk: usize, target: usize| {
            let mut s = Sampler::new(target);
            for c in bytes.chunks(chunk * RECORD_LEN) {
                s.add_records(c, RECORD_LEN);
            }
            s.finish([0.0; 3]).xyz_mm
        };
        let every_16th: Vec<[i32; 3]> = (0..5_000i32)
            .step_by(STRIDE)
            .map(|k| [k * 37 % 4_000 * 100, k * 100, 0])
            .collect();
        let whole = sample_in(bytes.len(), 1_000);
        let mut rest = every_16th.iter();
        assert!(
            whole.iter().all(|p| rest.any(|q| q == p)),
            "not each 16th, in order"
        );
        assert!(
            whole.len() * 100 >= every_16th.len() * 97,
            "{} points",
            whole.len()
        );
        let thinned = sample_in(bytes.len(), 100);
        assert!(thinned.len() < whole.len() && !thinned.is_empty());
        for chunk in [1, 15, 16, 17, 1000] {
            assert_eq!(sample_in(chunk, 1_000), whole, "chunks of {chunk}");
            assert_eq!(sample_in(chunk, 100), thinned, "chunks of {chunk}");
        }
    }

    /// The payload is gzip of the planes the page reads: unpacked here, x, y, z, the
    /// intensity's high byte and the second are the records'.
    #[test]
    fn the_payload_unpacks() {
        let mut s = Sampler::new(100);
        let mut bytes = Vec::new();
        for k in 0..(STRIDE as i32 * 3) {
            bytes.extend_from_slice(&record([k * 1000, -k * 1000, 7], 2));
        }
        s.add_records(&bytes, RECORD_LEN);
        let sample = s.finish([0.0; 3]);
        assert_eq!(sample.len(), 3);
        let mut raw = Vec::new();
        std::io::Read::read_to_end(
            &mut flate2::read::GzDecoder::new(&sample.payload(1_400_000_000)[..]),
            &mut raw,
        )
        .unwrap();
        assert_eq!(raw.len(), 3 * 15);
        let i32_at = |at: usize| i32::from_le_bytes(raw[at..at + 4].try_into().unwrap());
        let xs: Vec<i32> = (0..3).map(|i| i32_at(4 * i)).collect();
        let ys: Vec<i32> = (0..3).map(|i| i32_at(12 + 4 * i)).collect();
        let step = STRIDE as i32 * 1000;
        assert_eq!(xs, [0, step, 2 * step]);
        assert_eq!(ys, [0, -step, -2 * step]);
        assert_eq!(i32_at(24), 7);
        assert_eq!(&raw[36..42], &[0, 0, 0, 0, 0, 0]);
        assert_eq!(&raw[42..45], &[0x12; 3]);
    }
}
