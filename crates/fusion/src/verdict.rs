//! A verdict a user can act on: how much of the cloud rests on a trajectory good enough to
//! survey with, and where it does not. Each written point is weighed by the GNSS state and
//! the trajectory's one-sigma position at its firing second: the RTK state ([`RtkStates`]:
//! the best of the sources' fixes within 1.5 s), the band of its sigma, and the spans where the
//! sigma is above [`SURVEY_GRADE_M`] with their UTC times.
//!
//! The sigma is the smoother's own (3D, one-sigma, metres): it grows through a dropout as the
//! motion model coasts, where olp's `confidence_pct` (horizontal sigma 0.5 m = 100 %) stays
//! near 100 %.

use std::collections::BTreeMap;

use gnss::{Fix, RtkState, RtkStates, Trajectory};
use serde::Serialize;
use timebase::GpsTime;

/// One-sigma position, metres, under which a point counts as survey grade.
pub const SURVEY_GRADE_M: f64 = 0.05;

/// Upper edges of the sigma bands, metres (the last band is open).
pub const SIGMA_BANDS_M: [f64; 4] = [0.02, 0.05, 0.10, 0.30];

/// Spans listed, longest first.
const SPANS_LISTED: usize = 5;

/// Points and their share of the cloud.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Share {
    /// Points.
    pub points: u64,
    /// Of all written, 0..1.
    pub share: f64,
}

/// A run of seconds whose trajectory sigma is above [`SURVEY_GRADE_M`].
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Span {
    /// First second, UTC.
    pub start_utc: String,
    /// End (the end of its last second), UTC.
    pub end_utc: String,
    /// Length, seconds.
    pub seconds: u64,
    /// Largest sigma in it, metres.
    pub max_sigma_m: f64,
    /// Points fired in it.
    pub points: u64,
    /// The RTK states seen in it.
    pub states: Vec<RtkState>,
}

/// The verdict on one cloud.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Verdict {
    /// Points written.
    pub points: u64,
    /// By RTK state at their second ([`RtkState`]: `fixed`, `float`, `single`, `none`).
    pub by_rtk_state: BTreeMap<RtkState, Share>,
    /// By trajectory sigma band, keyed `<0.02 m`, `0.02-0.05 m`, ..., `>=0.30 m`.
    pub by_sigma_band: Vec<(String, Share)>,
    /// Share with sigma under [`SURVEY_GRADE_M`].
    pub survey_grade: Share,
    /// The spans above [`SURVEY_GRADE_M`], longest first (at most five).
    pub spans: Vec<Span>,
    /// How many such spans there are in all.
    pub span_count: usize,
    /// All of it in one line.
    pub summary: String,
}

/// Weighs `by_second` (points per GPS second, as [`crate::LasSummary::by_second`]) by the
/// state of `fixes` (every source's) and the sigma of `trajectory` (in LiDAR time: the
/// seconds are the points' own, already on the trajectory's time line).
pub fn verdict(by_second: &[(i64, u64)], trajectory: &Trajectory, fixes: &[Vec<Fix>]) -> Verdict {
    let states = RtkStates::new(fixes.iter().flatten());
    let total: u64 = by_second.iter().map(|&(_, n)| n).sum();
    let share = |points: u64| Share {
        points,
        share: if total > 0 {
            points as f64 / total as f64
        } else {
            0.0
        },
    };
    let mut by_state: BTreeMap<RtkState, u64> = RtkState::ALL.map(|k| (k, 0)).into();
    let mut bands = [0u64; SIGMA_BANDS_M.len() + 1];
    let mut good = 0u64;
    let mut spans: Vec<Span> = Vec::new();
    let mut open: Option<(i64, i64, f64, u64, Vec<RtkState>)> = None;
    let mut cursor = trajectory.cursor();
    let close = |o: Option<(i64, i64, f64, u64, Vec<RtkState>)>, spans: &mut Vec<Span>| {
        if let Some((a, b, max, points, states)) = o {
            let utc = |s: i64| GpsTime::from_nanos(s * 1_000_000_000).to_utc().to_string();
            spans.push(Span {
                start_utc: utc(a),
                end_utc: utc(b + 1),
                seconds: (b - a + 1) as u64,
                max_sigma_m: max,
                points,
                states,
            });
        }
    };
    for &(sec, n) in by_second {
        let mid = sec * 1_000_000_000 + 500_000_000;
        let st = states.at(GpsTime::from_nanos(mid));
        *by_state.entry(st).or_default() += n;
        let sigma = cursor
            .at(GpsTime::from_nanos(mid))
            .map_or(f64::INFINITY, |s| s.sigma_3d_m());
        bands[SIGMA_BANDS_M.partition_point(|&b| b <= sigma)] += n;
        if sigma < SURVEY_GRADE_M {
            good += n;
            close(open.take(), &mut spans);
            continue;
        }
        match &mut open {
            Some((_, b, max, points, states)) if *b + 1 == sec => {
                *b = sec;
                *max = max.max(sigma);
                *points += n;
                if !states.contains(&st) {
                    states.push(st);
                }
            }
            _ => {
                close(open.take(), &mut spans);
                open = Some((sec, sec, sigma, n, vec![st]));
            }
        }
    }
    close(open.take(), &mut spans);
    spans.sort_by(|a, b| {
        b.seconds
            .cmp(&a.seconds)
            .then(a.start_utc.cmp(&b.start_utc))
    });
    let span_count = spans.len();
    spans.truncate(SPANS_LISTED);
    let band_name = |i: usize| match i {
        0 => format!("<{:.2} m", SIGMA_BANDS_M[0]),
        i if i == SIGMA_BANDS_M.len() => format!(">={:.2} m", SIGMA_BANDS_M[i - 1]),
        i => format!("{:.2}-{:.2} m", SIGMA_BANDS_M[i - 1], SIGMA_BANDS_M[i]),
    };
    let survey_grade = share(good);
    let mut summary = format!(
        "{:.1} % of the cloud is survey grade (trajectory sigma < {} cm)",
        survey_grade.share * 100.0,
        SURVEY_GRADE_M * 100.0
    );
    match spans.first() {
        None => summary.push_str(", all of it"),
        Some(s) => summary.push_str(&format!(
            "; not from {} to {} ({} s, sigma up to {:.2} m, {}){}",
            s.start_utc,
            s.end_utc,
            s.seconds,
            s.max_sigma_m,
            s.states
                .iter()
                .map(|s| s.name())
                .collect::<Vec<_>>()
                .join("/"),
            // The rest are no longer (longest first), and may be as long.
            match span_count - 1 {
                0 => String::new(),
                1 => " and 1 more span".to_string(),
                n => format!(" and {n} more spans"),
            }
        )),
    }
    Verdict {
        points: total,
        by_rtk_state: by_state.into_iter().map(|(k, v)| (k, share(v))).collect(),
        by_sigma_band: bands
            .iter()
            .enumerate()
            .map(|(i, &n)| (band_name(i), share(n)))
            .collect(),
        survey_grade,
        spans,
        span_count,
        summary,
    }
}
