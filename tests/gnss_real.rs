//! GNSS readers on real logs: gpsd's regression logs against gpsd's own decoded output
//! (`*.log.chk`), and the 137 km Garmin drive of NmeaParser (SOURCE.md reference values).

use std::collections::HashMap;

use lidarfuse::gnss::{read_log, FixQuality, Log, ReadOptions};
use serde_json::Value;

use crate::util::real;

fn log(rel: &str) -> Log {
    read_log(&real(rel), &ReadOptions::default()).unwrap_or_else(|e| panic!("{e}"))
}

/// UTC time of day in milliseconds of a fix.
fn tod_ms(f: &lidarfuse::gnss::Fix) -> i64 {
    f.time
        .to_utc()
        .as_nanos()
        .div_euclid(1_000_000)
        .rem_euclid(86_400_000)
}

/// gpsd's reports in a `.chk` file, each with the time of day (ms) of the last input sentence
/// that carried a time before it.
fn gpsd_reports(rel: &str) -> Vec<(i64, Value)> {
    let text = std::fs::read_to_string(real(rel)).unwrap();
    let mut out = Vec::new();
    let mut last_tod = -1;
    for line in text.lines() {
        if let Some(body) = line.strip_prefix('$') {
            let f: Vec<&str> = body.split(',').collect();
            let kind = f[0].get(2..).unwrap_or("");
            let t = match kind {
                "GGA" | "RMC" | "GNS" | "GST" => f.get(1),
                "GLL" => f.get(5),
                _ => None,
            };
            if let Some(t) = t.filter(|t| t.len() >= 6) {
                let n = |r: std::ops::Range<usize>| t[r].parse::<i64>().unwrap();
                let frac: f64 = t[6..].parse::<f64>().unwrap_or(0.0);
                last_tod = ((n(0..2) * 60 + n(2..4)) * 60 + n(4..6)) * 1000
                    + (frac * 1000.0).round() as i64;
            }
        } else if line.starts_with('{') {
            out.push((last_tod, serde_json::from_str(line).unwrap()));
        }
    }
    out
}

const GPSD_LOGS: [&str; 12] = [
    "bt451",
    "bundg_zeus_9",
    "haicom-305N",
    "nl2008u",
    "polarx2",
    "sirfstarv-nmea",
    "skytraq-dgps",
    "skytraq",
    "telit-he910",
    "ublox-8",
    "ublox-lea-5q",
    "ublox-zed-f9p-nmea",
];

