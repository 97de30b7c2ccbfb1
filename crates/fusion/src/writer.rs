//! The LAS 1.4 writer: point format 6 with named extra bytes, compressed (LAZ, in parallel)
//! when the name ends in `.laz`, as COPC (an octree of LAZ chunks, `crate::copc`) when it
//! ends in `.copc.laz`, written into a temporary file of an [`outputs::Transaction`]
//! (its own, committed on [`LasWriter::finish`], or the run's, committed with the run's other
//! files).
//!
//! Fields (ASPRS LAS 1.4 R15):
//! - x, y, z at scale 0.001 m with offsets near the data;
//! - GPS time as adjusted standard GPS time (GPS seconds minus 1e9, global encoding bit 0);
//! - intensity scaled to 16 bits as the spec asks (the VLP-16's 0..255 reflectivity times 257,
//!   so 255 is 65 535), or the raw 0..255 with [`IntensityScale::Raw`];
//! - return number and number of returns; the ASPRS class (0 never classified, 2 ground,
//!   7 noise);
//! - scan angle 0: a spinning sensor has no scan angle in the spec's sense (off nadir across
//!   the track); the beam's own angle is in `vertical_angle_deg`;
//! - point source id = the file source id (the route, as the spec means it); the sweep is in
//!   `sweep`, which does not wrap where the 16-bit id would after 65 536 sweeps;
//! - extra bytes, described in the Extra Bytes VLR so readers find them by name ([`EXTRA`]):
//!   `ring` (the laser id, 0..15), `vertical_angle_deg` (the laser's elevation, 0.01 degree
//!   steps), `sweep` (the index of the sweep in the capture);
//! - the CRS as an OGC WKT record (global encoding bit 4).
//!
//! The header is the same from both paths but for the compression bit and what compression
//! adds (the laszip VLR, the offset to the points): legacy counts 0 (point format 6), bounds
//! exactly the points' extent, the creation day the UTC day of the earliest point (a day of
//! the data, so the same inputs give the same bytes) and a GUID hashed from the CRS, offsets
//! and records (xxh3-128, as a version 8 UUID): the same points give the same GUID, any other
//! a different one.
//!
//! Records are encoded by [`Encoder`] (any thread). LAZ goes through the `las` crate's writer
//! (laz-parallel compression of whole chunks). COPC records wait in a spill on disk and are
//! placed and compressed when the last one is in: the header is the LAZ one with the COPC info
//! VLR first and variable-size chunks, its counts patched as for plain LAS. Plain LAS is written straight: the `las` crate
//! writes the header and its VLRs, the records are appended as they come. At the end the
//! header's counts, bounds, day, GUID and (plain LAS) EVLR start are patched in place (LAS 1.4
//! R15 table 3 offsets): the `las` writer's per-point bookkeeping would cost more than the
//! rest of the pipeline, and its header has legacy counts and loose bounds.

use std::fs::File;
use std::path::{Path, PathBuf};

use outputs::Transaction;
use timebase::GpsTime;
use xxhash_rust::xxh3::Xxh3;

use crate::append::Appender;
use crate::detach::{Detachable, Detacher};
pub use crate::record::{class, ExtraField, EXTRA, RECORD_LEN, SCALE_M};
use crate::{Error, Result};

/// LAS coordinate steps per metre (the inverse of [`SCALE_M`]; a product is cheaper than a
/// quotient in the encoder).
const STEPS_PER_M: f64 = 1000.0;

/// Steps from the offset a coordinate may lie: what rounds into the i32 range.
const REACH_STEPS: [f64; 2] = [-2_147_483_648.5, 2_147_483_647.5];

/// One point as it goes into the file.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct OutPoint {
    /// Position in the file's CRS, metres.
    pub xyz_m: [f64; 3],
    /// Firing time.
    pub time: GpsTime,
    /// The sensor's reflectivity, 0..255 (scaled to 16 bits in the file unless raw).
    pub intensity: u8,
    /// Return number, 1-based.
    pub return_number: u8,
    /// Returns of its firing.
    pub number_of_returns: u8,
    /// Laser id, 0..15 (the extra bytes `ring`).
    pub laser_id: u8,
    /// The laser's vertical angle (elevation in the sensor frame), degrees (the extra bytes
    /// `vertical_angle_deg`).
    pub vertical_angle_deg: f32,
    /// Index of its sweep in the capture (the extra bytes `sweep`).
    pub sweep: u64,
    /// ASPRS class: [`class::NEVER_CLASSIFIED`], [`class::GROUND`], [`class::NOISE`].
    pub classification: u8,
}

