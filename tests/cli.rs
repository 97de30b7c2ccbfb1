//! The `lidarfuse` binary: exit codes, one-line errors naming the file, no output left behind
//! on failure.

use std::process::Command;

use crate::util::{lidarfuse, pcap, real, refused, scratch, text};

/// `--version` names the commit built and the features enabled, on every subcommand too.
#[test]
fn version_names_commit_and_features() {
    for args in [&["--version"][..], &["info", "--version"][..]] {
        let out = lidarfuse(args);
        assert!(out.status.success());
        let v = text(&out.stdout);
        let rest = v
            .split_once(" (commit ")
            .map(|(_, r)| r)
            .unwrap_or_else(|| panic!("{v}"));
        let (commit, features) = rest
            .split_once(", features: ")
            .unwrap_or_else(|| panic!("{v}"));
        let hash = commit.trim_end_matches("-modified");
        assert!(
            hash == "unknown" || (hash.len() == 12 && hash.bytes().all(|b| b.is_ascii_hexdigit())),
            "{v}"
        );
        let expected = if cfg!(feature = "proj") {
            "proj)"
        } else {
            "none)"
        };
        assert_eq!(features.trim_end(), expected, "{v}");
    }
}

#[test]
fn info_text_and_json() {
    let cap = real("mrpt-velodyne/sample_velodyne_vlp16_gps.pcap");
    let out = lidarfuse(&["info", cap.to_str().unwrap()]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let s = text(&out.stdout);
    assert!(
        s.contains("VLP-16") && s.contains("GPS ($GPRMC with PPS locked)"),
        "{s}"
    );
    assert!(s.contains("2016-01-21T08:18:02.340595Z"), "{s}");
    let out = lidarfuse(&["info", "--json", cap.to_str().unwrap()]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    assert_eq!(v["sweeps"]["total"], 5);
    assert_eq!(v["stats"]["data_packets"], 293);
    // The name the --model flag takes.
    assert_eq!(v["detection"]["model"], "vlp16");
}

#[test]
fn decode_writes_every_point_of_the_chosen_sweeps() {
    let dir = scratch("cli-decode");
    let out_csv = dir.join("points.csv");
    let cap = real("mrpt-velodyne/sample_velodyne_vlp16_gps.pcap");
    let out = lidarfuse(&[
        "decode",
        cap.to_str().unwrap(),
        "-o",
        out_csv.to_str().unwrap(),
        "--sweeps",
        "1..3",
    ]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let csv = std::fs::read_to_string(&out_csv).unwrap();
    let mut lines = csv.lines();
    assert!(lines.next().unwrap().starts_with("sweep,x_m,y_m,z_m,"));
    // Sweeps 1 and 2 hold 18561 + 18554 points (mrpt-velodyne/SOURCE.md).
    assert_eq!(lines.clone().count(), 18561 + 18554);
    assert!(lines.next().unwrap().starts_with("1,"));
    let names: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names.len(), 1, "no temporary file left: {names:?}");
}

#[test]
fn bad_input_is_one_line_naming_the_file_and_exits_1() {
    let dir = scratch("cli-bad");
    let garbage = dir.join("garbage.pcap");
    std::fs::write(&garbage, b"this is not a capture at all").unwrap();
    let no_velodyne = dir.join("dns.pcap");
    let mut payload = vec![0u8; 60];
    payload[0] = 1;
    std::fs::write(&no_velodyne, pcap(&[(1_600_000_000_000_000, 53, payload)])).unwrap();
    let truncated_header = dir.join("short.pcap");
    std::fs::write(&truncated_header, [0xD4, 0xC3, 0xB2, 0xA1, 2, 0]).unwrap();
    let missing = dir.join("missing.pcap");
    let cases = [
        (&garbage, "not a pcap or pcapng capture"),
        (&no_velodyne, "no Velodyne data packets"),
        (&truncated_header, "short.pcap"),
        (&missing, "missing.pcap"),
    ];
    for (path, expect) in cases {
        for cmd in ["info", "decode"] {
            let out_csv = dir.join("out.csv");
            let out = if cmd == "info" {
                lidarfuse(&["info", path.to_str().unwrap()])
            } else {
                lidarfuse(&[
                    "decode",
                    path.to_str().unwrap(),
                    "-o",
                    out_csv.to_str().unwrap(),
                ])
            };
            let err = text(&out.stderr);
            assert_eq!(
                out.status.code(),
                Some(1),
                "{cmd} {}: {err}",
                path.display()
            );
            assert_eq!(err.lines().count(), 1, "one line: {err}");
            assert!(
                err.contains(path.file_name().unwrap().to_str().unwrap()),
                "{err}"
            );
            assert!(err.contains(expect), "{err}");
            assert!(!out_csv.exists(), "no output file after a failure");
        }
    }
    // A wrongly forced model names the packet's byte offset.
    let cap = real("mrpt-velodyne/sample_velodyne_vlp16_gps.pcap");
    let out = lidarfuse(&["info", cap.to_str().unwrap(), "--model", "hdl32e"]);
    let err = text(&out.stderr);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        err.contains("byte offset") && err.contains("HDL-32E was forced"),
        "{err}"
    );
    // Usage errors exit 2.
    assert_eq!(lidarfuse(&["info"]).status.code(), Some(2));
    assert_eq!(
        lidarfuse(&["info", "x.pcap", "--model", "hdl64"])
            .status
            .code(),
        Some(2)
    );
}

#[test]
fn help_documents_the_commands() {
    let out = lidarfuse(&["--help"]);
    assert!(out.status.success());
    let s = text(&out.stdout);
    assert!(s.contains("info") && s.contains("decode"));
    let out = lidarfuse(&["decode", "--help"]);
    let s = text(&out.stdout);
    for flag in [
        "--sweeps",
        "--model",
        "--calibration",
        "--ros-frame",
        "--start-time",
        "--cut-azimuth",
    ] {
        assert!(s.contains(flag), "{flag} missing from decode --help");
    }
}

/// `lidarfuse trajectory --gnss LOG EXTRA... -o OUT`.
fn trajectory_of(
    log: &std::path::Path,
    extra: &[&str],
    out: &std::path::Path,
) -> std::process::Output {
    let (log, out) = (log.to_str().unwrap(), out.to_str().unwrap());
    let mut args = vec!["trajectory", "--gnss", log];
    args.extend_from_slice(extra);
    args.extend(["-o", out]);
    lidarfuse(&args)
}

/// `lidarfuse trajectory` on the Garmin drive: every fix becomes a row in UTM 11N, the summary
/// names the source, and GeoJSON is valid JSON with a LineString in WGS84.
#[test]
fn trajectory_csv_geojson_and_summary() {
    let dir = scratch("cli-trajectory");
    let log = real("gnss-nmea-nmeaparser/NmeaSampleData.txt");
    let csv = dir.join("traj.csv");
    let out = trajectory_of(&log, &["--motion", "car"], &csv);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let s = text(&out.stdout);
    assert!(
        s.contains("4469 fixes read") && s.contains("EPSG:32611"),
        "{s}"
    );
    let rows = std::fs::read_to_string(&csv).unwrap();
    assert_eq!(rows.lines().count(), 1 + 4469);
    assert!(rows.starts_with("gps_time_s,utc,x_m,y_m,z_m,"));

    let gj = dir.join("traj.geojson");
    let out = trajectory_of(&log, &["--rate", "0.1", "--json"], &gj);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let summary: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON summary");
    assert_eq!(summary["logs"][0]["fixes"], 4469);
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&gj).unwrap()).expect("GeoJSON");
    let line = &v["features"][0]["geometry"];
    assert_eq!(line["type"], "LineString");
    let first = &line["coordinates"][0];
    assert!(
        (first[0].as_f64().unwrap() + 119.7656).abs() < 1e-3
            && (first[1].as_f64().unwrap() - 39.4328).abs() < 1e-3
    );
    // 3 h 4 min at 0.1 Hz.
    assert_eq!(summary["samples"].as_u64().unwrap(), 11_038 / 10 + 1);
}

