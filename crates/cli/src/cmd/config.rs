//! `lidarfuse config init`: the default pipeline config with every key documented.

use lidarfuse::fusion::PipelineConfig;
use std::io::Write;

use crate::args::{ConfigAction, ConfigArgs};

/// Runs `lidarfuse config`.
pub fn run(a: &ConfigArgs) -> anyhow::Result<()> {
    let ConfigAction::Init { output } = &a.action;
    let text = PipelineConfig::commented_default();
    match output {
        Some(path) => {
            lidarfuse::output::write_one(path, &[], |w| Ok(w.write_all(text.as_bytes())?))?;
            eprintln!("wrote {}", path.display());
        }
        None => say!("{}", text.trim_end()),
    }
    Ok(())
}
