//! From the fixes of one or more logs to a smoothed [`Trajectory`]: merge (or select, as olp
//! did), detect stops, filter forward, smooth backward, express in the output CRS.

use nalgebra::{Matrix3, Vector3};
use serde::Serialize;
use timebase::GpsTime;

use crate::crs::{Backend, CrsChoice};
use crate::filter::{
    self, BiasModel, Cov, FilterConfig, Forward, Measurement, Outcome, GATE_999, MAX_BIASED,
};
use crate::fix::{accuracy_percent, Fix, FixQuality};
use crate::geodesy::{EnuFrame, Geodetic};
use crate::motion::{Dynamics, MotionModel};
use crate::stationary;
use crate::trajectory::{Knot, Trajectory};
use crate::{Error, Result};

/// How several logs become one trajectory.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum FusionMode {
    /// Every source's fixes in one filter, each weighted by its own covariance.
    #[default]
    Fuse,
    /// olp's rule, for comparison: in each epoch (one second), only the source whose fix has the
    /// best accuracy percentage is used.
    Select,
}

/// Settings of [`estimate`]. The defaults suit a pushed cart with an RTK receiver and a phone.
#[derive(Clone, Debug)]
pub struct EstimateOptions {
    /// The output CRS.
    pub crs: CrsChoice,
    /// Heights asked for over the CRS's own (`None`: what the CRS says, ellipsoidal unless a
    /// compound CRS names a vertical one). Asking ellipsoidal of a compound CRS is an error.
    pub heights: Option<crate::Heights>,
    /// Which projection library.
    pub backend: Backend,
    /// Process noise.
    pub motion: MotionModel,
    /// Fuse or select.
    pub fusion: FusionMode,
    /// Reject fixes whose innovation fails the 99.9 % chi-square gate.
    pub gating: bool,
    /// Run the Rauch-Tung-Striebel smoother after the forward filter (off: the forward filter's
    /// real-time estimate, for comparison or live use).
    pub smooth: bool,
    /// Restart the filter when no fix was accepted for this long although fixes came, seconds.
    pub restart_after_s: f64,
    /// Apply zero-velocity updates where the antenna is detected standing still.
    pub zero_velocity: bool,
    /// Below this speed the antenna counts as standing, m/s.
    pub stationary_speed_mps: f64,
    /// Window of the stationary test, seconds.
    pub stationary_window_s: f64,
    /// Heading comes from the velocity above this horizontal speed, m/s; it is held below.
    pub min_heading_speed_mps: f64,
    /// Pitch comes from the velocity above this horizontal speed, m/s; it is held below.
    pub min_pitch_speed_mps: f64,
    /// Heading and pitch come from the velocity only while their one-sigma is below this,
    /// radians; otherwise they are held.
    pub max_attitude_sigma_rad: f64,
    /// Epoch length of [`FusionMode::Select`], seconds (olp: 1 s).
    pub select_epoch_s: f64,
    /// UERE, metres, olp multiplied PDOP with for its accuracy percentage (olp: 0.5 m).
    pub olp_uere_m: f64,
    /// Bias states for low-grade sources.
    pub source_bias: SourceBias,
    /// Velocity updates from the receivers' own speed and course (Doppler).
    pub doppler: Doppler,
    /// Refuse a projected CRS whose area of use does not hold the fixes ([`crate::Crs::check_area`]).
    pub check_area: bool,
}

/// How reported speed and course over ground (NMEA RMC/VTG, a phone's speed and bearing) enter
/// the filter: as a horizontal velocity measurement with a one-sigma per axis, while the speed is
/// high enough for the course to mean something.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Doppler {
    /// Use them at all.
    pub enabled: bool,
    /// Ignore them below this speed, m/s.
    pub min_speed_mps: f64,
    /// One-sigma per axis for RTK, DGPS and PPP receivers, m/s.
    pub precise_sigma_mps: f64,
    /// One-sigma per axis for other sources (phones, stand-alone), m/s.
    pub sigma_mps: f64,
}

