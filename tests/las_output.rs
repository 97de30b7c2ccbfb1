//! LAS/LAZ output read back by an independent reader: Python `laspy` with `lazrs`
//! (`scripts/check-las.py`). These tests are `#[ignore]`d for a plain `cargo test`; the README's
//! test command (`./scripts/test`) makes the Python environment and runs them with
//! `LIDARFUSE_PYTHON` pointing at it.

use std::process::Command;

use lidarfuse::vlp16::Options;

use crate::util::{frames, real, scratch};

/// laspy's view of a file.
fn laspy(path: &std::path::Path) -> serde_json::Value {
    let python = std::env::var("LIDARFUSE_PYTHON").expect(
        "LIDARFUSE_PYTHON is not set: run ./scripts/test, which makes the laspy environment",
    );
    let script =
        std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../scripts/check-las.py");
    let out = Command::new(python)
        .arg(script)
        .arg(path)
        .output()
        .expect("run python");
    assert!(
        out.status.success(),
        "check-las.py: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("check-las.py JSON")
}

/// `lidarfuse decode -o x.las|x.laz`: LAS 1.4, point format 6, WKT and standard-GPS-time bits,
/// the WKT record, every point counted, header bounds, and the first and last points field by
/// field, equal to the decoder's own points.
#[test]
#[ignore = "needs laspy: run ./scripts/test"]
fn decode_las_and_laz_read_by_laspy() {
    let dir = scratch("las_output_decode");
    let cap = real("mrpt-velodyne/sample_velodyne_vlp16_gps.pcap");
    let f = frames(&cap, &Options::default());
    let pts: Vec<_> = f
        .iter()
        .flat_map(|fr| fr.points.iter().map(move |p| (fr.index, p)))
        .collect();
    let mut seen = Vec::new();
    for name in ["points.las", "points.laz"] {
        let out_path = dir.join(name);
        let out = Command::new(env!("CARGO_BIN_EXE_lidarfuse"))
            .args([
                "decode",
                cap.to_str().unwrap(),
                "-o",
                out_path.to_str().unwrap(),
            ])
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let v = laspy(&out_path);
        assert_eq!(v["version"], "1.4");
        assert_eq!(v["point_format"], 6);
        assert_eq!(v["global_encoding_gps_standard"], true);
        assert_eq!(v["global_encoding_wkt"], true);
        assert!(v["wkt"]
            .as_str()
            .unwrap()
            .starts_with("LOCAL_CS[\"lidarfuse sensor frame"));
        assert_eq!(v["count"].as_u64(), Some(pts.len() as u64));
        assert_eq!(v["header_count"].as_u64(), Some(pts.len() as u64));
        assert_eq!(v["scales"], serde_json::json!([0.001, 0.001, 0.001]));
        for axis in 0..3 {
            let c = |p: &lidarfuse::vlp16::Point| f64::from([p.x_m, p.y_m, p.z_m][axis]);
            let lo = pts.iter().map(|(_, p)| c(p)).fold(f64::INFINITY, f64::min);
            let hi = pts
                .iter()
                .map(|(_, p)| c(p))
                .fold(f64::NEG_INFINITY, f64::max);
            // The las crate rounds the header bounds outward to the 1 mm scale.
            let (hmin, hmax) = (
                v["mins"][axis].as_f64().unwrap(),
                v["maxs"][axis].as_f64().unwrap(),
            );
            assert!(
                hmin <= lo + 5e-4 && lo - hmin <= 1e-3 + 1e-9,
                "axis {axis} min {hmin} vs {lo}"
            );
            assert!(
                hmax >= hi - 5e-4 && hmax - hi <= 1e-3 + 1e-9,
                "axis {axis} max {hmax} vs {hi}"
            );
        }
        for (key, (frame, p)) in [("first", pts[0]), ("last", pts[pts.len() - 1])] {
            let q = &v[key];
            assert!(
                (q["x"].as_f64().unwrap() - f64::from(p.x_m)).abs() <= 5e-4,
                "{key} x"
            );
            assert!(
                (q["y"].as_f64().unwrap() - f64::from(p.y_m)).abs() <= 5e-4,
                "{key} y"
            );
            assert!(
                (q["z"].as_f64().unwrap() - f64::from(p.z_m)).abs() <= 5e-4,
                "{key} z"
            );
            assert!(
                (q["gps_time"].as_f64().unwrap() - p.time.adjusted_standard_s()).abs() < 1e-6,
                "{key} time"
            );
            assert_eq!(q["intensity"].as_u64(), Some(u64::from(p.intensity)));
            assert_eq!(q["return_number"].as_u64(), Some(u64::from(p.ret.number())));
            assert_eq!(
                q["number_of_returns"].as_u64(),
                Some(u64::from(p.ret.count()))
            );
            assert_eq!(q["user_data"].as_u64(), Some(u64::from(p.laser_id)));
            assert_eq!(q["point_source_id"].as_u64(), Some(frame % 65_536));
            let elev = f64::from(p.z_m)
                .atan2(f64::from(p.x_m).hypot(f64::from(p.y_m)))
                .to_degrees();
            assert!(
                (q["scan_angle_deg"].as_f64().unwrap() - elev).abs() <= 0.006,
                "{key} scan angle"
            );
        }
        // MRPT's capture: 2016-01-21 08:18:02 UTC is GPS second 1137399499 (17 leap seconds).
        assert!((v["first"]["gps_time"].as_f64().unwrap() - 137_399_499.34).abs() < 0.01);
        seen.push(v);
    }
    assert_eq!(seen[0], seen[1], "LAS and LAZ read the same");
}
