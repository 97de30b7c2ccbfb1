//! The one normalised GNSS fix every reader produces.

use serde::Serialize;
use timebase::GpsTime;

use crate::geodesy::Geodetic;

/// The time base a log reported its times in. Every [`Fix`] stores GPS time; this records what
/// the file said, so a report can show it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum TimeBase {
    /// UTC (NMEA, phones, Stonex, RTKLIB with a UTC header).
    Utc,
    /// GPS time (RTKLIB's default GPST).
    Gps,
}

/// Fix quality, as NMEA GGA and RTKLIB's Q flag grade it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum FixQuality {
    /// Stand-alone GNSS (GGA 1, RTKLIB Q 5).
    Single,
    /// Differential: DGPS or SBAS (GGA 2, RTKLIB Q 3 and 4).
    Dgps,
    /// Precise point positioning (RTKLIB Q 6) or GGA 3 (PPS).
    Ppp,
    /// RTK with float ambiguities (GGA 5, RTKLIB Q 2).
    RtkFloat,
    /// RTK with fixed ambiguities (GGA 4, RTKLIB Q 1).
    RtkFixed,
    /// Dead reckoning or another estimate (GGA 6).
    Estimated,
    /// Manual input or simulator output (GGA 7 and 8).
    Manual,
    /// The format does not say (Stonex and GPS Logger CSV, generic CSV without a quality column).
    Unknown,
}

impl FixQuality {
    /// From an NMEA GGA quality field; `None` for 0 (no fix) and unknown values.
    ///
    /// ```
    /// use lidarfuse_gnss::FixQuality;
    /// assert_eq!(FixQuality::from_gga(4), Some(FixQuality::RtkFixed));
    /// assert_eq!(FixQuality::from_gga(0), None);
    /// ```
    pub fn from_gga(q: u8) -> Option<Self> {
        Some(match q {
            1 => FixQuality::Single,
            2 => FixQuality::Dgps,
            3 => FixQuality::Ppp,
            4 => FixQuality::RtkFixed,
            5 => FixQuality::RtkFloat,
            6 => FixQuality::Estimated,
            7 | 8 => FixQuality::Manual,
            _ => return None,
        })
    }

    /// From an NMEA 2.3+ mode indicator (RMC, GNS, VTG, GLL): `None` for `N` (no fix) and unknown
    /// letters.
    ///
    /// ```
    /// use lidarfuse_gnss::FixQuality;
    /// assert_eq!(FixQuality::from_mode_indicator('R'), Some(FixQuality::RtkFixed));
    /// assert_eq!(FixQuality::from_mode_indicator('N'), None);
    /// ```
    pub fn from_mode_indicator(c: char) -> Option<Self> {
        Some(match c {
            'A' => FixQuality::Single,
            'D' | 'S' => FixQuality::Dgps,
            'P' => FixQuality::Ppp,
            'R' => FixQuality::RtkFixed,
            'F' => FixQuality::RtkFloat,
            'E' => FixQuality::Estimated,
            'M' => FixQuality::Manual,
            _ => return None,
        })
    }

    /// From an RTKLIB solution quality flag Q: 1 fix, 2 float, 3 SBAS, 4 DGPS, 5 single, 6 PPP.
    ///
    /// ```
    /// use lidarfuse_gnss::FixQuality;
    /// assert_eq!(FixQuality::from_rtklib_q(1), Some(FixQuality::RtkFixed));
    /// assert_eq!(FixQuality::from_rtklib_q(5), Some(FixQuality::Single));
    /// ```
    pub fn from_rtklib_q(q: u8) -> Option<Self> {
        Some(match q {
            1 => FixQuality::RtkFixed,
            2 => FixQuality::RtkFloat,
            3 | 4 => FixQuality::Dgps,
            5 => FixQuality::Single,
            6 => FixQuality::Ppp,
            _ => return None,
        })
    }

    /// Every quality, in declaration order.
    pub const ALL: [FixQuality; 8] = [
        FixQuality::Single,
        FixQuality::Dgps,
        FixQuality::Ppp,
        FixQuality::RtkFloat,
        FixQuality::RtkFixed,
        FixQuality::Estimated,
        FixQuality::Manual,
        FixQuality::Unknown,
    ];

    /// Lower-case name as used on the command line (`rtk-fixed`).
    pub fn name(self) -> &'static str {
        match self {
            FixQuality::Single => "single",
            FixQuality::Dgps => "dgps",
            FixQuality::Ppp => "ppp",
            FixQuality::RtkFloat => "rtk-float",
            FixQuality::RtkFixed => "rtk-fixed",
            FixQuality::Estimated => "estimated",
            FixQuality::Manual => "manual",
            FixQuality::Unknown => "unknown",
        }
    }
}

/// Dilutions of precision, when the log gives them.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Dop {
    /// Position (3D) DOP.
    pub pdop: Option<f64>,
    /// Horizontal DOP.
    pub hdop: Option<f64>,
    /// Vertical DOP.
    pub vdop: Option<f64>,
}