/// How the sensor's 0..255 reflectivity is stored in the 16-bit intensity.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum IntensityScale {
    /// Scaled to the full 16 bits (times 257: 255 is 65 535), as LAS 1.4 asks.
    #[default]
    Full16,
    /// The sensor's 0..255 as it is.
    Raw,
}

/// What a file gets besides its points.
#[derive(Clone, Debug, PartialEq)]
pub struct LasOptions {
    /// OGC WKT1 of the coordinate system.
    pub wkt: String,
    /// Offsets, metres: a point near the data (rounded to whole metres).
    pub offset_m: [f64; 3],
    /// File source id (the route number for mobile systems), also every point's source id.
    pub file_source_id: u16,
    /// System identifier (32 bytes at most).
    pub system_identifier: String,
    /// How intensity is stored.
    pub intensity: IntensityScale,
    /// Records of the header after lidarfuse's own (`lidarfuse merge`'s list of the drives).
    pub vlrs: Vec<las::Vlr>,
}

/// What was written.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct LasSummary {
    /// Points written.
    pub points: u64,
    /// Points of each ASPRS class 0..31 ([`class`]).
    pub by_class: [u64; 32],
    /// Points by whole second of GPS time (seconds since the GPS epoch, points), in time
    /// order: what `crate::verdict` weighs the trajectory's quality by.
    pub by_second: Vec<(i64, u64)>,
    /// The pictures asked for with [`LasWriter::draw`], filled with every point.
    pub pictures: Vec<crate::render::Raster>,
    /// The subsample asked for with [`LasWriter::sample`], for the report page's 3-D view.
    pub sample: Option<crate::subsample::CloudSample>,
    /// The octree of a COPC file.
    pub copc: Option<crate::copc::CopcSummary>,
    /// Smallest x, y, z, metres.
    pub min_m: [f64; 3],
    /// Largest x, y, z, metres.
    pub max_m: [f64; 3],
}

/// The Extra Bytes VLR (user "LASF_Spec", record 4) describing [`EXTRA`]: 192 bytes per
/// field (LAS 1.4 R15 table 24).
fn extra_bytes_vlr() -> las::Vlr {
    let mut data = Vec::with_capacity(192 * EXTRA.len());
    for f in &EXTRA {
        let mut d = [0u8; 192];
        d[2] = f.data_type;
        // Options bit 3: the scale is meaningful.
        d[3] = if f.scale.is_some() { 1 << 3 } else { 0 };
        d[4..4 + f.name.len()].copy_from_slice(f.name.as_bytes());
        d[112..120].copy_from_slice(&f.scale.unwrap_or(1.0).to_le_bytes());
        d[160..160 + f.description.len()].copy_from_slice(f.description.as_bytes());
        data.extend_from_slice(&d);
    }
    las::Vlr {
        user_id: "LASF_Spec".into(),
        record_id: 4,
        description: "Extra bytes".into(),
        data,
    }
}

/// Points encoded as point format 6 records, ready for [`LasWriter::write_encoded`], with
/// the header figures they add.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Encoded {
    bytes: Vec<u8>,
    stats: Stats,
}

/// Header figures of a run of records: counts per return and integer bounds.
#[derive(Clone, Debug, PartialEq, Eq)]
struct Stats {
    points: u64,
    by_return: [u64; 15],
    min: [i32; 3],
    max: [i32; 3],
    /// Earliest firing, nanoseconds of GPS time.
    first_ns: i64,
    by_class: [u64; 32],
    /// Points by GPS second, in the order they came (a second may recur).
    by_second: Vec<(i64, u64)>,
}

impl Default for Stats {
    fn default() -> Self {
        Stats {
            points: 0,
            by_return: [0; 15],
            min: [i32::MAX; 3],
            max: [i32::MIN; 3],
            first_ns: i64::MAX,
            by_class: [0; 32],
            by_second: Vec::new(),
        }
    }
}

impl Stats {
    /// Count and bounds in metres of a file with offsets `offset_m` (zero bounds when empty).
    fn summary(&self, offset_m: [f64; 3]) -> LasSummary {
        if self.points == 0 {
            return LasSummary::default();
        }
        let m = |v: [i32; 3]| std::array::from_fn(|i| f64::from(v[i]) * SCALE_M + offset_m[i]);
        let mut by_second = self.by_second.clone();
        by_second.sort_unstable();
        by_second.dedup_by(|b, a| {
            let same = a.0 == b.0;
            if same {
                a.1 += b.1;
            }
            same
        });
        LasSummary {
            points: self.points,
            by_class: self.by_class,
            by_second,
            pictures: Vec::new(),
            sample: None,
            copc: None,
            min_m: m(self.min),
            max_m: m(self.max),
        }
    }

