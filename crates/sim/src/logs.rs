//! Simulated GNSS logs of the antenna: an RTK survey receiver and a phone, with the errors each
//! really has, written in the formats `crates/gnss` reads.
//!
//! * RTK: fixed solutions with centimetre white noise, a float segment (a wandering
//!   decimetre-level bias), and a canopy dropout with no output at all; 1 Hz at whole UTC
//!   seconds; NMEA (GGA, GSA, GST, RMC per epoch), olp's Stonex CSV and RTKLIB `.pos`.
//! * Phone: a metre-level bias that wanders slowly (first-order Gauss-Markov), white noise,
//!   occasional outliers, and it keeps reporting through the dropout; GPS Logger CSV.

use std::io::{self, Write};

use gnss::{geoid_height_m, Crs, EnuFrame, FixQuality, Geodetic};
use serde::{Deserialize, Serialize};
use timebase::{GpsTime, UtcTime};

use crate::capture::nmea_angle;
use crate::mount::Mount;
use crate::path::Path;
use crate::rng::Rng;
use crate::scene::Scene;

/// An interval of the drive, seconds from its start.
pub type Span = [f64; 2];

/// The RTK receiver's behaviour.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RtkOptions {
    /// Fixed-solution one-sigma noise east/north and up, metres.
    pub fixed_sigma_m: [f64; 2],
    /// Spans with a float solution.
    pub float_spans: Vec<Span>,
    /// Float-solution bias one-sigma east/north and up, metres (wandering over 30 s).
    pub float_sigma_m: [f64; 2],
    /// Spans without any output (canopy).
    pub dropouts: Vec<Span>,
    /// One-sigma per axis of the reported (Doppler) velocity, m/s.
    #[serde(default = "rtk_doppler")]
    pub doppler_sigma_mps: f64,
    /// Spans where the receiver reports a fixed solution, with its fixed sigmas, that is wrong
    /// (ambiguities fixed to the wrong integers).
    #[serde(default)]
    pub wrong_fixes: Vec<WrongFix>,
    /// A slowly varying part of the fixed solution's error (multipath, the base's own error),
    /// on top of its white noise: one-sigma east/north and up, metres, and its correlation
    /// time, seconds. The receiver's sigmas do not include it.
    #[serde(default)]
    pub fixed_bias: Option<FixedBias>,
}

/// A wrong fixed solution: from `span[0]` to `span[1]` (seconds from the start) the reported
/// position is off by `offset_m` (east, north, up, metres), reached at once (`drift_s` 0, a
/// jump) or linearly over the first `drift_s` seconds (a slow drift in); at the span's end the
/// receiver is right again (a jump back).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WrongFix {
    /// When, seconds from the start.
    pub span: Span,
    /// How far off at its worst, east/north/up metres.
    pub offset_m: [f64; 3],
    /// Seconds over which the offset grows from nothing; 0 for a jump.
    #[serde(default)]
    pub drift_s: f64,
}

impl WrongFix {
    /// The offset `t_s` seconds from the start, ENU metres (zero outside the span).
    pub fn offset_at(&self, t_s: f64) -> [f64; 3] {
        if t_s < self.span[0] || t_s >= self.span[1] {
            return [0.0; 3];
        }
        let share = if self.drift_s > 0.0 {
            ((t_s - self.span[0]) / self.drift_s).min(1.0)
        } else {
            1.0
        };
        self.offset_m.map(|v| v * share)
    }
}

/// A first-order Gauss-Markov error of a fixed solution.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FixedBias {
    /// One-sigma east/north and up, metres.
    pub sigma_m: [f64; 2],
    /// Correlation time, seconds.
    pub tau_s: f64,
}

fn rtk_doppler() -> f64 {
    0.02
}

impl Default for RtkOptions {
    /// 1 cm / 2 cm fixed; float from 60 s to 80 s at 0.3 m / 0.5 m; no output from 160 s to
    /// 180 s (the plateau's trees in the default drive, across its stop and second turn: a
    /// dropout on a straight is easy for any bridge, one across a turn is what fusion is for);
    /// Doppler velocity to 2 cm/s.
    fn default() -> Self {
        RtkOptions {
            fixed_sigma_m: [0.01, 0.02],
            float_spans: vec![[60.0, 80.0]],
            float_sigma_m: [0.3, 0.5],
            dropouts: vec![[160.0, 180.0]],
            doppler_sigma_mps: rtk_doppler(),
            wrong_fixes: Vec::new(),
            fixed_bias: None,
        }
    }
}

