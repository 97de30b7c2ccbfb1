//! The smoothed trajectory, queried at any instant.
//!
//! Knots are the smoother's estimates (one per filter step) expressed in the output CRS.
//! Between knots, position is the Hermite curve through the two knots' states: cubic through
//! positions and velocities for the constant-velocity model, quintic through positions,
//! velocities and accelerations for the constant-acceleration model. Either is exactly the
//! smoother's estimate given the two states, so queries between fixes are consistent with the
//! filter. Its uncertainty adds the model's bridge variance (`psd T³ s³(1-s)³ / 3`, or
//! `psd T⁵ s⁵(1-s)⁵ / 20`) to the knots' (so a gap's sigma grows toward its middle as it
//! should). Heading and pitch come from the velocity while the antenna
//! moves fast enough and are held through stops.

use serde::Serialize;
use timebase::GpsTime;

use crate::angle::atan2;
use crate::crs::Crs;
use crate::fix::accuracy_percent;
use crate::motion::{Dynamics, MotionModel};

/// One knot of the trajectory, in the output CRS.
#[derive(Clone, Debug, Serialize)]
pub(crate) struct Knot {
    pub t: GpsTime,
    /// Position, CRS metres.
    pub p: [f64; 3],
    /// Velocity, CRS metres per second.
    pub v: [f64; 3],
    /// Acceleration, CRS metres per second squared (zero with constant-velocity dynamics).
    pub a: [f64; 3],
    /// Position variance per CRS axis, m².
    pub var_p: [f64; 3],
    /// Velocity variance per CRS axis, (m/s)².
    pub var_v: [f64; 3],
    /// Acceleration variance per CRS axis, (m/s²)² (zero with constant-velocity dynamics).
    pub var_a: [f64; 3],
    /// The part of `var_p` that is a source's slowly varying bias, per CRS axis, m².
    pub bias_var_p: [f64; 3],
    /// That part's correlation time, seconds (zero where the error is white).
    pub bias_tau_s: f64,
    /// Heading, radians clockwise from grid north, held through stops.
    pub heading_rad: f64,
    pub heading_sigma_rad: f64,
    /// Pitch, radians, nose up positive, held when slow.
    pub pitch_rad: f64,
    pub pitch_sigma_rad: f64,
    /// Whether heading and pitch at this knot come from its own velocity.
    pub heading_live: bool,
    pub pitch_live: bool,
    pub stationary: bool,
    /// Bit i set: source i contributed a fix accepted at this knot.
    pub sources: u32,
    /// Grid scale factor (grid metres per true metre) at the knot.
    pub grid_scale: f64,
}

/// The part of a knot's position error that is a source's slowly varying bias
/// ([`Trajectory::knot_biases`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct KnotBias {
    /// One-sigma of the bias part per CRS axis, metres (at most the knot's own sigma).
    pub sigma_m: [f64; 3],
    /// Its correlation time, seconds (zero where the error is white).
    pub tau_s: f64,
}

/// The trajectory at one instant. Positions and velocities are in the trajectory's CRS: x east
/// (easting), y north (northing), z up (ellipsoidal height), metres.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Sample {
    /// The instant.
    pub time: GpsTime,
    /// Position, CRS metres.
    pub position_m: [f64; 3],
    /// Velocity, CRS metres per second.
    pub velocity_mps: [f64; 3],
    /// One-sigma position per CRS axis, metres.
    pub sigma_position_m: [f64; 3],
    /// Heading of the motion, radians clockwise from the CRS's grid north (+y), `[-π, π]`.
    pub heading_rad: f64,
    /// One-sigma heading, radians.
    pub sigma_heading_rad: f64,
    /// Pitch of the motion, radians, climbing positive.
    pub pitch_rad: f64,
    /// One-sigma pitch, radians.
    pub sigma_pitch_rad: f64,
    /// True when heading is held from an earlier (or, at the start, a later) motion because the
    /// antenna is stationary or too slow to tell.
    pub heading_held: bool,
    /// Whether the antenna stands still here (zero-velocity detected).
    pub stationary: bool,
    /// olp's confidence percentage of the horizontal sigma: 0.5 m = 100 %, 11 m = 0 %.
    pub confidence_pct: f64,
    /// Sources (bit i = source i) that contributed to the nearest knot.
    pub sources: u32,
    /// Grid metres per true metre here (1 in an ENU frame; about 0.9996 near a UTM central
    /// meridian).
    pub grid_scale: f64,
}