/// `lidarfuse trajectory -o x.tum|x.kitti|x.sbet` on the Garmin drive: the track's poses, one
/// per CSV row at the same times and positions, their axes' forward (y) direction at the CSV's
/// heading and pitch to its rounding (computed back from the quaternion and from the matrix
/// column by hand);
/// KITTI's times beside it; the SBET a 136-byte record per row; any other extension refused
/// by name.
#[test]
fn trajectory_poses_tum_kitti_sbet() {
    let dir = scratch("cli-trajectory-poses");
    let log = real("gnss-nmea-nmeaparser/NmeaSampleData.txt");
    let run = |name: &str| {
        let path = dir.join(name);
        let out = trajectory_of(&log, &["--motion", "car", "--rate", "0.05"], &path);
        assert!(out.status.success(), "{name}: {}", text(&out.stderr));
        std::fs::read(&path).unwrap()
    };
    let numbers = |line: &str, sep: char| -> Vec<f64> {
        line.split(sep)
            .map(|v| v.trim().parse().unwrap_or(f64::NAN))
            .collect()
    };
    let csv = String::from_utf8(run("t.csv")).unwrap();
    let rows: Vec<Vec<f64>> = csv.lines().skip(1).map(|l| numbers(l, ',')).collect();
    assert!(rows.len() > 500, "{} rows", rows.len());
    let tum = String::from_utf8(run("t.tum")).unwrap();
    let kitti = String::from_utf8(run("t.kitti")).unwrap();
    let times = std::fs::read_to_string(dir.join("t.times")).unwrap();
    assert_eq!(tum.lines().count(), rows.len());
    assert_eq!(kitti.lines().count(), rows.len());
    assert_eq!(times.lines().count(), rows.len());
    let forward = |heading_deg: f64, pitch_deg: f64| {
        let (h, p) = (heading_deg.to_radians(), pitch_deg.to_radians());
        [h.sin() * p.cos(), h.cos() * p.cos(), p.sin()]
    };
    for (((row, t), k), time) in rows
        .iter()
        .zip(tum.lines())
        .zip(kitti.lines())
        .zip(times.lines())
    {
        let (t, k) = (numbers(t, ' '), numbers(k, ' '));
        let want = forward(row[11], row[14]);
        // TUM: time, x, y, z, then the quaternion; its y axis is the second column of R(q).
        assert!(
            (t[0] - row[0]).abs() < 1e-6 && (time.parse::<f64>().unwrap() - row[0]).abs() < 1e-6
        );
        for i in 0..3 {
            assert!((t[1 + i] - row[2 + i]).abs() < 1e-3, "{t:?} {row:?}");
            assert!((k[4 * i + 3] - row[2 + i]).abs() < 1e-3, "{k:?} {row:?}");
        }
        let [x, y, z, w] = [t[4], t[5], t[6], t[7]];
        let y_axis = [
            2.0 * (x * y - w * z),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z + w * x),
        ];
        let column = [k[1], k[5], k[9]];
        for got in [y_axis, column] {
            let off: f64 = (0..3)
                .map(|i| (got[i] - want[i]).powi(2))
                .sum::<f64>()
                .sqrt();
            // The CSV rounds the heading to 0.001 and the pitch to 0.01 degree (1.7e-4 rad).
            assert!(
                off < 1.8e-4,
                "{got:?} against {want:?} (heading {}, pitch {})",
                row[11],
                row[14]
            );
        }
    }
    assert_eq!(run("t.sbet").len(), 136 * rows.len());
    let bad = dir.join("t.txt");
    let out = trajectory_of(&log, &[], &bad);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        text(&out.stderr).contains("t.txt") && text(&out.stderr).contains(".kitti"),
        "{}",
        text(&out.stderr)
    );
}

/// Bad GNSS input: a clear one-line error naming the file, exit code 1, no output left behind.
#[test]
fn trajectory_bad_input() {
    let dir = scratch("cli-trajectory-bad");
    let out_csv = dir.join("traj.csv");
    let empty = dir.join("empty.nmea");
    std::fs::write(&empty, "").unwrap();
    let junk = dir.join("junk.csv");
    std::fs::write(&junk, "a,b,c\n1,2,3\n").unwrap();
    let log = real("gnss-nmea-gpsd/skytraq-dgps.log");
    for (args, needle) in [
        (vec!["--gnss", empty.to_str().unwrap()], "empty.nmea"),
        (vec!["--gnss", junk.to_str().unwrap()], "junk.csv"),
        (vec!["--gnss", "/nonexistent/x.nmea"], "/nonexistent/x.nmea"),
        (
            vec!["--gnss", log.to_str().unwrap(), "--crs", "EPSG:1"],
            "EPSG:1",
        ),
        (
            vec!["--gnss", log.to_str().unwrap(), "--crs", "EPSG:4326"],
            "not a projected CRS",
        ),
    ] {
        let mut all = vec!["trajectory"];
        all.extend(args);
        all.extend(["-o", out_csv.to_str().unwrap()]);
        let out = lidarfuse(&all);
        assert_eq!(out.status.code(), Some(1), "{all:?}");
        let err = text(&out.stderr);
        assert!(
            err.contains(needle) && err.lines().count() == 1,
            "{all:?}: {err}"
        );
        assert!(
            std::fs::read_dir(&dir)
                .unwrap()
                .all(|e| e.unwrap().path() != out_csv),
            "{all:?}"
        );
    }
    let out = lidarfuse(&[
        "trajectory",
        "--gnss",
        log.to_str().unwrap(),
        "--crs",
        "EPSG:x",
        "-o",
        "t.csv",
    ]);
    assert_eq!(out.status.code(), Some(2));
}