impl RtkOptions {
    /// The receiver's state `t_s` seconds after the drive's start: 0 fixed, 1 float, 2 no
    /// output, 3 a wrong fix reported as fixed (a dropout wins over a wrong fix, a wrong fix
    /// over a float span). Indexes [`RTK_STATES`].
    pub fn state_at(&self, t_s: f64) -> usize {
        let inside = |spans: &[Span]| spans.iter().any(|s| t_s >= s[0] && t_s < s[1]);
        if inside(&self.dropouts) {
            2
        } else if self
            .wrong_fixes
            .iter()
            .any(|w| t_s >= w.span[0] && t_s < w.span[1])
        {
            3
        } else if inside(&self.float_spans) {
            1
        } else {
            0
        }
    }

    /// The wrong fixes' offset `t_s` seconds from the start, ENU metres.
    fn wrong_offset(&self, t_s: f64) -> [f64; 3] {
        self.wrong_fixes.iter().fold([0.0; 3], |acc, w| {
            let o = w.offset_at(t_s);
            [acc[0] + o[0], acc[1] + o[1], acc[2] + o[2]]
        })
    }
}

/// Names of the receiver states [`RtkOptions::state_at`] returns.
pub const RTK_STATES: [&str; 4] = ["RTK fixed", "RTK float", "RTK dropout", "RTK wrong fix"];

/// The phone's behaviour.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PhoneOptions {
    /// White noise one-sigma horizontal and vertical, metres.
    pub white_sigma_m: [f64; 2],
    /// Bias one-sigma horizontal and vertical, metres.
    pub bias_sigma_m: [f64; 2],
    /// Bias correlation time, seconds.
    pub bias_tau_s: f64,
    /// Share of fixes that are outliers.
    pub outlier_rate: f64,
    /// Outlier size, metres (horizontal).
    pub outlier_m: f64,
    /// Offset of its fix times from the whole second, seconds.
    pub time_offset_s: f64,
    /// One-sigma per axis of the reported (Doppler) velocity, m/s.
    pub doppler_sigma_mps: f64,
}

impl Default for PhoneOptions {
    fn default() -> Self {
        PhoneOptions {
            white_sigma_m: [1.2, 2.5],
            bias_sigma_m: [1.5, 3.0],
            bias_tau_s: 60.0,
            outlier_rate: 0.01,
            outlier_m: 20.0,
            time_offset_s: 0.3,
            doppler_sigma_mps: 0.15,
        }
    }
}

/// One simulated fix: the truth, what the receiver reports, and how good it says it is.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SimFix {
    /// UTC time of the fix.
    pub time: UtcTime,
    /// The antenna's true position, WGS84.
    pub truth: Geodetic,
    /// The reported position, WGS84 with ellipsoidal height.
    pub reported: Geodetic,
    /// Reported one-sigma east, north, up, metres.
    pub sigma_enu_m: [f64; 3],
    /// Reported fix quality.
    pub quality: FixQuality,
    /// Reported accuracy figure (the phone's 68 % radius, whole metres), if any.
    pub accuracy_m: Option<f64>,
    /// HDOP, VDOP, PDOP.
    pub dop: [f64; 3],
    /// Speed over ground, m/s, and course, degrees.
    pub speed_mps: f64,
    /// Course over ground, degrees clockwise from north.
    pub course_deg: f64,
    /// Whether this fix is a deliberate outlier.
    pub outlier: bool,
}

/// A Doppler velocity as a receiver reports it: the true horizontal velocity plus white noise
/// of `sigma_mps` per axis, as speed (m/s) and course (degrees).
fn doppler(speed: f64, course_deg: f64, sigma_mps: f64, rng: &mut Rng) -> (f64, f64) {
    let c = course_deg.to_radians();
    let (ve, vn) = (
        speed * c.sin() + sigma_mps * rng.normal(),
        speed * c.cos() + sigma_mps * rng.normal(),
    );
    (ve.hypot(vn), ve.atan2(vn).to_degrees().rem_euclid(360.0))
}

fn inside(spans: &[Span], t: f64) -> bool {
    spans.iter().any(|s| t >= s[0] && t < s[1])
}

