//! The simulator's captures read back by the decoder: every point the simulator meant, to the
//! 2 mm quantum, with its laser and firing time; sweeps and absolute time (from the simulated
//! position packets) included; pcap and pcapng alike.

use std::io::BufWriter;

use lidarfuse::gnss::EnuFrame;
use lidarfuse::sim::{
    self, CaptureFormat, CaptureOptions, Lidar, LidarOptions, Mount, Path, PathFile, Scene, Segment,
};
use lidarfuse::timebase::{GpsTime, UtcTime};
use lidarfuse::vlp16::Options;

use crate::util::{scratch, sweeps};

/// A short drive: 1 s standing, then walking north and turning, so points move inside sweeps.
fn short_path(seconds: f64) -> PathFile {
    PathFile {
        segments: vec![
            Segment::Stop { duration_s: 1.0 },
            Segment::Straight {
                length_m: 3.0,
                speed_mps: 1.5,
            },
            Segment::Turn {
                angle_deg: 90.0,
                radius_m: 3.0,
                speed_mps: 1.5,
            },
            Segment::Straight {
                length_m: 100.0,
                speed_mps: 1.5,
            },
        ],
        ..sim::default_path()
    }
    .with_duration(seconds)
}

trait WithDuration {
    fn with_duration(self, s: f64) -> Self;
}

impl WithDuration for PathFile {
    /// Cuts the drive after `s` seconds (the last straight is long enough for any test).
    fn with_duration(mut self, s: f64) -> Self {
        let mut left = s;
        let mut kept = Vec::new();
        for seg in self.segments {
            let d = match seg {
                Segment::Stop { duration_s } => duration_s,
                Segment::Straight {
                    length_m,
                    speed_mps,
                } => length_m / speed_mps,
                Segment::Turn {
                    angle_deg,
                    radius_m,
                    speed_mps,
                } => angle_deg.abs().to_radians() * radius_m / speed_mps,
                Segment::Curve { .. } => {
                    // A clothoid is not cut by hand: the drive's own duration cuts it.
                    kept.push(seg);
                    self.duration_s = Some(s);
                    break;
                }
            };
            if d >= left {
                kept.push(match seg {
                    Segment::Stop { .. } => Segment::Stop { duration_s: left },
                    Segment::Straight { speed_mps, .. } => Segment::Straight {
                        length_m: left * speed_mps,
                        speed_mps,
                    },
                    Segment::Turn {
                        angle_deg,
                        radius_m,
                        speed_mps,
                    } => Segment::Turn {
                        angle_deg: angle_deg.signum() * (left * speed_mps / radius_m).to_degrees(),
                        radius_m,
                        speed_mps,
                    },
                    curve @ Segment::Curve { .. } => curve,
                });
                break;
            }
            left -= d;
            kept.push(seg);
        }
        self.segments = kept;
        self
    }
}

fn simulate(
    dir: &std::path::Path,
    name: &str,
    format: CaptureFormat,
    start: UtcTime,
    lidar_opts: LidarOptions,
) -> (std::path::PathBuf, Vec<sim::Return>, u64) {
    let scene = Scene::new(sim::default_scene()).unwrap();
    let path = Path::new(short_path(3.0)).unwrap();
    let mount = Mount::default();
    let lidar = Lidar::new(&scene, &path, &mount, lidar_opts, 11);
    let frame = EnuFrame::new(scene.file.origin);
    let antenna = |t_s: f64| {
        let pose = path.pose(&scene, t_s);
        let p = pose.position_m + pose.rotation * mount.antenna();
        let g = frame.to_geodetic([p.x, p.y, p.z]);
        (
            g.lat_deg,
            g.lon_deg,
            pose.speed_mps,
            pose.heading_rad.to_degrees(),
        )
    };
    let file = dir.join(name);
    let mut w = BufWriter::new(std::fs::File::create(&file).unwrap());
    let opts = CaptureOptions {
        format,
        host_offset_s: 0.37,
        ..Default::default()
    };
    // The progress told rises to 1 (one report per batch of packets).
    let told = std::cell::RefCell::new(Vec::new());
    let progress = |share: f64| told.borrow_mut().push(share);
    let summary =
        sim::write_capture(&mut w, &lidar, start, &opts, &antenna, 11, &progress).unwrap();
    drop(w);
    let told = told.into_inner();
    assert!(told.windows(2).all(|w| w[0] < w[1]), "{told:?}");
    assert_eq!(told.last(), Some(&1.0));
    let mut returns = Vec::new();
    let mut packet = [0u8; 1206];
    for k in 0..lidar.packet_count() {
        if !lidar.lost(k) {
            lidar.data_packet(k, 0, &mut packet, Some(&mut returns));
        }
    }
    (file, returns, summary.data_packets)
}

