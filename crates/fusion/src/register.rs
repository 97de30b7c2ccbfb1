//! Registering one sweep against the local map ([`crate::local_map`]): the rigid correction,
//! 6 degrees of freedom, that lays the sweep's points (already placed with a seed pose and
//! deskewed) on the map's surfaces, by Gauss-Newton on each point's distance to the surface of
//! its cube, in sigmas (point-to-plane at walls and ground, point-to-line at poles).
//!
//! The normal equations say how well the scene pins each direction of the correction. Their
//! eigenvalues find what it leaves free (the length of a corridor of parallel walls; in an open
//! field x, y and heading; everything on a sweep of sky); those directions are neither moved
//! nor reported as known, and the estimator ([`crate::estimator`]) takes them from the GNSS.
//!
//! The correction is a left perturbation about a pivot (the sensor at mid-sweep): a point `q`
//! (CRS metres) goes to `Exp(θ) (q - pivot) + pivot + t`, with `θ` radians about the CRS axes
//! and `t` metres; its parameters are ordered `[θ, t]`.

use nalgebra::{Matrix3, Matrix6, Rotation3, SymmetricEigen, Vector3, Vector6};

use rayon::prelude::*;

use crate::local_map::{LocalMap, Surface};

/// Most Gauss-Newton rounds; the seed is the GNSS trajectory's motion, good to centimetres,
/// so a few suffice.
const MAX_ROUNDS: usize = 8;

/// A round that moves less than this ends the iteration: radians, metres.
const CONVERGED: (f64, f64) = (2e-5, 2e-4);

/// A point farther than this from its cube's surface is not matched, sigmas.
const GATE_SIGMAS: f64 = 4.0;

/// Scale of the robust (Cauchy) weight, sigmas.
const CAUCHY_SIGMAS: f64 = 2.0;

/// The first rounds also match points up to this far, metres (with a Cauchy scale a third
/// of it): a seed a degree off moves a point 20 m away by 35 cm, and its cube's surface
/// still says which way to go.
const WIDE_GATE_M: f64 = 0.6;

/// Rounds with the wide gate.
const WIDE_ROUNDS: usize = 2;

/// Rounds that look each point's surface up afresh; later rounds keep the last one found
/// (the correction by then moves points by millimetres, within their cube).
const ASSOCIATE_ROUNDS: usize = 2;

/// Fewest matched points for a registration.
const MIN_MATCHED: usize = 50;

/// Lever that makes rotations comparable with translations in the eigenvalue test, metres: a
/// radian counts as this many metres of a point's travel.
pub const LEVER_M: f64 = 10.0;

/// A direction is weak when the scene pins it less than ten points 2 cm thin facing it
/// squarely would (a one-sigma of 6 mm): information in 1/m² (rotations scaled by
/// [`LEVER_M`]). A weak direction is held at the prediction and left to the GNSS and the
/// motion. On the accuracy suite twenty threw away what a few posts say of the yaw and what a
/// sensor pitched down sees of its own pitch (an RTK dropout there: 7 cm RMSE, 2 cm with ten);
/// five let an open field's sparse posts turn the sweeps (BENCHMARKS.md).
const STRONG_INFO: f64 = 10.0 / (0.02 * 0.02);

/// A registered sweep.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Registration {
    /// The correction's rotation (about the pivot).
    pub rotation: Rotation3<f64>,
    /// The correction's translation, CRS metres.
    pub translation_m: Vector3<f64>,
    /// Information of the correction's parameters `[θ, t]` (1/rad², 1/m²), from the normal
    /// equations, with the weak directions left out.
    pub info: Matrix6<f64>,
    /// How many directions the scene leaves weak (0 to 5; a sweep with all six weak is not
    /// registered).
    pub weak: usize,
    /// The projector onto the weak directions, in lever-scaled parameters (`[θ·`[`LEVER_M`]`,
    /// t]`, metres): [`Registration::weak_share`] of a direction.
    pub weak_projector: Matrix6<f64>,
    /// Points matched to a surface in the last round.
    pub matched: usize,
    /// RMS distance of the matched points to their surfaces, sigmas.
    pub rms_sigmas: f64,
    /// How the pose's errors move the matched points off their surfaces: the mean over the
    /// points of `Jᵀ J`, `J` a point's rows of [`jacobian_row`] with unit normals, about the
    /// pivot, parameters `[θ, t]` (m²/rad², m²/(rad·m), 1). A pose covariance `C` in these
    /// parameters gives the points' mean squared distance off the true surfaces as
    /// `trace(C · surface)`, m²: a heading error moves ground points along the ground and
    /// counts only on what stands up from it.
    pub surface: Matrix6<f64>,
}

