//! Captures as real rigs spoil them, built from simulated drives by test code: the sensor
//! clock stepping mid-capture, two sensors in one capture. Each either processes to the
//! accuracy of the clean capture or is refused with a message that says why.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use crate::util::{lidarfuse, real, record_offsets, refused, scratch, text};

/// UDP payload lengths of VLP-16 data and position packets, and where their sensor timestamp
/// (microseconds past the hour, little-endian) sits in them (VLP-16 manual, 9.3 and 9.4).
const DATA_LEN: usize = 1206;
const POSITION_LEN: usize = 512;
const DATA_TIME_AT: usize = 1200;
const POSITION_TIME_AT: usize = 198;

/// Ethernet + IPv4 + UDP headers before the payload in the simulator's records, bytes.
const HEADERS: usize = 42;

/// A 12 s simulated drive, made once for this module.
fn drive() -> &'static Path {
    static SIM: OnceLock<PathBuf> = OnceLock::new();
    SIM.get_or_init(|| {
        let dir = scratch("capture-faults-drive");
        let o = lidarfuse(&["simulate", "-o", dir.to_str().unwrap(), "--duration", "12"]);
        assert!(o.status.success(), "{}", text(&o.stderr));
        dir
    })
}

/// The UDP payload range of each record of a classic pcap.
fn payloads(b: &[u8]) -> Vec<std::ops::Range<usize>> {
    record_offsets(b)
        .into_iter()
        .map(|at| {
            let caplen = u32::from_le_bytes(b[at + 8..at + 12].try_into().unwrap()) as usize;
            at + 16 + HEADERS..at + 16 + caplen
        })
        .collect()
}

/// Steps the sensor clock by `step_s` from `from` (a share of the records) on: every data and
/// position packet's timestamp moves, the GPS's `$GPRMC` (true time) does not.
fn step_clock(capture: &[u8], from: f64, step_s: f64) -> Vec<u8> {
    let mut b = capture.to_vec();
    let records = payloads(&b);
    let first = (records.len() as f64 * from) as usize;
    for r in &records[first..] {
        let at = match r.len() {
            DATA_LEN => r.start + DATA_TIME_AT,
            POSITION_LEN => r.start + POSITION_TIME_AT,
            _ => continue,
        };
        let us = u32::from_le_bytes(b[at..at + 4].try_into().unwrap());
        let moved = (i64::from(us) + (step_s * 1e6) as i64).rem_euclid(3_600_000_000);
        b[at..at + 4].copy_from_slice(&(moved as u32).to_le_bytes());
    }
    b
}

