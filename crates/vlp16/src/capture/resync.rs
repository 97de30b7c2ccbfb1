//! Finding records again after damage. A record whose header does not hold together (a length
//! beyond the snapshot length, a timestamp fraction of a second or more, a pcapng block whose
//! trailing length differs from its leading one), or that is not followed by another that
//! does, is damage; the reader then scans forward for the next place where two records in a
//! row hold together, skipping and counting the bytes between. One flipped length used to end
//! the reading there: 347 of 73 486 points, reported only as "trailing bytes".

/// Largest record or block accepted, bytes: within the 1 MiB stream buffer with room for the
/// record after it.
const MAX_RECORD: usize = (1 << 20) - (64 << 10);

/// Largest frame a capture holds, bytes (pcap's customary largest snapshot length).
const MAX_FRAME: u32 = 262_144;

/// Seconds a record found by a scan may lie from the last good record's capture time:
/// captures are written in time order, give or take a host clock step.
const MAX_TIME_STEP_S: u32 = 86_400;

/// How records are framed in the file.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Framing {
    /// Classic pcap: 16-byte record headers.
    Legacy {
        big_endian: bool,
        /// Timestamps in nanoseconds (else microseconds).
        nanos: bool,
        /// The file header's snapshot length (0 taken as [`MAX_FRAME`]).
        snaplen: u32,
    },
    /// pcapng: blocks with their length before and after.
    Ng { big_endian: bool },
}

/// What the bytes at a place say.
#[derive(Debug, PartialEq, Eq)]
pub(crate) enum Check {
    /// A record that holds together, followed by another (or by the end).
    Good,
    /// Damage.
    Bad,
    /// Too few bytes to tell.
    NeedMore,
}

/// Where a scan after damage got to.
#[derive(Debug, PartialEq, Eq)]
pub(crate) enum Scan {
    /// Records hold together again this many bytes on.
    At(usize),
    /// None before this many bytes on; more data is needed to look further.
    More(usize),
}

impl Framing {
    fn u32_at(&self, b: &[u8], at: usize) -> Option<u32> {
        let w: [u8; 4] = b.get(at..at + 4)?.try_into().ok()?;
        let big = match *self {
            Framing::Legacy { big_endian, .. } | Framing::Ng { big_endian } => big_endian,
        };
        Some(if big {
            u32::from_be_bytes(w)
        } else {
            u32::from_le_bytes(w)
        })
    }

    /// The length of the record whose header starts `b` if the header is plausible; `whole`
    /// also asks that a pcapng block's trailing length be there and agree.
    fn record_len(&self, b: &[u8], last_s: Option<u32>, whole: bool) -> Check2 {
        match *self {
            Framing::Legacy { nanos, snaplen, .. } => {
                let (Some(sec), Some(frac), Some(caplen), Some(origlen)) = (
                    self.u32_at(b, 0),
                    self.u32_at(b, 4),
                    self.u32_at(b, 8),
                    self.u32_at(b, 12),
                ) else {
                    return Check2::NeedMore;
                };
                let snap = if snaplen == 0 {
                    MAX_FRAME
                } else {
                    snaplen.min(MAX_FRAME)
                };
                let ok = frac < if nanos { 1_000_000_000 } else { 1_000_000 }
                    && caplen <= snap
                    && caplen <= origlen
                    && origlen <= MAX_FRAME
                    && last_s.is_none_or(|t| sec.abs_diff(t) <= MAX_TIME_STEP_S);
                match ok {
                    true => Check2::Len(16 + caplen as usize),
                    false => Check2::Bad,
                }
            }
            Framing::Ng { .. } => {
                let Some(len) = self.u32_at(b, 4) else {
                    return Check2::NeedMore;
                };
                let len = len as usize;
                if !len.is_multiple_of(4) || !(12..=MAX_RECORD).contains(&len) {
                    return Check2::Bad;
                }
                if !whole {
                    return Check2::Len(len);
                }
                match self.u32_at(b, len - 4) {
                    None => Check2::NeedMore,
                    Some(l2) if l2 as usize == len => Check2::Len(len),
                    Some(_) => Check2::Bad,
                }
            }
        }
    }

    /// Whether the record at `b[0]`, next in sequence, holds together by itself. Its frame is
    /// checked again by the link layer, so a wrong but plausible length costs that record
    /// alone: the place after it fails this check and starts the scan.
    pub(crate) fn check_one(&self, b: &[u8], exhausted: bool) -> Check {
        match self.record_len(b, None, true) {
            Check2::Len(_) => Check::Good,
            Check2::Bad => Check::Bad,
            Check2::NeedMore if exhausted => Check::Good,
            Check2::NeedMore => Check::NeedMore,
        }
    }

