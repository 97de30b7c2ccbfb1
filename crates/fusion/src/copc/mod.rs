//! COPC output (Cloud Optimized Point Cloud, copc.io 1.0): a LAZ 1.4 file whose chunks are
//! the nodes of an octree, each level a voxel subsample of the cloud (module `octree`), so that a
//! viewer or a query reads only the nodes of the region and detail it wants.
//!
//! The layout (COPC 1.0): the LAS header of the writer, the COPC info VLR first (at byte 375),
//! the laszip VLR with variable-size chunks, the writer's other VLRs; then one LAZ chunk per
//! non-empty node; then the hierarchy EVLR (user `copc`, record 1000) listing every node with
//! its chunk's offset, bytes and points, in one page.
//!
//! Records wait in a spill on disk grouped by 32.768 m cube (module `spill`) until the last one is
//! in; the octree is then built a part at a time (at most 4 million points: a spill cube that
//! holds more has its records spilled again by cube an eighth of the side, and so on, each
//! read once), in Morton order, while a second thread compresses the finished nodes on every
//! core. Memory is one part and the compression in flight, not the cloud.
//!
//! [`crate::writer::LasWriter`] writes COPC for a name ending in `.copc.laz`:
//!
//! ```
//! use lidarfuse_fusion::writer::{LasOptions, LasWriter, OutPoint};
//! let dir = std::env::temp_dir().join(format!("fusion-copc-doc-{}", std::process::id()));
//! std::fs::create_dir_all(&dir).unwrap();
//! let opts = LasOptions { wkt: "LOCAL_CS[\"sensor\"]".into(), offset_m: [0.0; 3], file_source_id: 1, system_identifier: "doc".into(), intensity: Default::default(), vlrs: Vec::new() };
//! let mut w = LasWriter::create(&dir.join("cloud.copc.laz"), &opts).unwrap();
//! for i in 0..1000 {
//!     let xyz_m = [f64::from(i % 40) * 0.25, f64::from(i / 40) * 0.25, 0.0];
//!     w.write(&OutPoint { xyz_m, return_number: 1, number_of_returns: 1, ..Default::default() }).unwrap();
//! }
//! let copc = w.finish().unwrap().copc.unwrap();
//! assert_eq!(copc.points_by_depth.iter().sum::<u64>(), 1000);
//! let mut r = las::CopcReader::from_path(dir.join("cloud.copc.laz")).unwrap();
//! assert_eq!(r.query(las::LodSelection::All, las::BoundsSelection::All).unwrap().len(), 1000);
//! # std::fs::remove_dir_all(&dir).unwrap();
//! ```

pub(crate) mod octree;
pub(crate) mod spill;

use std::fs::File;
use std::io::{self, BufWriter, Seek, SeekFrom, Write};
use std::sync::mpsc;

use laz::laszip::ChunkTable;
use rayon::prelude::*;

use crate::record::{RECORD_LEN, SCALE_M};
use octree::{Node, NodeKey, Octree, Placer};
use spill::{Cell, Cells, CELL_SHIFT};

/// Points a node may hold whole; a node with more is split (a leaf of at most this many is
/// what a viewer fetches in one request, as untwine's and PDAL's writers choose).
pub(crate) const MAX_LEAF: usize = 100_000;

/// Points of one part built in memory at a time: about 250 MB with the sort keys.
pub(crate) const PART_POINTS: u64 = 4_000_000;

/// Points of finished nodes gathered before they go to the compressor in one go.
const BATCH_POINTS: usize = 1 << 20;

/// Records gathered into sorted order at a time.
const GATHER: usize = 4096;

/// Bytes of the COPC info VLR's payload.
pub(crate) const INFO_LEN: usize = 160;

/// Where the info VLR's payload sits: after the 375-byte LAS 1.4 header and the VLR's own
/// 54-byte header.
const INFO_AT: u64 = 375 + 54;

