//! rosbag2's SQLite storage (`.db3`, the default before Iron): tables `topics` (id, name, type,
//! serialization_format) and `messages` (id, topic_id, timestamp, data).
//!
//! Messages are read in timestamp order by one query on a thread of their own, a few rows ahead
//! through a bounded channel: SQLite's statement borrows its connection, and the rows must
//! outlive the call that fetched them. Messages compressed one by one (rosbag2's `MESSAGE`
//! compression mode) are recognised by the zstd magic and decompressed.

use std::path::{Path, PathBuf};
use std::sync::mpsc::{sync_channel, Receiver};

use rusqlite::{Connection, OpenFlags};

use crate::error::{Error, Result};
use crate::{Place, Topic};

/// The first 16 bytes of every SQLite 3 database.
pub(crate) const MAGIC: &[u8; 16] = b"SQLite format 3\0";

/// Rows fetched ahead of the reader.
const AHEAD: usize = 64;

/// zstd's frame magic, little-endian.
const ZSTD_MAGIC: [u8; 4] = [0x28, 0xB5, 0x2F, 0xFD];

struct Row {
    id: i64,
    topic: usize,
    time: i64,
    data: Vec<u8>,
}

/// A rosbag2 SQLite file being read.
pub(crate) struct SqliteSource {
    path: PathBuf,
    /// Topic row id of each of the source's topics.
    ids: Vec<i64>,
    pub(crate) topics: Vec<Topic>,
    wanted: Vec<bool>,
    rows: Option<Receiver<Result<Row>>>,
    current: Option<Row>,
}

fn open_db(path: &Path) -> Result<Connection> {
    // immutable=1: the file is only read, so no lock or journal is needed (recordings are often
    // on read-only media).
    let name = path.to_string_lossy();
    let name = name
        .replace('%', "%25")
        .replace('?', "%3f")
        .replace('#', "%23");
    let uri = format!("file:{name}?immutable=1");
    Connection::open_with_flags(
        uri,
        OpenFlags::SQLITE_OPEN_READ_ONLY
            | OpenFlags::SQLITE_OPEN_URI
            | OpenFlags::SQLITE_OPEN_NO_MUTEX,
    )
    .map_err(|e| sql(path, e))
}

fn sql(path: &Path, e: rusqlite::Error) -> Error {
    Error::Sqlite {
        path: path.to_path_buf(),
        reason: e.to_string(),
    }
}

impl SqliteSource {
    pub(crate) fn open(path: &Path) -> Result<Self> {
        let db = open_db(path)?;
        let mut ids = Vec::new();
        let mut topics = Vec::new();
        {
            let mut q = db
                .prepare("SELECT id, name, type, serialization_format FROM topics ORDER BY id")
                .map_err(|e| sql(path, e))?;
            let rows = q
                .query_map([], |r| {
                    Ok((
                        r.get::<_, i64>(0)?,
                        r.get::<_, String>(1)?,
                        r.get::<_, String>(2)?,
                        r.get::<_, String>(3)?,
                    ))
                })
                .map_err(|e| sql(path, e))?;
            for row in rows {
                let (id, name, ty, format) = row.map_err(|e| sql(path, e))?;
                ids.push(id);
                topics.push(Topic::new(&name, &ty, &format));
            }
            let mut q = db
                .prepare("SELECT topic_id, COUNT(*) FROM messages GROUP BY topic_id")
                .map_err(|e| sql(path, e))?;
            let rows = q
                .query_map([], |r| Ok((r.get::<_, i64>(0)?, r.get::<_, i64>(1)?)))
                .map_err(|e| sql(path, e))?;
            for row in rows {
                let (id, n) = row.map_err(|e| sql(path, e))?;
                if let Some(t) = ids.iter().position(|&i| i == id) {
                    topics[t].messages = Some(n as u64);
                }
            }
        }
        Ok(SqliteSource {
            path: path.to_path_buf(),
            wanted: vec![true; topics.len()],
            ids,
            topics,
            rows: None,
            current: None,
        })
    }

    /// Limits the messages given to these topics (before the first [`SqliteSource::advance`]).
    pub(crate) fn select(&mut self, wanted: &[bool]) {
        self.wanted = wanted.to_vec();
    }

    fn start(&mut self) -> Receiver<Result<Row>> {
        let (tx, rx) = sync_channel(AHEAD);
        let path = self.path.clone();
        let ids: Vec<(i64, usize)> = self
            .ids
            .iter()
            .enumerate()
            .filter(|(t, _)| self.wanted[*t])
            .map(|(t, &id)| (id, t))
            .collect();
        std::thread::spawn(move || {
            let run = || -> Result<()> {
                let db = open_db(&path)?;
                let list: Vec<String> = ids.iter().map(|(id, _)| id.to_string()).collect();
                let mut q = db
                    .prepare(&format!(
                        "SELECT id, topic_id, timestamp, data FROM messages WHERE topic_id IN ({}) ORDER BY timestamp, id",
                        list.join(",")
                    ))
                    .map_err(|e| sql(&path, e))?;
                let mut rows = q.query([]).map_err(|e| sql(&path, e))?;
                while let Some(r) = rows.next().map_err(|e| sql(&path, e))? {
                    let row = (|| -> rusqlite::Result<Row> {
                        let topic_id: i64 = r.get(1)?;
                        let topic = ids
                            .iter()
                            .find(|(id, _)| *id == topic_id)
                            .map_or(0, |(_, t)| *t);
                        Ok(Row {
                            id: r.get(0)?,
                            topic,
                            time: r.get(2)?,
                            data: r.get_ref(3)?.as_blob()?.to_vec(),
                        })
                    })();
                    let mut row = row.map_err(|e| sql(&path, e))?;
                    if row.data.starts_with(&ZSTD_MAGIC) {
                        row.data = zstd::decode_all(&row.data[..]).map_err(|e| Error::Damaged {
                            path: path.clone(),
                            record: "message".into(),
                            offset: 0,
                            reason: format!("row {}: its zstd compression: {e}", row.id),
                        })?;
                    }
                    if tx.send(Ok(row)).is_err() {
                        return Ok(());
                    }
                }
                Ok(())
            };
            if let Err(e) = run() {
                let _ = tx.send(Err(e));
            }
        });
        rx
    }

    /// Moves to the next message in timestamp order.
    pub(crate) fn advance(&mut self) -> Result<bool> {
        if self.rows.is_none() {
            self.rows = Some(self.start());
        }
        let rows = self.rows.as_ref().expect("started above");
        match rows.recv() {
            Ok(Ok(row)) => {
                self.current = Some(row);
                Ok(true)
            }
            Ok(Err(e)) => {
                self.current = None;
                Err(e)
            }
            Err(_) => {
                self.current = None;
                Ok(false)
            }
        }
    }

    /// The current message: topic, log time (ns), bytes and place.
    pub(crate) fn current(&self) -> Option<(usize, i64, &[u8], Place)> {
        let r = self.current.as_ref()?;
        Some((r.topic, r.time, &r.data, Place::Row(r.id)))
    }
}
