//! One simulation run: the drive's capture, GNSS logs and truth written into a directory that
//! `lidarfuse trajectory`, `process` and `eval` take as they are.

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path as FsPath, PathBuf};

use gnss::EnuFrame;
use nalgebra::{Rotation3, Vector3};
use serde::{Deserialize, Serialize};
use timebase::{GpsTime, UtcTime};

use crate::capture::{write_bag, write_capture, CaptureFormat, CaptureOptions, CaptureSummary};
use crate::lidar::{Lidar, LidarOptions};
use crate::logs::{self, PhoneOptions, RtkOptions};
use crate::mount::Mount;
use crate::path::{Path, PathFile};
use crate::scene::{Scene, SceneFile};
use crate::{Error, Result};

/// Everything a run needs besides the scene and the drive. Every field has a default.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SimConfig {
    /// Seed of every random draw.
    pub seed: u64,
    /// UTC instant the drive starts, nanoseconds since the UNIX epoch.
    pub start: UtcTime,
    /// Sensor placement.
    pub mount: Mount,
    /// The LiDAR.
    pub lidar: LidarOptions,
    /// The capture file.
    pub capture: CaptureOptions,
    /// The RTK receiver.
    pub rtk: RtkOptions,
    /// The phone.
    pub phone: PhoneOptions,
    /// UTC offset of the Stonex CSV's local time, seconds east (olp's files were local time).
    pub stonex_utc_offset_s: i64,
    /// Samples per second of the truth trajectory.
    pub truth_rate_hz: f64,
}

impl Default for SimConfig {
    /// Seed 1; 2019-10-14 18:40:00 UTC (the thesis's measurement day); the thesis cart; a
    /// VLP-16 at 600 rpm with 1 cm range noise; pcap with the laptop 0.37 s fast; RTK with a
    /// float segment and a dropout; a phone; truth at 200 Hz.
    fn default() -> Self {
        SimConfig {
            seed: 1,
            start: UtcTime::from_unix_seconds(1_571_078_400),
            mount: Mount::default(),
            lidar: LidarOptions::default(),
            capture: CaptureOptions {
                host_offset_s: 0.37,
                ..Default::default()
            },
            rtk: RtkOptions::default(),
            phone: PhoneOptions::default(),
            stonex_utc_offset_s: 0,
            truth_rate_hz: 200.0,
        }
    }
}

/// What a run wrote.
#[derive(Clone, Debug, Serialize)]
pub struct SimReport {
    /// Files written, in the directory.
    pub files: Vec<PathBuf>,
    /// Seconds of drive.
    pub duration_s: f64,
    /// The capture's packets.
    pub capture: CaptureSummary,
    /// RTK fixes written (per format).
    pub rtk_fixes: usize,
    /// Phone fixes written.
    pub phone_fixes: usize,
}

/// Names of the files in a run's directory.
pub mod names {
    /// The scene as used.
    pub const SCENE: &str = "scene.json";
    /// The drive as used.
    pub const PATH: &str = "path.json";
    /// Configuration and report.
    pub const SIMULATION: &str = "simulation.json";
    /// The LiDAR origin's true trajectory.
    pub const TRUTH: &str = "truth.csv";
    /// RTK receiver as NMEA.
    pub const RTK_NMEA: &str = "rtk.nmea";
    /// RTK receiver as olp's Stonex CSV.
    pub const RTK_STONEX: &str = "rtk-stonex.csv";
    /// RTK receiver as an RTKLIB solution.
    pub const RTK_POS: &str = "rtk.pos";
    /// Phone as GPS Logger CSV.
    pub const PHONE: &str = "phone.csv";
}

/// Heading, pitch, roll (radians) of a rotation in the vehicle convention
/// (`Rz(-heading) Rx(pitch) Ry(roll)`).
pub fn attitude(r: &Rotation3<f64>) -> (f64, f64, f64) {
    let f = r * Vector3::y();
    let heading = f.x.atan2(f.y);
    let pitch = f.z.clamp(-1.0, 1.0).asin();
    let rest = Rotation3::from_axis_angle(&Vector3::x_axis(), -pitch)
        * Rotation3::from_axis_angle(&Vector3::z_axis(), heading)
        * r;
    let m = rest.matrix();
    (heading, pitch, m[(0, 2)].atan2(m[(0, 0)]))
}

