//! Any bytes as a ROS recording (MCAP, ROS 1 bag or SQLite, told by the magic), through the
//! bag reader and the message decoders: every message read and decoded, to the end or to an
//! error, never a panic, a hang or unbounded memory. The bytes are also decoded as each message
//! type directly.
#![no_main]

use bags::msg::{decode_sentence, Kind, NavSatFix, ScanCursor};
use bags::{BagReader, Encoding};

fn messages(data: &[u8], encoding: Encoding) {
    for kind in [Kind::VelodyneScan, Kind::NebulaPackets] {
        if let Ok((mut c, _)) = ScanCursor::new(data, encoding, kind) {
            while let Some(Ok(_)) = c.next(data) {}
        }
    }
    let _ = NavSatFix::decode(data, encoding);
    let _ = decode_sentence(data, encoding);
}

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    messages(data, Encoding::Cdr);
    messages(data, Encoding::Ros1);
    let path = std::env::temp_dir().join(format!("lidarfuse-fuzz-bag-{}", std::process::id()));
    if std::fs::write(&path, data).is_err() {
        return;
    }
    if let Ok(mut bag) = BagReader::open(&path) {
        let all: Vec<usize> = (0..bag.topics().len()).collect();
        bag.select(&all);
        while let Ok(Some(m)) = bag.next_message() {
            messages(m.data, m.topic.encoding_or_cdr());
        }
    }
});
