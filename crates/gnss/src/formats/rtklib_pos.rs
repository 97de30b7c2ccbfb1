//! RTKLIB solution files (`.pos`, from rnx2rtkp or RTKPOST).
//!
//! Layout (RTKLIB manual, appendix "solution file format"): header lines start with `%`; the
//! last one names the columns. Each row is: time, as `yyyy/mm/dd hh:mm:ss.sss` or as GPS week
//! and seconds of week, in the time system the column header names (`GPST`, `UTC` or `JST`);
//! then either latitude and longitude in degrees (or `d m s` when the header says
//! `latitude(d'")`) and height in metres, or ECEF `x-ecef(m) y-ecef(m) z-ecef(m)`; then `Q`
//! (1 fix, 2 float, 3 SBAS, 4 DGPS, 5 single, 6 PPP), `ns`, and the standard deviations
//! `sdn sde sdu sdne sdeu sdun` (or `sdx sdy sdz sdxy sdyz sdzx`, the cross terms written as
//! `sign(c) * sqrt(|c|)`), `age`, `ratio`.
//!
//! Heights are ellipsoidal unless the header says `height=...geodetic`, in which case they are
//! orthometric with no separation given; the EGM2008 geoid height is then added (counted).

use nalgebra::Matrix3;
use timebase::{GpsTime, UtcTime};

use super::csv::number;
use super::stonex_csv::dms;
use super::{gps_from_civil, FixReader, Format, LineReader, ReadOptions, ReadReport};
use crate::accuracy::Uere;
use crate::fix::{Dop, Fix, FixQuality, Reported, SourceId, TimeBase};
use crate::geodesy::{geoid_height_m, EnuFrame, Geodetic};
use crate::{Error, Result};

/// Japan standard time minus UTC, nanoseconds.
const JST_OFFSET_NS: i64 = 9 * 3_600_000_000_000;

/// A GPS-week count read as if it were UTC seconds since the GPS epoch.
fn civil_as_utc(g: GpsTime) -> UtcTime {
    UtcTime::from_nanos(g.as_nanos() + super::GPS_EPOCH_UNIX_NS)
}

/// Which time system the rows are in.
#[derive(Clone, Copy)]
enum Clock {
    Gpst,
    Utc,
    /// Japan standard time, UTC + 9 h.
    Jst,
}

/// Streams fixes out of an RTKLIB solution file.
pub struct RtklibReader {
    lines: LineReader,
    report: ReadReport,
    uere: Uere,
    source: SourceId,
    clock: Clock,
    ecef: bool,
    dms: bool,
    geodetic_height: bool,
    columns_seen: bool,
}

impl RtklibReader {
    pub(crate) fn new(lines: LineReader, opts: &ReadOptions) -> Result<RtklibReader> {
        Ok(RtklibReader {
            report: ReadReport::new(lines.path(), Format::RtklibPos),
            lines,
            uere: opts.uere.clone(),
            source: opts.source,
            clock: Clock::Gpst,
            ecef: false,
            dms: false,
            geodetic_height: false,
            columns_seen: false,
        })
    }

    fn header(&mut self, text: &str, line: u64) -> Result<()> {
        self.report.ignored_lines += 1;
        let lower = text.to_ascii_lowercase();
        if lower.contains("height=") && lower.contains("geodetic") {
            self.geodetic_height = true;
        }
        let is_columns =
            lower.contains("latitude") || lower.contains("x-ecef") || lower.contains("e-baseline");
        if !is_columns {
            return Ok(());
        }
        if lower.contains("e-baseline") {
            return Err(Error::Parse {
                path: self.lines.path().to_path_buf(),
                line,
                message: "RTKLIB baseline (ENU) solutions have no absolute position; export lat/lon/height or ECEF".into(),
            });
        }
        self.columns_seen = true;
        self.ecef = lower.contains("x-ecef");
        self.dms = lower.contains("latitude(d'");
        let first = lower
            .trim_start_matches('%')
            .split_whitespace()
            .next()
            .unwrap_or("");
        self.clock = match first {
            "utc" => Clock::Utc,
            "jst" => Clock::Jst,
            _ => Clock::Gpst,
        };
        Ok(())
    }

