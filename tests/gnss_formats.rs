//! GNSS format readers on small hand-written logs with values computed by hand, and olp's
//! failure cases (duplicate times, out-of-order rows, placemark rows, empty files, NaN fields):
//! each gives a clear warning or error, never a hang or a panic.

use lidarfuse::gnss::{self, read_log, Crs, FixQuality, Format, Geodetic, ReadOptions, TimeBase};
use lidarfuse::timebase::{GpsTime, UtcTime};

use crate::util::scratch;

fn write(dir: &std::path::Path, name: &str, text: &str) -> std::path::PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn utc(y: i32, mo: u32, d: u32, h: u32, mi: u32, s: u32, ms: u32) -> GpsTime {
    GpsTime::from_utc(UtcTime::from_civil(y, mo, d, h, mi, s, ms * 1_000_000).unwrap())
}

const PHONE: &str = "type,date time,latitude,longitude,accuracy(m),altitude(m),geoid_height(m),speed(m/s),bearing(deg),sat_used,sat_inview,name,desc
T,2019-10-14 18:40:22.500,47.4979,19.0402,3,120.5,42.9,1.2,90,12,20,,
T,2019-10-14 18:40:21,47.49789,19.04019,4,120.4,42.9,1.1,91,12,20,,
W,2019-10-14 18:40:23,47.4979,19.0402,3,120.5,42.9,0,0,12,20,Start,placemark
T,2019-10-14 18:40:23,NaN,19.0402,3,120.5,42.9,1.2,90,12,20,,
T,2019-10-14 18:40:22.500,47.4979,19.0402,3,120.5,42.9,1.2,90,12,20,,
T,2019-10-14 18:40:24,47.49791,19.04021,3,120.6,,1.2,90,12,20,,
";

/// GPS Logger CSV: placemark, NaN, duplicate and out-of-order rows counted; `;` with decimal
/// commas reads the same as `,`.
#[test]
fn gps_logger_csv_and_olp_failure_cases() {
    let dir = scratch("gnss_formats_phone");
    let comma = read_log(&write(&dir, "phone.csv", PHONE), &ReadOptions::default()).unwrap();
    assert_eq!(comma.report.format, Some(Format::GpsLoggerCsv));
    assert_eq!(comma.fixes.len(), 3);
    assert_eq!(comma.report.warnings.get("placemark row"), Some(&1));
    assert_eq!(
        comma.report.warnings.get("bad latitude/longitude"),
        Some(&1)
    );
    assert_eq!((comma.report.duplicates, comma.report.out_of_order), (1, 1));
    let f = &comma.fixes[1];
    assert_eq!(f.time, utc(2019, 10, 14, 18, 40, 22, 500));
    assert_eq!(f.time_base, TimeBase::Utc);
    // altitude above the geoid plus the app's geoid height.
    assert!((f.position.height_m - 163.4).abs() < 1e-9);
    assert!((f.sigma.east_m - 3.0 / 1.509_574).abs() < 1e-6);
    assert_eq!(f.speed_mps, Some(1.2));
    // Without a geoid height the altitude is Android's ellipsoidal height.
    assert!((comma.fixes[2].position.height_m - 120.6).abs() < 1e-9);

    let semi: String = PHONE
        .lines()
        .map(|l| {
            l.split(',')
                .map(|f| f.replacen('.', ",", if f.contains(':') { 0 } else { 1 }))
                .collect::<Vec<_>>()
                .join(";")
        })
        .collect::<Vec<_>>()
        .join("\n");
    let semi = read_log(
        &write(&dir, "phone-semicolon.csv", &semi),
        &ReadOptions::default(),
    )
    .unwrap();
    assert_eq!(
        semi.fixes,
        comma
            .fixes
            .iter()
            .map(|f| {
                let mut g = f.clone();
                g.line = f.line;
                g
            })
            .collect::<Vec<_>>()
    );
}

