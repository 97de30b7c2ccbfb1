//! The filter and smoother on synthetic fixes with known truth: a cart that stands, walks north
//! at 1.2 m/s, turns 90 degrees right and walks east, logged by an RTK receiver (2 cm) and a
//! phone (metre-level bias plus noise). Seeded, so every run sees the same fixes.

use lidarfuse::gnss::{
    estimate, CrsChoice, EnuFrame, EstimateOptions, Fix, FixQuality, FusionMode, Geodetic, Sigma,
    SigmaOrigin,
};
use lidarfuse::timebase::GpsTime;

use crate::util::Rng;

const ORIGIN: Geodetic = Geodetic {
    lat_deg: 47.4979,
    lon_deg: 19.0402,
    height_m: 120.0,
};
const T0_NS: i64 = 1_255_000_000_000_000_000;
const END_S: f64 = 140.0;

/// The true path in ENU metres at a 1 ms step: stand 10 s, speed up over 2 s to 1.2 m/s north,
/// turn right through 90 degrees during 60..70 s, walk east, climbing 1 m per 100 m.
struct Truth {
    p: Vec<[f64; 3]>,
}

impl Truth {
    fn new() -> Truth {
        let dt = 0.001;
        let mut p = vec![[0.0; 3]];
        let mut pos = [0.0f64; 3];
        for i in 1..=((END_S / dt) as usize) {
            let t = i as f64 * dt;
            let speed = if t < 10.0 {
                0.0
            } else if t < 12.0 {
                0.6 * (t - 10.0)
            } else {
                1.2
            };
            let heading = if t < 60.0 {
                0.0
            } else if t < 70.0 {
                (t - 60.0) / 10.0 * std::f64::consts::FRAC_PI_2
            } else {
                std::f64::consts::FRAC_PI_2
            };
            pos[0] += speed * heading.sin() * dt;
            pos[1] += speed * heading.cos() * dt;
            pos[2] += speed * 0.01 * dt;
            p.push(pos);
        }
        Truth { p }
    }
    fn at(&self, t_s: f64) -> [f64; 3] {
        self.p[((t_s * 1000.0).round() as usize).min(self.p.len() - 1)]
    }
}

fn fix(
    frame: &EnuFrame,
    t_s: f64,
    enu: [f64; 3],
    sigma: [f64; 3],
    quality: FixQuality,
    source: u16,
) -> Fix {
    let sigma = Sigma {
        east_m: sigma[0],
        north_m: sigma[1],
        up_m: sigma[2],
        origin: SigmaOrigin::Receiver,
    };
    let time = GpsTime::from_nanos(T0_NS + (t_s * 1e9).round() as i64);
    Fix::new(time, frame.to_geodetic(enu), quality, sigma, source, 0)
}

/// RTK fixes at 1 Hz, 2 cm horizontal and 4 cm vertical noise, none during `dropout`.
fn rtk(truth: &Truth, dropout: std::ops::Range<f64>, seed: u64) -> Vec<Fix> {
    let frame = EnuFrame::new(ORIGIN);
    let mut rng = Rng(seed);
    let s = [0.02, 0.02, 0.04];
    (0..=END_S as usize)
        .map(|i| i as f64)
        .filter(|t| !dropout.contains(t))
        .map(|t| {
            let p = truth.at(t);
            let noisy = [
                p[0] + s[0] * rng.normal(),
                p[1] + s[1] * rng.normal(),
                p[2] + s[2] * rng.normal(),
            ];
            fix(&frame, t, noisy, s, FixQuality::RtkFixed, 0)
        })
        .collect()
}

/// Phone fixes at 1 Hz (offset 0.5 s from the RTK epochs): a bias that wanders (Gauss-Markov,
/// 60 s, 0.8 m) plus 1.2 m white noise, reporting a 2 m per-axis sigma; one fix at `outlier_s`
/// is 20 m off.
fn phone(truth: &Truth, outlier_s: f64, seed: u64) -> Vec<Fix> {
    let frame = EnuFrame::new(ORIGIN);
    let mut rng = Rng(seed);
    let mut bias = [0.0f64; 2];
    let a = (-1.0f64 / 60.0).exp();
    (0..END_S as usize)
        .map(|i| i as f64 + 0.5)
        .map(|t| {
            for b in bias.iter_mut() {
                *b = a * *b + (1.0 - a * a).sqrt() * 0.8 * rng.normal();
            }
            let p = truth.at(t);
            let mut e = p[0] + bias[0] + 1.2 * rng.normal();
            let n = p[1] + bias[1] + 1.2 * rng.normal();
            if t == outlier_s {
                e += 20.0;
            }
            fix(
                &frame,
                t,
                [e, n, p[2] + 3.0 * rng.normal()],
                [2.0, 2.0, 4.0],
                FixQuality::Unknown,
                1,
            )
        })
        .collect()
}

