//! `<cloud>.report.html`: one self-contained page a person reads after a run (no network): the
//! verdict, the figures, the top and side views (PNG, inline), the 3-D view (`crate::view3d`:
//! the page's one script), the trajectory coloured by RTK state and its sigma over time
//! (hand-laid SVG), the stage table and the warnings.

use std::fmt::Write;

use gnss::{RtkState, RtkStates, Sample};

use crate::pipeline::StageReport;
use crate::verdict::{Share, Verdict, SURVEY_GRADE_M};

/// What the page shows.
pub(crate) struct Page<'a> {
    /// The cloud's file name.
    pub title: &'a str,
    /// The verdict.
    pub verdict: &'a Verdict,
    /// Figures as (name, value) rows.
    pub figures: Vec<(String, String)>,
    /// The trajectory's samples (CRS metres) and the fixes' states.
    pub samples: &'a [Sample],
    /// See `samples`.
    pub states: &'a RtkStates,
    /// PNG bytes of the top and side views.
    pub top_png: &'a [u8],
    /// See `top_png`.
    pub side_png: &'a [u8],
    /// The 3-D view's sample and what colours it, if the run took one.
    pub view3d: Option<(
        &'a crate::subsample::CloudSample,
        crate::view3d::Context<'a>,
    )>,
    /// The pipeline's stages.
    pub stages: &'a [StageReport],
    /// Warnings, one line each.
    pub warnings: Vec<String>,
}

/// Text safe inside HTML.
fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The colour of an RTK state on the page: the PNG's colours, but fixed green instead of
/// white, to show on a white page.
pub(crate) fn state_rgb(s: RtkState) -> [u8; 3] {
    match s {
        RtkState::Fixed => [0x1a, 0x7f, 0x37],
        RtkState::Float => [0xe0, 0x8a, 0x00],
        RtkState::Single => [0xc0, 0x00, 0xc0],
        RtkState::None => [0xd0, 0x00, 0x00],
    }
}

/// [`state_rgb`] as CSS.
fn css(s: RtkState) -> String {
    let [r, g, b] = state_rgb(s);
    format!("#{r:02x}{g:02x}{b:02x}")
}

/// The verdict banner's colour: green for a cloud all or nearly all survey grade (95 %) with
/// none of it doubted by the run's own evidence against the cloud (a rejected fix, a doubled
/// surface, passes that disagree); red for one under half survey grade; amber otherwise.
fn banner(v: &Verdict) -> &'static str {
    use crate::verdict::Reason;
    let evidence = [Reason::RejectedFix, Reason::Misaligned, Reason::Revisit]
        .iter()
        .any(|r| v.doubted.get(r).is_some_and(|s| s.points > 0));
    match v.survey_grade.share {
        s if s < 0.5 => "#cf222e",
        s if s >= 0.95 && !evidence => "#1a7f37",
        _ => "#b08800",
    }
}

