//! `lidarfuse compare`: how far two clouds of one place are apart where they overlap.

use lidarfuse::fusion::cloud as compare;

use crate::args::CompareArgs;

/// Runs `lidarfuse compare`.
pub fn run(a: &CompareArgs) -> anyhow::Result<()> {
    if let Some(out) = &a.output {
        if !out
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("png"))
        {
            anyhow::bail!("{}: the map must end in .png", out.display());
        }
    }
    let c = compare::compare(&a.first, &a.second)?;
    if let Some(out) = &a.output {
        let mut tx = lidarfuse::output::Transaction::begin(&[out], &[&a.first, &a.second])?;
        let caption = lidarfuse::fusion::cloud::Caption {
            crs: format!(
                "{} against {}",
                a.first.file_name().unwrap_or_default().to_string_lossy(),
                a.second.file_name().unwrap_or_default().to_string_lossy()
            ),
            time: String::new(),
        };
        lidarfuse::output::fill(&mut tx, out, |w| {
            Ok(compare::write_offset_map(w, &c, &caption)?)
        })?;
        tx.commit()?;
    }
    if a.json {
        say!("{}", serde_json::to_string_pretty(&c)?);
        return Ok(());
    }
    let mm = |v: Option<f64>| v.map_or("-".to_owned(), |v| format!("{:+.1} mm", v * 1000.0));
    say!(
        "points: {} in {}, {} in {}; {} planes of the second, {} points of the first measured",
        c.points[0],
        a.first.display(),
        c.points[1],
        a.second.display(),
        c.planes,
        c.measured
    );
    for (name, o) in [
        ("vertical (on ground)", &c.vertical),
        ("horizontal (on walls)", &c.horizontal),
        ("all surfaces", &c.all),
    ] {
        say!(
            "{name}: median {} (spread {} MAD) over {} points",
            mm(o.median_m),
            mm(o.mad_m).trim_start_matches('+'),
            o.points
        );
    }
    if c.measured == 0 {
        say!("the clouds do not overlap (no point of the first near a plane of the second)");
    }
    if let Some(out) = &a.output {
        say!(
            "wrote the map of {} areas to {}",
            c.areas.len(),
            out.display()
        );
    }
    Ok(())
}
