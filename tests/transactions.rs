//! A run's outputs as one transaction, tried the hard way: the `lidarfuse` binary killed at
//! seeded random moments, two runs on one output at once, a disk that fills up, names the file
//! system will not take. Every case ends with either the earlier outputs intact or one run's
//! complete set, and no temporary or lock file left.

use std::os::unix::process::ExitStatusExt;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::OnceLock;
use std::time::{Duration, Instant};

use crate::util::{lidarfuse, refused, scratch, text};

/// The files of one `process` run on `cloud.laz`.
const SET: [&str; 8] = [
    "cloud.laz",
    "cloud.trajectory.csv",
    "cloud.trajectory.geojson",
    "cloud.trajectory.sbet",
    "cloud.poses.csv",
    "cloud.report.json",
    "cloud.png",
    "cloud.report.html",
];

/// A 10 s simulated drive, made once for this module.
fn drive() -> &'static Path {
    static SIM: OnceLock<PathBuf> = OnceLock::new();
    SIM.get_or_init(|| {
        let dir = scratch("transactions-drive");
        let o = lidarfuse(&["simulate", "-o", dir.to_str().unwrap(), "--duration", "10"]);
        assert!(o.status.success(), "{}", text(&o.stderr));
        dir
    })
}

/// `process` of the drive into `out` (a directory), variant `v`: 0 default, 1 with a
/// shorter range, so the two give different files.
fn process(out: &Path, v: usize) -> Command {
    let sim = drive();
    let mut c = Command::new(env!("CARGO_BIN_EXE_lidarfuse"));
    c.arg("process")
        .arg(sim.join("capture.pcap"))
        .arg("--gnss")
        .arg(sim.join("rtk.nmea"))
        .arg("-o")
        .arg(out.join(SET[0]))
        .arg("-q")
        .stdout(Stdio::null())
        .stderr(Stdio::piped());
    if v == 1 {
        c.args(["--max-range", "40"]);
    }
    c
}

/// What identifies one run's set: every file's bytes, of the report the settings and counts
/// and of the page its verdict and top view (their timings and paths differ from run to run).
fn fingerprint(dir: &Path) -> Option<Vec<Vec<u8>>> {
    SET.iter()
        .map(|name| {
            let bytes = std::fs::read(dir.join(name)).ok()?;
            if name.ends_with("report.json") {
                let v: serde_json::Value = serde_json::from_slice(&bytes).ok()?;
                let kept = [&v["config"], &v["points"]["written"], &v["gnss"]];
                return serde_json::to_vec(&kept).ok();
            }
            if name.ends_with("report.html") {
                let text = String::from_utf8(bytes).ok()?;
                let kept: Vec<&str> = text
                    .lines()
                    .filter(|l| l.contains("id=\"verdict\"") || l.contains("id=\"top\""))
                    .collect();
                return Some(kept.join("\n").into_bytes());
            }
            Some(bytes)
        })
        .collect()
}

/// The names in `dir`, sorted.
fn listing(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

/// The complete sets of both variants, each from an undisturbed run.
fn references() -> &'static [Vec<Vec<u8>>; 2] {
    static REF: OnceLock<[Vec<Vec<u8>>; 2]> = OnceLock::new();
    REF.get_or_init(|| {
        [0, 1].map(|v| {
            let dir = scratch(&format!("transactions-ref-{v}"));
            let o = process(&dir, v).output().unwrap();
            assert!(o.status.success(), "{}", text(&o.stderr));
            let mut names = SET.map(String::from).to_vec();
            names.sort();
            assert_eq!(listing(&dir), names, "a complete run leaves its set alone");
            fingerprint(&dir).unwrap()
        })
    })
}

/// Sends `signal` (a name for kill(1)) to a child.
fn send(child: &Child, signal: &str) {
    let s = Command::new("kill")
        .args([&format!("-{signal}"), &child.id().to_string()])
        .status()
        .unwrap();
    assert!(s.success() || signal == "KILL");
}

