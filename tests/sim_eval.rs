//! `lidarfuse eval` and `sim::eval` on clouds with known errors: the simulator's own surface
//! points (error only from the LAS 1 mm scale), and the same lifted by 5 cm.

use lidarfuse::fusion::{LasOptions, LasWriter, OutPoint};
use lidarfuse::gnss::{Crs, EnuFrame};
use lidarfuse::sim::{self, Lidar, LidarOptions, Mount, Path, Scene};

use crate::util::{lidarfuse, scratch, text};

/// Writes ENU points as a LAS 1.4 file in `crs` through the project's writer (scale 1 mm,
/// offsets at the first point).
fn write_las(path: &std::path::Path, crs: &Crs, frame: &EnuFrame, points: &[[f64; 3]]) {
    let xyz: Vec<[f64; 3]> = points
        .iter()
        .map(|p| crs.forward(&frame.to_geodetic(*p)).unwrap())
        .collect();
    let opts = LasOptions {
        wkt: crs.wkt(),
        offset_m: xyz[0],
        file_source_id: 0,
        system_identifier: "test".into(),
        intensity: Default::default(),
        vlrs: Vec::new(),
    };
    let mut w = LasWriter::create(path, &opts).unwrap();
    for p in &xyz {
        w.write(&OutPoint {
            xyz_m: *p,
            return_number: 1,
            number_of_returns: 1,
            ..Default::default()
        })
        .unwrap();
    }
    w.finish().unwrap();
}

