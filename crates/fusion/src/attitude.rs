//! The vehicle's heading and pitch along the track, from chords of the trajectory.
//!
//! A single antenna gives attitude only through its motion. The trajectory's own heading and
//! pitch come from its instantaneous velocity: at walking pace, one centimetre of fix noise
//! is half a degree of heading and, vertically, over a degree of pitch, which throws a point
//! 20 m away by decimetres. Here the heading and pitch at an instant are those of a line fitted
//! to the track from half a baseline of travel before it to half a baseline after (weighted
//! least squares of east, north and up against travel, each sample weighted by the inverse of
//! the trajectory's variance there, so a float or bridged stretch barely tilts its fixed
//! neighbours). On a straight or a constant slope the line is the tangent; on a circular turn,
//! by symmetry, too; fix noise enters divided by the baseline instead of by one second of
//! travel. Where the window's halves disagree (a turn begins, a ramp ends inside it), the half
//! whose line fits better gives the attitude, so the vehicle is not turned or tilted before it
//! gets there. Through a stop the window spans the stop, so the heading is that of the way in
//! and out.

use gnss::Trajectory;
use timebase::GpsTime;

/// Samples of the attitude track per second of the trajectory.
const RATE_HZ: i64 = 20;

/// How the track attitude is formed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ChordOptions {
    /// Travel spanned by the heading chord, metres (horizontal).
    pub heading_baseline_m: f64,
    /// Travel spanned by the pitch chord, metres (horizontal).
    pub pitch_baseline_m: f64,
}

impl Default for ChordOptions {
    /// 8 m for heading and 10 m for pitch: on a 1 cm trajectory that is under 0.1 degrees,
    /// and a slope's start is smeared over 5 m of travel (on the simulated walk these gave a
    /// lower error than 4/6 m or 12/16 m).
    fn default() -> Self {
        ChordOptions {
            heading_baseline_m: 8.0,
            pitch_baseline_m: 10.0,
        }
    }
}

/// Heading (clockwise from grid north) and pitch (nose up) of the vehicle, radians, sampled
/// along a trajectory 20 times a second.
#[derive(Clone, Debug)]
pub struct TrackAttitude {
    start_ns: i64,
    step_ns: i64,
    /// Heading, unwrapped (no jump of 2 pi between neighbours), radians.
    heading_rad: Vec<f64>,
    pitch_rad: Vec<f64>,
    /// Per sample, the pitch's one-sigma (radians) and the seconds of track its chord spans:
    /// every instant inside shares the chord's error.
    pitch_doubt: Vec<(f64, f64)>,
}

/// Doubt of a pitch where the track is too short for a chord (the trajectory's own pitch,
/// from its vertical velocity), radians: 3 degrees.
const NO_CHORD_PITCH_SIGMA_RAD: f64 = 0.05;

