//! The Kalman filter and the Rauch-Tung-Striebel smoother.
//!
//! State in a local ENU frame: position and velocity `[e, n, u, ve, vn, vu]` (metres, m/s), and
//! with constant acceleration also `[ae, an, au]` (m/s²); `N` is 6 or 9. Model: the
//! [`MotionModel`]'s white noise on the highest derivative, discretised exactly for any step
//! length, so irregular fix times and gaps need no fixed step. Each fix is a position measurement
//! with its own covariance; it is applied as scalar updates along the fix's own east/north/up
//! axes (where its sigmas are independent), which also lets a fix without height observe only
//! the horizontal. A fix whose innovation is implausible (Mahalanobis distance above the gate)
//! is rejected, unless the fix is sharper than the prediction and a harder manoeuvre (the
//! motion model's noise widened up to [`MANOEUVRE_SCALES`]) explains it: then the innovation
//! says the model was wrong, not the fix (a car cornering at 1 g, far above the model's
//! typical 2-3 m/s²). If nothing is accepted for a while although fixes keep coming, the filter
//! restarts at the next fix rather than rejecting the truth forever.

use nalgebra::{Matrix3, SMatrix, SVector};

use crate::motion::MotionModel;

/// State vector.
pub(crate) type State<const N: usize> = SVector<f64, N>;
/// State covariance.
pub(crate) type Cov<const N: usize> = SMatrix<f64, N, N>;

/// One position measurement in the filter's frame.
#[derive(Clone, Debug)]
pub(crate) struct Measurement {
    /// Seconds since the trajectory's first fix.
    pub t_s: f64,
    /// Position in the filter's ENU frame, metres.
    pub z: [f64; 3],
    /// Rotation from filter-frame vectors to the fix's local east/north/up.
    pub axes: Matrix3<f64>,
    /// One-sigma along the fix's local axes, metres (infinite = not observed).
    pub sigma: [f64; 3],
    /// Index of the fix this came from.
    pub fix: usize,
    /// The bias block of the fix's source, if its errors are modelled as a slowly varying
    /// bias plus white noise (then `sigma` is the white part).
    pub bias: Option<usize>,
    /// The receiver's Doppler velocity, along the fix's local east and north, m/s, with its
    /// one-sigma per axis.
    pub velocity: Option<([f64; 2], f64)>,
}

/// What happened to one measurement.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Outcome {
    Accepted,
    Rejected,
    /// Accepted by restarting the filter at it.
    Restart,
    /// Accepted after widening the motion model's noise over the last interval.
    Manoeuvre,
}

/// The factors by which the motion model's kinematic noise may be widened, smallest first,
/// to explain a sharp fix that failed the gate: up to 8 times the model's acceleration (or
/// jerk) one-sigma.
pub(crate) const MANOEUVRE_SCALES: [f64; 3] = [4.0, 16.0, 64.0];

/// One filter step: the prediction to `t_s` and the estimate after its measurements.
#[derive(Clone, Debug)]
pub(crate) struct Step<const N: usize> {
    pub t_s: f64,
    pub x_pred: State<N>,
    pub p_pred: Cov<N>,
    pub x: State<N>,
    pub p: Cov<N>,
}

/// A source's slowly varying error: first-order Gauss-Markov per axis (east, north, up).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct BiasModel {
    /// Correlation time, seconds.
    pub tau_s: f64,
    /// Steady-state one-sigma per axis, metres.
    pub sigma_m: [f64; 3],
}

/// Sources whose bias the filter can carry as states.
pub(crate) const MAX_BIASED: usize = 2;

