//! NMEA 0183 logs.
//!
//! Sentences read (any talker: GP, GN, GL, GA, GB, BD, GQ): `GGA` (time, position, quality,
//! satellites, HDOP, altitude above the geoid, geoid separation), `RMC` (time, status, position,
//! speed in knots, course, date ddmmyy, mode), `GNS` (time, position, per-system mode letters,
//! HDOP, altitude, separation), `GLL` (position, time, status), `GSA` (fix mode 1/2/3, PDOP, HDOP,
//! VDOP), `GST` (time, one-sigma latitude/longitude/altitude errors in metres), `VTG` (course,
//! speed), `ZDA` (time, day, month, year) and Garmin's `PGRME` (estimated horizontal and vertical
//! error in metres). Everything else (GSV, marine and proprietary sentences) is ignored.
//!
//! Every sentence's checksum (`*HH`, XOR of the bytes between `$` and `*`) must verify; a
//! sentence without one is treated as truncated. Sentences with the same time of day form one
//! epoch, and sentences without a time (GSA, VTG, PGRME) belong to the epoch in progress. An
//! epoch gives a fix when GGA, GNS, RMC or GLL reports a valid position. The date comes from RMC
//! or ZDA; between dated epochs it is carried forward, and a time of day that falls by more than
//! 12 hours is a midnight rollover. A GGA or GNS altitude without a geoid separation gets the
//! EGM2008 geoid height added (counted in the report).
//!
//! Why not the `nmea` crate (0.7): measured on the real Garmin log of
//! `../shared/data/real/gnss-nmea-nmeaparser` (58 100 lines, 4469 epochs; `cargo bench -p
//! lidarfuse-gnss --features peers --bench peers`, 2026-12-22, one thread of a 2-core AMD EPYC),
//! it refuses 8941 of the lines (`PGRME`, the receiver's own error estimate this reader turns
//! into sigmas, and `PGRMZ`) and parses one sentence at a time into a struct, with no epochs,
//! dates carried across midnight, sigmas or geoid: 19 ms for that, against 32 ms for this
//! reader's whole job from bytes to 4469 fixes. The sentence fields it would save us are the
//! smallest part of the work; the epoch assembly above it would stay ours either way.

use timebase::{GpsTime, UtcTime};

use super::csv::garbled;
use super::{FixReader, LineReader, ReadOptions, ReadReport};
use crate::accuracy::Uere;
use crate::fix::{Dop, Fix, FixQuality, Reported, SourceId, TimeBase};
use crate::formats::lines::Line;
use crate::formats::Format;
use crate::geodesy::{geoid_height_m, Geodetic};
use crate::{Error, Result};

/// Knots to metres per second.
const KNOT_MPS: f64 = 1852.0 / 3600.0;
/// Nanoseconds in a day.
const DAY_NS: i64 = 86_400_000_000_000;
/// Sentences without a timestamp of their own (GST, ZDA) join the epoch in progress when their
/// time is this close to it: some receivers stamp ZDA a few centiseconds later.
const SAME_EPOCH_NS: i64 = 500_000_000;
/// Epochs kept while waiting for the first date in a log; a log that gives no date by then
/// needs `ReadOptions::date`.
const MAX_UNDATED_EPOCHS: usize = 100_000;

/// Whether a line holds an NMEA sentence with a valid checksum (used for format detection).
pub(crate) fn looks_like_sentence(line: &str) -> bool {
    line.rfind('$')
        .is_some_and(|i| checked_body(&line[i..]).is_ok())
}

/// Whether a line has the shape of a sentence (`$` + talker and type + `,`... `*HH`),
/// whatever its checksum: for saying why a log was not recognised.
pub(crate) fn sentence_shaped(line: &str) -> bool {
    line.rfind('$').is_some_and(|i| {
        let s = &line[i + 1..];
        s.len() > 6
            && s.as_bytes()[..5].iter().all(u8::is_ascii_alphanumeric)
            && s.as_bytes()[5] == b','
            && s.contains('*')
    })
}

