//! The pipeline's settings: defaults that work without a file, a TOML file sectioned by concern
//! over them (every key optional, unknown keys are errors), and flags over both (in the CLI).
//! [`PipelineConfig::commented_default`] is what `lidarfuse config init` writes.

use serde::{Deserialize, Serialize};

use crate::attitude::ChordOptions;
use crate::level::LevelOptions;
use crate::place::PoseOptions;
pub use crate::place::{AttitudeSource, Motion};
pub use crate::pose::Extrinsics;
use crate::stages::crop::CropOptions;
use crate::stages::density::DensityOptions;
use crate::stages::range::RangeOptions;
use crate::stages::sweeps::SweepOptions;
use crate::stages::StageConfig;

/// The valid range of every number of the config (see the module's own doc in `limits.rs`).
pub mod limits {
    pub use crate::limits::{check, limit_of, shown, Limit, LIMITS};
}
use crate::{Error, Result};

/// Everything `process` needs besides its inputs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PipelineConfig {
    /// Time sync.
    pub time: TimeConfig,
    /// Pose of the LiDAR.
    pub pose: PoseConfig,
    /// The stages, in order (`[[stage]]` tables).
    pub stage: Vec<StageConfig>,
    /// How the work is cut.
    pub run: RunConfig,
    /// What the cloud's records hold.
    pub output: OutputConfig,
}

impl Default for PipelineConfig {
    /// Crop the cart's pushers, keep ranges 0.5-100 m; per-point poses with track attitude,
    /// levelled against the ground.
    fn default() -> Self {
        PipelineConfig {
            time: TimeConfig::default(),
            pose: PoseConfig::default(),
            stage: vec![
                StageConfig::Crop(CropOptions::default()),
                StageConfig::Range(RangeOptions::default()),
            ],
            run: RunConfig::default(),
            output: OutputConfig::default(),
        }
    }
}

/// What the cloud's records hold.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct OutputConfig {
    /// How the sensor's 0..255 reflectivity is stored (default: scaled to 16 bits).
    pub intensity: crate::writer::IntensityScale,
    /// Whether the levelling's ground fit marks ground points class 2 (default true).
    pub classify_ground: bool,
    /// Whether the run draws the cloud's top and side views (default true).
    pub pictures: bool,
    /// About how many points of the cloud, chosen evenly in space, the report page's 3-D view
    /// holds (default 1 000 000, at most 1.5 times it; 0: no 3-D view). Each costs the page
    /// about 10 bytes.
    pub view_points: u32,
    /// Whether the run writes the LiDAR's poses in the TUM format, `<cloud>.poses.tum`
    /// (default false).
    pub tum: bool,
    /// Whether the run writes the LiDAR's poses in the KITTI format, `<cloud>.poses.kitti`,
    /// with their times in `<cloud>.poses.times` (default false).
    pub kitti: bool,
}

impl Default for OutputConfig {
    fn default() -> Self {
        OutputConfig {
            intensity: Default::default(),
            classify_ground: true,
            pictures: true,
            view_points: 1_000_000,
            tum: false,
            kitti: false,
        }
    }
}

/// Time sync settings.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TimeConfig {
    /// Seconds added to every LiDAR time after the capture's own sync (position-packet GPS
    /// time, else capture times), e.g. a known latency (default 0).
    pub lidar_offset_s: f64,
}

/// Pose settings.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PoseConfig {
    /// `per-point` (motion compensation) or `per-sweep` (olp's one pose per sweep).
    pub motion: Motion,
    /// `track` (chords of the track), `velocity` (instantaneous) or `latest-fix` (olp).
    pub attitude: AttitudeSource,
    /// GNSS antenna minus LiDAR origin, vehicle frame (x right, y forward, z up), metres
    /// (default: the thesis cart, 0, 0, 0.3).
    pub lever_arm_m: [f64; 3],
    /// LiDAR against the vehicle: roll, pitch, yaw, degrees (default 0).
    pub boresight_deg: [f64; 3],
    /// Roll and pitch against the ground seen in each sweep (default true).
    pub level: bool,
    /// Every pose from the one estimator (`crate::poses`): each sweep registered against a
    /// local map (LiDAR odometry), solved with the GNSS and the ground (default true). The
    /// caller runs the first pass (`crate::poses::register_sweeps`); the track attitude and
    /// the ground tilt then only seed it. `false` places with the seed itself (the GNSS
    /// trajectory, the track attitude and the ground's tilt), as olp's method and for
    /// comparison.
    pub estimator: bool,
    /// Heading chord, metres of travel (default 8).
    pub heading_baseline_m: f64,
    /// Pitch chord, metres of travel (default 10).
    pub pitch_baseline_m: f64,
}