/// Killing `process` at 20 seeded random moments of its run (SIGINT, SIGTERM, SIGHUP,
/// SIGKILL in turn), over an earlier run's complete set of the other variant: after each,
/// the outputs are either the earlier set untouched or the killed run's complete set, never
/// a mix or a partial file; after SIGINT, SIGTERM and SIGHUP no temporary or lock file is
/// left, and a SIGKILL's leftovers never block the next run.
#[test]
fn a_run_killed_at_any_moment_leaves_one_complete_set() {
    let refs = references();
    let dir = scratch("transactions-killed");
    // The kills' moments are drawn within the run's length: the shorter of two runs, so that
    // a run slowed by other work on the machine does not push most moments past the end.
    let mut run_s = f64::INFINITY;
    for v in [0, 1] {
        let t0 = Instant::now();
        let o = process(&dir, v).output().unwrap();
        assert!(o.status.success(), "{}", text(&o.stderr));
        run_s = run_s.min(t0.elapsed().as_secs_f64());
    }
    let mut seed: u64 = 0x5EED_0014;
    let (mut interrupted, mut completed) = (0, 0);
    for i in 0..20 {
        seed = seed
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        let at_s = (seed >> 11) as f64 / (1u64 << 53) as f64 * run_s * 1.1;
        let signal = ["INT", "TERM", "HUP", "KILL"][i % 4];
        let before = fingerprint(&dir).expect("a complete set before each kill");
        let v = usize::from(before == refs[0]);
        let mut child = process(&dir, v).spawn().unwrap();
        std::thread::sleep(Duration::from_secs_f64(at_s));
        send(&child, signal);
        let status = child.wait().unwrap();
        let after = fingerprint(&dir).expect("a complete set after each kill");
        let is_ref = |k: usize| after == refs[k];
        match status.signal() {
            Some(_) => {
                interrupted += 1;
                assert!(
                    is_ref(0) || is_ref(1),
                    "kill {i} (SIG{signal} at {at_s:.2} s): a mixed set"
                );
            }
            None => {
                completed += 1;
                assert!(status.success() && is_ref(v), "kill {i}: {status:?}");
            }
        }
        let mut names = listing(&dir);
        if signal == "KILL" {
            // The kernel gives no chance to clean up: hidden leftovers stay until a later run
            // removes them, and must not block it.
            names.retain(|n| !n.starts_with('.'));
        }
        let mut want = SET.map(String::from).to_vec();
        want.sort();
        assert_eq!(names, want, "kill {i} (SIG{signal} at {at_s:.2} s)");
    }
    eprintln!("20 kills: {interrupted} stopped the run, {completed} came after it ended");
    let o = process(&dir, 0).output().unwrap();
    assert!(o.status.success(), "{}", text(&o.stderr));
    let mut want = SET.map(String::from).to_vec();
    want.sort();
    assert_eq!(
        listing(&dir),
        want,
        "a run after them all leaves its set alone"
    );
    // The moments are spread over the run: most kills land in it.
    assert!(
        interrupted >= 10,
        "{interrupted} interrupted, {completed} completed"
    );
}