impl Registration {
    /// How much of a rotation about `rotation_axis` (a unit vector, CRS axes) or a translation
    /// along `translation_axis` lies in the directions the scene leaves weak, 0 to 1 (pass a
    /// zero vector for the other).
    pub fn weak_share(&self, rotation_axis: &Vector3<f64>, translation_axis: &Vector3<f64>) -> f64 {
        let e = Vector6::new(
            rotation_axis.x,
            rotation_axis.y,
            rotation_axis.z,
            translation_axis.x,
            translation_axis.y,
            translation_axis.z,
        );
        let n2 = e.norm_squared();
        if n2 == 0.0 {
            return 0.0;
        }
        (e.transpose() * self.weak_projector * e)[(0, 0)] / n2
    }
}

/// The row `nᵀ J` of [`jacobian`] along a direction `n`, for a point `d` from the pivot:
/// `[(d × n)ᵀ, nᵀ]`.
#[inline]
pub fn jacobian_row(d: &Vector3<f64>, n: &Vector3<f64>) -> [f64; 6] {
    let dn = d.cross(n);
    [dn.x, dn.y, dn.z, n.x, n.y, n.z]
}

/// The information split into the directions the scene pins and those it leaves weak.
struct Split {
    /// Eigenvectors (columns) and eigenvalues of the scaled information.
    eig: SymmetricEigen<f64, nalgebra::U6>,
    weak: usize,
}

/// `diag(1/LEVER_M for θ, 1 for t)`: parameters into lever-scaled ones.
fn scale() -> Matrix6<f64> {
    let s = 1.0 / LEVER_M;
    Matrix6::from_diagonal(&Vector6::new(s, s, s, 1.0, 1.0, 1.0))
}

impl Split {
    fn new(h: &Matrix6<f64>) -> Split {
        let s = scale();
        let eig = SymmetricEigen::new(s * h * s);
        let weak = eig.eigenvalues.iter().filter(|&&l| l < STRONG_INFO).count();
        Split { eig, weak }
    }

    /// `-H⁻¹ g` within the strong directions.
    fn step(&self, g: &Vector6<f64>) -> Vector6<f64> {
        let s = scale();
        let gs = s * g;
        let mut x = Vector6::zeros();
        for i in 0..6 {
            let l = self.eig.eigenvalues[i];
            if l >= STRONG_INFO {
                let v = self.eig.eigenvectors.column(i);
                x -= v * (v.dot(&gs) / l);
            }
        }
        s * x
    }

    /// The projector onto the weak directions (lever-scaled parameters).
    fn weak_projector(&self) -> Matrix6<f64> {
        let mut p = Matrix6::zeros();
        for i in 0..6 {
            if self.eig.eigenvalues[i] < STRONG_INFO {
                let v = self.eig.eigenvectors.column(i);
                p += v * v.transpose();
            }
        }
        p
    }

    /// The information within the strong directions, unscaled.
    fn strong_info(&self) -> Matrix6<f64> {
        let mut h = Matrix6::zeros();
        for i in 0..6 {
            let l = self.eig.eigenvalues[i];
            if l >= STRONG_INFO {
                let v = self.eig.eigenvectors.column(i);
                h += v * v.transpose() * l;
            }
        }
        let inv = Matrix6::from_diagonal(&Vector6::new(LEVER_M, LEVER_M, LEVER_M, 1.0, 1.0, 1.0));
        inv * h * inv
    }
}

