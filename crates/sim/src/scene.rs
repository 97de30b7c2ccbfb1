//! The scene: analytic primitives in a local ENU frame (metres, x east, y north, z up) with
//! exact ray intersection and exact point-to-surface distance.
//!
//! Every primitive but the cylinder is a set of convex planar faces: a ground patch (a
//! rectangle in x/y, flat or sloped: a ramp), a wall (a vertical rectangle), a box (six faces,
//! turned about z: a car). A vertical cylinder (a pole, a trunk) is solved in closed form. Rays
//! find their first hit through a bounding volume hierarchy over the faces and cylinders.

use serde::{Deserialize, Serialize};

use crate::{Error, Result};

/// A primitive's shape. Lengths in metres, angles in degrees.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum Shape {
    /// A ground patch over `x_m[0]..x_m[1]` by `y_m[0]..y_m[1]`, height
    /// `z_m + slope_x * (x - x_m[0]) + slope_y * (y - y_m[0])`.
    Ground {
        /// East extent.
        x_m: [f64; 2],
        /// North extent.
        y_m: [f64; 2],
        /// Height at the `(x_m[0], y_m[0])` corner.
        z_m: f64,
        /// Rise per metre east.
        #[serde(default)]
        slope_x: f64,
        /// Rise per metre north.
        #[serde(default)]
        slope_y: f64,
    },
    /// A vertical rectangle from `from_m` to `to_m` (x/y), `z_m[0]..z_m[1]` high.
    Wall {
        /// One end, x/y.
        from_m: [f64; 2],
        /// The other end, x/y.
        to_m: [f64; 2],
        /// Bottom and top.
        z_m: [f64; 2],
    },
    /// A box with its centre, size (along its own x, y, z) and turn about z (clockwise from
    /// north to its y axis, as a heading).
    Box {
        /// Centre.
        center_m: [f64; 3],
        /// Size along the box's own axes.
        size_m: [f64; 3],
        /// Heading of the box's y axis, degrees clockwise from north.
        #[serde(default)]
        yaw_deg: f64,
    },
    /// A vertical cylinder.
    Cylinder {
        /// Axis position, x/y.
        center_m: [f64; 2],
        /// Radius.
        radius_m: f64,
        /// Bottom and top.
        z_m: [f64; 2],
    },
}

/// A named primitive with its reflectivity (the VLP-16's 0..255 scale; 0..100 diffuse).
/// (Its shape's fields sit beside the name in the file, so unknown keys are refused by the
/// shape, not here: serde cannot combine the two.)
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Primitive {
    /// Name, for per-primitive reports.
    pub name: String,
    /// Geometry.
    #[serde(flatten)]
    pub shape: Shape,
    /// Reflectivity the sensor reports for it.
    #[serde(default = "default_reflectivity")]
    pub reflectivity: u8,
}

fn default_reflectivity() -> u8 {
    40
}

/// A scene: primitives in a local ENU frame whose origin is a WGS84 position.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneFile {
    /// WGS84 position of the ENU origin.
    pub origin: gnss::Geodetic,
    /// The primitives.
    pub primitives: Vec<Primitive>,
}

/// Side of a coverage cell on a surface, metres.
pub(crate) const CELL_M: f64 = 0.5;

/// A coverage cell: a face or cylinder and a 0.5 m cell on it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub(crate) struct Cell {
    pub item: u32,
    pub i: i32,
    pub j: i32,
}

/// A ray hit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hit {
    /// Distance along the (unit) ray, metres.
    pub range_m: f64,
    /// Index of the primitive hit.
    pub primitive: usize,
}

/// A convex planar polygon with outward normal; vertices counter-clockwise about the normal.
#[derive(Clone, Debug)]
struct Face {
    v: Vec<[f64; 3]>,
    n: [f64; 3],
    d: f64,
    owner: usize,
}

#[derive(Clone, Debug)]
struct Cyl {
    c: [f64; 2],
    r: f64,
    z: [f64; 2],
    owner: usize,
}

#[derive(Clone, Copy, Debug)]
enum Item {
    Face(usize),
    Cyl(usize),
}

#[derive(Clone, Copy, Debug)]
struct Aabb {
    lo: [f64; 3],
    hi: [f64; 3],
}

