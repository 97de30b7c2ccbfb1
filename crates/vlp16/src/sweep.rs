//! Sweeps: one rotation of the sensor, cut where the block azimuth passes the cut angle.
//!
//! A sweep ends before the first block whose azimuth, measured from the cut angle, is smaller
//! than the previous block's (VeloView's rule with a cut angle of 0). Blocks are never split,
//! so a packet may contribute to two sweeps. Field-of-view-limited sensors jump over their blind
//! sector inside a packet; the jump moves forward and does not cut a sweep unless it crosses
//! the cut angle.

use timebase::GpsTime;

use crate::point::Point;

/// One rotation's points with its bookkeeping.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Sweep {
    /// 0-based sweep number in the capture.
    pub index: u64,
    /// The points, in packet, block, channel order.
    pub points: Vec<Point>,
    /// Time of the first block's first firing.
    pub first_time: Option<GpsTime>,
    /// Time of the last point, or of the last block's first firing if later.
    pub last_time: Option<GpsTime>,
    /// Data packets that contributed at least one block.
    pub packets: u32,
    /// Packets missing inside this sweep (time gaps between consecutive packets).
    pub dropped_packets: u32,
    /// The sweep began at a cut-angle crossing, ended at one, and lost no packets.
    pub complete: bool,
}

/// Cuts the block stream into sweeps.
#[derive(Clone, Debug)]
pub struct SweepSplitter {
    cut_cdeg: u16,
    last_phase: Option<u16>,
    current: Sweep,
    started_at_cut: bool,
    next_index: u64,
    last_block_time: Option<GpsTime>,
    /// The current sweep's last return, kept by the decoder's filter or not.
    last_return_time: Option<GpsTime>,
}

impl SweepSplitter {
    /// A splitter that cuts at `cut_azimuth_cdeg` (0.01 degree).
    pub fn new(cut_azimuth_cdeg: u16) -> Self {
        SweepSplitter {
            cut_cdeg: cut_azimuth_cdeg % 36_000,
            last_phase: None,
            current: Sweep::default(),
            started_at_cut: false,
            next_index: 0,
            last_block_time: None,
            last_return_time: None,
        }
    }

    /// The sweep being filled; decoders append points to `points`.
    pub fn current(&mut self) -> &mut Sweep {
        &mut self.current
    }

    /// Notes lost packets before the next packet; a sweep with a loss is not complete.
    pub fn note_dropped(&mut self, n: u32) {
        self.current.dropped_packets += n;
    }

    /// Feeds one packet whose points were just appended to `current().points`.
    /// `block_azimuths` are its raw block azimuths, `block_start` the index in
    /// `current().points` of each block's first point, `block_times` each block's first firing
    /// time, `block_last` each block's last return time (kept or not, as
    /// [`crate::Geometry::decode`] gives it). Sweeps completed by this packet are
    /// appended to `done`.
    pub fn push_packet(
        &mut self,
        block_azimuths: &[u16; 12],
        block_start: &[usize; 12],
        block_times: &[GpsTime; 12],
        block_last: &[Option<GpsTime>; 12],
        done: &mut Vec<Sweep>,
    ) {
        // Points already moved into a new sweep by an earlier cut in this packet.
        let mut shift = 0;
        let mut contributed = false;
        for b in 0..12 {
            let phase = ((i32::from(block_azimuths[b]) - i32::from(self.cut_cdeg))
                .rem_euclid(36_000)) as u16;
            if self.last_phase.is_some_and(|prev| phase < prev) {
                let at = (block_start[b] - shift).min(self.current.points.len());
                // Size the next sweep like this one, so it does not grow by doubling.
                let mut tail =
                    Vec::with_capacity(self.current.points.len() + self.current.points.len() / 8);
                tail.extend_from_slice(&self.current.points[at..]);
                self.current.points.truncate(at);
                if contributed {
                    self.current.packets += 1;
                }
                done.push(self.finish_current(true, tail));
                shift = block_start[b];
            }
            if self.current.first_time.is_none() {
                self.current.first_time = Some(block_times[b]);
            }
            self.last_block_time = Some(block_times[b]);
            self.last_return_time = self.last_return_time.max(block_last[b]);
            self.last_phase = Some(phase);
            contributed = true;
        }
        if contributed {
            self.current.packets += 1;
        }
    }

    fn finish_current(&mut self, ended_at_cut: bool, tail: Vec<Point>) -> Sweep {
        self.current.last_time = self.last_return_time.max(self.last_block_time);
        self.last_return_time = None;
        let mut f = std::mem::replace(
            &mut self.current,
            Sweep {
                points: tail,
                ..Sweep::default()
            },
        );
        f.index = self.next_index;
        self.next_index += 1;
        f.complete = self.started_at_cut && ended_at_cut && f.dropped_packets == 0;
        self.started_at_cut = ended_at_cut;
        f
    }

    /// Ends the stream: returns the last, partial sweep if it holds any block.
    pub fn finish(&mut self) -> Option<Sweep> {
        self.current.first_time?;
        let f = self.finish_current(false, Vec::new());
        self.last_phase = None;
        Some(f)
    }
}