    fn add(&mut self, o: &Stats) {
        self.points += o.points;
        for i in 0..15 {
            self.by_return[i] += o.by_return[i];
        }
        for i in 0..3 {
            self.min[i] = self.min[i].min(o.min[i]);
            self.max[i] = self.max[i].max(o.max[i]);
        }
        self.first_ns = self.first_ns.min(o.first_ns);
        for (a, b) in self.by_class.iter_mut().zip(&o.by_class) {
            *a += b;
        }
        for &(sec, n) in &o.by_second {
            add_second(&mut self.by_second, sec, n);
        }
    }
}

impl Encoded {
    /// No records yet, room for `points`.
    pub fn with_capacity(points: usize) -> Encoded {
        Encoded {
            bytes: Vec::with_capacity(points * RECORD_LEN),
            stats: Stats::default(),
        }
    }

    /// Records held.
    pub fn len(&self) -> usize {
        self.bytes.len() / RECORD_LEN
    }

    /// Whether no record is held.
    pub fn is_empty(&self) -> bool {
        self.bytes.is_empty()
    }

    /// Records already in a file's layout (point format 6 with [`EXTRA`], [`RECORD_LEN`]
    /// bytes each, that file's scale and offsets), with the header figures they add: what
    /// `crate::merge` hands on from the clouds lidarfuse wrote. A partial record at the end
    /// is dropped.
    pub(crate) fn from_records(mut bytes: Vec<u8>) -> Encoded {
        bytes.truncate(bytes.len() / RECORD_LEN * RECORD_LEN);
        let mut st = Stats::default();
        // Seconds of GPS time, counted once the batch is read: a COPC file's records are in
        // node order, not time order.
        let mut seconds = Vec::with_capacity(bytes.len() / RECORD_LEN);
        for rec in bytes.chunks_exact(RECORD_LEN) {
            let xyz = crate::record::xyz_mm(rec);
            for (k, v) in xyz.into_iter().enumerate() {
                st.min[k] = st.min[k].min(v);
                st.max[k] = st.max[k].max(v);
            }
            // Adjusted standard GPS time, seconds: nanoseconds since the GPS epoch.
            let ns = (crate::record::adjusted_gps_s(rec) * 1e9).round() as i64
                + 1_000_000_000_000_000_000;
            st.first_ns = st.first_ns.min(ns);
            seconds.push(ns.div_euclid(1_000_000_000));
            st.by_class[usize::from(rec[16] & 31)] += 1;
            let r = usize::from(rec[14] & 0x0f);
            if (1..=15).contains(&r) {
                st.by_return[r - 1] += 1;
            }
            st.points += 1;
        }
        seconds.sort_unstable();
        for sec in seconds {
            add_second(&mut st.by_second, sec, 1);
        }
        Encoded { bytes, stats: st }
    }

    /// Joins runs of records, in order, into one (a LAZ writer compresses a long run on all
    /// cores, a short one on one).
    fn concat(runs: Vec<Encoded>) -> Encoded {
        let mut out = Encoded {
            bytes: Vec::with_capacity(runs.iter().map(|r| r.bytes.len()).sum()),
            stats: Stats::default(),
        };
        for r in runs {
            out.bytes.extend_from_slice(&r.bytes);
            out.stats.add(&r.stats);
        }
        out
    }
}

/// Turns points into records for one file's offsets; a plain value, so chunks of points are
/// encoded on any thread.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Encoder {
    offset_m: [f64; 3],
    intensity: IntensityScale,
    point_source_id: u16,
}

impl Encoder {
    /// An encoder for a file whose offsets are `offset_m` (rounded to whole metres, as the
    /// file's are), intensity scaled to 16 bits, point source id 1 ([`Encoder::for_file`] takes
    /// them from a file's options).
    ///
    /// ```
    /// use lidarfuse_fusion::writer::{Encoder, OutPoint, RECORD_LEN};
    /// let e = Encoder::new([1000.0, 2000.0, 0.0]);
    /// let p = OutPoint { xyz_m: [1000.25, 1999.5, 3.0], return_number: 1, number_of_returns: 1, ..Default::default() };
    /// let enc = e.encode(&[p]).unwrap();
    /// assert_eq!(enc.len(), 1);
    /// ```
    pub fn new(offset_m: [f64; 3]) -> Encoder {
        Encoder {
            offset_m: offset_m.map(f64::round),
            intensity: IntensityScale::Full16,
            point_source_id: 1,
        }
    }

