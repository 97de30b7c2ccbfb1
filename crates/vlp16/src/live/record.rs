//! Recording the sensor's UDP traffic to pcapng: one thread per port receives, the caller's
//! thread frames each datagram (Ethernet + IPv4 + UDP, the host's receive time to the
//! nanosecond) and writes it.
//!
//! Lost data packets are counted from the sensor's own clock: a step between consecutive data
//! packets of more than 1.5 packet periods (measured: the smallest step) is that many periods
//! less one lost. A step of more than [`GAP_PERIODS`] periods is counted
//! as a gap instead: a sensor whose field of view is limited is silent over the rest of each
//! rotation (a gap per rotation), and a sensor or network that stopped is not a few lost
//! packets.

use std::io::{self, Write};
use std::net::{Ipv4Addr, SocketAddr, SocketAddrV4, UdpSocket};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc;
use std::time::{Duration, Instant};

use timebase::{UtcTime, MICROS_PER_HOUR};

use crate::capture::write::{udp_frame, PcapngWriter};
use crate::nmea;
use crate::raw::{layout, DataPacket, PositionPacket, PpsStatus};

/// Steps of the sensor clock beyond this many packet periods are gaps, not lost packets.
pub const GAP_PERIODS: i64 = 10;

/// What to listen to.
#[derive(Clone, Debug)]
pub struct RecordOptions {
    /// Local address to listen on (default 0.0.0.0: every interface).
    pub bind: Ipv4Addr,
    /// UDP port of data packets (default 2368).
    pub data_port: u16,
    /// UDP port of position packets (default 8308).
    pub position_port: u16,
    /// Stop after this long (default: until stopped).
    pub duration: Option<Duration>,
    /// Start a new file after this long (default: one file).
    pub split: Option<Duration>,
}

impl Default for RecordOptions {
    fn default() -> Self {
        RecordOptions {
            bind: Ipv4Addr::UNSPECIFIED,
            data_port: 2368,
            position_port: 8308,
            duration: None,
            split: None,
        }
    }
}

/// What has been recorded so far.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize)]
pub struct RecordStats {
    /// Seconds since recording started.
    pub elapsed_s: f64,
    /// Data packets (1206 bytes to the data port) written.
    pub data_packets: u64,
    /// Position packets (512 bytes to the position port) written.
    pub position_packets: u64,
    /// Other datagrams written (wrong length, or from an IPv6 sender: counted, not written).
    pub other_datagrams: u64,
    /// Data packets missing from the sensor clock's sequence.
    pub lost_packets: u64,
    /// Silences of the sensor clock longer than [`GAP_PERIODS`] packet periods.
    pub gaps: u64,
    /// The last position packet's PPS state.
    pub pps: Option<PpsStatus>,
    /// Whether the last position packet's `$GPRMC` was valid (`A`).
    pub gprmc_valid: Option<bool>,
    /// Files finished.
    pub files: u64,
}

impl RecordStats {
    /// The live line: elapsed time, packets per second, lost packets, PPS and GPRMC.
    pub fn line(&self, packets_per_s: f64) -> String {
        let pps = match self.pps {
            Some(PpsStatus::Locked) => "locked",
            Some(PpsStatus::Synchronizing) => "synchronizing",
            Some(PpsStatus::Error) => "error",
            Some(PpsStatus::Absent) => "absent",
            Some(PpsStatus::Unknown(_)) => "unknown",
            None => "no position packets",
        };
        let rmc = match self.gprmc_valid {
            Some(true) => "valid",
            Some(false) => "void",
            None => "none",
        };
        format!(
            "{:7.1} s  {:6.0} packets/s  {} data, {} lost, {} gaps  PPS {pps}  GPRMC {rmc}",
            self.elapsed_s, packets_per_s, self.data_packets, self.lost_packets, self.gaps
        )
    }
}

/// Counts lost data packets from the sensor clock, against the packet period measured as the
/// smallest step seen (a lost packet only makes a step longer; the product id is not trusted
/// for it: VeloView's VLP-16 test capture says HDL-32E).
#[derive(Default)]
struct LossCounter {
    last: Option<i64>,
    /// Smallest step so far, microseconds, and how many steps were seen.
    period: Option<i64>,
    steps: u32,
}

/// Steps seen before losses are counted (the period must be known first).
const LEARN_STEPS: u32 = 4;

