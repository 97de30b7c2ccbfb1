//! The two serialisations of ROS messages, read field by field.
//!
//! * **CDR** (ROS 2, OMG XCDR1 as Fast DDS writes it): a 4-byte encapsulation header (byte 1 is
//!   0 for big-endian, 1 for little-endian), then each primitive aligned to its own size counted
//!   from the end of that header; strings are a `u32` length counting a closing NUL.
//! * **ROS 1**: little-endian, packed (no alignment), strings a `u32` length without a NUL,
//!   `std_msgs/Header` with a leading `seq`.
//!
//! Only the fixed layouts of the messages in [`crate::msg`] are read; a length that runs past the
//! end of the bytes is a [`WireError`], never a panic or an allocation of that length.

use crate::error::WireError;

/// How a topic's messages are serialised.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Encoding {
    /// ROS 2 CDR (MCAP `cdr`, rosbag2 `cdr`).
    Cdr,
    /// ROS 1 serialisation (ROS 1 bags, MCAP `ros1`).
    Ros1,
}

/// A cursor over one message's bytes.
pub(crate) struct Wire<'a> {
    buf: &'a [u8],
    pos: usize,
    /// Where alignment is counted from (after the CDR encapsulation header).
    origin: usize,
    little: bool,
    cdr: bool,
}

type W<T> = Result<T, WireError>;

impl<'a> Wire<'a> {
    /// Starts reading a message, checking the CDR encapsulation header.
    pub(crate) fn new(buf: &'a [u8], encoding: Encoding) -> W<Self> {
        match encoding {
            Encoding::Ros1 => Ok(Wire {
                buf,
                pos: 0,
                origin: 0,
                little: true,
                cdr: false,
            }),
            Encoding::Cdr => {
                let head = buf.get(..4).ok_or_else(|| {
                    WireError(format!(
                        "{} bytes, shorter than the 4-byte CDR header",
                        buf.len()
                    ))
                })?;
                let little = match (head[0], head[1]) {
                    (0, 0) => false,
                    (0, 1) => true,
                    (a, b) => {
                        return Err(WireError(format!(
                            "CDR header {a:#04x} {b:#04x} is not plain CDR (big- or little-endian)"
                        )))
                    }
                };
                Ok(Wire {
                    buf,
                    pos: 4,
                    origin: 4,
                    little,
                    cdr: true,
                })
            }
        }
    }

    /// Byte offset of the cursor in the message.
    pub(crate) fn pos(&self) -> usize {
        self.pos
    }

    /// Moves to a byte offset found earlier with [`Wire::pos`].
    pub(crate) fn seek(&mut self, pos: usize) {
        self.pos = pos;
    }

    fn align(&mut self, n: usize) {
        if self.cdr {
            let rel = self.pos - self.origin;
            self.pos += (n - rel % n) % n;
        }
    }

