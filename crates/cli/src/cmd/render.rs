//! `lidarfuse render`: a LAS/LAZ cloud drawn as a PNG.

use lidarfuse::fusion::cloud::{render_file, Colour, View};

use crate::args::RenderArgs;

/// Runs `lidarfuse render`.
pub fn run(a: &RenderArgs) -> anyhow::Result<()> {
    if !a
        .output
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("png"))
    {
        anyhow::bail!("{}: the picture must end in .png", a.output.display());
    }
    let mut tx = lidarfuse::output::Transaction::begin(&[&a.output], &[&a.cloud])?;
    let view = if a.view == "side" {
        View::Side
    } else {
        View::Top
    };
    let colour = match a.colour.as_str() {
        "intensity" => Colour::Intensity,
        "time" => Colour::Time,
        "class" => Colour::Class,
        _ => Colour::Height,
    };
    let (picture, caption) = render_file(&a.cloud, view, colour)?;
    lidarfuse::output::fill(&mut tx, &a.output, |w| {
        Ok(picture.write_png(w, &[], (!a.bare).then_some(&caption))?)
    })?;
    tx.commit()?;
    let (w, h) = picture.size();
    say!("wrote {w} x {h} pixels to {}", a.output.display());
    Ok(())
}