    /// The encoder of a file written with `opts`.
    pub fn for_file(opts: &LasOptions) -> Encoder {
        Encoder {
            intensity: opts.intensity,
            point_source_id: opts.file_source_id,
            ..Encoder::new(opts.offset_m)
        }
    }

    /// The file's offsets, metres.
    pub fn offset_m(&self) -> [f64; 3] {
        self.offset_m
    }

    /// Encodes `points` in order. A coordinate that does not fit the file's 32-bit integers at
    /// 1 mm (over 2147 km from the offset) is an error.
    pub fn encode(&self, points: &[OutPoint]) -> std::result::Result<Encoded, String> {
        let mut e = Encoded::with_capacity(points.len());
        for p in points {
            self.push(p, &mut e)?;
        }
        Ok(e)
    }

    /// Appends one point's record to `e` (for placing and encoding in one pass, see
    /// [`Encoded::with_capacity`]). A coordinate out of the file's reach is an error.
    #[inline(always)]
    pub fn push(&self, p: &OutPoint, e: &mut Encoded) -> std::result::Result<(), String> {
        let v: [f64; 3] = std::array::from_fn(|i| (p.xyz_m[i] - self.offset_m[i]) * STEPS_PER_M);
        // Half a step of margin: what rounds into the i32 range is in reach (NaN is not).
        if !v.iter().all(|&v| v > REACH_STEPS[0] && v < REACH_STEPS[1]) {
            return Err(self.out_of_reach(p));
        }
        let xyz = v.map(round_i32);
        let st = &mut e.stats;
        for ((lo, hi), v) in st.min.iter_mut().zip(&mut st.max).zip(xyz) {
            *lo = (*lo).min(v);
            *hi = (*hi).max(v);
        }
        st.first_ns = st.first_ns.min(p.time.as_nanos());
        add_second(
            &mut st.by_second,
            p.time.as_nanos().div_euclid(1_000_000_000),
            1,
        );
        let mut rec = [0u8; RECORD_LEN];
        rec[0..4].copy_from_slice(&xyz[0].to_le_bytes());
        rec[4..8].copy_from_slice(&xyz[1].to_le_bytes());
        rec[8..12].copy_from_slice(&xyz[2].to_le_bytes());
        let intensity = match self.intensity {
            IntensityScale::Full16 => u16::from(p.intensity) * 257,
            IntensityScale::Raw => u16::from(p.intensity),
        };
        rec[12..14].copy_from_slice(&intensity.to_le_bytes());
        rec[14] = (p.return_number & 0x0f) | (p.number_of_returns << 4);
        rec[16] = p.classification;
        st.by_class[usize::from(p.classification & 31)] += 1;
        rec[20..22].copy_from_slice(&self.point_source_id.to_le_bytes());
        rec[22..30].copy_from_slice(&p.time.adjusted_standard_s().to_le_bytes());
        rec[30] = p.laser_id;
        let angle = round_i32((f64::from(p.vertical_angle_deg) * 100.0).clamp(-32_768.0, 32_767.0));
        rec[31..33].copy_from_slice(&(angle as i16).to_le_bytes());
        let sweep = u32::try_from(p.sweep).map_err(|_| self.sweep_too_large(p))?;
        rec[33..37].copy_from_slice(&sweep.to_le_bytes());
        e.bytes.extend_from_slice(&rec);
        st.points += 1;
        let r = usize::from(p.return_number & 0x0f);
        if (1..=15).contains(&r) {
            st.by_return[r - 1] += 1;
        }
        Ok(())
    }

    /// The error for a point of a sweep past what 32 bits count (13 years at 10 Hz).
    #[cold]
    fn sweep_too_large(&self, p: &OutPoint) -> String {
        format!("sweep index {} does not fit 32 bits", p.sweep)
    }

    /// The error for a point [`Encoder::push`] cannot write.
    #[cold]
    fn out_of_reach(&self, p: &OutPoint) -> String {
        format!(
            "coordinate {:?} m is out of reach of the file's offset {:?} m",
            p.xyz_m, self.offset_m
        )
    }
}

/// Counts `n` points in second `sec`: onto the last entry when it is that second (points come
/// in time order, so this is nearly always), else a new entry.
#[inline]
fn add_second(v: &mut Vec<(i64, u64)>, sec: i64, n: u64) {
    match v.last_mut() {
        Some((s, count)) if *s == sec => *count += n,
        _ => v.push((sec, n)),
    }
}

