//! `lidarfuse merge`: several clouds of one site into one file.

use crate::args::MergeArgs;

/// Runs `lidarfuse merge`.
pub fn run(a: &MergeArgs) -> anyhow::Result<()> {
    let name = a
        .output
        .file_name()
        .and_then(|n| n.to_str())
        .unwrap_or_default()
        .to_ascii_lowercase();
    if !(name.ends_with(".las") || name.ends_with(".laz")) {
        anyhow::bail!(
            "{}: the merged cloud must end in .las, .laz or .copc.laz",
            a.output.display()
        );
    }
    let m = lidarfuse::fusion::cloud::merge(&a.inputs, &a.output)?;
    if a.json {
        say!("{}", serde_json::to_string_pretty(&m)?);
        return Ok(());
    }
    for d in &m.drives {
        say!(
            "point source {:>3}: {} points of {}",
            d.point_source_id,
            d.points,
            d.path
        );
    }
    say!(
        "wrote {}: {} points of {} clouds ({}), x {:.3}..{:.3} m, y {:.3}..{:.3} m, z {:.3}..{:.3} m",
        a.output.display(),
        m.points,
        m.drives.len(),
        m.crs,
        m.min_m[0],
        m.max_m[0],
        m.min_m[1],
        m.max_m[1],
        m.min_m[2],
        m.max_m[2]
    );
    Ok(())
}
