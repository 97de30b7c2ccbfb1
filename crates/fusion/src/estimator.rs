//! The one estimator: the LiDAR's pose at every sweep, 6 degrees of freedom, from everything
//! that says where it was, solved together by Gauss-Newton as a batch smoother.
//!
//! - GNSS positions of the antenna (the trajectory at its epochs, each with its sigma), the
//!   lever arm turned by the estimated attitude ([`GnssFactor`]);
//! - the relative pose between consecutive sweeps from LiDAR odometry, with its information
//!   from the registration's normal equations, and, much weaker, the GNSS trajectory's own
//!   motion, so that a sweep the odometry could not register still has a neighbour
//!   ([`RelativeFactor`]);
//! - the direction of up in the sensor frame, from the ground each sweep sees
//!   ([`GravityFactor`]), and a weak heading from the track ([`HeadingFactor`]);
//! - where the drive comes back to a place, the relative pose of a later sweep and an earlier
//!   pass's, from registering the one on the other ([`LoopFactor`], [`crate::loops`]).
//!
//! Long-term heading and position come from the GNSS (the odometry's translations, body
//! sweep, laid over the GNSS displacements), short-term rotation and roll/pitch from the
//! LiDAR. Each pose touches only its neighbours, so the normal equations are block
//! tridiagonal: one forward and one backward pass solve them and, in the same recursion as a
//! Rauch-Tung-Striebel smoother, give each pose's covariance. Hand-written on nalgebra's 6x6
//! blocks: a sparse solver or factor-graph crate would bring a general graph for what is a
//! chain. The few loops between passes add blocks off the band: the chain's own recursion
//! then serves as the preconditioner of conjugate gradients on the whole system (exact in a
//! few iterations, as the loops are of low rank), and the covariance stays the chain's
//! without them (a little pessimistic where a loop closed).
//!
//! Poses: `R` turns sensor axes into CRS axes, `p` is the LiDAR origin (CRS metres). Each pose
//! is perturbed on the left: `R <- Exp(δθ) R`, `p <- p + δp`, parameters `[δθ, δp]` (radians
//! about the CRS axes, metres).

use nalgebra::{Matrix3, Matrix6, Rotation3, SMatrix, SVector, Vector3, Vector6};
use timebase::GpsTime;

use crate::{Error, Result};

/// Most Gauss-Newton rounds.
const MAX_ROUNDS: usize = 10;

/// A round that moves no pose more than this has converged: radians, metres.
const CONVERGED: (f64, f64) = (1e-7, 1e-5);

/// Huber threshold of the GNSS and relative factors, sigmas: beyond it a factor counts
/// linearly, so one wrong registration or one bad epoch cannot bend the chain.
const HUBER_SIGMAS: f64 = 3.0;

/// One pose of the chain.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Knot {
    /// Its instant (a sweep's middle).
    pub time: GpsTime,
    /// Sensor axes into CRS axes.
    pub rotation: Rotation3<f64>,
    /// LiDAR origin, CRS metres.
    pub origin_m: Vector3<f64>,
}

/// The antenna seen by the GNSS at an instant between knots `k` and `k + 1`, a share `w` of
/// the way (the pose there taken as the knots' blend).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GnssFactor {
    /// The knot before.
    pub k: usize,
    /// Share of the way to the next knot, 0..1.
    pub w: f64,
    /// The epoch's instant.
    pub time: GpsTime,
    /// The antenna's position, CRS metres.
    pub antenna_m: Vector3<f64>,
    /// Its information, 1/m² (the inverse covariance).
    pub info: Matrix3<f64>,
}

/// The pose of knot `k + 1` relative to knot `k`: `rotation = R_kᵀ R_{k+1}` and
/// `translation_m = R_kᵀ (p_{k+1} - p_k)` (metres, sensor frame of `k`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RelativeFactor {
    /// The earlier knot.
    pub k: usize,
    /// Rotation from `k`'s sensor frame to `k + 1`'s.
    pub rotation: Rotation3<f64>,
    /// Translation in `k`'s sensor frame, metres.
    pub translation_m: Vector3<f64>,
    /// Information of the residual `[Log(rotationᵀ R_kᵀ R_{k+1}) (k + 1's sweep), R_kᵀ (p_{k+1} -
    /// p_k) - translation_m]`, 1/rad² and 1/m².
    pub info: Matrix6<f64>,
}

/// The CRS's up (unit), seen in the sensor frame of knot `k` (from the ground's normal).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GravityFactor {
    /// The knot.
    pub k: usize,
    /// Up in the sensor frame (unit vector).
    pub up_sensor: Vector3<f64>,
    /// Information of the residual (the estimated up minus `up_sensor`, sensor frame),
    /// 1/rad²: pitch and roll may be known differently well (the track's slope is shared by
    /// many sweeps, the ground's roll is each sweep's own).
    pub info: Matrix3<f64>,
}

/// The heading of the vehicle's forward axis at knot `k`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HeadingFactor {
    /// The knot.
    pub k: usize,
    /// The vehicle's forward axis in the sensor frame (unit vector).
    pub forward_sensor: Vector3<f64>,
    /// Heading, radians clockwise from grid north.
    pub heading_rad: f64,
    /// Information, 1/rad².
    pub info: f64,
}

