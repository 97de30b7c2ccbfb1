//! Where the drive comes back to a place it passed before (a second lap, the way back along a
//! street, a stop of half a minute): the later pass's group of sweeps is registered on the
//! earlier pass's, and how far that moves its points is the *revisit residual*, metres (the
//! distance of [`crate::consistency::displacement`], along the surfaces too). Self-consistency a second apart
//! cannot see an error that stays for seconds (a fixed solution's slow bias, a heading that
//! wanders in an open field): both sweeps move alike. Two passes a lap apart carry errors of
//! their own, so the residual is what the two placements disagree by.
//!
//! The first group seen in each square of [`CELL_M`] (by the sensor's position) is kept,
//! thinned to [`KEEP_RANGE_M`]; each later group at least [`MIN_APART_S`] younger whose sensor
//! stands within [`CELL_M`] of a kept one is registered on the nearest. Memory is bounded by
//! [`MAX_PLACES`] kept groups (about 60 KB each), not by the drive's length.
//!
//! Two passes whose placements are each off by σ per axis (independently, in 3-D) disagree by
//! √6·σ RMS, so a disagreement `d` says each pass's point sigma is at least `d/√6` per axis;
//! the verdict holds both passes' seconds to that floor, and a span is flagged where the floor
//! passes the survey-grade bound ([`FLAG_M`]).

use rayon::prelude::*;
use rustc_hash::FxHashMap;
use serde::{Deserialize, Serialize};
use timebase::GpsTime;

use crate::consistency::{displacement, Sample, SPAN_S};

/// Side of the squares of sensor position one group is kept for, metres; also how far apart
/// the sensor may stand in the two passes compared (a VLP-16 sees much the same facades and
/// ground from 5 m further along).
pub const CELL_M: f64 = 5.0;

/// Least time between two passes compared, seconds: a pass crosses a square in seconds, so
/// younger groups are the same pass, which the self-consistency a second apart already checks.
pub const MIN_APART_S: i64 = 30;

/// Horizontal reach of a kept group's points from its sensor, metres.
pub const KEEP_RANGE_M: f64 = 20.0;

/// Most groups kept: 1000 squares of [`CELL_M`] (5 km of new road) in about 60 MB; a drive
/// that covers more compares its later passes with the first 1000 squares only.
pub const MAX_PLACES: usize = 1000;

/// A span's disagreement over which it is flagged, metres: √6 times the verdict's survey-grade
/// bound per axis (what two passes each at the bound disagree by).
pub const FLAG_M: f64 = 0.122_474_487;

/// The point sigma per axis (metres) that a disagreement of `d_m` (RMS, metres) between two
/// passes gives each of them at least.
pub fn sigma_floor_m(d_m: f64) -> f64 {
    d_m / 6f64.sqrt()
}

/// A kept group: its second, its sensor's position (CRS metres) and its points as offsets
/// from it (metres, single precision: within [`KEEP_RANGE_M`], a micrometre).
#[derive(Debug)]
struct Place {
    mid: GpsTime,
    origin_m: [f64; 3],
    offsets_m: Vec<[f32; 3]>,
}

impl Place {
    fn of(s: &Sample) -> Place {
        let r2 = KEEP_RANGE_M * KEEP_RANGE_M;
        let o = s.origin_m;
        let offsets_m = s
            .points
            .iter()
            .map(|p| [p[0] - o[0], p[1] - o[1], p[2] - o[2]])
            .filter(|d| d[0] * d[0] + d[1] * d[1] <= r2)
            .map(|d| d.map(|v| v as f32))
            .collect();
        Place {
            mid: s.mid,
            origin_m: o,
            offsets_m,
        }
    }

    fn sample(&self) -> Sample {
        let o = self.origin_m;
        Sample {
            mid: self.mid,
            origin_m: o,
            points: self
                .offsets_m
                .iter()
                .map(|d| {
                    [
                        o[0] + f64::from(d[0]),
                        o[1] + f64::from(d[1]),
                        o[2] + f64::from(d[2]),
                    ]
                })
                .collect(),
        }
    }
}

/// The square of sensor position `o` (CRS metres) is in.
pub(crate) fn cell(o: &[f64; 3]) -> (i64, i64) {
    (
        (o[0] / CELL_M).floor() as i64,
        (o[1] / CELL_M).floor() as i64,
    )
}

