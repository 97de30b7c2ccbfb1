//! Each GNSS epoch checked against everything else the chain knows: the LiDAR odometry, the
//! ground and the other epochs. A receiver can report a fixed solution with centimetre sigmas
//! that is a metre off (ambiguities fixed to the wrong integers); the GNSS filter cannot tell,
//! since the motion model allows the jump, but the odometry says the sensor did not jump.
//!
//! The chain is linearised at its seed and filtered twice, forward and backward, as a Kalman
//! filter in information form over the knots' 6-DoF corrections: each step joins the next
//! knot through the relative factors (odometry, the trajectory's motion, standing still), adds
//! its ground and heading factors, tests each GNSS factor on the way against the prediction
//! (its innovation's Mahalanobis distance with the prediction's covariance and the epoch's own
//! sigma, [`GATE_CHI2`]) and uses it only if it passes. An epoch is rejected where both
//! directions reject it. Where they disagree, one direction has followed a wrong fix and now
//! rejects the right epochs after it (a wrong fix that came right after a dropout, when it
//! knew little, or one that drifted in slowly), and one of the two decides the whole run of
//! epochs that either rejected: the one whose decisions cost less, the sum of the squared
//! distances of the epochs it used and [`GATE_CHI2`] for each it rejected (a robust cost:
//! the right epochs after a wrong fix usually outnumber it, and a filter dragged along by a
//! drift used epochs that fit it badly).
//! A direction that has rejected everything for [`RESET_S`] forgets its position and starts
//! again from the next epoch (a real jump: the sensor was carried).
//!
//! Where the scene leaves the odometry weak (an open field), its relative factors say little
//! in those directions, the prediction's covariance grows, and the gate lets the epochs
//! through: it never rejects what the LiDAR cannot contradict.

use nalgebra::{SMatrix, SVector, Vector3};

use crate::estimator::{
    gnss_terms, gravity_terms, heading_terms, normal_terms, relative_terms, Knot, Problem,
};

/// Chi-square of 3 degrees of freedom beyond which an epoch's innovation is improbable:
/// probability 1e-5 for an epoch whose sigma is right (the gate rejects one honest epoch in
/// 100 000, and a fix 5 sigmas off).
pub const GATE_CHI2: f64 = 25.9;

/// Epochs whose squared distances are summed for the drift test: a fix drifting away slowly
/// passes [`GATE_CHI2`] one epoch at a time, dragging the filter with it, but not the sum
/// over several.
pub const WINDOW: usize = 5;

/// Chi-square of `3 * WINDOW` degrees of freedom at the same probability as [`GATE_CHI2`]
/// (Wilson-Hilferty), beyond which the current epoch and the `WINDOW - 1` used before it are
/// improbable together: the current one is rejected.
pub const WINDOW_CHI2: f64 = 51.0;

/// Longest run of passed epochs between two rejected ones that is rejected with them,
/// seconds: a wrong fix lasts for tens of seconds, and the few epochs of it that the gate
/// lets through in its middle (a drift that the filters followed for a moment) are as wrong.
pub const HOLE_S: f64 = 5.0;

/// Seconds of rejecting every epoch after which a direction forgets its position, metres.
pub const RESET_S: f64 = 60.0;

/// Prior one-sigma of a knot's correction before anything is known of it: radians (the seed's
/// attitude is never further off) and metres (wide: it only keeps the information matrix
/// invertible).
const PRIOR_SIGMA: (f64, f64) = (0.5, 30.0);

type M12 = SMatrix<f64, 12, 12>;
type V12 = SVector<f64, 12>;

/// What one direction's filter made of one GNSS factor.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Test {
    /// Squared Mahalanobis distance of the innovation.
    pub d2: f64,
    /// One-sigma of the predicted antenna position (root of the covariance's trace), metres.
    pub predicted_sigma_m: f64,
    /// Whether it failed [`GATE_CHI2`] (and so was not used by this direction).
    pub rejected: bool,
}

/// The gate's verdict on each GNSS factor of a problem, in the order of `Problem::gnss`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Gated {
    /// Forward filter's tests.
    pub forward: Vec<Test>,
    /// Backward filter's tests.
    pub backward: Vec<Test>,
    /// Rejected: the chain contradicts it.
    pub rejected: Vec<bool>,
}

