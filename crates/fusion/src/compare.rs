//! Whether two clouds of one place agree: each point of the first measured against the planes
//! of the second where they overlap (point-to-plane, signed along the plane's normal), summed
//! by kind of surface (ground-like planes give the vertical offset, walls the horizontal one),
//! per area and as a histogram. Memory is the second cloud's cells (one plane's sums per
//! occupied cube of [`CELL_M`]), not its points: both files are streamed.

use std::path::Path;

use nalgebra::{Matrix3, Vector3};
use rustc_hash::FxHashMap;
use serde::Serialize;

use crate::{Error, Result};

/// Side of the cubes the second cloud's planes are fitted in, metres.
pub const CELL_M: f64 = 1.0;

/// Points a cube needs for its plane.
const MIN_POINTS: u64 = 12;

/// A plane is one where its thinnest spread is under this share of the next: a surface, not a
/// bush or an edge.
const FLATNESS: f64 = 0.05;

/// A plane whose normal's up component is above this is ground-like (its offset is vertical);
/// under [`WALL_UP`] wall-like (its offset horizontal).
const GROUND_UP: f64 = 0.9;
const WALL_UP: f64 = 0.2;

/// Offsets past this, metres, are not the same surface (another object in the cube).
const REACH_M: f64 = 0.5;

/// Bin of the histogram, metres, and its half width in bins.
const BIN_M: f64 = 0.01;
const BINS: i64 = 30;

/// Side of the areas the offsets are summed in, metres.
pub const AREA_M: f64 = 10.0;

/// Every how many points of the first cloud are measured.
const STRIDE: usize = 4;

/// The running sums of a cube's points, about the file's origin.
#[derive(Clone, Copy, Default)]
struct Sums {
    n: u64,
    s: [f64; 3],
    ss: [f64; 6],
}

/// A plane of the second cloud: a point on it and its unit normal (up component >= 0).
#[derive(Clone, Copy)]
struct Plane {
    centre: Vector3<f64>,
    normal: Vector3<f64>,
}

/// The offsets on one kind of surface.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Offsets {
    /// Points measured.
    pub points: u64,
    /// Median offset of the first cloud from the second along the normal, metres (up, or
    /// the normal's own side on walls).
    pub median_m: Option<f64>,
    /// Median absolute deviation from that median, metres.
    pub mad_m: Option<f64>,
}

/// One area's offsets.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Area {
    /// The area's south-west corner, CRS metres.
    pub corner_m: [f64; 2],
    /// Points measured in it.
    pub points: u64,
    /// Median offset, metres (all surfaces).
    pub median_m: f64,
}

/// What [`compare`] found.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Comparison {
    /// Points of the first cloud, of the second.
    pub points: [u64; 2],
    /// The second cloud's cubes with a plane.
    pub planes: usize,
    /// Points of the first measured (every 4th, within reach of a plane).
    pub measured: u64,
    /// On ground-like planes: the vertical offset.
    pub vertical: Offsets,
    /// On wall-like planes: the horizontal offset across them.
    pub horizontal: Offsets,
    /// On every plane.
    pub all: Offsets,
    /// Offsets in bins of 1 cm from -30 to +30 cm: `(bin centre m, points)`.
    pub histogram: Vec<(f64, u64)>,
    /// Areas of [`AREA_M`] with points measured.
    pub areas: Vec<Area>,
}

