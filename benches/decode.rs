//! Decoder throughput on one thread, in points per second: the packet decoder alone, a whole
//! capture from memory, a whole capture from a file (page cache warm), and the same packets
//! from an MCAP recording (VelodyneScan messages of 76 packets, zstd chunks, as `ros2 bag
//! record` writes them) against the pcap file, and that recording's messages alone (the
//! `bags` layer; scripts/bag-peer.py times the `mcap` and `rosbags` Python readers over the
//! same file, kept in `target/tmp/bench-data/decode-bench.mcap`).
//!
//! Input: the real VeloView VLP-16 capture in `../shared/data/real/vlp16-veloview-test/`
//! (1902 data packets, 700 022 points), or the capture named by `LIDARFUSE_BENCH_CAPTURE`.
//! That file is 2.5 s long, so the first look (model, timing, clock) reads all of it a second
//! time: the `drive` group compares a 30 s simulated drive written by `simulate` as pcap and
//! as MCAP, where the first look reads 2.7 s of it.

use std::path::PathBuf;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use lidarfuse::timebase::GpsTime;
use lidarfuse::vlp16::capture::PacketReader;
use lidarfuse::vlp16::raw::DataPacket;
use lidarfuse::vlp16::{Calibration, Geometry, Model, Options, SensorFrame, SweepReader};

fn capture() -> PathBuf {
    std::env::var_os("LIDARFUSE_BENCH_CAPTURE")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(
                "../../../shared/data/real/vlp16-veloview-test/vlp-16-test-90deg-1-50-frames.pcap",
            )
        })
}

fn decode_all(mut r: SweepReader<'_>) -> u64 {
    let mut n = 0;
    while let Some(f) = r.next_sweep().unwrap() {
        n += f.points.len() as u64;
    }
    n
}

fn bench(c: &mut Criterion) {
    let path = capture();
    let bytes = std::fs::read(&path).expect("benchmark capture");
    let options = Options::default();
    let points = decode_all(SweepReader::from_slice(&path, &bytes, &options).unwrap());

    // The payloads of every data packet, decoded with the VLP-16 factory calibration.
    let mut payloads: Vec<Vec<u8>> = Vec::new();
    let mut reader = PacketReader::from_slice(&path, &bytes).unwrap();
    while let Some(d) = reader.next_datagram().unwrap() {
        if d.dst_port == 2368 && DataPacket::new(d.payload).is_ok() {
            payloads.push(d.payload.to_vec());
        }
    }
    let geometry = Geometry::new(&Calibration::factory(Model::Vlp16), SensorFrame::Velodyne);
    let (mut out, mut starts, mut last) = (Vec::with_capacity(400), [0usize; 12], [None; 12]);
    let t0 = GpsTime::from_nanos(0);
    // Every packet decoded into one reused buffer; the points decoded.
    let mut decode_packets = || {
        let mut n = 0u64;
        for p in &payloads {
            out.clear();
            let packet = DataPacket::new(p).unwrap();
            geometry.decode(
                &packet,
                t0,
                None,
                &mut out,
                &mut starts,
                &mut last,
                &mut |_| true,
            );
            n += out.len() as u64;
        }
        n
    };
    let packet_points = decode_packets();

    let mut g = c.benchmark_group("decode");
    g.sample_size(30);
    g.throughput(Throughput::Elements(packet_points));
    g.bench_function("packets_from_memory", |b| b.iter(&mut decode_packets));
    g.throughput(Throughput::Elements(points));
    g.bench_function("capture_from_memory", |b| {
        b.iter(|| decode_all(SweepReader::from_slice(&path, &bytes, &options).unwrap()))
    });
    g.bench_function("capture_from_file", |b| {
        b.iter(|| decode_all(SweepReader::open(&path, &options).unwrap()))
    });
    // Kept for the peers' run (scripts/bag-peer.py).
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("bench-data");
    std::fs::create_dir_all(&dir).unwrap();
    let mcap = dir.join("decode-bench.mcap");
    write_mcap(&path, &bytes, &mcap);
    assert_eq!(
        decode_all(SweepReader::open(&mcap, &options).unwrap()),
        points
    );
    g.bench_function("mcap_from_file", |b| {
        b.iter(|| decode_all(SweepReader::open(&mcap, &options).unwrap()))
    });
    // The message layer alone: every message of the recording, bytes lent, nothing decoded.
    g.throughput(Throughput::Bytes(message_bytes(&mcap)));
    g.bench_function("mcap_messages", |b| b.iter(|| message_bytes(&mcap)));
    g.finish();
}

