//! LAS/LAZ output read back by an independent reader: Python `laspy` with `lazrs`
//! (`scripts/check-las.py`). These tests are `#[ignore]`d for a plain `cargo test`; the README's
//! test command (`./scripts/test`) makes the Python environment and runs them with
//! `LIDARFUSE_PYTHON` pointing at it.

use std::process::Command;

use lidarfuse::vlp16::Options;

use crate::util::{lidarfuse, ran, read_png, real, scratch, sweeps, text};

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
/// the WKT record, every point counted, legacy counts zero, header bounds, the creation day
/// (the capture's), and the first and last points field by field, equal to the decoder's own
/// points: intensity scaled to 16 bits, the extra bytes `ring`, `vertical_angle_deg` and
/// `sweep` by name.
#[test]
#[ignore = "needs laspy: run ./scripts/test"]
fn decode_las_and_laz_read_by_laspy() {
    let dir = scratch("las_output_decode");
    let cap = real("mrpt-velodyne/sample_velodyne_vlp16_gps.pcap");
    let f = sweeps(&cap, &Options::default());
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
        for (key, (sweep, p)) in [("first", pts[0]), ("last", pts[pts.len() - 1])] {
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
            // LAS 1.4: intensity over the full 16 bits (255 -> 65535).
            assert_eq!(q["intensity"].as_u64(), Some(u64::from(p.intensity) * 257));
            assert_eq!(q["return_number"].as_u64(), Some(u64::from(p.ret.number())));
            assert_eq!(
                q["number_of_returns"].as_u64(),
                Some(u64::from(p.ret.count()))
            );
            assert_eq!(q["ring"].as_f64(), Some(f64::from(p.laser_id)));
            assert_eq!(q["sweep"].as_f64(), Some(sweep as f64));
            assert_eq!(q["user_data"], 0);
            assert_eq!(q["scan_angle_deg"], 0.0);
            assert_eq!(q["classification"], 0);
            // The laser's angle of the VLP-16 manual's table (laser id 2k: -15 + 2k degrees,
            // 2k + 1: 1 + 2k), not the return's own elevation (the sensor's vertical offsets
            // move a near return off it).
            let l = i32::from(p.laser_id);
            let table = if l % 2 == 0 { -15 + l } else { l };
            assert_eq!(
                q["vertical_angle_deg"].as_f64(),
                Some(f64::from(table)),
                "{key} vertical angle {q}"
            );
        }
        assert_eq!(
            v["extra_bytes"],
            serde_json::json!(["ring", "vertical_angle_deg", "sweep"])
        );
        assert_eq!(v["legacy_counts"], serde_json::json!([0, 0, 0, 0, 0, 0]));
        assert_eq!(v["creation_date"], "2016-01-21");
        // MRPT's capture: 2016-01-21 08:18:02 UTC is GPS second 1137399499 (17 leap seconds).
        assert!((v["first"]["gps_time"].as_f64().unwrap() - 137_399_499.34).abs() < 0.01);
        seen.push(v);
    }
    assert_eq!(seen[0], seen[1], "LAS and LAZ read the same");
}

