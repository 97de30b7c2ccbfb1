//! ROS recordings: the real rosbag2 bags of nebula's tests, the same packets rewritten by
//! independent writers (PyPI `rosbags` and `mcap`, through scripts/make-bags.py), and damaged
//! bags.
//!
//! The tests that need Python are `#[ignore]`d; scripts/test makes their environment and runs
//! them with `LIDARFUSE_PYTHON` pointing at it.

use std::path::{Path, PathBuf};
use std::process::Command;

use lidarfuse::timebase::UtcTime;
use lidarfuse::vlp16::clock::{TimeAnchor, TimeSource};
use lidarfuse::vlp16::{Options, Sweep, SweepReader};

use crate::util::{lidarfuse, real, scratch, sweeps, text};

const VLP16_BAG: &str = "nebula-velodyne/vlp16/1673400471837873222";
const VLP16_PCAP: &str = "nebula-velodyne/derived/vlp16_nebula_rewrapped.pcap";
const VLP32_BAG: &str = "nebula-velodyne/vlp32/1713492677464078412";
const VLP32_PCAP: &str = "nebula-velodyne/derived/vlp32_nebula_rewrapped.pcap";

/// Both inputs anchored at one start time, so that points compare whole (time included).
fn anchored() -> Options {
    Options {
        time: TimeAnchor::Start(UtcTime::from_civil(2023, 1, 11, 1, 27, 51, 0).unwrap()),
        ..Options::default()
    }
}

fn assert_same_sweeps(a: &[Sweep], b: &[Sweep], what: &str) {
    assert_eq!(a.len(), b.len(), "{what}: sweeps");
    for (fa, fb) in a.iter().zip(b) {
        assert_eq!(
            fa.points.len(),
            fb.points.len(),
            "{what}: sweep {} points",
            fa.index
        );
        assert!(fa.points == fb.points, "{what}: sweep {} differs", fa.index);
        assert_eq!(
            (fa.packets, fa.complete),
            (fb.packets, fb.complete),
            "{what}: sweep {}",
            fa.index
        );
    }
}

/// The rosbag2 .db3 bags decode to exactly the points of the pcaps rewrapped from them
/// (nebula-velodyne/SOURCE.md: payloads unchanged, pcap time = the packet's stamp).
#[test]
fn nebula_db3_decodes_as_its_rewrapped_pcap() {
    for (bag, pcap, packets) in [(VLP16_BAG, VLP16_PCAP, 603), (VLP32_BAG, VLP32_PCAP, 379)] {
        let from_bag = sweeps(&real(bag), &anchored());
        let from_pcap = sweeps(&real(pcap), &anchored());
        assert_same_sweeps(&from_bag, &from_pcap, bag);
        let info = lidarfuse::vlp16::info(&real(bag), &Options::default()).unwrap();
        assert_eq!(info.stats.data_packets, packets, "{bag}");
        // The .db3 file alone and the metadata.yaml read as the directory.
        let dir = real(bag);
        let db3 = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .find(|p| p.extension().is_some_and(|e| e == "db3"))
            .unwrap();
        assert_same_sweeps(&sweeps(&db3, &anchored()), &from_bag, "the .db3 file");
        assert_same_sweeps(
            &sweeps(&dir.join("metadata.yaml"), &anchored()),
            &from_bag,
            "metadata.yaml",
        );
    }
}

/// Without an anchor the sensor's clock (25 minutes from the recorder's in the hour: no GPS
/// connected) is aligned to the packet stamps: the first packet's time is its stamp to within
/// the network delay, as SOURCE.md gives it (recorded 2023-01-11 01:27:51 UTC).
#[test]
fn nebula_db3_time_from_the_stamps() {
    let r = SweepReader::open(&real(VLP16_BAG), &Options::default()).unwrap();
    assert_eq!(r.time_source(), TimeSource::CaptureAligned);
    let out = lidarfuse(&["info", "--json", real(VLP16_BAG).to_str().unwrap()]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["container"], "rosbag2-sqlite");
    assert_eq!(v["topics"][0]["name"], "/velodyne_packets");
    assert_eq!(v["topics"][0]["messages"], 4);
    assert_eq!(v["topics"][0]["decoded"], true);
    assert_eq!(v["topics"][0]["first_utc"], "2023-01-11T01:27:51.837873Z");
    let first = v["time"]["first_utc"].as_str().unwrap();
    assert!(first.starts_with("2023-01-11T01:27:51."), "{first}");
    let host = v["time"]["host_clock_minus_utc_s"].as_f64().unwrap();
    assert!(host.abs() < 0.001, "{host}");
}

