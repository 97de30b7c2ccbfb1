//! Container variants made by code here from one real capture's packets: nanosecond and
//! big-endian pcap, pcapng with several interfaces, simple packet blocks and nanosecond
//! resolution, VLAN tags, Linux cooked captures, and two sensors told apart by source address.

use lidarfuse::vlp16::{Options, Sweep, SweepReader};

use crate::util::real;

/// The UDP payloads (port, payload) and capture times (UNIX ns) of a real capture.
fn packets() -> Vec<(i64, u16, Vec<u8>)> {
    let bytes = std::fs::read(real("mrpt-velodyne/sample_velodyne_vlp16_gps.pcap")).unwrap();
    let mut r = lidarfuse::vlp16::capture::PacketReader::from_slice("mrpt", &bytes).unwrap();
    let mut v = Vec::new();
    while let Some(d) = r.next_datagram().unwrap() {
        v.push((
            d.capture_time.unwrap().as_nanos(),
            d.dst_port,
            d.payload.to_vec(),
        ));
    }
    v
}

/// IPv4 + UDP around a payload, from `src`.
fn ip_udp(src: [u8; 4], port: u16, payload: &[u8]) -> Vec<u8> {
    let total = (28 + payload.len()) as u16;
    let mut f = vec![0x45, 0];
    f.extend_from_slice(&total.to_be_bytes());
    f.extend_from_slice(&[0, 0, 0x40, 0, 64, 17, 0, 0]);
    f.extend_from_slice(&src);
    f.extend_from_slice(&[255, 255, 255, 255]);
    f.extend_from_slice(&port.to_be_bytes());
    f.extend_from_slice(&port.to_be_bytes());
    f.extend_from_slice(&((8 + payload.len()) as u16).to_be_bytes());
    f.extend_from_slice(&[0, 0]);
    f.extend_from_slice(payload);
    f
}

fn ethernet(vlan: bool, ip: &[u8]) -> Vec<u8> {
    let mut f = vec![0xFF; 6];
    f.extend_from_slice(&[0x60, 0x76, 0x88, 0, 0, 1]);
    if vlan {
        f.extend_from_slice(&[0x81, 0x00, 0x00, 0x07]);
    }
    f.extend_from_slice(&[0x08, 0x00]);
    f.extend_from_slice(ip);
    f
}

fn sll(ip: &[u8]) -> Vec<u8> {
    let mut f = vec![
        0, 0, 0, 1, 0, 6, 0x60, 0x76, 0x88, 0, 0, 1, 0, 0, 0x08, 0x00,
    ];
    f.extend_from_slice(ip);
    f
}

/// A classic pcap: `big_endian` byte order, nanosecond or microsecond times.
fn legacy(big_endian: bool, nanos: bool, linktype: u32, frames: &[(i64, Vec<u8>)]) -> Vec<u8> {
    let u32b = |v: u32| {
        if big_endian {
            v.to_be_bytes()
        } else {
            v.to_le_bytes()
        }
    };
    let u16b = |v: u16| {
        if big_endian {
            v.to_be_bytes()
        } else {
            v.to_le_bytes()
        }
    };
    let mut out = Vec::new();
    out.extend_from_slice(&u32b(if nanos { 0xA1B2_3C4D } else { 0xA1B2_C3D4 }));
    out.extend_from_slice(&u16b(2));
    out.extend_from_slice(&u16b(4));
    out.extend_from_slice(&[0; 8]);
    out.extend_from_slice(&u32b(65535));
    out.extend_from_slice(&u32b(linktype));
    for (t_ns, f) in frames {
        let frac = if nanos {
            t_ns % 1_000_000_000
        } else {
            t_ns % 1_000_000_000 / 1000
        };
        out.extend_from_slice(&u32b((t_ns / 1_000_000_000) as u32));
        out.extend_from_slice(&u32b(frac as u32));
        out.extend_from_slice(&u32b(f.len() as u32));
        out.extend_from_slice(&u32b(f.len() as u32));
        out.extend_from_slice(f);
    }
    out
}

