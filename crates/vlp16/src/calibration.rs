//! Per-laser calibration: factory tables from the manuals, or a VeloView XML file.
//!
//! Angles are stored in radians, offsets in metres. VeloView XML files (`VLP-16.xml`,
//! `HDL-32.xml`, as shipped beside the real captures) give angles in degrees and distances in
//! centimetres; `rotCorrection` is subtracted from the encoder azimuth there, so it is stored
//! negated as [`LaserCalibration::azimuth_offset_rad`].

use std::path::Path;

use crate::error::{Error, Result};
use crate::Model;

/// Geometry of one laser.
#[derive(Clone, Copy, Debug, PartialEq, Default, serde::Serialize)]
pub struct LaserCalibration {
    /// Elevation of the beam above the sensor's horizontal plane, radians.
    pub vertical_rad: f64,
    /// Added to the encoder azimuth for this laser, radians (clockwise seen from above).
    pub azimuth_offset_rad: f64,
    /// Offset of the beam origin along the sensor's z axis, metres.
    pub vertical_offset_m: f64,
    /// Offset of the beam origin perpendicular to the beam in the horizontal plane, metres.
    pub horizontal_offset_m: f64,
    /// Added to every measured distance, metres.
    pub distance_offset_m: f64,
}

/// The calibration of a whole sensor.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Calibration {
    /// The model whose channel layout and timing apply.
    pub model: Model,
    /// Metres per distance count on the wire.
    pub distance_unit_m: f64,
    /// One entry per laser id.
    pub lasers: Vec<LaserCalibration>,
}

/// Largest difference between a laser's calibrated vertical angle and the model's table that
/// is taken as a calibration of this model, degrees.
const MAX_VERTICAL_DEVIATION_DEG: f64 = 1.0;

impl Calibration {
    /// The manual's factory table for `model`.
    ///
    /// ```
    /// let c = lidarfuse_vlp16::Calibration::factory(lidarfuse_vlp16::Model::Vlp16);
    /// assert_eq!(c.lasers.len(), 16);
    /// assert!((c.lasers[0].vertical_rad.to_degrees() + 15.0).abs() < 1e-12);
    /// assert!((c.lasers[0].vertical_offset_m - 0.0112).abs() < 1e-12);
    /// ```
    pub fn factory(model: Model) -> Self {
        let lasers = (0..model.lasers())
            .map(|l| LaserCalibration {
                vertical_rad: model.vertical_deg()[l].to_radians(),
                azimuth_offset_rad: model.azimuth_offset_deg(l).to_radians(),
                vertical_offset_m: model.vertical_offset_mm(l) * 1e-3,
                horizontal_offset_m: 0.0,
                distance_offset_m: 0.0,
            })
            .collect();
        Calibration {
            model,
            distance_unit_m: model.distance_unit_m(),
            lasers,
        }
    }

    /// Reads a VeloView XML calibration file for `model` (the file may list more lasers than the
    /// model has; the first `model.lasers()` are used).
    pub fn from_veloview_xml(model: Model, path: &Path) -> Result<Self> {
        // VeloView's files are tens of kB; `/dev/zero` given by mistake grew without end.
        const LIMIT_BYTES: u64 = 16 << 20;
        let io = |source| Error::Io {
            path: path.to_path_buf(),
            source,
        };
        let mut text = String::new();
        use std::io::Read;
        std::fs::File::open(path)
            .map_err(io)?
            .take(LIMIT_BYTES + 1)
            .read_to_string(&mut text)
            .map_err(io)?;
        if text.len() as u64 > LIMIT_BYTES {
            return Err(Error::Calibration {
                path: path.to_path_buf(),
                reason: "larger than 16 MB; not a calibration file".into(),
            });
        }
        Self::from_veloview_xml_str(model, &text).map_err(|reason| Error::Calibration {
            path: path.to_path_buf(),
            reason,
        })
    }