/// Why a sentence was refused.
enum Refused {
    NoChecksum,
    BadChecksum,
}

/// The body between `$` and `*` of a sentence whose checksum verifies.
fn checked_body(s: &str) -> std::result::Result<&str, Refused> {
    let s = s.trim_end();
    let body_end = s.rfind('*').ok_or(Refused::NoChecksum)?;
    let (body, sum) = (&s[1..body_end], &s[body_end + 1..]);
    if sum.len() != 2 {
        return Err(Refused::NoChecksum);
    }
    let want = u8::from_str_radix(sum, 16).map_err(|_| Refused::NoChecksum)?;
    let got = body.bytes().fold(0u8, |a, b| a ^ b);
    if got == want {
        Ok(body)
    } else {
        Err(Refused::BadChecksum)
    }
}

/// Time of day `hhmmss[.sss]` in nanoseconds.
fn time_of_day_ns(f: &str) -> Option<i64> {
    if f.len() < 6 || !f.is_char_boundary(6) {
        return None;
    }
    let (hms, frac) = f.split_at(6);
    if !hms.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    let n = |r: std::ops::Range<usize>| hms[r].parse::<i64>().ok();
    let (h, m, s) = (n(0..2)?, n(2..4)?, n(4..6)?);
    if h > 23 || m > 59 || s > 60 {
        return None;
    }
    let mut ns = ((h * 60 + m) * 60 + s) * 1_000_000_000;
    if let Some(digits) = frac.strip_prefix('.') {
        if !digits.bytes().all(|b| b.is_ascii_digit()) {
            return None;
        }
        let mut scale = 100_000_000;
        for d in digits.bytes().take(9) {
            ns += i64::from(d - b'0') * scale;
            scale /= 10;
        }
    } else if !frac.is_empty() {
        return None;
    }
    Some(ns)
}

/// `ddmm.mmmm` / `dddmm.mmmm` with its hemisphere letter, in signed degrees.
fn angle(value: &str, hemi: &str, max_deg: f64) -> Option<f64> {
    let v: f64 = value.parse().ok()?;
    if !v.is_finite() || v < 0.0 {
        return None;
    }
    let deg = (v / 100.0).floor();
    let min = v - deg * 100.0;
    if min >= 60.0 {
        return None;
    }
    let a = deg + min / 60.0;
    let signed = match hemi {
        "N" | "E" => a,
        "S" | "W" => -a,
        _ => return None,
    };
    (signed.abs() <= max_deg).then_some(signed)
}

fn num(f: Option<&&str>) -> Option<f64> {
    f.and_then(|s| s.parse::<f64>().ok())
        .filter(|v| v.is_finite())
}

/// A civil date.
type Date = (i32, u32, u32);

/// What one position sentence (GGA, GNS, RMC, GLL) reported.
#[derive(Clone, Copy, Default)]
struct PositionReport {
    /// Latitude and longitude, degrees, when the sentence reports a valid position.
    lat_lon: Option<(f64, f64)>,
    /// Fix quality; `None` when the sentence says there is no fix.
    quality: Option<FixQuality>,
    satellites: Option<u16>,
    hdop: Option<f64>,
    /// Altitude above the geoid, metres.
    altitude_m: Option<f64>,
    /// Geoid height above the ellipsoid, metres.
    geoid_separation_m: Option<f64>,
}

/// One epoch's sentences, merged.
#[derive(Default)]
struct Epoch {
    tod_ns: Option<i64>,
    line: u64,
    date: Option<Date>,
    /// What each position sentence of the epoch said.
    gga: Option<PositionReport>,
    gns: Option<PositionReport>,
    rmc: Option<PositionReport>,
    gll: Option<PositionReport>,
    gsa_mode: Option<u8>,
    dop: Dop,
    reported: Reported,
    speed_mps: Option<f64>,
    course_deg: Option<f64>,
    /// The latitude and longitude written with the most decimals among the epoch's valid
    /// position sentences, RMC winning ties. When GGA, GLL and RMC of one epoch disagree, RMC is
    /// the one that is right: a multiplexing chart plotter (gpsd's `bundg_zeus_9` log) sends
    /// GGA one cycle late under RMC's stamp.
    best_pos: Option<((f64, f64), usize)>,
    any: bool,
    /// A position sentence of the epoch was malformed: the epoch gives no fix (its other
    /// sentences would give one without the height or accuracy the malformed one held).
    garbled: bool,
}

