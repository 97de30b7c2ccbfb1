//! The simulator's GNSS logs read back by `crates/gnss`: every fix at its time, position to the
//! written precision, quality and sigma as reported; the dropout has no RTK fix and the phone
//! keeps reporting through it.

use lidarfuse::gnss::{read_log, EnuFrame, FixQuality, Format, ReadOptions};
use lidarfuse::sim::logs::{self, PhoneOptions, RtkOptions, SimFix};
use lidarfuse::sim::{self, Mount, Path, Scene};
use lidarfuse::timebase::{GpsTime, UtcTime};

use crate::util::scratch;

fn fixes() -> (Scene, Vec<SimFix>, Vec<SimFix>, UtcTime) {
    let scene = Scene::new(sim::default_scene()).unwrap();
    let path = Path::new(sim::default_path()).unwrap();
    let mount = Mount::default();
    let start = UtcTime::from_civil(2019, 10, 14, 23, 58, 30, 250_000_000).unwrap();
    let rtk = logs::rtk_fixes(&scene, &path, &mount, start, &RtkOptions::default(), 5);
    let phone = logs::phone_fixes(&scene, &path, &mount, start, &PhoneOptions::default(), 5);
    (scene, rtk, phone, start)
}

fn compare(
    name: &str,
    written: &[SimFix],
    read: &[lidarfuse::gnss::Fix],
    frame: &EnuFrame,
    tol_m: f64,
) {
    assert_eq!(read.len(), written.len(), "{name}");
    for (w, r) in written.iter().zip(read) {
        assert_eq!(r.time, GpsTime::from_utc(w.time), "{name}");
        let d = frame.to_enu(&r.position);
        let e = frame.to_enu(&w.reported);
        for i in 0..3 {
            assert!(
                (d[i] - e[i]).abs() < tol_m,
                "{name} {}: axis {i} {} vs {}",
                w.time,
                d[i],
                e[i]
            );
        }
    }
}

#[test]
fn every_simulated_log_reads_back() {
    let dir = scratch("sim_logs");
    let (scene, rtk, phone, _) = fixes();
    let frame = EnuFrame::new(scene.file.origin);
    let write = |name: &str, f: &dyn Fn(&mut Vec<u8>) -> std::io::Result<()>| {
        let mut buf = Vec::new();
        f(&mut buf).unwrap();
        let p = dir.join(name);
        std::fs::write(&p, buf).unwrap();
        p
    };
    let nmea = write("rtk.nmea", &|w| logs::write_nmea(w, &rtk));
    let stonex = write("rtk-stonex.csv", &|w| logs::write_stonex_csv(w, &rtk, 7200));
    let pos = write("rtk.pos", &|w| logs::write_rtklib_pos(w, &rtk));
    let csv = write("phone.csv", &|w| logs::write_gps_logger_csv(w, &phone));

    let read =
        |p: &std::path::Path, o: ReadOptions| read_log(p, &o).unwrap_or_else(|e| panic!("{e}"));
    let n = read(&nmea, ReadOptions::default());
    assert_eq!(n.report.format, Some(Format::Nmea));
    assert_eq!(n.report.warning_count(), 0, "{:?}", n.report.messages);
    compare("nmea", &rtk, &n.fixes, &frame, 5e-4);
    for (w, r) in rtk.iter().zip(&n.fixes) {
        assert_eq!(r.quality, w.quality);
        assert!(
            (r.sigma.east_m - w.sigma_enu_m[0]).abs() < 1e-4
                && (r.sigma.up_m - w.sigma_enu_m[2]).abs() < 1e-4
        );
    }
    let s = read(
        &stonex,
        ReadOptions {
            utc_offset_s: 7200,
            ..Default::default()
        },
    );
    assert_eq!(s.report.format, Some(Format::StonexCsv));
    compare("stonex", &rtk, &s.fixes, &frame, 5e-4);
    let p = read(&pos, ReadOptions::default());
    assert_eq!(p.report.format, Some(Format::RtklibPos));
    compare("rtklib", &rtk, &p.fixes, &frame, 5e-4);
    assert!(p
        .fixes
        .iter()
        .zip(&rtk)
        .all(|(r, w)| r.quality == w.quality));
    let c = read(&csv, ReadOptions::default());
    assert_eq!(c.report.format, Some(Format::GpsLoggerCsv));
    compare("gps logger", &phone, &c.fixes, &frame, 2e-3);

    // The drive crosses UTC midnight; the dropout (160..180 s) has no RTK fix, the phone has 20.
    let in_dropout = |f: &SimFix, start: f64| {
        let t = (f.time.as_nanos() as f64 * 1e-9) - start;
        (160.0..180.0).contains(&t)
    };
    let start = UtcTime::from_civil(2019, 10, 14, 23, 58, 30, 250_000_000)
        .unwrap()
        .as_nanos() as f64
        * 1e-9;
    assert_eq!(rtk.iter().filter(|f| in_dropout(f, start)).count(), 0);
    assert_eq!(phone.iter().filter(|f| in_dropout(f, start)).count(), 20);
    assert!(rtk.iter().any(|f| f.quality == FixQuality::RtkFloat));
    assert!(n
        .fixes
        .last()
        .unwrap()
        .time
        .to_utc()
        .to_string()
        .starts_with("2019-10-15"));
    // Phone errors are metres, RTK fixed centimetres.
    let err = |f: &SimFix| {
        let (a, b) = (frame.to_enu(&f.reported), frame.to_enu(&f.truth));
        (a[0] - b[0]).hypot(a[1] - b[1])
    };
    let fixed: Vec<f64> = rtk
        .iter()
        .filter(|f| f.quality == FixQuality::RtkFixed)
        .map(err)
        .collect();
    let ph: Vec<f64> = phone.iter().filter(|f| !f.outlier).map(err).collect();
    let rms = |v: &[f64]| (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt();
    assert!(
        rms(&fixed) < 0.03 && rms(&ph) > 1.0,
        "{} {}",
        rms(&fixed),
        rms(&ph)
    );
}
