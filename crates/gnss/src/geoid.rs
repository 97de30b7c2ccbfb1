//! A geoid model as a grid file, read whole and interpolated bilinearly, as PROJ's
//! `vgridshift` does: GeoTIFF (PROJ's grid format, as on cdn.proj.org: e.g.
//! `us_nga_egm96_15.tif`, `hu_bme_geoid2014.tif`) or GTX (NOAA VDatum's and PROJ's older format,
//! e.g. `egm96_15.gtx`). A national geoid gives the heights of that country's vertical datum.
//!
//! GTX layout (big-endian): the south-west grid node's latitude and longitude, the spacing in
//! latitude and longitude (degrees, f64 each), rows and columns (i32 each), then rows x columns
//! f32 undulations in metres, row by row from the south, west to east; -88.8888 marks no data.
//!
//! GeoTIFF: one band of 32- or 64-bit floats, rows from the north, placed by the model tie
//! point and pixel scale tags, the tie point at a pixel's corner (GeoTIFF's default,
//! `PixelIsArea`) or at its centre (`PixelIsPoint`, as PROJ's grids say), GDAL's no-data tag.

use std::path::{Path, PathBuf};

use crate::{Error, Result};

/// Bytes of the GTX header.
const HEADER_LEN: usize = 40;

/// GTX's value for a node without data.
const NO_DATA: f32 = -88.8888;

/// A geoid grid: undulations (geoid above the ellipsoid), metres, on a regular latitude and
/// longitude grid (degrees).
#[derive(Clone)]
pub struct GeoidGrid {
    path: PathBuf,
    vertical_epsg: u16,
    lat0_deg: f64,
    lon0_deg: f64,
    dlat_deg: f64,
    dlon_deg: f64,
    rows: usize,
    cols: usize,
    /// Whether the columns go all the way round (the last node one step short of 360 degrees
    /// from the first): longitudes then wrap.
    global: bool,
    values: Vec<f32>,
}

/// One grid file of one vertical CRS is one geoid.
impl PartialEq for GeoidGrid {
    fn eq(&self, other: &Self) -> bool {
        self.path == other.path && self.vertical_epsg == other.vertical_epsg
    }
}

impl Eq for GeoidGrid {}

impl std::fmt::Debug for GeoidGrid {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "GeoidGrid({}, EPSG:{}, {}x{} nodes)",
            self.path.display(),
            self.vertical_epsg,
            self.rows,
            self.cols
        )
    }
}

impl GeoidGrid {
    /// Reads the GTX file at `path`, the geoid of vertical CRS `EPSG:vertical_epsg`.
    ///
    /// ```
    /// // A 2 x 2 grid: 10 m at the south-west node, 11 east of it, 12 north, 13 north-east.
    /// let mut gtx = Vec::new();
    /// for v in [47.0f64, 19.0, 1.0, 1.0] { gtx.extend_from_slice(&v.to_be_bytes()); }
    /// for n in [2i32, 2] { gtx.extend_from_slice(&n.to_be_bytes()); }
    /// for u in [10.0f32, 11.0, 12.0, 13.0] { gtx.extend_from_slice(&u.to_be_bytes()); }
    /// let path = std::env::temp_dir().join(format!("gnss-doc-{}.gtx", std::process::id()));
    /// std::fs::write(&path, &gtx).unwrap();
    /// let g = lidarfuse_gnss::GeoidGrid::read(&path, 5773).unwrap();
    /// assert_eq!(g.undulation_m(47.5, 19.5), Some(11.5));
    /// assert_eq!(g.undulation_m(49.0, 19.5), None);
    /// # std::fs::remove_file(&path).unwrap();
    /// ```
    pub fn read(path: &Path, vertical_epsg: u16) -> Result<GeoidGrid> {
        let bad = |reason: String| Error::Crs {
            crs: format!("{} (geoid grid)", path.display()),
            reason,
        };
        let bytes = std::fs::read(path).map_err(|e| bad(e.to_string()))?;
        let nodes = if bytes.starts_with(b"II") || bytes.starts_with(b"MM") {
            read_tiff(&bytes)
        } else {
            read_gtx(&bytes)
        };
        Ok(GeoidGrid::of_nodes(
            path,
            vertical_epsg,
            nodes.map_err(bad)?,
        ))
    }

    /// A grid of the `nodes` a file held. A first longitude given as 180..360 degrees is taken
    /// as its negative equal.
    fn of_nodes(path: &Path, vertical_epsg: u16, nodes: Nodes) -> GeoidGrid {
        let Nodes([lat0, lon0, dlat, dlon], rows, cols, values) = nodes;
        let lon0 = if lon0 >= 180.0 { lon0 - 360.0 } else { lon0 };
        GeoidGrid {
            path: path.to_path_buf(),
            vertical_epsg,
            lat0_deg: lat0,
            lon0_deg: lon0,
            dlat_deg: dlat,
            dlon_deg: dlon,
            rows,
            cols,
            global: (dlon * cols as f64 - 360.0).abs() < dlon * 0.5,
            values,
        }
    }