/// `lidarfuse process -o x.las|x.laz` read back by laspy: LAS 1.4, point format 6, the WKT
/// (UTM 34N) and standard-GPS-time bits, header count and bounds equal to the points' own in
/// both, legacy counts zero, counts by return, GPS times inside the drive, the creation day
/// (the drive's), ground classified, and sample points' fields (`vertical_angle_deg` = the
/// laser's vertical angle of the VLP-16 manual's table for its `ring`; point source id = the
/// file source id); LAS and LAZ read the same, GUID included.
#[test]
#[ignore = "needs laspy: run ./scripts/test"]
fn process_las_and_laz_read_by_laspy() {
    let dir = scratch("las_output_process");
    let sim = dir.join("sim");
    let p = |x: &std::path::Path| x.to_str().unwrap().to_string();
    ran(&["simulate", "--duration", "4", "-o", &p(&sim)]);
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
        ran(&[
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
        // Both: the bounds of the points exactly.
        let slack = 1e-6;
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
            assert_eq!(q["point_source_id"], 1);
            let laser = q["ring"].as_f64().unwrap() as usize;
            assert!(
                (q["vertical_angle_deg"].as_f64().unwrap() - vertical[laser]).abs() <= 0.005,
                "{key}: {q}"
            );
            let (x, y) = (q["x"].as_f64().unwrap(), q["y"].as_f64().unwrap());
            // The campus origin (47.4979 N, 19.0402 E) in UTM 34N, within the VLP-16's range.
            assert!(
                (x - 352_397.0).abs() < 150.0 && (y - 5_262_358.0).abs() < 150.0,
                "{q}"
            );
        }
        assert_eq!(v["legacy_counts"], serde_json::json!([0, 0, 0, 0, 0, 0]));
        assert_eq!(v["creation_date"], "2019-10-14");
        // The simulated street: the levelling's ground is class 2, a large share, not all.
        let ground = v["by_class"]["2"].as_u64().unwrap_or(0);
        assert!(
            ground > written / 10 && ground < written * 9 / 10,
            "{ground} of {written} ground"
        );
        assert_eq!(
            ground + v["by_class"]["0"].as_u64().unwrap_or(0),
            written,
            "{}",
            v["by_class"]
        );
        seen.push(v);
    }
    assert_eq!(seen[0], seen[1], "LAS and LAZ read the same points");
    // lasinfo's view: the two headers byte for byte, but for what compression changes (the
    // compression bit of the point format, the offset to the points and the VLR count: LAZ
    // adds the laszip VLR; the start of the EVLRs after the points).
    let head = |name: &str| {
        let mut h = std::fs::read(dir.join(name)).unwrap()[..375].to_vec();
        h[104] &= 0x7f;
        for r in [96..104, 235..243] {
            h[r].fill(0);
        }
        h
    };
    let (las, laz) = (head("las/cloud.las"), head("laz/cloud.laz"));
    // lidarfuse's own reading of both agrees with laspy's and finds nothing amiss.
    for (name, v) in ["las/cloud.las", "laz/cloud.laz"].iter().zip(&seen) {
        let out = ran(&["info", "--json", &p(&dir.join(name))]);
        let i: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        assert_eq!(i["problems"], serde_json::json!([]), "{name}");
        assert_eq!(i["points"], v["count"]);
        assert_eq!(i["by_class"], v["by_class"]);
        assert_eq!(i["guid"], v["guid"]);
        assert_eq!(i["min"], v["data_mins"]);
        assert_eq!(i["extra_bytes"], v["extra_bytes"]);
    }
    for (i, (a, b)) in las.iter().zip(&laz).enumerate() {
        assert_eq!(a, b, "header byte {i} differs between LAS and LAZ");
    }
}