impl LossCounter {
    /// Packets lost before this one, or `None` for a gap.
    fn data(&mut self, p: &DataPacket<'_>) -> Option<u64> {
        let t = i64::from(p.timestamp().0);
        let Some(prev) = self.last.replace(t) else {
            return Some(0);
        };
        let dt = (t - prev).rem_euclid(i64::from(MICROS_PER_HOUR));
        let lost = match self.period {
            Some(period) if self.steps >= LEARN_STEPS => {
                if dt > GAP_PERIODS * period {
                    None
                } else if dt * 2 > period * 3 {
                    Some(((dt + period / 2) / period - 1).max(0) as u64)
                } else {
                    Some(0)
                }
            }
            _ => Some(0),
        };
        if dt > 0 {
            self.period = Some(self.period.map_or(dt, |p| p.min(dt)));
            self.steps += 1;
        }
        lost
    }
}

/// A received datagram: receive time, sender, the port it came to, bytes.
type Received = (UtcTime, SocketAddr, u16, Vec<u8>);

/// Listens on the data and position ports and writes every datagram to pcapng files made by
/// `open(n)` (file 0, 1, ... with [`RecordOptions::split`]) and handed to `close` when done,
/// until `stop` is set, the duration has passed, or an error. `listening` is called once both
/// ports are bound, `tick` about once a second with the counts so far and the data packet rate.
pub fn record<W: Write>(
    opts: &RecordOptions,
    listening: impl FnOnce(),
    mut open: impl FnMut(u64) -> io::Result<W>,
    mut close: impl FnMut(u64, W) -> io::Result<()>,
    stop: &AtomicBool,
    mut tick: impl FnMut(&RecordStats, f64),
) -> io::Result<RecordStats> {
    let (tx, rx) = mpsc::channel::<io::Result<Received>>();
    let mut sockets = Vec::new();
    for port in [opts.data_port, opts.position_port] {
        let s = UdpSocket::bind(SocketAddrV4::new(opts.bind, port))
            .map_err(|e| io::Error::new(e.kind(), format!("listening on UDP port {port}: {e}")))?;
        s.set_read_timeout(Some(Duration::from_millis(100)))?;
        sockets.push((s, port));
    }
    listening();
    let done = std::sync::Arc::new(AtomicBool::new(false));
    let mut threads = Vec::new();
    for (s, port) in sockets {
        let (tx, done) = (tx.clone(), done.clone());
        threads.push(std::thread::spawn(move || {
            let mut buf = vec![0u8; 65_536];
            while !done.load(Ordering::Relaxed) {
                match s.recv_from(&mut buf) {
                    Ok((n, from)) => {
                        let now = UtcTime::from_nanos(now_ns());
                        if tx.send(Ok((now, from, port, buf[..n].to_vec()))).is_err() {
                            return;
                        }
                    }
                    Err(e)
                        if matches!(
                            e.kind(),
                            io::ErrorKind::WouldBlock | io::ErrorKind::TimedOut
                        ) => {}
                    Err(e) => {
                        let _ = tx.send(Err(e));
                        return;
                    }
                }
            }
        }));
    }
    drop(tx);
    let result = write_loop(opts, &rx, &mut open, &mut close, stop, &mut tick);
    done.store(true, Ordering::Relaxed);
    for t in threads {
        let _ = t.join();
    }
    result
}

fn now_ns() -> i64 {
    std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_nanos() as i64)
}

