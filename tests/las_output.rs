//! LAS/LAZ output read back by an independent reader: Python `laspy` with `lazrs`
//! (`scripts/check-las.py`). These tests are `#[ignore]`d for a plain `cargo test`; the README's
//! test command (`./scripts/test`) makes the Python environment and runs them with
//! `LIDARFUSE_PYTHON` pointing at it.

use std::process::Command;

use lidarfuse::vlp16::Options;

use crate::util::{frames, lidarfuse, real, scratch, text};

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
        let out = lidarfuse(&[
            "decode",
            cap.to_str().unwrap(),
            "-o",
            out_path.to_str().unwrap(),
        ]);
        assert!(out.status.success(), "{}", text(&out.stderr));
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

/// `lidarfuse process -o x.las|x.laz` read back by laspy: LAS 1.4, point format 6, the WKT
/// (UTM 34N) and standard-GPS-time bits, header count and bounds equal to the points' own
/// (the header is patched in place for plain LAS), counts by return, GPS times inside the
/// drive, and sample points' fields (scan angle = the laser's vertical angle of the VLP-16
/// manual's table; user data = laser id); LAS and LAZ read the same.
#[test]
#[ignore = "needs laspy: run ./scripts/test"]
fn process_las_and_laz_read_by_laspy() {
    let dir = scratch("las_output_process");
    let sim = dir.join("sim");
    let run = |args: &[&str]| {
        let out = lidarfuse(args);
        assert!(out.status.success(), "{}", text(&out.stderr));
    };
    let p = |x: &std::path::Path| x.to_str().unwrap().to_string();
    run(&["simulate", "--duration", "4", "-o", &p(&sim)]);
    // VLP-16 manual: vertical angles by laser id.
    let vertical = [
        -15.0, 1.0, -13.0, 3.0, -11.0, 5.0, -9.0, 7.0, -7.0, 9.0, -5.0, 11.0, -3.0, 13.0, -1.0,
        15.0,
    ];
    let mut seen = Vec::new();
    // Each in a directory of its own: x.las and x.laz would share their sidecars.
    for name in ["las/cloud.las", "laz/cloud.laz"] {
        let cloud = dir.join(name);
        std::fs::create_dir_all(cloud.parent().unwrap()).unwrap();
        run(&[
            "process",
            &p(&sim.join("capture.pcap")),
            "--gnss",
            &p(&sim.join("rtk.nmea")),
            "-o",
            &p(&cloud),
        ]);
        let report: serde_json::Value = serde_json::from_str(
            &std::fs::read_to_string(cloud.with_extension("report.json")).unwrap(),
        )
        .unwrap();
        let written = report["points"]["written"].as_u64().unwrap();
        let v = laspy(&cloud);
        assert_eq!(v["version"], "1.4");
        assert_eq!(v["point_format"], 6);
        assert_eq!(v["global_encoding_gps_standard"], true);
        assert_eq!(v["global_encoding_wkt"], true);
        let wkt = v["wkt"].as_str().unwrap();
        assert!(wkt.contains("UTM zone 34N"), "{wkt}");
        assert_eq!(v["count"].as_u64(), Some(written));
        assert_eq!(v["header_count"].as_u64(), Some(written));
        assert_eq!(v["points_by_return"][0].as_u64(), Some(written));
        // Plain LAS: the bounds of the points exactly; LAZ (the las crate's header) rounds
        // them outward by up to the 1 mm scale.
        let slack = if name.ends_with(".laz") {
            1e-3 + 1e-6
        } else {
            1e-6
        };
        for axis in 0..3 {
            let (lo, hi) = (
                v["mins"][axis].as_f64().unwrap(),
                v["maxs"][axis].as_f64().unwrap(),
            );
            let (dlo, dhi) = (
                v["data_mins"][axis].as_f64().unwrap(),
                v["data_maxs"][axis].as_f64().unwrap(),
            );
            assert!(
                lo <= dlo + 1e-6 && dlo - lo <= slack,
                "{name} min axis {axis}: {lo} vs {dlo}"
            );
            assert!(
                hi >= dhi - 1e-6 && hi - dhi <= slack,
                "{name} max axis {axis}: {hi} vs {dhi}"
            );
        }
        // The drive starts 2019-10-14T18:40:00Z = GPS 1255113618 s (18 leap seconds); 4 s long.
        let t = &v["gps_time_range"];
        let (t0, t1) = (t[0].as_f64().unwrap(), t[1].as_f64().unwrap());
        assert!(
            t0 >= 255_113_618.0 && t1 <= 255_113_622.0 && t1 > t0 + 3.5,
            "{t}"
        );
        for key in ["first", "last"] {
            let q = &v[key];
            assert_eq!(q["return_number"], 1);
            assert_eq!(q["number_of_returns"], 1);
            let laser = q["user_data"].as_u64().unwrap() as usize;
            assert!(
                (q["scan_angle_deg"].as_f64().unwrap() - vertical[laser]).abs() <= 0.006,
                "{key}: {q}"
            );
            let (x, y) = (q["x"].as_f64().unwrap(), q["y"].as_f64().unwrap());
            // The campus origin (47.4979 N, 19.0402 E) in UTM 34N, within the VLP-16's range.
            assert!(
                (x - 352_397.0).abs() < 150.0 && (y - 5_262_358.0).abs() < 150.0,
                "{q}"
            );
        }
        seen.push(v);
    }
    for v in &mut seen {
        let m = v.as_object_mut().unwrap();
        m.remove("mins");
        m.remove("maxs");
    }
    assert_eq!(seen[0], seen[1], "LAS and LAZ read the same points");
}
