//! What a long command shows while it runs: one line on standard error for a person watching
//! (never with `-q`, never into a file or a pipe), cleared when the work is done.

use std::io::IsTerminal;
use std::time::Duration;

use indicatif::{ProgressBar, ProgressStyle};

use crate::args::Verbosity;

/// Whether a person watches standard error and did not ask for quiet.
pub fn shown(say: Verbosity) -> bool {
    !say.quiet && std::io::stderr().is_terminal()
}

/// A bar of `len` steps with a message and the time left, when `show`.
pub fn bar(show: bool, len: u64) -> Option<ProgressBar> {
    show.then(|| {
        let b = ProgressBar::new(len);
        let style = ProgressStyle::with_template("{bar:40} {percent:>3}%  {msg}  ETA {eta}")
            .unwrap_or_else(|_| ProgressStyle::default_bar());
        b.set_style(style);
        b
    })
}

/// A spinner for work whose length is not known ahead: what is being done, and for how
/// long, when `show`.
pub fn spinner(show: bool, what: &str) -> Option<ProgressBar> {
    show.then(|| {
        let b = ProgressBar::new_spinner();
        let style = ProgressStyle::with_template("{spinner} {msg}  {elapsed}")
            .unwrap_or_else(|_| ProgressStyle::default_spinner());
        b.set_style(style);
        b.set_message(what.to_string());
        b.enable_steady_tick(Duration::from_millis(120));
        b
    })
}
