//! The NMEA sentences a Velodyne forwards in its position packets: `$GPRMC` (time, date,
//! position, speed) and `$GPGGA` (time of day, fix quality, altitude).
//!
//! This is a deliberately small reader for those two sentences (any talker) with checksum
//! verification; full GNSS log parsing lives in the `gnss` crate, which this crate does not
//! depend on.

use timebase::UtcTime;

/// A recommended-minimum sentence (RMC) from a position packet.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Rmc {
    /// UTC time and date of the fix (the whole second the receiver reports).
    pub time: UtcTime,
    /// Status `A` (valid); `V` is a warning (no fix).
    pub valid: bool,
    /// Latitude in degrees, north positive (WGS84).
    pub lat_deg: f64,
    /// Longitude in degrees, east positive (WGS84).
    pub lon_deg: f64,
    /// Speed over ground in knots.
    pub speed_kn: f64,
    /// Course over ground in degrees from true north, if given.
    pub course_deg: Option<f64>,
}

/// A fix-data sentence (GGA) from a position packet.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Gga {
    /// UTC time of day in seconds since midnight.
    pub seconds_of_day: f64,
    /// Fix quality (0 none, 1 single, 2 DGPS, 4 RTK fixed, 5 RTK float).
    pub quality: u8,
    /// Latitude in degrees, north positive.
    pub lat_deg: f64,
    /// Longitude in degrees, east positive.
    pub lon_deg: f64,
    /// Altitude above mean sea level (geoid) in metres.
    pub altitude_msl_m: f64,
}

/// A sentence read from a position packet.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub enum Sentence {
    /// `$xxRMC`.
    Rmc(Rmc),
    /// `$xxGGA`.
    Gga(Gga),
}

/// Why a sentence was not read.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum NmeaError {
    /// No `*hh` checksum, or it does not match.
    #[error("checksum missing or wrong")]
    Checksum,
    /// A sentence other than RMC or GGA.
    #[error("unsupported sentence {0}")]
    Unsupported(String),
    /// A field could not be read.
    #[error("bad field {0}")]
    Field(&'static str),
}

/// Verifies the checksum and returns the body between `$` and `*`.
///
/// ```
/// let s = "$GPRMC,220632,A,3707.8324,N,12139.2864,W,000.0,144.7,111212,013.8,E,D*09";
/// assert!(lidarfuse_vlp16::nmea::checked_body(s).is_ok());
/// assert!(lidarfuse_vlp16::nmea::checked_body(&s.replace("*09", "*08")).is_err());
/// ```
pub fn checked_body(sentence: &str) -> Result<&str, NmeaError> {
    let s = sentence.trim_end();
    let s = s.strip_prefix('$').ok_or(NmeaError::Checksum)?;
    let (body, sum) = s.rsplit_once('*').ok_or(NmeaError::Checksum)?;
    let want = u8::from_str_radix(sum.get(..2).ok_or(NmeaError::Checksum)?, 16)
        .map_err(|_| NmeaError::Checksum)?;
    let got = body.bytes().fold(0u8, |a, b| a ^ b);
    if got == want {
        Ok(body)
    } else {
        Err(NmeaError::Checksum)
    }
}

