//! A fleet's day as `docs/fleet.md` runs it: the per-drive task under GNU parallel and as a
//! Slurm array task, then `lidarfuse summary` and `lidarfuse merge` (`finish-day.sh`). `#[ignore]`d for a plain `cargo test` (it needs
//! GNU parallel); `./scripts/test` runs it where `parallel` is installed (`.ci/run` installs it).

use std::path::Path;
use std::process::Command;

use crate::util::{lidarfuse, ran, scratch, text};

/// `docs/fleet/parallel.sh 2` over three seeded drives and a folder without a capture: the
/// three clouds and reports are written, the broken drive fails alone (parallel's status 1,
/// the others done), `summary.csv` holds one row per written report whose points are the
/// report's own, a report that is not JSON is named and skipped; `slurm-array.sh` run as
/// Slurm's array task 1 writes the second drive's cloud byte for byte as parallel's run did;
/// `finish-day.sh` merges the three clouds into `SITE`, each point marked with its drive.
#[test]
#[ignore = "needs GNU parallel: run ./scripts/test"]
fn a_fleet_under_gnu_parallel_and_slurm() {
    let dir = scratch("fleet");
    let p = |x: &Path| x.to_str().unwrap().to_string();
    let recordings = dir.join("recordings");
    for (name, seed) in [("drive-a", "1"), ("drive-b", "2"), ("drive-c", "3")] {
        let d = recordings.join(name);
        ran(&["simulate", "--duration", "3", "--seed", seed, "-o", &p(&d)]);
    }
    std::fs::create_dir_all(recordings.join("drive-d-empty")).unwrap();
    let out = dir.join("out");
    std::fs::create_dir_all(&out).unwrap();
    std::fs::write(out.join("broken.report.json"), "{").unwrap();
    let docs = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/fleet");
    let run = |script: &str, out: &Path, env: &[(&str, &str)], args: &[&str]| {
        Command::new(docs.join(script))
            .args(args)
            .env("RECORDINGS", &recordings)
            .env("OUT", out)
            .env("LIDARFUSE", env!("CARGO_BIN_EXE_lidarfuse"))
            .envs(env.iter().copied())
            .output()
            .unwrap()
    };
    let site = out.join("site").join("site.copc.laz");
    let done = run("parallel.sh", &out, &[("SITE", &p(&site))], &["2"]);
    let err = text(&done.stderr);
    assert_eq!(done.status.code(), Some(1), "one drive fails: {err}");
    assert!(err.contains("drive-d-empty has no capture"), "{err}");
    assert!(
        err.contains("skipped") && err.contains("broken.report.json"),
        "{err}"
    );
    let csv = std::fs::read_to_string(out.join("summary.csv")).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert!(
        lines[0].starts_with("report,output,capture,duration_s,points,"),
        "{csv}"
    );
    assert_eq!(lines.len(), 4, "{csv}");
    for (line, name) in lines[1..].iter().zip(["drive-a", "drive-b", "drive-c"]) {
        let report: serde_json::Value = serde_json::from_str(
            &std::fs::read_to_string(out.join(format!("{name}.report.json"))).unwrap(),
        )
        .unwrap();
        let cells: Vec<&str> = line.split(',').collect();
        assert!(cells[1].ends_with(&format!("/{name}.copc.laz")), "{line}");
        assert_eq!(
            cells[4].parse::<u64>().ok(),
            report["points"]["written"].as_u64(),
            "{line}"
        );
        assert!(cells[4].parse::<u64>().unwrap() > 10_000, "{line}");
    }
    // The day's three clouds merged: every point of each, its point source ID the drive's
    // number in name order, the drives listed in the header.
    let merged = las::Reader::from_path(&site).unwrap().read_all().unwrap();
    let header = las::Reader::from_path(&site).unwrap().header().clone();
    let listed = header
        .all_vlrs()
        .find(|v| v.user_id == "lidarfuse" && v.record_id == 1)
        .map(|v| String::from_utf8(v.data.clone()).unwrap())
        .expect("no list of the drives");
    let mut by_source = std::collections::BTreeMap::new();
    for id in merged.point_source_id() {
        *by_source.entry(id).or_insert(0u64) += 1;
    }
    for (id, name) in (1u16..).zip(["drive-a", "drive-b", "drive-c"]) {
        let cloud = out.join(format!("{name}.copc.laz"));
        let points = las::Reader::from_path(&cloud)
            .unwrap()
            .header()
            .number_of_points();
        assert_eq!(by_source.get(&id), Some(&points), "{name}");
        let line = format!("{id}\t{points}\t");
        assert!(
            listed
                .lines()
                .any(|l| l.starts_with(&line) && l.ends_with(&p(&cloud))),
            "{name} not in {listed}"
        );
    }
    assert_eq!(by_source.len(), 3, "{by_source:?}");
    let slurm_out = dir.join("out-slurm");
    let task = run(
        "slurm-array.sh",
        &slurm_out,
        &[("SLURM_ARRAY_TASK_ID", "1")],
        &[],
    );
    assert!(task.status.success(), "{}", text(&task.stderr));
    assert!(
        std::fs::read(slurm_out.join("drive-b.copc.laz")).unwrap()
            == std::fs::read(out.join("drive-b.copc.laz")).unwrap(),
        "the Slurm task's cloud differs from parallel's"
    );
    let past = run("process-drive.sh", &slurm_out, &[], &["9"]);
    assert_eq!(past.status.code(), Some(2), "{}", text(&past.stderr));
    let summary = lidarfuse(&["summary", &p(&slurm_out), "--json"]);
    assert!(summary.status.success(), "{}", text(&summary.stderr));
    let v: serde_json::Value = serde_json::from_slice(&summary.stdout).unwrap();
    assert_eq!(v["totals"]["drives"], 1);
}
