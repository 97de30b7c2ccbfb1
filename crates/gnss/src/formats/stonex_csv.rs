//! olp's Stonex CSV: a Carlson RW5 export from a Stonex S9III Plus RTK receiver, re-saved.
//!
//! Layout (as olp, the thesis's C++ tool, reads it): one header line, then rows separated by
//! `;` (or `,`), `"` quotes stripped, decimal comma allowed. Columns, 0-based: 0 point id;
//! 1 latitude and 2 longitude as space-separated `D M S.s` (a leading `-` or a trailing
//! hemisphere letter for south and west); 3 elevation, metres; 4-6 ECEF X, Y, Z, metres; 7-9 EOV
//! northing, easting, height; 10 antenna height; 16/17/18 PDOP/HDOP/VDOP; 22 date and time like
//! `Mon. 14 Oct 2019 18:40:22` in the receiver's local time (give its offset; default UTC).
//!
//! The height is the ellipsoidal height of the ECEF columns when they are present and agree with
//! the latitude and longitude (within 1 m); otherwise the elevation column, taken as ellipsoidal.
//! The file gives no fix quality: the sigma is DOP times the UERE for [`FixQuality::Unknown`].

use timebase::{GpsTime, UtcTime};

use super::csv::{garbled, number, separator_of, split};
use super::{FixReader, Format, LineReader, ReadOptions, ReadReport};
use crate::accuracy::Uere;
use crate::fix::{Dop, Fix, FixQuality, Reported, SourceId, TimeBase};
use crate::geodesy::{EnuFrame, Geodetic};
use crate::Result;

const MIN_COLUMNS: usize = 23;

/// Whether a line looks like a Stonex data row (for format detection).
pub(crate) fn looks_like_row(line: &str) -> bool {
    let mut f = Vec::new();
    split(line, separator_of(line), &mut f);
    f.len() >= MIN_COLUMNS && parse_datetime(&f[22]).is_some() && dms(&f[1]).is_some()
}

/// Why a line is not a Stonex data row, or `None` when it is one or is not even shaped like
/// one (for the error on a log of unknown format).
pub(crate) fn why_not_a_row(line: &str) -> Option<String> {
    let mut f = Vec::new();
    split(line, separator_of(line), &mut f);
    if f.len() < MIN_COLUMNS || looks_like_row(line) {
        return None;
    }
    Some(match dms(&f[1]) {
        None => format!("has no latitude in column 2: {:?}", f[1]),
        Some(_) => format!("has no date in column 23: {:?}", f[22]),
    })
}

/// The number columns of a row, 0-based, with their names.
const NUMBER_COLUMNS: [(usize, &str); 7] = [
    (3, "elevation"),
    (4, "ECEF X"),
    (5, "ECEF Y"),
    (6, "ECEF Z"),
    (16, "PDOP"),
    (17, "HDOP"),
    (18, "VDOP"),
];

/// Degrees from `D M S.s` (also `D M S,s`), signed by a leading `-` or a hemisphere letter.
pub(crate) fn dms(s: &str) -> Option<f64> {
    let mut t = s.trim().to_string();
    let mut sign = 1.0;
    if let Some(last) = t.chars().last().filter(|c| c.is_ascii_alphabetic()) {
        sign = match last.to_ascii_uppercase() {
            'N' | 'E' => 1.0,
            'S' | 'W' => -1.0,
            _ => return None,
        };
        t.pop();
    }
    if let Some(rest) = t.strip_prefix('-') {
        sign = -sign;
        t = rest.to_string();
    }
    let parts: Vec<f64> = t.split_whitespace().map(number).collect::<Option<_>>()?;
    let v = match parts.as_slice() {
        [d, m, s] if *m < 60.0 && *s < 60.0 => d + m / 60.0 + s / 3600.0,
        [d, m] if *m < 60.0 => d + m / 60.0,
        [d] => *d,
        _ => return None,
    };
    (v <= 180.0).then_some(sign * v)
}

/// `Mon. 14 Oct 2019 18:40:22[.s]` (weekday optional) as a civil date and nanoseconds of day.
pub(crate) fn parse_datetime(s: &str) -> Option<UtcTime> {
    let mut tok: Vec<&str> = s.split_whitespace().collect();
    if tok
        .first()
        .is_some_and(|t| t.chars().next().is_some_and(|c| c.is_ascii_alphabetic()))
    {
        tok.remove(0);
    }
    let [day, month, year, time] = tok.as_slice() else {
        return None;
    };
    const MONTHS: [&str; 12] = [
        "jan", "feb", "mar", "apr", "may", "jun", "jul", "aug", "sep", "oct", "nov", "dec",
    ];
    let m = month.get(..3)?.to_ascii_lowercase();
    let month = MONTHS.iter().position(|x| *x == m)? as u32 + 1;
    let mut hms = time.split(':');
    let h: u32 = hms.next()?.parse().ok()?;
    let mi: u32 = hms.next()?.parse().ok()?;
    let sec = number(hms.next()?)?;
    if !(0.0..61.0).contains(&sec) {
        return None;
    }
    let whole = sec.floor();
    let t = UtcTime::from_civil(
        year.parse().ok()?,
        month,
        day.parse().ok()?,
        h,
        mi,
        whole as u32,
        0,
    )?;
    Some(t.add_nanos(((sec - whole) * 1e9).round() as i64))
}

