//! The leftovers of killed writers: a writer stopped by SIGKILL (or a power cut) cannot
//! remove its temporaries, and its lock files stay too. When a transaction begins, the
//! temporaries and lock files in its targets' directories whose writer has ended are
//! removed; those of a writer that still runs, or of one this process cannot judge (another
//! host or container sharing the disk), are left alone.

use std::ffi::OsStr;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use crate::names;
use crate::owner::Owner;

/// A file an ended writer left behind, removed by this run.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Swept {
    /// Where it was.
    pub path: PathBuf,
    /// Who left it.
    pub owner: Owner,
}

/// Who is told of what a transaction removed ([`on_swept`]).
static NOTICE: OnceLock<fn(&[Swept])> = OnceLock::new();

/// Has `notice` told, once per [`crate::Transaction::begin`] that removed anything, of the
/// leftovers it removed (a command line tool says so on stderr). The first call wins.
///
/// ```
/// lidarfuse_outputs::on_swept(|swept| {
///     for s in swept {
///         eprintln!("removed {}, left by process {}", s.path.display(), s.owner.pid);
///     }
/// });
/// ```
pub fn on_swept(notice: fn(&[Swept])) {
    let _ = NOTICE.set(notice);
}

/// Tells [`on_swept`]'s notice, if there is one and anything was removed.
pub(crate) fn tell(swept: &[Swept]) {
    if let (Some(notice), false) = (NOTICE.get(), swept.is_empty()) {
        notice(swept);
    }
}

/// Removes, in the directories of `targets` (whose locks this process holds), the
/// temporaries whose writer has ended, those of a held target that no running writer of
/// this host owns, and the lock files no one holds; returns what it removed. Failures to
/// read or remove are skipped: a leftover kept is no error of this run.
pub(crate) fn sweep(targets: &[&Path], me: &Owner) -> Vec<Swept> {
    let mut dirs: Vec<&Path> = targets.iter().map(|t| names::dir_of(t)).collect();
    dirs.sort();
    dirs.dedup();
    let mut swept = Vec::new();
    for dir in dirs {
        let Ok(entries) = std::fs::read_dir(dir) else {
            continue;
        };
        let held: Vec<&Path> = targets
            .iter()
            .copied()
            .filter(|t| names::dir_of(t) == dir)
            .collect();
        for entry in entries.flatten() {
            let name = entry.file_name();
            let path = entry.path();
            let owner = match names::read_temp(&name) {
                Some((stem, owner)) if owner != *me => {
                    // The targets held here are written by no one else, whoever the name says.
                    let of_held = held
                        .iter()
                        .any(|t| names::temp_stem(t, &owner) == OsStr::new(stem));
                    let leftover = owner.ended() || (of_held && !owner.runs_here());
                    (leftover && remove_regular(&path)).then_some(owner)
                }
                Some(_) => None,
                None if is_lock_name(&name) => remove_unheld_lock(&path, me),
                None => None,
            };
            if let Some(owner) = owner {
                swept.push(Swept { path, owner });
            }
        }
    }
    swept.sort_by(|a, b| a.path.cmp(&b.path));
    swept
}

/// `.<name>.lock`, the form of [`names::lock_name`].
fn is_lock_name(name: &OsStr) -> bool {
    name.to_str()
        .is_some_and(|n| n.starts_with('.') && n.ends_with(".lock") && n.len() > 6)
}

/// Removes `path` if it is a regular file (never through a link).
fn remove_regular(path: &Path) -> bool {
    std::fs::symlink_metadata(path).is_ok_and(|m| m.is_file()) && std::fs::remove_file(path).is_ok()
}