/// Filter settings and the state layout: `3 * order` kinematic states (position, velocity,
/// acceleration), then three bias states per biased source.
#[derive(Clone, Copy, Debug)]
pub(crate) struct FilterConfig {
    pub model: MotionModel,
    /// Derivatives per axis: 2 (constant velocity) or 3 (constant acceleration).
    pub order: usize,
    /// Bias models of the biased sources, by block.
    pub biases: [Option<BiasModel>; MAX_BIASED],
    /// Chi-square gate per observed dimension count (1, 2, 3).
    pub gate: [f64; 3],
    /// Restart when no measurement was accepted for this long, seconds.
    pub restart_after_s: f64,
    /// One-sigma of a zero-velocity pseudo-measurement, m/s.
    pub zupt_sigma_mps: f64,
}

/// Chi-square quantiles at 99.9 % for 1, 2 and 3 degrees of freedom.
pub(crate) const GATE_999: [f64; 3] = [10.83, 13.82, 16.27];

fn factorial(n: usize) -> f64 {
    (1..=n).map(|k| k as f64).product()
}

/// The exact transition over `dt` seconds: each derivative integrates the ones above it; each
/// bias decays toward zero with its correlation time.
fn transition<const N: usize>(dt: f64, cfg: &FilterConfig) -> Cov<N> {
    let n = cfg.order;
    let mut f = Cov::<N>::zeros();
    for i in 0..3 {
        for a in 0..n {
            for b in a..n {
                f[(i + 3 * a, i + 3 * b)] = dt.powi((b - a) as i32) / factorial(b - a);
            }
        }
    }
    for (j, m) in cfg.biases.iter().enumerate() {
        if let Some(m) = m {
            let decay = (-dt / m.tau_s).exp();
            for i in 0..3 {
                let k = 3 * n + 3 * j + i;
                f[(k, k)] = decay;
            }
        }
    }
    f
}

/// The exact process noise over `dt` of white noise of PSD `q` on the highest derivative:
/// `q dt^k / (k (n-1-a)! (n-1-b)!)` with `k = 2n - 1 - a - b` between derivatives `a` and `b`;
/// with `standing`, none (the vehicle does not accelerate). Biases add
/// `sigma² (1 - exp(-2 dt / tau))` either way.
fn process_noise<const N: usize>(dt: f64, cfg: &FilterConfig, standing: bool) -> Cov<N> {
    let n = cfg.order;
    let mut q = Cov::<N>::zeros();
    for (j, b) in cfg.biases.iter().enumerate() {
        if let Some(b) = b {
            let grow = 1.0 - (-2.0 * dt / b.tau_s).exp();
            for i in 0..3 {
                let k = 3 * n + 3 * j + i;
                q[(k, k)] = b.sigma_m[i] * b.sigma_m[i] * grow;
            }
        }
    }
    if standing {
        return q;
    }
    let m = &cfg.model;
    for i in 0..3 {
        let psd = m.psd(i);
        for a in 0..n {
            for b in 0..n {
                let k = 2 * n - 1 - a - b;
                q[(i + 3 * a, i + 3 * b)] = psd * dt.powi(k as i32)
                    / (k as f64 * factorial(n - 1 - a) * factorial(n - 1 - b));
            }
        }
    }
    q
}

/// The forward filter's running state.
pub(crate) struct Forward<const N: usize> {
    cfg: FilterConfig,
    x: State<N>,
    p: Cov<N>,
    t_s: f64,
    last_accept_s: f64,
    started: bool,
    /// The state and covariance before the last prediction, its length in seconds, and whether
    /// it was a standing interval: what a manoeuvre re-predicts from.
    before: Option<(State<N>, Cov<N>, f64, bool)>,
    /// Whether a measurement was accepted at the current step.
    accepted_here: bool,
    pub steps: Vec<Step<N>>,
}

impl<const N: usize> Forward<N> {
    pub fn new(cfg: FilterConfig) -> Forward<N> {
        Forward {
            cfg,
            x: State::zeros(),
            p: Cov::identity(),
            t_s: 0.0,
            last_accept_s: 0.0,
            started: false,
            before: None,
            accepted_here: false,
            steps: Vec::new(),
        }
    }