/// olp's Stonex CSV: DMS angles with decimal commas, the height from the ECEF columns, PDOP,
/// the English date in the receiver's local time.
#[test]
fn stonex_csv() {
    let dir = scratch("gnss_formats_stonex");
    let g = Geodetic {
        lat_deg: 47.0 + 29.0 / 60.0 + 52.44 / 3600.0,
        lon_deg: 19.0 + 2.0 / 60.0 + 24.72 / 3600.0,
        height_m: 163.25,
    };
    let [x, y, z] = g.to_ecef();
    let mut cols = vec![String::new(); 23];
    cols[0] = "\"P1\"".into();
    cols[1] = "\"47 29 52,44\"".into();
    cols[2] = "\"19 2 24,72\"".into();
    cols[3] = "120,35".into();
    cols[4] = format!("{x:.4}").replace('.', ",");
    cols[5] = format!("{y:.4}").replace('.', ",");
    cols[6] = format!("{z:.4}").replace('.', ",");
    cols[16] = "1,8".into();
    cols[17] = "0,9".into();
    cols[18] = "1,5".into();
    cols[22] = "\"Mon. 14 Oct 2019 20:40:22\"".into();
    let text = format!("Point;Lat;Lon;Elev\n{}\n", cols.join(";"));
    let opts = ReadOptions {
        utc_offset_s: 7200,
        ..Default::default()
    };
    let log = read_log(&write(&dir, "stonex.csv", &text), &opts).unwrap();
    assert_eq!(log.report.format, Some(Format::StonexCsv));
    let f = &log.fixes[0];
    assert_eq!(f.time, utc(2019, 10, 14, 18, 40, 22, 0));
    assert!(
        (f.position.lat_deg - g.lat_deg).abs() < 1e-12
            && (f.position.lon_deg - g.lon_deg).abs() < 1e-12
    );
    assert!((f.position.height_m - 163.25).abs() < 1e-3);
    assert_eq!(f.quality, FixQuality::Unknown);
    // HDOP 0.9 x 0.5 m / sqrt 2 per axis; VDOP 1.5 x 0.5 m up; olp's metres PDOP x 0.5.
    assert!(
        (f.sigma.east_m - 0.45 / 2f64.sqrt()).abs() < 1e-12 && (f.sigma.up_m - 0.75).abs() < 1e-12
    );
    assert!((f.olp_accuracy_m(0.5) - 0.9).abs() < 1e-12);

    // The same row re-saved with `,` separators: decimal-comma fields are then quoted.
    let quoted: Vec<String> = cols
        .iter()
        .map(|c| format!("\"{}\"", c.trim_matches('"')))
        .collect();
    let text = format!("Point,Lat,Lon,Elev\n{}\n", quoted.join(","));
    let comma = read_log(&write(&dir, "stonex-comma.csv", &text), &opts).unwrap();
    assert_eq!(comma.report.format, Some(Format::StonexCsv));
    assert_eq!(comma.fixes[0].position, f.position);
    assert_eq!(comma.fixes[0].time, f.time);
}