    fn row(&mut self, text: &str, line: u64) -> Option<Fix> {
        let tok: Vec<&str> = text.split_whitespace().collect();
        let bad = |r: &mut ReadReport, what: &str| {
            r.warn("malformed row", line, || what.to_string());
        };
        if tok.len() < 2 {
            bad(&mut self.report, "too few columns");
            return None;
        }
        let time = self.time(tok[0], tok[1]);
        let Some((time, base)) = time else {
            bad(&mut self.report, &format!("time {:?} {:?}", tok[0], tok[1]));
            return None;
        };
        let rest = &tok[2..];
        let (position, after, rotate) = if self.ecef {
            let v: Option<Vec<f64>> = rest.get(..3)?.iter().map(|s| number(s)).collect();
            let Some(v) = v else {
                bad(&mut self.report, "ECEF");
                return None;
            };
            let g = Geodetic::from_ecef([v[0], v[1], v[2]]);
            (g, 3, true)
        } else if self.dms {
            let lat = dms(&rest.get(..3)?.join(" "));
            let lon = dms(&rest.get(3..6)?.join(" "));
            let h = rest.get(6).and_then(|s| number(s));
            let (Some(lat), Some(lon), Some(h)) = (lat, lon, h) else {
                bad(&mut self.report, "latitude/longitude/height");
                return None;
            };
            (
                Geodetic {
                    lat_deg: lat,
                    lon_deg: lon,
                    height_m: h,
                },
                7,
                false,
            )
        } else {
            let v: Option<Vec<f64>> = rest
                .get(..3)
                .map(|r| r.iter().map(|s| number(s)).collect())
                .unwrap_or(None);
            let Some(v) = v else {
                bad(&mut self.report, "latitude/longitude/height");
                return None;
            };
            (
                Geodetic {
                    lat_deg: v[0],
                    lon_deg: v[1],
                    height_m: v[2],
                },
                3,
                false,
            )
        };
        if !position.is_valid() {
            bad(&mut self.report, "position out of range");
            return None;
        }
        let num = |i: usize| rest.get(after + i).and_then(|s| number(s));
        let Some(q) = num(0).and_then(|q| FixQuality::from_rtklib_q(q as u8)) else {
            bad(&mut self.report, "quality flag Q");
            return None;
        };
        let mut position = position;
        if self.geodetic_height {
            self.report.geoid_model_fixes += 1;
            position.height_m += geoid_height_m(position.lat_deg, position.lon_deg);
        }
        let sd: Vec<f64> = (2..8).map(|i| num(i).unwrap_or(f64::NAN)).collect();
        let sigma_enu = if rotate {
            // Cross terms are written as sign(c) * sqrt(|c|).
            let c = |s: f64| if s.is_nan() { 0.0 } else { s.signum() * s * s };
            let cov = Matrix3::new(
                c(sd[0]),
                c(sd[3]),
                c(sd[5]),
                c(sd[3]),
                c(sd[1]),
                c(sd[4]),
                c(sd[5]),
                c(sd[4]),
                c(sd[2]),
            );
            let r = EnuFrame::new(position).rotation();
            let enu = r * cov * r.transpose();
            [enu[(0, 0)].sqrt(), enu[(1, 1)].sqrt(), enu[(2, 2)].sqrt()]
        } else {
            [sd[1], sd[0], sd[2]]
        };
        let reported = Reported {
            sigma_enu_m: sigma_enu.iter().all(|v| v.is_finite()).then_some(sigma_enu),
            ..Default::default()
        };
        let dop = Dop::default();
        Some(Fix {
            time,
            time_base: base,
            position,
            quality: q,
            sigma: self.uere.sigma(q, &reported, &dop, true),
            dop,
            reported,
            satellites: num(1).map(|v| v as u16),
            speed_mps: None,
            course_deg: None,
            source: self.source,
            line,
        })
    }

    fn time(&self, a: &str, b: &str) -> Option<(GpsTime, TimeBase)> {
        if !a.contains('/') {
            let week: u32 = a.parse().ok()?;
            let tow = number(b)?;
            if !(0.0..604_800.0).contains(&tow) {
                return None;
            }
            let g = GpsTime::from_week_seconds(week, tow);
            return Some(match self.clock {
                Clock::Gpst => (g, TimeBase::Gps),
                // A week/seconds pair in UTC counts UTC seconds from the GPS epoch.
                Clock::Utc => (GpsTime::from_utc(civil_as_utc(g)), TimeBase::Utc),
                Clock::Jst => (
                    GpsTime::from_utc(civil_as_utc(g).add_nanos(-JST_OFFSET_NS)),
                    TimeBase::Utc,
                ),
            });
        }
        let mut d = a.split('/');
        let y: i32 = d.next()?.parse().ok()?;
        let m: u32 = d.next()?.parse().ok()?;
        let day: u32 = d.next()?.parse().ok()?;
        let mut hms = b.split(':');
        let h: u32 = hms.next()?.parse().ok()?;
        let mi: u32 = hms.next()?.parse().ok()?;
        let s = number(hms.next()?)?;
        let whole = s.floor();
        let utc_like = UtcTime::from_civil(y, m, day, h, mi, whole as u32, 0)?
            .add_nanos(((s - whole) * 1e9).round() as i64);
        Some(match self.clock {
            // A civil GPST date: the same arithmetic as UTC, without leap seconds.
            Clock::Gpst => (gps_from_civil(utc_like), TimeBase::Gps),
            Clock::Utc => (GpsTime::from_utc(utc_like), TimeBase::Utc),
            Clock::Jst => (
                GpsTime::from_utc(utc_like.add_nanos(-9 * 3_600_000_000_000)),
                TimeBase::Utc,
            ),
        })
    }
}

impl FixReader for RtklibReader {
    fn next_fix(&mut self) -> Result<Option<Fix>> {
        loop {
            let Some((line, text)) = self.lines.next_text(&mut self.report)? else {
                return Ok(None);
            };
            if text.starts_with('%') {
                self.header(&text, line)?;
                continue;
            }
            if let Some(fix) = self.row(&text, line) {
                self.report.fixes += 1;
                return Ok(Some(fix));
            }
        }
    }

    fn report(&self) -> &ReadReport {
        &self.report
    }
}