impl TrackAttitude {
    /// The chord attitude of `trajectory`. Where the track is too short for a chord (less than
    /// half a baseline of travel on both sides together), the trajectory's own heading and pitch
    /// are kept.
    pub fn new(trajectory: &Trajectory, opts: &ChordOptions) -> TrackAttitude {
        let start_ns = trajectory.start().as_nanos();
        let end_ns = trajectory.end().as_nanos();
        let step_ns = 1_000_000_000 / RATE_HZ;
        let n = ((end_ns - start_ns) / step_ns + 1).max(1) as usize;
        let mut cursor = trajectory.cursor();
        let samples: Vec<gnss::Sample> = (0..n)
            .filter_map(|i| {
                let t = (start_ns + i as i64 * step_ns).min(end_ns);
                cursor.at(GpsTime::from_nanos(t))
            })
            .collect();
        // Per sample, the trajectory's epochs up to it: a half window is judged a line only
        // over epochs of its own.
        let epoch_times: Vec<i64> = trajectory
            .knot_samples()
            .map(|k| k.time.as_nanos())
            .collect();
        let epochs: Vec<usize> = samples
            .iter()
            .map(|x| epoch_times.partition_point(|&t| t <= x.time.as_nanos()))
            .collect();
        // Horizontal travel from the start, metres; none between samples the trajectory
        // calls stationary. Over an hour's stand, a fixed solution's wander (a centimetre or
        // two, correlated over seconds) summed sample by sample to metres of travel: windows
        // of pure wander, whose lines pointed anywhere.
        let mut s = Vec::with_capacity(samples.len());
        let mut acc = 0.0;
        for (i, x) in samples.iter().enumerate() {
            if i > 0 && !(x.stationary && samples[i - 1].stationary) {
                let p = samples[i - 1].position_m;
                acc += (x.position_m[0] - p[0]).hypot(x.position_m[1] - p[1]);
            }
            s.push(acc);
        }
        // Windows of half a baseline of travel each side of every sample.
        let windows = |baseline: f64| -> Vec<Option<(usize, usize)>> {
            let half = 0.5 * baseline;
            let (mut lo, mut hi) = (0usize, 0usize);
            (0..samples.len())
                .map(|i| {
                    while lo < i && s[i] - s[lo + 1] >= half {
                        lo += 1;
                    }
                    hi = hi.max(i);
                    while hi + 1 < samples.len() && s[hi] - s[i] < half {
                        hi += 1;
                    }
                    (s[hi] - s[lo] >= half).then_some((lo, hi))
                })
                .collect()
        };
        let mut heading_rad = Vec::with_capacity(samples.len());
        let horizontal = |x: &gnss::Sample| {
            0.5 * (x.sigma_position_m[0].powi(2) + x.sigma_position_m[1].powi(2))
        };
        let heading_fit = |a: usize, b: usize| {
            let (dx, rx) = slope(&samples[a..=b], &s[a..=b], |x| x.position_m[0], horizontal)?;
            let (dy, ry) = slope(&samples[a..=b], &s[a..=b], |x| x.position_m[1], horizontal)?;
            Some((dx.atan2(dy), rx + ry))
        };
        let vertical = |x: &gnss::Sample| x.sigma_position_m[2].powi(2);
        let pitch_fit = |a: usize, b: usize| {
            let (dz, r) = slope(&samples[a..=b], &s[a..=b], |x| x.position_m[2], vertical)?;
            Some((dz.atan(), r))
        };
        for (i, w) in windows(opts.heading_baseline_m).into_iter().enumerate() {
            let quarter = 0.25 * opts.heading_baseline_m;
            let fit = w.and_then(|(a, b)| {
                kink_aware(
                    (a, i, b),
                    (&s, &epochs),
                    quarter,
                    KINK_HEADING_RAD,
                    heading_fit,
                )
            });
            let h = fit.unwrap_or(samples[i].heading_rad);
            let h = match heading_rad.last() {
                Some(&prev) => prev + crate::pose::wrap_rad(h - prev),
                None => h,
            };
            heading_rad.push(h);
        }
        let mut pitch_rad = Vec::with_capacity(samples.len());
        let mut pitch_doubt = Vec::with_capacity(samples.len());
        for (i, w) in windows(opts.pitch_baseline_m).into_iter().enumerate() {
            let fit = w.and_then(|(a, b)| Some((pitch_fit(a, b)?.0, a, b)));
            match fit {
                Some((p, a, b)) => {
                    // The chord's ends err independently by the track's vertical doubt.
                    let sigma =
                        std::f64::consts::SQRT_2 * samples[i].sigma_position_m[2] / (s[b] - s[a]);
                    let shared_s = (b - a) as f64 * step_ns as f64 * 1e-9;
                    pitch_rad.push(p);
                    pitch_doubt.push((sigma, shared_s));
                }
                None => {
                    pitch_rad.push(samples[i].pitch_rad);
                    pitch_doubt.push((NO_CHORD_PITCH_SIGMA_RAD, 0.0));
                }
            }
        }
        TrackAttitude {
            start_ns,
            step_ns,
            heading_rad,
            pitch_rad,
            pitch_doubt,
        }
    }

    /// The doubt of the pitch at `t` (the nearest sample's): one-sigma, radians, and the seconds
    /// of track whose instants share its error (one chord spans them; zero where there is no
    /// chord). A chord over 10 m of a 2 cm track doubts its pitch by 0.16 degrees.
    pub fn pitch_doubt(&self, t: GpsTime) -> (f64, f64) {
        let x = ((t.as_nanos() - self.start_ns) as f64 / self.step_ns as f64).max(0.0);
        let i = (x.round() as usize).min(self.pitch_doubt.len().saturating_sub(1));
        self.pitch_doubt
            .get(i)
            .copied()
            .unwrap_or((NO_CHORD_PITCH_SIGMA_RAD, 0.0))
    }

