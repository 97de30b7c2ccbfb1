//! `lidarfuse process`, `config init` and `demo` on simulated walks: accuracy against the
//! scene, motion compensation, the stages and the `--thesis` preset, the same bytes for any
//! thread count and chunk size, and bad input (a clear error, exit 1, nothing left behind).

use std::path::{Path, PathBuf};
use std::process::Output;
use std::sync::OnceLock;

use crate::util::{lidarfuse, ran, read_png, scratch, simulate_and_process, text};

fn s(p: &Path) -> String {
    p.to_str().unwrap().to_string()
}

/// A simulated walk of `seconds` (extra flags for `simulate`) in `dir/sim`.
fn simulate(dir: &Path, seconds: &str, extra: &[&str]) -> PathBuf {
    let sim = dir.join("sim");
    let mut args = vec!["simulate", "--duration", seconds, "-o"];
    let out_dir = s(&sim);
    args.push(&out_dir);
    args.extend_from_slice(extra);
    let out = lidarfuse(&args);
    assert!(out.status.success(), "{}", text(&out.stderr));
    sim
}

/// The default walk's first 30 s with RTK fixed throughout, simulated once for the tests that
/// process it.
fn walk_30s() -> &'static Path {
    static SIM: OnceLock<PathBuf> = OnceLock::new();
    SIM.get_or_init(|| simulate(&scratch("process-walk-30s"), "30", &["--no-float"]))
}

/// [`walk_30s`] processed once with the defaults and both logs (RTK and the phone), as the
/// tests that compare against the default cloud need it.
fn walk_30s_cloud() -> &'static Path {
    static CLOUD: OnceLock<PathBuf> = OnceLock::new();
    CLOUD.get_or_init(|| {
        let cloud = scratch("process-walk-30s-cloud").join("cloud.las");
        let out = process(walk_30s(), &cloud, true, &[]);
        assert!(out.status.success(), "{}", text(&out.stderr));
        cloud
    })
}

/// `process` of `sim` into `cloud` with RTK (and the phone with `phone`), extra flags after.
fn process(sim: &Path, cloud: &Path, phone: bool, extra: &[&str]) -> Output {
    let (cap, rtk, ph, out) = (
        s(&sim.join("capture.pcap")),
        s(&sim.join("rtk.nmea")),
        s(&sim.join("phone.csv")),
        s(cloud),
    );
    let mut args = vec!["process", &cap, "--gnss", &rtk];
    if phone {
        args.extend(["--gnss", &ph]);
    }
    args.extend(["-o", &out]);
    args.extend_from_slice(extra);
    lidarfuse(&args)
}

/// `eval --json` of a cloud within 20 m of the path.
fn eval(sim: &Path, cloud: &Path) -> serde_json::Value {
    eval_with(
        sim,
        cloud,
        &["--truth", &s(&sim.join("truth.csv")), "--near-path", "20"],
    )
}

/// `eval --json` of a cloud with extra flags.
fn eval_with(sim: &Path, cloud: &Path, extra: &[&str]) -> serde_json::Value {
    let (c, scene) = (s(cloud), s(&sim.join("scene.json")));
    let mut args = vec!["eval", &c, "--scene", &scene, "--json"];
    args.extend_from_slice(extra);
    let out = lidarfuse(&args);
    assert!(out.status.success(), "{}", text(&out.stderr));
    serde_json::from_slice(&out.stdout).unwrap()
}

fn report(cloud: &Path) -> serde_json::Value {
    let path = cloud.with_extension("report.json");
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn stage<'a>(r: &'a serde_json::Value, name: &str) -> &'a serde_json::Value {
    r["points"]["stages"]
        .as_array()
        .unwrap()
        .iter()
        .find(|s| s["name"] == name)
        .unwrap()
}

