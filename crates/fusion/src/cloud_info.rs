//! What a LAS/LAZ file holds, read back as `lasinfo` or `pdal info` tell it: the header, the
//! VLRs, the CRS, and one streaming pass over the points (their extent checked against the
//! header's bounds and counts, counts per class and return, GPS time span, intensity range).
//! It reads any LAS 1.0-1.4 file the `las` crate reads, ours or anyone's. A COPC file is read
//! node by node through its hierarchy instead, which also checks every point against its
//! node's cube (what a COPC validator checks).

use std::collections::BTreeMap;
use std::path::Path;

use rayon::prelude::*;
use serde::Serialize;

use crate::{Error, Result};

/// Points decoded per batch: memory stays flat whatever the file's size.
const BATCH: u64 = 262_144;

/// A cloud read back.
#[derive(Clone, Debug, Serialize)]
pub struct CloudInfo {
    /// The file.
    pub path: String,
    /// LAS version, `1.4`.
    pub version: String,
    /// Point data record format, 0..10.
    pub point_format: u8,
    /// Whether the points are LAZ compressed.
    pub compressed: bool,
    /// Bytes of one record.
    pub record_len: u16,
    /// Extra bytes fields by name, in record order (the Extra Bytes VLR's).
    pub extra_bytes: Vec<String>,
    /// The header's system identifier and generating software.
    pub system_identifier: String,
    /// See `system_identifier`.
    pub generating_software: String,
    /// The creation day, `YYYY-MM-DD`, if set.
    pub created: Option<String>,
    /// Project GUID.
    pub guid: String,
    /// File source id.
    pub file_source_id: u16,
    /// GPS time type: `week` (seconds of the GPS week) or `standard` (adjusted standard GPS
    /// time, GPS seconds minus 1e9).
    pub gps_time_type: String,
    /// The header's point count.
    pub header_points: u64,
    /// The header's legacy (32-bit) point count and counts by return 1..5, as stored.
    pub legacy_counts: [u32; 6],
    /// Scale, metres per step, and offset, metres, of x, y, z.
    pub scale: [f64; 3],
    /// See `scale`.
    pub offset: [f64; 3],
    /// The header's bounds, CRS units.
    pub header_min: [f64; 3],
    /// See `header_min`.
    pub header_max: [f64; 3],
    /// The VLRs and EVLRs: user id, record id, description, bytes.
    pub vlrs: Vec<(String, u16, String, usize)>,
    /// The CRS by name where lidarfuse knows it, else the WKT's first words; `None` without a
    /// CRS record.
    pub crs: Option<String>,
    /// The points read.
    pub points: u64,
    /// Their extent, CRS units (zero when there are none).
    pub min: [f64; 3],
    /// See `min`.
    pub max: [f64; 3],
    /// Points per ASPRS class.
    pub by_class: BTreeMap<u8, u64>,
    /// Points per return number.
    pub by_return: BTreeMap<u8, u64>,
    /// Earliest and latest GPS time as stored, seconds (of the time type above).
    pub gps_time_s: Option<[f64; 2]>,
    /// Earliest and latest point as UTC (for standard GPS time).
    pub utc: Option<[String; 2]>,
    /// Smallest and largest intensity.
    pub intensity: Option<[u16; 2]>,
    /// The octree of a COPC file.
    pub copc: Option<CopcInfo>,
    /// What does not hold together: counts or bounds that disagree with the points, legacy
    /// counts where LAS 1.4 wants zero, a COPC point outside its node. Empty for a conformant
    /// file.
    pub problems: Vec<String>,
}

/// The octree of a COPC file (copc.io 1.0): its info VLR and hierarchy.
#[derive(Clone, Debug, Serialize)]
pub struct CopcInfo {
    /// Centre of the root cube, CRS units.
    pub center: [f64; 3],
    /// Half its side, CRS units.
    pub halfsize: f64,
    /// The root level's point spacing, CRS units (halved at each level).
    pub spacing: f64,
    /// Nodes in the hierarchy.
    pub nodes: usize,
    /// Points the hierarchy gives at each level, root first.
    pub points_by_level: Vec<u64>,
    /// Point coordinates that lie outside their node's cube (beyond half a scale step).
    pub outside_nodes: u64,
    /// Nodes whose chunk (offset and bytes) leaves the point data or runs into the next one.
    pub bad_chunks: u64,
    /// Whether the info VLR is the first VLR, as COPC requires (at byte 375).
    pub info_first: bool,
}