fn ng_block(kind: u32, body: &[u8]) -> Vec<u8> {
    let pad = (4 - body.len() % 4) % 4;
    let len = (12 + body.len() + pad) as u32;
    let mut b = kind.to_le_bytes().to_vec();
    b.extend_from_slice(&len.to_le_bytes());
    b.extend_from_slice(body);
    b.extend(std::iter::repeat_n(0u8, pad));
    b.extend_from_slice(&len.to_le_bytes());
    b
}

/// A pcapng: interface 0 is a link type we do not read (its packets are skipped and counted),
/// interface 1 is Ethernet with nanosecond timestamps; `spb` makes interface 0 Ethernet and adds
/// the first frame once more as a Simple Packet Block (interface 0, no time).
fn pcapng(frames: &[(i64, Vec<u8>)], spb: bool) -> Vec<u8> {
    let mut out = Vec::new();
    let mut shb = 0x1A2B_3C4Du32.to_le_bytes().to_vec();
    shb.extend_from_slice(&1u16.to_le_bytes());
    shb.extend_from_slice(&0u16.to_le_bytes());
    shb.extend_from_slice(&(-1i64).to_le_bytes());
    out.extend(ng_block(0x0A0D_0D0A, &shb));
    // IDB 0: LINKTYPE_USER0 (147), or Ethernet when a simple packet block (which always
    // belongs to interface 0) follows.
    let mut idb0 = (if spb { 1u16 } else { 147 }).to_le_bytes().to_vec();
    idb0.extend_from_slice(&[0, 0]);
    idb0.extend_from_slice(&65535u32.to_le_bytes());
    out.extend(ng_block(1, &idb0));
    // IDB 1: Ethernet, if_tsresol = 9 (nanoseconds).
    let mut idb1 = 1u16.to_le_bytes().to_vec();
    idb1.extend_from_slice(&[0, 0]);
    idb1.extend_from_slice(&65535u32.to_le_bytes());
    idb1.extend_from_slice(&9u16.to_le_bytes());
    idb1.extend_from_slice(&1u16.to_le_bytes());
    idb1.extend_from_slice(&[9, 0, 0, 0]);
    idb1.extend_from_slice(&[0, 0, 0, 0]);
    out.extend(ng_block(1, &idb1));
    for (k, (t_ns, f)) in frames.iter().enumerate() {
        if k % 50 == 0 {
            // A packet on interface 0, which is skipped.
            let mut epb = 0u32.to_le_bytes().to_vec();
            epb.extend_from_slice(&[0; 8]);
            epb.extend_from_slice(&4u32.to_le_bytes());
            epb.extend_from_slice(&4u32.to_le_bytes());
            epb.extend_from_slice(&[1, 2, 3, 4]);
            out.extend(ng_block(6, &epb));
        }
        let ts = *t_ns as u64;
        let mut epb = 1u32.to_le_bytes().to_vec();
        epb.extend_from_slice(&((ts >> 32) as u32).to_le_bytes());
        epb.extend_from_slice(&(ts as u32).to_le_bytes());
        epb.extend_from_slice(&(f.len() as u32).to_le_bytes());
        epb.extend_from_slice(&(f.len() as u32).to_le_bytes());
        epb.extend_from_slice(f);
        let pad = (4 - f.len() % 4) % 4;
        epb.extend(std::iter::repeat_n(0u8, pad));
        out.extend(ng_block(6, &epb));
    }
    if spb {
        let mut b = (frames[0].1.len() as u32).to_le_bytes().to_vec();
        b.extend_from_slice(&frames[0].1);
        out.extend(ng_block(3, &b));
    }
    out
}

fn decode(bytes: &[u8], options: &Options) -> (Vec<Sweep>, lidarfuse::vlp16::Stats) {
    let mut r =
        SweepReader::from_slice("made.pcap", bytes, options).unwrap_or_else(|e| panic!("{e}"));
    let mut v = Vec::new();
    while let Some(f) = r.next_sweep().unwrap() {
        v.push(f);
    }
    (v, r.stats())
}

