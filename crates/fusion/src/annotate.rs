//! What a picture of a cloud carries besides its pixels, so that it can be read on its own: a
//! scale bar in metres, a north arrow (top view), a colour legend with its numbers and units,
//! and a caption with the CRS and the time span. Drawn into the RGB pixels with an 8 x 8
//! bitmap font (`font8x8`, public domain), each mark on a dark box so it reads over any cloud.

use font8x8::UnicodeFonts;

/// The picture's caption: the CRS's name and the time span, one line each (either may be
/// empty).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Caption {
    /// The CRS, e.g. `EPSG:23700 (HD72 / EOV)`.
    pub crs: String,
    /// The time span, e.g. `2019-10-14 18:39:57 to 18:44:57 UTC`.
    pub time: String,
}

impl Caption {
    /// The time span from `a` to `b` (GPS time) in UTC, to the second:
    /// `2019-10-14 18:39:57 to 18:44:57 UTC` (the day again where it changes).
    pub fn span(a: timebase::GpsTime, b: timebase::GpsTime) -> String {
        let utc = |t: timebase::GpsTime| {
            let s = t.to_utc().to_string();
            // `2019-10-14T18:39:57.000000Z`: the day and the time to the second.
            let (day, time) = s.split_once('T').unwrap_or((&s, ""));
            (day.to_owned(), time.chars().take(8).collect::<String>())
        };
        let ((d0, t0), (d1, t1)) = (utc(a), utc(b));
        if d0 == d1 {
            format!("{d0} {t0} to {t1} UTC")
        } else {
            format!("{d0} {t0} to {d1} {t1} UTC")
        }
    }
}

/// The colour legend: what the colours mean, and the numbers at the ramp's two ends.
pub(crate) enum Legend {
    /// A ramp from `lo` to `hi` (`ramp(0)` to `ramp(1)`, or dark to bright), in `unit`.
    Ramp {
        title: &'static str,
        lo: f32,
        hi: f32,
        unit: &'static str,
        colours: fn(f32) -> [u8; 3],
    },
    /// Swatches of classes: colour and name.
    Swatches(Vec<([u8; 3], String)>),
}

/// White for the marks, black for their outlines, and the boxes behind them.
const WHITE: [u8; 3] = [255, 255, 255];
const BLACK: [u8; 3] = [0, 0, 0];
const BOX: [u8; 3] = [40, 40, 40];

/// Pictures narrower than this, pixels, get no marks (they would cover it).
const MIN_WIDTH_PX: usize = 160;
/// Pictures lower than this, pixels, get no marks (a side view of a flat drive is wide and
/// low: its marks are drawn small from 64 pixels up).
const MIN_HEIGHT_PX: usize = 64;

/// An RGB image to draw on.
pub(crate) struct Canvas<'a> {
    pub(crate) rgb: &'a mut [u8],
    pub(crate) width: usize,
    pub(crate) height: usize,
}

impl Canvas<'_> {
    /// Sets pixel (`x`, `y`) where it is inside.
    fn set(&mut self, x: i64, y: i64, c: [u8; 3]) {
        if x >= 0 && y >= 0 && (x as usize) < self.width && (y as usize) < self.height {
            let i = (y as usize * self.width + x as usize) * 3;
            self.rgb[i..i + 3].copy_from_slice(&c);
        }
    }

    /// Fills the rectangle of corner (`x`, `y`) and size `w` x `h`.
    fn fill(&mut self, x: i64, y: i64, w: i64, h: i64, c: [u8; 3]) {
        for yy in y..y + h {
            for xx in x..x + w {
                self.set(xx, yy, c);
            }
        }
    }

    /// Draws `text` with its top left at (`x`, `y`), each font pixel `scale` pixels wide;
    /// characters outside Basic Latin as `?`. Gives the width drawn.
    pub(crate) fn text(&mut self, x: i64, y: i64, scale: i64, text: &str, c: [u8; 3]) -> i64 {
        let mut at = x;
        for ch in text.chars() {
            let glyph = font8x8::BASIC_FONTS
                .get(ch)
                .or_else(|| font8x8::BASIC_FONTS.get('?'))
                .unwrap_or([0; 8]);
            for (row, bits) in glyph.iter().enumerate() {
                for col in 0..8 {
                    if bits & (1 << col) != 0 {
                        self.fill(at + col * scale, y + row as i64 * scale, scale, scale, c);
                    }
                }
            }
            at += 8 * scale;
        }
        at - x
    }
}

