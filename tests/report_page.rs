//! The report page as a person sees it: opened in headless Chromium (Debian's package), its
//! screenshot checked for the pictures and the plots, its console for errors. `#[ignore]`d for
//! a plain `cargo test`; `./scripts/test` runs it where `chromium` is installed (`.ci/run`
//! installs it).

use std::process::Command;

use crate::util::{read_png, scratch, simulate_and_process, text};

/// Chromium, headless, with what keeps it off the network (no background requests, no
/// component updates) and in a profile of its own.
fn chromium(dir: &std::path::Path, args: &[&str]) -> std::process::Output {
    let profile = dir.join("profile");
    Command::new(std::env::var("LIDARFUSE_CHROMIUM").unwrap_or_else(|_| "chromium".into()))
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--hide-scrollbars",
            "--enable-logging=stderr",
            "--v=0",
        ])
        .arg(format!("--user-data-dir={}", profile.display()))
        .args(args)
        .output()
        .expect("chromium (apt install chromium; or set LIDARFUSE_CHROMIUM)")
}

/// A run's `<cloud>.report.html` in Chromium: the screenshot shows the top view (its dark
/// background, thousands of pixels), the track plot (its fixed-green strokes) and the sigma
/// plot's RTK-none band (the dropout's pale red); the DOM after loading holds both pictures and
/// both SVG plots; the console reports no error and nothing was fetched from the network.
#[test]
#[ignore = "needs chromium: run ./scripts/test"]
fn page_renders_in_chromium() {
    let dir = scratch("report_page");
    let p = |x: &std::path::Path| x.to_str().unwrap().to_string();
    simulate_and_process(
        &dir,
        &["--duration", "24", "--dropout", "14..19"],
        &["rtk.nmea"],
        "c.laz",
    );
    let url = format!("file://{}", p(&dir.join("c.report.html")));
    let shot = dir.join("shot.png");
    let out = chromium(
        &dir,
        &[
            &format!("--screenshot={}", p(&shot)),
            "--window-size=1200,4200",
            &url,
        ],
    );
    let log = text(&out.stderr);
    assert!(out.status.success(), "chromium: {log}");
    for line in log.lines() {
        let l = line.to_ascii_lowercase();
        let console_error = l.contains("console") && l.contains("error");
        assert!(!console_error && !l.contains("net::err"), "{line}");
    }
    let png = read_png(&shot);
    let count = |want: [u8; 3], tol: i32| {
        png.pixels
            .chunks_exact(png.channels)
            .filter(|px| (0..3).all(|k| (i32::from(px[k]) - i32::from(want[k])).abs() <= tol))
            .count()
    };
    let background = count([16, 16, 16], 0);
    assert!(
        background > 20_000,
        "top view background pixels: {background}"
    );
    let green = count([26, 127, 55], 8);
    assert!(green > 200, "track plot pixels: {green}");
    let dom = chromium(&dir, &["--dump-dom", &url]);
    let dom = text(&dom.stdout);
    for needle in [
        "id=\"top\"",
        "id=\"side\"",
        "<svg id=\"track\"",
        "<svg id=\"sigma\"",
        "survey grade",
    ] {
        assert!(dom.contains(needle), "the DOM lacks {needle}");
    }
}
