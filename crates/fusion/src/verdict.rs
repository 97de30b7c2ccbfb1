//! A verdict a user can act on: how much of the cloud is good enough to survey with, and
//! where it is not. Each written point is weighed by the GNSS state and the one-sigma error of
//! a point at its firing second: the RTK state ([`RtkStates`]: the best of the sources' fixes
//! within 1.5 s), the band of its sigma, and the spans that are not survey grade with their UTC
//! times and why.
//!
//! The sigma is a point's distance off the true surface it lies on, along the surface's normal
//! (metres, one-sigma): with the estimator, the fused pose's covariance carried through the
//! surfaces the sweep's registration matched ([`crate::report::PoseTrack::point_sigma_m`]:
//! a heading error counts on what stands up from the ground, a tilt error more on the ground
//! far off), its position held at least at the GNSS trajectory's best sigma within [`ANCHOR_S`] (the
//! chain shares a phone's bias among its epochs by counting them, not by their correlation,
//! and no averaging removes a bias); without it, the trajectory's own. Through an RTK dropout the odometry keeps it
//! small where the scene holds the sensor, where the trajectory's motion model coasting would
//! grow it to metres. A second is survey grade only if its sigma is under the bound and
//! nothing else doubts it ([`Doubts`]): no GNSS fix of it was rejected as contradicting the
//! LiDAR, the cloud's self-consistency did not flag its span, the scene did not leave the
//! heading weak ([`Doubts::heading_weak_gps_s`]), and where it left a horizontal direction
//! weak the receiver was RTK fixed all through the span ([`Doubts::position_weak_gps_s`]).
//! Where the drive passed the
//! place at another time, the two passes' disagreement holds the sigma of both to a floor
//! ([`Doubts::revisits`]).

use std::collections::BTreeMap;

use gnss::{Fix, RtkState, RtkStates, Trajectory};
use serde::Serialize;
use timebase::GpsTime;

use crate::track::PoseTrack;

/// A point's one-sigma distance off its true surface, metres, under which it counts as survey
/// grade.
pub const SURVEY_GRADE_M: f64 = 0.05;

/// Where a sweep was not registered (no surfaces to carry the pose's doubt through), the
/// horizontal range at which its attitude doubt is turned into a point's, metres (the middle
/// of what a VLP-16 on a cart maps well: ground 3-15 m, facades 5-20 m).
pub const POINT_RANGE_M: f64 = 10.0;

/// How far in time the GNSS trajectory's best sigma anchors a point's, seconds either side:
/// the half of an RTK outage of two minutes that the odometry bridges, about as long as a
/// phone's bias lasts.
pub const ANCHOR_S: f64 = 60.0;

/// Upper edges of the sigma bands, metres (the last band is open).
pub const SIGMA_BANDS_M: [f64; 4] = [0.02, 0.05, 0.10, 0.30];

/// Spans listed, longest first.
const SPANS_LISTED: usize = 5;

/// What besides the sigma says a second is not to be trusted, in GPS seconds (whole seconds
/// since the GPS epoch).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Doubts {
    /// Seconds holding a GNSS fix the LiDAR contradicted (rejected), in any order.
    pub rejected_gps_s: Vec<i64>,
    /// Spans `[start, end)` the self-consistency flagged as misaligned.
    pub flagged_gps_s: Vec<[i64; 2]>,
    /// Seconds `[start, end)` of passes over a place the drive passed at another time, with
    /// how far the two disagree (RMS, metres): each pass's point sigma is at least the
    /// revisit floor of it (the disagreement over √6) there.
    pub revisits: Vec<([i64; 2], f64)>,
    /// Spans `[start, end)` where the scene left the heading weak (or most sweeps were not
    /// registered), widened by a span either side: the heading rests on the GNSS track and
    /// the motion model, and its covariance does not know how wrong they go, RTK fixed or not
    /// (the corners of a loop in an open field, fixed: 5-6 degrees off at a sigma of 1.3-1.9;
    /// a dropout through a U-turn: 15 degrees off at 2.6).
    pub heading_weak_gps_s: Vec<[i64; 2]>,
    /// Spans `[start, end)` where the scene left a horizontal direction weak: the position
    /// rests on the GNSS there, and unless the receiver was RTK fixed all through the span its
    /// covariance is not to be trusted (a campus dropout where the way ahead is weak: the
    /// pose 18 cm along it, at 2 cm off the surfaces).
    pub position_weak_gps_s: Vec<[i64; 2]>,
}