impl RelativeFactor {
    /// The relative pose of two registered poses, earlier `a` and later `b` (rotation, origin
    /// in CRS metres), whose registration's information `info_crs` is over a correction
    /// `[δθ, δp]` in CRS axes (1/rad², 1/m²): turned into the residual's axes
    /// ([`residual_axes`]).
    pub fn between(
        k: usize,
        (ra, pa): (&Rotation3<f64>, &Vector3<f64>),
        (rb, pb): (&Rotation3<f64>, &Vector3<f64>),
        info_crs: &Matrix6<f64>,
    ) -> RelativeFactor {
        let m = residual_axes(ra, rb);
        RelativeFactor {
            k,
            rotation: ra.inverse() * rb,
            translation_m: ra.inverse() * (pb - pa),
            info: m * info_crs * m.transpose(),
        }
    }
}

/// The rotation of CRS-axes parameters `[δθ, δp]` into a relative factor's residual axes:
/// the rotation into the later knot's sensor axes (`rb`), the translation into the earlier's
/// (`ra`).
pub(crate) fn residual_axes(ra: &Rotation3<f64>, rb: &Rotation3<f64>) -> Matrix6<f64> {
    let mut m = Matrix6::zeros();
    m.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&rb.matrix().transpose());
    m.fixed_view_mut::<3, 3>(3, 3)
        .copy_from(&ra.matrix().transpose());
    m
}

/// The pose of knot `later` relative to an earlier pass's knot `relative.k`: the residual
/// and information of a [`RelativeFactor`], between two knots a lap apart.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LoopFactor {
    /// The relative pose; its `k` is the earlier knot.
    pub relative: RelativeFactor,
    /// The later knot.
    pub later: usize,
}

/// Everything known about the chain.
#[derive(Clone, Debug, Default)]
pub struct Problem {
    /// The poses, in time order, at their first guesses.
    pub knots: Vec<Knot>,
    /// Antenna minus LiDAR origin, sensor frame, metres.
    pub lever_sensor_m: Vector3<f64>,
    /// GNSS epochs.
    pub gnss: Vec<GnssFactor>,
    /// Relative poses of consecutive knots (odometry and the GNSS trajectory's motion).
    pub relative: Vec<RelativeFactor>,
    /// Up from the ground.
    pub gravity: Vec<GravityFactor>,
    /// Heading from the track.
    pub heading: Vec<HeadingFactor>,
    /// Relative poses between the passes of a revisit.
    pub loops: Vec<LoopFactor>,
}

/// The solved chain.
#[derive(Clone, Debug)]
pub struct Solution {
    /// The poses.
    pub knots: Vec<Knot>,
    /// Each pose's covariance, `[δθ, δp]` (rad², m²).
    pub covariance: Vec<Matrix6<f64>>,
    /// Gauss-Newton rounds run.
    pub rounds: usize,
}

/// `Exp(v)`, the rotation by the rotation vector `v` (radians).
fn exp(v: &Vector3<f64>) -> Rotation3<f64> {
    Rotation3::new(*v)
}

/// `Log(r)`, the rotation vector of `r` (radians), through its quaternion: robust where the
/// matrix's trace rounds past 3 (a rotation within rounding of the identity), where the
/// angle from the trace would be NaN.
pub fn log(r: &Rotation3<f64>) -> Vector3<f64> {
    nalgebra::UnitQuaternion::from_rotation_matrix(r).scaled_axis()
}

/// First order of the inverse right Jacobian of SO(3): `I + [r]× / 2`.
fn jr_inv(r: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::identity() + r.cross_matrix() * 0.5
}

/// Residual and Jacobians (`k`, `k + 1`) of a GNSS factor.
pub(crate) fn gnss_terms(
    f: &GnssFactor,
    a: &Knot,
    b: &Knot,
    lever: &Vector3<f64>,
) -> (Vector3<f64>, SMatrix<f64, 3, 6>, SMatrix<f64, 3, 6>) {
    let (la, lb) = (a.rotation * lever, b.rotation * lever);
    let r = (a.origin_m + la) * (1.0 - f.w) + (b.origin_m + lb) * f.w - f.antenna_m;
    let block = |l: &Vector3<f64>, s: f64| {
        let mut j = SMatrix::<f64, 3, 6>::zeros();
        j.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&(-l.cross_matrix() * s));
        j.fixed_view_mut::<3, 3>(0, 3)
            .copy_from(&(Matrix3::identity() * s));
        j
    };
    (r, block(&la, 1.0 - f.w), block(&lb, f.w))
}

/// Residual and Jacobians (`k`, `k + 1`) of a relative factor.
pub(crate) fn relative_terms(
    f: &RelativeFactor,
    a: &Knot,
    b: &Knot,
) -> (Vector6<f64>, Matrix6<f64>, Matrix6<f64>) {
    let d = b.origin_m - a.origin_m;
    let e = f.rotation.inverse() * a.rotation.inverse() * b.rotation;
    let r_rot = log(&e);
    let r_t = a.rotation.inverse() * d - f.translation_m;
    let jr = jr_inv(&r_rot) * b.rotation.matrix().transpose();
    let rat = a.rotation.matrix().transpose();
    let mut ja = Matrix6::zeros();
    let mut jb = Matrix6::zeros();
    ja.fixed_view_mut::<3, 3>(0, 0).copy_from(&(-jr));
    jb.fixed_view_mut::<3, 3>(0, 0).copy_from(&jr);
    ja.fixed_view_mut::<3, 3>(3, 0)
        .copy_from(&(rat * d.cross_matrix()));
    ja.fixed_view_mut::<3, 3>(3, 3).copy_from(&(-rat));
    jb.fixed_view_mut::<3, 3>(3, 3).copy_from(&rat);
    let mut r = Vector6::zeros();
    r.fixed_rows_mut::<3>(0).copy_from(&r_rot);
    r.fixed_rows_mut::<3>(3).copy_from(&r_t);
    (r, ja, jb)
}