impl Sample {
    /// The one-sigma position error in 3D, metres: the root sum of squares of the per-axis
    /// sigmas (what the verdict and the report page call the trajectory's sigma).
    ///
    /// ```
    /// let s = lidarfuse_gnss::Sample { sigma_position_m: [0.02, 0.02, 0.01], ..Default::default() };
    /// assert!((s.sigma_3d_m() - 0.03).abs() < 1e-12);
    /// ```
    pub fn sigma_3d_m(&self) -> f64 {
        let [x, y, z] = self.sigma_position_m;
        (x * x + y * y + z * z).sqrt()
    }
}

/// A smoothed trajectory: knots in a CRS, queried with [`Trajectory::at`] or, faster for
/// increasing times, a [`Cursor`].
#[derive(Clone, Debug)]
pub struct Trajectory {
    pub(crate) knots: Vec<Knot>,
    pub(crate) crs: Crs,
    pub(crate) model: MotionModel,
    pub(crate) min_heading_speed_mps: f64,
    pub(crate) min_pitch_speed_mps: f64,
}

impl Trajectory {
    /// The first instant with an estimate.
    pub fn start(&self) -> GpsTime {
        self.knots[0].t
    }

    /// The last instant with an estimate.
    pub fn end(&self) -> GpsTime {
        self.knots[self.knots.len() - 1].t
    }

    /// The CRS positions are in.
    pub fn crs(&self) -> &Crs {
        &self.crs
    }

    /// Number of knots (filter epochs).
    pub fn len(&self) -> usize {
        self.knots.len()
    }

    /// Whether there are no knots (never true for a trajectory from [`crate::estimate`]).
    pub fn is_empty(&self) -> bool {
        self.knots.is_empty()
    }

