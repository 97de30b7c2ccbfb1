//! A recording's file as the chunked readers use it: reads at byte offsets, and errors that
//! name the file and the record.

use std::fs::File;
use std::io::{Read, Seek, SeekFrom};
use std::path::{Path, PathBuf};

use crate::error::{Error, Result};

/// An open file, its name and its length.
pub(crate) struct BagFile {
    pub path: PathBuf,
    pub file: File,
    /// Bytes in the file.
    pub len: u64,
}

impl BagFile {
    pub fn open(path: &Path) -> Result<BagFile> {
        let io = |source| Error::Io {
            path: path.to_path_buf(),
            offset: None,
            source,
        };
        let file = File::open(path).map_err(io)?;
        let len = file.metadata().map_err(io)?.len();
        Ok(BagFile {
            path: path.to_path_buf(),
            file,
            len,
        })
    }

    /// Damage in `record` at byte `offset`.
    pub fn damaged(&self, record: &str, offset: u64, reason: impl Into<String>) -> Error {
        Error::Damaged {
            path: self.path.clone(),
            record: record.into(),
            offset,
            reason: reason.into(),
        }
    }

    /// Fills `buf` from byte `at`; a file that ends first is damage in `record`.
    pub fn read_at(&mut self, at: u64, buf: &mut [u8], record: &str) -> Result<()> {
        let r = self
            .file
            .seek(SeekFrom::Start(at))
            .and_then(|_| self.file.read_exact(buf));
        r.map_err(|e| match e.kind() {
            std::io::ErrorKind::UnexpectedEof => {
                self.damaged(record, at, "the file ends inside the record")
            }
            _ => Error::Io {
                path: self.path.clone(),
                offset: Some(at),
                source: e,
            },
        })
    }
}