/// The COPC info VLR with its payload zeroed, for the header; [`write`] fills it in.
pub(crate) fn info_vlr() -> las::Vlr {
    las::Vlr {
        user_id: "copc".into(),
        record_id: 1,
        description: "COPC info VLR".into(),
        data: vec![0; INFO_LEN],
    }
}

/// The laszip VLR of a COPC file: point format 6 with the writer's extra bytes, chunks of
/// variable size (one per node).
pub(crate) fn laz_vlr() -> las::Result<(laz::LazVlr, las::Vlr)> {
    let vlr = laz::LazVlrBuilder::default()
        .with_point_format(6, (RECORD_LEN - 30) as u16)?
        .with_variable_chunk_size()
        .build();
    let mut data = Vec::new();
    vlr.write_to(&mut data)?;
    let raw = las::Vlr {
        user_id: laz::LazVlr::USER_ID.into(),
        record_id: laz::LazVlr::RECORD_ID,
        description: laz::LazVlr::DESCRIPTION.into(),
        data,
    };
    Ok((vlr, raw))
}

/// The octree of a written file, as its info VLR and hierarchy give it.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize)]
pub struct CopcSummary {
    /// Centre of the root cube, metres in the file's CRS.
    pub center_m: [f64; 3],
    /// Half the root cube's side, metres.
    pub halfsize_m: f64,
    /// Spacing of the root level's grid, metres (halved at every level).
    pub spacing_m: f64,
    /// Nodes in the hierarchy (with points or on the way to some).
    pub nodes: usize,
    /// Points at each depth, root first, down to the deepest with points.
    pub points_by_depth: Vec<u64>,
}

/// How a COPC file's points are split, for tests of the streaming against the whole.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Limits {
    pub(crate) max_leaf: usize,
    pub(crate) part_points: u64,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            max_leaf: MAX_LEAF,
            part_points: PART_POINTS,
        }
    }
}

/// The file a COPC octree goes into.
pub(crate) struct Output {
    /// The file, its header and VLRs written (COPC info first, `laz` as [`laz_vlr`] made it).
    pub(crate) file: File,
    /// Where the header and VLRs end.
    pub(crate) points_at: u64,
    pub(crate) laz: laz::LazVlr,
    pub(crate) limits: Limits,
}

