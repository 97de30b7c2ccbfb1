//! Which octree node each point of a COPC file goes to.
//!
//! The cube holds the points' integer coordinates; a node at depth d is a cube of side
//! 2^(bits - d) steps. A node holding more than [`Octree::max_leaf`] points (counted over its
//! whole volume) is split: it keeps one point per cell of a grid of [`GRID`]^3 cells over it
//! and passes the rest to its eight children; a node with fewer keeps them all (a leaf), as
//! does one at the deepest level. So each level is a voxel subsample of the cloud at twice
//! the resolution of the level above, and levels 0..d together cover every cell of level d.
//!
//! The point a cell keeps is chosen bottom up, as PotreeConverter and untwine do: in the
//! deepest split level it is the point nearest the cell's centre; a coarser cell takes, of
//! the points its eight sub-cells kept, the one nearest its own centre, and that point leaves
//! the finer level. Points are fed in Morton order (the order of the cube's recursive
//! halves), so every cell and node is a contiguous run and one open cell per level and one
//! open node per depth are all the state: memory is the points of one part at a time
//! ([`super::spill`]) plus the nodes still open.
//!
//! Ties are broken by the record bytes (equally far from a centre) and by the order points
//! came in (equal Morton keys), so the nodes are a function of the points in their order
//! alone: not of the parts they were built in or the thread count.

use std::cmp::Ordering;

use crate::record::RECORD_LEN;

/// Cells per node side of a split node's grid (2^7): a node's sample spacing is its side /
/// 128, as in untwine and PDAL's writers.copc.
pub(crate) const GRID_BITS: u32 = 7;

/// Deepest level: 2^13 nodes on a side, whose grid cells are the cube's side / 2^20 (1 mm for
/// a 1 km cube); a node there keeps all its points.
const MAX_DEPTH: u32 = 13;

/// Bits of each axis in the Morton key (3 x 21 = 63 bits of a u64).
const KEY_BITS: u32 = 21;

/// A node: its depth and position among the 2^depth nodes on each side.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub(crate) struct NodeKey {
    pub(crate) depth: u32,
    pub(crate) xyz: [u32; 3],
}

/// The cube around the points, in the file's integer steps.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Octree {
    /// Integer coordinates of the cube's low corner (points at `low` lie half a step inside:
    /// the cube starts at `low - 0.5`, so no point is ever on a node's face).
    pub(crate) low: [i64; 3],
    /// The side is 2^bits steps.
    pub(crate) bits: u32,
    /// Points a node may hold whole; more are split.
    pub(crate) max_leaf: usize,
    /// Morton bits per axis (at most [`KEY_BITS`], at most `bits`).
    key_bits: u32,
    /// Deepest level.
    pub(crate) max_depth: u32,
}

impl Octree {
    /// The cube over integer coordinates `min..=max`, its low corner on a multiple of
    /// 2^`align` steps (so spill cells of that side lie each inside one node of every depth
    /// down to the cell's size).
    pub(crate) fn around(min: [i32; 3], max: [i32; 3], align: u32, max_leaf: usize) -> Octree {
        let low: [i64; 3] = std::array::from_fn(|i| (i64::from(min[i]) >> align) << align);
        let extent = (0..3)
            .map(|i| (i64::from(max[i]) - low[i] + 1).max(1))
            .max()
            .unwrap_or(1) as u64;
        let bits = (64 - (extent - 1).leading_zeros()).max(align);
        let key_bits = bits.min(KEY_BITS);
        Octree {
            low,
            bits,
            max_leaf,
            key_bits,
            max_depth: key_bits.saturating_sub(GRID_BITS).min(MAX_DEPTH),
        }
    }

    /// A record's steps from the low corner.
    #[inline]
    pub(crate) fn steps(&self, rec: &[u8]) -> [u32; 3] {
        self.steps_of(std::array::from_fn(|i| {
            i32::from_le_bytes(rec[4 * i..4 * i + 4].try_into().expect("4 bytes"))
        }))
    }

    /// Steps from the low corner of integer coordinates `xyz`.
    #[inline]
    pub(crate) fn steps_of(&self, xyz: [i32; 3]) -> [u32; 3] {
        std::array::from_fn(|i| (i64::from(xyz[i]) - self.low[i]) as u32)
    }

    /// The Morton key of steps `u`: the top `key_bits` bits of each axis interleaved, x in
    /// the lowest bit of each triple.
    #[inline]
    pub(crate) fn key(&self, u: [u32; 3]) -> u64 {
        let shift = self.bits - self.key_bits;
        let mut k = 0u64;
        for (i, &v) in u.iter().enumerate() {
            k |= spread(u64::from(v >> shift)) << i;
        }
        k
    }