impl Epoch {
    /// Offers a sentence's position for [`Epoch::best_pos`].
    fn offer(&mut self, p: Option<(f64, f64)>, digits: usize, rmc: bool) {
        let Some(p) = p else { return };
        let better = match self.best_pos {
            None => true,
            Some((_, d)) => digits > d || (digits == d && rmc),
        };
        if better {
            self.best_pos = Some((p, digits));
        }
    }
}

/// Decimal digits of the latitude field at `i`.
fn decimals(f: &[&str], i: usize) -> usize {
    f.get(i)
        .and_then(|s| s.split_once('.'))
        .map_or(0, |(_, d)| d.len())
}

/// A finished epoch waiting for its date.
struct Undated {
    epoch: Epoch,
}

/// Streams fixes out of an NMEA log.
pub struct NmeaReader {
    lines: LineReader,
    report: ReadReport,
    uere: Uere,
    source: SourceId,
    epoch: Epoch,
    /// Last date used and the time of day it was used at.
    date: Option<(Date, i64)>,
    undated: std::collections::VecDeque<Undated>,
    ready: std::collections::VecDeque<Fix>,
    fields: Vec<String>,
    done: bool,
}

impl NmeaReader {
    pub(crate) fn new(lines: LineReader, opts: &ReadOptions) -> NmeaReader {
        let report = ReadReport::new(lines.path(), Format::Nmea);
        NmeaReader {
            lines,
            report,
            uere: opts.uere.clone(),
            source: opts.source,
            epoch: Epoch::default(),
            date: opts.date.map(|d| (d, 0)),
            undated: Default::default(),
            ready: Default::default(),
            fields: Vec::new(),
            done: false,
        }
    }

    /// Reads lines until at least one fix is ready or the file ends.
    fn pump(&mut self) -> Result<()> {
        while self.ready.is_empty() && !self.done {
            let line_no;
            match self.lines.next_line()? {
                None => {
                    self.report.lines = self.lines.line_number();
                    self.finish_epoch()?;
                    self.flush_undated_at_end()?;
                    self.done = true;
                    break;
                }
                Some(Line::TooLong) => {
                    line_no = self.lines.line_number();
                    self.report
                        .warn("over-long line", line_no, || "skipped".into());
                }
                Some(Line::Text(text)) => {
                    let text = text.trim().to_string();
                    line_no = self.lines.line_number();
                    let Some(start) = text.rfind('$') else {
                        self.report.ignored_lines += 1;
                        continue;
                    };
                    if text[..start].contains('$') {
                        self.report.warn("truncated sentence", line_no, || {
                            "a sentence was cut short by the next one".into()
                        });
                    }
                    match checked_body(&text[start..]) {
                        Ok(body) => {
                            self.fields.clear();
                            self.fields.extend(body.split(',').map(str::to_string));
                        }
                        Err(Refused::NoChecksum) => {
                            self.report
                                .warn("truncated sentence", line_no, || "no checksum".into());
                            continue;
                        }
                        Err(Refused::BadChecksum) => {
                            self.report
                                .warn("bad checksum", line_no, || text.chars().take(40).collect());
                            continue;
                        }
                    }
                    self.sentence(line_no)?;
                }
            }
        }
        Ok(())
    }