/// Streams fixes out of a Stonex CSV.
pub struct StonexReader {
    lines: LineReader,
    report: ReadReport,
    uere: Uere,
    source: SourceId,
    utc_offset_s: i64,
    fields: Vec<String>,
    header_seen: bool,
}

impl StonexReader {
    pub(crate) fn new(lines: LineReader, opts: &ReadOptions) -> Result<StonexReader> {
        Ok(StonexReader {
            report: ReadReport::new(lines.path(), Format::StonexCsv),
            lines,
            uere: opts.uere.clone(),
            source: opts.source,
            utc_offset_s: opts.utc_offset_s,
            fields: Vec::new(),
            header_seen: false,
        })
    }

    fn row(&mut self, line: u64) -> Option<Fix> {
        let f = &self.fields;
        if f.len() < MIN_COLUMNS {
            self.report.warn("short row", line, || {
                format!("{} columns, need {MIN_COLUMNS}", f.len())
            });
            return None;
        }
        let (Some(lat), Some(lon)) = (dms(&f[1]), dms(&f[2])) else {
            self.report.warn("bad latitude/longitude", line, || {
                format!("{:?} {:?}", f[1], f[2])
            });
            return None;
        };
        let Some(local) = parse_datetime(&f[22]) else {
            self.report
                .warn("bad date", line, || format!("{:?}", f[22]));
            return None;
        };
        if let Some(what) = garbled(f, &NUMBER_COLUMNS) {
            self.report.warn("bad number", line, || what);
            return None;
        }
        let utc = local.add_nanos(-self.utc_offset_s * 1_000_000_000);
        let mut height = number(&f[3]);
        if let (Some(x), Some(y), Some(z)) = (number(&f[4]), number(&f[5]), number(&f[6])) {
            let g = Geodetic::from_ecef([x, y, z]);
            let here = Geodetic {
                lat_deg: lat,
                lon_deg: lon,
                height_m: g.height_m,
            };
            let d = EnuFrame::new(here).to_enu(&g);
            if d[0].hypot(d[1]) < 1.0 {
                height = Some(g.height_m);
            }
        }
        let Some(height) = height else {
            self.report
                .warn("no height", line, || "neither elevation nor ECEF".into());
            return None;
        };
        let dop = Dop {
            pdop: number(&f[16]),
            hdop: number(&f[17]),
            vdop: number(&f[18]),
        };
        let reported = Reported::default();
        let quality = FixQuality::Unknown;
        Some(Fix {
            time: GpsTime::from_utc(utc),
            time_base: TimeBase::Utc,
            position: Geodetic {
                lat_deg: lat,
                lon_deg: lon,
                height_m: height,
            },
            quality,
            sigma: self.uere.sigma(quality, &reported, &dop, true),
            dop,
            reported,
            satellites: None,
            speed_mps: None,
            course_deg: None,
            source: self.source,
            line,
        })
    }
}

impl FixReader for StonexReader {
    fn next_fix(&mut self) -> Result<Option<Fix>> {
        loop {
            let Some((line, text)) = self.lines.next_text(&mut self.report)? else {
                return Ok(None);
            };
            if !self.header_seen {
                self.header_seen = true;
                if !looks_like_row(&text) {
                    self.report.ignored_lines += 1;
                    continue;
                }
            }
            split(&text, separator_of(&text), &mut self.fields);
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

#[cfg(test)]
mod tests {
    use super::*;

    /// Degrees, minutes and seconds with a decimal comma or point; a west or minus sign; no
    /// minute of 60 or more.
    #[test]
    fn angles_in_degrees_minutes_seconds() {
        let v = dms("47 29 52,44").unwrap();
        assert!((v - (47.0 + 29.0 / 60.0 + 52.44 / 3600.0)).abs() < 1e-12);
        assert_eq!(dms("19 2 24.72 W").map(|v| v < 0.0), Some(true));
        assert_eq!(dms("-19 2 24.72").map(|v| v < 0.0), Some(true));
        assert_eq!(dms("19 62 0"), None);
    }

    /// The receiver's English date with a weekday; another language's month is refused.
    #[test]
    fn dates_with_a_weekday() {
        let t = parse_datetime("Mon. 14 Oct 2019 18:40:22").unwrap();
        assert_eq!(t, UtcTime::from_civil(2019, 10, 14, 18, 40, 22, 0).unwrap());
        assert!(parse_datetime("14 Okt 2019 18:40:22").is_none());
    }
}