    /// The samples at the knots themselves (the smoother's estimates at the fix epochs).
    pub fn knot_samples(&self) -> impl Iterator<Item = Sample> + '_ {
        (0..self.knots.len()).map(|i| {
            let k = i.min(self.knots.len().saturating_sub(2));
            self.eval(k, self.knots[i].t)
        })
    }

    /// The part of each knot's position error that is a source's slowly varying bias (a
    /// phone's, an RTK float solution's), in knot order as [`Trajectory::knot_samples`]: what a
    /// knot shares with its neighbours, so that a consumer weighing the knots as independent
    /// measurements counts it once per correlation time, not once per knot.
    ///
    /// ```
    /// use lidarfuse_gnss::{estimate, Fix, FixQuality, Geodetic, Sigma, SigmaOrigin};
    /// use timebase::GpsTime;
    /// // Walking north at 1 m/s: RTK for the first 20 s, a phone (3 m) throughout 60 s.
    /// let fix = |i: i64, quality, sigma_m: f64| Fix::new(
    ///     GpsTime::from_nanos(1_300_000_000_000_000_000 + i * 1_000_000_000),
    ///     Geodetic { lat_deg: 47.0 + i as f64 / 111_200.0, lon_deg: 19.0, height_m: 100.0 },
    ///     quality,
    ///     Sigma { east_m: sigma_m, north_m: sigma_m, up_m: 2.0 * sigma_m, origin: SigmaOrigin::Receiver },
    ///     0,
    ///     1,
    /// );
    /// let rtk: Vec<Fix> = (0..20).map(|i| fix(i, FixQuality::RtkFixed, 0.02)).collect();
    /// let phone: Vec<Fix> = (0..60).map(|i| fix(i, FixQuality::Single, 3.0)).collect();
    /// let (traj, _) = estimate(&[rtk, phone], &Default::default()).unwrap();
    /// let (samples, biases): (Vec<_>, Vec<_>) = traj.knot_samples().zip(traj.knot_biases()).unzip();
    /// // Under RTK the phone's bias explains next to nothing; on the phone alone, most of it.
    /// assert!(biases[5].sigma_m[1] < 0.5 * samples[5].sigma_position_m[1]);
    /// assert!(biases[50].sigma_m[1] > 0.5 * samples[50].sigma_position_m[1]);
    /// assert_eq!(biases[50].tau_s, 60.0);
    /// ```
    pub fn knot_biases(&self) -> impl Iterator<Item = KnotBias> + '_ {
        self.knots.iter().map(|k| KnotBias {
            sigma_m: k.bias_var_p.map(f64::sqrt),
            tau_s: k.bias_tau_s,
        })
    }

    /// The trajectory at `t`; `None` outside `[start, end]`.
    pub fn at(&self, t: GpsTime) -> Option<Sample> {
        self.cursor().at(t)
    }

    /// A cursor for many queries; increasing times are found in O(1).
    pub fn cursor(&self) -> Cursor<'_> {
        Cursor { traj: self, seg: 0 }
    }

    /// Evaluates segment `k` (knots k and k+1) at `t`. Always inlined: per-point callers need
    /// the whole query in their loop (measured: 17 against 32 M queries/s when it was not).
    #[inline(always)]
    fn eval(&self, k: usize, t: GpsTime) -> Sample {
        let a = &self.knots[k];
        let Some(b) = self.knots.get(k + 1) else {
            return self.single(a);
        };
        let big_t = (b.t.as_nanos() - a.t.as_nanos()) as f64 * 1e-9;
        let tau = (t.as_nanos() - a.t.as_nanos()) as f64 * 1e-9;
        let s = if big_t > 0.0 {
            (tau / big_t).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let (h, d) = match self.model.dynamics {
            Dynamics::ConstantVelocity => cubic_weights(s),
            Dynamics::ConstantAcceleration => quintic_weights(s),
        };
        let (t1, t2) = (big_t, big_t * big_t);
        let inv_t = if big_t > 0.0 { 1.0 / big_t } else { 0.0 };
        let ca = self.model.dynamics == Dynamics::ConstantAcceleration;
        let bridge = if big_t > 0.0 {
            self.model.bridge_variance_per_psd(big_t, s)
        } else {
            0.0
        };
        let (wv0, wv1, wa0, wa1) = (h[1] * t1, h[4] * t1, h[2] * t2, h[5] * t2);
        let mut p = [0.0; 3];
        let mut v = [0.0; 3];
        let mut sig = [0.0; 3];
        for i in 0..3 {
            let (v0, v1) = (a.v[i] * t1, b.v[i] * t1);
            p[i] = h[0] * a.p[i] + h[1] * v0 + h[3] * b.p[i] + h[4] * v1;
            let mut dv = d[0] * a.p[i] + d[1] * v0 + d[3] * b.p[i] + d[4] * v1;
            // The knots' position variances interpolated linearly (an upper bound for
            // correlated neighbours), what their velocity (and acceleration) doubts carry into
            // the curve, and the model's bridge between two known states.
            let mut var = (1.0 - s) * a.var_p[i]
                + s * b.var_p[i]
                + wv0 * wv0 * a.var_v[i]
                + wv1 * wv1 * b.var_v[i]
                + self.model.psd(i) * bridge;
            if ca {
                let (a0, a1) = (a.a[i] * t2, b.a[i] * t2);
                p[i] += h[2] * a0 + h[5] * a1;
                dv += d[2] * a0 + d[5] * a1;
                var += wa0 * wa0 * a.var_a[i] + wa1 * wa1 * b.var_a[i];
            }
            v[i] = dv * inv_t;
            sig[i] = var.sqrt();
        }
        let near = if s < 0.5 { a } else { b };
        // sqrt of the sum rather than hypot: no overflow is possible here and it is 5x faster.
        let speed_h = (v[0] * v[0] + v[1] * v[1]).sqrt();
        let var_vh = 0.5 * ((1.0 - s) * (a.var_v[0] + a.var_v[1]) + s * (b.var_v[0] + b.var_v[1]));
        let live = a.heading_live && b.heading_live && speed_h >= self.min_heading_speed_mps;
        let (heading, sigma_heading) = if live {
            (atan2(v[0], v[1]), var_vh.sqrt() / speed_h)
        } else {
            (near.heading_rad, near.heading_sigma_rad)
        };
        let pitch_live = a.pitch_live && b.pitch_live && speed_h >= self.min_pitch_speed_mps;
        let (pitch, sigma_pitch) = if pitch_live {
            let var_vu = (1.0 - s) * a.var_v[2] + s * b.var_v[2];
            (atan2(v[2], speed_h), var_vu.sqrt() / speed_h)
        } else {
            (near.pitch_rad, near.pitch_sigma_rad)
        };
        Sample {
            time: t,
            position_m: p,
            velocity_mps: v,
            sigma_position_m: sig,
            heading_rad: heading,
            sigma_heading_rad: sigma_heading,
            pitch_rad: pitch,
            sigma_pitch_rad: sigma_pitch,
            heading_held: !live,
            stationary: a.stationary && b.stationary,
            confidence_pct: accuracy_percent((sig[0] * sig[0] + sig[1] * sig[1]).sqrt()),
            sources: near.sources,
            grid_scale: near.grid_scale,
        }
    }

    fn single(&self, a: &Knot) -> Sample {
        let sig = a.var_p.map(f64::sqrt);
        Sample {
            time: a.t,
            position_m: a.p,
            velocity_mps: a.v,
            sigma_position_m: sig,
            heading_rad: a.heading_rad,
            sigma_heading_rad: a.heading_sigma_rad,
            pitch_rad: a.pitch_rad,
            sigma_pitch_rad: a.pitch_sigma_rad,
            heading_held: !a.heading_live,
            stationary: a.stationary,
            confidence_pct: accuracy_percent(sig[0].hypot(sig[1])),
            sources: a.sources,
            grid_scale: a.grid_scale,
        }
    }
}

