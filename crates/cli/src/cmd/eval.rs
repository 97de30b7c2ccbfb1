//! `lidarfuse eval`: a cloud's distance to the scene it was made from, and a trajectory's
//! error against the truth.

use anyhow::Context;
use lidarfuse::gnss::{self, EnuFrame, Geodetic};
use lidarfuse::sim::{self, Scene, SceneFile, Truth};
use lidarfuse::timebase::GpsTime;

use crate::args::EvalArgs;

/// Runs `lidarfuse eval`.
pub fn run(a: &EvalArgs) -> anyhow::Result<()> {
    let text = std::fs::read_to_string(&a.scene)
        .with_context(|| format!("reading {}", a.scene.display()))?;
    let file: SceneFile = serde_json::from_str(&text)
        .with_context(|| format!("{}: not a scene file", a.scene.display()))?;
    let scene = Scene::new(file)?;
    // With --near-path, only the points within that distance of the truth's path count.
    let near = match (a.near_path, &a.truth) {
        (Some(r), Some(t)) => Some(sim::eval::NearPath::new(&Truth::read(t)?, r)),
        _ => None,
    };
    let cloud = a
        .cloud
        .as_ref()
        .map(|c| sim::eval::score_las_near(c, &scene, near.as_ref()))
        .transpose()?;
    let traj = match (&a.trajectory, &a.truth) {
        (Some(t), Some(truth)) => Some(score_trajectory(a, t, truth, &scene)?),
        _ => None,
    };
    if a.json {
        say!(
            "{}",
            serde_json::to_string_pretty(
                &serde_json::json!({ "cloud": cloud, "trajectory": traj })
            )?
        );
        return Ok(());
    }
    if let (Some(score), Some(path)) = (&cloud, &a.cloud) {
        say!("{}: {} points", path.display(), score.points);
        say!(
            "distance to the nearest surface: RMSE {:.4} m, median {:.4} m, p95 {:.4} m; {:.1} % within 5 cm, {:.1} % within 10 cm",
            score.rmse_m,
            score.median_m,
            score.p95_m,
            100.0 * score.within_5cm,
            100.0 * score.within_10cm
        );
        say!(
            "{:<20} {:>10} {:>10} {:>9}",
            "primitive",
            "points",
            "RMSE m",
            "coverage"
        );
        for p in &score.primitives {
            let rmse = p.rmse_m.map_or("-".to_string(), |r| format!("{r:.4}"));
            say!(
                "{:<20} {:>10} {:>10} {:>8.1}%",
                p.name,
                p.points,
                rmse,
                100.0 * p.coverage
            );
        }
    }
    if let Some(t) = &traj {
        say!(
            "trajectory: {} samples; horizontal RMSE {:.4} m, p95 {:.4} m, max {:.4} m; vertical RMSE {:.4} m, max {:.4} m",
            t.samples, t.horizontal_rmse_m, t.horizontal_p95_m, t.horizontal_max_m, t.vertical_rmse_m, t.vertical_max_m
        );
    }
    Ok(())
}

/// Reads the trajectory and the truth (and the mount from `simulation.json` beside it).
fn score_trajectory(
    a: &EvalArgs,
    path: &std::path::Path,
    truth_path: &std::path::Path,
    scene: &Scene,
) -> anyhow::Result<sim::TrajectoryScore> {
    let truth = Truth::read(truth_path)?;
    let frame = EnuFrame::new(scene.file.origin);
    let text =
        std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    let samples = if path
        .extension()
        .is_some_and(|e| e == "geojson" || e == "json")
    {
        geojson_samples(&text, &frame)
            .with_context(|| format!("{}: not a lidarfuse trajectory GeoJSON", path.display()))?
    } else {
        let crs = a
            .trajectory_crs
            .resolve(&scene.file.origin, gnss::Backend::Proj4rs)?;
        csv_samples(&text, &crs, &frame)
            .with_context(|| format!("{}: not a lidarfuse trajectory CSV", path.display()))?
    };
    let offset = if a.trajectory_point == "antenna" {
        let sim_json = truth_path.with_file_name(sim::run::names::SIMULATION);
        let mount = match std::fs::read_to_string(&sim_json) {
            Ok(t) => {
                let v: serde_json::Value = serde_json::from_str(&t)
                    .with_context(|| format!("{}: not JSON", sim_json.display()))?;
                serde_json::from_value::<sim::Mount>(v["config"]["mount"].clone())
                    .with_context(|| format!("{}: no mount", sim_json.display()))?
            }
            Err(_) => sim::Mount::default(),
        };
        mount.lever_arm_sensor_m()
    } else {
        [0.0; 3]
    };
    Ok(sim::eval::score_trajectory(&samples, &truth, offset))
}

/// Samples of a `lidarfuse trajectory` CSV: GPS seconds and CRS x/y/z.
fn csv_samples(
    text: &str,
    crs: &gnss::Crs,
    frame: &EnuFrame,
) -> anyhow::Result<Vec<(GpsTime, [f64; 3])>> {
    let mut out = Vec::new();
    for (i, line) in text.lines().enumerate().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        anyhow::ensure!(f.len() >= 5, "line {}: too few columns", i + 1);
        let (s, ns) = f[0].split_once('.').unwrap_or((f[0], "0"));
        let t = GpsTime::from_nanos(
            s.parse::<i64>()? * 1_000_000_000 + format!("{ns:0<9}")[..9].parse::<i64>()?,
        );
        let xyz = [f[2].parse()?, f[3].parse()?, f[4].parse()?];
        out.push((t, frame.to_enu(&crs.inverse(xyz)?)));
    }
    Ok(out)
}

/// Samples of a `lidarfuse trajectory` GeoJSON: its Point features' UTC and position.
fn geojson_samples(text: &str, frame: &EnuFrame) -> anyhow::Result<Vec<(GpsTime, [f64; 3])>> {
    let v: serde_json::Value = serde_json::from_str(text)?;
    let mut out = Vec::new();
    for f in v["features"].as_array().into_iter().flatten() {
        if f["geometry"]["type"] != "Point" {
            continue;
        }
        let c = &f["geometry"]["coordinates"];
        let g = Geodetic {
            lon_deg: c[0].as_f64().unwrap_or(f64::NAN),
            lat_deg: c[1].as_f64().unwrap_or(f64::NAN),
            height_m: c[2].as_f64().unwrap_or(f64::NAN),
        };
        let utc = f["properties"]["utc"]
            .as_str()
            .and_then(gnss::parse_iso8601)
            .ok_or_else(|| anyhow::anyhow!("a Point without a utc time"))?;
        out.push((GpsTime::from_utc(utc), frame.to_enu(&g)));
    }
    Ok(out)
}
