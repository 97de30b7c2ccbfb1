//! Helpers shared by the test modules.

use std::path::PathBuf;

use lidarfuse::vlp16::{Options, Sweep, SweepReader};

/// Runs the `lidarfuse` binary with `args`.
pub fn lidarfuse(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_lidarfuse"))
        .args(args)
        .output()
        .expect("run lidarfuse")
}

/// Captured output as text.
pub fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

/// A file under `../shared/data/real/`.
pub fn real(rel: &str) -> PathBuf {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../../shared/data/real")
        .join(rel);
    assert!(
        p.exists(),
        "test data missing: {} (../shared must sit beside the repository)",
        p.display()
    );
    p
}

/// Every sweep of a capture file.
pub fn sweeps(path: &std::path::Path, options: &Options) -> Vec<Sweep> {
    let mut r = SweepReader::open(path, options).unwrap_or_else(|e| panic!("{e}"));
    let mut v = Vec::new();
    while let Some(f) = r.next_sweep().unwrap_or_else(|e| panic!("{e}")) {
        v.push(f);
    }
    v
}

/// A scratch directory for one test, removed and re-created.
pub fn scratch(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Reads x, y, z of a binary PCD v0.7 file (the fields must start with x y z as f32).
pub fn read_pcd_xyz(path: &std::path::Path) -> Vec<[f32; 3]> {
    let bytes = std::fs::read(path).unwrap();
    let mut pos = 0;
    let mut sizes: Vec<usize> = Vec::new();
    let mut points = 0usize;
    loop {
        let end = pos + bytes[pos..].iter().position(|&b| b == b'\n').unwrap();
        let line = std::str::from_utf8(&bytes[pos..end]).unwrap();
        pos = end + 1;
        let mut w = line.split_whitespace();
        match w.next() {
            Some("SIZE") => sizes = w.map(|s| s.parse().unwrap()).collect(),
            Some("POINTS") => points = w.next().unwrap().parse().unwrap(),
            Some("DATA") => {
                assert_eq!(w.next(), Some("binary"));
                break;
            }
            _ => {}
        }
    }
    let stride: usize = sizes.iter().sum();
    (0..points)
        .map(|i| {
            let at = pos + i * stride;
            let f = |k: usize| {
                f32::from_le_bytes(bytes[at + 4 * k..at + 4 * k + 4].try_into().unwrap())
            };
            [f(0), f(1), f(2)]
        })
        .collect()
}

/// Distances from each reference point to its nearest candidate (a 5 cm hash grid: distances
/// above 5 cm are reported as infinity).
pub fn nearest_distances(reference: &[[f32; 3]], candidates: &[[f32; 3]]) -> Vec<f64> {
    use std::collections::HashMap;
    const CELL: f32 = 0.05;
    let key = |p: &[f32; 3]| {
        (
            (p[0] / CELL).floor() as i32,
            (p[1] / CELL).floor() as i32,
            (p[2] / CELL).floor() as i32,
        )
    };
    let mut grid: HashMap<(i32, i32, i32), Vec<[f32; 3]>> = HashMap::new();
    for c in candidates {
        grid.entry(key(c)).or_default().push(*c);
    }
    reference
        .iter()
        .map(|r| {
            let (kx, ky, kz) = key(r);
            let mut best = f64::INFINITY;
            for dx in -1..=1 {
                for dy in -1..=1 {
                    for dz in -1..=1 {
                        for c in grid.get(&(kx + dx, ky + dy, kz + dz)).into_iter().flatten() {
                            let d = ((r[0] - c[0]) as f64).powi(2)
                                + ((r[1] - c[1]) as f64).powi(2)
                                + ((r[2] - c[2]) as f64).powi(2);
                            best = best.min(d.sqrt());
                        }
                    }
                }
            }
            if best > CELL as f64 {
                f64::INFINITY
            } else {
                best
            }
        })
        .collect()
}

/// A VLP-16-style data packet: `azimuths` per block (0.01 degree), `ts_us` past the hour,
/// `mode` and `product` bytes, and `(distance counts, reflectivity)` from `fill(block, channel)`.
pub fn data_packet(
    azimuths: [u16; 12],
    ts_us: u32,
    mode: u8,
    product: u8,
    fill: impl Fn(usize, usize) -> (u16, u8),
) -> Vec<u8> {
    use lidarfuse::vlp16::raw::layout::*;
    let mut p = vec![0u8; DATA_PACKET_LEN];
    for (b, azimuth) in azimuths.iter().enumerate().take(BLOCKS) {
        let at = b * BLOCK_LEN;
        p[at..at + 2].copy_from_slice(&BLOCK_FLAG.to_le_bytes());
        p[at + BLOCK_AZIMUTH..at + BLOCK_AZIMUTH + 2].copy_from_slice(&azimuth.to_le_bytes());
        for c in 0..CHANNELS {
            let (d, r) = fill(b, c);
            let o = at + BLOCK_CHANNELS + c * CHANNEL_LEN;
            p[o..o + 2].copy_from_slice(&d.to_le_bytes());
            p[o + 2] = r;
        }
    }
    p[TIMESTAMP..TIMESTAMP + 4].copy_from_slice(&ts_us.to_le_bytes());
    p[RETURN_MODE] = mode;
    p[PRODUCT_ID] = product;
    p
}

/// A position packet with `ts_us`, a PPS state byte and an NMEA sentence.
pub fn position_packet(ts_us: u32, pps: u8, nmea: &str) -> Vec<u8> {
    use lidarfuse::vlp16::raw::layout::*;
    let mut p = vec![0u8; POSITION_PACKET_LEN];
    p[POSITION_TIMESTAMP..POSITION_TIMESTAMP + 4].copy_from_slice(&ts_us.to_le_bytes());
    p[POSITION_PPS] = pps;
    p[POSITION_NMEA..POSITION_NMEA + nmea.len()].copy_from_slice(nmea.as_bytes());
    p
}

/// `$body*hh` with the NMEA checksum.
pub fn nmea(body: &str) -> String {
    let sum = body.bytes().fold(0u8, |a, b| a ^ b);
    format!("${body}*{sum:02X}\r\n")
}

/// A classic little-endian microsecond pcap of Ethernet/IPv4/UDP frames:
/// `(capture time in UNIX microseconds, destination port, payload)`.
pub fn pcap(records: &[(i64, u16, Vec<u8>)]) -> Vec<u8> {
    let mut out = Vec::new();
    out.extend_from_slice(&0xA1B2_C3D4u32.to_le_bytes());
    out.extend_from_slice(&2u16.to_le_bytes());
    out.extend_from_slice(&4u16.to_le_bytes());
    out.extend_from_slice(&[0; 8]);
    out.extend_from_slice(&65535u32.to_le_bytes());
    out.extend_from_slice(&1u32.to_le_bytes());
    for (t_us, port, payload) in records {
        let mut f = vec![0xFFu8; 6];
        f.extend_from_slice(&[0x60, 0x76, 0x88, 0, 0, 1, 0x08, 0x00]);
        let total = (20 + 8 + payload.len()) as u16;
        f.extend_from_slice(&[0x45, 0]);
        f.extend_from_slice(&total.to_be_bytes());
        f.extend_from_slice(&[
            0, 0, 0x40, 0, 64, 17, 0, 0, 192, 168, 1, 201, 255, 255, 255, 255,
        ]);
        f.extend_from_slice(&port.to_be_bytes());
        f.extend_from_slice(&port.to_be_bytes());
        f.extend_from_slice(&((8 + payload.len()) as u16).to_be_bytes());
        f.extend_from_slice(&[0, 0]);
        f.extend_from_slice(payload);
        out.extend_from_slice(&((t_us / 1_000_000) as u32).to_le_bytes());
        out.extend_from_slice(&((t_us % 1_000_000) as u32).to_le_bytes());
        out.extend_from_slice(&(f.len() as u32).to_le_bytes());
        out.extend_from_slice(&(f.len() as u32).to_le_bytes());
        out.extend_from_slice(&f);
    }
    out
}

/// Decodes an in-memory capture completely: sweeps and the reader's final state.
pub fn decode_bytes<'a>(
    bytes: &'a [u8],
    options: &Options,
) -> (Vec<Sweep>, lidarfuse::vlp16::Stats, SweepReader<'a>) {
    let mut r =
        SweepReader::from_slice("synthetic.pcap", bytes, options).unwrap_or_else(|e| panic!("{e}"));
    let mut v = Vec::new();
    while let Some(f) = r.next_sweep().unwrap_or_else(|e| panic!("{e}")) {
        v.push(f);
    }
    let s = r.stats();
    (v, s, r)
}