#[test]
fn every_container_variant_gives_the_same_sweeps() {
    let pk = packets();
    let eth: Vec<(i64, Vec<u8>)> = pk
        .iter()
        .map(|(t, p, b)| (*t, ethernet(false, &ip_udp([10, 0, 0, 100], *p, b))))
        .collect();
    let reference = decode(&legacy(false, false, 1, &eth), &Options::default()).0;
    assert_eq!(
        reference.iter().map(|f| f.points.len()).collect::<Vec<_>>(),
        [14522, 18561, 18554, 18482, 3367]
    );

    let vlan: Vec<_> = pk
        .iter()
        .map(|(t, p, b)| (*t, ethernet(true, &ip_udp([10, 0, 0, 100], *p, b))))
        .collect();
    let cooked: Vec<_> = pk
        .iter()
        .map(|(t, p, b)| (*t, sll(&ip_udp([10, 0, 0, 100], *p, b))))
        .collect();
    let raw: Vec<_> = pk
        .iter()
        .map(|(t, p, b)| (*t, ip_udp([10, 0, 0, 100], *p, b)))
        .collect();
    let variants = [
        ("big-endian pcap", legacy(true, false, 1, &eth)),
        ("nanosecond pcap", legacy(false, true, 1, &eth)),
        ("big-endian nanosecond pcap", legacy(true, true, 1, &eth)),
        ("VLAN-tagged Ethernet", legacy(false, false, 1, &vlan)),
        ("Linux cooked (SLL)", legacy(false, false, 113, &cooked)),
        ("raw IPv4", legacy(false, false, 101, &raw)),
        ("pcapng, two interfaces, ns", pcapng(&eth, false)),
    ];
    for (name, bytes) in &variants {
        let (sweeps, stats) = decode(bytes, &Options::default());
        assert_eq!(sweeps, reference, "{name}");
        if name.starts_with("pcapng") {
            assert_eq!(
                stats.container.not_ipv4,
                pk.len().div_ceil(50) as u64,
                "{name}: interface-0 packets skipped"
            );
        }
        // The streaming reader agrees with the in-memory one.
        let path = crate::util::scratch("containers").join("v.pcap");
        std::fs::write(&path, bytes).unwrap();
        assert_eq!(
            crate::util::sweeps(&path, &Options::default()),
            reference,
            "{name}, streamed"
        );
    }
    // A Simple Packet Block (no time) is read too; the 4-byte packets on interface 0 are now
    // truncated Ethernet frames.
    let (_, stats) = decode(&pcapng(&eth, true), &Options::default());
    assert_eq!(
        stats.data_packets + stats.position_packets,
        pk.len() as u64 + 1
    );
    assert_eq!(stats.container.truncated, pk.len().div_ceil(50) as u64);
}

#[test]
fn two_sensors_are_told_apart_by_source_address() {
    let pk = packets();
    // The same packets from a second sensor, and stray traffic to other ports.
    let mut frames: Vec<(i64, Vec<u8>)> = Vec::new();
    for (t, p, b) in &pk {
        frames.push((*t, ethernet(false, &ip_udp([10, 0, 0, 100], *p, b))));
        frames.push((*t + 1000, ethernet(false, &ip_udp([10, 0, 0, 101], *p, b))));
        frames.push((
            *t + 2000,
            ethernet(false, &ip_udp([10, 0, 0, 7], 443, &[0; 100])),
        ));
    }
    let bytes = legacy(false, false, 1, &frames);
    let options = Options {
        source_addr: Some("10.0.0.101".parse().unwrap()),
        ..Options::default()
    };
    let (f, stats) = decode(&bytes, &options);
    assert_eq!(
        f.iter().map(|f| f.points.len()).collect::<Vec<_>>(),
        [14522, 18561, 18554, 18482, 3367]
    );
    assert_eq!(stats.other_sources, 2 * pk.len() as u64);
    assert_eq!(stats.data_packets, 293);
}
