//! Hand-built packets: geometry by hand computation, dual return, the top of the hour and
//! midnight, lost packets, the cut angle, a wrongly forced model.

use lidarfuse::timebase::{GpsTime, UtcTime};
use lidarfuse::vlp16::{clock::TimeSource, Calibration, Error, Model, Options, SweepReader};

use crate::util::{data_packet, decode_bytes, nmea, pcap, position_packet};

/// VLP-16 single-return packet period, ns (manual: 12 blocks x 2 x 55.296 us).
const PERIOD_NS: i64 = 1_327_104;

/// A VLP-16 at 600 rpm: `n` packets from sensor time `toh0_us` (host clock `unix0_us` at the
/// first packet), skipping the packet indices in `drop`. Every channel returns 10 m, except
/// channel 1 of block 0 (5 m).
fn stream(n: usize, toh0_us: u32, unix0_us: i64, drop: &[usize]) -> Vec<(i64, u16, Vec<u8>)> {
    (0..n)
        .filter(|i| !drop.contains(i))
        .map(|i| {
            let t_ns = i as i64 * PERIOD_NS;
            let az = |b: usize| {
                let tb = t_ns + b as i64 * 110_592;
                ((tb * 36_000 * 10 / 1_000_000_000) % 36_000) as u16
            };
            let ts = ((toh0_us as i64 + t_ns / 1000) % 3_600_000_000) as u32;
            let p = data_packet(std::array::from_fn(az), ts, 0x37, 0x22, |b, c| {
                if b == 0 && c == 1 {
                    (2500, 7)
                } else {
                    (5000, 50)
                }
            });
            (unix0_us + t_ns / 1000, 2368, p)
        })
        .collect()
}

#[test]
fn one_point_by_hand() {
    // Block azimuth 30.00 degrees, step to the next block 0.40 degrees; channel 1 = laser 1
    // (+1 degree, vertical offset -0.7 mm), fired 2.304 us into the block; 5 m.
    let packet = data_packet(
        std::array::from_fn(|b| 3000 + 40 * b as u16),
        1_000_000,
        0x37,
        0x22,
        |b, c| {
            if b == 0 && c == 1 {
                (2500, 7)
            } else {
                (0, 0)
            }
        },
    );
    let bytes = pcap(&[(1_600_000_000_000_000, 2368, packet)]);
    let (sweeps, stats, _) = decode_bytes(&bytes, &Options::default());
    assert_eq!(stats.points, 1);
    let p = sweeps[0].points[0];
    let az = (30.0f64 + 0.40 * 2.304 / 110.592).to_radians();
    let (w, r, off) = (1f64.to_radians(), 5.0, -0.0007);
    // VLP-16 manual geometry with the vertical offset along z, perpendicular to the beam.
    let xy = r * w.cos() - off * w.sin();
    let want = [xy * az.sin(), xy * az.cos(), r * w.sin() + off * w.cos()];
    for (got, want) in [p.x_m, p.y_m, p.z_m].iter().zip(want) {
        assert!((*got as f64 - want).abs() < 2e-6, "{got} vs {want}");
    }
    assert_eq!((p.intensity, p.laser_id), (7, 1));
    assert_eq!(p.sensor_micros.0, 1_000_002);
    assert_eq!(p.azimuth_cdeg, 3000);
}

#[test]
fn dual_return_pairs() {
    // Blocks (2k, 2k+1) share a firing: 2k the last echo, 2k+1 the strongest.
    let packet = data_packet(
        std::array::from_fn(|b| 1000 + 80 * (b / 2) as u16),
        2_000_000,
        0x39,
        0x22,
        |b, c| {
            let last = b % 2 == 0;
            match c {
                0 => (3000, 40),                           // identical echoes
                1 => (if last { 5000 } else { 3000 }, 60), // strongest is the nearer one
                2 => (if last { 4000 } else { 0 }, 10),    // only a last echo
                _ => (0, 0),
            }
        },
    );
    let bytes = pcap(&[(1_600_000_000_000_000, 2368, packet)]);
    let (sweeps, stats, _) = decode_bytes(&bytes, &Options::default());
    // Per firing: 1 identical + 2 distinct + 1 single = 4 points; 6 firings.
    assert_eq!(stats.points, 24);
    let pts = &sweeps[0].points;
    let firing0: Vec<_> = pts.iter().filter(|p| p.time == pts[0].time).collect();
    assert_eq!(
        firing0.len(),
        1,
        "the identical echoes of channel 0 are one point"
    );
    let ch = |laser: u8, strongest: bool| {
        pts.iter()
            .find(|p| {
                p.laser_id == laser
                    && p.ret.is_strongest() == strongest
                    && p.time.as_nanos() < pts[0].time.as_nanos() + 100_000
            })
            .copied()
    };
    let same = ch(0, true).unwrap();
    assert!(same.ret.is_identical() && same.ret.is_last() && same.ret.count() == 1);
    let far = ch(1, false).unwrap();
    let near = ch(1, true).unwrap();
    assert_eq!((near.ret.number(), near.ret.count()), (1, 2));
    assert_eq!((far.ret.number(), far.ret.count()), (2, 2));
    assert_eq!(near.time, far.time, "both echoes of one firing");
    let lone = ch(2, false).unwrap();
    assert_eq!(
        (lone.ret.number(), lone.ret.count(), lone.ret.is_last()),
        (1, 1, true)
    );
    // Block pair 1 fires one VLP-16 block period (110.592 us) after pair 0.
    let t1 = pts.iter().filter(|p| p.laser_id == 0).nth(1).unwrap().time;
    assert_eq!(t1.as_nanos() - same.time.as_nanos(), 110_592);
}