impl Default for Doppler {
    /// On above 0.5 m/s; 0.05 m/s for survey receivers, 0.3 m/s for others.
    fn default() -> Self {
        Doppler {
            enabled: true,
            min_speed_mps: 0.5,
            precise_sigma_mps: 0.05,
            sigma_mps: 0.3,
        }
    }
}

/// Correlation time of an RTK float solution's bias, seconds (it wanders until the
/// ambiguities are fixed again, tens of seconds).
const FLOAT_BIAS_TAU_S: f64 = 30.0;

/// How the filter treats sources whose errors are mostly a slowly varying bias (phones,
/// stand-alone receivers): their reported sigma is split into a first-order Gauss-Markov bias
/// (`share` of it) and white noise (the rest, in quadrature), and the bias is estimated as
/// part of the state, for up to two such sources.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SourceBias {
    /// Model biases at all.
    pub enabled: bool,
    /// Sources whose median per-axis horizontal sigma is at least this get bias states, metres.
    pub min_sigma_m: f64,
    /// Share of the reported sigma that is bias (0..1); the white part is `sqrt(1 - share²)`.
    pub share: f64,
    /// Bias correlation time, seconds.
    pub tau_s: f64,
}

impl Default for SourceBias {
    /// On, for sources of 0.5 m per-axis sigma or worse; 80 % of the sigma is bias with a 60 s
    /// correlation time (a phone's error is biased and varies slowly: 2-5 m, more under trees).
    fn default() -> Self {
        SourceBias {
            enabled: true,
            min_sigma_m: 0.5,
            share: 0.8,
            tau_s: 60.0,
        }
    }
}

impl Default for EstimateOptions {
    fn default() -> Self {
        EstimateOptions {
            crs: CrsChoice::Utm,
            heights: None,
            backend: Backend::Proj4rs,
            check_area: true,
            motion: MotionModel::CART,
            fusion: FusionMode::Fuse,
            gating: true,
            smooth: true,
            restart_after_s: 5.0,
            zero_velocity: true,
            stationary_speed_mps: 0.1,
            stationary_window_s: 3.0,
            min_heading_speed_mps: 0.3,
            min_pitch_speed_mps: 0.5,
            max_attitude_sigma_rad: 0.1,
            select_epoch_s: 1.0,
            olp_uere_m: 0.5,
            source_bias: SourceBias::default(),
            doppler: Doppler::default(),
        }
    }
}

/// What the estimate did with one source's fixes.
#[derive(Clone, Debug, Default, Serialize)]
pub struct SourceReport {
    /// Fixes given.
    pub fixes: usize,
    /// Fixes fed to the filter (all in `fuse`; the selected ones in `select`).
    pub used: usize,
    /// Fixes the gate rejected: positions the motion model cannot reach from the trajectory
    /// so far (a jump, a multipath outlier).
    pub rejected: usize,
    /// Log lines of the first rejected fixes (up to 20), for finding them.
    pub rejected_lines: Vec<u64>,
    /// Gaps longer than three times the source's median fix interval.
    pub gaps: usize,
    /// The longest interval without a fix, seconds.
    pub longest_gap_s: f64,
    /// Median and 95th percentile of the horizontal one-sigma (radial), metres.
    pub sigma_h_median_m: f64,
    /// 95th percentile of the horizontal one-sigma, metres.
    pub sigma_h_p95_m: f64,
    /// Fixes per quality name.
    pub qualities: Vec<(String, usize)>,
}

/// What an estimate did.
#[derive(Clone, Debug, Default, Serialize)]
pub struct EstimateReport {
    /// Per source, in the order given.
    pub sources: Vec<SourceReport>,
    /// Filter epochs (distinct fix times).
    pub epochs: usize,
    /// Epochs detected as standing still.
    pub stationary_epochs: usize,
    /// Filter restarts after runs of rejected fixes.
    pub restarts: usize,
    /// Sharp fixes that failed the gate but were explained by a harder manoeuvre than the
    /// motion model's typical one (its noise widened over that interval), and accepted.
    pub manoeuvres: usize,
    /// The output CRS.
    pub crs: String,
    /// Sources whose errors were modelled with bias states.
    pub biased_sources: Vec<usize>,
}

