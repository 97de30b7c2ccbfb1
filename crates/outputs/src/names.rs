//! Names of the temporary and lock files beside a target, no longer than the target's own
//! name when that is long, so that creating them proves the file system takes the target's.

use std::ffi::{OsStr, OsString};
use std::path::Path;

use crate::owner::{fnv1a, Owner};

/// The longest file name in bytes on the file systems in use (Linux's `NAME_MAX`).
const NAME_MAX: usize = 255;

/// Random characters `tempfile` puts between prefix and suffix.
pub(crate) const RANDOM_CHARS: usize = 6;

/// The target's directory (`.` for a bare name).
pub(crate) fn dir_of(target: &Path) -> &Path {
    match target.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    }
}

/// Suffix of every temporary file.
const SUFFIX: &str = ".tmp";

/// Prefix and suffix of the target's temporary file: `.<name>.<owner>.` + random + `.tmp`
/// (the writer, [`Owner`], so a later run can tell a killed writer's leftovers), the name
/// cut so the whole is no longer than `max(name, its untruncated form)` allows.
pub(crate) fn temp_affixes(target: &Path, owner: &Owner) -> (OsString, &'static str) {
    let mut prefix = temp_stem(target, owner);
    prefix.push(format!(".{owner}."));
    (prefix, SUFFIX)
}

/// The `.<name>` part of the target's temporaries (the name cut as [`temp_affixes`] needs),
/// as [`read_temp`] gives it back.
pub(crate) fn temp_stem(target: &Path, owner: &Owner) -> OsString {
    let name = file_name(target);
    let overhead = 3 + owner.to_string().len() + RANDOM_CHARS + SUFFIX.len();
    let keep = if name.len() + overhead > NAME_MAX {
        name.len().saturating_sub(overhead)
    } else {
        name.len()
    };
    let mut stem = OsString::from(".");
    stem.push(cut(name, keep));
    stem
}

/// A temporary's name read back: the `.<name>` part it was made for (the name possibly cut)
/// and its writer; `None` for any other name.
pub(crate) fn read_temp(file_name: &OsStr) -> Option<(&str, Owner)> {
    let rest = file_name.to_str()?.strip_suffix(SUFFIX)?;
    let (rest, random) = rest.rsplit_once('.')?;
    let (stem, owner) = rest.rsplit_once('.')?;
    if random.len() != RANDOM_CHARS || !stem.starts_with('.') {
        return None;
    }
    Some((stem, Owner::parse(owner)?))
}

/// The target's lock file: `.<name>.lock`, or for a name too long for that, the name cut
/// and a hash of it, no longer than the name.
pub(crate) fn lock_name(target: &Path) -> OsString {
    let name = file_name(target);
    let mut out = OsString::from(".");
    if name.len() + 6 <= NAME_MAX {
        out.push(name);
    } else {
        out.push(cut(name, name.len().saturating_sub(23)));
        out.push(format!("-{:016x}", fnv1a(name.as_encoded_bytes())));
    }
    out.push(".lock");
    out
}

fn file_name(target: &Path) -> &OsStr {
    target.file_name().unwrap_or(OsStr::new("output"))
}

/// The first `n` bytes of `name`, shortened to a character boundary where the name is UTF-8.
fn cut(name: &OsStr, n: usize) -> OsString {
    match name.to_str() {
        Some(s) => {
            let mut n = n.min(s.len());
            while !s.is_char_boundary(n) {
                n -= 1;
            }
            OsString::from(&s[..n])
        }
        None => {
            let lossy = name.to_string_lossy();
            cut(OsStr::new(lossy.as_ref()), n)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Short names keep their whole name; a 250-byte name gets a temporary and a lock name
    /// of at most its own length, so both fit wherever it does.
    #[test]
    fn names_fit_where_the_target_fits() {
        let me = Owner {
            pid: 42,
            start: 7,
            host: 0xab,
        };
        let (p, s) = temp_affixes(Path::new("/x/cloud.las"), &me);
        assert_eq!(
            (p.to_str().unwrap(), s),
            (".cloud.las.42-7-000000ab.", ".tmp")
        );
        let made = format!("{}AbC123{s}", p.to_str().unwrap());
        assert_eq!(read_temp(OsStr::new(&made)), Some((".cloud.las", me)));
        assert_eq!(temp_stem(Path::new("/x/cloud.las"), &me), ".cloud.las");
        assert_eq!(read_temp(OsStr::new(".cloud.las.AbC123.tmp")), None);
        assert_eq!(read_temp(OsStr::new(".cloud.las.lock")), None);
        assert_eq!(lock_name(Path::new("cloud.las")), ".cloud.las.lock");
        let long = "é".repeat(125); // 250 bytes
        let (p, s) = temp_affixes(Path::new(&long), &me);
        assert!(p.len() + RANDOM_CHARS + s.len() <= 250, "{}", p.len());
        let lock = lock_name(Path::new(&long));
        assert!(lock.len() <= 250 && lock.to_str().is_some(), "{lock:?}");
        assert_ne!(lock, lock_name(Path::new(&format!("{}x", "é".repeat(125)))));
    }
}