/// Tests every GNSS factor of `p` against the rest of the chain (see the module doc).
/// Factors must be in time order (as the chain builds them).
pub fn gate(p: &Problem) -> Gated {
    let at = Index::of(p);
    let forward = pass(p, &at, false);
    let backward = pass(p, &at, true);
    let n = p.gnss.len();
    let mut rejected: Vec<bool> = (0..n)
        .map(|i| forward[i].rejected && backward[i].rejected)
        .collect();
    // Runs of epochs that either direction rejected; inside one, if the two disagree
    // anywhere, one direction decides it all.
    let mut i = 0;
    while i < n {
        if !forward[i].rejected && !backward[i].rejected {
            i += 1;
            continue;
        }
        let start = i;
        while i < n && (forward[i].rejected || backward[i].rejected) {
            i += 1;
        }
        if (start..i).all(|j| forward[j].rejected == backward[j].rejected) {
            continue;
        }
        let cost = |tests: &[Test]| -> f64 {
            tests[start..i]
                .iter()
                .map(|t| if t.rejected { GATE_CHI2 } else { t.d2 })
                .sum()
        };
        let forward_wins = cost(&forward) <= cost(&backward);
        let winner = if forward_wins { &forward } else { &backward };
        for (r, t) in rejected[start..i].iter_mut().zip(&winner[start..i]) {
            *r = t.rejected;
        }
    }
    let times: Vec<i64> = p.gnss.iter().map(|g| g.time.as_nanos()).collect();
    fill_holes(&mut rejected, &times);
    Gated {
        forward,
        backward,
        rejected,
    }
}

/// Rejects the epochs (at `times_ns`, in order) that passed between two rejected ones at most
/// [`HOLE_S`] apart.
fn fill_holes(rejected: &mut [bool], times_ns: &[i64]) {
    let hole_ns = (HOLE_S * 1e9) as i64;
    let mut last: Option<usize> = None;
    for i in 0..rejected.len() {
        if !rejected[i] {
            continue;
        }
        if let Some(j) = last {
            if i > j + 1 && times_ns[i] - times_ns[j] <= hole_ns {
                rejected[j + 1..i].fill(true);
            }
        }
        last = Some(i);
    }
}

/// Adds a factor's linearised terms to an information matrix and vector (a knot's 6 or a
/// pair's 12) for a residual `r` with Jacobian `j` and information `info`.
fn add<const R: usize, const C: usize>(
    lambda: &mut SMatrix<f64, C, C>,
    eta: &mut SVector<f64, C>,
    j: &SMatrix<f64, R, C>,
    info: &SMatrix<f64, R, R>,
    r: &SVector<f64, R>,
) {
    let (h, g) = normal_terms(j, info, r);
    *lambda += h;
    *eta -= g;
}

/// A 6-column Jacobian placed in the 12 columns of the pair `[δ_k, δ_{k+1}]`.
fn widen<const R: usize>(
    a: Option<&SMatrix<f64, R, 6>>,
    b: Option<&SMatrix<f64, R, 6>>,
) -> SMatrix<f64, R, 12> {
    let mut j = SMatrix::<f64, R, 12>::zeros();
    if let Some(a) = a {
        j.fixed_view_mut::<R, 6>(0, 0).copy_from(a);
    }
    if let Some(b) = b {
        j.fixed_view_mut::<R, 6>(0, 6).copy_from(b);
    }
    j
}

/// The factors of a problem by the pair (or knot) they touch: indices into its lists.
struct Index {
    gnss: Vec<Vec<usize>>,
    relative: Vec<Vec<usize>>,
    /// Gravity and heading factors.
    unary: Vec<(Vec<usize>, Vec<usize>)>,
}

impl Index {
    fn of(p: &Problem) -> Index {
        let n = p.knots.len();
        let mut at = Index {
            gnss: vec![Vec::new(); n],
            relative: vec![Vec::new(); n],
            unary: vec![(Vec::new(), Vec::new()); n],
        };
        for (i, f) in p.gnss.iter().enumerate() {
            at.gnss[f.k].push(i);
        }
        for (i, f) in p.relative.iter().enumerate() {
            at.relative[f.k].push(i);
        }
        for (i, f) in p.gravity.iter().enumerate() {
            at.unary[f.k].0.push(i);
        }
        for (i, f) in p.heading.iter().enumerate() {
            at.unary[f.k].1.push(i);
        }
        at
    }
}

