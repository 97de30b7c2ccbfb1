//! Command-line flags: what the user typed, validated, with no I/O. Each subcommand's flags
//! convert into the library's options in one place.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand};
use lidarfuse::gnss;
use lidarfuse::timebase::UtcTime;
use lidarfuse::vlp16::{self, clock::TimeAnchor, Model, SensorFrame};

/// Georeferenced point clouds from a Velodyne capture and GNSS logs.
#[derive(Debug, Parser)]
#[command(name = "lidarfuse", version = env!("LIDARFUSE_VERSION"), about, propagate_version = true)]
pub struct Cli {
    /// The subcommand.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Summarise a capture (model, sweeps, points, time, position packets, what was skipped),
    /// or a LAS/LAZ/COPC cloud (header, VLRs, CRS, classes, returns, time, a COPC octree;
    /// counts and bounds checked against the points, COPC points against their nodes).
    #[command(
        after_help = "Examples:\n  lidarfuse info drive.pcap\n  lidarfuse info drive.mcap --json\n  lidarfuse info cloud.copc.laz"
    )]
    Info(InfoArgs),
    /// Decode a capture's points (sensor frame) to CSV, or LAS/LAZ/COPC when the output ends
    /// in .las, .laz or .copc.laz.
    #[command(
        after_help = "Examples:\n  lidarfuse decode drive.pcap -o points.csv --sweeps 100..110\n  lidarfuse decode drive.mcap -o sensor.laz"
    )]
    Decode(DecodeArgs),
    /// Read GNSS logs, filter and smooth them into one trajectory, write it as CSV, GeoJSON,
    /// SBET, or the track's poses as TUM or KITTI.
    #[command(
        after_help = "Examples:\n  lidarfuse trajectory --gnss rtk.nmea --gnss phone.csv --crs EPSG:23700 -o traj.csv\n  lidarfuse trajectory --gnss drive.mcap -o traj.geojson"
    )]
    Trajectory(TrajectoryArgs),
    /// Georeference a capture with GNSS logs into a LAS/LAZ cloud, with its trajectory and a
    /// JSON report beside it.
    #[command(
        after_help = "Examples:\n  lidarfuse process drive.pcap --gnss rtk.nmea -o cloud.laz\n  lidarfuse process drive.pcap --gnss rtk.nmea --gnss phone.csv --crs EPSG:23700+3855 -o cloud.copc.laz\n  lidarfuse process drive.mcap -o cloud.las --config lidarfuse.toml -v"
    )]
    Process(Box<ProcessArgs>),
    /// Write the default pipeline config, every key commented, as a start for `--config`.
    #[command(after_help = "Examples:\n  lidarfuse config init -o lidarfuse.toml")]
    Config(ConfigArgs),
    /// The built-in demo, no input files: simulate a walk, process it, score the cloud and
    /// the trajectory against the truth.
    #[command(
        after_help = "Examples:\n  lidarfuse demo\n  lidarfuse demo --duration 60 -o quick-demo"
    )]
    Demo(DemoArgs),
    /// Simulate a drive: a VLP-16 capture, RTK and phone GNSS logs and the truth, into a
    /// directory the other commands read as it is.
    #[command(
        after_help = "Examples:\n  lidarfuse simulate -o sim-out\n  lidarfuse simulate --scenario street-s-bends --format mcap -o bend"
    )]
    Simulate(SimulateArgs),
    /// Draw a LAS/LAZ cloud (ours or anyone's) as a PNG: from above or the side, coloured by
    /// height, intensity, time or class.
    #[command(
        after_help = "Examples:\n  lidarfuse render cloud.laz -o top.png\n  lidarfuse render cloud.laz -o side.png --view side --colour intensity"
    )]
    Render(RenderArgs),
    /// Score a LAS/LAZ cloud against a simulated scene (distance of each point to the nearest
    /// surface, coverage per primitive) and a trajectory against the simulation's truth.
    #[command(
        after_help = "Examples:\n  lidarfuse eval cloud.laz --scene sim-out/scene.json\n  lidarfuse eval --scene sim-out/scene.json --trajectory cloud.trajectory.csv --truth sim-out/truth.csv"
    )]
    Eval(EvalArgs),
    /// Record a live sensor's UDP traffic (data and position packets) to pcapng, with a live
    /// line of packets/s, lost packets, gaps, PPS and GPRMC state; Ctrl-C closes the file.
    #[command(
        after_help = "Examples:\n  lidarfuse record -o drive.pcapng\n  lidarfuse record -o drive.pcapng --duration 600 --split 5"
    )]
    Record(RecordArgs),
    /// Send a capture's packets over UDP at their recorded pace, as the sensor would (to test
    /// a recorder without a sensor).
    #[command(
        after_help = "Examples:\n  lidarfuse replay drive.pcap\n  lidarfuse replay drive.mcap --to 192.168.1.20:2368 --speed 2"
    )]
    Replay(ReplayArgs),
    /// One row per drive from the reports of many `process` runs (a fleet's day): duration,
    /// points, survey-grade share, spans not survey grade, flagged spans, rejected GNSS
    /// epochs, lost points, seconds per pass; and the totals.
    #[command(after_help = "Examples:
  lidarfuse summary out/*.report.json
  lidarfuse summary out/ -o day.csv
  lidarfuse summary out/ --json")]
    Summary(SummaryArgs),
    /// Whether two clouds of one place agree: each point of the first against the planes of
    /// the second where they overlap; the vertical offset (on ground), the horizontal one (on
    /// walls), a histogram, and a map of the offsets per 10 m area.
    #[command(
        after_help = "Examples:\n  lidarfuse compare monday.laz tuesday.laz\n  lidarfuse compare a.copc.laz b.copc.laz -o offsets.png --json"
    )]
    Compare(CompareArgs),
    /// Several clouds of one site (one CRS) into one LAS, LAZ or COPC file, streamed: every
    /// point as it was, its point source ID the number of its input (1 for the first), the
    /// inputs listed in the header.
    #[command(
        after_help = "Examples:\n  lidarfuse merge monday.copc.laz tuesday.copc.laz -o site.copc.laz\n  lidarfuse merge out/*.laz -o site.laz --json"
    )]
    Merge(MergeArgs),
}

/// `lidarfuse compare`.
#[derive(Debug, Args)]
pub struct CompareArgs {
    /// The cloud measured (LAS, LAZ or COPC).
    pub first: PathBuf,
    /// The cloud it is measured against, of the same CRS.
    pub second: PathBuf,
    /// Also draw the offsets per 10 m area as a PNG map.
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    /// Print the figures as JSON.
    #[arg(long)]
    pub json: bool,
}

/// `lidarfuse merge`.
#[derive(Debug, Args)]
pub struct MergeArgs {
    /// The clouds (LAS, LAZ or COPC that lidarfuse wrote), in the order their point source IDs
    /// count.
    #[arg(required = true, value_name = "CLOUD")]
    pub inputs: Vec<PathBuf>,
    /// The merged cloud: .las, .laz or .copc.laz.
    #[arg(short, long)]
    pub output: PathBuf,
    /// Print what was written as JSON.
    #[arg(long)]
    pub json: bool,
}

/// `lidarfuse summary`.
#[derive(Debug, Args)]
pub struct SummaryArgs {
    /// `<cloud>.report.json` files of `process`, or folders whose `*.report.json` are all read.
    #[arg(required = true, value_name = "REPORT")]
    pub reports: Vec<PathBuf>,
    /// Also write the rows to this file: .csv or .json.
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    /// Print the rows and totals as JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// `lidarfuse record`.
#[derive(Debug, Args)]
pub struct RecordArgs {
    /// The pcapng file; with --split, NAME-000.pcapng, NAME-001.pcapng, ...
    #[arg(short, long)]
    pub output: PathBuf,
    /// UDP port of data packets.
    #[arg(long, default_value_t = 2368)]
    pub data_port: u16,
    /// UDP port of position packets.
    #[arg(long, default_value_t = 8308)]
    pub position_port: u16,
    /// Local IPv4 address to listen on; 0.0.0.0 is every interface.
    #[arg(long, value_name = "IPV4", default_value = "0.0.0.0")]
    pub bind: std::net::Ipv4Addr,
    /// Stop after this many seconds (default: at Ctrl-C).
    #[arg(long, value_name = "SECONDS", value_parser = within(0.001, 604_800.0, "s"))]
    pub duration: Option<f64>,
    /// Start a new file every this many minutes.
    #[arg(long, value_name = "MINUTES", value_parser = within(0.01, 10_080.0, "minutes"))]
    pub split: Option<f64>,
    /// Nothing on standard error (the JSON summary still goes to standard output).
    #[arg(short, long)]
    pub quiet: bool,
}

/// `lidarfuse replay`.
#[derive(Debug, Args)]
pub struct ReplayArgs {
    /// The capture: pcap, pcapng or a ROS recording.
    pub capture: PathBuf,
    /// Where data packets go.
    #[arg(long, value_name = "ADDR:PORT", default_value = "127.0.0.1:2368")]
    pub to: std::net::SocketAddr,
    /// The capture's data port.
    #[arg(long, default_value_t = 2368)]
    pub data_port: u16,
    /// The capture's position port.
    #[arg(long, default_value_t = 8308)]
    pub position_port: u16,
    /// Where position packets go (default: the --to host, port 8308).
    #[arg(long, value_name = "ADDR:PORT")]
    pub position_to: Option<std::net::SocketAddr>,
    /// Times the recorded pace; 0 sends as fast as possible.
    #[arg(long, default_value_t = 1.0, value_parser = within(0.0, 1000.0, "times the recorded pace"))]
    pub speed: f64,
    /// The topic of Velodyne packets in a ROS recording, when it has several.
    #[arg(long, value_name = "TOPIC")]
    pub lidar_topic: Option<String>,
    /// Leave out every N-th data packet (a loss on purpose, to test a recorder).
    #[arg(long, value_name = "N", hide = true)]
    pub drop_every: Option<u64>,
}

/// `lidarfuse render`.
#[derive(Debug, Args)]
pub struct RenderArgs {
    /// The cloud (LAS or LAZ).
    pub cloud: PathBuf,
    /// The picture (PNG).
    #[arg(short, long)]
    pub output: PathBuf,
    /// From where: top or side (from the south).
    #[arg(long, default_value = "top", value_parser = ["top", "side"])]
    pub view: String,
    /// What colours a pixel: height, intensity, time or class.
    #[arg(long, default_value = "height", value_parser = ["height", "intensity", "time", "class"])]
    pub colour: String,
    /// The pixels alone: no caption, north arrow, scale bar or legend (a layer for a GIS,
    /// placed by the PNG's georeference chunk).
    #[arg(long)]
    pub bare: bool,
}

/// `lidarfuse eval`.
#[derive(Debug, Args)]
#[command(group = clap::ArgGroup::new("what").required(true).multiple(true).args(["cloud", "trajectory", "poses"]))]
pub struct EvalArgs {
    /// The cloud (LAS or LAZ with a WKT coordinate system record).
    pub cloud: Option<PathBuf>,
    /// The scene it was made from (`scene.json` of a `lidarfuse simulate` directory).
    #[arg(long, value_name = "JSON")]
    pub scene: PathBuf,
    /// A trajectory to score against the truth: `lidarfuse trajectory` CSV or GeoJSON.
    #[arg(long, value_name = "FILE", requires = "truth")]
    pub trajectory: Option<PathBuf>,
    /// The LiDAR poses to score against the truth (`CLOUD.poses.csv` of `process`, in the CRS
    /// of --trajectory-crs): their position and attitude error, and a point's at 10 m, overall
    /// and per --time-bins.
    #[arg(long, value_name = "CSV", requires = "truth")]
    pub poses: Option<PathBuf>,
    /// The truth (`truth.csv` of the simulation; its `simulation.json` beside it gives the
    /// lever arm).
    #[arg(long, value_name = "CSV")]
    pub truth: Option<PathBuf>,
    /// CRS of a CSV trajectory's x/y/z: EPSG:N, utm (of the scene origin) or enu (at the scene
    /// origin).
    #[arg(long, default_value = "utm")]
    pub trajectory_crs: gnss::CrsChoice,
    /// Score only cloud points within this horizontal distance of the drive (needs --truth),
    /// metres.
    #[arg(long, value_name = "M", requires = "truth", value_parser = within(0.001, 10_000.0, "m"))]
    pub near_path: Option<f64>,
    /// Also score the cloud in bins of this many seconds of the drive (needs --truth, whose
    /// `simulation.json` gives the drive's start).
    #[arg(long, value_name = "S", requires = "truth", value_parser = within(0.01, 86_400.0, "s"))]
    pub time_bins: Option<f64>,
    /// Which point the trajectory follows: antenna (as `lidarfuse trajectory` writes) or lidar.
    #[arg(long, default_value = "antenna", value_parser = ["antenna", "lidar"])]
    pub trajectory_point: String,
    /// Score only every Nth point of the cloud (1: all). The figures of a long drive hold to a
    /// few tenths of a millimetre at 10, in a tenth of the time.
    #[arg(long, default_value_t = 1, value_name = "N", value_parser = clap::value_parser!(u64).range(1..))]
    pub stride: u64,
    /// Print JSON instead of text.
    #[arg(long)]
    pub json: bool,
    /// What it prints besides the scores.
    #[command(flatten)]
    pub say: Verbosity,
}

/// `lidarfuse process`. Settings come from the defaults, then `--config` (or `--thesis`),
/// then the flags here.
#[derive(Debug, Args)]
pub struct ProcessArgs {
    /// What to read.
    #[command(flatten, next_help_heading = "Capture")]
    pub capture: CaptureArgs,
    /// How to read the GNSS logs and estimate the trajectory.
    #[command(flatten, next_help_heading = "GNSS and trajectory")]
    pub gnss: GnssArgs,
    /// Output CRS: EPSG:N, EPSG:N+V (projected + vertical: EPSG:23700+3855 is EOV with EGM2008
    /// heights), utm (of the first fix) or enu.
    #[arg(help_heading = "Output", long, default_value = "utm")]
    pub crs: gnss::CrsChoice,
    /// Output cloud: .las, .laz for compressed, or .copc.laz for COPC (an octree of LAZ
    /// chunks that viewers and queries read a region or a level of detail at a time).
    #[arg(help_heading = "Output", short, long)]
    pub output: PathBuf,
    /// Pipeline config (TOML; `lidarfuse config init` writes the defaults).
    #[arg(
        help_heading = "Config",
        long,
        value_name = "TOML",
        conflicts_with = "thesis"
    )]
    pub config: Option<PathBuf>,
    /// olp's whole method, for comparison: first sweep of each second, latest fix at or before,
    /// best source per second, one pose per sweep, 500 points within 3 m.
    #[arg(help_heading = "Config", long)]
    pub thesis: bool,
    /// Seconds added to every LiDAR time after the capture's own sync [config: time.lidar_offset_s].
    #[arg(help_heading = "Time and pose", long, value_name = "SECONDS", allow_hyphen_values = true, value_parser = config_range("time.lidar_offset_s"))]
    pub lidar_time_offset: Option<f64>,
    /// per-point poses (motion compensation) or per-sweep (olp's one pose per sweep)
    /// [config: pose.motion].
    #[arg(help_heading = "Time and pose", long, value_parser = motion_compensation())]
    pub motion_compensation: Option<String>,
    /// GNSS antenna minus LiDAR origin in the vehicle frame (x right, y forward, z up), metres
    /// [default: 0,0,0.3].
    #[arg(help_heading = "Time and pose", long, value_parser = parse_triple, value_name = "X,Y,Z", allow_hyphen_values = true)]
    pub lever_arm: Option<[f64; 3]>,
    /// LiDAR boresight against the vehicle: roll, pitch, yaw in degrees [default: 0,0,0].
    #[arg(help_heading = "Time and pose", long, value_parser = parse_triple, value_name = "R,P,Y", allow_hyphen_values = true)]
    pub boresight: Option<[f64; 3]>,
    /// Heading and pitch from the track (chords), the velocity, or olp's latest fix
    /// [config: pose.attitude].
    #[arg(help_heading = "Time and pose", long, value_parser = ["track", "velocity", "latest-fix"])]
    pub attitude: Option<String>,
    /// Do not level sweeps against the ground they see (roll stays zero).
    #[arg(help_heading = "Time and pose", long)]
    pub no_level: bool,
    /// Poses from the GNSS trajectory, the track attitude and the ground's tilt alone (the
    /// estimator's seed), instead of the one estimator (LiDAR odometry on every sweep solved
    /// with the GNSS and the ground), for comparison [config: pose.estimator].
    #[arg(help_heading = "Time and pose", long)]
    pub no_estimator: bool,
    /// Keep the points of the 2 m x 2 m column around the sensor (the people pushing the cart).
    #[arg(help_heading = "Stages", long)]
    pub no_crop: bool,
    /// LAS intensity as the sensor's 0..255 (default: scaled to 16 bits, times 257).
    #[arg(help_heading = "Output", long)]
    pub raw_intensity: bool,
    /// Leave ground unclassified (default: the ground the levelling fits is class 2).
    #[arg(help_heading = "Output", long)]
    pub no_ground_class: bool,
    /// No top view (<cloud>.png) and no pictures in the report page.
    #[arg(help_heading = "Output", long)]
    pub no_pictures: bool,
    /// About how many points of the cloud, chosen evenly in space, the report page's 3-D view
    /// holds; 0 leaves the view out [default: 1000000] [config: output.view_points].
    #[arg(help_heading = "Output", long, value_name = "N", value_parser = config_count("output.view_points"))]
    pub view_points: Option<u32>,
    /// Also write the LiDAR's poses (CRS metres) for SLAM tools such as evo: tum
    /// (<cloud>.poses.tum: time, position, quaternion), kitti (<cloud>.poses.kitti: [R | t]
    /// rows, the times in <cloud>.poses.times); one or both, comma separated [config:
    /// output.tum, output.kitti].
    #[arg(
        help_heading = "Output",
        long,
        value_enum,
        value_delimiter = ',',
        value_name = "FORMAT"
    )]
    pub trajectory_format: Vec<PoseFormat>,
    /// Shortest range kept, metres [default: 0.5].
    #[arg(help_heading = "Stages", long, value_name = "M", value_parser = config_range("stage.range.min_m"))]
    pub min_range: Option<f64>,
    /// Longest range kept, metres [default: 100].
    #[arg(help_heading = "Stages", long, value_name = "M", value_parser = config_range("stage.range.max_m"))]
    pub max_range: Option<f64>,
    /// Worker threads (default: all cores; at most 256); the output is the same for any count.
    #[arg(help_heading = "Run", long, value_name = "N", value_parser = parse_threads)]
    pub threads: Option<usize>,
    /// Fail (exit 1, the files written all the same) when the run lost more than 1 % of the
    /// capture's points, for any reason (packets of doubtful time, sweeps outside the
    /// trajectory); without it that is a warning on stderr, said even with --quiet.
    #[arg(help_heading = "Run", long)]
    pub strict: bool,
    /// What it prints (`-v`: also the stages, their points and seconds, and each phase's).
    #[command(flatten)]
    pub say: Verbosity,
}

/// `lidarfuse config`.
#[derive(Debug, Args)]
pub struct ConfigArgs {
    /// What to do.
    #[command(subcommand)]
    pub action: ConfigAction,
}

/// `lidarfuse config` actions.
#[derive(Debug, Subcommand)]
pub enum ConfigAction {
    /// Write the default config with every key documented.
    Init {
        /// Where (default: standard output).
        #[arg(short, long)]
        output: Option<PathBuf>,
    },
}

/// `lidarfuse demo`.
#[derive(Debug, Args)]
pub struct DemoArgs {
    /// Directory for the simulation and the results.
    #[arg(short, long, default_value = "demo-out")]
    pub output: PathBuf,
    /// Length of the walk, seconds (default: the whole 194 s campus walk).
    #[arg(long, value_name = "SECONDS", value_parser = within(0.001, 604_800.0, "s"))]
    pub duration: Option<f64>,
    /// Also process with `--thesis` and score it beside.
    #[arg(long)]
    pub thesis: bool,
    /// What it prints (passed on to each step).
    #[command(flatten)]
    pub say: Verbosity,
}

/// `lidarfuse simulate`. Every option has a default; without any, the built-in campus walk is
/// simulated into `sim-out/`.
#[derive(Debug, Args)]
pub struct SimulateArgs {
    /// Output directory (created if missing; files of the same names are replaced).
    #[arg(short, long, default_value = "sim-out")]
    pub output: PathBuf,
    /// One of the accuracy suite's scenarios or held-out drives (scene, drive, rig and receiver
    /// together; see --list-scenarios) instead of the built-in walk. Only --duration and
    /// --format still apply.
    #[arg(long, value_name = "NAME", conflicts_with_all = ["scene", "path", "seed", "lidar_position", "boresight", "lever_arm", "no_float", "no_dropout", "dropout", "no_operator", "no_resonance"])]
    pub scenario: Option<String>,
    /// List the accuracy suite's scenarios (name and what each tests) and exit.
    #[arg(long)]
    pub list_scenarios: bool,
    /// With --list-scenarios: list the held-out drives instead (the suite's kinds in shapes,
    /// speeds and mounts no constant was chosen on).
    #[arg(long, requires = "list_scenarios")]
    pub held_out: bool,
    /// With --list-scenarios: list the hour-long drives instead (laps of a block at a cart's
    /// and a car's speed, for the speed and memory of long jobs).
    #[arg(long, requires = "list_scenarios", conflicts_with = "held_out")]
    pub long: bool,
    /// Scene file (JSON: origin and primitives) instead of the built-in campus.
    #[arg(long, value_name = "JSON")]
    pub scene: Option<PathBuf>,
    /// Drive file (JSON: start, heading, segments, resonance) instead of the built-in walk.
    #[arg(long, value_name = "JSON")]
    pub path: Option<PathBuf>,
    /// Seed of every random draw (same seed, same files).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// UTC start of the drive, ISO 8601 [default: 2019-10-14T18:40:00Z].
    #[arg(long, value_name = "UTC", value_parser = parse_utc)]
    pub start: Option<UtcTime>,
    /// Length of the drive, seconds: shorter cuts it, longer stands at the end.
    #[arg(long, value_name = "SECONDS", value_parser = within(0.001, 604_800.0, "s"))]
    pub duration: Option<f64>,
    /// Capture container: pcap, pcapng, or mcap (a ROS 2 recording: VelodyneScan, and the RTK
    /// receiver's NavSatFix and NMEA sentences).
    #[arg(long, default_value = "pcap", value_parser = ["pcap", "pcapng", "mcap"])]
    pub format: String,
    /// One-sigma LiDAR range noise, metres (0 for exact ranges).
    #[arg(long, default_value_t = 0.01, value_name = "M", value_parser = within(0.0, 10.0, "m"))]
    pub range_noise: f64,
    /// LiDAR rotation rate, revolutions per minute.
    #[arg(long, default_value_t = 600.0, value_parser = within(300.0, 1200.0, "rpm (the VLP-16 manual's range)"))]
    pub rpm: f64,
    /// Dual return mode.
    #[arg(long)]
    pub dual_return: bool,
    /// Share of data packets lost, 0..1.
    #[arg(long, default_value_t = 0.0, value_name = "SHARE", value_parser = within(0.0, 1.0, "(a share)"))]
    pub packet_loss: f64,
    /// Laptop clock minus UTC, seconds (the capture timestamps' offset).
    #[arg(
        long,
        default_value_t = 0.37,
        value_name = "SECONDS",
        allow_hyphen_values = true
    , value_parser = within(-4e9, 4e9, "s"))]
    pub host_offset: f64,
    /// One-sigma receive-time jitter of the laptop, seconds.
    #[arg(long, default_value_t = 0.0002, value_name = "SECONDS", value_parser = within(0.0, 10.0, "s"))]
    pub host_jitter: f64,
    /// Send no position packets (no GPS time in the capture).
    #[arg(long)]
    pub no_position_packets: bool,
    /// LiDAR origin in the vehicle frame (x right, y forward, z up), metres.
    #[arg(long, default_value = "0,0,1.2", value_parser = parse_triple, value_name = "X,Y,Z", allow_hyphen_values = true)]
    pub lidar_position: [f64; 3],
    /// LiDAR boresight against the vehicle: roll, pitch, yaw in degrees.
    #[arg(long, default_value = "0,0,0", value_parser = parse_triple, value_name = "R,P,Y", allow_hyphen_values = true)]
    pub boresight: [f64; 3],
    /// GNSS antenna minus LiDAR origin in the vehicle frame, metres.
    #[arg(long, default_value = "0,0,0.3", value_parser = parse_triple, value_name = "X,Y,Z", allow_hyphen_values = true)]
    pub lever_arm: [f64; 3],
    /// RTK always fixed (no float segment).
    #[arg(long)]
    pub no_float: bool,
    /// RTK without the canopy dropout.
    #[arg(long, conflicts_with = "dropout")]
    pub no_dropout: bool,
    /// The RTK dropout at these seconds of the drive instead of the default 160..180.
    #[arg(long, value_parser = parse_span_s, value_name = "A..B")]
    pub dropout: Option<[f64; 2]>,
    /// No roll and pitch oscillation of the cart.
    #[arg(long)]
    pub no_resonance: bool,
    /// No operator walking behind the cart (by default the person pushing it is in the scans,
    /// as in every real cart recording).
    #[arg(long)]
    pub no_operator: bool,
    /// UTC offset of the Stonex CSV's local time, e.g. +02:00.
    #[arg(long, default_value = "+00:00", value_parser = parse_utc_offset, allow_hyphen_values = true)]
    pub stonex_utc_offset: i64,
    /// What it prints.
    #[command(flatten)]
    pub say: Verbosity,
}

/// Parses `a,b,c` as three numbers.
/// A finite number: `nan`, `inf` and numbers beyond f64 (`1e400`) are refused where they are
/// given, not taken for 0 or carried into the output.
fn finite(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(_) => Err(format!("'{s}' is not a finite number")),
        Err(_) => Err(format!("'{s}' is not a number")),
    }
}

/// A finite number from `low` to `high` (inclusive), its unit said in the error: a flag's
/// valid range, in the flag's definition.
fn within(
    low: f64,
    high: f64,
    unit: &'static str,
) -> impl Fn(&str) -> Result<f64, String> + Clone + Send + Sync + 'static {
    move |s| {
        let v = finite(s)?;
        if (low..=high).contains(&v) {
            Ok(v)
        } else {
            let shown = lidarfuse::fusion::config::limits::shown;
            Err(format!(
                "{} is out of its range, {} to {} {unit}",
                shown(v),
                shown(low),
                shown(high)
            ))
        }
    }
}

/// The range of the config key a flag sets ([`lidarfuse::fusion::config::limits`]): one definition
/// for both.
fn config_range(
    key: &'static str,
) -> impl Fn(&str) -> Result<f64, String> + Clone + Send + Sync + 'static {
    let l = lidarfuse::fusion::config::limits::limit_of(key)
        .unwrap_or_else(|| panic!("{key} has no range in fusion::config::limits"));
    within(l.low, l.high, l.unit)
}

/// A whole number within the range `fusion::config::limits` gives `key` (the same check as in a
/// config file).
fn config_count(
    key: &'static str,
) -> impl Fn(&str) -> Result<u32, String> + Clone + Send + Sync + 'static {
    let check = config_range(key);
    move |s| {
        let v = check(s)?;
        s.trim()
            .parse::<u32>()
            .map_err(|_| format!("{v} is not a whole number"))
    }
}

/// Most worker threads `--threads` takes: far more than any machine this runs on has cores,
/// and few enough that their stacks fit.
const MAX_THREADS: usize = 256;

/// A worker thread count, 1 to [`MAX_THREADS`].
fn parse_threads(s: &str) -> Result<usize, String> {
    match s.trim().parse::<usize>() {
        Ok(n @ 1..=MAX_THREADS) => Ok(n),
        _ => Err(format!(
            "'{s}' is not a thread count from 1 to {MAX_THREADS}"
        )),
    }
}

fn parse_triple(s: &str) -> Result<[f64; 3], String> {
    let v: Vec<f64> = s
        .split(',')
        .map(|t| t.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|_| format!("'{s}' is not three numbers a,b,c"))?;
    match v.as_slice() {
        [a, b, c] if v.iter().all(|x| x.is_finite()) => Ok([*a, *b, *c]),
        _ => Err(format!("'{s}' is not three numbers a,b,c")),
    }
}

/// Flags that say how to read GNSS logs.
#[derive(Clone, Debug, Args)]
pub struct GnssArgs {
    /// A GNSS log (NMEA, Stonex CSV, GPS Logger CSV, RTKLIB .pos, CSV with --gnss-columns, or
    /// a ROS recording's NMEA or NavSatFix topic); repeat for several receivers. The format is
    /// detected from the content. Without it, `process` reads a ROS recording's own GNSS topic.
    #[arg(long = "gnss", value_name = "FILE")]
    pub gnss: Vec<PathBuf>,
    /// Format of every --gnss log instead of detecting it: nmea, stonex, gpslogger, rtklib, csv,
    /// bag.
    #[arg(long, value_name = "FORMAT")]
    pub gnss_format: Option<gnss::Format>,
    /// The GNSS topic of a ROS recording (default: its nmea_msgs/Sentence topic, else its
    /// NavSatFix).
    #[arg(long, value_name = "TOPIC")]
    pub gnss_topic: Option<String>,
    /// Column mapping for CSV logs, e.g. `iso=time,lat=lat,lon=lon,h=height,hacc=accuracy`
    /// (keys: iso unix week tow lat lon h x y z crs sigma sigma_e sigma_n sigma_u hacc vacc hdop
    /// vdop pdop quality header sep timebase).
    #[arg(long, value_name = "MAP")]
    pub gnss_columns: Option<gnss::ColumnMap>,
    /// UTC offset of logs written in local time (Stonex, CSV without a zone), e.g. +02:00.
    #[arg(long, value_name = "±HH:MM", default_value = "+00:00", allow_hyphen_values = true, value_parser = parse_utc_offset)]
    pub gnss_utc_offset: i64,
    /// UTC date of the first fix, YYYY-MM-DD, for NMEA logs that carry no RMC or ZDA.
    #[arg(long, value_name = "DATE", value_parser = parse_date)]
    pub gnss_date: Option<(i32, u32, u32)>,
    /// UERE for DOP-based sigmas, metres, per fix quality: `single=3,rtk-fixed=0.015,unknown=0.5`.
    #[arg(long, value_name = "Q=M,...")]
    pub uere: Option<String>,
    /// What carries the antenna, for the GNSS filter's process noise: cart (pushed cart,
    /// walking) or car (`--motion`, its old name, still works).
    #[arg(long = "platform", alias = "motion", default_value = "cart", value_parser = ["cart", "car"])]
    pub motion: String,
    /// Filter dynamics: cv (constant velocity, white acceleration noise) or ca (constant
    /// acceleration, white jerk noise).
    #[arg(long, default_value = "cv", value_parser = ["cv", "ca"])]
    pub dynamics: String,
    /// Process noise instead of the motion model's: horizontal and vertical power spectral
    /// densities of acceleration, m²/s³, with cv (cart 0.1,0.05; car 4,0.5), or of jerk, m²/s⁵,
    /// with ca (cart 0.1,0.02; car 2,0.2).
    #[arg(long, value_name = "H,V", value_parser = parse_psd)]
    pub process_noise: Option<(f64, f64)>,
    /// How several logs combine: fuse (all fixes, weighted by their covariance) or select
    /// (olp's rule: per second the source with the best accuracy percentage).
    #[arg(long, default_value = "fuse", value_parser = ["fuse", "select"])]
    pub fusion: String,
    /// Forward filter only (no Rauch-Tung-Striebel smoother).
    #[arg(long)]
    pub no_smooth: bool,
    /// Keep fixes that fail the innovation gate.
    #[arg(long)]
    pub no_gate: bool,
    /// Heights of the output: ellipsoidal (WGS84, as GNSS gives them) or egm2008 (above the
    /// EGM2008 geoid; the CRS becomes the compound EPSG:<crs>+3855). Default: what --crs says.
    #[arg(long, value_name = "HEIGHTS", conflicts_with = "geoid")]
    pub height: Option<gnss::Heights>,
    /// A geoid grid for the vertical CRS of --crs EPSG:H+V: GeoTIFF as PROJ publishes them
    /// (cdn.proj.org, e.g. us_nga_egm08_25.tif, hu_bme_geoid2014.tif) or GTX (egm96_15.gtx):
    /// heights above that geoid, interpolated in the grid.
    #[arg(long, value_name = "FILE.tif|.gtx")]
    pub geoid: Option<PathBuf>,
    /// Ignore the receivers' speed and course (Doppler velocity updates are on by default).
    #[arg(long)]
    pub no_doppler: bool,
    /// Treat every source's errors as white noise (by default phones and other sources of 0.5 m
    /// sigma or worse get bias states, learned where a better source overlaps).
    #[arg(long)]
    pub no_source_bias: bool,
    /// Run despite what is refused as a sign of mixed-up inputs: logs lying far apart, logs
    /// far from the capture's own GPS position, a CRS whose area of use does not hold them.
    #[arg(long)]
    pub force: bool,
    /// Take the output CRS even where the drive lies outside its area of use (the EPSG
    /// dataset's, give or take 50 km) or its scale error passes 1 %.
    #[arg(long)]
    pub crs_anywhere: bool,
}

/// `lidarfuse trajectory`.
#[derive(Debug, Args)]
pub struct TrajectoryArgs {
    /// How to read the logs.
    #[command(flatten)]
    pub gnss: GnssArgs,
    /// Output CRS: EPSG:N (a projected CRS, e.g. EPSG:23700 for EOV), utm (the first fix's UTM
    /// zone) or enu (a local East-North-Up frame at the first fix).
    #[arg(long, default_value = "utm")]
    pub crs: gnss::CrsChoice,
    /// Project with the PROJ library instead of proj4rs (needs the `proj` cargo feature).
    #[arg(long)]
    pub proj: bool,
    /// Output file: .csv (CRS metres), .geojson (WGS84), .sbet (Applanix SBET), .tum or
    /// .kitti (the track's poses: the antenna, y along the motion, no roll; KITTI's times in
    /// <name>.times).
    #[arg(short, long)]
    pub output: PathBuf,
    /// Samples per second instead of one per fix epoch.
    #[arg(long, value_name = "HZ", value_parser = within(0.001, 1000.0, "Hz"))]
    pub rate: Option<f64>,
    /// Print the summary as JSON.
    #[arg(long)]
    pub json: bool,
}

/// A file of the LiDAR's poses that SLAM tools read.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum PoseFormat {
    /// TUM RGB-D: `time x y z qx qy qz qw` per line.
    Tum,
    /// KITTI odometry: the 3 x 4 `[R | t]` row by row per line.
    Kitti,
}

/// Parses `+HH:MM`, `-HH`, `Z` as seconds east of UTC.
fn parse_utc_offset(s: &str) -> Result<i64, String> {
    let t = s.trim();
    if t.eq_ignore_ascii_case("z") || t.eq_ignore_ascii_case("utc") {
        return Ok(0);
    }
    let bad = || format!("'{s}' is not a UTC offset like +02:00");
    let (sign, rest) = match t.as_bytes().first() {
        Some(b'+') => (1, &t[1..]),
        Some(b'-') => (-1, &t[1..]),
        _ => return Err(bad()),
    };
    let (h, m) = rest.split_once(':').unwrap_or((rest, "0"));
    let (h, m): (i64, i64) = (h.parse().map_err(|_| bad())?, m.parse().map_err(|_| bad())?);
    if h > 14 || m > 59 {
        return Err(bad());
    }
    Ok(sign * (h * 3600 + m * 60))
}

/// Parses `H,V` as two positive numbers.
fn parse_psd(s: &str) -> Result<(f64, f64), String> {
    let bad =
        || format!("'{s}' is not two numbers H,V, each above 0 and at most {PSD_MAX} (m²/s³)");
    let (h, v) = s.split_once(',').ok_or_else(bad)?;
    let (h, v): (f64, f64) = (
        h.trim().parse().map_err(|_| bad())?,
        v.trim().parse().map_err(|_| bad())?,
    );
    if !(h > 0.0 && v > 0.0 && h <= PSD_MAX && v <= PSD_MAX) {
        return Err(bad());
    }
    Ok((h, v))
}

/// Parses `YYYY-MM-DD`.
fn parse_date(s: &str) -> Result<(i32, u32, u32), String> {
    let bad = || format!("'{s}' is not a date like 2019-10-14");
    let p: Vec<&str> = s.trim().split('-').collect();
    let [y, m, d] = p.as_slice() else {
        return Err(bad());
    };
    let v = (
        y.parse().map_err(|_| bad())?,
        m.parse().map_err(|_| bad())?,
        d.parse().map_err(|_| bad())?,
    );
    UtcTime::from_civil(v.0, v.1, v.2, 0, 0, 0, 0).ok_or_else(bad)?;
    Ok(v)
}

/// The range of a `--uere` value, metres: a millimetre (better than any receiver) to a
/// kilometre (worse than any fix worth reading).
const UERE_M: (f64, f64) = (0.001, 1000.0);

/// The range of each `--process-noise` density (m²/s³ or m²/s⁵): a car's is 4, a rocket's
/// would not reach this.
const PSD_MAX: f64 = 1e4;

impl GnssArgs {
    /// The read options of log `i`.
    pub fn read_options(&self, i: usize) -> anyhow::Result<gnss::ReadOptions> {
        let mut uere = gnss::Uere::default();
        for item in self
            .uere
            .iter()
            .flat_map(|s| s.split(','))
            .filter(|s| !s.trim().is_empty())
        {
            let (q, m) = item
                .split_once('=')
                .ok_or_else(|| anyhow::anyhow!("--uere: {item:?} is not quality=metres"))?;
            let q = gnss::FixQuality::ALL
                .into_iter()
                .find(|x| x.name() == q.trim())
                .ok_or_else(|| anyhow::anyhow!("--uere: unknown quality {q:?}"))?;
            let m: f64 = m
                .trim()
                .parse()
                .map_err(|_| anyhow::anyhow!("--uere: {m:?} is not metres"))?;
            if !(UERE_M.0..=UERE_M.1).contains(&m) {
                anyhow::bail!(
                    "--uere: {} is out of its range, {} to {} m",
                    lidarfuse::fusion::config::limits::shown(m),
                    UERE_M.0,
                    UERE_M.1
                );
            }
            uere.set(q, m);
        }
        Ok(gnss::ReadOptions {
            format: self.gnss_format,
            source: u16::try_from(i)?,
            uere,
            utc_offset_s: self.gnss_utc_offset,
            date: self.gnss_date,
            columns: self.gnss_columns.clone(),
            topic: self.gnss_topic.clone(),
        })
    }

    /// Reads every `--gnss` log with its options ([`gnss::Logs::read`]).
    pub fn read_logs(&self) -> anyhow::Result<gnss::Logs> {
        let logs = (self.gnss.iter().enumerate())
            .map(|(i, path)| Ok((path.as_path(), self.read_options(i)?)))
            .collect::<anyhow::Result<Vec<_>>>()?;
        Ok(gnss::Logs::read(&logs, self.force)?)
    }

    /// The estimate options these flags choose, for output CRS `crs`.
    pub fn estimate_options(
        &self,
        crs: gnss::CrsChoice,
        proj: bool,
    ) -> anyhow::Result<gnss::EstimateOptions> {
        // The value parser admits only the preset names; --process-noise overrides their PSDs.
        let mut motion = gnss::MotionModel::by_name(&self.motion).unwrap_or_default();
        if self.dynamics == "ca" {
            motion.dynamics = gnss::Dynamics::ConstantAcceleration;
        }
        if let Some((h, v)) = self.process_noise {
            match motion.dynamics {
                gnss::Dynamics::ConstantVelocity => {
                    motion.accel_psd_horizontal = h;
                    motion.accel_psd_vertical = v;
                }
                gnss::Dynamics::ConstantAcceleration => {
                    motion.jerk_psd_horizontal = h;
                    motion.jerk_psd_vertical = v;
                }
            }
        }
        let backend = if proj {
            #[cfg(feature = "proj")]
            {
                gnss::Backend::Proj
            }
            #[cfg(not(feature = "proj"))]
            anyhow::bail!("--proj needs lidarfuse built with `--features proj`")
        } else {
            gnss::Backend::Proj4rs
        };
        let (crs, heights) = match (&self.geoid, crs) {
            (None, crs) => (crs, self.height),
            (Some(file), gnss::CrsChoice::Compound(h, v)) => (
                gnss::CrsChoice::Epsg(h),
                Some(gnss::Heights::grid(file, v)?),
            ),
            (Some(_), _) => anyhow::bail!(
                "--geoid needs --crs EPSG:H+V: the projected CRS and the vertical CRS whose heights the grid gives"
            ),
        };
        Ok(gnss::EstimateOptions {
            crs,
            heights,
            backend,
            motion,
            fusion: if self.fusion == "select" {
                gnss::FusionMode::Select
            } else {
                gnss::FusionMode::Fuse
            },
            gating: !self.no_gate,
            smooth: !self.no_smooth,
            doppler: gnss::Doppler {
                enabled: !self.no_doppler,
                ..Default::default()
            },
            source_bias: gnss::SourceBias {
                enabled: !self.no_source_bias,
                ..Default::default()
            },
            check_area: !(self.force || self.crs_anywhere),
            ..Default::default()
        })
    }
}

/// Flags that choose what to decode and how, shared by the capture commands.
#[derive(Debug, Args)]
pub struct CaptureArgs {
    /// The capture: a pcap or pcapng file, or a ROS recording (MCAP, rosbag2 directory or
    /// .db3, ROS 1 .bag); for `info`, also a LAS/LAZ cloud.
    pub capture: PathBuf,
    /// The topic of Velodyne packets in a ROS recording, when it has several.
    #[arg(long, value_name = "TOPIC")]
    pub lidar_topic: Option<String>,
    /// Sensor model instead of detecting it: vlp16, puck-hi-res, hdl32e, vlp32c.
    #[arg(long)]
    pub model: Option<Model>,
    /// VeloView XML calibration file overriding the factory laser table.
    #[arg(long, value_name = "XML")]
    pub calibration: Option<PathBuf>,
    /// UDP destination port of data packets.
    #[arg(long, default_value_t = 2368)]
    pub data_port: u16,
    /// UDP destination port of position packets.
    #[arg(long, default_value_t = 8308)]
    pub position_port: u16,
    /// Only packets from this IPv4 source address.
    #[arg(long, value_name = "IPV4")]
    pub source: Option<std::net::Ipv4Addr>,
    /// Azimuth in degrees at which sweeps are cut.
    #[arg(long, default_value_t = 0.0, value_name = "DEG", value_parser = within(0.0, 360.0, "degrees"))]
    pub cut_azimuth: f64,
    /// Emit points in the ROS frame (x forward, y left) instead of the Velodyne frame (y
    /// forward, x right).
    #[arg(long)]
    pub ros_frame: bool,
    /// UTC time of the first data packet (ISO 8601, e.g. 2019-10-14T18:40:22.5Z), when the
    /// capture has no GPS time.
    #[arg(long, value_name = "UTC", conflicts_with = "time_offset")]
    pub start_time: Option<String>,
    /// Seconds to add to the capture clock to get UTC (the sensor clock is aligned to it).
    #[arg(long, value_name = "SECONDS", allow_hyphen_values = true, value_parser = within(-4e9, 4e9, "s"))]
    pub time_offset: Option<f64>,
    /// Reuse the previous block's azimuth step for a packet's last block (as VeloView does)
    /// instead of interpolating toward the next packet.
    #[arg(long)]
    pub no_cross_packet_interpolation: bool,
}

/// `lidarfuse info`.
#[derive(Debug, Args)]
pub struct InfoArgs {
    /// What to read.
    #[command(flatten)]
    pub capture: CaptureArgs,
    /// Print JSON instead of text.
    #[arg(long)]
    pub json: bool,
}

/// `lidarfuse decode`.
#[derive(Debug, Args)]
pub struct DecodeArgs {
    /// What to read.
    #[command(flatten)]
    pub capture: CaptureArgs,
    /// Output file: .csv, or .las / .laz / .copc.laz (LAS 1.4 point format 6, sensor frame).
    #[arg(short, long)]
    pub output: PathBuf,
    /// Sweeps (rotations) to write, by index: `A..B` (B excluded), `A..` or `A` (`--frames`,
    /// the old name, still works).
    #[arg(long = "sweeps", alias = "frames", value_parser = parse_sweeps, value_name = "A..B")]
    pub sweeps: Option<(u64, u64)>,
    /// LAS intensity as the sensor's 0..255 (default: scaled to 16 bits, times 257).
    #[arg(long)]
    pub raw_intensity: bool,
    /// What it prints.
    #[command(flatten)]
    pub say: Verbosity,
}

/// How much a command that can run long prints on the terminal, the same flags everywhere.
#[derive(Clone, Copy, Debug, Default, Args)]
pub struct Verbosity {
    /// Print nothing but errors and the results asked for (a table, JSON); no progress line.
    #[arg(short, long, conflicts_with = "verbose", help_heading = "Run")]
    pub quiet: bool,
    /// Also print what each step took, seconds of wall clock.
    #[arg(short, long, help_heading = "Run")]
    pub verbose: bool,
}

fn parse_sweeps(s: &str) -> Result<(u64, u64), String> {
    let num = |t: &str| {
        t.trim()
            .parse::<u64>()
            .map_err(|_| format!("'{t}' is not a sweep number"))
    };
    match s.split_once("..") {
        Some((a, "")) => Ok((num(a)?, u64::MAX)),
        Some((a, b)) => {
            let (a, b) = (num(a)?, num(b)?);
            if b <= a {
                return Err(format!("empty sweep range {a}..{b}"));
            }
            Ok((a, b))
        }
        None => {
            let a = num(s)?;
            Ok((a, a + 1))
        }
    }
}

/// Parses `A..B`, seconds, `A < B`.
fn parse_span_s(s: &str) -> Result<[f64; 2], String> {
    let bad = || format!("'{s}' is not a span of seconds like 30..45");
    let (a, b) = s.split_once("..").ok_or_else(bad)?;
    let (a, b): (f64, f64) = (
        a.trim().parse().map_err(|_| bad())?,
        b.trim().parse().map_err(|_| bad())?,
    );
    if !(a.is_finite() && b.is_finite() && a < b) {
        return Err(bad());
    }
    Ok([a, b])
}

/// Parses `YYYY-MM-DDTHH:MM:SS[.fff][Z]` as UTC.
fn parse_utc(s: &str) -> Result<UtcTime, String> {
    let bad = || format!("'{s}' is not an ISO 8601 UTC time like 2019-10-14T18:40:22.5Z");
    let t = s.trim().trim_end_matches('Z');
    let (date, time) = t.split_once(['T', ' ']).ok_or_else(bad)?;
    let d: Vec<&str> = date.split('-').collect();
    let (hms, frac) = time.split_once('.').unwrap_or((time, ""));
    let h: Vec<&str> = hms.split(':').collect();
    if d.len() != 3 || h.len() != 3 || frac.len() > 9 || !frac.bytes().all(|b| b.is_ascii_digit()) {
        return Err(bad());
    }
    let n = |x: &str| x.parse::<u32>().map_err(|_| bad());
    let nanos = if frac.is_empty() {
        0
    } else {
        n(frac)? * 10u32.pow(9 - frac.len() as u32)
    };
    let year = d[0].parse::<i32>().map_err(|_| bad())?;
    UtcTime::from_civil(
        year,
        n(d[1])?,
        n(d[2])?,
        n(h[0])?,
        n(h[1])?,
        n(h[2])?,
        nanos,
    )
    .ok_or_else(bad)
}

impl TryFrom<&CaptureArgs> for vlp16::Options {
    type Error = anyhow::Error;

    fn try_from(a: &CaptureArgs) -> anyhow::Result<Self> {
        if !(0.0..360.0).contains(&a.cut_azimuth) {
            anyhow::bail!("--cut-azimuth {} is not in 0..360 degrees", a.cut_azimuth);
        }
        // Absolute time: the user's word wins over what the capture offers.
        let time = match (&a.start_time, a.time_offset) {
            (Some(s), _) => TimeAnchor::Start(parse_utc(s).map_err(anyhow::Error::msg)?),
            (None, Some(dt)) => TimeAnchor::CaptureOffset(dt),
            (None, None) => TimeAnchor::Auto,
        };
        Ok(vlp16::Options {
            data_port: a.data_port,
            position_port: a.position_port,
            source_addr: a.source,
            model: a.model,
            calibration_xml: a.calibration.clone(),
            frame: if a.ros_frame {
                SensorFrame::Ros
            } else {
                SensorFrame::Velodyne
            },
            cut_azimuth_cdeg: (a.cut_azimuth * 100.0).round() as u16 % 36_000,
            time,
            interpolate_across_packets: !a.no_cross_packet_interpolation,
            lidar_topic: a.lidar_topic.clone(),
        })
    }
}

/// `--motion-compensation`'s values; `per-frame`, the old name of `per-sweep`, still works
/// (hidden from the help).
fn motion_compensation() -> clap::builder::PossibleValuesParser {
    use clap::builder::PossibleValue;
    let old = PossibleValue::new("per-frame").hide(true);
    [
        PossibleValue::new("per-point"),
        PossibleValue::new("per-sweep"),
        old,
    ]
    .into()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn per_frame_is_per_sweep() {
        use clap::Parser;
        let run = |value: &str| {
            let args = [
                "lidarfuse",
                "process",
                "c.pcap",
                "-o",
                "c.las",
                "--motion-compensation",
                value,
            ];
            match Cli::try_parse_from(args).map(|c| c.command) {
                Ok(Command::Process(a)) => Ok(a.motion_compensation),
                Ok(_) => panic!("{value}: not process"),
                Err(e) => Err(e.kind()),
            }
        };
        assert_eq!(run("per-sweep"), Ok(Some("per-sweep".into())));
        assert_eq!(run("per-frame"), Ok(Some("per-frame".into())));
        assert_eq!(run("per-sweeps"), Err(clap::error::ErrorKind::InvalidValue));
    }

    #[test]
    fn sweep_ranges() {
        assert_eq!(parse_sweeps("2..5"), Ok((2, 5)));
        assert_eq!(parse_sweeps("7"), Ok((7, 8)));
        assert_eq!(parse_sweeps("3.."), Ok((3, u64::MAX)));
        assert!(parse_sweeps("5..2").is_err());
        assert!(parse_sweeps("x").is_err());
    }

    #[test]
    fn offsets_and_dates() {
        assert_eq!(parse_utc_offset("+02:00"), Ok(7200));
        assert_eq!(parse_utc_offset("-05:30"), Ok(-19800));
        assert!(parse_utc_offset("2").is_err());
        assert_eq!(parse_date("2019-10-14"), Ok((2019, 10, 14)));
        assert!(parse_date("2019-02-30").is_err());
    }

    #[test]
    fn utc_times() {
        let t = parse_utc("2019-10-14T18:40:22.5Z").unwrap();
        assert_eq!(t.to_string(), "2019-10-14T18:40:22.500000Z");
        assert!(parse_utc("2019-13-14T18:40:22").is_err());
        assert!(parse_utc("yesterday").is_err());
    }
}