/// Every decoded point is the simulator's point: position to 0.1 mm (the decoder computes in
/// f32), laser, and absolute firing time to the microsecond (the packet timestamp's
/// resolution), found from the simulated `$GPRMC` and PPS; 30 sweeps in 3 s at 600 rpm; pcap
/// and pcapng decode the same, across the top of an hour.
#[test]
fn decoder_reads_back_the_simulated_points() {
    let dir = scratch("sim_capture_roundtrip");
    // 18:59:58.5 UTC: the drive crosses the top of the hour after 1.5 s.
    let start = UtcTime::from_civil(2019, 10, 14, 18, 59, 58, 500_000_000).unwrap();
    let opts = LidarOptions {
        range_noise_m: 0.01,
        ..Default::default()
    };
    let (pcap, returns, packets) = simulate(&dir, "drive.pcap", CaptureFormat::Pcap, start, opts);
    let (pcapng, _, _) = simulate(&dir, "drive.pcapng", CaptureFormat::Pcapng, start, opts);
    assert_eq!(packets, (3.0e9 as i64 / 1_327_104) as u64);
    let a = sweeps(&pcap, &Options::default());
    let b = sweeps(&pcapng, &Options::default());
    assert_eq!(a.len(), b.len());
    // 3 s at 10 Hz: 30 sweeps, cut at azimuth 0 (the first and last partial).
    assert!((30..=31).contains(&a.len()), "{} sweeps", a.len());
    let decoded: Vec<_> = a.iter().flat_map(|f| f.points.iter()).collect();
    assert_eq!(decoded.len(), returns.len());
    assert!(decoded.len() > 500_000);
    let t0 = GpsTime::from_utc(start);
    let mut worst = 0.0f64;
    for (d, r) in decoded.iter().zip(&returns) {
        assert_eq!(d.laser_id, r.laser);
        for (x, y) in [d.x_m, d.y_m, d.z_m].iter().zip(r.sensor_m) {
            worst = worst.max((f64::from(*x) - y).abs());
        }
        let dt = d.time.as_nanos() - t0.as_nanos() - r.time_ns;
        assert!(dt.abs() <= 1_000, "time off by {dt} ns");
    }
    assert!(worst < 1e-4, "worst coordinate difference {worst} m");
    for (fa, fb) in a.iter().zip(&b) {
        assert_eq!(fa.points, fb.points);
    }
    // The person pushing the cart is in the scans, inside olp's 2 m x 2 m column around the
    // sensor (which the crop stage removes by default), behind it.
    let op: Vec<_> = returns
        .iter()
        .filter(|r| r.primitive == sim::lidar::OPERATOR)
        .collect();
    assert!(op.len() > 1000, "{} operator returns", op.len());
    assert!(op
        .iter()
        .all(|r| r.sensor_m[0].abs() < 1.0 && r.sensor_m[1] < 0.0 && r.sensor_m[1] > -1.0 - 0.3));
}