fn opts() -> EstimateOptions {
    EstimateOptions {
        crs: CrsChoice::Enu,
        ..Default::default()
    }
}

/// Horizontal error of the trajectory against the truth at `t_s`, and the reported horizontal
/// sigma there.
fn error_at(traj: &lidarfuse::gnss::Trajectory, truth: &Truth, t_s: f64) -> (f64, f64, [f64; 3]) {
    let s = traj
        .at(GpsTime::from_nanos(T0_NS + (t_s * 1e9).round() as i64))
        .unwrap();
    // The ENU CRS is centred on the first fix; compare in the truth's frame.
    let g = traj.crs().inverse(s.position_m).unwrap();
    let q = EnuFrame::new(ORIGIN).to_enu(&g);
    let p = truth.at(t_s);
    let d = [q[0] - p[0], q[1] - p[1], q[2] - p[2]];
    (
        d[0].hypot(d[1]),
        s.sigma_position_m[0].hypot(s.sigma_position_m[1]),
        d,
    )
}

fn rms(v: &[f64]) -> f64 {
    (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt()
}

/// At the fix epochs, the smoother beats the measurement noise and the forward filter.
#[test]
fn smoother_beats_measurements_and_forward_filter() {
    let truth = Truth::new();
    let fixes = rtk(&truth, 0.0..0.0, 1);
    let (smoothed, _) = estimate(&[&fixes], &opts()).unwrap();
    let (forward, _) = estimate(
        &[&fixes],
        &EstimateOptions {
            smooth: false,
            ..opts()
        },
    )
    .unwrap();
    let frame = EnuFrame::new(ORIGIN);
    let times: Vec<f64> = (1..END_S as usize).map(|i| i as f64).collect();
    let meas: Vec<f64> = fixes[1..fixes.len() - 1]
        .iter()
        .map(|f| {
            let t = (f.time.as_nanos() - T0_NS) as f64 * 1e-9;
            let p = frame.to_enu(&f.position);
            let q = truth.at(t);
            (p[0] - q[0]).hypot(p[1] - q[1])
        })
        .collect();
    let s: Vec<f64> = times
        .iter()
        .map(|&t| error_at(&smoothed, &truth, t).0)
        .collect();
    let f: Vec<f64> = times
        .iter()
        .map(|&t| error_at(&forward, &truth, t).0)
        .collect();
    let (rs, rf, rm) = (rms(&s), rms(&f), rms(&meas));
    eprintln!("horizontal RMS: smoothed {rs:.4} m, forward {rf:.4} m, fixes {rm:.4} m");
    assert!(rs < rm && rs < rf, "smoothed {rs} forward {rf} fixes {rm}");

    // The phone alone (2 m sigma): the smoother averages its white noise away.
    let fixes = phone(&truth, -1.0, 8);
    let (smoothed, _) = estimate(&[&fixes], &opts()).unwrap();
    let (forward, _) = estimate(
        &[&fixes],
        &EstimateOptions {
            smooth: false,
            ..opts()
        },
    )
    .unwrap();
    let times: Vec<f64> = (1..END_S as usize - 1).map(|i| i as f64 + 0.5).collect();
    let s: Vec<f64> = times
        .iter()
        .map(|&t| error_at(&smoothed, &truth, t).0)
        .collect();
    let f: Vec<f64> = times
        .iter()
        .map(|&t| error_at(&forward, &truth, t).0)
        .collect();
    let (rs, rf) = (rms(&s), rms(&f));
    eprintln!("phone horizontal RMS: smoothed {rs:.3} m, forward {rf:.3} m, reported sigma 2.83 m");
    assert!(
        rs < 2.0_f64.hypot(2.0) && rs < rf,
        "smoothed {rs} forward {rf}"
    );
}

/// A 15 s RTK gap while walking is bridged, the error inside the reported 3 sigma throughout.
#[test]
fn a_15_s_gap_is_bridged_within_three_sigma() {
    let truth = Truth::new();
    let fixes = rtk(&truth, 30.0..45.0, 2);
    let (traj, report) = estimate(&[fixes], &opts()).unwrap();
    assert_eq!(report.sources[0].gaps, 1);
    assert!((report.sources[0].longest_gap_s - 16.0).abs() < 1e-9);
    let mut worst = 0.0f64;
    for i in 0..=160 {
        let t = 29.0 + i as f64 * 0.1;
        let (_, _, d) = error_at(&traj, &truth, t);
        let s = traj
            .at(GpsTime::from_nanos(T0_NS + (t * 1e9).round() as i64))
            .unwrap();
        for (axis, (e, sigma)) in d.iter().zip(s.sigma_position_m).enumerate() {
            let ratio = e.abs() / sigma;
            worst = worst.max(ratio);
            assert!(
                ratio < 3.0,
                "t {t} axis {axis}: error {} sigma {}",
                d[axis],
                s.sigma_position_m[axis]
            );
        }
    }
    // The sigma grows toward the middle of the gap and shrinks at its ends.
    let sig = |t: f64| error_at(&traj, &truth, t).1;
    assert!(sig(37.5) > 5.0 * sig(29.0) && sig(37.5) > sig(32.0));
    eprintln!("15 s gap: worst |error| / sigma = {worst:.2}");
}

/// A phone fix 20 m off is rejected and does not pull the trajectory.
#[test]
fn outlier_is_rejected() {
    let truth = Truth::new();
    let (traj, report) = estimate(&[phone(&truth, 40.5, 3)], &opts()).unwrap();
    assert_eq!(report.sources[0].rejected, 1);
    let (e, _, _) = error_at(&traj, &truth, 40.5);
    assert!(e < 3.0, "error at the outlier {e} m");
}

/// Through a 30 s RTK dropout that spans the 90 degree turn, RTK + phone fused beats RTK alone
/// (bridged by prediction) and the phone alone; the dropout is honest in every case. olp's
/// select mode is no better than fuse.
#[test]
fn fusing_rtk_and_phone_beats_either_through_a_dropout() {
    let truth = Truth::new();
    let (rtk, phone) = (rtk(&truth, 50.0..80.0, 4), phone(&truth, -1.0, 5));
    let run = |sources: &[&Vec<Fix>], fusion| {
        let (traj, report) = estimate(sources, &EstimateOptions { fusion, ..opts() }).unwrap();
        // The phone (2 m sigma) gets bias states; the RTK receiver does not.
        let phone_at = sources.iter().position(|s| s[0].source == 1);
        assert_eq!(
            report.biased_sources,
            phone_at.into_iter().collect::<Vec<_>>()
        );
        let errs: Vec<f64> = (0..300)
            .map(|i| error_at(&traj, &truth, 50.0 + i as f64 * 0.1).0)
            .collect();
        rms(&errs)
    };
    let fused = run(&[&rtk, &phone], FusionMode::Fuse);
    let rtk_only = run(&[&rtk], FusionMode::Fuse);
    let phone_only = run(&[&phone], FusionMode::Fuse);
    let selected = run(&[&rtk, &phone], FusionMode::Select);
    eprintln!("dropout RMS: fused {fused:.3} m, RTK alone {rtk_only:.3} m, phone alone {phone_only:.3} m, olp select {selected:.3} m");
    assert!(
        fused < rtk_only && fused < phone_only,
        "fused {fused} rtk {rtk_only} phone {phone_only}"
    );
    assert!(fused <= selected * 1.05);
}

/// The stationary start is detected, and heading there is held from the first motion (north),
/// not invented from noise.
#[test]
fn stationary_start_holds_the_first_heading() {
    let truth = Truth::new();
    let (traj, report) = estimate(&[rtk(&truth, 0.0..0.0, 6)], &opts()).unwrap();
    let flags: Vec<bool> = traj.knot_samples().take(14).map(|s| s.stationary).collect();
    assert!(
        report.stationary_epochs >= 7,
        "{} {flags:?}",
        report.stationary_epochs
    );
    for t in [1.0, 5.0, 8.5] {
        let s = traj
            .at(GpsTime::from_nanos(T0_NS + (t * 1e9) as i64))
            .unwrap();
        assert!(s.heading_held && s.stationary, "t {t}: {s:?} {flags:?}");
        assert!(
            s.heading_rad.abs() < 0.1 && s.heading_rad.abs() < 3.0 * s.sigma_heading_rad,
            "t {t}: heading {}",
            s.heading_rad
        );
        assert!(
            s.velocity_mps[0].hypot(s.velocity_mps[1]) < 0.05,
            "t {t}: {s:?}"
        );
    }
    let east = traj
        .at(GpsTime::from_nanos(T0_NS + 100_000_000_000))
        .unwrap();
    assert!((east.heading_rad - std::f64::consts::FRAC_PI_2).abs() < 0.05 && !east.heading_held);
}

/// A UTM trajectory matches the ENU one after projecting, heading included: the convergence
/// and scale are applied to velocities.
#[test]
fn utm_output_agrees_with_enu() {
    let truth = Truth::new();
    let fixes = rtk(&truth, 0.0..0.0, 7);
    let (enu, _) = estimate(&[&fixes], &opts()).unwrap();
    let (utm, rep) = estimate(
        &[fixes],
        &EstimateOptions {
            crs: CrsChoice::Utm,
            ..Default::default()
        },
    )
    .unwrap();
    assert!(rep.crs.starts_with("EPSG:32634"), "{}", rep.crs);
    for t in [20.0, 65.0, 100.0] {
        let at = GpsTime::from_nanos(T0_NS + (t * 1e9) as i64);
        let (a, b) = (enu.at(at).unwrap(), utm.at(at).unwrap());
        let g = enu.crs().inverse(a.position_m).unwrap();
        let expect = utm.crs().forward(&g).unwrap();
        for (i, (got, want)) in b.position_m.iter().zip(expect).enumerate() {
            assert!((got - want).abs() < 1e-3, "t {t} axis {i}");
        }
        let (gamma, _) = utm.crs().grid_at(&g).unwrap();
        let d = (b.heading_rad - a.heading_rad - gamma + std::f64::consts::PI)
            .rem_euclid(2.0 * std::f64::consts::PI)
            - std::f64::consts::PI;
        assert!(
            d.abs() < 1e-3,
            "t {t}: heading {} vs {} + {gamma}",
            b.heading_rad,
            a.heading_rad
        );
    }
}

/// The constant-acceleration model on the same walk: the smoother still beats the fixes, and a
/// 15 s gap is bridged with 99 % of the errors inside the reported 3 sigma and none beyond 4
/// (at the gap's edges the estimate leans on the last fix, whose own noise can reach 2.5 sigma
/// in this seeded run).
#[test]
fn constant_acceleration_model() {
    use lidarfuse::gnss::{Dynamics, MotionModel};
    let truth = Truth::new();
    let ca = EstimateOptions {
        motion: MotionModel::CART.with_dynamics(Dynamics::ConstantAcceleration),
        ..opts()
    };
    let fixes = rtk(&truth, 30.0..45.0, 9);
    let (traj, _) = estimate(&[&fixes], &ca).unwrap();
    let mut ratios = Vec::new();
    for i in 0..=160 {
        let t = 29.0 + i as f64 * 0.1;
        let (_, _, d) = error_at(&traj, &truth, t);
        let s = traj
            .at(GpsTime::from_nanos(T0_NS + (t * 1e9).round() as i64))
            .unwrap();
        ratios.extend(
            d.iter()
                .zip(s.sigma_position_m)
                .map(|(e, sigma)| e.abs() / sigma),
        );
    }
    let worst = ratios.iter().copied().fold(0.0, f64::max);
    let inside = ratios.iter().filter(|&&r| r < 3.0).count() as f64 / ratios.len() as f64;
    assert!(
        inside >= 0.99 && worst < 4.0,
        "{inside} within 3 sigma, worst {worst}"
    );
    let at_fixes: Vec<f64> = (50..140)
        .map(|i| error_at(&traj, &truth, i as f64).0)
        .collect();
    let raw: Vec<f64> = fixes
        .iter()
        .filter(|f| f.time.as_nanos() >= T0_NS + 50_000_000_000)
        .map(|f| {
            let t = (f.time.as_nanos() - T0_NS) as f64 * 1e-9;
            let p = EnuFrame::new(ORIGIN).to_enu(&f.position);
            let q = truth.at(t);
            (p[0] - q[0]).hypot(p[1] - q[1])
        })
        .collect();
    let (rs, rm) = (rms(&at_fixes), rms(&raw));
    eprintln!("constant acceleration: gap {:.1} % within 3 sigma, worst {worst:.2}; RMS at fixes {rs:.4} m vs fixes {rm:.4} m", inside * 100.0);
    assert!(rs < rm, "{rs} {rm}");
}