/// The page as HTML.
pub(crate) fn html(p: &Page<'_>) -> String {
    let mut h = String::new();
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{t} - lidarfuse report</title>\n<style>body{{font-family:sans-serif;margin:2em;max-width:1100px;color:#222}}table{{border-collapse:collapse}}td,th{{border:1px solid #ccc;padding:2px 8px;text-align:right}}th{{background:#eee}}td:first-child,th:first-child{{text-align:left}}.verdict{{font-size:1.2em;padding:.6em;background:#f4f4f4;border-left:6px solid {banner}}}img{{max-width:100%;image-rendering:pixelated}}svg{{background:#fff;border:1px solid #ccc}}{view3d}</style></head><body>\n<h1>{t}</h1>\n<p class=\"verdict\" id=\"verdict\">{v}</p>\n",
        t = esc(p.title),
        v = esc(&p.verdict.summary),
        banner = banner(p.verdict),
        view3d = crate::view3d::STYLE
    );
    h.push_str("<h2>Figures</h2>\n<table id=\"figures\">\n");
    for (k, v) in &p.figures {
        row(&mut h, &[&esc(k), &esc(v)]);
    }
    h.push_str("</table>\n<h2>Points by RTK state and point sigma</h2>\n");
    let states = p.verdict.by_rtk_state.iter().map(|(s, share)| {
        (
            format!("<span style=\"color:{}\">{}</span>", css(*s), s.name()),
            share,
        )
    });
    shares_table(&mut h, "RTK state", states);
    h.push_str("<br>");
    let bands = p
        .verdict
        .by_sigma_band
        .iter()
        .map(|(b, share)| (esc(b), share));
    shares_table(&mut h, "point sigma (off the surface)", bands);
    if !p.verdict.spans.is_empty() {
        h.push_str("<h3>Spans not survey grade</h3>\n<table id=\"spans\"><tr><th>from (UTC)</th><th>to (UTC)</th><th>s</th><th>why</th><th>max sigma (m)</th><th>points</th><th>states</th></tr>\n");
        for s in &p.verdict.spans {
            let states: Vec<&str> = s.states.iter().map(|s| s.name()).collect();
            let why: Vec<&str> = s.reasons.iter().map(|r| r.words()).collect();
            let why = esc(&why.join(", "));
            let max_sigma = format!("{:.3}", s.max_sigma_m);
            let (start, end) = (esc(&s.start_utc), esc(&s.end_utc));
            row(
                &mut h,
                &[
                    &start,
                    &end,
                    &s.seconds,
                    &why,
                    &max_sigma,
                    &s.points,
                    &states.join(", "),
                ],
            );
        }
        h.push_str("</table>\n");
    }
    let _ = write!(
        h,
        "<h2>Top view</h2>\n<p>Height coloured (blue low, red high); the track by RTK state: white fixed, orange float, magenta single, red none.</p>\n<img id=\"top\" alt=\"top view\" src=\"data:image/png;base64,{}\">\n",
        base64(p.top_png)
    );
    if let Some((sample, context)) = &p.view3d {
        h.push_str(&crate::view3d::section(sample, context));
    }
    h.push_str("<h2>Trajectory</h2>\n");
    h.push_str(&track_svg(p.samples, p.states));
    h.push_str("<h2>Sigma over time: the trajectory's (black) and a point's (blue)</h2>\n");
    h.push_str(&sigma_svg(p.samples, p.states, &p.verdict.seconds));
    let _ = write!(
        h,
        "<h2>Side view</h2>\n<p>From the south, height coloured.</p>\n<img id=\"side\" alt=\"side view\" src=\"data:image/png;base64,{}\">\n",
        base64(p.side_png)
    );
    h.push_str("<h2>Stages</h2>\n<table id=\"stages\"><tr><th>stage</th><th>points</th><th>in</th><th>out</th><th>marked</th><th>s</th></tr>\n");
    for s in p.stages {
        let seconds = format!("{:.2}", s.seconds);
        let (name, frame) = (esc(&s.name), esc(&s.frame));
        row(
            &mut h,
            &[
                &name,
                &frame,
                &s.points_in,
                &s.points_out,
                &s.marked,
                &seconds,
            ],
        );
    }
    h.push_str("</table>\n<h2>Warnings</h2>\n<ul id=\"warnings\">\n");
    if p.warnings.is_empty() {
        h.push_str("<li>none</li>\n");
    }
    for w in &p.warnings {
        let _ = writeln!(h, "<li>{}</li>", esc(w));
    }
    h.push_str("</ul>\n</body></html>\n");
    h
}

/// A table of points and their share of the cloud, one row per (label as HTML, share).
fn shares_table<'a>(h: &mut String, what: &str, rows: impl Iterator<Item = (String, &'a Share)>) {
    let _ = writeln!(
        h,
        "<table><tr><th>{what}</th><th>points</th><th>share</th></tr>"
    );
    for (label, share) in rows {
        let percent = format!("{:.1} %", share.share * 100.0);
        row(h, &[&label, &share.points, &percent]);
    }
    h.push_str("</table>\n");
}

/// One table row of `cells`, each HTML already (text escaped).
fn row(h: &mut String, cells: &[&dyn std::fmt::Display]) {
    h.push_str("<tr>");
    for c in cells {
        let _ = write!(h, "<td>{c}</td>");
    }
    h.push_str("</tr>\n");
}

