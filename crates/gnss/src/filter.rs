//! The Kalman filter and the Rauch-Tung-Striebel smoother.
//!
//! State: position and velocity in a local ENU frame, `[e, n, u, ve, vn, vu]`, metres and m/s.
//! Model: constant velocity with white acceleration noise ([`MotionModel`]), exact for any step
//! length, so irregular fix times and gaps need no fixed step. Each fix is a position measurement
//! with its own covariance; it is applied as scalar updates along the fix's own east/north/up
//! axes (where its sigmas are independent), which also lets a fix without height observe only
//! the horizontal. A fix whose innovation is implausible (Mahalanobis distance above the gate)
//! is rejected; if nothing is accepted for a while although fixes keep coming, the filter
//! restarts at the next fix rather than rejecting the truth forever.

use nalgebra::{Matrix3, SMatrix, SVector};

use crate::motion::MotionModel;

/// State vector.
pub(crate) type State = SVector<f64, 6>;
/// State covariance.
pub(crate) type Cov = SMatrix<f64, 6, 6>;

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
}

/// What happened to one measurement.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Outcome {
    Accepted,
    Rejected,
    /// Accepted by restarting the filter at it.
    Restart,
}

/// One filter step: the prediction to `t_s` and the estimate after its measurements.
#[derive(Clone, Debug)]
pub(crate) struct Step {
    pub t_s: f64,
    pub x_pred: State,
    pub p_pred: Cov,
    pub x: State,
    pub p: Cov,
}

/// Filter settings.
#[derive(Clone, Copy, Debug)]
pub(crate) struct FilterConfig {
    pub model: MotionModel,
    /// Chi-square gate per observed dimension count (1, 2, 3).
    pub gate: [f64; 3],
    /// Restart when no measurement was accepted for this long, seconds.
    pub restart_after_s: f64,
    /// One-sigma of a zero-velocity pseudo-measurement, m/s.
    pub zupt_sigma_mps: f64,
}

/// Chi-square quantiles at 99.9 % for 1, 2 and 3 degrees of freedom.
pub(crate) const GATE_999: [f64; 3] = [10.83, 13.82, 16.27];

fn transition(dt: f64) -> Cov {
    let mut f = Cov::identity();
    for i in 0..3 {
        f[(i, i + 3)] = dt;
    }
    f
}

fn process_noise(dt: f64, m: &MotionModel) -> Cov {
    let mut q = Cov::zeros();
    for i in 0..3 {
        let s = m.psd(i);
        q[(i, i)] = s * dt.powi(3) / 3.0;
        q[(i, i + 3)] = s * dt * dt / 2.0;
        q[(i + 3, i)] = s * dt * dt / 2.0;
        q[(i + 3, i + 3)] = s * dt;
    }
    q
}

/// The forward filter's running state.
pub(crate) struct Forward {
    cfg: FilterConfig,
    x: State,
    p: Cov,
    t_s: f64,
    last_accept_s: f64,
    started: bool,
    pub steps: Vec<Step>,
}

impl Forward {
    pub fn new(cfg: FilterConfig) -> Forward {
        Forward {
            cfg,
            x: State::zeros(),
            p: Cov::identity(),
            t_s: 0.0,
            last_accept_s: 0.0,
            started: false,
            steps: Vec::new(),
        }
    }

    /// Predicts to `t_s` (no-op for the same instant as the last step) and opens a step there.
    /// `standing` says the antenna stood still over the whole interval: no acceleration, so no
    /// process noise, and the standing fixes average into one position.
    pub fn predict_to(&mut self, t_s: f64, standing: bool) {
        if self.started {
            let dt = (t_s - self.t_s).max(0.0);
            let f = transition(dt);
            self.x = f * self.x;
            self.p = f * self.p * f.transpose();
            if !standing {
                self.p += process_noise(dt, &self.cfg.model);
            }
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
        let (x, p, d2, dims) = position_update(&self.x, &self.p, m);
        if dims == 0 {
            return Outcome::Rejected;
        }
        if d2 <= self.cfg.gate[dims - 1] {
            self.x = x;
            self.p = p;
            self.last_accept_s = m.t_s;
            self.close_step();
            Outcome::Accepted
        } else if m.t_s - self.last_accept_s > self.cfg.restart_after_s {
            self.start_at(m);
            Outcome::Restart
        } else {
            Outcome::Rejected
        }
    }

    /// Applies a zero-velocity pseudo-measurement (all three axes) at the current step.
    pub fn zero_velocity(&mut self) {
        let r = self.cfg.zupt_sigma_mps.powi(2);
        for axis in 3..6 {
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
        for i in 3..6 {
            self.p[(i, i)] = v;
        }
        self.started = true;
        self.last_accept_s = m.t_s;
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
fn position_update(x: &State, p: &Cov, m: &Measurement) -> (State, Cov, f64, usize) {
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
        let mut h = SVector::<f64, 6>::zeros();
        for c in 0..3 {
            h[c] = m.axes[(row, c)];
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

fn symmetrize(p: &mut Cov) {
    *p = (*p + p.transpose()) * 0.5;
}

/// Rauch-Tung-Striebel smoothing of the forward steps, in place: each step's `x`/`p` becomes the
/// estimate given all measurements.
pub(crate) fn smooth(steps: &mut [Step]) {
    for k in (0..steps.len().saturating_sub(1)).rev() {
        let dt = steps[k + 1].t_s - steps[k].t_s;
        let f = transition(dt);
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
        }
    }

    #[test]
    fn constant_velocity_is_tracked_and_smoothed_exactly() {
        let mut f = Forward::new(cfg());
        for i in 0..20 {
            let t = i as f64 * 0.7;
            f.predict_to(t, false);
            assert_eq!(f.update(&meas(t, 1.5 * t, 0.01)), Outcome::Accepted);
        }
        let mut steps = f.steps;
        smooth(&mut steps);
        for s in &steps {
            assert!((s.x[0] - 1.5 * s.t_s).abs() < 0.01, "{} {}", s.t_s, s.x[0]);
            assert!((s.x[3] - 1.5).abs() < 0.05);
        }
    }

    #[test]
    fn outlier_is_gated_and_restart_follows_a_real_jump() {
        let mut f = Forward::new(cfg());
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
}