    /// The node at `depth` holding steps `u`.
    pub(crate) fn node(&self, u: [u32; 3], depth: u32) -> NodeKey {
        NodeKey {
            depth,
            xyz: u.map(|v| (u64::from(v) >> (self.bits - depth)) as u32),
        }
    }

    /// The node at `depth` of Morton `key`, as a number comparable between keys.
    #[inline]
    pub(crate) fn node_id(&self, key: u64, depth: u32) -> u64 {
        key >> (3 * (self.key_bits - depth))
    }

    /// The id ([`Octree::node_id`]) of the node at `depth` at position `xyz` (among the
    /// 2^depth nodes on each side, as [`Octree::node`] gives it).
    pub(crate) fn id_of(&self, xyz: [u32; 3], depth: u32) -> u64 {
        self.node_id(self.key(xyz.map(|v| v << (self.bits - depth))), depth)
    }

    /// Depths shared by the nodes of two keys: nodes at depth up to it are the same.
    #[inline]
    fn common_depth(&self, a: u64, b: u64) -> u32 {
        let x = a ^ b;
        if x == 0 {
            return self.key_bits;
        }
        let unused = 64 - 3 * self.key_bits;
        (x.leading_zeros() - unused) / 3
    }

    /// Squared distance of steps `u` from the centre of their cell at `level`, in half steps.
    #[inline]
    fn distance(&self, u: [u32; 3], level: u32) -> u128 {
        let s = self.bits - level - GRID_BITS;
        u.iter()
            .map(|&v| {
                let lo = (u64::from(v) >> s) << s;
                let d = (2 * (u64::from(v) - lo) + 1) as i128 - (1i128 << s);
                (d * d) as u128
            })
            .sum()
    }

    /// The depth of the leaf of each point of a part: `keys` (Morton key, index) sorted, all
    /// in the node `at_depth` of the first; nodes above it hold more than `max_leaf` points.
    pub(crate) fn leaf_depths(&self, keys: &[(u64, u32)], at_depth: u32, out: &mut Vec<u8>) {
        out.clear();
        out.resize(keys.len(), 0);
        self.leaves(keys, 0, at_depth, out);
    }

    fn leaves(&self, keys: &[(u64, u32)], from: usize, depth: u32, out: &mut [u8]) {
        if keys.len() <= self.max_leaf || depth >= self.max_depth {
            out[from..from + keys.len()].fill(depth as u8);
            return;
        }
        let mut a = 0;
        while a < keys.len() {
            let id = self.node_id(keys[a].0, depth + 1);
            let b = a + keys[a..].partition_point(|k| self.node_id(k.0, depth + 1) == id);
            self.leaves(&keys[a..b], from + a, depth + 1, out);
            a = b;
        }
    }
}

/// Spreads the low 21 bits of `v` to every third bit.
#[inline]
fn spread(v: u64) -> u64 {
    let mut x = v & 0x1f_ffff;
    x = (x | x << 32) & 0x1f_0000_0000_ffff;
    x = (x | x << 16) & 0x1f_0000_ff00_00ff;
    x = (x | x << 8) & 0x100f_00f0_0f00_f00f;
    x = (x | x << 4) & 0x10c3_0c30_c30c_30c3;
    x = (x | x << 2) & 0x1249_2492_4924_9249;
    x
}

/// A point competing for a cell.
#[derive(Clone, Copy)]
struct Candidate {
    rec: [u8; RECORD_LEN],
    u: [u32; 3],
    distance: u128,
}

impl Candidate {
    /// Whether `self` beats `other` for a cell: nearer its centre, then the smaller record.
    fn beats(&self, other: &Candidate) -> bool {
        match self.distance.cmp(&other.distance) {
            Ordering::Less => true,
            Ordering::Greater => false,
            Ordering::Equal => self.rec < other.rec,
        }
    }
}

/// A node still taking points.
struct OpenNode {
    key: NodeKey,
    records: Vec<u8>,
}

/// A finished node: its key and its records.
pub(crate) struct Node {
    pub(crate) key: NodeKey,
    pub(crate) records: Vec<u8>,
}

/// Places points fed in Morton order into nodes, handing each node on when it is complete.
pub(crate) struct Placer<'a, F: FnMut(Node)> {
    tree: &'a Octree,
    /// The open cell of each split level: its best point so far.
    cells: Vec<Option<Candidate>>,
    nodes: Vec<Option<OpenNode>>,
    last: Option<(u64, u32)>,
    done: F,
}

