//! The messages a mobile-mapping rig records, read from (and written to) their wire bytes.
//!
//! * `velodyne_msgs/msg/VelodyneScan`: `std_msgs/Header header`, then `VelodynePacket[]
//!   packets`, each `builtin_interfaces/Time stamp` + `uint8[1206] data`.
//! * `nebula_msgs/msg/NebulaPackets` (TIER IV's driver): the same, with `uint8[] data`.
//! * `sensor_msgs/msg/NavSatFix`: header, `NavSatStatus status` (`int8 status`, `uint16
//!   service`), latitude and longitude (degrees, WGS 84), altitude (metres above the WGS 84
//!   ellipsoid), `float64[9] position_covariance` (m², east-north-up), `uint8
//!   position_covariance_type`.
//! * `nmea_msgs/msg/Sentence`: header, `string sentence`.
//!
//! Scans are read in place: a [`ScanCursor`] walks the packets of a message and lends each
//! packet's bytes out of the message (no copy).

use timebase::UtcTime;

use crate::error::WireError;
use crate::wire::{Encoding, Wire, WireWriter};

/// Bytes of a Velodyne data packet (the UDP payload).
pub const VELODYNE_PACKET_LEN: usize = 1206;

/// What a topic carries, from its schema (type) name.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Kind {
    /// `velodyne_msgs/msg/VelodyneScan`.
    VelodyneScan,
    /// `nebula_msgs/msg/NebulaPackets`.
    NebulaPackets,
    /// `sensor_msgs/msg/NavSatFix`.
    NavSatFix,
    /// `nmea_msgs/msg/Sentence`.
    NmeaSentence,
    /// Any other type: listed, never decoded.
    Other,
}

impl Kind {
    /// The ROS 2 type names of the decoded kinds.
    pub const NAMES: [(&'static str, Kind); 4] = [
        ("velodyne_msgs/msg/VelodyneScan", Kind::VelodyneScan),
        ("nebula_msgs/msg/NebulaPackets", Kind::NebulaPackets),
        ("sensor_msgs/msg/NavSatFix", Kind::NavSatFix),
        ("nmea_msgs/msg/Sentence", Kind::NmeaSentence),
    ];

    /// The kind of a type name, ROS 2 (`pkg/msg/Type`) or ROS 1 (`pkg/Type`) spelling.
    ///
    /// ```
    /// use lidarfuse_bags::msg::Kind;
    /// assert_eq!(Kind::of_type("velodyne_msgs/VelodyneScan"), Kind::VelodyneScan);
    /// assert_eq!(Kind::of_type("sensor_msgs/msg/NavSatFix"), Kind::NavSatFix);
    /// assert_eq!(Kind::of_type("std_msgs/msg/String"), Kind::Other);
    /// ```
    pub fn of_type(name: &str) -> Kind {
        let name = ros2_type_name(name);
        Kind::NAMES
            .iter()
            .find(|(n, _)| *n == name)
            .map_or(Kind::Other, |(_, k)| *k)
    }

    /// Whether the topic carries LiDAR packets.
    pub fn is_lidar(self) -> bool {
        matches!(self, Kind::VelodyneScan | Kind::NebulaPackets)
    }

    /// Whether the topic carries GNSS fixes or sentences.
    pub fn is_gnss(self) -> bool {
        matches!(self, Kind::NavSatFix | Kind::NmeaSentence)
    }
}

/// A type name in ROS 2 spelling: `pkg/Type` becomes `pkg/msg/Type`.
pub fn ros2_type_name(name: &str) -> std::borrow::Cow<'_, str> {
    match name.split_once('/') {
        Some((pkg, ty)) if !ty.contains('/') => format!("{pkg}/msg/{ty}").into(),
        _ => name.into(),
    }
}

/// One packet of a scan message, borrowed from the message.
#[derive(Clone, Copy, Debug)]
pub struct Packet<'a> {
    /// The packet's stamp (the driver's receive time, UTC); `None` when it is zero.
    pub stamp: Option<UtcTime>,
    /// The UDP payload as the sensor sent it.
    pub data: &'a [u8],
}