/// Estimates the trajectory from the fixes of each source (`sources[i]` holds the fixes of
/// source `i`, in any order; a `Vec<Fix>` or a slice).
///
/// ```
/// use lidarfuse_gnss::{estimate, EstimateOptions, Fix, FixQuality, Geodetic, Sigma, SigmaOrigin, TimeBase};
/// use timebase::GpsTime;
/// // A receiver walking north at 1 m/s, one fix per second.
/// let fixes: Vec<Fix> = (0..30).map(|i| Fix {
///     time: GpsTime::from_nanos(1_300_000_000_000_000_000 + i * 1_000_000_000),
///     time_base: TimeBase::Gps,
///     position: Geodetic { lat_deg: 47.0 + i as f64 / 111_200.0, lon_deg: 19.0, height_m: 100.0 },
///     quality: FixQuality::RtkFixed,
///     sigma: Sigma { east_m: 0.02, north_m: 0.02, up_m: 0.04, origin: SigmaOrigin::Receiver },
///     dop: Default::default(), reported: Default::default(), satellites: None,
///     speed_mps: None, course_deg: None, source: 0, line: 1,
/// }).collect();
/// let (traj, report) = estimate(&[fixes], &EstimateOptions::default()).unwrap();
/// let s = traj.at(traj.start().add_nanos(10_500_000_000)).unwrap();
/// assert!(s.heading_rad.abs() < 0.05 && (s.velocity_mps[1] - 1.0).abs() < 0.05);
/// assert_eq!(report.epochs, 30);
/// ```
pub fn estimate<S: AsRef<[Fix]>>(
    sources: &[S],
    opts: &EstimateOptions,
) -> Result<(Trajectory, EstimateReport)> {
    if sources.len() > 32 {
        return Err(Error::Config("at most 32 GNSS sources".into()));
    }
    // All fixes in time order; at one instant the sharpest first (the filter gates, restarts
    // and widens for a manoeuvre on the first fix it meets), then by source. Each remembers
    // its source index.
    let mut all: Vec<(usize, &Fix)> = sources
        .iter()
        .enumerate()
        .flat_map(|(i, v)| v.as_ref().iter().map(move |f| (i, f)))
        .filter(|(_, f)| f.position.is_valid())
        .collect();
    all.sort_by(|(i, f), (j, g)| {
        let sharp = |f: &Fix| f.sigma.east_m.max(f.sigma.north_m);
        f.time
            .cmp(&g.time)
            .then(sharp(f).total_cmp(&sharp(g)))
            .then(i.cmp(j))
    });
    let first = all.first().ok_or(Error::NoData)?.1;
    let mut crs = opts.crs.resolve(&first.position, opts.backend)?;
    match opts.heights {
        Some(h) if crs.heights() != crate::Heights::Ellipsoidal && h != crs.heights() => {
            return Err(Error::Crs {
                crs: crs.name(),
                reason: format!("its heights are not the {h:?} heights asked for"),
            });
        }
        Some(h) => crs = crs.with_heights(h)?,
        None => {}
    }
    if opts.check_area {
        // Where the drive starts and where it ends: a long one may leave the area on the way.
        crs.check_area(&first.position)?;
        if let Some(last) = all.last() {
            crs.check_area(&last.1.position)?;
        }
    }
    let frame = EnuFrame::new(first.position);
    let t0 = first.time;
    let secs = |t: GpsTime| (t.as_nanos() - t0.as_nanos()) as f64 * 1e-9;

    let mut report = EstimateReport {
        crs: crs.name(),
        ..Default::default()
    };
    report.sources = sources.iter().map(|v| source_stats(v.as_ref())).collect();

    let used: Vec<(usize, &Fix)> = match opts.fusion {
        FusionMode::Fuse => all,
        FusionMode::Select => select(&all, opts),
    };
    for (i, _) in &used {
        report.sources[*i].used += 1;
    }
    // `used` is in time order.
    let steps = used
        .windows(2)
        .filter(|w| w[0].1.time != w[1].1.time)
        .count();
    let instants = usize::from(!used.is_empty()) + steps;
    if instants < 2 {
        return Err(Error::TooFewFixes { instants });
    }

    // Sources with metre-level sigmas (phones, stand-alone receivers) err by a slowly varying
    // bias more than by white noise: give each (up to two) its own bias states, so the filter
    // learns the bias where a better source overlaps and carries it through the better one's
    // gaps, instead of averaging correlated errors as if they were independent.
    let mut biases = [None; MAX_BIASED];
    let mut block_of = vec![None; sources.len()];
    let mut float_block = None;
    if opts.source_bias.enabled {
        let mut next_block = 0;
        for (i, src) in sources.iter().enumerate() {
            let fixes = src.as_ref();
            let mut h: Vec<f64> = fixes
                .iter()
                .map(|f| f.sigma.east_m.max(f.sigma.north_m))
                .collect();
            let mut u: Vec<f64> = fixes
                .iter()
                .map(|f| f.sigma.up_m)
                .filter(|u| u.is_finite())
                .collect();
            if h.is_empty() || next_block == MAX_BIASED {
                continue;
            }
            h.sort_by(f64::total_cmp);
            u.sort_by(f64::total_cmp);
            let mh = h[h.len() / 2];
            if mh < opts.source_bias.min_sigma_m {
                continue;
            }
            let mu = u.get(u.len() / 2).copied().unwrap_or(2.0 * mh);
            let share = opts.source_bias.share;
            biases[next_block] = Some(BiasModel {
                tau_s: opts.source_bias.tau_s,
                sigma_m: [share * mh, share * mh, share * mu],
            });
            block_of[i] = Some(next_block);
            next_block += 1;
        }
        // RTK float solutions err by a wandering bias too (an unresolved ambiguity), not by
        // white noise: their own bias block, shared by the float fixes of every source, so the
        // filter carries the fixed position through a float stretch on Doppler and dynamics
        // instead of following the float bias, and a float fix cannot pull its fixed
        // neighbours.
        let mut h: Vec<f64> = Vec::new();
        let mut u: Vec<f64> = Vec::new();
        for (i, src) in sources.iter().enumerate() {
            if block_of[i].is_some() {
                continue;
            }
            for f in src
                .as_ref()
                .iter()
                .filter(|f| f.quality == FixQuality::RtkFloat)
            {
                h.push(f.sigma.east_m.max(f.sigma.north_m));
                if f.sigma.up_m.is_finite() {
                    u.push(f.sigma.up_m);
                }
            }
        }
        if !h.is_empty() && next_block < MAX_BIASED {
            h.sort_by(f64::total_cmp);
            u.sort_by(f64::total_cmp);
            let mh = h[h.len() / 2];
            let mu = u.get(u.len() / 2).copied().unwrap_or(2.0 * mh);
            let share = opts.source_bias.share;
            biases[next_block] = Some(BiasModel {
                tau_s: FLOAT_BIAS_TAU_S,
                sigma_m: [share * mh, share * mh, share * mu],
            });
            float_block = Some(next_block);
        }
    }
    let white = (1.0 - opts.source_bias.share.powi(2)).max(0.0).sqrt();
    let meas: Vec<Measurement> = used
        .iter()
        .enumerate()
        .map(|(k, (src, f))| {
            let bias = match (f.quality, float_block) {
                (FixQuality::RtkFloat, Some(b)) if block_of[*src].is_none() => Some(b),
                _ => block_of[*src],
            };
            let scale = if bias.is_some() { white } else { 1.0 };
            let velocity = match (f.speed_mps, f.course_deg) {
                (Some(speed), Some(course))
                    if opts.doppler.enabled && speed >= opts.doppler.min_speed_mps =>
                {
                    let c = course.to_radians();
                    let sigma = match f.quality {
                        FixQuality::RtkFixed
                        | FixQuality::RtkFloat
                        | FixQuality::Dgps
                        | FixQuality::Ppp => opts.doppler.precise_sigma_mps,
                        _ => opts.doppler.sigma_mps,
                    };
                    Some(([speed * c.sin(), speed * c.cos()], sigma))
                }
                _ => None,
            };
            Measurement {
                t_s: secs(f.time),
                z: frame.to_enu(&f.position),
                axes: frame.rotation_to_local_at(&f.position),
                sigma: [
                    f.sigma.east_m * scale,
                    f.sigma.north_m * scale,
                    f.sigma.up_m * scale,
                ],
                fix: k,
                bias,
                velocity,
            }
        })
        .collect();

    let mut times: Vec<f64> = meas.iter().map(|m| m.t_s).collect();
    times.dedup();
    let still = if opts.zero_velocity {
        let samples: Vec<stationary::Sample> = used
            .iter()
            .zip(&meas)
            .map(|((src, f), m)| stationary::Sample {
                t_s: m.t_s,
                e: m.z[0],
                n: m.z[1],
                sigma_m: f.sigma.east_m.max(f.sigma.north_m),
                speed_mps: f.speed_mps,
                source: *src,
            })
            .collect();
        stationary::detect(
            &samples,
            &times,
            opts.stationary_window_s,
            opts.stationary_speed_mps,
            sources.len(),
        )
    } else {
        vec![false; times.len()]
    };
    report.stationary_epochs = still.iter().filter(|&&s| s).count();
    report.epochs = times.len();

    let order = match opts.motion.dynamics {
        Dynamics::ConstantVelocity => 2,
        Dynamics::ConstantAcceleration => 3,
    };
    let cfg = FilterConfig {
        model: opts.motion,
        order,
        biases,
        gate: if opts.gating {
            GATE_999
        } else {
            [f64::INFINITY; 3]
        },
        restart_after_s: opts.restart_after_s,
        zupt_sigma_mps: 0.005,
    };
    let blocks = biases.iter().filter(|b| b.is_some()).count();
    let (steps, masks) = match order + blocks {
        2 => run::<6>(cfg, &meas, &times, &still, &used, opts.smooth, &mut report),
        3 => run::<9>(cfg, &meas, &times, &still, &used, opts.smooth, &mut report),
        4 => run::<12>(cfg, &meas, &times, &still, &used, opts.smooth, &mut report),
        _ => run::<15>(cfg, &meas, &times, &still, &used, opts.smooth, &mut report),
    };
    report.biased_sources = block_of
        .iter()
        .enumerate()
        .filter(|(_, b)| b.is_some())
        .map(|(i, _)| i)
        .collect();

    let knots = knots(&steps, &masks, &still, &frame, &crs, t0, opts)?;
    Ok((
        Trajectory {
            knots,
            crs,
            model: opts.motion,
            min_heading_speed_mps: opts.min_heading_speed_mps,
            min_pitch_speed_mps: opts.min_pitch_speed_mps,
        },
        report,
    ))
}

