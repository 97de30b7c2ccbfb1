//! The transaction: every target's temporary file made at the start, all renamed at the end.

use std::fs::{File, OpenOptions};
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

use tempfile::TempPath;

use crate::lock::Lock;
use crate::owner::Owner;
use crate::sweep::Swept;
use crate::{check, names, signals, Error, Result};

/// The output files of one run, written under temporary names and committed together.
#[derive(Debug)]
pub struct Transaction {
    staged: Vec<Staged>,
    locks: Vec<Lock>,
    swept: Vec<Swept>,
}

/// One target and its temporary file.
#[derive(Debug)]
pub struct Staged {
    target: PathBuf,
    /// Removed when dropped; `None` once committed or discarded.
    temp: Option<TempPath>,
    /// Kept to sync the file at commit, however the writer closed its own handle.
    file: File,
}

impl Staged {
    /// The final name.
    pub fn target(&self) -> &Path {
        &self.target
    }
}

impl Transaction {
    /// Checks `targets` against `inputs` ([`check::check_outputs`]), locks each target,
    /// removes what killed writers left in the targets' directories ([`crate::sweep`]; see
    /// [`Transaction::swept`]) and creates each target's temporary file (see the crate's
    /// documentation). Nothing is written under a target's name until
    /// [`Transaction::commit`].
    pub fn begin(targets: &[&Path], inputs: &[&Path]) -> Result<Transaction> {
        check::check_outputs(targets, inputs)?;
        let mut locks = Vec::with_capacity(targets.len());
        for target in targets {
            locks.push(Lock::acquire(target)?);
        }
        let swept = crate::sweep::sweep(targets, &Owner::this());
        crate::sweep::tell(&swept);
        let mut tx = Transaction {
            staged: Vec::with_capacity(targets.len()),
            locks,
            swept,
        };
        for target in targets {
            let staged = stage(target)?;
            tx.staged.push(staged);
        }
        Ok(tx)
    }

    /// A handle on `target`'s temporary file, positioned at its start, to write the target's
    /// content through. It may be taken more than once; the handles share one file position.
    pub fn file(&mut self, target: &Path) -> Result<File> {
        let staged = self.find(target)?;
        staged.file.try_clone().map_err(|source| Error::Io {
            path: staged.target.clone(),
            source,
        })
    }

    /// Writes `target`'s content through a buffered writer on its temporary file and flushes
    /// it. `write`'s own errors come back as they are (it names the file in them where it
    /// can); a failed open or flush is an [`Error::Io`] naming the target.
    ///
    /// ```
    /// use std::io::Write;
    /// let dir = tempfile::tempdir().unwrap();
    /// let target = dir.path().join("out.txt");
    /// let mut tx = lidarfuse_outputs::Transaction::begin(&[&target], &[]).unwrap();
    /// tx.fill(&target, |w| w.write_all(b"hello").map_err(|source| {
    ///     lidarfuse_outputs::Error::Io { path: "out.txt".into(), source }
    /// }))
    /// .unwrap();
    /// tx.commit().unwrap();
    /// assert_eq!(std::fs::read(&target).unwrap(), b"hello");
    /// ```
    pub fn fill<E: From<Error>>(
        &mut self,
        target: &Path,
        write: impl FnOnce(&mut BufWriter<File>) -> std::result::Result<(), E>,
    ) -> std::result::Result<(), E> {
        let mut w = BufWriter::with_capacity(1 << 20, self.file(target)?);
        write(&mut w)?;
        w.flush().map_err(|source| Error::Io {
            path: target.to_path_buf(),
            source,
        })?;
        Ok(())
    }

    /// The temporary file's current path (for a writer that must open it itself, as the
    /// plain-LAS writer does to bypass the page cache).
    pub fn temp_path(&mut self, target: &Path) -> Result<PathBuf> {
        let staged = self.find(target)?;
        match &staged.temp {
            Some(temp) => Ok(temp.to_path_buf()),
            None => Err(Error::Undeclared(target.to_path_buf())),
        }
    }