/// The place of `places` (kept by [`cell`]) nearest `origin_m` horizontally, within
/// [`CELL_M`], kept at least [`MIN_APART_S`] before `mid`; `at` gives a place's sensor
/// position (CRS metres) and instant. Of two as near, the earlier.
pub(crate) fn nearest_earlier<'a, P>(
    places: &'a FxHashMap<(i64, i64), P>,
    origin_m: &[f64; 3],
    mid: GpsTime,
    at: impl Fn(&P) -> ([f64; 3], GpsTime),
) -> Option<&'a P> {
    let earliest_ns = mid.as_nanos() - MIN_APART_S * 1_000_000_000;
    let (cx, cy) = cell(origin_m);
    let apart = |p: &P| {
        let (o, _) = at(p);
        (o[0] - origin_m[0]).hypot(o[1] - origin_m[1])
    };
    (-1..=1)
        .flat_map(|dx| (-1..=1).map(move |dy| (cx + dx, cy + dy)))
        .filter_map(|c| places.get(&c))
        .filter(|p| at(p).1.as_nanos() <= earliest_ns && apart(p) <= CELL_M)
        .min_by(|a, b| apart(a).total_cmp(&apart(b)).then(at(a).1.cmp(&at(b).1)))
}

/// One comparison of a group with an earlier pass's.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Revisit {
    /// The later group's second, GPS seconds since 1980-01-06.
    later_gps_s: i64,
    /// The earlier pass's group's second, GPS seconds.
    earlier_gps_s: i64,
    /// How far registering the later group on the earlier moves its points, RMS, metres.
    misalignment_m: f64,
}

/// The revisit residual of one 5 s span of GPS time (the later pass's).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RevisitSpan {
    /// Start of the later pass's span, GPS seconds (a multiple of 5).
    pub start_gps_s: i64,
    /// The earlier pass's seconds it was compared with: first and last, GPS seconds.
    pub earlier_gps_s: [i64; 2],
    /// Comparisons in the span.
    pub compared: u64,
    /// Their median misalignment, metres (one bad registration among five does not flag).
    pub misalignment_m: f64,
    /// Whether it exceeds [`FLAG_M`]: the passes disagree by more than two survey-grade ones
    /// could.
    pub flagged: bool,
}

/// What the revisits found over the run.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Revisits {
    /// Groups kept as earlier passes (squares of [`CELL_M`] the drive covered, up to
    /// [`MAX_PLACES`]).
    pub places: usize,
    /// Groups compared with an earlier pass.
    pub compared: usize,
    /// Median misalignment over the comparisons, metres (`None` with none).
    pub median_m: Option<f64>,
    /// 90th percentile, metres.
    pub p90_m: Option<f64>,
    /// Largest, metres.
    pub max_m: Option<f64>,
    /// Spans flagged.
    pub flagged_spans: usize,
    /// The spans with comparisons, in time order.
    pub spans: Vec<RevisitSpan>,
}

impl Revisits {
    /// Each span's disagreement (metres) over the seconds `[start, end)` of both passes: the
    /// later pass's span, and the seconds of the earlier pass it was compared with.
    pub fn disagreements(&self) -> Vec<([i64; 2], f64)> {
        self.spans
            .iter()
            .flat_map(|s| {
                [
                    ([s.start_gps_s, s.start_gps_s + SPAN_S], s.misalignment_m),
                    (
                        [s.earlier_gps_s[0], s.earlier_gps_s[1] + 1],
                        s.misalignment_m,
                    ),
                ]
            })
            .collect()
    }
}

/// The kept groups and the comparisons made so far.
#[derive(Debug, Default)]
pub struct RevisitTracker {
    places: FxHashMap<(i64, i64), Place>,
    found: Vec<Revisit>,
}

impl RevisitTracker {
    /// Compares each of `groups` (whole groups, in time order, after those given before) with
    /// the nearest earlier pass, on the worker threads, and keeps those in squares not yet
    /// kept.
    pub fn add(&mut self, groups: &[Sample]) {
        let places = &self.places;
        let found: Vec<Revisit> = groups
            .par_iter()
            .filter_map(|g| {
                let place = nearest_earlier(places, &g.origin_m, g.mid, |p| (p.origin_m, p.mid))?;
                let misalignment_m = displacement(&place.sample(), g)?;
                Some(Revisit {
                    later_gps_s: g.mid.as_nanos().div_euclid(1_000_000_000),
                    earlier_gps_s: place.mid.as_nanos().div_euclid(1_000_000_000),
                    misalignment_m,
                })
            })
            .collect();
        self.found.extend(found);
        for g in groups {
            if self.places.len() >= MAX_PLACES {
                break;
            }
            self.places
                .entry(cell(&g.origin_m))
                .or_insert_with(|| Place::of(g));
        }
    }