/// One direction's filter over the chain: the test of every GNSS factor, in `p.gnss` order.
fn pass(p: &Problem, at: &Index, backward: bool) -> Vec<Test> {
    let n = p.knots.len();
    let mut tests = vec![Test::default(); p.gnss.len()];
    if n < 2 {
        return tests;
    }
    let (gnss_at, relative_at, unary_at) = (&at.gnss, &at.relative, &at.unary);
    let knots: &[Knot] = &p.knots;
    // The known knot's block in the pair (0: δ_k, 6: δ_{k+1}), and the new one's.
    let (known, new) = if backward { (6, 0) } else { (0, 6) };
    let (r, t) = (PRIOR_SIGMA.0.powi(-2), PRIOR_SIGMA.1.powi(-2));
    let prior = SMatrix::<f64, 6, 6>::from_diagonal(&SVector::<f64, 6>::new(r, r, r, t, t, t));
    let mut lambda6 = prior;
    let mut eta6 = SVector::<f64, 6>::zeros();
    let mut rejecting_since: Option<i64> = None;
    // Squared distances of the last epochs used, newest last.
    let mut recent: std::collections::VecDeque<f64> = std::collections::VecDeque::new();
    let order: Vec<usize> = if backward {
        (0..n - 1).rev().collect()
    } else {
        (0..n - 1).collect()
    };
    // The knot the filter holds before the first step, and its unary factors.
    let first = if backward { n - 1 } else { 0 };
    add_unary(p, knots, &unary_at[first], &mut lambda6, &mut eta6);
    for k in order {
        let (a, b) = (&knots[k], &knots[k + 1]);
        let mut lambda = M12::zeros();
        let mut eta = V12::zeros();
        lambda
            .fixed_view_mut::<6, 6>(known, known)
            .copy_from(&lambda6);
        eta.fixed_rows_mut::<6>(known).copy_from(&eta6);
        for &i in &relative_at[k] {
            let f = &p.relative[i];
            let (r, ja, jb) = relative_terms(f, a, b);
            add(
                &mut lambda,
                &mut eta,
                &widen(Some(&ja), Some(&jb)),
                &f.info,
                &r,
            );
        }
        // The new knot's ground and heading.
        let mut l6 = SMatrix::<f64, 6, 6>::zeros();
        let mut e6 = SVector::<f64, 6>::zeros();
        add_unary(
            p,
            knots,
            &unary_at[if backward { k } else { k + 1 }],
            &mut l6,
            &mut e6,
        );
        let mut sub = lambda.fixed_view_mut::<6, 6>(new, new);
        sub += l6;
        let mut sub = eta.fixed_rows_mut::<6>(new);
        sub += e6;
        let mut epochs = gnss_at[k].clone();
        if backward {
            epochs.reverse();
        }
        for i in epochs {
            let f = &p.gnss[i];
            let (r, ja, jb) = gnss_terms(f, a, b, &p.lever_sensor_m);
            let j = widen(Some(&ja), Some(&jb));
            let Some(chol) = lambda.cholesky() else {
                continue;
            };
            let cov = chol.inverse();
            let mean = cov * eta;
            let predicted: Vector3<f64> = r + j * mean;
            let pc = j * cov * j.transpose();
            let s = pc
                + f.info
                    .try_inverse()
                    .unwrap_or_else(nalgebra::Matrix3::zeros);
            let d2 = s
                .try_inverse()
                .map_or(f64::INFINITY, |si| predicted.dot(&(si * predicted)));
            let t_ns = f.time.as_nanos();
            let window = d2 + recent.iter().sum::<f64>();
            let mut rejected =
                d2 > GATE_CHI2 || (recent.len() + 1 == WINDOW && window > WINDOW_CHI2);
            if rejected {
                let since = *rejecting_since.get_or_insert(t_ns);
                if (t_ns - since).abs() as f64 * 1e-9 > RESET_S {
                    forget_position(&mut lambda, &mut eta);
                    recent.clear();
                    rejected = false;
                }
            }
            tests[i] = Test {
                d2,
                predicted_sigma_m: pc.trace().max(0.0).sqrt(),
                rejected,
            };
            if rejected {
                continue;
            }
            rejecting_since = None;
            add(&mut lambda, &mut eta, &j, &f.info, &r);
            recent.push_back(d2);
            if recent.len() == WINDOW {
                recent.pop_front();
            }
        }
        // Marginalise the known knot: the new one's information given everything so far.
        let laa = lambda.fixed_view::<6, 6>(known, known).into_owned();
        let lab = lambda.fixed_view::<6, 6>(known, new).into_owned();
        let lbb = lambda.fixed_view::<6, 6>(new, new).into_owned();
        let (ea, eb) = (
            eta.fixed_rows::<6>(known).into_owned(),
            eta.fixed_rows::<6>(new).into_owned(),
        );
        match laa.cholesky() {
            Some(c) => {
                let inv = c.inverse();
                lambda6 = lbb - lab.transpose() * inv * lab;
                eta6 = eb - lab.transpose() * inv * ea;
            }
            None => {
                lambda6 = lbb + prior;
                eta6 = eb;
            }
        }
        // Kept symmetric against rounding.
        lambda6 = (lambda6 + lambda6.transpose()) * 0.5;
    }
    tests
}