    /// Heading and pitch at `t`, radians, interpolated; clamped to the track's ends.
    #[inline]
    pub fn at(&self, t: GpsTime) -> (f64, f64) {
        let n = self.heading_rad.len();
        if n == 0 {
            return (0.0, 0.0);
        }
        let x = ((t.as_nanos() - self.start_ns) as f64 / self.step_ns as f64).max(0.0);
        let i = (x as usize).min(n - 1);
        let j = (i + 1).min(n - 1);
        let w = (x - i as f64).min(1.0);
        let lerp = |v: &[f64]| v[i] + w * (v[j] - v[i]);
        (lerp(&self.heading_rad), lerp(&self.pitch_rad))
    }
}

/// Heading difference between a window's halves that marks a turn's start inside it, radians
/// (noise between 4 m half-windows of a 1 cm track is about 0.3 degrees).
const KINK_HEADING_RAD: f64 = 1.0 * std::f64::consts::PI / 180.0;

/// Largest RMS residual of a half-window that is still a line, metres (twice two
/// half-windows' sum of squares for heading).
const LINE_RMS_M: f64 = 0.02;

/// Fewest epochs of the trajectory a half window spans to be judged a line: a car at 8 m/s
/// crosses a 4 m half in half a second, between two epochs of a 1 Hz receiver.
const MIN_HALF_EPOCHS: usize = 3;

/// Most samples one fit uses: a longer window (a long stop) is thinned evenly.
const MAX_FIT_SAMPLES: usize = 64;

/// Weighted least-squares line of `value` against travel `s` over `samples`, weights the
/// inverse of `variance`: samples of a float or bridged stretch count for little beside
/// fixed ones. Returns the slope and the mean square residual, metres² (a smoothed track on
/// a straight leaves millimetres, the arc of a turn decimetres); `None` without spread in
/// travel.
fn slope(
    samples: &[gnss::Sample],
    s: &[f64],
    value: impl Fn(&gnss::Sample) -> f64,
    variance: impl Fn(&gnss::Sample) -> f64,
) -> Option<(f64, f64)> {
    let step = samples.len().div_ceil(MAX_FIT_SAMPLES).max(1);
    let pick = || (0..samples.len()).step_by(step);
    let w = |i: usize| 1.0 / variance(&samples[i]).max(1e-8);
    let (mut sw, mut ss, mut sv) = (0.0, 0.0, 0.0);
    for i in pick() {
        let wi = w(i);
        sw += wi;
        ss += wi * s[i];
        sv += wi * value(&samples[i]);
    }
    let (s0, v0) = (ss / sw, sv / sw);
    let (mut num, mut den) = (0.0, 0.0);
    for i in pick() {
        let wi = w(i);
        let ds = s[i] - s0;
        num += wi * ds * (value(&samples[i]) - v0);
        den += wi * ds * ds;
    }
    if !(den > 0.0 && sw.is_finite()) {
        return None;
    }
    let b = num / den;
    let n = pick().count() as f64;
    let ms = pick()
        .map(|i| (value(&samples[i]) - v0 - b * (s[i] - s0)).powi(2))
        .sum::<f64>()
        / n;
    Some((b, ms))
}

