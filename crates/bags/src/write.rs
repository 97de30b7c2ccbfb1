//! Writing MCAP recordings as `ros2 bag record` does (profile `ros2`, `ros2msg` schemas, CDR
//! messages, zstd chunks, a summary with the chunk index and statistics), through the `mcap`
//! crate's writer.

use std::collections::BTreeMap;
use std::io::{Seek, Write};

use timebase::UtcTime;

use crate::msg::{ros2msg_definition, Kind};

/// Why a recording could not be written (the `mcap` crate's error, or the file's).
#[derive(Debug, thiserror::Error)]
#[error("writing MCAP: {0}")]
pub struct WriteError(#[from] mcap::McapError);

/// A topic added to a [`BagWriter`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TopicId(u16);

/// Writes an MCAP recording of CDR messages.
///
/// ```
/// use lidarfuse_bags::msg::{self, Kind};
/// use lidarfuse_bags::{BagWriter, Encoding};
/// let mut out = std::io::Cursor::new(Vec::new());
/// let mut w = BagWriter::new(&mut out).unwrap();
/// let topic = w.topic("/nmea_sentence", Kind::NmeaSentence).unwrap();
/// let t = timebase::UtcTime::from_nanos(1_700_000_000_000_000_000);
/// w.write(topic, t, &msg::encode_sentence(Encoding::Cdr, t.as_nanos(), "gnss", "$GPGGA,*56")).unwrap();
/// w.finish().unwrap();
/// assert!(out.get_ref().starts_with(b"\x89MCAP0\r\n"));
/// ```
pub struct BagWriter<W: Write + Seek> {
    inner: mcap::Writer<W>,
    sequences: Vec<u32>,
}

impl<W: Write + Seek> BagWriter<W> {
    /// Starts a recording.
    pub fn new(w: W) -> Result<Self, WriteError> {
        let inner = mcap::WriteOptions::new()
            .profile("ros2")
            .library(concat!("lidarfuse bags ", env!("CARGO_PKG_VERSION")))
            .compression(Some(mcap::Compression::Zstd))
            .create(w)?;
        Ok(BagWriter {
            inner,
            sequences: Vec::new(),
        })
    }

    /// Adds a topic of one of the kinds this crate writes.
    pub fn topic(&mut self, name: &str, kind: Kind) -> Result<TopicId, WriteError> {
        let type_name = Kind::NAMES
            .iter()
            .find(|(_, k)| *k == kind)
            .map_or("", |(n, _)| *n);
        let schema =
            self.inner
                .add_schema(type_name, "ros2msg", ros2msg_definition(kind).as_bytes())?;
        let id = self
            .inner
            .add_channel(schema, name, "cdr", &BTreeMap::new())?;
        let n = usize::from(id) + 1;
        if self.sequences.len() < n {
            self.sequences.resize(n, 0);
        }
        Ok(TopicId(id))
    }

    /// Writes a message logged at `log_time` (UTC).
    pub fn write(
        &mut self,
        topic: TopicId,
        log_time: UtcTime,
        data: &[u8],
    ) -> Result<(), WriteError> {
        let sequence = &mut self.sequences[usize::from(topic.0)];
        let t = log_time.as_nanos().max(0) as u64;
        let header = mcap::records::MessageHeader {
            channel_id: topic.0,
            sequence: *sequence,
            log_time: t,
            publish_time: t,
        };
        *sequence += 1;
        self.inner.write_to_known_channel(&header, data)?;
        Ok(())
    }

    /// Writes the summary and the footer.
    pub fn finish(mut self) -> Result<(), WriteError> {
        self.inner.finish()?;
        Ok(())
    }
}