/// `v` rounded to the nearest integer, halves to even (`f64::round_ties_even`), for `|v|`
/// under 2^31, which the caller checks. Adding 1.5 x 2^52 leaves the integer in the low bits
/// of the sum's mantissa, in two's complement: one addition, where `round` is a library call
/// in the baseline x86-64 target (no SSE4.1) and was a tenth of the encoding's time.
#[inline]
fn round_i32(v: f64) -> i32 {
    (v + 6_755_399_441_055_744.0).to_bits() as u32 as i32
}

/// Where records go.
enum Sink {
    /// Compressed, through the `las` crate; detached from the file if abandoned, so the
    /// `las` writer's closing on drop cannot fail.
    Laz(Box<las::Writer<Detachable>>, Detacher, File),
    /// Plain LAS: the header and VLRs the `las` crate made, then the records, past the page
    /// cache ([`crate::append`]).
    Las(Appender),
    /// COPC: the header and VLRs in the file, the records in a spill until the octree is
    /// built on finish ([`crate::copc`]).
    Copc(Box<CopcSink>),
}

/// A COPC file on its way: the records in the spill, the file waiting for the octree.
struct CopcSink {
    spill: crate::copc::spill::Spill,
    out: crate::copc::Output,
}

/// Whether `path` names a COPC file (`.copc.laz`, any case).
pub fn is_copc(path: &Path) -> bool {
    path.file_name()
        .and_then(|n| n.to_str())
        .is_some_and(|n| n.to_ascii_lowercase().ends_with(".copc.laz"))
}

/// Every this many records of a run go into the pictures ([`LasWriter::draw`]): a 300 s
/// drive still gives 4 million points for a picture of 2.5 million pixels, at a sixteenth of
/// the cost in the write thread (the pipeline's narrowest).
const PICTURE_STRIDE: usize = 16;

/// Points buffered by [`LasWriter::write`] before they go out as one run.
const WRITE_BATCH: usize = 65_536;

/// A LAS/LAZ file being written.
pub struct LasWriter {
    target: PathBuf,
    /// The transaction of a file written alone ([`LasWriter::create`]), committed on finish.
    own: Option<Transaction>,
    sink: Option<Sink>,
    stats: Stats,
    encoder: Encoder,
    pending: Encoded,
    /// The GUID's hash: the CRS, the offsets, then every record in order.
    guid: Xxh3,
    /// Pictures filled as records go out.
    pictures: Vec<crate::render::Raster>,
    /// The 3-D view's subsample, filled as records go out.
    sampler: Option<crate::subsample::Sampler>,
}

impl LasWriter {
    /// Starts `path` (`.laz` for compressed output, `.copc.laz` for COPC) alone, in a transaction of its own: the
    /// file appears under its name on [`LasWriter::finish`] and never otherwise.
    ///
    /// ```
    /// use lidarfuse_fusion::writer::{LasOptions, LasWriter, OutPoint};
    /// let path = std::env::temp_dir().join("fusion-doc.las");
    /// let opts = LasOptions { wkt: "LOCAL_CS[\"sensor\"]".into(), offset_m: [0.0; 3], file_source_id: 1, system_identifier: "doc".into(), intensity: Default::default(), vlrs: Vec::new() };
    /// let mut w = LasWriter::create(&path, &opts).unwrap();
    /// w.write(&OutPoint { xyz_m: [1.0, 2.0, 3.0], return_number: 1, number_of_returns: 1, ..Default::default() }).unwrap();
    /// let s = w.finish().unwrap();
    /// assert_eq!((s.points, s.max_m), (1, [1.0, 2.0, 3.0]));
    /// ```
    pub fn create(path: &Path, opts: &LasOptions) -> Result<LasWriter> {
        let mut tx = Transaction::begin(&[path], &[])?;
        let mut w = LasWriter::staged(&mut tx, path, opts)?;
        w.own = Some(tx);
        Ok(w)
    }