    /// Merges one checked sentence (in `self.fields`) into the epoch.
    fn sentence(&mut self, line: u64) -> Result<()> {
        let fields = std::mem::take(&mut self.fields);
        let f: Vec<&str> = fields.iter().map(String::as_str).collect();
        let kind = if f[0].starts_with('P') {
            f[0]
        } else {
            f[0].get(2..).unwrap_or("")
        };
        let malformed = |r: &mut ReadReport, what: &str| {
            r.warn("malformed sentence", line, || format!("{}: {what}", f[0]));
        };
        match kind {
            "GGA" | "GNS" | "RMC" | "GLL" | "GST" | "ZDA" => {
                let t_idx = if kind == "GLL" { 5 } else { 1 };
                let Some(tod) = f.get(t_idx).and_then(|s| time_of_day_ns(s)) else {
                    if f.get(t_idx).is_some_and(|s| s.is_empty()) {
                        // An empty no-fix sentence (`$GPRMC,,V,...`).
                        self.report.ignored_lines += 1;
                    } else {
                        malformed(&mut self.report, "time of day");
                    }
                    self.fields = fields;
                    return Ok(());
                };
                let joins = matches!(kind, "GST" | "ZDA");
                match self.epoch.tod_ns {
                    Some(t) if t == tod || (joins && (t - tod).abs() <= SAME_EPOCH_NS) => {}
                    Some(_) => {
                        self.finish_epoch()?;
                        self.epoch.tod_ns = Some(tod);
                        self.epoch.line = line;
                    }
                    None => {
                        self.epoch.tod_ns = Some(tod);
                        if !self.epoch.any {
                            self.epoch.line = line;
                        }
                    }
                }
                self.epoch.any = true;
                match kind {
                    "GGA" => self.gga(&f, line),
                    "GNS" => self.gns(&f, line),
                    "RMC" => self.rmc(&f, line),
                    "GLL" => {
                        let ok = f.get(6) == Some(&"A") && f.get(7) != Some(&"N");
                        let pos = pos(&f, 1).filter(|_| ok);
                        self.epoch.offer(pos, decimals(&f, 1), false);
                        let quality = ok.then_some(FixQuality::Single);
                        self.epoch.gll = Some(PositionReport {
                            lat_lon: pos,
                            quality,
                            ..Default::default()
                        });
                    }
                    "GST" => {
                        let s = [num(f.get(7)), num(f.get(6)), num(f.get(8))];
                        if let [Some(lon), Some(lat), alt] = s {
                            self.epoch.reported.sigma_enu_m =
                                Some([lon, lat, alt.unwrap_or(f64::NAN)]);
                        }
                    }
                    _ => {
                        // ZDA: day, month, year.
                        let d = f.get(2).and_then(|s| s.parse().ok());
                        let m = f.get(3).and_then(|s| s.parse().ok());
                        let y = f.get(4).and_then(|s| s.parse().ok());
                        if let (Some(d), Some(m), Some(y)) = (d, m, y) {
                            self.epoch.date = Some((y, m, d));
                        }
                    }
                }
            }
            "GSA" => {
                self.epoch.any = true;
                if self.epoch.tod_ns.is_none() && self.epoch.line == 0 {
                    self.epoch.line = line;
                }
                self.epoch.gsa_mode = f.get(2).and_then(|s| s.parse().ok());
                let (p, h, v) = (num(f.get(15)), num(f.get(16)), num(f.get(17)));
                if p.is_some() || h.is_some() || v.is_some() {
                    self.epoch.dop = Dop {
                        pdop: p,
                        hdop: h,
                        vdop: v,
                    };
                }
            }
            "VTG" => {
                self.epoch.any = true;
                if let Some(c) = num(f.get(1)) {
                    self.epoch.course_deg.get_or_insert(c);
                }
                let kmh = num(f.get(7)).map(|v| v / 3.6);
                if let Some(s) = kmh.or(num(f.get(5)).map(|v| v * KNOT_MPS)) {
                    self.epoch.speed_mps.get_or_insert(s);
                }
            }
            "PGRME" => {
                self.epoch.reported.horizontal_m = num(f.get(1));
                self.epoch.reported.vertical_m = num(f.get(3));
            }
            _ => self.report.ignored_lines += 1,
        }
        self.fields = fields;
        Ok(())
    }

