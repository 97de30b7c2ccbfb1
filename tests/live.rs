//! `record` and `replay` on the loopback: a real capture replayed is recorded back with the
//! same data packets in order, Ctrl-C closes the file, and packets dropped on purpose are
//! counted as lost.

use std::io::{BufRead, BufReader};
use std::path::Path;
use std::process::{Command, Stdio};

use lidarfuse::vlp16::capture::PacketReader;

use crate::util::{lidarfuse, real, scratch, text};

/// The payloads of a capture's datagrams to `port`, in order.
fn payloads(path: &Path, port: u16) -> Vec<Vec<u8>> {
    let mut r = PacketReader::open(path).unwrap();
    let mut out = Vec::new();
    while let Some(d) = r.next_datagram().unwrap() {
        if d.dst_port == port {
            out.push(d.payload.to_vec());
        }
    }
    out
}

/// Loopback data and position ports of one recording, `slot` 0..4 of this process: apart from
/// every other slot's, so that the tests can run at once.
fn loopback_ports(slot: u16) -> (u16, u16) {
    let base = 20_000 + (std::process::id() % 2_000) as u16 * 8 + slot * 2;
    (base, base + 1)
}

/// Records on two loopback ports (with `record_flags`) while `replay` sends `capture` there
/// (with `replay_flags`); stops the recorder with SIGINT. Returns the recording and the
/// recorder's JSON summary.
fn record_replay(
    dir: &Path,
    capture: &Path,
    ports: (u16, u16),
    record_flags: &[&str],
    replay_flags: &[&str],
) -> (std::path::PathBuf, serde_json::Value) {
    let out = dir.join("rec.pcapng");
    let (data, position) = (ports.0.to_string(), ports.1.to_string());
    let mut rec = Command::new(env!("CARGO_BIN_EXE_lidarfuse"))
        .args(["record", "-o", out.to_str().unwrap(), "--bind", "127.0.0.1"])
        .args([
            "--data-port",
            &data,
            "--position-port",
            &position,
            "--duration",
            "120",
        ])
        .args(record_flags)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut err = BufReader::new(rec.stderr.take().unwrap());
    let mut line = String::new();
    err.read_line(&mut line).unwrap();
    assert!(line.starts_with("listening on 127.0.0.1"), "{line}");
    let to = format!("127.0.0.1:{data}");
    let position_to = format!("127.0.0.1:{position}");
    let mut args = vec![
        "replay",
        capture.to_str().unwrap(),
        "--to",
        &to,
        "--position-to",
        &position_to,
    ];
    args.extend_from_slice(replay_flags);
    let sent = lidarfuse(&args);
    assert!(sent.status.success(), "{}", text(&sent.stderr));
    std::thread::sleep(std::time::Duration::from_millis(500));
    let kill = Command::new("kill")
        .args(["-INT", &rec.id().to_string()])
        .status()
        .unwrap();
    assert!(kill.success());
    let done = rec.wait_with_output().unwrap();
    assert!(done.status.success(), "record: {:?}", done.status);
    let summary: serde_json::Value = serde_json::from_slice(&done.stdout).unwrap();
    (out, summary)
}

#[test]
fn replayed_capture_is_recorded_back() {
    let dir = scratch("live-replay");
    // mrpt-velodyne/SOURCE.md: 293 data and 57 position packets, PPS locked.
    let capture = real("mrpt-velodyne/sample_velodyne_vlp16_gps.pcap");
    let ports = loopback_ports(0);
    // At the sensor's own pace: faster, a busy machine's kernel drops datagrams on loopback
    // before the recorder's thread is scheduled (a CI run recorded 301 of 379 at 4x).
    let (out, summary) = record_replay(&dir, &capture, ports, &[], &["--speed", "1"]);
    assert_eq!(summary["data_packets"], 293);
    assert_eq!(summary["position_packets"], 57);
    assert_eq!(summary["lost_packets"], 0);
    assert_eq!(summary["pps"], "Locked");
    assert_eq!(summary["gprmc_valid"], true);
    // The same data and position packets, in order, in a pcapng closed cleanly by SIGINT (no
    // temporary left).
    assert!(payloads(&out, ports.0) == payloads(&capture, 2368));
    assert!(payloads(&out, ports.1) == payloads(&capture, 8308));
    let names: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names, vec![std::ffi::OsString::from("rec.pcapng")]);
    // It decodes as the original does.
    let (d, p) = (ports.0.to_string(), ports.1.to_string());
    let o = lidarfuse(&[
        "info",
        "--json",
        out.to_str().unwrap(),
        "--data-port",
        &d,
        "--position-port",
        &p,
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["time"]["source"], "GpsPps");
    assert_eq!(v["points"], 73_486);
}

/// `--split`: a 2.5 s replay into files of 1.2 s; together they hold every packet once, in order.
#[test]
fn split_recording_holds_every_packet_once() {
    let dir = scratch("live-split");
    // vlp16-veloview-test: 1902 data packets over 2.5 s.
    let capture = real("vlp16-veloview-test/vlp-16-test-90deg-1-50-frames.pcap");
    let ports = loopback_ports(1);
    let (_, summary) = record_replay(&dir, &capture, ports, &["--split", "0.02"], &[]);
    let files = summary["files"].as_u64().unwrap();
    assert!(files >= 3, "{files} files");
    let mut got = Vec::new();
    for n in 0..files {
        let part = dir.join(format!("rec-{n:03}.pcapng"));
        got.extend(payloads(&part, ports.0));
    }
    assert!(
        got == payloads(&capture, 2368),
        "{} of 1902 packets",
        got.len()
    );
}

#[test]
fn packets_dropped_on_purpose_are_counted_lost() {
    let dir = scratch("live-loss");
    let capture = real("mrpt-velodyne/sample_velodyne_vlp16_gps.pcap");
    let ports = loopback_ports(2);
    let (out, summary) = record_replay(
        &dir,
        &capture,
        ports,
        &[],
        &["--speed", "1", "--drop-every", "10"],
    );
    // 293 data packets, every 10th left out: 29, each a step of two periods in the sensor clock.
    assert_eq!(summary["data_packets"], 293 - 29);
    assert_eq!(summary["lost_packets"], 29);
    assert_eq!(summary["gaps"], 0);
    let mut want = payloads(&capture, 2368);
    let mut k = 0;
    want.retain(|_| {
        k += 1;
        k % 10 != 0
    });
    assert!(payloads(&out, ports.0) == want);
    // A sensor whose field of view is limited is silent over the rest of each rotation: gaps,
    // not losses. nebula-velodyne/SOURCE.md: the VLP-32C bag's 379 packets cover about 190
    // degrees of each of its rotations (the decoder finds the same 4 time gaps); replayed from
    // the rosbag2 recording itself.
    let dir = scratch("live-fov");
    let capture = real("nebula-velodyne/vlp32/1713492677464078412");
    let (_, summary) = record_replay(&dir, &capture, loopback_ports(3), &[], &["--speed", "1"]);
    assert_eq!(summary["data_packets"], 379);
    assert_eq!(summary["lost_packets"], 0);
    assert_eq!(summary["gaps"], 4);
}