/// Registers `points` (CRS metres, placed with the seed pose) against `map`, the correction
/// about `pivot` (the sensor at mid-sweep). `None` when too few points find a surface or the
/// scene pins no direction.
pub fn register(
    map: &LocalMap,
    points: &[Vector3<f64>],
    pivot: Vector3<f64>,
) -> Option<Registration> {
    if map.is_empty() || points.len() < MIN_MATCHED {
        return None;
    }
    let mut x = Vector6::zeros();
    let mut best = None;
    let mut found: Vec<Option<&Surface>> = vec![None; points.len()];
    for round in 0..MAX_ROUNDS {
        let wide = (round < WIDE_ROUNDS).then_some(WIDE_GATE_M);
        let fresh = round < ASSOCIATE_ROUNDS;
        let (h, g, matched, cost) =
            normal_equations(map, points, &pivot, &x, wide, fresh, &mut found);
        if matched < MIN_MATCHED {
            return None;
        }
        let split = Split::new(&h);
        if split.weak == 6 {
            return None;
        }
        let step = split.step(&g);
        // Compose the step (about the pivot, after the current correction) with it.
        let rot = Rotation3::new(Vector3::new(step[0], step[1], step[2]))
            * Rotation3::new(Vector3::new(x[0], x[1], x[2]));
        let t = Rotation3::new(Vector3::new(step[0], step[1], step[2]))
            * Vector3::new(x[3], x[4], x[5])
            + Vector3::new(step[3], step[4], step[5]);
        let r = crate::estimator::log(&rot);
        x = Vector6::new(r[0], r[1], r[2], t[0], t[1], t[2]);
        best = Some((split, matched, cost));
        let (dr, dt) = (
            Vector3::new(step[0], step[1], step[2]).norm(),
            Vector3::new(step[3], step[4], step[5]).norm(),
        );
        if wide.is_none() && dr < CONVERGED.0 && dt < CONVERGED.1 {
            break;
        }
    }
    let (split, matched, cost) = best?;
    let surface = surface_sensitivity(points, &found, &pivot, &x);
    Some(Registration {
        rotation: Rotation3::new(Vector3::new(x[0], x[1], x[2])),
        translation_m: Vector3::new(x[3], x[4], x[5]),
        info: split.strong_info(),
        weak: split.weak,
        weak_projector: split.weak_projector(),
        matched,
        rms_sigmas: (cost / matched as f64).sqrt(),
        surface,
    })
}

/// [`Registration::surface`] of `points` moved by the correction `x` about `pivot`, each on
/// the surface `found` for it (those within the gate), unweighted: the scene's geometry, not
/// the robust fit's trust in each point.
fn surface_sensitivity(
    points: &[Vector3<f64>],
    found: &[Option<&Surface>],
    pivot: &Vector3<f64>,
    x: &Vector6<f64>,
) -> Matrix6<f64> {
    let m = Rotation3::new(Vector3::new(x[0], x[1], x[2])).into_inner();
    let shift = pivot + Vector3::new(x[3], x[4], x[5]) - m * pivot;
    let gate = GATE_SIGMAS * GATE_SIGMAS;
    let mut hu = [0.0; 21];
    let mut count = 0usize;
    for (p, s) in points.iter().zip(found) {
        let Some(s) = s else { continue };
        let q = crate::pose::mul(&m, p) + shift;
        if s.distance2(&q) > gate {
            continue;
        }
        let d = q - pivot;
        for n in &s.scaled_normals[..usize::from(s.thin)] {
            add_outer(&mut hu, &jacobian_row(&d, &n.normalize()), 1.0);
        }
        count += 1;
    }
    symmetric(&hu) / count.max(1) as f64
}

/// Points per share of the normal equations summed on one thread: a fixed size, so the sums
/// (and the output) do not depend on the thread count.
const CHUNK: usize = 256;

/// One share of the normal equations: the upper triangle of `H` row by row, the gradient,
/// the matched count and the sum of squared distances, sigmas².
#[derive(Clone, Copy)]
struct Terms {
    hu: [f64; 21],
    gv: [f64; 6],
    matched: usize,
    cost: f64,
}

/// Gauss-Newton normal equations of the points moved by `x`: information `H` and gradient `g`
/// of the robust cost (perturbations about the moved points), matched count, and the sum of
/// squared distances of the matched points, sigmas². `wide`: a gate in metres instead of
/// sigmas, with a Cauchy scale of a third of it. `fresh`: each point's surface looked up in
/// `map` and kept in `found`; else the one in `found` is used. Shares of [`CHUNK`] points
/// run in parallel and are added in order.
fn normal_equations<'m>(
    map: &'m LocalMap,
    points: &[Vector3<f64>],
    pivot: &Vector3<f64>,
    x: &Vector6<f64>,
    wide: Option<f64>,
    fresh: bool,
    found: &mut [Option<&'m Surface>],
) -> (Matrix6<f64>, Vector6<f64>, usize, f64) {
    let rot = Rotation3::new(Vector3::new(x[0], x[1], x[2]));
    let m = rot.into_inner();
    let shift = pivot + Vector3::new(x[3], x[4], x[5]) - m * pivot;
    let shares: Vec<Terms> = points
        .par_chunks(CHUNK)
        .zip(found.par_chunks_mut(CHUNK))
        .map(|(points, found)| share(map, points, found, &m, &shift, pivot, wide, fresh))
        .collect();
    let mut total = Terms {
        hu: [0.0; 21],
        gv: [0.0; 6],
        matched: 0,
        cost: 0.0,
    };
    for t in &shares {
        for (a, b) in total.hu.iter_mut().zip(&t.hu) {
            *a += b;
        }
        for (a, b) in total.gv.iter_mut().zip(&t.gv) {
            *a += b;
        }
        total.matched += t.matched;
        total.cost += t.cost;
    }
    (
        symmetric(&total.hu),
        Vector6::from(total.gv),
        total.matched,
        total.cost,
    )
}

