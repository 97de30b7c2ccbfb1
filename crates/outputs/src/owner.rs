//! Who writes a temporary or holds a lock: the process id, its start time and a tag of the
//! host and process-id namespace it runs in. Written into every temporary's name and every
//! lock file, so that a later run can tell the leftovers of a writer that was killed
//! (SIGKILL leaves no chance to clean up) from the files of one still running.

use std::fmt;

/// The writer of a file: enough to tell, on the same host, whether it still runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Owner {
    /// Process id.
    pub pid: u32,
    /// Start time, clock ticks after boot (`/proc/PID/stat`'s 22nd field); 0 where unknown.
    pub start: u64,
    /// Host and process-id namespace: a hash of the kernel's boot id and the namespace's
    /// inode, so that a process id is only judged where it means the same process; 0 where
    /// unknown.
    pub host: u32,
}

impl Owner {
    /// This process (read once).
    pub fn this() -> Owner {
        static THIS: std::sync::OnceLock<Owner> = std::sync::OnceLock::new();
        *THIS.get_or_init(|| {
            let pid = std::process::id();
            Owner {
                pid,
                start: start_ticks(pid).unwrap_or(0),
                host: host_tag(),
            }
        })
    }

    /// Whether the writer is known to be running: of this host, with its id and start time.
    pub fn runs_here(&self) -> bool {
        self.host != 0 && self.host == Owner::this().host && !self.ended()
    }

    /// Whether the writer is known to have ended: of this host, and no process with its id
    /// and start time runs. A writer of another host (a container, a machine sharing the
    /// disk) or of unknown host is never judged ended.
    pub fn ended(&self) -> bool {
        let here = Owner::this();
        if self.host == 0 || self.host != here.host || *self == here {
            return false;
        }
        // A known host means `/proc` is there to read: no entry, no process.
        match start_ticks(self.pid) {
            Some(start) => self.start != 0 && start != self.start,
            None => true,
        }
    }

    /// Reads the form [`Owner`]'s `Display` writes, `PID-START-HOST` (host in hex).
    pub fn parse(text: &str) -> Option<Owner> {
        let mut parts = text.split('-');
        let pid = parts.next()?.parse().ok()?;
        let start = parts.next()?.parse().ok()?;
        let host = u32::from_str_radix(parts.next()?, 16).ok()?;
        if parts.next().is_some() {
            return None;
        }
        Some(Owner { pid, start, host })
    }
}

impl fmt::Display for Owner {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}-{}-{:08x}", self.pid, self.start, self.host)
    }
}

/// A process's start time, clock ticks after boot, or `None` if it does not run (or there
/// is no `/proc`).
fn start_ticks(pid: u32) -> Option<u64> {
    let stat = std::fs::read_to_string(format!("/proc/{pid}/stat")).ok()?;
    // The command name (field 2) is in parentheses and may hold spaces: count after it.
    let rest = &stat[stat.rfind(')')? + 1..];
    rest.split_whitespace().nth(19)?.parse().ok()
}

/// The host tag of this process ([`Owner::host`]); 0 without `/proc`.
fn host_tag() -> u32 {
    let boot = std::fs::read_to_string("/proc/sys/kernel/random/boot_id");
    let ns = std::fs::read_link("/proc/self/ns/pid");
    match (boot, ns) {
        (Ok(boot), Ok(ns)) => {
            let mut bytes = boot.trim().as_bytes().to_vec();
            bytes.extend_from_slice(ns.as_os_str().as_encoded_bytes());
            let h = fnv1a(&bytes);
            // Folded to 32 bits, never 0 (the "unknown" tag).
            ((h >> 32) as u32 ^ h as u32).max(1)
        }
        _ => 0,
    }
}

/// FNV-1a, 64 bits: a hash that is the same in every build, for lock names and host tags.
pub(crate) fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// This process is not ended; a child that has exited is, once reaped; another host's
    /// or an unknown host's writer never is; the written form reads back.
    #[test]
    fn ended_writers_are_told_from_live_ones() {
        let me = Owner::this();
        assert!(!me.ended());
        assert_eq!(Owner::parse(&me.to_string()), Some(me));
        let mut child = std::process::Command::new("true").spawn().unwrap();
        let pid = child.id();
        let start = start_ticks(pid);
        child.wait().unwrap();
        let gone = Owner {
            pid,
            start: start.unwrap_or(1),
            host: me.host,
        };
        if me.host != 0 {
            assert!(gone.ended(), "{gone}");
            let reused = Owner {
                start: me.start + 1,
                ..me
            };
            assert!(
                reused.ended(),
                "a pid of this process with another start time"
            );
        }
        assert!(!Owner {
            host: me.host ^ 1,
            ..gone
        }
        .ended());
        assert!(!Owner { host: 0, ..gone }.ended());
        assert_eq!(Owner::parse("12-34"), None);
        assert_eq!(Owner::parse("12-34-ab-1"), None);
    }
}
