//! Velodyne packets out of ROS recordings (MCAP, rosbag2 SQLite, ROS 1 bags) through the
//! [`bags`] crate.
//!
//! A LiDAR topic's packets (`velodyne_msgs/msg/VelodyneScan` or TIER IV's
//! `nebula_msgs/msg/NebulaPackets`) are given as [`Datagram`]s to the data port, their bytes
//! borrowed from the message, so that they meet the same decoder as packets of a pcap. Each
//! packet's capture time is its stamp (the driver's receive time), or the message's log time
//! when the stamp is zero: the clock then places the sensor's microseconds past the hour in the
//! hour of that time, or aligns a free-running sensor clock to it, as for a pcap.

use std::net::Ipv4Addr;
use std::path::Path;

use bags::msg::{Kind, ScanCursor};
use bags::{BagReader, Encoding};

use super::Datagram;
use crate::error::{Error, Result};

/// The packets of one LiDAR topic of a recording.
pub(crate) struct BagPackets {
    bag: BagReader,
    kind: Kind,
    encoding: Encoding,
    cursor: Option<ScanCursor>,
    data_port: u16,
    packets: u64,
    /// The topic's name.
    pub(crate) topic: String,
}

impl BagPackets {
    /// Opens a recording and chooses its LiDAR topic: the one named, or the only one.
    pub(crate) fn open(path: &Path, topic: Option<&str>, data_port: u16) -> Result<Self> {
        let mut bag = BagReader::open(path)?;
        let chosen = bag.choose(topic, Kind::is_lidar, "LiDAR", "--lidar-topic")?;
        let Some(&t) = chosen.first() else {
            let listed: Vec<String> = bag
                .topics()
                .iter()
                .map(|t| format!("{} ({})", t.name, t.type_name))
                .collect();
            return Err(Error::NoLidarTopic {
                path: path.to_path_buf(),
                topics: if listed.is_empty() {
                    "none".into()
                } else {
                    listed.join(", ")
                },
            });
        };
        bag.select(&[t]);
        let topic = &bag.topics()[t];
        let (kind, encoding, topic) = (topic.kind, topic.encoding_or_cdr(), topic.name.clone());
        Ok(BagPackets {
            topic,
            bag,
            kind,
            encoding,
            cursor: None,
            data_port,
            packets: 0,
        })
    }

    /// The recording's container.
    pub(crate) fn format(&self) -> bags::Format {
        self.bag.format()
    }

    /// The next packet, or `None` after the last message.
    pub(crate) fn next(&mut self) -> Result<Option<Datagram<'_>>> {
        // Find the message that has a packet left, then lend that packet out (one borrow of the
        // reader, which the borrow checker needs to see apart from the advancing).
        loop {
            if let Some(cursor) = &mut self.cursor {
                let m = self
                    .bag
                    .current()
                    .expect("a cursor walks the current message");
                let mut ahead = *cursor;
                match ahead.next(m.data) {
                    Some(Ok(_)) => break,
                    Some(Err(e)) => return Err(self.bag.message_error(e).into()),
                    None => self.cursor = None,
                }
            }
            if !self.bag.advance()? {
                return Ok(None);
            }
            let m = self.bag.current().expect("advanced");
            let started = ScanCursor::new(m.data, self.encoding, self.kind);
            self.cursor = Some(started.map_err(|e| self.bag.message_error(e))?.0);
        }
        let cursor = self.cursor.as_mut().expect("found above");
        let m = self
            .bag
            .current()
            .expect("a cursor walks the current message");
        let Some(Ok(p)) = cursor.next(m.data) else {
            unreachable!("the same packet was read above");
        };
        let record = self.packets;
        self.packets += 1;
        Ok(Some(Datagram {
            record,
            offset: m.place.offset(),
            capture_time: Some(p.stamp.unwrap_or(m.log_time)),
            src_addr: Ipv4Addr::UNSPECIFIED,
            src_port: 0,
            dst_port: self.data_port,
            payload: p.data,
        }))
    }
}