    /// The file it was read from.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The vertical CRS whose heights it gives.
    pub fn vertical_epsg(&self) -> u16 {
        self.vertical_epsg
    }

    /// The undulation at a WGS84 position, metres, bilinear between the four nodes around it;
    /// `None` outside the grid or next to a node without data.
    pub fn undulation_m(&self, lat_deg: f64, lon_deg: f64) -> Option<f64> {
        let r = (lat_deg - self.lat0_deg) / self.dlat_deg;
        let mut c = (lon_deg - self.lon0_deg).rem_euclid(360.0) / self.dlon_deg;
        if !self.global && c > (self.cols - 1) as f64 + 1e-9 {
            // West of the origin by less than a turn: a regional grid's negative side.
            c -= 360.0 / self.dlon_deg;
        }
        let last_row = (self.rows - 1) as f64;
        if !(r >= -1e-9 && r <= last_row + 1e-9 && c >= -1e-9) {
            return None;
        }
        let last_col = if self.global {
            self.cols as f64
        } else {
            (self.cols - 1) as f64
        };
        if c > last_col + 1e-9 {
            return None;
        }
        let (r, c) = (r.clamp(0.0, last_row), c.clamp(0.0, last_col));
        let (r0, c0) = (
            (r.floor() as usize).min(self.rows.saturating_sub(2)),
            (c.floor() as usize).min((last_col as usize).saturating_sub(1)),
        );
        let (fr, fc) = (r - r0 as f64, c - c0 as f64);
        let at = |row: usize, col: usize| {
            let row = row.min(self.rows - 1);
            let v = self.values[row * self.cols + col % self.cols];
            v.is_finite().then_some(f64::from(v))
        };
        let (a, b) = (at(r0, c0)?, at(r0, c0 + 1)?);
        let (d, e) = (at(r0 + 1, c0)?, at(r0 + 1, c0 + 1)?);
        let south = a + (b - a) * fc;
        let north = d + (e - d) * fc;
        Some(south + (north - south) * fr)
    }
}

/// Reads a GTX grid (see the module's doc); errors say what is wrong with it.
fn read_gtx(bytes: &[u8]) -> std::result::Result<Nodes, String> {
    if bytes.len() < HEADER_LEN {
        return Err(format!(
            "{} bytes: shorter than a GTX header ({HEADER_LEN})",
            bytes.len()
        ));
    }
    let f = |i: usize| f64::from_be_bytes(bytes[8 * i..8 * i + 8].try_into().expect("8"));
    let n = |at: usize| i32::from_be_bytes(bytes[at..at + 4].try_into().expect("4"));
    let (lat0, lon0, dlat, dlon) = (f(0), f(1), f(2), f(3));
    let (rows, cols) = (n(32), n(36));
    let sane = [lat0, lon0, dlat, dlon].iter().all(|v| v.is_finite())
        && dlat > 0.0
        && dlon > 0.0
        && rows > 0
        && cols > 0
        && (-90.0..=90.0).contains(&lat0)
        && lat0 + dlat * f64::from(rows - 1) <= 90.0 + 1e-9;
    if !sane {
        return Err(format!(
            "not a GTX grid: origin {lat0}, {lon0}, spacing {dlat} x {dlon} degrees, {rows} x {cols} nodes"
        ));
    }
    let (rows, cols) = (rows as usize, cols as usize);
    let want = rows
        .checked_mul(cols)
        .and_then(|c| c.checked_mul(4))
        .and_then(|c| c.checked_add(HEADER_LEN));
    if want != Some(bytes.len()) {
        return Err(format!(
            "{} bytes where {rows} x {cols} nodes take {}",
            bytes.len(),
            want.map_or("more than memory holds".into(), |w| w.to_string())
        ));
    }
    let values = bytes[HEADER_LEN..]
        .chunks_exact(4)
        .map(|b| f32::from_be_bytes(b.try_into().expect("4")))
        .map(|v| if v == NO_DATA { f32::NAN } else { v })
        .collect();
    Ok(Nodes([lat0, lon0, dlat, dlon], rows, cols, values))
}

/// A grid's nodes as a file holds them: the south-west node's latitude and longitude and the
/// spacing in latitude and longitude (degrees), rows, columns, and the values row by row from
/// the south (metres, NaN where there is no data).
struct Nodes([f64; 4], usize, usize, Vec<f32>);