/// Adds `w j jᵀ` to the upper triangle `upper` (row by row).
#[inline]
fn add_outer(upper: &mut [f64; 21], j: &[f64; 6], w: f64) {
    let mut idx = 0;
    for a in 0..6 {
        let ja = j[a] * w;
        for jb in &j[a..] {
            upper[idx] += ja * jb;
            idx += 1;
        }
    }
}

/// The symmetric matrix of an upper triangle given row by row.
fn symmetric(upper: &[f64; 21]) -> Matrix6<f64> {
    let mut h = Matrix6::zeros();
    let mut idx = 0;
    for a in 0..6 {
        for b in a..6 {
            h[(a, b)] = upper[idx];
            h[(b, a)] = upper[idx];
            idx += 1;
        }
    }
    h
}

/// The normal equations' share of `points` (see [`normal_equations`]); `m` and `shift` move
/// a point: `q = m p + shift`.
#[allow(clippy::too_many_arguments)]
fn share<'m>(
    map: &'m LocalMap,
    points: &[Vector3<f64>],
    found: &mut [Option<&'m Surface>],
    m: &Matrix3<f64>,
    shift: &Vector3<f64>,
    pivot: &Vector3<f64>,
    wide: Option<f64>,
    fresh: bool,
) -> Terms {
    let gate = GATE_SIGMAS * GATE_SIGMAS;
    let c2 = CAUCHY_SIGMAS * CAUCHY_SIGMAS;
    // The upper triangle of H, row by row, accumulated as plain arrays (rank-one updates per
    // thin direction: nalgebra's general products were most of the time).
    let mut t = Terms {
        hu: [0.0; 21],
        gv: [0.0; 6],
        matched: 0,
        cost: 0.0,
    };
    for (p, known) in points.iter().zip(found.iter_mut()) {
        let q = crate::pose::mul(m, p) + shift;
        if fresh {
            *known = map.nearest_surface(q).map(|(s, _)| s);
        }
        let Some(s) = *known else { continue };
        let e = s.distance2(&q);
        let w = match wide {
            Some(gate_m) => {
                // Distance in metres along the thin directions: each sigma times its spread.
                let r = q - s.mean_m;
                let d2: f64 = s.scaled_normals[..usize::from(s.thin)]
                    .iter()
                    .map(|n| {
                        let n2 = n.norm_squared();
                        n.dot(&r).powi(2) / n2
                    })
                    .sum();
                if d2 > gate_m * gate_m {
                    continue;
                }
                1.0 / (1.0 + 9.0 * d2 / (gate_m * gate_m))
            }
            None if e > gate => continue,
            None => 1.0 / (1.0 + e / c2),
        };
        let d = q - pivot;
        let r = q - s.mean_m;
        for n in &s.scaled_normals[..usize::from(s.thin)] {
            let j = jacobian_row(&d, n);
            let rn = n.dot(&r) * w;
            add_outer(&mut t.hu, &j, w);
            for (g, ja) in t.gv.iter_mut().zip(&j) {
                *g += ja * rn;
            }
        }
        t.matched += 1;
        t.cost += e;
    }
    t
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Matrix3x6;

    /// Where the correction `x = [θ, t]` takes the point `q` (CRS metres).
    fn apply(x: &Vector6<f64>, q: &Vector3<f64>, pivot: &Vector3<f64>) -> Vector3<f64> {
        let rot = Rotation3::new(Vector3::new(x[0], x[1], x[2]));
        rot * (q - pivot) + pivot + Vector3::new(x[3], x[4], x[5])
    }

    /// Derivative of [`apply`] at `x = 0` for the point now at `q`: `[-[q - pivot]×, I]`.
    fn jacobian(q: &Vector3<f64>, pivot: &Vector3<f64>) -> Matrix3x6<f64> {
        let d = q - pivot;
        let mut j = Matrix3x6::zeros();
        j.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&(-d.cross_matrix()));
        j.fixed_view_mut::<3, 3>(0, 3)
            .copy_from(&Matrix3::identity());
        j
    }

    /// The Jacobian of the correction is its finite difference, for points far from and near
    /// the pivot.
    #[test]
    fn jacobian_matches_finite_differences() {
        let pivot = Vector3::new(100.0, 200.0, 10.0);
        for q in [
            Vector3::new(112.0, 195.0, 8.5),
            Vector3::new(100.5, 200.2, 10.0),
        ] {
            let j = jacobian(&q, &pivot);
            for k in 0..6 {
                let mut e = Vector6::zeros();
                e[k] = 1e-6;
                let fd = (apply(&e, &q, &pivot) - apply(&-e, &q, &pivot)) / 2e-6;
                assert!(
                    (fd - j.column(k)).norm() < 1e-6,
                    "column {k}: {fd} vs {}",
                    j.column(k)
                );
            }
            // The row along a normal that the normal equations use is nᵀ J.
            let n = Vector3::new(0.3, -0.5, 0.8);
            let (row, want) = (jacobian_row(&(q - pivot), &n), n.transpose() * j);
            assert!((0..6).all(|k| (row[k] - want[k]).abs() < 1e-12));
        }
    }

    /// Walls and floor of a room around the sensor, points every 5 cm.
    fn room(half_m: [f64; 2], walls: [bool; 2]) -> Vec<Vector3<f64>> {
        let mut pts = Vec::new();
        let (nx, ny) = ((half_m[0] * 40.0) as i32, (half_m[1] * 40.0) as i32);
        for i in -nx..nx {
            for j in -ny..ny {
                let (u, v) = (f64::from(i) * 0.025, f64::from(j) * 0.025);
                if (i + j) % 2 == 0 {
                    pts.push(Vector3::new(u, v, -1.5));
                }
            }
        }
        for k in 0..120 {
            let z = f64::from(k) * 0.025 - 1.5;
            for i in -nx..nx {
                let u = f64::from(i) * 0.025;
                if walls[0] {
                    pts.push(Vector3::new(u, half_m[1], z));
                    pts.push(Vector3::new(u, -half_m[1], z));
                }
            }
            for j in -ny..ny {
                let v = f64::from(j) * 0.025;
                if walls[1] {
                    pts.push(Vector3::new(half_m[0], v, z));
                    pts.push(Vector3::new(-half_m[0], v, z));
                }
            }
        }
        pts
    }

    /// In a closed room a small turn and shift are undone exactly; in a corridor (walls along
    /// x only, and the floor) the one direction the scene leaves free is found, and it is the
    /// corridor's length, x: the correction neither moves along it nor claims to know it.
    #[test]
    fn room_and_corridor() {
        let pivot = Vector3::new(0.3, -0.2, 0.0);
        let moved = Vector6::new(0.0, 0.0, 0.004, 0.04, -0.03, 0.01);
        for (walls, weak) in [([true, true], 0), ([true, false], 1)] {
            let scene = room([6.0, 4.0], walls);
            let mut map = LocalMap::new([0.0; 3]);
            map.insert(&scene, [0.0; 3]);
            let sweep: Vec<_> = scene
                .iter()
                .step_by(5)
                .map(|p| apply(&moved, p, &pivot))
                .collect();
            let r = register(&map, &sweep, pivot).unwrap();
            assert_eq!(r.weak, weak, "{walls:?}");
            let back: Vec<_> = sweep
                .iter()
                .map(|p| r.rotation * (p - pivot) + pivot + r.translation_m)
                .collect();
            // Each point back on its surface within a millimetre, except along the corridor.
            for (b, s) in back.iter().zip(scene.iter().step_by(5)) {
                let mut d = b - s;
                if weak == 1 {
                    d.x = 0.0;
                }
                assert!(d.norm() < 2e-3, "{walls:?}: {d}");
            }
            if weak == 1 {
                assert!(r.translation_m.x.abs() < 1e-4, "moved along the corridor");
                let along = Vector6::new(0.0, 0.0, 0.0, 1.0, 0.0, 0.0);
                assert!((r.info * along).norm() < 1e-5 * r.info.norm());
            }
            // The weak share names the corridor's length, and nothing else.
            let (zero, [x, y, z]) = (Vector3::zeros(), [Vector3::x(), Vector3::y(), Vector3::z()]);
            let along = r.weak_share(&zero, &x);
            assert!(
                (along - weak as f64).abs() < 1e-6,
                "{walls:?}: along {along}"
            );
            for (rot, t) in [(zero, y), (zero, z), (x, zero), (y, zero), (z, zero)] {
                assert!(r.weak_share(&rot, &t) < 1e-6, "{walls:?}: {rot} {t}");
            }
        }
    }

    /// The surface sensitivity gives how far a pose error moves the points off the surfaces
    /// they lie on: in the closed room, for turns and shifts, the mean squared distance of the
    /// moved points (those on a surface of the map) to the room's nearest wall or floor is its
    /// quadratic form, within 2 %; on
    /// the floor alone a turn about the vertical moves nothing off it, a shift up everything.
    #[test]
    fn surface_sensitivity_is_the_mean_square_off_the_surfaces() {
        let pivot = Vector3::new(0.3, -0.2, 0.0);
        let half = [6.0, 4.0];
        let off = |q: &Vector3<f64>| {
            [
                (q.z + 1.5).abs(),
                (q.y.abs() - half[1]).abs(),
                (q.x.abs() - half[0]).abs(),
            ]
            .into_iter()
            .fold(f64::INFINITY, f64::min)
        };
        let scene = room(half, [true, true]);
        let mut map = LocalMap::new([0.0; 3]);
        map.insert(&scene, [0.0; 3]);
        let sweep: Vec<_> = scene.iter().step_by(5).copied().collect();
        let r = register(&map, &sweep, pivot).unwrap();
        // The points on a surface of the map (not those in a corner's cube), as it counts.
        let on: Vec<_> = sweep
            .iter()
            .filter(|&&p| {
                map.nearest_surface(p)
                    .is_some_and(|(s, _)| s.distance2(&p) <= GATE_SIGMAS * GATE_SIGMAS)
            })
            .collect();
        assert!(on.len() > sweep.len() / 2);
        for e in [
            Vector6::new(0.0, 0.0, 1e-3, 0.0, 0.0, 0.0),
            Vector6::new(1e-3, 0.0, 0.0, 0.0, 0.0, 0.0),
            Vector6::new(0.0, 0.0, 0.0, 0.01, 0.0, 0.0),
            Vector6::new(-4e-4, 7e-4, 5e-4, 0.004, -0.006, 0.003),
        ] {
            let want = (e.transpose() * r.surface * e)[(0, 0)];
            let got = on
                .iter()
                .map(|p| off(&apply(&e, p, &pivot)).powi(2))
                .sum::<f64>()
                / on.len() as f64;
            assert!((got - want).abs() < 0.02 * want, "{e}: {got} vs {want}");
        }
        let floor = room(half, [false, false]);
        let mut map = LocalMap::new([0.0; 3]);
        map.insert(&floor, [0.0; 3]);
        let sweep: Vec<_> = floor.iter().step_by(5).copied().collect();
        let r = register(&map, &sweep, pivot).unwrap();
        assert!(r.surface[(2, 2)].abs() < 1e-12, "{}", r.surface);
        assert!((r.surface[(5, 5)] - 1.0).abs() < 1e-12, "{}", r.surface);
    }
}