impl Default for PoseConfig {
    fn default() -> Self {
        let e = Extrinsics::default();
        let c = ChordOptions::default();
        PoseConfig {
            motion: Motion::PerPoint,
            attitude: AttitudeSource::Track,
            lever_arm_m: e.lever_arm_m,
            boresight_deg: e.boresight_deg,
            level: true,
            estimator: true,
            heading_baseline_m: c.heading_baseline_m,
            pitch_baseline_m: c.pitch_baseline_m,
        }
    }
}

/// How the work is cut.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RunConfig {
    /// Sweeps per chunk handed between threads (default 16; any value gives the same output).
    /// `chunk_frames`, its old name, still reads.
    #[serde(alias = "chunk_frames")]
    pub chunk_sweeps: usize,
}

impl Default for RunConfig {
    fn default() -> Self {
        RunConfig { chunk_sweeps: 16 }
    }
}

impl PipelineConfig {
    /// olp's whole method, for comparison on one input: the first sweep of each second, the
    /// 2 m column cropped, the latest fix at or before the sweep with heading and pitch from
    /// the fix before, one pose per sweep, no levelling, and 500 points within 3 m. (olp also
    /// chose the best source per second instead of fusing: the caller sets that on the GNSS
    /// estimate.)
    pub fn thesis() -> PipelineConfig {
        PipelineConfig {
            time: TimeConfig::default(),
            pose: PoseConfig {
                motion: Motion::PerSweep,
                attitude: AttitudeSource::LatestFix,
                level: false,
                estimator: false,
                ..Default::default()
            },
            stage: vec![
                StageConfig::Sweeps(SweepOptions { every_s: 1.0 }),
                StageConfig::Crop(CropOptions::default()),
                StageConfig::Density(DensityOptions::default()),
            ],
            run: RunConfig::default(),
            output: OutputConfig::default(),
        }
    }

    /// Reads a TOML file over the defaults. Errors name the file, line and key; a number that
    /// is not finite (TOML has `nan` and `inf`) is an error naming its key.
    ///
    /// ```
    /// let c = lidarfuse_fusion::PipelineConfig::from_toml("[pose]\nmotion = \"per-sweep\"\n", "x.toml".as_ref()).unwrap();
    /// assert_eq!(c.pose.motion, lidarfuse_fusion::config::Motion::PerSweep);
    /// // The old name still reads.
    /// let old = lidarfuse_fusion::PipelineConfig::from_toml("[pose]\nmotion = \"per-frame\"\n", "x.toml".as_ref()).unwrap();
    /// assert_eq!(old.pose.motion, lidarfuse_fusion::config::Motion::PerSweep);
    /// let old = lidarfuse_fusion::PipelineConfig::from_toml("[run]\nchunk_frames = 3\n", "x.toml".as_ref()).unwrap();
    /// assert_eq!(old.run.chunk_sweeps, 3);
    /// assert_eq!(c.stage.len(), 2, "stages not given keep the defaults");
    /// assert!(lidarfuse_fusion::PipelineConfig::from_toml("[pose]\nmotoin = 1\n", "x.toml".as_ref()).is_err());
    /// let e = lidarfuse_fusion::PipelineConfig::from_toml("[pose]\nlever_arm_m = [0.0, nan, 0.3]\n", "x.toml".as_ref());
    /// assert!(e.unwrap_err().to_string().contains("pose.lever_arm_m[1]"));
    /// ```
    pub fn from_toml(text: &str, path: &std::path::Path) -> Result<PipelineConfig> {
        let error = |message: String| Error::Config {
            message: format!("{}: {message}", path.display()),
        };
        let config = toml::from_str(text).map_err(|e| error(toml_error(text, &e)))?;
        let table: toml::Table = toml::from_str(text).map_err(|e| error(toml_error(text, &e)))?;
        if let Some(key) = non_finite(&toml::Value::Table(table), String::new()) {
            return Err(error(format!("{key} is not a finite number")));
        }
        crate::limits::check(&config).map_err(|e| error(e.to_string()))?;
        Ok(config)
    }

