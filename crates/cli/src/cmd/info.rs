//! `lidarfuse info`: a capture's summary, or a LAS/LAZ cloud's (`lasinfo`'s view), as text or
//! JSON.

use lidarfuse::fusion::cloud::{self as cloud_info, CloudInfo};
use lidarfuse::vlp16::{self, Info};

use crate::args::InfoArgs;

/// Runs `lidarfuse info`.
pub fn run(a: &InfoArgs) -> anyhow::Result<()> {
    let path = &a.capture.capture;
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    if matches!(ext.as_deref(), Some("las" | "laz")) {
        let info = cloud_info::read(path)?;
        if a.json {
            say!("{}", serde_json::to_string_pretty(&info)?);
        } else {
            say!("{}", render_cloud(&info).trim_end_matches('\n'));
        }
        return Ok(());
    }
    let options = vlp16::Options::try_from(&a.capture)?;
    let info = vlp16::info(&a.capture.capture, &options)?;
    if a.json {
        say!("{}", serde_json::to_string_pretty(&info)?);
    } else {
        say!("{}", render(&info).trim_end_matches('\n'));
    }
    Ok(())
}

/// The human-readable summary of a cloud.
fn render_cloud(i: &CloudInfo) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    let _ = writeln!(s, "{}", i.path);
    let _ = writeln!(
        s,
        "  format       LAS {}, point format {}{}, {} bytes per point{}",
        i.version,
        i.point_format,
        if i.compressed { " (LAZ)" } else { "" },
        i.record_len,
        if i.extra_bytes.is_empty() {
            String::new()
        } else {
            format!(", extra bytes {}", i.extra_bytes.join(", "))
        }
    );
    let _ = writeln!(
        s,
        "  made by      {} / {}, created {}",
        i.generating_software,
        i.system_identifier,
        i.created.as_deref().unwrap_or("(no date)")
    );
    let _ = writeln!(
        s,
        "  guid         {}, file source {}",
        i.guid, i.file_source_id
    );
    let _ = writeln!(s, "  crs          {}", i.crs.as_deref().unwrap_or("(none)"));
    for (user, id, desc, len) in &i.vlrs {
        let _ = writeln!(s, "  vlr          {user} {id}: {desc} ({len} bytes)");
    }
    let _ = writeln!(
        s,
        "  points       {} (header {})",
        i.points, i.header_points
    );
    let _ = writeln!(s, "  scale        {:?} m, offset {:?} m", i.scale, i.offset);
    let _ = writeln!(s, "  min          {:.3?}", i.min);
    let _ = writeln!(s, "  max          {:.3?}", i.max);
    if let Some(c) = &i.copc {
        let _ = writeln!(
            s,
            "  copc         cube centre {:.3?}, half side {:.3}, root spacing {:.3}; {} nodes",
            c.center, c.halfsize, c.spacing, c.nodes
        );
        let _ = writeln!(
            s,
            "  copc levels  points {:?} (root first)",
            c.points_by_level
        );
    }
    let list = |m: &std::collections::BTreeMap<u8, u64>| {
        m.iter()
            .map(|(k, v)| format!("{k}: {v}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let _ = writeln!(s, "  classes      {}", list(&i.by_class));
    let _ = writeln!(s, "  returns      {}", list(&i.by_return));
    if let Some([a, b]) = &i.utc {
        let _ = writeln!(s, "  time         {a} .. {b} UTC");
    } else if let Some([a, b]) = i.gps_time_s {
        let _ = writeln!(s, "  gps time     {a:.6} .. {b:.6} s ({})", i.gps_time_type);
    }
    if let Some([a, b]) = i.intensity {
        let _ = writeln!(s, "  intensity    {a} .. {b}");
    }
    if i.problems.is_empty() {
        let _ = writeln!(
            s,
            "  checks       header counts and bounds agree with the points{}",
            if i.copc.is_some() {
                ", each in its COPC node"
            } else {
                ""
            }
        );
    }
    for p in &i.problems {
        let _ = writeln!(s, "  problem      {p}");
    }
    s
}

/// The human-readable summary.
fn render(i: &Info) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    let d = &i.detection;
    let st = &i.stats;
    let _ = writeln!(s, "{}", i.path);
    let _ = writeln!(s, "  container    {}", i.container);
    for t in &i.topics {
        let span = match (&t.first_utc, &t.last_utc) {
            (Some(a), Some(_)) => format!(", from {a} ({:.3} s)", t.duration_s),
            _ => String::new(),
        };
        let used = if t.decoded { ", decoded" } else { "" };
        let _ = writeln!(
            s,
            "  topic        {} ({}): {} messages{span}{used}",
            t.name, t.type_name, t.messages
        );
    }
    let _ = writeln!(
        s,
        "  sensor       {} ({}), {:?} return",
        d.model, d.model_reason, d.return_mode
    );
    if let Some(note) = d.sensors_note() {
        let _ = writeln!(s, "  sensors      {note}");
    }
    if let Some(rpm) = i.rpm {
        let _ = writeln!(s, "  rotation     {rpm:.1} rpm ({:.2} Hz)", rpm / 60.0);
    }
    let _ = writeln!(
        s,
        "  sweeps       {} ({} complete, {} partial), {:.0} points per complete sweep",
        i.sweeps.total, i.sweeps.complete, i.sweeps.partial, i.sweeps.mean_points_complete
    );
    let _ = writeln!(s, "  points       {}", i.points);
    let _ = writeln!(
        s,
        "  packets      {} data, {} position",
        st.data_packets, st.position_packets
    );
    let t = &i.time;
    let _ = writeln!(s, "  time source  {}", t.source);
    if let (Some(a), Some(b)) = (&t.first_utc, &t.last_utc) {
        let _ = writeln!(s, "  time         {a} .. {b} UTC ({:.3} s)", t.duration_s);
    }
    if let Some(h) = t.host_clock_minus_utc_s {
        let _ = writeln!(s, "  host clock   {h:+.3} s from the resolved time");
    }
    if let Some(l) = t.gps_lag_s {
        let _ = writeln!(s, "  GPRMC lag    {l:.3} s behind the packet clock");
    }
    let p = &i.positions;
    if st.position_packets > 0 {
        let _ = writeln!(
            s,
            "  PPS          absent {}, synchronizing {}, locked {}, error {}",
            p.pps_counts[0], p.pps_counts[1], p.pps_counts[2], p.pps_counts[3]
        );
        let _ = writeln!(
            s,
            "  NMEA         {} RMC, {} GGA, {} with IMU words",
            p.rmc, p.gga, p.with_imu
        );
        for (label, r) in [("first RMC", &p.first_rmc), ("last RMC ", &p.last_rmc)] {
            if let Some(r) = r {
                let _ = writeln!(
                    s,
                    "  {label}    {} {} lat {:.7} lon {:.7} {:.1} kn",
                    r.time,
                    if r.valid { "A" } else { "V" },
                    r.lat_deg,
                    r.lon_deg,
                    r.speed_kn
                );
            }
        }
    }
    let listed = st.losses();
    let _ = writeln!(
        s,
        "  skipped      {}",
        if listed.is_empty() {
            "nothing".to_string()
        } else {
            listed.join(", ")
        }
    );
    s
}
