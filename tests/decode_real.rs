//! The decoder on real captures, against VeloView's, MRPT's and nebula's published output.

use lidarfuse::vlp16::{clock::TimeSource, Model, Options, Point};

use crate::util::{real, sweeps};

fn assert_point(p: &Point, xyz: [f64; 3], intensity: u8, tol_m: f64, what: &str) {
    let d = [
        (p.x_m as f64 - xyz[0]),
        (p.y_m as f64 - xyz[1]),
        (p.z_m as f64 - xyz[2]),
    ];
    assert!(
        d.iter().all(|v| v.abs() <= tol_m),
        "{what}: got ({}, {}, {}), VeloView ({}, {}, {}), tolerance {tol_m} m",
        p.x_m,
        p.y_m,
        p.z_m,
        xyz[0],
        xyz[1],
        xyz[2]
    );
    assert_eq!(p.intensity, intensity, "{what}: intensity");
}

/// VeloView's settings: its calibration file, and the last block of a packet reusing the
/// previous block's azimuth step.
fn veloview(xml: &str) -> Options {
    Options {
        calibration_xml: Some(real(xml)),
        interpolate_across_packets: false,
        ..Options::default()
    }
}

#[test]
fn vlp16_veloview_reference() {
    // vlp16-veloview-test/SOURCE.md, vlp-16.test.
    let path = real("vlp16-veloview-test/vlp-16-test-90deg-1-50-frames.pcap");
    let f = sweeps(&path, &veloview("vlp16-veloview-test/VLP-16.xml"));
    assert_eq!(f.len(), 52);
    for (i, n) in [(0, 5736), (2, 13898), (16, 13860), (51, 274)] {
        assert_eq!(f[i].points.len(), n, "sweep {i}");
    }
    let p = &f[16].points;
    assert_point(
        &p[0],
        [0.0801272, 6.04037, -1.61865],
        4,
        1e-4,
        "sweep 16 point 0",
    );
    assert_point(
        &p[13859],
        [-0.0094354, 4.91462, 1.31687],
        29,
        1e-4,
        "sweep 16 point 13859",
    );
    assert!(!f[0].complete && f[1].complete && !f[51].complete);
}

#[test]
fn vlp16_early_firmware_is_detected_and_time_aligned_to_capture() {
    let path = real("vlp16-veloview-test/vlp-16-test-90deg-1-50-frames.pcap");
    let info = lidarfuse::vlp16::info(&path, &Options::default()).unwrap();
    assert_eq!(info.detection.product_id, 0x21);
    assert_eq!(info.detection.model, Model::Vlp16);
    assert_eq!(info.stats.data_packets, 1902);
    assert_eq!(info.stats.position_packets, 367);
    assert_eq!(
        info.positions.pps_counts[0], 367,
        "no GPS: PPS absent in every position packet"
    );
    // No GPS: the free-running sensor clock is aligned to the capture clock (2014-11-04T02:46:49Z).
    assert_eq!(info.time.source, TimeSource::CaptureAligned);
    assert!(info
        .time
        .first_utc
        .as_deref()
        .unwrap()
        .starts_with("2014-11-04T02:46:49"));
    assert!(
        (info.time.duration_s - 2.5228).abs() < 1e-3,
        "{}",
        info.time.duration_s
    );
    let rpm = info.rpm.unwrap();
    assert!((rpm - 1200.0).abs() < 10.0, "{rpm}");
    assert_eq!(info.stats.dropped_packets, 0);
}