/// Accuracy figures a log reports directly, before they are turned into a [`Sigma`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Reported {
    /// One-sigma errors east, north, up in metres (NMEA GST, RTKLIB sdn/sde/sdu).
    pub sigma_enu_m: Option<[f64; 3]>,
    /// A horizontal accuracy in metres: Garmin PGRME horizontal error, a phone's 68 % radius.
    pub horizontal_m: Option<f64>,
    /// A vertical accuracy in metres (Garmin PGRME).
    pub vertical_m: Option<f64>,
}

/// Where a fix's [`Sigma`] came from, best first.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum SigmaOrigin {
    /// The receiver's own error estimate per axis (GST, RTKLIB standard deviations).
    Receiver,
    /// A reported accuracy figure (phone accuracy, Garmin PGRME).
    Accuracy,
    /// DOP times the user equivalent range error of the fix quality.
    Dop,
    /// Nothing reported: the quality's default.
    Default,
}

/// One-sigma position uncertainty in the fix's local east/north/up axes, metres.
///
/// An infinite `up_m` means the fix has no height (an RMC-only or 2D fix): the height is not
/// observed, rather than being observed as zero.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Sigma {
    /// East, metres.
    pub east_m: f64,
    /// North, metres.
    pub north_m: f64,
    /// Up, metres; infinite when the fix has no height.
    pub up_m: f64,
    /// Where the figures came from.
    pub origin: SigmaOrigin,
}

impl Sigma {
    /// Horizontal radial (2D RMS) sigma in metres: `sqrt(east² + north²)`.
    pub fn horizontal_m(&self) -> f64 {
        self.east_m.hypot(self.north_m)
    }
}

/// Index of a GNSS log among those given to one estimate (0 for the first `--gnss` file).
pub type SourceId = u16;

/// One GNSS position at one instant, normalised from any format.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Fix {
    /// The instant, in GPS time (UTC logs are converted with the leap second table).
    pub time: GpsTime,
    /// The time base the log used.
    pub time_base: TimeBase,
    /// WGS84 latitude, longitude and ellipsoidal height (geoid separation already applied).
    pub position: Geodetic,
    /// Fix quality.
    pub quality: FixQuality,
    /// Position uncertainty.
    pub sigma: Sigma,
    /// DOPs, where given.
    pub dop: Dop,
    /// Accuracy figures as reported, where given.
    pub reported: Reported,
    /// Satellites used, where given.
    pub satellites: Option<u16>,
    /// Speed over ground, m/s, where given (RMC, VTG, phone speed).
    pub speed_mps: Option<f64>,
    /// Course over ground, degrees clockwise from true north, where given.
    pub course_deg: Option<f64>,
    /// Which log the fix came from.
    pub source: SourceId,
    /// 1-based line of the log where this fix's data starts (for messages).
    pub line: u64,
}

impl Fix {
    /// A fix in GPS time with nothing reported beyond its position, quality and sigma (no
    /// DOP, satellites or Doppler), of log `source` at its `line`: what a test or a generated
    /// log starts from.
    ///
    /// ```
    /// use lidarfuse_gnss::{Fix, FixQuality, Geodetic, Sigma, SigmaOrigin};
    /// let here = Geodetic { lat_deg: 47.5, lon_deg: 19.0, height_m: 100.0 };
    /// let sigma = Sigma { east_m: 0.01, north_m: 0.01, up_m: 0.02, origin: SigmaOrigin::Receiver };
    /// let f = Fix::new(timebase::GpsTime::from_seconds(1_300_000_000), here, FixQuality::RtkFixed, sigma, 0, 1);
    /// assert_eq!((f.satellites, f.speed_mps, f.line), (None, None, 1));
    /// ```
    pub fn new(
        time: GpsTime,
        position: Geodetic,
        quality: FixQuality,
        sigma: Sigma,
        source: SourceId,
        line: u64,
    ) -> Fix {
        Fix {
            time,
            time_base: TimeBase::Gps,
            position,
            quality,
            sigma,
            dop: Dop::default(),
            reported: Reported::default(),
            satellites: None,
            speed_mps: None,
            course_deg: None,
            source,
            line,
        }
    }

    /// The "metres" olp graded a fix by: the reported horizontal accuracy (a phone's figure), else
    /// PDOP times `uere_m` (olp used 0.5 m for its RTK receiver), else the horizontal sigma.
    pub fn olp_accuracy_m(&self, uere_m: f64) -> f64 {
        if let Some(h) = self.reported.horizontal_m {
            h
        } else if let Some(p) = self.dop.pdop {
            p * uere_m
        } else {
            self.sigma.horizontal_m()
        }
    }
}

/// olp's accuracy percentage for an accuracy in metres: 0.5 m or better is 100 %, 11 m or worse
/// is 0 %, linear between.
///
/// ```
/// assert_eq!(lidarfuse_gnss::accuracy_percent(0.5), 100.0);
/// assert_eq!(lidarfuse_gnss::accuracy_percent(5.75), 50.0);
/// assert_eq!(lidarfuse_gnss::accuracy_percent(20.0), 0.0);
/// ```
pub fn accuracy_percent(metres: f64) -> f64 {
    if metres.is_nan() {
        return 0.0;
    }
    ((11.0 - metres) / 10.5 * 100.0).clamp(0.0, 100.0)
}
