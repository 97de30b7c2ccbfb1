//! `process`'s flags made into a [`Job`]: defaults, then `--config` or `--thesis`, then the
//! flags.

use lidarfuse::fusion::config::{AttitudeSource, Motion};
use lidarfuse::fusion::stages::range::RangeOptions;
use lidarfuse::fusion::stages::StageConfig;
use lidarfuse::fusion::{self, PipelineConfig};
use lidarfuse::gnss;
use lidarfuse::vlp16;

use super::Job;
use crate::args::ProcessArgs;

/// The flags that set a config key, by the key's start.
const FLAGS: &[(&str, &str)] = &[
    ("time.lidar_offset_s", "--lidar-time-offset"),
    ("pose.lever_arm_m", "--lever-arm"),
    ("pose.boresight_deg", "--boresight"),
    ("range.min_m", "--min-range"),
    ("range.max_m", "--max-range"),
];

/// The flags made into a [`Job`].
pub(super) fn job(a: &ProcessArgs) -> anyhow::Result<Job> {
    let ext = a
        .output
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    if !matches!(ext.as_deref(), Some("las" | "laz")) {
        anyhow::bail!(
            "{}: the output must end in .las, .laz or .copc.laz",
            a.output.display()
        );
    }
    let mut config = match (&a.config, a.thesis) {
        (Some(path), _) => {
            let text = crate::cmd::read_text(path)?;
            PipelineConfig::from_toml(&text, path)?
        }
        (None, true) => PipelineConfig::thesis(),
        (None, false) => PipelineConfig::default(),
    };
    if let Some(s) = a.lidar_time_offset {
        config.time.lidar_offset_s = s;
    }
    if let Some(m) = &a.motion_compensation {
        config.pose.motion = if m == "per-sweep" || m == "per-frame" {
            Motion::PerSweep
        } else {
            Motion::PerPoint
        };
    }
    if let Some(v) = &a.attitude {
        config.pose.attitude = match v.as_str() {
            "velocity" => AttitudeSource::Velocity,
            "latest-fix" => AttitudeSource::LatestFix,
            _ => AttitudeSource::Track,
        };
    }
    if let Some(l) = a.lever_arm {
        config.pose.lever_arm_m = l;
    }
    if let Some(b) = a.boresight {
        config.pose.boresight_deg = b;
    }
    if a.no_level {
        config.pose.level = false;
    }
    if a.no_estimator {
        config.pose.estimator = false;
    }
    if a.no_crop {
        config.stage.retain(|s| !matches!(s, StageConfig::Crop(_)));
    }
    if a.raw_intensity {
        config.output.intensity = fusion::writer::IntensityScale::Raw;
    }
    if a.no_ground_class {
        config.output.classify_ground = false;
    }
    if a.no_pictures {
        config.output.pictures = false;
    }
    if let Some(n) = a.view_points {
        config.output.view_points = n;
    }
    for f in &a.trajectory_format {
        match f {
            crate::args::PoseFormat::Tum => config.output.tum = true,
            crate::args::PoseFormat::Kitti => config.output.kitti = true,
        }
    }
    if a.min_range.is_some() || a.max_range.is_some() {
        // The flags set the first range stage, or add one at the front.
        let idx = config
            .stage
            .iter()
            .position(|s| matches!(s, StageConfig::Range(_)));
        let mut r = match idx.map(|i| &config.stage[i]) {
            Some(StageConfig::Range(r)) => *r,
            _ => RangeOptions::default(),
        };
        r.min_m = a.min_range.unwrap_or(r.min_m);
        r.max_m = a.max_range.unwrap_or(r.max_m);
        match idx {
            Some(i) => config.stage[i] = StageConfig::Range(r),
            None => config.stage.insert(0, StageConfig::Range(r)),
        }
    }
    // The file's settings were checked as it was read: what fails now came from a flag.
    if let Err(e) = fusion::config::limits::check(&config) {
        let e = e.to_string();
        let flag = FLAGS
            .iter()
            .find(|(key, _)| e.starts_with(key) || e.contains(&format!(".{key}")))
            .map_or("a flag", |(_, flag)| flag);
        anyhow::bail!("{flag}: {e}");
    }
    let mut estimate = a.gnss.estimate_options(a.crs, false)?;
    if a.thesis {
        // olp chose, per second, the source with the best accuracy instead of fusing.
        estimate.fusion = gnss::FusionMode::Select;
    }
    let mut gnss = a.gnss.clone();
    if gnss.gnss.is_empty() {
        // A ROS recording carries its GNSS topic beside the LiDAR's.
        if lidarfuse::bags::probe(&a.capture.capture).is_none() {
            anyhow::bail!(
                "{}: give the GNSS log with --gnss FILE (only a ROS recording carries its own GNSS topic)",
                a.capture.capture.display()
            );
        }
        gnss.gnss.push(a.capture.capture.clone());
    }
    Ok(Job {
        capture: a.capture.capture.clone(),
        capture_opts: vlp16::Options::try_from(&a.capture)?,
        gnss,
        estimate,
        config,
        output: a.output.clone(),
        // A bar only for a person watching: not with -q, not into a file or pipe.
        progress: crate::progress::shown(a.say),
    })
}