/// Walks the packets of a `VelodyneScan` or `NebulaPackets` message.
///
/// It keeps only offsets, so it can live beside the message it walks; each call of
/// [`ScanCursor::next`] is given the message bytes again.
///
/// ```
/// use lidarfuse_bags::msg::{self, Kind, ScanCursor};
/// use lidarfuse_bags::Encoding;
/// let packet = [7u8; msg::VELODYNE_PACKET_LEN];
/// let bytes = msg::encode_packets(Kind::VelodyneScan, Encoding::Cdr, 1_000_000_000, "velodyne", &[(1_000_000_000, &packet[..])]);
/// let (mut cursor, stamp) = ScanCursor::new(&bytes, Encoding::Cdr, Kind::VelodyneScan).unwrap();
/// assert_eq!(stamp.unwrap().as_nanos(), 1_000_000_000);
/// assert_eq!(cursor.next(&bytes).unwrap().unwrap().data, &packet[..]);
/// assert!(cursor.next(&bytes).is_none());
/// ```
#[derive(Clone, Copy, Debug)]
pub struct ScanCursor {
    encoding: Encoding,
    fixed: bool,
    pos: usize,
    left: usize,
}

impl ScanCursor {
    /// Reads the header and packet count; returns the cursor and the header's stamp.
    pub fn new(
        data: &[u8],
        encoding: Encoding,
        kind: Kind,
    ) -> Result<(ScanCursor, Option<UtcTime>), WireError> {
        let fixed = match kind {
            Kind::VelodyneScan => true,
            Kind::NebulaPackets => false,
            other => return Err(WireError(format!("{other:?} is not a scan of packets"))),
        };
        let mut w = Wire::new(data, encoding)?;
        let (stamp, _) = w.header()?;
        let min = if fixed { 8 + VELODYNE_PACKET_LEN } else { 12 };
        let left = w.len(min)?;
        Ok((
            ScanCursor {
                encoding,
                fixed,
                pos: w.pos(),
                left,
            },
            stamp_of(stamp),
        ))
    }

    /// Packets not yet walked.
    pub fn left(&self) -> usize {
        self.left
    }

    /// The next packet of `data` (the same bytes given to [`ScanCursor::new`]).
    pub fn next<'a>(&mut self, data: &'a [u8]) -> Option<Result<Packet<'a>, WireError>> {
        if self.left == 0 {
            return None;
        }
        let mut w = match Wire::new(data, self.encoding) {
            Ok(w) => w,
            Err(e) => return Some(Err(e)),
        };
        w.seek(self.pos);
        let packet = (|| {
            let stamp = w.time()?;
            let n = if self.fixed {
                VELODYNE_PACKET_LEN
            } else {
                w.len(1)?
            };
            let data = w.bytes(n)?;
            Ok(Packet {
                stamp: stamp_of(stamp),
                data,
            })
        })();
        self.left -= 1;
        self.pos = w.pos();
        if packet.is_err() {
            self.left = 0;
        }
        Some(packet)
    }
}

fn stamp_of(ns: i64) -> Option<UtcTime> {
    (ns != 0).then(|| UtcTime::from_nanos(ns))
}

/// `sensor_msgs/msg/NavSatFix`.
#[derive(Clone, Debug, PartialEq)]
pub struct NavSatFix {
    /// The header's stamp (UTC); `None` when zero.
    pub stamp: Option<UtcTime>,
    /// `NavSatStatus.status`: -1 no fix, 0 fix, 1 SBAS, 2 GBAS (RTK).
    pub status: i8,
    /// `NavSatStatus.service` bits: 1 GPS, 2 GLONASS, 4 COMPASS, 8 GALILEO.
    pub service: u16,
    /// Latitude, degrees (WGS 84).
    pub latitude_deg: f64,
    /// Longitude, degrees (WGS 84).
    pub longitude_deg: f64,
    /// Altitude, metres above the WGS 84 ellipsoid.
    pub altitude_m: f64,
    /// Position covariance, m², row-major, east-north-up.
    pub covariance_m2: [f64; 9],
    /// 0 unknown, 1 approximated, 2 diagonal known, 3 known.
    pub covariance_type: u8,
}

impl NavSatFix {
    /// Reads a message.
    pub fn decode(data: &[u8], encoding: Encoding) -> Result<NavSatFix, WireError> {
        let mut w = Wire::new(data, encoding)?;
        let (stamp, _) = w.header()?;
        let status = w.i8()?;
        let service = w.u16()?;
        let latitude_deg = w.f64()?;
        let longitude_deg = w.f64()?;
        let altitude_m = w.f64()?;
        let mut covariance_m2 = [0.0; 9];
        for c in &mut covariance_m2 {
            *c = w.f64()?;
        }
        let covariance_type = w.u8()?;
        Ok(NavSatFix {
            stamp: stamp_of(stamp),
            status,
            service,
            latitude_deg,
            longitude_deg,
            altitude_m,
            covariance_m2,
            covariance_type,
        })
    }