    /// Predicts to `t_s` (no-op for the same instant as the last step) and opens a step there.
    /// `standing` says the antenna stood still over the whole interval: no acceleration, so no
    /// process noise, and the standing fixes average into one position.
    pub fn predict_to(&mut self, t_s: f64, standing: bool) {
        self.before = None;
        self.accepted_here = false;
        if self.started {
            let dt = (t_s - self.t_s).max(0.0);
            self.before = Some((self.x, self.p, dt, standing));
            let f = transition::<N>(dt, &self.cfg);
            self.x = f * self.x;
            self.p = f * self.p * f.transpose() + process_noise::<N>(dt, &self.cfg, standing);
        }
        self.t_s = t_s;
        self.steps.push(Step {
            t_s,
            x_pred: self.x,
            p_pred: self.p,
            x: self.x,
            p: self.p,
        });
    }

    /// Applies one position measurement at the current step.
    pub fn update(&mut self, m: &Measurement) -> Outcome {
        if !self.started {
            self.start_at(m);
            return Outcome::Accepted;
        }
        let (x, p, d2, dims) = position_update(&self.x, &self.p, m, 3 * self.cfg.order);
        if dims == 0 {
            return Outcome::Rejected;
        }
        if d2 <= self.cfg.gate[dims - 1] {
            self.accept(m, x, p);
            Outcome::Accepted
        } else if let Some((x, p)) = self.manoeuvre(m) {
            self.accept(m, x, p);
            Outcome::Manoeuvre
        } else if m.t_s - self.last_accept_s > self.cfg.restart_after_s {
            self.start_at(m);
            Outcome::Restart
        } else {
            Outcome::Rejected
        }
    }

    fn accept(&mut self, m: &Measurement, x: State<N>, p: Cov<N>) {
        self.x = x;
        self.p = p;
        self.last_accept_s = m.t_s;
        self.accepted_here = true;
        if let Some((v, sigma)) = m.velocity {
            self.velocity_update(&m.axes, v, sigma);
        }
        self.close_step();
    }

    /// Re-predicts the current step with the kinematic noise widened by the smallest of
    /// [`MANOEUVRE_SCALES`] under which `m` passes the gate, and returns the state updated by
    /// it. Only for the step's first accepted fix, after a moving interval, and for a fix
    /// whose horizontal one-sigma is below what the model's own noise moves the position by
    /// over that interval: only such a fix can tell a manoeuvre from its own error (a phone
    /// fix failing the gate, or any fix inside a gap, is more likely wrong itself).
    fn manoeuvre(&mut self, m: &Measurement) -> Option<(State<N>, Cov<N>)> {
        let (x0, p0, dt, standing) = self.before?;
        let kinematic =
            process_noise::<N>(dt, &self.cfg, false) - process_noise::<N>(dt, &self.cfg, true);
        let motion_h_m = (0.5 * (kinematic[(0, 0)] + kinematic[(1, 1)])).sqrt();
        let sharp = m.sigma[0].max(m.sigma[1]) < motion_h_m;
        if self.accepted_here || standing || !sharp {
            return None;
        }
        let f = transition::<N>(dt, &self.cfg);
        let x_pred = f * x0;
        let p_base = f * p0 * f.transpose() + process_noise::<N>(dt, &self.cfg, true);
        for scale in MANOEUVRE_SCALES {
            let p_pred = p_base + kinematic * scale;
            let (x, p, d2, dims) = position_update(&x_pred, &p_pred, m, 3 * self.cfg.order);
            if dims > 0 && d2 <= self.cfg.gate[dims - 1] {
                if let Some(step) = self.steps.last_mut() {
                    step.x_pred = x_pred;
                    step.p_pred = p_pred;
                }
                return Some((x, p));
            }
        }
        None
    }