    /// The next `n` bytes, unaligned.
    pub(crate) fn bytes(&mut self, n: usize) -> W<&'a [u8]> {
        let end = self.pos.checked_add(n).filter(|&e| e <= self.buf.len());
        let Some(end) = end else {
            return Err(WireError(format!(
                "{n} bytes wanted at byte {} of a {}-byte message",
                self.pos,
                self.buf.len()
            )));
        };
        let s = &self.buf[self.pos..end];
        self.pos = end;
        Ok(s)
    }

    fn fixed<const N: usize>(&mut self) -> W<[u8; N]> {
        self.align(N);
        let b = self.bytes(N)?;
        let mut a = [0; N];
        a.copy_from_slice(b);
        if !self.little {
            a.reverse();
        }
        Ok(a)
    }

    pub(crate) fn u8(&mut self) -> W<u8> {
        Ok(self.bytes(1)?[0])
    }

    pub(crate) fn i8(&mut self) -> W<i8> {
        Ok(self.u8()? as i8)
    }

    pub(crate) fn u16(&mut self) -> W<u16> {
        self.fixed().map(u16::from_le_bytes)
    }

    pub(crate) fn u32(&mut self) -> W<u32> {
        self.fixed().map(u32::from_le_bytes)
    }

    pub(crate) fn i32(&mut self) -> W<i32> {
        self.fixed().map(i32::from_le_bytes)
    }

    pub(crate) fn f64(&mut self) -> W<f64> {
        self.fixed().map(f64::from_le_bytes)
    }

    /// A sequence length, checked against the bytes left for elements of at least `min_size`.
    pub(crate) fn len(&mut self, min_size: usize) -> W<usize> {
        let at = self.pos;
        let n = self.u32()? as usize;
        let left = self.buf.len() - self.pos;
        if n.saturating_mul(min_size) > left {
            return Err(WireError(format!(
                "a sequence of {n} elements at byte {at} runs past the end of the {}-byte message",
                self.buf.len()
            )));
        }
        Ok(n)
    }

    /// A string (UTF-8 checked).
    pub(crate) fn string(&mut self) -> W<&'a str> {
        let at = self.pos;
        let n = self.len(1)?;
        let mut b = self.bytes(n)?;
        if self.cdr {
            match b.split_last() {
                Some((0, rest)) => b = rest,
                _ => {
                    return Err(WireError(format!(
                        "the string at byte {at} does not end with the NUL that CDR requires"
                    )))
                }
            }
        }
        std::str::from_utf8(b)
            .map_err(|_| WireError(format!("the string at byte {at} is not UTF-8")))
    }

    /// `builtin_interfaces/Time` (CDR: `i32` seconds, `u32` nanoseconds) or ROS 1 `time`
    /// (`u32`, `u32`), as nanoseconds since the Unix epoch.
    pub(crate) fn time(&mut self) -> W<i64> {
        let at = self.pos;
        let s = if self.cdr {
            i64::from(self.i32()?)
        } else {
            i64::from(self.u32()?)
        };
        let ns = self.u32()?;
        if ns >= 1_000_000_000 {
            return Err(WireError(format!(
                "the time at byte {at} has {ns} nanoseconds, more than a second"
            )));
        }
        Ok(s * 1_000_000_000 + i64::from(ns))
    }

    /// `std_msgs/Header`: its stamp (ns since the Unix epoch) and frame id.
    pub(crate) fn header(&mut self) -> W<(i64, &'a str)> {
        if !self.cdr {
            self.u32()?; // seq
        }
        let stamp = self.time()?;
        let frame = self.string()?;
        Ok((stamp, frame))
    }

    /// Bytes left after the cursor.
    #[cfg(test)]
    pub(crate) fn left(&self) -> usize {
        self.buf.len() - self.pos
    }
}

/// Writes messages in either serialisation (the simulator's bags and the tests).
pub(crate) struct WireWriter {
    pub(crate) buf: Vec<u8>,
    cdr: bool,
}

impl WireWriter {
    /// An empty little-endian message.
    pub(crate) fn new(encoding: Encoding) -> Self {
        match encoding {
            Encoding::Cdr => WireWriter {
                buf: vec![0, 1, 0, 0],
                cdr: true,
            },
            Encoding::Ros1 => WireWriter {
                buf: Vec::new(),
                cdr: false,
            },
        }
    }

    fn align(&mut self, n: usize) {
        if self.cdr {
            while !(self.buf.len() - 4).is_multiple_of(n) {
                self.buf.push(0);
            }
        }
    }

    pub(crate) fn bytes(&mut self, b: &[u8]) {
        self.buf.extend_from_slice(b);
    }

    pub(crate) fn u8(&mut self, v: u8) {
        self.buf.push(v);
    }

    pub(crate) fn u16(&mut self, v: u16) {
        self.align(2);
        self.bytes(&v.to_le_bytes());
    }

    pub(crate) fn u32(&mut self, v: u32) {
        self.align(4);
        self.bytes(&v.to_le_bytes());
    }

