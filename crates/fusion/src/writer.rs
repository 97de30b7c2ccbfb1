//! The LAS 1.4 writer: point format 6, written under a temporary name and renamed on
//! [`LasWriter::finish`]; compressed (LAZ, in parallel) when the name ends in `.laz`.
//!
//! Fields (ASPRS LAS 1.4 R15): x, y, z at scale 0.001 m with offsets near the data; GPS time as
//! adjusted standard GPS time (GPS seconds minus 1e9, global encoding bit 0) ; intensity (the
//! VLP-16's 0..255 reflectivity, unscaled); return number and number of returns; user data = the
//! laser id; scan angle = the laser's vertical angle in degrees (a spinning sensor has no
//! across-track scan angle; this is what users filter rings by); point source id and file
//! source id as the caller sets them; the CRS as an OGC WKT record (global encoding bit 4).

use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};

use timebase::GpsTime;

use crate::{Error, Result};

/// LAS coordinate resolution, metres.
pub const SCALE_M: f64 = 0.001;

/// One point as it goes into the file.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct OutPoint {
    /// Position in the file's CRS, metres.
    pub xyz_m: [f64; 3],
    /// Firing time.
    pub time: GpsTime,
    /// Reflectivity 0..255.
    pub intensity: u8,
    /// Return number, 1-based.
    pub return_number: u8,
    /// Returns of its firing.
    pub number_of_returns: u8,
    /// Laser id (stored as user data).
    pub laser_id: u8,
    /// The laser's vertical angle, degrees (stored as the scan angle).
    pub scan_angle_deg: f32,
    /// Point source id (the frame or strip the caller chose).
    pub point_source_id: u16,
}

/// What a file gets besides its points.
#[derive(Clone, Debug, PartialEq)]
pub struct LasOptions {
    /// OGC WKT1 of the coordinate system.
    pub wkt: String,
    /// Offsets, metres: a point near the data (rounded to whole metres).
    pub offset_m: [f64; 3],
    /// File source id (the route number for mobile systems).
    pub file_source_id: u16,
    /// System identifier (32 bytes at most).
    pub system_identifier: String,
}

/// What was written.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LasSummary {
    /// Points written.
    pub points: u64,
    /// Smallest x, y, z, metres.
    pub min_m: [f64; 3],
    /// Largest x, y, z, metres.
    pub max_m: [f64; 3],
}

/// A LAS/LAZ file being written.
pub struct LasWriter {
    target: PathBuf,
    tmp: PathBuf,
    writer: Option<las::Writer<BufWriter<File>>>,
    summary: LasSummary,
}

impl LasWriter {
    /// Starts `path` (`.laz` for compressed output) under a temporary name beside it.
    ///
    /// ```
    /// use fusion::writer::{LasOptions, LasWriter, OutPoint};
    /// let path = std::env::temp_dir().join("fusion-doc.las");
    /// let opts = LasOptions { wkt: "LOCAL_CS[\"sensor\"]".into(), offset_m: [0.0; 3], file_source_id: 1, system_identifier: "doc".into() };
    /// let mut w = LasWriter::create(&path, &opts).unwrap();
    /// w.write(&OutPoint { xyz_m: [1.0, 2.0, 3.0], return_number: 1, number_of_returns: 1, ..Default::default() }).unwrap();
    /// let s = w.finish().unwrap();
    /// assert_eq!((s.points, s.max_m), (1, [1.0, 2.0, 3.0]));
    /// ```
    pub fn create(path: &Path, opts: &LasOptions) -> Result<LasWriter> {
        let err = |m: String| Error::Output {
            path: path.to_path_buf(),
            message: m,
        };
        let compress = path
            .extension()
            .and_then(|e| e.to_str())
            .is_some_and(|e| e.eq_ignore_ascii_case("laz"));
        let mut name = path
            .file_name()
            .map(|n| n.to_os_string())
            .unwrap_or_default();
        name.push(".tmp");
        let tmp = path.with_file_name(name);
        let mut b = las::Builder::from((1, 4));
        b.point_format = las::point::Format::new(6).map_err(|e| err(e.to_string()))?;
        b.point_format.is_compressed = compress;
        b.gps_time_type = las::GpsTimeType::Standard;
        b.file_source_id = opts.file_source_id;
        b.system_identifier = opts.system_identifier.chars().take(32).collect();
        b.generating_software = format!("lidarfuse {}", env!("CARGO_PKG_VERSION"));
        let t = |o: f64| las::Transform {
            scale: SCALE_M,
            offset: o.round(),
        };
        b.transforms = las::Vector {
            x: t(opts.offset_m[0]),
            y: t(opts.offset_m[1]),
            z: t(opts.offset_m[2]),
        };
        let mut header = b.into_header().map_err(|e| err(e.to_string()))?;
        header
            .set_wkt_crs(opts.wkt.clone().into_bytes())
            .map_err(|e| err(e.to_string()))?;
        let file = File::create(&tmp).map_err(|e| err(e.to_string()))?;
        let writer = las::Writer::new(BufWriter::new(file), header).map_err(|e| {
            let _ = std::fs::remove_file(&tmp);
            err(e.to_string())
        })?;
        Ok(LasWriter {
            target: path.to_path_buf(),
            tmp,
            writer: Some(writer),
            summary: LasSummary {
                points: 0,
                min_m: [f64::INFINITY; 3],
                max_m: [f64::NEG_INFINITY; 3],
            },
        })
    }

    /// Appends one point.
    pub fn write(&mut self, p: &OutPoint) -> Result<()> {
        let Some(w) = self.writer.as_mut() else {
            return Ok(());
        };
        let point = las::Point {
            x: p.xyz_m[0],
            y: p.xyz_m[1],
            z: p.xyz_m[2],
            intensity: u16::from(p.intensity),
            return_number: p.return_number,
            number_of_returns: p.number_of_returns,
            user_data: p.laser_id,
            scan_angle: p.scan_angle_deg,
            point_source_id: p.point_source_id,
            gps_time: Some(p.time.adjusted_standard_s()),
            ..Default::default()
        };
        w.write_point(point).map_err(|e| Error::Output {
            path: self.target.clone(),
            message: e.to_string(),
        })?;
        let s = &mut self.summary;
        s.points += 1;
        for i in 0..3 {
            s.min_m[i] = s.min_m[i].min(p.xyz_m[i]);
            s.max_m[i] = s.max_m[i].max(p.xyz_m[i]);
        }
        Ok(())
    }

    /// Completes the header (counts and bounds), closes the file and gives it its name.
    pub fn finish(mut self) -> Result<LasSummary> {
        let err = |m: String| Error::Output {
            path: self.target.clone(),
            message: m,
        };
        if let Some(mut w) = self.writer.take() {
            w.close().map_err(|e| err(e.to_string()))?;
        }
        std::fs::rename(&self.tmp, &self.target).map_err(|e| err(e.to_string()))?;
        if self.summary.points == 0 {
            self.summary.min_m = [0.0; 3];
            self.summary.max_m = [0.0; 3];
        }
        Ok(self.summary)
    }
}

impl Drop for LasWriter {
    /// An unfinished file is removed, never left under either name.
    fn drop(&mut self) {
        if self.writer.take().is_some() {
            let _ = std::fs::remove_file(&self.tmp);
        }
    }
}