/// Writes the points of `cells` (integer bounds `min..=max`, offsets `offset_m`) as COPC
/// chunks into `out`, then the hierarchy EVLR and the info VLR's payload. Gives the EVLR's
/// start and the summary.
pub(crate) fn write(
    cells: &Cells,
    min: [i32; 3],
    max: [i32; 3],
    offset_m: [f64; 3],
    out: Output,
) -> io::Result<(u64, CopcSummary)> {
    let Output {
        mut file,
        points_at,
        laz,
        limits,
    } = out;
    let laz = &laz;
    let tree = Octree::around(min, max, CELL_SHIFT, limits.max_leaf);
    // A part is never smaller than a leaf: the nodes above a part must all be split.
    let budget = limits.part_points.max(limits.max_leaf as u64);
    let parts = parts(&tree, cells, budget);
    file.seek(SeekFrom::Start(points_at))?;
    let (tx, rx) = mpsc::sync_channel::<Vec<Node>>(1);
    let compress = |file: File| -> io::Result<(File, Vec<(NodeKey, u64)>)> {
        let mut nodes = Vec::new();
        let mut out = laz::ParLasZipCompressor::new(BufWriter::new(file), laz.clone())
            .map_err(io::Error::other)?;
        out.reserve_offset_to_chunk_table()?;
        for batch in rx {
            let chunks: Vec<&[u8]> = (batch.iter())
                .filter(|n| !n.records.is_empty())
                .map(|n| &n.records[..])
                .collect();
            out.compress_chunks(chunks)?;
            nodes.extend((batch.iter()).map(|n| (n.key, (n.records.len() / RECORD_LEN) as u64)));
        }
        out.done().map_err(io::Error::other)?;
        let file = out.into_inner().into_inner().map_err(|e| e.into_error())?;
        Ok((file, nodes))
    };
    let (placed, compressed) = std::thread::scope(|s| {
        let worker = s.spawn(move || compress(file));
        let placed = place(&tree, cells, parts, budget, tx);
        (
            placed,
            worker.join().expect("the compressor does not panic"),
        )
    });
    let (mut file, nodes) = compressed?;
    let (gps, mut by_depth) = placed?;
    while by_depth.len() > 1 && by_depth.last() == Some(&0) {
        by_depth.pop();
    }

    // Offsets of the chunks, from the chunk table the compressor wrote.
    file.seek(SeekFrom::Start(points_at))?;
    let table = ChunkTable::read_from(&mut file, laz).map_err(io::Error::other)?;
    let mut at = points_at + ChunkTable::OFFSET_SIZE as u64;
    let mut chunks = table.as_ref().iter();
    let mut entries = Vec::with_capacity(nodes.len());
    for (key, points) in nodes {
        let (offset, bytes) = if points == 0 {
            (0, 0)
        } else {
            let c = chunks
                .next()
                .ok_or_else(|| bad("fewer chunks than nodes"))?;
            if c.point_count != points {
                return Err(bad("a chunk's point count is not its node's"));
            }
            let o = at;
            at += c.byte_count;
            (o, c.byte_count)
        };
        entries.push((key, offset, bytes, points));
    }
    entries.sort_unstable_by_key(|e| e.0);
    let mut page = Vec::with_capacity(32 * entries.len());
    for (key, offset, bytes, points) in &entries {
        let count = |v: u64| i32::try_from(v).map_err(|_| bad("a node too large for COPC"));
        page.extend_from_slice(&(key.depth as i32).to_le_bytes());
        for v in key.xyz {
            page.extend_from_slice(&(v as i32).to_le_bytes());
        }
        page.extend_from_slice(&offset.to_le_bytes());
        page.extend_from_slice(&count(*bytes)?.to_le_bytes());
        page.extend_from_slice(&count(*points)?.to_le_bytes());
    }
    let evlr_at = file.seek(SeekFrom::End(0))?;
    let evlr = las::Vlr {
        user_id: "copc".into(),
        record_id: 1000,
        description: "EPT hierarchy".into(),
        data: page,
    };
    let raw = evlr.into_raw(true).map_err(io::Error::other)?;
    let mut head = Vec::new();
    raw.write_to(&mut head).map_err(io::Error::other)?;
    file.write_all(&head)?;

    let side_steps = (1u64 << tree.bits) as f64;
    let center_m: [f64; 3] = std::array::from_fn(|i| {
        offset_m[i] + (tree.low[i] as f64 - 0.5 + side_steps / 2.0) * SCALE_M
    });
    let summary = CopcSummary {
        center_m,
        halfsize_m: side_steps / 2.0 * SCALE_M,
        spacing_m: side_steps * SCALE_M / f64::from(1u32 << octree::GRID_BITS),
        nodes: entries.len(),
        points_by_depth: by_depth,
    };
    let hier_at = evlr_at + 60;
    let mut info = Vec::with_capacity(INFO_LEN);
    for v in summary.center_m {
        info.extend_from_slice(&v.to_le_bytes());
    }
    info.extend_from_slice(&summary.halfsize_m.to_le_bytes());
    info.extend_from_slice(&summary.spacing_m.to_le_bytes());
    info.extend_from_slice(&hier_at.to_le_bytes());
    info.extend_from_slice(&(32 * entries.len() as u64).to_le_bytes());
    info.extend_from_slice(&gps.0.to_le_bytes());
    info.extend_from_slice(&gps.1.to_le_bytes());
    info.resize(INFO_LEN, 0);
    file.seek(SeekFrom::Start(INFO_AT))?;
    file.write_all(&info)?;
    Ok((evlr_at, summary))
}

fn bad(m: &str) -> io::Error {
    io::Error::new(io::ErrorKind::InvalidData, format!("COPC: {m}"))
}