/// `lidarfuse info CLOUD` on a file laspy wrote (LAS 1.2, point format 3, classes and
/// returns set, header bounds widened on purpose): the counts per class and return are the
/// ones written, the points' extent the one written, and the widened bounds are named as a
/// problem; the same file with laspy's own header has none.
#[test]
#[ignore = "needs laspy: run ./scripts/test"]
fn info_reads_a_cloud_laspy_wrote() {
    let dir = scratch("las_output_info");
    let python = std::env::var("LIDARFUSE_PYTHON").expect("LIDARFUSE_PYTHON (./scripts/test)");
    let script = r#"
import sys, numpy as np, laspy
h = laspy.LasHeader(point_format=3, version="1.2")
h.scales = [0.01, 0.01, 0.01]
h.offsets = [500000.0, 5000000.0, 0.0]
n = 1000
las = laspy.LasData(h)
i = np.arange(n)
las.x = 500000.0 + i * 0.1
las.y = 5000000.0 + (i % 10) * 1.0
las.z = 100.0 + (i % 7)
las.classification = np.where(i % 4 == 0, 2, 1).astype(np.uint8)
las.return_number = (1 + (i % 2)).astype(np.uint8)
las.number_of_returns = np.full(n, 2, dtype=np.uint8)
las.gps_time = 1000.0 + i * 0.01
las.intensity = i.astype(np.uint16)
las.write(sys.argv[1])
# laspy sets the bounds from the points as it writes; widen max x in the bytes afterwards.
import shutil, struct
shutil.copy(sys.argv[1], sys.argv[2])
with open(sys.argv[2], "r+b") as f:
    f.seek(179)
    (mx,) = struct.unpack("<d", f.read(8))
    f.seek(179)
    f.write(struct.pack("<d", mx + 5.0))
"#;
    let (good, bad) = (dir.join("good.las"), dir.join("bad.las"));
    let out = Command::new(python)
        .args(["-c", script])
        .arg(&good)
        .arg(&bad)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", text(&out.stderr));
    let info = |p: &std::path::Path| -> serde_json::Value {
        serde_json::from_slice(&ran(&["info", "--json", p.to_str().unwrap()]).stdout).unwrap()
    };
    let g = info(&good);
    assert_eq!(
        (g["version"].as_str(), g["point_format"].as_u64()),
        (Some("1.2"), Some(3))
    );
    assert_eq!(g["points"], 1000);
    assert_eq!(g["by_class"], serde_json::json!({"1": 750, "2": 250}));
    assert_eq!(g["by_return"], serde_json::json!({"1": 500, "2": 500}));
    assert_eq!(g["min"], serde_json::json!([500000.0, 5000000.0, 100.0]));
    assert_eq!(g["max"], serde_json::json!([500099.9, 5000009.0, 106.0]));
    assert_eq!(g["gps_time_s"], serde_json::json!([1000.0, 1009.99]));
    assert_eq!(g["intensity"], serde_json::json!([0, 999]));
    assert_eq!(g["problems"], serde_json::json!([]));
    let b = info(&bad);
    let problems = b["problems"].to_string();
    assert!(problems.contains("x bounds"), "{problems}");
    let human = lidarfuse(&["info", bad.to_str().unwrap()]);
    assert!(
        text(&human.stdout).contains("problem      x bounds"),
        "{}",
        text(&human.stdout)
    );
    // `render --colour class --bare` of the same file: each point its own pixel (0.1 m apart,
    // pixels of 100 m / 1600), 250 ground brown, 750 class 1 grey; without --bare the legend
    // holds a swatch of each, 8 x 8 pixels (font pixels of 1 on a picture 144 pixels high),
    // over some of the points.
    let png_path = dir.join("classes.png");
    ran(&[
        "render",
        good.to_str().unwrap(),
        "-o",
        png_path.to_str().unwrap(),
        "--colour",
        "class",
        "--bare",
    ]);
    let png = read_png(&png_path);
    let count = |c: [u8; 3]| png.pixels.chunks_exact(3).filter(|p| *p == c).count();
    assert_eq!((count([160, 110, 50]), count([170, 170, 170])), (250, 750));
    let marked = dir.join("classes-marked.png");
    ran(&[
        "render",
        good.to_str().unwrap(),
        "-o",
        marked.to_str().unwrap(),
        "--colour",
        "class",
    ]);
    let png = read_png(&marked);
    let count = |c: [u8; 3]| png.pixels.chunks_exact(3).filter(|p| *p == c).count();
    assert!(count([160, 110, 50]) >= 64 && count([170, 170, 170]) >= 64);
    assert!(
        count([255, 255, 255]) > 200,
        "the caption, scale bar and legend's words"
    );
}

