//! Link, network and transport headers: from a captured frame to a UDP payload.
//!
//! Supported link types (tcpdump.org LINKTYPE_ values): Ethernet (1) with up to two 802.1Q /
//! 802.1ad VLAN tags, BSD loopback (0), Linux cooked SLL (113) and SLL2 (276), raw IP (101,
//! and DLT 12/14 as some systems write it) and IPv4 (228). Only unfragmented UDP over IPv4 is
//! returned; everything else is classified so it can be counted.

use std::net::Ipv4Addr;

/// Link types this module reads.
pub const SUPPORTED_LINKTYPES: [i32; 8] = [0, 1, 12, 14, 101, 113, 228, 276];

/// A UDP datagram's addressing and payload, borrowed from the frame.
#[derive(Clone, Copy, Debug)]
pub struct Udp<'a> {
    /// IPv4 source address.
    pub src_addr: Ipv4Addr,
    /// IPv4 destination address.
    pub dst_addr: Ipv4Addr,
    /// UDP source port.
    pub src_port: u16,
    /// UDP destination port.
    pub dst_port: u16,
    /// The UDP payload.
    pub payload: &'a [u8],
}

/// Why a frame carries no usable UDP payload.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Skip {
    /// Not IPv4 (ARP, IPv6, ...).
    NotIpv4,
    /// IPv4 but not UDP.
    NotUdp,
    /// An IPv4 fragment (reassembly is not attempted).
    Fragment,
    /// The captured bytes end inside a header or the payload (snap length or a damaged record).
    Truncated,
}

/// Parses a frame of `linktype` down to its UDP payload.
///
/// ```
/// use lidarfuse_vlp16::capture::link::{udp_of_frame, Skip};
/// assert_eq!(udp_of_frame(1, &[0u8; 10]).unwrap_err(), Skip::Truncated);
/// ```
pub fn udp_of_frame(linktype: i32, frame: &[u8]) -> Result<Udp<'_>, Skip> {
    let ip = match linktype {
        1 => ethernet(frame)?,
        0 => {
            // BSD loopback: 4-byte address family in host byte order; AF_INET = 2.
            let fam = frame.get(..4).ok_or(Skip::Truncated)?;
            if u32::from_le_bytes([fam[0], fam[1], fam[2], fam[3]]) != 2
                && u32::from_be_bytes([fam[0], fam[1], fam[2], fam[3]]) != 2
            {
                return Err(Skip::NotIpv4);
            }
            &frame[4..]
        }
        113 => {
            let h = frame.get(..16).ok_or(Skip::Truncated)?;
            ethertype_ipv4(u16::from_be_bytes([h[14], h[15]]), &frame[16..])?
        }
        276 => {
            let h = frame.get(..20).ok_or(Skip::Truncated)?;
            ethertype_ipv4(u16::from_be_bytes([h[0], h[1]]), &frame[20..])?
        }
        12 | 14 | 101 | 228 => frame,
        _ => return Err(Skip::NotIpv4),
    };
    ipv4_udp(ip)
}

fn ethertype_ipv4(ethertype: u16, rest: &[u8]) -> Result<&[u8], Skip> {
    if ethertype == 0x0800 {
        Ok(rest)
    } else {
        Err(Skip::NotIpv4)
    }
}

fn ethernet(frame: &[u8]) -> Result<&[u8], Skip> {
    let mut at = 12;
    for _ in 0..3 {
        let t = frame.get(at..at + 2).ok_or(Skip::Truncated)?;
        let ethertype = u16::from_be_bytes([t[0], t[1]]);
        match ethertype {
            0x8100 | 0x88A8 | 0x9100 => at += 4,
            _ => return ethertype_ipv4(ethertype, &frame[at + 2..]),
        }
    }
    Err(Skip::NotIpv4)
}