/// Standard base64 of `b` (the `base64` crate).
fn base64(b: &[u8]) -> String {
    use base64::Engine;
    base64::engine::general_purpose::STANDARD.encode(b)
}

/// Plot size, pixels.
const W: f64 = 1000.0;
const H: f64 = 420.0;
const PAD: f64 = 50.0;

/// The track in plan (x right, y up, equal scale), one segment per sample pair in the state of
/// its start.
fn track_svg(samples: &[Sample], states: &RtkStates) -> String {
    let mut s = format!(
        "<svg id=\"track\" xmlns=\"http://www.w3.org/2000/svg\" width=\"{W}\" height=\"{H}\" viewBox=\"0 0 {W} {H}\">\n"
    );
    if samples.len() >= 2 {
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for p in samples {
            for k in 0..2 {
                lo[k] = lo[k].min(p.position_m[k]);
                hi[k] = hi[k].max(p.position_m[k]);
            }
        }
        let scale = ((W - 2.0 * PAD) / (hi[0] - lo[0]).max(1e-3))
            .min((H - 2.0 * PAD) / (hi[1] - lo[1]).max(1e-3));
        let at = |p: &Sample| {
            (
                PAD + (p.position_m[0] - lo[0]) * scale,
                H - PAD - (p.position_m[1] - lo[1]) * scale,
            )
        };
        for pair in samples.windows(2) {
            let ((x0, y0), (x1, y1)) = (at(&pair[0]), at(&pair[1]));
            let c = css(states.at(pair[0].time));
            let _ = writeln!(
                s,
                "<line x1=\"{x0:.1}\" y1=\"{y0:.1}\" x2=\"{x1:.1}\" y2=\"{y1:.1}\" stroke=\"{c}\" stroke-width=\"3\"/>"
            );
        }
        let bar = 10f64.powf((100.0 / scale).log10().floor());
        let _ = writeln!(
            s,
            "<line x1=\"{PAD}\" y1=\"{y}\" x2=\"{x2:.1}\" y2=\"{y}\" stroke=\"#222\" stroke-width=\"2\"/><text x=\"{PAD}\" y=\"{ty}\" font-size=\"12\">{bar} m</text>",
            y = H - 15.0,
            x2 = PAD + bar * scale,
            ty = H - 20.0
        );
        // Where the plot is: its corners in the CRS, and grid north up.
        let _ = writeln!(
            s,
            "<text id=\"track-extent\" x=\"{PAD}\" y=\"{y}\" font-size=\"11\">x {:.1} to {:.1} m, y {:.1} to {:.1} m (CRS)</text>",
            lo[0],
            hi[0],
            lo[1],
            hi[1],
            y = H - 3.0
        );
        let _ = writeln!(
            s,
            "<path id=\"north\" d=\"M{x},{PAD} l-6,14 h12 z\" fill=\"#222\"/><text x=\"{tx}\" y=\"{ty}\" font-size=\"12\">N</text>",
            x = PAD + 6.0,
            tx = PAD + 14.0,
            ty = PAD + 12.0
        );
    }
    s.push_str(&legend());
    s.push_str("</svg>\n");
    s
}

/// The RTK states' colours.
fn legend() -> String {
    let mut s = String::new();
    for (i, st) in RtkState::ALL.iter().enumerate() {
        let x = W - 330.0 + i as f64 * 80.0;
        let _ = writeln!(
            s,
            "<rect x=\"{x}\" y=\"10\" width=\"12\" height=\"12\" fill=\"{}\"/><text x=\"{}\" y=\"21\" font-size=\"12\">{}</text>",
            css(*st),
            x + 16.0,
            st.name()
        );
    }
    s
}

