//! GNSS log readers: one file per format, each producing the normalised [`Fix`].
//!
//! Every reader streams (one line at a time, bounded memory) behind the [`FixReader`] trait.
//! Problems that cost one line (a bad checksum, a truncated sentence, a placemark row, a NaN
//! field) are counted in the [`ReadReport`] with the file and line of the first few; only a file
//! that cannot be read or understood at all is an [`Error`].
//!
//! [`read_log`] reads a whole log, detects its format from the content unless told, sorts the
//! fixes by time (out-of-order rows are counted, not fatal) and drops duplicate epochs.

pub mod bag;
pub mod generic_csv;
pub mod gps_logger_csv;
pub mod nmea;
pub mod rtklib_pos;
pub mod stonex_csv;

mod csv;
mod lines;

use std::collections::BTreeMap;
use std::fs::File;
use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};

use serde::Serialize;

use crate::accuracy::Uere;
use crate::fix::{Fix, SourceId};
use crate::{Error, Result};

pub use generic_csv::ColumnMap;
pub(crate) use lines::LineReader;

/// The log formats lidarfuse reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Format {
    /// NMEA 0183 sentences (GGA, RMC, GSA, GST, GNS, VTG, ZDA, GLL; any talker).
    Nmea,
    /// olp's Stonex CSV (Carlson RW5 export).
    StonexCsv,
    /// The GPS Logger (BasicAirData) phone app's CSV.
    GpsLoggerCsv,
    /// An RTKLIB solution file.
    RtklibPos,
    /// Any CSV through a [`ColumnMap`].
    GenericCsv,
    /// A ROS recording's NavSatFix or nmea_msgs/Sentence topic ([`bag`]).
    Bag,
}

impl Format {
    /// Every format with its command-line name.
    pub const NAMES: [(&'static str, Format); 6] = [
        ("nmea", Format::Nmea),
        ("stonex", Format::StonexCsv),
        ("gpslogger", Format::GpsLoggerCsv),
        ("rtklib", Format::RtklibPos),
        ("csv", Format::GenericCsv),
        ("bag", Format::Bag),
    ];

    /// The command-line name.
    pub fn name(self) -> &'static str {
        Format::NAMES
            .iter()
            .find(|(_, f)| *f == self)
            .map(|(n, _)| *n)
            .unwrap_or("?")
    }
}

impl std::str::FromStr for Format {
    type Err = Error;
    fn from_str(s: &str) -> Result<Format> {
        Format::NAMES
            .iter()
            .find(|(n, _)| n.eq_ignore_ascii_case(s))
            .map(|(_, f)| *f)
            .ok_or_else(|| {
                Error::Config(format!(
                    "unknown GNSS format {s:?}; one of nmea, stonex, gpslogger, rtklib, csv, bag"
                ))
            })
    }
}

/// How to read one log. The default detects the format, reads source 0, and takes local times
/// as UTC.
#[derive(Clone, Debug, Default)]
pub struct ReadOptions {
    /// The format, or `None` to detect it from the content.
    pub format: Option<Format>,
    /// The index of this log among the logs of one estimate.
    pub source: SourceId,
    /// UERE per fix quality for DOP-based sigmas.
    pub uere: Uere,
    /// Offset of the log's local time from UTC, seconds east (`+3600` for CET), for formats
    /// that write local time (Stonex, generic CSV). Default 0: UTC.
    pub utc_offset_s: i64,
    /// The UTC date `(year, month, day)` of the first fix, for NMEA logs without RMC or ZDA.
    pub date: Option<(i32, u32, u32)>,
    /// Column mapping for [`Format::GenericCsv`].
    pub columns: Option<ColumnMap>,
    /// The GNSS topic of a ROS recording ([`Format::Bag`]), when it has several.
    pub topic: Option<String>,
}

/// An ISO 8601 UTC time, `YYYY-MM-DD[T ]HH:MM:SS[.fff][Z|±HH[:MM]]` (no zone: UTC), as the
/// logs and lidarfuse's own GeoJSON write it.
///
/// ```
/// let t = lidarfuse_gnss::parse_iso8601("2019-10-14T20:40:22.5+02:00").unwrap();
/// assert_eq!(t, timebase::UtcTime::from_civil(2019, 10, 14, 18, 40, 22, 500_000_000).unwrap());
/// assert!(lidarfuse_gnss::parse_iso8601("2019-02-30T00:00:00Z").is_none());
/// ```
pub fn parse_iso8601(s: &str) -> Option<timebase::UtcTime> {
    csv::iso8601(s).map(|(t, _)| t)
}

