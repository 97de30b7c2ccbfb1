//! Any CSV log, read through a [`ColumnMap`] the user gives.
//!
//! The mapping is a comma-separated list of `key=column` pairs, where a column is a 0-based
//! index or a header name:
//!
//! * time: `iso=C` (ISO 8601; a written zone wins, otherwise local time at the reader's UTC
//!   offset), `unix=C` (UNIX seconds, UTC), or `week=C` with `tow=C` (GPS week and seconds);
//!   `timebase=gps` reads ISO times as GPS time instead of UTC.
//! * position: `lat=C`, `lon=C`, optional `h=C` (WGS84 degrees, ellipsoidal metres), or `x=C`,
//!   `y=C`, optional `z=C` with `crs=EPSG:N` (projected metres, z ellipsoidal).
//! * accuracy (optional): `sigma=C` (one-sigma horizontal per axis, m), `sigma_e`, `sigma_n`,
//!   `sigma_u`, `hacc=C` (horizontal 68 % radius, m), `vacc=C`, or `hdop=C` / `vdop=C` / `pdop=C`.
//! * motion (optional): `sats=C` (satellites used), `speed=C` (speed over ground, m/s),
//!   `course=C` (course over ground, degrees clockwise from true north).
//! * `quality=C` (NMEA GGA numbers), `header=N` lines to skip (default: 1 when the mapping uses
//!   names, else 0), `sep=,` / `sep=;` / `sep=tab`.
//!
//! Example: `iso=time,lat=lat,lon=lon,h=height,hacc=accuracy`.

use timebase::{GpsTime, UtcTime};

use super::csv::{iso8601, number, separator_of, split};
use super::{FixReader, Format, LineReader, ReadOptions, ReadReport};
use crate::accuracy::Uere;
use crate::crs::Crs;
use crate::fix::{Dop, Fix, FixQuality, Reported, SourceId, TimeBase};
use crate::geodesy::Geodetic;
use crate::{Error, Result};

/// A column: an index or a header name.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Column {
    /// 0-based index.
    Index(usize),
    /// Header name (case-insensitive).
    Name(String),
}

/// How a generic CSV's columns map onto a fix. Parse one from the text form described in the
/// [module docs](self).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct ColumnMap {
    pairs: Vec<(String, Column)>,
    crs: Option<u16>,
    header_lines: Option<usize>,
    separator: Option<char>,
    gps_time: bool,
}

impl std::str::FromStr for ColumnMap {
    type Err = Error;

    /// ```
    /// let m: lidarfuse_gnss::ColumnMap = "unix=0,lat=1,lon=2,h=3,sigma=4".parse().unwrap();
    /// assert!("lat=1,lon=2".parse::<lidarfuse_gnss::ColumnMap>().is_err()); // no time column
    /// ```
    fn from_str(s: &str) -> Result<ColumnMap> {
        let mut m = ColumnMap::default();
        for item in s.split(',').map(str::trim).filter(|i| !i.is_empty()) {
            let (k, v) = item.split_once('=').ok_or_else(|| {
                Error::Config(format!("column mapping: {item:?} is not key=value"))
            })?;
            let (k, v) = (k.trim().to_ascii_lowercase(), v.trim());
            match k.as_str() {
                "crs" => {
                    let code = v.trim_start_matches("EPSG:").trim_start_matches("epsg:");
                    m.crs = Some(
                        code.parse()
                            .map_err(|_| Error::Config(format!("column mapping: crs {v:?}")))?,
                    );
                }
                "header" => {
                    m.header_lines = Some(
                        v.parse()
                            .map_err(|_| Error::Config(format!("column mapping: header {v:?}")))?,
                    );
                }
                "sep" => {
                    m.separator = Some(match v {
                        "tab" | "\\t" => '\t',
                        s if s.chars().count() == 1 => s.chars().next().unwrap_or(','),
                        _ => return Err(Error::Config(format!("column mapping: sep {v:?}"))),
                    })
                }
                "timebase" => m.gps_time = v.eq_ignore_ascii_case("gps"),
                "iso" | "unix" | "week" | "tow" | "lat" | "lon" | "h" | "x" | "y" | "z"
                | "sigma" | "sigma_e" | "sigma_n" | "sigma_u" | "hacc" | "vacc" | "hdop"
                | "vdop" | "pdop" | "quality" | "sats" | "speed" | "course" => {
                    let col = match v.parse::<usize>() {
                        Ok(i) => Column::Index(i),
                        Err(_) => Column::Name(v.to_ascii_lowercase()),
                    };
                    m.pairs.push((k, col));
                }
                _ => return Err(Error::Config(format!("column mapping: unknown key {k:?}"))),
            }
        }
        let has = |k: &str| m.pairs.iter().any(|(x, _)| x == k);
        if !(has("iso") || has("unix") || (has("week") && has("tow"))) {
            return Err(Error::Config(
                "column mapping: needs a time (iso=, unix=, or week= and tow=)".into(),
            ));
        }
        let geographic = has("lat") && has("lon");
        let projected = has("x") && has("y");
        if geographic == projected {
            return Err(Error::Config(
                "column mapping: needs lat= and lon=, or x= and y= with crs=".into(),
            ));
        }
        if projected && m.crs.is_none() {
            return Err(Error::Config(
                "column mapping: x/y columns need crs=EPSG:N".into(),
            ));
        }
        Ok(m)
    }
}