impl Aabb {
    fn empty() -> Aabb {
        Aabb {
            lo: [f64::INFINITY; 3],
            hi: [f64::NEG_INFINITY; 3],
        }
    }
    fn grow(&mut self, p: [f64; 3]) {
        for ((lo, hi), v) in self.lo.iter_mut().zip(self.hi.iter_mut()).zip(p) {
            *lo = lo.min(v);
            *hi = hi.max(v);
        }
    }
    fn join(&mut self, o: &Aabb) {
        self.grow(o.lo);
        self.grow(o.hi);
    }
    /// Distance from a point to the box (0 inside).
    fn distance(&self, p: [f64; 3]) -> f64 {
        let mut s = 0.0;
        for ((lo, hi), v) in self.lo.iter().zip(self.hi).zip(p) {
            let d = (lo - v).max(v - hi).max(0.0);
            s += d * d;
        }
        s.sqrt()
    }

    /// Entry distance of the ray into the box, if it enters before `t_max`.
    #[inline]
    fn enter(&self, o: [f64; 3], inv: [f64; 3], t_max: f64) -> Option<f64> {
        let (mut t0, mut t1) = (0.0f64, t_max);
        for i in 0..3 {
            let a = (self.lo[i] - o[i]) * inv[i];
            let b = (self.hi[i] - o[i]) * inv[i];
            let (a, b) = if a < b { (a, b) } else { (b, a) };
            t0 = t0.max(a);
            t1 = t1.min(b);
            if t0 > t1 {
                return None;
            }
        }
        Some(t0)
    }
}

#[derive(Clone, Debug)]
struct Node {
    bounds: Aabb,
    /// Leaf: `items[first..first + count]`; inner: children `first` and `first + 1`.
    first: usize,
    count: usize,
}

/// A compiled scene, ready for rays and distance queries.
#[derive(Clone, Debug)]
pub struct Scene {
    /// The scene as described.
    pub file: SceneFile,
    faces: Vec<Face>,
    cyls: Vec<Cyl>,
    items: Vec<Item>,
    nodes: Vec<Node>,
}

impl Shape {
    /// A ground patch's plane at `x`/`y` (metres), inside its extent or not; `None` for the
    /// other shapes.
    fn plane_height(&self, x: f64, y: f64) -> Option<f64> {
        match *self {
            Shape::Ground {
                x_m,
                y_m,
                z_m,
                slope_x,
                slope_y,
            } => Some(z_m + slope_x * (x - x_m[0]) + slope_y * (y - y_m[0])),
            _ => None,
        }
    }
}

/// Greater than zero (false for NaN).
fn positive(x: f64) -> bool {
    x > 0.0
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}

impl Face {
    /// A face from vertices in order; the normal follows the right-hand rule.
    fn new(v: Vec<[f64; 3]>, owner: usize) -> Face {
        let n = cross(sub(v[1], v[0]), sub(v[2], v[0]));
        let l = norm(n);
        let n = [n[0] / l, n[1] / l, n[2] / l];
        let d = dot(n, v[0]);
        Face { v, n, d, owner }
    }

    fn inside(&self, p: [f64; 3]) -> bool {
        let k = self.v.len();
        (0..k).all(|i| {
            let (a, b) = (self.v[i], self.v[(i + 1) % k]);
            dot(cross(sub(b, a), sub(p, a)), self.n) >= -1e-12
        })
    }

    fn intersect(&self, o: [f64; 3], dir: [f64; 3]) -> Option<f64> {
        let den = dot(self.n, dir);
        if den.abs() < 1e-15 {
            return None;
        }
        let t = (self.d - dot(self.n, o)) / den;
        if t <= 1e-9 {
            return None;
        }
        let p = [o[0] + t * dir[0], o[1] + t * dir[1], o[2] + t * dir[2]];
        self.inside(p).then_some(t)
    }

    fn distance(&self, p: [f64; 3]) -> f64 {
        let h = dot(self.n, p) - self.d;
        let q = [
            p[0] - h * self.n[0],
            p[1] - h * self.n[1],
            p[2] - h * self.n[2],
        ];
        if self.inside(q) {
            return h.abs();
        }
        let k = self.v.len();
        (0..k)
            .map(|i| segment_distance(p, self.v[i], self.v[(i + 1) % k]))
            .fold(f64::INFINITY, f64::min)
    }