/// Residual and Jacobian of a gravity factor.
pub(crate) fn gravity_terms(f: &GravityFactor, a: &Knot) -> (Vector3<f64>, SMatrix<f64, 3, 6>) {
    let rt = a.rotation.matrix().transpose();
    let r = rt * Vector3::z() - f.up_sensor;
    let mut j = SMatrix::<f64, 3, 6>::zeros();
    j.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&(rt * Vector3::z().cross_matrix()));
    (r, j)
}

/// Residual and Jacobian of a heading factor.
pub(crate) fn heading_terms(f: &HeadingFactor, a: &Knot) -> (SVector<f64, 1>, SMatrix<f64, 1, 6>) {
    let v = a.rotation * f.forward_sensor;
    let h = v.x.atan2(v.y);
    let r = crate::pose::wrap_rad(h - f.heading_rad);
    let n = (v.x * v.x + v.y * v.y).max(1e-12);
    let dh = SMatrix::<f64, 1, 3>::new(v.y / n, -v.x / n, 0.0);
    let jt = dh * (-v.cross_matrix());
    let mut j = SMatrix::<f64, 1, 6>::zeros();
    j.fixed_view_mut::<1, 3>(0, 0).copy_from(&jt);
    (SVector::<f64, 1>::new(r), j)
}

/// Huber weight of a residual whose squared norm in sigmas is `e`.
fn huber(e: f64) -> f64 {
    // A semi-definite information can give a squared norm a rounding below zero.
    let s = e.max(0.0).sqrt();
    if s <= HUBER_SIGMAS {
        1.0
    } else {
        HUBER_SIGMAS / s
    }
}

/// The step of each pose, and (when asked for) each pose's covariance.
type Steps = (Vec<Vector6<f64>>, Vec<Matrix6<f64>>);

/// A factor's share of the normal equations: `(Jᵀ I J, Jᵀ I r)` for its residual `r`, Jacobian
/// `j` and information `info` (the estimator's and the gate's filter alike).
pub(crate) fn normal_terms<const R: usize, const C: usize>(
    j: &SMatrix<f64, R, C>,
    info: &SMatrix<f64, R, R>,
    r: &SVector<f64, R>,
) -> (SMatrix<f64, C, C>, SVector<f64, C>) {
    let jt_i = j.transpose() * info;
    (jt_i * j, jt_i * r)
}

/// The normal equations of the chain: diagonal blocks, the blocks between each knot and the
/// next, the gradient; and the loops' terms, off the band.
struct Normal {
    diag: Vec<Matrix6<f64>>,
    next: Vec<Matrix6<f64>>,
    grad: Vec<Vector6<f64>>,
    loops: Vec<LoopTerms>,
}

/// One loop's share of the normal equations between knots `a < b`: the blocks `H_aa`,
/// `H_ab` and `H_bb` (its gradient is in [`Normal::grad`]).
struct LoopTerms {
    a: usize,
    b: usize,
    aa: Matrix6<f64>,
    ab: Matrix6<f64>,
    bb: Matrix6<f64>,
}

/// Most conjugate-gradient iterations of a system with loops: each loop adds six directions
/// the chain's recursion does not precondition, and the iteration is exact after that many.
const MAX_CG_ITERATIONS: usize = 500;

/// Conjugate gradients stop when the residual is this share of the right-hand side's norm: a
/// Gauss-Newton round's step need not be exact, the next round mends it (on the two-lap drive,
/// 90 iterations a round instead of 120 at 1e-8, the same poses to 0.01 mm).
const CG_TOLERANCE: f64 = 1e-6;

/// The chain's block recursion, factored once and applied to any right-hand side: the
/// inverted Schur complements and the multipliers of the forward elimination.
struct Factor<'a> {
    next: &'a [Matrix6<f64>],
    s_inv: Vec<Matrix6<f64>>,
    bt_sinv: Vec<Matrix6<f64>>,
}

impl Factor<'_> {
    /// `T⁻¹ rhs` for the chain's band `T`.
    fn apply(&self, rhs: &[Vector6<f64>]) -> Vec<Vector6<f64>> {
        let n = rhs.len();
        let mut y: Vec<Vector6<f64>> = Vec::with_capacity(n);
        for k in 0..n {
            let mut yk = rhs[k];
            if k > 0 {
                yk -= self.bt_sinv[k] * y[k - 1];
            }
            y.push(yk);
        }
        let mut x = vec![Vector6::zeros(); n];
        for k in (0..n).rev() {
            let mut r = y[k];
            if k + 1 < n {
                r -= self.next[k] * x[k + 1];
            }
            x[k] = self.s_inv[k] * r;
        }
        x
    }

    /// The diagonal blocks of `T⁻¹`, as the Rauch-Tung-Striebel smoother's backward pass.
    fn covariance(&self) -> Vec<Matrix6<f64>> {
        let n = self.s_inv.len();
        let mut cov = vec![Matrix6::zeros(); n];
        for k in (0..n).rev() {
            cov[k] = self.s_inv[k];
            if k + 1 < n {
                let g = self.s_inv[k] * self.next[k];
                let later = cov[k + 1];
                cov[k] += g * later * g.transpose();
            }
        }
        cov
    }
}

