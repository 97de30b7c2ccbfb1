//! Writing captures: UDP datagrams framed as Ethernet + IPv4 + UDP, in pcapng (one Ethernet
//! interface, nanosecond timestamps) as Wireshark's dumpcap writes it. The recorder
//! ([`crate::live`]) and the simulator write through it; [`super::PacketReader`] reads it back.

use std::io::{self, Write};
use std::net::SocketAddrV4;

use timebase::UtcTime;

/// The Ethernet source address written: Velodyne's OUI 60:76:88.
const SENSOR_MAC: [u8; 6] = [0x60, 0x76, 0x88, 0x00, 0x00, 0x01];

/// Ethernet (to broadcast, from Velodyne's OUI 60:76:88) + IPv4 (no options, don't fragment, TTL 64,
/// header checksum set) + UDP (checksum 0, "none") around `payload`, into `out`.
///
/// ```
/// use std::net::SocketAddrV4;
/// let mut frame = Vec::new();
/// let from: SocketAddrV4 = "192.168.1.201:2368".parse().unwrap();
/// let to: SocketAddrV4 = "255.255.255.255:2368".parse().unwrap();
/// lidarfuse_vlp16::capture::write::udp_frame(&mut frame, from, to, &[1, 2, 3]);
/// assert_eq!(frame.len(), 14 + 20 + 8 + 3);
/// let udp = lidarfuse_vlp16::capture::link::udp_of_frame(1, &frame).unwrap();
/// assert_eq!((udp.src_port, udp.dst_port, udp.payload), (2368, 2368, &[1u8, 2, 3][..]));
/// ```
pub fn udp_frame(out: &mut Vec<u8>, from: SocketAddrV4, to: SocketAddrV4, payload: &[u8]) {
    out.clear();
    out.extend_from_slice(&[0xFF; 6]);
    out.extend_from_slice(&SENSOR_MAC);
    out.extend_from_slice(&0x0800u16.to_be_bytes());
    let total = 20 + 8 + payload.len();
    let ip_start = out.len();
    out.extend_from_slice(&[0x45, 0x00]);
    out.extend_from_slice(&(total as u16).to_be_bytes());
    out.extend_from_slice(&[0, 0, 0x40, 0x00, 64, 17, 0, 0]);
    out.extend_from_slice(&from.ip().octets());
    out.extend_from_slice(&to.ip().octets());
    let sum = ipv4_checksum(&out[ip_start..ip_start + 20]);
    out[ip_start + 10..ip_start + 12].copy_from_slice(&sum.to_be_bytes());
    out.extend_from_slice(&from.port().to_be_bytes());
    out.extend_from_slice(&to.port().to_be_bytes());
    out.extend_from_slice(&((8 + payload.len()) as u16).to_be_bytes());
    out.extend_from_slice(&[0, 0]);
    out.extend_from_slice(payload);
}

/// The IPv4 header checksum (RFC 791): the ones' complement of the ones' complement sum of
/// the header's 16-bit words, its checksum field zero.
pub fn ipv4_checksum(h: &[u8]) -> u16 {
    let mut s: u32 = h
        .chunks(2)
        .map(|c| u32::from(u16::from_be_bytes([c[0], *c.get(1).unwrap_or(&0)])))
        .sum();
    while s > 0xFFFF {
        s = (s & 0xFFFF) + (s >> 16);
    }
    !(s as u16)
}

/// The timestamp unit of a pcapng interface.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Resolution {
    /// Nanoseconds (`if_tsresol` 9), as the recorder writes.
    Nanos,
    /// Microseconds, pcapng's default (no option), as tcpdump writes.
    Micros,
}

/// A pcapng file being written: a section header, one Ethernet interface (nanosecond
/// timestamps unless told), then one Enhanced Packet Block per frame.
pub struct PcapngWriter<W: Write> {
    w: W,
    frames: u64,
    resolution: Resolution,
}

impl<W: Write> PcapngWriter<W> {
    /// Writes the section header and an interface with nanosecond timestamps.
    pub fn new(w: W) -> io::Result<Self> {
        PcapngWriter::with_resolution(w, Resolution::Nanos)
    }

