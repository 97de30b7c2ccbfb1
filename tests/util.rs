//! Helpers shared by the test modules.

use std::path::PathBuf;

use lidarfuse::vlp16::{Frame, FrameReader, Options};

/// A file under `../shared/data/real/`.
pub fn real(rel: &str) -> PathBuf {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data/real").join(rel);
    assert!(p.exists(), "test data missing: {} (../shared must sit beside the repository)", p.display());
    p
}

/// Every frame of a capture file.
pub fn frames(path: &std::path::Path, options: &Options) -> Vec<Frame> {
    let mut r = FrameReader::open(path, options).unwrap_or_else(|e| panic!("{e}"));
    let mut v = Vec::new();
    while let Some(f) = r.next_frame().unwrap_or_else(|e| panic!("{e}")) {
        v.push(f);
    }
    v
}

/// A scratch directory for one test, removed and re-created.
pub fn scratch(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}