#[test]
fn eval_scores_known_errors() {
    let dir = scratch("sim_eval");
    let scene = Scene::new(sim::default_scene()).unwrap();
    let path = Path::new(sim::default_path()).unwrap();
    let mount = Mount::default();
    let lidar = Lidar::new(&scene, &path, &mount, LidarOptions::default(), 3);
    let mut returns = Vec::new();
    let mut buf = [0u8; 1206];
    // Half a second standing at the start, then half a second walking (t = 15 s).
    for k in (0..377).chain(11_300..11_677) {
        lidar.data_packet(k, 0, &mut buf, Some(&mut returns));
    }
    let frame = EnuFrame::new(scene.file.origin);
    // The operator's returns are on no scene surface.
    let exact: Vec<[f64; 3]> = returns
        .iter()
        .filter(|r| r.primitive != sim::lidar::OPERATOR)
        .map(|r| r.world_m)
        .collect();
    let utm = Crs::from_epsg(32634).unwrap();
    let exact_las = dir.join("exact.las");
    write_las(&exact_las, &utm, &frame, &exact);
    let s = sim::eval::score_las(&exact_las, &scene).unwrap();
    assert_eq!(s.points as usize, exact.len());
    // Every third point: the first, the fourth, ... of the file (across read batches).
    let told = std::cell::RefCell::new(Vec::new());
    let progress = |share: f64| told.borrow_mut().push(share);
    let third =
        sim::eval::score_las_classified(&exact_las, &scene, None, 3, 0, &|_| Some(0), &progress)
            .unwrap();
    // The share of the file read rises to 1 (one read batch here).
    let told = told.into_inner();
    assert!(told.windows(2).all(|w| w[0] < w[1]), "{told:?}");
    assert_eq!(told.last(), Some(&1.0));
    assert_eq!(third.all.points as usize, exact.len().div_ceil(3));
    // The LAS scale rounds each coordinate to 1 mm: at most 0.87 mm off a surface.
    assert!(
        s.rmse_m < 6e-4 && s.p95_m < 9e-4 && s.within_5cm == 1.0,
        "{s:?}"
    );
    let ground = s
        .primitives
        .iter()
        .find(|p| p.name == "ground-west")
        .unwrap();
    assert!(ground.points > 10_000 && ground.coverage > 0.0 && ground.coverage < 1.0);
    // The same cloud compressed: LAZ reads to the same figures.
    let exact_laz = dir.join("exact.laz");
    write_las(&exact_laz, &utm, &frame, &exact);
    assert!(
        std::fs::metadata(&exact_laz).unwrap().len()
            < std::fs::metadata(&exact_las).unwrap().len() / 2
    );
    assert_eq!(sim::eval::score_las(&exact_laz, &scene).unwrap(), s);
    let pole = s.primitives.iter().find(|p| p.name == "pole-1").unwrap();
    assert!(pole.points > 0, "pole-1 is 3 m beside the start");

    // Lifted by 5 cm in an EOV file: the ground points are 5 cm off, walls and poles barely.
    let lifted: Vec<[f64; 3]> = exact.iter().map(|p| [p[0], p[1], p[2] + 0.05]).collect();
    let lifted_las = dir.join("lifted.las");
    write_las(
        &lifted_las,
        &Crs::from_epsg(23700).unwrap(),
        &frame,
        &lifted,
    );
    let s = sim::eval::score_las(&lifted_las, &scene).unwrap();
    let ground = s
        .primitives
        .iter()
        .find(|p| p.name == "ground-west")
        .unwrap();
    assert!(
        (ground.rmse_m.unwrap() - 0.05).abs() < 1e-3,
        "{:?}",
        ground.rmse_m
    );
    assert!(
        s.rmse_m < 0.05 && s.rmse_m > 0.03 && s.within_10cm == 1.0,
        "{s:?}"
    );

    // The command prints the same figures.
    let eval = || {
        lidarfuse(&[
            "eval",
            lifted_las.to_str().unwrap(),
            "--scene",
            dir.join("scene.json").to_str().unwrap(),
            "--json",
        ])
    };
    let out = eval();
    assert_eq!(out.status.code(), Some(1), "no scene file yet");
    std::fs::write(
        dir.join("scene.json"),
        serde_json::to_string(&scene.file).unwrap(),
    )
    .unwrap();
    let out = eval();
    assert!(out.status.success(), "{}", text(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["cloud"]["points"].as_u64(), Some(s.points));
    assert!((v["cloud"]["rmse_m"].as_f64().unwrap() - s.rmse_m).abs() < 1e-12);
}

/// `eval --poses` against a truth walking north at 1 m/s: poses 3 cm east and 4 cm north of
/// it, heading 0.1 and roll 0.2 degrees off, are 5 cm and those angles off, and a point at
/// 10 m is `√((0.05² + (0.1² + 0.2² / 2) (π/180)² 10²) / 3)` per axis off (hand computed).
#[test]
fn eval_scores_poses_with_known_errors() {
    let dir = scratch("sim_eval_poses");
    let scene = sim::default_scene();
    std::fs::write(
        dir.join("scene.json"),
        serde_json::to_string(&scene).unwrap(),
    )
    .unwrap();
    let t0 = 1_300_000_000i64;
    let mut truth = String::from(
        "time_s,utc,gps_time_s,e_m,n_m,u_m,lat_deg,lon_deg,h_m,heading_deg,pitch_deg,roll_deg,speed_mps\n",
    );
    let mut poses = String::from("gps_time_s,x_m,y_m,z_m,roll_deg,pitch_deg,heading_deg\n");
    for i in 0..=10 {
        let n = i as f64;
        truth.push_str(&format!(
            "{n},-,{}.000000000,0,{n},1.5,0,0,0,0,0,0,1\n",
            t0 + i
        ));
        if i > 0 && i < 10 {
            poses.push_str(&format!("{}.0,0.03,{},1.5,0.2,0,0.1\n", t0 + i, n + 0.04));
        }
    }
    std::fs::write(dir.join("truth.csv"), truth).unwrap();
    std::fs::write(dir.join("cloud.poses.csv"), poses).unwrap();
    let out = lidarfuse(&[
        "eval",
        "--poses",
        dir.join("cloud.poses.csv").to_str().unwrap(),
        "--scene",
        dir.join("scene.json").to_str().unwrap(),
        "--truth",
        dir.join("truth.csv").to_str().unwrap(),
        "--trajectory-crs",
        "enu",
        "--json",
    ]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let p = &v["poses"];
    assert_eq!(p["samples"].as_u64(), Some(9));
    let near = |x: &serde_json::Value, want: f64| (x.as_f64().unwrap() - want).abs() < 1e-6;
    assert!(near(&p["position_rmse_m"], 0.05), "{p}");
    // The two turns compose into 0.2 * 0.1 degrees (in radians) of pitch: 2e-4 degrees.
    let angles = &p["roll_pitch_heading_rmse_deg"];
    let close = |x: &serde_json::Value, want: f64| (x.as_f64().unwrap() - want).abs() < 3e-4;
    assert!(
        close(&angles[0], 0.2) && close(&angles[1], 0.0) && close(&angles[2], 0.1),
        "{p}"
    );
    let r = std::f64::consts::PI / 180.0;
    let want = ((0.05f64.powi(2) + (0.01 + 0.04 / 2.0) * r * r * 100.0) / 3.0).sqrt();
    assert!(near(&p["point_rmse_m"], want), "{p} against {want}");
}
