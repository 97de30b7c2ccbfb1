//! The accuracy suite's scenarios through the binary as `scripts/accuracy-suite` runs them: a
//! curvature-ramped S-bend on a street, processed with the rig's flags, scored against its
//! scene, and the self-consistency the report gives a user who has no truth set against it.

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

/// `process` of the simulation in `sim` with both logs in EOV (`extra` flags added) into
/// `cloud`; what it printed.
fn process_in(sim: &Path, cloud: &Path, extra: &[&str]) -> String {
    let input = |f: &str| sim.join(f).to_string_lossy().into_owned();
    let (capture, rtk, phone, out) = (
        input("capture.pcap"),
        input("rtk.nmea"),
        input("phone.csv"),
        cloud.to_string_lossy().into_owned(),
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
    args.extend(extra);
    let o = lidarfuse(&args);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let said = text(&o.stdout);
    assert!(said.contains("self-consistency"));
    said
}

/// `process` of the S-bends (see [`process_in`]).
fn process_s_bends(cloud: &Path, extra: &[&str]) {
    process_in(s_bends(), cloud, extra);
}

/// The S-bends processed once with the defaults (the estimator), for the tests that read it.
fn s_bends_estimated() -> &'static Path {
    static CLOUD: OnceLock<PathBuf> = OnceLock::new();
    CLOUD.get_or_init(|| {
        let cloud = scratch("suite_s_bends_estimated").join("cloud.las");
        process_s_bends(&cloud, &[]);
        cloud
    })
}

/// `lidarfuse eval` of `cloud` against the scenario in `sim`: points within 20 m of the path,
/// every 10th, as JSON; `extra` flags added.
fn scored_with(sim: &Path, cloud: &Path, extra: &[&str]) -> serde_json::Value {
    let s = |p: &Path| p.to_string_lossy().into_owned();
    let (cloud, scene, truth) = (
        s(cloud),
        s(&sim.join("scene.json")),
        s(&sim.join("truth.csv")),
    );
    let mut args = vec![
        "eval",
        &cloud,
        "--scene",
        &scene,
        "--truth",
        &truth,
        "--near-path",
        "20",
        "--stride",
        "10",
        "--json",
    ];
    args.extend(extra);
    let eval = lidarfuse(&args);
    assert!(eval.status.success(), "{}", text(&eval.stderr));
    serde_json::from_str(&text(&eval.stdout)).unwrap()
}

/// [`scored_with`] and no more flags.
fn scored(sim: &Path, cloud: &Path) -> serde_json::Value {
    scored_with(sim, cloud, &[])
}