/// Measures cloud `a` against cloud `b` (LAS, LAZ or COPC, one CRS: refused where the two
/// files' CRS records differ).
///
/// ```no_run
/// let c = lidarfuse_fusion::cloud::compare("monday.laz".as_ref(), "tuesday.laz".as_ref()).unwrap();
/// println!("vertical offset {:?} m over {} points", c.vertical.median_m, c.vertical.points);
/// ```
pub fn compare(a: &Path, b: &Path) -> Result<Comparison> {
    let open = crate::cloud_info::open;
    let (mut ra, mut rb) = (open(a)?, open(b)?);
    let (ca, cb) = (
        crate::cloud_info::crs_name(ra.header()),
        crate::cloud_info::crs_name(rb.header()),
    );
    if ca != cb {
        return Err(Error::Input {
            message: format!(
                "{} is in {} and {} in {}: compare clouds of one CRS",
                a.display(),
                ca.as_deref().unwrap_or("no CRS"),
                b.display(),
                cb.as_deref().unwrap_or("no CRS")
            ),
        });
    }
    let min = rb.header().bounds().min;
    let origin = Vector3::new(min.x, min.y, min.z);
    let key = |p: &Vector3<f64>| -> [i64; 3] {
        std::array::from_fn(|k| ((p[k] - origin[k]) / CELL_M).floor() as i64)
    };
    let mut cells: FxHashMap<[i64; 3], Sums> = FxHashMap::default();
    let mut points = [0u64; 2];
    crate::cloud_info::each_batch(b, &mut rb, |pd| {
        for ((x, y), z) in pd.x().zip(pd.y()).zip(pd.z()) {
            let p = Vector3::new(x, y, z);
            let d = p - origin;
            let c = cells.entry(key(&p)).or_default();
            c.n += 1;
            for k in 0..3 {
                c.s[k] += d[k];
            }
            let [x, y, z] = [d.x, d.y, d.z];
            for (v, s) in [x * x, x * y, x * z, y * y, y * z, z * z]
                .iter()
                .zip(&mut c.ss)
            {
                *s += v;
            }
            points[1] += 1;
        }
    })?;
    let planes: FxHashMap<[i64; 3], Plane> = cells
        .into_iter()
        .filter_map(|(k, s)| plane(&s).map(|p| (k, p)))
        .collect();
    let (mut vertical, mut horizontal, mut all) = (Vec::new(), Vec::new(), Vec::new());
    let mut areas: FxHashMap<[i64; 2], Vec<f64>> = FxHashMap::default();
    let mut seen = 0usize;
    crate::cloud_info::each_batch(a, &mut ra, |pd| {
        for ((x, y), z) in pd.x().zip(pd.y()).zip(pd.z()) {
            points[0] += 1;
            seen += 1;
            if !seen.is_multiple_of(STRIDE) {
                continue;
            }
            let p = Vector3::new(x, y, z);
            let Some(plane) = planes.get(&key(&p)) else {
                continue;
            };
            let off = plane.normal.dot(&(p - origin - plane.centre));
            if off.abs() > REACH_M {
                continue;
            }
            let up = plane.normal.z.abs();
            if up > GROUND_UP {
                vertical.push(off);
            } else if up < WALL_UP {
                horizontal.push(off);
            }
            all.push(off);
            let area = [(x / AREA_M).floor() as i64, (y / AREA_M).floor() as i64];
            areas.entry(area).or_default().push(off);
        }
    })?;
    let mut histogram: Vec<(f64, u64)> = (-BINS..=BINS).map(|b| (b as f64 * BIN_M, 0)).collect();
    for &o in &all {
        let b = ((o / BIN_M).round() as i64).clamp(-BINS, BINS);
        histogram[(b + BINS) as usize].1 += 1;
    }
    let mut areas: Vec<Area> = areas
        .into_iter()
        .map(|(k, mut v)| Area {
            corner_m: [k[0] as f64 * AREA_M, k[1] as f64 * AREA_M],
            points: v.len() as u64,
            median_m: median(&mut v).unwrap_or(0.0),
        })
        .collect();
    areas.sort_by(|a, b| {
        a.corner_m[1]
            .total_cmp(&b.corner_m[1])
            .then(a.corner_m[0].total_cmp(&b.corner_m[0]))
    });
    Ok(Comparison {
        points,
        planes: planes.len(),
        measured: all.len() as u64,
        vertical: offsets(vertical),
        horizontal: offsets(horizontal),
        all: offsets(all),
        histogram,
        areas,
    })
}

/// A cube's plane from its sums, if it holds enough points lying flat.
fn plane(s: &Sums) -> Option<Plane> {
    if s.n < MIN_POINTS {
        return None;
    }
    let n = s.n as f64;
    let m = Vector3::new(s.s[0] / n, s.s[1] / n, s.s[2] / n);
    let [xx, xy, xz, yy, yz, zz] = s.ss.map(|v| v / n);
    let cov = Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz) - m * m.transpose();
    let ([thin, mid, _], mut normal) = crate::local_map::thinnest(cov);
    if mid.is_nan() || mid <= 0.0 || thin.max(0.0) > FLATNESS * mid {
        return None;
    }
    // One side for every normal: up, or on a wall towards +x, then +y.
    let flip = if normal.z.abs() > 1e-6 {
        normal.z < 0.0
    } else if normal.x.abs() > 1e-6 {
        normal.x < 0.0
    } else {
        normal.y < 0.0
    };
    if flip {
        normal = -normal;
    }
    Some(Plane { centre: m, normal })
}

fn median(v: &mut [f64]) -> Option<f64> {
    if v.is_empty() {
        return None;
    }
    let mid = v.len() / 2;
    let (_, m, _) = v.select_nth_unstable_by(mid, f64::total_cmp);
    Some(*m)
}

fn offsets(mut v: Vec<f64>) -> Offsets {
    let m = median(&mut v);
    let mut dev: Vec<f64> = m.map_or(Vec::new(), |m| v.iter().map(|o| (o - m).abs()).collect());
    Offsets {
        points: v.len() as u64,
        median_m: m,
        mad_m: median(&mut dev),
    }
}

/// The offset's colour: blue below the second cloud (-0.1 m and past), white on it, red above.
fn diverging(t: f32) -> [u8; 3] {
    let s = (2.0 * t - 1.0).clamp(-1.0, 1.0);
    let fade = |v: f32| (255.0 * (1.0 - v.abs())) as u8;
    if s < 0.0 {
        [fade(s), fade(s), 255]
    } else {
        [255, fade(s), fade(s)]
    }
}

