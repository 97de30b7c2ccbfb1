//! A file writer that can be cut off from its file. The `las` crate's writer closes itself when
//! dropped and panics if that fails (a full disk); a LAZ file abandoned after an error is
//! detached first, so the closing writes go nowhere and nothing panics.

use std::fs::File;
use std::io::{self, BufWriter, Seek, SeekFrom, Write};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

/// Writes through to a buffered file until [`Detacher::detach`]; after that every write and
/// seek succeeds without touching the file.
pub(crate) struct Detachable {
    file: BufWriter<File>,
    detached: Arc<AtomicBool>,
    /// Position and length as this writer has made them, bytes (kept so that seeks after
    /// detaching answer consistently).
    pos: u64,
    len: u64,
}

/// The switch of one [`Detachable`].
pub(crate) struct Detacher(Arc<AtomicBool>);

impl Detacher {
    /// Cuts the writer off from its file.
    pub(crate) fn detach(&self) {
        self.0.store(true, Ordering::Relaxed);
    }
}

impl Detachable {
    /// Wraps `file` (empty, at its start).
    pub(crate) fn new(file: File) -> (Detachable, Detacher) {
        let detached = Arc::new(AtomicBool::new(false));
        let w = Detachable {
            file: BufWriter::with_capacity(1 << 20, file),
            detached: Arc::clone(&detached),
            pos: 0,
            len: 0,
        };
        (w, Detacher(detached))
    }

    fn is_detached(&self) -> bool {
        self.detached.load(Ordering::Relaxed)
    }
}

impl Write for Detachable {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        let n = if self.is_detached() {
            buf.len()
        } else {
            self.file.write(buf)?
        };
        self.pos += n as u64;
        self.len = self.len.max(self.pos);
        Ok(n)
    }

    fn flush(&mut self) -> io::Result<()> {
        if self.is_detached() {
            return Ok(());
        }
        self.file.flush()
    }
}

impl Seek for Detachable {
    fn seek(&mut self, to: SeekFrom) -> io::Result<u64> {
        if !self.is_detached() {
            self.pos = self.file.seek(to)?;
            self.len = self.len.max(self.pos);
            return Ok(self.pos);
        }
        let at = match to {
            SeekFrom::Start(n) => Some(n),
            SeekFrom::Current(d) => self.pos.checked_add_signed(d),
            SeekFrom::End(d) => self.len.checked_add_signed(d),
        };
        self.pos = at.ok_or_else(|| io::Error::from(io::ErrorKind::InvalidInput))?;
        Ok(self.pos)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Before detaching the bytes reach the file; after, nothing more does, and positions
    /// still add up.
    #[test]
    fn detached_writes_go_nowhere() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("f");
        let (mut w, switch) = Detachable::new(File::create(&path).unwrap());
        w.write_all(b"abcd").unwrap();
        w.flush().unwrap();
        switch.detach();
        w.write_all(b"efgh").unwrap();
        assert_eq!(w.seek(SeekFrom::Current(-2)).unwrap(), 6);
        assert_eq!(w.seek(SeekFrom::End(0)).unwrap(), 8);
        w.flush().unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), b"abcd");
    }
}