/// The list names every scenario once, each with the flags for `process` and a description;
/// `--long` lists the hour-long drives instead.
#[test]
fn scenarios_are_listed_with_their_flags() {
    let out = lidarfuse(&["simulate", "--list-scenarios"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let list = text(&out.stdout);
    let rows: Vec<Vec<&str>> = list.lines().map(|l| l.split('\t').collect()).collect();
    assert!(rows.len() >= 12, "{list}");
    assert!(rows
        .iter()
        .all(|r| r.len() == 4 && r[1].contains("--lever-arm") && r[3].contains(".")));
    let phone = rows.iter().find(|r| r[0] == "street-phone-only").unwrap();
    assert_eq!(phone[3], "phone.csv");
    let yawed = rows.iter().find(|r| r[0] == "trees-yawed-sensor").unwrap();
    assert!(yawed[1].contains("--boresight 0,0,90"), "{yawed:?}");
    // The hour-long drives are listed on their own, not among the suite's.
    let long = lidarfuse(&["simulate", "--list-scenarios", "--long"]);
    assert!(long.status.success(), "{}", text(&long.stderr));
    let names: Vec<String> = (text(&long.stdout).lines())
        .map(|l| l.split('\t').next().unwrap_or("").to_string())
        .collect();
    assert_eq!(names, ["hour-cart-block", "hour-car-block"]);
    assert!(rows.iter().all(|r| !r[0].starts_with("hour-")));
    let bad = lidarfuse(&["simulate", "--scenario", "nowhere", "-o", "/nonexistent"]);
    assert_eq!(bad.status.code(), Some(1));
    assert!(text(&bad.stderr).contains("no scenario 'nowhere'"));
}

/// `lidarfuse eval` of `cloud` with the truth's RMSE per second: per 5 s span of GPS time (as
/// the report's self-consistency has them), the RMSE of the span's points.
fn truth_per_span(sim: &Path, cloud: &Path) -> std::collections::BTreeMap<i64, f64> {
    let e = scored_with(sim, cloud, &["--time-bins", "1"]);
    let config: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(sim.join("simulation.json")).unwrap())
            .unwrap();
    // The simulation's start, UNIX nanoseconds, in GPS seconds (18 leap seconds since 2017).
    let start_unix_ns = config["config"]["start"].as_i64().unwrap();
    let t0_gps_s = start_unix_ns as f64 * 1e-9 - 315_964_800.0 + 18.0;
    let mut sums = std::collections::BTreeMap::<i64, (f64, f64)>::new();
    for b in e["time_bins"].as_array().unwrap() {
        let span = ((t0_gps_s + b["start_s"].as_f64().unwrap()) / 5.0).floor() as i64 * 5;
        let (rmse, n) = (
            b["score"]["rmse_m"].as_f64().unwrap_or(0.0),
            b["score"]["points"].as_f64().unwrap(),
        );
        let sum = sums.entry(span).or_default();
        sum.0 += rmse * rmse * n;
        sum.1 += n;
    }
    sums.into_iter()
        .filter(|(_, (_, n))| *n > 0.0)
        .map(|(k, (sq, n))| (k, (sq / n).sqrt()))
        .collect()
}

/// Spearman's rank correlation of `a` and `b` (no ties expected).
fn rank_correlation(a: &[f64], b: &[f64]) -> f64 {
    let ranks = |v: &[f64]| {
        let mut order: Vec<usize> = (0..v.len()).collect();
        order.sort_by(|&i, &j| v[i].total_cmp(&v[j]));
        let mut r = vec![0.0; v.len()];
        for (rank, &i) in order.iter().enumerate() {
            r[i] = rank as f64;
        }
        r
    };
    let (ra, rb) = (ranks(a), ranks(b));
    let m = (a.len() as f64 - 1.0) / 2.0;
    let dot = |x: &[f64], y: &[f64]| x.iter().zip(y).map(|(p, q)| (p - m) * (q - m)).sum::<f64>();
    dot(&ra, &rb) / (dot(&ra, &ra) * dot(&rb, &rb)).sqrt()
}

/// The self-consistency, which needs no truth, against the truth on the S-bend street. With
/// the estimator's seed alone (`--no-estimator`: the chord heading lags through the bends by
/// degrees) the cloud is decimetres off in the bends and the 15 s dropout; the report flags
/// those spans, and its misalignment ranks the spans as the truth does. With the estimator
/// the cloud holds to centimetres and no span is flagged.
#[test]
fn the_self_consistency_finds_the_doubled_spans() {
    let sim = s_bends();
    let dir = scratch("suite_s_bends_consistency");
    // Per span: the misalignment, whether flagged, and the truth's RMSE.
    let spans = |cloud: &Path| {
        let report: serde_json::Value = serde_json::from_str(
            &std::fs::read_to_string(cloud.with_extension("report.json")).unwrap(),
        )
        .unwrap();
        let truth = truth_per_span(sim, cloud);
        report["points"]["consistency"]["spans"]
            .as_array()
            .unwrap()
            .iter()
            .filter_map(|s| {
                let t = truth.get(&s["start_gps_s"].as_i64().unwrap())?;
                Some((s["misalignment_m"].as_f64()?, s["flagged"] == true, *t))
            })
            .collect::<Vec<_>>()
    };
    let seed_cloud = dir.join("seed.las");
    process_s_bends(&seed_cloud, &["--no-estimator"]);
    let seed = spans(&seed_cloud);
    assert!(seed.len() >= 15, "{seed:?}");
    let (flagged, other): (Vec<&(f64, bool, f64)>, Vec<_>) = seed.iter().partition(|s| s.1);
    let worst_other = other.iter().map(|s| s.2).fold(0.0, f64::max);
    let truly_bad: Vec<_> = seed.iter().filter(|s| s.2 > 0.1).collect();
    assert!(truly_bad.len() >= 5, "{seed:?}");
    assert!(
        truly_bad.iter().all(|s| s.1),
        "a span 10 cm off not flagged: {seed:?}"
    );
    assert!(worst_other < 0.05, "{seed:?}");
    assert!(!flagged.is_empty());
    let (m, t): (Vec<f64>, Vec<f64>) = seed.iter().map(|s| (s.0, s.2)).unzip();
    let rho = rank_correlation(&m, &t);
    assert!(rho > 0.6, "rank correlation {rho}: {seed:?}");
    let estimated = spans(s_bends_estimated());
    assert!(estimated.len() >= 15, "{estimated:?}");
    assert!(
        estimated.iter().all(|s| !s.1 && s.2 < 0.03),
        "{estimated:?}"
    );
}

/// The same S-bend street with every pose from the one estimator (the default: LiDAR
/// odometry on every sweep, solved with the GNSS): nearly every sweep registers, the sensor's heading follows
/// the simulator's truth to a tenth of a degree through the bends and the dropout, the cloud
/// holds to centimetres in every RTK state, and one worker thread gives the same bytes.
#[test]
fn s_bends_with_the_estimator() {
    let (sim, dir) = (s_bends(), scratch("suite_s_bends_estimator"));
    let cloud = s_bends_estimated();
    let d = |suffix: &str| cloud.with_extension(suffix).to_string_lossy().into_owned();
    let input = |f: &str| sim.join(f).to_string_lossy().into_owned();
    let one = dir.join("one.las");
    process_s_bends(&one, &["--threads", "1"]);
    assert!(
        std::fs::read(cloud).unwrap() == std::fs::read(&one).unwrap(),
        "--threads 1 changed the cloud"
    );
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(d("report.json")).unwrap()).unwrap();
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
    let (est, truth) = (table(d("poses.csv")), table(input("truth.csv")));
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
    let traj = table(d("trajectory.csv"));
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
    let e = scored(sim, cloud);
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

/// The verdict's seconds from a report: GPS second, point sigma (infinite where none: `null`),
/// survey grade.
fn verdict_seconds(report: &serde_json::Value) -> Vec<(i64, f64, bool)> {
    report["verdict"]["seconds"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| {
            (
                s["gps_s"].as_i64().unwrap(),
                s["point_sigma_m"].as_f64().unwrap_or(f64::INFINITY),
                s["not"].is_null(),
            )
        })
        .collect()
}

/// A receiver that reports fixed solutions (centimetre sigmas) 1.0 m off for 12 s and 0.35 m
/// off for 6 s on a street walk: the LiDAR contradicts them, every one of the 18 is rejected
/// and named by its line of the NMEA log (a GGA of quality 4 inside those spans), the cloud
/// holds to centimetres through them, and the verdict keeps those seconds out of survey grade
/// (and says why) while calling the rest of the fixed walk survey grade.
/// The street-wrong-fix-jump scenario simulated and processed once (both logs, EOV, the rig's
/// flags): its directory (the cloud is `cloud.las`) and what `process` printed.
fn wrong_fix_run() -> &'static (PathBuf, String) {
    static RUN: OnceLock<(PathBuf, String)> = OnceLock::new();
    RUN.get_or_init(|| {
        let dir = scratch("suite_wrong_fix");
        let s = |p: &Path| p.to_string_lossy().into_owned();
        let sim = lidarfuse(&[
            "simulate",
            "--scenario",
            "street-wrong-fix-jump",
            "-o",
            &s(&dir),
        ]);
        assert!(sim.status.success(), "{}", text(&sim.stderr));
        let flags = ["--lever-arm", "0,0,0.3", "--platform", "cart"];
        let said = process_in(&dir, &dir.join("cloud.las"), &flags);
        (dir, said)
    })
}

