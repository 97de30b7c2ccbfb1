//! GNSS topics of a ROS recording (MCAP, rosbag2 SQLite, ROS 1 bag), through the `bags` crate.
//!
//! Two message types are read:
//! * `nmea_msgs/msg/Sentence`: the receiver's own sentences, through the NMEA reader (so GGA
//!   quality, GST sigmas and RMC dates count as in a log file). Preferred where a recording has
//!   both: the receiver's time and its quality flags say more than a NavSatFix.
//! * `sensor_msgs/msg/NavSatFix`: time from the header stamp (UTC, the driver's clock; the log
//!   time when the stamp is zero), ellipsoidal altitude. The covariance type is taken at its
//!   word: **known** or **diagonal known** give the receiver's sigmas (the square roots of the
//!   east, north, up variances); **approximated** (a driver's guess from HDOP) gives the same
//!   figures marked as an accuracy figure, not the receiver's estimate; **unknown** gives the
//!   default sigma of the fix's quality. Status -1 is an epoch without a fix; 0 is a single
//!   fix, 1 (SBAS) DGPS, 2 (GBAS) RTK: float, or fixed when the known horizontal sigma is
//!   within [`RTK_FIXED_SIGMA_M`] (NavSatFix does not tell them apart).
//!
//! Line numbers in messages and [`Fix::line`] are message numbers on the topic, from 1.

use std::io::{BufRead, Read};
use std::path::{Path, PathBuf};

use bags::msg::{decode_sentence, Kind, NavSatFix};
use bags::BagReader;
use timebase::GpsTime;

use super::{FixReader, LineReader, ReadOptions, ReadReport};
use crate::accuracy::Uere;
use crate::fix::{Dop, Fix, FixQuality, Reported, Sigma, SigmaOrigin, SourceId, TimeBase};
use crate::geodesy::Geodetic;
use crate::{Error, Result};

/// Largest horizontal sigma (metres, radial) of a GBAS NavSatFix taken as an RTK fixed
/// solution; above it, RTK float.
pub const RTK_FIXED_SIGMA_M: f64 = 0.05;

/// Opens the GNSS topic of a recording: the one named, else its NMEA sentences, else its
/// NavSatFix.
pub(crate) fn open(path: &Path, opts: &ReadOptions) -> Result<Box<dyn FixReader>> {
    let mut bag = BagReader::open(path).map_err(|e| bag_error(path, e))?;
    let topic = match opts.topic.as_deref() {
        Some(name) => bag.choose(Some(name), Kind::is_gnss, "GNSS", "--gnss-topic"),
        None => bag
            .choose(None, |k| k == Kind::NmeaSentence, "NMEA", "--gnss-topic")
            .and_then(|t| match t.is_empty() {
                true => bag.choose(None, |k| k == Kind::NavSatFix, "NavSatFix", "--gnss-topic"),
                false => Ok(t),
            }),
    }
    .map_err(|e| bag_error(path, e))?;
    let Some(&t) = topic.first() else {
        return Err(Error::NoFixes {
            path: path.to_path_buf(),
            lines: 0,
            detail: "the recording has no NavSatFix or nmea_msgs/Sentence topic".into(),
        });
    };
    bag.select(&[t]);
    let kind = bag.topics()[t].kind;
    let encoding = bag.topics()[t].encoding_or_cdr();
    Ok(match kind {
        Kind::NmeaSentence => {
            let sentences = Sentences {
                bag,
                encoding,
                path: path.to_path_buf(),
                pending: Vec::new(),
                at: 0,
            };
            let lines = LineReader::new(std::io::BufReader::new(sentences), path);
            Box::new(super::nmea::NmeaReader::new(lines, opts))
        }
        _ => Box::new(NavSatFixReader {
            bag,
            encoding,
            report: ReadReport::new(path, super::Format::Bag),
            uere: opts.uere.clone(),
            source: opts.source,
        }),
    })
}

/// A bag's error as gnss's: the bag's own message names the file and place.
fn bag_error(path: &Path, e: bags::Error) -> Error {
    Error::Bag {
        path: path.to_path_buf(),
        source: Box::new(e),
    }
}