#[test]
fn hdl32e_monterey_reference() {
    // hdl32e-veloview-monterey/SOURCE.md: counts exact, points to 1 cm.
    let path = real("hdl32e-veloview-monterey/monterey-first-100-packets.pcap");
    let f = sweeps(&path, &veloview("hdl32e-veloview-monterey/HDL-32.xml"));
    assert_eq!(f.len(), 19);
    for (i, n) in [(0, 27649), (2, 49485), (8, 49737), (11, 49778), (18, 396)] {
        assert_eq!(f[i].points.len(), n, "sweep {i}");
    }
    let p = &f[8].points;
    assert_point(&p[1], [0.0218793, 7.83493, -1.28724], 1, 1e-2, "point 1");
    assert_point(
        &p[4000],
        [4.3613, 8.19206, -1.97267],
        28,
        1e-4,
        "point 4000",
    );
    assert_point(
        &p[16000],
        [77.564, -26.859, 3.82785],
        63,
        1e-2,
        "point 16000",
    );
    assert_point(
        &p[49733],
        [0.00501329, 5.74481, -1.79261],
        1,
        1e-4,
        "point 49733",
    );
}

#[test]
fn monterey_position_packets() {
    let path = real("hdl32e-veloview-monterey/monterey-first-100-packets.pcap");
    let info = lidarfuse::vlp16::info(&path, &Options::default()).unwrap();
    // VeloView's TestPositionReader expects 299 position samples.
    assert_eq!(info.stats.position_packets, 299);
    assert_eq!(info.positions.rmc, 299);
    assert_eq!(
        info.positions.pps_counts[0], 299,
        "HDL-32E of 2012: PPS byte 0"
    );
    assert_eq!(info.positions.with_imu, 299);
    let first = info.positions.first_rmc.unwrap();
    let last = info.positions.last_rmc.unwrap();
    assert_eq!(first.time.to_string(), "2012-12-11T22:06:32.000000Z");
    assert_eq!(last.time.to_string(), "2012-12-11T22:06:33.000000Z");
    assert!((first.lat_deg - (37.0 + 7.8324 / 60.0)).abs() < 1e-9);
    assert!((first.lon_deg + (121.0 + 39.2864 / 60.0)).abs() < 1e-9);
    assert_eq!(info.stats.data_packets, 2702);
}

#[test]
fn mrpt_vlp16_gps_time_and_scans() {
    // mrpt-velodyne/SOURCE.md: 293 data + 57 position packets, all PPS locked, RMC 08:18:02.
    let path = real("mrpt-velodyne/sample_velodyne_vlp16_gps.pcap");
    let info = lidarfuse::vlp16::info(&path, &Options::default()).unwrap();
    assert_eq!(info.stats.data_packets, 293);
    assert_eq!(info.stats.position_packets, 57);
    assert_eq!(info.positions.pps_counts[2], 57);
    assert_eq!(info.time.source, TimeSource::GpsPps);
    // Data-packet TOH 1082340595 us = 08:18:02.340595 UTC.
    assert_eq!(
        info.time.first_utc.as_deref(),
        Some("2016-01-21T08:18:02.340595Z")
    );
    assert_eq!(
        info.time.last_utc.as_deref(),
        Some("2016-01-21T08:18:02.728110Z")
    );
    // The host clock agrees to ~0.37 s.
    let h = info.time.host_clock_minus_utc_s.unwrap();
    assert!((h - 0.37).abs() < 0.05, "{h}");
    let rmc = info.positions.first_rmc.unwrap();
    assert!((rmc.lat_deg - 36.829131).abs() < 1e-6 && (rmc.lon_deg + 2.407572).abs() < 1e-6);
    // Sweeps by block-azimuth wrap.
    let f = sweeps(&path, &Options::default());
    let counts: Vec<usize> = f.iter().map(|f| f.points.len()).collect();
    assert_eq!(counts, [14522, 18561, 18554, 18482, 3367]);
    // MRPT's CVelodyneScanner emits a scan at each wrap and not the trailing partial rotation:
    // its test expects 4 scans.
    assert_eq!(f.len() - 1, 4);
    // Point times are GPS time, 17 leap seconds ahead of UTC in 2016.
    let t = f[1].points[0].time;
    assert_eq!(lidarfuse::timebase::leap_seconds_at_utc(t.to_utc()), 17);
    assert_eq!(lidarfuse::timebase::GpsTime::from_utc(t.to_utc()), t);
}

