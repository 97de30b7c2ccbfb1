//! The accuracy suite's scenarios through the binary as `scripts/accuracy-suite` runs them: a
//! curvature-ramped S-bend on a street, processed with the rig's flags, scored against its
//! scene, with the self-consistency the report gives a user who has no truth.

use crate::util::{lidarfuse, scratch, text};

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

/// The S-bend street (80 s): the bends (8 m radius, curvature ramping in over 5 m) and the
/// 15 s dropout in one of them are bridged by the odometry, so the cloud stays within
/// centimetres of the scene while RTK is fixed (the chord heading alone put it at 0.29 m RMSE,
/// and 1.2 m through the dropout); the report's self-consistency agrees that it holds.
#[test]
fn s_bends_hold_and_say_so() {
    let dir = scratch("suite_s_bends");
    let d = |f: &str| dir.join(f).to_string_lossy().into_owned();
    let sim = lidarfuse(&["simulate", "--scenario", "street-s-bends", "-o", &d("")]);
    assert!(sim.status.success(), "{}", text(&sim.stderr));
    let out = lidarfuse(&[
        "process",
        &d("capture.pcap"),
        "--gnss",
        &d("rtk.nmea"),
        "--gnss",
        &d("phone.csv"),
        "--crs",
        "EPSG:23700",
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
    let eval = lidarfuse(&[
        "eval",
        &d("cloud.las"),
        "--scene",
        &d("scene.json"),
        "--truth",
        &d("truth.csv"),
        "--near-path",
        "20",
        "--stride",
        "10",
        "--json",
    ]);
    assert!(eval.status.success(), "{}", text(&eval.stderr));
    let e: serde_json::Value = serde_json::from_str(&text(&eval.stdout)).unwrap();
    let fixed = &e["by_rtk_state"][0]["score"];
    assert_eq!(e["by_rtk_state"][0]["state"], "RTK fixed");
    let rmse = fixed["rmse_m"].as_f64().unwrap();
    assert!(rmse < 0.03, "RTK fixed RMSE {rmse} m");
    assert!(fixed["p99_m"].as_f64().unwrap() >= fixed["p95_m"].as_f64().unwrap());
    assert_eq!(e["by_rtk_state"][2]["state"], "RTK dropout");
    let dropout = e["by_rtk_state"][2]["score"]["rmse_m"].as_f64().unwrap();
    assert!(dropout < 0.12, "RTK dropout RMSE {dropout} m");
}
