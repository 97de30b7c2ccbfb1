//! `lidarfuse demo`: the built-in demo, no input files. Simulates the campus walk into a
//! directory, processes its capture with the RTK and phone logs into a COPC cloud (LAZ that
//! viewers stream by region and level of detail), and scores
//! the cloud (points within 20 m of the path, overall and by RTK state) and the trajectory
//! against the simulation's truth. Each step is the subcommand a user would type, so the demo
//! also shows how to use them.

use std::ffi::OsString;
use std::path::Path;

use clap::Parser;

use crate::args::{Cli, Command, DemoArgs, Verbosity};

/// Runs `lidarfuse demo`.
pub fn run(a: &DemoArgs) -> anyhow::Result<()> {
    let dir = &a.output;
    let f = |name: &str| dir.join(name).into_os_string();
    let mut simulate = vec!["simulate".into(), "-o".into(), dir.clone().into_os_string()];
    if let Some(d) = a.duration {
        simulate.extend(["--duration".into(), d.to_string().into()]);
    }
    let say = a.say;
    step(&simulate, say)?;
    let process = |out: &str, extra: &[&str]| -> Vec<OsString> {
        let mut v: Vec<OsString> = vec![
            "process".into(),
            f("capture.pcap"),
            "--gnss".into(),
            f("rtk.nmea"),
            "--gnss".into(),
            f("phone.csv"),
            "-o".into(),
            f(out),
        ];
        v.extend(extra.iter().map(OsString::from));
        v
    };
    let eval = |cloud: &str| -> Vec<OsString> {
        vec![
            "eval".into(),
            f(cloud),
            "--scene".into(),
            f("scene.json"),
            "--truth".into(),
            f("truth.csv"),
            "--near-path".into(),
            "20".into(),
            // Every 5th point: the figures of all of them to a few tenths of a millimetre, in
            // a third of the time (decompressing the cloud is then most of it).
            "--stride".into(),
            "5".into(),
            "--trajectory".into(),
            f(&cloud
                .replace(".copc.laz", ".laz")
                .replace(".laz", ".trajectory.csv")),
        ]
    };
    step(&process("cloud.copc.laz", &[]), say)?;
    heading(say, "the cloud against the scene (every 5th point within 20 m of the path) and the trajectory against the truth");
    step(&eval("cloud.copc.laz"), say)?;
    if a.thesis {
        heading(say, "the same input with olp's method (--thesis)");
        step(&process("thesis.laz", &["--thesis"]), say)?;
        step(&eval("thesis.laz"), say)?;
    }
    if say.quiet {
        return Ok(());
    }
    say!("");
    say!(
        "files in {}: capture.pcap, rtk.nmea, phone.csv, truth.csv, scene.json (the simulation); cloud.copc.laz, cloud.png (top view), cloud.report.html (open it in a browser), cloud.report.json, cloud.trajectory.csv, .geojson and .sbet, cloud.poses.csv (the result)",
        display(dir)
    );
    Ok(())
}

/// A blank line and a heading between steps (not with `-q`).
fn heading(say: Verbosity, text: &str) {
    if !say.quiet {
        say!("");
        say!("== {text} ==");
    }
}

/// Runs one subcommand as if typed after `lidarfuse`, with the demo's `-q` or `-v`; with
/// `-v`, says how long it took.
fn step(args: &[OsString], say: Verbosity) -> anyhow::Result<()> {
    let mut args = args.to_vec();
    if say.quiet {
        args.push("-q".into());
    }
    if say.verbose {
        args.push("-v".into());
    }
    let line: Vec<String> = args
        .iter()
        .map(|a| a.to_string_lossy().into_owned())
        .collect();
    if !say.quiet {
        say!("$ lidarfuse {}", line.join(" "));
    }
    let cli = Cli::try_parse_from(
        std::iter::once(OsString::from("lidarfuse")).chain(args.iter().cloned()),
    )?;
    let started = std::time::Instant::now();
    match cli.command {
        Command::Simulate(a) => crate::cmd::simulate::run(&a),
        Command::Process(a) => crate::cmd::process::run(&a),
        Command::Eval(a) => crate::cmd::eval::run(&a),
        _ => anyhow::bail!("the demo runs simulate, process and eval only"),
    }?;
    if say.verbose {
        say!("({:.1} s)", started.elapsed().as_secs_f64());
    }
    Ok(())
}

fn display(p: &Path) -> String {
    p.display().to_string()
}