#[test]
fn mrpt_hdl32_source_port_443() {
    // mrpt-velodyne/SOURCE.md: source port 443 to destination port 2368, 500 packets.
    let path = real("mrpt-velodyne/sample_velodyne_hdl32.pcap");
    let f = sweeps(&path, &Options::default());
    let counts: Vec<usize> = f.iter().map(|f| f.points.len()).collect();
    assert_eq!(counts, [23216, 57734, 57882, 7873]);
    // MRPT's test expects 3 scans (the trailing partial rotation is not emitted).
    assert_eq!(f.len() - 1, 3);
}

#[test]
fn rust_lidar_utils_captures() {
    // rust-lidar-utils/SOURCE.md: sweeps by block-azimuth wrap.
    for (file, model, counts) in [
        ("velodyne_example.pcap", Model::Vlp16, vec![9895, 21735]),
        ("velodyne_vlp16.pcap", Model::Vlp16, vec![5602, 13977]),
        (
            "hdl32_example.pcap",
            Model::Hdl32e,
            vec![16295, 43908, 44157, 44150, 44590, 44541, 14416],
        ),
    ] {
        let path = real(&format!("rust-lidar-utils/{file}"));
        let f = sweeps(&path, &Options::default());
        let got: Vec<usize> = f.iter().map(|f| f.points.len()).collect();
        assert_eq!(got, counts, "{file}");
        let info = lidarfuse::vlp16::info(&path, &Options::default()).unwrap();
        assert_eq!(info.detection.model, model, "{file}");
    }
    // The file named vlp32 is an HDL-32E capture with GPRMC at 9.7 kn.
    let info = lidarfuse::vlp16::info(
        &real("rust-lidar-utils/velodyne_vlp32.pcap"),
        &Options::default(),
    )
    .unwrap();
    assert_eq!(info.detection.model, Model::Hdl32e);
    let rmc = info.positions.first_rmc.unwrap();
    assert_eq!(rmc.time.to_string(), "2012-12-11T21:46:16.000000Z");
    assert!((rmc.speed_kn - 9.7).abs() < 1e-9);
}

#[test]
fn pcapng_copies_decode_identically() {
    // derived-pcapng/SOURCE.md: only the container differs.
    for (ng, pcap) in [
        (
            "derived-pcapng/sample_velodyne_vlp16_gps.pcapng",
            "mrpt-velodyne/sample_velodyne_vlp16_gps.pcap",
        ),
        (
            "derived-pcapng/hdl32_example.pcapng",
            "rust-lidar-utils/hdl32_example.pcap",
        ),
        (
            "derived-pcapng/vlp-16-test-90deg-1-50-frames.pcapng",
            "vlp16-veloview-test/vlp-16-test-90deg-1-50-frames.pcap",
        ),
    ] {
        let a = sweeps(&real(ng), &Options::default());
        let b = sweeps(&real(pcap), &Options::default());
        assert_eq!(a, b, "{ng}");
        let ia = lidarfuse::vlp16::info(&real(ng), &Options::default()).unwrap();
        let ib = lidarfuse::vlp16::info(&real(pcap), &Options::default()).unwrap();
        assert_eq!(ia.time, ib.time, "{ng}");
        assert_eq!(ia.positions, ib.positions, "{ng}");
    }
}

#[test]
fn in_memory_and_streamed_reads_agree() {
    let path = real("mrpt-velodyne/sample_velodyne_vlp16_gps.pcap");
    let bytes = std::fs::read(&path).unwrap();
    let mut r =
        lidarfuse::vlp16::SweepReader::from_slice(&path, &bytes, &Options::default()).unwrap();
    let mut a = Vec::new();
    while let Some(f) = r.next_sweep().unwrap() {
        a.push(f);
    }
    assert_eq!(a, sweeps(&path, &Options::default()));
}

