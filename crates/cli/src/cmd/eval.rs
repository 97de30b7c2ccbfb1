//! `lidarfuse eval`: a cloud's distance to the scene it was made from.

use anyhow::Context;
use lidarfuse::sim::{self, Scene, SceneFile};

use crate::args::EvalArgs;

/// Runs `lidarfuse eval`.
pub fn run(a: &EvalArgs) -> anyhow::Result<()> {
    let text = std::fs::read_to_string(&a.scene)
        .with_context(|| format!("reading {}", a.scene.display()))?;
    let file: SceneFile = serde_json::from_str(&text)
        .with_context(|| format!("{}: not a scene file", a.scene.display()))?;
    let scene = Scene::new(file)?;
    let score = sim::eval::score_las(&a.cloud, &scene)?;
    if a.json {
        println!("{}", serde_json::to_string_pretty(&score)?);
        return Ok(());
    }
    println!("{}: {} points", a.cloud.display(), score.points);
    println!(
        "distance to the nearest surface: RMSE {:.4} m, median {:.4} m, p95 {:.4} m; {:.1} % within 5 cm, {:.1} % within 10 cm",
        score.rmse_m,
        score.median_m,
        score.p95_m,
        100.0 * score.within_5cm,
        100.0 * score.within_10cm
    );
    println!(
        "{:<20} {:>10} {:>10} {:>9}",
        "primitive", "points", "RMSE m", "coverage"
    );
    for p in &score.primitives {
        println!(
            "{:<20} {:>10} {:>10.4} {:>8.1}%",
            p.name,
            p.points,
            p.rmse_m,
            100.0 * p.coverage
        );
    }
    Ok(())
}
