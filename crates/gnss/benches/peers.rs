//! Our GNSS log readers beside the field's crates, on the same bytes, one thread: NMEA 0183
//! against the `nmea` crate, the CSV formats against the `csv` crate. The module docs of
//! `formats/nmea.rs` and `formats/csv.rs` quote the figures.
//!
//! `cargo bench -p lidarfuse-gnss --features peers --bench peers`
//!
//! Inputs: the real Garmin drive of `../shared/data/real/gnss-nmea-nmeaparser` (its SOURCE.md)
//! and a GPS Logger CSV of 100 000 rows written here (a seeded walk). The peers do less than
//! ours: `nmea::parse_str` parses one sentence into a struct (no epochs, dates, sigmas or
//! geoid), and the `csv` reader splits records and parses the four numbers a fix needs.

use std::io::Write;
use std::path::{Path, PathBuf};

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use lidarfuse_gnss::{read_log, Format, ReadOptions};

/// The real NMEA log.
fn nmea_log() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../../shared/data/real/gnss-nmea-nmeaparser/NmeaSampleData.txt")
}

/// A GPS Logger CSV of `rows` fixes of a walk at 1 Hz near Budapest, written to `path`.
fn write_gps_logger(path: &Path, rows: usize) {
    let mut w = std::io::BufWriter::new(std::fs::File::create(path).unwrap());
    w.write_all(b"type,date time,latitude,longitude,accuracy(m),altitude(m),geoid_height(m),speed(m/s),bearing(deg),sat_used,sat_inview,name,desc\n").unwrap();
    for i in 0..rows {
        let (h, m, s) = (i / 3600 % 24, i / 60 % 60, i % 60);
        let day = 14 + i / 86_400;
        let f = i as f64;
        writeln!(
            w,
            "T,2019-10-{day:02} {h:02}:{m:02}:{s:02}.000,{:.9},{:.9},{:.0},{:.3},43.512,{:.2},{:.1},12,20,,",
            47.4979 + 1e-5 * (f * 0.01).sin(),
            19.0402 + 1e-5 * (f * 0.013).cos(),
            3.0 + (i % 5) as f64,
            110.0 + (f * 0.001).sin(),
            1.4,
            (f * 0.5) % 360.0
        )
        .unwrap();
    }
}

fn nmea(c: &mut Criterion) {
    let path = nmea_log();
    let text = std::fs::read_to_string(&path).expect("the real NMEA log (../shared/data/real)");
    let lines = text.lines().count() as u64;
    let ours = read_log(&path, &ReadOptions::default()).unwrap();
    let parsed = text.lines().filter(|l| nmea::parse_str(l).is_ok()).count();
    eprintln!(
        "{}: {lines} lines; lidarfuse: {} fixes ({} ignored lines, {} warnings); nmea crate: {parsed} sentences parsed, {} refused",
        path.display(),
        ours.fixes.len(),
        ours.report.ignored_lines,
        ours.report.warning_count(),
        lines as usize - parsed,
    );
    let mut g = c.benchmark_group("nmea");
    g.throughput(Throughput::Elements(lines));
    g.bench_function("lidarfuse_read_log", |b| {
        b.iter(|| {
            read_log(&path, &ReadOptions::default())
                .unwrap()
                .fixes
                .len()
        })
    });
    g.bench_function("nmea_crate_parse_str", |b| {
        b.iter(|| {
            let text = std::fs::read_to_string(&path).unwrap();
            text.lines().filter(|l| nmea::parse_str(l).is_ok()).count()
        })
    });
    g.finish();
}

fn csv(c: &mut Criterion) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("phone.csv");
    let rows = 100_000;
    write_gps_logger(&path, rows);
    let opts = ReadOptions {
        format: Some(Format::GpsLoggerCsv),
        ..Default::default()
    };
    assert_eq!(read_log(&path, &opts).unwrap().fixes.len(), rows);
    let mut g = c.benchmark_group("csv");
    g.throughput(Throughput::Elements(rows as u64));
    g.bench_function("lidarfuse_read_log", |b| {
        b.iter(|| read_log(&path, &opts).unwrap().fixes.len())
    });
    g.bench_function("csv_crate_records_and_numbers", |b| {
        b.iter(|| {
            let mut r = csv::ReaderBuilder::new()
                .flexible(true)
                .from_path(&path)
                .unwrap();
            let mut n = 0usize;
            for rec in r.records() {
                let rec = rec.unwrap();
                let num = |i: usize| rec.get(i).and_then(|v| v.trim().parse::<f64>().ok());
                if let (Some(_), Some(_), Some(_), Some(_)) = (num(2), num(3), num(4), num(5)) {
                    n += 1;
                }
            }
            n
        })
    });
    g.finish();
}

criterion_group!(benches, nmea, csv);
criterion_main!(benches);