/// The antenna's true position and motion at `t_s`.
fn antenna(
    scene: &Scene,
    path: &Path,
    mount: &Mount,
    frame: &EnuFrame,
    t_s: f64,
) -> (Geodetic, [f64; 3], f64, f64) {
    let pose = path.pose(scene, t_s);
    let p = pose.position_m + pose.rotation * mount.antenna();
    let enu = [p.x, p.y, p.z];
    (
        frame.to_geodetic(enu),
        enu,
        pose.speed_mps,
        pose.heading_rad.to_degrees().rem_euclid(360.0),
    )
}

/// The first whole UTC second at or after `start`, as seconds of the drive.
fn first_whole_second(start: UtcTime) -> f64 {
    let ns = start.as_nanos();
    let next = ns.div_euclid(1_000_000_000) * 1_000_000_000;
    let next = if next < ns {
        next + 1_000_000_000
    } else {
        next
    };
    (next - ns) as f64 * 1e-9
}

/// The RTK receiver's fixes over the drive.
///
/// ```
/// use lidarfuse_sim::logs::{rtk_fixes, RtkOptions};
/// let scene = lidarfuse_sim::Scene::new(lidarfuse_sim::default_scene()).unwrap();
/// let path = lidarfuse_sim::Path::new(lidarfuse_sim::default_path()).unwrap();
/// let start = timebase::UtcTime::from_unix_seconds(1_571_078_400);
/// let fixes = rtk_fixes(&scene, &path, &lidarfuse_sim::Mount::default(), start, &RtkOptions::default(), 1);
/// // One a second, none in the 20 s dropout.
/// assert_eq!(fixes.len(), path.duration_s() as usize + 1 - 20);
/// ```
pub fn rtk_fixes(
    scene: &Scene,
    path: &Path,
    mount: &Mount,
    start: UtcTime,
    o: &RtkOptions,
    seed: u64,
) -> Vec<SimFix> {
    let frame = EnuFrame::new(scene.file.origin);
    let mut bias = [0.0f64; 3];
    let a = (-1.0f64 / 30.0).exp();
    let mut fixed_bias = [0.0f64; 3];
    let mut out = Vec::new();
    let mut t = first_whole_second(start);
    let mut k = 0u64;
    while t <= path.duration_s() {
        let mut rng = Rng::keyed(seed ^ 0x27c, k);
        if let Some(fb) = o.fixed_bias {
            // Its own stream, so that a drive without it draws the same noise as before.
            let mut brng = Rng::keyed(seed ^ 0xb1a5, k);
            let a = (-1.0 / fb.tau_s.max(1e-3)).exp();
            for (i, b) in fixed_bias.iter_mut().enumerate() {
                let s = fb.sigma_m[usize::from(i == 2)];
                *b = a * *b + (1.0 - a * a).sqrt() * s * brng.normal();
            }
        }
        let float = inside(&o.float_spans, t) && o.state_at(t) != 3;
        for (i, b) in bias.iter_mut().enumerate() {
            let s = if i == 2 {
                o.float_sigma_m[1]
            } else {
                o.float_sigma_m[0]
            };
            *b = a * *b + (1.0 - a * a).sqrt() * s * rng.normal();
        }
        if !inside(&o.dropouts, t) {
            let (truth, enu, speed, course) = antenna(scene, path, mount, &frame, t);
            let [h, v] = o.fixed_sigma_m;
            let wrong = o.wrong_offset(t);
            let mut e = [
                enu[0] + h * rng.normal() + fixed_bias[0] + wrong[0],
                enu[1] + h * rng.normal() + fixed_bias[1] + wrong[1],
                enu[2] + v * rng.normal() + fixed_bias[2] + wrong[2],
            ];
            let sigma = if float {
                for (x, b) in e.iter_mut().zip(bias) {
                    *x += b;
                }
                [o.float_sigma_m[0], o.float_sigma_m[0], o.float_sigma_m[1]]
            } else {
                [h, h, v]
            };
            out.push(SimFix {
                time: start.add_nanos((t * 1e9).round() as i64),
                truth,
                reported: frame.to_geodetic(e),
                sigma_enu_m: sigma,
                quality: if float {
                    FixQuality::RtkFloat
                } else {
                    FixQuality::RtkFixed
                },
                accuracy_m: None,
                dop: [0.8, 1.3, 1.5],
                speed_mps: speed,
                course_deg: course,
                outlier: false,
            });
        }
        k += 1;
        t += 1.0;
    }
    out
}

