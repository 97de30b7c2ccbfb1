//! The trajectory files read back by other people's readers: the LiDAR's poses as TUM and KITTI
//! by `evo` (PyPI), the SBET by numpy from the format's published record layout
//! (`scripts/check-trajectories.py`). `#[ignore]`d for a plain `cargo test`: `./scripts/test`
//! makes the Python environment and runs them.

use std::process::Command;

use crate::util::{ran, scratch, text};

/// `process --trajectory-format tum,kitti` on a seeded walk with a lever arm and a turned
/// sensor: evo reads both pose files (and `evo_traj` names their poses), which agree with the
/// poses CSV (the LiDAR's origin and the vehicle's roll, pitch and heading, the boresight
/// undone) to 1 mm and 0.001 degrees, pose for pose and at the same GPS times; the SBET, read
/// by its published layout, agrees with the trajectory CSV: positions (through pyproj into the
/// CRS) and heights to 1 mm, the time of week to 1 microsecond, roll and pitch to 0.001
/// degrees, and the true heading to the grid heading plus PROJ's meridian convergence
/// (Gauss-Bomford: positive where grid north lies east of true north) to 0.001 degrees.
#[test]
#[ignore = "needs evo, numpy and pyproj: run ./scripts/test"]
fn tum_kitti_and_sbet_read_by_evo_and_numpy() {
    let dir = scratch("trajectories");
    let sim = dir.join("sim");
    let p = |x: &std::path::Path| x.to_str().unwrap().to_string();
    let (lever, boresight) = ("0.1,0.4,0.5", "2,-10,90");
    ran(&[
        "simulate",
        "--duration",
        "20",
        "--lever-arm",
        lever,
        "--boresight",
        boresight,
        "-o",
        &p(&sim),
    ]);
    let cloud = dir.join("cloud.las");
    let (cap, rtk, phone) = (
        p(&sim.join("capture.pcap")),
        p(&sim.join("rtk.nmea")),
        p(&sim.join("phone.csv")),
    );
    let out = ran(&[
        "process",
        &cap,
        "--gnss",
        &rtk,
        "--gnss",
        &phone,
        "--crs",
        "EPSG:23700",
        "--lever-arm",
        lever,
        "--boresight",
        boresight,
        "--trajectory-format",
        "tum,kitti",
        "-o",
        &p(&cloud),
    ]);
    for name in ["cloud.poses.tum", "cloud.poses.kitti", "cloud.poses.times"] {
        assert!(
            text(&out.stdout).contains(&format!("wrote {}", p(&dir.join(name))))
                || dir.join(name).exists(),
            "{name} not written"
        );
    }
    let python = std::env::var("LIDARFUSE_PYTHON").expect("LIDARFUSE_PYTHON (./scripts/test)");
    let script = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../scripts/check-trajectories.py");
    let run = Command::new(python)
        .arg(script)
        .arg(p(&dir.join("cloud")))
        .arg("23700")
        .arg(boresight)
        .output()
        .unwrap();
    assert!(run.status.success(), "{}", text(&run.stderr));
    let v: serde_json::Value = serde_json::from_slice(&run.stdout).unwrap();
    let f = |k: &str| v[k].as_f64().unwrap_or_else(|| panic!("{k}: {v}"));
    let poses = std::fs::read_to_string(dir.join("cloud.poses.csv")).unwrap();
    let knots = poses.lines().count() as f64 - 1.0;
    assert!(knots > 150.0, "{knots} knots");
    assert_eq!((f("tum_poses"), f("kitti_poses")), (knots, knots), "{v}");
    for k in ["tum_position_m", "kitti_position_m"] {
        assert!(f(k) < 1e-3, "{k}: {v}");
    }
    for k in ["tum_angle_deg", "kitti_angle_deg"] {
        assert!(f(k) < 1e-3, "{k}: {v}");
    }
    for k in ["tum_time_s", "kitti_time_s"] {
        assert!(f(k) < 1e-6, "{k}: {v}");
    }
    for kind in ["tum", "kitti"] {
        let said = v[format!("evo_traj_{kind}")].as_str().unwrap();
        assert!(
            said.contains(&format!("{knots} poses")),
            "evo_traj {kind}: {said}"
        );
    }
    assert_eq!(f("sbet_records"), f("csv_samples"));
    assert!(f("sbet_records") > 10.0, "{v}");
    assert!(f("sbet_position_m") < 1e-3, "{v}");
    assert!(f("sbet_height_m") < 1e-3, "{v}");
    assert!(f("sbet_time_s") < 1e-6, "{v}");
    for k in ["sbet_roll_deg", "sbet_pitch_deg", "sbet_heading_deg"] {
        assert!(f(k) < 1e-3, "{k}: {v}");
    }
    // EOV's convergence here is 0.006 degrees: the convergence's sign wrong would put the
    // heading 0.012 degrees off, which the check above sees.
    assert!(f("convergence_deg").abs() > 0.003, "{v}");
}