/// Share of nebula's points with one of ours within 1 cm, and the median distance, for the best
/// matching sweep.
pub(crate) fn nebula_match(capture: &str, pcd: &str, options: &Options) -> (f64, f64, usize) {
    let reference = crate::util::read_pcd_xyz(&real(pcd));
    let mut best = (0.0, f64::INFINITY, 0);
    for (i, f) in sweeps(&real(capture), options).iter().enumerate() {
        // nebula's test settings: ranges 0.3 m .. 300 m.
        let ours: Vec<[f32; 3]> = f
            .points
            .iter()
            .filter(|p| (p.x_m * p.x_m + p.y_m * p.y_m + p.z_m * p.z_m).sqrt() >= 0.3)
            .map(|p| [p.x_m, p.y_m, p.z_m])
            .collect();
        let mut d = crate::util::nearest_distances(&reference, &ours);
        let within = d.iter().filter(|&&x| x <= 0.01).count() as f64 / d.len() as f64;
        d.sort_by(f64::total_cmp);
        if within > best.0 {
            best = (within, d[d.len() / 2], i);
        }
    }
    best
}

#[test]
fn nebula_vlp16_dual_return_within_1cm() {
    // nebula-velodyne/SOURCE.md: 603 dual-return packets; nebula's cloud of 14831 points, of
    // which 14455 are "identical" returns. velodyne-decoder matched 85% within 1 cm (median
    // 5.2 mm). nebula's points are in the ROS frame, and its VLP16.yaml has the manual's angles
    // with no vertical offsets, as VeloView's VLP-16.xml: with that calibration the two
    // decoders agree to a tenth of a millimetre (with the factory offsets, 85% / 5.1 mm).
    let options = Options {
        frame: lidarfuse::vlp16::SensorFrame::Ros,
        calibration_xml: Some(real("vlp16-veloview-test/VLP-16.xml")),
        ..Options::default()
    };
    let path = "nebula-velodyne/derived/vlp16_nebula_rewrapped.pcap";
    let info = lidarfuse::vlp16::info(&real(path), &options).unwrap();
    assert_eq!(info.stats.data_packets, 603);
    assert_eq!(
        info.detection.return_mode,
        lidarfuse::vlp16::raw::ReturnMode::Dual
    );
    let (within, median, sweep) = nebula_match(
        path,
        "nebula-velodyne/vlp16/1673400472138016708.pcd",
        &options,
    );
    eprintln!(
        "VLP-16 dual: {:.1}% within 1 cm, median {:.2} mm (sweep {sweep})",
        within * 100.0,
        median * 1e3
    );
    assert!(within >= 0.95, "{within}");
    assert!(median <= 0.0005, "{median}");
    // Dual return bookkeeping on that sweep.
    let f = &sweeps(&real(path), &options)[sweep];
    let identical = f.points.iter().filter(|p| p.ret.is_identical()).count();
    let pairs = f.points.iter().filter(|p| p.ret.count() == 2).count();
    assert!(identical > 14_000, "{identical}");
    assert!(pairs > 0 && pairs % 2 == 0, "{pairs}");
}

#[test]
fn nebula_vlp32c_field_of_view_limited_within_1cm() {
    // nebula-velodyne/SOURCE.md: 379 packets of a VLP-32C seeing only ~190 degrees; 26216
    // reference points; velodyne-decoder matched 74% within 1 cm (median 6.5 mm).
    let options = Options {
        frame: lidarfuse::vlp16::SensorFrame::Ros,
        ..Options::default()
    };
    let path = "nebula-velodyne/derived/vlp32_nebula_rewrapped.pcap";
    let info = lidarfuse::vlp16::info(&real(path), &options).unwrap();
    assert_eq!(info.detection.model, Model::Vlp32c);
    assert_eq!(info.stats.data_packets, 379);
    let (within, median, sweep) = nebula_match(
        path,
        "nebula-velodyne/vlp32/1713492677464078412.pcd",
        &options,
    );
    eprintln!(
        "VLP-32C: {:.1}% within 1 cm, median {:.2} mm (sweep {sweep})",
        within * 100.0,
        median * 1e3
    );
    assert!(within >= 0.74, "{within}");
    assert!(median <= 0.007, "{median}");
}