    fn bounds(&self) -> Aabb {
        let mut b = Aabb::empty();
        for &v in &self.v {
            b.grow(v);
        }
        b
    }

    /// In-plane coordinates of `p`: along the first edge, and across it (normal x edge).
    fn local(&self, p: [f64; 3]) -> (f64, f64) {
        let e = sub(self.v[1], self.v[0]);
        let l = norm(e);
        let u = [e[0] / l, e[1] / l, e[2] / l];
        let w = cross(self.n, u);
        let d = sub(p, self.v[0]);
        (dot(d, u), dot(d, w))
    }

    /// Number of 0.5 m cells whose centre lies on the face.
    fn cell_count(&self) -> usize {
        let (mut lo, mut hi) = (
            (f64::INFINITY, f64::INFINITY),
            (f64::NEG_INFINITY, f64::NEG_INFINITY),
        );
        for &v in &self.v {
            let (u, w) = self.local(v);
            lo = (lo.0.min(u), lo.1.min(w));
            hi = (hi.0.max(u), hi.1.max(w));
        }
        let e = sub(self.v[1], self.v[0]);
        let l = norm(e);
        let u = [e[0] / l, e[1] / l, e[2] / l];
        let w = cross(self.n, u);
        let mut n = 0;
        let (i0, i1) = (
            (lo.0 / CELL_M).floor() as i64,
            (hi.0 / CELL_M).ceil() as i64,
        );
        let (j0, j1) = (
            (lo.1 / CELL_M).floor() as i64,
            (hi.1 / CELL_M).ceil() as i64,
        );
        for i in i0..i1 {
            for j in j0..j1 {
                let (cu, cw) = ((i as f64 + 0.5) * CELL_M, (j as f64 + 0.5) * CELL_M);
                let p = [
                    self.v[0][0] + cu * u[0] + cw * w[0],
                    self.v[0][1] + cu * u[1] + cw * w[1],
                    self.v[0][2] + cu * u[2] + cw * w[2],
                ];
                if self.inside(p) {
                    n += 1;
                }
            }
        }
        n
    }
}

fn segment_distance(p: [f64; 3], a: [f64; 3], b: [f64; 3]) -> f64 {
    let ab = sub(b, a);
    let t = (dot(sub(p, a), ab) / dot(ab, ab)).clamp(0.0, 1.0);
    norm(sub(
        p,
        [a[0] + t * ab[0], a[1] + t * ab[1], a[2] + t * ab[2]],
    ))
}

impl Cyl {
    fn intersect(&self, o: [f64; 3], dir: [f64; 3]) -> Option<f64> {
        let mut best = f64::INFINITY;
        let (ox, oy) = (o[0] - self.c[0], o[1] - self.c[1]);
        let a = dir[0] * dir[0] + dir[1] * dir[1];
        if a > 1e-15 {
            let b = ox * dir[0] + oy * dir[1];
            let c = ox * ox + oy * oy - self.r * self.r;
            let disc = b * b - a * c;
            if disc >= 0.0 {
                let sq = disc.sqrt();
                for t in [(-b - sq) / a, (-b + sq) / a] {
                    let z = o[2] + t * dir[2];
                    if t > 1e-9 && z >= self.z[0] && z <= self.z[1] {
                        best = best.min(t);
                    }
                }
            }
        }
        if dir[2].abs() > 1e-15 {
            for zc in self.z {
                let t = (zc - o[2]) / dir[2];
                let (x, y) = (ox + t * dir[0], oy + t * dir[1]);
                if t > 1e-9 && x * x + y * y <= self.r * self.r {
                    best = best.min(t);
                }
            }
        }
        best.is_finite().then_some(best)
    }

    fn distance(&self, p: [f64; 3]) -> f64 {
        let rho = (p[0] - self.c[0]).hypot(p[1] - self.c[1]);
        let (below, above) = (self.z[0] - p[2], p[2] - self.z[1]);
        if rho <= self.r && below <= 0.0 && above <= 0.0 {
            return (self.r - rho).min(-below).min(-above);
        }
        let dr = (rho - self.r).max(0.0);
        let dz = below.max(above).max(0.0);
        dr.hypot(dz)
    }