#[test]
fn a_wrong_fix_is_rejected_named_and_kept_out_of_survey_grade() {
    let (dir, said) = wrong_fix_run();
    let cloud = dir.join("cloud.las");
    let rtk = dir.join("rtk.nmea");
    assert!(said.contains("contradicted by the LiDAR"), "{said}");
    let report: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(cloud.with_extension("report.json")).unwrap(),
    )
    .unwrap();
    let poses = &report["poses"];
    assert_eq!(poses["gnss_rejected"], 18, "{poses}");
    // Each named fix is a GGA of quality 4 at a second of the wrong spans (30-42 s and
    // 75-81 s of the drive, whose first fix is at its first whole second).
    let nmea = std::fs::read_to_string(&rtk).unwrap();
    let lines: Vec<&str> = nmea.lines().collect();
    let first = lines.iter().find(|l| l.contains("GGA")).unwrap();
    let hms = |l: &str| -> f64 {
        let f = l.split(',').nth(1).unwrap();
        let v = |a: usize, b: usize| f[a..b].parse::<f64>().unwrap();
        v(0, 2) * 3600.0 + v(2, 4) * 60.0 + f[4..].parse::<f64>().unwrap()
    };
    let config: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("simulation.json")).unwrap())
            .unwrap();
    let start_s = config["config"]["start"].as_i64().unwrap() as f64 * 1e-9;
    let day_s = start_s.rem_euclid(86_400.0);
    assert!(hms(first) >= day_s);
    let mut seconds = Vec::new();
    for f in poses["gnss_rejected_fixes"].as_array().unwrap() {
        assert_eq!(f["log"], "rtk.nmea", "{f}");
        let line = lines[f["line"].as_u64().unwrap() as usize - 1];
        assert!(
            line.contains("GGA") && line.split(',').nth(6) == Some("4"),
            "{line}"
        );
        let t = hms(line) - day_s;
        assert!(
            (30.0..42.0).contains(&t) || (75.0..81.0).contains(&t),
            "{t} s: {line}"
        );
        seconds.push(f["gps_second"].as_i64().unwrap());
    }
    // The cloud through the wrong spans.
    let e = scored(dir, &cloud);
    let wrong = e["by_rtk_state"]
        .as_array()
        .unwrap()
        .iter()
        .find(|s| s["state"] == "RTK wrong fix")
        .unwrap();
    let rmse = wrong["score"]["rmse_m"].as_f64().unwrap();
    assert!(rmse < 0.03, "{wrong}");
    // The verdict: those seconds not survey grade, for their rejected fix; most of the rest
    // survey grade.
    let v = verdict_seconds(&report);
    for s in &seconds {
        let Some(&(_, _, survey)) = v.iter().find(|x| x.0 == *s) else {
            continue;
        };
        assert!(!survey, "second {s} called survey grade");
    }
    let rest: Vec<_> = v.iter().filter(|x| !seconds.contains(&x.0)).collect();
    let survey = rest.iter().filter(|x| x.2).count();
    assert!(survey * 10 >= rest.len() * 7, "{survey} of {}", rest.len());
    assert!(
        report["verdict"]["summary"]
            .as_str()
            .unwrap()
            .contains("contradicted by the LiDAR"),
        "{}",
        report["verdict"]["summary"]
    );
}