/// Cubic Hermite weights at `s` (0..1) for `(p0, v0 T, a0 T², p1, v1 T, a1 T²)` and their
/// derivatives in `s` (the acceleration weights are zero: constant velocity).
#[inline]
fn cubic_weights(s: f64) -> ([f64; 6], [f64; 6]) {
    let (s2, s3) = (s * s, s * s * s);
    (
        [
            2.0 * s3 - 3.0 * s2 + 1.0,
            s3 - 2.0 * s2 + s,
            0.0,
            3.0 * s2 - 2.0 * s3,
            s3 - s2,
            0.0,
        ],
        [
            6.0 * (s2 - s),
            3.0 * s2 - 4.0 * s + 1.0,
            0.0,
            6.0 * (s - s2),
            3.0 * s2 - 2.0 * s,
            0.0,
        ],
    )
}

/// Quintic Hermite weights at `s` for `(p0, v0 T, a0 T², p1, v1 T, a1 T²)` and their
/// derivatives in `s` (constant acceleration).
#[inline]
fn quintic_weights(s: f64) -> ([f64; 6], [f64; 6]) {
    let (s2, s3) = (s * s, s * s * s);
    let (s4, s5) = (s2 * s2, s2 * s3);
    (
        [
            1.0 - 10.0 * s3 + 15.0 * s4 - 6.0 * s5,
            s - 6.0 * s3 + 8.0 * s4 - 3.0 * s5,
            0.5 * (s2 - 3.0 * s3 + 3.0 * s4 - s5),
            10.0 * s3 - 15.0 * s4 + 6.0 * s5,
            -4.0 * s3 + 7.0 * s4 - 3.0 * s5,
            0.5 * (s3 - 2.0 * s4 + s5),
        ],
        [
            -30.0 * s2 + 60.0 * s3 - 30.0 * s4,
            1.0 - 18.0 * s2 + 32.0 * s3 - 15.0 * s4,
            0.5 * (2.0 * s - 9.0 * s2 + 12.0 * s3 - 5.0 * s4),
            30.0 * s2 - 60.0 * s3 + 30.0 * s4,
            -12.0 * s2 + 28.0 * s3 - 15.0 * s4,
            0.5 * (3.0 * s2 - 8.0 * s3 + 5.0 * s4),
        ],
    )
}