    fn gga(&mut self, f: &[&str], line: u64) {
        let Some(q) = f.get(6).and_then(|s| s.parse::<u8>().ok()) else {
            self.report
                .warn("malformed sentence", line, || "GGA: fix quality".into());
            return;
        };
        if let Some(what) = garbled(f, &[(8, "HDOP"), (9, "altitude"), (11, "geoid separation")]) {
            self.report
                .warn("malformed sentence", line, || format!("GGA: {what}"));
            self.epoch.garbled = true;
            return;
        }
        let p = pos(f, 2).filter(|_| q > 0);
        self.epoch.offer(p, decimals(f, 2), false);
        self.epoch.gga = Some(PositionReport {
            lat_lon: p,
            quality: FixQuality::from_gga(q),
            satellites: f.get(7).and_then(|s| s.parse().ok()),
            hdop: num(f.get(8)),
            altitude_m: num(f.get(9)),
            geoid_separation_m: num(f.get(11)),
        });
    }

    fn gns(&mut self, f: &[&str], line: u64) {
        if let Some(what) = garbled(f, &[(8, "HDOP"), (9, "altitude"), (10, "geoid separation")]) {
            self.report
                .warn("malformed sentence", line, || format!("GNS: {what}"));
            self.epoch.garbled = true;
            return;
        }
        let mode = f.get(6).copied().unwrap_or("");
        let best = mode
            .chars()
            .filter_map(FixQuality::from_mode_indicator)
            .max_by_key(|q| quality_rank(*q));
        let p = pos(f, 2).filter(|_| best.is_some());
        self.epoch.offer(p, decimals(f, 2), false);
        // Per-system GNS sentences (GPGNS, GLGNS) after the combined one carry no position.
        if p.is_some() || self.epoch.gns.is_none() {
            self.epoch.gns = Some(PositionReport {
                lat_lon: p,
                quality: best,
                satellites: f.get(7).and_then(|s| s.parse().ok()),
                hdop: num(f.get(8)),
                altitude_m: num(f.get(9)),
                geoid_separation_m: num(f.get(10)),
            });
        }
    }

    fn rmc(&mut self, f: &[&str], line: u64) {
        let valid = f.get(2) == Some(&"A");
        let mode = f.get(12).and_then(|s| s.chars().next());
        let q = match mode {
            Some(c) => FixQuality::from_mode_indicator(c),
            None => Some(FixQuality::Single),
        };
        let p = if valid && q.is_some() {
            pos(f, 3)
        } else {
            None
        };
        self.epoch.offer(p, decimals(f, 3), true);
        self.epoch.rmc = Some(PositionReport {
            lat_lon: p,
            quality: q,
            ..Default::default()
        });
        if let Some(s) = num(f.get(7)) {
            self.epoch.speed_mps = Some(s * KNOT_MPS);
        }
        if let Some(c) = num(f.get(8)) {
            self.epoch.course_deg = Some(c);
        }
        if let Some(d) = f.get(9).filter(|d| !d.is_empty()) {
            let date = (d.len() == 6 && d.bytes().all(|b| b.is_ascii_digit())).then(|| {
                let n = |r: std::ops::Range<usize>| d[r].parse::<u32>().unwrap_or(0);
                let yy = n(4..6) as i32;
                (
                    if yy < 80 { 2000 + yy } else { 1900 + yy },
                    n(2..4),
                    n(0..2),
                )
            });
            match date {
                Some(date) => self.epoch.date = Some(date),
                None => self
                    .report
                    .warn("malformed sentence", line, || format!("RMC: date {d:?}")),
            }
        }
    }

