//! The report page's 3-D view: its controls, the cloud's subsample ([`crate::subsample`]),
//! what colours it (the trajectory, each second's RTK state and grade) and the script that
//! draws it, as one section of the page.

use std::fmt::Write as _;

use base64::Engine as _;
use gnss::{RtkState, RtkStates};
use timebase::GpsTime;

use crate::subsample::CloudSample;
use crate::verdict::Verdict;

/// The script that draws the view: `assets/view3d/view3d.js` bundled with three.js and its
/// licence by `scripts/bundle-view3d`.
const BUNDLE: &str = include_str!("../assets/view3d/view3d.bundle.js");

/// What the view colours by besides the points: the trajectory, each second's RTK state and
/// grade, and the CRS's name.
pub(crate) struct Context<'a> {
    /// The trajectory's positions, CRS metres, with their states.
    pub track: &'a [([f64; 3], RtkState)],
    /// The fixes' states over time.
    pub states: &'a RtkStates,
    /// The verdict, by second.
    pub verdict: &'a Verdict,
    /// The output CRS's name.
    pub crs: &'a str,
    /// The page's colour of each RTK state, in [`RtkState::ALL`]'s order (RGB 0..255).
    pub state_rgb: [[u8; 3]; 4],
}

/// The grades' names and colours (survey grade, not, no verdict for that second).
const GRADES: [(&str, [u8; 3]); 3] = [
    ("survey grade", [26, 127, 55]),
    ("not survey grade", [207, 34, 46]),
    ("no verdict", [128, 128, 128]),
];

/// The page's 3-D section: the controls, the canvas, the sample (base64 of
/// [`CloudSample::payload`]), what colours it (JSON) and the script.
pub(crate) fn section(sample: &CloudSample, c: &Context<'_>) -> String {
    let first = sample.gps_s.iter().copied().fold(f64::INFINITY, f64::min);
    let last = sample
        .gps_s
        .iter()
        .copied()
        .fold(f64::NEG_INFINITY, f64::max);
    let (first_s, last_s) = if sample.is_empty() {
        (0, -1)
    } else {
        (
            first.floor() as i64,
            last.floor().min(first.floor() + 65_534.0) as i64,
        )
    };
    let index = |s: RtkState| RtkState::ALL.iter().position(|x| *x == s).unwrap_or(3);
    let (mut rtk, mut grade) = (Vec::new(), Vec::new());
    for s in first_s..=last_s {
        let middle = GpsTime::from_nanos(s * 1_000_000_000 + 500_000_000);
        rtk.push(index(c.states.at(middle)));
        grade.push(match c.verdict.second_of(middle) {
            Some(v) if v.not.is_none() => 0,
            Some(_) => 1,
            None => 2,
        });
    }
    let named = |name: &str, rgb: [u8; 3]| serde_json::json!({ "name": name, "rgb": rgb });
    let meta = serde_json::json!({
        "count": sample.len(),
        "offset_m": sample.offset_m,
        "cell_m": sample.cell_m,
        "crs": c.crs,
        "ramp": crate::render::RAMP_STOPS,
        "states": RtkState::ALL.iter().zip(c.state_rgb).map(|(s, rgb)| named(s.name(), rgb)).collect::<Vec<_>>(),
        "grades": GRADES.iter().map(|(n, rgb)| named(n, *rgb)).collect::<Vec<_>>(),
        "seconds": { "first_s": first_s, "rtk": rtk, "grade": grade },
        "track": c.track.iter().map(|(p, s)| serde_json::json!([p[0], p[1], p[2], index(*s)])).collect::<Vec<_>>(),
    });
    // "</" inside a script element would end it; JSON may write it as "<\/".
    let meta = meta.to_string().replace("</", "<\\/");
    let mut h = String::new();
    let _ = write!(
        h,
        "<h2>3-D view</h2>\n<p>{n} points of the cloud, at most one in each {cell:.2} m cube, and the trajectory by RTK state. Drag to orbit, right-drag to pan, wheel to zoom; click two points to measure between them (CRS metres, as the file holds them).</p>\n<div id=\"view3d\" data-state=\"loading\"><div class=\"controls\"><label>colour by <select><option value=\"height\">height</option><option value=\"intensity\">intensity</option><option value=\"rtk\">RTK state</option><option value=\"grade\">verdict</option></select></label> <label>point size <input type=\"range\" min=\"1\" max=\"6\" value=\"2\"></label> <button class=\"home\">reset view</button> <button class=\"plan\">from above</button></div>\n<canvas></canvas>\n<div class=\"legend\"></div>\n<output>click a point to measure from it</output></div>\n<script type=\"application/json\" id=\"view3d-meta\">{meta}</script>\n<script type=\"application/octet-stream\" id=\"view3d-data\">{data}</script>\n<script>{BUNDLE}</script>\n",
        n = sample.len(),
        cell = sample.cell_m,
        data = base64::engine::general_purpose::STANDARD.encode(sample.payload(first_s)),
    );
    h
}

/// The section's style.
pub(crate) const STYLE: &str = "#view3d canvas{width:100%;height:600px;display:block;background:#101418;cursor:crosshair}#view3d .controls{margin:.3em 0}#view3d .legend span{margin-right:1em;display:inline-block}#view3d .legend i{display:inline-block;width:12px;height:12px;margin-right:4px;vertical-align:middle}#view3d .ramp b{font-weight:normal;vertical-align:middle}#view3d .ramp .bar{display:inline-block;width:200px;height:12px;margin:0 6px}#view3d output{display:block;font-family:monospace;margin:.3em 0}";
#[cfg(test)]
mod tests {
    use super::*;

    /// The script is whole inside the page: nothing in the bundle ends its element early.
    #[test]
    fn the_bundle_fits_in_a_script_element() {
        assert!(!BUNDLE.to_ascii_lowercase().contains("</script"));
        assert!(BUNDLE.contains("three.js authors"), "three.js's licence");
    }
}