/// `--height egm2008` (and `--crs EPSG:32634+3855`, the same): every point lies lower than the
/// ellipsoidal run's by the geoid undulation at the site (the x, y the same), the WKT is a
/// compound CRS that pyproj reads as UTM 34N + EGM2008 height, and the undulation agrees with
/// PROJ's EGM96 grid there (`egm96_15.gtx` of Debian's proj-data) within the two models'
/// difference and the crate's 3-degree grid (1.5 m); the crate's own published value
/// (17.225 m at 0, 0) is checked in gnss's unit tests.
#[test]
#[ignore = "needs laspy and pyproj: run ./scripts/test"]
fn geoid_heights_with_a_compound_crs() {
    let dir = scratch("las_output_heights");
    let sim = dir.join("sim");
    let p = |x: &std::path::Path| x.to_str().unwrap().to_string();
    ran(&["simulate", "--duration", "3", "-o", &p(&sim)]);
    let (cap, rtk) = (p(&sim.join("capture.pcap")), p(&sim.join("rtk.nmea")));
    let clouds = ["ell/c.las", "egm/c.las", "compound/c.las"].map(|n| dir.join(n));
    for (cloud, extra) in clouds.iter().zip([
        &[][..],
        &["--height", "egm2008"][..],
        &["--crs", "EPSG:32634+3855"][..],
    ]) {
        std::fs::create_dir_all(cloud.parent().unwrap()).unwrap();
        let mut args = vec!["process", &cap, "--gnss", &rtk];
        args.extend_from_slice(extra);
        let c = p(cloud);
        args.extend(["-o", &c]);
        ran(&args);
    }
    let python = std::env::var("LIDARFUSE_PYTHON").expect("LIDARFUSE_PYTHON (./scripts/test)");
    let script = r#"
import json, sys, numpy as np, laspy, pyproj
pyproj.datadir.append_data_dir("/usr/share/proj")
out = {}
for name, path in zip(["ell", "egm", "compound"], sys.argv[1:]):
    las = laspy.read(path)
    crs = las.header.parse_crs()
    out[name] = {
        "x": float(las.x[0]), "y": float(las.y[0]), "z": float(las.z[0]),
        "dz_spread": None,
        "compound": crs.is_compound,
        "epsg": [c.to_epsg() for c in crs.sub_crs_list] if crs.is_compound else [crs.to_epsg()],
        "zs": np.asarray(las.z[:1000]).tolist(),
    }
utm = pyproj.CRS.from_epsg(32634)
lon, lat = pyproj.Transformer.from_crs(utm, 4326, always_xy=True).transform(out["ell"]["x"], out["ell"]["y"])
# Only the grid's own transformation: without the grid PROJ falls back to a ballpark one that
# leaves heights as they are (an undulation of 0).
try:
    g = pyproj.transformer.TransformerGroup("EPSG:4979", "EPSG:4326+5773", always_xy=True)
    _, _, h96 = g.transformers[0].transform(lon, lat, 0.0) if g.best_available else (0, 0, np.nan)
    out["egm96_undulation"] = -h96 if np.isfinite(h96) else None
except Exception:
    out["egm96_undulation"] = None
out["lat"], out["lon"] = lat, lon
print(json.dumps(out))
"#;
    let out = Command::new(python)
        .args(["-c", script])
        .args(clouds.iter().map(|c| p(c)))
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", text(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let (lat, lon) = (v["lat"].as_f64().unwrap(), v["lon"].as_f64().unwrap());
    let n = lidarfuse::gnss::geoid_height_m(lat, lon);
    assert!(
        (n - 43.0).abs() < 2.0,
        "Budapest's undulation is about 43 m: {n}"
    );
    for name in ["egm", "compound"] {
        let (e, g) = (&v["ell"], &v[name]);
        assert_eq!(
            (e["x"].clone(), e["y"].clone()),
            (g["x"].clone(), g["y"].clone())
        );
        let zs = |w: &serde_json::Value| -> Vec<f64> {
            w["zs"]
                .as_array()
                .unwrap()
                .iter()
                .map(|z| z.as_f64().unwrap())
                .collect()
        };
        for (a, b) in zs(e).iter().zip(zs(g)) {
            // Within 2 mm: the undulation moves by well under a millimetre across the
            // scene, and each height is rounded to the millimetre.
            assert!((a - b - n).abs() < 2e-3, "{name}: {a} - {b} vs N {n}");
        }
        assert_eq!(g["compound"], true, "{name}");
        assert_eq!(g["epsg"], serde_json::json!([32634, 3855]), "{name}");
    }
    assert_eq!(v["ell"]["compound"], false);
    assert_eq!(v["ell"]["epsg"], serde_json::json!([32634]));
    match v["egm96_undulation"].as_f64() {
        Some(n96) => assert!((n - n96).abs() < 1.5, "EGM2008 {n} m vs EGM96 {n96} m"),
        None => eprintln!("PROJ's egm96_15.gtx not found: the EGM96 comparison is skipped"),
    }
}

