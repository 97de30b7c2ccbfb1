//! The crate's error type.
//!
//! Errors own their context (file, byte offset, packet index) so they can cross threads and
//! outlive the input. Problems that only cost one packet (a bad block flag, a truncated record in
//! the middle of a capture) are not errors: they are counted in [`crate::Stats`].

use std::path::PathBuf;

/// Everything that can stop decoding.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// The file could not be opened or read.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The operating system's error.
        #[source]
        source: std::io::Error,
    },
    /// A ROS recording could not be read.
    #[error(transparent)]
    Bag(#[from] bags::Error),
    /// A ROS recording has no topic of Velodyne packets.
    #[error("{path}: no topic of Velodyne packets (velodyne_msgs/msg/VelodyneScan or nebula_msgs/msg/NebulaPackets); the topics are {topics}")]
    NoLidarTopic {
        /// The recording.
        path: PathBuf,
        /// Its topics and their types.
        topics: String,
    },
    /// The capture is not a regular file.
    #[error("{path}: not a regular file but a pipe, a device or a directory; a capture is read more than once, so save it to a file first")]
    NotAFile {
        /// The path given.
        path: PathBuf,
    },
    /// The input is not a pcap or pcapng capture.
    #[error("{path}: not a pcap or pcapng capture (byte offset 0: {reason})")]
    NotACapture {
        /// The file.
        path: PathBuf,
        /// What the first bytes looked like.
        reason: String,
    },
    /// Reading a capture stream failed part way (the pcap reader does not keep the operating
    /// system's error).
    #[error("{path}: read failed at byte offset {offset}")]
    ReadFailed {
        /// The file.
        path: PathBuf,
        /// Bytes read from the stream before the failed read.
        offset: u64,
    },
    /// The capture's container is damaged beyond the point where records can be found again.
    #[error("{path}: damaged capture at byte offset {offset}: {reason}")]
    Container {
        /// The file.
        path: PathBuf,
        /// Byte offset of the record that could not be read.
        offset: u64,
        /// What was wrong.
        reason: String,
    },
    /// The capture has a link layer this decoder does not read.
    #[error("{path}: unsupported link type {linktype} (byte offset {offset}); supported: Ethernet, Linux SLL/SLL2, raw IPv4")]
    UnsupportedLinkType {
        /// The file.
        path: PathBuf,
        /// The pcap LINKTYPE_ value.
        linktype: i32,
        /// Byte offset of the header that declares it.
        offset: u64,
    },
    /// No Velodyne data packet was found.
    #[error("{path}: no Velodyne data packets (UDP destination port {data_port}, 1206 bytes) in {records} records{damage}")]
    NoVelodyneData {
        /// The file.
        path: PathBuf,
        /// The data port that was searched for.
        data_port: u16,
        /// How many records the capture holds.
        records: u64,
        /// `, and N bytes damaged beyond reading` where damage was skipped, else empty.
        damage: String,
    },
    /// The sensor model given by the user contradicts the packets.
    #[error("{path}: model {forced} was forced, but packet {packet} (byte offset {offset}) looks like {seen}")]
    ModelMismatch {
        /// The file.
        path: PathBuf,
        /// The model the user asked for.
        forced: String,
        /// What the packets say.
        seen: String,
        /// Index of the data packet that shows it.
        packet: u64,
        /// Its byte offset in the capture.
        offset: u64,
    },
    /// The product id is unknown and the packet timing fits no supported model.
    #[error("{path}: unknown product id 0x{product_id:02X} in data packet {packet} (byte offset {offset}); force a model")]
    UnknownModel {
        /// The file.
        path: PathBuf,
        /// The product-id byte.
        product_id: u8,
        /// Index of the data packet.
        packet: u64,
        /// Its byte offset in the capture.
        offset: u64,
    },
    /// Too many data packets' times disagree with the capture clock: two clocks interleaved,
    /// as from two sensors sending from one address.
    #[error("{path}: the sensor time of {doubtful} of {packets} data packets disagrees with the capture clock by more than 50 ms, packets of two clocks interleaved: two sensors sending from one address? Give --data-port (or --source) to take one")]
    ClockDisagrees {
        /// The file.
        path: PathBuf,
        /// Data packets of doubtful time.
        doubtful: u64,
        /// Data packets seen.
        packets: u64,
    },
    /// A calibration file could not be read.
    #[error("{path}: calibration: {reason}")]
    Calibration {
        /// The calibration file.
        path: PathBuf,
        /// What was wrong.
        reason: String,
    },
    /// A packet could not be decoded (only returned by the packet-level API).
    #[error("bad packet: {0}")]
    Packet(#[from] PacketError),
}

/// Why a single UDP payload is not a valid Velodyne packet.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum PacketError {
    /// The payload has the wrong length.
    #[error("payload is {len} bytes, expected {expected}")]
    Length {
        /// Observed length.
        len: usize,
        /// Expected length.
        expected: usize,
    },
    /// A data block does not start with the 0xFFEE flag.
    #[error("block {block} has flag 0x{flag:04X}, expected 0xEEFF")]
    BlockFlag {
        /// Block index 0..12.
        block: usize,
        /// The flag read (little-endian u16).
        flag: u16,
    },
    /// A block azimuth is more than 360 degrees.
    #[error("block {block} azimuth {azimuth_cdeg} is above 36000 (0.01 degree units)")]
    Azimuth {
        /// Block index 0..12.
        block: usize,
        /// The value read.
        azimuth_cdeg: u16,
    },
    /// The sensor timestamp is an hour or more.
    #[error("timestamp {0} us is not below one hour")]
    Timestamp(u32),
    /// The return-mode byte is not 0x37, 0x38 or 0x39.
    #[error("unknown return mode byte 0x{0:02X}")]
    ReturnMode(u8),
}

/// The crate's result type.
pub type Result<T, E = Error> = std::result::Result<T, E>;