/// Runs the simulation into `dir` (created if missing). `progress` is told the share of the
/// capture written (0 to 1), most of the run's time.
///
/// ```
/// let dir = std::env::temp_dir().join("sim-doc-example");
/// let path = lidarfuse_sim::PathFile { duration_s: Some(1.0), ..lidarfuse_sim::default_path() };
/// let report = lidarfuse_sim::simulate(lidarfuse_sim::default_scene(), path, &lidarfuse_sim::SimConfig::default(), &dir, &|_| {}).unwrap();
/// assert_eq!(report.capture.data_packets, 753); // 1 s at 1.327 ms a packet
/// assert!(dir.join("capture.pcap").exists() && dir.join("truth.csv").exists());
/// ```
pub fn simulate(
    scene_file: SceneFile,
    path_file: PathFile,
    cfg: &SimConfig,
    dir: &FsPath,
    progress: &dyn Fn(f64),
) -> Result<SimReport> {
    let io = |e: std::io::Error| Error::File {
        path: dir.to_path_buf(),
        message: e.to_string(),
    };
    std::fs::create_dir_all(dir).map_err(io)?;
    let scene = Scene::new(scene_file)?;
    let path = Path::new(path_file)?;
    let frame = EnuFrame::new(scene.file.origin);
    let lidar = Lidar::new(&scene, &path, &cfg.mount, cfg.lidar, cfg.seed);
    let capture_name = match cfg.capture.format {
        CaptureFormat::Pcap => "capture.pcap",
        CaptureFormat::Pcapng => "capture.pcapng",
        CaptureFormat::Mcap => "capture.mcap",
    };
    // Every file of the run is staged and the set is committed at the end: an error or a
    // signal leaves the directory as it was.
    let targets: Vec<PathBuf> = [
        names::SCENE,
        names::PATH,
        capture_name,
        names::RTK_NMEA,
        names::RTK_STONEX,
        names::RTK_POS,
        names::PHONE,
        names::TRUTH,
        names::SIMULATION,
    ]
    .iter()
    .map(|n| dir.join(n))
    .collect();
    let mut tx = outputs::Transaction::begin(
        &targets.iter().map(PathBuf::as_path).collect::<Vec<_>>(),
        &[],
    )?;
    let mut files = Vec::new();
    let mut put = |name: &str,
                   fill: &mut dyn FnMut(&mut BufWriter<File>) -> std::io::Result<()>|
     -> Result<()> {
        let path = dir.join(name);
        tx.fill(&path, |w| {
            fill(w).map_err(|e| Error::File {
                path: path.clone(),
                message: e.to_string(),
            })
        })?;
        files.push(PathBuf::from(name));
        Ok(())
    };

    put(names::SCENE, &mut |w| {
        w.write_all(pretty(&scene.file).as_bytes())
    })?;
    put(names::PATH, &mut |w| {
        w.write_all(pretty(&path.file).as_bytes())
    })?;

    let antenna = |t_s: f64| {
        let pose = path.pose(&scene, t_s);
        let p = pose.position_m + pose.rotation * cfg.mount.antenna();
        let g = frame.to_geodetic([p.x, p.y, p.z]);
        (
            g.lat_deg,
            g.lon_deg,
            pose.speed_mps,
            pose.heading_rad.to_degrees(),
        )
    };
    let rtk = logs::rtk_fixes(&scene, &path, &cfg.mount, cfg.start, &cfg.rtk, cfg.seed);
    let mut summary = CaptureSummary::default();
    put(capture_name, &mut |w| {
        summary = match cfg.capture.format {
            CaptureFormat::Mcap => {
                let gnss = logs::bag_messages(&rtk);
                write_bag(
                    w,
                    &lidar,
                    cfg.start,
                    &cfg.capture,
                    &gnss,
                    cfg.seed,
                    progress,
                )?
            }
            _ => write_capture(
                w,
                &lidar,
                cfg.start,
                &cfg.capture,
                &antenna,
                cfg.seed,
                progress,
            )?,
        };
        Ok(())
    })?;

    let phone = logs::phone_fixes(&scene, &path, &cfg.mount, cfg.start, &cfg.phone, cfg.seed);
    put(names::RTK_NMEA, &mut |w| logs::write_nmea(w, &rtk))?;
    put(names::RTK_STONEX, &mut |w| {
        logs::write_stonex_csv(w, &rtk, cfg.stonex_utc_offset_s)
    })?;
    put(names::RTK_POS, &mut |w| logs::write_rtklib_pos(w, &rtk))?;
    put(names::PHONE, &mut |w| logs::write_gps_logger_csv(w, &phone))?;

    put(names::TRUTH, &mut |w| {
        write_truth(w, &scene, &path, cfg, &frame)
    })?;

    let report = SimReport {
        files: Vec::new(),
        duration_s: path.duration_s(),
        capture: summary,
        rtk_fixes: rtk.len(),
        phone_fixes: phone.len(),
    };
    let record = serde_json::json!({ "config": cfg, "report": report });
    put(names::SIMULATION, &mut |w| {
        w.write_all(pretty(&record).as_bytes())
    })?;
    tx.commit()?;
    Ok(SimReport { files, ..report })
}

/// The LiDAR origin's true trajectory: time (drive seconds, UTC, GPS seconds), ENU and WGS84
/// position, the sensor's heading, pitch and roll (degrees), speed.
fn write_truth(
    w: &mut impl Write,
    scene: &Scene,
    path: &Path,
    cfg: &SimConfig,
    frame: &EnuFrame,
) -> std::io::Result<()> {
    writeln!(w, "time_s,utc,gps_time_s,e_m,n_m,u_m,lat_deg,lon_deg,h_m,heading_deg,pitch_deg,roll_deg,speed_mps")?;
    let step = 1.0 / cfg.truth_rate_hz.max(1e-3);
    let n = (path.duration_s() / step).floor() as usize;
    let boresight = cfg.mount.sensor_rotation();
    for i in 0..=n {
        let t = i as f64 * step;
        let pose = path.pose(scene, t);
        let o = pose.position_m + pose.rotation * cfg.mount.lidar();
        let (h, p, r) = attitude(&(pose.rotation * boresight));
        let g = frame.to_geodetic([o.x, o.y, o.z]);
        let utc = cfg.start.add_nanos((t * 1e9).round() as i64);
        let gps = GpsTime::from_utc(utc).as_nanos();
        writeln!(
            w,
            "{t:.6},{utc},{}.{:09},{:.6},{:.6},{:.6},{:.10},{:.10},{:.6},{:.6},{:.6},{:.6},{:.4}",
            gps.div_euclid(1_000_000_000),
            gps.rem_euclid(1_000_000_000),
            o.x,
            o.y,
            o.z,
            g.lat_deg,
            g.lon_deg,
            g.height_m,
            h.to_degrees().rem_euclid(360.0),
            p.to_degrees(),
            r.to_degrees(),
            pose.speed_mps
        )?;
    }
    Ok(())
}

/// Pretty JSON (these types always serialise).
fn pretty<T: Serialize>(v: &T) -> String {
    serde_json::to_string_pretty(v).unwrap_or_default()
}