    pub(crate) fn f64(&mut self, v: f64) {
        self.align(8);
        self.bytes(&v.to_le_bytes());
    }

    pub(crate) fn string(&mut self, s: &str) {
        let extra = usize::from(self.cdr);
        self.u32((s.len() + extra) as u32);
        self.bytes(s.as_bytes());
        if self.cdr {
            self.buf.push(0);
        }
    }

    pub(crate) fn time(&mut self, ns: i64) {
        let s = ns.div_euclid(1_000_000_000);
        self.u32(s as u32);
        self.u32(ns.rem_euclid(1_000_000_000) as u32);
    }

    pub(crate) fn header(&mut self, stamp_ns: i64, frame_id: &str) {
        if !self.cdr {
            self.u32(0);
        }
        self.time(stamp_ns);
        self.string(frame_id);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A hand-laid CDR message: header, then an `int8`, a `uint16` and a `float64`, with the
    /// padding CDR puts before each (counted from byte 4).
    #[test]
    fn cdr_alignment_by_hand() {
        let mut m = vec![0, 1, 0, 0];
        m.extend_from_slice(&7i32.to_le_bytes()); // stamp.sec
        m.extend_from_slice(&9u32.to_le_bytes()); // stamp.nanosec
        m.extend_from_slice(&3u32.to_le_bytes()); // frame_id length with NUL
        m.extend_from_slice(b"ab\0");
        m.push(0xFF); // int8 -1 at relative 15
        m.extend_from_slice(&513u16.to_le_bytes()); // relative 16: aligned already
        m.extend_from_slice(&[0; 6]); // to relative 24
        m.extend_from_slice(&1.5f64.to_le_bytes());
        let mut w = Wire::new(&m, Encoding::Cdr).unwrap();
        assert_eq!(w.header().unwrap(), (7_000_000_009, "ab"));
        assert_eq!(w.i8().unwrap(), -1);
        assert_eq!(w.u16().unwrap(), 513);
        assert_eq!(w.f64().unwrap(), 1.5);
        assert_eq!(w.left(), 0);
    }

    #[test]
    fn big_endian_cdr() {
        let mut m = vec![0, 0, 0, 0];
        m.extend_from_slice(&0x0102_0304u32.to_be_bytes());
        let mut w = Wire::new(&m, Encoding::Cdr).unwrap();
        assert_eq!(w.u32().unwrap(), 0x0102_0304);
    }

    #[test]
    fn lengths_past_the_end_are_errors() {
        let mut m = vec![0, 1, 0, 0];
        m.extend_from_slice(&u32::MAX.to_le_bytes());
        let mut w = Wire::new(&m, Encoding::Cdr).unwrap();
        assert!(w.string().unwrap_err().0.contains("past the end"));
        let mut w = Wire::new(&[1, 2], Encoding::Ros1).unwrap();
        assert!(w.u32().is_err());
        assert!(Wire::new(&[0, 9, 0, 0], Encoding::Cdr).is_err());
        assert!(Wire::new(&[0], Encoding::Cdr).is_err());
    }

    #[test]
    fn writer_and_reader_agree() {
        for enc in [Encoding::Cdr, Encoding::Ros1] {
            let mut o = WireWriter::new(enc);
            o.header(1_673_400_471_837_873_222, "velodyne");
            o.u8(3);
            o.u16(2);
            o.f64(-0.25);
            o.string("$GPGGA");
            let mut w = Wire::new(&o.buf, enc).unwrap();
            assert_eq!(w.header().unwrap(), (1_673_400_471_837_873_222, "velodyne"));
            assert_eq!(w.u8().unwrap(), 3);
            assert_eq!(w.u16().unwrap(), 2);
            assert_eq!(w.f64().unwrap(), -0.25);
            assert_eq!(w.string().unwrap(), "$GPGGA");
            assert_eq!(w.left(), 0);
        }
    }
}