/// `decode_only` a window around the third scan of the MRPT capture: the same sweeps with the
/// same times and packet counts, the third one's points identical, the others' points only
/// from the two packets they share with it (none for the first and the last).
#[test]
fn decode_only_a_window() {
    let path = real("mrpt-velodyne/sample_velodyne_vlp16_gps.pcap");
    let all = sweeps(&path, &Options::default());
    let (a, b) = (all[2].first_time.unwrap(), all[2].last_time.unwrap());
    let mut r = lidarfuse::vlp16::SweepReader::open(&path, &Options::default()).unwrap();
    // From one packet period (1.33 ms) early: the packet that holds the wrap into the scan.
    r.decode_only(vec![(a.add_nanos(-1_400_000), b)]);
    let mut some = Vec::new();
    while let Some(f) = r.next_sweep().unwrap() {
        some.push(f);
    }
    assert_eq!(some.len(), all.len());
    for (x, y) in some.iter().zip(&all) {
        assert_eq!((x.first_time, x.packets), (y.first_time, y.packets));
        // Without its last points a sweep ends at its last block's first firing.
        let late = |f: &lidarfuse::vlp16::Sweep| f.last_time.unwrap().as_nanos();
        assert!((0..100_000).contains(&(late(y) - late(x))));
        assert!(x.points.iter().all(|p| p.time >= a.add_nanos(-1_400_000)));
    }
    assert_eq!(some[2].points, all[2].points);
    assert!(some[0].points.is_empty() && some[4].points.is_empty());
    assert!(some[1].points.len() < all[1].points.len() / 10);
    assert!(some[3].points.len() < all[3].points.len() / 10);
}

/// A test run inside the decoder (`next_sweep_keeping`) gives the sweeps of decoding all
/// points and dropping the rejected after: the same sweeps, times and flags, the same points
/// in the same order, every point tested once.
#[test]
fn filtered_decoding_equals_retain_after() {
    for (file, model_range_m) in [
        (
            "vlp16-veloview-test/vlp-16-test-90deg-1-50-frames.pcap",
            6.0f32,
        ),
        ("mrpt-velodyne/sample_velodyne_vlp16_gps.pcap", 4.0),
        (
            "hdl32e-veloview-monterey/monterey-first-100-packets.pcap",
            5.0,
        ),
    ] {
        let path = real(file);
        let all = sweeps(&path, &Options::default());
        // Points beyond a range, and not in the quarter of azimuths before the sweeps' cut
        // at 0 degrees (x left of the forward y axis): every sweep loses its last points.
        let keep = |p: &Point| {
            let r2 = p.x_m * p.x_m + p.y_m * p.y_m + p.z_m * p.z_m;
            r2 > model_range_m * model_range_m && !(p.x_m < 0.0 && p.y_m > 0.0)
        };
        let mut reader = lidarfuse::vlp16::SweepReader::open(&path, &Options::default()).unwrap();
        let mut tested = 0u64;
        let mut counting = |p: &Point| {
            tested += 1;
            keep(p)
        };
        let mut filtered = Vec::new();
        while let Some(f) = reader.next_sweep_keeping(&mut counting).unwrap() {
            filtered.push(f);
        }
        assert_eq!(filtered.len(), all.len(), "{file}");
        let decoded: usize = all.iter().map(|f| f.points.len()).sum();
        assert_eq!(tested, decoded as u64, "{file}");
        assert_eq!(reader.stats().points, decoded as u64, "{file}");
        let mut dropped = 0;
        for (f, a) in filtered.iter().zip(&all) {
            let mut want = a.clone();
            want.points.retain(keep);
            dropped += a.points.len() - want.points.len();
            assert_eq!(f, &want, "{file}: sweep {}", a.index);
        }
        assert!(
            dropped > decoded / 10,
            "{file}: the test dropped only {dropped}"
        );
    }
}