/// Every gpsd TPV report with a time and a 2D/3D fix has a fix of ours at that time with the
/// same latitude, longitude and heights; every GST report's sigmas and every SKY report's DOPs
/// equal ours at the epoch it followed.
#[test]
fn gpsd_logs_match_gpsd_decoded_output() {
    let mut total = (0, 0, 0);
    for name in GPSD_LOGS {
        let rel = format!("gnss-nmea-gpsd/{name}.log");
        let ours = read_log(&real(&rel), &ReadOptions::default());
        let reports = gpsd_reports(&format!("{rel}.chk"));
        // gpsd reports as it goes; a time may get several reports as sentences arrive.
        let mut tpv: HashMap<String, Vec<&Value>> = HashMap::new();
        for (_, v) in &reports {
            if v["class"] == "TPV" && v["mode"].as_i64().unwrap_or(0) >= 2 && v["lat"].is_number() {
                if let Some(t) = v["time"].as_str() {
                    tpv.entry(t.to_string()).or_default().push(v);
                }
            }
        }
        let tpv_fixes: Vec<(&String, &Vec<&Value>)> = tpv.iter().collect();
        let Ok(ours) = ours else {
            assert!(
                tpv_fixes.is_empty(),
                "{name}: we found no fix, gpsd found {}",
                tpv_fixes.len()
            );
            continue;
        };
        let by_tod: HashMap<i64, &lidarfuse::gnss::Fix> =
            ours.fixes.iter().map(|f| (tod_ms(f), f)).collect();
        let mut matched = 0;
        for (t, vs) in &tpv_fixes {
            let hms = &t[11..23];
            let tod = (hms[0..2].parse::<i64>().unwrap() * 60 + hms[3..5].parse::<i64>().unwrap())
                * 60_000
                + (hms[6..].parse::<f64>().unwrap() * 1000.0).round() as i64;
            let f = by_tod
                .get(&tod)
                .unwrap_or_else(|| panic!("{name}: no fix of ours at gpsd's {t}"));
            let same = |v: &&&Value| {
                (f.position.lat_deg - v["lat"].as_f64().unwrap()).abs() < 1e-8
                    && (f.position.lon_deg - v["lon"].as_f64().unwrap()).abs() < 1e-8
            };
            let v = vs.iter().rev().find(same).unwrap_or_else(|| {
                panic!(
                    "{name} {t}: {:?} is none of gpsd's {:?}",
                    f.position,
                    vs.iter()
                        .map(|v| (v["lat"].as_f64(), v["lon"].as_f64()))
                        .collect::<Vec<_>>()
                )
            });
            let hae = vs.iter().rev().find_map(|v| v["altHAE"].as_f64());
            let msl = vs.iter().rev().find_map(|v| v["altMSL"].as_f64());
            if let (Some(hae), Some(msl), true) = (hae, msl, f.sigma.up_m.is_finite()) {
                // Where the log gives no geoid separation, gpsd uses its own coarse geoid table
                // and we EGM2008: they differ by up to a metre. Otherwise exact.
                let tol = if ours.report.geoid_model_fixes > 0 {
                    1.0
                } else {
                    2e-3
                };
                assert!(
                    (f.position.height_m - hae).abs() < tol,
                    "{name} {t}: height {} vs gpsd altHAE {hae}",
                    f.position.height_m
                );
                let sep = hae - msl;
                assert!(
                    (f.position.height_m - sep - msl).abs() < tol,
                    "{name} {t}: altitude"
                );
            }
            let _ = v;
            matched += 1;
        }
        // Our extra fixes are the edge cases gpsd reports without a time: an epoch before the
        // log's first date (dated by us from the next RMC), a 2D fix with 0 satellites, an RMC
        // stamped half a second after its GLL/ZDA epoch (bt451).
        assert!(
            ours.fixes.len() - matched <= 3,
            "{name}: {} fixes, gpsd {matched}",
            ours.fixes.len()
        );
        let (mut gst, mut dops) = (0, 0);
        for (tod, v) in &reports {
            let Some(f) = by_tod.get(tod) else { continue };
            if v["class"] == "GST" {
                gst += 1;
                let s = f.reported.sigma_enu_m.unwrap();
                assert!(
                    (s[1] - v["lat"].as_f64().unwrap()).abs() < 1e-9,
                    "{name}: GST lat sigma"
                );
                assert!(
                    (s[0] - v["lon"].as_f64().unwrap()).abs() < 1e-9,
                    "{name}: GST lon sigma"
                );
            }
            if v["class"] == "SKY" {
                for (k, ours) in [
                    ("hdop", f.dop.hdop),
                    ("vdop", f.dop.vdop),
                    ("pdop", f.dop.pdop),
                ] {
                    if let (Some(g), Some(o)) = (v[k].as_f64(), ours) {
                        assert!((g - o).abs() < 0.011, "{name} {tod}: {k} {o} vs gpsd {g}");
                        dops += 1;
                    }
                }
            }
        }
        eprintln!(
            "{name}: {} fixes, {matched} gpsd TPV matched, {gst} GST and {dops} DOPs compared, {} warnings",
            ours.fixes.len(),
            ours.report.warning_count()
        );
        total.0 += matched;
        total.1 += gst;
        total.2 += dops;
    }
    // Not vacuous: (TPV, GST, DOP) comparisons made over the twelve logs.
    assert!(
        total.0 > 600 && total.1 > 100 && total.2 > 1000,
        "{total:?}"
    );
}