/// The trajectory's 3D one-sigma (black) and the verdict's point sigma (blue) over
/// time on a log axis (1 mm to 10 m), the background striped by RTK state, the survey-grade
/// limit dashed.
fn sigma_svg(samples: &[Sample], states: &RtkStates, seconds: &[crate::verdict::Second]) -> String {
    let mut s = format!(
        "<svg id=\"sigma\" xmlns=\"http://www.w3.org/2000/svg\" width=\"{W}\" height=\"{H}\" viewBox=\"0 0 {W} {H}\">\n"
    );
    if let (Some(first), Some(last)) = (samples.first(), samples.last()) {
        let (t0, t1) = (first.time.as_seconds_f64(), last.time.as_seconds_f64());
        let span = (t1 - t0).max(1e-3);
        let x = |t: f64| PAD + (t - t0) / span * (W - 2.0 * PAD);
        let (lg_lo, lg_hi) = (-3.0f64, 1.0f64);
        let y = |sig: f64| {
            let l = sig.max(1e-3).log10().clamp(lg_lo, lg_hi);
            H - PAD - (l - lg_lo) / (lg_hi - lg_lo) * (H - 2.0 * PAD)
        };
        for pair in samples.windows(2) {
            let (a, b) = (pair[0].time.as_seconds_f64(), pair[1].time.as_seconds_f64());
            let _ = writeln!(
                s,
                "<rect x=\"{:.1}\" y=\"{PAD}\" width=\"{:.2}\" height=\"{}\" fill=\"{}\" fill-opacity=\"0.15\"/>",
                x(a),
                (x(b) - x(a)).max(0.5),
                H - 2.0 * PAD,
                css(states.at(pair[0].time))
            );
        }
        for (l, label) in [
            (-3, "1 mm"),
            (-2, "1 cm"),
            (-1, "10 cm"),
            (0, "1 m"),
            (1, "10 m"),
        ] {
            let yy = y(10f64.powi(l));
            let _ = writeln!(
                s,
                "<line x1=\"{PAD}\" y1=\"{yy:.1}\" x2=\"{}\" y2=\"{yy:.1}\" stroke=\"#ddd\"/><text x=\"5\" y=\"{:.1}\" font-size=\"12\">{label}</text>",
                W - PAD,
                yy + 4.0
            );
        }
        let g = y(SURVEY_GRADE_M);
        let _ = writeln!(
            s,
            "<line x1=\"{PAD}\" y1=\"{g:.1}\" x2=\"{}\" y2=\"{g:.1}\" stroke=\"#1a7f37\" stroke-dasharray=\"6,4\"/>",
            W - PAD
        );
        let points: Vec<String> = samples
            .iter()
            .map(|p| format!("{:.1},{:.1}", x(p.time.as_seconds_f64()), y(p.sigma_3d_m())))
            .collect();
        let _ = writeln!(
            s,
            "<polyline id=\"sigma-line\" fill=\"none\" stroke=\"#222\" stroke-width=\"1.5\" points=\"{}\"/>",
            points.join(" ")
        );
        let points: Vec<String> = seconds
            .iter()
            .map(|v| format!("{:.1},{:.1}", x(v.gps_s as f64 + 0.5), y(v.point_sigma_m)))
            .collect();
        let _ = writeln!(
            s,
            "<polyline id=\"point-sigma-line\" fill=\"none\" stroke=\"#0969da\" stroke-width=\"1.5\" points=\"{}\"/>",
            points.join(" ")
        );
        let _ = writeln!(
            s,
            "<text x=\"{PAD}\" y=\"{}\" font-size=\"12\">{:.0} s from {}</text>",
            H - 15.0,
            span,
            esc(&first.time.to_utc().to_string())
        );
    }
    s.push_str(&legend());
    s.push_str("</svg>\n");
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::verdict::{Reason, Share};

    /// Nearly all survey grade is green, unless some of it is doubted by a doubled surface
    /// (amber, however high the share); most is amber; under half is red.
    #[test]
    fn the_banner_follows_the_verdict() {
        let with = |share: f64, misaligned: u64| {
            let mut v = Verdict::default();
            v.survey_grade.share = share;
            if misaligned > 0 {
                v.doubted.insert(
                    Reason::Misaligned,
                    Share {
                        points: misaligned,
                        share: 0.01,
                    },
                );
            }
            banner(&v)
        };
        assert_eq!(with(0.97, 0), "#1a7f37");
        assert_eq!(with(0.97, 1000), "#b08800");
        assert_eq!(with(0.80, 0), "#b08800");
        assert_eq!(with(0.30, 0), "#cf222e");
    }
}
