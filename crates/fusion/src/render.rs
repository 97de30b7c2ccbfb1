//! Pictures of a cloud: a top view or a side view, rasterised from the points as they stream by
//! (memory is the image's, whatever the cloud's size), coloured by height, intensity, time or
//! class, with the trajectory drawn over it coloured by RTK state, and its scale bar, north
//! arrow, legend and caption (`crate::annotate`), written as PNG (the `png` crate). The PNG
//! carries its georeference in a text chunk (`lidarfuse:georef`), so a test or a tool can find
//! a place in it.

use std::io::Write;

use gnss::RtkState;

pub use crate::annotate::Caption;
use crate::annotate::{Canvas, Legend};

/// Longest side of a picture, pixels.
pub const MAX_SIDE_PX: usize = 1600;

/// Smallest pixel, metres (a short drive is not blown up past the points' spacing).
pub const MIN_CELL_M: f64 = 0.05;

/// Where the picture looks from.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum View {
    /// From above: x right, y up; each pixel shows its highest point.
    #[default]
    Top,
    /// From the south: x right, z up; each pixel shows its southernmost point.
    Side,
}

/// What a pixel's colour tells.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Colour {
    /// Height (z), low blue to high red.
    #[default]
    Height,
    /// Intensity, dark to bright.
    Intensity,
    /// GPS time, early blue to late red.
    Time,
    /// ASPRS class: ground brown, noise red, unclassified grey, others by a fixed palette.
    Class,
}

/// A pixel's column and row.
type Pixel = (usize, usize);

/// Background of empty pixels.
const BACKGROUND: [u8; 3] = [16, 16, 16];

/// The track's colour by RTK state.
pub fn state_colour(s: RtkState) -> [u8; 3] {
    match s {
        RtkState::Fixed => [255, 255, 255],
        RtkState::Float => [255, 165, 0],
        RtkState::Single => [255, 0, 255],
        RtkState::None => [255, 0, 0],
    }
}

/// A picture being filled: per pixel the depth that decides which point shows (its height
/// seen from above, its closeness seen from the side) and the value that colours it.
#[derive(Clone, Debug, PartialEq)]
pub struct Raster {
    view: View,
    colour: Colour,
    /// World (CRS metres) of the image's left edge and top edge.
    left_m: f64,
    top_m: f64,
    cell_m: f64,
    width: usize,
    height: usize,
    depth: Vec<f32>,
    value: Vec<f32>,
}

impl Raster {
    /// A picture of the box `min_m..max_m` (CRS metres) from `view`, at most
    /// [`MAX_SIDE_PX`] pixels on its longer side.
    ///
    /// ```
    /// use lidarfuse_fusion::cloud::{Colour, Raster, View};
    /// let mut r = Raster::new([0.0; 3], [100.0, 50.0, 10.0], View::Top, Colour::Height);
    /// r.add([10.0, 10.0, 3.0], 0, 0.0, 0);
    /// let mut png = Vec::new();
    /// r.write_png(&mut png, &[], Some(&Default::default())).unwrap();
    /// assert_eq!(&png[1..4], b"PNG");
    /// ```
    pub fn new(min_m: [f64; 3], max_m: [f64; 3], view: View, colour: Colour) -> Raster {
        // The image's axes: x across, and y (top) or z (side) up.
        let up = match view {
            View::Top => 1,
            View::Side => 2,
        };
        let (lo, hi) = ([min_m[0], min_m[up]], [max_m[0], max_m[up]]);
        let span = [(hi[0] - lo[0]).max(0.0), (hi[1] - lo[1]).max(0.0)];
        // The box's far edges belong to it (a header's max is a point's coordinate): one pixel
        // more than the span divided by the cell, and the cell sized for that.
        let cell_m = (span[0].max(span[1]) / (MAX_SIDE_PX - 1) as f64).max(MIN_CELL_M);
        let side = |s: f64| ((s / cell_m).floor() as usize + 1).clamp(1, MAX_SIDE_PX);
        let (width, height) = (side(span[0]), side(span[1]));
        Raster {
            view,
            colour,
            left_m: lo[0],
            top_m: hi[1],
            cell_m,
            width,
            height,
            depth: vec![f32::NEG_INFINITY; width * height],
            value: vec![f32::NAN; width * height],
        }
    }

