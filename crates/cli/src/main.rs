//! The `lidarfuse` command: parses flags, runs one subcommand, maps errors to exit codes
//! (0 success, 1 a fatal problem with the input or output, 2 bad usage).

mod args;
mod cmd;
mod progress;

use clap::Parser;

fn main() {
    let cli = args::Cli::parse();
    // A run stopped by Ctrl-C, a kill or a closed terminal leaves no temporary file behind;
    // `record` instead closes its file at Ctrl-C (cmd::record).
    if !matches!(cli.command, args::Command::Record(_)) {
        if let Err(e) = lidarfuse::outputs::remove_temporaries_on_signals() {
            eprintln!("lidarfuse: warning: cannot watch for signals ({e}); a stopped run may leave temporary files");
        }
    }
    lidarfuse::outputs::on_swept(tell_swept);
    let result = match cli.command {
        args::Command::Info(a) => cmd::info::run(&a),
        args::Command::Decode(a) => cmd::decode::run(&a),
        args::Command::Trajectory(a) => cmd::trajectory::run(&a),
        args::Command::Simulate(a) => cmd::simulate::run(&a),
        args::Command::Process(a) => cmd::process::run(&a),
        args::Command::Eval(a) => cmd::eval::run(&a),
        args::Command::Render(a) => cmd::render::run(&a),
        args::Command::Config(a) => cmd::config::run(&a),
        args::Command::Demo(a) => cmd::demo::run(&a),
        args::Command::Record(a) => cmd::record::run(&a),
        args::Command::Replay(a) => cmd::replay::run(&a),
        args::Command::Summary(a) => cmd::summary::run(&a),
        args::Command::Compare(a) => cmd::compare::run(&a),
        args::Command::Merge(a) => cmd::merge::run(&a),
    };
    if let Err(e) = result {
        eprintln!("lidarfuse: error: {}", one_line(&e));
        std::process::exit(1);
    }
}

/// Says on stderr which leftovers of killed runs a transaction removed: one line per run
/// and directory, with up to three of the names.
fn tell_swept(swept: &[lidarfuse::outputs::Swept]) {
    let key =
        |s: &lidarfuse::outputs::Swept| (s.path.parent().map(|d| d.to_path_buf()), s.owner.pid);
    let mut keys: Vec<_> = swept.iter().map(key).collect();
    keys.sort();
    keys.dedup();
    for (dir, pid) in keys {
        let names: Vec<String> = swept
            .iter()
            .filter(|s| key(s) == (dir.clone(), pid))
            .filter_map(|s| Some(s.path.file_name()?.to_string_lossy().into_owned()))
            .collect();
        let more = match names.len() {
            0..=3 => String::new(),
            n => format!(" and {} more", n - 3),
        };
        let dir = dir.map_or(String::new(), |d| format!(" in {}", d.display()));
        eprintln!(
            "lidarfuse: removed {} file(s){dir} left by an earlier run (pid {pid}) that was stopped without cleaning up: {}{more}",
            names.len(),
            names[..names.len().min(3)].join(", ")
        );
    }
}

/// The error and its causes on one line, each cause once: the library errors already carry
/// their source's text ("x.pcap: No such file or directory"), which `{:#}` printed twice.
fn one_line(e: &anyhow::Error) -> String {
    let mut line = e.to_string();
    for cause in e.chain().skip(1) {
        let text = cause.to_string();
        if !line.contains(&text) {
            line.push_str(": ");
            line.push_str(&text);
        }
    }
    line
}
