//! `lidarfuse replay`: a capture's packets over UDP at their recorded pace
//! (vlp16::live::replay).

use lidarfuse::vlp16::live::{replay, ReplayOptions};

use crate::args::ReplayArgs;

/// Runs `lidarfuse replay`.
pub fn run(a: &ReplayArgs) -> anyhow::Result<()> {
    if a.speed < 0.0 {
        anyhow::bail!(
            "--speed {} must be 0 (as fast as possible) or more",
            a.speed
        );
    }
    let opts = ReplayOptions {
        to: a.to,
        position_to: a
            .position_to
            .unwrap_or_else(|| std::net::SocketAddr::new(a.to.ip(), 8308)),
        capture_ports: (a.data_port, a.position_port),
        speed: a.speed,
        lidar_topic: a.lidar_topic.clone(),
        drop_every: a.drop_every,
    };
    let stats = replay(&a.capture, &opts)?;
    crate::cmd::say_line(&serde_json::to_string(&stats)?);
    Ok(())
}