    /// Starts `path`, declared in `tx`, into its temporary file; [`LasWriter::finish`]
    /// completes the file and `tx`'s commit gives it its name with the run's other files.
    pub fn staged(tx: &mut Transaction, path: &Path, opts: &LasOptions) -> Result<LasWriter> {
        let err = |m: String| Error::Output {
            path: path.to_path_buf(),
            message: crate::error::said_once(&m),
        };
        let compress = path
            .extension()
            .and_then(|e| e.to_str())
            .is_some_and(|e| e.eq_ignore_ascii_case("laz"));
        let copc = is_copc(path);
        let mut b = las::Builder::from((1, 4));
        b.point_format = las::point::Format::new(6).map_err(|e| err(e.to_string()))?;
        b.point_format.extra_bytes = (RECORD_LEN - 30) as u16;
        b.point_format.is_compressed = compress;
        let copc_laz = if copc {
            // COPC 1.0: the info VLR first, then the laszip VLR of variable-size chunks.
            let (laz, vlr) = crate::copc::laz_vlr().map_err(|e| err(e.to_string()))?;
            b.vlrs.push(crate::copc::info_vlr());
            b.vlrs.push(vlr);
            Some(laz)
        } else {
            None
        };
        b.vlrs.push(extra_bytes_vlr());
        b.vlrs.extend(opts.vlrs.iter().cloned());
        b.gps_time_type = las::GpsTimeType::Standard;
        b.file_source_id = opts.file_source_id;
        b.system_identifier = opts.system_identifier.chars().take(32).collect();
        b.generating_software = format!("lidarfuse {}", env!("CARGO_PKG_VERSION"));
        let t = |o: f64| las::Transform {
            scale: SCALE_M,
            offset: o.round(),
        };
        b.transforms = las::Vector {
            x: t(opts.offset_m[0]),
            y: t(opts.offset_m[1]),
            z: t(opts.offset_m[2]),
        };
        let mut header = b.into_header().map_err(|e| err(e.to_string()))?;
        header
            .set_wkt_crs(opts.wkt.clone().into_bytes())
            .map_err(|e| err(e.to_string()))?;
        let sink = if let Some(laz) = copc_laz {
            let mut file = tx.file(path)?;
            let io = |e: std::io::Error| err(e.to_string());
            let spill = crate::copc::spill::Spill::create(
                tx.temp_path(path)?.parent().unwrap_or(Path::new(".")),
            )
            .map_err(io)?;
            header.write_to(&mut file).map_err(|e| err(e.to_string()))?;
            let points_at = std::io::Seek::stream_position(&mut file).map_err(io)?;
            Sink::Copc(Box::new(CopcSink {
                spill,
                out: crate::copc::Output {
                    file,
                    points_at,
                    laz,
                    limits: crate::copc::Limits::default(),
                },
            }))
        } else if compress {
            let patch = tx.file(path)?;
            let (file, switch) = Detachable::new(tx.file(path)?);
            let writer = las::Writer::new(file, header);
            match writer {
                Ok(w) => Sink::Laz(Box::new(w), switch, patch),
                Err(e) => return Err(err(e.to_string())),
            }
        } else {
            // The header and VLRs, no points yet; records follow them.
            let mut writer = las::Writer::new(std::io::Cursor::new(Vec::new()), header)
                .map_err(|e| err(e.to_string()))?;
            writer.close().map_err(|e| err(e.to_string()))?;
            let head = writer.into_inner().map_err(|e| err(e.to_string()))?;
            let mut out = Appender::create(&tx.temp_path(path)?).map_err(|e| err(e.to_string()))?;
            out.write_all(&head.into_inner())
                .map_err(|e| err(e.to_string()))?;
            Sink::Las(out)
        };
        let encoder = Encoder::for_file(opts);
        let mut guid = Xxh3::new();
        guid.update(opts.wkt.as_bytes());
        for o in encoder.offset_m {
            guid.update(&o.to_le_bytes());
        }
        Ok(LasWriter {
            target: path.to_path_buf(),
            own: None,
            sink: Some(sink),
            stats: Stats::default(),
            encoder,
            pending: Encoded::default(),
            guid,
            pictures: Vec::new(),
            sampler: None,
        })
    }

    /// Appends one point (buffered, written in runs of 65 536).
    pub fn write(&mut self, p: &OutPoint) -> Result<()> {
        let enc = self.encoder();
        enc.push(p, &mut self.pending).map_err(|m| Error::Output {
            path: self.target.clone(),
            message: m,
        })?;
        if self.pending.len() >= WRITE_BATCH {
            let run = std::mem::take(&mut self.pending);
            self.write_encoded(run)?;
        }
        Ok(())
    }

    /// Fills `picture` with every point written from now on; [`LasSummary::pictures`] hands
    /// it back.
    pub fn draw(&mut self, picture: crate::render::Raster) {
        self.pictures.push(picture);
    }

    /// Samples about `points` of the records written from now on, evenly in space (at most one
    /// in each cube, for the report page's 3-D view); [`LasSummary::sample`] hands them back.
    pub fn sample(&mut self, points: usize) {
        self.sampler = Some(crate::subsample::Sampler::new(points));
    }

    /// How a COPC file is split (tests of the streaming build against the whole).
    #[cfg(test)]
    pub(crate) fn set_copc_limits(&mut self, limits: crate::copc::Limits) {
        if let Some(Sink::Copc(c)) = self.sink.as_mut() {
            c.out.limits = limits;
        }
    }