    /// Width and height, pixels.
    pub fn size(&self) -> (usize, usize) {
        (self.width, self.height)
    }

    /// The pixel (column, row) of a CRS position, if inside.
    pub fn pixel(&self, xyz_m: [f64; 3]) -> Option<(usize, usize)> {
        let (u, v) = match self.view {
            View::Top => (xyz_m[0], xyz_m[1]),
            View::Side => (xyz_m[0], xyz_m[2]),
        };
        let c = ((u - self.left_m) / self.cell_m).floor();
        let r = ((self.top_m - v) / self.cell_m).floor();
        (c >= 0.0 && r >= 0.0 && (c as usize) < self.width && (r as usize) < self.height)
            .then_some((c as usize, r as usize))
    }

    /// Adds one point: position (CRS metres), intensity, GPS time (seconds, any base) and class.
    #[inline]
    pub fn add(&mut self, xyz_m: [f64; 3], intensity: u16, time_s: f64, class: u8) {
        let Some((c, r)) = self.pixel(xyz_m) else {
            return;
        };
        let depth = match self.view {
            View::Top => xyz_m[2],
            View::Side => -xyz_m[1],
        } as f32;
        let i = r * self.width + c;
        if depth > self.depth[i] {
            self.depth[i] = depth;
            self.value[i] = match self.colour {
                Colour::Height => xyz_m[2] as f32,
                Colour::Intensity => f32::from(intensity),
                // Seconds from the picture's own first instant keep f32's precision.
                Colour::Time => time_s.rem_euclid(86_400.0) as f32,
                Colour::Class => f32::from(class),
            };
        }
    }

    /// Adds point format 6 records (the first 30 bytes of each `record_len`) of a file with
    /// `offset_m` and [`crate::record::SCALE_M`].
    /// Every `stride`-th record is drawn: a picture of 1600 pixels needs far fewer points than
    /// a drive has.
    pub fn add_records(
        &mut self,
        bytes: &[u8],
        record_len: usize,
        offset_m: [f64; 3],
        stride: usize,
    ) {
        for r in bytes.chunks_exact(record_len).step_by(stride.max(1)) {
            let mm = crate::record::xyz_mm(r);
            let xyz: [f64; 3] =
                std::array::from_fn(|k| f64::from(mm[k]) * crate::record::SCALE_M + offset_m[k]);
            let intensity = u16::from_le_bytes([r[12], r[13]]);
            self.add(xyz, intensity, crate::record::adjusted_gps_s(r), r[16]);
        }
    }

    /// The colours of the filled pixels: values stretched between their 2nd and 98th
    /// percentiles (classes by palette), empty pixels the background; and the legend of them.
    fn rgb(&self) -> (Vec<u8>, Legend) {
        let mut filled: Vec<f32> = self.value.iter().copied().filter(|v| !v.is_nan()).collect();
        let (lo, hi) = if filled.is_empty() {
            (0.0, 1.0)
        } else {
            let n = filled.len();
            let (_, &mut a, _) = filled.select_nth_unstable_by(n / 50, f32::total_cmp);
            let (_, &mut b, _) = filled.select_nth_unstable_by(n - 1 - n / 50, f32::total_cmp);
            (a, b.max(a + 1e-3))
        };
        let mut out = Vec::with_capacity(self.value.len() * 3);
        for &v in &self.value {
            let c = if v.is_nan() {
                BACKGROUND
            } else {
                match self.colour {
                    Colour::Class => class_colour(v as u8),
                    Colour::Intensity => {
                        let g = (((v - lo) / (hi - lo)).clamp(0.0, 1.0) * 235.0 + 20.0) as u8;
                        [g, g, g]
                    }
                    _ => ramp(((v - lo) / (hi - lo)).clamp(0.0, 1.0)),
                }
            };
            out.extend_from_slice(&c);
        }
        let grey = |t: f32| {
            let g = (t * 235.0 + 20.0) as u8;
            [g, g, g]
        };
        let legend = match self.colour {
            Colour::Height => Legend::Ramp {
                title: "height",
                lo,
                hi,
                unit: "m",
                colours: ramp,
            },
            Colour::Intensity => Legend::Ramp {
                title: "intensity",
                lo,
                hi,
                unit: "",
                colours: grey,
            },
            Colour::Time => Legend::Ramp {
                title: "GPS time of day",
                lo,
                hi,
                unit: "s",
                colours: ramp,
            },
            Colour::Class => {
                let mut seen: Vec<u8> = self
                    .value
                    .iter()
                    .filter(|v| !v.is_nan())
                    .map(|&v| v as u8)
                    .collect();
                seen.sort_unstable();
                seen.dedup();
                Legend::Swatches(
                    seen.into_iter()
                        .take(8)
                        .map(|c| (class_colour(c), format!("{c} {}", class_name(c))))
                        .collect(),
                )
            }
        };
        (out, legend)
    }