/// The VLP-16 dual-return scan of the bag matches nebula's own cloud as the pcap does
/// (decode_real::nebula_vlp16_dual_return_within_1cm).
#[test]
fn nebula_db3_matches_nebulas_cloud() {
    let options = Options {
        frame: lidarfuse::vlp16::SensorFrame::Ros,
        calibration_xml: Some(real("vlp16-veloview-test/VLP-16.xml")),
        ..Options::default()
    };
    let pcd = "nebula-velodyne/vlp16/1673400472138016708.pcd";
    let from_bag = crate::decode_real::nebula_match(VLP16_BAG, pcd, &options);
    let (within, median, _) = from_bag;
    assert!(within >= 0.95, "{within}");
    assert!(median <= 0.0005, "{median}");
    assert_eq!(
        from_bag,
        crate::decode_real::nebula_match(VLP16_PCAP, pcd, &options)
    );
}

/// A topic asked for that is not there, or not of packets, is refused naming the topics.
#[test]
fn lidar_topic_choice() {
    let bag = real(VLP16_BAG);
    let out = lidarfuse(&["info", bag.to_str().unwrap(), "--lidar-topic", "/points"]);
    assert!(!out.status.success());
    let err = text(&out.stderr);
    assert!(
        err.contains("no topic /points") && err.contains("/velodyne_packets"),
        "{err}"
    );
    let out = lidarfuse(&[
        "info",
        bag.to_str().unwrap(),
        "--lidar-topic",
        "/velodyne_packets",
    ]);
    assert!(out.status.success(), "{}", text(&out.stderr));
}

/// Decodes a capture to its end: `Err` if that panicked, else the decoder's own result.
fn read_through(path: &Path) -> std::thread::Result<Result<(), lidarfuse::vlp16::Error>> {
    std::panic::catch_unwind(|| {
        let mut r = SweepReader::open(path, &Options::default())?;
        while r.next_sweep()?.is_some() {}
        Ok(())
    })
}

/// The bags scripts/make-bags.py writes from the VLP-16 bag.
fn independent_bags(dir: &Path) -> Vec<PathBuf> {
    let python = std::env::var("LIDARFUSE_PYTHON").expect("LIDARFUSE_PYTHON (./scripts/test)");
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scripts/make-bags.py");
    let out = Command::new(python)
        .arg(script)
        .arg(real(VLP16_BAG))
        .arg(dir)
        .output()
        .unwrap();
    assert!(out.status.success(), "make-bags.py: {}", text(&out.stderr));
    let names = [
        "rosbags-mcap",
        "mcap-zstd.mcap",
        "mcap-lz4.mcap",
        "mcap-none.mcap",
        "mcap-overlap.mcap",
        "mcap-loose.mcap",
        "ros1-none.bag",
        "ros1-bz2.bag",
        "ros1-lz4.bag",
    ];
    names.iter().map(|n| dir.join(n)).collect()
}

/// MCAP by rosbags and by the mcap package (zstd, lz4 and plain chunks, no summary, chunks
/// overlapping in time, no chunks) and ROS 1 bags by rosbags (plain, bz2, lz4) decode to
/// exactly the points of the original .db3, times included (the same stamps).
#[test]
#[ignore = "needs the Python environment of ./scripts/test"]
fn independent_writers_decode_to_the_same_points() {
    let dir = scratch("bags-independent");
    let reference = sweeps(&real(VLP16_BAG), &Options::default());
    for bag in independent_bags(&dir) {
        let got = sweeps(&bag, &Options::default());
        assert_same_sweeps(&got, &reference, &bag.display().to_string());
    }
    let summaryless = lidarfuse::bags::BagReader::open(&dir.join("mcap-none.mcap")).unwrap();
    assert!(!summaryless.indexed());
    // The summaries the mcap package writes pass the check made before the mcap crate parses
    // them (attachments and framing), and are used.
    for name in ["mcap-zstd.mcap", "mcap-lz4.mcap", "mcap-overlap.mcap"] {
        let bag = lidarfuse::bags::BagReader::open(&dir.join(name)).unwrap();
        assert!(bag.indexed(), "{name}");
    }
}