/// A smoothed filter step, whatever the state size: position, velocity and acceleration (zero
/// with constant velocity) in the filter's ENU frame, and the position and velocity covariance.
struct Smoothed {
    t_s: f64,
    p: Vector3<f64>,
    v: Vector3<f64>,
    a: Vector3<f64>,
    cov_p: Matrix3<f64>,
    cov_v: Matrix3<f64>,
    cov_a: Matrix3<f64>,
    /// The part of `cov_p` that the sources' bias states explain (filter frame, m²): the
    /// error this step shares with its neighbours over the biases' correlation time.
    bias_cov_p: Matrix3<f64>,
    /// That correlation time, seconds (the biases' own, weighted by what each explains).
    bias_tau_s: f64,
}

/// Runs the forward filter over the epochs (and the smoother, if asked), counting outcomes per
/// source. Returns the steps and, per step, the sources whose fixes were accepted.
fn run<const N: usize>(
    cfg: FilterConfig,
    meas: &[Measurement],
    times: &[f64],
    still: &[bool],
    used: &[(usize, &Fix)],
    smooth: bool,
    report: &mut EstimateReport,
) -> (Vec<Smoothed>, Vec<u32>) {
    let mut fwd = Forward::<N>::new(cfg);
    let mut masks = Vec::with_capacity(times.len());
    let mut next = 0;
    for (step, &t) in times.iter().enumerate() {
        fwd.predict_to(t, step > 0 && still[step] && still[step - 1]);
        let mut mask = 0u32;
        while next < meas.len() && meas[next].t_s == t {
            let src = used[meas[next].fix].0;
            match fwd.update(&meas[next]) {
                Outcome::Accepted => mask |= 1 << src,
                Outcome::Restart => {
                    mask |= 1 << src;
                    report.restarts += 1;
                }
                Outcome::Manoeuvre => {
                    mask |= 1 << src;
                    report.manoeuvres += 1;
                }
                Outcome::Rejected => {
                    let r = &mut report.sources[src];
                    r.rejected += 1;
                    if r.rejected_lines.len() < 20 {
                        r.rejected_lines.push(used[meas[next].fix].1.line);
                    }
                }
            }
            next += 1;
        }
        if still[step] {
            fwd.zero_velocity();
        }
        masks.push(mask);
    }
    let mut steps = fwd.steps;
    if smooth {
        filter::smooth(&mut steps, &cfg);
    }
    let out = steps
        .iter()
        .map(|s| {
            let (bias_cov_p, bias_tau_s) = explained_by_bias(&s.p, &cfg);
            Smoothed {
                t_s: s.t_s,
                p: Vector3::new(s.x[0], s.x[1], s.x[2]),
                v: Vector3::new(s.x[3], s.x[4], s.x[5]),
                a: if cfg.order == 3 {
                    Vector3::new(s.x[6], s.x[7], s.x[8])
                } else {
                    Vector3::zeros()
                },
                cov_p: s.p.fixed_view::<3, 3>(0, 0).into_owned(),
                cov_v: s.p.fixed_view::<3, 3>(3, 3).into_owned(),
                cov_a: if cfg.order == 3 {
                    s.p.fixed_view::<3, 3>(6, 6).into_owned()
                } else {
                    Matrix3::zeros()
                },
                bias_cov_p,
                bias_tau_s,
            }
        })
        .collect();
    (out, masks)
}