/// The sum over knots of `a_k · b_k`.
fn dot(a: &[Vector6<f64>], b: &[Vector6<f64>]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x.dot(y)).sum()
}

impl Normal {
    fn new(n: usize) -> Normal {
        Normal {
            diag: vec![Matrix6::zeros(); n],
            next: vec![Matrix6::zeros(); n.saturating_sub(1)],
            grad: vec![Vector6::zeros(); n],
            loops: Vec::new(),
        }
    }

    fn unary<const R: usize>(
        &mut self,
        k: usize,
        j: &SMatrix<f64, R, 6>,
        info: &SMatrix<f64, R, R>,
        r: &SVector<f64, R>,
    ) {
        let (h, g) = normal_terms(j, info, r);
        self.diag[k] += h;
        self.grad[k] += g;
    }

    fn pair<const R: usize>(
        &mut self,
        k: usize,
        ja: &SMatrix<f64, R, 6>,
        jb: &SMatrix<f64, R, 6>,
        info: &SMatrix<f64, R, R>,
        r: &SVector<f64, R>,
    ) {
        let (ja_i, jb_i) = (ja.transpose() * info, jb.transpose() * info);
        self.diag[k] += ja_i * ja;
        self.diag[k + 1] += jb_i * jb;
        self.next[k] += ja_i * jb;
        self.grad[k] += ja_i * r;
        self.grad[k + 1] += jb_i * r;
    }

    /// A loop's share between knots `a < b` (not neighbours).
    fn far<const R: usize>(
        &mut self,
        (a, b): (usize, usize),
        ja: &SMatrix<f64, R, 6>,
        jb: &SMatrix<f64, R, 6>,
        info: &SMatrix<f64, R, R>,
        r: &SVector<f64, R>,
    ) {
        let (ja_i, jb_i) = (ja.transpose() * info, jb.transpose() * info);
        self.grad[a] += ja_i * r;
        self.grad[b] += jb_i * r;
        self.loops.push(LoopTerms {
            a,
            b,
            aa: ja_i * ja,
            ab: ja_i * jb,
            bb: jb_i * jb,
        });
    }

    /// The band factored by block elimination forward; `None` where a Schur complement is
    /// not positive definite (a knot the factors leave undetermined).
    fn factor(&self) -> Option<Factor<'_>> {
        let n = self.diag.len();
        let mut s_inv: Vec<Matrix6<f64>> = Vec::with_capacity(n);
        let mut bt_sinv: Vec<Matrix6<f64>> = Vec::with_capacity(n);
        for k in 0..n {
            let mut s = self.diag[k];
            let mut m = Matrix6::zeros();
            if k > 0 {
                let b = &self.next[k - 1];
                m = b.transpose() * s_inv[k - 1];
                s -= m * b;
            }
            s_inv.push(s.cholesky()?.inverse());
            bt_sinv.push(m);
        }
        Some(Factor {
            next: &self.next,
            s_inv,
            bt_sinv,
        })
    }

    /// `H v`, the band's and the loops' blocks.
    fn mul(&self, v: &[Vector6<f64>]) -> Vec<Vector6<f64>> {
        let n = v.len();
        let mut out: Vec<Vector6<f64>> = (0..n).map(|k| self.diag[k] * v[k]).collect();
        for k in 0..n.saturating_sub(1) {
            out[k] += self.next[k] * v[k + 1];
            out[k + 1] += self.next[k].transpose() * v[k];
        }
        for l in &self.loops {
            out[l.a] += l.aa * v[l.a] + l.ab * v[l.b];
            out[l.b] += l.ab.transpose() * v[l.a] + l.bb * v[l.b];
        }
        out
    }

    /// Solves `H x = -g`: by the band's recursion (forward elimination, substitution back),
    /// and with loops by conjugate gradients preconditioned with it; with `covariance`, also
    /// the band's diagonal blocks of the inverse (each pose's covariance, the loops' information
    /// left out).
    fn solve(&self, covariance: bool) -> Option<Steps> {
        let f = self.factor()?;
        let b: Vec<Vector6<f64>> = self.grad.iter().map(|g| -g).collect();
        let mut x = f.apply(&b);
        if !self.loops.is_empty() {
            let hx = self.mul(&x);
            let mut r: Vec<Vector6<f64>> = b.iter().zip(&hx).map(|(b, h)| b - h).collect();
            let mut z = f.apply(&r);
            let mut p = z.clone();
            let mut rz = dot(&r, &z);
            let stop = CG_TOLERANCE * dot(&b, &b).sqrt();
            for _ in 0..MAX_CG_ITERATIONS {
                if dot(&r, &r).sqrt() <= stop || rz <= 0.0 {
                    break;
                }
                let q = self.mul(&p);
                let alpha = rz / dot(&p, &q);
                for k in 0..x.len() {
                    x[k] += p[k] * alpha;
                    r[k] -= q[k] * alpha;
                }
                z = f.apply(&r);
                let rz_next = dot(&r, &z);
                let beta = rz_next / rz;
                rz = rz_next;
                for k in 0..p.len() {
                    p[k] = z[k] + p[k] * beta;
                }
            }
        }
        let cov = if covariance {
            f.covariance()
        } else {
            Vec::new()
        };
        Some((x, cov))
    }
}

