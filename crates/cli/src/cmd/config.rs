//! `lidarfuse config init`: the default pipeline config with every key documented.

use anyhow::Context;
use lidarfuse::fusion::PipelineConfig;
use lidarfuse::output::AtomicFile;

use crate::args::{ConfigAction, ConfigArgs};

/// Runs `lidarfuse config`.
pub fn run(a: &ConfigArgs) -> anyhow::Result<()> {
    let ConfigAction::Init { output } = &a.action;
    let text = PipelineConfig::commented_default();
    match output {
        Some(path) => {
            let err = || format!("writing {}", path.display());
            let mut f = AtomicFile::create(path).with_context(err)?;
            std::io::Write::write_all(f.writer(), text.as_bytes()).with_context(err)?;
            f.commit().with_context(err)?;
            eprintln!("wrote {}", path.display());
        }
        None => say!("{}", text.trim_end()),
    }
    Ok(())
}