/// Parses an RMC or GGA sentence (checksum required).
///
/// ```
/// use lidarfuse_vlp16::nmea::{parse, Sentence};
/// let s = "$GPRMC,081802.00,A,3649.7478558,N,00224.4542928,W,0.034,212.5,210116,0.0,E,A*2E";
/// let Sentence::Rmc(r) = parse(s).unwrap() else { panic!() };
/// assert_eq!(r.time, timebase::UtcTime::from_civil(2016, 1, 21, 8, 18, 2, 0).unwrap());
/// assert!((r.lat_deg - 36.829130930).abs() < 1e-9);
/// assert!((r.lon_deg + 2.407571547).abs() < 1e-9);
/// ```
pub fn parse(sentence: &str) -> Result<Sentence, NmeaError> {
    let body = checked_body(sentence)?;
    let mut f = body.split(',');
    let kind = f.next().unwrap_or_default();
    let fields: Vec<&str> = f.collect();
    let get = |i: usize| fields.get(i).copied().unwrap_or("");
    match kind.get(2..) {
        Some("RMC") => {
            let (h, m, sec, ns) = hms(get(0)).ok_or(NmeaError::Field("RMC time"))?;
            let date = get(8);
            if date.len() != 6 {
                return Err(NmeaError::Field("RMC date"));
            }
            let num = |r: std::ops::Range<usize>| date[r].parse::<u32>().ok();
            let (d, mo, y) = (
                num(0..2).ok_or(NmeaError::Field("RMC date"))?,
                num(2..4).ok_or(NmeaError::Field("RMC date"))?,
                num(4..6).ok_or(NmeaError::Field("RMC date"))?,
            );
            // Two-digit years: 80..99 are 1980-1999 (GPS began in 1980), else 20xx.
            let year = if y >= 80 { 1900 + y } else { 2000 + y } as i32;
            let time = UtcTime::from_civil(year, mo, d, h, m, sec, ns)
                .ok_or(NmeaError::Field("RMC date"))?;
            Ok(Sentence::Rmc(Rmc {
                time,
                valid: get(1) == "A",
                lat_deg: coord(get(2), get(3), 2).ok_or(NmeaError::Field("RMC latitude"))?,
                lon_deg: coord(get(4), get(5), 3).ok_or(NmeaError::Field("RMC longitude"))?,
                speed_kn: get(6).parse().unwrap_or(0.0),
                course_deg: get(7).parse().ok(),
            }))
        }
        Some("GGA") => {
            let (h, m, sec, ns) = hms(get(0)).ok_or(NmeaError::Field("GGA time"))?;
            Ok(Sentence::Gga(Gga {
                seconds_of_day: f64::from(h * 3600 + m * 60 + sec) + f64::from(ns) * 1e-9,
                quality: get(5)
                    .parse()
                    .map_err(|_| NmeaError::Field("GGA quality"))?,
                lat_deg: coord(get(1), get(2), 2).unwrap_or(f64::NAN),
                lon_deg: coord(get(3), get(4), 3).unwrap_or(f64::NAN),
                altitude_msl_m: get(8).parse().unwrap_or(f64::NAN),
            }))
        }
        _ => Err(NmeaError::Unsupported(kind.to_string())),
    }
}

/// `hhmmss[.sss]` to (hour, minute, second, nanoseconds).
fn hms(s: &str) -> Option<(u32, u32, u32, u32)> {
    if s.len() < 6 || !s.is_char_boundary(6) {
        return None;
    }
    let h = s[0..2].parse().ok()?;
    let m = s[2..4].parse().ok()?;
    let sec = s[4..6].parse().ok()?;
    let ns = match s.get(6..) {
        Some("") | None => 0,
        Some(frac) => {
            let frac = frac.strip_prefix('.')?;
            if frac.is_empty() || frac.len() > 9 || !frac.bytes().all(|b| b.is_ascii_digit()) {
                return None;
            }
            frac.parse::<u32>().ok()? * 10u32.pow(9 - frac.len() as u32)
        }
    };
    (h < 24 && m < 60 && sec < 61).then_some((h, m, sec, ns))
}

/// `dddmm.mmmm` plus hemisphere to signed degrees.
fn coord(value: &str, hemi: &str, deg_digits: usize) -> Option<f64> {
    if value.len() < deg_digits + 2 || !value.is_char_boundary(deg_digits) {
        return None;
    }
    let deg: f64 = value[..deg_digits].parse().ok()?;
    let min: f64 = value[deg_digits..].parse().ok()?;
    let v = deg + min / 60.0;
    match hemi {
        "N" | "E" => Some(v),
        "S" | "W" => Some(-v),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn monterey_rmc() {
        // VeloView Monterey capture, position packet 0 (SOURCE.md).
        let s = "$GPRMC,220632,A,3707.8324,N,12139.2864,W,000.0,144.7,111212,013.8,E,D*09";
        let Sentence::Rmc(r) = parse(s).unwrap() else {
            panic!("not RMC")
        };
        assert_eq!(r.time.to_string(), "2012-12-11T22:06:32.000000Z");
        assert!(r.valid);
        assert!((r.lat_deg - (37.0 + 7.8324 / 60.0)).abs() < 1e-12);
        assert!((r.lon_deg + (121.0 + 39.2864 / 60.0)).abs() < 1e-12);
        assert_eq!(r.course_deg, Some(144.7));
    }

    #[test]
    fn rejects_garbage_without_panic() {
        for s in [
            "",
            "$",
            "$GPRMC*00",
            "$GPRMC,12,A*7F",
            "GPRMC,,",
            "$GPGGA,ü*00",
        ] {
            assert!(parse(s).is_err(), "{s}");
        }
    }
}