    /// Parses VeloView XML text; see [`Calibration::from_veloview_xml`]. A laser's vertical
    /// angle more than 1 degree from the model's table is refused as a file for another
    /// model.
    ///
    /// ```
    /// let xml = r#"<boost_serialization><DB><distLSB_>0.2</distLSB_><points_>
    ///   <item><px><id_>0</id_><rotCorrection_>-1.5</rotCorrection_><vertCorrection_>-15</vertCorrection_>
    ///   <distCorrection_>1.0</distCorrection_><vertOffsetCorrection_>1.12</vertOffsetCorrection_>
    ///   <horizOffsetCorrection_>0</horizOffsetCorrection_></px></item>
    /// </points_></DB></boost_serialization>"#;
    /// let c = lidarfuse_vlp16::Calibration::from_veloview_xml_str(lidarfuse_vlp16::Model::Vlp16, xml).unwrap();
    /// assert!((c.lasers[0].azimuth_offset_rad - 1.5f64.to_radians()).abs() < 1e-12);
    /// assert!((c.lasers[0].distance_offset_m - 0.01).abs() < 1e-12);
    /// // Lasers the file does not list keep their factory values.
    /// assert!((c.lasers[1].vertical_rad.to_degrees() - 1.0).abs() < 1e-12);
    /// ```
    pub fn from_veloview_xml_str(model: Model, text: &str) -> std::result::Result<Self, String> {
        let opts = roxmltree::ParsingOptions {
            allow_dtd: true,
            ..roxmltree::ParsingOptions::default()
        };
        let doc = roxmltree::Document::parse_with_options(text, opts)
            .map_err(|e| format!("not XML: {e}"))?;
        let mut cal = Calibration::factory(model);
        let num = |node: roxmltree::Node<'_, '_>,
                   tag: &str|
         -> std::result::Result<Option<f64>, String> {
            match node.children().find(|n| n.has_tag_name(tag)) {
                None => Ok(None),
                Some(n) => {
                    let t = n.text().unwrap_or("").trim();
                    t.parse::<f64>().map(Some).map_err(|_| {
                        format!(
                            "<{tag}> is '{t}', not a number (line {})",
                            doc.text_pos_at(n.range().start).row
                        )
                    })
                }
            }
        };
        if let Some(lsb) = doc.descendants().find(|n| n.has_tag_name("distLSB_")) {
            let t = lsb.text().unwrap_or("").trim();
            let cm: f64 = t
                .parse()
                .map_err(|_| format!("<distLSB_> is '{t}', not a number"))?;
            if !(cm > 0.0 && cm < 10.0) {
                return Err(format!(
                    "<distLSB_> {cm} cm is not a plausible distance unit"
                ));
            }
            cal.distance_unit_m = cm * 1e-2;
        }
        let mut seen = 0;
        for px in doc.descendants().filter(|n| n.has_tag_name("px")) {
            let Some(id) = num(px, "id_")? else {
                return Err("a <px> entry has no <id_>".into());
            };
            if id < 0.0 || id.fract() != 0.0 {
                return Err(format!("laser id {id} is not a whole number"));
            }
            let Some(laser) = cal.lasers.get_mut(id as usize) else {
                continue;
            };
            seen += 1;
            if let Some(v) = num(px, "vertCorrection_")? {
                // A unit's calibration moves a laser by tenths of a degree from the model's
                // table; a whole degree is another model's table (an HDL-32E file on a VLP-16
                // gave an RMSE of 5.5 m instead of 0.27 m).
                let factory_deg = laser.vertical_rad.to_degrees();
                if (v - factory_deg).abs() > MAX_VERTICAL_DEVIATION_DEG {
                    return Err(format!(
                        "laser {id}'s vertical angle is {v} degrees where a {model}'s is {factory_deg:.2}: a calibration for another sensor model?"
                    ));
                }
                laser.vertical_rad = v.to_radians();
            }
            if let Some(v) = num(px, "rotCorrection_")? {
                laser.azimuth_offset_rad = (-v).to_radians();
            }
            if let Some(v) = num(px, "distCorrection_")? {
                laser.distance_offset_m = v * 1e-2;
            }
            if let Some(v) = num(px, "vertOffsetCorrection_")? {
                laser.vertical_offset_m = v * 1e-2;
            }
            if let Some(v) = num(px, "horizOffsetCorrection_")? {
                laser.horizontal_offset_m = v * 1e-2;
            }
        }
        if seen == 0 {
            return Err("no <px> laser entries found".into());
        }
        Ok(cal)
    }
}