/// Width of `text` drawn at `scale`, pixels.
fn text_width(text: &str, scale: i64) -> i64 {
    text.chars().count() as i64 * 8 * scale
}

/// The scale bar's length for a picture `width_px` wide with pixels of `cell_m` metres: the
/// longest of 1, 2 or 5 times a power of ten metres that is at most a fifth of the picture.
///
/// ```ignore
/// assert_eq!(scale_bar_m(1600, 0.1), 20.0); // a fifth is 32 m
/// ```
pub(crate) fn scale_bar_m(width_px: usize, cell_m: f64) -> f64 {
    let most = width_px as f64 * cell_m / 5.0;
    let decade = 10f64.powf(most.log10().floor());
    [5.0, 2.0, 1.0]
        .into_iter()
        .map(|k| k * decade)
        .find(|&l| l <= most * (1.0 + 1e-9))
        .unwrap_or(decade)
}

/// A length in metres as the bar's label: `20 m`, `0.5 m`.
fn metres(l: f64) -> String {
    if l >= 1.0 {
        format!("{l:.0} m")
    } else {
        format!("{} m", (l * 1000.0).round() / 1000.0)
    }
}

/// A legend's number: as many decimals as the range needs.
fn number(v: f32, span: f32) -> String {
    if span >= 100.0 || v.abs() >= 10_000.0 {
        format!("{v:.0}")
    } else if span >= 1.0 {
        format!("{v:.1}")
    } else {
        format!("{v:.2}")
    }
}

