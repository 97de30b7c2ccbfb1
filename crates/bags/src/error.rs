//! The crate's error type.
//!
//! Every error names the file; damage names the record (a chunk, a message) and its byte offset,
//! so that one line says where to look.

use std::path::PathBuf;

/// Everything that can stop reading a bag.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// The file or directory could not be opened, listed or read.
    #[error("{path}: {}{source}", reading_at(.offset))]
    Io {
        /// The file or directory.
        path: PathBuf,
        /// Where a read failed, bytes from the start of the file (`None`: opening it failed).
        offset: Option<u64>,
        /// The operating system's error.
        #[source]
        source: std::io::Error,
    },
    /// The input is none of the recordings this crate reads.
    #[error("{path}: not a ROS recording ({reason})")]
    NotABag {
        /// The file or directory.
        path: PathBuf,
        /// What was found instead.
        reason: String,
    },
    /// The container is damaged: a record cannot be read.
    #[error("{path}: damaged {record} at byte offset {offset}: {reason}")]
    Damaged {
        /// The file.
        path: PathBuf,
        /// Which record: `chunk`, `record`, `summary`, `message 12 (topic /velodyne_packets)`.
        record: String,
        /// Byte offset of the record in the file.
        offset: u64,
        /// What was wrong.
        reason: String,
    },
    /// A message's bytes do not hold the type its topic declares.
    #[error("{path}: message {index} on {topic} ({at}): {reason}")]
    Message {
        /// The file.
        path: PathBuf,
        /// The message's number on its topic, from 0, in log-time order.
        index: u64,
        /// The topic.
        topic: String,
        /// Where the message is: `byte offset N`, or its chunk and place in it.
        at: String,
        /// What was wrong.
        reason: String,
    },
    /// The recording is readable but its SQLite database is not.
    #[error("{path}: SQLite: {reason}")]
    Sqlite {
        /// The file.
        path: PathBuf,
        /// SQLite's message.
        reason: String,
    },
    /// The topic asked for is not in the bag, or the bag has several and none was chosen.
    #[error("{path}: {reason}")]
    Topic {
        /// The file.
        path: PathBuf,
        /// Which topics there are.
        reason: String,
    },
}

/// The crate's result type.
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// Why a message's bytes could not be read; [`Error::Message`] adds where it is.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct WireError(pub String);

/// `"reading at byte offset N: "` for a failed read, nothing for a failed open.
fn reading_at(offset: &Option<u64>) -> String {
    offset.map_or_else(String::new, |o| format!("reading at byte offset {o}: "))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_failed_read_names_its_offset_and_a_failed_open_does_not() {
        let io = |offset| Error::Io {
            path: "drive.mcap".into(),
            offset,
            source: std::io::Error::other("the device went away"),
        };
        assert_eq!(
            io(Some(4096)).to_string(),
            "drive.mcap: reading at byte offset 4096: the device went away"
        );
        assert_eq!(io(None).to_string(), "drive.mcap: the device went away");
    }
}
