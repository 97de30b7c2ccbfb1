//! Damaged input never panics: truncated captures at many offsets, random bytes, and real
//! captures with random bytes overwritten, through both the in-memory and the streaming reader.

use lidarfuse::vlp16::{Options, SweepReader};

use crate::util::{real, record_offsets, scratch, Rng};

/// Decodes to the end or to the first error; returns the number of points, or the error text.
fn decode_slice(bytes: &[u8]) -> Result<u64, String> {
    let mut r = SweepReader::from_slice("damaged.pcap", bytes, &Options::default())
        .map_err(|e| e.to_string())?;
    let mut n = 0;
    while let Some(f) = r.next_sweep().map_err(|e| e.to_string())? {
        n += f.points.len() as u64;
    }
    Ok(n)
}

fn decode_file(path: &std::path::Path) -> Result<u64, String> {
    let mut r = SweepReader::open(path, &Options::default()).map_err(|e| e.to_string())?;
    let mut n = 0;
    while let Some(f) = r.next_sweep().map_err(|e| e.to_string())? {
        n += f.points.len() as u64;
    }
    Ok(n)
}

#[test]
fn truncated_captures_decode_a_prefix_or_fail_cleanly() {
    let dir = scratch("truncated");
    for name in [
        "mrpt-velodyne/sample_velodyne_vlp16_gps.pcap",
        "derived-pcapng/sample_velodyne_vlp16_gps.pcapng",
    ] {
        let bytes = std::fs::read(real(name)).unwrap();
        let full = decode_slice(&bytes).unwrap();
        let mut rng = Rng(0x5EED_0001);
        let mut cuts: Vec<usize> = (0..80).collect();
        cuts.extend((0..120).map(|_| rng.below(bytes.len())));
        let mut last = 0;
        cuts.sort_unstable();
        for (k, &cut) in cuts.iter().enumerate() {
            let part = &bytes[..cut];
            match decode_slice(part) {
                Ok(n) => {
                    assert!(n <= full, "{name} cut at {cut}: {n} > {full} points");
                    assert!(n >= last, "{name}: a longer prefix gave fewer points");
                    last = n;
                }
                Err(e) => assert!(
                    e.contains("damaged.pcap"),
                    "{name} cut at {cut}: error without the file name: {e}"
                ),
            }
            if k % 10 == 0 {
                let path = dir.join("cut.bin");
                std::fs::write(&path, part).unwrap();
                let streamed = decode_file(&path);
                match (decode_slice(part), streamed) {
                    (Ok(a), Ok(b)) => {
                        assert_eq!(a, b, "{name} cut at {cut}: slice and stream differ")
                    }
                    (Err(_), Err(e)) => assert!(e.contains("cut.bin"), "{e}"),
                    (a, b) => panic!("{name} cut at {cut}: slice {a:?}, stream {b:?}"),
                }
            }
        }
    }
}

#[test]
fn random_bytes_are_refused() {
    let mut rng = Rng(0x5EED_0002);
    for len in [0usize, 1, 3, 4, 23, 24, 25, 100, 4096, 70_000] {
        let mut bytes: Vec<u8> = (0..len).map(|_| rng.next() as u8).collect();
        assert!(decode_slice(&bytes).is_err(), "{len} random bytes");
        // The same behind valid pcap and pcapng magic numbers.
        for magic in [[0xD4u8, 0xC3, 0xB2, 0xA1], [0x0A, 0x0D, 0x0D, 0x0A]] {
            if bytes.len() >= 4 {
                bytes[..4].copy_from_slice(&magic);
                let _ = decode_slice(&bytes);
            }
        }
    }
}

#[test]
fn corrupted_real_captures_never_panic() {
    for name in [
        "rust-lidar-utils/velodyne_vlp16.pcap",
        "derived-pcapng/sample_velodyne_vlp16_gps.pcapng",
    ] {
        let bytes = std::fs::read(real(name)).unwrap();
        let mut rng = Rng(0x5EED_0003);
        for _ in 0..60 {
            let mut b = bytes.clone();
            for _ in 0..1 + rng.below(20) {
                let at = rng.below(b.len());
                b[at] = rng.next() as u8;
            }
            // Either decodes (with bad packets counted) or fails with a message; never panics.
            let _ = decode_slice(&b);
        }
    }
}

/// Points and container counts of a capture decoded to its end, in memory and streamed from a
/// file (the two readers must agree).
fn decode_both(
    bytes: &[u8],
    dir: &std::path::Path,
) -> (u64, lidarfuse::vlp16::capture::ContainerStats) {
    let path = dir.join("damaged.capture");
    std::fs::write(&path, bytes).unwrap();
    let mut all = Vec::new();
    for mut r in [
        SweepReader::from_slice("damaged.capture", bytes, &Options::default()).unwrap(),
        SweepReader::open(&path, &Options::default()).unwrap(),
    ] {
        let mut n = 0;
        while let Some(f) = r.next_sweep().unwrap_or_else(|e| panic!("{e}")) {
            n += f.points.len() as u64;
        }
        all.push((n, r.stats().container));
    }
    assert_eq!(all[0], all[1], "in memory and streamed");
    all[0]
}

/// One record length made wrong in the middle of a real capture (larger, smaller, absurd):
/// reading resumes at the next intact record, losing at most the damaged record and its
/// neighbour, and says so. Before, the reading ended there: `decode` exited 0 with 347 of
/// 73 486 points, reported only as "trailing bytes".
#[test]
fn a_damaged_length_loses_one_record_not_the_rest() {
    let dir = scratch("damaged-length");
    for (name, len_at) in [
        ("vlp16-veloview-test/vlp-16-test-90deg-1-50-frames.pcap", 8),
        ("derived-pcapng/vlp-16-test-90deg-1-50-frames.pcapng", 4),
    ] {
        let clean = std::fs::read(real(name)).unwrap();
        let (all, stats) = decode_both(&clean, &dir);
        assert_eq!(stats.damaged_spots, 0, "{name}");
        let offsets = record_offsets(&clean);
        let at = offsets[offsets.len() / 2];
        let len = u32::from_le_bytes(clean[at + len_at..at + len_at + 4].try_into().unwrap());
        for wrong in [len + 100, len - 100, len + 40_000, u32::MAX] {
            let mut b = clean.clone();
            b[at + len_at..at + len_at + 4].copy_from_slice(&wrong.to_le_bytes());
            let (n, stats) = decode_both(&b, &dir);
            // A VLP-16 data packet holds 384 returns (dual return: 384 firings of two).
            assert!(
                n < all && n + 2 * 768 >= all,
                "{name}, length {wrong}: {n} of {all}"
            );
            assert_eq!(stats.damaged_spots, 1, "{name}, length {wrong}: {stats:?}");
            // Found at the damaged record, or where its wrong length led (inside its bytes).
            let found = stats.first_damage_offset.unwrap() as usize;
            assert!(
                (at..at + 16 + len as usize).contains(&found),
                "{at}: {stats:?}"
            );
            assert!(
                stats.skipped_bytes > 0 && stats.skipped_bytes < 2 * 1300,
                "{stats:?}"
            );
            assert_eq!(stats.trailing_bytes, 0, "{name}, length {wrong}");
        }
    }
}
