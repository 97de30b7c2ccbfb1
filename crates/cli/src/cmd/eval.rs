//! `lidarfuse eval`: a cloud's distance to the scene it was made from, and a trajectory's
//! error against the truth.

use anyhow::Context;
use lidarfuse::gnss::{self, EnuFrame, Geodetic};
use lidarfuse::sim::{self, CloudScore, PoseScore, Scene, SceneFile, TrajectoryScore, Truth};
use lidarfuse::timebase::GpsTime;

use crate::args::EvalArgs;

/// Runs `lidarfuse eval`.
pub fn run(a: &EvalArgs) -> anyhow::Result<()> {
    let started = std::time::Instant::now();
    let bar = crate::progress::bar(crate::progress::shown(a.say), 1000);
    // Each pass over the cloud fills the bar once, named.
    let tell = |pass: &str, share: f64| {
        if let Some(b) = &bar {
            b.set_message(pass.to_string());
            b.set_position((share * 1000.0) as u64);
        }
    };
    let scores = score(a, &tell);
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    print(a, scores?)?;
    if a.say.verbose {
        eprintln!("scored in {:.2} s", started.elapsed().as_secs_f64());
    }
    Ok(())
}

/// What `eval` found: the cloud's score overall, by RTK state and by time bin, and the
/// trajectory's.
struct Scores {
    cloud: Option<CloudScore>,
    by_state: Vec<(&'static str, CloudScore)>,
    bins: Vec<(f64, CloudScore)>,
    traj: Option<TrajectoryScore>,
    /// The poses' score overall and per time bin.
    poses: Option<(PoseScore, Vec<(f64, PoseScore)>)>,
}

/// Scores what `a` names; `tell` is told each pass over the cloud and the share of it read.
fn score(a: &EvalArgs, tell: &dyn Fn(&str, f64)) -> anyhow::Result<Scores> {
    let whole = |share: f64| tell("scoring the cloud", share);
    let binned = |share: f64| tell("scoring the time bins", share);
    let text = crate::cmd::read_text(&a.scene)?;
    let file: SceneFile = serde_json::from_str(&text)
        .with_context(|| format!("{}: not a scene file", a.scene.display()))?;
    let scene = Scene::new(file)?;
    // The truth and the simulation's config beside it, read once for every use below.
    let truth = a.truth.as_deref().map(Truth::read).transpose()?;
    let config = a.truth.as_deref().map(sim_config).transpose()?.flatten();
    // With --near-path, only the points within that distance of the truth's path count.
    let near = match (a.near_path, &truth) {
        (Some(r), Some(t)) => Some(sim::eval::NearPath::new(t, r)),
        _ => None,
    };
    // With the simulation's config, the cloud is also scored by the RTK receiver's state and,
    // with --time-bins, per bin of the drive.
    let start_s = config
        .as_ref()
        .map(|c| GpsTime::from_utc(c.start).as_nanos() as f64 * 1e-9);
    // One pass scores the whole cloud and, with the simulation's config, each RTK state.
    let (cloud, by_state) = match &a.cloud {
        None => (None, Vec::new()),
        Some(c) => match (&config, start_s) {
            (Some(cfg), Some(t0)) => {
                let classify = |t: f64| Some(cfg.rtk.state_at(t - t0));
                let s = sim::eval::score_las_classified(
                    c,
                    &scene,
                    near.as_ref(),
                    a.stride as usize,
                    sim::logs::RTK_STATES.len(),
                    &classify,
                    &whole,
                )?;
                (
                    Some(s.all),
                    sim::logs::RTK_STATES.into_iter().zip(s.classes).collect(),
                )
            }
            _ => {
                let s = sim::eval::score_las_classified(
                    c,
                    &scene,
                    near.as_ref(),
                    a.stride as usize,
                    0,
                    &|_| Some(0),
                    &whole,
                )?;
                (Some(s.all), Vec::new())
            }
        },
    };
    let bins = match (&a.cloud, a.time_bins, start_s, &truth) {
        (Some(c), Some(w), Some(t0), Some(truth)) if w > 0.0 => {
            let (_, end) = truth.span();
            let n = ((end.as_nanos() as f64 * 1e-9 - t0) / w).ceil().max(1.0) as usize;
            let classify = |t: f64| (t >= t0).then(|| ((t - t0) / w) as usize);
            let scores = sim::eval::score_las_classified(
                c,
                &scene,
                near.as_ref(),
                a.stride as usize,
                n,
                &classify,
                &binned,
            )?;
            scores
                .classes
                .into_iter()
                .enumerate()
                .filter(|(_, s)| s.points > 0)
                .map(|(i, s)| (i as f64 * w, s))
                .collect()
        }
        (_, Some(_), None, _) => {
            anyhow::bail!("--time-bins needs the simulation.json beside --truth")
        }
        _ => Vec::new(),
    };
    let traj = match (&a.trajectory, &truth) {
        (Some(t), Some(truth)) => Some(score_trajectory(a, t, truth, config.as_ref(), &scene)?),
        _ => None,
    };
    let poses = match (&a.poses, &truth) {
        (Some(p), Some(truth)) => {
            let samples = pose_samples(a, p, &scene)?;
            let bins = match (a.time_bins, start_s) {
                (Some(w), Some(t0)) if w > 0.0 => {
                    Some((GpsTime::from_nanos((t0 * 1e9).round() as i64), w))
                }
                _ => None,
            };
            let boresight = config
                .as_ref()
                .map(|c| c.mount)
                .unwrap_or_default()
                .sensor_rotation();
            Some(sim::eval::score_poses(&samples, truth, &boresight, bins))
        }
        _ => None,
    };
    Ok(Scores {
        cloud,
        by_state,
        bins,
        traj,
        poses,
    })
}

/// Prints the scores, as text or JSON.
fn print(a: &EvalArgs, s: Scores) -> anyhow::Result<()> {
    let Scores {
        cloud,
        by_state,
        bins,
        traj,
        poses,
    } = s;
    if a.json {
        say!(
            "{}",
            serde_json::to_string_pretty(&serde_json::json!({
                "cloud": cloud,
                "by_rtk_state": by_state.iter().map(|(k, s)| serde_json::json!({"state": k, "score": s})).collect::<Vec<_>>(),
                "time_bins": bins.iter().map(|(t, s)| serde_json::json!({"start_s": t, "score": s})).collect::<Vec<_>>(),
                "trajectory": traj,
                "poses": poses.as_ref().map(|p| &p.0),
                "pose_bins": poses.as_ref().map(|p| p.1.iter().map(|(t, s)| serde_json::json!({"start_s": t, "score": s})).collect::<Vec<_>>()),
            }))?
        );
        return Ok(());
    }
    if let (Some(score), Some(path)) = (&cloud, &a.cloud) {
        match a.stride {
            0 | 1 => say!("{}: {} points", path.display(), score.points),
            n => say!(
                "{}: {} points scored, one in {n} (a primitive's coverage is of those)",
                path.display(),
                score.points
            ),
        }
        say!(
            "distance to the nearest surface: RMSE {:.4} m, median {:.4} m, p95 {:.4} m, p99 {:.4} m; {:.1} % within 5 cm, {:.1} % within 10 cm",
            score.rmse_m,
            score.median_m,
            score.p95_m,
            score.p99_m,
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
    // The states the drive never had (no wrong fix, say) are left out of the text.
    let rows = by_state
        .iter()
        .filter(|(_, s)| s.points > 0)
        .map(|(k, s)| (k.to_string(), s))
        .chain(bins.iter().map(|(t, s)| (format!("from {t:.0} s"), s)));
    for (i, (name, s)) in rows.enumerate() {
        if i == 0 {
            say!(
                "{:<20} {:>10} {:>10} {:>10} {:>10} {:>10}",
                "while",
                "points",
                "RMSE m",
                "median m",
                "p95 m",
                "p99 m"
            );
        }
        say!(
            "{:<20} {:>10} {:>10.4} {:>10.4} {:>10.4} {:>10.4}",
            name,
            s.points,
            s.rmse_m,
            s.median_m,
            s.p95_m,
            s.p99_m
        );
    }
    if let Some(t) = &traj {
        say!(
            "trajectory: {} samples; horizontal RMSE {:.4} m, p95 {:.4} m, max {:.4} m; vertical RMSE {:.4} m, max {:.4} m",
            t.samples, t.horizontal_rmse_m, t.horizontal_p95_m, t.horizontal_max_m, t.vertical_rmse_m, t.vertical_max_m
        );
    }
    if let Some((p, _)) = &poses {
        let [r, pi, h] = p.roll_pitch_heading_rmse_deg;
        say!(
            "poses: {} samples; position RMSE {:.4} m; roll {r:.3}, pitch {pi:.3}, heading {h:.3} degrees RMSE; a point at {} m: {:.4} m RMSE per axis",
            p.samples,
            p.position_rmse_m,
            sim::eval::POSE_POINT_RANGE_M,
            p.point_rmse_m
        );
    }
    Ok(())
}

/// Reads the trajectory and scores it against the truth (the mount from the simulation's
/// config, when there is one).
fn score_trajectory(
    a: &EvalArgs,
    path: &std::path::Path,
    truth: &Truth,
    config: Option<&sim::SimConfig>,
    scene: &Scene,
) -> anyhow::Result<sim::TrajectoryScore> {
    let frame = EnuFrame::new(scene.file.origin);
    let text = crate::cmd::read_text(path)?;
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
        let mount = config.map(|c| c.mount).unwrap_or_default();
        mount.lever_arm_sensor_m()
    } else {
        [0.0; 3]
    };
    Ok(sim::eval::score_trajectory(&samples, truth, offset))
}

/// The poses of a `CLOUD.poses.csv` (GPS seconds, the LiDAR origin's CRS x/y/z, the vehicle's
/// roll, pitch and grid heading in degrees) in the scene's ENU frame.
fn pose_samples(
    a: &EvalArgs,
    path: &std::path::Path,
    scene: &Scene,
) -> anyhow::Result<Vec<sim::eval::PoseSample>> {
    let frame = EnuFrame::new(scene.file.origin);
    let crs = a
        .trajectory_crs
        .resolve(&scene.file.origin, gnss::Backend::Proj4rs)?;
    let text = crate::cmd::read_text(path)?;
    let mut out = Vec::new();
    for (i, line) in text.lines().enumerate().skip(1) {
        let at = || format!("{}: line {}", path.display(), i + 1);
        let f: Vec<&str> = line.split(',').collect();
        anyhow::ensure!(f.len() >= 7, "{}: too few columns", at());
        let num = |k: usize| f[k].parse::<f64>().with_context(at);
        let t = gps_seconds(f[0]).with_context(at)?;
        let g = crs.inverse([num(1)?, num(2)?, num(3)?])?;
        // The grid heading turned to true north here (true = grid - convergence).
        let (convergence, _) = crs.grid_at(&g)?;
        let rotation = sim::path::vehicle_rotation(
            num(6)?.to_radians() - convergence,
            num(5)?.to_radians(),
            num(4)?.to_radians(),
        );
        out.push((t, frame.to_enu(&g), rotation));
    }
    Ok(out)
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
        let t = gps_seconds(f[0])?;
        let xyz = [f[2].parse()?, f[3].parse()?, f[4].parse()?];
        out.push((t, frame.to_enu(&crs.inverse(xyz)?)));
    }
    Ok(out)
}

/// GPS seconds written with up to nine decimals (`1255113618.050041`), read exactly.
fn gps_seconds(text: &str) -> anyhow::Result<GpsTime> {
    let (s, ns) = text.split_once('.').unwrap_or((text, "0"));
    Ok(GpsTime::from_nanos(
        s.parse::<i64>()? * 1_000_000_000 + format!("{ns:0<9}")[..9].parse::<i64>()?,
    ))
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

/// The simulation's config from the `simulation.json` beside `truth.csv`, if there is one.
fn sim_config(truth_path: &std::path::Path) -> anyhow::Result<Option<sim::SimConfig>> {
    let path = truth_path.with_file_name(sim::run::names::SIMULATION);
    let Ok(text) = crate::cmd::read_text(&path) else {
        return Ok(None);
    };
    let v: serde_json::Value =
        serde_json::from_str(&text).with_context(|| format!("{}: not JSON", path.display()))?;
    let config = serde_json::from_value(v["config"].clone())
        .with_context(|| format!("{}: no simulation config", path.display()))?;
    Ok(Some(config))
}
