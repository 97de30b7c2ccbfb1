//! Names the build in `lidarfuse --version`: the package version, the git commit it was built
//! from (`-modified` when tracked files differ from it; `unknown` outside lidarfuse's own git
//! checkout, as from a packaged crate) and the cargo features enabled.

use std::process::Command;

fn git(args: &[&str]) -> Option<String> {
    let out = Command::new("git").args(args).output().ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).trim().to_string())
}

/// Whether the git checkout around the build is lidarfuse's own (not a repository that
/// vendors the crate): its top level holds this very crate at `crates/cli`.
fn own_checkout() -> bool {
    let (Some(top), Ok(here)) = (
        git(&["rev-parse", "--show-toplevel"]),
        std::env::var("CARGO_MANIFEST_DIR"),
    ) else {
        return false;
    };
    let ours = std::path::Path::new(&top).join("crates/cli");
    match (
        ours.canonicalize(),
        std::path::Path::new(&here).canonicalize(),
    ) {
        (Ok(a), Ok(b)) => a == b,
        _ => false,
    }
}

fn main() {
    let head = if own_checkout() {
        git(&["rev-parse", "--short=12", "HEAD"])
    } else {
        None
    };
    let commit = match head {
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
