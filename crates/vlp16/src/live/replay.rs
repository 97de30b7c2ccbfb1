//! Sending a capture's packets over UDP at their recorded pace, as the sensor would: for
//! testing a recorder (ours, or a ROS driver) without a sensor.

use std::io;
use std::net::{SocketAddr, UdpSocket};
use std::path::Path;
use std::time::{Duration, Instant};

use crate::capture::PacketReader;
use crate::error::Result;
use crate::raw::layout;

/// Where and how fast to send.
#[derive(Clone, Debug)]
pub struct ReplayOptions {
    /// Where data packets go (default 127.0.0.1:2368).
    pub to: SocketAddr,
    /// Where position packets go (default 127.0.0.1:8308).
    pub position_to: SocketAddr,
    /// The capture's data and position ports (defaults 2368, 8308): other datagrams are not
    /// sent.
    pub capture_ports: (u16, u16),
    /// Times the recorded pace (default 1); 0 sends as fast as the network takes them.
    pub speed: f64,
    /// The LiDAR topic of a ROS recording.
    pub lidar_topic: Option<String>,
    /// Leave out every n-th data packet (a loss made on purpose, to test a recorder's count).
    pub drop_every: Option<u64>,
}

impl Default for ReplayOptions {
    fn default() -> Self {
        ReplayOptions {
            to: SocketAddr::from(([127, 0, 0, 1], 2368)),
            position_to: SocketAddr::from(([127, 0, 0, 1], 8308)),
            capture_ports: (2368, 8308),
            speed: 1.0,
            lidar_topic: None,
            drop_every: None,
        }
    }
}

/// What was sent.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub struct ReplayStats {
    /// Data packets sent.
    pub data_packets: u64,
    /// Position packets sent.
    pub position_packets: u64,
    /// Data packets left out on purpose.
    pub dropped: u64,
}

/// Sends every data and position packet of a capture (pcap, pcapng or a ROS recording's
/// LiDAR topic) at its capture time's pace, scaled by the speed.
pub fn replay(path: &Path, opts: &ReplayOptions) -> Result<ReplayStats> {
    let io_err = |source: io::Error| crate::Error::Io {
        path: path.to_path_buf(),
        source,
    };
    let bind: SocketAddr = match opts.to {
        SocketAddr::V4(_) => SocketAddr::from(([0, 0, 0, 0], 0)),
        SocketAddr::V6(_) => SocketAddr::from(([0u16; 8], 0)),
    };
    let socket = UdpSocket::bind(bind).map_err(io_err)?;
    socket.set_broadcast(true).map_err(io_err)?;
    let mut reader =
        PacketReader::open_topic(path, opts.lidar_topic.as_deref(), opts.capture_ports.0)?;
    let mut stats = ReplayStats::default();
    let mut clock: Option<(i64, Instant)> = None;
    let mut data = 0u64;
    while let Some(d) = reader.next_datagram()? {
        let to = if d.dst_port == opts.capture_ports.0 && d.payload.len() == layout::DATA_PACKET_LEN
        {
            data += 1;
            if opts
                .drop_every
                .is_some_and(|n| n > 0 && data.is_multiple_of(n))
            {
                stats.dropped += 1;
                continue;
            }
            stats.data_packets += 1;
            opts.to
        } else if d.dst_port == opts.capture_ports.1
            && d.payload.len() == layout::POSITION_PACKET_LEN
        {
            stats.position_packets += 1;
            opts.position_to
        } else {
            continue;
        };
        if let (Some(t), true) = (d.capture_time, opts.speed > 0.0) {
            let (t0, start) = *clock.get_or_insert((t.as_nanos(), Instant::now()));
            let due = (t.as_nanos() - t0).max(0) as f64 / opts.speed;
            let due = start + Duration::from_nanos(due as u64);
            let now = Instant::now();
            if due > now {
                std::thread::sleep(due - now);
            }
        }
        socket.send_to(d.payload, to).map_err(io_err)?;
    }
    Ok(stats)
}
