//! The CSV export of the Android app GPS Logger (BasicAirData).
//!
//! Layout (the app's export, as the thesis's phone logs have it): a header
//! `type,date time,latitude,longitude,accuracy(m),altitude(m),geoid_height(m),speed(m/s),bearing(deg),sat_used,sat_inview,name,desc`,
//! then one row per point. `type` is `T` for a track point and `W` for a placemark (skipped and
//! counted). Time is UTC `yyyy-MM-dd HH:mm:ss[.SSS]`. Accuracy is Android's horizontal 68 %
//! radius in whole metres. `altitude(m)` is above the geoid when `geoid_height(m)` is given (the
//! app's EGM96 correction), so the ellipsoidal height is their sum; without it, the altitude is
//! taken as ellipsoidal (what Android reports). Columns are found by name, so reordered exports
//! and re-saves with `;` and decimal commas read the same.

use timebase::GpsTime;

use super::csv::{iso8601, number, separator_of, split};
use super::{FixReader, Format, LineReader, ReadOptions, ReadReport};
use crate::accuracy::Uere;
use crate::fix::{Dop, Fix, FixQuality, Reported, SourceId, TimeBase};
use crate::geodesy::Geodetic;
use crate::{Error, Result};

/// Column indices found in the header.
struct Columns {
    kind: Option<usize>,
    time: usize,
    lat: usize,
    lon: usize,
    accuracy: Option<usize>,
    altitude: Option<usize>,
    geoid: Option<usize>,
    speed: Option<usize>,
    bearing: Option<usize>,
    sats: Option<usize>,
}

/// Streams fixes out of a GPS Logger CSV.
pub struct GpsLoggerReader {
    lines: LineReader,
    report: ReadReport,
    uere: Uere,
    source: SourceId,
    cols: Option<Columns>,
    sep: char,
    fields: Vec<String>,
}

impl GpsLoggerReader {
    pub(crate) fn new(lines: LineReader, opts: &ReadOptions) -> Result<GpsLoggerReader> {
        Ok(GpsLoggerReader {
            report: ReadReport::new(lines.path(), Format::GpsLoggerCsv),
            lines,
            uere: opts.uere.clone(),
            source: opts.source,
            cols: None,
            sep: ',',
            fields: Vec::new(),
        })
    }

    fn header(&mut self, text: &str, line: u64) -> Result<()> {
        self.sep = separator_of(text);
        split(text, self.sep, &mut self.fields);
        let names: Vec<String> = self.fields.iter().map(|s| s.to_ascii_lowercase()).collect();
        let find = |want: &str| {
            names
                .iter()
                .position(|n| n == want || n.starts_with(&format!("{want}(")))
        };
        let need = |want: &str| {
            find(want).ok_or_else(|| Error::Parse {
                path: self.lines.path().to_path_buf(),
                line,
                message: format!("GPS Logger header has no {want:?} column"),
            })
        };
        self.cols = Some(Columns {
            kind: find("type"),
            time: need("date time").or_else(|_| need("time"))?,
            lat: need("latitude")?,
            lon: need("longitude")?,
            accuracy: find("accuracy"),
            altitude: find("altitude"),
            geoid: find("geoid_height"),
            speed: find("speed"),
            bearing: find("bearing"),
            sats: find("sat_used"),
        });
        Ok(())
    }

    fn row(&mut self, line: u64) -> Option<Fix> {
        let c = self.cols.as_ref()?;
        let f = &self.fields;
        let get = |i: Option<usize>| i.and_then(|i| f.get(i)).and_then(|s| number(s));
        if let Some(k) = c.kind.and_then(|i| f.get(i)) {
            if k.eq_ignore_ascii_case("W") {
                self.report
                    .warn("placemark row", line, || "W row skipped".into());
                return None;
            }
        }
        let numbers: Vec<(usize, &str)> = [
            (c.altitude, "altitude"),
            (c.geoid, "geoid_height"),
            (c.accuracy, "accuracy"),
            (c.speed, "speed"),
            (c.bearing, "bearing"),
        ]
        .into_iter()
        .filter_map(|(i, name)| Some((i?, name)))
        .collect();
        if let Some(what) = super::csv::garbled(f, &numbers) {
            self.report.warn("bad number", line, || what);
            return None;
        }
        let Some((utc, _)) = f.get(c.time).and_then(|s| iso8601(s)) else {
            self.report
                .warn("bad time", line, || format!("{:?}", f.get(c.time)));
            return None;
        };
        let (Some(lat), Some(lon)) = (get(Some(c.lat)), get(Some(c.lon))) else {
            self.report
                .warn("bad latitude/longitude", line, || "empty or NaN".into());
            return None;
        };
        let position = Geodetic {
            lat_deg: lat,
            lon_deg: lon,
            height_m: 0.0,
        };
        if !position.is_valid() {
            self.report
                .warn("bad latitude/longitude", line, || format!("{lat}, {lon}"));
            return None;
        }
        let height = get(c.altitude).map(|a| a + get(c.geoid).unwrap_or(0.0));
        let reported = Reported {
            horizontal_m: get(c.accuracy),
            ..Default::default()
        };
        let dop = Dop::default();
        let quality = FixQuality::Unknown;
        Some(Fix {
            time: GpsTime::from_utc(utc),
            time_base: TimeBase::Utc,
            position: Geodetic {
                height_m: height.unwrap_or(0.0),
                ..position
            },
            quality,
            sigma: self.uere.sigma(quality, &reported, &dop, height.is_some()),
            dop,
            reported,
            satellites: get(c.sats).map(|v| v as u16),
            speed_mps: get(c.speed),
            course_deg: get(c.bearing),
            source: self.source,
            line,
        })
    }
}

impl FixReader for GpsLoggerReader {
    fn next_fix(&mut self) -> Result<Option<Fix>> {
        loop {
            let Some((line, text)) = self.lines.next_text(&mut self.report)? else {
                return Ok(None);
            };
            if self.cols.is_none() {
                self.header(&text, line)?;
                self.report.ignored_lines += 1;
                continue;
            }
            split(&text, self.sep, &mut self.fields);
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