/// Damaged bags: cut anywhere, bytes flipped in chunks, a wrong CRC, a wrong schema. Each is a
/// one-line error naming the file (and for damage, the record and its byte offset) or a clean
/// shorter read; never a panic.
#[test]
#[ignore = "needs the Python environment of ./scripts/test"]
fn damaged_bags_are_named() {
    let dir = scratch("bags-damaged");
    let sources = independent_bags(&dir);
    let mut errors = 0;
    for src in sources.iter().filter(|p| p.is_file()) {
        let bytes = std::fs::read(src).unwrap();
        let name = src.file_name().unwrap().to_str().unwrap();
        let mut cases: Vec<(String, Vec<u8>)> = Vec::new();
        for k in 1..40u64 {
            let cut = (bytes.len() as u64 * k / 40) as usize;
            cases.push((format!("cut at {cut}"), bytes[..cut].to_vec()));
        }
        let mut rng = 0x9E37_79B9_7F4A_7C15u64;
        for i in 0..40 {
            rng ^= rng << 13;
            rng ^= rng >> 7;
            rng ^= rng << 17;
            let at = (rng % bytes.len() as u64) as usize;
            let mut b = bytes.clone();
            b[at] ^= 0x5A;
            cases.push((format!("byte {at} flipped ({i})"), b));
        }
        for (what, b) in cases {
            let path = dir.join(format!("damaged-{name}"));
            std::fs::write(&path, &b).unwrap();
            let r = read_through(&path);
            match r {
                Err(_) => panic!("{name}, {what}: panicked"),
                Ok(Err(e)) => {
                    errors += 1;
                    let s = e.to_string();
                    assert!(s.contains(path.to_str().unwrap()), "{name}, {what}: {s}");
                    assert!(!s.contains('\n'), "{name}, {what}: {s}");
                }
                Ok(Ok(())) => {}
            }
        }
    }
    assert!(errors > 100, "{errors} errors");

    // The real .db3 cut short: SQLite's own error, naming the file. Pages zeroed: an error
    // naming the file, or a read of what is left (a zeroed page of message data is packets the
    // decoder counts as bad); never a panic.
    let db3 = real(VLP16_BAG).join("1673400471837873222_0.db3");
    let bytes = std::fs::read(&db3).unwrap();
    let path = dir.join("damaged.db3");
    for page in 1..bytes.len() / 4096 {
        let mut b = bytes.clone();
        b[page * 4096..(page + 1) * 4096].fill(0);
        std::fs::write(&path, &b).unwrap();
        let r = read_through(&path);
        match r {
            Err(_) => panic!("page {page} zeroed: panicked"),
            Ok(Err(e)) => assert!(e.to_string().contains("damaged.db3"), "page {page}: {e}"),
            Ok(Ok(())) => {}
        }
    }
    for (what, b) in [
        ("cut at 100", bytes[..100].to_vec()),
        ("cut at half", bytes[..bytes.len() / 2].to_vec()),
    ] {
        std::fs::write(&path, &b).unwrap();
        let r = read_through(&path);
        let e = r.unwrap_or_else(|_| panic!("{what}: panicked")).err();
        let e = e
            .unwrap_or_else(|| panic!("{what}: read as sound"))
            .to_string();
        assert!(
            e.contains("damaged.db3") && !e.contains('\n'),
            "{what}: {e}"
        );
    }

    // A chunk's CRC: the zstd MCAP with one byte of its first chunk's CRC changed.
    let mut b = std::fs::read(dir.join("mcap-zstd.mcap")).unwrap();
    let chunk = b.windows(1).position(|w| w[0] == 0x06).unwrap();
    // opcode, length, start, end, uncompressed size, then the CRC.
    b[chunk + 1 + 8 + 24] ^= 1;
    let path = dir.join("bad-crc.mcap");
    std::fs::write(&path, &b).unwrap();
    let e = SweepReader::open(&path, &Options::default())
        .err()
        .unwrap()
        .to_string();
    assert!(
        e.contains("bad-crc.mcap")
            && e.contains(&format!("chunk at byte offset {chunk}"))
            && e.contains("CRC"),
        "{e}"
    );

    // A CDR sequence length past the message's end: the first scan's packet count, in a bag
    // without chunks (no CRC over the messages).
    let loose = dir.join("mcap-loose.mcap");
    let mut bag = lidarfuse::bags::BagReader::open(&loose).unwrap();
    let m = bag.next_message().unwrap().unwrap();
    let lidarfuse::bags::Place::File(record) = m.place else {
        panic!("{:?}", m.place)
    };
    let data = record as usize + 9 + 22;
    let frame_len = u32::from_le_bytes(m.data[12..16].try_into().unwrap()) as usize;
    let count = data + 4 + (12 + frame_len).next_multiple_of(4);
    let mut b = std::fs::read(&loose).unwrap();
    assert_eq!(&b[count..count + 4], &151u32.to_le_bytes());
    b[count..count + 4].copy_from_slice(&100_000u32.to_le_bytes());
    let path = dir.join("cdr-past-the-end.mcap");
    std::fs::write(&path, &b).unwrap();
    let e = SweepReader::open(&path, &Options::default())
        .err()
        .unwrap()
        .to_string();
    assert!(
        e.contains("cdr-past-the-end.mcap")
            && e.contains(&format!(
                "message 0 on /velodyne_packets (byte offset {record})"
            ))
            && e.contains("a sequence of 100000 elements at byte"),
        "{e}"
    );

    // A wrong schema: the topic declared as NebulaPackets, whose variable-length packets then
    // claim lengths past the message's end.
    let b = std::fs::read(dir.join("mcap-loose.mcap")).unwrap();
    let from = b"velodyne_msgs/msg/VelodyneScan";
    let to = b"nebula_msgs/msg/NebulaPackets\0";
    let at = b.windows(from.len()).position(|w| w == from).unwrap();
    let mut b = b.clone();
    b[at..at + from.len()].copy_from_slice(to);
    // Keep the name's length: the padded NUL makes it a different, unknown type name.
    let path = dir.join("wrong-schema.mcap");
    std::fs::write(&path, &b).unwrap();
    let e = SweepReader::open(&path, &Options::default())
        .err()
        .unwrap()
        .to_string();
    assert!(
        e.contains("wrong-schema.mcap") && e.contains("no topic of Velodyne packets"),
        "{e}"
    );
}

