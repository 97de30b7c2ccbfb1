//! Names the build in `lidarfuse --version`: the package version, the git commit it was built
//! from (`-modified` when tracked files differ from it; `unknown` outside a git checkout, as
//! from a packaged crate) and the cargo features enabled.

use std::process::Command;

fn git(args: &[&str]) -> Option<String> {
    let out = Command::new("git").args(args).output().ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).trim().to_string())
}

fn main() {
    let commit = match git(&["rev-parse", "--short=12", "HEAD"]) {
        Some(c) => {
            let modified = git(&["status", "--porcelain", "--untracked-files=no"])
                .is_some_and(|s| !s.is_empty());
            format!("{c}{}", if modified { "-modified" } else { "" })
        }
        None => "unknown".into(),
    };
    let features: Vec<&str> = [("proj", "CARGO_FEATURE_PROJ")]
        .iter()
        .filter(|(_, var)| std::env::var_os(var).is_some())
        .map(|(name, _)| *name)
        .collect();
    let features = if features.is_empty() {
        "none".to_string()
    } else {
        features.join(", ")
    };
    println!(
        "cargo:rustc-env=LIDARFUSE_VERSION={} (commit {commit}, features: {features})",
        std::env::var("CARGO_PKG_VERSION").unwrap_or_default()
    );
    // A new commit, a checkout or staged changes name another build.
    if let Some(dir) = git(&["rev-parse", "--git-dir"]) {
        for f in ["HEAD", "index", "refs"] {
            println!("cargo:rerun-if-changed={dir}/{f}");
        }
    }
    println!("cargo:rerun-if-changed=build.rs");
}
