//! Any bytes as a capture, through both readers: decoding to the end or to an error, never a
//! panic, a hang or unbounded memory.
#![no_main]

use std::io::Cursor;

use vlp16::capture::PacketReader;
use vlp16::{SweepReader, Options};

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let options = Options::default();
    if let Ok(mut sweeps) = SweepReader::from_slice("fuzz.pcap", data, &options) {
        while let Ok(Some(_)) = sweeps.next_sweep() {}
        let _ = sweeps.stats().losses();
    }
    if let Ok(mut packets) = PacketReader::from_reader("fuzz.pcap", Cursor::new(data)) {
        while let Ok(Some(_)) = packets.next_datagram() {}
    }
});