    fn bounds(&self) -> Aabb {
        Aabb {
            lo: [self.c[0] - self.r, self.c[1] - self.r, self.z[0]],
            hi: [self.c[0] + self.r, self.c[1] + self.r, self.z[1]],
        }
    }
}

impl Scene {
    /// Compiles a scene description, checking every primitive.
    ///
    /// ```
    /// let scene = lidarfuse_sim::Scene::new(lidarfuse_sim::default_scene()).unwrap();
    /// // Straight down from 2 m above the start: the ground at z = 0.
    /// let hit = scene.intersect([0.0, 0.0, 2.0], [0.0, 0.0, -1.0]).unwrap();
    /// assert!((hit.range_m - 2.0).abs() < 1e-12);
    /// assert!((scene.distance([0.0, 0.0, 0.3]).0 - 0.3).abs() < 1e-12);
    /// ```
    pub fn new(file: SceneFile) -> Result<Scene> {
        let mut faces = Vec::new();
        let mut cyls = Vec::new();
        for (i, p) in file.primitives.iter().enumerate() {
            let bad = |why: &str| Error::Scene(format!("primitive {} ({:?}): {why}", i, p.name));
            match p.shape {
                Shape::Ground { x_m, y_m, .. } => {
                    if !positive(x_m[1] - x_m[0]) || !positive(y_m[1] - y_m[0]) {
                        return Err(bad("empty extent"));
                    }
                    let z = |x: f64, y: f64| p.shape.plane_height(x, y).unwrap_or(0.0);
                    let v = vec![
                        [x_m[0], y_m[0], z(x_m[0], y_m[0])],
                        [x_m[1], y_m[0], z(x_m[1], y_m[0])],
                        [x_m[1], y_m[1], z(x_m[1], y_m[1])],
                        [x_m[0], y_m[1], z(x_m[0], y_m[1])],
                    ];
                    faces.push(Face::new(v, i));
                }
                Shape::Wall { from_m, to_m, z_m } => {
                    if !positive(z_m[1] - z_m[0]) || from_m == to_m {
                        return Err(bad("empty wall"));
                    }
                    let v = vec![
                        [from_m[0], from_m[1], z_m[0]],
                        [to_m[0], to_m[1], z_m[0]],
                        [to_m[0], to_m[1], z_m[1]],
                        [from_m[0], from_m[1], z_m[1]],
                    ];
                    faces.push(Face::new(v, i));
                }
                Shape::Box {
                    center_m,
                    size_m,
                    yaw_deg,
                } => {
                    if !size_m.iter().all(|&s| positive(s)) {
                        return Err(bad("size must be positive"));
                    }
                    let (s, c) = yaw_deg.to_radians().sin_cos();
                    // Box axes in ENU: its y axis along the heading, x to its right.
                    let ax = [c, -s, 0.0];
                    let ay = [s, c, 0.0];
                    let h = [size_m[0] / 2.0, size_m[1] / 2.0, size_m[2] / 2.0];
                    let corner = |sx: f64, sy: f64, sz: f64| {
                        [
                            center_m[0] + sx * h[0] * ax[0] + sy * h[1] * ay[0],
                            center_m[1] + sx * h[0] * ax[1] + sy * h[1] * ay[1],
                            center_m[2] + sz * h[2],
                        ]
                    };
                    // Six faces, each counter-clockwise seen from outside.
                    let quads = [
                        [(-1., -1., 1.), (1., -1., 1.), (1., 1., 1.), (-1., 1., 1.)],
                        [
                            (-1., -1., -1.),
                            (-1., 1., -1.),
                            (1., 1., -1.),
                            (1., -1., -1.),
                        ],
                        [(1., -1., -1.), (1., 1., -1.), (1., 1., 1.), (1., -1., 1.)],
                        [
                            (-1., -1., -1.),
                            (-1., -1., 1.),
                            (-1., 1., 1.),
                            (-1., 1., -1.),
                        ],
                        [(-1., 1., -1.), (-1., 1., 1.), (1., 1., 1.), (1., 1., -1.)],
                        [
                            (-1., -1., -1.),
                            (1., -1., -1.),
                            (1., -1., 1.),
                            (-1., -1., 1.),
                        ],
                    ];
                    for q in quads {
                        faces.push(Face::new(
                            q.iter().map(|&(a, b, c)| corner(a, b, c)).collect(),
                            i,
                        ));
                    }
                }
                Shape::Cylinder {
                    center_m,
                    radius_m,
                    z_m,
                } => {
                    if !positive(radius_m) || !positive(z_m[1] - z_m[0]) {
                        return Err(bad("radius and height must be positive"));
                    }
                    cyls.push(Cyl {
                        c: center_m,
                        r: radius_m,
                        z: z_m,
                        owner: i,
                    });
                }
            }
        }
        let mut items: Vec<Item> = (0..faces.len())
            .map(Item::Face)
            .chain((0..cyls.len()).map(Item::Cyl))
            .collect();
        let boxes: Vec<Aabb> = items
            .iter()
            .map(|it| match *it {
                Item::Face(f) => faces[f].bounds(),
                Item::Cyl(c) => cyls[c].bounds(),
            })
            .collect();
        let mut order: Vec<usize> = (0..items.len()).collect();
        let mut nodes = Vec::new();
        build(&mut nodes, &mut order, &boxes, 0);
        items = order.iter().map(|&i| items[i]).collect();
        Ok(Scene {
            file,
            faces,
            cyls,
            items,
            nodes,
        })
    }