#[test]
fn top_of_the_hour_on_the_capture_clock() {
    // 100 packets from 50 packets before the top of the hour; host clock exact.
    let hour = UtcTime::from_civil(2019, 10, 14, 19, 0, 0, 0).unwrap();
    let toh0 = 3_600_000_000 - 50 * 1327;
    let unix0 = hour.as_nanos() / 1000 - 50 * 1327;
    let bytes = pcap(&stream(100, toh0, unix0, &[]));
    let (sweeps, stats, r) = decode_bytes(&bytes, &Options::default());
    assert_eq!(r.time_source(), TimeSource::CaptureHour);
    assert_eq!(
        (stats.dropped_packets, stats.time_gaps, stats.time_backwards),
        (0, 0, 0)
    );
    let times: Vec<i64> = sweeps
        .iter()
        .flat_map(|f| f.points.iter().map(|p| p.time.as_nanos()))
        .collect();
    assert!(
        times.windows(2).all(|w| w[1] >= w[0]),
        "time runs on across the hour"
    );
    let (first, last) = r.time_span().unwrap();
    let want_first = GpsTime::from_utc(UtcTime::from_nanos(
        (hour.as_nanos() / 1000 - 50 * 1327) * 1000,
    ));
    assert_eq!(first, want_first);
    assert!((last.as_nanos() - first.as_nanos() - 99 * PERIOD_NS).abs() < 100_000);
    assert!(sweeps
        .iter()
        .any(|f| f.points.iter().any(|p| p.sensor_micros.0 < 1_000_000)));
}

#[test]
fn midnight_with_gps_time_and_a_host_clock_20_minutes_off() {
    // GPRMC at 23:59:59 on 2019-12-31 with PPS locked; the host clock is 20 min slow.
    let midnight = UtcTime::from_civil(2020, 1, 1, 0, 0, 0, 0).unwrap();
    let toh0 = 3_600_000_000 - 800_000; // 23:59:59.2
    let host0 = midnight.as_nanos() / 1000 - 800_000 - 20 * 60 * 1_000_000;
    let mut records = stream(1200, toh0, host0, &[]);
    let rmc = nmea("GPRMC,235959.00,A,4729.8740,N,01902.4120,E,0.5,90.0,311219,,,A");
    records.insert(
        3,
        (host0 + 4000, 8308, position_packet(toh0 + 4000, 2, &rmc)),
    );
    let bytes = pcap(&records);
    let (_, stats, r) = decode_bytes(&bytes, &Options::default());
    assert_eq!(r.time_source(), TimeSource::GpsPps);
    assert_eq!(stats.time_gaps, 0);
    let (first, last) = r.time_span().unwrap();
    assert_eq!(first.to_utc().to_string(), "2019-12-31T23:59:59.200000Z");
    assert!(
        last.to_utc()
            .to_string()
            .starts_with("2020-01-01T00:00:00.7"),
        "{}",
        last.to_utc()
    );
    let host = r.host_clock_minus_utc_s().unwrap();
    assert!((host + 1200.0).abs() < 0.01, "{host}");
    // GPS - UTC was 18 s.
    assert_eq!(
        first.as_nanos() - (first.to_utc().as_nanos() - 315_964_800_000_000_000),
        18_000_000_000
    );
}

#[test]
fn lost_packets_are_counted_on_their_sweep() {
    let bytes = pcap(&stream(
        200,
        1_000_000_000,
        1_600_000_000_000_000,
        &[40, 41, 42],
    ));
    let (sweeps, stats, _) = decode_bytes(&bytes, &Options::default());
    assert_eq!((stats.dropped_packets, stats.time_gaps), (3, 1));
    assert_eq!(stats.data_packets, 197);
    let lossy: Vec<_> = sweeps.iter().filter(|f| f.dropped_packets > 0).collect();
    assert_eq!(lossy.len(), 1);
    assert_eq!(lossy[0].dropped_packets, 3);
    assert!(!lossy[0].complete);
    // 200 packets x 1.327 ms at 10 Hz: sweeps 0 (partial), 1 (lossy), 2 complete, 3 partial.
    assert_eq!(sweeps.iter().filter(|f| f.complete).count(), 1);
}

#[test]
fn cut_azimuth_moves_the_sweep_boundary() {
    let bytes = pcap(&stream(200, 1_000_000_000, 1_600_000_000_000_000, &[]));
    let options = Options {
        cut_azimuth_cdeg: 18_000,
        ..Options::default()
    };
    let (sweeps, _, _) = decode_bytes(&bytes, &options);
    for f in &sweeps[1..] {
        let first = f.points[0].azimuth_cdeg;
        assert!(
            (18_000..18_100).contains(&first),
            "sweep {} starts at {first}",
            f.index
        );
    }
}

#[test]
fn a_wrongly_forced_model_is_an_error() {
    let bytes = pcap(&stream(50, 1_000_000_000, 1_600_000_000_000_000, &[]));
    let options = Options {
        model: Some(Model::Hdl32e),
        ..Options::default()
    };
    let err = SweepReader::from_slice("forced.pcap", &bytes, &options)
        .err()
        .expect("error");
    assert!(matches!(err, Error::ModelMismatch { .. }), "{err}");
    let text = err.to_string();
    assert!(
        text.contains("forced.pcap") && text.contains("HDL-32E") && text.contains("VLP-16"),
        "{text}"
    );
    // The geometry of the right model is used when forced correctly.
    let ok = Options {
        model: Some(Model::Vlp16),
        ..Options::default()
    };
    assert!(SweepReader::from_slice("forced.pcap", &bytes, &ok).is_ok());
    assert_eq!(Calibration::factory(Model::Vlp16).lasers.len(), 16);
}
