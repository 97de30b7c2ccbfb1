//! `lidarfuse simulate`: a drive's capture, GNSS logs and truth into a directory.

use std::time::Instant;

use anyhow::Context;
use lidarfuse::sim::{self, CaptureFormat, PathFile, SceneFile, SimConfig};

use crate::args::SimulateArgs;

/// Reads a JSON file of type `T`.
fn json<T: serde::de::DeserializeOwned>(path: &std::path::Path) -> anyhow::Result<T> {
    let text = crate::cmd::read_text(path)?;
    serde_json::from_str(&text).with_context(|| format!("{}: not a valid file", path.display()))
}

/// The scene, drive and settings the flags describe.
fn inputs(a: &SimulateArgs) -> anyhow::Result<(SceneFile, PathFile, SimConfig)> {
    if let Some(name) = &a.scenario {
        let all = sim::suite::scenarios()
            .into_iter()
            .chain(sim::suite::held_out())
            .chain(sim::suite::long_drives());
        let Some(s) = all.into_iter().find(|s| s.name == name) else {
            anyhow::bail!("no scenario '{name}' (lidarfuse simulate --list-scenarios names them)");
        };
        let (mut path, mut cfg) = (s.path, s.config);
        if a.duration.is_some() {
            path.duration_s = a.duration;
        }
        cfg.capture.format = capture_format(&a.format);
        return Ok((s.scene, path, cfg));
    }
    let scene = match &a.scene {
        Some(p) => json(p)?,
        None => sim::default_scene(),
    };
    let mut path: PathFile = match &a.path {
        Some(p) => json(p)?,
        None => sim::default_path(),
    };
    if a.duration.is_some() {
        path.duration_s = a.duration;
    }
    if a.no_resonance {
        path.resonance.pitch_deg = 0.0;
        path.resonance.roll_deg = 0.0;
    }
    if !(0.0..1.0).contains(&a.packet_loss)
        || a.range_noise.is_nan()
        || a.range_noise < 0.0
        || !(300.0..=1200.0).contains(&a.rpm)
    {
        anyhow::bail!(
            "--packet-loss must be in 0..1, --range-noise not negative, --rpm in 300..1200"
        );
    }
    let mut cfg = SimConfig {
        seed: a.seed,
        ..Default::default()
    };
    if let Some(t) = a.start {
        cfg.start = t;
    }
    cfg.mount.lidar_m = a.lidar_position;
    cfg.mount.boresight_deg = a.boresight;
    cfg.mount.lever_arm_m = a.lever_arm;
    cfg.lidar.range_noise_m = a.range_noise;
    cfg.lidar.rpm = a.rpm;
    cfg.lidar.dual_return = a.dual_return;
    cfg.lidar.packet_loss = a.packet_loss;
    if a.no_operator {
        cfg.lidar.operator = None;
    }
    cfg.capture.format = capture_format(&a.format);
    cfg.capture.host_offset_s = a.host_offset;
    cfg.capture.host_jitter_s = a.host_jitter.abs();
    cfg.capture.position_packets = !a.no_position_packets;
    if a.no_float {
        cfg.rtk.float_spans.clear();
    }
    if a.no_dropout {
        cfg.rtk.dropouts.clear();
    }
    if let Some(span) = a.dropout {
        cfg.rtk.dropouts = vec![span];
    }
    cfg.stonex_utc_offset_s = a.stonex_utc_offset;
    Ok((scene, path, cfg))
}

/// The container the `--format` flag names.
fn capture_format(name: &str) -> CaptureFormat {
    match name {
        "pcapng" => CaptureFormat::Pcapng,
        "mcap" => CaptureFormat::Mcap,
        _ => CaptureFormat::Pcap,
    }
}

/// Runs `lidarfuse simulate`.
pub fn run(a: &SimulateArgs) -> anyhow::Result<()> {
    if a.list_scenarios {
        let list = if a.held_out {
            sim::suite::held_out()
        } else if a.long {
            sim::suite::long_drives()
        } else {
            sim::suite::scenarios()
        };
        for s in list {
            // Tab-separated for scripts (scripts/accuracy-suite reads it): the name, the
            // process flags, what it tests, the GNSS logs a user of the rig has.
            say!(
                "{}\t{}\t{}\t{}",
                s.name,
                s.process_flags(),
                s.about,
                s.logs.files().join(" ")
            );
        }
        return Ok(());
    }
    let (scene, path, cfg) = inputs(a)?;
    let started = Instant::now();
    let show = crate::progress::shown(a.say);
    let bar = crate::progress::bar(show, 1000);
    let tell = |share: f64| {
        if let Some(b) = &bar {
            b.set_position((share * 1000.0) as u64);
        }
    };
    if let Some(b) = &bar {
        b.set_message("simulating the capture");
    }
    let report = sim::simulate(scene, path, &cfg, &a.output, &tell);
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    let report = report?;
    let secs = started.elapsed().as_secs_f64();
    if a.say.quiet {
        return Ok(());
    }
    say!(
        "simulated {:.1} s of drive in {secs:.1} s: {} data packets ({} lost), {} position packets, {} RTK and {} phone fixes",
        report.duration_s, report.capture.data_packets, report.capture.lost_packets, report.capture.position_packets, report.rtk_fixes, report.phone_fixes
    );
    say!("wrote into {}:", a.output.display());
    for f in &report.files {
        say!("  {}", f.display());
    }
    Ok(())
}
