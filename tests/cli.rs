//! The `lidarfuse` binary: exit codes, one-line errors naming the file, no output left behind
//! on failure.

use std::process::{Command, Output};

use crate::util::{pcap, real, scratch};

fn lidarfuse(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_lidarfuse"))
        .args(args)
        .output()
        .expect("run lidarfuse")
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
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
    assert_eq!(v["frames"]["total"], 5);
    assert_eq!(v["stats"]["data_packets"], 293);
    assert_eq!(v["detection"]["model"], "Vlp16");
}

#[test]
fn decode_writes_every_point_of_the_chosen_frames() {
    let dir = scratch("cli-decode");
    let out_csv = dir.join("points.csv");
    let cap = real("mrpt-velodyne/sample_velodyne_vlp16_gps.pcap");
    let out = lidarfuse(&[
        "decode",
        cap.to_str().unwrap(),
        "-o",
        out_csv.to_str().unwrap(),
        "--frames",
        "1..3",
    ]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let csv = std::fs::read_to_string(&out_csv).unwrap();
    let mut lines = csv.lines();
    assert!(lines.next().unwrap().starts_with("frame,x_m,y_m,z_m,"));
    // Frames 1 and 2 hold 18561 + 18554 points (mrpt-velodyne/SOURCE.md).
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
        "--frames",
        "--model",
        "--calibration",
        "--ros-frame",
        "--start-time",
        "--cut-azimuth",
    ] {
        assert!(s.contains(flag), "{flag} missing from decode --help");
    }
}