/// The sentences of a topic as the lines of a log.
struct Sentences {
    bag: BagReader,
    encoding: bags::Encoding,
    path: PathBuf,
    pending: Vec<u8>,
    at: usize,
}

impl Read for Sentences {
    fn read(&mut self, out: &mut [u8]) -> std::io::Result<usize> {
        let n = self.fill_buf()?.len().min(out.len());
        out[..n].copy_from_slice(&self.pending[self.at..self.at + n]);
        self.consume(n);
        Ok(n)
    }
}

impl BufRead for Sentences {
    fn fill_buf(&mut self) -> std::io::Result<&[u8]> {
        while self.at == self.pending.len() {
            self.pending.clear();
            self.at = 0;
            let bad = |e: bags::Error| {
                let text = e.to_string();
                let prefix = format!("{}: ", self.path.display());
                std::io::Error::other(text.strip_prefix(&prefix).unwrap_or(&text).to_string())
            };
            let Some(m) = self.bag.next_message().map_err(bad)? else {
                return Ok(&[]);
            };
            match decode_sentence(m.data, self.encoding) {
                Ok((_, text)) => self.pending.extend_from_slice(text.trim_end().as_bytes()),
                // The NMEA reader counts a line it cannot read; an unreadable message is one.
                Err(e) => self
                    .pending
                    .extend_from_slice(format!("unreadable message: {e}").as_bytes()),
            }
            self.pending.push(b'\n');
        }
        Ok(&self.pending[self.at..])
    }

    fn consume(&mut self, n: usize) {
        self.at += n;
    }
}

/// NavSatFix messages as fixes.
struct NavSatFixReader {
    bag: BagReader,
    encoding: bags::Encoding,
    report: ReadReport,
    uere: Uere,
    source: SourceId,
}

impl FixReader for NavSatFixReader {
    fn next_fix(&mut self) -> Result<Option<Fix>> {
        loop {
            let path = self.report.path.clone();
            let Some(m) = self.bag.next_message().map_err(|e| bag_error(&path, e))? else {
                return Ok(None);
            };
            let line = m.index + 1;
            self.report.lines = line;
            let log_time = m.log_time;
            let f = match NavSatFix::decode(m.data, self.encoding) {
                Ok(f) => f,
                Err(e) => {
                    self.report.warn("unreadable message", line, || e.0);
                    continue;
                }
            };
            if f.status < 0 {
                self.report.no_fix_epochs += 1;
                continue;
            }
            let fix = fix_of(
                &f,
                log_time,
                &self.uere,
                self.source,
                line,
                &mut self.report,
            );
            if let Some(fix) = fix {
                self.report.fixes += 1;
                return Ok(Some(fix));
            }
        }
    }

    fn report(&self) -> &ReadReport {
        &self.report
    }
}