    /// Turns the epoch in progress into a fix (or a no-fix count) and starts a new one.
    fn finish_epoch(&mut self) -> Result<()> {
        let epoch = std::mem::take(&mut self.epoch);
        let Some(tod) = epoch.tod_ns else {
            return Ok(());
        };
        // A garbled epoch was counted as a warning already.
        if epoch.garbled || position_of(&epoch).is_none() {
            self.report.no_fix_epochs += u64::from(!epoch.garbled);
            // A dated no-fix epoch still tells the date.
            if let Some(d) = epoch.date {
                self.date = Some((d, tod));
            }
            return Ok(());
        }
        if epoch.date.is_none() && self.date.is_none() {
            if self.undated.len() >= MAX_UNDATED_EPOCHS {
                return Err(Error::Parse {
                    path: self.lines.path().to_path_buf(),
                    line: epoch.line,
                    message: "no date (RMC or ZDA) in the first 100000 epochs; give the date"
                        .into(),
                });
            }
            self.undated.push_back(Undated { epoch });
            return Ok(());
        }
        let date = self.date_for(&epoch, tod);
        // The first date also dates the epochs before it, going back across midnight.
        while let Some(u) = self.undated.pop_front() {
            let utod = u.epoch.tod_ns.unwrap_or(0);
            let back = if utod > tod { -1 } else { 0 };
            self.emit(u.epoch, shift_date(date, back), utod);
        }
        self.emit(epoch, date, tod);
        Ok(())
    }

    /// The date of an epoch: its own, else the last one carried forward over midnight.
    fn date_for(&mut self, epoch: &Epoch, tod: i64) -> Date {
        let date = match (epoch.date, self.date) {
            (Some(d), _) => d,
            (None, Some((d, last_tod))) if tod + DAY_NS / 2 < last_tod => shift_date(d, 1),
            (None, Some((d, _))) => d,
            (None, None) => (1980, 1, 6),
        };
        self.date = Some((date, tod));
        date
    }

    fn flush_undated_at_end(&mut self) -> Result<()> {
        if let Some(u) = self.undated.front() {
            return Err(Error::Parse {
                path: self.lines.path().to_path_buf(),
                line: u.epoch.line,
                message: format!(
                    "{} fixes but no date (RMC or ZDA) anywhere in the log; give the date",
                    self.undated.len()
                ),
            });
        }
        Ok(())
    }

    fn emit(&mut self, epoch: Epoch, date: Date, tod: i64) {
        let Some(utc) = UtcTime::from_civil(date.0, date.1, date.2, 0, 0, 0, 0) else {
            self.report.warn("malformed sentence", epoch.line, || {
                format!("date {date:?}")
            });
            return;
        };
        let utc = utc.add_nanos(tod);
        let Some((r, quality)) = position_of(&epoch) else {
            return;
        };
        let Some((lat, lon)) = epoch.best_pos.map(|(p, _)| p).or(r.lat_lon) else {
            return;
        };
        let (alt, sep, sats, hdop) = (r.altitude_m, r.geoid_separation_m, r.satellites, r.hdop);
        let two_d = epoch.gsa_mode == Some(2);
        let height = match (alt, sep) {
            (Some(a), Some(s)) if !two_d => Some(a + s),
            (Some(a), None) if !two_d => {
                self.report.geoid_model_fixes += 1;
                Some(a + geoid_height_m(lat, lon))
            }
            _ => None,
        };
        let mut dop = epoch.dop;
        if dop.hdop.is_none() {
            dop.hdop = hdop;
        }
        let sigma = self
            .uere
            .sigma(quality, &epoch.reported, &dop, height.is_some());
        self.ready.push_back(Fix {
            time: GpsTime::from_utc(utc),
            time_base: TimeBase::Utc,
            position: Geodetic {
                lat_deg: lat,
                lon_deg: lon,
                height_m: height.unwrap_or(0.0),
            },
            quality,
            sigma,
            dop,
            reported: epoch.reported,
            satellites: sats,
            speed_mps: epoch.speed_mps,
            course_deg: epoch.course_deg,
            source: self.source,
            line: epoch.line,
        });
    }
}

