//! The accuracy suite's scenarios through the binary as `scripts/accuracy-suite` runs them: a
//! curvature-ramped S-bend on a street, processed with the rig's flags, scored against its
//! scene, with the self-consistency the report gives a user who has no truth.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use crate::util::{lidarfuse, scratch, text};

/// The street-s-bends scenario, simulated once for the tests that process it.
fn s_bends() -> &'static Path {
    static SIM: OnceLock<PathBuf> = OnceLock::new();
    SIM.get_or_init(|| {
        let dir = scratch("suite_s_bends_sim");
        let out = dir.to_string_lossy().into_owned();
        let sim = lidarfuse(&["simulate", "--scenario", "street-s-bends", "-o", &out]);
        assert!(sim.status.success(), "{}", text(&sim.stderr));
        dir
    })
}

/// `lidarfuse eval` of `cloud` against the scenario in `sim`: points within 20 m of the path,
/// every 10th, as JSON.
fn scored(sim: &Path, cloud: &Path) -> serde_json::Value {
    let s = |p: &Path| p.to_string_lossy().into_owned();
    let eval = lidarfuse(&[
        "eval",
        &s(cloud),
        "--scene",
        &s(&sim.join("scene.json")),
        "--truth",
        &s(&sim.join("truth.csv")),
        "--near-path",
        "20",
        "--stride",
        "10",
        "--json",
    ]);
    assert!(eval.status.success(), "{}", text(&eval.stderr));
    serde_json::from_str(&text(&eval.stdout)).unwrap()
}