/// `--proj` computes the same trajectory through PROJ (to well under a millimetre); without the
/// `proj` feature it is a clear error.
#[test]
fn trajectory_proj_backend() {
    let dir = scratch("cli-trajectory-proj");
    let log = real("gnss-nmea-gpsd/skytraq-dgps.log");
    let run = |extra: &[&str], name: &str| {
        let out_csv = dir.join(name);
        let mut args = vec![
            "trajectory",
            "--gnss",
            log.to_str().unwrap(),
            "--crs",
            "EPSG:32610",
            "-o",
            out_csv.to_str().unwrap(),
        ];
        args.extend(extra);
        (lidarfuse(&args), out_csv)
    };
    let (out, plain) = run(&[], "proj4rs.csv");
    assert!(out.status.success(), "{}", text(&out.stderr));
    let (out, with_proj) = run(&["--proj"], "proj.csv");
    if cfg!(feature = "proj") {
        assert!(out.status.success(), "{}", text(&out.stderr));
        let cols = |p: &std::path::Path| -> Vec<Vec<f64>> {
            std::fs::read_to_string(p)
                .unwrap()
                .lines()
                .skip(1)
                .map(|l| {
                    l.split(',')
                        .skip(2)
                        .take(3)
                        .map(|v| v.parse().unwrap())
                        .collect()
                })
                .collect()
        };
        let (a, b) = (cols(&plain), cols(&with_proj));
        assert_eq!(a.len(), b.len());
        for (x, y) in a.iter().zip(&b) {
            for i in 0..3 {
                // The CSV has 0.1 mm resolution.
                assert!((x[i] - y[i]).abs() <= 2e-4, "{x:?} {y:?}");
            }
        }
    } else {
        assert_eq!(out.status.code(), Some(1));
        assert!(text(&out.stderr).contains("--features proj"));
    }
}