    /// The encoder for this file's offsets and intensity scale.
    pub fn encoder(&self) -> Encoder {
        self.encoder
    }

    /// Appends runs of records made by [`LasWriter::encoder`], in order: as they are to a
    /// LAS file, joined into one to be compressed on all cores for LAZ.
    pub fn write_runs(&mut self, runs: Vec<Encoded>) -> Result<()> {
        if let Some(Sink::Laz(..)) = self.sink {
            return self.write_encoded(Encoded::concat(runs));
        }
        runs.into_iter().try_for_each(|r| self.write_encoded(r))
    }

    /// Appends records made by [`LasWriter::encoder`].
    pub fn write_encoded(&mut self, chunk: Encoded) -> Result<()> {
        if chunk.is_empty() {
            return Ok(());
        }
        let target = self.target.clone();
        let err = |m: String| Error::Output {
            path: target.clone(),
            message: crate::error::said_once(&m),
        };
        self.guid.update(&chunk.bytes);
        for p in &mut self.pictures {
            p.add_records(
                &chunk.bytes,
                RECORD_LEN,
                self.encoder.offset_m,
                PICTURE_STRIDE,
            );
        }
        if let Some(s) = self.sampler.as_mut() {
            s.add_records(&chunk.bytes, RECORD_LEN);
        }
        match self.sink.as_mut() {
            None => return Ok(()),
            Some(Sink::Las(out)) => out
                .write_all(&chunk.bytes)
                .map_err(|e| err(e.to_string()))?,
            Some(Sink::Copc(c)) => c
                .spill
                .write(&chunk.bytes)
                .map_err(|e| err(e.to_string()))?,
            Some(Sink::Laz(w, _, _)) => {
                let mut format = *w.header().point_format();
                format.is_compressed = false;
                let data = las::PointDataBuilder::new()
                    .with_format(format)
                    .with_transforms(*w.header().transforms())
                    .build_from_bytes(chunk.bytes)
                    .map_err(|e| err(e.to_string()))?;
                w.write_points(&data).map_err(|e| err(e.to_string()))?;
            }
        }
        self.stats.add(&chunk.stats);
        Ok(())
    }

    /// Completes the header (counts and bounds) and closes the file; a file written alone
    /// gets its name now, one of a run's transaction with the run's commit.
    pub fn finish(mut self) -> Result<LasSummary> {
        let pending = std::mem::take(&mut self.pending);
        self.write_encoded(pending)?;
        let err = |m: String| Error::Output {
            path: self.target.clone(),
            message: crate::error::said_once(&m),
        };
        let mut summary = self.stats.summary(self.encoder.offset_m);
        let fields = HeaderFields {
            stats: self.stats.clone(),
            summary: summary.clone(),
            guid: guid_of(self.guid.digest128()),
            day: (self.stats.points > 0).then(|| {
                GpsTime::from_nanos(self.stats.first_ns)
                    .to_utc()
                    .year_and_day()
            }),
        };
        match self.sink.take() {
            Some(Sink::Laz(mut w, switch, patch)) => {
                if let Err(e) = w.close() {
                    switch.detach();
                    return Err(err(e.to_string()));
                }
                drop(w);
                fields.patch(patch, None).map_err(|e| err(e.to_string()))?;
            }
            Some(Sink::Las(out)) => {
                let mut file = out.finish().map_err(|e| err(e.to_string()))?;
                let end = std::io::Seek::seek(&mut file, std::io::SeekFrom::End(0))
                    .map_err(|e| err(e.to_string()))?;
                fields
                    .patch(file, Some((end, 0)))
                    .map_err(|e| err(e.to_string()))?;
            }
            Some(Sink::Copc(c)) => {
                let CopcSink { spill, out } = *c;
                let io = |e: std::io::Error| err(e.to_string());
                let cells = spill.finish().map_err(io)?;
                let (min, max) = if self.stats.points > 0 {
                    (self.stats.min, self.stats.max)
                } else {
                    ([0; 3], [0; 3])
                };
                let file = out.file.try_clone().map_err(io)?;
                let offset_m = self.encoder.offset_m;
                let (evlr_at, copc) =
                    crate::copc::write(&cells, min, max, offset_m, out).map_err(io)?;
                fields.patch(file, Some((evlr_at, 1))).map_err(io)?;
                summary.copc = Some(copc);
            }
            None => {}
        }
        if let Some(tx) = self.own.take() {
            tx.commit()?;
        }
        summary.pictures = std::mem::take(&mut self.pictures);
        summary.sample = self.sampler.take().map(|s| s.finish(self.encoder.offset_m));
        Ok(summary)
    }
}