/// Reads `path`'s header and VLRs and streams its points once.
///
/// ```no_run
/// let info = lidarfuse_fusion::cloud::read("cloud.laz".as_ref()).unwrap();
/// assert!(info.problems.is_empty(), "{:?}", info.problems);
/// println!("{} points of classes {:?}", info.points, info.by_class);
/// ```
pub fn read(path: &Path) -> Result<CloudInfo> {
    let err = |m: String| Error::Input {
        message: format!("{}: {m}", path.display()),
    };
    let mut file = std::fs::File::open(path).map_err(|e| err(e.to_string()))?;
    let raw = las::raw::Header::read_from(&mut file).map_err(|e| err(e.to_string()))?;
    drop(file);
    let mut reader = open(path)?;
    let h = reader.header().clone();
    let t = h.transforms();
    let b = h.bounds();
    let mut info = CloudInfo {
        path: path.display().to_string(),
        version: format!("{}.{}", h.version().major, h.version().minor),
        point_format: h.point_format().to_u8().unwrap_or(u8::MAX),
        compressed: h.point_format().is_compressed,
        record_len: h.point_format().len(),
        extra_bytes: extra_names(&h),
        system_identifier: h.system_identifier().to_string(),
        generating_software: h.generating_software().to_string(),
        created: h.date().map(|d| d.to_string()),
        guid: guid_text(raw.guid),
        file_source_id: h.file_source_id(),
        gps_time_type: match h.gps_time_type() {
            las::GpsTimeType::Week => "week".into(),
            las::GpsTimeType::Standard => "standard".into(),
        },
        header_points: h.number_of_points(),
        legacy_counts: {
            let r = raw.number_of_points_by_return;
            [raw.number_of_point_records, r[0], r[1], r[2], r[3], r[4]]
        },
        scale: [t.x.scale, t.y.scale, t.z.scale],
        offset: [t.x.offset, t.y.offset, t.z.offset],
        header_min: [b.min.x, b.min.y, b.min.z],
        header_max: [b.max.x, b.max.y, b.max.z],
        vlrs: h
            .all_vlrs()
            .map(|v| {
                (
                    v.user_id.clone(),
                    v.record_id,
                    v.description.clone(),
                    v.data.len(),
                )
            })
            .collect(),
        crs: crs_name(&h),
        points: 0,
        min: [f64::INFINITY; 3],
        max: [f64::NEG_INFINITY; 3],
        by_class: BTreeMap::new(),
        by_return: BTreeMap::new(),
        gps_time_s: None,
        utc: None,
        intensity: None,
        copc: None,
        problems: Vec::new(),
    };
    let mut time = [f64::INFINITY, f64::NEG_INFINITY];
    let mut intensity = [u16::MAX, 0];
    let mut add = |pd: &las::PointData| {
        info.points += pd.len() as u64;
        for (axis, values) in axes(pd).iter().enumerate() {
            for &v in values {
                info.min[axis] = info.min[axis].min(v);
                info.max[axis] = info.max[axis].max(v);
            }
        }
        for c in pd.classification() {
            *info.by_class.entry(c).or_default() += 1;
        }
        for r in pd.return_number() {
            *info.by_return.entry(r).or_default() += 1;
        }
        for i in pd.intensity() {
            intensity = [intensity[0].min(i), intensity[1].max(i)];
        }
        if let Some(ts) = pd.gps_time() {
            for t in ts {
                time = [time[0].min(t), time[1].max(t)];
            }
        }
    };
    let copc = match h.copc_info_vlr() {
        Some(_) => Some(each_node(path, &h, &raw, &mut add)?),
        None => {
            each_batch(path, &mut reader, add)?;
            None
        }
    };
    info.copc = copc;
    if info.points == 0 {
        info.min = [0.0; 3];
        info.max = [0.0; 3];
    } else {
        info.intensity = Some(intensity);
        if time[0] <= time[1] {
            info.gps_time_s = Some(time);
            if info.gps_time_type == "standard" {
                let utc = |s: f64| {
                    let gps = timebase::GpsTime::from_nanos(((s + 1e9) * 1e9).round() as i64);
                    gps.to_utc().to_string()
                };
                info.utc = Some([utc(time[0]), utc(time[1])]);
            }
        }
    }
    info.problems = problems(&info, &h);
    Ok(info)
}