/// Processes `capture` with the drive's RTK log into `dir`; the summary and warnings (stdout
/// and stderr) and the RTK-fixed RMSE against the truth, metres.
fn process_and_score(capture: &Path, dir: &Path) -> (String, f64) {
    let sim = drive();
    let cloud = dir.join(format!(
        "{}.las",
        capture.file_stem().unwrap().to_string_lossy()
    ));
    let o = lidarfuse(&[
        "process",
        capture.to_str().unwrap(),
        "--gnss",
        sim.join("rtk.nmea").to_str().unwrap(),
        "-o",
        cloud.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let e = lidarfuse(&[
        "eval",
        cloud.to_str().unwrap(),
        "--scene",
        sim.join("scene.json").to_str().unwrap(),
        "--truth",
        sim.join("truth.csv").to_str().unwrap(),
        "--json",
    ]);
    assert!(e.status.success(), "{}", text(&e.stderr));
    let v: serde_json::Value = serde_json::from_slice(&e.stdout).unwrap();
    assert_eq!(v["by_rtk_state"][0]["state"], "RTK fixed");
    let rmse = v["by_rtk_state"][0]["score"]["rmse_m"].as_f64().unwrap();
    (text(&o.stdout) + &text(&o.stderr), rmse)
}

/// The sensor clock stepping 2 s back (or 1.5 s on) mid-capture is found against the capture
/// clock and repaired: the cloud scores as the clean capture's does, and the summary says so.
/// Unrepaired, the step back turned an RTK-fixed RMSE of 0.034 m into 0.55 m with exit 0 and
/// no warning.
#[test]
fn a_sensor_clock_step_is_repaired() {
    let dir = scratch("capture-faults-step");
    let clean = std::fs::read(drive().join("capture.pcap")).unwrap();
    let (_, clean_rmse) = process_and_score(&drive().join("capture.pcap"), &dir);
    for (step_s, name) in [(-2.0, "back.pcap"), (1.5, "on.pcap")] {
        let path = dir.join(name);
        std::fs::write(&path, step_clock(&clean, 0.5, step_s)).unwrap();
        let (said, rmse) = process_and_score(&path, &dir);
        assert!(
            said.contains(&format!(
                "sensor clock steps 1 (repaired from the capture clock, {:+.3} s in all)",
                -step_s
            )),
            "{said}"
        );
        assert!(
            rmse <= clean_rmse * 1.1 + 0.005,
            "step {step_s} s: RMSE {rmse} m, clean {clean_rmse} m"
        );
    }
}

/// Moves the capture clock (each classic-pcap record's time) by `step_s` from `from` (a share
/// of the records) on, as a laptop's clock corrected by NTP mid-capture; the packets' own
/// times and their `$GPRMC` do not move.
fn step_capture_clock(capture: &[u8], from: f64, step_s: f64) -> Vec<u8> {
    let mut b = capture.to_vec();
    let records = record_offsets(&b);
    let first = (records.len() as f64 * from) as usize;
    for &at in &records[first..] {
        let sec = i64::from(u32::from_le_bytes(b[at..at + 4].try_into().unwrap()));
        let us = i64::from(u32::from_le_bytes(b[at + 4..at + 8].try_into().unwrap()));
        let t = sec * 1_000_000 + us + (step_s * 1e6) as i64;
        b[at..at + 4].copy_from_slice(&((t / 1_000_000) as u32).to_le_bytes());
        b[at + 4..at + 8].copy_from_slice(&((t % 1_000_000) as u32).to_le_bytes());
    }
    b
}

/// The capture clock stepping mid-capture (2 h on or back, 7 s on, 30 s back) while the
/// sensor's clock holds to its GPS: the sensor's time is kept, every sweep is placed, the cloud
/// scores as the clean capture's does, and the summary says which clock stepped. Taken for a
/// step of the sensor clock, a 2 h step dated the capture over 7 210 s and dropped half of it
/// with exit 0.
#[test]
fn a_capture_clock_step_keeps_the_sensor_time() {
    let dir = scratch("capture-faults-capture-step");
    let clean = std::fs::read(drive().join("capture.pcap")).unwrap();
    let (_, clean_rmse) = process_and_score(&drive().join("capture.pcap"), &dir);
    for (step_s, name) in [
        (7200.0, "on2h.pcap"),
        (-7200.0, "back2h.pcap"),
        (7.0, "on7s.pcap"),
        (-30.0, "back30s.pcap"),
    ] {
        let path = dir.join(name);
        std::fs::write(&path, step_capture_clock(&clean, 0.5, step_s)).unwrap();
        let (said, rmse) = process_and_score(&path, &dir);
        assert!(
            said.contains(&format!(
                "capture clock steps 1 (the sensor's GPS-locked time kept, {step_s:+.3} s in all)"
            )),
            "{said}"
        );
        assert!(said.contains(" 0 outside the trajectory"), "{name}: {said}");
        assert!(
            said.contains(&format!(
                "the capture clock stepped 1 time(s), {step_s:+.3} s in all"
            )),
            "said on stderr: {said}"
        );
        let report = dir.join(format!("{}.report.json", name.trim_end_matches(".pcap")));
        let report: serde_json::Value =
            serde_json::from_slice(&std::fs::read(report).unwrap()).unwrap();
        assert_eq!(report["capture"]["capture_clock_steps"], 1);
        assert!(
            report["lost"]["share"].as_f64().unwrap() < 0.01,
            "{}",
            report["lost"]
        );
        assert!(
            rmse <= clean_rmse * 1.1 + 0.005,
            "step {step_s} s: RMSE {rmse} m, clean {clean_rmse} m"
        );
    }
}

/// The same with a real VLP-16 capture (mrpt-velodyne, PPS locked, `$GPRMC` in every
/// position packet): with its capture times stepped 2 h on or back half way, `info` dates it
/// as the clean capture (08:18:02.340595 to 08:18:02.728110 UTC, SOURCE.md's times) and says
/// the capture clock stepped.
#[test]
fn a_real_capture_with_stepped_capture_times_keeps_its_dates() {
    let dir = scratch("capture-faults-real-step");
    let clean = std::fs::read(real("mrpt-velodyne/sample_velodyne_vlp16_gps.pcap")).unwrap();
    for step_s in [7200.0, -7200.0] {
        let path = dir.join(format!("stepped{step_s}.pcap"));
        std::fs::write(&path, step_capture_clock(&clean, 0.5, step_s)).unwrap();
        let o = lidarfuse(&["info", path.to_str().unwrap()]);
        assert!(o.status.success(), "{}", text(&o.stderr));
        let said = text(&o.stdout);
        assert!(
            said.contains(
                "2016-01-21T08:18:02.340595Z .. 2016-01-21T08:18:02.728110Z UTC (0.388 s)"
            ),
            "{said}"
        );
        assert!(
            said.contains(&format!(
                "capture clock steps 1 (the sensor's GPS-locked time kept, {step_s:+.3} s in all)"
            )),
            "{said}"
        );
    }
}

/// A run that loses more than 1 % of the capture's points (here the LiDAR's time put 6 s
/// late, so the last 6 s lie outside the trajectory) says so on stderr even with `-q`, with
/// exit 0; with `--strict` it exits 1 (the files written all the same). A clean run says
/// nothing. Before, the only hint was on stdout, which `-q` hides.
#[test]
fn a_run_losing_points_says_so_even_when_quiet() {
    let dir = scratch("capture-faults-lost");
    let sim = drive();
    let run = |extra: &[&str]| {
        let mut args: Vec<String> = vec![
            "process".into(),
            sim.join("capture.pcap").to_str().unwrap().to_owned(),
            "--gnss".into(),
            sim.join("rtk.nmea").to_str().unwrap().to_owned(),
            "-o".into(),
            dir.join("cloud.las").to_str().unwrap().to_owned(),
            "-q".into(),
        ];
        args.extend(extra.iter().map(|s| s.to_string()));
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        lidarfuse(&args)
    };
    let clean = run(&[]);
    assert!(
        clean.status.success() && clean.stderr.is_empty(),
        "{}",
        text(&clean.stderr)
    );
    let late = run(&["--lidar-time-offset", "6"]);
    let said = text(&late.stderr);
    assert!(late.status.success(), "{said}");
    assert!(
        said.starts_with("lidarfuse: warning: ")
            && said.contains("% of the capture's points")
            && said.contains("in sweeps outside the trajectory"),
        "{said}"
    );
    let report: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("cloud.report.json")).unwrap()).unwrap();
    let share = report["lost"]["share"].as_f64().unwrap();
    assert!((0.4..0.6).contains(&share), "6 s of 12 lost: {share}");
    std::fs::remove_file(dir.join("cloud.las")).unwrap();
    let strict = run(&["--lidar-time-offset", "6", "--strict"]);
    assert_eq!(strict.status.code(), Some(1), "{}", text(&strict.stderr));
    assert!(text(&strict.stderr).contains("--strict allows at most 1 %"));
    assert!(
        dir.join("cloud.las").exists(),
        "the files are written all the same"
    );
    let strict_clean = run(&["--strict"]);
    assert!(
        strict_clean.status.success(),
        "{}",
        text(&strict_clean.stderr)
    );
}

