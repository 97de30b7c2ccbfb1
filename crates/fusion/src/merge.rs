//! Several clouds of one site into one file (`lidarfuse merge`): the records of each input
//! are handed on as they are, moved onto the output's offsets (whole millimetres, so no
//! coordinate changes) and marked with the input's number as their point source ID; the
//! header lists the inputs in a record of its own ([`DRIVES_USER_ID`]). The inputs are
//! streamed one after another in batches, so memory is a batch and the writer's (for COPC its
//! spill on disk), whatever the number or size of the inputs.
//!
//! The inputs must be clouds lidarfuse wrote (point format 6 with its extra bytes, at 1 mm)
//! of one CRS; any other is refused before anything is written, naming the file and what
//! differs.

use std::path::{Path, PathBuf};

use serde::Serialize;

use crate::record::{EXTRA, RECORD_LEN, SCALE_M};
use crate::writer::{Encoded, LasOptions, LasWriter};
use crate::{Error, Result};

/// User id of the header record that lists the merged drives; its record id is
/// [`DRIVES_RECORD_ID`]. Its data is UTF-8 text, one line per drive: point source ID, points,
/// GUID and the file as given, separated by tabs.
pub const DRIVES_USER_ID: &str = "lidarfuse";

/// See [`DRIVES_USER_ID`].
pub const DRIVES_RECORD_ID: u16 = 1;

/// One input of a merge.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MergedDrive {
    /// The point source ID its points carry in the output, 1 for the first input.
    pub point_source_id: u16,
    /// The file as given.
    pub path: String,
    /// Its points.
    pub points: u64,
    /// Its header's GUID.
    pub guid: String,
}

/// What a merge wrote.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Merged {
    /// The CRS of every input and the output.
    pub crs: String,
    /// The inputs, in order.
    pub drives: Vec<MergedDrive>,
    /// Points written (the sum of the inputs').
    pub points: u64,
    /// Smallest x, y, z of the output, CRS metres.
    pub min_m: [f64; 3],
    /// Largest x, y, z of the output, CRS metres.
    pub max_m: [f64; 3],
}

/// An input's header, checked.
struct Input {
    path: PathBuf,
    crs: Option<String>,
    wkt: Vec<u8>,
    /// Offsets, whole metres (checked), of x, y, z.
    offset_m: [f64; 3],
    min_m: [f64; 3],
    max_m: [f64; 3],
    points: u64,
    guid: String,
}

/// Merges `inputs` into `output` (`.las`, `.laz` or `.copc.laz`; written under a temporary
/// name and renamed when complete). Refused: no input, more than 65 535, an output that is one
/// of the inputs, an input that is not a lidarfuse cloud or is of another CRS than the first.
///
/// ```no_run
/// use std::path::PathBuf;
/// let inputs = [PathBuf::from("monday.laz"), PathBuf::from("tuesday.laz")];
/// let m = lidarfuse_fusion::cloud::merge(&inputs, "site.copc.laz".as_ref()).unwrap();
/// println!("{} points of {} drives", m.points, m.drives.len());
/// ```
pub fn merge(inputs: &[PathBuf], output: &Path) -> Result<Merged> {
    let refuse = |message: String| Err(Error::Input { message });
    if inputs.is_empty() {
        return refuse("merge needs at least one cloud".into());
    }
    if inputs.len() > usize::from(u16::MAX) {
        return refuse(format!(
            "{} clouds: a point source ID counts 65 535 at most; merge them in groups",
            inputs.len()
        ));
    }
    let checked: Vec<Input> = inputs.iter().map(|p| input(p)).collect::<Result<_>>()?;
    one_crs(&checked)?;
    for (k, b) in checked.iter().enumerate() {
        if let Some(a) = checked[..k]
            .iter()
            .find(|a| a.guid == b.guid || same_file(&a.path, &b.path))
        {
            return refuse(format!(
                "{} and {} are one drive (GUID {}): give each drive once, or its points are in the merge twice",
                a.path.display(),
                b.path.display(),
                b.guid
            ));
        }
    }
    if let Some(same) = inputs.iter().find(|p| same_file(p, output)) {
        return refuse(format!(
            "{} is an input and the output: write the merge to a new file",
            same.display()
        ));
    }
    let drives: Vec<MergedDrive> = checked
        .iter()
        .zip(1u16..)
        .map(|(c, id)| MergedDrive {
            point_source_id: id,
            path: c.path.display().to_string(),
            points: c.points,
            guid: c.guid.clone(),
        })
        .collect();
    let opts = LasOptions {
        wkt: String::from_utf8_lossy(&checked[0].wkt)
            .trim_end_matches('\0')
            .to_string(),
        offset_m: middle(&checked),
        // Several routes: the file's own is unassigned (LAS 1.4 R15 table 3).
        file_source_id: 0,
        system_identifier: "lidarfuse merge".into(),
        intensity: Default::default(),
        vlrs: vec![drives_vlr(&drives)?],
    };
    let mut writer = LasWriter::create(output, &opts)?;
    let out_offset = writer.encoder().offset_m();
    for (c, d) in checked.iter().zip(&drives) {
        copy(c, d.point_source_id, out_offset, output, &mut writer)?;
    }
    let s = writer.finish()?;
    Ok(Merged {
        crs: checked[0].crs.clone().unwrap_or_default(),
        drives,
        points: s.points,
        min_m: s.min_m,
        max_m: s.max_m,
    })
}