/// The epoch's position report and quality: GGA first (it has height and quality), then GNS,
/// RMC, GLL. A GGA that says "no fix" vetoes the others. (The latitude and longitude emitted are
/// [`Epoch::best_pos`].)
fn position_of(e: &Epoch) -> Option<(PositionReport, FixQuality)> {
    if let Some(r) = e.gga {
        r.lat_lon?;
        return Some((r, r.quality?));
    }
    [e.gns, e.rmc, e.gll]
        .into_iter()
        .flatten()
        .find(|r| r.lat_lon.is_some() && r.quality.is_some())
        .and_then(|r| Some((r, r.quality?)))
}

/// Latitude and longitude from the four fields starting at `i`.
fn pos(f: &[&str], i: usize) -> Option<(f64, f64)> {
    let lat = angle(f.get(i)?, f.get(i + 1)?, 90.0)?;
    let lon = angle(f.get(i + 2)?, f.get(i + 3)?, 180.0)?;
    Some((lat, lon))
}

/// Orders qualities from worst to best for picking the best GNS system mode.
fn quality_rank(q: FixQuality) -> u8 {
    match q {
        FixQuality::Estimated | FixQuality::Manual | FixQuality::Unknown => 0,
        FixQuality::Single => 1,
        FixQuality::Dgps => 2,
        FixQuality::Ppp => 3,
        FixQuality::RtkFloat => 4,
        FixQuality::RtkFixed => 5,
    }
}

/// A date moved by `days`.
fn shift_date(d: Date, days: i64) -> Date {
    let Some(t) = UtcTime::from_civil(d.0, d.1, d.2, 0, 0, 0, 0) else {
        return d;
    };
    let s = t.as_nanos() / 1_000_000_000 + days * 86_400;
    civil_from_unix_days(s.div_euclid(86_400))
}

/// Civil date of a day count since 1970-01-01 (Howard Hinnant's days-to-civil algorithm).
fn civil_from_unix_days(z: i64) -> Date {
    let z = z + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = (doy - (153 * mp + 2) / 5 + 1) as u32;
    let m = if mp < 10 { mp + 3 } else { mp - 9 } as u32;
    let y = (yoe + era * 400 + i64::from(m <= 2)) as i32;
    (y, m, d)
}

impl FixReader for NmeaReader {
    fn next_fix(&mut self) -> Result<Option<Fix>> {
        self.pump()?;
        let fix = self.ready.pop_front();
        if fix.is_some() {
            self.report.fixes += 1;
        }
        self.report.lines = self.lines.line_number();
        Ok(fix)
    }

    fn report(&self) -> &ReadReport {
        &self.report
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fields() {
        assert_eq!(
            time_of_day_ns("235647.05"),
            Some(((23 * 60 + 56) * 60 + 47) * 1_000_000_000 + 50_000_000)
        );
        assert_eq!(time_of_day_ns("2356"), None);
        assert_eq!(time_of_day_ns("246000"), None);
        let lat = angle("4404.1295864", "N", 90.0).unwrap();
        assert!((lat - (44.0 + 4.1295864 / 60.0)).abs() < 1e-12);
        assert_eq!(
            angle("12118.8685453", "W", 180.0).map(|v| v < 0.0),
            Some(true)
        );
        assert_eq!(angle("4475.0", "N", 90.0), None);
        assert_eq!(shift_date((2005, 9, 25), 1), (2005, 9, 26));
        assert_eq!(shift_date((2016, 3, 1), -1), (2016, 2, 29));
        assert_eq!(shift_date((2019, 12, 31), 1), (2020, 1, 1));
    }

    #[test]
    fn checksums() {
        assert!(checked_body("$GPGSA,A,3,09,23,08,11,27,28,,,,,,,2.5,1.2,2.2*39").is_ok());
        assert!(matches!(
            checked_body("$GPGSA,A,3,09,23,08,11,27,28,,,,,,,2.5,1.2,2.2*38"),
            Err(Refused::BadChecksum)
        ));
        assert!(matches!(
            checked_body("$GPGSA,A,3,09,23,08,11"),
            Err(Refused::NoChecksum)
        ));
    }
}