/// The part of a step's position covariance that its bias states explain, `Σ_j C_pb C_bb⁻¹
/// C_bp` over the bias blocks `j` (m², filter frame), and the blocks' correlation time weighted
/// by the variance each explains (seconds; zero without biases). Where a phone alone holds the
/// position, nearly all of it; where RTK holds it, next to none.
fn explained_by_bias<const N: usize>(p: &Cov<N>, cfg: &FilterConfig) -> (Matrix3<f64>, f64) {
    let mut sum = Matrix3::zeros();
    let mut weighted_tau = 0.0;
    for (j, model) in cfg.biases.iter().enumerate() {
        let Some(model) = model else { continue };
        let b = 3 * cfg.order + 3 * j;
        let c_pb = p.fixed_view::<3, 3>(0, b).into_owned();
        let Some(c_bb_inv) = p.fixed_view::<3, 3>(b, b).into_owned().try_inverse() else {
            continue;
        };
        let e = c_pb * c_bb_inv * c_pb.transpose();
        weighted_tau += e.trace().max(0.0) * model.tau_s;
        sum += e;
    }
    let total = sum.trace();
    (
        sum,
        if total > 0.0 {
            weighted_tau / total
        } else {
            0.0
        },
    )
}

/// olp's selection: per epoch, the fixes of the source with the best accuracy percentage.
fn select<'a>(all: &[(usize, &'a Fix)], opts: &EstimateOptions) -> Vec<(usize, &'a Fix)> {
    let epoch_ns = (opts.select_epoch_s * 1e9) as i64;
    let mut out = Vec::new();
    let mut i = 0;
    while i < all.len() {
        let bucket = all[i].1.time.as_nanos().div_euclid(epoch_ns.max(1));
        let j = i + all[i..]
            .iter()
            .take_while(|(_, f)| f.time.as_nanos().div_euclid(epoch_ns.max(1)) == bucket)
            .count();
        let best = all[i..j]
            .iter()
            .max_by(|a, b| {
                let pa = accuracy_percent(a.1.olp_accuracy_m(opts.olp_uere_m));
                let pb = accuracy_percent(b.1.olp_accuracy_m(opts.olp_uere_m));
                pa.total_cmp(&pb).then(b.0.cmp(&a.0))
            })
            .map(|(s, _)| *s);
        out.extend(all[i..j].iter().filter(|(s, _)| Some(*s) == best).copied());
        i = j;
    }
    out
}

