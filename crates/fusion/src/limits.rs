//! The valid range of every number in a [`crate::PipelineConfig`], in one table: a value outside it is
//! nonsense for any rig or drive (a chord of 0 m, a boresight of 1e20 degrees, a billion
//! neighbours), so it is refused before any work, naming the key, the value and the range,
//! whether it came from a config file or a flag. The bounds are what the quantity can be,
//! not what suits one drive.

use crate::{Error, Result};

/// One key's range, inclusive, in its unit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limit {
    /// The key as in the config file; `stage.KIND.FIELD` for a stage's (each element of an
    /// array is held to it).
    pub key: &'static str,
    /// Lowest valid value.
    pub low: f64,
    /// Highest valid value.
    pub high: f64,
    /// The unit the key is in.
    pub unit: &'static str,
}

const fn limit(key: &'static str, low: f64, high: f64, unit: &'static str) -> Limit {
    Limit {
        key,
        low,
        high,
        unit,
    }
}

/// Every numeric key of the config and its range.
pub const LIMITS: &[Limit] = &[
    // A day: beyond it the capture is of another day (give its start time instead).
    limit("time.lidar_offset_s", -86_400.0, 86_400.0, "s"),
    // A vehicle's antenna is metres from its LiDAR, not hundreds.
    limit("pose.lever_arm_m", -100.0, 100.0, "m"),
    limit("pose.boresight_deg", -360.0, 360.0, "degrees"),
    // A chord needs travel to have a direction; beyond a kilometre it is no local attitude.
    limit("pose.heading_baseline_m", 0.5, 1000.0, "m"),
    limit("pose.pitch_baseline_m", 0.5, 1000.0, "m"),
    limit("run.chunk_sweeps", 1.0, 10_000.0, "sweeps"),
    // Beyond ten million the page (12 bytes a point) outgrows what a browser opens.
    limit("output.view_points", 0.0, 10_000_000.0, "points"),
    limit("stage.crop.x_m", -1000.0, 1000.0, "m"),
    limit("stage.crop.y_m", -1000.0, 1000.0, "m"),
    limit("stage.crop.z_m", -1000.0, 1000.0, "m"),
    limit("stage.range.min_m", 0.0, 1000.0, "m"),
    limit("stage.range.max_m", 0.0, 1000.0, "m"),
    limit("stage.intensity.min", 0.0, 255.0, "(sensor units)"),
    limit("stage.intensity.max", 0.0, 255.0, "(sensor units)"),
    limit("stage.sweeps.every_s", 0.001, 86_400.0, "s"),
    limit("stage.voxel.size_m", 0.001, 100.0, "m"),
    limit("stage.voxel.forget_beyond_m", 1.0, 100_000.0, "m"),
    limit("stage.density.radius_m", 0.001, 100.0, "m"),
    limit("stage.density.max_points", 1.0, 1_000_000.0, "points"),
    limit("stage.density.min_spacing_m", 0.0, 100.0, "m"),
    limit("stage.density.forget_beyond_m", 1.0, 100_000.0, "m"),
    limit("stage.outliers.neighbours", 1.0, 1000.0, "points"),
    limit(
        "stage.outliers.std_ratio",
        0.01,
        100.0,
        "standard deviations",
    ),
    limit("stage.outliers.window_s", 1.0, 3600.0, "s"),
];

/// A number as an error shows it: plain where it is short, else in exponent form (`1e300`,
/// not three hundred digits).
pub fn shown(v: f64) -> String {
    if v != 0.0 && !(1e-3..1e7).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// The limit of `key`, if it has one.
pub fn limit_of(key: &str) -> Option<&'static Limit> {
    LIMITS.iter().find(|l| l.key == key)
}

/// Checks every number of `config` against [`LIMITS`]: the first outside its range (or one
/// without a range, which is a defect of this table) is an [`Error::Config`] naming the key
/// (`pose.lever_arm_m[1]`, `stage[2].outliers.neighbours`), the value and the range.
///
/// ```
/// let mut c = lidarfuse_fusion::PipelineConfig::default();
/// assert!(lidarfuse_fusion::config::limits::check(&c).is_ok());
/// c.pose.heading_baseline_m = 0.0;
/// let e = lidarfuse_fusion::config::limits::check(&c).unwrap_err().to_string();
/// assert_eq!(e, "pose.heading_baseline_m = 0 is out of its range, 0.5 to 1000 m");
/// ```
pub fn check(config: &impl serde::Serialize) -> Result<()> {
    let value = toml::Value::try_from(config).map_err(|e| Error::Config {
        message: format!("the settings do not serialise: {e}"),
    })?;
    let mut numbers = Vec::new();
    numbers_of(&value, "", "", &mut numbers);
    for (shown, key, x) in numbers {
        let Some(l) = limit_of(&key) else {
            return Err(Error::Config {
                message: format!(
                    "{shown} = {} has no valid range (a defect: tell us)",
                    self::shown(x)
                ),
            });
        };
        if !(l.low..=l.high).contains(&x) {
            return Err(Error::Config {
                message: format!(
                    "{shown} = {} is out of its range, {} to {} {}",
                    self::shown(x),
                    self::shown(l.low),
                    self::shown(l.high),
                    l.unit
                ),
            });
        }
    }
    Ok(())
}