/// `--crs EPSG:32634+5773 --geoid egm96_15.gtx` (PROJ's EGM96 grid, Debian's proj-data): every
/// point lies lower than the ellipsoidal run's by the undulation PROJ itself gives at the site
/// (within 2 mm: each height is rounded to the millimetre), x and y the same (within the 1 mm
/// step), and pyproj reads the WKT as UTM 34N + EGM96 height. The same grid as GeoTIFF (PROJ's
/// grid format; written by GDAL through rasterio, tie point at the corner with deflate tiles
/// and at the centre with LZW strips) gives the same cloud byte for byte. Skipped, with a line,
/// where the grid is not installed.
#[test]
#[ignore = "needs laspy and pyproj: run ./scripts/test"]
fn geoid_grid_heights_agree_with_proj() {
    let grid = std::path::Path::new("/usr/share/proj/egm96_15.gtx");
    if !grid.exists() {
        eprintln!(
            "{} not found (apt install proj-data): skipped",
            grid.display()
        );
        return;
    }
    let dir = scratch("las_output_geoid_grid");
    let sim = dir.join("sim");
    let p = |x: &std::path::Path| x.to_str().unwrap().to_string();
    ran(&["simulate", "--duration", "3", "-o", &p(&sim)]);
    let (cap, rtk) = (p(&sim.join("capture.pcap")), p(&sim.join("rtk.nmea")));
    let (ell, egm) = (dir.join("ell/c.las"), dir.join("egm96/c.las"));
    for (cloud, extra) in [
        (&ell, &[][..]),
        (
            &egm,
            &[
                "--crs",
                "EPSG:32634+5773",
                "--geoid",
                grid.to_str().unwrap(),
            ][..],
        ),
    ] {
        std::fs::create_dir_all(cloud.parent().unwrap()).unwrap();
        let c = p(cloud);
        let mut args = vec!["process", &cap, "--gnss", &rtk, "-o", &c];
        args.extend_from_slice(extra);
        ran(&args);
    }
    let python = std::env::var("LIDARFUSE_PYTHON").expect("LIDARFUSE_PYTHON (./scripts/test)");
    let script = r#"
import json, sys, numpy as np, laspy, pyproj
pyproj.datadir.append_data_dir("/usr/share/proj")
a, b = laspy.read(sys.argv[1]), laspy.read(sys.argv[2])
crs = b.header.parse_crs()
lon, lat = pyproj.Transformer.from_crs(32634, 4326, always_xy=True).transform(float(a.x[0]), float(a.y[0]))
_, _, h = pyproj.Transformer.from_crs("EPSG:4979", "EPSG:4326+5773", always_xy=True).transform(lon, lat, 0.0)
d = np.asarray(a.z[:2000]) - np.asarray(b.z[:2000])
print(json.dumps({"n_proj": -h, "d_min": float(d.min()), "d_max": float(d.max()),
    "xy_steps": int(max(np.abs(a.X.astype(np.int64) - b.X).max(), np.abs(a.Y.astype(np.int64) - b.Y).max())),
    "epsg": [c.to_epsg() for c in crs.sub_crs_list] if crs.is_compound else None}))
"#;
    let out = Command::new(python)
        .args(["-c", script, &p(&ell), &p(&egm)])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", text(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let n = v["n_proj"].as_f64().unwrap();
    assert!((n - 43.85).abs() < 0.1, "EGM96 at Budapest is 43.85 m: {v}");
    for k in ["d_min", "d_max"] {
        assert!((v[k].as_f64().unwrap() - n).abs() < 2e-3, "{k}: {v}");
    }
    // x and y the same but for rounding: a coordinate on a half millimetre may round either
    // way when the pose's height differs by 44 m.
    assert!(v["xy_steps"].as_i64().unwrap() <= 1, "{v}");
    assert_eq!(v["epsg"], serde_json::json!([32634, 5773]));

    let tiffs = [dir.join("area.tif"), dir.join("point.tif")];
    let convert = r#"
import sys, rasterio
with rasterio.open(sys.argv[1]) as s:
    prof = s.profile
    prof.update(driver="GTiff", compress="deflate", tiled=True, blockxsize=256, blockysize=256)
    with rasterio.open(sys.argv[2], "w", **prof) as d:
        d.write(s.read())
    prof.update(compress="lzw", tiled=False)
    with rasterio.open(sys.argv[3], "w", **prof) as d:
        d.write(s.read())
        d.update_tags(AREA_OR_POINT="Point")
"#;
    let out = Command::new(std::env::var("LIDARFUSE_PYTHON").unwrap())
        .args([
            "-c",
            convert,
            grid.to_str().unwrap(),
            &p(&tiffs[0]),
            &p(&tiffs[1]),
        ])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", text(&out.stderr));
    let want = std::fs::read(&egm).unwrap();
    for tif in &tiffs {
        let cloud = dir.join(format!(
            "{}/c.las",
            tif.file_stem().unwrap().to_str().unwrap()
        ));
        std::fs::create_dir_all(cloud.parent().unwrap()).unwrap();
        let c = p(&cloud);
        ran(&[
            "process",
            &cap,
            "--gnss",
            &rtk,
            "-o",
            &c,
            "--crs",
            "EPSG:32634+5773",
            "--geoid",
            &p(tif),
        ]);
        assert!(
            std::fs::read(&cloud).unwrap() == want,
            "{} gives another cloud",
            tif.display()
        );
    }
}