    /// Applies a Doppler velocity (local east and north, m/s) unless it fails the gate.
    fn velocity_update(&mut self, axes: &Matrix3<f64>, v: [f64; 2], sigma: f64) {
        let (mut x, mut p) = (self.x, self.p);
        let mut d2 = 0.0;
        for (row, z) in v.iter().enumerate() {
            let mut h = SVector::<f64, N>::zeros();
            for c in 0..3 {
                h[3 + c] = axes[(row, c)];
            }
            let ph = p * h;
            let s = (h.transpose() * ph)[0] + sigma * sigma;
            let innov = z - (h.transpose() * x)[0];
            d2 += innov * innov / s;
            let k = ph / s;
            x += k * innov;
            p -= k * ph.transpose();
        }
        if d2 <= self.cfg.gate[1] {
            symmetrize(&mut p);
            self.x = x;
            self.p = p;
        }
    }

    /// Applies a zero-velocity pseudo-measurement (all three axes, and zero acceleration with
    /// constant-acceleration dynamics) at the current step.
    pub fn zero_velocity(&mut self) {
        let r = self.cfg.zupt_sigma_mps.powi(2);
        for axis in 3..3 * self.cfg.order {
            let s = self.p[(axis, axis)] + r;
            let k = self.p.column(axis) / s;
            let innov = -self.x[axis];
            self.x += k * innov;
            self.p -= k * self.p.row(axis);
        }
        symmetrize(&mut self.p);
        self.close_step();
    }

    fn start_at(&mut self, m: &Measurement) {
        let v = self.cfg.model.initial_speed_sigma_mps.powi(2);
        let a = self.cfg.model.initial_accel_sigma_mps2.powi(2);
        // Position covariance of the fix in the filter frame; an unobserved axis gets 1 km.
        let s = m.sigma.map(|s| if s.is_finite() { s * s } else { 1e6 });
        let r_local = Matrix3::from_diagonal(&nalgebra::Vector3::new(s[0], s[1], s[2]));
        let r = m.axes.transpose() * r_local * m.axes;
        self.x = State::zeros();
        self.x
            .fixed_rows_mut::<3>(0)
            .copy_from(&nalgebra::Vector3::from(m.z));
        self.p = Cov::zeros();
        self.p.fixed_view_mut::<3, 3>(0, 0).copy_from(&r);
        let kin = 3 * self.cfg.order;
        for i in 3..kin {
            self.p[(i, i)] = if i < 6 { v } else { a };
        }
        for (j, b) in self.cfg.biases.iter().enumerate() {
            let Some(b) = b else { continue };
            for i in 0..3 {
                let k = kin + 3 * j + i;
                let var = b.sigma_m[i] * b.sigma_m[i];
                self.p[(k, k)] = var;
                // Starting from a biased fix: the position is the fix minus the bias.
                if m.bias == Some(j) {
                    self.p[(i, i)] += var;
                    self.p[(i, k)] = -var;
                    self.p[(k, i)] = -var;
                }
            }
        }
        self.started = true;
        self.last_accept_s = m.t_s;
        self.accepted_here = true;
        self.t_s = m.t_s;
        if let Some(step) = self.steps.last_mut() {
            // A restart cuts the chain: the smoother must not pull the new start toward the
            // old track, so the step's prediction becomes uninformative.
            step.x_pred = self.x;
            step.p_pred = self.p * 1e6;
        }
        self.close_step();
    }

    fn close_step(&mut self) {
        if let Some(step) = self.steps.last_mut() {
            step.x = self.x;
            step.p = self.p;
        }
    }
}