fn source_stats(fixes: &[Fix]) -> SourceReport {
    let mut r = SourceReport {
        fixes: fixes.len(),
        ..Default::default()
    };
    let mut times: Vec<i64> = fixes.iter().map(|f| f.time.as_nanos()).collect();
    times.sort_unstable();
    let mut dts: Vec<f64> = times
        .windows(2)
        .map(|w| (w[1] - w[0]) as f64 * 1e-9)
        .collect();
    if !dts.is_empty() {
        let mut sorted = dts.clone();
        sorted.sort_by(f64::total_cmp);
        let median = sorted[sorted.len() / 2];
        r.gaps = dts.iter().filter(|&&d| d > 3.0 * median).count();
        r.longest_gap_s = sorted[sorted.len() - 1];
        dts.clear();
    }
    let mut sig: Vec<f64> = fixes.iter().map(|f| f.sigma.horizontal_m()).collect();
    sig.sort_by(f64::total_cmp);
    if !sig.is_empty() {
        r.sigma_h_median_m = sig[sig.len() / 2];
        r.sigma_h_p95_m = sig[((sig.len() - 1) as f64 * 0.95).round() as usize];
    }
    for q in FixQuality::ALL {
        let n = fixes.iter().filter(|f| f.quality == q).count();
        if n > 0 {
            r.qualities.push((q.name().to_string(), n));
        }
    }
    r
}