/// Reads and checks the header of `path`.
fn input(path: &Path) -> Result<Input> {
    let unreadable = |e: String| Error::Input {
        message: format!("{}: {e}", path.display()),
    };
    let mut file = std::fs::File::open(path).map_err(|e| unreadable(e.to_string()))?;
    let raw = las::raw::Header::read_from(&mut file).map_err(|e| unreadable(e.to_string()))?;
    drop(file);
    let reader = crate::cloud_info::open(path)?;
    let h = reader.header();
    let refuse = |why: String| {
        Error::Input {
        message: format!(
            "{}: {why}: merge combines clouds lidarfuse wrote (point format 6 with the extra bytes {} at {} m)",
            path.display(),
            EXTRA.map(|f| f.name).join(", "),
            SCALE_M
        ),
    }
    };
    let format = h.point_format();
    let names = crate::cloud_info::extra_names(h);
    if format.to_u8().ok() != Some(6)
        || usize::from(format.len()) != RECORD_LEN
        || names != EXTRA.map(|f| f.name)
    {
        return Err(refuse(format!(
            "point format {} of {} bytes, extra bytes [{}]",
            format.to_u8().unwrap_or(u8::MAX),
            format.len(),
            names.join(", ")
        )));
    }
    let t = h.transforms();
    let (scale, offset_m) = (
        [t.x.scale, t.y.scale, t.z.scale],
        [t.x.offset, t.y.offset, t.z.offset],
    );
    if scale.iter().any(|&s| s != SCALE_M) || offset_m.iter().any(|o| o.fract() != 0.0) {
        return Err(refuse(format!(
            "scale {scale:?} m and offsets {offset_m:?} m"
        )));
    }
    let wkt = h
        .all_vlrs()
        .find(|v| v.user_id == "LASF_Projection" && v.record_id == 2112)
        .map(|v| v.data.clone())
        .ok_or_else(|| Error::Input {
            message: format!(
                "{}: no CRS (WKT) record: merge clouds of one CRS",
                path.display()
            ),
        })?;
    let b = h.bounds();
    Ok(Input {
        path: path.to_path_buf(),
        crs: crate::cloud_info::crs_name(h),
        wkt,
        offset_m,
        min_m: [b.min.x, b.min.y, b.min.z],
        max_m: [b.max.x, b.max.y, b.max.z],
        points: h.number_of_points(),
        guid: crate::cloud_info::guid_text(raw.guid),
    })
}

/// Refuses inputs of more than one CRS, naming each file and its CRS.
fn one_crs(inputs: &[Input]) -> Result<()> {
    let first = &inputs[0];
    if inputs.iter().all(|c| c.crs == first.crs) {
        return Ok(());
    }
    let list: Vec<String> = inputs
        .iter()
        .map(|c| {
            format!(
                "{} in {}",
                c.path.display(),
                c.crs.as_deref().unwrap_or("no CRS")
            )
        })
        .collect();
    Err(Error::Input {
        message: format!(
            "the clouds are of more than one CRS ({}): merge clouds of one CRS",
            list.join(", ")
        ),
    })
}

/// Whether `a` and `b` name one file (the output may not exist yet).
fn same_file(a: &Path, b: &Path) -> bool {
    match (a.canonicalize(), b.canonicalize()) {
        (Ok(a), Ok(b)) => a == b,
        _ => false,
    }
}

/// The output's offsets: the middle of the inputs' extent, whole metres.
fn middle(inputs: &[Input]) -> [f64; 3] {
    std::array::from_fn(|k| {
        let lo = inputs
            .iter()
            .map(|c| c.min_m[k])
            .fold(f64::INFINITY, f64::min);
        let hi = inputs
            .iter()
            .map(|c| c.max_m[k])
            .fold(f64::NEG_INFINITY, f64::max);
        ((lo + hi) / 2.0).round()
    })
}