impl ColumnMap {
    fn column(&self, key: &str) -> Option<&Column> {
        self.pairs.iter().find(|(k, _)| k == key).map(|(_, c)| c)
    }
}

/// UNIX seconds written in decimal (point or comma), read exactly to the nanosecond.
fn unix_seconds(s: &str) -> Option<UtcTime> {
    let t = s.trim();
    let (neg, t) = t.strip_prefix('-').map_or((false, t), |r| (true, r));
    let (whole, frac) = t.split_once(['.', ',']).unwrap_or((t, ""));
    if whole.is_empty()
        || !whole.bytes().all(|b| b.is_ascii_digit())
        || !frac.bytes().all(|b| b.is_ascii_digit())
    {
        return None;
    }
    let mut ns: i64 = whole.parse::<i64>().ok()?.checked_mul(1_000_000_000)?;
    let mut scale = 100_000_000;
    for b in frac.bytes().take(9) {
        ns += i64::from(b - b'0') * scale;
        scale /= 10;
    }
    Some(UtcTime::from_nanos(if neg { -ns } else { ns }))
}

/// Streams fixes out of a generic CSV.
pub struct GenericCsvReader {
    lines: LineReader,
    report: ReadReport,
    uere: Uere,
    source: SourceId,
    utc_offset_s: i64,
    map: ColumnMap,
    crs: Option<Crs>,
    /// Resolved indices per key, once the header is known.
    idx: Vec<(String, usize)>,
    header_left: usize,
    sep: Option<char>,
    fields: Vec<String>,
}

impl GenericCsvReader {
    pub(crate) fn new(
        lines: LineReader,
        opts: &ReadOptions,
        map: ColumnMap,
    ) -> Result<GenericCsvReader> {
        let crs = map.crs.map(Crs::from_epsg).transpose()?;
        let named = map.pairs.iter().any(|(_, c)| matches!(c, Column::Name(_)));
        let header_left = map.header_lines.unwrap_or(usize::from(named));
        let idx = map
            .pairs
            .iter()
            .filter_map(|(k, c)| match c {
                Column::Index(i) => Some((k.clone(), *i)),
                Column::Name(_) => None,
            })
            .collect();
        Ok(GenericCsvReader {
            report: ReadReport::new(lines.path(), Format::GenericCsv),
            lines,
            uere: opts.uere.clone(),
            source: opts.source,
            utc_offset_s: opts.utc_offset_s,
            sep: map.separator,
            map,
            crs,
            idx,
            header_left,
            fields: Vec::new(),
        })
    }

    fn resolve_names(&mut self, line: u64) -> Result<()> {
        let names: Vec<String> = self.fields.iter().map(|s| s.to_ascii_lowercase()).collect();
        for (k, c) in &self.map.pairs {
            if let Column::Name(n) = c {
                let i = names
                    .iter()
                    .position(|h| h == n)
                    .ok_or_else(|| Error::Parse {
                        path: self.lines.path().to_path_buf(),
                        line,
                        message: format!("header has no column {n:?} (for {k}=)"),
                    })?;
                self.idx.push((k.clone(), i));
            }
        }
        Ok(())
    }

    fn get(&self, key: &str) -> Option<&str> {
        let i = self.idx.iter().find(|(k, _)| k == key)?.1;
        self.fields.get(i).map(String::as_str)
    }

    fn num(&self, key: &str) -> Option<f64> {
        self.get(key).and_then(number)
    }