/// A second sensor's 6 s capture made 749 s later on its own clock, for merging into the
/// drive's capture.
fn other_sensor() -> &'static Path {
    static SIM: OnceLock<PathBuf> = OnceLock::new();
    SIM.get_or_init(|| {
        let dir = scratch("capture-faults-other");
        let o = lidarfuse(&[
            "simulate",
            "-o",
            dir.to_str().unwrap(),
            "--duration",
            "6",
            "--seed",
            "2",
            "--start",
            "2019-10-14T18:52:29Z",
        ]);
        assert!(o.status.success(), "{}", text(&o.stderr));
        dir
    })
}

/// The records of two classic pcap captures merged in capture-time order, as one host
/// recording two sensors would write them: `b`'s capture times moved by `shift_s`, its IPv4
/// source address replaced by `b_addr` where given.
fn merge(a: &[u8], b: &[u8], shift_s: i64, b_addr: Option<[u8; 4]>) -> Vec<u8> {
    let mut records: Vec<((u32, u32), usize, Vec<u8>)> = Vec::new();
    for (k, bytes) in [a, b].into_iter().enumerate() {
        for at in record_offsets(bytes) {
            let caplen = u32::from_le_bytes(bytes[at + 8..at + 12].try_into().unwrap()) as usize;
            let mut r = bytes[at..at + 16 + caplen].to_vec();
            if k == 1 {
                let sec = u32::from_le_bytes(r[0..4].try_into().unwrap()) as i64 + shift_s;
                r[0..4].copy_from_slice(&(sec as u32).to_le_bytes());
                if let Some(addr) = b_addr {
                    // Ethernet (14 bytes), then the IPv4 source address at 12 into its header.
                    r[16 + 26..16 + 30].copy_from_slice(&addr);
                }
            }
            let ts = (
                u32::from_le_bytes(r[0..4].try_into().unwrap()),
                u32::from_le_bytes(r[4..8].try_into().unwrap()),
            );
            records.push((ts, k, r));
        }
    }
    records.sort_by_key(|(ts, k, _)| (*ts, *k));
    let mut out = a[..24].to_vec();
    for (_, _, r) in records {
        out.extend_from_slice(&r);
    }
    out
}