/// The header record listing `drives` ([`DRIVES_USER_ID`]).
fn drives_vlr(drives: &[MergedDrive]) -> Result<las::Vlr> {
    let text: String = drives
        .iter()
        .map(|d| {
            format!(
                "{}\t{}\t{}\t{}\n",
                d.point_source_id, d.points, d.guid, d.path
            )
        })
        .collect();
    if text.len() > usize::from(u16::MAX) {
        return Err(Error::Input {
            message: format!(
                "the list of {} drives is {} bytes, over the 65 535 of a header record: merge fewer at once",
                drives.len(),
                text.len()
            ),
        });
    }
    Ok(las::Vlr {
        user_id: DRIVES_USER_ID.into(),
        record_id: DRIVES_RECORD_ID,
        description: "drives: id, points, GUID, file".into(),
        data: text.into_bytes(),
    })
}

/// Hands every record of `c` to `writer`, moved from its offsets onto `out_offset` (whole
/// metres both, so by whole millimetre steps) and marked `source_id`.
fn copy(
    c: &Input,
    source_id: u16,
    out_offset: [f64; 3],
    output: &Path,
    writer: &mut LasWriter,
) -> Result<()> {
    let shift: [i64; 3] =
        std::array::from_fn(|k| ((c.offset_m[k] - out_offset[k]) / SCALE_M).round() as i64);
    let mut reader = crate::cloud_info::open(&c.path)?;
    let mut failed = None;
    crate::cloud_info::each_batch(&c.path, &mut reader, |pd| {
        if failed.is_some() {
            return;
        }
        let mut bytes = pd.raw_bytes().to_vec();
        for rec in bytes.chunks_exact_mut(RECORD_LEN) {
            for (k, at) in [0usize, 4, 8].into_iter().enumerate() {
                let v = i64::from(i32::from_le_bytes([
                    rec[at],
                    rec[at + 1],
                    rec[at + 2],
                    rec[at + 3],
                ])) + shift[k];
                let Ok(v) = i32::try_from(v) else {
                    failed = Some(Error::Output {
                        path: output.to_path_buf(),
                        message: format!(
                            "{} lies over 2147 km from the other clouds: out of reach of one file's offsets at 1 mm",
                            c.path.display()
                        ),
                    });
                    return;
                };
                rec[at..at + 4].copy_from_slice(&v.to_le_bytes());
            }
            rec[20..22].copy_from_slice(&source_id.to_le_bytes());
        }
        if let Err(e) = writer.write_encoded(Encoded::from_records(bytes)) {
            failed = Some(e);
        }
    })?;
    failed.map_or(Ok(()), Err)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::writer::OutPoint;
    use timebase::GpsTime;

    /// A cloud of `n` points around `at_m` (CRS metres) in `wkt`, written by the writer.
    fn cloud(path: &Path, wkt: &str, at_m: [f64; 3], n: u32) {
        let opts = LasOptions {
            wkt: wkt.into(),
            offset_m: at_m,
            file_source_id: 1,
            system_identifier: "test".into(),
            intensity: Default::default(),
            vlrs: Vec::new(),
        };
        let mut w = LasWriter::create(path, &opts).unwrap();
        for i in 0..n {
            let f = f64::from(i);
            w.write(&OutPoint {
                xyz_m: [
                    at_m[0] + f * 0.013,
                    at_m[1] - f * 0.007,
                    at_m[2] + (f * 0.1).sin(),
                ],
                time: GpsTime::from_seconds(1_300_000_000).add_nanos(i64::from(i) * 1_000_000),
                intensity: (i % 256) as u8,
                return_number: 1,
                number_of_returns: 1,
                laser_id: (i % 16) as u8,
                sweep: u64::from(i / 100),
                classification: if i % 3 == 0 { 2 } else { 1 },
                ..Default::default()
            })
            .unwrap();
        }
        w.finish().unwrap();
    }

    const UTM34: &str = "PROJCS[\"WGS 84 / UTM zone 34N\",GEOGCS[\"WGS 84\",DATUM[\"WGS_1984\",SPHEROID[\"WGS 84\",6378137,298.257223563]],PRIMEM[\"Greenwich\",0],UNIT[\"degree\",0.0174532925199433]],PROJECTION[\"Transverse_Mercator\"],PARAMETER[\"latitude_of_origin\",0],PARAMETER[\"central_meridian\",21],PARAMETER[\"scale_factor\",0.9996],PARAMETER[\"false_easting\",500000],PARAMETER[\"false_northing\",0],UNIT[\"metre\",1],AUTHORITY[\"EPSG\",\"32634\"]]";

    /// Every point of each input is in the output, to the millimetre and with all its other
    /// fields, marked with its input's number; the header lists the inputs.
    #[test]
    fn every_point_keeps_its_place_and_says_its_drive() {
        let dir = tempfile::tempdir().unwrap();
        let (a, b, out) = (
            dir.path().join("a.las"),
            dir.path().join("b.laz"),
            dir.path().join("ab.laz"),
        );
        cloud(&a, UTM34, [352_400.0, 5_262_400.0, 120.0], 5000);
        cloud(&b, UTM34, [352_731.0, 5_262_158.0, 95.0], 3000);
        let m = merge(&[a.clone(), b.clone()], &out).unwrap();
        assert_eq!(m.points, 8000);
        assert_eq!(
            m.drives.iter().map(|d| d.points).collect::<Vec<_>>(),
            [5000, 3000]
        );
        let all = las::Reader::from_path(&out).unwrap().read_all().unwrap();
        let mut reader = las::Reader::from_path(&out).unwrap();
        let header = reader.header().clone();
        let list = header
            .all_vlrs()
            .find(|v| v.user_id == DRIVES_USER_ID && v.record_id == DRIVES_RECORD_ID)
            .map(|v| String::from_utf8(v.data.clone()).unwrap())
            .unwrap();
        let lines: Vec<&str> = list.lines().collect();
        assert!(
            lines[0].starts_with("1\t5000\t") && lines[0].ends_with(&*a.display().to_string()),
            "{list}"
        );
        assert!(
            lines[1].starts_with("2\t3000\t") && lines[1].ends_with(&*b.display().to_string()),
            "{list}"
        );
        let got: Vec<las::Point> = all.points().map(|p| p.unwrap()).collect();
        let mut at = 0;
        for (input, id) in [(&a, 1u16), (&b, 2)] {
            let want = las::Reader::from_path(input).unwrap().read_all().unwrap();
            for w in want.points() {
                let mut w = w.unwrap();
                let g = &got[at];
                at += 1;
                assert_eq!(g.point_source_id, id);
                for (x, y) in [(g.x, w.x), (g.y, w.y), (g.z, w.z)] {
                    assert!((x - y).abs() < 1e-6, "{x} against {y}");
                }
                w.point_source_id = id;
                w.x = g.x;
                w.y = g.y;
                w.z = g.z;
                assert_eq!(*g, w);
            }
        }
        assert_eq!(at, got.len());
        drop(reader.read_all());
    }

    /// A cloud of another CRS is refused naming every file and its CRS, and nothing is written.
    #[test]
    fn another_crs_is_refused_naming_both() {
        let dir = tempfile::tempdir().unwrap();
        let (a, b, out) = (
            dir.path().join("a.las"),
            dir.path().join("b.las"),
            dir.path().join("ab.las"),
        );
        cloud(&a, UTM34, [352_400.0, 5_262_400.0, 120.0], 10);
        cloud(&b, "LOCAL_CS[\"lidarfuse sensor frame\"]", [0.0; 3], 10);
        let e = merge(&[a, b], &out).unwrap_err().to_string();
        assert!(
            e.contains("a.las in WGS 84 / UTM zone 34N") || e.contains("a.las in EPSG:32634"),
            "{e}"
        );
        assert!(
            e.contains("b.las in LOCAL_CS \"lidarfuse sensor frame\""),
            "{e}"
        );
        assert!(!out.exists());
    }

    /// What is no lidarfuse cloud, an output that is an input, and one drive given twice (as
    /// the same file or a copy) are refused.
    #[test]
    fn foreign_layouts_and_overwriting_an_input_are_refused() {
        let dir = tempfile::tempdir().unwrap();
        let a = dir.path().join("a.las");
        cloud(&a, UTM34, [352_400.0, 5_262_400.0, 120.0], 10);
        let e = merge(std::slice::from_ref(&a), &a).unwrap_err().to_string();
        assert!(e.contains("is an input and the output"), "{e}");
        let copy = dir.path().join("copy.las");
        std::fs::copy(&a, &copy).unwrap();
        for twice in [[a.clone(), a.clone()], [a.clone(), copy]] {
            let e = merge(&twice, &dir.path().join("o.las"))
                .unwrap_err()
                .to_string();
            assert!(
                e.contains("are one drive") && e.contains("a.las and "),
                "{e}"
            );
        }
        assert!(!dir.path().join("o.las").exists());
        let foreign = dir.path().join("f.las");
        let mut w = las::Writer::from_path(&foreign, las::Header::default()).unwrap();
        w.write_point(las::Point::default()).unwrap();
        w.close().unwrap();
        let e = merge(&[foreign], &dir.path().join("o.las"))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("f.las: point format 0") && e.contains("lidarfuse wrote"),
            "{e}"
        );
        assert!(merge(&[], &dir.path().join("o.las")).is_err());
    }
}