/// The smoothed steps as knots in the output CRS, with heading and pitch held through stops.
fn knots(
    steps: &[Smoothed],
    masks: &[u32],
    still: &[bool],
    frame: &EnuFrame,
    crs: &crate::crs::Crs,
    t0: GpsTime,
    opts: &EstimateOptions,
) -> Result<Vec<Knot>> {
    let geo: Vec<Geodetic> = steps
        .iter()
        .map(|s| frame.to_geodetic([s.p.x, s.p.y, s.p.z]))
        .collect();
    let north: Vec<Geodetic> = geo
        .iter()
        .map(|g| EnuFrame::new(*g).to_geodetic([0.0, 1.0, 0.0]))
        .collect();
    let p = crs.forward_many(&geo)?;
    let pn = crs.forward_many(&north)?;
    let mut out = Vec::with_capacity(steps.len());
    for (i, s) in steps.iter().enumerate() {
        // Filter-frame vectors -> local ENU at the knot -> grid (rotate by the convergence,
        // scale by the grid scale).
        let to_local = frame.rotation_to_local_at(&geo[i]);
        let (dx, dy) = (pn[i][0] - p[i][0], pn[i][1] - p[i][1]);
        let (gamma, scale) = (dx.atan2(dy), dx.hypot(dy));
        let (sg, cg) = gamma.sin_cos();
        let to_grid = Matrix3::new(
            cg * scale,
            sg * scale,
            0.0,
            -sg * scale,
            cg * scale,
            0.0,
            0.0,
            0.0,
            1.0,
        );
        let m = to_grid * to_local;
        let v = m * s.v;
        let acc = m * s.a;
        let pp = m * s.cov_p * m.transpose();
        let pv = m * s.cov_v * m.transpose();
        let pa = m * s.cov_a * m.transpose();
        let pb = m * s.bias_cov_p * m.transpose();
        let speed_h = v.x.hypot(v.y);
        let var_vh = 0.5 * (pv[(0, 0)] + pv[(1, 1)]);
        let moving = !still[i];
        let heading_live =
            moving && speed_h >= opts.min_heading_speed_mps && var_vh.sqrt() < speed_h / 3.0;
        let pitch_live =
            moving && speed_h >= opts.min_pitch_speed_mps && var_vh.sqrt() < speed_h / 3.0;
        out.push(Knot {
            t: t0.add_nanos((s.t_s * 1e9).round() as i64),
            p: p[i],
            v: [v.x, v.y, v.z],
            a: [acc.x, acc.y, acc.z],
            var_p: [pp[(0, 0)], pp[(1, 1)], pp[(2, 2)]],
            var_v: [pv[(0, 0)], pv[(1, 1)], pv[(2, 2)]],
            var_a: [pa[(0, 0)], pa[(1, 1)], pa[(2, 2)]],
            bias_var_p: [0, 1, 2].map(|i| pb[(i, i)].clamp(0.0, pp[(i, i)].max(0.0))),
            bias_tau_s: s.bias_tau_s,
            heading_rad: v.x.atan2(v.y),
            heading_sigma_rad: if speed_h > 0.0 {
                (var_vh.sqrt() / speed_h).min(std::f64::consts::PI)
            } else {
                std::f64::consts::PI
            },
            pitch_rad: v.z.atan2(speed_h),
            pitch_sigma_rad: if speed_h > 0.0 {
                (pv[(2, 2)].sqrt() / speed_h).min(std::f64::consts::FRAC_PI_2)
            } else {
                std::f64::consts::FRAC_PI_2
            },
            heading_live,
            pitch_live,
            stationary: still[i],
            sources: masks[i],
            grid_scale: scale,
        });
    }
    // Heading, then pitch: whether the knot measured it, the angle and its sigma (radians).
    type Angle = (
        fn(&Knot) -> bool,
        fn(&Knot) -> (f64, f64),
        fn(&mut Knot, (f64, f64)),
    );
    let angles: [Angle; 2] = [
        (
            |k| k.heading_live,
            |k| (k.heading_rad, k.heading_sigma_rad),
            |k, v| (k.heading_rad, k.heading_sigma_rad) = v,
        ),
        (
            |k| k.pitch_live,
            |k| (k.pitch_rad, k.pitch_sigma_rad),
            |k, v| (k.pitch_rad, k.pitch_sigma_rad) = v,
        ),
    ];
    for (live, get, set) in angles {
        hold(&mut out, live, get, set);
    }
    Ok(out)
}

/// Holds a live value through the knots where it is not live: forward from the last live knot,
/// and before the first live knot, back from it. With no live knot at all the value is 0 with
/// the sigma it had (π for heading: unknown).
fn hold(
    knots: &mut [Knot],
    live: impl Fn(&Knot) -> bool,
    get: impl Fn(&Knot) -> (f64, f64),
    set: impl Fn(&mut Knot, (f64, f64)),
) {
    let Some(first) = knots.iter().position(&live) else {
        for k in knots.iter_mut() {
            let (_, s) = get(k);
            set(k, (0.0, s.max(std::f64::consts::FRAC_PI_2)));
        }
        return;
    };
    let first_val = get(&knots[first]);
    let mut held = first_val;
    for (i, k) in knots.iter_mut().enumerate() {
        if live(k) {
            held = get(k);
        } else {
            set(k, if i < first { first_val } else { held });
        }
    }
}