/// Hands a COPC file's points to `f` a node at a time, checking each against its node's cube.
fn each_node(
    path: &Path,
    h: &las::Header,
    raw: &las::raw::Header,
    mut f: impl FnMut(&las::PointData),
) -> Result<CopcInfo> {
    let err = |m: String| Error::Input {
        message: format!("{}: {m}", path.display()),
    };
    let r = las::CopcReader::from_path(path).map_err(|e| err(e.to_string()))?;
    let cube = h
        .copc_info_vlr()
        .ok_or_else(|| err("no COPC info VLR".into()))?;
    let mut entries: Vec<las::copc::Entry> = r.hierarchy_entries().collect();
    entries.sort_by_key(|e| e.offset);
    let t = h.transforms();
    let half = [t.x.scale / 2.0, t.y.scale / 2.0, t.z.scale / 2.0];
    let mut out = CopcInfo {
        center: [cube.center_x, cube.center_y, cube.center_z],
        halfsize: cube.halfsize,
        spacing: cube.spacing,
        nodes: entries.len(),
        points_by_level: Vec::new(),
        outside_nodes: 0,
        bad_chunks: 0,
        info_first: h.vlrs().first().is_some_and(|v| v.is_copc_info()),
    };
    let with_points: Vec<las::copc::Entry> =
        entries.into_iter().filter(|e| e.point_count > 0).collect();
    // Chunks follow the chunk table's offset and end before the EVLRs (the hierarchy's).
    let points_start = u64::from(raw.offset_to_point_data) + 8;
    let points_end = raw.evlr.map_or(u64::MAX, |e| e.start_of_first_evlr);
    for (i, e) in with_points.iter().enumerate() {
        let end = e
            .offset
            .saturating_add(u64::try_from(e.byte_size).unwrap_or(u64::MAX));
        let next = with_points.get(i + 1).map_or(points_end, |n| n.offset);
        if e.byte_size <= 0 || e.offset < points_start || end > next {
            out.bad_chunks += 1;
        }
    }
    for e in &with_points {
        let level = usize::try_from(e.key.l).unwrap_or(0);
        if out.points_by_level.len() <= level {
            out.points_by_level.resize(level + 1, 0);
        }
        out.points_by_level[level] += e.point_count as u64;
    }
    // Nodes decoded in parallel a batch at a time (each thread its own reader), handed to `f`
    // in file order.
    let mut at = 0;
    while at < with_points.len() {
        let mut end = at;
        let mut points = 0u64;
        while end < with_points.len() && (end == at || points < BATCH * 8) {
            points += with_points[end].point_count as u64;
            end += 1;
        }
        let decoded: Vec<std::result::Result<(las::PointData, u64), String>> = with_points[at..end]
            .par_iter()
            .map_init(
                || las::CopcReader::from_path(path),
                |reader, e| {
                    let node = |x: &dyn std::fmt::Display| {
                        let k = e.key;
                        format!(
                            "node {}-{}-{}-{} at byte {}: {x}",
                            k.l, k.x, k.y, k.z, e.offset
                        )
                    };
                    let r = reader.as_mut().map_err(|x| node(x))?;
                    let pd = r.read_entry(e).map_err(|x| node(&x))?;
                    let b = e.key.bounds(&cube);
                    let (lo, hi) = ([b.min.x, b.min.y, b.min.z], [b.max.x, b.max.y, b.max.z]);
                    let mut outside = 0u64;
                    for (axis, values) in axes(&pd).iter().enumerate() {
                        outside += (values.iter())
                            .filter(|&&v| v < lo[axis] - half[axis] || v > hi[axis] + half[axis])
                            .count() as u64;
                    }
                    Ok((pd, outside))
                },
            )
            .collect();
        for d in decoded {
            let (pd, outside) = d.map_err(err)?;
            out.outside_nodes += outside;
            f(&pd);
        }
        at = end;
    }
    Ok(out)
}

/// A batch's x, y and z, CRS units, an axis each.
fn axes(pd: &las::PointData) -> [Vec<f64>; 3] {
    [pd.x().collect(), pd.y().collect(), pd.z().collect()]
}

/// Opens a LAS/LAZ file for reading, errors naming it.
pub(crate) fn open(path: &Path) -> Result<las::Reader> {
    las::Reader::from_path(path).map_err(|e| Error::Input {
        message: format!("{}: {e}", path.display()),
    })
}

/// Hands `reader`'s points to `f` in batches of [`BATCH`], in file order; an unreadable
/// point is an error naming the file and the points read before it.
pub(crate) fn each_batch(
    path: &Path,
    reader: &mut las::Reader,
    mut f: impl FnMut(&las::PointData),
) -> Result<()> {
    let mut pd = las::PointDataBuilder::new()
        .for_header(reader.header())
        .build();
    let mut done = 0u64;
    loop {
        let n = reader
            .fill_points(BATCH, &mut pd)
            .map_err(|e| Error::Input {
                message: format!("{}: after point {done}: {e}", path.display()),
            })?;
        if n == 0 {
            return Ok(());
        }
        done += n;
        f(&pd);
    }
}