/// Offsets at either end of the map's colours, metres.
const MAP_RANGE_M: f32 = 0.1;

/// Writes the areas' median offsets as a PNG map, north up: each area a square, blue where
/// the first cloud lies below the second, red above (full colour at 0.1 m), with a scale bar and
/// the colours' legend.
pub fn write_offset_map(
    w: &mut impl std::io::Write,
    c: &Comparison,
    caption: &crate::render::Caption,
) -> std::io::Result<()> {
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for a in &c.areas {
        for k in 0..2 {
            lo[k] = lo[k].min(a.corner_m[k]);
            hi[k] = hi[k].max(a.corner_m[k] + AREA_M);
        }
    }
    if c.areas.is_empty() {
        (lo, hi) = ([0.0; 2], [AREA_M; 2]);
    }
    let cells = ((hi[0] - lo[0]).max(hi[1] - lo[1]) / AREA_M).max(1.0);
    let px = ((800.0 / cells).floor() as usize).clamp(2, 80);
    let width = (((hi[0] - lo[0]) / AREA_M).round() as usize * px).max(px);
    let height = (((hi[1] - lo[1]) / AREA_M).round() as usize * px).max(px);
    let mut rgb = vec![16u8; width * height * 3];
    for a in &c.areas {
        let t = (a.median_m as f32 / MAP_RANGE_M + 1.0) / 2.0;
        let colour = diverging(t.clamp(0.0, 1.0));
        let col = ((a.corner_m[0] - lo[0]) / AREA_M).round() as usize * px;
        let row = ((hi[1] - a.corner_m[1] - AREA_M) / AREA_M).round() as usize * px;
        for y in row..(row + px).min(height) {
            for x in col..(col + px).min(width) {
                let i = (y * width + x) * 3;
                rgb[i..i + 3].copy_from_slice(&colour);
            }
        }
    }
    let mut canvas = crate::annotate::Canvas {
        rgb: &mut rgb,
        width,
        height,
    };
    crate::annotate::draw(
        &mut canvas,
        AREA_M / px as f64,
        true,
        "offset of the first cloud from the second",
        caption,
        &crate::annotate::Legend::Ramp {
            title: "median per 10 m",
            lo: -MAP_RANGE_M,
            hi: MAP_RANGE_M,
            unit: "m",
            colours: diverging,
        },
    );
    let mut enc = png::Encoder::new(w, width as u32, height as u32);
    enc.set_color(png::ColorType::Rgb);
    enc.set_depth(png::BitDepth::Eight);
    let mut writer = enc.write_header().map_err(std::io::Error::other)?;
    writer
        .write_image_data(&rgb)
        .map_err(std::io::Error::other)?;
    writer.finish().map_err(std::io::Error::other)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sums(points: impl Iterator<Item = [f64; 3]>) -> Sums {
        let mut s = Sums::default();
        for [x, y, z] in points {
            s.n += 1;
            for (k, v) in [x, y, z].iter().enumerate() {
                s.s[k] += v;
            }
            for (v, t) in [x * x, x * y, x * z, y * y, y * z, z * z]
                .iter()
                .zip(&mut s.ss)
            {
                *t += v;
            }
        }
        s
    }

    /// Points of the slope z = 0.3 x give its normal, (-0.3, 0, 1) normalised, up side up, and
    /// a point 0.1 m above it is 0.1 m times the normal's up component off it; a wall x = 2 has
    /// the normal +x; points filling a cube are no plane, nor are eleven on one.
    #[test]
    fn a_cube_s_plane() {
        let grid = |f: fn(f64, f64) -> [f64; 3]| {
            (0..10).flat_map(move |i| (0..10).map(move |j| f(i as f64 * 0.1, j as f64 * 0.1)))
        };
        let p = plane(&sums(grid(|a, b| [a, b, 0.3 * a]))).unwrap();
        let want = Vector3::new(-0.3, 0.0, 1.0).normalize();
        assert!((p.normal - want).norm() < 1e-9, "{:?}", p.normal);
        let above = Vector3::new(0.5, 0.5, 0.15 + 0.1);
        assert!((p.normal.dot(&(above - p.centre)) - 0.1 * want.z).abs() < 1e-9);
        let wall = plane(&sums(grid(|a, b| [2.0, a, b]))).unwrap();
        assert!((wall.normal - Vector3::x()).norm() < 1e-9);
        let cube = (0..1000).map(|i| [(i % 10) as f64, ((i / 10) % 10) as f64, (i / 100) as f64]);
        assert!(plane(&sums(cube)).is_none());
        assert!(plane(&sums(grid(|a, b| [a, b, 0.0]).take(11))).is_none());
    }
}