    /// Writes the message.
    pub fn encode(&self, encoding: Encoding, frame_id: &str) -> Vec<u8> {
        let mut o = WireWriter::new(encoding);
        o.header(self.stamp.map_or(0, UtcTime::as_nanos), frame_id);
        o.u8(self.status as u8);
        o.u16(self.service);
        o.f64(self.latitude_deg);
        o.f64(self.longitude_deg);
        o.f64(self.altitude_m);
        for c in self.covariance_m2 {
            o.f64(c);
        }
        o.u8(self.covariance_type);
        o.buf
    }
}

/// `nmea_msgs/msg/Sentence`: the header's stamp (UTC, `None` when zero) and the sentence.
pub fn decode_sentence(
    data: &[u8],
    encoding: Encoding,
) -> Result<(Option<UtcTime>, &str), WireError> {
    let mut w = Wire::new(data, encoding)?;
    let (stamp, _) = w.header()?;
    Ok((stamp_of(stamp), w.string()?))
}

/// Writes an `nmea_msgs/msg/Sentence`.
pub fn encode_sentence(
    encoding: Encoding,
    stamp_ns: i64,
    frame_id: &str,
    sentence: &str,
) -> Vec<u8> {
    let mut o = WireWriter::new(encoding);
    o.header(stamp_ns, frame_id);
    o.string(sentence);
    o.buf
}

/// Writes a packets message of `kind`: a `velodyne_msgs/msg/VelodyneScan` (each packet a
/// fixed `uint8[1206]`) or a `nebula_msgs/msg/NebulaPackets` (packets of any length, each
/// with its length first), of `(stamp ns since the Unix epoch, bytes)` packets.
///
/// # Panics
/// If `kind` is neither, or a VelodyneScan packet is not 1206 bytes long.
pub fn encode_packets(
    kind: Kind,
    encoding: Encoding,
    stamp_ns: i64,
    frame_id: &str,
    packets: &[(i64, &[u8])],
) -> Vec<u8> {
    let sized = match kind {
        Kind::VelodyneScan => false,
        Kind::NebulaPackets => true,
        other => panic!("{other:?} is not a packets message"),
    };
    let mut o = WireWriter::new(encoding);
    o.header(stamp_ns, frame_id);
    o.u32(packets.len() as u32);
    o.buf
        .reserve(packets.iter().map(|(_, p)| p.len() + 14).sum());
    for (t, p) in packets {
        if !sized {
            assert_eq!(
                p.len(),
                VELODYNE_PACKET_LEN,
                "a Velodyne packet is 1206 bytes"
            );
        }
        o.time(*t);
        if sized {
            o.u32(p.len() as u32);
        }
        o.bytes(p);
    }
    o.buf
}