/// A LAS GUID as text: data 1, 2 and 3 are little-endian integers (LAS 1.4 R15 table 3), as
/// laspy and LAStools print them.
pub(crate) fn guid_text(b: [u8; 16]) -> String {
    let hex = |r: &[u8]| r.iter().map(|x| format!("{x:02x}")).collect::<String>();
    let rev = |r: &[u8]| hex(&r.iter().rev().copied().collect::<Vec<_>>());
    format!(
        "{}-{}-{}-{}-{}",
        rev(&b[0..4]),
        rev(&b[4..6]),
        rev(&b[6..8]),
        hex(&b[8..10]),
        hex(&b[10..16])
    )
}

/// The names of the Extra Bytes VLR's fields (LAS 1.4 R15 table 24: 192 bytes each, the name
/// at 4..36).
pub(crate) fn extra_names(h: &las::Header) -> Vec<String> {
    h.all_vlrs()
        .filter(|v| v.user_id == "LASF_Spec" && v.record_id == 4)
        .flat_map(|v| v.data.chunks_exact(192))
        .map(|d| {
            let name = &d[4..36];
            let end = name.iter().position(|&b| b == 0).unwrap_or(name.len());
            String::from_utf8_lossy(&name[..end]).into_owned()
        })
        .collect()
}

/// The CRS of the WKT record: lidarfuse's name for it where it reads it, else its first words;
/// GeoTIFF keys are named as such.
pub(crate) fn crs_name(h: &las::Header) -> Option<String> {
    let wkt = h
        .all_vlrs()
        .find(|v| v.user_id == "LASF_Projection" && v.record_id == 2112)
        .map(|v| {
            String::from_utf8_lossy(&v.data)
                .trim_end_matches('\0')
                .to_string()
        });
    match wkt {
        Some(w) => Some(match gnss::Crs::from_wkt(&w) {
            Ok(crs) => crs.name(),
            // Its kind and name (`COMPD_CS "WGS 84 / UTM zone 34N + EGM96 height"`).
            Err(_) => match w.split_once("[\"") {
                Some((kind, rest)) => {
                    let name = rest.split('"').next().unwrap_or("");
                    format!("{} \"{name}\"", kind.trim())
                }
                None => w.chars().take(80).collect(),
            },
        }),
        None => h
            .all_vlrs()
            .any(|v| v.user_id == "LASF_Projection" && v.record_id == 34735)
            .then(|| "GeoTIFF keys (no WKT)".into()),
    }
}

/// What disagrees: the header's count against the points read, its bounds against their
/// extent (beyond half a scale step), and legacy counts in a LAS 1.4 file of point format 6
/// and up, which the spec wants zero.
fn problems(i: &CloudInfo, h: &las::Header) -> Vec<String> {
    let mut p = Vec::new();
    if i.header_points != i.points {
        p.push(format!(
            "the header counts {} points, the file holds {}",
            i.header_points, i.points
        ));
    }
    if i.points > 0 {
        for axis in 0..3 {
            let half = i.scale[axis] / 2.0;
            let (lo, hi) = (i.header_min[axis], i.header_max[axis]);
            if (lo - i.min[axis]).abs() > half || (hi - i.max[axis]).abs() > half {
                p.push(format!(
                    "{} bounds {lo}..{hi} in the header, {}..{} in the points",
                    ["x", "y", "z"][axis],
                    i.min[axis],
                    i.max[axis]
                ));
            }
        }
    }
    if let Some(c) = &i.copc {
        let in_hierarchy: u64 = c.points_by_level.iter().sum();
        if in_hierarchy != i.header_points {
            p.push(format!(
                "the COPC hierarchy holds {in_hierarchy} points, the header counts {}",
                i.header_points
            ));
        }
        if c.outside_nodes > 0 {
            p.push(format!(
                "{} point coordinates lie outside their COPC node's cube",
                c.outside_nodes
            ));
        }
        if c.bad_chunks > 0 {
            p.push(format!(
                "{} COPC nodes' chunks leave the point data or run into the next node's",
                c.bad_chunks
            ));
        }
        if !c.info_first {
            p.push("the COPC info VLR is not the first VLR (COPC wants it at byte 375)".into());
        }
    }
    let v = h.version();
    if (v.major, v.minor) >= (1, 4) && i.point_format >= 6 && i.legacy_counts.iter().any(|&c| c > 0)
    {
        p.push(format!(
            "legacy point counts {:?} in a LAS 1.4 file of point format {} (the spec wants 0)",
            i.legacy_counts, i.point_format
        ));
    }
    for (r, n) in &i.by_return {
        if let Some(hn) = h.number_of_points_by_return(*r) {
            if hn != *n {
                p.push(format!(
                    "the header counts {hn} points of return {r}, the file holds {n}"
                ));
            }
        }
    }
    p
}