/// The capture's data packets as an MCAP recording: VelodyneScan messages of 76 packets, each
/// packet stamped with its capture time.
fn write_mcap(path: &std::path::Path, bytes: &[u8], out: &std::path::Path) {
    use lidarfuse::bags::{msg, BagWriter, Encoding, Kind};
    let mut w =
        BagWriter::new(std::io::BufWriter::new(std::fs::File::create(out).unwrap())).unwrap();
    let topic = w.topic("/velodyne_packets", Kind::VelodyneScan).unwrap();
    let mut reader = PacketReader::from_slice(path, bytes).unwrap();
    let mut scan: Vec<(i64, Vec<u8>)> = Vec::new();
    let flush = |w: &mut BagWriter<_>, scan: &mut Vec<(i64, Vec<u8>)>| {
        if let Some(&(t, _)) = scan.last() {
            let packets: Vec<(i64, &[u8])> = scan.iter().map(|(t, p)| (*t, &p[..])).collect();
            let m = msg::encode_packets(
                msg::Kind::VelodyneScan,
                Encoding::Cdr,
                t,
                "velodyne",
                &packets,
            );
            w.write(topic, lidarfuse::timebase::UtcTime::from_nanos(t), &m)
                .unwrap();
            scan.clear();
        }
    };
    while let Some(d) = reader.next_datagram().unwrap() {
        if d.dst_port == 2368 && d.payload.len() == 1206 {
            scan.push((d.capture_time.unwrap().as_nanos(), d.payload.to_vec()));
            if scan.len() == 76 {
                flush(&mut w, &mut scan);
            }
        }
    }
    flush(&mut w, &mut scan);
    w.finish().unwrap();
}

/// A 30 s simulated drive as pcap and as MCAP, decoded from the files.
fn drive(c: &mut Criterion) {
    use lidarfuse::sim;
    let root = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("bench-data");
    let mut files = Vec::new();
    for (name, format) in [
        ("drive-pcap", sim::CaptureFormat::Pcap),
        ("drive-mcap", sim::CaptureFormat::Mcap),
    ] {
        let dir = root.join(name);
        let mut path = sim::default_path();
        path.duration_s = Some(30.0);
        let mut cfg = sim::SimConfig::default();
        cfg.capture.format = format;
        sim::simulate(sim::default_scene(), path, &cfg, &dir, &|_| {}).unwrap();
        let file = if name == "drive-pcap" {
            "capture.pcap"
        } else {
            "capture.mcap"
        };
        files.push(dir.join(file));
    }
    let options = Options::default();
    let points = decode_all(SweepReader::open(&files[0], &options).unwrap());
    assert_eq!(
        decode_all(SweepReader::open(&files[1], &options).unwrap()),
        points
    );
    let mut g = c.benchmark_group("drive");
    g.sample_size(10);
    g.throughput(Throughput::Elements(points));
    g.bench_function("pcap_from_file", |b| {
        b.iter(|| decode_all(SweepReader::open(&files[0], &options).unwrap()))
    });
    g.bench_function("mcap_from_file", |b| {
        b.iter(|| decode_all(SweepReader::open(&files[1], &options).unwrap()))
    });
    let bytes = message_bytes(&files[1]);
    g.throughput(Throughput::Bytes(bytes));
    g.bench_function("mcap_messages", |b| b.iter(|| message_bytes(&files[1])));
    g.finish();
}

/// Reads every message of a recording (bytes lent, nothing decoded): its message bytes.
fn message_bytes(path: &std::path::Path) -> u64 {
    let mut bag = lidarfuse::bags::BagReader::open(path).unwrap();
    let mut n = 0u64;
    while let Some(m) = bag.next_message().unwrap() {
        n += m.data.len() as u64;
    }
    n
}

criterion_group!(benches, bench, drive);
criterion_main!(benches);