/// The phone's fixes over the drive.
pub fn phone_fixes(
    scene: &Scene,
    path: &Path,
    mount: &Mount,
    start: UtcTime,
    o: &PhoneOptions,
    seed: u64,
) -> Vec<SimFix> {
    let frame = EnuFrame::new(scene.file.origin);
    let mut bias = [0.0f64; 3];
    let a = (-1.0 / o.bias_tau_s.max(1e-3)).exp();
    let mut out = Vec::new();
    let mut t = first_whole_second(start) + o.time_offset_s;
    let mut k = 0u64;
    while t <= path.duration_s() {
        let mut rng = Rng::keyed(seed ^ 0x940e, k);
        for (i, b) in bias.iter_mut().enumerate() {
            let s = if i == 2 {
                o.bias_sigma_m[1]
            } else {
                o.bias_sigma_m[0]
            };
            *b = a * *b + (1.0 - a * a).sqrt() * s * rng.normal();
        }
        let (truth, enu, speed, course) = antenna(scene, path, mount, &frame, t);
        let [wh, wv] = o.white_sigma_m;
        let mut e = [
            enu[0] + bias[0] + wh * rng.normal(),
            enu[1] + bias[1] + wh * rng.normal(),
            enu[2] + bias[2] + wv * rng.normal(),
        ];
        let outlier = rng.uniform() < o.outlier_rate;
        if outlier {
            let dir = rng.uniform() * std::f64::consts::TAU;
            e[0] += o.outlier_m * dir.sin();
            e[1] += o.outlier_m * dir.cos();
        }
        let (reported_speed, reported_course) =
            doppler(speed, course, o.doppler_sigma_mps, &mut rng);
        // Android's accuracy: the 68 % radius of its own error estimate, in whole metres.
        let h = (o.white_sigma_m[0].powi(2) + o.bias_sigma_m[0].powi(2)).sqrt();
        let accuracy = (h * 1.51).round().max(1.0);
        out.push(SimFix {
            time: start.add_nanos((t * 1e9).round() as i64),
            truth,
            reported: frame.to_geodetic(e),
            sigma_enu_m: [accuracy / 1.51, accuracy / 1.51, 1.7 * accuracy / 1.51],
            quality: FixQuality::Unknown,
            accuracy_m: Some(accuracy),
            dop: [0.0; 3],
            speed_mps: reported_speed,
            course_deg: reported_course,
            outlier,
        });
        k += 1;
        t += 1.0;
    }
    out
}

/// Calendar fields of an instant (UTC, or a GPS time read as a calendar).
fn civil(t: UtcTime) -> (String, String, u32) {
    let s = t.to_string(); // 2019-10-14T18:40:22.123456Z
    (
        s[..10].to_string(),
        s[11..26].to_string(),
        (t.as_nanos().rem_euclid(1_000_000_000) / 1_000_000) as u32,
    )
}

fn sentence(body: &str) -> String {
    format!("${body}*{:02X}\r\n", body.bytes().fold(0u8, |a, b| a ^ b))
}

/// Writes fixes as NMEA: per epoch GGA (altitude above the EGM2008 geoid plus its separation),
/// GSA, GST (the reported sigmas) and RMC.
pub fn write_nmea(w: &mut impl Write, fixes: &[SimFix]) -> io::Result<()> {
    for f in fixes {
        for s in nmea_sentences(f) {
            w.write_all(s.as_bytes())?;
        }
    }
    Ok(())
}

