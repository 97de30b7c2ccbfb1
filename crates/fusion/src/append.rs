//! Appending a large output file past the page cache. A cloud is written once and read
//! later, often elsewhere; copying its gigabytes into the page cache first cost more CPU
//! than the rest of the run on a virtual machine, where every fresh page the kernel takes is
//! slow to touch (1.46 GB: 4.9 s of system time buffered, 0.2 s with `O_DIRECT`, measured
//! with `dd`). On Linux the file is opened with `O_DIRECT` and written in whole aligned
//! blocks from one reused buffer; where the file system refuses that, or elsewhere, it is
//! written the ordinary way.

use std::fs::{File, OpenOptions};
use std::io::{self, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};

/// Alignment of buffer, length and file offset that `O_DIRECT` needs (a page covers every
/// logical block size in use).
pub(crate) const ALIGN: usize = 4096;

/// Bytes gathered before each write: large enough that the device streams.
const BLOCK: usize = 4 << 20;

/// A file being appended to in [`BLOCK`]s.
pub(crate) struct Appender {
    file: File,
    path: PathBuf,
    /// `BLOCK + ALIGN` bytes; the block starts at `start`, the first aligned address.
    buf: Vec<u8>,
    start: usize,
    /// Bytes held in the block.
    held: usize,
    /// Bytes already in the file.
    written: u64,
    direct: bool,
}

impl Appender {
    /// Creates (or truncates) `path`.
    pub(crate) fn create(path: &Path) -> io::Result<Appender> {
        let mut create = OpenOptions::new();
        create.write(true).create(true).truncate(true);
        let (file, direct) = match open_direct(path, &create) {
            Ok(f) => (f, true),
            Err(_) => (File::create(path)?, false),
        };
        let buf = vec![0u8; BLOCK + ALIGN];
        let start = buf.as_ptr().align_offset(ALIGN);
        Ok(Appender {
            file,
            path: path.to_path_buf(),
            buf,
            start,
            held: 0,
            written: 0,
            direct,
        })
    }

    /// Appends `bytes`.
    pub(crate) fn write_all(&mut self, mut bytes: &[u8]) -> io::Result<()> {
        while !bytes.is_empty() {
            let n = (BLOCK - self.held).min(bytes.len());
            let at = self.start + self.held;
            self.buf[at..at + n].copy_from_slice(&bytes[..n]);
            self.held += n;
            bytes = &bytes[n..];
            if self.held == BLOCK {
                self.flush(BLOCK)?;
            }
        }
        Ok(())
    }

    /// Writes the first `n` held bytes (a multiple of [`ALIGN`] unless direct I/O is off),
    /// falling back to ordinary writes if the file system refuses direct ones.
    fn flush(&mut self, n: usize) -> io::Result<()> {
        let block = &self.buf[self.start..self.start + n];
        match self.file.write_all(block) {
            Err(e) if self.direct && e.kind() == io::ErrorKind::InvalidInput => {
                let mut file = OpenOptions::new().write(true).open(&self.path)?;
                file.seek(SeekFrom::Start(self.written))?;
                file.write_all(block)?;
                self.file = file;
                self.direct = false;
            }
            r => r?,
        }
        self.written += n as u64;
        self.held = 0;
        Ok(())
    }

    /// Writes what is held and returns the file, opened for reading and writing without
    /// direct I/O, its length the bytes appended.
    pub(crate) fn finish(mut self) -> io::Result<File> {
        let len = self.written + self.held as u64;
        if self.held > 0 {
            // Direct writes are whole blocks: the tail is padded, then cut off again.
            let n = if self.direct {
                let padded = self.held.div_ceil(ALIGN) * ALIGN;
                let at = self.start + self.held;
                self.buf[at..self.start + padded].fill(0);
                padded
            } else {
                self.held
            };
            self.flush(n)?;
        }
        self.file.set_len(len)?;
        drop(self.file);
        OpenOptions::new().read(true).write(true).open(&self.path)
    }
}

/// Opens `path` as `options` say, past the page cache (`O_DIRECT`); elsewhere than Linux an
/// `Unsupported` error, for the caller to open it the ordinary way.
#[cfg(target_os = "linux")]
pub(crate) fn open_direct(path: &Path, options: &OpenOptions) -> io::Result<File> {
    use std::os::unix::fs::OpenOptionsExt;
    options.clone().custom_flags(libc::O_DIRECT).open(path)
}

/// See the Linux version: direct I/O is not used here.
#[cfg(not(target_os = "linux"))]
pub(crate) fn open_direct(_: &Path, _: &OpenOptions) -> io::Result<File> {
    Err(io::ErrorKind::Unsupported.into())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Read;

    /// Runs of odd lengths across several blocks come back byte for byte, the file exactly
    /// as long as what was appended (the direct tail's padding cut off), and the returned
    /// file writes in place.
    #[test]
    fn appends_exactly() {
        let path = std::env::temp_dir().join(format!("fusion-append-{}", std::process::id()));
        let mut a = Appender::create(&path).unwrap();
        let mut want = Vec::new();
        let mut x: u32 = 7;
        for run in [1usize, 4095, 4097, BLOCK - 3, 10, 2 * BLOCK + 5, 333] {
            let bytes: Vec<u8> = (0..run)
                .map(|_| {
                    x = x.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
                    (x >> 24) as u8
                })
                .collect();
            a.write_all(&bytes).unwrap();
            want.extend_from_slice(&bytes);
        }
        let mut f = a.finish().unwrap();
        f.seek(SeekFrom::Start(2)).unwrap();
        f.write_all(&[9, 9]).unwrap();
        want[2..4].copy_from_slice(&[9, 9]);
        drop(f);
        let mut got = Vec::new();
        File::open(&path).unwrap().read_to_end(&mut got).unwrap();
        std::fs::remove_file(&path).unwrap();
        assert_eq!(got.len(), want.len());
        assert!(got == want);
    }
}