/// The GPS epoch 1980-01-06 in UNIX nanoseconds.
pub(crate) const GPS_EPOCH_UNIX_NS: i64 = 315_964_800_000_000_000;

/// A calendar date and time that is already in GPS time (RTKLIB `GPST`, a CSV marked
/// `timebase=gps`), read with the civil arithmetic of UTC (no leap seconds applied).
pub(crate) fn gps_from_civil(civil: timebase::UtcTime) -> timebase::GpsTime {
    timebase::GpsTime::from_nanos(civil.as_nanos() - GPS_EPOCH_UNIX_NS)
}

/// How many messages a report keeps verbatim; the rest are only counted.
const KEPT_MESSAGES: usize = 20;

/// What reading one log found: counts of everything, and the file and line of the first few
/// problems.
#[derive(Clone, Debug, Default, Serialize)]
pub struct ReadReport {
    /// The file.
    pub path: PathBuf,
    /// The format read.
    pub format: Option<Format>,
    /// Lines read.
    pub lines: u64,
    /// Fixes produced.
    pub fixes: u64,
    /// Epochs or rows that reported no fix (GGA quality 0, RMC status V): normal, not a warning.
    pub no_fix_epochs: u64,
    /// Lines that are not data and were skipped by design (banners, comments, headers, NMEA
    /// sentences that carry no position such as GSV).
    pub ignored_lines: u64,
    /// Skipped problems by kind ("bad checksum", "placemark row", ...), each counted.
    pub warnings: BTreeMap<String, u64>,
    /// `file:line: what` for the first few warnings.
    pub messages: Vec<String>,
    /// Fixes whose height needed the EGM2008 geoid because the log gave an altitude above the
    /// geoid without the separation (about 1 m accurate).
    pub geoid_model_fixes: u64,
    /// Fixes that were out of time order in the file and were sorted into place.
    pub out_of_order: u64,
    /// Fixes dropped because another fix of the same log had the same time.
    pub duplicates: u64,
}

impl ReadReport {
    pub(crate) fn new(path: &Path, format: Format) -> ReadReport {
        ReadReport {
            path: path.to_path_buf(),
            format: Some(format),
            ..Default::default()
        }
    }

    /// Counts a skipped problem and keeps its message if it is among the first few.
    pub(crate) fn warn(&mut self, kind: &str, line: u64, detail: impl FnOnce() -> String) {
        *self.warnings.entry(kind.to_string()).or_default() += 1;
        if self.messages.len() < KEPT_MESSAGES {
            self.messages.push(format!(
                "{}:{line}: {kind}: {}",
                self.path.display(),
                detail()
            ));
        }
    }

    /// Keeps a message (not a counted kind) if it is among the first few.
    fn note(&mut self, line: u64, detail: impl FnOnce() -> String) {
        if self.messages.len() < KEPT_MESSAGES {
            self.messages
                .push(format!("{}:{line}: {}", self.path.display(), detail()));
        }
    }

    /// Total skipped problems.
    pub fn warning_count(&self) -> u64 {
        self.warnings.values().sum::<u64>() + self.out_of_order + self.duplicates
    }
}

/// A streaming reader of one log's fixes, in file order.
pub trait FixReader {
    /// The next fix, `Ok(None)` at the end of the file.
    fn next_fix(&mut self) -> Result<Option<Fix>>;
    /// What has been read so far.
    fn report(&self) -> &ReadReport;
}

/// A whole log: its fixes sorted by time, one per instant, and what reading found.
#[derive(Clone, Debug)]
pub struct Log {
    /// Fixes in increasing time.
    pub fixes: Vec<Fix>,
    /// The reading report.
    pub report: ReadReport,
}

/// Heights a fix may have, metres above the ellipsoid: below the Dead Sea shore's -430 m
/// (with the geoid's -100 m there) and above aircraft a survey flies in.
const HEIGHT_RANGE_M: std::ops::RangeInclusive<f64> = -500.0..=9000.0;

/// Fastest a fix may say it moves, metres per second (720 km/h).
const MAX_SPEED_MPS: f64 = 200.0;