/// The normal equations of `p` at the knots `at`.
fn linearise(p: &Problem, at: &[Knot]) -> Normal {
    let mut n = Normal::new(at.len());
    for f in &p.gnss {
        let (r, ja, jb) = gnss_terms(f, &at[f.k], &at[f.k + 1], &p.lever_sensor_m);
        let info = f.info * huber(r.dot(&(f.info * r)));
        n.pair(f.k, &ja, &jb, &info, &r);
    }
    for f in &p.relative {
        let (r, ja, jb) = relative_terms(f, &at[f.k], &at[f.k + 1]);
        let info = f.info * huber(r.dot(&(f.info * r)));
        n.pair(f.k, &ja, &jb, &info, &r);
    }
    for f in &p.gravity {
        let (r, j) = gravity_terms(f, &at[f.k]);
        n.unary(f.k, &j, &f.info, &r);
    }
    for f in &p.heading {
        let (r, j) = heading_terms(f, &at[f.k]);
        n.unary(f.k, &j, &SMatrix::<f64, 1, 1>::new(f.info), &r);
    }
    for f in &p.loops {
        let (a, b) = (f.relative.k, f.later);
        let (r, ja, jb) = relative_terms(&f.relative, &at[a], &at[b]);
        let info = f.relative.info * huber(r.dot(&(f.relative.info * r)));
        n.far((a, b), &ja, &jb, &info, &r);
    }
    n
}