/// One fix as NMEA sentences (each with its `\r\n`): GGA, GSA, GST and RMC.
pub fn nmea_sentences(f: &SimFix) -> [String; 4] {
    let (date, time, _) = civil(f.time);
    let hms = format!("{}{}{}", &time[0..2], &time[3..5], &time[6..11]);
    let (lat, lon) = (
        nmea_angle(f.reported.lat_deg, 2, ['N', 'S']),
        nmea_angle(f.reported.lon_deg, 3, ['E', 'W']),
    );
    let n = geoid_height_m(f.reported.lat_deg, f.reported.lon_deg);
    let q = match f.quality {
        FixQuality::RtkFixed => 4,
        FixQuality::RtkFloat => 5,
        FixQuality::Dgps => 2,
        _ => 1,
    };
    let [hdop, vdop, pdop] = f.dop;
    let [se, sn, su] = f.sigma_enu_m;
    let mode = if q == 4 {
        'R'
    } else if q == 5 {
        'F'
    } else {
        'A'
    };
    let ddmmyy = format!("{}{}{}", &date[8..10], &date[5..7], &date[2..4]);
    [
        sentence(&format!(
            "GNGGA,{hms},{lat},{lon},{q},14,{hdop:.1},{:.4},M,{n:.4},M,1.0,0001",
            f.reported.height_m - n
        )),
        sentence(&format!(
            "GNGSA,A,3,02,05,07,09,13,15,18,20,29,30,,,{pdop:.1},{hdop:.1},{vdop:.1}"
        )),
        sentence(&format!(
            "GNGST,{hms},{:.4},{:.4},{:.4},0.0,{sn:.4},{se:.4},{su:.4}",
            se.max(sn),
            se.max(sn),
            se.min(sn)
        )),
        sentence(&format!(
            "GNRMC,{hms},A,{lat},{lon},{:.3},{:.2},{ddmmyy},,,{mode}",
            f.speed_mps * 3600.0 / 1852.0,
            f.course_deg
        )),
    ]
}

/// Seconds from a fix's epoch to its arrival at the recording computer (serial line and
/// driver), the log time of its bag messages.
pub const GNSS_LATENCY_S: f64 = 0.05;

/// The fixes as a ROS driver publishes them: per fix a `sensor_msgs/NavSatFix` (topic 0;
/// header stamp the fix's epoch, the reported sigmas as a diagonal covariance, status GBAS for
/// RTK, SBAS for DGPS) and its NMEA sentences as `nmea_msgs/Sentence`s (topic 1), all logged
/// [`GNSS_LATENCY_S`] after the epoch, in CDR.
pub fn bag_messages(fixes: &[SimFix]) -> Vec<crate::capture::GnssMessage> {
    use bags::msg::{encode_sentence, NavSatFix};
    let mut out = Vec::new();
    for f in fixes {
        let log = f.time.add_nanos((GNSS_LATENCY_S * 1e9) as i64);
        let [se, sn, su] = f.sigma_enu_m;
        let fix = NavSatFix {
            stamp: Some(f.time),
            status: match f.quality {
                FixQuality::RtkFixed | FixQuality::RtkFloat => 2,
                FixQuality::Dgps => 1,
                _ => 0,
            },
            service: 1,
            latitude_deg: f.reported.lat_deg,
            longitude_deg: f.reported.lon_deg,
            altitude_m: f.reported.height_m,
            covariance_m2: [se * se, 0.0, 0.0, 0.0, sn * sn, 0.0, 0.0, 0.0, su * su],
            covariance_type: 2,
        };
        out.push((log, 0, fix.encode(bags::Encoding::Cdr, "gnss")));
        for s in nmea_sentences(f) {
            let text = s.trim_end();
            let m = encode_sentence(bags::Encoding::Cdr, log.as_nanos(), "gnss", text);
            out.push((log, 1, m));
        }
    }
    out
}

/// Weekday abbreviation of a UNIX day count (1970-01-01 was a Thursday).
fn weekday(days: i64) -> &'static str {
    ["Thu", "Fri", "Sat", "Sun", "Mon", "Tue", "Wed"][days.rem_euclid(7) as usize]
}

fn dms(deg: f64, hemi: [char; 2]) -> String {
    let h = if deg < 0.0 { hemi[1] } else { hemi[0] };
    let a = deg.abs();
    let d = a.floor();
    let m = ((a - d) * 60.0).floor();
    let s = (a - d - m / 60.0) * 3600.0;
    format!("{} {} {:.6}{h}", d as u32, m as u32, s).replace('.', ",")
}