/// Queries a [`Trajectory`] remembering the last segment, so increasing times (per-point
/// georeferencing) cost O(1) each; any time order stays correct.
pub struct Cursor<'a> {
    traj: &'a Trajectory,
    seg: usize,
}

impl Cursor<'_> {
    /// The trajectory at `t`; `None` outside `[start, end]`.
    #[inline(always)]
    pub fn at(&mut self, t: GpsTime) -> Option<Sample> {
        let knots = &self.traj.knots;
        let n = knots.len();
        if n == 0 || t < knots[0].t || t > knots[n - 1].t {
            return None;
        }
        if n == 1 {
            return Some(self.traj.single(&knots[0]));
        }
        let last_seg = n - 2;
        let mut k = self.seg.min(last_seg);
        if t < knots[k].t {
            k = knots
                .partition_point(|x| x.t <= t)
                .saturating_sub(1)
                .min(last_seg);
        } else {
            // Walk a few segments forward, then give up and search.
            let mut steps = 0;
            while k < last_seg && knots[k + 1].t <= t {
                k += 1;
                steps += 1;
                if steps == 8 {
                    k = knots
                        .partition_point(|x| x.t <= t)
                        .saturating_sub(1)
                        .min(last_seg);
                    break;
                }
            }
        }
        self.seg = k;
        Some(self.traj.eval(k, t))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn knot(t_s: f64, p: f64, v: f64, a: f64) -> Knot {
        Knot {
            t: GpsTime::from_nanos((t_s * 1e9) as i64),
            p: [p, 0.0, 0.0],
            v: [v, 0.0, 0.0],
            a: [a, 0.0, 0.0],
            var_p: [0.0; 3],
            var_v: [0.0; 3],
            var_a: [0.0; 3],
            bias_var_p: [0.0; 3],
            bias_tau_s: 0.0,
            heading_rad: 0.0,
            heading_sigma_rad: 0.0,
            pitch_rad: 0.0,
            pitch_sigma_rad: 0.0,
            heading_live: true,
            pitch_live: true,
            stationary: false,
            sources: 1,
            grid_scale: 1.0,
        }
    }

    /// Each Hermite curve reproduces the motion its model holds: the cubic a constant velocity,
    /// the quintic a constant acceleration, exactly.
    #[test]
    fn hermite_curves_reproduce_their_motion() {
        let crs = crate::Crs::Enu(crate::EnuFrame::new(crate::Geodetic::default()));
        let mk = |model: MotionModel, knots: Vec<Knot>| Trajectory {
            knots,
            crs: crs.clone(),
            model,
            min_heading_speed_mps: 0.3,
            min_pitch_speed_mps: 0.5,
        };
        let (a, v0) = (0.8, 2.0);
        let pos = |t: f64| 5.0 + v0 * t + 0.5 * a * t * t;
        let ca = mk(
            MotionModel::CAR.with_dynamics(Dynamics::ConstantAcceleration),
            vec![
                knot(0.0, pos(0.0), v0, a),
                knot(3.0, pos(3.0), v0 + 3.0 * a, a),
            ],
        );
        let cv = mk(
            MotionModel::CAR,
            vec![knot(0.0, 1.0, 1.5, 0.0), knot(3.0, 5.5, 1.5, 0.0)],
        );
        for i in 0..=30 {
            let t = i as f64 * 0.1;
            let at = GpsTime::from_nanos((t * 1e9) as i64);
            let s = ca.at(at).unwrap();
            assert!(
                (s.position_m[0] - pos(t)).abs() < 1e-9
                    && (s.velocity_mps[0] - (v0 + a * t)).abs() < 1e-9,
                "t {t}"
            );
            let s = cv.at(at).unwrap();
            assert!(
                (s.position_m[0] - (1.0 + 1.5 * t)).abs() < 1e-9
                    && (s.velocity_mps[0] - 1.5).abs() < 1e-9
            );
        }
    }

    /// Per-point georeferencing shares one trajectory across threads.
    #[test]
    fn trajectory_and_crs_are_send_and_sync() {
        fn shared<T: Send + Sync>() {}
        shared::<super::Trajectory>();
        shared::<crate::Crs>();
    }
}
