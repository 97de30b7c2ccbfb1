//! One module per subcommand; each calls one or two library entry points.

/// Writes a line to standard output. A closed pipe (`lidarfuse eval ... | head`) ends the
/// program quietly with status 0, as command-line tools do, instead of a panic.
pub fn say_line(line: &str) {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    if let Err(e) = writeln!(out, "{line}") {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            std::process::exit(0);
        }
        eprintln!("lidarfuse: error: writing to standard output: {e}");
        std::process::exit(1);
    }
}

/// `println!` through [`say_line`].
macro_rules! say {
    ($($arg:tt)*) => {
        $crate::cmd::say_line(&format!($($arg)*))
    };
}

pub mod config;
pub mod decode;
pub mod demo;
pub mod eval;
pub mod info;
pub mod process;
pub mod simulate;
pub mod trajectory;
