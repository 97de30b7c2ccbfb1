//! `lidarfuse record`: a live sensor's traffic to pcapng (vlp16::live::record), each file
//! written under a temporary name and named when it is closed: at the end of --duration, at
//! each --split, or at Ctrl-C.

use std::cell::RefCell;
use std::io::{BufWriter, IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;
use std::sync::Arc;
use std::time::Duration;

use lidarfuse::output::Transaction;
use lidarfuse::vlp16::live::{record, RecordOptions};

use crate::args::RecordArgs;

/// The name of file `n`: the output itself, or `NAME-00n.EXT` when the recording is split.
fn file_name(output: &Path, split: bool, n: u64) -> PathBuf {
    if !split {
        return output.to_path_buf();
    }
    let stem = output
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("capture");
    let ext = output
        .extension()
        .and_then(|s| s.to_str())
        .unwrap_or("pcapng");
    output.with_file_name(format!("{stem}-{n:03}.{ext}"))
}

/// Runs `lidarfuse record`.
pub fn run(a: &RecordArgs) -> anyhow::Result<()> {
    if !a
        .output
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("pcapng"))
    {
        anyhow::bail!(
            "{}: the recording is pcapng; name it .pcapng",
            a.output.display()
        );
    }
    let seconds = |s: Option<f64>, what: &str, scale: f64| -> anyhow::Result<Option<Duration>> {
        match s {
            Some(v) if v <= 0.0 => anyhow::bail!("{what} {v} must be positive"),
            Some(v) => Ok(Some(Duration::from_secs_f64(v * scale))),
            None => Ok(None),
        }
    };
    let opts = RecordOptions {
        bind: a.bind,
        data_port: a.data_port,
        position_port: a.position_port,
        duration: seconds(a.duration, "--duration", 1.0)?,
        split: seconds(a.split, "--split", 60.0)?,
    };
    // Ctrl-C, a kill or a closed terminal stop the loop, which then closes the file.
    let stop = Arc::new(AtomicBool::new(false));
    for signal in [
        signal_hook::consts::SIGINT,
        signal_hook::consts::SIGTERM,
        signal_hook::consts::SIGHUP,
    ] {
        signal_hook::flag::register(signal, stop.clone())?;
    }
    let split = opts.split.is_some();
    let open_tx: RefCell<Option<Transaction>> = RefCell::new(None);
    let written: RefCell<Vec<PathBuf>> = RefCell::new(Vec::new());
    let live = !a.quiet && std::io::stderr().is_terminal();
    let stats = record(
        &opts,
        || {
            if !a.quiet {
                eprintln!(
                    "listening on {} UDP ports {} (data) and {} (position); Ctrl-C stops",
                    a.bind, a.data_port, a.position_port
                );
            }
        },
        |n| {
            let path = file_name(&a.output, split, n);
            let mut tx = Transaction::begin(&[&path], &[]).map_err(std::io::Error::other)?;
            let file = tx.file(&path).map_err(std::io::Error::other)?;
            *open_tx.borrow_mut() = Some(tx);
            Ok(BufWriter::with_capacity(1 << 20, file))
        },
        |n, w| {
            w.into_inner().map_err(|e| e.into_error())?.sync_all()?;
            let tx = open_tx.borrow_mut().take().expect("a file is open");
            tx.commit().map_err(std::io::Error::other)?;
            written.borrow_mut().push(file_name(&a.output, split, n));
            Ok(())
        },
        &stop,
        |s, rate| {
            if live {
                eprint!("\r{}", s.line(rate));
                let _ = std::io::stderr().flush();
            }
        },
    )
    .map_err(|e| anyhow::anyhow!("recording: {e}"))?;
    if live {
        eprintln!();
    }
    if !a.quiet {
        eprintln!(
            "recorded {} data and {} position packets in {:.1} s, {} lost, {} gaps, {} other datagrams",
            stats.data_packets,
            stats.position_packets,
            stats.elapsed_s,
            stats.lost_packets,
            stats.gaps,
            stats.other_datagrams
        );
        for p in written.borrow().iter() {
            eprintln!("  {}", p.display());
        }
    }
    crate::cmd::say_line(&serde_json::to_string(&stats)?);
    Ok(())
}
