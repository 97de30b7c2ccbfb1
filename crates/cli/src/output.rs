//! Writing a command's outputs: every file staged in one [`outputs::Transaction`] and
//! committed together ([`outputs`] says how), filled through its buffered writer.

use std::fs::File;
use std::io::BufWriter;
use std::path::Path;

pub use outputs::Transaction;

/// Fills `target`, a target of `tx`, through a buffered writer, and flushes it; a write
/// error gains the file's name (other errors name their own source).
///
/// ```
/// use std::io::Write;
/// let dir = tempfile::tempdir().unwrap();
/// let target = dir.path().join("out.txt");
/// let mut tx = lidarfuse::output::Transaction::begin(&[&target], &[]).unwrap();
/// lidarfuse::output::fill(&mut tx, &target, |w| Ok(w.write_all(b"hello")?)).unwrap();
/// assert!(!target.exists());
/// tx.commit().unwrap();
/// assert_eq!(std::fs::read(&target).unwrap(), b"hello");
/// ```
pub fn fill(
    tx: &mut Transaction,
    target: &Path,
    write: impl FnOnce(&mut BufWriter<File>) -> anyhow::Result<()>,
) -> anyhow::Result<()> {
    tx.fill(target, |w| {
        write(w).map_err(|e| match e.is::<std::io::Error>() {
            true => e.context(format!("writing {}", target.display())),
            false => e,
        })
    })
}

/// Writes one file as a transaction of its own, checked against `inputs` first.
pub fn write_one(
    target: &Path,
    inputs: &[&Path],
    write: impl FnOnce(&mut BufWriter<File>) -> anyhow::Result<()>,
) -> anyhow::Result<()> {
    let mut tx = Transaction::begin(&[target], inputs)?;
    fill(&mut tx, target, write)?;
    Ok(tx.commit()?)
}