/// Killed by SIGKILL five times running at seeded moments in its run, `process` leaves its
/// temporaries and locks (the kernel gives it no chance); each run after removes those of
/// the runs before and says so on stderr, and the run that completes leaves its whole set
/// and nothing else. A moment that came after its run had ended (the machine faster than
/// when the run was timed) does not count; the next are drawn within that shorter length.
#[test]
fn a_run_after_kills_removes_what_they_left() {
    let refs = references();
    let dir = scratch("transactions-kill9");
    let t0 = Instant::now();
    let o = process(&dir, 1).output().unwrap();
    assert!(o.status.success(), "{}", text(&o.stderr));
    let mut run_s = t0.elapsed().as_secs_f64();
    let mut seed: u64 = 0x5EED_0031;
    let (mut left, mut told, mut landed, mut tries) = (0, 0, 0, 0);
    while landed < 5 && tries < 12 {
        tries += 1;
        seed = seed
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        // Within the run: after the files are staged, before they are committed.
        let at_s = (0.2 + 0.6 * (seed >> 11) as f64 / (1u64 << 53) as f64) * run_s;
        let child = process(&dir, 0).spawn().unwrap();
        std::thread::sleep(Duration::from_secs_f64(at_s));
        send(&child, "KILL");
        let o = child.wait_with_output().unwrap();
        if text(&o.stderr).contains("left by an earlier run") {
            told += 1;
        }
        if o.status.signal() != Some(9) {
            // The run ended before the kill (the machine runs faster than when it was timed):
            // the next moments are drawn within this run's length.
            eprintln!("kill at {at_s:.2} s came after the run: {:?}", o.status);
            run_s = run_s.min(at_s);
            continue;
        }
        landed += 1;
        let hidden = listing(&dir).iter().filter(|n| n.starts_with('.')).count();
        eprintln!("kill {landed} at {at_s:.2} s: {hidden} hidden files");
        left += usize::from(hidden > 0);
    }
    assert_eq!(landed, 5, "{landed} of {tries} kills landed in a run");
    assert!(left >= 4, "{left} of 5 kills in a run left files");
    let o = process(&dir, 0).output().unwrap();
    assert!(o.status.success(), "{}", text(&o.stderr));
    let said = text(&o.stderr);
    assert!(
        said.contains("removed") && said.contains("left by an earlier run"),
        "{said}"
    );
    let mut want = SET.map(String::from).to_vec();
    want.sort();
    assert_eq!(listing(&dir), want, "nothing left but the set");
    assert!(
        fingerprint(&dir).as_ref() == Some(&refs[0]),
        "the set whole"
    );
    assert!(
        told >= 3,
        "only {told} of the killed runs said what they removed"
    );
}

/// Two runs started together on one output: whichever takes the lock first runs, the other
/// is refused at once naming it (or, if the first has finished already, runs after it); the
/// result is exactly one run's complete set, never the two interleaved.
#[test]
fn two_runs_on_one_output_never_interleave() {
    let refs = references();
    let dir = scratch("transactions-concurrent");
    let mut refused = 0;
    for round in 0..4 {
        let variants = [round % 2, 1 - round % 2];
        let first = process(&dir, variants[0]).spawn().unwrap();
        std::thread::sleep(Duration::from_millis(20 * round as u64));
        let second = process(&dir, variants[1]).spawn().unwrap();
        let runs = [first, second].map(|c| c.wait_with_output().unwrap());
        let ok: Vec<usize> = (0..2).filter(|&k| runs[k].status.success()).collect();
        for run in runs.iter().filter(|r| !r.status.success()) {
            let err = text(&run.stderr);
            assert!(err.contains("another run is writing it (pid "), "{err}");
            assert_eq!(run.status.code(), Some(1));
            refused += 1;
        }
        assert!(!ok.is_empty(), "round {round}: both refused");
        let after = fingerprint(&dir).expect("a complete set");
        // One run alone: its set. Both (one after the other): either set, whole.
        let winners: Vec<usize> = ok.iter().map(|&k| variants[k]).collect();
        assert!(
            winners.iter().any(|&v| after == refs[v]),
            "round {round}: not the set of a run that succeeded"
        );
        assert_eq!(listing(&dir).len(), SET.len(), "{:?}", listing(&dir));
    }
    assert!(refused >= 1, "the runs never overlapped");
}