/// The examples of the items above, run as tests (their module is private, so rustdoc cannot run them).
#[cfg(test)]
mod examples {
    /// `register`.
    #[test]
    fn register() {
        use crate::local_map::LocalMap;
        use crate::register::register;
        use nalgebra::Vector3;
        // A room: floor and four walls, 1 cm grid points. The sweep is the same room seen 3 cm
        // too far east.
        let mut room = Vec::new();
        for i in 0..200 {
            for j in 0..200 {
                let (u, v) = (i as f64 * 0.05 - 5.0, j as f64 * 0.05 - 5.0);
                room.push(Vector3::new(u, v, -1.5));
                if j < 60 {
                    let z = v / 2.0 + 1.0;
                    room.extend([
                        Vector3::new(u, 5.0, z),
                        Vector3::new(u, -5.0, z),
                        Vector3::new(5.0, u, z),
                        Vector3::new(-5.0, u, z),
                    ]);
                }
            }
        }
        let mut map = LocalMap::new([0.0; 3]);
        map.insert(&room, [0.0; 3]);
        let sweep: Vec<_> = room
            .iter()
            .step_by(7)
            .map(|p| p + Vector3::new(0.03, 0.0, 0.0))
            .collect();
        let r = register(&map, &sweep, Vector3::zeros()).unwrap();
        assert_eq!(r.weak, 0);
        assert!((r.translation_m - Vector3::new(-0.03, 0.0, 0.0)).norm() < 1e-3);
    }
}
