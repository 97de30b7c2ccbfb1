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

/// Largest config, scene, path or trajectory file read whole, bytes: far above any real one
/// (a 300 s drive's trajectory CSV is 3 MB), small enough that `/dev/zero` given by mistake
/// is an error at once instead of a process growing to gigabytes.
pub const TEXT_LIMIT_BYTES: u64 = 64 << 20;

/// Reads a text input whole, refusing one beyond [`TEXT_LIMIT_BYTES`].
pub fn read_text(path: &std::path::Path) -> anyhow::Result<String> {
    use std::io::Read;
    let mut text = String::new();
    std::fs::File::open(path)
        .and_then(|f| f.take(TEXT_LIMIT_BYTES + 1).read_to_string(&mut text))
        .map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?;
    if text.len() as u64 > TEXT_LIMIT_BYTES {
        anyhow::bail!(
            "{}: larger than {} MB; not a file of this kind",
            path.display(),
            TEXT_LIMIT_BYTES >> 20
        );
    }
    Ok(text)
}

/// `println!` through [`say_line`].
macro_rules! say {
    ($($arg:tt)*) => {
        $crate::cmd::say_line(&format!($($arg)*))
    };
}

pub mod compare;
pub mod config;
pub mod decode;
pub mod demo;
pub mod eval;
pub mod info;
pub mod merge;
pub mod process;
pub mod record;
pub mod render;
pub mod replay;
pub mod simulate;
pub mod summary;
pub mod trajectory;
