//! GNSS throughput on one thread: the Kalman filter plus RTS smoother (fixes per second), and
//! `Trajectory` queries (per second) at the rate per-point georeferencing asks for them.
//!
//! Input: generated here, seeded: a car circling at 10 m/s for an hour, fixes at 10 Hz from an
//! RTK receiver (2 cm) and a phone at 1 Hz (2 m), 39 600 fixes in all.

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use lidarfuse::gnss::{
    estimate, CrsChoice, Dynamics, EnuFrame, EstimateOptions, Fix, FixQuality, Geodetic,
    MotionModel, Sigma, SigmaOrigin,
};
use lidarfuse::timebase::GpsTime;

const T0_NS: i64 = 1_255_000_000_000_000_000;

/// A small seeded uniform generator (xorshift64*).
struct Rng(u64);

impl Rng {
    fn noise(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let u = (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64;
        // Sum of uniforms would be closer to normal; for timing a uniform is enough.
        2.0 * u - 1.0
    }
}

fn fixes(rate_hz: f64, seconds: f64, sigma: f64, source: u16, seed: u64) -> Vec<Fix> {
    let frame = EnuFrame::new(Geodetic {
        lat_deg: 47.4979,
        lon_deg: 19.0402,
        height_m: 120.0,
    });
    let mut rng = Rng(seed);
    let n = (seconds * rate_hz) as i64;
    (0..n)
        .map(|i| {
            let t = i as f64 / rate_hz;
            // A 500 m radius circle at 10 m/s.
            let a = t * 10.0 / 500.0;
            let p = [
                500.0 * a.sin() + sigma * rng.noise(),
                500.0 * (1.0 - a.cos()) + sigma * rng.noise(),
                sigma * rng.noise(),
            ];
            let sigma = Sigma {
                east_m: sigma,
                north_m: sigma,
                up_m: 2.0 * sigma,
                origin: SigmaOrigin::Receiver,
            };
            let time = GpsTime::from_nanos(T0_NS + (t * 1e9) as i64);
            Fix::new(
                time,
                frame.to_geodetic(p),
                FixQuality::RtkFixed,
                sigma,
                source,
                0,
            )
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let sources = vec![
        fixes(10.0, 3600.0, 0.02, 0, 1),
        fixes(1.0, 3600.0, 2.0, 1, 2),
    ];
    let n_fixes: usize = sources.iter().map(Vec::len).sum();
    let opts = EstimateOptions {
        crs: CrsChoice::Utm,
        motion: MotionModel::CAR,
        ..Default::default()
    };

    let mut g = c.benchmark_group("gnss");
    g.sample_size(10);
    g.throughput(Throughput::Elements(n_fixes as u64));
    g.bench_function("filter_smoother_utm_fixes", |b| {
        b.iter(|| estimate(&sources, &opts).unwrap().0.len())
    });
    g.finish();

    let (traj, _) = estimate(&sources, &opts).unwrap();
    // One query per VLP-16 firing sequence (55.296 µs) over ten minutes of the drive.
    let step_ns: i64 = 55_296;
    let queries = (600_000_000_000 / step_ns) as u64;
    let mut g = c.benchmark_group("trajectory");
    g.throughput(Throughput::Elements(queries));
    g.sample_size(10);
    g.bench_function("cursor_increasing_queries", |b| {
        b.iter(|| {
            let mut cur = traj.cursor();
            let mut acc = 0.0;
            for i in 0..queries as i64 {
                let s = cur
                    .at(traj.start().add_nanos(1_000_000_000 + i * step_ns))
                    .unwrap();
                acc += s.position_m[0] + s.heading_rad;
            }
            acc
        })
    });
    // The same queries on a constant-acceleration trajectory (quintic interpolation).
    let ca_opts = EstimateOptions {
        motion: MotionModel::CAR.with_dynamics(Dynamics::ConstantAcceleration),
        ..opts.clone()
    };
    let (ca, _) = estimate(&sources, &ca_opts).unwrap();
    g.bench_function("cursor_increasing_queries_constant_acceleration", |b| {
        b.iter(|| {
            let mut cur = ca.cursor();
            let mut acc = 0.0;
            for i in 0..queries as i64 {
                let s = cur
                    .at(ca.start().add_nanos(1_000_000_000 + i * step_ns))
                    .unwrap();
                acc += s.position_m[0] + s.heading_rad;
            }
            acc
        })
    });
    // Random order: each query searches.
    let mut rng = Rng(7);
    let span = (traj.end().as_nanos() - traj.start().as_nanos()) as f64;
    let random: Vec<GpsTime> = (0..1_000_000)
        .map(|_| {
            traj.start()
                .add_nanos(((rng.noise() * 0.5 + 0.5) * span) as i64)
        })
        .collect();
    g.throughput(Throughput::Elements(random.len() as u64));
    g.bench_function("at_random_queries", |b| {
        b.iter(|| {
            random
                .iter()
                .map(|&t| traj.at(t).unwrap().position_m[1])
                .sum::<f64>()
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