/// A small seeded generator (xorshift64*), so failures reproduce. The seed must not be 0.
pub struct Rng(pub u64);

impl Rng {
    /// The next 64 random bits.
    pub fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }

    /// Uniform in `0..n`.
    pub fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }

    /// Uniform in `[0, 1)`.
    pub fn uniform(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Standard normal (Box-Muller).
    pub fn normal(&mut self) -> f64 {
        let (u1, u2) = (self.uniform().max(1e-300), self.uniform());
        (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
    }
}

/// Byte offsets of the packet records (classic pcap, little-endian) or blocks (pcapng) of a
/// capture, for tests that spoil chosen records.
pub fn record_offsets(bytes: &[u8]) -> Vec<usize> {
    let u32_at = |at: usize| u32::from_le_bytes(bytes[at..at + 4].try_into().unwrap()) as usize;
    let ng = u32_at(0) == 0x0A0D_0D0A;
    let (mut at, mut v) = (if ng { 0 } else { 24 }, Vec::new());
    while at + 16 <= bytes.len() {
        v.push(at);
        at += if ng {
            u32_at(at + 4)
        } else {
            16 + u32_at(at + 8)
        };
    }
    v
}

/// Runs the `lidarfuse` binary with `args`, which must be refused as bad input (exit status
/// 1); its standard error.
pub fn refused(args: &[&str]) -> String {
    let o = lidarfuse(args);
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{args:?}: {err}");
    err
}

/// Runs the `lidarfuse` binary with `args`, which must succeed; its output.
pub fn ran(args: &[&str]) -> std::process::Output {
    let o = lidarfuse(args);
    assert!(o.status.success(), "{args:?}: {}", text(&o.stderr));
    o
}

/// `lidarfuse simulate SIM_ARGS -o DIR/sim`, then `process` of its capture with the logs
/// `gnss` (file names in the simulation) into `DIR/CLOUD`: the process run's output.
pub fn simulate_and_process(
    dir: &std::path::Path,
    sim_args: &[&str],
    gnss: &[&str],
    cloud: &str,
) -> std::process::Output {
    let sim = dir.join("sim");
    let p = |x: &std::path::Path| x.to_str().unwrap().to_string();
    let mut args = vec!["simulate".to_string()];
    args.extend(sim_args.iter().map(|a| a.to_string()));
    args.extend(["-o".into(), p(&sim)]);
    ran(&args.iter().map(String::as_str).collect::<Vec<_>>());
    let mut args = vec!["process".to_string(), p(&sim.join("capture.pcap"))];
    for g in gnss {
        args.extend(["--gnss".into(), p(&sim.join(g))]);
    }
    args.extend(["-o".into(), p(&dir.join(cloud))]);
    ran(&args.iter().map(String::as_str).collect::<Vec<_>>())
}

/// A PNG decoded: its pixels (rows of `width * channels` bytes), size, and text chunks.
pub struct Png {
    pub pixels: Vec<u8>,
    pub width: usize,
    pub height: usize,
    pub channels: usize,
    pub texts: Vec<(String, String)>,
}

/// Decodes the PNG at `path` (the `png` crate).
pub fn read_png(path: &std::path::Path) -> Png {
    let file = std::fs::File::open(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut reader = png::Decoder::new(std::io::BufReader::new(file))
        .read_info()
        .unwrap();
    let texts = reader
        .info()
        .uncompressed_latin1_text
        .iter()
        .map(|t| (t.keyword.clone(), t.text.clone()))
        .collect();
    let mut pixels = vec![0; reader.output_buffer_size().unwrap()];
    let frame = reader.next_frame(&mut pixels).unwrap();
    Png {
        width: frame.width as usize,
        height: frame.height as usize,
        channels: frame.line_size / frame.width as usize,
        pixels,
        texts,
    }
}