/// Draws every mark on `canvas`: the caption and the view's name top left, the north arrow
/// top right (`north`: a top view), the scale bar bottom left (pixels of `cell_m`), the
/// legend bottom right; large (font pixels of 2) on pictures at least 800 x 400. A picture
/// under [`MIN_WIDTH_PX`] wide or [`MIN_HEIGHT_PX`] high gets none.
pub(crate) fn draw(
    canvas: &mut Canvas<'_>,
    cell_m: f64,
    north: bool,
    view: &str,
    caption: &Caption,
    legend: &Legend,
) {
    if canvas.width < MIN_WIDTH_PX || canvas.height < MIN_HEIGHT_PX {
        return;
    }
    let scale: i64 = if canvas.width >= 800 && canvas.height >= 400 {
        2
    } else {
        1
    };
    let (w, h) = (canvas.width as i64, canvas.height as i64);
    let pad = 4 * scale;
    let line = 10 * scale;

    // Caption, top left.
    let lines: Vec<&str> = [view, caption.crs.as_str(), caption.time.as_str()]
        .into_iter()
        .filter(|l| !l.is_empty())
        .collect();
    let longest = lines
        .iter()
        .map(|l| text_width(l, scale))
        .max()
        .unwrap_or(0);
    canvas.fill(
        0,
        0,
        longest + 2 * pad,
        lines.len() as i64 * line + 2 * pad,
        BOX,
    );
    for (k, l) in lines.iter().enumerate() {
        canvas.text(pad, pad + k as i64 * line, scale, l, WHITE);
    }

    // North arrow, top right: a shaft and a head pointing up, `N` above.
    if north {
        let (x, top) = (w - 12 * scale - pad, pad);
        canvas.fill(x - 8 * scale, top, 16 * scale + 2 * pad, 34 * scale, BOX);
        canvas.text(x - 4 * scale, top, scale, "N", WHITE);
        let tip = top + 10 * scale;
        for k in 0..8 * scale {
            canvas.fill(x - k / 2, tip + k, k + 1, 1, WHITE);
        }
        canvas.fill(
            x - scale / 2,
            tip + 8 * scale,
            scale.max(1),
            14 * scale,
            WHITE,
        );
    }

    // Scale bar, bottom left: a white bar of the length's pixels, outlined, its label above.
    let length_m = scale_bar_m(canvas.width, cell_m);
    let bar = (length_m / cell_m).round() as i64;
    let label = metres(length_m);
    let (x, y) = (pad + 2, h - pad - 4 * scale - 2);
    canvas.fill(
        x - pad,
        y - line - pad,
        bar.max(text_width(&label, scale)) + 2 * pad,
        line + 4 * scale + 2 * pad,
        BOX,
    );
    canvas.fill(x - 1, y - 1, bar + 2, 3 * scale + 2, BLACK);
    canvas.fill(x, y, bar, 3 * scale, WHITE);
    canvas.text(x, y - line, scale, &label, WHITE);

    // Legend, bottom right.
    match legend {
        Legend::Ramp {
            title,
            lo,
            hi,
            unit,
            colours,
        } => {
            let ramp_w = 128 * scale;
            let (lo_t, hi_t) = (number(*lo, hi - lo), number(*hi, hi - lo));
            let ends = format!("{lo_t} {unit}");
            let right = format!("{hi_t} {unit}");
            let box_w = ramp_w.max(text_width(title, scale)) + 2 * pad;
            let box_h = 3 * line + 2 * pad;
            let (bx, by) = (w - box_w, h - box_h);
            canvas.fill(bx, by, box_w, box_h, BOX);
            canvas.text(bx + pad, by + pad, scale, title, WHITE);
            let ry = by + pad + line;
            for k in 0..ramp_w {
                let t = k as f32 / (ramp_w - 1) as f32;
                canvas.fill(bx + pad + k, ry, 1, 6 * scale, colours(t));
            }
            canvas.text(bx + pad, ry + line, scale, &ends, WHITE);
            let rw = text_width(&right, scale);
            canvas.text(bx + pad + ramp_w - rw, ry + line, scale, &right, WHITE);
        }
        Legend::Swatches(items) => {
            let widest = items
                .iter()
                .map(|(_, n)| text_width(n, scale))
                .max()
                .unwrap_or(0);
            let box_w = widest + 12 * scale + 2 * pad;
            let box_h = items.len() as i64 * line + 2 * pad;
            let (bx, by) = (w - box_w, h - box_h);
            canvas.fill(bx, by, box_w, box_h, BOX);
            for (k, (c, name)) in items.iter().enumerate() {
                let y = by + pad + k as i64 * line;
                canvas.fill(bx + pad, y, 8 * scale, 8 * scale, *c);
                canvas.text(bx + pad + 12 * scale, y, scale, name, WHITE);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The bar is the longest 1-2-5 length within a fifth of the picture (by hand: 1600 px of
    /// 0.1 m is 160 m, a fifth 32 m, so 20 m; 1000 px of 0.05 m a fifth of 50 m: 10 m;
    /// 200 px of 0.5 m: 20 m; 300 px of 1 m: 50 m), and its label says so.
    #[test]
    fn the_bar_is_a_round_length() {
        assert_eq!(scale_bar_m(1600, 0.1), 20.0);
        assert_eq!(scale_bar_m(1000, 0.05), 10.0);
        assert_eq!(scale_bar_m(200, 0.5), 20.0);
        assert_eq!(scale_bar_m(300, 1.0), 50.0);
        assert!((scale_bar_m(160, 0.01) - 0.2).abs() < 1e-12);
        assert_eq!(metres(20.0), "20 m");
        assert_eq!(metres(0.2), "0.2 m");
    }

    /// A letter is the font's bitmap, scaled: `N` at scale 2 has its left and right columns
    /// (font columns 0-1 and 5-6 of the VGA glyph) set on every row but the last.
    #[test]
    fn text_is_the_font_scaled() {
        let (w, h) = (40usize, 20usize);
        let mut rgb = vec![0u8; w * h * 3];
        let mut c = Canvas {
            rgb: &mut rgb,
            width: w,
            height: h,
        };
        assert_eq!(c.text(0, 0, 2, "N", WHITE), 16);
        let lit = |x: usize, y: usize| rgb[(y * w + x) * 3] == 255;
        for y in 0..14 {
            assert!(lit(0, y) && lit(1, y), "left stroke, row {y}");
            assert!(lit(12, y) || lit(10, y), "right stroke, row {y}");
        }
        assert!(!lit(0, 15) && !lit(20, 5));
    }
}