/// Two sensors in one capture, recorded by one host, the second on a clock 749 s off. From two
/// addresses: the one with most packets is decoded, with time from its own position packets,
/// and the summary says so (before, time came from the other sensor's GPRMC, 749 s off,
/// reported as "GPS with PPS locked"). From one address: refused, saying why (before, the two
/// were merged into sweeps of 692 points, "skipped nothing").
#[test]
fn two_sensors_in_one_capture() {
    let dir = scratch("capture-faults-two");
    let a = std::fs::read(drive().join("capture.pcap")).unwrap();
    let b = std::fs::read(other_sensor().join("capture.pcap")).unwrap();
    let (_, clean_rmse) = process_and_score(&drive().join("capture.pcap"), &dir);
    let two = dir.join("two-addresses.pcap");
    std::fs::write(&two, merge(&a, &b, -749, Some([192, 168, 1, 202]))).unwrap();
    let (said, rmse) = process_and_score(&two, &dir);
    assert!(
        said.contains("capture: 2 sensors: 192.168.1.201 (")
            && said.contains("decoding 192.168.1.201, the one with most packets"),
        "{said}"
    );
    assert!(
        rmse <= clean_rmse * 1.1 + 0.005,
        "RMSE {rmse} m, clean {clean_rmse} m"
    );

    let one = dir.join("one-address.pcap");
    std::fs::write(&one, merge(&a, &b, -749, None)).unwrap();
    let err = refused(&[
        "process",
        one.to_str().unwrap(),
        "--gnss",
        drive().join("rtk.nmea").to_str().unwrap(),
        "-o",
        dir.join("one.las").to_str().unwrap(),
    ]);
    assert!(err.contains("packets of two clocks interleaved"), "{err}");
}