/// Writes fixes as olp's Stonex CSV (`;`, decimal commas, local time at `utc_offset_s`).
pub fn write_stonex_csv(w: &mut impl Write, fixes: &[SimFix], utc_offset_s: i64) -> io::Result<()> {
    let eov = Crs::from_epsg(23700).map_err(|e| io::Error::other(e.to_string()))?;
    w.write_all(b"Pont;Szelesseg;Hosszusag;Magassag;X;Y;Z;EOV X;EOV Y;EOV M;Antenna;;;;;;PDOP;HDOP;VDOP;;;;Ido\n")?;
    let num = |v: f64, d: usize| format!("{v:.d$}").replace('.', ",");
    for (i, f) in fixes.iter().enumerate() {
        let g = f.reported;
        let [x, y, z] = g.to_ecef();
        let [e, n, _] = eov
            .forward(&g)
            .map_err(|e| io::Error::other(e.to_string()))?;
        let local = f.time.add_nanos(utc_offset_s * 1_000_000_000);
        let (date, time, _) = civil(local);
        let days = local.as_nanos().div_euclid(86_400_000_000_000);
        const MON: [&str; 12] = [
            "Jan", "Feb", "Mar", "Apr", "May", "Jun", "Jul", "Aug", "Sep", "Oct", "Nov", "Dec",
        ];
        let month = MON[date[5..7].parse::<usize>().unwrap_or(1) - 1];
        let stamp = format!(
            "{}. {} {month} {} {}",
            weekday(days),
            &date[8..10],
            &date[0..4],
            &time[0..8]
        );
        let [hdop, vdop, pdop] = f.dop;
        let cols = [
            format!("\"P{}\"", i + 1),
            format!("\"{}\"", dms(g.lat_deg, ['N', 'S'])),
            format!("\"{}\"", dms(g.lon_deg, ['E', 'W'])),
            num(g.height_m - geoid_height_m(g.lat_deg, g.lon_deg), 3),
            num(x, 4),
            num(y, 4),
            num(z, 4),
            num(n, 3),
            num(e, 3),
            num(g.height_m, 3),
            num(2.0, 3),
            String::new(),
            String::new(),
            String::new(),
            String::new(),
            String::new(),
            num(pdop, 1),
            num(hdop, 1),
            num(vdop, 1),
            String::new(),
            String::new(),
            String::new(),
            format!("\"{stamp}\""),
        ];
        writeln!(w, "{}", cols.join(";"))?;
    }
    Ok(())
}

/// Writes fixes as an RTKLIB solution in GPST with latitude, longitude and ellipsoidal height.
pub fn write_rtklib_pos(w: &mut impl Write, fixes: &[SimFix]) -> io::Result<()> {
    w.write_all(b"% program   : lidarfuse simulate\n% (lat/lon/height=WGS84/ellipsoidal,Q=1:fix,2:float,3:sbas,4:dgps,5:single,6:ppp,ns=# of satellites)\n%  GPST                  latitude(deg) longitude(deg)  height(m)   Q  ns   sdn(m)   sde(m)   sdu(m)  sdne(m)  sdeu(m)  sdun(m) age(s)  ratio\n")?;
    for f in fixes {
        let gps = GpsTime::from_utc(f.time);
        let (date, time, _) = civil(UtcTime::from_nanos(
            gps.as_nanos() + 315_964_800_000_000_000,
        ));
        let q = if f.quality == FixQuality::RtkFloat {
            2
        } else {
            1
        };
        let [se, sn, su] = f.sigma_enu_m;
        writeln!(
            w,
            "{} {}  {:14.9} {:14.9} {:10.4} {:3} {:3} {:8.4} {:8.4} {:8.4} {:8.4} {:8.4} {:8.4} {:6.2} {:6.1}",
            date.replace('-', "/"),
            &time[0..12],
            f.reported.lat_deg,
            f.reported.lon_deg,
            f.reported.height_m,
            q,
            14,
            sn,
            se,
            su,
            0.0,
            0.0,
            0.0,
            1.0,
            if q == 1 { 12.0 } else { 2.0 }
        )?;
    }
    Ok(())
}

/// Writes fixes as the GPS Logger app's CSV (`T` rows; altitude above the geoid with the geoid
/// height beside it, as the app writes them).
pub fn write_gps_logger_csv(w: &mut impl Write, fixes: &[SimFix]) -> io::Result<()> {
    w.write_all(b"type,date time,latitude,longitude,accuracy(m),altitude(m),geoid_height(m),speed(m/s),bearing(deg),sat_used,sat_inview,name,desc\n")?;
    for f in fixes {
        let (date, time, _) = civil(f.time);
        let g = f.reported;
        let n = geoid_height_m(g.lat_deg, g.lon_deg);
        writeln!(
            w,
            "T,{date} {},{:.9},{:.9},{:.0},{:.3},{n:.3},{:.2},{:.1},12,20,,",
            &time[0..12],
            g.lat_deg,
            g.lon_deg,
            f.accuracy_m.unwrap_or(3.0),
            g.height_m - n,
            f.speed_mps,
            f.course_deg
        )?;
    }
    Ok(())
}