/// The default walk's first 30 s (standing, then walking north with the cart rocking, RTK
/// fixed): within 20 m of the path the cloud sits on the scene to 4 cm RMSE, nearly every
/// sweep registered by the estimator's odometry; without the estimator and levelling (roll
/// unseen, heading and pitch from the GNSS velocity) it is at least 1.5 times worse; and per-point poses beat olp's one pose per sweep on the wall ahead. The operator is
/// cropped, the report has the stages, the time sync and the effective config.
#[test]
fn process_a_simulated_walk() {
    let (dir, sim) = (scratch("process-walk"), walk_30s());
    let cloud = dir.join("cloud.laz");
    let out = process(sim, &cloud, false, &[]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let r = report(&cloud);
    assert!(r["points"]["written"].as_u64().unwrap() > 1_000_000, "{r}");
    assert!(stage(&r, "crop")["points_in"].as_u64() > stage(&r, "crop")["points_out"].as_u64());
    // Crop and range run inside the decoder, on every point; the counts still chain: the
    // sweeps outside the trajectory and the points without a pose go after them.
    let n = |v: &serde_json::Value| v.as_u64().unwrap();
    let p = &r["points"];
    assert_eq!(n(&stage(&r, "crop")["points_in"]), n(&p["points_in"]));
    assert_eq!(
        n(&stage(&r, "range")["points_in"]),
        n(&stage(&r, "crop")["points_out"])
    );
    assert_eq!(
        n(&p["written"]),
        n(&stage(&r, "range")["points_out"]) - n(&p["points_outside"]) - n(&p["unposed"])
    );
    assert_eq!(
        r["time_sync"]["lidar_time_source"],
        "GPS ($GPRMC with PPS locked)"
    );
    assert_eq!(r["config"]["pose"]["motion"], "per-point");
    // Every sweep but the first is registered against the map of those before.
    let poses = &r["poses"];
    assert!(n(&poses["sweeps"]) >= 290, "{poses}");
    assert!(
        n(&poses["registered"]) + 3 >= n(&poses["sweeps"]),
        "{poses}"
    );
    let good = eval(sim, &cloud)["cloud"]["rmse_m"].as_f64().unwrap();

    let plain = dir.join("plain.las");
    let out = process(
        sim,
        &plain,
        false,
        &["--no-estimator", "--no-level", "--attitude", "velocity"],
    );
    assert!(out.status.success(), "{}", text(&out.stderr));
    let worse = eval(sim, &plain)["cloud"]["rmse_m"].as_f64().unwrap();

    let olp = dir.join("per-sweep.las");
    let out = process(sim, &olp, false, &["--motion-compensation", "per-sweep"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let wall = |v: &serde_json::Value| {
        v["cloud"]["primitives"]
            .as_array()
            .unwrap()
            .iter()
            .find(|p| p["name"] == "building-north")
            .unwrap()["rmse_m"]
            .as_f64()
            .unwrap()
    };
    let (wall_pp, wall_pf) = (
        wall(&eval_with(sim, &cloud, &[])),
        wall(&eval_with(sim, &olp, &[])),
    );
    eprintln!("RMSE within 20 m: {good:.4} m levelled, {worse:.4} m plain; wall ahead {wall_pp:.4} m per point, {wall_pf:.4} m per sweep");
    assert!(good < 0.04, "{good}");
    assert!(worse > 1.5 * good, "{worse} {good}");
    assert!(wall_pp < wall_pf, "{wall_pp} {wall_pf}");
}

/// Over the top of the ramp (10 % onto the flat plateau) with RTK fixed: the 10 m track chord
/// of the estimator's seed smears the change of slope, and the estimator, whose pitch comes
/// from the odometry and the GNSS heights, takes it out.
#[test]
fn the_estimator_holds_the_top_of_the_ramp() {
    let dir = scratch("process-ramp");
    let path = dir.join("path.json");
    std::fs::write(
        &path,
        r#"{"start_m": [35.0, 65.0], "heading_deg": 90.0,
            "segments": [{"kind": "stop", "duration_s": 3.0},
                         {"kind": "straight", "length_m": 30.0, "speed_mps": 1.2}],
            "speed_change_s": 2.0,
            "resonance": {"pitch_deg": 0.8, "pitch_hz": 1.6, "roll_deg": 0.6, "roll_hz": 1.1,
                          "reference_speed_mps": 1.2}}"#,
    )
    .unwrap();
    let sim = simulate(&dir, "30", &["--no-float", "--path", &s(&path)]);
    let rmse = |name: &str, extra: &[&str]| {
        let cloud = dir.join(name);
        let out = process(&sim, &cloud, false, extra);
        assert!(out.status.success(), "{}", text(&out.stderr));
        eval(&sim, &cloud)["cloud"]["rmse_m"].as_f64().unwrap()
    };
    let (seed, estimated) = (
        rmse("seed.las", &["--no-estimator"]),
        rmse("estimated.las", &[]),
    );
    eprintln!("RMSE within 20 m over the ramp's top: {seed:.4} m with the seed's poses, {estimated:.4} m with the estimator");
    assert!(
        estimated < 0.8 * seed && estimated < 0.05,
        "{estimated} {seed}"
    );
}

/// The same input gives the same bytes with 1 and 2 threads and with chunks of 3 or 16 sweeps,
/// with every kind of stage in the pipeline (the outlier windows and voxel maps run across
/// chunk edges), as LAS and as COPC (whose octree is built and compressed on every thread);
/// and `config init` writes a config that is the defaults.
#[test]
fn same_bytes_any_threads_and_chunks() {
    let dir = scratch("process-determinism");
    let sim = simulate(&dir, "6", &[]);
    let config = |chunk: usize| {
        let path = dir.join(format!("c{chunk}.toml"));
        std::fs::write(
            &path,
            format!(
                "[run]\nchunk_sweeps = {chunk}\n\n[[stage]]\nkind = \"crop\"\n\n[[stage]]\nkind = \"range\"\nmax_m = 60.0\n\n\
                 [[stage]]\nkind = \"outliers\"\nwindow_s = 1\n\n[[stage]]\nkind = \"voxel\"\nsize_m = 0.05\n\n\
                 [[stage]]\nkind = \"density\"\nradius_m = 1.0\nmax_points = 200\n"
            ),
        )
        .unwrap();
        path
    };
    let mut files = Vec::new();
    for (threads, chunk) in [("1", 16), ("2", 16), ("2", 3), ("1", 3)] {
        let cloud = dir.join(format!("t{threads}-c{chunk}.las"));
        let cfg = s(&config(chunk));
        let out = process(
            &sim,
            &cloud,
            true,
            &["--threads", threads, "--config", &cfg],
        );
        assert!(out.status.success(), "{}", text(&out.stderr));
        files.push(std::fs::read(&cloud).unwrap());
    }
    assert!(files[0].len() > 100_000);
    for f in &files[1..] {
        assert!(f == &files[0], "outputs differ");
    }
    let copc: Vec<Vec<u8>> = (["1", "2"].iter())
        .map(|threads| {
            let cloud = dir.join(format!("copc{threads}/t.copc.laz"));
            std::fs::create_dir_all(cloud.parent().unwrap()).unwrap();
            let out = process(&sim, &cloud, true, &["--threads", threads]);
            assert!(out.status.success(), "{}", text(&out.stderr));
            std::fs::read(&cloud).unwrap()
        })
        .collect();
    assert!(copc[0].len() > 100_000);
    assert!(copc[0] == copc[1], "COPC outputs differ by thread count");

    // `config init` gives the defaults: the same cloud as no config at all.
    let init = dir.join("init.toml");
    let out = lidarfuse(&["config", "init", "-o", &s(&init)]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let (a, b) = (dir.join("default.las"), dir.join("init.las"));
    assert!(process(&sim, &a, true, &[]).status.success());
    assert!(process(&sim, &b, true, &["--config", &s(&init)])
        .status
        .success());
    assert_eq!(std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
}

/// `--thesis` (olp's method) on the same walk: one sweep per second, the density limit, one
/// pose per sweep; and a clearly worse cloud than the default.
#[test]
fn thesis_preset() {
    let (dir, sim) = (scratch("process-thesis"), walk_30s());
    let (ours, olp) = (walk_30s_cloud(), dir.join("thesis.las"));
    let out = process(sim, &olp, true, &["--thesis"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let r = report(&olp);
    let sweeps = r["points"]["sweeps"].as_u64().unwrap();
    let dropped = r["points"]["sweeps_dropped"].as_u64().unwrap();
    // 600 rpm: 10 sweeps a second, one kept.
    assert!(
        (sweeps - dropped) * 10 >= sweeps - 20 && (sweeps - dropped) * 10 <= sweeps + 20,
        "{sweeps} {dropped}"
    );
    let d = stage(&r, "density");
    assert!(d["points_out"].as_u64() < d["points_in"].as_u64(), "{r}");
    assert_eq!(r["config"]["pose"]["motion"], "per-sweep");
    assert_eq!(r["gnss_fusion"], "select");
    let (a, b) = (
        eval(sim, ours)["cloud"]["rmse_m"].as_f64().unwrap(),
        eval(sim, &olp)["cloud"]["rmse_m"].as_f64().unwrap(),
    );
    eprintln!("RMSE within 20 m: ours {a:.4} m, --thesis {b:.4} m");
    assert!(b > 2.0 * a, "{a} {b}");
}

/// Bad input: no overlap, an empty GNSS log, a missing GNSS log, a corrupt capture, an unknown
/// EPSG code, a misspelt config key: each an error naming the problem, a non-zero exit, and no
/// cloud, temporary file or sidecar left.
#[test]
fn bad_input_leaves_nothing() {
    let dir = scratch("process-bad");
    let sim = simulate(&dir, "4", &[]);
    let other = dir.join("other");
    let out = lidarfuse(&[
        "simulate",
        "--duration",
        "3",
        "--start",
        "2019-10-15T18:40:00Z",
        "-o",
        &s(&other),
    ]);
    assert!(out.status.success());
    let empty = dir.join("empty.nmea");
    std::fs::write(&empty, "").unwrap();
    // A pcap header over bytes where no record holds together (one damaged record alone is
    // read past: capture_robustness).
    let corrupt = dir.join("corrupt.pcap");
    let mut bytes = std::fs::read(sim.join("capture.pcap")).unwrap();
    bytes.truncate(24);
    bytes.extend(std::iter::repeat_n(0xff, 100_000));
    std::fs::write(&corrupt, &bytes).unwrap();
    let junk = dir.join("junk.pcap");
    std::fs::write(&junk, b"this is not a capture").unwrap();
    let typo = dir.join("typo.toml");
    std::fs::write(&typo, "[pose]\nlevle = true\n").unwrap();
    let (cap, rtk) = (s(&sim.join("capture.pcap")), s(&sim.join("rtk.nmea")));
    // Exit 1 for bad input, 2 for a flag value clap refuses (the unknown EPSG code).
    let cases: Vec<(Vec<String>, &str, i32)> = vec![
        (
            vec![cap.clone(), "--gnss".into(), s(&other.join("rtk.nmea"))],
            "no time overlap",
            1,
        ),
        (
            vec![cap.clone(), "--gnss".into(), s(&empty)],
            "empty.nmea",
            1,
        ),
        (
            vec![cap.clone(), "--gnss".into(), s(&dir.join("missing.nmea"))],
            "missing.nmea",
            1,
        ),
        (
            vec![s(&corrupt), "--gnss".into(), rtk.clone()],
            "corrupt.pcap: no Velodyne data packets (UDP destination port 2368, 1206 bytes) in 0 records, and 99985 bytes damaged beyond reading",
            1,
        ),
        (vec![s(&junk), "--gnss".into(), rtk.clone()], "junk.pcap", 1),
        (
            vec![
                cap.clone(),
                "--gnss".into(),
                rtk.clone(),
                "--crs".into(),
                "EPSG:99999".into(),
            ],
            "EPSG:99999",
            2,
        ),
        (
            vec![
                cap.clone(),
                "--gnss".into(),
                rtk.clone(),
                "--config".into(),
                s(&typo),
            ],
            "levle",
            1,
        ),
    ];
    for (i, (args, needle, code)) in cases.iter().enumerate() {
        let cloud = dir.join(format!("bad{i}.laz"));
        let mut all: Vec<&str> = vec!["process"];
        all.extend(args.iter().map(String::as_str));
        let c = s(&cloud);
        all.extend(["-o", &c]);
        let out = lidarfuse(&all);
        let err = text(&out.stderr);
        assert_eq!(out.status.code(), Some(*code), "case {i}: {err}");
        assert!(
            err.contains(needle) && !err.contains("panicked"),
            "case {i}: {err}"
        );
        let left: Vec<_> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .filter(|n| n.starts_with(&format!("bad{i}")))
            .collect();
        assert!(left.is_empty(), "case {i} left {left:?}");
    }
}

/// `lidarfuse demo --duration 12` runs every step and says where the files are.
#[test]
fn demo_runs() {
    let dir = scratch("process-demo").join("out");
    let out = lidarfuse(&["demo", "--duration", "12", "-o", &s(&dir)]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let t = text(&out.stdout);
    assert!(
        t.contains("$ lidarfuse process") && t.contains("RTK fixed") && t.contains("files in"),
        "{t}"
    );
    assert!(dir.join("cloud.copc.laz").exists() && dir.join("cloud.report.json").exists());
}

/// The library's one entry point does the whole job alone: a Rust caller with a capture, the
/// fixes of its logs and the defaults gets a cloud on the scene's surfaces and every sweep's
/// pose, and `lidarfuse process` with the same inputs writes the same bytes (the command only
/// parses flags around that call).
#[test]
fn the_library_call_does_the_whole_job() {
    use lidarfuse::gnss::{self, ReadOptions};
    let (dir, sim) = (scratch("process-library"), walk_30s());
    let (rtk, phone) = (sim.join("rtk.nmea"), sim.join("phone.csv"));
    let phone_opts = ReadOptions {
        source: 1,
        ..Default::default()
    };
    let logs = gnss::Logs::read(
        &[(&rtk, ReadOptions::default()), (&phone, phone_opts)],
        false,
    )
    .unwrap();
    let lib = dir.join("lib.las");
    let run = georeference_with_defaults(sim, &logs, &lib, true);
    let (_, poses) = run.poses.as_ref().expect("the estimator is the default");
    assert!(
        poses.sweeps >= 290 && poses.registered * 100 >= poses.sweeps * 95,
        "{poses:?}"
    );
    assert_eq!(run.report.sweeps_outside, 0);
    let e = eval(sim, &lib);
    assert_eq!(e["by_rtk_state"][0]["state"], "RTK fixed");
    let rmse = e["by_rtk_state"][0]["score"]["rmse_m"].as_f64().unwrap();
    assert!(rmse < 0.04, "RTK fixed RMSE {rmse} m");
    // `lidarfuse process` of the same inputs wrote the same bytes.
    assert!(std::fs::read(&lib).unwrap() == std::fs::read(walk_30s_cloud()).unwrap());
    // And the same files beside it: the trajectory and poses byte for byte; the report the
    // same but for the paths and the seconds it took.
    let cli = walk_30s_cloud();
    for suffix in [
        "trajectory.csv",
        "trajectory.geojson",
        "trajectory.sbet",
        "poses.csv",
    ] {
        let (a, b) = (lib.with_extension(suffix), cli.with_extension(suffix));
        assert!(
            std::fs::read(&a).unwrap() == std::fs::read(&b).unwrap(),
            "{suffix}"
        );
    }
    assert_eq!(run.sidecars.len(), 7, "{:?}", run.sidecars);
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(lib.with_extension("report.json")).unwrap())
            .unwrap();
    assert_eq!(report["points"]["written"], run.report.written);
    assert_eq!(report["gnss"][1]["path"], phone.display().to_string());
}

/// The library's entry point on the capture of the simulation in `sim` with `logs`, every
/// option at its default, writing `output` (and its sidecars when `sidecars`).
fn georeference_with_defaults(
    sim: &Path,
    logs: &lidarfuse::gnss::Logs,
    output: &Path,
    sidecars: bool,
) -> lidarfuse::fusion::georeference::Georeferenced {
    use lidarfuse::fusion::georeference::{georeference, Inputs};
    let inputs = Inputs {
        capture: &sim.join("capture.pcap"),
        capture_opts: &Default::default(),
        logs,
        estimate: &Default::default(),
        config: &Default::default(),
        output,
        system_identifier: "lidarfuse mobile LiDAR",
        force: false,
        sidecars,
    };
    georeference(inputs, &|_| {}).unwrap()
}

/// The library call without sidecars writes the cloud alone: no trajectory, report, picture or
/// page beside it, none listed, no `sidecars` phase.
#[test]
fn the_library_call_can_write_the_cloud_alone() {
    use lidarfuse::gnss::{Logs, ReadOptions};
    let dir = scratch("process-library-cloud-alone");
    let sim = simulate(&dir, "4", &[]);
    let logs = Logs::read(&[(&sim.join("rtk.nmea"), ReadOptions::default())], false).unwrap();
    let out = dir.join("out");
    std::fs::create_dir_all(&out).unwrap();
    let run = georeference_with_defaults(&sim, &logs, &out.join("alone.laz"), false);
    assert!(run.report.written > 100_000, "{}", run.report.written);
    assert!(run.sidecars.is_empty(), "{:?}", run.sidecars);
    assert!(
        run.phases.iter().all(|(name, _)| *name != "sidecars"),
        "{:?}",
        run.phases
    );
    let left: Vec<_> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(left, ["alone.laz"]);
}

/// The verdict on a drive with an RTK dropout from 4 s to 10 s (RTK log alone, so nothing
/// covers it), graded by the GNSS trajectory's own sigma (`--no-estimator`; with the LiDAR
/// odometry among the campus's buildings the dropout is placed as well as the fixed seconds
/// around it, 3.9-4.1 cm against 4.2 cm by the truth, and its sigma says so): the shares by
/// RTK state and by sigma band add up to the points written, most are fixed, some have no
/// fix, and the longest span not survey grade holds the dropout, named with its UTC times
/// (the drive starts 2019-10-14T18:40:00Z), state `none` and its reason, in the report and on
/// the terminal.
#[test]
fn verdict_names_the_dropout() {
    let dir = scratch("process_verdict");
    simulate_and_process(
        &dir,
        &["--duration", "14", "--dropout", "4..10", "--no-float"],
        &["rtk.nmea"],
        "c.las",
    );
    let p = |x: &str| dir.join(x).to_str().unwrap().to_string();
    let out = ran(&[
        "process",
        &p("sim/capture.pcap"),
        "--gnss",
        &p("sim/rtk.nmea"),
        "--no-estimator",
        "-o",
        &p("n.las"),
    ]);
    let said = format!("{}{}", text(&out.stdout), text(&out.stderr));
    let r: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("n.report.json")).unwrap()).unwrap();
    let v = &r["verdict"];
    let written = r["points"]["written"].as_u64().unwrap();
    let states = v["by_rtk_state"].as_object().unwrap();
    let sum: u64 = states.values().map(|s| s["points"].as_u64().unwrap()).sum();
    assert_eq!(sum, written, "{v}");
    let bands: u64 = v["by_sigma_band"]
        .as_array()
        .unwrap()
        .iter()
        .map(|b| b[1]["points"].as_u64().unwrap())
        .sum();
    assert_eq!(bands, written);
    let share = |k: &str| states[k]["share"].as_f64().unwrap();
    // 6 s of 14 without fixes, less the 1.5 s a fix's state reaches either side.
    assert!(share("none") > 0.15 && share("none") < 0.40, "{v}");
    assert!(share("fixed") > 0.55, "{v}");
    let span = &v["spans"][0];
    // Its edges are within a fix's reach, so they count as fixed.
    assert!(
        span["states"]
            .as_array()
            .unwrap()
            .contains(&serde_json::json!("none")),
        "{v}"
    );
    let secs = |key: &str| -> f64 {
        let t = span[key].as_str().unwrap();
        let s: f64 = t[17..t.len() - 1].parse().unwrap();
        assert!(t.starts_with("2019-10-14T18:40:"), "{t}");
        s
    };
    let (a, b) = (secs("start_utc"), secs("end_utc"));
    // The summary names the longest span and counts the others.
    let summary = v["summary"].as_str().unwrap();
    let spans = v["spans"].as_array().unwrap().len();
    let rest = match spans {
        1 => String::new(),
        2 => " and 1 more span".into(),
        n => format!(" and {} more spans", n - 1),
    };
    assert!(
        summary.contains(span["start_utc"].as_str().unwrap()) && summary.ends_with(&rest),
        "{summary}"
    );
    // The span holds the whole dropout: a point's sigma is over the bound from before the
    // last fix to after the first one after it.
    assert!(a <= 4.0 && b >= 10.0, "{span}");
    assert!(span["max_sigma_m"].as_f64().unwrap() >= 0.05);
    assert!(span["reasons"] == serde_json::json!(["sigma"]), "{span}");
    let survey = v["survey_grade"]["share"].as_f64().unwrap();
    assert!(survey < 0.95, "{v}");
    assert!(
        said.contains("verdict: ") && said.contains("survey grade"),
        "{said}"
    );
    assert!(said.contains(span["start_utc"].as_str().unwrap()), "{said}");
}

/// The trajectory files of a run: the CSV's RTK state and source names per sample and its
/// LAS time column (GPS seconds less 1e9, to the nanosecond); the GeoJSON (RFC 7946) read as
/// JSON, coordinates to 7 decimals; the SBET one 136-byte record per CSV row whose time is the
/// second of the GPS week, position the GeoJSON's in radians, and heading the vehicle's grid
/// yaw turned to true north by UTM 34N's meridian convergence at the site (a hand formula:
/// atan(tan(lon - 21 deg) sin lat), added to the grid azimuth).
#[test]
fn trajectory_files_carry_state_names_and_times() {
    let dir = scratch("process_trajectory_files");
    simulate_and_process(
        &dir,
        &["--duration", "6"],
        &["rtk.nmea", "phone.csv"],
        "c.las",
    );
    let csv = std::fs::read_to_string(dir.join("c.trajectory.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert!(rows.len() > 10);
    let mut names = std::collections::BTreeSet::new();
    for r in &rows {
        assert_eq!(r.len(), header.len());
        assert_eq!(r[col("rtk_state")], "fixed", "{r:?}");
        names.extend(r[col("sources")].split('+'));
        let (gps, las) = (r[col("gps_time_s")], r[col("las_gps_time_s")]);
        assert_eq!(&gps[..1], "1");
        assert_eq!(&gps[1..], las.trim_start_matches('0'), "{gps} vs {las}");
        assert!(!r[col("vehicle_roll_deg")].is_empty());
    }
    assert_eq!(
        names.into_iter().collect::<Vec<_>>(),
        ["phone.csv", "rtk.nmea"]
    );
    let gj: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("c.trajectory.geojson")).unwrap())
            .unwrap();
    let points: Vec<&serde_json::Value> = gj["features"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|f| f["geometry"]["type"] == "Point")
        .collect();
    assert_eq!(points.len(), rows.len());
    for f in &points {
        for c in f["geometry"]["coordinates"].as_array().unwrap()[..2].iter() {
            let v = c.as_f64().unwrap();
            assert!(((v * 1e7).round() / 1e7 - v).abs() < 1e-12, "{v}");
        }
        assert_eq!(f["properties"]["rtk_state"], "fixed");
    }
    let sbet = std::fs::read(dir.join("c.trajectory.sbet")).unwrap();
    assert_eq!(sbet.len(), 136 * rows.len());
    let field = |rec: usize, k: usize| {
        let at = rec * 136 + k * 8;
        f64::from_le_bytes(sbet[at..at + 8].try_into().unwrap())
    };
    for (i, (r, f)) in rows.iter().zip(&points).enumerate() {
        let gps: f64 = r[col("gps_time_s")].parse().unwrap();
        assert!((field(i, 0) - gps.rem_euclid(604_800.0)).abs() < 1e-6);
        let c = &f["geometry"]["coordinates"];
        let (lon, lat) = (c[0].as_f64().unwrap(), c[1].as_f64().unwrap());
        assert!((field(i, 1) - lat.to_radians()).abs() < 1e-8);
        assert!((field(i, 2) - lon.to_radians()).abs() < 1e-8);
        let convergence = ((lon - 21.0).to_radians().tan() * lat.to_radians().sin()).atan();
        let yaw: f64 = r[col("vehicle_yaw_deg")].parse().unwrap();
        // True azimuth = grid azimuth + convergence (convergence positive east of the
        // central meridian).
        let want = (yaw.to_radians() + convergence).rem_euclid(std::f64::consts::TAU);
        let d = (field(i, 9) - want + 3.0 * std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
            - std::f64::consts::PI;
        assert!(d.abs() < 1e-5, "heading {} vs {want}", field(i, 9));
        assert_eq!(field(i, 10), 0.0, "wander angle");
    }
}

/// The PNG and page of a run with an RTK dropout (14..19 s of 24, while the cart walks
/// straight on after standing for its first 10 s): the PNG's georeference
/// (its text chunk) puts the fixed samples of the trajectory CSV on white track pixels, and
/// the middle of the dropout (half way between the fixes either side: the drive is straight
/// there) on a red one; most of the picture around the track is coloured by the cloud's
/// heights. The page holds the verdict, both pictures and both plots.
#[test]
fn pictures_show_the_track_by_rtk_state() {
    let dir = scratch("process_pictures");
    simulate_and_process(
        &dir,
        &["--duration", "24", "--dropout", "14..19", "--no-float"],
        &["rtk.nmea"],
        "c.las",
    );
    let png = read_png(&dir.join("c.png"));
    let georef = png
        .texts
        .iter()
        .find(|(k, _)| k == "lidarfuse:georef")
        .map(|(_, t)| t.clone())
        .expect("the georeference chunk");
    let (buf, w, h) = (&png.pixels, png.width, png.height);
    let num = |key: &str| -> f64 {
        let at = georef.find(key).unwrap() + key.len();
        georef[at..]
            .split_whitespace()
            .next()
            .unwrap()
            .parse()
            .unwrap()
    };
    let (left, top, cell) = (num("left_m="), num("top_m="), num("cell_m="));
    let px = |x: f64, y: f64| -> [u8; 3] {
        let (c, r) = (((x - left) / cell) as usize, ((top - y) / cell) as usize);
        let i = (r.min(h - 1) * w + c.min(w - 1)) * 3;
        [buf[i], buf[i + 1], buf[i + 2]]
    };
    let csv = std::fs::read_to_string(dir.join("c.trajectory.csv")).unwrap();
    let rows: Vec<Vec<f64>> = csv
        .lines()
        .skip(1)
        .map(|l| {
            l.split(',')
                .take(5)
                .map(|v| v.parse().unwrap_or(0.0))
                .collect()
        })
        .collect();
    let t0 = rows[0][0];
    let mut white = 0;
    for r in rows.iter().filter(|r| r[0] - t0 > 1.0 && r[0] - t0 < 5.0) {
        white += usize::from(px(r[2], r[3]) == [255, 255, 255]);
    }
    assert!(white >= 3, "{white} fixed samples on white track pixels");
    let before = rows.iter().rfind(|r| r[0] - t0 < 14.0).unwrap();
    let after = rows.iter().find(|r| r[0] - t0 > 19.0).unwrap();
    let mid = px((before[2] + after[2]) / 2.0, (before[3] + after[3]) / 2.0);
    assert_eq!(mid, [255, 0, 0], "the dropout is red");
    // Around the track, within 20 m, most pixels show points.
    let (x0, y0) = (rows[0][2], rows[0][3]);
    let mut shown = 0;
    let mut all = 0;
    for dy in -100..100 {
        for dx in -100..100 {
            let (x, y) = (x0 + dx as f64 * 0.1, y0 + dy as f64 * 0.1);
            all += 1;
            shown += usize::from(px(x, y) != [16, 16, 16]);
        }
    }
    assert!(
        shown * 2 > all,
        "{shown} of {all} pixels near the start show points"
    );
    let page = std::fs::read_to_string(dir.join("c.report.html")).unwrap();
    for needle in [
        "id=\"verdict\"",
        "survey grade",
        "id=\"top\" alt=\"top view\" src=\"data:image/png;base64,iVBOR",
        "id=\"side\" alt=\"side view\" src=\"data:image/png;base64,iVBOR",
        "<svg id=\"track\"",
        "<polyline id=\"sigma-line\"",
        "<polyline id=\"point-sigma-line\"",
        "id=\"stages\"",
    ] {
        assert!(page.contains(needle), "the page lacks {needle}");
    }
    assert!(
        !page.contains("http://") || !page.contains("src=\"http"),
        "no network"
    );
}

/// `lidarfuse summary` of one report: its row holds the report's own figures (points written,
/// the verdict's survey-grade share in percent, its spans, the seconds of each pass), in the
/// JSON and the CSV alike; a folder without reports and a file that is not one are refused
/// by name, exit 1.
#[test]
fn summary_rows_are_the_reports_figures() {
    let cloud = walk_30s_cloud();
    let report = cloud.with_extension("report.json");
    let r: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&report).unwrap()).unwrap();
    let out = lidarfuse(&["summary", &s(&report), "--json"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let row = &v["rows"][0];
    assert_eq!(row["points"], r["points"]["written"]);
    let share = r["verdict"]["survey_grade"]["share"].as_f64().unwrap();
    assert!((row["survey_grade_pct"].as_f64().unwrap() - 100.0 * share).abs() < 1e-9);
    assert_eq!(row["spans_not_survey"], r["verdict"]["span_count"]);
    assert_eq!(
        row["flagged_spans"],
        r["points"]["consistency"]["flagged_spans"]
    );
    assert_eq!(row["first_pass_s"], r["seconds_by_phase"]["first pass"]);
    assert_eq!(v["totals"]["drives"], 1);
    assert_eq!(v["totals"]["points"], r["points"]["written"]);

    let dir = scratch("process-summary");
    let csv = dir.join("day.csv");
    let out = lidarfuse(&["summary", &s(&report), "-o", &s(&csv)]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert!(
        text(&out.stdout).contains("1 drives"),
        "{}",
        text(&out.stdout)
    );
    let written = std::fs::read_to_string(&csv).unwrap();
    let cells: Vec<&str> = written.lines().nth(1).unwrap().split(',').collect();
    assert_eq!(cells[4], r["points"]["written"].to_string());

    let empty = dir.join("empty");
    std::fs::create_dir_all(&empty).unwrap();
    let out = lidarfuse(&["summary", &s(&empty)]);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        text(&out.stderr).contains("no *.report.json"),
        "{}",
        text(&out.stderr)
    );
    let other = dir.join("other.json");
    std::fs::write(&other, "{\"a\": 1}").unwrap();
    let out = lidarfuse(&["summary", &s(&other)]);
    assert_eq!(out.status.code(), Some(1));
    let err = text(&out.stderr);
    assert!(
        err.contains("other.json") && err.contains("not a report"),
        "{err}"
    );
}

/// `lidarfuse compare` on seeded drives of one scene: one drive processed twice, the second
/// time with its lever arm 5 cm too long upward (0.35 m against the rig's 0.3), which puts
/// every point 5 cm low: the first lies 5 cm above it on the ground (found to 5 mm) and not
/// across the walls (within 5 mm); a second drive (seed 2: other noise, other GNSS errors)
/// agrees with the first within the RTK fixes' vertical sigma (2 cm; 8.4 mm here) and 1 cm
/// across the walls; a cloud against itself is 0 to the millimetre; the map
/// is a PNG; a cloud of another CRS (the sensor frame of `decode`) is refused, naming both.
#[test]
fn compare_finds_a_known_offset() {
    let dir = scratch("process-compare");
    let sim = |seed: &str| {
        let d = dir.join(format!("sim{seed}"));
        ran(&["simulate", "--duration", "8", "--seed", seed, "-o", &s(&d)]);
        d
    };
    let (one, two) = (sim("1"), sim("2"));
    let (a, low, other) = (
        dir.join("a.laz"),
        dir.join("low.laz"),
        dir.join("other.laz"),
    );
    let egm = ["--crs", "EPSG:23700"];
    assert!(process(&one, &a, false, &egm).status.success());
    let out = process(
        &one,
        &low,
        false,
        &["--crs", "EPSG:23700", "--lever-arm", "0,0,0.35"],
    );
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert!(process(&two, &other, false, &egm).status.success());
    let compare = |x: &Path, y: &Path, extra: &[&str]| -> serde_json::Value {
        let mut args = vec!["compare".to_string(), s(x), s(y), "--json".into()];
        args.extend(extra.iter().map(|e| e.to_string()));
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let out = lidarfuse(&args);
        assert!(out.status.success(), "{}", text(&out.stderr));
        serde_json::from_slice(&out.stdout).unwrap()
    };
    let map = dir.join("offsets.png");
    let v = compare(&a, &low, &["-o", &s(&map)]);
    let f = |v: &serde_json::Value, k: &str| {
        v[k]["median_m"]
            .as_f64()
            .unwrap_or_else(|| panic!("{k}: {v}"))
    };
    assert!(
        v["vertical"]["points"].as_u64().unwrap() > 10_000,
        "{}",
        v["vertical"]
    );
    assert!(
        (f(&v, "vertical") - 0.05).abs() < 0.005,
        "{}",
        v["vertical"]
    );
    assert!(
        v["horizontal"]["points"].as_u64().unwrap() > 1_000,
        "{}",
        v["horizontal"]
    );
    assert!(f(&v, "horizontal").abs() < 0.005, "{}", v["horizontal"]);
    assert!(read_png(&map).width > 0);
    let v = compare(&a, &other, &[]);
    assert!(f(&v, "vertical").abs() < 0.02, "{}", v["vertical"]);
    assert!(f(&v, "horizontal").abs() < 0.01, "{}", v["horizontal"]);
    let v = compare(&a, &a, &[]);
    assert!(f(&v, "all").abs() < 1e-3, "{}", v["all"]);

    let sensor = dir.join("sensor.las");
    ran(&[
        "decode",
        &s(&one.join("capture.pcap")),
        "-o",
        &s(&sensor),
        "--sweeps",
        "0..5",
    ]);
    let out = lidarfuse(&["compare", &s(&a), &s(&sensor)]);
    assert_eq!(out.status.code(), Some(1));
    let err = text(&out.stderr);
    assert!(
        err.contains("EPSG:23700") && err.contains("sensor.las"),
        "{err}"
    );
}

/// `--view-points N` sets how many points the report page's 3-D view holds (about N, chosen
/// evenly in space: within a factor 1.5 either way, as the sampler's cube thins in steps of a
/// quarter) and 0 leaves the view out; the cloud is the same bytes either way.
#[test]
fn view_points_size_the_report_pages_3d_view() {
    let dir = scratch("process-view-points");
    let points_in_view = |n: &str| {
        let cloud = dir.join(format!("v{n}.las"));
        let out = process(walk_30s(), &cloud, false, &["--view-points", n]);
        assert!(out.status.success(), "{}", text(&out.stderr));
        let page = std::fs::read_to_string(cloud.with_extension("report.html")).unwrap();
        let count = page.split_once("\"count\":").map(|(_, rest)| {
            let digits: String = rest.chars().take_while(char::is_ascii_digit).collect();
            digits.parse::<usize>().unwrap()
        });
        (count, std::fs::read(&cloud).unwrap())
    };
    let (none, cloud_none) = points_in_view("0");
    assert_eq!(none, None, "--view-points 0 still wrote a 3-D view");
    let (some, cloud_some) = points_in_view("20000");
    let some = some.expect("no 3-D view");
    assert!((13_333..=30_000).contains(&some), "{some} points for 20000");
    assert!(
        cloud_none == cloud_some,
        "the view's size changed the cloud"
    );
}

/// `lidarfuse merge` of two clouds of one drive in two CRSs is refused, naming each file with
/// its CRS, and writes nothing, as is one cloud given twice; two of one CRS merge into a file
/// whose header lists both (`info` shows the record) and whose points are both clouds'.
#[test]
fn merge_takes_one_crs_and_lists_its_drives() {
    let dir = scratch("process-merge");
    let sim = simulate(&dir, "4", &[]);
    let utm = dir.join("utm.las");
    let eov = dir.join("eov.laz");
    for (cloud, extra) in [(&utm, vec![]), (&eov, vec!["--crs", "EPSG:23700"])] {
        let out = process(&sim, cloud, false, &extra);
        assert!(out.status.success(), "{}", text(&out.stderr));
    }
    let site = dir.join("site.laz");
    let out = lidarfuse(&["merge", &s(&utm), &s(&eov), "-o", &s(&site)]);
    let err = text(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(
        err.contains(&format!("{} in EPSG:32634", s(&utm)))
            && err.contains(&format!("{} in EPSG:23700", s(&eov))),
        "{err}"
    );
    assert!(!site.exists(), "a refused merge wrote {}", site.display());
    let out = lidarfuse(&["merge", &s(&utm), &s(&utm), "-o", &s(&site)]);
    let err = text(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(err.contains("are one drive"), "{err}");
    assert!(!site.exists(), "a refused merge wrote {}", site.display());
    // A second drive of the same place: the antenna 10 cm higher on the rig.
    let utm2 = dir.join("utm2.las");
    let out = process(&sim, &utm2, false, &["--lever-arm", "0,0,0.1"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let out = lidarfuse(&["merge", &s(&utm), &s(&utm2), "-o", &s(&site), "--json"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let m: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let one = m["drives"][0]["points"].as_u64().unwrap();
    let two = m["drives"][1]["points"].as_u64().unwrap();
    assert!(one > 100_000 && two > 100_000, "{m}");
    assert_eq!(m["points"].as_u64(), Some(one + two), "{m}");
    let info = text(&lidarfuse(&["info", &s(&site)]).stdout);
    assert!(info.contains("lidarfuse 1: drives"), "{info}");
    assert!(
        info.contains(&format!("points       {}", one + two)),
        "{info}"
    );
}