    /// Writes the picture as PNG with `track` (CRS positions and their RTK states, in time
    /// order) drawn over it, a line 3 pixels wide outlined in black; then, with a `caption`,
    /// its marks: the view and the caption top left, a north arrow top right (top view: grid
    /// north is up), a scale bar in metres bottom left and the colours' legend with its
    /// numbers bottom right (`None`: the pixels alone).
    pub fn write_png(
        &self,
        w: &mut impl Write,
        track: &[([f64; 3], RtkState)],
        caption: Option<&Caption>,
    ) -> std::io::Result<()> {
        let (mut rgb, legend) = self.rgb();
        let pixels: Vec<Option<(Pixel, [u8; 3])>> = track
            .iter()
            .map(|(p, s)| self.pixel(*p).map(|px| (px, state_colour(*s))))
            .collect();
        for (radius, outline) in [(2i64, true), (1i64, false)] {
            for pair in pixels.windows(2) {
                let (Some((a, colour)), Some((b, _))) = (pair[0], pair[1]) else {
                    continue;
                };
                let c = if outline { [0, 0, 0] } else { colour };
                self.line(&mut rgb, a, b, radius, c);
            }
        }
        let view = format!(
            "{}, by {}",
            match self.view {
                View::Top => "top view",
                View::Side => "from the south",
            },
            match self.colour {
                Colour::Height => "height",
                Colour::Intensity => "intensity",
                Colour::Time => "time",
                Colour::Class => "class",
            }
        );
        if let Some(caption) = caption {
            let mut canvas = Canvas {
                rgb: &mut rgb,
                width: self.width,
                height: self.height,
            };
            crate::annotate::draw(
                &mut canvas,
                self.cell_m,
                self.view == View::Top,
                &view,
                caption,
                &legend,
            );
        }
        let mut enc = png::Encoder::new(w, self.width as u32, self.height as u32);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        let georef = format!(
            "view={:?} left_m={} top_m={} cell_m={}",
            self.view, self.left_m, self.top_m, self.cell_m
        );
        enc.add_text_chunk("lidarfuse:georef".into(), georef)
            .map_err(std::io::Error::other)?;
        let mut writer = enc.write_header().map_err(std::io::Error::other)?;
        writer
            .write_image_data(&rgb)
            .map_err(std::io::Error::other)?;
        writer.finish().map_err(std::io::Error::other)
    }

    /// Draws a line of squares of half-width `radius` from pixel `a` to `b`.
    fn line(&self, rgb: &mut [u8], a: Pixel, b: Pixel, radius: i64, c: [u8; 3]) {
        let (dx, dy) = (b.0 as i64 - a.0 as i64, b.1 as i64 - a.1 as i64);
        let steps = dx.abs().max(dy.abs()).max(1);
        for k in 0..=steps {
            let x = a.0 as i64 + dx * k / steps;
            let y = a.1 as i64 + dy * k / steps;
            for yy in y - radius..=y + radius {
                for xx in x - radius..=x + radius {
                    if xx < 0 || yy < 0 || xx >= self.width as i64 || yy >= self.height as i64 {
                        continue;
                    }
                    let i = (yy as usize * self.width + xx as usize) * 3;
                    rgb[i..i + 3].copy_from_slice(&c);
                }
            }
        }
    }
}