    /// Drops `target` from the transaction: its temporary is removed, and an existing file of
    /// that name is left as it is.
    pub fn discard(&mut self, target: &Path) -> Result<()> {
        let i = self.index(target)?;
        let staged = self.staged.remove(i);
        remove(staged);
        Ok(())
    }

    /// The leftovers of ended writers that [`Transaction::begin`] removed.
    pub fn swept(&self) -> &[Swept] {
        &self.swept
    }

    /// The targets still in the transaction, in the order given to [`Transaction::begin`].
    pub fn targets(&self) -> impl Iterator<Item = &Path> {
        self.staged.iter().map(Staged::target)
    }

    /// Syncs every file, renames each to its target and syncs the directories. A signal that
    /// arrives meanwhile waits until every rename is done.
    pub fn commit(mut self) -> Result<()> {
        for s in &self.staged {
            s.file.sync_all().map_err(|source| Error::Io {
                path: s.target.clone(),
                source,
            })?;
        }
        let mut dirs: Vec<PathBuf> = Vec::new();
        {
            let mut list = signals::live();
            for s in &mut self.staged {
                let Some(temp) = s.temp.take() else { continue };
                let at = temp.to_path_buf();
                if let Err(e) = temp.persist(&s.target) {
                    s.temp = Some(e.path);
                    return Err(Error::Io {
                        path: s.target.clone(),
                        source: e.error,
                    });
                }
                signals::forget(&mut list, &at);
                let dir = names::dir_of(&s.target).to_path_buf();
                if !dirs.contains(&dir) {
                    dirs.push(dir);
                }
            }
        }
        for dir in dirs {
            sync_dir(&dir).map_err(|source| Error::Io { path: dir, source })?;
        }
        Ok(())
    }

    fn index(&self, target: &Path) -> Result<usize> {
        self.staged
            .iter()
            .position(|s| s.target == target && s.temp.is_some())
            .ok_or_else(|| Error::Undeclared(target.to_path_buf()))
    }

    fn find(&mut self, target: &Path) -> Result<&mut Staged> {
        let i = self.index(target)?;
        Ok(&mut self.staged[i])
    }
}

impl Drop for Transaction {
    /// Uncommitted, every temporary is removed; then the locks are let go.
    fn drop(&mut self) {
        for staged in self.staged.drain(..) {
            remove(staged);
        }
        self.locks.clear();
    }
}

/// Creates `target`'s temporary file, exclusively (never through a planted link), readable as
/// the target will be (mode 0666 less the umask, where `tempfile` alone gives 0600).
fn stage(target: &Path) -> Result<Staged> {
    let (prefix, suffix) = names::temp_affixes(target, &Owner::this());
    let mut list = signals::live();
    let named = tempfile::Builder::new()
        .prefix(&prefix)
        .suffix(suffix)
        .rand_bytes(names::RANDOM_CHARS)
        .make_in(names::dir_of(target), |path| {
            OpenOptions::new()
                .read(true)
                .write(true)
                .create_new(true)
                .open(path)
        })
        .map_err(|source| Error::Io {
            path: target.to_path_buf(),
            source,
        })?;
    let (file, temp) = named.into_parts();
    signals::register(&mut list, &temp);
    Ok(Staged {
        target: target.to_path_buf(),
        temp: Some(temp),
        file,
    })
}

/// Removes a staged file's temporary and forgets it.
fn remove(staged: Staged) {
    let mut list = signals::live();
    if let Some(temp) = staged.temp {
        let at = temp.to_path_buf();
        let _ = temp.close();
        signals::forget(&mut list, &at);
    }
}