/// Sequential scalar position updates along the fix's local axes. Returns the updated state and
/// covariance, the Mahalanobis distance squared of the innovation, and the number of observed
/// axes.
fn position_update<const N: usize>(
    x: &State<N>,
    p: &Cov<N>,
    m: &Measurement,
    bias_base: usize,
) -> (State<N>, Cov<N>, f64, usize) {
    let (mut x, mut p) = (*x, *p);
    let mut d2 = 0.0;
    let mut dims = 0;
    let z = nalgebra::Vector3::from(m.z);
    let z_local = m.axes * z;
    for row in 0..3 {
        let sigma = m.sigma[row];
        if !sigma.is_finite() || sigma <= 0.0 {
            continue;
        }
        let mut h = SVector::<f64, N>::zeros();
        for c in 0..3 {
            h[c] = m.axes[(row, c)];
            if let Some(j) = m.bias {
                h[bias_base + 3 * j + c] = m.axes[(row, c)];
            }
        }
        let predicted = (h.transpose() * x)[0];
        let ph = p * h;
        let s = (h.transpose() * ph)[0] + sigma * sigma;
        let innov = z_local[row] - predicted;
        d2 += innov * innov / s;
        let k = ph / s;
        x += k * innov;
        p -= k * ph.transpose();
        dims += 1;
    }
    symmetrize(&mut p);
    (x, p, d2, dims)
}

fn symmetrize<const N: usize>(p: &mut Cov<N>) {
    *p = (*p + p.transpose()) * 0.5;
}