    /// Whether a record starts at `b[0]` and holds together, and the next one (or the end of
    /// the file, when `exhausted`) follows it: what a scan needs before it believes bytes are
    /// a record. `last_s` is the last good record's capture second (classic pcap).
    pub(crate) fn check(&self, b: &[u8], exhausted: bool, last_s: Option<u32>) -> Check {
        let first = match self.record_len(b, last_s, true) {
            Check2::Len(n) => n,
            Check2::Bad => return Check::Bad,
            // At the end of the file a record cut short is the end, not damage.
            Check2::NeedMore if exhausted => return Check::Good,
            Check2::NeedMore => return Check::NeedMore,
        };
        if b.len() <= first {
            return match exhausted {
                true => Check::Good,
                false => Check::NeedMore,
            };
        }
        match self.record_len(&b[first..], last_s, false) {
            Check2::Len(_) => Check::Good,
            Check2::Bad => Check::Bad,
            Check2::NeedMore if exhausted => Check::Good,
            Check2::NeedMore => Check::NeedMore,
        }
    }

    /// The distance between possible record starts: pcapng blocks start on 4-byte boundaries.
    pub(crate) fn step(&self) -> usize {
        match self {
            Framing::Legacy { .. } => 1,
            Framing::Ng { .. } => 4,
        }
    }

    /// Scans `b` from `start` bytes on for the next place where records hold together.
    pub(crate) fn scan(
        &self,
        b: &[u8],
        exhausted: bool,
        last_s: Option<u32>,
        start: usize,
    ) -> Scan {
        let step = self.step();
        let mut k = start;
        while k < b.len() {
            match self.check(&b[k..], exhausted, last_s) {
                Check::Good => return Scan::At(k),
                Check::Bad => k += step,
                Check::NeedMore => return Scan::More(k),
            }
        }
        match exhausted {
            true => Scan::At(b.len()),
            false => Scan::More(k.min(b.len())),
        }
    }
}

/// A record header's verdict.
enum Check2 {
    Len(usize),
    Bad,
    NeedMore,
}

#[cfg(test)]
mod tests {
    use super::*;

    const LEGACY: Framing = Framing::Legacy {
        big_endian: false,
        nanos: false,
        snaplen: 65_535,
    };

    /// Classic pcap records of `len` payload bytes at seconds 100, 101, ...
    fn records(lens: &[u32]) -> Vec<u8> {
        let mut v = Vec::new();
        for (i, &len) in lens.iter().enumerate() {
            for w in [100 + i as u32, 5, len, len] {
                v.extend_from_slice(&w.to_le_bytes());
            }
            v.extend(std::iter::repeat_n(0xAB, len as usize));
        }
        v
    }

    /// A good chain checks good; a length made too large or too small is found bad, and the
    /// scan from there lands exactly on the next intact record.
    #[test]
    fn damage_is_found_and_passed() {
        let good = records(&[1206, 554, 1206, 1206]);
        assert_eq!(LEGACY.check(&good, true, Some(100)), Check::Good);
        let second = 16 + 1206;
        let third = second + 16 + 554;
        for bad_len in [60_000u32, 1_000, 1_300] {
            let mut b = good.clone();
            b[second + 8..second + 12].copy_from_slice(&bad_len.to_le_bytes());
            assert_eq!(
                LEGACY.check(&b[second..], true, Some(101)),
                Check::Bad,
                "{bad_len}"
            );
            if bad_len > 1206 {
                assert_eq!(
                    LEGACY.check_one(&b[second..], true),
                    Check::Bad,
                    "{bad_len}"
                );
            }
            assert_eq!(
                LEGACY.scan(&b[second..], true, Some(101), 1),
                Scan::At(third - second),
                "{bad_len}"
            );
        }
        // Cut short at the end: the end, not damage.
        assert_eq!(
            LEGACY.check(&good[..good.len() - 10], true, None),
            Check::Good
        );
        assert_eq!(LEGACY.check(&good[..20], false, None), Check::NeedMore);
    }

    /// pcapng: a block whose trailing length disagrees is damage; the scan finds the next.
    #[test]
    fn pcapng_trailing_length() {
        let ng = Framing::Ng { big_endian: false };
        let block = |len: u32| {
            let mut v = 6u32.to_le_bytes().to_vec();
            v.extend_from_slice(&len.to_le_bytes());
            v.resize(len as usize - 4, 0);
            v.extend_from_slice(&len.to_le_bytes());
            v
        };
        let mut b = [block(1240), block(600), block(1240)].concat();
        assert_eq!(ng.check(&b, true, None), Check::Good);
        b[4..8].copy_from_slice(&1236u32.to_le_bytes());
        assert_eq!(ng.check(&b, true, None), Check::Bad);
        assert_eq!(ng.scan(&b, true, None, 4), Scan::At(1240));
    }
}