    /// The figures.
    pub fn figures(&self) -> Revisits {
        let q = |v: &[f64], p: f64| {
            (!v.is_empty()).then(|| v[((v.len() - 1) as f64 * p).round() as usize])
        };
        let mut by_span: std::collections::BTreeMap<i64, Vec<&Revisit>> = Default::default();
        for r in &self.found {
            by_span
                .entry(r.later_gps_s.div_euclid(SPAN_S) * SPAN_S)
                .or_default()
                .push(r);
        }
        let spans: Vec<RevisitSpan> = by_span
            .into_iter()
            .map(|(start, rs)| {
                let mut m: Vec<f64> = rs.iter().map(|r| r.misalignment_m).collect();
                m.sort_by(f64::total_cmp);
                let median = q(&m, 0.5).unwrap_or(0.0);
                let earlier = rs.iter().map(|r| r.earlier_gps_s);
                RevisitSpan {
                    start_gps_s: start,
                    earlier_gps_s: [
                        earlier.clone().min().unwrap_or(0),
                        earlier.max().unwrap_or(0),
                    ],
                    compared: rs.len() as u64,
                    misalignment_m: median,
                    flagged: median > FLAG_M,
                }
            })
            .collect();
        let mut all: Vec<f64> = self.found.iter().map(|r| r.misalignment_m).collect();
        all.sort_by(f64::total_cmp);
        Revisits {
            places: self.places.len(),
            compared: self.found.len(),
            median_m: q(&all, 0.5),
            p90_m: q(&all, 0.9),
            max_m: all.last().copied(),
            flagged_spans: spans.iter().filter(|s| s.flagged).count(),
            spans,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The group of the whole second `t_s` seen from `origin` with the street moved by
    /// `shift_m` (a placement that far off).
    fn group(t_s: i64, origin: [f64; 3], shift_m: [f64; 3]) -> Sample {
        let points = crate::test_util::street(t_s as u64 + 1)
            .into_iter()
            .map(|p| [p[0] + shift_m[0], p[1] + shift_m[1], p[2] + shift_m[2]]);
        let first = GpsTime::from_nanos(t_s * 1_000_000_000);
        Sample::of(
            first,
            GpsTime::from_nanos(first.as_nanos() + 100_000_000),
            origin,
            points,
        )
        .unwrap()
    }

    /// A walk down a street and back a minute later. The first pass keeps one group per
    /// square and compares none (too young); on the way back, where the placement is right,
    /// the passes agree to a centimetre; where the second is 15 cm off across the street and
    /// 5 cm up, the residual is that offset (15.8 cm) and those spans are flagged, and the
    /// verdict's floor for them is over the survey-grade bound.
    #[test]
    fn a_second_pass_that_disagrees_is_flagged() {
        let mut tracker = RevisitTracker::default();
        let out: Vec<Sample> = (0..13)
            .map(|t| group(t, [0.0, -6.0 + t as f64, 0.0], [0.0; 3]))
            .collect();
        tracker.add(&out);
        assert_eq!(tracker.figures().compared, 0);
        // Squares of 5 m along y from -6 to 6: [-10, -5), [-5, 0), [0, 5), [5, 10).
        assert_eq!(tracker.figures().places, 4);
        let back: Vec<Sample> = (60..73)
            .map(|t| {
                let shift = if t < 65 { [0.0; 3] } else { [0.15, 0.0, 0.05] };
                group(t, [0.0, 6.0 - (t - 60) as f64, 0.0], shift)
            })
            .collect();
        tracker.add(&back);
        let f = tracker.figures();
        assert_eq!(f.compared, 13);
        let spans: Vec<(i64, bool)> = f.spans.iter().map(|s| (s.start_gps_s, s.flagged)).collect();
        assert_eq!(spans, vec![(60, false), (65, true), (70, true)]);
        assert!(f.spans[0].misalignment_m < 0.01, "{:?}", f.spans[0]);
        let off = 0.15f64.hypot(0.05);
        for s in &f.spans[1..] {
            assert!((s.misalignment_m - off).abs() < 0.1 * off, "{s:?}");
            assert!(sigma_floor_m(s.misalignment_m) > crate::verdict::SURVEY_GRADE_M);
        }
        assert_eq!(f.flagged_spans, 2);
        // Both passes' seconds carry the disagreement: the way back's span and the way out's
        // seconds it was compared with (those that passed y from 1 to 6).
        let d = f.disagreements();
        assert_eq!(d.len(), 6);
        assert_eq!(d[2].0, [65, 70]);
        assert!(d[3].0[0] >= 0 && d[3].0[1] <= 13, "{:?}", d[3]);
    }

    /// The flag is where the floor reaches the survey-grade bound.
    #[test]
    fn the_flag_is_the_survey_bound() {
        assert!((sigma_floor_m(FLAG_M) - crate::verdict::SURVEY_GRADE_M).abs() < 1e-9);
    }
}