/// Removes a lock file no run holds, if one of ours wrote it (its text an [`Owner`] other than
/// `me`): locked first, so that a run taking it meanwhile keeps it, and removed while locked
/// as its owner would have (a run that opened it before sees it replaced, [`crate::lock`]).
/// The writer it names.
fn remove_unheld_lock(path: &Path, me: &Owner) -> Option<Owner> {
    let mut file = crate::lock::open(path, false).ok()?;
    file.try_lock().ok()?;
    let mut text = String::new();
    (&mut file).take(64).read_to_string(&mut text).ok()?;
    let owner = Owner::parse(text.trim()).filter(|o| o != me)?;
    if !crate::lock::still_named(path, &file).ok()? {
        return None;
    }
    std::fs::remove_file(path).ok()?;
    Some(owner)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names_in(dir: &Path) -> Vec<String> {
        let mut v: Vec<String> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    }

    /// A writer that has ended: a child process, run and reaped.
    fn ended() -> Owner {
        let mut child = std::process::Command::new("true").spawn().unwrap();
        let pid = child.id();
        let stat = std::fs::read_to_string(format!("/proc/{pid}/stat")).unwrap_or_default();
        child.wait().unwrap();
        let start = stat
            .rfind(')')
            .and_then(|i| stat[i + 1..].split_whitespace().nth(19)?.parse().ok())
            .unwrap_or(1);
        Owner {
            pid,
            start,
            ..Owner::this()
        }
    }

    /// An ended writer's temporaries (of any target) and its unheld lock file go; a live
    /// writer's temporary, another host's temporary of a target not held, a held lock, other
    /// programs' files and a link stay. Another host's temporary of a held target goes.
    #[cfg(target_os = "linux")]
    #[test]
    fn only_the_leftovers_of_ended_writers_go() {
        let dir = tempfile::tempdir().unwrap();
        let me = Owner::this();
        let dead = ended();
        let far = Owner {
            host: me.host ^ 0x55,
            ..dead
        };
        let parent = Owner {
            pid: std::os::unix::process::parent_id(),
            start: 0,
            ..me
        };
        let put = |name: String| std::fs::write(dir.path().join(name), "x").unwrap();
        put(format!(".cloud.las.{dead}.aB3dE6.tmp"));
        put(format!(".other.json.{dead}.zz9yY8.tmp"));
        put(format!(".cloud.png.{far}.qQ1wW2.tmp"));
        put(format!(".other.png.{far}.qQ1wW2.tmp"));
        put(format!(".cloud.csv.{me}.mM1nN2.tmp"));
        put(".cloud.las.notours.tmp".into());
        put(".~lock.notes.odt#".into());
        put(".editor.lock".into());
        std::fs::write(dir.path().join(".old.las.lock"), dead.to_string()).unwrap();
        std::fs::write(dir.path().join(".live.las.lock"), parent.to_string()).unwrap();
        let held = std::fs::File::open(dir.path().join(".live.las.lock")).unwrap();
        held.lock().unwrap();
        std::os::unix::fs::symlink(
            dir.path().join("nowhere"),
            dir.path().join(format!(".x.{dead}.lnk001.tmp")),
        )
        .unwrap();
        let targets = [dir.path().join("cloud.las"), dir.path().join("cloud.png")];
        let targets: Vec<&Path> = targets.iter().map(|p| p.as_path()).collect();
        let swept = sweep(&targets, &me);
        let gone: Vec<String> = swept
            .iter()
            .map(|s| s.path.file_name().unwrap().to_string_lossy().into_owned())
            .collect();
        let mut want = vec![
            format!(".cloud.las.{dead}.aB3dE6.tmp"),
            format!(".cloud.png.{far}.qQ1wW2.tmp"),
            ".old.las.lock".to_string(),
            format!(".other.json.{dead}.zz9yY8.tmp"),
        ];
        want.sort();
        assert_eq!(gone, want);
        for name in &want {
            assert!(!names_in(dir.path()).contains(name), "{name}");
        }
        assert_eq!(names_in(dir.path()).len(), 7, "{:?}", names_in(dir.path()));
        drop(held);
    }
}