    /// The pose settings as `PoseOptions`.
    pub fn pose_options(&self) -> PoseOptions {
        let p = &self.pose;
        PoseOptions {
            extrinsics: Extrinsics {
                lever_arm_m: p.lever_arm_m,
                boresight_deg: p.boresight_deg,
            },
            motion: p.motion,
            attitude: p.attitude,
            chords: ChordOptions {
                heading_baseline_m: p.heading_baseline_m,
                pitch_baseline_m: p.pitch_baseline_m,
            },
            level: p.level.then(LevelOptions::default),
        }
    }

    /// The TOML of the defaults, every key with its doc: what `lidarfuse config init` writes.
    /// It parses back to [`PipelineConfig::default`] (tested).
    pub fn commented_default() -> String {
        #[derive(Deserialize)]
        struct Example {
            stage: Vec<StageConfig>,
        }
        let defaults = PipelineConfig::default().stage;
        let (mut on, mut off) = (String::new(), String::new());
        for example in StageConfig::EXAMPLES {
            let parsed = toml::from_str::<Example>(example).map(|e| e.stage);
            if parsed.is_ok_and(|s| s.iter().all(|s| defaults.contains(s))) {
                on.push_str(example);
                on.push('\n');
                continue;
            }
            off.push_str("#\n");
            for line in example.lines() {
                let table = !line.starts_with('#');
                off.push_str(if table { "#   " } else { "" });
                off.push_str(line);
                off.push('\n');
            }
        }
        format!("{DEFAULT_TOML}{on}# More stages, off by default:\n{off}")
    }
}

/// Characters of an offending line an error shows, at most.
const EXCERPT_CHARS: usize = 200;

/// A TOML error in one line: where (line and column, from 1), what, and the offending line
/// cut to [`EXCERPT_CHARS`] about the column (the parser's own text echoes the whole line,
/// megabytes for one long line, and its nesting).
fn toml_error(text: &str, e: &toml::de::Error) -> String {
    let what = e.message().lines().next().unwrap_or("invalid TOML").trim();
    let Some(span) = e.span() else {
        return what.to_string();
    };
    let mut at = span.start.min(text.len());
    while !text.is_char_boundary(at) {
        at -= 1;
    }
    let line_start = text[..at].rfind('\n').map_or(0, |i| i + 1);
    let line_end = text[at..].find('\n').map_or(text.len(), |i| at + i);
    let line_no = text[..at].matches('\n').count() + 1;
    let column = text[line_start..at].chars().count() + 1;
    let line: Vec<char> = text[line_start..line_end].chars().collect();
    let from = (column - 1).saturating_sub(EXCERPT_CHARS / 2);
    let to = (from + EXCERPT_CHARS).min(line.len());
    let from = to.saturating_sub(EXCERPT_CHARS).min(from);
    let excerpt: String = line[from..to].iter().collect();
    let (pre, post) = (
        if from > 0 { "..." } else { "" },
        if to < line.len() { "..." } else { "" },
    );
    let what: String = what.chars().take(EXCERPT_CHARS).collect();
    format!(
        "line {line_no}, column {column}: {what}: `{pre}{}{post}`",
        excerpt.trim_end()
    )
}

/// The key (`pose.lever_arm_m[1]`) of the first number in `v` that is not finite, if any.
fn non_finite(v: &toml::Value, key: String) -> Option<String> {
    match v {
        toml::Value::Float(x) if !x.is_finite() => Some(key),
        toml::Value::Table(t) => t.iter().find_map(|(k, v)| {
            let key = if key.is_empty() {
                k.clone()
            } else {
                format!("{key}.{k}")
            };
            non_finite(v, key)
        }),
        toml::Value::Array(a) => a
            .iter()
            .enumerate()
            .find_map(|(i, v)| non_finite(v, format!("{key}[{i}]"))),
        _ => None,
    }
}

/// The start of [`PipelineConfig::commented_default`]; each stage's entry follows
/// ([`crate::stages::StageOptions::EXAMPLE`]).
const DEFAULT_TOML: &str = r#"# lidarfuse process configuration. Every key is optional: a key left out keeps the default
# shown here. Flags given to `lidarfuse process` override this file.

[time]
# Seconds added to every LiDAR time after the capture's own sync (position-packet GPS time,
# else capture times), e.g. a known latency.
lidar_offset_s = 0.0

