//! The pipeline's hot path on one thread: placing a sweep (per-point poses from the trajectory,
//! track attitude and ground levelling, transform) and encoding its LAS records; the ground
//! levelling alone; the sensor-frame point tests (crop and range) per point; and an odometry
//! keyframe. Input: 2 s of the default simulated walk (walking, 20 sweeps), decoded, and
//! its RTK trajectory.

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use lidarfuse::fusion::level::{ground_tilt, LevelOptions};
use lidarfuse::fusion::odometry::Keyframe;
use lidarfuse::fusion::place::{Placer, PoseOptions};
use lidarfuse::fusion::stages::crop::Crop;
use lidarfuse::fusion::stages::range::Range;
use lidarfuse::fusion::stages::PointTest;
use lidarfuse::fusion::writer::{Encoded, Encoder};
use lidarfuse::{gnss, sim, vlp16};

fn bench(c: &mut Criterion) {
    let dir = std::env::temp_dir().join("lidarfuse-bench-process");
    let _ = std::fs::remove_dir_all(&dir);
    let mut path = sim::default_path();
    path.duration_s = Some(22.0);
    sim::simulate(sim::default_scene(), path, &sim::SimConfig::default(), &dir).unwrap();
    let fixes = gnss::read_log(&dir.join("rtk.nmea"), &Default::default())
        .unwrap()
        .fixes;
    let (traj, _) = gnss::estimate(&[fixes], &Default::default()).unwrap();
    let mut reader =
        vlp16::FrameReader::open(&dir.join("capture.pcap"), &Default::default()).unwrap();
    let mut frames = Vec::new();
    while let Some(f) = reader.next_frame().unwrap() {
        // Sweeps 20 s into the walk (moving at 1.2 m/s).
        if f.index >= 200 && f.index < 220 {
            frames.push(f);
        }
    }
    let points: u64 = frames.iter().map(|f| f.points.len() as u64).sum();
    let vertical = vlp16::Model::Vlp16.vertical_deg().to_vec();
    let placer = Placer::new(
        &traj,
        &PoseOptions::default(),
        &vertical,
        lidarfuse::fusion::Odometry::None,
    );
    let encoder = Encoder::new(traj.knot_samples().next().unwrap().position_m);
    let mut g = c.benchmark_group("process");
    g.sample_size(10);
    g.throughput(Throughput::Elements(points));
    g.bench_function("place_and_encode", |b| {
        b.iter(|| {
            frames
                .iter()
                .map(|f| {
                    // As the pipeline does without cloud stages: records as points are placed.
                    let mut records = Encoded::with_capacity(f.points.len());
                    placer.place_each(f, |p| encoder.push(p, &mut records).unwrap());
                    records.len()
                })
                .sum::<usize>()
        })
    });
    g.bench_function("ground_tilt", |b| {
        let r = nalgebra::Rotation3::identity();
        b.iter(|| {
            frames
                .iter()
                .filter_map(|f| ground_tilt(&f.points, &r, &LevelOptions::default()))
                .count()
        })
    });
    g.bench_function("sensor_tests", |b| {
        // The default crop (the cart's pushers) and range tests on each point, as the decoder
        // runs them before storing it (`fusion::source`).
        let tests = [
            PointTest::Crop(Crop::new(&Default::default()).unwrap()),
            PointTest::Range(Range::new(&Default::default()).unwrap()),
        ];
        b.iter(|| {
            frames
                .iter()
                .flat_map(|f| &f.points)
                .filter(|p| PointTest::first_failed(&tests, p).is_none())
                .count()
        })
    });
    g.bench_function("keyframe", |b| {
        // As the first pass does for each sweep inside an RTK gap: its ground fit, then the
        // odometry's matching points.
        let r = nalgebra::Rotation3::identity();
        let tilts: Vec<_> = frames
            .iter()
            .map(|f| ground_tilt(&f.points, &r, &LevelOptions::default()).unwrap())
            .collect();
        b.iter(|| {
            for (f, t) in frames.iter().zip(&tilts) {
                std::hint::black_box(Keyframe::new(&f.points, &r, t));
            }
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