fn ipv4_udp(ip: &[u8]) -> Result<Udp<'_>, Skip> {
    let h = ip.get(..20).ok_or(Skip::Truncated)?;
    if h[0] >> 4 != 4 {
        return Err(Skip::NotIpv4);
    }
    let ihl = usize::from(h[0] & 0x0F) * 4;
    if ihl < 20 {
        return Err(Skip::NotIpv4);
    }
    let total = usize::from(u16::from_be_bytes([h[2], h[3]]));
    let frag = u16::from_be_bytes([h[6], h[7]]);
    if frag & 0x2000 != 0 || frag & 0x1FFF != 0 {
        return Err(Skip::Fragment);
    }
    if h[9] != 17 {
        return Err(Skip::NotUdp);
    }
    if total < ihl + 8 {
        return Err(Skip::Truncated);
    }
    let udp = ip.get(ihl..).ok_or(Skip::Truncated)?;
    let u = udp.get(..8).ok_or(Skip::Truncated)?;
    let udp_len = usize::from(u16::from_be_bytes([u[4], u[5]]));
    if udp_len < 8 || udp_len > total - ihl {
        return Err(Skip::Truncated);
    }
    let payload = udp.get(8..udp_len).ok_or(Skip::Truncated)?;
    Ok(Udp {
        src_addr: Ipv4Addr::new(h[12], h[13], h[14], h[15]),
        dst_addr: Ipv4Addr::new(h[16], h[17], h[18], h[19]),
        src_port: u16::from_be_bytes([u[0], u[1]]),
        dst_port: u16::from_be_bytes([u[2], u[3]]),
        payload,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ipv4_udp_bytes(payload: &[u8], frag: u16) -> Vec<u8> {
        let total = 20 + 8 + payload.len();
        let mut v = vec![0x45, 0, (total >> 8) as u8, total as u8, 0, 0];
        v.extend_from_slice(&frag.to_be_bytes());
        v.extend_from_slice(&[64, 17, 0, 0, 192, 168, 1, 201, 255, 255, 255, 255]);
        let ulen = (8 + payload.len()) as u16;
        v.extend_from_slice(&2368u16.to_be_bytes());
        v.extend_from_slice(&2368u16.to_be_bytes());
        v.extend_from_slice(&ulen.to_be_bytes());
        v.extend_from_slice(&[0, 0]);
        v.extend_from_slice(payload);
        v
    }

    #[test]
    fn every_link_type_reaches_the_payload() {
        let ip = ipv4_udp_bytes(b"hello", 0);
        let mut eth = vec![0u8; 12];
        eth.extend_from_slice(&[0x08, 0x00]);
        eth.extend_from_slice(&ip);
        let mut vlan = vec![0u8; 12];
        vlan.extend_from_slice(&[0x81, 0x00, 0x00, 0x05, 0x08, 0x00]);
        vlan.extend_from_slice(&ip);
        let mut sll = vec![0u8; 14];
        sll.extend_from_slice(&[0x08, 0x00]);
        sll.extend_from_slice(&ip);
        let mut sll2 = vec![0x08, 0x00];
        sll2.extend_from_slice(&[0u8; 18]);
        sll2.extend_from_slice(&ip);
        let mut null = 2u32.to_le_bytes().to_vec();
        null.extend_from_slice(&ip);
        for (lt, f) in [
            (1, &eth),
            (1, &vlan),
            (113, &sll),
            (276, &sll2),
            (101, &ip),
            (0, &null),
        ] {
            let u = udp_of_frame(lt, f).unwrap_or_else(|e| panic!("linktype {lt}: {e:?}"));
            assert_eq!(u.payload, b"hello");
            assert_eq!(u.dst_port, 2368);
            assert_eq!(u.src_addr, Ipv4Addr::new(192, 168, 1, 201));
        }
    }

    #[test]
    fn fragments_and_truncation_are_classified() {
        let more = ipv4_udp_bytes(b"hello", 0x2000);
        assert_eq!(udp_of_frame(101, &more).unwrap_err(), Skip::Fragment);
        let later = ipv4_udp_bytes(b"hello", 0x0010);
        assert_eq!(udp_of_frame(101, &later).unwrap_err(), Skip::Fragment);
        let full = ipv4_udp_bytes(b"hello", 0);
        for cut in 0..full.len() {
            assert!(udp_of_frame(101, &full[..cut]).is_err(), "cut {cut}");
        }
    }
}
