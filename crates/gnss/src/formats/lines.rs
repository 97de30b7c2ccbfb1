//! A line reader that counts lines, bounds line length and never fails on bad UTF-8.

use std::io::{BufRead, Read};
use std::path::{Path, PathBuf};

use super::ReadReport;
use crate::{Error, Result};

/// Longest line kept, bytes; anything longer is not a GNSS record and is skipped in bounded
/// memory.
pub(crate) const MAX_LINE_BYTES: usize = 64 * 1024;

/// One line as read.
pub(crate) enum Line<'a> {
    /// The text, without the line ending (invalid UTF-8 replaced).
    Text(&'a str),
    /// A line longer than [`MAX_LINE_BYTES`], skipped.
    TooLong,
}

/// Streams a file's lines, counting them (1-based) for messages.
pub(crate) struct LineReader {
    inner: Box<dyn BufRead>,
    path: PathBuf,
    line: u64,
    bytes: Vec<u8>,
    text: String,
}

impl LineReader {
    pub(crate) fn new(inner: impl BufRead + 'static, path: &Path) -> LineReader {
        LineReader {
            inner: Box::new(inner),
            path: path.to_path_buf(),
            line: 0,
            bytes: Vec::new(),
            text: String::new(),
        }
    }

    /// The file being read.
    pub(crate) fn path(&self) -> &Path {
        &self.path
    }

    /// Number of the line last returned, 1-based.
    pub(crate) fn line_number(&self) -> u64 {
        self.line
    }

    /// The next non-empty line, trimmed, with its number; over-long lines are skipped and
    /// counted in `report`, whose line count follows the reader. `None` at the end of the file.
    pub(crate) fn next_text(&mut self, report: &mut ReadReport) -> Result<Option<(u64, String)>> {
        loop {
            let text = match self.next_line()? {
                None => return Ok(None),
                Some(Line::TooLong) => {
                    report.warn("over-long line", self.line, || "skipped".into());
                    continue;
                }
                Some(Line::Text(t)) => t.trim().to_string(),
            };
            report.lines = self.line;
            if !text.is_empty() {
                return Ok(Some((self.line, text)));
            }
        }
    }

    /// The next line, `None` at the end of the file.
    pub(crate) fn next_line(&mut self) -> Result<Option<Line<'_>>> {
        self.bytes.clear();
        let line = self.line + 1;
        let io = |source| Error::Io {
            path: self.path.clone(),
            line: Some(line),
            source,
        };
        let n = (&mut self.inner)
            .take(MAX_LINE_BYTES as u64 + 1)
            .read_until(b'\n', &mut self.bytes)
            .map_err(io)?;
        if n == 0 {
            return Ok(None);
        }
        self.line += 1;
        if self.bytes.last() != Some(&b'\n') && self.bytes.len() > MAX_LINE_BYTES {
            // Skip the rest of the over-long line without holding it.
            loop {
                let buf = self.inner.fill_buf().map_err(io)?;
                if buf.is_empty() {
                    break;
                }
                match buf.iter().position(|&b| b == b'\n') {
                    Some(i) => {
                        self.inner.consume(i + 1);
                        break;
                    }
                    None => {
                        let len = buf.len();
                        self.inner.consume(len);
                    }
                }
            }
            return Ok(Some(Line::TooLong));
        }
        while matches!(self.bytes.last(), Some(b'\n' | b'\r')) {
            self.bytes.pop();
        }
        self.text.clear();
        self.text.push_str(&String::from_utf8_lossy(&self.bytes));
        Ok(Some(Line::Text(&self.text)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Gives `ok` and then fails, as a disk or a network file system can part way.
    struct FailsAfter(&'static [u8]);

    impl Read for FailsAfter {
        fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
            if self.0.is_empty() {
                return Err(std::io::Error::other("the device went away"));
            }
            let n = self.0.len().min(buf.len());
            buf[..n].copy_from_slice(&self.0[..n]);
            self.0 = &self.0[n..];
            Ok(n)
        }
    }

    #[test]
    fn a_failed_read_names_its_line() {
        let mut r = LineReader::new(
            std::io::BufReader::new(FailsAfter(b"one\ntwo\n")),
            Path::new("log.nmea"),
        );
        assert!(matches!(r.next_line(), Ok(Some(Line::Text("one")))));
        assert!(matches!(r.next_line(), Ok(Some(Line::Text("two")))));
        let e = r.next_line().err().map(|e| e.to_string());
        assert_eq!(e.as_deref(), Some("log.nmea:3: the device went away"));
    }
}