/// One part of the octree built at once: a node and the groups of records it holds, in one
/// spill (0: the spill by cell; `k`: the `k`-th spill of an over-full cell's records by finer
/// node, [`refine`]).
struct Part {
    depth: u32,
    source: usize,
    cells: Vec<Cell>,
}

/// Splits the cube into parts of at most `budget` points, in Morton order: a node with more
/// is split, down to the depth of the spill cells. A cell with more is one part here, which
/// [`refine`] splits as it comes to be placed.
fn parts(tree: &Octree, cells: &Cells, budget: u64) -> Vec<Part> {
    let cell_depth = (tree.bits - CELL_SHIFT).min(tree.max_depth);
    let mut by_node: Vec<(u64, Cell, u64)> = (cells.counts.iter())
        .map(|(c, &n)| {
            let corner = tree.steps_of(c.map(|v| v << CELL_SHIFT));
            let id = tree.node_id(tree.key(corner), cell_depth);
            (id, *c, n)
        })
        .collect();
    by_node.sort_unstable();
    let mut out = Vec::new();
    split(&by_node, 0, cell_depth, budget, 0, &mut out);
    out
}

/// `part` as it is if it holds at most `budget` points or is as deep as the tree goes; else
/// (one group of records over the budget) its records spilled again by node three levels
/// down (into `finer`), read once, and the parts of those, refined in turn. Reading an
/// over-full cell once per part of it instead made the work grow with the square of the
/// points in one place: an hour standing put 400 million points in a few cells.
fn refine(
    tree: &Octree,
    cells: &Cells,
    finer: &mut Vec<Cells>,
    part: Part,
    budget: u64,
    out: &mut Vec<Part>,
) -> io::Result<()> {
    let deeper = (part.depth + 3).min(tree.max_depth);
    let src = if part.source == 0 {
        cells
    } else {
        &finer[part.source - 1]
    };
    let total: u64 = part.cells.iter().map(|c| src.counts[c]).sum();
    if total <= budget || part.cells.len() != 1 || deeper == part.depth {
        out.push(part);
        return Ok(());
    }
    let key = |rec: &[u8]| -> Cell {
        let node = tree.node(tree.steps(rec), deeper);
        node.xyz.map(|v| v as i32)
    };
    let mut spill = spill::Spill::create(&src.dir)?;
    src.for_each_block(part.cells[0], |records| spill.write_keyed(records, key))?;
    let spilled = spill.finish()?;
    let mut by_node: Vec<(u64, Cell, u64)> = (spilled.counts.iter())
        .map(|(c, &n)| (tree.id_of(c.map(|v| v as u32), deeper), *c, n))
        .collect();
    by_node.sort_unstable();
    finer.push(spilled);
    let k = finer.len();
    let mut parts = Vec::new();
    split(&by_node, part.depth, deeper, budget, k, &mut parts);
    for p in parts {
        refine(tree, cells, finer, p, budget, out)?;
    }
    Ok(())
}

/// Parts of at most `budget` points from `cells` (node ids at depth `last`, their groups in
/// spill `source` and points, in Morton order) in the node at `depth`.
fn split(
    cells: &[(u64, Cell, u64)],
    depth: u32,
    last: u32,
    budget: u64,
    source: usize,
    out: &mut Vec<Part>,
) {
    if cells.is_empty() {
        return;
    }
    let total: u64 = cells.iter().map(|c| c.2).sum();
    if total <= budget || depth == last {
        let mut in_part: Vec<Cell> = cells.iter().map(|c| c.1).collect();
        in_part.dedup();
        out.push(Part {
            depth,
            source,
            cells: in_part,
        });
        return;
    }
    let child = |id: u64| id >> (3 * (last - depth - 1));
    let mut a = 0;
    while a < cells.len() {
        let id = child(cells[a].0);
        let b = a + cells[a..].partition_point(|c| child(c.0) == id);
        split(&cells[a..b], depth + 1, last, budget, source, out);
        a = b;
    }
}