/// A picture of any LAS/LAZ file: the box of its header's bounds, every point drawn (one
/// streaming pass); and its caption: the CRS of its WKT, and the points' time span where the
/// file holds standard GPS time.
///
/// ```no_run
/// use lidarfuse_fusion::cloud::{render_file, Colour, View};
/// let (picture, caption) = render_file("cloud.laz".as_ref(), View::Top, Colour::Intensity).unwrap();
/// picture.write_png(&mut std::fs::File::create("cloud.png").unwrap(), &[], Some(&caption)).unwrap();
/// ```
pub fn render_file(
    path: &std::path::Path,
    view: View,
    colour: Colour,
) -> crate::Result<(Raster, Caption)> {
    let mut reader = crate::cloud_info::open(path)?;
    let b = reader.header().bounds();
    let standard = reader.header().gps_time_type() == las::GpsTimeType::Standard;
    let crs = crate::cloud_info::crs_name(reader.header()).unwrap_or_default();
    let mut r = Raster::new(
        [b.min.x, b.min.y, b.min.z],
        [b.max.x, b.max.y, b.max.z],
        view,
        colour,
    );
    let mut span = (f64::INFINITY, f64::NEG_INFINITY);
    crate::cloud_info::each_batch(path, &mut reader, |pd| {
        let times: Vec<f64> = match pd.gps_time() {
            Some(t) => t.collect(),
            None => vec![0.0; pd.len()],
        };
        for ((((x, y), z), (i, c)), t) in pd
            .x()
            .zip(pd.y())
            .zip(pd.z())
            .zip(pd.intensity().zip(pd.classification()))
            .zip(times)
        {
            span = (span.0.min(t), span.1.max(t));
            r.add([x, y, z], i, t, c);
        }
    })?;
    // Adjusted standard GPS time is GPS seconds less 1e9.
    let gps = |t: f64| timebase::GpsTime::from_nanos(((t + 1e9) * 1e9).round() as i64);
    let time = if standard && span.0 <= span.1 {
        Caption::span(gps(span.0), gps(span.1))
    } else {
        String::new()
    };
    Ok((r, Caption { crs, time }))
}

/// Blue, cyan, green, yellow, red for 0..1.
fn ramp(t: f32) -> [u8; 3] {
    let x = t * 4.0;
    let i = (x.floor() as usize).min(3);
    let f = x - i as f32;
    std::array::from_fn(|k| {
        (RAMP_STOPS[i][k] + (RAMP_STOPS[i + 1][k] - RAMP_STOPS[i][k]) * f) as u8
    })
}

/// The height ramp's colours, low to high, evenly spaced (RGB 0..255); the page's 3-D view
/// colours by the same.
pub(crate) const RAMP_STOPS: [[f32; 3]; 5] = [
    [48.0, 18.0, 200.0],
    [20.0, 190.0, 230.0],
    [40.0, 200.0, 60.0],
    [250.0, 220.0, 30.0],
    [220.0, 30.0, 30.0],
];

/// ASPRS classes: 2 ground brown, 7 noise red, 0 and 1 grey, vegetation greens, building
/// orange, water blue, others violet.
/// An ASPRS class's name (LAS 1.4 R15, table 17), for the legend.
fn class_name(c: u8) -> &'static str {
    match c {
        0 => "never classified",
        1 => "unclassified",
        2 => "ground",
        3 => "low vegetation",
        4 => "medium vegetation",
        5 => "high vegetation",
        6 => "building",
        7 => "noise",
        9 => "water",
        _ => "other",
    }
}