/// The 16 GUID bytes of a 128-bit hash: a version 8 (custom) UUID, RFC 9562, as LAS stores a
/// GUID (data 1 to 3 little-endian; the `las` crate reads them as the UUID's fields).
fn guid_of(hash: u128) -> [u8; 16] {
    let mut b = hash.to_be_bytes();
    b[6] = (b[6] & 0x0f) | 0x80;
    b[8] = (b[8] & 0x3f) | 0x80;
    let mut le = b;
    le[0..4].reverse();
    le[4..6].reverse();
    le[6..8].reverse();
    le
}

/// What [`LasWriter::finish`] writes into the header once all records are out.
struct HeaderFields {
    stats: Stats,
    summary: LasSummary,
    guid: [u8; 16],
    /// UTC year and day of year of the earliest point.
    day: Option<(i32, u32)>,
}

impl HeaderFields {
    /// Writes the GUID, creation day, zero legacy counts and bounds into a LAS 1.4 header,
    /// and with `evlrs` (the start of the first EVLR and their number: files whose header the
    /// `las` crate wrote before any point, plain LAS and COPC) its counts and EVLRs too.
    /// LAS 1.4 R15 table 3: GUID at 8, day and year at 90, legacy counts at 107 and 111 (zero
    /// for point format 6), bounds at 179, start of first EVLR at 235 and their number at
    /// 243, point count at 247, counts by return at 255.
    fn patch(&self, mut file: File, evlrs: Option<(u64, u32)>) -> std::io::Result<()> {
        use std::io::{Seek, SeekFrom, Write};
        let mut put = |at: u64, bytes: &[u8]| -> std::io::Result<()> {
            file.seek(SeekFrom::Start(at))?;
            file.write_all(bytes)
        };
        put(8, &self.guid)?;
        let (year, day) = self.day.unwrap_or((0, 0));
        let mut date = (day as u16).to_le_bytes().to_vec();
        date.extend_from_slice(&(year.clamp(0, 65_535) as u16).to_le_bytes());
        put(90, &date)?;
        put(107, &[0u8; 24])?;
        let mut bounds = Vec::with_capacity(48);
        for (lo, hi) in self.summary.min_m.iter().zip(&self.summary.max_m) {
            bounds.extend_from_slice(&hi.to_le_bytes());
            bounds.extend_from_slice(&lo.to_le_bytes());
        }
        put(179, &bounds)?;
        if let Some((start, count)) = evlrs {
            put(235, &start.to_le_bytes())?;
            put(243, &count.to_le_bytes())?;
            put(247, &self.stats.points.to_le_bytes())?;
            let s = &self.stats;
            let by_return: Vec<u8> = s.by_return.iter().flat_map(|c| c.to_le_bytes()).collect();
            put(255, &by_return)?;
        }
        Ok(())
    }
}

impl Drop for LasWriter {
    /// An unfinished compressed file is cut off from its file first, so that the `las`
    /// writer's own closing cannot fail; the transaction removes the temporary.
    fn drop(&mut self) {
        if let Some(Sink::Laz(_, switch, _)) = &self.sink {
            switch.detach();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The integer rounding agrees with `f64::round_ties_even` on halves, near-halves, both
    /// signs, the ends of the i32 range and a spread of magnitudes (1e5 seeded values).
    #[test]
    fn rounding_matches_round_ties_even() {
        let mut v = vec![0.0, -0.0, 0.5, -0.5, 1.5, -1.5, 2.5, -2.5, 1e6 + 0.5];
        v.extend([0.49999999999999994, -0.49999999999999994]);
        v.extend([2_147_483_647.4, -2_147_483_648.4]);
        v.extend(crate::test_util::spread(0x9E37_79B9_7F4A_7C15, 100_000, 10));
        for &a in &v {
            assert_eq!(round_i32(a), a.round_ties_even() as i32, "{a}");
        }
    }

    /// A coordinate just inside the file's reach is written, one just beyond it is an error.
    #[test]
    fn reach_of_the_offset() {
        let e = Encoder::new([0.0; 3]);
        let at = |x: f64| OutPoint {
            xyz_m: [x, 0.0, 0.0],
            ..Default::default()
        };
        assert!(e.encode(&[at(2_147_483.647)]).is_ok());
        assert!(e.encode(&[at(-2_147_483.648)]).is_ok());
        assert!(e.encode(&[at(2_147_483.648)]).is_err());
        assert!(e.encode(&[at(f64::NAN)]).is_err());
    }
}