/// What is wrong with a fix no vehicle of ours could have: a coordinate that is not finite, a
/// height out of [`HEIGHT_RANGE_M`] (where the fix has one), a speed over [`MAX_SPEED_MPS`].
fn absurd_value(f: &Fix) -> Option<String> {
    let p = &f.position;
    if !(p.lat_deg.is_finite() && p.lon_deg.is_finite() && p.height_m.is_finite()) {
        return Some(format!(
            "position {}, {}, {} m is not finite",
            p.lat_deg, p.lon_deg, p.height_m
        ));
    }
    if f.sigma.up_m.is_finite() && !HEIGHT_RANGE_M.contains(&p.height_m) {
        return Some(format!("height {} m is out of -500..9000 m", p.height_m));
    }
    match f.speed_mps {
        Some(v) if !(v.is_finite() && v <= MAX_SPEED_MPS) => {
            Some(format!("speed {v} m/s is over {MAX_SPEED_MPS} m/s"))
        }
        _ => None,
    }
}

/// Fewest problems that can make a log [`Error::MostlyUnreadable`]: a short log with a few
/// bad lines is only warned about.
const MOSTLY_BAD_MIN: u64 = 20;

/// How many bytes of a file format detection looks at.
const DETECT_BYTES: usize = 64 * 1024;

/// Opens a log for streaming, detecting its format unless `opts.format` names it; a log of no
/// known format is read through `opts.columns` when given.
pub fn open(path: &Path, opts: &ReadOptions) -> Result<Box<dyn FixReader>> {
    if opts.format.is_none_or(|f| f == Format::Bag) && bags::probe(path).is_some() {
        return bag::open(path, opts);
    }
    let io = |source| Error::Io {
        path: path.to_path_buf(),
        line: None,
        source,
    };
    let file = File::open(path).map_err(io)?;
    let mut buf = BufReader::with_capacity(DETECT_BYTES, file);
    let format = match opts.format {
        Some(f) => f,
        // With a column mapping, logs of a known format are still read as that format (one run
        // may mix an NMEA log with a custom CSV); only the unrecognised ones use the mapping.
        None => match detect(path, buf.fill_buf().map_err(io)?) {
            Err(Error::UnknownFormat { .. }) if opts.columns.is_some() => Format::GenericCsv,
            other => other?,
        },
    };
    let lines = LineReader::new(buf, path);
    Ok(match format {
        Format::Nmea => Box::new(nmea::NmeaReader::new(lines, opts)),
        Format::StonexCsv => Box::new(stonex_csv::StonexReader::new(lines, opts)?),
        Format::GpsLoggerCsv => Box::new(gps_logger_csv::GpsLoggerReader::new(lines, opts)?),
        Format::RtklibPos => Box::new(rtklib_pos::RtklibReader::new(lines, opts)?),
        Format::GenericCsv => {
            let map = opts.columns.clone().ok_or_else(|| {
                Error::Config(format!(
                    "{}: the csv format needs a column mapping",
                    path.display()
                ))
            })?;
            Box::new(generic_csv::GenericCsvReader::new(lines, opts, map)?)
        }
        Format::Bag => {
            return Err(Error::UnknownFormat {
                path: path.to_path_buf(),
                reason: "not a ROS recording (MCAP, rosbag2, ROS 1 bag)".into(),
            })
        }
    })
}