    /// Writes the section header and an interface with timestamps of `resolution`.
    pub fn with_resolution(mut w: W, resolution: Resolution) -> io::Result<Self> {
        let mut b = Vec::with_capacity(60);
        // Section header block: byte-order magic, version 1.0, section length unknown.
        b.extend_from_slice(&0x0A0D_0D0Au32.to_le_bytes());
        b.extend_from_slice(&28u32.to_le_bytes());
        b.extend_from_slice(&0x1A2B_3C4Du32.to_le_bytes());
        b.extend_from_slice(&1u16.to_le_bytes());
        b.extend_from_slice(&0u16.to_le_bytes());
        b.extend_from_slice(&u64::MAX.to_le_bytes());
        b.extend_from_slice(&28u32.to_le_bytes());
        // Interface description block: Ethernet, snaplen 65535, then if_tsresol = 9 (ns) and
        // the end of options, or no options (us).
        let len: u32 = match resolution {
            Resolution::Nanos => 32,
            Resolution::Micros => 20,
        };
        b.extend_from_slice(&1u32.to_le_bytes());
        b.extend_from_slice(&len.to_le_bytes());
        b.extend_from_slice(&1u16.to_le_bytes());
        b.extend_from_slice(&0u16.to_le_bytes());
        b.extend_from_slice(&65_535u32.to_le_bytes());
        if resolution == Resolution::Nanos {
            b.extend_from_slice(&9u16.to_le_bytes());
            b.extend_from_slice(&1u16.to_le_bytes());
            b.extend_from_slice(&[9, 0, 0, 0]);
            b.extend_from_slice(&[0, 0, 0, 0]);
        }
        b.extend_from_slice(&len.to_le_bytes());
        w.write_all(&b)?;
        Ok(PcapngWriter {
            w,
            frames: 0,
            resolution,
        })
    }

    /// Writes one frame captured at `time` (UTC).
    pub fn frame(&mut self, time: UtcTime, frame: &[u8]) -> io::Result<()> {
        let pad = (4 - frame.len() % 4) % 4;
        let len = 32 + frame.len() + pad;
        let ts = match self.resolution {
            Resolution::Nanos => time.as_nanos(),
            Resolution::Micros => time.as_nanos().div_euclid(1000),
        };
        let ts = ts.max(0) as u64;
        let mut h = [0u8; 28];
        h[..4].copy_from_slice(&6u32.to_le_bytes());
        h[4..8].copy_from_slice(&(len as u32).to_le_bytes());
        h[12..16].copy_from_slice(&((ts >> 32) as u32).to_le_bytes());
        h[16..20].copy_from_slice(&(ts as u32).to_le_bytes());
        h[20..24].copy_from_slice(&(frame.len() as u32).to_le_bytes());
        h[24..28].copy_from_slice(&(frame.len() as u32).to_le_bytes());
        self.w.write_all(&h)?;
        self.w.write_all(frame)?;
        self.w.write_all(&[0u8; 3][..pad])?;
        self.w.write_all(&(len as u32).to_le_bytes())?;
        self.frames += 1;
        Ok(())
    }

    /// Frames written.
    pub fn frames(&self) -> u64 {
        self.frames
    }

    /// Flushes and gives the writer back.
    pub fn finish(mut self) -> io::Result<W> {
        self.w.flush()?;
        Ok(self.w)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::capture::{Container, PacketReader};

    /// Written frames read back by the pcapng reader (pcap-parser): times to the nanosecond,
    /// addresses, ports and payloads.
    #[test]
    fn pcapng_round_trip() {
        let mut w = PcapngWriter::new(Vec::new()).unwrap();
        let mut frame = Vec::new();
        let from: SocketAddrV4 = "10.0.0.7:40000".parse().unwrap();
        let to: SocketAddrV4 = "127.0.0.1:2368".parse().unwrap();
        let times = [1_571_078_422_123_456_789i64, 1_571_078_422_123_457_001];
        for (i, t) in times.iter().enumerate() {
            udp_frame(&mut frame, from, to, &vec![i as u8; 1206 + i]);
            w.frame(UtcTime::from_nanos(*t), &frame).unwrap();
        }
        let bytes = w.finish().unwrap();
        let mut r = PacketReader::from_slice("x.pcapng", &bytes).unwrap();
        for (i, t) in times.iter().enumerate() {
            let d = r.next_datagram().unwrap().unwrap();
            assert_eq!(d.capture_time, Some(UtcTime::from_nanos(*t)));
            assert_eq!(
                (d.src_addr, d.src_port, d.dst_port),
                (*from.ip(), 40000, 2368)
            );
            assert_eq!(d.payload, &vec![i as u8; 1206 + i][..]);
        }
        assert!(r.next_datagram().unwrap().is_none());
        assert_eq!(r.container(), Container::Pcapng);
    }

    /// RFC 1071's example header sums to its published checksum 0xB861.
    #[test]
    fn ipv4_checksum_of_a_known_header() {
        let h = [
            0x45, 0x00, 0x00, 0x73, 0x00, 0x00, 0x40, 0x00, 0x40, 0x11, 0x00, 0x00, 0xc0, 0xa8,
            0x00, 0x01, 0xc0, 0xa8, 0x00, 0xc7,
        ];
        assert_eq!(ipv4_checksum(&h), 0xB861);
    }
}