    fn row(&mut self, line: u64) -> Option<Fix> {
        // Every mapped column but the times and the quality code holds a number.
        let numbers: Vec<(usize, &str)> = self
            .idx
            .iter()
            .filter(|(k, _)| !["iso", "unix", "week", "tow", "quality"].contains(&k.as_str()))
            .map(|(k, i)| (*i, k.as_str()))
            .collect();
        if let Some(what) = super::csv::garbled(&self.fields, &numbers) {
            self.report.warn("bad number", line, || what);
            return None;
        }
        let Some((time, base)) = self.time() else {
            self.report.warn("bad time", line, || {
                "time column empty or unreadable".into()
            });
            return None;
        };
        let position = if let Some(crs) = &self.crs {
            let (Some(x), Some(y)) = (self.num("x"), self.num("y")) else {
                self.report
                    .warn("bad position", line, || "x/y empty or NaN".into());
                return None;
            };
            match crs.inverse([x, y, self.num("z").unwrap_or(0.0)]) {
                Ok(g) => g,
                Err(e) => {
                    self.report.warn("bad position", line, || e.to_string());
                    return None;
                }
            }
        } else {
            let (Some(lat), Some(lon)) = (self.num("lat"), self.num("lon")) else {
                self.report
                    .warn("bad position", line, || "lat/lon empty or NaN".into());
                return None;
            };
            Geodetic {
                lat_deg: lat,
                lon_deg: lon,
                height_m: self.num("h").unwrap_or(0.0),
            }
        };
        if !position.is_valid() {
            self.report
                .warn("bad position", line, || format!("{position:?}"));
            return None;
        }
        let has_height = if self.crs.is_some() {
            self.num("z").is_some()
        } else {
            self.num("h").is_some()
        };
        let quality = match self.map.column("quality") {
            None => FixQuality::Unknown,
            Some(_) => match self
                .num("quality")
                .and_then(|q| FixQuality::from_gga(q as u8))
            {
                Some(q) => q,
                None => {
                    self.report.no_fix_epochs += 1;
                    return None;
                }
            },
        };
        let sigma_h = self.num("sigma");
        let enu = [
            self.num("sigma_e").or(sigma_h),
            self.num("sigma_n").or(sigma_h),
            self.num("sigma_u"),
        ];
        let reported = Reported {
            sigma_enu_m: match enu {
                [Some(e), Some(n), u] => Some([e, n, u.unwrap_or(f64::NAN)]),
                _ => None,
            },
            horizontal_m: self.num("hacc"),
            vertical_m: self.num("vacc"),
        };
        let dop = Dop {
            pdop: self.num("pdop"),
            hdop: self.num("hdop"),
            vdop: self.num("vdop"),
        };
        Some(Fix {
            time,
            time_base: base,
            position,
            quality,
            sigma: self.uere.sigma(quality, &reported, &dop, has_height),
            dop,
            reported,
            satellites: self
                .num("sats")
                .filter(|n| n.fract() == 0.0 && (0.0..=f64::from(u16::MAX)).contains(n))
                .map(|n| n as u16),
            speed_mps: self.num("speed"),
            course_deg: self.num("course"),
            source: self.source,
            line,
        })
    }

    fn time(&self) -> Option<(GpsTime, TimeBase)> {
        if let Some(s) = self.get("iso") {
            let (t, zoned) = iso8601(s)?;
            let t = if zoned {
                t
            } else {
                t.add_nanos(-self.utc_offset_s * 1_000_000_000)
            };
            return Some(if self.map.gps_time {
                (super::gps_from_civil(t), TimeBase::Gps)
            } else {
                (GpsTime::from_utc(t), TimeBase::Utc)
            });
        }
        if let Some(s) = self.get("unix") {
            return Some((GpsTime::from_utc(unix_seconds(s)?), TimeBase::Utc));
        }
        let (w, tow) = (self.num("week")?, self.num("tow")?);
        if w < 0.0 || !(0.0..604_800.0).contains(&tow) {
            return None;
        }
        Some((GpsTime::from_week_seconds(w as u32, tow), TimeBase::Gps))
    }
}

impl FixReader for GenericCsvReader {
    fn next_fix(&mut self) -> Result<Option<Fix>> {
        loop {
            let Some((line, text)) = self.lines.next_text(&mut self.report)? else {
                return Ok(None);
            };
            if text.starts_with('#') {
                continue;
            }
            let sep = *self.sep.get_or_insert_with(|| separator_of(&text));
            split(&text, sep, &mut self.fields);
            if self.header_left > 0 {
                self.header_left -= 1;
                self.report.ignored_lines += 1;
                if self.header_left == 0 {
                    self.resolve_names(line)?;
                }
                continue;
            }
            if let Some(fix) = self.row(line) {
                self.report.fixes += 1;
                return Ok(Some(fix));
            }
        }
    }

    fn report(&self) -> &ReadReport {
        &self.report
    }
}