impl<'a, F: FnMut(Node)> Placer<'a, F> {
    /// A placer handing finished nodes to `done` (in no useful order).
    pub(crate) fn new(tree: &'a Octree, done: F) -> Placer<'a, F> {
        let levels = tree.max_depth as usize + 1;
        Placer {
            tree,
            cells: vec![None; levels],
            nodes: (0..levels).map(|_| None).collect(),
            last: None,
            done,
        }
    }

    /// Takes the next point: `rec` with Morton `key` (not below the last one's) whose leaf
    /// is at `leaf` depth.
    pub(crate) fn push(&mut self, rec: &[u8], key: u64, leaf: u32) {
        let tree = self.tree;
        let u = tree.steps(rec);
        if let Some((last, last_leaf)) = self.last {
            let common = tree.common_depth(last, key);
            // Cells of a level are nodes GRID_BITS deeper: those changed, and those at or
            // below the new leaf, are complete.
            let cell_from = common.saturating_sub(GRID_BITS - 1).min(leaf);
            self.close_cells(cell_from);
            let node_from = common.min(leaf) + 1;
            if node_from <= last_leaf {
                self.flush_nodes(node_from);
            }
        }
        self.last = Some((key, leaf));
        for d in 0..=leaf {
            if self.nodes[d as usize].is_none() {
                self.nodes[d as usize] = Some(OpenNode {
                    key: tree.node(u, d),
                    records: Vec::new(),
                });
            }
        }
        let mut rec_bytes = [0u8; RECORD_LEN];
        rec_bytes.copy_from_slice(rec);
        if leaf == 0 {
            self.keep(0, &rec_bytes);
            return;
        }
        let level = leaf - 1;
        let c = Candidate {
            rec: rec_bytes,
            u,
            distance: tree.distance(u, level),
        };
        if let Some(loser) = self.offer(level, c) {
            self.keep(leaf, &loser.rec);
        }
    }

    /// Finishes every open cell and node.
    pub(crate) fn finish(mut self) {
        self.close_cells(0);
        self.flush_nodes(0);
    }

    /// Offers `c` to the open cell of `level`; gives back the point that lost.
    fn offer(&mut self, level: u32, c: Candidate) -> Option<Candidate> {
        let slot = &mut self.cells[level as usize];
        match slot {
            None => {
                *slot = Some(c);
                None
            }
            Some(best) if c.beats(best) => Some(std::mem::replace(best, c)),
            Some(_) => Some(c),
        }
    }

    /// Closes the open cells of levels `from` and finer, finest first: each one's point
    /// competes for its parent cell, and the loser stays in its level's node.
    fn close_cells(&mut self, from: u32) {
        for level in (from..=self.tree.max_depth).rev() {
            let Some(best) = self.cells[level as usize].take() else {
                continue;
            };
            if level == 0 {
                self.keep(0, &best.rec);
                continue;
            }
            let up = Candidate {
                distance: self.tree.distance(best.u, level - 1),
                ..best
            };
            if let Some(loser) = self.offer(level - 1, up) {
                self.keep(level, &loser.rec);
            }
        }
    }

    /// Adds a record to the open node at `depth`.
    fn keep(&mut self, depth: u32, rec: &[u8; RECORD_LEN]) {
        let n = self.nodes[depth as usize]
            .as_mut()
            .expect("the node of an open cell is open");
        n.records.extend_from_slice(rec);
    }

    /// Hands on the open nodes at `from` and deeper.
    fn flush_nodes(&mut self, from: u32) {
        for d in (from as usize..self.nodes.len()).rev() {
            if let Some(n) = self.nodes[d].take() {
                (self.done)(Node {
                    key: n.key,
                    records: n.records,
                });
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spread_interleaves() {
        assert_eq!(spread(0b1011), 0b1_000_001_001);
        assert_eq!(spread(0x1f_ffff).count_ones(), 21);
        let t = Octree::around([0; 3], [7; 3], 0, 10);
        assert_eq!(t.bits, 3);
        // x in the lowest bit of each triple, z in the highest.
        assert_eq!(t.key([1, 0, 0]), 1);
        assert_eq!(t.key([0, 0, 1]), 4);
        assert_eq!(t.key([4, 0, 0]), 1 << 6);
    }

    /// The cube covers the points, starts on the alignment and is no larger than needed.
    #[test]
    fn cube_covers_the_points() {
        let t = Octree::around([-40_000, 5, 70_000], [100_000, 20, 70_001], 15, 10);
        assert_eq!(t.low, [-65_536, 0, 65_536]);
        assert_eq!(t.bits, 18);
        assert!(t.low[0] + (1 << t.bits) > 100_000);
        let one = Octree::around([3; 3], [3; 3], 0, 10);
        assert_eq!((one.bits, one.max_depth), (0, 0));
    }
}