/// The truth's RMSE per second of a cloud over the verdict's point sigma, RMS over RMS, over
/// the seconds with points scored (`eval --time-bins 1`, the bin's middle taken as its GPS
/// second).
fn error_over_sigma(sim: &Path, cloud: &Path) -> f64 {
    let e = scored_with(sim, cloud, &["--time-bins", "1"]);
    let config: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(sim.join("simulation.json")).unwrap())
            .unwrap();
    let t0_gps_s = config["config"]["start"].as_i64().unwrap() as f64 * 1e-9 - 315_964_800.0 + 18.0;
    let report: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(cloud.with_extension("report.json")).unwrap(),
    )
    .unwrap();
    let v = verdict_seconds(&report);
    let (mut err, mut sig, mut n) = (0.0, 0.0, 0);
    for b in e["time_bins"].as_array().unwrap() {
        let Some(rmse) = b["score"]["rmse_m"].as_f64() else {
            continue;
        };
        let s = (t0_gps_s + b["start_s"].as_f64().unwrap() + 0.5).floor() as i64;
        let Some(&(_, sigma, _)) = v.iter().find(|x| x.0 == s) else {
            continue;
        };
        if sigma.is_finite() {
            err += rmse * rmse;
            sig += sigma * sigma;
            n += 1;
        }
    }
    assert!(n >= 50, "{n} seconds scored");
    (err / sig).sqrt()
}

/// The verdict's sigma is calibrated against the truth on two seeded scenarios (a street of
/// S-bends with a float stretch and a dropout, and the wrong fixes): the truth's error is 0.5-1.5
/// of the point sigma, neither optimistic nor many times pessimistic.
#[test]
fn the_point_sigma_is_calibrated() {
    let ratio = error_over_sigma(s_bends(), s_bends_estimated());
    assert!((0.5..=1.5).contains(&ratio), "S-bends: {ratio}");
    let (dir, _) = wrong_fix_run();
    let ratio = error_over_sigma(dir, &dir.join("cloud.las"));
    assert!((0.5..=1.5).contains(&ratio), "wrong fix: {ratio}");
}