/// RTKLIB .pos in GPST and UTC, lat/lon and ECEF, calendar and week/seconds time.
#[test]
fn rtklib_pos_variants() {
    let dir = scratch("gnss_formats_rtklib");
    let llh = "% program   : RTKPOST ver.2.4.3\n% (lat/lon/height=WGS84/ellipsoidal,Q=1:fix,2:float,3:sbas,4:dgps,5:single,6:ppp,ns=# of satellites)\n%  GPST                  latitude(deg) longitude(deg)  height(m)   Q  ns   sdn(m)   sde(m)   sdu(m)  sdne(m)  sdeu(m)  sdun(m) age(s)  ratio\n2019/10/14 18:40:40.000   47.497900000   19.040200000   163.2500   1  12   0.0080   0.0060   0.0150   0.0010  -0.0020   0.0030   1.00   45.2\n2019/10/14 18:40:41.000   47.497901000   19.040201000   163.2600   2  11   0.1500   0.1200   0.3000   0.0010  -0.0020   0.0030   1.00    2.1\n";
    let log = read_log(&write(&dir, "gpst.pos", llh), &ReadOptions::default()).unwrap();
    assert_eq!(log.report.format, Some(Format::RtklibPos));
    let f = &log.fixes[0];
    // GPST 18:40:40 is UTC 18:40:22 (18 leap seconds).
    assert_eq!(f.time, utc(2019, 10, 14, 18, 40, 22, 0));
    assert_eq!(
        (f.time_base, f.quality, f.satellites),
        (TimeBase::Gps, FixQuality::RtkFixed, Some(12))
    );
    assert_eq!(
        (f.sigma.east_m, f.sigma.north_m, f.sigma.up_m),
        (0.006, 0.008, 0.015)
    );
    assert_eq!(log.fixes[1].quality, FixQuality::RtkFloat);

    let utc_file = llh
        .replace("%  GPST ", "%  UTC  ")
        .replace("18:40:40", "18:40:22");
    let u = read_log(&write(&dir, "utc.pos", &utc_file), &ReadOptions::default()).unwrap();
    assert_eq!(
        (u.fixes[0].time, u.fixes[0].time_base),
        (f.time, TimeBase::Utc)
    );

    // GPS week 2075 (1980-01-06 + 2075 weeks = 2019-10-13), 2019-10-14 is a Monday: 86400 s into the week, plus 18:40:40.
    let week = llh
        .replace("2019/10/14 18:40:40.000", "2075 153640.000")
        .replace("2019/10/14 18:40:41.000", "2075 153641.000");
    let w = read_log(&write(&dir, "week.pos", &week), &ReadOptions::default()).unwrap();
    assert_eq!(w.fixes[0].time, f.time);

    let g = Geodetic {
        lat_deg: 47.4979,
        lon_deg: 19.0402,
        height_m: 163.25,
    };
    let [x, y, z] = g.to_ecef();
    let ecef = format!("%  GPST                      x-ecef(m)      y-ecef(m)      z-ecef(m)   Q  ns   sdx(m)   sdy(m)   sdz(m)  sdxy(m)  sdyz(m)  sdzx(m) age(s)  ratio\n2019/10/14 18:40:40.000 {x:.4} {y:.4} {z:.4} 1 12 0.0100 0.0100 0.0100 0.0000 0.0000 0.0000 1.0 40.0\n");
    let e = read_log(&write(&dir, "ecef.pos", &ecef), &ReadOptions::default()).unwrap();
    let p = e.fixes[0].position;
    assert!((p.lat_deg - g.lat_deg).abs() < 1e-9 && (p.height_m - g.height_m).abs() < 1e-3);
    // An isotropic 1 cm ECEF sigma stays 1 cm on every local axis.
    for s in [
        e.fixes[0].sigma.east_m,
        e.fixes[0].sigma.north_m,
        e.fixes[0].sigma.up_m,
    ] {
        assert!((s - 0.01).abs() < 1e-9);
    }
}

/// Generic CSV through a column mapping: UNIX time with lat/lon, and EOV x/y back to the
/// EOV reference point of `crs_reference_values`.
#[test]
fn generic_csv_mappings() {
    let dir = scratch("gnss_formats_generic");
    let map: gnss::ColumnMap = "unix=t,lat=lat,lon=lon,h=h,sigma=s".parse().unwrap();
    let text = "t,lat,lon,h,s\n1571078422.25,47.4979,19.0402,163.2,0.03\n1571078423.25,nan,19.0402,163.2,0.03\n";
    let opts = ReadOptions {
        columns: Some(map),
        ..Default::default()
    };
    let log = read_log(&write(&dir, "unix.csv", text), &opts).unwrap();
    assert_eq!(log.fixes.len(), 1);
    assert_eq!(log.fixes[0].time, utc(2019, 10, 14, 18, 40, 22, 250));
    assert_eq!(log.fixes[0].sigma.east_m, 0.03);
    assert_eq!(log.report.warnings.get("bad number"), Some(&1));

    let map: gnss::ColumnMap = "iso=0,x=1,y=2,z=3,crs=EPSG:23700,hdop=4".parse().unwrap();
    let text = "2019-10-14T20:40:22+02:00;649454,155;239329,411;163,2;0,8\n";
    let opts = ReadOptions {
        columns: Some(map),
        ..Default::default()
    };
    let log = read_log(&write(&dir, "eov.csv", text), &opts).unwrap();
    let p = log.fixes[0].position;
    assert!(
        (p.lat_deg - 47.4979).abs() < 2e-8 && (p.lon_deg - 19.0402).abs() < 2e-8,
        "{p:?}"
    );
    assert_eq!(log.fixes[0].time, utc(2019, 10, 14, 18, 40, 22, 0));
    assert_eq!(
        (log.fixes[0].satellites, log.fixes[0].speed_mps),
        (None, None)
    );

    // Satellites, speed and course where the log has them; a count that is no whole number is
    // left out, not rounded.
    let map: gnss::ColumnMap = "unix=0,lat=1,lon=2,sats=3,speed=4,course=5"
        .parse()
        .unwrap();
    let text = "1571078422,47.4979,19.0402,14,1.25,271.5\n1571078423,47.4979,19.0402,7.5,0,0\n";
    let opts_motion = ReadOptions {
        columns: Some(map),
        ..Default::default()
    };
    let log = read_log(&write(&dir, "motion.csv", text), &opts_motion).unwrap();
    let f = &log.fixes[0];
    assert_eq!(
        (f.satellites, f.speed_mps, f.course_deg),
        (Some(14), Some(1.25), Some(271.5))
    );
    assert_eq!(log.fixes[1].satellites, None);

    // One run can mix logs: with a mapping given, an NMEA log is still read as NMEA.
    let nmea = crate::util::real("gnss-nmea-nmeaparser/TrimbleR2SampleData.txt");
    let log = read_log(&nmea, &opts).unwrap();
    assert_eq!(
        (log.report.format, log.fixes.len()),
        (Some(Format::Nmea), 34)
    );
}