/// Every number under `v`: the key as shown (with indices), the key of its limit, the value.
fn numbers_of(v: &toml::Value, shown: &str, key: &str, out: &mut Vec<(String, String, f64)>) {
    let join = |a: &str, b: &str| {
        if a.is_empty() {
            b.to_string()
        } else {
            format!("{a}.{b}")
        }
    };
    match v {
        toml::Value::Integer(i) => out.push((shown.into(), key.into(), *i as f64)),
        toml::Value::Float(x) => out.push((shown.into(), key.into(), *x)),
        toml::Value::Table(t) => {
            for (k, v) in t {
                numbers_of(v, &join(shown, k), &join(key, k), out);
            }
        }
        toml::Value::Array(a) if key == "stage" => {
            for (i, s) in a.iter().enumerate() {
                let kind = s.get("kind").and_then(|k| k.as_str()).unwrap_or("?");
                let Some(t) = s.as_table() else { continue };
                for (k, v) in t {
                    let shown = format!("{shown}[{i}].{kind}.{k}");
                    numbers_of(v, &shown, &format!("stage.{kind}.{k}"), out);
                }
            }
        }
        toml::Value::Array(a) => {
            for (i, v) in a.iter().enumerate() {
                numbers_of(v, &format!("{shown}[{i}]"), key, out);
            }
        }
        _ => {}
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::PipelineConfig;

    /// Every number of a config with every stage has a range, and each key of the table
    /// is refused just outside its range and taken at its ends, from a config file, with an
    /// error naming the file, the key, the value and the range.
    #[test]
    fn every_key_has_a_range_and_is_held_to_it() {
        let all: String = PipelineConfig::commented_default()
            .lines()
            .map(|l| l.strip_prefix("#   ").unwrap_or(l))
            .collect::<Vec<_>>()
            .join("\n");
        let mut config = PipelineConfig::from_toml(&all, "all.toml".as_ref()).unwrap();
        for s in &mut config.stage {
            if let crate::stages::StageConfig::Crop(c) = s {
                c.z_m = Some([-2.0, 3.0]);
            }
        }
        check(&config).unwrap();
        let mut numbers = Vec::new();
        numbers_of(
            &toml::Value::try_from(&config).unwrap(),
            "",
            "",
            &mut numbers,
        );
        for l in LIMITS {
            assert!(
                numbers.iter().any(|(_, key, _)| key == l.key),
                "{} is in the table but not in the config",
                l.key
            );
        }
        for l in LIMITS {
            let (shown, _, _) = numbers.iter().find(|(_, key, _)| key == l.key).unwrap();
            let integer = matches!(
                l.key,
                "run.chunk_sweeps"
                    | "output.view_points"
                    | "stage.intensity.min"
                    | "stage.intensity.max"
                    | "stage.density.max_points"
                    | "stage.outliers.neighbours"
                    | "stage.outliers.window_s"
            );
            let step = if integer {
                1.0
            } else {
                (l.high - l.low) * 1e-3
            };
            for (x, ok) in [
                (l.low, true),
                (l.high, true),
                (l.low - step, false),
                (l.high + step, false),
            ] {
                let mut v = toml::Value::try_from(&config).unwrap();
                set(&mut v, shown, x, integer);
                let text = toml::to_string(&v).unwrap();
                let got = PipelineConfig::from_toml(&text, "k.toml".as_ref());
                if integer && x < 0.0 || (l.key.starts_with("stage.intensity") && x > 255.0) {
                    // Out of the type's own range: the parser refuses it.
                    assert!(got.is_err(), "{shown} = {x}");
                    continue;
                }
                match (got, ok) {
                    (Ok(_), true) => {}
                    (Err(e), false) => {
                        let e = e.to_string();
                        assert!(
                            e.starts_with(&format!("k.toml: {shown} = ")) && e.contains(l.unit),
                            "{e}"
                        );
                    }
                    (got, _) => panic!("{shown} = {x}: {got:?}"),
                }
            }
        }
    }

    /// Sets the number at `shown` (`a.b[1]`, `stage[2].kind.field`) in `v`.
    fn set(v: &mut toml::Value, shown: &str, x: f64, integer: bool) {
        let mut at = v;
        let parts: Vec<&str> = shown.split('.').collect();
        let mut i = 0;
        while i < parts.len() {
            let p = parts[i];
            let (name, index) = match p.split_once('[') {
                Some((n, rest)) => (
                    n,
                    Some(rest.trim_end_matches(']').parse::<usize>().unwrap()),
                ),
                None => (p, None),
            };
            at = at.get_mut(name).unwrap();
            if let Some(k) = index {
                at = at.get_mut(k).unwrap();
                if name == "stage" {
                    i += 1; // the kind, not a key
                }
            }
            i += 1;
        }
        *at = if integer {
            toml::Value::Integer(x as i64)
        } else {
            toml::Value::Float(x)
        };
    }
}
