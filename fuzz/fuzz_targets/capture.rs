//! Any bytes as a capture, through both readers: decoding to the end or to an error, never a
//! panic, a hang or unbounded memory.
#![no_main]

use std::io::Cursor;

use vlp16::capture::PacketReader;
use vlp16::{FrameReader, Options};

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let options = Options::default();
    if let Ok(mut frames) = FrameReader::from_slice("fuzz.pcap", data, &options) {
        while let Ok(Some(_)) = frames.next_frame() {}
        let _ = frames.stats().losses();
    }
    if let Ok(mut packets) = PacketReader::from_reader("fuzz.pcap", Cursor::new(data)) {
        while let Ok(Some(_)) = packets.next_datagram() {}
    }
});