/// `lidarfuse simulate --help` documents every option; a short default run writes the files
/// the other commands read; the same seed gives the same bytes with 1 and 2 threads.
#[test]
fn simulate_help_files_and_determinism() {
    let out = lidarfuse(&["simulate", "--help"]);
    let help = text(&out.stdout);
    for flag in [
        "--output",
        "--scene",
        "--path",
        "--seed",
        "--start",
        "--duration",
        "--format",
        "--range-noise",
        "--rpm",
        "--dual-return",
        "--packet-loss",
        "--host-offset",
        "--host-jitter",
        "--no-position-packets",
        "--lidar-position",
        "--boresight",
        "--lever-arm",
        "--no-float",
        "--no-dropout",
        "--no-resonance",
        "--no-operator",
        "--stonex-utc-offset",
    ] {
        let lines: Vec<&str> = help.lines().collect();
        let at = lines
            .iter()
            .position(|l| {
                l.trim_start().starts_with('-')
                    && l.split_whitespace()
                        .any(|w| w.trim_end_matches(',') == flag)
            })
            .unwrap_or_else(|| panic!("{flag} missing from --help"));
        // The description follows on the flag's line or the lines under it (clap wraps).
        let mut words = lines[at]
            .split_whitespace()
            .filter(|w| !w.starts_with('-') && !w.starts_with('<'))
            .count();
        words += lines[at + 1..]
            .iter()
            .take_while(|l| !l.trim_start().starts_with('-') && !l.trim().is_empty())
            .map(|l| l.split_whitespace().count())
            .sum::<usize>();
        assert!(words >= 3, "{flag} has no description");
    }
    let dir = scratch("cli-simulate");
    let run = |threads: &str, name: &str| {
        let out_dir = dir.join(name);
        let out = Command::new(env!("CARGO_BIN_EXE_lidarfuse"))
            .args([
                "simulate",
                "--duration",
                "2",
                "-o",
                out_dir.to_str().unwrap(),
            ])
            .env("RAYON_NUM_THREADS", threads)
            .output()
            .unwrap();
        assert!(out.status.success(), "{}", text(&out.stderr));
        out_dir
    };
    let (a, b) = (run("1", "one"), run("2", "two"));
    for f in [
        "capture.pcap",
        "rtk.nmea",
        "rtk-stonex.csv",
        "rtk.pos",
        "phone.csv",
        "truth.csv",
        "scene.json",
        "path.json",
    ] {
        let (x, y) = (
            std::fs::read(a.join(f)).unwrap(),
            std::fs::read(b.join(f)).unwrap(),
        );
        assert!(
            !x.is_empty() && x == y,
            "{f} differs between 1 and 2 threads"
        );
    }
    assert!(!std::fs::read_dir(&a).unwrap().any(|e| e
        .unwrap()
        .path()
        .to_string_lossy()
        .ends_with(".tmp")));
    // A run's own scene and drive files reproduce it.
    let again = dir.join("again");
    let out = lidarfuse(&[
        "simulate",
        "--duration",
        "2",
        "-o",
        again.to_str().unwrap(),
        "--scene",
        a.join("scene.json").to_str().unwrap(),
        "--path",
        a.join("path.json").to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert!(
        std::fs::read(again.join("capture.pcap")).unwrap()
            == std::fs::read(a.join("capture.pcap")).unwrap()
    );
    // The capture and logs are what the other commands read.
    let out = lidarfuse(&["info", a.join("capture.pcap").to_str().unwrap(), "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("info JSON");
    assert_eq!(
        v["sweeps"]["total"]
            .as_u64()
            .map(|n| (20..=21).contains(&n)),
        Some(true),
        "{v}"
    );
    let traj = dir.join("traj.csv");
    let out = lidarfuse(&[
        "trajectory",
        "--gnss",
        a.join("rtk.nmea").to_str().unwrap(),
        "--gnss",
        a.join("phone.csv").to_str().unwrap(),
        "-o",
        traj.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", text(&out.stderr));
}

/// `lidarfuse eval --trajectory` on a simulated drive: the RTK trajectory is centimetre-level
/// where RTK is fixed and the error is reported per sample; a trajectory without the truth's
/// time span compares nothing.
#[test]
fn eval_trajectory_against_the_truth() {
    let dir = scratch("cli-eval-trajectory");
    let sim = dir.join("sim");
    let out = lidarfuse(&[
        "simulate",
        "--duration",
        "40",
        "--no-float",
        "-o",
        sim.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let traj = dir.join("rtk.csv");
    let out = lidarfuse(&[
        "trajectory",
        "--gnss",
        sim.join("rtk.nmea").to_str().unwrap(),
        "-o",
        traj.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let out = lidarfuse(&[
        "eval",
        "--scene",
        sim.join("scene.json").to_str().unwrap(),
        "--trajectory",
        traj.to_str().unwrap(),
        "--truth",
        sim.join("truth.csv").to_str().unwrap(),
        "--json",
    ]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let t = &v["trajectory"];
    // One fix a second at whole UTC seconds, 0 s to 40 s inclusive.
    assert_eq!(t["samples"].as_u64(), Some(41));
    // RTK fixed at 1 cm per axis, smoothed: centimetres, also through the stationary start.
    assert!(t["horizontal_rmse_m"].as_f64().unwrap() < 0.02, "{t}");
    assert!(t["vertical_rmse_m"].as_f64().unwrap() < 0.03, "{t}");
    // Scored as the LiDAR instead of the antenna, the 0.3 m lever arm shows up vertically.
    let out = lidarfuse(&[
        "eval",
        "--scene",
        sim.join("scene.json").to_str().unwrap(),
        "--trajectory",
        traj.to_str().unwrap(),
        "--truth",
        sim.join("truth.csv").to_str().unwrap(),
        "--trajectory-point",
        "lidar",
        "--json",
    ]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(
        (v["trajectory"]["vertical_rmse_m"].as_f64().unwrap() - 0.3).abs() < 0.03,
        "{v}"
    );
}

/// A closed pipe (`lidarfuse ... | head -1`) ends the command quietly with status 0: here the
/// reading end is closed before the command prints its first line.
#[test]
fn closed_stdout_is_not_a_panic() {
    let cap = real("vlp16-veloview-test/vlp-16-test-90deg-1-50-frames.pcap");
    let mut child = Command::new(env!("CARGO_BIN_EXE_lidarfuse"))
        .args(["info", cap.to_str().unwrap()])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    assert!(
        !text(&out.stderr).contains("panicked"),
        "{}",
        text(&out.stderr)
    );
}

/// Numbers that mean nothing are refused where they are given, with exit status 2 and the
/// flag named, before any work: `nan`, `inf` and `1e400` (beyond f64) as a time offset, a
/// range, a rate or a simulator setting were taken for 0 or carried into the output, and
/// `--threads 99999999999` spawned threads until the process was killed.
#[test]
fn nonsense_numbers_are_refused() {
    let cap = real("mrpt-velodyne/sample_velodyne_vlp16_gps.pcap");
    let cap = cap.to_str().unwrap();
    let dir = scratch("cli-nonsense-numbers");
    let out = dir.join("cloud.las");
    let out = out.to_str().unwrap();
    // `process` with one more flag and its value; the flag is what the error must name.
    let process = |flag: &'static str, value: &'static str| {
        (
            vec!["process", cap, "--gnss", "x.nmea", "-o", out, flag, value],
            flag,
        )
    };
    let cases: Vec<(Vec<&str>, &str)> = vec![
        process("--lidar-time-offset", "nan"),
        process("--lidar-time-offset", "1e400"),
        process("--max-range", "inf"),
        process("--threads", "99999999999"),
        process("--threads", "0"),
        (
            vec!["decode", cap, "-o", out, "--time-offset", "NaN"],
            "--time-offset",
        ),
        (
            vec!["trajectory", "--gnss", "x.nmea", "-o", out, "--rate", "inf"],
            "--rate",
        ),
        (vec!["simulate", "-o", out, "--rpm", "nan"], "--rpm"),
    ];
    for (args, flag) in cases {
        let o = lidarfuse(&args);
        let said = text(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {said}");
        assert!(said.contains(flag), "{args:?}: {said}");
        assert!(
            said.contains("not a finite number") || said.contains("thread count"),
            "{args:?}: {said}"
        );
    }
    // TOML has nan and inf too: a config holding one is refused, naming the key.
    let cfg = dir.join("nan.toml");
    std::fs::write(&cfg, "[time]\nlidar_offset_s = nan\n").unwrap();
    let said = refused(&[
        "process",
        cap,
        "--gnss",
        "x.nmea",
        "-o",
        out,
        "--config",
        cfg.to_str().unwrap(),
    ]);
    assert!(
        said.contains("time.lidar_offset_s is not a finite number"),
        "{said}"
    );
    assert!(!dir.join("cloud.las").exists());
    // A finite value still works where it is given.
    let ok = lidarfuse(&[
        "decode",
        cap,
        "-o",
        out,
        "--time-offset",
        "-0.5",
        "--sweeps",
        "0..1",
    ]);
    assert!(ok.status.success(), "{}", text(&ok.stderr));
}

/// Settings that are numbers but nonsense for any rig are refused before any work, from a
/// config file or a flag alike, naming the key (or flag), the value and its range: all were
/// accepted (exit 0) before, `--time-offset 1e300` and `--boresight 1e20,0,0` included.
#[test]
fn nonsense_settings_are_refused_naming_the_range() {
    let cap = real("mrpt-velodyne/sample_velodyne_vlp16_gps.pcap");
    let cap = cap.to_str().unwrap();
    let dir = scratch("cli-nonsense-settings");
    let out = dir.join("cloud.las");
    let out = out.to_str().unwrap();
    let configs = [
        (
            "[pose]\npitch_baseline_m = -10\n",
            "pose.pitch_baseline_m = -10 is out of its range, 0.5 to 1000 m",
        ),
        (
            "[pose]\nheading_baseline_m = 0\n",
            "pose.heading_baseline_m = 0 is out of its range, 0.5 to 1000 m",
        ),
        (
            "[run]\nchunk_sweeps = 0\n",
            "run.chunk_sweeps = 0 is out of its range, 1 to 10000 sweeps",
        ),
        (
            "[[stage]]\nkind = \"outliers\"\nneighbours = 1000000000\n",
            "stage[0].outliers.neighbours = 1e9 is out of its range, 1 to 1000 points",
        ),
    ];
    for (i, (toml, want)) in configs.iter().enumerate() {
        let cfg = dir.join(format!("{i}.toml"));
        std::fs::write(&cfg, toml).unwrap();
        let cfg = cfg.to_str().unwrap();
        let said = refused(&[
            "process", cap, "--gnss", "x.nmea", "-o", out, "--config", cfg,
        ]);
        assert!(said.contains(&format!("{cfg}: {want}")), "{said}");
    }
    let said = refused(&[
        "process",
        cap,
        "--gnss",
        "x.nmea",
        "-o",
        out,
        "--boresight",
        "1e20,0,0",
    ]);
    assert!(
        said.contains(
            "--boresight: pose.boresight_deg[0] = 1e20 is out of its range, -360 to 360 degrees"
        ),
        "{said}"
    );
    for (args, want) in [
        (
            vec!["decode", cap, "-o", out, "--time-offset", "1e300"],
            "1e300 is out of its range, -4e9 to 4e9 s",
        ),
        (
            vec![
                "process",
                cap,
                "--gnss",
                "x.nmea",
                "-o",
                out,
                "--max-range",
                "5000",
            ],
            "5000 is out of its range, 0 to 1000 m",
        ),
        (
            vec![
                "process",
                cap,
                "--gnss",
                "x.nmea",
                "-o",
                out,
                "--lidar-time-offset",
                "1e6",
            ],
            "1000000 is out of its range, -86400 to 86400 s",
        ),
        (
            vec!["decode", cap, "-o", out, "--cut-azimuth", "400"],
            "400 is out of its range, 0 to 360 degrees",
        ),
        (
            vec![
                "trajectory",
                "--gnss",
                "x.nmea",
                "-o",
                out,
                "--process-noise",
                "1e9,1",
            ],
            "each above 0 and at most 10000",
        ),
    ] {
        let o = lidarfuse(&args);
        let said = text(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {said}");
        assert!(said.contains(want), "{args:?}: {said}");
    }
    let csv = dir.join("t.csv");
    let said = refused(&[
        "trajectory",
        "--gnss",
        "x.nmea",
        "-o",
        csv.to_str().unwrap(),
        "--uere",
        "single=1e9",
    ]);
    assert!(
        said.contains("--uere: 1e9 is out of its range, 0.001 to 1000 m"),
        "{said}"
    );
    assert!(!dir.join("cloud.las").exists());
}

/// An output that is one of the run's inputs is refused before any work and the input is left
/// as it was, under any name for it (and one GNSS log may not be given twice): `trajectory --gnss log -o log` (the log was replaced by
/// the trajectory, exit 0), a `process` whose sidecar `<cloud>.trajectory.csv` is its GNSS
/// log, `decode` onto its capture through a hard link. An existing output that is not a
/// regular file (a directory here; a device node was replaced by a file) is refused too.
#[test]
fn outputs_never_overwrite_inputs() {
    let dir = scratch("cli-outputs-inputs");
    let d = |f: &str| dir.join(f).to_string_lossy().into_owned();
    let log = d("run.trajectory.csv");
    std::fs::copy(real("gnss-nmea-gpsd/skytraq-dgps.log"), &log).unwrap();
    let cap = d("capture.pcap");
    std::fs::copy(real("mrpt-velodyne/sample_velodyne_vlp16_gps.pcap"), &cap).unwrap();
    std::fs::hard_link(&cap, d("linked.csv")).unwrap();
    std::fs::create_dir_all(dir.join("taken.las")).unwrap();
    let before = (std::fs::read(&log).unwrap(), std::fs::read(&cap).unwrap());
    let cases: Vec<(Vec<String>, &str)> = vec![
        (
            vec![
                "trajectory".into(),
                "--gnss".into(),
                log.clone(),
                "-o".into(),
                d("./run.trajectory.csv"),
            ],
            "is also an input",
        ),
        (
            vec![
                "process".into(),
                cap.clone(),
                "--gnss".into(),
                log.clone(),
                "-o".into(),
                d("run.las"),
            ],
            "is also an input",
        ),
        (
            vec!["decode".into(), cap.clone(), "-o".into(), d("linked.csv")],
            "is also an input",
        ),
        (
            vec![
                "process".into(),
                cap.clone(),
                "--gnss".into(),
                log.clone(),
                "-o".into(),
                d("taken.las"),
            ],
            "not a regular file",
        ),
    ];
    for (args, said) in cases {
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let err = refused(&args);
        assert!(err.contains(said), "{args:?}: {err}");
    }
    assert!(before == (std::fs::read(&log).unwrap(), std::fs::read(&cap).unwrap()));
    assert!(!dir.join("run.las").exists());
    // The same log given twice (here as another spelling of its path) was fused as two
    // receivers agreeing perfectly.
    let err = refused(&[
        "trajectory",
        "--gnss",
        &log,
        "--gnss",
        &d("./run.trajectory.csv"),
        "-o",
        &d("twice.csv"),
    ]);
    assert!(err.contains("is the same file as"), "{err}");
    assert!(!dir.join("twice.csv").exists());
}

/// A file that is mostly not a GNSS log is an error, not a warning count: the MRPT capture
/// given as `--gnss` was read as NMEA (its position packets hold GPRMC sentences) into one fix
/// with 594 warnings and exit 0.
#[test]
fn a_capture_given_as_a_gnss_log_is_refused() {
    let dir = scratch("cli-capture-as-gnss");
    let cap = real("mrpt-velodyne/sample_velodyne_vlp16_gps.pcap");
    let out = dir.join("t.csv");
    let err = refused(&[
        "trajectory",
        "--gnss",
        cap.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(
        err.contains("lines could not be read") && err.contains("is it a GNSS log?"),
        "{err}"
    );
    assert!(err.contains("sample_velodyne_vlp16_gps.pcap"), "{err}");
    assert!(!out.exists());
}

/// A fix with an absurd value is dropped and counted with its line, not used: a GGA altitude
/// of 1e30 went into the trajectory, and one of -9999 m would put the cloud under the Earth.
#[test]
fn absurd_fixes_are_dropped_and_counted() {
    let dir = scratch("cli-absurd-fixes");
    let mut log = String::new();
    for (k, alt) in ["120.0", "120.1", "-9999.0", "1e30", "120.2"]
        .iter()
        .enumerate()
    {
        let t = format!("1200{:02}.00", k);
        log += &epoch(&t, alt);
    }
    let path = dir.join("absurd.nmea");
    std::fs::write(&path, log).unwrap();
    let out = dir.join("t.csv");
    let o = lidarfuse(&[
        "trajectory",
        "--gnss",
        path.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
        "--json",
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let j: serde_json::Value = serde_json::from_str(&text(&o.stdout)).unwrap();
    let l = &j["logs"][0];
    assert_eq!(l["fixes"], 3, "{l}");
    assert_eq!(l["warnings"]["absurd value"], 2, "{l}");
    let messages = l["messages"].to_string();
    // The line of each epoch's first sentence.
    for want in [
        "absurd.nmea:5: absurd value: height -9959 m",
        "absurd.nmea:7: absurd value: height 1",
    ] {
        assert!(messages.contains(want), "{messages}");
    }
}

/// An NMEA sentence with its checksum and line end.
fn nmea(body: String) -> String {
    let sum = body.bytes().fold(0u8, |a, b| a ^ b);
    format!("${body}*{sum:02X}\n")
}

/// One epoch (RMC then GGA) at `t` (hhmmss.ss) with GGA altitude `alt` (text as written).
fn epoch(t: &str, alt: &str) -> String {
    nmea(format!(
        "GPRMC,{t},A,4729.8740,N,01902.4120,E,0.5,90.0,141019,,,D"
    )) + &nmea(format!(
        "GPGGA,{t},4729.8740,N,01902.4120,E,4,12,0.8,{alt},M,40.0,M,1.0,0000"
    ))
}

/// Runs `trajectory --json` on `log`; the exit code, stderr and parsed stdout.
fn trajectory_json(log: &std::path::Path) -> (Option<i32>, String, serde_json::Value) {
    let out = log.with_extension("out.csv");
    let o = lidarfuse(&[
        "trajectory",
        "--gnss",
        log.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
        "--json",
    ]);
    let j = serde_json::from_slice(&o.stdout).unwrap_or_default();
    (o.status.code(), text(&o.stderr), j)
}

/// A number field that is written but is not a number (`nan`, `7x8,5`) makes its sentence or
/// row malformed, counted with its line, and its epoch gives no fix: a GGA altitude of `nan`
/// was taken for "no height" and put the cloud at z -5..7 m with 0 warnings. A log whose every
/// altitude is garbled has no usable fix, an error.
#[test]
fn garbled_numbers_are_counted_not_taken_as_missing() {
    let dir = scratch("cli-garbled-numbers");
    let alts = ["120.0", "nan", "120.1", "inf", "120.2", ""];
    let log: String = alts
        .iter()
        .enumerate()
        .map(|(k, alt)| epoch(&format!("1200{k:02}.00"), alt))
        .collect();
    let path = dir.join("nan.nmea");
    std::fs::write(&path, log).unwrap();
    let (code, err, j) = trajectory_json(&path);
    assert_eq!(code, Some(0), "{err}");
    let l = &j["logs"][0];
    // The empty altitude is a fix without a height, as the receiver meant.
    assert_eq!(l["fixes"], 4, "{l}");
    assert_eq!(l["warnings"]["malformed sentence"], 2, "{l}");
    let messages = l["messages"].to_string();
    for want in [
        "nan.nmea:4: malformed sentence: GGA: altitude \\\"nan\\\"",
        "nan.nmea:8: malformed sentence: GGA: altitude \\\"inf\\\"",
    ] {
        assert!(messages.contains(want), "{want} in {messages}");
    }
    let all: String = (0..30)
        .map(|k| epoch(&format!("1200{k:02}.00"), "nan"))
        .collect();
    let path = dir.join("all-nan.nmea");
    std::fs::write(&path, all).unwrap();
    let (code, err, _) = trajectory_json(&path);
    assert_eq!(code, Some(1), "{err}");
    assert!(
        err.contains("all-nan.nmea: no usable GNSS fix in 60 lines (30 malformed sentence)"),
        "{err}"
    );

    // A Stonex row with one unreadable elevation: that row is dropped and counted.
    let sim = dir.join("sim");
    let o = lidarfuse(&["simulate", "-o", sim.to_str().unwrap(), "--duration", "3"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let rows = std::fs::read_to_string(sim.join("rtk-stonex.csv")).unwrap();
    let mut lines: Vec<String> = rows.lines().map(String::from).collect();
    let mut f: Vec<&str> = lines[2].split(';').collect();
    f[3] = "7x8,521";
    lines[2] = f.join(";");
    let path = dir.join("stonex.csv");
    std::fs::write(&path, lines.join("\n")).unwrap();
    let (code, err, j) = trajectory_json(&path);
    assert_eq!(code, Some(0), "{err}");
    let l = &j["logs"][0];
    assert_eq!(l["fixes"].as_u64(), Some(lines.len() as u64 - 2), "{l}");
    assert!(
        l["messages"]
            .to_string()
            .contains("stonex.csv:3: bad number: elevation"),
        "{l}"
    );
}

/// A log that is not of a known format says what it looked like: NMEA whose every checksum
/// fails said only "unknown GNSS log format" with its first line.
#[test]
fn an_unknown_format_says_what_was_seen() {
    let dir = scratch("cli-unknown-format");
    let log: String = (0..10)
        .map(|k| epoch(&format!("1200{k:02}.00"), "120.0"))
        .collect::<String>()
        .lines()
        .map(|l| format!("{}00\n", &l[..l.len() - 2]))
        .collect();
    let path = dir.join("sums.nmea");
    std::fs::write(&path, log).unwrap();
    let (code, err, _) = trajectory_json(&path);
    assert_eq!(code, Some(1), "{err}");
    assert!(
        err.contains("NMEA sentences, but all 20 in the first 20 lines fail their checksum"),
        "{err}"
    );
}

/// Inputs that cannot belong together are refused, each with `--force` to run anyway: a log
/// of another place beside this drive's (it was fused as a second receiver), a capture whose
/// own GPS puts it far from the logs (the cloud was placed with the wrong drive's
/// trajectory), a CRS whose area of use is on the other side of the world (UTM 1N at
/// Budapest gave northing 14 609 km).
#[test]
fn inputs_from_another_place_are_refused() {
    let dir = scratch("cli-another-place");
    let sim = dir.join("sim");
    let o = lidarfuse(&["simulate", "-o", sim.to_str().unwrap(), "--duration", "4"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let rtk = sim.join("rtk.nmea");
    let (rtk, far) = (
        rtk.to_str().unwrap(),
        real("gnss-nmea-gpsd/skytraq-dgps.log"),
    );
    let out = dir.join("t.csv");
    let out = out.to_str().unwrap();
    let run = |args: &[&str]| {
        let o = lidarfuse(args);
        (o.status.code(), text(&o.stderr))
    };
    let two = [
        "trajectory",
        "--gnss",
        rtk,
        "--gnss",
        far.to_str().unwrap(),
        "-o",
        out,
    ];
    let (code, err) = run(&two);
    assert_eq!(code, Some(1), "{err}");
    assert!(
        err.contains("skytraq-dgps.log: its fixes lie") && err.contains("another drive or place"),
        "{err}"
    );
    let (_, err) = run(&[&two[..], &["--force"]].concat());
    assert!(!err.contains("another drive or place"), "{err}");

    let cap = real("mrpt-velodyne/sample_velodyne_vlp16_gps.pcap");
    let cloud = dir.join("c.las");
    let process = [
        "process",
        cap.to_str().unwrap(),
        "--gnss",
        rtk,
        "-o",
        cloud.to_str().unwrap(),
    ];
    let (code, err) = run(&process);
    assert_eq!(code, Some(1), "{err}");
    assert!(
        err.contains("its own GPS ($GPRMC at") && err.contains("another drive or place"),
        "{err}"
    );
    let (code, err) = run(&[&process[..], &["--force"]].concat());
    assert_eq!(code, Some(1), "the logs still do not cover it: {err}");
    assert!(
        err.contains("no time overlap") && !err.contains("$GPRMC"),
        "{err}"
    );

    let utm1 = [
        "trajectory",
        "--gnss",
        rtk,
        "-o",
        out,
        "--crs",
        "EPSG:32601",
    ];
    let (code, err) = run(&utm1);
    assert_eq!(code, Some(1), "{err}");
    assert!(
        err.contains("outside its area of use (World - N hemisphere - 180°W to 174°W"),
        "{err}"
    );
    let (code, err) = run(&[&utm1[..], &["--force"]].concat());
    assert_eq!(code, Some(0), "{err}");
}

/// A CRS is held to its area of use in the EPSG dataset (give or take 50 km), named with
/// its area and the drive's position: for a drive in Budapest, Swiss LV95 (EPSG:2056) and
/// Dutch RD + NAP (EPSG:7415) were accepted without a word; UTM 1N and 60S and the British
/// National Grid are refused by their areas now, Web Mercator (defined over the world) by
/// its scale error, 48 % there. EOV and UTM 34N are the CRSs of the place; `--crs-anywhere`
/// takes any.
#[test]
fn a_crs_far_from_the_drive_is_refused_by_its_area_of_use() {
    let dir = scratch("cli-crs-area");
    let o = lidarfuse(&["simulate", "-o", dir.to_str().unwrap(), "--duration", "2"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let rtk = dir.join("rtk.nmea");
    let out = dir.join("t.csv");
    let trajectory = |crs: &str, extra: &[&str]| {
        let mut args = vec![
            "trajectory",
            "--gnss",
            rtk.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
            "--crs",
            crs,
        ];
        args.extend_from_slice(extra);
        lidarfuse(&args)
    };
    for (code, area) in [
        ("2056", "Europe - Liechtenstein and Switzerland, 45.82 to 47.81 N, 5.96 to 10.49 E, 642 km away"),
        ("7415", "Netherlands - onshore, 50.75 to 53.70 N, 3.20 to 7.22 E, 959 km away"),
        ("32601", "World - N hemisphere - 180°W to 174°W - by country"),
        ("32760", "World - S hemisphere - 174°E to 180°E - by country"),
        ("27700", "UK - Britain and UKCS 49°45'N to 61°N, 9°W to 2°E"),
    ] {
        let o = trajectory(&format!("EPSG:{code}"), &[]);
        let err = text(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{code}: {err}");
        assert!(
            err.contains(&format!("EPSG:{code}"))
                && err.contains("the drive at 47.4979 N, 19.0402 E is outside its area of use (")
                && err.contains(area)
                && err.contains("--crs-anywhere"),
            "{code}: {err}"
        );
    }
    let o = trajectory("EPSG:3857", &[]);
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("its scale is +48.2 % off"), "{err}");
    for code in ["EPSG:23700", "EPSG:32634"] {
        let o = trajectory(code, &[]);
        assert!(o.status.success(), "{code}: {}", text(&o.stderr));
    }
    let o = trajectory("EPSG:2056", &["--crs-anywhere"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
}

/// Inputs read whole are bounded: `/dev/zero` given as a config, a calibration or a scene
/// grew the process to gigabytes; now each is an error naming the file (a truth file's bound
/// is 1 GB, too much to read in a test). A log of
/// one fix gave an 11-point cloud with exit 0; now it is an error.
#[test]
fn unbounded_and_degenerate_inputs_are_refused() {
    let dir = scratch("cli-unbounded");
    let sim = dir.join("sim");
    let o = lidarfuse(&["simulate", "-o", sim.to_str().unwrap(), "--duration", "2"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let s = |f: &str| sim.join(f).to_string_lossy().into_owned();
    let (cap, rtk, truth) = (s("capture.pcap"), s("rtk.nmea"), s("truth.csv"));
    let cloud = dir.join("c.las");
    let cloud = cloud.to_str().unwrap();
    let process = |flag: &'static str| {
        vec![
            "process",
            &cap,
            "--gnss",
            &rtk,
            "-o",
            cloud,
            flag,
            "/dev/zero",
        ]
    };
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (process("--config"), "larger than 64 MB"),
        (process("--calibration"), "larger than 16 MB"),
        (
            vec!["eval", "--scene", "/dev/zero", "--truth", &truth, cloud],
            "larger than 64 MB",
        ),
    ];
    for (args, said) in &cases {
        let err = refused(args);
        assert!(
            err.contains("/dev/zero") && err.contains(said),
            "{args:?}: {err}"
        );
    }

    let one: String = std::fs::read_to_string(sim.join("rtk.nmea"))
        .unwrap()
        .lines()
        .take(4)
        .map(|l| format!("{l}\n"))
        .collect();
    let one_fix = dir.join("one.nmea");
    std::fs::write(&one_fix, one).unwrap();
    let err = refused(&[
        "process",
        &cap,
        "--gnss",
        one_fix.to_str().unwrap(),
        "-o",
        cloud,
    ]);
    assert!(err.contains("GNSS fixes at only 1 instant"), "{err}");
    assert!(!std::path::Path::new(cloud).exists());
}

/// A capture with one damaged record length is read through: `process` places the rest as it
/// would the clean capture and says what was lost, in its summary and in `report.json`.
/// Before, `decode` and `process` stopped there with "record larger than 1 MiB".
#[test]
fn a_damaged_capture_is_read_through_and_reported() {
    let dir = scratch("cli-damaged-capture");
    let sim = dir.join("sim");
    let o = lidarfuse(&["simulate", "-o", sim.to_str().unwrap(), "--duration", "4"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let mut b = std::fs::read(sim.join("capture.pcap")).unwrap();
    let offsets = crate::util::record_offsets(&b);
    let damaged_at = offsets[offsets.len() / 2];
    b[damaged_at + 8..damaged_at + 12].copy_from_slice(&60_000u32.to_le_bytes());
    let cap = dir.join("damaged.pcap");
    std::fs::write(&cap, b).unwrap();
    let cloud = dir.join("cloud.las");
    let o = lidarfuse(&[
        "process",
        cap.to_str().unwrap(),
        "--gnss",
        sim.join("rtk.nmea").to_str().unwrap(),
        "-o",
        cloud.to_str().unwrap(),
    ]);
    let said = text(&o.stdout);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(
        said.contains(&format!(
            "damaged places 1 (first at byte {damaged_at}, 1264 bytes skipped)"
        )),
        "{said}"
    );
    let report: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("cloud.report.json")).unwrap()).unwrap();
    let c = &report["capture"]["container"];
    assert_eq!(
        (c["damaged_spots"].as_u64(), c["skipped_bytes"].as_u64()),
        (Some(1), Some(1264))
    );
}

/// A calibration for another model is refused (an HDL-32E file on a VLP-16 turned an RMSE of
/// 0.27 m into 5.5 m), and a capture that is a pipe is refused at once instead of hanging (it
/// is read more than once); the same capture as a file on standard input reads.
#[test]
fn a_wrong_calibration_and_a_pipe_are_refused() {
    let vlp = real("vlp16-veloview-test/vlp-16-test-90deg-1-50-frames.pcap");
    let vlp = vlp.to_str().unwrap();
    let dir = scratch("cli-wrong-calibration");
    let out = dir.join("x.csv");
    let out = out.to_str().unwrap();
    let hdl_xml = real("hdl32e-veloview-monterey/HDL-32.xml");
    let err = refused(&[
        "decode",
        vlp,
        "-o",
        out,
        "--calibration",
        hdl_xml.to_str().unwrap(),
    ]);
    assert!(
        err.contains("HDL-32.xml: calibration: laser 0's vertical angle is -30.67 degrees where a VLP-16's is -15.00"),
        "{err}"
    );
    let own = real("vlp16-veloview-test/VLP-16.xml");
    let o = lidarfuse(&[
        "decode",
        vlp,
        "-o",
        out,
        "--calibration",
        own.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));

    let fifo = dir.join("capture.fifo");
    let made = Command::new("mkfifo").arg(&fifo).status();
    if made.is_ok_and(|s| s.success()) {
        let err = refused(&["info", fifo.to_str().unwrap()]);
        assert!(err.contains("not a regular file but a pipe"), "{err}");
    }
    let o = Command::new(env!("CARGO_BIN_EXE_lidarfuse"))
        .args(["info", "/dev/stdin"])
        .stdin(std::fs::File::open(vlp).unwrap())
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", text(&o.stderr));
}

/// A missing file's error says so once: it printed "No such file or directory (os error 2):
/// No such file or directory (os error 2)".
#[test]
fn a_missing_file_is_named_once() {
    let err = refused(&["info", "/nonexistent/capture.pcap"]);
    assert_eq!(err.matches("No such file or directory").count(), 1, "{err}");
    assert!(err.contains("/nonexistent/capture.pcap"), "{err}");
}

/// A fix the motion model cannot reach (an RTK-fixed position 18 m off a cart standing still)
/// is rejected by the filter's gate and named with its line, so it can be found in the log.
#[test]
fn a_jump_the_motion_model_cannot_make_is_named() {
    let dir = scratch("cli-jump");
    let log: String = (0..12)
        .map(|k| {
            let t = format!("1200{k:02}.00");
            let lat = if k == 6 { "4729.8840" } else { "4729.8740" };
            nmea(format!(
                "GPRMC,{t},A,{lat},N,01902.4120,E,0.0,0.0,141019,,,R"
            )) + &nmea(format!(
                "GPGGA,{t},{lat},N,01902.4120,E,4,12,0.8,120.0,M,40.0,M,1.0,0000"
            ))
        })
        .collect();
    let path = dir.join("jump.nmea");
    std::fs::write(&path, log).unwrap();
    let out = dir.join("t.csv");
    let o = lidarfuse(&[
        "trajectory",
        "--gnss",
        path.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
    ]);
    let said = text(&o.stdout);
    assert!(o.status.success(), "{}", text(&o.stderr));
    // Epoch 6's first sentence is on line 13.
    assert!(
        said.contains("rejected by the motion model:") && said.contains("jump.nmea lines 13"),
        "{said}"
    );
}

/// `--geoid` refuses what cannot work, naming why: no vertical CRS for it in `--crs`, a grid
/// file that is not there or not a grid, `--height` beside it; and a grid that does not cover
/// the drive stops the run naming the position and the grid.
#[test]
fn geoid_grid_refusals() {
    let dir = scratch("cli_geoid");
    let sim = dir.join("sim");
    let p = |x: &std::path::Path| x.to_str().unwrap().to_string();
    crate::util::ran(&["simulate", "--duration", "2", "-o", &p(&sim)]);
    let (cap, rtk, out) = (
        p(&sim.join("capture.pcap")),
        p(&sim.join("rtk.nmea")),
        p(&dir.join("c.las")),
    );
    let base = ["process", &cap, "--gnss", &rtk, "-o", &out];
    let with = |extra: &[&str]| {
        let mut a: Vec<&str> = base.to_vec();
        a.extend_from_slice(extra);
        a.iter().map(|s| s.to_string()).collect::<Vec<_>>()
    };
    let run = |extra: &[&str]| {
        let a = with(extra);
        refused(&a.iter().map(String::as_str).collect::<Vec<_>>())
    };
    // A 1 x 1 degree grid in the South Atlantic: far from Budapest.
    let far = dir.join("far.gtx");
    let mut gtx = Vec::new();
    for v in [-40.0f64, -20.0, 1.0, 1.0] {
        gtx.extend_from_slice(&v.to_be_bytes());
    }
    for n in [2i32, 2] {
        gtx.extend_from_slice(&n.to_be_bytes());
    }
    for u in [10.0f32; 4] {
        gtx.extend_from_slice(&u.to_be_bytes());
    }
    std::fs::write(&far, &gtx).unwrap();
    let junk = dir.join("junk.gtx");
    std::fs::write(&junk, b"not a grid").unwrap();
    let e = run(&["--geoid", &p(&far)]);
    assert!(e.contains("--geoid needs --crs EPSG:H+V"), "{e}");
    let e = run(&[
        "--crs",
        "EPSG:32634+5773",
        "--geoid",
        &p(&dir.join("none.gtx")),
    ]);
    assert!(e.contains("none.gtx"), "{e}");
    let e = run(&["--crs", "EPSG:32634+5773", "--geoid", &p(&junk)]);
    assert!(e.contains("junk.gtx") && e.contains("bytes"), "{e}");
    let e = lidarfuse(
        &with(&["--height", "egm2008", "--geoid", &p(&far)])
            .iter()
            .map(String::as_str)
            .collect::<Vec<_>>(),
    );
    assert!(
        !e.status.success() && text(&e.stderr).contains("--geoid"),
        "{}",
        text(&e.stderr)
    );
    let e = run(&["--crs", "EPSG:32634+5773", "--geoid", &p(&far)]);
    assert!(
        e.contains("outside the geoid grid") && e.contains("far.gtx"),
        "{e}"
    );
    assert!(!dir.join("c.las").exists());
}

/// `-q` and `-v` mean the same on every command that can run long: `-q` leaves only the
/// results asked for (here the JSON of `eval`), `-v` adds the seconds taken; every such
/// command's help lists both under "Run" and ends with examples. `--sweeps` and `--platform`
/// are the new names of `--frames` and `--motion`, which still work.
#[test]
fn quiet_and_verbose_on_every_long_command() {
    use crate::util::ran;
    let dir = scratch("cli-quiet-verbose");
    let p = |f: &str| dir.join(f).to_string_lossy().into_owned();
    let silent = |o: &std::process::Output| o.stdout.is_empty() && o.stderr.is_empty();
    let o = ran(&["simulate", "--duration", "2", "-o", &p("sim"), "-q"]);
    assert!(silent(&o), "{}{}", text(&o.stdout), text(&o.stderr));
    let capture = p("sim/capture.pcap");
    let o = ran(&[
        "decode",
        &capture,
        "-o",
        &p("a.csv"),
        "--sweeps",
        "3..5",
        "-q",
    ]);
    assert!(silent(&o), "{}", text(&o.stderr));
    let o = ran(&[
        "decode",
        &capture,
        "-o",
        &p("b.csv"),
        "--frames",
        "3..5",
        "-v",
    ]);
    let said = text(&o.stderr);
    assert!(
        said.contains("of 2 sweeps") && said.ends_with(" s\n"),
        "{said}"
    );
    let (a, b) = (
        std::fs::read(p("a.csv")).unwrap(),
        std::fs::read(p("b.csv")).unwrap(),
    );
    assert!(a == b && a.len() > 1000);
    let sweeps: std::collections::BTreeSet<&str> = std::str::from_utf8(&a)
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap())
        .collect();
    assert_eq!(sweeps.into_iter().collect::<Vec<_>>(), ["3", "4"]);
    for platform in ["--platform", "--motion"] {
        let (rtk, out) = (p("sim/rtk.nmea"), p(&format!("t{platform}.csv")));
        ran(&[
            "trajectory",
            "--gnss",
            &rtk,
            platform,
            "cart",
            "-o",
            &out,
            "--json",
        ]);
    }
    let (scene, truth, traj) = (
        p("sim/scene.json"),
        p("sim/truth.csv"),
        p("t--platform.csv"),
    );
    let args = [
        "eval",
        "--scene",
        &scene,
        "--truth",
        &truth,
        "--trajectory",
        &traj,
    ];
    let o = ran(&[&args[..], &["--json", "-q"]].concat());
    assert!(o.stderr.is_empty(), "{}", text(&o.stderr));
    let json: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert!(json["trajectory"].is_object(), "{json}");
    let o = ran(&[&args[..], &["-v"]].concat());
    assert!(
        text(&o.stderr).starts_with("scored in "),
        "{}",
        text(&o.stderr)
    );
    for command in ["simulate", "decode", "eval", "demo", "process"] {
        let help = text(&ran(&[command, "--help"]).stdout);
        assert!(
            help.contains("Run:")
                && help.contains("-q, --quiet")
                && help.contains("-v, --verbose")
                && help.contains("Examples:\n  lidarfuse "),
            "{command}: {help}"
        );
    }
}