/// Reads a whole log: fixes sorted by time (a stable sort; out-of-order rows counted), later
/// fixes at an instant already seen dropped and counted, fixes of absurd values (a height or
/// coordinate that is not finite or out of range, a speed over 200 m/s) dropped and counted
/// with their line. A log with no fix is an error, and
/// so is one with more problems than fixes and epochs without a fix together (at least
/// 20).
///
/// ```no_run
/// let log = lidarfuse_gnss::read_log("rtk.nmea".as_ref(), &lidarfuse_gnss::ReadOptions::default()).unwrap();
/// println!("{} fixes, {} warnings", log.fixes.len(), log.report.warning_count());
/// ```
pub fn read_log(path: &Path, opts: &ReadOptions) -> Result<Log> {
    let mut reader = open(path, opts)?;
    let mut fixes: Vec<Fix> = Vec::new();
    let mut late = Vec::new();
    let mut absurd = Vec::new();
    while let Some(fix) = reader.next_fix()? {
        if let Some(what) = absurd_value(&fix) {
            absurd.push((fix.line, what));
            continue;
        }
        if let Some(l) = fixes.last().filter(|l| fix.time < l.time) {
            late.push((fix.line, fix.time, l.time));
        }
        fixes.push(fix);
    }
    let mut report = reader.report().clone();
    for (line, what) in absurd {
        report.warn("absurd value", line, || what);
    }
    for (line, t, after) in late {
        report.out_of_order += 1;
        report.note(line, || {
            format!(
                "out of time order: {} after {}; sorted into place",
                t.to_utc(),
                after.to_utc()
            )
        });
    }
    fixes.sort_by_key(|f| f.time);
    let mut kept: Vec<Fix> = Vec::with_capacity(fixes.len());
    for f in fixes {
        match kept.last() {
            Some(k) if k.time == f.time => {
                report.duplicates += 1;
                let first = k.line;
                report.note(f.line, || {
                    format!("same time {} as line {first}; dropped", f.time.to_utc())
                });
            }
            _ => kept.push(f),
        }
    }
    let fixes = kept;
    report.fixes = fixes.len() as u64;
    if fixes.is_empty() {
        let mut detail: Vec<String> = report
            .warnings
            .iter()
            .map(|(k, v)| format!("{v} {k}"))
            .collect();
        if report.no_fix_epochs > 0 {
            detail.push(format!("{} epochs without a fix", report.no_fix_epochs));
        }
        if detail.is_empty() {
            detail.push("no data lines".into());
        }
        return Err(Error::NoFixes {
            path: path.to_path_buf(),
            lines: report.lines,
            detail: detail.join(", "),
        });
    }
    let bad: u64 = report.warnings.values().sum();
    if bad >= MOSTLY_BAD_MIN && bad > report.fixes + report.no_fix_epochs {
        let mut kinds: Vec<(&String, &u64)> = report.warnings.iter().collect();
        kinds.sort_by(|a, b| b.1.cmp(a.1));
        let detail: Vec<String> = kinds
            .iter()
            .take(3)
            .map(|(k, v)| format!("{v} {k}"))
            .collect();
        return Err(Error::MostlyUnreadable {
            path: path.to_path_buf(),
            lines: report.lines,
            bad,
            fixes: report.fixes,
            detail: detail.join(", "),
        });
    }
    Ok(Log { fixes, report })
}

/// Recognises a log's format from its first bytes.
///
/// ```
/// use lidarfuse_gnss::Format;
/// let nmea = b"# banner\n$GPGGA,213121.000,4404.1295864,N,12118.8685453,W,2,07,1.2,1102.537,M,-20.300,M,,0000*5F\n";
/// assert_eq!(lidarfuse_gnss::detect("x".as_ref(), nmea).unwrap(), Format::Nmea);
/// let phone = b"type,date time,latitude,longitude,accuracy(m),altitude(m)\n";
/// assert_eq!(lidarfuse_gnss::detect("x".as_ref(), phone).unwrap(), Format::GpsLoggerCsv);
/// ```
pub fn detect(path: &Path, head: &[u8]) -> Result<Format> {
    let text = String::from_utf8_lossy(head);
    let lines: Vec<&str> = text
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .take(200)
        .collect();
    if lines.is_empty() {
        return Err(Error::NoFixes {
            path: path.to_path_buf(),
            lines: 0,
            detail: "empty file".into(),
        });
    }
    let lower = |s: &str| s.to_ascii_lowercase();
    if lines.iter().any(|l| {
        l.starts_with('%') && (lower(l).contains("latitude") || lower(l).contains("x-ecef"))
    }) || lines
        .iter()
        .any(|l| l.starts_with("% program") && lower(l).contains("rtklib"))
    {
        return Ok(Format::RtklibPos);
    }
    if lines.iter().any(|l| nmea::looks_like_sentence(l)) {
        return Ok(Format::Nmea);
    }
    let first = lower(lines[0]);
    if first.starts_with("type") && first.contains("latitude") && first.contains("date") {
        return Ok(Format::GpsLoggerCsv);
    }
    if lines
        .iter()
        .skip(1)
        .take(20)
        .any(|l| stonex_csv::looks_like_row(l))
    {
        return Ok(Format::StonexCsv);
    }
    Err(Error::UnknownFormat {
        path: path.to_path_buf(),
        reason: what_was_seen(&lines),
    })
}

/// What the head of a log of no known format looked like, for the error: sentences whose
/// checksums all fail, or Stonex-shaped rows that do not read, say so; else the first line.
fn what_was_seen(lines: &[&str]) -> String {
    let sentences = lines.iter().filter(|l| nmea::sentence_shaped(l)).count();
    if sentences * 2 >= lines.len() {
        return format!(
            "NMEA sentences, but all {sentences} in the first {} lines fail their checksum",
            lines.len()
        );
    }
    if let Some(why) = lines.get(1).and_then(|l| stonex_csv::why_not_a_row(l)) {
        return format!("a Stonex export's shape, but line 2 {why}");
    }
    format!(
        "first line {:?}",
        lines[0].chars().take(80).collect::<String>()
    )
}