    /// The first surface a ray from `origin` along the unit vector `dir` meets.
    pub fn intersect(&self, origin: [f64; 3], dir: [f64; 3]) -> Option<Hit> {
        let inv = dir.map(|d| 1.0 / d);
        let mut best: Option<Hit> = None;
        let mut stack = [0usize; 64];
        let mut top = 1;
        while top > 0 {
            top -= 1;
            let node = &self.nodes[stack[top]];
            let limit = best.map_or(f64::INFINITY, |h| h.range_m);
            if node.bounds.enter(origin, inv, limit).is_none() {
                continue;
            }
            if node.count > 0 {
                for it in &self.items[node.first..node.first + node.count] {
                    let (t, owner) = match *it {
                        Item::Face(f) => {
                            (self.faces[f].intersect(origin, dir), self.faces[f].owner)
                        }
                        Item::Cyl(c) => (self.cyls[c].intersect(origin, dir), self.cyls[c].owner),
                    };
                    if let Some(t) =
                        t.filter(|&t| t < limit.min(best.map_or(f64::INFINITY, |h| h.range_m)))
                    {
                        best = Some(Hit {
                            range_m: t,
                            primitive: owner,
                        });
                    }
                }
            } else if top + 2 <= stack.len() {
                stack[top] = node.first;
                stack[top + 1] = node.first + 1;
                top += 2;
            }
        }
        best
    }

    /// Distance from a point to the nearest surface, metres, and that surface's primitive
    /// (through the hierarchy: boxes farther than the best so far are skipped).
    pub fn distance(&self, p: [f64; 3]) -> (f64, usize) {
        let (d, owner, _) = self.nearest(p);
        (d, owner)
    }

    /// The nearest surface: distance, primitive, and a key of the face or cylinder plus the
    /// 0.5 m cell of it the point projects into (for coverage).
    pub(crate) fn nearest(&self, p: [f64; 3]) -> (f64, usize, Option<Cell>) {
        let mut best = (f64::INFINITY, usize::MAX);
        let mut item = None;
        let mut stack = [0usize; 64];
        let mut top = 1;
        while top > 0 {
            top -= 1;
            let node = &self.nodes[stack[top]];
            if node.bounds.distance(p) >= best.0 {
                continue;
            }
            if node.count > 0 {
                for it in &self.items[node.first..node.first + node.count] {
                    let (d, owner) = match *it {
                        Item::Face(f) => (self.faces[f].distance(p), self.faces[f].owner),
                        Item::Cyl(c) => (self.cyls[c].distance(p), self.cyls[c].owner),
                    };
                    if d < best.0 {
                        best = (d, owner);
                        item = Some(*it);
                    }
                }
            } else if top + 2 <= stack.len() {
                // Nearer child last, so it is searched first.
                let (a, b) = (node.first, node.first + 1);
                let (da, db) = (
                    self.nodes[a].bounds.distance(p),
                    self.nodes[b].bounds.distance(p),
                );
                let (near, far) = if da <= db { (a, b) } else { (b, a) };
                stack[top] = far;
                stack[top + 1] = near;
                top += 2;
            }
        }
        (best.0, best.1, item.map(|it| self.cell_of(it, p)))
    }