/// Rauch-Tung-Striebel smoothing of the forward steps, in place: each step's `x`/`p` becomes the
/// estimate given all measurements.
pub(crate) fn smooth<const N: usize>(steps: &mut [Step<N>], cfg: &FilterConfig) {
    for k in (0..steps.len().saturating_sub(1)).rev() {
        let dt = steps[k + 1].t_s - steps[k].t_s;
        let f = transition::<N>(dt, cfg);
        let next = &steps[k + 1];
        let Some(p_pred_inv) = next.p_pred.cholesky().map(|c| c.inverse()) else {
            continue;
        };
        let g = steps[k].p * f.transpose() * p_pred_inv;
        let dx = next.x - next.x_pred;
        let dp = next.p - next.p_pred;
        let (x_s, mut p_s) = (steps[k].x + g * dx, steps[k].p + g * dp * g.transpose());
        symmetrize(&mut p_s);
        steps[k].x = x_s;
        steps[k].p = p_s;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cfg() -> FilterConfig {
        FilterConfig {
            order: 2,
            biases: [None; MAX_BIASED],
            model: MotionModel::CART,
            gate: GATE_999,
            restart_after_s: 5.0,
            zupt_sigma_mps: 0.01,
        }
    }

    fn meas(t: f64, e: f64, sigma: f64) -> Measurement {
        Measurement {
            t_s: t,
            z: [e, 0.0, 0.0],
            axes: Matrix3::identity(),
            sigma: [sigma; 3],
            fix: 0,
            bias: None,
            velocity: None,
        }
    }

    #[test]
    fn constant_velocity_is_tracked_and_smoothed_exactly() {
        let mut f = Forward::<6>::new(cfg());
        for i in 0..20 {
            let t = i as f64 * 0.7;
            f.predict_to(t, false);
            assert_eq!(f.update(&meas(t, 1.5 * t, 0.01)), Outcome::Accepted);
        }
        let mut steps = f.steps;
        smooth(&mut steps, &cfg());
        for s in &steps {
            assert!((s.x[0] - 1.5 * s.t_s).abs() < 0.01, "{} {}", s.t_s, s.x[0]);
            assert!((s.x[3] - 1.5).abs() < 0.05);
        }
    }

    /// The generic discretisation gives the textbook matrices: for constant velocity
    /// `Q = q [[dt³/3, dt²/2], [dt²/2, dt]]`, for constant acceleration
    /// `Q = q [[dt⁵/20, dt⁴/8, dt³/6], [dt⁴/8, dt³/3, dt²/2], [dt³/6, dt²/2, dt]]`.
    #[test]
    fn discretisation_matches_the_textbook() {
        let m = MotionModel {
            accel_psd_horizontal: 2.0,
            jerk_psd_horizontal: 2.0,
            ..MotionModel::CART
        };
        let dt = 0.7f64;
        let c6 = FilterConfig { model: m, ..cfg() };
        let q6 = process_noise::<6>(dt, &c6, false);
        assert!((q6[(0, 0)] - 2.0 * dt.powi(3) / 3.0).abs() < 1e-15);
        assert!((q6[(0, 3)] - 2.0 * dt.powi(2) / 2.0).abs() < 1e-15);
        assert!((q6[(3, 3)] - 2.0 * dt).abs() < 1e-15);
        let c9 = FilterConfig {
            model: m.with_dynamics(crate::motion::Dynamics::ConstantAcceleration),
            order: 3,
            ..cfg()
        };
        let q9 = process_noise::<9>(dt, &c9, false);
        let want = [
            [dt.powi(5) / 20.0, dt.powi(4) / 8.0, dt.powi(3) / 6.0],
            [dt.powi(4) / 8.0, dt.powi(3) / 3.0, dt * dt / 2.0],
            [dt.powi(3) / 6.0, dt * dt / 2.0, dt],
        ];
        for a in 0..3 {
            for b in 0..3 {
                assert!(
                    (q9[(1 + 3 * a, 1 + 3 * b)] - 2.0 * want[a][b]).abs() < 1e-15,
                    "{a} {b}"
                );
            }
        }
        let f9 = transition::<9>(dt, &c9);
        assert_eq!(
            (f9[(2, 5)], f9[(2, 8)], f9[(5, 8)]),
            (dt, dt * dt / 2.0, dt)
        );
    }

    #[test]
    fn outlier_is_gated_and_restart_follows_a_real_jump() {
        let mut f = Forward::<6>::new(cfg());
        for i in 0..5 {
            f.predict_to(i as f64, false);
            f.update(&meas(i as f64, 0.0, 0.02));
        }
        f.predict_to(5.0, false);
        assert_eq!(f.update(&meas(5.0, 20.0, 0.02)), Outcome::Rejected);
        // A real jump: later fixes agree with each other, and the filter follows them within
        // a few restart times (accepted once its predicted doubt has grown, or restarted).
        for i in 6..20 {
            f.predict_to(i as f64, false);
            f.update(&meas(i as f64, 20.0, 0.02));
        }
        assert!((f.x[0] - 20.0).abs() < 0.1, "{}", f.x[0]);
    }

    /// A car entering a 15 m corner at 12 m/s (9.6 m/s², four times what the car model
    /// expects), RTK fixes each second: every fix is kept, the corner ones as manoeuvres, and the
    /// filter ends on the track; a vague fix 20 m off in the corner is still rejected.
    #[test]
    fn a_hard_corner_is_a_manoeuvre_and_a_vague_outlier_still_fails() {
        let car = FilterConfig {
            model: MotionModel::CAR,
            ..cfg()
        };
        let (v, r) = (12.0, 15.0);
        let at = |t: f64| -> [f64; 2] {
            if t <= 5.0 {
                [v * t, 0.0]
            } else {
                let a = v * (t - 5.0) / r;
                [5.0 * v + r * a.sin(), r - r * a.cos()]
            }
        };
        let fix = |t: f64, offset: f64, sigma: f64| {
            let p = at(t);
            Measurement {
                z: [p[0] + offset, p[1], 0.0],
                ..meas(t, 0.0, sigma)
            }
        };
        let mut f = Forward::<6>::new(car);
        let mut outcomes = Vec::new();
        for i in 0..10 {
            let t = i as f64;
            f.predict_to(t, false);
            outcomes.push(f.update(&fix(t, 0.0, 0.01)));
            if i == 7 {
                assert_eq!(f.update(&fix(t, 20.0, 3.0)), Outcome::Rejected);
            }
        }
        assert!(!outcomes.contains(&Outcome::Rejected), "{outcomes:?}");
        assert!(!outcomes.contains(&Outcome::Restart), "{outcomes:?}");
        assert!(outcomes[6..].contains(&Outcome::Manoeuvre), "{outcomes:?}");
        let end = at(9.0);
        assert!((f.x[0] - end[0]).hypot(f.x[1] - end[1]) < 0.05);
    }
}