/// The slope of the track at `i` from the window `a..=b`: the whole window's line, unless a
/// kink (a turn's start or a slope's edge) lies inside it: then the half before or after `i`
/// on which a line still fits, and which differs from the whole by more than `kink`, is the
/// one the vehicle is on. When both halves fit but disagree, the one with the smaller
/// residual (the other holds the kink near its end). A half is judged only over
/// [`MIN_HALF_EPOCHS`] epochs of the trajectory: between two, its motion model interpolates a
/// line whatever the vehicle did, and on a car's steady arc each half would be one, a quarter
/// of the window's turn off the tangent. `fit` gives the slope (of any form) and the fit's
/// mean square residual.
fn kink_aware(
    (a, i, b): (usize, usize, usize),
    (s, epochs): (&[f64], &[usize]),
    min_half_m: f64,
    kink: f64,
    fit: impl Fn(usize, usize) -> Option<(f64, f64)>,
) -> Option<f64> {
    let (whole, _) = fit(a, b)?;
    let long =
        |x: usize, y: usize| s[y] - s[x] >= min_half_m && epochs[y] - epochs[x] >= MIN_HALF_EPOCHS;
    // A half is a candidate only with travel and epochs enough for a line, and only where a
    // line fits (not on the arc of a turn, where the whole window's symmetry is what is right).
    let half = |x: usize, y: usize| {
        long(x, y)
            .then(|| fit(x, y))
            .flatten()
            .filter(|&(_, ms)| ms <= LINE_RMS_M * LINE_RMS_M)
    };
    let (before, after) = (half(a, i), half(i, b));
    let differ = |x: f64| (crate::pose::wrap_rad(x - whole)).abs() > kink;
    match (before, after) {
        (Some((x, rx)), Some((y, ry))) if (crate::pose::wrap_rad(x - y)).abs() > kink => {
            Some(if rx <= ry { x } else { y })
        }
        (Some((x, _)), None) if differ(x) && long(i, b) => Some(x),
        (None, Some((y, _))) if differ(y) && long(a, i) => Some(y),
        _ => Some(whole),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_util::trajectory;

    fn at(att: &TrackAttitude, t_s: f64) -> (f64, f64) {
        att.at(GpsTime::from_nanos(
            1_300_000_000_000_000_000 + (t_s * 1e9) as i64,
        ))
    }

    /// On a circle of 10 m radius at 1.2 m/s, and up a 5 % slope, the track attitude is the
    /// tangent (the window is symmetric): to 0.3 degrees of heading (the smoothed 1 Hz track
    /// cuts the circle's corners a little) and 0.05 degrees of pitch.
    #[test]
    fn circle_and_slope() {
        let (r, w) = (10.0, 0.12);
        let traj = trajectory(60, |t| {
            [
                r * (w * t).sin(),
                r * (1.0 - (w * t).cos()),
                0.05 * r * w * t,
            ]
        });
        let att = TrackAttitude::new(&traj, &ChordOptions::default());
        for t in [15.0, 25.0, 35.0, 45.0] {
            let (h, p) = at(&att, t);
            let want = (w * t).rem_euclid(std::f64::consts::TAU);
            let err = crate::pose::wrap_rad(h - (std::f64::consts::FRAC_PI_2 - want));
            assert!(
                err.abs() < 0.3f64.to_radians(),
                "t {t}: {}",
                err.to_degrees()
            );
            assert!(
                (p - 0.05f64.atan()).abs() < 0.05f64.to_radians(),
                "t {t}: {}",
                p.to_degrees()
            );
        }
    }

    /// A straight north, then a turn east: a metre before the turn the heading is still north
    /// (the half window behind is the line), where the plain 8 m line would be turned already.
    #[test]
    fn turn_start_does_not_turn_early() {
        let v = 1.2;
        let (t_turn, r) = (30.0, 5.0);
        let traj = trajectory(50, |t| {
            if t <= t_turn {
                [0.0, v * t, 0.0]
            } else {
                let a = v * (t - t_turn) / r;
                [r * (1.0 - a.cos()), v * t_turn + r * a.sin(), 0.0]
            }
        });
        let att = TrackAttitude::new(&traj, &ChordOptions::default());
        let (h, _) = at(&att, t_turn - 1.0 / v);
        assert!(h.to_degrees().abs() < 0.5, "{}", h.to_degrees());
    }

    /// A car at 8 m/s on steady arcs of 30 m and 100 m radius with RTK fixes each second:
    /// each 4 m half window is half a second between two epochs, a line whatever the track
    /// did, and the halves disagree by 2-8 degrees; neither is taken for the vehicle's side
    /// of a kink, and the heading is the tangent to 0.3 degrees (judging halves of fewer
    /// epochs, the one that fits a little better was taken: 0.9-1.6 degrees off on the
    /// 100 m arc).
    #[test]
    fn a_wide_steady_arc_keeps_the_tangent() {
        for r in [30.0, 100.0] {
            let w = 8.0 / r;
            let traj = crate::test_util::car_trajectory(30, |t| {
                [r * (w * t).sin(), r * (1.0 - (w * t).cos()), 0.0]
            });
            let att = TrackAttitude::new(&traj, &ChordOptions::default());
            for k in 0..=24 {
                let t = 8.0 + 0.5 * k as f64;
                let (h, _) = at(&att, t);
                let err = crate::pose::wrap_rad(h - (std::f64::consts::FRAC_PI_2 - w * t));
                assert!(
                    err.abs() < 0.3f64.to_radians(),
                    "r {r} t {t}: {}",
                    err.to_degrees()
                );
            }
        }
    }

    /// A 20 m walk north on a float solution (5 cm) and then an hour standing on a fixed one
    /// (1 cm), the fixes wandering by a centimetre and a half over 15 s (seeded): through the
    /// stand the heading stays the way in. With the stand's wander counted as travel, the
    /// window's half after an instant was a line of wander alone, taken for the vehicle's side
    /// of a kink: the heading pointed anywhere, 73 degrees off here (on an hour-long simulated
    /// drive it was the chain's seed, and its Gauss-Newton diverged).
    #[test]
    fn a_long_stand_keeps_the_heading_of_the_way_in() {
        use gnss::FixQuality;
        // Seeded uniform draws in [-0.5, 0.5).
        let mut state = 0x2545_F491_4F6C_DD1Du64;
        let mut draw = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        // The stand's fix error: white 5 mm and a bias of 1.5 cm correlated over 15 s, as
        // a receiver's multipath leaves it.
        let (mut bias, keep) = ([0.0f64; 3], (-1.0f64 / 15.0).exp());
        let fixes: Vec<gnss::Fix> = (0..=3620)
            .map(|i| {
                if i <= 20 {
                    let p = [0.0, i as f64, 0.0];
                    crate::test_util::fix(i, p, FixQuality::RtkFloat, [0.05, 0.1], 0)
                } else {
                    for b in &mut bias {
                        *b = keep * *b + (1.0 - keep * keep).sqrt() * 0.052 * draw();
                    }
                    let p = [
                        bias[0] + 0.017 * draw(),
                        20.0 + bias[1] + 0.017 * draw(),
                        bias[2] + 0.017 * draw(),
                    ];
                    crate::test_util::fix(i, p, FixQuality::RtkFixed, [0.01, 0.02], 0)
                }
            })
            .collect();
        let opts = gnss::EstimateOptions {
            crs: gnss::CrsChoice::Enu,
            ..Default::default()
        };
        let traj = gnss::estimate(&[fixes], &opts).unwrap().0;
        let att = TrackAttitude::new(&traj, &ChordOptions::default());
        let worst = (0..360)
            .map(|k| {
                let t = 30.0 + 10.0 * k as f64;
                (crate::pose::wrap_rad(at(&att, t).0).abs().to_degrees(), t)
            })
            .fold((0.0, 0.0), |a, b| if b.0 > a.0 { b } else { a });
        assert!(worst.0 < 1.0, "{worst:?}");
    }

    /// The pitch's doubt follows its chord: on the move, the track's vertical doubt over 10 m
    /// of travel, shared by the 10 m's seconds; standing before setting off, one chord serves
    /// the whole stop and what follows, so its seconds cover the stop.
    #[test]
    fn pitch_doubt_is_the_chords() {
        let v = 1.0;
        let traj = trajectory(60, |t| [0.0, v * (t - 10.0).max(0.0), 0.0]);
        let att = TrackAttitude::new(&traj, &ChordOptions::default());
        let t = |s: f64| GpsTime::from_nanos(1_300_000_000_000_000_000 + (s * 1e9) as i64);
        let (sigma, shared_s) = att.pitch_doubt(t(35.0));
        let up_m = traj.at(t(35.0)).unwrap().sigma_position_m[2];
        let want = std::f64::consts::SQRT_2 * up_m / 10.0;
        assert!((sigma / want - 1.0).abs() < 0.05, "{sigma} {want}");
        assert!((shared_s - 10.0 / v).abs() < 0.2, "{shared_s}");
        let (standing, shared_s) = att.pitch_doubt(t(2.0));
        assert!(standing.is_finite() && standing > 0.0);
        assert!(shared_s > 10.0, "{shared_s}");
    }
}

/// The examples of the items above, run as tests (their module is private, so rustdoc cannot run them).
#[cfg(test)]
mod examples {
    /// `TrackAttitude::new`.
    #[test]
    fn trackattitude_new() {
        use crate::attitude::{ChordOptions, TrackAttitude};
        // A cart going north-east at 1 m/s on level ground, RTK fixes each second.
        let d = 1.0 / 2f64.sqrt();
        let traj = crate::test_util::trajectory(20, |t| [d * t, d * t, 0.0]);
        let att = TrackAttitude::new(&traj, &ChordOptions::default());
        let (h, p) = att.at(timebase::GpsTime::from_nanos(
            traj.start().as_nanos() + 10_000_000_000,
        ));
        assert!((h.to_degrees() - 45.0).abs() < 0.01 && p.to_degrees().abs() < 0.01);
    }
}