/// The list names every scenario once, each with the flags for `process` and a description.
#[test]
fn scenarios_are_listed_with_their_flags() {
    let out = lidarfuse(&["simulate", "--list-scenarios"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let list = text(&out.stdout);
    let rows: Vec<Vec<&str>> = list.lines().map(|l| l.split('\t').collect()).collect();
    assert!(rows.len() >= 12, "{list}");
    assert!(rows
        .iter()
        .all(|r| r.len() == 3 && r[1].contains("--lever-arm")));
    let yawed = rows.iter().find(|r| r[0] == "trees-yawed-sensor").unwrap();
    assert!(yawed[1].contains("--boresight 0,0,90"), "{yawed:?}");
    let bad = lidarfuse(&["simulate", "--scenario", "nowhere", "-o", "/nonexistent"]);
    assert_eq!(bad.status.code(), Some(1));
    assert!(text(&bad.stderr).contains("no scenario 'nowhere'"));
}

/// The S-bend street (80 s) without the estimator (`--no-estimator`): the bends (8 m radius,
/// curvature ramping in over 5 m) and the 15 s dropout in one of them are bridged by the
/// odometry, so the cloud stays within centimetres of the scene while RTK is fixed (the chord
/// heading alone put it at 0.29 m RMSE, and 1.2 m through the dropout); the report's
/// self-consistency agrees that it holds.
#[test]
fn s_bends_hold_and_say_so() {
    let (sim, dir) = (s_bends(), scratch("suite_s_bends"));
    let d = |f: &str| dir.join(f).to_string_lossy().into_owned();
    let input = |f: &str| sim.join(f).to_string_lossy().into_owned();
    let out = lidarfuse(&[
        "process",
        &input("capture.pcap"),
        "--gnss",
        &input("rtk.nmea"),
        "--gnss",
        &input("phone.csv"),
        "--crs",
        "EPSG:23700",
        "--no-estimator",
        "-o",
        &d("cloud.las"),
    ]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let said = text(&out.stdout);
    assert!(said.contains("self-consistency"), "{said}");
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(d("cloud.report.json")).unwrap()).unwrap();
    let c = &report["points"]["consistency"];
    assert!(c["spans"].as_array().unwrap().len() >= 15, "{c}");
    assert!(c["median_m"].as_f64().unwrap() < 0.02, "{c}");
    assert_eq!(c["flagged_spans"], 0, "{c}");
    let steps = report["odometry_steps"].as_u64().unwrap();
    assert!(steps > 300, "{report}");
    assert!(report["odometry_steps_unregistered"].as_u64().unwrap() * 20 < steps);
    let e = scored(sim, &dir.join("cloud.las"));
    let fixed = &e["by_rtk_state"][0]["score"];
    assert_eq!(e["by_rtk_state"][0]["state"], "RTK fixed");
    let rmse = fixed["rmse_m"].as_f64().unwrap();
    assert!(rmse < 0.03, "RTK fixed RMSE {rmse} m");
    assert!(fixed["p99_m"].as_f64().unwrap() >= fixed["p95_m"].as_f64().unwrap());
    assert_eq!(e["by_rtk_state"][2]["state"], "RTK dropout");
    let dropout = e["by_rtk_state"][2]["score"]["rmse_m"].as_f64().unwrap();
    assert!(dropout < 0.12, "RTK dropout RMSE {dropout} m");
}

/// The same S-bend street with every pose from the one estimator (the default: LiDAR
/// odometry on every sweep, solved with the GNSS): nearly every sweep registers, the sensor's heading follows
/// the simulator's truth to a tenth of a degree through the bends and the dropout, the cloud
/// holds to centimetres in every RTK state, and one worker thread gives the same bytes.
#[test]
fn s_bends_with_the_estimator() {
    let (sim, dir) = (s_bends(), scratch("suite_s_bends_estimator"));
    let d = |f: &str| dir.join(f).to_string_lossy().into_owned();
    let input = |f: &str| sim.join(f).to_string_lossy().into_owned();
    let run = |out: &str, threads: Option<&str>| {
        let (capture, rtk, phone, out) = (
            input("capture.pcap"),
            input("rtk.nmea"),
            input("phone.csv"),
            d(out),
        );
        let mut args = vec![
            "process",
            &capture,
            "--gnss",
            &rtk,
            "--gnss",
            &phone,
            "--crs",
            "EPSG:23700",
            "-o",
            &out,
        ];
        if let Some(n) = threads {
            args.extend(["--threads", n]);
        }
        let o = lidarfuse(&args);
        assert!(o.status.success(), "{}", text(&o.stderr));
    };
    run("cloud.las", None);
    run("one.las", Some("1"));
    assert!(
        std::fs::read(d("cloud.las")).unwrap() == std::fs::read(d("one.las")).unwrap(),
        "--threads 1 changed the cloud"
    );
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(d("cloud.report.json")).unwrap()).unwrap();
    let poses = &report["poses"];
    let sweeps = poses["sweeps"].as_u64().unwrap();
    assert!(sweeps > 800, "{poses}");
    assert!(
        poses["registered"].as_u64().unwrap() * 100 >= sweeps * 98,
        "{poses}"
    );
    // The walk starts and ends standing: those sweep steps are held still.
    assert!(poses["standing"].as_u64().unwrap() >= 20, "{poses}");
    // The heading of each sweep against the truth's at its time (the sensor is not yawed on
    // this rig, so the two are the same angle).
    let table = |path: String| -> Vec<Vec<String>> {
        std::fs::read_to_string(path)
            .unwrap()
            .lines()
            .map(|l| l.split(',').map(str::to_owned).collect())
            .collect()
    };
    let (est, truth) = (table(d("cloud.poses.csv")), table(input("truth.csv")));
    let col = |t: &[Vec<String>], name: &str| t[0].iter().position(|c| c == name).unwrap();
    let (et, eh) = (col(&est, "gps_time_s"), col(&est, "heading_deg"));
    let (tt, th) = (col(&truth, "gps_time_s"), col(&truth, "heading_deg"));
    let truth_rows: Vec<(f64, f64)> = truth[1..]
        .iter()
        .map(|r| (r[tt].parse().unwrap(), r[th].parse().unwrap()))
        .collect();
    let mut sq = Vec::new();
    for r in &est[1..] {
        let t: f64 = r[et].parse().unwrap();
        let i = truth_rows.partition_point(|&(x, _)| x < t);
        let Some(&(_, want)) = truth_rows.get(i) else {
            continue;
        };
        let got: f64 = r[eh].parse().unwrap();
        sq.push(((got - want + 540.0).rem_euclid(360.0) - 180.0).powi(2));
    }
    let rms = (sq.iter().sum::<f64>() / sq.len() as f64).sqrt();
    assert!(
        sq.len() > 800 && rms < 0.1,
        "heading RMS {rms} degrees over {}",
        sq.len()
    );
    // The trajectory CSV carries the vehicle's roll, pitch and yaw per GNSS epoch: against
    // the truth at the same instant (the nearest of its 200 Hz rows).
    let traj = table(d("cloud.trajectory.csv"));
    let tc = col(&traj, "gps_time_s");
    for (ours, theirs, bound) in [
        ("vehicle_yaw_deg", "heading_deg", 0.1),
        ("vehicle_pitch_deg", "pitch_deg", 0.2),
        ("vehicle_roll_deg", "roll_deg", 0.2),
    ] {
        let (c, w) = (col(&traj, ours), col(&truth, theirs));
        let mut sq = Vec::new();
        for r in &traj[1..] {
            let t: f64 = r[tc].parse().unwrap();
            let i = truth_rows.partition_point(|&(x, _)| x < t);
            let (Some(row), Ok(got)) = (truth.get(i + 1), r[c].parse::<f64>()) else {
                continue;
            };
            let want: f64 = row[w].parse().unwrap();
            sq.push(((got - want + 540.0).rem_euclid(360.0) - 180.0).powi(2));
        }
        let rms = (sq.iter().sum::<f64>() / sq.len().max(1) as f64).sqrt();
        assert!(
            sq.len() > 60 && rms < bound,
            "trajectory {ours} RMS {rms} degrees over {} epochs",
            sq.len()
        );
    }
    let e = scored(sim, &dir.join("cloud.las"));
    for (i, state, bound) in [
        (0, "RTK fixed", 0.02),
        (1, "RTK float", 0.06),
        (2, "RTK dropout", 0.05),
    ] {
        assert_eq!(e["by_rtk_state"][i]["state"], state);
        let rmse = e["by_rtk_state"][i]["score"]["rmse_m"].as_f64().unwrap();
        assert!(rmse < bound, "{state} RMSE {rmse} m");
    }
}
