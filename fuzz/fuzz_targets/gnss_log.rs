//! Any bytes as a GNSS log, detected or read as each format in turn: fixes or an error
//! naming the file and line, never a panic. The reader takes a path, so the bytes go through a
//! file of this process's own.
#![no_main]

use gnss::{Format, ReadOptions};

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let Some((&pick, log)) = data.split_first() else {
        return;
    };
    let path = std::env::temp_dir().join(format!("lidarfuse-fuzz-{}.log", std::process::id()));
    if std::fs::write(&path, log).is_err() {
        return;
    }
    let format = [
        None,
        Some(Format::Nmea),
        Some(Format::StonexCsv),
        Some(Format::GpsLoggerCsv),
        Some(Format::RtklibPos),
    ][usize::from(pick) % 5];
    let opts = ReadOptions {
        format,
        ..Default::default()
    };
    let _ = gnss::read_log(&path, &opts);
});