/// Reads a GeoTIFF geoid grid (see the module's doc); errors say what is wrong with it.
fn read_tiff(bytes: &[u8]) -> std::result::Result<Nodes, String> {
    use tiff::decoder::{Decoder, DecodingResult};
    use tiff::tags::Tag;
    let e = |x: tiff::TiffError| format!("GeoTIFF: {x}");
    let mut d = Decoder::new(std::io::Cursor::new(bytes)).map_err(e)?;
    let (cols, rows) = d.dimensions().map_err(e)?;
    let samples = (d.find_tag_unsigned::<u16>(Tag::SamplesPerPixel))
        .map_err(e)?
        .unwrap_or(1);
    if samples != 1 {
        return Err(format!("GeoTIFF of {samples} bands: a geoid grid has one"));
    }
    let mut placed = |t: Tag, what: &str| {
        (d.get_tag_f64_vec(t))
            .map_err(|_| format!("GeoTIFF without a {what} tag: not a georeferenced grid"))
    };
    let scale = placed(Tag::ModelPixelScaleTag, "pixel scale")?;
    let tie = placed(Tag::ModelTiepointTag, "tie point")?;
    if scale.len() < 2 || tie.len() < 6 || !(scale[0] > 0.0 && scale[1] > 0.0) {
        return Err(format!(
            "GeoTIFF pixel scale {scale:?} and tie point {tie:?} place no grid"
        ));
    }
    // GTRasterTypeGeoKey (1025): 1 PixelIsArea (the default), 2 PixelIsPoint.
    let keys = d
        .get_tag_u16_vec(Tag::GeoKeyDirectoryTag)
        .unwrap_or_default();
    let point = (keys.get(4..).unwrap_or(&[]).chunks_exact(4))
        .any(|k| k[0] == 1025 && k[1] == 0 && k[3] == 2);
    let nodata = (d.get_tag_ascii_string(Tag::GdalNodata).ok())
        .and_then(|t| t.trim().trim_end_matches('\0').parse::<f64>().ok());
    let values: Vec<f64> = match d.read_image().map_err(e)? {
        DecodingResult::F32(v) => v.into_iter().map(f64::from).collect(),
        DecodingResult::F64(v) => v,
        _ => return Err("GeoTIFF of integers: a geoid grid holds floats".into()),
    };
    let (rows, cols) = (rows as usize, cols as usize);
    if rows == 0 || cols == 0 || values.len() != rows * cols {
        return Err(format!(
            "GeoTIFF of {rows} x {cols} pixels holds {} values",
            values.len()
        ));
    }
    let half = if point { 0.0 } else { 0.5 };
    let (dlon, dlat) = (scale[0], scale[1]);
    // Node (row r from the north, column c) lies (c - i + half) pixels east and (r - j + half)
    // pixels south of tie point (i, j).
    let lon0 = tie[3] + (half - tie[0]) * dlon;
    let north = tie[4] - (half - tie[1]) * dlat;
    let lat0 = north - (rows - 1) as f64 * dlat;
    if !(lat0 >= -90.0 - 1e-9 && north <= 90.0 + 1e-9) {
        return Err(format!(
            "GeoTIFF grid from {lat0} to {north} degrees of latitude: not geographic degrees"
        ));
    }
    let mut south_first = Vec::with_capacity(values.len());
    for r in (0..rows).rev() {
        south_first.extend(values[r * cols..(r + 1) * cols].iter().map(|&v| {
            if nodata == Some(v) || !v.is_finite() {
                f32::NAN
            } else {
                v as f32
            }
        }));
    }
    Ok(Nodes([lat0, lon0, dlat, dlon], rows, cols, south_first))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A GTX file of `rows` x `cols` nodes from `origin` with `spacing`, values by node.
    fn gtx(
        origin: [f64; 2],
        spacing: [f64; 2],
        rows: i32,
        cols: i32,
        v: impl Fn(i32, i32) -> f32,
    ) -> Vec<u8> {
        let mut b = Vec::new();
        for x in [origin[0], origin[1], spacing[0], spacing[1]] {
            b.extend_from_slice(&x.to_be_bytes());
        }
        b.extend_from_slice(&rows.to_be_bytes());
        b.extend_from_slice(&cols.to_be_bytes());
        for r in 0..rows {
            for c in 0..cols {
                b.extend_from_slice(&v(r, c).to_be_bytes());
            }
        }
        b
    }

    fn read(bytes: &[u8]) -> Result<GeoidGrid> {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("g.gtx");
        std::fs::write(&path, bytes).unwrap();
        GeoidGrid::read(&path, 5773)
    }

    /// Bilinear values by hand on a plane (exact anywhere inside) and on a saddle; the grid's
    /// edges inclusive, outside none; a node without data leaves its cells without a value.
    #[test]
    fn interpolates_inside_and_refuses_outside() {
        // A plane: u = 40 + 0.5 (lat - 45) + 0.25 (lon - 16), nodes every 0.25 degree.
        let g = read(&gtx([45.0, 16.0], [0.25, 0.25], 21, 25, |r, c| {
            (40.0 + 0.5 * 0.25 * f64::from(r) + 0.25 * 0.25 * f64::from(c)) as f32
        }))
        .unwrap();
        for (lat, lon) in [
            (47.4979, 19.0402),
            (45.0, 16.0),
            (50.0, 22.0),
            (45.1, 21.99),
        ] {
            let want = 40.0 + 0.5 * (lat - 45.0) + 0.25 * (lon - 16.0);
            let got = g.undulation_m(lat, lon).unwrap();
            assert!((got - want).abs() < 1e-5, "{lat} {lon}: {got} vs {want}");
        }
        for (lat, lon) in [
            (44.99, 17.0),
            (50.01, 17.0),
            (46.0, 15.99),
            (46.0, 22.01),
            (46.0, -170.0),
        ] {
            assert_eq!(g.undulation_m(lat, lon), None, "{lat} {lon}");
        }
        // A saddle in one cell: 0, 1 / 1, 0 gives 0.5 at the centre, 0.25 at (0.25, 0.5).
        let s = read(&gtx([0.0, 0.0], [1.0, 1.0], 2, 2, |r, c| {
            if r == c {
                0.0
            } else {
                1.0
            }
        }))
        .unwrap();
        assert!((s.undulation_m(0.5, 0.5).unwrap() - 0.5).abs() < 1e-12);
        assert!((s.undulation_m(0.25, 0.5).unwrap() - 0.5).abs() < 1e-12);
        assert!((s.undulation_m(0.25, 0.25).unwrap() - 0.375).abs() < 1e-12);
        let holed = read(&gtx([0.0, 0.0], [1.0, 1.0], 3, 3, |r, c| {
            if (r, c) == (1, 1) {
                NO_DATA
            } else {
                5.0
            }
        }))
        .unwrap();
        assert_eq!(holed.undulation_m(0.5, 0.5), None);
        assert_eq!(holed.undulation_m(0.5, 1.5), None);
        assert_eq!(holed.undulation_m(1.0, 0.0), None);
    }

    /// A global grid (origin at 0 E, 360 degrees of columns) wraps: west longitudes and the
    /// antimeridian interpolate between its last and first columns.
    #[test]
    fn a_global_grid_wraps() {
        let g = read(&gtx([-90.0, 0.0], [90.0, 90.0], 3, 4, |_, c| {
            (c * 10) as f32
        }))
        .unwrap();
        assert_eq!(g.undulation_m(0.0, 90.0), Some(10.0));
        assert_eq!(g.undulation_m(0.0, -90.0), Some(30.0));
        assert_eq!(g.undulation_m(0.0, -45.0), Some(15.0));
        assert_eq!(g.undulation_m(0.0, 315.0), Some(15.0));
    }

    /// Short files, a size that disagrees with the header and nonsense headers are errors
    /// naming the file and what is wrong.
    #[test]
    fn damaged_grids_are_named() {
        let good = gtx([45.0, 16.0], [0.25, 0.25], 3, 3, |_, _| 40.0);
        for bytes in [&good[..10], &good[..good.len() - 1]] {
            let e = read(bytes).unwrap_err().to_string();
            assert!(e.contains("g.gtx") && e.contains("bytes"), "{e}");
        }
        let e = read(&gtx([45.0, 16.0], [-0.25, 0.25], 3, 3, |_, _| 40.0)).unwrap_err();
        assert!(e.to_string().contains("not a GTX grid"), "{e}");
        let e = read(&gtx([95.0, 16.0], [0.25, 0.25], 3, 3, |_, _| 40.0)).unwrap_err();
        assert!(e.to_string().contains("not a GTX grid"), "{e}");
        // A TIFF of floats without GeoTIFF's tags, and one cut short.
        let mut tif = std::io::Cursor::new(Vec::new());
        tiff::encoder::TiffEncoder::new(&mut tif)
            .unwrap()
            .write_image::<tiff::encoder::colortype::Gray32Float>(2, 2, &[1.0, 2.0, 3.0, 4.0])
            .unwrap();
        let tif = tif.into_inner();
        let e = read(&tif).unwrap_err().to_string();
        assert!(
            e.contains("g.gtx") && e.contains("not a georeferenced grid"),
            "{e}"
        );
        let e = read(&tif[..20]).unwrap_err().to_string();
        assert!(e.contains("GeoTIFF"), "{e}");
    }
}