/// Solves the chain from the knots' first guesses. Fails when the factors leave a pose
/// undetermined (a knot with no relative factor to either side and nothing of its own).
pub fn solve(p: &Problem) -> Result<Solution> {
    let mut at = p.knots.clone();
    let singular = || Error::Input {
        message: "the pose chain is undetermined (a sweep with nothing to place it)".into(),
    };
    let mut rounds = 0;
    while rounds < MAX_ROUNDS {
        rounds += 1;
        let (x, _) = linearise(p, &at).solve(false).ok_or_else(singular)?;
        let mut moved: (f64, f64) = (0.0, 0.0);
        for (knot, dx) in at.iter_mut().zip(&x) {
            let (dr, dp) = (
                dx.fixed_rows::<3>(0).into_owned(),
                dx.fixed_rows::<3>(3).into_owned(),
            );
            knot.rotation = exp(&dr) * knot.rotation;
            knot.origin_m += dp;
            moved = (moved.0.max(dr.norm()), moved.1.max(dp.norm()));
        }
        if moved.0 < CONVERGED.0 && moved.1 < CONVERGED.1 {
            break;
        }
    }
    let (_, covariance) = linearise(p, &at).solve(true).ok_or_else(singular)?;
    Ok(Solution {
        knots: at,
        covariance,
        rounds,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn knot(k: i64, rpy: [f64; 3], p: [f64; 3]) -> Knot {
        Knot {
            time: GpsTime::from_nanos(k * 100_000_000),
            rotation: Rotation3::from_euler_angles(rpy[0], rpy[1], rpy[2]),
            origin_m: Vector3::from(p),
        }
    }

    /// The knot moved by the perturbation `[δθ, δp]`.
    fn perturbed(k: &Knot, dx: &Vector6<f64>) -> Knot {
        Knot {
            time: k.time,
            rotation: exp(&dx.fixed_rows::<3>(0).into_owned()) * k.rotation,
            origin_m: k.origin_m + dx.fixed_rows::<3>(3),
        }
    }

    /// The logarithm is zero, not NaN, for a product that rounds off the identity, and
    /// inverts the exponential.
    #[test]
    fn log_is_robust() {
        let r = Rotation3::from_euler_angles(0.3, -1.2, 2.9);
        let id = r.inverse() * r;
        assert!(log(&id).norm() < 1e-12);
        let v = Vector3::new(0.1, -0.2, 0.3);
        assert!((log(&exp(&v)) - v).norm() < 1e-12);
    }

    /// Central differences of `residual` in each of the six parameters of a knot.
    fn finite_differences<const R: usize>(
        k: &Knot,
        residual: impl Fn(&Knot) -> SVector<f64, R>,
    ) -> SMatrix<f64, R, 6> {
        let mut j = SMatrix::<f64, R, 6>::zeros();
        for i in 0..6 {
            let mut e = Vector6::zeros();
            e[i] = 1e-6;
            let d = (residual(&perturbed(k, &e)) - residual(&perturbed(k, &-e))) / 2e-6;
            j.set_column(i, &d);
        }
        j
    }

    fn close<const R: usize>(a: &SMatrix<f64, R, 6>, b: &SMatrix<f64, R, 6>, tol: f64) {
        assert!((a - b).norm() < tol, "analytic {a} finite differences {b}");
    }

    /// Every residual's Jacobian against central finite differences, away from the solution
    /// (residuals of a few degrees and decimetres).
    #[test]
    fn jacobians_match_finite_differences() {
        let a = knot(0, [0.03, -0.02, 1.2], [650.0, 240.0, 110.0]);
        let b = knot(1, [0.01, 0.04, 1.3], [650.4, 241.1, 110.05]);
        let lever = Vector3::new(0.1, -0.2, 0.35);
        let g = GnssFactor {
            k: 0,
            w: 0.3,
            time: GpsTime::from_nanos(30_000_000),
            antenna_m: Vector3::new(650.1, 240.2, 110.4),
            info: Matrix3::identity(),
        };
        let (_, ja, jb) = gnss_terms(&g, &a, &b, &lever);
        close(
            &ja,
            &finite_differences(&a, |x| gnss_terms(&g, x, &b, &lever).0),
            1e-6,
        );
        close(
            &jb,
            &finite_differences(&b, |x| gnss_terms(&g, &a, x, &lever).0),
            1e-6,
        );
        let rel = RelativeFactor {
            k: 0,
            rotation: Rotation3::from_euler_angles(-0.01, 0.02, 0.05),
            translation_m: Vector3::new(0.1, 1.0, 0.0),
            info: Matrix6::identity(),
        };
        let (r, ja, jb) = relative_terms(&rel, &a, &b);
        // The rotation rows use the first-order inverse right Jacobian: exact to |r|².
        let tol = 1e-6 + r.fixed_rows::<3>(0).norm_squared();
        close(
            &ja,
            &finite_differences(&a, |x| relative_terms(&rel, x, &b).0),
            tol,
        );
        close(
            &jb,
            &finite_differences(&b, |x| relative_terms(&rel, &a, x).0),
            tol,
        );
        let grav = GravityFactor {
            k: 0,
            up_sensor: Vector3::new(0.01, -0.02, 1.0).normalize(),
            info: Matrix3::identity(),
        };
        let (_, j) = gravity_terms(&grav, &a);
        close(
            &j,
            &finite_differences(&a, |x| gravity_terms(&grav, x).0),
            1e-6,
        );
        let head = HeadingFactor {
            k: 0,
            forward_sensor: Vector3::y(),
            heading_rad: 0.5,
            info: 1.0,
        };
        let (_, j) = heading_terms(&head, &a);
        close(
            &j,
            &finite_differences(&a, |x| heading_terms(&head, x).0),
            1e-6,
        );
    }

    /// Uniform draws in [-1, 1] from a seeded xorshift.
    struct Draws(u64);

    impl Draws {
        fn next(&mut self) -> f64 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            (self.0 % 2001) as f64 / 1000.0 - 1.0
        }

        fn matrix(&mut self) -> Matrix6<f64> {
            Matrix6::from_fn(|_, _| self.next())
        }
    }

    /// A random positive definite band of `n` knots, with a gradient.
    fn random_band(n: usize, draws: &mut Draws) -> Normal {
        let mut sys = Normal::new(n);
        for k in 0..n {
            let a = draws.matrix();
            sys.diag[k] = a * a.transpose() + Matrix6::identity() * 6.0;
            sys.grad[k] = Vector6::from_fn(|_, _| draws.next());
            if k + 1 < n {
                sys.next[k] = draws.matrix();
            }
        }
        sys
    }

    /// `sys`'s whole matrix, the band's blocks and the loops', and its gradient.
    fn dense(sys: &Normal) -> (nalgebra::DMatrix<f64>, nalgebra::DVector<f64>) {
        let n = sys.diag.len();
        let mut dense = nalgebra::DMatrix::<f64>::zeros(6 * n, 6 * n);
        let mut put = |i: usize, j: usize, m: &Matrix6<f64>| {
            let mut v = dense.view_mut((6 * i, 6 * j), (6, 6));
            v += m;
        };
        for k in 0..n {
            put(k, k, &sys.diag[k]);
            if k + 1 < n {
                put(k, k + 1, &sys.next[k]);
                put(k + 1, k, &sys.next[k].transpose());
            }
        }
        for l in &sys.loops {
            put(l.a, l.a, &l.aa);
            put(l.b, l.b, &l.bb);
            put(l.a, l.b, &l.ab);
            put(l.b, l.a, &l.ab.transpose());
        }
        let g = nalgebra::DVector::from_iterator(
            6 * n,
            sys.grad.iter().flat_map(|v| v.iter().copied()),
        );
        (dense, g)
    }

    /// The block recursion gives the same step and the same covariance blocks as a dense
    /// solve of the same normal equations.
    #[test]
    fn block_solve_matches_dense() {
        let n = 5;
        let sys = random_band(n, &mut Draws(0x9E37_79B9_7F4A_7C15));
        let (dense, g) = dense(&sys);
        let (x, cov) = sys.solve(true).unwrap();
        let inv = dense.try_inverse().unwrap();
        let want = -(&inv * g);
        for k in 0..n {
            let got = nalgebra::DVector::from_column_slice(x[k].as_slice());
            assert!((got - want.rows(6 * k, 6)).norm() < 1e-9);
            assert!((cov[k] - inv.view((6 * k, 6 * k), (6, 6))).norm() < 1e-9);
        }
    }

    /// With loops off the band (knots 0-5 and 2-7 of eight, strong against the band), the
    /// preconditioned conjugate gradients give the dense solve's step, and the covariance is
    /// the band's alone.
    #[test]
    fn loops_solve_matches_dense() {
        let n = 8;
        let mut draws = Draws(0x2545_F491_4F6C_DD1D);
        let mut sys = random_band(n, &mut draws);
        let band = sys.solve(true).unwrap().1;
        for (a, b) in [(0, 5), (2, 7)] {
            let (ja, jb) = (draws.matrix(), draws.matrix());
            let r = Vector6::from_fn(|_, _| draws.next());
            sys.far((a, b), &ja, &jb, &(Matrix6::identity() * 1e3), &r);
        }
        let (dense, g) = dense(&sys);
        let (x, cov) = sys.solve(true).unwrap();
        let want = -(dense.try_inverse().unwrap() * g);
        for k in 0..n {
            let got = nalgebra::DVector::from_column_slice(x[k].as_slice());
            let err = (got - want.rows(6 * k, 6)).norm();
            assert!(err < 1e-6 * want.norm(), "knot {k}: {err}");
            assert_eq!(cov[k], band[k]);
        }
    }

    /// Two passes along one line, 30 s of drift apart (the step between them barely known),
    /// their GNSS off by +3 cm and -3 cm across: alone each pass follows its own bias; tied by
    /// one loop at their middles (the same place, the same pose: 0.1 mm, 10 µrad), both lie on
    /// the line to 2 mm and agree to a millimetre.
    #[test]
    fn a_loop_makes_two_passes_agree() {
        let n = 40;
        let along = |k: usize| 0.5 * (k % 20) as f64;
        let knots: Vec<Knot> = (0..n)
            .map(|k| knot(k as i64, [0.0; 3], [0.0, along(k), 0.0]))
            .collect();
        let relative = (0..n - 1)
            .map(|k| RelativeFactor {
                k,
                rotation: Rotation3::identity(),
                translation_m: Vector3::new(0.0, along(k + 1) - along(k), 0.0),
                info: if k == 19 {
                    Matrix6::identity()
                } else {
                    Matrix6::from_diagonal(&Vector6::new(1e12, 1e12, 1e12, 1e8, 1e8, 1e8))
                },
            })
            .collect();
        // Each pass's epochs at its first 19 knots (the chain's last knot takes none).
        let gnss = (0..n - 1)
            .filter(|&k| k != 19)
            .map(|k| GnssFactor {
                k,
                w: 0.0,
                time: knots[k].time,
                antenna_m: Vector3::new(if k < 20 { 0.03 } else { -0.03 }, along(k), 0.0),
                info: Matrix3::identity() / (0.02f64 * 0.02),
            })
            .collect();
        let gravity = (0..n)
            .map(|k| GravityFactor {
                k,
                up_sensor: Vector3::z(),
                info: Matrix3::identity() * 1e6,
            })
            .collect();
        let mut p = Problem {
            knots,
            lever_sensor_m: Vector3::zeros(),
            gnss,
            relative,
            gravity,
            heading: Vec::new(),
            loops: Vec::new(),
        };
        let alone = solve(&p).unwrap();
        assert!((alone.knots[10].origin_m.x - 0.03).abs() < 0.002);
        assert!((alone.knots[30].origin_m.x + 0.03).abs() < 0.002);
        p.loops.push(LoopFactor {
            relative: RelativeFactor {
                k: 10,
                rotation: Rotation3::identity(),
                translation_m: Vector3::zeros(),
                info: Matrix6::from_diagonal(&Vector6::new(1e10, 1e10, 1e10, 1e8, 1e8, 1e8)),
            },
            later: 30,
        });
        let tied = solve(&p).unwrap();
        for k in 0..20 {
            let (a, b) = (tied.knots[k].origin_m, tied.knots[k + 20].origin_m);
            assert!(a.x.abs() < 0.002 && b.x.abs() < 0.002, "knot {k}: {a} {b}");
            assert!((a - b).norm() < 0.001, "knot {k}: {a} {b}");
        }
    }

    /// The Huber weight is 1 near the solution, falls off beyond three sigmas, and is never
    /// NaN for a squared norm rounded below zero.
    #[test]
    fn huber_weights() {
        assert_eq!(huber(4.0), 1.0);
        assert_eq!(huber(-1e-18), 1.0);
        assert!((huber(36.0) - 0.5).abs() < 1e-12);
    }

    /// A straight chain where the odometry is good and the GNSS noisy (2 cm either side of
    /// the line, alternating): the solution's relative poses are the odometry's and it lies on
    /// the line, the GNSS's average.
    #[test]
    fn odometry_and_gnss_together() {
        let n = 50;
        let knots: Vec<Knot> = (0..n)
            .map(|k| knot(k as i64, [0.0, 0.0, 0.0], [0.0, k as f64 * 0.1, 0.0]))
            .collect();
        let relative = (0..n - 1)
            .map(|k| RelativeFactor {
                k,
                rotation: Rotation3::identity(),
                translation_m: Vector3::new(0.0, 0.1, 0.0),
                info: Matrix6::identity() * 1e8,
            })
            .collect();
        // GNSS alternating 2 cm either side of the truth, every 10th knot.
        let gnss = (0..n - 1)
            .step_by(10)
            .enumerate()
            .map(|(i, k)| GnssFactor {
                k,
                w: 0.0,
                time: knots[k].time,
                antenna_m: Vector3::new(if i % 2 == 0 { 0.02 } else { -0.02 }, k as f64 * 0.1, 0.0),
                info: Matrix3::identity() * 1e4,
            })
            .collect();
        let gravity = (0..n)
            .map(|k| GravityFactor {
                k,
                up_sensor: Vector3::z(),
                info: Matrix3::identity() * 1e6,
            })
            .collect();
        let heading = vec![HeadingFactor {
            k: 0,
            forward_sensor: Vector3::y(),
            heading_rad: 0.0,
            info: 1e6,
        }];
        let p = Problem {
            knots,
            lever_sensor_m: Vector3::zeros(),
            gnss,
            relative,
            gravity,
            heading,
            loops: Vec::new(),
        };
        let s = solve(&p).unwrap();
        for k in 0..n - 1 {
            let (a, b) = (&s.knots[k], &s.knots[k + 1]);
            let turn = log(&(a.rotation.inverse() * b.rotation));
            assert!(turn.norm() < 1e-5, "{turn}");
            assert!((b.origin_m - a.origin_m - Vector3::new(0.0, 0.1, 0.0)).norm() < 1e-5);
            assert!(a.origin_m.x.abs() < 0.005, "{}", a.origin_m);
        }
        assert!(s
            .covariance
            .iter()
            .all(|c| c.diagonal().iter().all(|&v| v > 0.0)));
        assert!(s.rounds < MAX_ROUNDS);
    }

    /// A ground-only stretch: the registration pins only height, roll and pitch (a plane
    /// leaves x, y and heading free), the ground gives up, the GNSS its epochs once a second
    /// on a 3 % climb. Started 0.5 m high and tilted by 2 degrees, the chain comes back to the
    /// ramp's height to the millimetre and its tilt to a hundredth of a degree, the GNSS and the
    /// weak track motion holding the free directions.
    #[test]
    fn a_ground_only_stretch_keeps_height_and_tilt() {
        let n = 60;
        let t = |k: usize| GpsTime::from_nanos(k as i64 * 100_000_000);
        let truth = |k: usize| Vector3::new(0.0, 0.12 * k as f64, 0.0036 * k as f64);
        let slope = (0.03f64).atan();
        let knots: Vec<Knot> = (0..n)
            .map(|k| Knot {
                time: t(k),
                rotation: Rotation3::from_euler_angles(0.035, slope - 0.035, 0.0),
                origin_m: truth(k) + Vector3::new(0.0, 0.0, 0.5),
            })
            .collect();
        // The sweep frame is pitched up by the slope: x right, y along the ramp, z its normal.
        let pitched = Rotation3::from_euler_angles(slope, 0.0, 0.0);
        let plane = Matrix6::from_diagonal(&Vector6::new(1e6, 1e6, 0.0, 0.0, 0.0, 1e6));
        let weak = Matrix6::from_diagonal(&Vector6::new(1e2, 1e2, 1e2, 4e2, 4e2, 4e2));
        let mut relative = Vec::new();
        for k in 0..n - 1 {
            let step = pitched.inverse() * (truth(k + 1) - truth(k));
            relative.push(RelativeFactor {
                k,
                rotation: Rotation3::identity(),
                translation_m: step,
                info: plane,
            });
            relative.push(RelativeFactor {
                k,
                rotation: Rotation3::identity(),
                translation_m: step,
                info: weak,
            });
        }
        let gnss = (0..n - 1)
            .step_by(10)
            .map(|k| GnssFactor {
                k,
                w: 0.0,
                time: t(k),
                antenna_m: truth(k) + pitched * Vector3::new(0.0, 0.0, 0.3),
                info: Matrix3::from_diagonal(&Vector3::new(1e4, 1e4, 2.5e3)),
            })
            .collect();
        let gravity = (0..n)
            .map(|k| GravityFactor {
                k,
                up_sensor: pitched.inverse() * Vector3::z(),
                info: Matrix3::identity() / (0.009f64 * 0.009),
            })
            .collect();
        let p = Problem {
            knots,
            lever_sensor_m: Vector3::new(0.0, 0.0, 0.3),
            gnss,
            relative,
            gravity,
            heading: Vec::new(),
            loops: Vec::new(),
        };
        let s = solve(&p).unwrap();
        for (k, knot) in s.knots.iter().enumerate() {
            let dz = knot.origin_m.z - truth(k).z;
            assert!(dz.abs() < 0.005, "knot {k}: {dz} m");
            let tilt = log(&(pitched.inverse() * knot.rotation));
            assert!(
                tilt.x.abs().max(tilt.y.abs()) < 2e-4,
                "knot {k}: {tilt:?} rad"
            );
        }
    }
}

/// The examples of the items above, run as tests (their module is private, so rustdoc cannot run them).
#[cfg(test)]
mod examples {
    /// `solve`.
    #[test]
    fn solve() {
        use crate::estimator::{solve, GnssFactor, GravityFactor, Knot, Problem, RelativeFactor};
        use nalgebra::{Matrix3, Matrix6, Rotation3, Vector3};
        // Ten knots 1 m apart going north; odometry says so, the GNSS sees the antenna 0.3 m above
        // the LiDAR. The first guess is 2 m off and turned: the solution is on the line.
        let t = |k: i64| timebase::GpsTime::from_nanos(k * 100_000_000);
        let knots = (0..10)
            .map(|k| Knot {
                time: t(k),
                rotation: Rotation3::from_euler_angles(0.0, 0.0, 0.1),
                origin_m: Vector3::new(2.0, k as f64, 0.0),
            })
            .collect();
        let relative = (0..9)
            .map(|k| RelativeFactor {
                k,
                rotation: Rotation3::identity(),
                translation_m: Vector3::new(0.0, 1.0, 0.0),
                info: Matrix6::identity() * 1e4,
            })
            .collect();
        let gnss = (0..9)
            .map(|k| GnssFactor {
                k,
                w: 0.0,
                time: t(k as i64),
                antenna_m: Vector3::new(0.0, k as f64, 0.3),
                info: Matrix3::identity() * 1e4,
            })
            .collect();
        let gravity = (0..10)
            .map(|k| GravityFactor {
                k,
                up_sensor: Vector3::z(),
                info: Matrix3::identity() * 1e4,
            })
            .collect();
        let p = Problem {
            knots,
            lever_sensor_m: Vector3::new(0.0, 0.0, 0.3),
            gnss,
            relative,
            gravity,
            heading: vec![],
            loops: Vec::new(),
        };
        let s = solve(&p).unwrap();
        assert!(s
            .knots
            .iter()
            .enumerate()
            .all(|(k, n)| (n.origin_m - Vector3::new(0.0, k as f64, 0.0)).norm() < 1e-6));
    }
}