/// An output name the file system takes but a sidecar's longer name it does not: refused
/// before any work, nothing written (the cloud was written, then the run failed).
#[test]
fn a_name_too_long_for_a_sidecar_fails_before_any_work() {
    let dir = scratch("transactions-long-name");
    let long = format!("{}.laz", "n".repeat(240));
    let sim = drive();
    let err = refused(&[
        "process",
        sim.join("capture.pcap").to_str().unwrap(),
        "--gnss",
        sim.join("rtk.nmea").to_str().unwrap(),
        "-o",
        dir.join(&long).to_str().unwrap(),
    ]);
    assert!(
        err.contains(".trajectory.geojson") && err.contains("name too long"),
        "{err}"
    );
    assert!(!err.contains("points"), "no work was done: {err}");
    assert!(listing(&dir).is_empty(), "{:?}", listing(&dir));
}

/// A disk that fills up while the cloud is written (LAS and LAZ), or while the sidecars are:
/// exit status 1 with an error naming the file, no panic, nothing left in the directory.
/// Needs a small tmpfs, so root; elsewhere the test says so and passes.
#[test]
fn a_full_disk_leaves_nothing() {
    let refs = references();
    let cloud_len = refs[0][0].len();
    let mount = scratch("transactions-full-disk");
    let mounted = |size: usize| {
        let _ = Command::new("umount")
            .arg(&mount)
            .stderr(Stdio::null())
            .status();
        Command::new("mount")
            .args(["-t", "tmpfs", "-o", &format!("size={size}")])
            .arg("tmpfs")
            .arg(&mount)
            .stderr(Stdio::null())
            .status()
            .is_ok_and(|s| s.success())
    };
    if !mounted(1 << 20) {
        eprintln!("a_full_disk_leaves_nothing: cannot mount a tmpfs here (not root?); skipped");
        return;
    }
    // (extension, tmpfs size, what fills it): the cloud half way, or the cloud and none of
    // the sidecars' room (tmpfs sizes are whole pages).
    let cases = [
        ("laz", cloud_len / 2, "cloud.laz"),
        ("las", cloud_len, "cloud.las"),
        ("laz", cloud_len + 8192, "cloud."),
    ];
    for (ext, size, names) in cases {
        assert!(mounted(size));
        let sim = drive();
        let o = lidarfuse(&[
            "process",
            sim.join("capture.pcap").to_str().unwrap(),
            "--gnss",
            sim.join("rtk.nmea").to_str().unwrap(),
            "-o",
            mount.join(format!("cloud.{ext}")).to_str().unwrap(),
            "-q",
        ]);
        let err = text(&o.stderr);
        let left = listing(&mount);
        let _ = Command::new("umount").arg(&mount).status();
        assert_eq!(o.status.code(), Some(1), "{ext} in {size} B: {err}");
        assert!(!err.contains("panicked"), "{err}");
        assert!(
            err.contains(names) && err.contains("No space left"),
            "{ext} in {size} B: {err}"
        );
        assert!(
            !err.contains("IoError") && err.lines().count() == 1,
            "the cause said once, in one line: {err}"
        );
        assert!(left.is_empty(), "{ext} in {size} B: left {left:?}");
    }
}

/// `x.las` and `x.laz` share their sidecars' names: a run of one next to the other is refused
/// before any work instead of leaving the other described by its report; a run over its own
/// earlier output goes on.
#[test]
fn clouds_sharing_sidecars_are_not_mixed() {
    let dir = scratch("transactions-shared-sidecars");
    let o = process(&dir, 0).output().unwrap();
    assert!(o.status.success(), "{}", text(&o.stderr));
    let before = fingerprint(&dir).unwrap();
    let sim = drive();
    let las_twin = dir.join("cloud.las");
    let err = refused(&[
        "process",
        sim.join("capture.pcap").to_str().unwrap(),
        "--gnss",
        sim.join("rtk.nmea").to_str().unwrap(),
        "-o",
        las_twin.to_str().unwrap(),
    ]);
    assert!(err.contains("cloud.report.json: belongs to"), "{err}");
    assert!(!las_twin.exists());
    assert!(fingerprint(&dir).unwrap() == before);
    assert!(process(&dir, 0).output().unwrap().status.success());
}