/// Lost packets are lost to the decoder too (counted on their sweeps); dual return gives one
/// point per firing, flagged identical, as a single surface does.
#[test]
fn packet_loss_and_dual_return() {
    let dir = scratch("sim_capture_loss_dual");
    let start = UtcTime::from_civil(2019, 10, 14, 18, 40, 0, 0).unwrap();
    let opts = LidarOptions {
        packet_loss: 0.01,
        ..Default::default()
    };
    let (pcap, returns, packets) = simulate(&dir, "loss.pcap", CaptureFormat::Pcap, start, opts);
    let f = sweeps(&pcap, &Options::default());
    let dropped: u32 = f.iter().map(|f| f.dropped_packets).sum();
    let total = (3.0e9 as i64 / 1_327_104) as u64;
    assert_eq!(u64::from(dropped), total - packets);
    assert!(total - packets > 5, "{} lost", total - packets);
    assert_eq!(
        f.iter().map(|f| f.points.len()).sum::<usize>(),
        returns.len()
    );

    let opts = LidarOptions {
        dual_return: true,
        ..Default::default()
    };
    let (pcap, returns, _) = simulate(&dir, "dual.pcap", CaptureFormat::Pcap, start, opts);
    let f = sweeps(&pcap, &Options::default());
    let pts: Vec<_> = f.iter().flat_map(|f| f.points.iter()).collect();
    assert_eq!(pts.len(), returns.len());
    assert!(pts.iter().all(|p| p.ret.is_identical()));
}

/// Georeferencing the decoded points with the simulator's true poses puts them on the scene's
/// surfaces: RMS well under 1 mm with no range noise, no point farther than the 2 mm quantum's
/// half (plus 5 µm for the microsecond timestamps and f32 coordinates); at the range-noise level
/// with it (the noise projected on the surface normal, so less at grazing incidence).
#[test]
fn true_poses_put_decoded_points_on_the_surfaces() {
    let dir = scratch("sim_capture_georef");
    let start = UtcTime::from_civil(2019, 10, 14, 18, 40, 0, 0).unwrap();
    let scene = Scene::new(sim::default_scene()).unwrap();
    let path = Path::new(short_path(3.0)).unwrap();
    let mount = Mount::default();
    for noise in [0.0, 0.01] {
        // Without the operator: their returns are on no scene surface.
        let opts = LidarOptions {
            range_noise_m: noise,
            operator: None,
            ..Default::default()
        };
        let (pcap, _, _) = simulate(&dir, "georef.pcap", CaptureFormat::Pcap, start, opts);
        let t0 = GpsTime::from_utc(start);
        let mut sq = 0.0;
        let mut worst = 0.0f64;
        let mut n = 0usize;
        for f in sweeps(&pcap, &Options::default()) {
            for p in f.points.iter().step_by(7) {
                // The decoder's time is the packet's whole microsecond plus the firing offset;
                // the truth is the same instant to within that microsecond.
                let t_s = (p.time.as_nanos() - t0.as_nanos()) as f64 * 1e-9;
                let pose = path.pose(&scene, t_s);
                let r = pose.rotation * mount.sensor_rotation();
                let o = pose.position_m + pose.rotation * mount.lidar();
                let w = o + r * nalgebra::Vector3::new(
                    f64::from(p.x_m),
                    f64::from(p.y_m),
                    f64::from(p.z_m),
                );
                let d = scene.distance([w.x, w.y, w.z]).0;
                sq += d * d;
                worst = worst.max(d);
                n += 1;
            }
        }
        let rms = (sq / n as f64).sqrt();
        eprintln!("range noise {noise} m: {n} points, RMS {rms:.5} m, worst {worst:.5} m");
        if noise == 0.0 {
            assert!(rms < 0.5e-3 && worst < 1.005e-3, "rms {rms} worst {worst}");
        } else {
            assert!(rms < 1.1 * noise && rms > 0.3 * noise, "rms {rms}");
        }
    }
}