/// Why a second is not survey grade, worst first.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Reason {
    /// A GNSS fix in it contradicted the LiDAR and was rejected.
    RejectedFix,
    /// The self-consistency flagged it: the cloud is likely doubled.
    Misaligned,
    /// It passes a place the drive passed at another time, and the two passes disagree by
    /// more than two survey-grade ones could.
    Revisit,
    /// The scene left the heading to the GNSS track and the motion model.
    HeadingWeak,
    /// Neither the scene nor an RTK fix held the horizontal position: the scene left a
    /// direction weak and the receiver was not fixed all through the span.
    Unpinned,
    /// The point sigma is above [`SURVEY_GRADE_M`].
    Sigma,
}

impl Reason {
    /// Its name in the trajectory's files (kebab case, as in `report.json`).
    pub fn name(self) -> &'static str {
        match self {
            Reason::RejectedFix => "rejected-fix",
            Reason::Misaligned => "misaligned",
            Reason::Revisit => "revisit",
            Reason::HeadingWeak => "heading-weak",
            Reason::Unpinned => "unpinned",
            Reason::Sigma => "sigma",
        }
    }

    /// A few words for the summary line.
    pub fn words(self) -> &'static str {
        match self {
            Reason::RejectedFix => "a GNSS fix contradicted by the LiDAR",
            Reason::Misaligned => "the cloud misaligned with itself",
            Reason::Revisit => "two passes over one place disagreeing",
            Reason::HeadingWeak => "the heading left to the GNSS track by the scene",
            Reason::Unpinned => "the position held by neither the scene nor an RTK fix",
            Reason::Sigma => "point sigma over the bound",
        }
    }
}

impl Doubts {
    /// Why second `sec` is in doubt besides its sigma, if it is. `unpinned` are the
    /// [`Doubts::position_weak_gps_s`] spans not RTK fixed throughout.
    fn at(&self, sec: i64, rejected: &[i64], unpinned: &[[i64; 2]]) -> Option<Reason> {
        let within = |spans: &[[i64; 2]]| spans.iter().any(|&[a, b]| (a..b).contains(&sec));
        if rejected.binary_search(&sec).is_ok() {
            Some(Reason::RejectedFix)
        } else if within(&self.flagged_gps_s) {
            Some(Reason::Misaligned)
        } else if within(&self.heading_weak_gps_s) {
            Some(Reason::HeadingWeak)
        } else if within(unpinned) {
            Some(Reason::Unpinned)
        } else {
            None
        }
    }

    /// The point sigma (metres) the passes over second `sec`'s place hold it to:
    /// the largest disagreement over √6, zero where the place was passed once.
    fn revisit_floor_m(&self, sec: i64) -> f64 {
        self.revisits
            .iter()
            .filter(|([a, b], _)| (*a..*b).contains(&sec))
            .map(|&(_, d)| crate::revisit::sigma_floor_m(d))
            .fold(0.0, f64::max)
    }
}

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
    /// Why it is not survey grade, each reason seen in it.
    pub reasons: Vec<Reason>,
}

/// The verdict on the points of one second.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Second {
    /// The GPS second (whole seconds since the GPS epoch).
    pub gps_s: i64,
    /// A point's one-sigma distance off its true surface, metres.
    pub point_sigma_m: f64,
    /// Why it is not survey grade; `None` if it is.
    pub not: Option<Reason>,
}

