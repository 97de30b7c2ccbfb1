//! Simulator and evaluator throughput on one thread: VLP-16 data packets generated (each 384
//! rays cast into the default scene, poses at exact firing times), and points scored against
//! the scene (nearest-surface distance, histogram, coverage cells), from memory and from a LAS
//! file in UTM (inverse projection included).

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use lidarfuse::fusion::{LasOptions, LasWriter, OutPoint};
use lidarfuse::gnss::{Crs, EnuFrame};
use lidarfuse::sim::{self, Lidar, LidarOptions, Mount, Path, Scene, Scorer};

fn bench(c: &mut Criterion) {
    let scene = Scene::new(sim::default_scene()).unwrap();
    let path = Path::new(sim::default_path()).unwrap();
    let mount = Mount::default();
    let lidar = Lidar::new(&scene, &path, &mount, LidarOptions::default(), 1);
    // 1000 packets from 15 s into the drive (walking).
    let first = 11_300u64;
    let mut g = c.benchmark_group("sim");
    g.sample_size(10);
    g.throughput(Throughput::Elements(1000));
    g.bench_function("data_packets", |b| {
        let mut buf = [0u8; 1206];
        b.iter(|| {
            for k in first..first + 1000 {
                lidar.data_packet(k, 0, &mut buf, None);
            }
            buf[100]
        })
    });
    let mut returns = Vec::new();
    let mut buf = [0u8; 1206];
    for k in first..first + 4000 {
        lidar.data_packet(k, 0, &mut buf, Some(&mut returns));
    }
    let points: Vec<[f64; 3]> = returns
        .iter()
        .map(|r| {
            // Half a centimetre off the surface so the distance is not trivially zero.
            [r.world_m[0], r.world_m[1], r.world_m[2] + 0.005]
        })
        .collect();
    g.throughput(Throughput::Elements(points.len() as u64));
    g.bench_function("score_points", |b| {
        b.iter(|| {
            let mut s = Scorer::new(&scene);
            for p in &points {
                s.add(*p);
            }
            s.finish().points
        })
    });
    // The same points as a LAS file in UTM 34N.
    let dir = std::env::temp_dir().join("lidarfuse-bench-sim");
    std::fs::create_dir_all(&dir).unwrap();
    let las_path = dir.join("points.las");
    let utm = Crs::from_epsg(32634).unwrap();
    let frame = EnuFrame::new(scene.file.origin);
    let xyz: Vec<[f64; 3]> = points
        .iter()
        .map(|p| utm.forward(&frame.to_geodetic(*p)).unwrap())
        .collect();
    let opts = LasOptions {
        wkt: utm.wkt(),
        offset_m: xyz[0],
        file_source_id: 0,
        system_identifier: "bench".into(),
        intensity: Default::default(),
        vlrs: Vec::new(),
    };
    let mut w = LasWriter::create(&las_path, &opts).unwrap();
    for p in &xyz {
        w.write(&OutPoint {
            xyz_m: *p,
            return_number: 1,
            number_of_returns: 1,
            ..Default::default()
        })
        .unwrap();
    }
    w.finish().unwrap();
    g.bench_function("score_las_utm", |b| {
        b.iter(|| sim::eval::score_las(&las_path, &scene).unwrap().points)
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
