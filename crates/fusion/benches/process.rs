//! The pipeline's hot path on one thread: placing a sweep (per-point poses from the trajectory,
//! track attitude and ground levelling, transform) and encoding its LAS records; the ground
//! levelling alone; the sensor-frame point tests (crop and range) per point; and registering
//! a sweep against the local map of the sweeps before it (the first pass's LiDAR odometry);
//! writing the placed points as LAZ and as COPC (octree built and compressed on all cores),
//! to the temporary directory.
//! Input: 2 s of the default simulated walk (walking, 20 sweeps), decoded, and its RTK
//! trajectory.

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use lidarfuse_fusion::internals::{
    ground_tilt, register, Encoded, Encoder, LevelOptions, LocalMap, Placer, PoseOptions,
};
use lidarfuse_fusion::stages::crop::Crop;
use lidarfuse_fusion::stages::range::Range;
use lidarfuse_fusion::stages::{PerPoint, PointTest, Stage};
use lidarfuse_fusion::writer::{LasOptions, LasWriter, OutPoint};

fn bench(c: &mut Criterion) {
    let dir = std::env::temp_dir().join("lidarfuse-bench-process");
    let _ = std::fs::remove_dir_all(&dir);
    let mut path = sim::default_path();
    path.duration_s = Some(22.0);
    sim::simulate(
        sim::default_scene(),
        path,
        &sim::SimConfig::default(),
        &dir,
        &|_| {},
    )
    .unwrap();
    let fixes = gnss::read_log(&dir.join("rtk.nmea"), &Default::default())
        .unwrap()
        .fixes;
    let (traj, _) = gnss::estimate(&[fixes], &Default::default()).unwrap();
    let mut reader =
        vlp16::SweepReader::open(&dir.join("capture.pcap"), &Default::default()).unwrap();
    let mut sweeps = Vec::new();
    while let Some(f) = reader.next_sweep().unwrap() {
        // Sweeps 20 s into the walk (moving at 1.2 m/s).
        if f.index >= 200 && f.index < 220 {
            sweeps.push(f);
        }
    }
    let points: u64 = sweeps.iter().map(|f| f.points.len() as u64).sum();
    let vertical = vlp16::Model::Vlp16.vertical_deg().to_vec();
    let placer = Placer::new(&traj, &PoseOptions::default(), &vertical, None);
    let encoder = Encoder::new(traj.knot_samples().next().unwrap().position_m);
    let mut g = c.benchmark_group("process");
    g.sample_size(10);
    g.throughput(Throughput::Elements(points));
    g.bench_function("place_and_encode", |b| {
        b.iter(|| {
            sweeps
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
            sweeps
                .iter()
                .filter_map(|f| ground_tilt(&f.points, &r, &LevelOptions::default()))
                .count()
        })
    });
    g.bench_function("sensor_tests", |b| {
        // The default crop (the cart's pushers) and range tests on each point, as the decoder
        // runs them before storing it (the pipeline's sweep source).
        let tests = [
            PerPoint(
                Crop::new(
                    &Default::default(),
                    &lidarfuse_fusion::stages::Anchor::at([0.0; 3]),
                )
                .unwrap(),
            )
            .point_test()
            .unwrap(),
            PerPoint(Range::new(&Default::default()).unwrap())
                .point_test()
                .unwrap(),
        ];
        b.iter(|| {
            sweeps
                .iter()
                .flat_map(|f| &f.points)
                .filter(|p| PointTest::first_failed(&tests, p).is_none())
                .count()
        })
    });
    // As the first pass does for every sweep: the last of the 20, placed with the GNSS poses
    // and thinned to one point per 0.5 m cube, registered on a map of the 19 before.
    use nalgebra::Vector3;
    let placed: Vec<(Vec<Vector3<f64>>, Vector3<f64>)> = sweeps
        .iter()
        .map(|f| {
            let p = placer.place(f);
            let points = p.points.iter().map(|q| Vector3::from(q.xyz_m)).collect();
            (points, Vector3::from(p.origin_m.unwrap()))
        })
        .collect();
    let (last, before) = placed.split_last().unwrap();
    let mut map = LocalMap::new(before[0].1.into());
    for (points, sensor) in before {
        map.insert(points, (*sensor).into());
    }
    let mut seen = std::collections::HashSet::new();
    let sweep: Vec<Vector3<f64>> = last
        .0
        .iter()
        .filter(|p| seen.insert(p.map(|c| (c / 0.5).floor() as i64)))
        .copied()
        .collect();
    g.throughput(Throughput::Elements(sweep.len() as u64));
    g.bench_function("register_sweep", |b| {
        b.iter(|| register(&map, &sweep, last.1).unwrap())
    });
    g.finish();

    let mut placed: Vec<OutPoint> = Vec::new();
    for f in &sweeps {
        placer.place_each(f, |p| placed.push(*p));
    }
    let opts = LasOptions {
        wkt: "LOCAL_CS[\"bench\"]".into(),
        offset_m: encoder.offset_m(),
        file_source_id: 1,
        system_identifier: "bench".into(),
        intensity: Default::default(),
        vlrs: Vec::new(),
    };
    let mut g = c.benchmark_group("write");
    g.sample_size(10);
    g.throughput(Throughput::Elements(placed.len() as u64));
    for name in ["cloud.laz", "cloud.copc.laz"] {
        let path = dir.join(name);
        g.bench_function(name, |b| {
            b.iter(|| {
                let mut w = LasWriter::create(&path, &opts).unwrap();
                for p in &placed {
                    w.write(p).unwrap();
                }
                w.finish().unwrap().points
            })
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