/// Empty files, files of garbage and logs without a single fix are errors naming the file;
/// NMEA duplicates and out-of-order epochs are counted.
#[test]
fn bad_logs_are_clear_errors() {
    let dir = scratch("gnss_formats_bad");
    let empty = write(&dir, "empty.nmea", "");
    let e = read_log(&empty, &ReadOptions::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("empty.nmea") && e.contains("empty"), "{e}");
    let junk = write(&dir, "junk.txt", "hello\nworld\n");
    let e = read_log(&junk, &ReadOptions::default())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("junk.txt") && e.contains("unknown GNSS log format"),
        "{e}"
    );
    let nofix = write(
        &dir,
        "nofix.nmea",
        "$GPGGA,,,,,,0,00,99.99,,,,,,*48\n$GPRMC,,V,,,,,,,,,,N*53\n",
    );
    let e = read_log(&nofix, &ReadOptions::default())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("nofix.nmea") && e.contains("no usable GNSS fix"),
        "{e}"
    );

    // Two epochs, then the first again (a duplicate), then an earlier one (out of order), then
    // a sentence with a broken checksum.
    let a = "$GPRMC,213121.000,A,4404.1295864,N,12118.8685453,W,000.0,122.7,070416,,,D*72";
    let b = "$GPRMC,213122.000,A,4404.1296266,N,12118.8685655,W,000.0,122.7,070416,,,D*7E";
    let bad = "$GPRMC,213123.000,A,4404.1296266,N,12118.8685655,W,000.0,122.7,070416,,,D*7E";
    let text = format!("{b}\n{a}\n{b}\n{bad}\n");
    let log = read_log(&write(&dir, "order.nmea", &text), &ReadOptions::default()).unwrap();
    assert_eq!(log.fixes.len(), 2);
    assert_eq!((log.report.duplicates, log.report.out_of_order), (1, 1));
    assert_eq!(log.report.warnings.get("bad checksum"), Some(&1));
    assert!(log.fixes[0].time < log.fixes[1].time);
}

/// Midnight in a GGA-only log: the date given for the first fix rolls over when the time of
/// day falls back.
#[test]
fn nmea_midnight_without_rmc() {
    let dir = scratch("gnss_formats_midnight");
    let sentence = |body: &str| {
        let sum = body.bytes().fold(0u8, |a, b| a ^ b);
        format!("${body}*{sum:02X}\n")
    };
    let text = sentence("GPGGA,235959.50,4729.874,N,01902.412,E,4,12,0.8,120.0,M,43.0,M,1.0,0001")
        + &sentence("GPGGA,000000.50,4729.874,N,01902.412,E,4,12,0.8,120.0,M,43.0,M,1.0,0001");
    let path = write(&dir, "gga.nmea", &text);
    let opts = ReadOptions {
        date: Some((2019, 12, 31)),
        ..Default::default()
    };
    let log = read_log(&path, &opts).unwrap();
    assert_eq!(log.fixes[0].time, utc(2019, 12, 31, 23, 59, 59, 500));
    assert_eq!(log.fixes[1].time, utc(2020, 1, 1, 0, 0, 0, 500));
    assert_eq!(log.fixes[0].quality, FixQuality::RtkFixed);
    assert!((log.fixes[0].position.height_m - 163.0).abs() < 1e-9);
    let e = read_log(&path, &ReadOptions::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("no date"), "{e}");
}

