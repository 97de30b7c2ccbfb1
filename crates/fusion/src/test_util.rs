//! Helpers shared by the unit tests.

use gnss::{CrsChoice, EnuFrame, EstimateOptions, Fix, FixQuality, Geodetic, Sigma, Trajectory};
use timebase::GpsTime;

/// A trajectory through noise-free 1 Hz RTK fixes of `path(t)` (ENU metres), `n` seconds.
pub fn trajectory(n: i64, path: impl Fn(f64) -> [f64; 3]) -> Trajectory {
    trajectory_with_up_sigma(n, path, 0.02)
}

/// [`trajectory`] with fixes whose up sigma is `up_m` (RTK float is decimetres).
pub fn trajectory_with_up_sigma(n: i64, path: impl Fn(f64) -> [f64; 3], up_m: f64) -> Trajectory {
    let frame = EnuFrame::new(Geodetic {
        lat_deg: 47.5,
        lon_deg: 19.0,
        height_m: 100.0,
    });
    let fixes: Vec<Fix> = (0..=n)
        .map(|i| Fix {
            time: GpsTime::from_nanos(1_300_000_000_000_000_000 + i * 1_000_000_000),
            time_base: gnss::TimeBase::Gps,
            position: frame.to_geodetic(path(i as f64)),
            quality: FixQuality::RtkFixed,
            sigma: Sigma {
                east_m: 0.01,
                north_m: 0.01,
                up_m,
                origin: gnss::SigmaOrigin::Receiver,
            },
            dop: Default::default(),
            reported: Default::default(),
            satellites: None,
            speed_mps: None,
            course_deg: None,
            source: 0,
            line: 0,
        })
        .collect();
    let opts = EstimateOptions {
        crs: CrsChoice::Enu,
        ..Default::default()
    };
    gnss::estimate(&[fixes], &opts).unwrap().0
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