/// NmeaParser's Garmin drive: 4469 fixes across UTC midnight and two logger sessions, with
/// the banner lines skipped, each fix at a 2 s step but for the three gaps SOURCE.md lists.
#[test]
fn garmin_drive_all_fixes_across_midnight() {
    let log = log("gnss-nmea-nmeaparser/NmeaSampleData.txt");
    assert_eq!(log.fixes.len(), 4469);
    assert_eq!(log.report.warning_count(), 0, "{:?}", log.report.messages);
    assert_eq!(log.report.no_fix_epochs, 0);
    let first = log.fixes[0].time.to_utc();
    let last = log.fixes.last().unwrap().time.to_utc();
    assert_eq!(first.to_string(), "2005-09-25T23:52:34.000000Z");
    assert_eq!(last.to_string(), "2005-09-26T02:56:32.000000Z");
    let mut gaps: Vec<i64> = log
        .fixes
        .windows(2)
        .map(|w| (w[1].time.as_nanos() - w[0].time.as_nanos()) / 1_000_000_000)
        .filter(|&d| d != 2)
        .collect();
    gaps.sort();
    assert_eq!(gaps, vec![60, 798, 1250]);
    let q = |want| log.fixes.iter().filter(|f| f.quality == want).count();
    assert_eq!((q(FixQuality::Single), q(FixQuality::Dgps)), (3494, 975));
    let f0 = &log.fixes[0];
    // 3925.9702 N 11945.9354 W, 1378.6 m MSL with -22.1 m separation; PGRME 2.3 m.
    assert!((f0.position.lat_deg - (39.0 + 25.9702 / 60.0)).abs() < 1e-12);
    assert!((f0.position.lon_deg + (119.0 + 45.9354 / 60.0)).abs() < 1e-12);
    assert!((f0.position.height_m - 1356.5).abs() < 1e-9);
    assert_eq!(f0.reported.horizontal_m, Some(2.3));
    assert_eq!(f0.dop.hdop, Some(0.8));
    assert!((f0.speed_mps.unwrap() - 45.1 * 1852.0 / 3600.0).abs() < 1e-9);
}

/// The Trimble R2 log: 34 epochs, GST sigmas, DGPS and RTK-float qualities, ZDA stamped 50 ms
/// after its epoch joining it, per-system GNS sentences without positions ignored.
#[test]
fn trimble_r2_gst_and_qualities() {
    let log = log("gnss-nmea-nmeaparser/TrimbleR2SampleData.txt");
    assert_eq!(log.fixes.len(), 34);
    let q = |want| log.fixes.iter().filter(|f| f.quality == want).count();
    assert_eq!((q(FixQuality::Dgps), q(FixQuality::RtkFloat)), (25, 9));
    let f0 = &log.fixes[0];
    assert_eq!(
        f0.reported.sigma_enu_m.map(|s| [s[0], s[1], s[2]]),
        Some([0.049, 0.050, 0.070])
    );
    assert_eq!(
        (f0.sigma.east_m, f0.sigma.north_m, f0.sigma.up_m),
        (0.049, 0.050, 0.070)
    );
    assert!((f0.position.height_m - (403.600 - 32.133)).abs() < 1e-9);
    assert_eq!(f0.time.to_utc().to_string(), "2017-12-20T23:56:47.000000Z");
    assert_eq!(log.report.warning_count(), 0, "{:?}", log.report.messages);
}

/// The smoothed Garmin drive agrees with the receiver's own Doppler speed and course (RMC),
/// which the filter is told not to use here: an independent check of the velocity and heading
/// it derives from positions alone, at car speed.
#[test]
fn garmin_drive_velocity_matches_receiver_doppler() {
    use lidarfuse::gnss::{estimate, CrsChoice, Doppler, EstimateOptions, MotionModel};
    let log = log("gnss-nmea-nmeaparser/NmeaSampleData.txt");
    let opts = EstimateOptions {
        crs: CrsChoice::Utm,
        motion: MotionModel::CAR,
        doppler: Doppler {
            enabled: false,
            ..Default::default()
        },
        ..Default::default()
    };
    let (traj, report) = estimate(&[&log.fixes], &opts).unwrap();
    assert_eq!(report.epochs, 4469);
    let mut cur = traj.cursor();
    let (mut dv, mut dh) = (Vec::new(), Vec::new());
    for f in &log.fixes {
        let (Some(v), Some(c)) = (f.speed_mps, f.course_deg) else {
            continue;
        };
        let s = cur.at(f.time).unwrap();
        let speed = s.velocity_mps[0].hypot(s.velocity_mps[1]);
        dv.push((speed - v).abs());
        if v > 5.0 {
            let (gamma, _) = traj.crs().grid_at(&f.position).unwrap();
            let d = (s.heading_rad - gamma).to_degrees() - c;
            dh.push((d + 540.0).rem_euclid(360.0) - 180.0);
        }
    }
    let median = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    let mut adh: Vec<f64> = dh.iter().map(|d| d.abs()).collect();
    let (mv, mh) = (median(&mut dv), median(&mut adh));
    eprintln!("Garmin drive vs RMC: median |speed error| {mv:.3} m/s, median |course error| {mh:.3} deg over {} moving fixes", adh.len());
    assert!(mv < 0.3 && mh < 1.0, "{mv} m/s, {mh} deg");
}