/// One NavSatFix as a fix (module doc); `None` when its covariance is unusable and counted.
fn fix_of(
    f: &NavSatFix,
    log_time: timebase::UtcTime,
    uere: &Uere,
    source: SourceId,
    line: u64,
    report: &mut ReadReport,
) -> Option<Fix> {
    let c = f.covariance_m2;
    let diag = [c[0], c[4], c[8]];
    let usable = diag.iter().all(|v| v.is_finite() && *v > 0.0);
    let axes = diag.map(f64::sqrt);
    let known = matches!(f.covariance_type, 2 | 3) && usable;
    let quality = match f.status {
        0 => FixQuality::Single,
        1 => FixQuality::Dgps,
        _ if known && axes[0].hypot(axes[1]) <= RTK_FIXED_SIGMA_M => FixQuality::RtkFixed,
        _ => FixQuality::RtkFloat,
    };
    let sigma = match f.covariance_type {
        2 | 3 if usable => Sigma {
            east_m: axes[0],
            north_m: axes[1],
            up_m: axes[2],
            origin: SigmaOrigin::Receiver,
        },
        1 if usable => Sigma {
            east_m: axes[0],
            north_m: axes[1],
            up_m: axes[2],
            origin: SigmaOrigin::Accuracy,
        },
        0 => uere.sigma(quality, &Reported::default(), &Dop::default(), true),
        t => {
            report.warn("unusable covariance", line, || {
                format!("covariance type {t} with variances {diag:?} m²; the fix is skipped")
            });
            return None;
        }
    };
    Some(Fix {
        time: GpsTime::from_utc(f.stamp.unwrap_or(log_time)),
        time_base: TimeBase::Utc,
        position: Geodetic {
            lat_deg: f.latitude_deg,
            lon_deg: f.longitude_deg,
            height_m: f.altitude_m,
        },
        quality,
        sigma,
        dop: Dop::default(),
        reported: Reported {
            sigma_enu_m: known.then_some(axes),
            ..Reported::default()
        },
        satellites: None,
        speed_mps: None,
        course_deg: None,
        source,
        line,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn navsat(status: i8, ctype: u8, var: [f64; 3]) -> NavSatFix {
        NavSatFix {
            stamp: Some(timebase::UtcTime::from_nanos(1_571_078_422_500_000_000)),
            status,
            service: 1,
            latitude_deg: 47.5,
            longitude_deg: 19.0,
            altitude_m: 150.0,
            covariance_m2: [var[0], 0.0, 0.0, 0.0, var[1], 0.0, 0.0, 0.0, var[2]],
            covariance_type: ctype,
        }
    }

    fn one(f: &NavSatFix) -> (Option<Fix>, ReadReport) {
        let mut report = ReadReport::new(Path::new("x.mcap"), super::super::Format::Bag);
        let log = timebase::UtcTime::from_nanos(0);
        (fix_of(f, log, &Uere::default(), 0, 7, &mut report), report)
    }

    #[test]
    fn covariance_types_map_honestly() {
        // Diagonal known, 1 cm and 2 cm horizontal, 3 cm up: the receiver's sigmas; RTK fixed.
        let (f, _) = one(&navsat(2, 2, [1e-4, 4e-4, 9e-4]));
        let f = f.unwrap();
        assert_eq!((f.sigma.east_m, f.sigma.north_m), (0.01, 0.02));
        assert!((f.sigma.up_m - 0.03).abs() < 1e-15);
        assert_eq!(
            (f.sigma.origin, f.quality),
            (SigmaOrigin::Receiver, FixQuality::RtkFixed)
        );
        assert_eq!(
            f.time,
            GpsTime::from_utc(timebase::UtcTime::from_nanos(1_571_078_422_500_000_000))
        );
        // The same variances approximated: an accuracy figure, and RTK float (not known).
        let (f, _) = one(&navsat(2, 1, [1e-4, 4e-4, 9e-4]));
        let f = f.unwrap();
        assert_eq!(
            (f.sigma.origin, f.quality),
            (SigmaOrigin::Accuracy, FixQuality::RtkFloat)
        );
        // Unknown: the default sigma of a single fix, whatever variances it carries.
        let (f, _) = one(&navsat(0, 0, [1e-4; 3]));
        let f = f.unwrap();
        assert_eq!(
            (f.sigma.origin, f.quality),
            (SigmaOrigin::Default, FixQuality::Single)
        );
        let default = Uere::default().sigma(
            FixQuality::Single,
            &Reported::default(),
            &Dop::default(),
            true,
        );
        assert_eq!(f.sigma, default);
        assert!(f.sigma.east_m > 1.0, "{:?}", f.sigma);
        // Known but with a negative variance: skipped and counted.
        let (f, r) = one(&navsat(1, 3, [-1.0, 1.0, 1.0]));
        assert!(f.is_none());
        assert_eq!(r.warnings["unusable covariance"], 1);
        assert!(r.messages[0].starts_with("x.mcap:7: unusable covariance"));
        // SBAS is DGPS; large known sigmas under GBAS are float.
        assert_eq!(
            one(&navsat(1, 2, [1.0; 3])).0.unwrap().quality,
            FixQuality::Dgps
        );
        assert_eq!(
            one(&navsat(2, 2, [0.01; 3])).0.unwrap().quality,
            FixQuality::RtkFloat
        );
    }
}
