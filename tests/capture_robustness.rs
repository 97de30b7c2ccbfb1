//! Damaged input never panics: truncated captures at many offsets, random bytes, and real
//! captures with random bytes overwritten, through both the in-memory and the streaming reader.

use lidarfuse::vlp16::{FrameReader, Options};

use crate::util::{real, scratch, Rng};

/// Decodes to the end or to the first error; returns the number of points, or the error text.
fn decode_slice(bytes: &[u8]) -> Result<u64, String> {
    let mut r = FrameReader::from_slice("damaged.pcap", bytes, &Options::default())
        .map_err(|e| e.to_string())?;
    let mut n = 0;
    while let Some(f) = r.next_frame().map_err(|e| e.to_string())? {
        n += f.points.len() as u64;
    }
    Ok(n)
}

fn decode_file(path: &std::path::Path) -> Result<u64, String> {
    let mut r = FrameReader::open(path, &Options::default()).map_err(|e| e.to_string())?;
    let mut n = 0;
    while let Some(f) = r.next_frame().map_err(|e| e.to_string())? {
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