/// Feeds every part, refined to `budget` ([`refine`]) and sorted, through the placer; finished
/// nodes go to `tx` in batches. Gives
/// the GPS time span (adjusted standard seconds) and the points at each depth.
fn place(
    tree: &Octree,
    cells: &Cells,
    parts: Vec<Part>,
    budget: u64,
    tx: mpsc::SyncSender<Vec<Node>>,
) -> io::Result<((f64, f64), Vec<u64>)> {
    let mut batch = Vec::new();
    let mut held = 0usize;
    let mut by_depth = vec![0u64; tree.max_depth as usize + 1];
    let mut gps = (f64::INFINITY, f64::NEG_INFINITY);
    let mut stopped = false;
    let mut placer = Placer::new(tree, |n: Node| {
        held += n.records.len() / RECORD_LEN;
        by_depth[n.key.depth as usize] += (n.records.len() / RECORD_LEN) as u64;
        batch.push(n);
        if held >= BATCH_POINTS {
            held = 0;
            stopped |= tx.send(std::mem::take(&mut batch)).is_err();
        }
    });
    let mut records = Vec::new();
    let mut order: Vec<(u64, u32)> = Vec::new();
    let mut leaves = Vec::new();
    let mut gathered = Vec::with_capacity(GATHER * RECORD_LEN);
    let (mut finer, mut fine_parts) = (Vec::new(), Vec::new());
    for coarse in parts {
        // An over-full cell's finer spills are made as it comes and dropped once it is
        // placed: the disk holds the spill and one cell's copy at most.
        finer.clear();
        fine_parts.clear();
        refine(tree, cells, &mut finer, coarse, budget, &mut fine_parts)?;
        for part in &fine_parts {
            records.clear();
            let source = match part.source {
                0 => cells,
                k => &finer[k - 1],
            };
            for &c in &part.cells {
                source.read(c, &mut records)?;
            }
            let n = records.len() / RECORD_LEN;
            let rec = |i: u32| &records[i as usize * RECORD_LEN..(i as usize + 1) * RECORD_LEN];
            order.clear();
            order.par_extend(
                (0..n as u32)
                    .into_par_iter()
                    .map(|i| (tree.key(tree.steps(rec(i))), i)),
            );
            // Equal keys are in one spill group, which keeps the order records came in: the
            // index breaks their ties the same whatever the parts.
            order.par_sort_unstable();
            tree.leaf_depths(&order, part.depth, &mut leaves);
            // The records in sorted order are scattered over the part: gathered a run at a
            // time in a loop of independent loads (the memory's misses overlap; in the
            // placer's loop each one stalled it, half of its time).
            for (run, leaves) in order.chunks(GATHER).zip(leaves.chunks(GATHER)) {
                gathered.clear();
                for &(_, i) in run {
                    gathered.extend_from_slice(rec(i));
                }
                for ((&(key, _), &leaf), r) in run
                    .iter()
                    .zip(leaves)
                    .zip(gathered.chunks_exact(RECORD_LEN))
                {
                    let t = f64::from_le_bytes(r[22..30].try_into().expect("8 bytes"));
                    gps = (gps.0.min(t), gps.1.max(t));
                    placer.push(r, key, u32::from(leaf));
                }
            }
        }
    }
    placer.finish();
    if !batch.is_empty() {
        stopped |= tx.send(batch).is_err();
    }
    drop(tx);
    if stopped {
        return Err(bad("the compressor stopped"));
    }
    if !gps.0.is_finite() {
        gps = (0.0, 0.0);
    }
    Ok((gps, by_depth))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::writer::{LasOptions, LasWriter, OutPoint};
    use timebase::GpsTime;

    /// A seeded street: 200 m of ground, a wall and 400 copies of one point (ties).
    fn street(n: usize) -> Vec<OutPoint> {
        let mut x: u64 = 0x9E37_79B9_7F4A_7C15;
        let mut next = move || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            (x >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut pts = Vec::with_capacity(n + 400);
        for i in 0..n {
            let along = 200.0 * next();
            let xyz = if i % 4 == 0 {
                [along, 12.0 + 0.02 * next(), 8.0 * next()]
            } else {
                [along, 24.0 * next() - 12.0, 0.05 * next()]
            };
            pts.push(OutPoint {
                xyz_m: xyz.map(|v| v + 1000.0),
                time: GpsTime::from_nanos(1_300_000_000_000_000_000 + i as i64 * 5_000),
                intensity: (i % 256) as u8,
                return_number: 1,
                number_of_returns: 1,
                laser_id: (i % 16) as u8,
                sweep: (i / 3000) as u64,
                ..Default::default()
            });
        }
        let same = OutPoint {
            xyz_m: [1050.0, 1000.0, 1000.0],
            time: GpsTime::from_nanos(1_300_000_000_000_000_000),
            return_number: 1,
            number_of_returns: 1,
            ..Default::default()
        };
        pts.extend(std::iter::repeat_n(same, 400));
        pts
    }

    fn write(
        path: &std::path::Path,
        pts: &[OutPoint],
        limits: Limits,
    ) -> crate::writer::LasSummary {
        let opts = LasOptions {
            wkt: "LOCAL_CS[\"test\"]".into(),
            offset_m: [1000.0, 1000.0, 1000.0],
            file_source_id: 1,
            system_identifier: "test".into(),
            intensity: Default::default(),
            vlrs: Vec::new(),
        };
        let mut w = LasWriter::create(path, &opts).unwrap();
        w.set_copc_limits(limits);
        for p in pts {
            w.write(p).unwrap();
        }
        w.finish().unwrap()
    }

    /// A cell of 20 000 records, half of them in one 0.5 m cube, parted with a budget of
    /// 1 000: its records are spilled again by finer node, the over-full of those again, and
    /// every part holds at most the budget, each record in exactly one part.
    #[test]
    fn an_overfull_cell_is_spilled_again_until_its_parts_fit() {
        let dir = tempfile::tempdir().unwrap();
        let mut spill = spill::Spill::create(dir.path()).unwrap();
        let mut x: u64 = 0x9E37_79B9_7F4A_7C15;
        let mut next = move |range: i32| {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            (x % range as u64) as i32
        };
        let mut records = Vec::new();
        for i in 0..20_000 {
            let side = if i % 2 == 0 { 500 } else { 32_768 };
            let mut rec = [0u8; RECORD_LEN];
            for axis in 0..3 {
                rec[4 * axis..4 * axis + 4].copy_from_slice(&next(side).to_le_bytes());
            }
            records.extend_from_slice(&rec);
        }
        spill.write(&records).unwrap();
        let cells = spill.finish().unwrap();
        let tree = Octree::around([0; 3], [32_767; 3], CELL_SHIFT, 100);
        let budget = 1_000;
        let coarse = parts(&tree, &cells, budget);
        assert_eq!(coarse.len(), 1);
        let (mut finer, mut parts) = (Vec::new(), Vec::new());
        for c in coarse {
            refine(&tree, &cells, &mut finer, c, budget, &mut parts).unwrap();
        }
        assert!(finer.len() >= 2, "{} finer spills", finer.len());
        let mut total = 0;
        for p in &parts {
            let source = if p.source == 0 {
                &cells
            } else {
                &finer[p.source - 1]
            };
            let n: u64 = p.cells.iter().map(|c| source.counts[c]).sum();
            assert!(
                n <= budget || p.depth == tree.max_depth,
                "{n} at depth {}",
                p.depth
            );
            total += n;
        }
        assert_eq!(total, 20_000);
        assert!(
            parts.iter().any(|p| p.depth >= 6),
            "no part two refinements deep"
        );
    }

    /// No point and one point: valid files, read back by the las crate with their counts.
    #[test]
    fn empty_and_single_point_files() {
        let dir = tempfile::tempdir().unwrap();
        for n in [0, 1] {
            let path = dir.path().join(format!("{n}.copc.laz"));
            let pts = street(1);
            let s = write(&path, &pts[..n], Limits::default());
            assert_eq!(s.points, n as u64);
            let mut r = las::CopcReader::from_path(&path).unwrap();
            assert_eq!(r.header().number_of_points(), n as u64);
            let all = r
                .query(las::LodSelection::All, las::BoundsSelection::All)
                .unwrap();
            assert_eq!(all.len(), n);
        }
    }

    /// Built in parts of 5000 or 700 points the file is byte for byte the one built whole; the las
    /// crate's COPC reader finds every point once, each inside its node's cube, the
    /// hierarchy a tree, split nodes at most one point per cell of their grid, and leaves
    /// within the limit.
    #[test]
    fn parts_give_the_whole_and_nodes_hold_their_points() {
        let dir = tempfile::tempdir().unwrap();
        let pts = street(60_000);
        let (whole, parted) = (dir.path().join("a.copc.laz"), dir.path().join("b.copc.laz"));
        let s = write(
            &whole,
            &pts,
            Limits {
                max_leaf: 500,
                part_points: u64::MAX,
            },
        );
        // 5000: parts of whole spill cells; 700: every cell split into parts of its own.
        for part_points in [5_000, 700] {
            write(
                &parted,
                &pts,
                Limits {
                    max_leaf: 500,
                    part_points,
                },
            );
            assert!(std::fs::read(&whole).unwrap() == std::fs::read(&parted).unwrap());
        }
        let copc = s.copc.unwrap();
        assert_eq!(copc.points_by_depth.iter().sum::<u64>(), pts.len() as u64);

        let mut r = las::CopcReader::from_path(&whole).unwrap();
        let info = r.header().copc_info_vlr().unwrap();
        assert_eq!(info.halfsize, copc.halfsize_m);
        let entries: Vec<_> = r.hierarchy_entries().collect();
        assert_eq!(entries.len(), copc.nodes);
        let keys: std::collections::HashSet<_> = entries.iter().map(|e| e.key).collect();
        let mut all = Vec::new();
        for e in &entries {
            if e.key.l > 0 {
                assert!(keys.contains(&e.key.parent()), "{:?} has no parent", e.key);
            }
            let b = e.key.bounds(&info);
            let pd = r.read_entry(e).unwrap();
            let points: Vec<las::Point> = pd.points().collect::<las::Result<_>>().unwrap();
            assert_eq!(points.len(), e.point_count as usize);
            let leaf = !entries
                .iter()
                .any(|c| c.key.l > e.key.l && c.key.parent() == e.key);
            if leaf {
                assert!(points.len() <= 500, "a leaf of {} points", points.len());
            } else {
                let cell = (b.max.x - b.min.x) / 128.0;
                let mut seen = std::collections::HashSet::new();
                for p in &points {
                    let c = [
                        (p.x - b.min.x) / cell,
                        (p.y - b.min.y) / cell,
                        (p.z - b.min.z) / cell,
                    ];
                    assert!(
                        seen.insert(c.map(|v| v.floor() as i64)),
                        "two points in one cell"
                    );
                }
            }
            for p in &points {
                let inside = |v: f64, lo: f64, hi: f64| v > lo && v < hi;
                assert!(
                    inside(p.x, b.min.x, b.max.x)
                        && inside(p.y, b.min.y, b.max.y)
                        && inside(p.z, b.min.z, b.max.z),
                    "{:?} outside {:?}",
                    (p.x, p.y, p.z),
                    e.key
                );
                all.push([p.x, p.y, p.z, p.gps_time.unwrap()].map(|v| (v * 1000.0).round() as i64));
            }
        }
        let mut want: Vec<[i64; 4]> = (pts.iter())
            .map(|p| {
                let t = p.time.adjusted_standard_s();
                [p.xyz_m[0], p.xyz_m[1], p.xyz_m[2], t].map(|v| (v * 1000.0).round() as i64)
            })
            .collect();
        all.sort_unstable();
        want.sort_unstable();
        assert!(all == want, "the points are not the written ones");
        assert!(copc.points_by_depth.iter().filter(|&&n| n > 0).count() >= 3);
    }
}