impl Verdict {
    /// The verdict of the second holding `t`, if it has points.
    ///
    /// ```
    /// let v = lidarfuse_fusion::report::Verdict::default();
    /// assert!(v.second_of(timebase::GpsTime::from_nanos(0)).is_none());
    /// ```
    pub fn second_of(&self, t: GpsTime) -> Option<&Second> {
        let s = t.as_nanos().div_euclid(1_000_000_000);
        let i = self.seconds.binary_search_by_key(&s, |x| x.gps_s).ok()?;
        Some(&self.seconds[i])
    }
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
    /// Share survey grade: sigma under [`SURVEY_GRADE_M`] and nothing else in doubt.
    pub survey_grade: Share,
    /// Points whose sigma is under the bound but whose second is in doubt otherwise, by
    /// reason.
    pub doubted: BTreeMap<Reason, Share>,
    /// Every second with points, in time order: its point sigma and why it is not survey
    /// grade (`null`: it is).
    pub seconds: Vec<Second>,
    /// The spans not survey grade, longest first (at most five).
    pub spans: Vec<Span>,
    /// How many such spans there are in all.
    pub span_count: usize,
    /// All of it in one line.
    pub summary: String,
}

/// Weighs `by_second` (points per GPS second, as [`crate::LasSummary::by_second`]) by the
/// state of `fixes` (every source's), a point's sigma (from `poses` where the estimator ran,
/// anchored by `trajectory`; in LiDAR time: the seconds are the points' own, already on the
/// trajectory's time line) and the `doubts`.
pub fn verdict(
    by_second: &[(i64, u64)],
    trajectory: &Trajectory,
    poses: Option<&PoseTrack>,
    fixes: &[Vec<Fix>],
    doubts: &Doubts,
) -> Verdict {
    let anchor = Anchor::new(trajectory);
    let states = RtkStates::new(fixes.iter().flatten());
    let mut rejected = doubts.rejected_gps_s.clone();
    rejected.sort_unstable();
    // A span whose position the scene left to the GNSS is doubted unless the receiver was
    // fixed all through it: a position gone wrong in a dropout is still wrong at its edges,
    // where the state is already (or still) fixed.
    let fixed_at = |s: i64| states.at(GpsTime::from_nanos(s * 1_000_000_000 + 500_000_000));
    let unpinned: Vec<[i64; 2]> = doubts
        .position_weak_gps_s
        .iter()
        .copied()
        .filter(|&[a, b]| (a..b).any(|s| fixed_at(s) != RtkState::Fixed))
        .collect();
    let mut doubted: BTreeMap<Reason, u64> = BTreeMap::new();
    let mut seconds = Vec::with_capacity(by_second.len());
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
    type Open = (i64, i64, f64, u64, Vec<RtkState>, Vec<Reason>);
    let mut open: Option<Open> = None;
    let mut cursor = trajectory.cursor();
    let close = |o: Option<Open>, spans: &mut Vec<Span>| {
        if let Some((a, b, max, points, states, mut reasons)) = o {
            reasons.sort_unstable();
            let utc = |s: i64| GpsTime::from_seconds(s).to_utc().to_string();
            spans.push(Span {
                start_utc: utc(a),
                end_utc: utc(b + 1),
                seconds: (b - a + 1) as u64,
                max_sigma_m: max,
                points,
                states,
                reasons,
            });
        }
    };
    for &(sec, n) in by_second {
        let mid = sec * 1_000_000_000 + 500_000_000;
        let st = states.at(GpsTime::from_nanos(mid));
        *by_state.entry(st).or_default() += n;
        let t = GpsTime::from_nanos(mid);
        let own = cursor.at(t).map_or(f64::INFINITY, |s| s.sigma_3d_m());
        let pose_sigma = poses
            .and_then(|p| p.point_sigma_m(t, POINT_RANGE_M, anchor.best_m(mid)))
            .unwrap_or(own / 3f64.sqrt());
        let sigma = pose_sigma.max(doubts.revisit_floor_m(sec));
        bands[SIGMA_BANDS_M.partition_point(|&b| b <= sigma)] += n;
        let reason = if pose_sigma >= SURVEY_GRADE_M {
            Some(Reason::Sigma)
        } else {
            let doubt = doubts
                .at(sec, &rejected, &unpinned)
                .or((sigma >= SURVEY_GRADE_M).then_some(Reason::Revisit));
            if let Some(r) = doubt {
                *doubted.entry(r).or_default() += n;
            }
            doubt
        };
        seconds.push(Second {
            gps_s: sec,
            point_sigma_m: sigma,
            not: reason,
        });
        let Some(reason) = reason else {
            good += n;
            close(open.take(), &mut spans);
            continue;
        };
        match &mut open {
            Some((_, b, max, points, states, reasons)) if *b + 1 == sec => {
                *b = sec;
                *max = max.max(sigma);
                *points += n;
                if !states.contains(&st) {
                    states.push(st);
                }
                if !reasons.contains(&reason) {
                    reasons.push(reason);
                }
            }
            _ => {
                close(open.take(), &mut spans);
                open = Some((sec, sec, sigma, n, vec![st], vec![reason]));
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
        "{:.1} % of the cloud is survey grade (point sigma < {} cm, no rejected fix, not misaligned, passes agreeing, heading and position held)",
        survey_grade.share * 100.0,
        SURVEY_GRADE_M * 100.0
    );
    match spans.first() {
        None => summary.push_str(", all of it"),
        Some(s) => summary.push_str(&format!(
            "; not from {} to {} ({} s, {}, sigma up to {:.2} m, {}){}",
            s.start_utc,
            s.end_utc,
            s.seconds,
            s.reasons
                .iter()
                .map(|r| r.words())
                .collect::<Vec<_>>()
                .join(", "),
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
        doubted: doubted.into_iter().map(|(k, v)| (k, share(v))).collect(),
        seconds,
        spans,
        span_count,
        summary,
    }
}

/// The GNSS trajectory's knots' 3-D sigmas in time order, for the best one near an instant.
struct Anchor {
    times_ns: Vec<i64>,
    sigmas_m: Vec<f64>,
}

impl Anchor {
    fn new(trajectory: &Trajectory) -> Anchor {
        let (times_ns, sigmas_m) = trajectory
            .knot_samples()
            .map(|s| (s.time.as_nanos(), s.sigma_3d_m()))
            .unzip();
        Anchor { times_ns, sigmas_m }
    }

    /// The smallest knot sigma within [`ANCHOR_S`] of `t_ns`, or the nearest knot's where none
    /// is that close, metres (infinite without knots).
    fn best_m(&self, t_ns: i64) -> f64 {
        let w = (ANCHOR_S * 1e9) as i64;
        let a = self.times_ns.partition_point(|&x| x < t_ns - w);
        let b = self.times_ns.partition_point(|&x| x <= t_ns + w);
        if a < b {
            return self.sigmas_m[a..b]
                .iter()
                .copied()
                .fold(f64::INFINITY, f64::min);
        }
        // None within the window: a is the first knot after it (or the end).
        [a.checked_sub(1), (a < self.sigmas_m.len()).then_some(a)]
            .into_iter()
            .flatten()
            .min_by_key(|&i| (self.times_ns[i] - t_ns).abs())
            .map_or(f64::INFINITY, |i| self.sigmas_m[i])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// GPS second of the first fix of [`crate::test_util::trajectory`].
    const T0: i64 = 1_300_000_000;

    /// 60 s of noise-free RTK fixes walking north, one a second, from GPS second `T0`; no
    /// fixes for the RTK states (they are not what these tests check).
    fn walk() -> (Trajectory, Vec<Vec<Fix>>) {
        (
            crate::test_util::trajectory(60, |t| [0.0, 1.2 * t, 0.0]),
            Vec::new(),
        )
    }

    /// With nothing in doubt every second of a fixed walk is survey grade; a flagged span, a
    /// rejected fix and two passes that disagree take their seconds out, each with its reason
    /// (a rejected fix before a flag), and the summary names the longest.
    #[test]
    fn doubted_seconds_are_not_survey_grade() {
        let (trajectory, fixes) = walk();
        let by_second: Vec<(i64, u64)> = (5..55).map(|s| (T0 + s, 100)).collect();
        let clear = verdict(&by_second, &trajectory, None, &fixes, &Doubts::default());
        assert_eq!(clear.survey_grade.points, 5000, "{}", clear.summary);
        assert!(clear.seconds.iter().all(|s| s.not.is_none()));
        let doubts = Doubts {
            rejected_gps_s: vec![T0 + 40, T0 + 41],
            flagged_gps_s: vec![[T0 + 20, T0 + 25]],
            revisits: vec![
                ([T0 + 8, T0 + 11], 0.13),
                ([T0 + 48, T0 + 50], 0.13),
                ([T0 + 40, T0 + 41], 0.13),
                ([T0 + 30, T0 + 32], 0.12),
            ],
            heading_weak_gps_s: Vec::new(),
            position_weak_gps_s: Vec::new(),
        };
        let v = verdict(&by_second, &trajectory, None, &fixes, &doubts);
        assert_eq!(v.survey_grade.points, 5000 - 1200);
        assert_eq!(v.doubted[&Reason::Revisit].points, 500);
        assert_eq!(v.doubted[&Reason::Misaligned].points, 500);
        assert_eq!(v.doubted[&Reason::RejectedFix].points, 200);
        let at = |s: i64| {
            v.second_of(GpsTime::from_nanos(s * 1_000_000_000 + 3))
                .unwrap()
        };
        assert_eq!(at(T0 + 22).not, Some(Reason::Misaligned));
        assert_eq!(at(T0 + 41).not, Some(Reason::RejectedFix));
        assert_eq!(at(T0 + 30).not, None);
        assert_eq!(at(T0 + 10).not, Some(Reason::Revisit));
        assert!((at(T0 + 10).point_sigma_m - 0.13 / 6f64.sqrt()).abs() < 1e-12);
        assert_eq!(at(T0 + 11).not, None);
        // Two passes 12 cm apart could both be within the bound.
        assert_eq!(at(T0 + 31).not, None);
        assert!((at(T0 + 31).point_sigma_m - 0.12 / 6f64.sqrt()).abs() < 1e-12);
        assert_eq!(v.span_count, 4);
        assert_eq!(v.spans[0].seconds, 5);
        assert_eq!(v.spans[0].reasons, vec![Reason::Misaligned]);
        assert!(v.summary.contains("misaligned"), "{}", v.summary);
    }

    /// Where the scene left the position to the GNSS, a span is survey grade only if the
    /// receiver had an RTK fixed solution all through it: the walk's fixes are fixed up to
    /// second 30 and float after, and of the unpinned spans the one in the fixed part is not
    /// doubted, the one in the float part and the one across the change are, whole. Where it
    /// left the heading, a span is not survey grade, fixed or not.
    #[test]
    fn what_the_scene_leaves_to_the_gnss_is_doubted() {
        use gnss::FixQuality;
        let (trajectory, _) = walk();
        let fixes = vec![(0..60)
            .map(|i| {
                let q = if i < 30 {
                    FixQuality::RtkFixed
                } else {
                    FixQuality::RtkFloat
                };
                crate::test_util::fix(i, [0.0, 1.2 * i as f64, 0.0], q, [0.01, 0.02], 0)
            })
            .collect::<Vec<_>>()];
        let by_second: Vec<(i64, u64)> = (5..55).map(|s| (T0 + s, 100)).collect();
        let doubts = Doubts {
            position_weak_gps_s: vec![[T0 + 10, T0 + 15], [T0 + 27, T0 + 32], [T0 + 40, T0 + 45]],
            heading_weak_gps_s: vec![[T0 + 18, T0 + 21]],
            ..Doubts::default()
        };
        let v = verdict(&by_second, &trajectory, None, &fixes, &doubts);
        assert_eq!(v.doubted[&Reason::Unpinned].points, 1000, "{}", v.summary);
        assert_eq!(v.doubted[&Reason::HeadingWeak].points, 300, "{}", v.summary);
        assert_eq!(v.survey_grade.points, 3700);
        let at = |s: i64| {
            v.second_of(GpsTime::from_nanos(s * 1_000_000_000))
                .unwrap()
                .not
        };
        assert_eq!(at(T0 + 12), None);
        assert_eq!(at(T0 + 42), Some(Reason::Unpinned));
        assert_eq!(at(T0 + 27), Some(Reason::Unpinned));
        assert_eq!(at(T0 + 19), Some(Reason::HeadingWeak));
        assert_eq!(at(T0 + 21), None);
        assert!(
            v.summary.contains("neither the scene nor an RTK fix"),
            "{}",
            v.summary
        );
    }
}