/// A simulated drive written as pcap and as MCAP processes to the same LAS bytes: with the same
/// NMEA log, and with the recording's own NMEA topic (no --gnss). Its NavSatFix topic gives the
/// log's fixes: the same times, positions and sigmas, RTK fixed where the log says 4.
#[test]
fn simulated_mcap_processes_as_its_pcap() {
    let dir = scratch("bags-sim");
    let (pcap, mcap) = (dir.join("pcap"), dir.join("mcap"));
    for (d, format) in [(&pcap, "pcap"), (&mcap, "mcap")] {
        let o = lidarfuse(&[
            "simulate",
            "--duration",
            "8",
            "--format",
            format,
            "-o",
            d.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", text(&o.stderr));
    }
    let run = |args: &[&str]| {
        let o = lidarfuse(args);
        assert!(o.status.success(), "{args:?}: {}", text(&o.stderr));
    };
    let s = |p: PathBuf| p.to_str().unwrap().to_string();
    let (cap_p, cap_m, nmea) = (
        s(pcap.join("capture.pcap")),
        s(mcap.join("capture.mcap")),
        s(pcap.join("rtk.nmea")),
    );
    let (a, b, c) = (
        s(dir.join("a.las")),
        s(dir.join("b.las")),
        s(dir.join("c.las")),
    );
    run(&["process", &cap_p, "--gnss", &nmea, "-o", &a, "-q"]);
    run(&["process", &cap_m, "--gnss", &nmea, "-o", &b, "-q"]);
    run(&["process", &cap_m, "-o", &c, "-q"]);
    let las = |p: &str| std::fs::read(p).unwrap();
    assert!(las(&a) == las(&b), "pcap and MCAP with one NMEA log differ");
    // The simulated sensor is GPS-synchronised: the hour of the stamps, not their time.
    let r = SweepReader::open(Path::new(&cap_m), &Options::default()).unwrap();
    assert_eq!(r.time_source(), TimeSource::CaptureHour);
    assert!(
        las(&a) == las(&c),
        "the MCAP's own NMEA topic differs from the log"
    );

    let read = |path: &str, topic: Option<&str>| {
        let opts = lidarfuse::gnss::ReadOptions {
            topic: topic.map(str::to_string),
            ..Default::default()
        };
        lidarfuse::gnss::read_log(Path::new(path), &opts).unwrap()
    };
    let log = read(&nmea, None);
    let fix = read(&cap_m, Some("/fix"));
    assert_eq!(fix.report.format, Some(lidarfuse::gnss::Format::Bag));
    assert_eq!(fix.fixes.len(), log.fixes.len());
    for (f, l) in fix.fixes.iter().zip(&log.fixes) {
        assert_eq!(f.time, l.time);
        assert!(
            (f.position.lat_deg - l.position.lat_deg).abs() < 1e-8,
            "{f:?} {l:?}"
        );
        assert!((f.position.lon_deg - l.position.lon_deg).abs() < 1e-8);
        // GGA altitude has 4 decimals (and the geoid separation 4 more).
        assert!((f.position.height_m - l.position.height_m).abs() < 2e-4);
        assert!(
            (f.sigma.east_m - l.sigma.east_m).abs() <= 5e-5,
            "{:?} {:?}",
            f.sigma,
            l.sigma
        );
        assert_eq!(
            f.quality == lidarfuse::gnss::FixQuality::RtkFixed,
            l.quality == lidarfuse::gnss::FixQuality::RtkFixed
        );
    }
    // The NavSatFix topic runs the whole flow too.
    let d = s(dir.join("d.las"));
    run(&["process", &cap_m, "--gnss-topic", "/fix", "-o", &d, "-q"]);
    // A pcap holds no GNSS topic: --gnss is needed.
    let o = lidarfuse(&["process", &cap_p, "-o", &d]);
    assert!(!o.status.success());
    assert!(
        text(&o.stderr).contains("--gnss FILE"),
        "{}",
        text(&o.stderr)
    );
}