    /// The coverage cell of `p` on item `it`.
    fn cell_of(&self, it: Item, p: [f64; 3]) -> Cell {
        match it {
            Item::Face(f) => {
                let (u, w) = self.faces[f].local(p);
                Cell {
                    item: f as u32,
                    i: (u / CELL_M).floor() as i32,
                    j: (w / CELL_M).floor() as i32,
                }
            }
            Item::Cyl(c) => {
                let cy = &self.cyls[c];
                let a = (p[0] - cy.c[0])
                    .atan2(p[1] - cy.c[1])
                    .rem_euclid(std::f64::consts::TAU);
                Cell {
                    item: (self.faces.len() + c) as u32,
                    i: (a * cy.r / CELL_M).floor() as i32,
                    j: ((p[2] - cy.z[0]) / CELL_M).floor() as i32,
                }
            }
        }
    }

    /// The primitive of each coverage item (faces, then cylinders).
    pub(crate) fn cell_owners(&self) -> Vec<usize> {
        self.faces
            .iter()
            .map(|f| f.owner)
            .chain(self.cyls.iter().map(|c| c.owner))
            .collect()
    }

    /// Coverage cells of each primitive's surface (cylinder caps not counted).
    pub(crate) fn cells_per_primitive(&self) -> Vec<usize> {
        let mut n = vec![0usize; self.file.primitives.len()];
        for f in &self.faces {
            n[f.owner] += f.cell_count();
        }
        for c in &self.cyls {
            let around = (std::f64::consts::TAU * c.r / CELL_M).ceil() as usize;
            let up = ((c.z[1] - c.z[0]) / CELL_M).ceil() as usize;
            n[c.owner] += around * up;
        }
        n
    }

    /// Ground height at x/y (the highest ground patch there), metres; `None` off the ground.
    pub fn ground_height(&self, x: f64, y: f64) -> Option<f64> {
        self.file
            .primitives
            .iter()
            .filter_map(|p| match p.shape {
                Shape::Ground { x_m, y_m, .. }
                    if (x_m[0]..=x_m[1]).contains(&x) && (y_m[0]..=y_m[1]).contains(&y) =>
                {
                    p.shape.plane_height(x, y)
                }
                _ => None,
            })
            .reduce(f64::max)
    }
}

