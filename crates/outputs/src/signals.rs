//! The files a run must not leave behind (temporaries and lock files), kept in one process-wide
//! list, and a thread that removes them when SIGINT, SIGTERM or SIGHUP arrives, then lets the
//! signal end the process as it would have.

use std::path::{Path, PathBuf};
use std::sync::{Mutex, MutexGuard};

/// The temporaries and lock files live in this process.
static LIVE: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

/// The list, locked. A commit holds it across its renames, so a signal waits until the whole
/// set is in place (or none is) before it removes what is left and ends the process.
pub(crate) fn live() -> MutexGuard<'static, Vec<PathBuf>> {
    LIVE.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// Adds a file to remove if the process is stopped by a signal.
pub(crate) fn register(list: &mut Vec<PathBuf>, path: &Path) {
    list.push(path.to_path_buf());
}

/// Forgets a file (committed, or removed by its owner).
pub(crate) fn forget(list: &mut Vec<PathBuf>, path: &Path) {
    if let Some(i) = list.iter().rposition(|p| p == path) {
        list.swap_remove(i);
    }
}

/// Installs, once per process, a thread that on SIGINT, SIGTERM or SIGHUP removes every live
/// temporary and lock file of every [`crate::Transaction`], then ends the process by that
/// signal's default action (so a shell sees the signal). Without it a signal ends the process
/// at once and leaves the temporaries.
///
/// ```
/// lidarfuse_outputs::remove_temporaries_on_signals().unwrap();
/// lidarfuse_outputs::remove_temporaries_on_signals().unwrap(); // a second call does nothing
/// ```
pub fn remove_temporaries_on_signals() -> std::io::Result<()> {
    #[cfg(unix)]
    {
        use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};
        static INSTALLED: Mutex<bool> = Mutex::new(false);
        let mut installed = INSTALLED.lock().unwrap_or_else(|p| p.into_inner());
        if *installed {
            return Ok(());
        }
        let mut signals = signal_hook::iterator::Signals::new([SIGINT, SIGTERM, SIGHUP])?;
        std::thread::Builder::new()
            .name("outputs-signals".into())
            .spawn(move || {
                if let Some(signal) = signals.forever().next() {
                    let list = live();
                    for path in list.iter() {
                        let _ = std::fs::remove_file(path);
                    }
                    let _ = signal_hook::low_level::emulate_default_handler(signal);
                    std::process::exit(128 + signal);
                }
            })?;
        *installed = true;
    }
    Ok(())
}
