//! Helpers shared by the unit tests.

use gnss::{CrsChoice, EnuFrame, EstimateOptions, Fix, FixQuality, Geodetic, Sigma, Trajectory};
use timebase::GpsTime;

/// A trajectory through noise-free 1 Hz RTK fixes of `path(t)` (ENU metres), `n` seconds.
pub fn trajectory(n: i64, path: impl Fn(f64) -> [f64; 3]) -> Trajectory {
    trajectory_with_up_sigma(n, path, 0.02)
}

/// [`trajectory`] with fixes whose up sigma is `up_m` (RTK float is decimetres).
pub fn trajectory_with_up_sigma(n: i64, path: impl Fn(f64) -> [f64; 3], up_m: f64) -> Trajectory {
    trajectory_with(n, path, up_m, gnss::MotionModel::CART)
}

/// [`trajectory`] of a car (the GNSS filter's car motion model).
pub fn car_trajectory(n: i64, path: impl Fn(f64) -> [f64; 3]) -> Trajectory {
    trajectory_with(n, path, 0.02, gnss::MotionModel::CAR)
}

/// A walk north at 1 m/s for `n` seconds: RTK fixed (1 cm, 2 cm up) for the first `rtk_s`
/// seconds, a phone (3 m, 6 m up; its error a slowly varying bias) throughout, both at 1 Hz
/// and noise-free.
pub fn rtk_then_phone(n: i64, rtk_s: i64) -> Trajectory {
    let north = |i: i64| [0.0, i as f64, 0.0];
    let rtk: Vec<Fix> = (0..rtk_s)
        .map(|i| fix(i, north(i), FixQuality::RtkFixed, [0.01, 0.02], 0))
        .collect();
    let phone: Vec<Fix> = (0..=n)
        .map(|i| fix(i, north(i), FixQuality::Single, [3.0, 6.0], 1))
        .collect();
    let opts = EstimateOptions {
        crs: CrsChoice::Enu,
        ..Default::default()
    };
    gnss::estimate(&[rtk, phone], &opts).unwrap().0
}

/// [`trajectory`] with fixes whose up sigma is `up_m`, filtered with `motion`.
fn trajectory_with(
    n: i64,
    path: impl Fn(f64) -> [f64; 3],
    up_m: f64,
    motion: gnss::MotionModel,
) -> Trajectory {
    let fixes: Vec<Fix> = (0..=n)
        .map(|i| fix(i, path(i as f64), FixQuality::RtkFixed, [0.01, up_m], 0))
        .collect();
    let opts = EstimateOptions {
        crs: CrsChoice::Enu,
        motion,
        ..Default::default()
    };
    gnss::estimate(&[fixes], &opts).unwrap().0
}

/// A fix of `source` at second `i` of the test drives at `enu_m` (ENU metres about 47.5 N,
/// 19 E), with horizontal and vertical sigmas `sigma_m` (metres).
pub fn fix(i: i64, enu_m: [f64; 3], quality: FixQuality, sigma_m: [f64; 2], source: u16) -> Fix {
    let frame = EnuFrame::new(Geodetic {
        lat_deg: 47.5,
        lon_deg: 19.0,
        height_m: 100.0,
    });
    let sigma = Sigma {
        east_m: sigma_m[0],
        north_m: sigma_m[0],
        up_m: sigma_m[1],
        origin: gnss::SigmaOrigin::Receiver,
    };
    let time = GpsTime::from_nanos(1_300_000_000_000_000_000 + i * 1_000_000_000);
    Fix::new(
        time,
        frame.to_geodetic(enu_m),
        quality,
        sigma,
        source,
        i as u64 + 1,
    )
}

/// `n` values spread over magnitudes from 1 to 10^(`decades` - 1), both signs, from a seeded
/// xorshift: inputs for checking a fast numeric path against the standard one.
pub fn spread(seed: u64, n: usize, decades: u64) -> Vec<f64> {
    let mut x = seed;
    (0..n)
        .map(|_| {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            let mag = 10f64.powi((x % decades) as i32);
            ((x >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * mag
        })
        .collect()
}

/// A street 40 m long (y from -20 to 20 m, metres) as one sweep sees it, with the sensor's
/// height 1.8 m above the ground: a wall at x = -6 m with door recesses every 8 m (their sides
/// pin the length), the ground, and a hedge at x = 6 m whose leaves scatter the points over
/// 12 cm. Each `seed` draws its own scatter, as each sweep would.
pub fn street(seed: u64) -> Vec<[f64; 3]> {
    let mut rng = seed;
    let mut uniform = || {
        rng ^= rng << 13;
        rng ^= rng >> 7;
        rng ^= rng << 17;
        (rng >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    let mut street = Vec::new();
    // In firing order, as a sweep would give them: a wall, the ground, the hedge.
    for i in 0..400 {
        let y = -20.0 + 0.1 * i as f64;
        for j in 0..30 {
            street.push([-6.0 + 0.02 * uniform(), y, -1.8 + 0.12 * j as f64]);
        }
        for k in 0..50 {
            street.push([-5.8 + 0.24 * k as f64, y, -1.8 + 0.02 * uniform()]);
        }
    }
    for i in 0..400 {
        let y = -20.0 + 0.1 * i as f64;
        for j in 0..30 {
            let z = -1.8 + 0.12 * j as f64;
            street.push([6.0 + 0.12 * uniform(), y + 0.1 * uniform(), z]);
        }
    }
    for j in 0..30 {
        for k in 0..20 {
            let (x, z) = (-6.3 + 0.015 * k as f64, -1.8 + 0.12 * j as f64);
            for y0 in [-16.0, -8.0, 0.0, 8.0, 16.0] {
                street.push([x, y0 + 0.02 * uniform(), z]);
                street.push([x, y0 + 0.4 + 0.02 * uniform(), z]);
            }
        }
    }
    street
}

/// Delays the pipeline's threads take at each hand-over, microseconds, so that a test can
/// make one of them far slower than the rest and see that the bytes do not change: each
/// decoder's (both passes') per batch or chunk handed over, the write thread's per chunk.
pub mod pace {
    use std::sync::atomic::{AtomicU64, Ordering};

    /// The decoders' delay per hand-over, microseconds.
    pub static DECODE_US: AtomicU64 = AtomicU64::new(0);
    /// The write thread's delay per chunk, microseconds.
    pub static WRITE_US: AtomicU64 = AtomicU64::new(0);

    /// Sleeps as long as `delay` says.
    pub fn wait(delay: &AtomicU64) {
        let us = delay.load(Ordering::Relaxed);
        if us > 0 {
            std::thread::sleep(std::time::Duration::from_micros(us));
        }
    }
}