/// Builds the hierarchy over `order` (indices into `boxes`), returning the node index.
fn build(nodes: &mut Vec<Node>, order: &mut [usize], boxes: &[Aabb], first: usize) -> usize {
    let mut bounds = Aabb::empty();
    for &i in order.iter() {
        bounds.join(&boxes[i]);
    }
    let me = nodes.len();
    nodes.push(Node {
        bounds,
        first,
        count: order.len(),
    });
    if order.len() <= 4 {
        return me;
    }
    let ext: Vec<f64> = (0..3).map(|a| bounds.hi[a] - bounds.lo[a]).collect();
    let axis = (0..3)
        .max_by(|&a, &b| ext[a].total_cmp(&ext[b]))
        .unwrap_or(0);
    let centre = |i: usize| boxes[i].lo[axis] + boxes[i].hi[axis];
    order.sort_by(|&a, &b| centre(a).total_cmp(&centre(b)));
    let mid = order.len() / 2;
    // Children are pushed next to each other: reserve both slots, then fill them.
    let left_slot = nodes.len();
    nodes.push(Node {
        bounds,
        first: 0,
        count: 0,
    });
    nodes.push(Node {
        bounds,
        first: 0,
        count: 0,
    });
    let (l, r) = order.split_at_mut(mid);
    let li = build(nodes, l, boxes, first);
    let ri = build(nodes, r, boxes, first + mid);
    nodes[left_slot] = nodes[li].clone();
    nodes[left_slot + 1] = nodes[ri].clone();
    nodes[me] = Node {
        bounds,
        first: left_slot,
        count: 0,
    };
    me
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::default_scene;

    /// Ranges and distances worked out by hand from the default scene's numbers.
    #[test]
    fn hand_computed_hits_and_distances() {
        let s = Scene::new(default_scene()).unwrap();
        let name = |h: Hit| s.file.primitives[h.primitive].name.clone();
        let hit = |o: [f64; 3], d: [f64; 3]| s.intersect(o, d).unwrap();
        // pole-1, radius 0.1 at (3, 10): from x = 0 its surface is 2.9 m away.
        let h = hit([0.0, 10.0, 1.0], [1.0, 0.0, 0.0]);
        assert!((h.range_m - 2.9).abs() < 1e-12 && name(h) == "pole-1");
        // car-1 spans x 4.1..5.9; car-3 is turned to face east, so it spans x 87.75..92.25.
        assert!((hit([0.0, 20.0, 1.0], [1.0, 0.0, 0.0]).range_m - 4.1).abs() < 1e-12);
        let h = hit([80.0, 58.0, 4.0], [1.0, 0.0, 0.0]);
        assert!((h.range_m - 7.75).abs() < 1e-12 && name(h) == "car-3");
        // The ramp rises 0.1 per metre east from x = 20: 1.5 m at x = 35.
        assert_eq!(s.ground_height(35.0, 60.0), Some(1.5));
        let h = hit([35.0, 60.0, 10.0], [0.0, 0.0, -1.0]);
        assert!((h.range_m - 8.5).abs() < 1e-12 && name(h) == "ramp");
        // A ray along a 45 degree diagonal down onto flat ground from 2 m: 2 * sqrt 2.
        let k = std::f64::consts::FRAC_1_SQRT_2;
        assert!((hit([0.0, 5.0, 2.0], [k, 0.0, -k]).range_m - 2.0 * 2f64.sqrt()).abs() < 1e-12);
        // building-west at x = -12; into the sky nothing.
        assert!((hit([0.0, 70.0, 5.0], [-1.0, 0.0, 0.0]).range_m - 12.0).abs() < 1e-12);
        assert!(s.intersect([0.0, 5.0, 2.0], [0.0, 0.0, 1.0]).is_none());
        // Distances: above a car roof, past a wall's end, inside a pole.
        let d = |p: [f64; 3]| s.distance(p);
        assert!((d([5.0, 20.0, 2.0]).0 - 0.5).abs() < 1e-12);
        assert!((d([-12.0, 105.0, 5.0]).0 - 5.0).abs() < 1e-12);
        let (dist, prim) = d([3.0, 10.0, 2.5]);
        assert!((dist - 0.1).abs() < 1e-12 && s.file.primitives[prim].name == "pole-1");
    }

    /// The scene file round-trips through JSON, and a typo is an error.
    #[test]
    fn scene_json_round_trip() {
        let f = default_scene();
        let text = serde_json::to_string_pretty(&f).unwrap();
        assert_eq!(serde_json::from_str::<SceneFile>(&text).unwrap(), f);
        let typo = text.replacen("radius_m", "radius", 1);
        assert!(serde_json::from_str::<SceneFile>(&typo).is_err());
    }

    /// The hierarchy finds the same first hit, and the same nearest surface, as trying every
    /// surface.
    #[test]
    fn hierarchy_matches_brute_force() {
        let s = Scene::new(default_scene()).unwrap();
        let mut rng = crate::rng::Rng::keyed(3, 4);
        for _ in 0..20_000 {
            let o = [
                rng.uniform() * 160.0 - 20.0,
                rng.uniform() * 150.0 - 20.0,
                rng.uniform() * 6.0 + 0.5,
            ];
            let (a, b) = (
                rng.uniform() * std::f64::consts::TAU,
                (rng.uniform() - 0.7) * 1.2,
            );
            let d = [b.cos() * a.sin(), b.cos() * a.cos(), b.sin()];
            let brute = s
                .faces
                .iter()
                .filter_map(|f| f.intersect(o, d).map(|t| (t, f.owner)))
                .chain(
                    s.cyls
                        .iter()
                        .filter_map(|c| c.intersect(o, d).map(|t| (t, c.owner))),
                )
                .min_by(|x, y| x.0.total_cmp(&y.0));
            let fast = s.intersect(o, d).map(|h| (h.range_m, h.primitive));
            assert_eq!(fast, brute, "{o:?} {d:?}");
            let near = s
                .faces
                .iter()
                .map(|f| f.distance(o))
                .chain(s.cyls.iter().map(|c| c.distance(o)))
                .fold(f64::INFINITY, f64::min);
            assert_eq!(s.distance(o).0, near, "{o:?}");
        }
    }
}