[pose]
# per-point (every point at the pose of its firing time) or per-sweep (olp: one pose per sweep).
motion = "per-point"
# Heading and pitch: track (chords of the track, low noise), velocity (instantaneous) or
# latest-fix (olp: the fix at or before the sweep, heading from the fix before).
attitude = "track"
# GNSS antenna minus LiDAR origin, vehicle frame (x right, y forward, z up), metres.
lever_arm_m = [0.0, 0.0, 0.3]
# LiDAR against the vehicle: roll, pitch, yaw, degrees.
boresight_deg = [0.0, 0.0, 0.0]
# Roll and pitch against the ground seen in each sweep (one antenna cannot see them).
level = true
# Every pose from one estimator: each sweep registered against a local map of the sweeps
# before it (LiDAR odometry, 6 degrees of freedom), solved together with the GNSS and the
# ground (false: the GNSS trajectory, the track attitude and the ground's tilt alone).
estimator = true
# Chords of the track attitude, metres of travel.
heading_baseline_m = 8.0
pitch_baseline_m = 10.0

[run]
# Sweeps per chunk handed between threads (any value gives the same output).
chunk_sweeps = 16

[output]
# LAS intensity: full16 (the sensor's 0..255 times 257, as LAS 1.4 asks) or raw (0..255).
intensity = "full16"
# Mark the ground the levelling fits around the vehicle as class 2 (ground).
classify_ground = true
# Draw the cloud's top and side views (<cloud>.png and the report page).
pictures = true
# About how many points, chosen evenly in space, the report page's 3-D view holds (0: none).
view_points = 1000000
# The LiDAR's poses for SLAM tools (evo): <cloud>.poses.tum (TUM: time, position,
# quaternion) and <cloud>.poses.kitti (KITTI: [R | t] rows) with <cloud>.poses.times.
tum = false
kitti = false

# The stages, in order. Sensor-frame stages (crop, range, intensity, time-window, sweeps)
# come before cloud stages (voxel, density, outliers). Giving any [[stage]] replaces the
# whole default list.

"#;

#[cfg(test)]
mod tests {
    use super::*;

    /// A TOML error is one short line naming the line and column, however long the
    /// offending line (20 MB here) or deep its nesting: the parser's own text echoed it all.
    #[test]
    fn toml_errors_are_short() {
        let long = format!(
            "[pose]\nlever_arm_m = [0.0, 0.0, 0.3]\nlevel = {}x\n",
            "1".repeat(20_000_000)
        );
        let deep = format!("[pose]\nlever_arm_m = {}\n", "[".repeat(100_000));
        let cut = format!("[run]\nchunk_sweeps = 16 {}é\n", "é".repeat(300));
        for (text, line) in [(long, 3), (deep, 2), (cut, 2)] {
            let e = PipelineConfig::from_toml(&text, "x.toml".as_ref())
                .unwrap_err()
                .to_string();
            assert!(
                e.len() < 600 && !e.contains('\n'),
                "{} bytes: {}",
                e.len(),
                &e[..e.len().min(800)]
            );
            assert!(
                e.starts_with(&format!("x.toml: line {line}, column ")),
                "{e}"
            );
        }
    }

    /// The file `config init` writes is the defaults, and its commented stages parse too.
    #[test]
    fn commented_default_is_the_default() {
        let text = PipelineConfig::commented_default();
        let c = PipelineConfig::from_toml(&text, "init.toml".as_ref()).unwrap();
        assert_eq!(c, PipelineConfig::default());
        let uncommented: String = text
            .lines()
            .map(|l| l.strip_prefix("#   ").unwrap_or(l))
            .collect::<Vec<_>>()
            .join("\n");
        let all = PipelineConfig::from_toml(&uncommented, "all.toml".as_ref()).unwrap();
        assert_eq!(all.stage.len(), 8);
        for s in &all.stage {
            assert!(
                s.build(&crate::stages::Anchor::at([0.0; 3])).is_ok(),
                "{s:?}"
            );
        }
    }

    /// A misspelt key is an error naming the file and the line.
    #[test]
    fn unknown_keys_are_errors() {
        let e = PipelineConfig::from_toml(
            "[pose]\nlevel = true\nlever_arm = [0, 0, 1]\n",
            "my.toml".as_ref(),
        )
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("my.toml") && e.contains("line 3") && e.contains("lever_arm"),
            "{e}"
        );
        let e = PipelineConfig::from_toml(
            "[[stage]]\nkind = \"crop\"\nx = [0, 1]\n",
            "my.toml".as_ref(),
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("x"), "{e}");
    }
}