/// The `ros2msg` definitions of the written types, as MCAP schemas carry them (each with the
/// types it uses, separated as `ros2 bag record` does).
pub fn ros2msg_definition(kind: Kind) -> &'static str {
    match kind {
        Kind::VelodyneScan => concat!(
            "std_msgs/Header header\nVelodynePacket[] packets\n",
            "================================================================================\n",
            "MSG: std_msgs/Header\nbuiltin_interfaces/Time stamp\nstring frame_id\n",
            "================================================================================\n",
            "MSG: builtin_interfaces/Time\nint32 sec\nuint32 nanosec\n",
            "================================================================================\n",
            "MSG: velodyne_msgs/VelodynePacket\nbuiltin_interfaces/Time stamp\nuint8[1206] data\n",
        ),
        Kind::NebulaPackets => concat!(
            "std_msgs/Header header\nNebulaPacket[] packets\n",
            "================================================================================\n",
            "MSG: std_msgs/Header\nbuiltin_interfaces/Time stamp\nstring frame_id\n",
            "================================================================================\n",
            "MSG: builtin_interfaces/Time\nint32 sec\nuint32 nanosec\n",
            "================================================================================\n",
            "MSG: nebula_msgs/NebulaPacket\nbuiltin_interfaces/Time stamp\nuint8[] data\n",
        ),
        Kind::NavSatFix => concat!(
            "std_msgs/Header header\nNavSatStatus status\nfloat64 latitude\nfloat64 longitude\n",
            "float64 altitude\nfloat64[9] position_covariance\nuint8 position_covariance_type\n",
            "================================================================================\n",
            "MSG: std_msgs/Header\nbuiltin_interfaces/Time stamp\nstring frame_id\n",
            "================================================================================\n",
            "MSG: builtin_interfaces/Time\nint32 sec\nuint32 nanosec\n",
            "================================================================================\n",
            "MSG: sensor_msgs/NavSatStatus\nint8 status\nuint16 service\n",
        ),
        Kind::NmeaSentence => concat!(
            "std_msgs/Header header\nstring sentence\n",
            "================================================================================\n",
            "MSG: std_msgs/Header\nbuiltin_interfaces/Time stamp\nstring frame_id\n",
            "================================================================================\n",
            "MSG: builtin_interfaces/Time\nint32 sec\nuint32 nanosec\n",
        ),
        Kind::Other => "",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The CDR layout written out by hand from the message definitions: 4-byte header, stamp,
    /// frame id "v" (length 2 with NUL, then 2 bytes of padding), count, then each packet's
    /// stamp and 1206 bytes, the next stamp aligned to 4 (2 bytes of padding).
    #[test]
    fn velodyne_scan_cdr_layout_by_hand() {
        let a = [1u8; VELODYNE_PACKET_LEN];
        let b = [2u8; VELODYNE_PACKET_LEN];
        let m = encode_packets(
            Kind::VelodyneScan,
            Encoding::Cdr,
            5_000_000_001,
            "v",
            &[(6_000_000_002, &a), (7_000_000_003, &b)],
        );
        assert_eq!(&m[..4], &[0, 1, 0, 0]);
        assert_eq!(&m[4..8], &5i32.to_le_bytes());
        assert_eq!(&m[8..12], &1u32.to_le_bytes());
        assert_eq!(&m[12..16], &2u32.to_le_bytes());
        assert_eq!(&m[16..18], b"v\0");
        assert_eq!(&m[20..24], &2u32.to_le_bytes());
        assert_eq!(&m[24..28], &6i32.to_le_bytes());
        assert_eq!(m[32], 1);
        let second = 32 + VELODYNE_PACKET_LEN + 2;
        assert_eq!(&m[second..second + 4], &7i32.to_le_bytes());
        assert_eq!(m.len(), second + 8 + VELODYNE_PACKET_LEN);
        let (mut c, stamp) = ScanCursor::new(&m, Encoding::Cdr, Kind::VelodyneScan).unwrap();
        assert_eq!(stamp, Some(UtcTime::from_nanos(5_000_000_001)));
        assert_eq!(c.left(), 2);
        let p = c.next(&m).unwrap().unwrap();
        assert_eq!(
            (p.stamp, p.data[0]),
            (Some(UtcTime::from_nanos(6_000_000_002)), 1)
        );
        let p = c.next(&m).unwrap().unwrap();
        assert_eq!(
            (p.stamp, p.data[0]),
            (Some(UtcTime::from_nanos(7_000_000_003)), 2)
        );
        assert!(c.next(&m).is_none());
    }

    /// ROS 1: packed, with `seq` in the header and no NUL after strings.
    #[test]
    fn velodyne_scan_ros1_layout_by_hand() {
        let a = [9u8; VELODYNE_PACKET_LEN];
        let m = encode_packets(
            Kind::VelodyneScan,
            Encoding::Ros1,
            5_000_000_001,
            "v",
            &[(6_000_000_002, &a)],
        );
        assert_eq!(m.len(), 4 + 8 + 4 + 1 + 4 + 8 + VELODYNE_PACKET_LEN);
        assert_eq!(&m[12..17], &[1, 0, 0, 0, b'v']);
        let (mut c, _) = ScanCursor::new(&m, Encoding::Ros1, Kind::VelodyneScan).unwrap();
        assert_eq!(c.next(&m).unwrap().unwrap().data, &a[..]);
    }

    #[test]
    fn nebula_packets_of_any_length() {
        let m = encode_packets(
            Kind::NebulaPackets,
            Encoding::Cdr,
            1,
            "n",
            &[(2, &[1, 2, 3]), (3, &[4; 1206])],
        );
        let (mut c, _) = ScanCursor::new(&m, Encoding::Cdr, Kind::NebulaPackets).unwrap();
        assert_eq!(c.next(&m).unwrap().unwrap().data, &[1, 2, 3]);
        assert_eq!(c.next(&m).unwrap().unwrap().data.len(), 1206);
        assert!(c.next(&m).is_none());
    }

    #[test]
    fn cut_scans_are_errors_not_panics() {
        let a = [1u8; VELODYNE_PACKET_LEN];
        let m = encode_packets(
            Kind::VelodyneScan,
            Encoding::Cdr,
            1,
            "v",
            &[(2, &a), (3, &a)],
        );
        // A count too large for the bytes is refused at once; a last packet cut short when it
        // is reached.
        assert!(ScanCursor::new(&m[..m.len() - 1300], Encoding::Cdr, Kind::VelodyneScan).is_err());
        let cut = &m[..m.len() - 1];
        let (mut c, _) = ScanCursor::new(cut, Encoding::Cdr, Kind::VelodyneScan).unwrap();
        assert!(c.next(cut).unwrap().is_ok());
        assert!(c
            .next(cut)
            .unwrap()
            .unwrap_err()
            .0
            .contains("1206 bytes wanted"));
        assert!(c.next(cut).is_none());
        for cut in 0..40 {
            let _ = ScanCursor::new(&m[..cut], Encoding::Cdr, Kind::VelodyneScan);
        }
        let mut big = m.clone();
        big[20..24].copy_from_slice(&u32::MAX.to_le_bytes());
        assert!(ScanCursor::new(&big, Encoding::Cdr, Kind::VelodyneScan).is_err());
        let n = encode_packets(
            Kind::NebulaPackets,
            Encoding::Cdr,
            1,
            "n",
            &[(2, &[1, 2, 3])],
        );
        let mut bad = n.clone();
        let len_at = n.len() - 3 - 4;
        bad[len_at..len_at + 4].copy_from_slice(&1000u32.to_le_bytes());
        let (mut c, _) = ScanCursor::new(&bad, Encoding::Cdr, Kind::NebulaPackets).unwrap();
        assert!(c.next(&bad).unwrap().is_err());
        assert!(c.next(&bad).is_none());
    }

    #[test]
    fn nav_sat_fix_round_trip_and_layout() {
        let f = NavSatFix {
            stamp: Some(UtcTime::from_nanos(1_700_000_000_123_456_789)),
            status: 2,
            service: 1,
            latitude_deg: 47.5,
            longitude_deg: 19.05,
            altitude_m: 150.25,
            covariance_m2: [0.0001, 0.0, 0.0, 0.0, 0.0001, 0.0, 0.0, 0.0, 0.0004],
            covariance_type: 2,
        };
        for enc in [Encoding::Cdr, Encoding::Ros1] {
            let m = f.encode(enc, "gnss");
            assert_eq!(NavSatFix::decode(&m, enc).unwrap(), f);
        }
        // CDR: frame id "gnss" (4+5 bytes) ends at relative 17; status at 17, service aligned
        // to 18, latitude aligned to 24 (byte 28 of the message).
        let m = f.encode(Encoding::Cdr, "gnss");
        assert_eq!(m[4 + 17], 2);
        assert_eq!(&m[4 + 18..4 + 20], &1u16.to_le_bytes());
        assert_eq!(&m[28..36], &47.5f64.to_le_bytes());
        assert_eq!(m.len(), 28 + 12 * 8 + 1);
    }

    #[test]
    fn sentence_round_trip() {
        for enc in [Encoding::Cdr, Encoding::Ros1] {
            let m = encode_sentence(enc, 42, "gps", "$GPGGA,1*00");
            let (t, s) = decode_sentence(&m, enc).unwrap();
            assert_eq!((t, s), (Some(UtcTime::from_nanos(42)), "$GPGGA,1*00"));
        }
    }

    #[test]
    fn type_names() {
        assert_eq!(
            ros2_type_name("velodyne_msgs/VelodyneScan"),
            "velodyne_msgs/msg/VelodyneScan"
        );
        assert_eq!(ros2_type_name("a/msg/B"), "a/msg/B");
        assert!(Kind::of_type("nebula_msgs/msg/NebulaPackets").is_lidar());
        assert!(Kind::of_type("nmea_msgs/Sentence").is_gnss());
    }
}
