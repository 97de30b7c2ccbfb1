//! COPC output (`-o cloud.copc.laz`) read back by independent readers: laspy's CopcReader and
//! copclib, the reference implementation's bindings (`scripts/check-copc.py`), and by
//! `lidarfuse info`. `#[ignore]`d for a plain `cargo test`; `./scripts/test` makes the Python
//! environment and runs them with `LIDARFUSE_PYTHON` pointing at it.

use std::process::Command;

use crate::util::{ran, scratch, text};

/// An 8 s drive processed to COPC and to plain LAZ (same inputs, directories of their own
/// for the sidecars), then read back:
/// - laspy reads every point of the COPC, the same as the LAZ's field by field (position,
///   intensity, class, time, `ring`, `sweep`); a bounds query gives exactly the LAZ's points
///   in the box; level queries grow with the levels asked for;
/// - copclib finds every point in the hierarchy, decodes every node with its own LAZ decoder,
///   and no point lies outside its node's cube (computed in the script from the info VLR);
///   its points per depth are laspy's level queries and `lidarfuse info`'s levels;
/// - `lidarfuse info` finds nothing amiss, and the COPC's GUID is the LAZ's (same points).
#[test]
#[ignore = "needs laspy and copclib: run ./scripts/test"]
fn copc_read_by_laspy_and_copclib() {
    let dir = scratch("copc_output");
    let sim = dir.join("sim");
    let p = |x: &std::path::Path| x.to_str().unwrap().to_string();
    ran(&["simulate", "--duration", "8", "-o", &p(&sim)]);
    let (copc, laz) = (dir.join("copc/cloud.copc.laz"), dir.join("laz/cloud.laz"));
    for cloud in [&copc, &laz] {
        std::fs::create_dir_all(cloud.parent().unwrap()).unwrap();
        ran(&[
            "process",
            &p(&sim.join("capture.pcap")),
            "--gnss",
            &p(&sim.join("rtk.nmea")),
            "-o",
            &p(cloud),
        ]);
    }
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("copc/cloud.report.json")).unwrap())
            .unwrap();
    let written = report["points"]["written"].as_u64().unwrap();

    let python = std::env::var("LIDARFUSE_PYTHON").expect("LIDARFUSE_PYTHON (./scripts/test)");
    let script =
        std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../scripts/check-copc.py");
    let out = Command::new(python)
        .arg(script)
        .arg(&copc)
        .arg(&laz)
        .output()
        .expect("run python");
    assert!(out.status.success(), "check-copc.py: {}", text(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let (l, c) = (&v["laspy"], &v["copclib"]);

    assert_eq!(l["header_points"].as_u64(), Some(written));
    assert_eq!(l["points"].as_u64(), Some(written));
    assert_eq!(l["same_points_as_laz"], true, "{l}");
    assert_eq!(l["ring_and_sweep_kept"], true, "{l}");
    let in_box = l["box_points"].as_u64().unwrap();
    assert_eq!(l["box_points_in_laz"].as_u64(), Some(in_box), "{l}");
    assert!(in_box > 1000 && in_box < written, "{l}");

    assert_eq!(c["points"].as_u64(), Some(written), "{c}");
    assert_eq!(c["decoded"].as_u64(), Some(written), "{c}");
    assert_eq!(c["outside_their_node"], 0, "{c}");
    assert_eq!(c["spacing"], l["spacing"]);
    let by_depth: Vec<u64> = (c["by_depth"].as_array().unwrap().iter())
        .map(|n| n.as_u64().unwrap())
        .collect();
    assert!(by_depth.len() >= 4 && by_depth[0] > 0, "{c}");
    let levels: Vec<u64> = (l["levels_0_to"].as_array().unwrap().iter())
        .map(|n| n.as_u64().unwrap())
        .collect();
    for (d, n) in levels.iter().enumerate() {
        assert_eq!(
            *n,
            by_depth[..=d].iter().sum::<u64>(),
            "levels 0..={d}: {l} {c}"
        );
    }

    let info = |path: &std::path::Path| -> serde_json::Value {
        serde_json::from_slice(&ran(&["info", "--json", &p(path)]).stdout).unwrap()
    };
    let (i, j) = (info(&copc), info(&laz));
    assert_eq!(i["problems"], serde_json::json!([]), "{}", i["problems"]);
    assert_eq!(i["copc"]["nodes"], c["nodes"]);
    assert_eq!(i["copc"]["points_by_level"], c["by_depth"]);
    assert_eq!(i["copc"]["outside_nodes"], 0);
    assert_eq!(i["copc"]["info_first"], true);
    assert_eq!(i["guid"], j["guid"], "the same points, the same GUID");
    assert_eq!(i["min"], j["min"]);
    assert_eq!(i["by_class"], j["by_class"]);
    assert!(j["copc"].is_null());
}

/// copc.js (npm `copc`, the reader of the COPC specification's authors, in Node) reads a
/// seeded drive's COPC: every page of the hierarchy, every node's chunk decoded by its own LAZ
/// decoder (laz-perf), and finds the points, the bounds and the nodes that `lidarfuse info`
/// gives, the points by depth as the info's levels, none outside its node's cube.
#[test]
#[ignore = "needs Node and npm's copc: run ./scripts/test"]
fn copc_read_by_copc_js() {
    let dir = scratch("copc_output_js");
    crate::util::simulate_and_process(&dir, &["--duration", "4"], &["rtk.nmea"], "c.copc.laz");
    let copc = dir.join("c.copc.laz");
    let modules =
        std::env::var("LIDARFUSE_NODE_PATH").expect("LIDARFUSE_NODE_PATH (./scripts/test)");
    let script =
        std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../scripts/check-copc.js");
    let out = Command::new("node")
        .arg(script)
        .arg(&copc)
        .env("NODE_PATH", modules)
        .output()
        .expect("run node");
    assert!(out.status.success(), "check-copc.js: {}", text(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let info: serde_json::Value =
        serde_json::from_slice(&ran(&["info", "--json", copc.to_str().unwrap()]).stdout).unwrap();
    let points = info["points"].as_u64().unwrap();
    assert!(points > 100_000, "{info}");
    assert_eq!(v["header_points"].as_u64(), Some(points), "{v}");
    assert_eq!(v["points"].as_u64(), Some(points), "{v}");
    assert_eq!(v["outside_their_node"], 0, "{v}");
    assert_eq!(v["nodes"], info["copc"]["nodes"], "{v}");
    assert_eq!(v["points_by_depth"], info["copc"]["points_by_level"], "{v}");
    for (a, b) in [("min", "header_min"), ("max", "header_max")] {
        for i in 0..3 {
            let (got, from_header, want) = (
                v[a][i].as_f64().unwrap(),
                v[b][i].as_f64().unwrap(),
                info[a][i].as_f64().unwrap(),
            );
            assert!(
                (got - want).abs() < 1e-6 && (from_header - want).abs() < 1e-6,
                "{a}[{i}]: {v} {info}"
            );
        }
    }
}

/// A damaged COPC file is named, never read as sound: cut anywhere, `info` fails naming the
/// file (a node's chunk by its key and byte offset); a hierarchy entry with a wrong byte size
/// or point count is reported as a problem or an error naming the node; nothing panics.
#[test]
fn damaged_copc_is_named() {
    let dir = scratch("copc_damage");
    crate::util::simulate_and_process(&dir, &["--duration", "2"], &["rtk.nmea"], "c.copc.laz");
    let good = std::fs::read(dir.join("c.copc.laz")).unwrap();
    let bad = dir.join("bad.copc.laz");
    let info = |bytes: &[u8]| {
        std::fs::write(&bad, bytes).unwrap();
        let out = crate::util::lidarfuse(&["info", "--json", bad.to_str().unwrap()]);
        let err = text(&out.stderr);
        assert!(!err.contains("panicked"), "{err}");
        (out.status.success(), err, text(&out.stdout))
    };
    for cut in [200, 1000, good.len() / 2, good.len() - 40] {
        let (ok, err, _) = info(&good[..cut]);
        assert!(!ok && err.contains("bad.copc.laz"), "cut at {cut}: {err}");
    }
    let evlr = u64::from_le_bytes(good[235..243].try_into().unwrap()) as usize;
    let first = evlr + 60;
    // The first entry (the root): key 0..16, offset 16..24, byte size 24..28, points 28..32.
    let mut sized = good.clone();
    sized[first + 24..first + 28].copy_from_slice(&(1i32 << 30).to_le_bytes());
    let (ok, err, out) = info(&sized);
    assert!(ok, "{err}");
    assert!(out.contains("chunks leave the point data"), "{out}");
    let mut counted = good.clone();
    counted[first + 28..first + 32].copy_from_slice(&7i32.to_le_bytes());
    let (ok, err, out) = info(&counted);
    assert!(
        (ok && out.contains("the COPC hierarchy holds")) || (!ok && err.contains("node ")),
        "{ok} {err} {out}"
    );
}