/// Makes the renames in `dir` durable. File systems that cannot sync a directory say so with
/// `EINVAL`; that is not an error of the run.
fn sync_dir(dir: &Path) -> std::io::Result<()> {
    #[cfg(unix)]
    {
        match File::open(dir).and_then(|d| d.sync_all()) {
            Err(e) if e.raw_os_error() == Some(libc::EINVAL) => Ok(()),
            other => other,
        }
    }
    #[cfg(not(unix))]
    {
        let _ = dir;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Write;

    fn listing(dir: &Path) -> Vec<String> {
        let mut v: Vec<String> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    }

    /// An uncommitted transaction leaves the earlier outputs as they were and nothing else.
    #[test]
    fn dropped_leaves_earlier_outputs_untouched() {
        let dir = tempfile::tempdir().unwrap();
        let a = dir.path().join("a.las");
        std::fs::write(&a, "earlier").unwrap();
        let mut tx = Transaction::begin(&[&a, &dir.path().join("a.json")], &[]).unwrap();
        tx.file(&a).unwrap().write_all(b"partial").unwrap();
        assert_eq!(listing(dir.path()).len(), 5, "{:?}", listing(dir.path()));
        drop(tx);
        assert_eq!(listing(dir.path()), ["a.las"]);
        assert_eq!(std::fs::read(&a).unwrap(), b"earlier");
    }

    /// A link planted where a temporary could be is never followed: the temporary's name is
    /// random and created exclusively, and the lock file refuses links.
    #[test]
    fn planted_links_are_not_followed() {
        let dir = tempfile::tempdir().unwrap();
        let victim = dir.path().join("victim");
        std::fs::write(&victim, "keep").unwrap();
        let target = dir.path().join("out.las");
        #[cfg(unix)]
        {
            std::os::unix::fs::symlink(&victim, dir.path().join(".out.las.lock")).unwrap();
            assert!(
                Transaction::begin(&[&target], &[]).is_err(),
                "lock through a link"
            );
            std::fs::remove_file(dir.path().join(".out.las.lock")).unwrap();
            std::os::unix::fs::symlink(&victim, dir.path().join("out.las.tmp")).unwrap();
        }
        let mut tx = Transaction::begin(&[&target], &[]).unwrap();
        tx.file(&target).unwrap().write_all(b"new").unwrap();
        tx.commit().unwrap();
        assert_eq!(std::fs::read(&victim).unwrap(), b"keep");
        assert_eq!(std::fs::read(&target).unwrap(), b"new");
    }

    /// A second transaction on a target held by a first is refused, naming the holder.
    #[test]
    fn a_second_writer_is_refused() {
        let dir = tempfile::tempdir().unwrap();
        let (a, b) = (dir.path().join("a"), dir.path().join("b"));
        let first = Transaction::begin(&[&a, &b], &[]).unwrap();
        let e = Transaction::begin(&[&b], &[]).unwrap_err().to_string();
        assert!(e.contains(&format!("(pid {})", std::process::id())), "{e}");
        first.commit().unwrap();
        assert!(Transaction::begin(&[&b], &[]).is_ok());
    }

    /// A name the file system will not take fails at the start, not after the work; the
    /// longest one it does take works.
    #[test]
    fn names_the_file_system_refuses_fail_at_begin() {
        let dir = tempfile::tempdir().unwrap();
        let ok = dir.path().join("c".repeat(255));
        let mut tx = Transaction::begin(&[&ok], &[]).unwrap();
        tx.file(&ok).unwrap().write_all(b"x").unwrap();
        tx.commit().unwrap();
        assert!(ok.exists());
        let bad = dir.path().join("c".repeat(256));
        assert!(Transaction::begin(&[&bad], &[]).is_err());
        assert_eq!(listing(dir.path()).len(), 1);
    }

    /// Files are committed with the permissions an ordinary created file gets.
    #[cfg(unix)]
    #[test]
    fn committed_files_are_not_private() {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().unwrap();
        let t = dir.path().join("t");
        let tx = Transaction::begin(&[&t], &[]).unwrap();
        tx.commit().unwrap();
        let plain = dir.path().join("plain");
        std::fs::write(&plain, "").unwrap();
        let mode = |p: &Path| std::fs::metadata(p).unwrap().permissions().mode() & 0o777;
        assert_eq!(mode(&t), mode(&plain));
    }
}