fn write_loop<W: Write>(
    opts: &RecordOptions,
    rx: &mpsc::Receiver<io::Result<Received>>,
    open: &mut impl FnMut(u64) -> io::Result<W>,
    close: &mut impl FnMut(u64, W) -> io::Result<()>,
    stop: &AtomicBool,
    tick: &mut impl FnMut(&RecordStats, f64),
) -> io::Result<RecordStats> {
    let started = Instant::now();
    let mut stats = RecordStats::default();
    let mut file = 0u64;
    let mut out = PcapngWriter::new(open(file)?)?;
    let mut file_started = Instant::now();
    let mut frame = Vec::with_capacity(1300);
    let mut loss = LossCounter::default();
    let (mut last_tick, mut last_count) = (Instant::now(), 0u64);
    loop {
        if stop.load(Ordering::Relaxed) || opts.duration.is_some_and(|d| started.elapsed() >= d) {
            break;
        }
        if opts.split.is_some_and(|s| file_started.elapsed() >= s) {
            close(file, out.finish()?)?;
            stats.files += 1;
            file += 1;
            out = PcapngWriter::new(open(file)?)?;
            file_started = Instant::now();
        }
        match rx.recv_timeout(Duration::from_millis(50)) {
            Ok(Ok((time, from, port, bytes))) => {
                let SocketAddr::V4(from) = from else {
                    stats.other_datagrams += 1;
                    continue;
                };
                // The sensor broadcasts; a recorder bound to one address names it.
                let ip = if opts.bind.is_unspecified() {
                    Ipv4Addr::BROADCAST
                } else {
                    opts.bind
                };
                let to = SocketAddrV4::new(ip, port);
                udp_frame(&mut frame, from, to, &bytes);
                out.frame(time, &frame)?;
                if port == opts.data_port && bytes.len() == layout::DATA_PACKET_LEN {
                    match DataPacket::new(&bytes) {
                        Ok(p) => {
                            stats.data_packets += 1;
                            match loss.data(&p) {
                                Some(n) => stats.lost_packets += n,
                                None => stats.gaps += 1,
                            }
                        }
                        Err(_) => stats.other_datagrams += 1,
                    }
                } else if port == opts.position_port && bytes.len() == layout::POSITION_PACKET_LEN {
                    match PositionPacket::new(&bytes) {
                        Ok(p) => {
                            stats.position_packets += 1;
                            stats.pps = Some(p.pps());
                            stats.gprmc_valid = match p.nmea().map(nmea::parse) {
                                Some(Ok(nmea::Sentence::Rmc(r))) => Some(r.valid),
                                _ => stats.gprmc_valid,
                            };
                        }
                        Err(_) => stats.other_datagrams += 1,
                    }
                } else {
                    stats.other_datagrams += 1;
                }
            }
            Ok(Err(e)) => return Err(e),
            Err(mpsc::RecvTimeoutError::Timeout) => {}
            Err(mpsc::RecvTimeoutError::Disconnected) => break,
        }
        if last_tick.elapsed() >= Duration::from_secs(1) {
            stats.elapsed_s = started.elapsed().as_secs_f64();
            let rate = (stats.data_packets - last_count) as f64 / last_tick.elapsed().as_secs_f64();
            tick(&stats, rate);
            last_tick = Instant::now();
            last_count = stats.data_packets;
        }
    }
    close(file, out.finish()?)?;
    stats.files += 1;
    stats.elapsed_s = started.elapsed().as_secs_f64();
    Ok(stats)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// VLP-16 single return: 1327.104 us per packet (12 blocks of 110.592 us), so the sensor's
    /// microsecond timestamps step by 1327 or 1328.
    #[test]
    fn loss_from_the_sensor_clock() {
        let mut packet = [0u8; layout::DATA_PACKET_LEN];
        packet[layout::RETURN_MODE] = 0x37;
        packet[layout::PRODUCT_ID] = 0x22;
        for b in 0..12 {
            packet[b * 100] = 0xFF;
            packet[b * 100 + 1] = 0xEE;
        }
        let mut c = LossCounter::default();
        let mut lost = Vec::new();
        let t0 = 1_000_000u32;
        let ts = [
            t0,
            t0 + 1327,
            t0 + 2654,
            t0 + 3981,
            t0 + 5308,
            t0 + 7963,
            t0 + 14598,
            t0 + 30_000,
        ];
        for t in ts {
            packet[layout::TIMESTAMP..layout::TIMESTAMP + 4].copy_from_slice(&t.to_le_bytes());
            lost.push(c.data(&DataPacket::new(&packet).unwrap()));
        }
        // Steps of 2 and 5 periods after four of one, then 11.6 periods: a gap.
        assert_eq!(
            lost,
            [
                Some(0),
                Some(0),
                Some(0),
                Some(0),
                Some(0),
                Some(1),
                Some(4),
                None
            ]
        );
        // Across the top of the hour: one lost after it.
        let mut c = LossCounter::default();
        let h = MICROS_PER_HOUR;
        let mut lost = 0;
        for t in [h - 5308, h - 3981, h - 2654, h - 1327, 0, 2654] {
            packet[layout::TIMESTAMP..layout::TIMESTAMP + 4].copy_from_slice(&t.to_le_bytes());
            lost += c.data(&DataPacket::new(&packet).unwrap()).unwrap();
        }
        assert_eq!(lost, 1);
    }
}