fn class_colour(c: u8) -> [u8; 3] {
    match c {
        0 | 1 => [170, 170, 170],
        2 => [160, 110, 50],
        3 => [120, 200, 80],
        4 => [60, 170, 60],
        5 => [20, 120, 20],
        6 => [240, 140, 40],
        7 => [255, 0, 0],
        9 => [40, 90, 230],
        _ => [170, 80, 220],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The RGB pixels of a picture's PNG, and its width.
    fn pixels(r: &Raster, caption: &Caption) -> (Vec<u8>, usize) {
        let mut png = Vec::new();
        r.write_png(&mut png, &[], Some(caption)).unwrap();
        let mut reader = png::Decoder::new(std::io::Cursor::new(png))
            .read_info()
            .unwrap();
        let mut buf = vec![0; reader.output_buffer_size().unwrap()];
        let info = reader.next_frame(&mut buf).unwrap();
        buf.truncate(info.buffer_size());
        (buf, info.width as usize)
    }

    /// A top view of a 160 m x 80 m box (pixels of 160 / 1599 m): its scale bar, bottom left,
    /// is 20 m (by hand: a fifth of 160 m is 32 m, the 1-2-5 length under it 20 m), 200 pixels
    /// of white; the height legend's ramp, bottom right, runs from the ramp's first colour to
    /// its last on one row, 255 pixels apart (128 font-scaled pixels); a north arrow is drawn
    /// top right, and a side view has none.
    #[test]
    fn the_marks_carry_the_scale() {
        let mut r = Raster::new([0.0; 3], [160.0, 80.0, 10.0], View::Top, Colour::Height);
        for i in 0..100 {
            r.add([40.0 + f64::from(i), 40.0, f64::from(i % 11)], 0, 0.0, 0);
        }
        let (rgb, w) = pixels(&r, &Caption::default());
        let h = rgb.len() / 3 / w;
        assert_eq!((w, h), (1600, 800));
        let at = |x: usize, y: usize| -> [u8; 3] {
            let i = (y * w + x) * 3;
            [rgb[i], rgb[i + 1], rgb[i + 2]]
        };
        let longest_white = (h - 40..h)
            .map(|y| {
                let (mut best, mut run) = (0, 0);
                for x in 0..w / 2 {
                    run = if at(x, y) == [255; 3] { run + 1 } else { 0 };
                    best = best.max(run);
                }
                best
            })
            .max()
            .unwrap();
        assert_eq!(longest_white, 200);
        let (first, last) = (ramp(0.0), ramp(1.0));
        let ramp_row = (h - 80..h).find_map(|y| {
            let a = (w / 2..w).find(|&x| at(x, y) == first)?;
            let b = (w / 2..w).rev().find(|&x| at(x, y) == last)?;
            Some(b - a)
        });
        assert_eq!(ramp_row, Some(255));
        let white_top_right = |rgb: &[u8], w: usize| {
            (0..60).any(|y| (w - 40..w).any(|x| rgb[(y * w + x) * 3..][..3] == [255; 3]))
        };
        assert!(white_top_right(&rgb, w));
        let side = Raster::new([0.0; 3], [160.0, 80.0, 10.0], View::Side, Colour::Height);
        let (rgb, w) = pixels(&side, &Caption::default());
        assert!(rgb.len() / 3 / w >= 64);
        assert!(!white_top_right(&rgb, w));
    }

    /// The caption's time span is UTC to the second, the day again only where it changes.
    #[test]
    fn the_caption_names_the_time_in_utc() {
        // 2019-10-14 18:40:00 UTC is GPS 1 255 113 618 s (18 leap seconds).
        let t = timebase::GpsTime::from_seconds(1_255_113_618);
        assert_eq!(
            Caption::span(t, t.add_nanos(40_000_000_000)),
            "2019-10-14 18:40:00 to 18:40:40 UTC"
        );
        assert_eq!(
            Caption::span(t, t.add_nanos(6 * 3_600_000_000_000)),
            "2019-10-14 18:40:00 to 2019-10-15 00:40:00 UTC"
        );
    }
}