/// Adds the gravity and heading factors of one knot (indices into `p`) to its information.
fn add_unary(
    p: &Problem,
    knots: &[Knot],
    (gravity, heading): &(Vec<usize>, Vec<usize>),
    lambda: &mut SMatrix<f64, 6, 6>,
    eta: &mut SVector<f64, 6>,
) {
    for &i in gravity {
        let f = &p.gravity[i];
        let (r, j) = gravity_terms(f, &knots[f.k]);
        add(lambda, eta, &j, &f.info, &r);
    }
    for &i in heading {
        let f = &p.heading[i];
        let (r, j) = heading_terms(f, &knots[f.k]);
        add(lambda, eta, &j, &SMatrix::<f64, 1, 1>::new(f.info), &r);
    }
}

/// Drops what the pair's information says of position (a direction that has rejected every
/// epoch for [`RESET_S`] starts again from the next): its covariance's position blocks widened
/// by the prior.
fn forget_position(lambda: &mut M12, eta: &mut V12) {
    let Some(c) = lambda.cholesky() else {
        return;
    };
    let mut cov = c.inverse();
    let mean = cov * *eta;
    for block in [3, 9] {
        for d in 0..3 {
            cov[(block + d, block + d)] += PRIOR_SIGMA.1 * PRIOR_SIGMA.1;
        }
    }
    if let Some(c) = cov.cholesky() {
        *lambda = c.inverse();
        *eta = *lambda * mean;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::estimator::{GnssFactor, GravityFactor, RelativeFactor};
    use nalgebra::{Matrix3, Matrix6, Rotation3, Vector6};
    use timebase::GpsTime;

    /// A straight walk north at 1.2 m/s, a knot every 0.1 s, the odometry exact to 0.2 mrad
    /// and 2 mm a step (a registration in a street), and an RTK epoch every second with 1.5 cm sigma; `off(t_s)` is what the receiver
    /// adds to the truth (east, north, up metres). The seed follows the receiver, as the GNSS
    /// trajectory does.
    fn walk(seconds: usize, off: impl Fn(f64) -> [f64; 3], dropout: [f64; 2]) -> Problem {
        walk_weak(seconds, off, dropout, [0.0, 0.0])
    }

    /// [`walk`] with the odometry weak (10 cm a step: a scene with nothing in it) over `weak`
    /// (seconds).
    fn walk_weak(
        seconds: usize,
        off: impl Fn(f64) -> [f64; 3],
        dropout: [f64; 2],
        weak: [f64; 2],
    ) -> Problem {
        let n = seconds * 10 + 1;
        let truth = |k: usize| Vector3::new(0.0, 0.12 * k as f64, 0.0);
        let noise = |k: usize| {
            let o = off(k as f64 * 0.1);
            Vector3::new(o[0], o[1], o[2])
        };
        let knots: Vec<Knot> = (0..n)
            .map(|k| Knot {
                time: GpsTime::from_nanos(k as i64 * 100_000_000),
                rotation: Rotation3::identity(),
                origin_m: truth(k) + noise(k),
            })
            .collect();
        let odometry = Matrix6::from_diagonal(&Vector6::new(
            2.5e7, 2.5e7, 2.5e7, 2.5e5, 2.5e5, 2.5e5, // 0.2 mrad, 2 mm
        ));
        let vague = Matrix6::from_diagonal(&Vector6::new(2.5e7, 2.5e7, 2.5e7, 1e2, 1e2, 1e2));
        let relative = (0..n - 1)
            .map(|k| {
                let t = k as f64 * 0.1;
                RelativeFactor {
                    k,
                    rotation: Rotation3::identity(),
                    translation_m: truth(k + 1) - truth(k),
                    info: if t >= weak[0] && t < weak[1] {
                        vague
                    } else {
                        odometry
                    },
                }
            })
            .collect();
        let gnss = (0..n - 1)
            .step_by(10)
            .filter(|&k| {
                let t = k as f64 * 0.1;
                t < dropout[0] || t >= dropout[1]
            })
            .map(|k| GnssFactor {
                k,
                w: 0.0,
                time: GpsTime::from_nanos(k as i64 * 100_000_000),
                antenna_m: truth(k) + noise(k),
                info: Matrix3::identity() / (0.015f64 * 0.015),
            })
            .collect();
        // Up seen in every sweep's ground, to 0.5 degrees.
        let gravity = (0..n)
            .map(|k| GravityFactor {
                k,
                up_sensor: Vector3::z(),
                info: Matrix3::identity() / (0.009f64 * 0.009),
            })
            .collect();
        Problem {
            knots,
            lever_sensor_m: Vector3::zeros(),
            gnss,
            relative,
            gravity,
            heading: Vec::new(),
            loops: Vec::new(),
        }
    }

    fn rejected_seconds(g: &Gated) -> Vec<usize> {
        g.rejected
            .iter()
            .enumerate()
            .filter(|(_, &r)| r)
            .map(|(i, _)| i)
            .collect()
    }

    /// Honest epochs pass, and a fixed solution 1 m off from 30 s to 42 s (a jump) is
    /// rejected, every epoch of it and nothing else.
    #[test]
    fn a_wrong_fix_that_jumps_is_rejected() {
        let honest = walk(80, |_| [0.0; 3], [0.0, 0.0]);
        assert!(rejected_seconds(&gate(&honest)).is_empty());
        let p = walk(
            80,
            |t| {
                if (30.0..42.0).contains(&t) {
                    [0.6, -0.8, 0.0]
                } else {
                    [0.0; 3]
                }
            },
            [0.0, 0.0],
        );
        assert_eq!(rejected_seconds(&gate(&p)), (30..42).collect::<Vec<_>>());
    }

    /// Right after a 20 s dropout in an empty field (the odometry weak through it) the
    /// forward filter, which knows little then, follows a wrong fix; the backward filter,
    /// sure of itself from the right epochs after it, wins.
    #[test]
    fn a_wrong_fix_after_a_dropout_is_rejected_from_the_other_side() {
        let p = walk_weak(
            90,
            |t| {
                if (40.0..55.0).contains(&t) {
                    [1.2, 0.5, 0.2]
                } else {
                    [0.0; 3]
                }
            },
            [20.0, 40.0],
            [20.0, 40.0],
        );
        let g = gate(&p);
        // Seconds 0-19 are epochs 0-19, the dropout none, 40 s is epoch 20.
        assert_eq!(rejected_seconds(&g), (20..35).collect::<Vec<_>>());
        assert!(!g.forward[20].rejected, "the forward filter followed it");
    }

    /// Epochs let through between two rejected ones up to 5 s apart are rejected with them;
    /// a longer run of passed epochs, and those before the first or after the last rejected,
    /// are not.
    #[test]
    fn holes_in_a_wrong_fix_are_rejected() {
        let s = 1_000_000_000i64;
        let times: Vec<i64> = (0..30).map(|i| i * s).collect();
        let mut r = vec![false; 30];
        for i in [3, 4, 7, 8, 15, 22] {
            r[i] = true;
        }
        fill_holes(&mut r, &times);
        let rejected: Vec<usize> = (0..30).filter(|&i| r[i]).collect();
        // 4 -> 7 is 3 s (filled), 8 -> 15 is 7 s (not), 15 -> 22 is 7 s (not).
        assert_eq!(rejected, vec![3, 4, 5, 6, 7, 8, 15, 22]);
    }

    /// A fix drifting in slowly (to 1 m over 15 s, then a jump back) is rejected once it is
    /// a few centimetres off: what is let through is within the gate.
    #[test]
    fn a_wrong_fix_that_drifts_in_is_rejected_once_off() {
        let p = walk(
            80,
            |t| {
                if (30.0..50.0).contains(&t) {
                    let s = ((t - 30.0) / 15.0).min(1.0);
                    [s, 0.0, 0.0]
                } else {
                    [0.0; 3]
                }
            },
            [0.0, 0.0],
        );
        let r = rejected_seconds(&gate(&p));
        assert!(r.iter().all(|s| (30..50).contains(s)), "{r:?}");
        // Let through: at most the first two seconds (up to 7 cm off).
        assert!(r.len() >= 18, "{r:?}");
    }
}