/// EOV (EPSG:23700) and UTM 34N (EPSG:32634) of a point in Budapest, as PROJ 9 gives them
/// (`cs2cs EPSG:4326 EPSG:23700`; proj4rs agrees to nanometres).
#[test]
fn crs_reference_values() {
    let g = Geodetic {
        lat_deg: 47.4979,
        lon_deg: 19.0402,
        height_m: 0.0,
    };
    let [e, n, _] = Crs::from_epsg(23700).unwrap().forward(&g).unwrap();
    assert!(
        (e - 649_454.155).abs() < 5e-4 && (n - 239_329.411).abs() < 5e-4,
        "EOV {e} {n}"
    );
    let [e, n, _] = Crs::from_epsg(32634).unwrap().forward(&g).unwrap();
    assert!(
        (e - 352_397.326).abs() < 5e-4 && (n - 5_262_357.796).abs() < 5e-4,
        "UTM {e} {n}"
    );
    let back = Crs::from_epsg(23700)
        .unwrap()
        .inverse([649_454.155, 239_329.411, 0.0])
        .unwrap();
    // The reference is rounded to 0.5 mm, about 1e-8 degrees.
    assert!((back.lat_deg - 47.4979).abs() < 2e-8 && (back.lon_deg - 19.0402).abs() < 2e-8);
    assert!(Crs::from_epsg(1).is_err());
    assert!(Crs::from_epsg(4326).is_err());
}

/// With the `proj` feature, PROJ and proj4rs agree to under a millimetre over a grid around
/// Budapest, in EOV and UTM.
#[cfg(feature = "proj")]
#[test]
fn proj_and_proj4rs_agree() {
    for code in [23700, 32634] {
        let a = Crs::from_epsg_with(code, gnss::Backend::Proj4rs).unwrap();
        let b = Crs::from_epsg_with(code, gnss::Backend::Proj).unwrap();
        let pts: Vec<Geodetic> = (0..100)
            .map(|i| Geodetic {
                lat_deg: 46.0 + (i % 10) as f64 * 0.3,
                lon_deg: 16.5 + (i / 10) as f64 * 0.5,
                height_m: 0.0,
            })
            .collect();
        let (pa, pb) = (a.forward_many(&pts).unwrap(), b.forward_many(&pts).unwrap());
        for (x, y) in pa.iter().zip(&pb) {
            assert!(
                (x[0] - y[0]).abs() < 1e-3 && (x[1] - y[1]).abs() < 1e-3,
                "EPSG:{code} {x:?} {y:?}"
            );
        }
    }
}

/// Damaged logs never panic: every real log and every format above cut at 100 offsets, with
/// random bytes overwritten, and as pure random bytes. Each read ends in fixes or a clean error.
#[test]
fn damaged_logs_never_panic() {
    let dir = scratch("gnss_formats_damaged");
    let mut inputs: Vec<Vec<u8>> = [
        "gnss-nmea-nmeaparser/TrimbleR2SampleData.txt",
        "gnss-nmea-gpsd/bundg_zeus_9.log",
        "gnss-nmea-gpsd/bt451.log",
        "gnss-nmea-gpsd/ublox-zed-f9p-nmea.log",
    ]
    .iter()
    .map(|r| std::fs::read(crate::util::real(r)).unwrap())
    .collect();
    inputs.push(PHONE.as_bytes().to_vec());
    let mut rng = crate::util::Rng(0x5EED_6E55);
    let path = dir.join("damaged.log");
    let mut reads = 0;
    for input in &inputs {
        for k in 0..100 {
            let mut bytes = input[..rng.below(input.len() + 1)].to_vec();
            if k % 2 == 1 {
                for _ in 0..(1 + rng.below(20)) {
                    if !bytes.is_empty() {
                        let i = rng.below(bytes.len());
                        bytes[i] = rng.next() as u8;
                    }
                }
            }
            std::fs::write(&path, &bytes).unwrap();
            let _ = read_log(&path, &ReadOptions::default());
            reads += 1;
        }
    }
    for _ in 0..50 {
        let bytes: Vec<u8> = (0..rng.below(5000)).map(|_| rng.next() as u8).collect();
        std::fs::write(&path, &bytes).unwrap();
        assert!(read_log(&path, &ReadOptions::default()).is_err());
        reads += 1;
    }
    assert_eq!(reads, 550);
}
