//! The main job: sweeps decoded from a capture, put on the trajectory's time base, placed, run
//! through the stages and written, in three threads joined by bounded queues (decode | place
//! and stages | write), with placing and encoding spread over rayon's pool. Output order is
//! capture order whatever the thread count, so the bytes are too.

use std::sync::mpsc::{sync_channel, Receiver, SyncSender};
use std::time::{Duration, Instant};

use gnss::Trajectory;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use timebase::GpsTime;

use crate::config::PipelineConfig;
use crate::place::{Placed, Placer};
use crate::source::SweepSource;
use crate::stages::{Chunk, PointTest, Stage, StageFrame};
use crate::time_sync::LidarClock;
use crate::track::PoseTrack;
use crate::writer::{Encoded, LasWriter};
use crate::{Error, Result};

/// Chunks in flight between two threads: enough to keep every thread busy, few enough that
/// memory stays a few chunks of points whatever the input's size.
const QUEUE_CHUNKS: usize = 2;

/// Encoded chunks queued for the write thread: more than [`QUEUE_CHUNKS`], so that the other
/// threads go on through a stall of the disk (a chunk of records is about 8 MB).
const WRITE_QUEUE_CHUNKS: usize = 8;

/// How far the run has got, for a progress bar.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Progress {
    /// The pass under way, from 1: with the estimator, pass 1 registers every sweep and
    /// solves the poses and pass 2 writes the cloud; without it, pass 1 writes the cloud.
    pub pass: u8,
    /// Passes of the run (2 with the estimator, else 1).
    pub passes: u8,
    /// Input points read so far in this pass.
    pub points_in: u64,
    /// Share of the trajectory's time span this pass has covered, 0..1.
    pub done: f64,
}

impl Progress {
    /// Share of the whole run done, 0..1, counting each pass alike.
    ///
    /// ```
    /// use lidarfuse_fusion::report::Progress;
    /// let halfway_through_the_cloud = Progress { pass: 2, passes: 2, points_in: 0, done: 0.5 };
    /// assert_eq!(halfway_through_the_cloud.overall(), 0.75);
    /// ```
    pub fn overall(&self) -> f64 {
        let passes = f64::from(self.passes.max(1));
        ((f64::from(self.pass.max(1)) - 1.0 + self.done) / passes).clamp(0.0, 1.0)
    }
}

/// Figures of one stage.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StageReport {
    /// The stage's name.
    pub name: String,
    /// Which points it filtered.
    pub frame: String,
    /// Points that went in.
    pub points_in: u64,
    /// Points that came out.
    pub points_out: u64,
    /// Points it marked with a class instead of removing them (the outlier stage's noise).
    pub marked: u64,
    /// Time spent in it, seconds: wall clock for a stage run on its own; 0 for the per-point
    /// sensor stages that open the list ([`Stage::point_test`]), which the decoder runs on
    /// each point as it decodes it: their time is part of the decoding's.
    pub seconds: f64,
}

/// What a run did: counts and time per step.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ProcessReport {
    /// Sweeps read.
    pub sweeps: u64,
    /// Sweeps dropped because the trajectory does not cover them (never placed at a stale pose).
    pub sweeps_outside: u64,
    /// Sweeps dropped by stages (sweep selection).
    pub sweeps_dropped: u64,
    /// Points in the sweeps read.
    pub points_in: u64,
    /// Points in the sweeps outside the trajectory, of those the sensor-frame point tests
    /// that open the stage list kept (they run on every point as it is decoded).
    pub points_outside: u64,
    /// Points without a pose (fired outside the trajectory in a sweep straddling its end).
    pub unposed: u64,
    /// Sweeps levelled against the ground.
    pub sweeps_levelled: u64,
    /// Points written.
    pub written: u64,
    /// The stages, in order.
    pub stages: Vec<StageReport>,
    /// Seconds decoding (the decode thread's busy time).
    pub decode_seconds: f64,
    /// Seconds placing points (wall clock, in parallel; with no cloud stage, encoding too).
    pub place_seconds: f64,
    /// Seconds encoding records (wall clock, in parallel).
    pub encode_seconds: f64,
    /// Seconds writing (the write thread's busy time; LAZ compression is here).
    pub write_seconds: f64,
    /// How well the placed sweeps agree with those a second before (see
    /// `crate::consistency`): a figure of trust that needs no truth.
    pub consistency: crate::consistency::Consistency,
    /// Where the drive passed a place again, how far the passes disagree (see
    /// `crate::revisit`).
    #[serde(default)]
    pub revisits: crate::revisit::Revisits,
}

/// Runs the pipeline: `sweeps` (a capture's sweeps, in order: a [`vlp16::SweepReader`], or
/// any iterator of sweeps through [`crate::source::FromSweeps`]) placed with the estimator's
/// `poses` (else with `trajectory`, the track attitude and the ground) and written through
/// `out`. `vertical_deg` is each laser's vertical angle (the LAS `vertical_angle_deg`).
/// `progress` is called after each chunk.
///
/// Sweeps wholly outside the trajectory are dropped and counted; if none overlaps it, the run
/// is [`Error::NoOverlap`]. A decoding error stops the run with the decoder's message.
pub fn process<S>(
    sweeps: S,
    trajectory: &Trajectory,
    poses: Option<&PoseTrack>,
    config: &PipelineConfig,
    vertical_deg: &[f64],
    out: &mut LasWriter,
    progress: &(dyn Fn(Progress) + Sync),
) -> Result<ProcessReport>
where
    S: SweepSource,
{
    let pose_options = config.pose_options();
    let placer = Placer::new(trajectory, &pose_options, vertical_deg, poses)
        .classify_ground(config.output.classify_ground);
    let boresight = pose_options.extrinsics.boresight();
    let at = crate::stages::Anchor {
        origin_m: out.encoder().offset_m(),
        sensor_to_vehicle: std::array::from_fn(|i| std::array::from_fn(|j| boresight[(i, j)])),
    };
    let mut stages = config
        .stage
        .iter()
        .map(|s| s.build(&at))
        .collect::<Result<Vec<_>>>()?;
    check_order(&stages)?;
    // The per-point stages that open the list run inside the decoder, on each point before it
    // is stored, instead of as passes over whole sweeps or chunks.
    let tests: Vec<PointTest> = stages.iter().map_while(|s| s.point_test()).collect();
    let mut report = ProcessReport {
        stages: stages
            .iter()
            .map(|s| StageReport {
                name: s.name().into(),
                frame: format!("{:?}", s.frame()).to_lowercase(),
                points_in: 0,
                points_out: 0,
                marked: 0,
                seconds: 0.0,
            })
            .collect(),
        ..Default::default()
    };
    let clock = LidarClock::new(config.time.lidar_offset_s);
    let span = (trajectory.start(), trajectory.end());
    let chunk_sweeps = config.run.chunk_sweeps.max(1);
    let encoder = out.encoder();
    let mut tracker = crate::self_check::SelfCheck::default();

    std::thread::scope(|scope| -> Result<()> {
        let (chunk_tx, chunk_rx) = sync_channel::<Result<Read>>(QUEUE_CHUNKS);
        let (enc_tx, enc_rx) = sync_channel::<Vec<Encoded>>(WRITE_QUEUE_CHUNKS);
        let tests = &tests;
        let decoder =
            scope.spawn(move || decode(sweeps, clock, span, chunk_sweeps, tests, chunk_tx));
        let writer = scope.spawn(move || write(enc_rx, out));
        let mut result = Ok(());
        for read in chunk_rx.iter() {
            let read = match read {
                Ok(r) => r,
                Err(e) => {
                    result = Err(e);
                    break;
                }
            };
            report.sweeps += read.sweeps;
            report.sweeps_outside += read.sweeps_outside;
            report.points_in += read.points_in;
            report.points_outside += read.points_outside;
            read.tested.add_to(&mut report.stages[..tests.len()]);
            let last_time = read.chunk.sweeps.last().and_then(|f| f.last_time);
            let tested = tests.len();
            let encoded = match run_chunk(
                read.chunk,
                &placer,
                &mut stages,
                tested,
                &mut report,
                &encoder,
                &mut tracker,
            ) {
                Ok(e) => e,
                Err(e) => {
                    result = Err(e);
                    break;
                }
            };
            if enc_tx.send(encoded).is_err() {
                break;
            }
            let passes = 1 + u8::from(poses.is_some());
            progress(Progress {
                pass: passes,
                passes,
                points_in: report.points_in,
                done: last_time.map_or(0.0, |t| share(t, span)),
            });
        }
        if result.is_ok() {
            // The stages that hold sweeps back hand them out, each through the stages after it.
            let tail = finish(&mut stages, &mut report, &encoder);
            match tail {
                Ok(e) => {
                    let _ = enc_tx.send(e);
                }
                Err(e) => result = Err(e),
            }
        }
        drop(enc_tx);
        drop(chunk_rx);
        let decoded = decoder.join().unwrap_or(Duration::ZERO);
        let written = writer.join().unwrap_or_else(|_| {
            Err(Error::Input {
                message: "the write thread failed".into(),
            })
        });
        report.decode_seconds = decoded.as_secs_f64();
        match written {
            Ok((points, busy)) => {
                report.written = points;
                report.write_seconds = busy.as_secs_f64();
            }
            Err(e) => {
                if result.is_ok() {
                    result = Err(e);
                }
            }
        }
        result
    })?;
    (report.consistency, report.revisits) = tracker.finish();
    for (r, s) in report.stages.iter_mut().zip(&stages) {
        r.marked = s.marked();
    }
    if report.sweeps > 0 && report.sweeps_outside == report.sweeps {
        return Err(Error::NoOverlap {
            sweeps: report.sweeps,
            start: span.0.to_utc().to_string(),
            end: span.1.to_utc().to_string(),
        });
    }
    Ok(report)
}

/// Share of `span` before `t`, 0..1.
pub(crate) fn share(t: GpsTime, (start, end): (GpsTime, GpsTime)) -> f64 {
    let total = (end.as_nanos() - start.as_nanos()).max(1) as f64;
    ((t.as_nanos() - start.as_nanos()) as f64 / total).clamp(0.0, 1.0)
}

/// Sensor-frame stages must come before the cloud stages: they filter points before placing.
fn check_order(stages: &[Box<dyn Stage>]) -> Result<()> {
    let mut cloud: Option<&str> = None;
    for s in stages {
        match (s.frame(), cloud) {
            (StageFrame::Cloud, None) => cloud = Some(s.name()),
            (StageFrame::Sensor, Some(c)) => {
                return Err(Error::Config {
                    message: format!(
                        "stage {} works on sensor-frame points and must come before the cloud stage {c}",
                        s.name()
                    ),
                })
            }
            _ => {}
        }
    }
    Ok(())
}

/// A chunk as the decode thread hands it over, with the counts of what it dropped.
struct Read {
    chunk: Chunk,
    sweeps: u64,
    sweeps_outside: u64,
    points_in: u64,
    points_outside: u64,
    /// What the leading per-point stages did to its sweeps.
    tested: Tested,
}

/// The decode thread: sweeps read (their points tested by `tests` as they are decoded),
/// shifted by the LiDAR time offset, those outside the trajectory dropped, grouped into
/// chunks. Returns its busy time.
fn decode<S>(
    mut sweeps: S,
    clock: LidarClock,
    (start, end): (GpsTime, GpsTime),
    chunk_sweeps: usize,
    tests: &[PointTest],
    tx: SyncSender<Result<Read>>,
) -> Duration
where
    S: SweepSource,
{
    let mut busy = Duration::ZERO;
    let mut t0 = Instant::now();
    let new_read = || Read {
        chunk: Chunk::default(),
        sweeps: 0,
        sweeps_outside: 0,
        points_in: 0,
        points_outside: 0,
        tested: Tested::new(tests.len()),
    };
    let mut read = new_read();
    // What the tests did since the last chunk was handed over: a chunk is complete when the
    // next begins, but its counts may hold a few points decoded ahead for the next.
    let mut tested = Tested::new(tests.len());
    let hand_over = |read: &mut Read, tested: &mut Tested| {
        let t = std::mem::replace(tested, Tested::new(tests.len()));
        read.points_in += t.dropped.iter().sum::<u64>();
        read.tested.add(&t);
    };
    loop {
        let next = if tests.is_empty() {
            sweeps.next_sweep(&mut |_| true)
        } else {
            sweeps.next_sweep(&mut |p| tested.test(tests, p, clock))
        };
        let Some(sweep) = next else { break };
        let mut sweep = match sweep {
            Ok(f) => f,
            Err(e) => {
                let _ = tx.send(Err(Error::Input {
                    message: e.to_string(),
                }));
                return busy;
            }
        };
        clock.sweep(&mut sweep);
        read.sweeps += 1;
        read.points_in += sweep.points.len() as u64;
        let (Some(first), Some(last)) = (sweep.first_time, sweep.last_time) else {
            continue;
        };
        if last < start || first > end {
            read.sweeps_outside += 1;
            read.points_outside += sweep.points.len() as u64;
            continue;
        }
        read.chunk.sweeps.push(sweep);
        if read.chunk.sweeps.len() >= chunk_sweeps {
            hand_over(&mut read, &mut tested);
            busy += t0.elapsed();
            #[cfg(test)]
            crate::test_util::pace::wait(&crate::test_util::pace::DECODE_US);
            if tx
                .send(Ok(std::mem::replace(&mut read, new_read())))
                .is_err()
            {
                return busy;
            }
            t0 = Instant::now();
        }
    }
    hand_over(&mut read, &mut tested);
    busy += t0.elapsed();
    let _ = tx.send(Ok(read));
    busy
}

/// Sensor stages, placing, cloud stages and encoding of one chunk. The first `tested`
/// stages (per-point tests) already ran inside the decoder.
fn run_chunk(
    mut chunk: Chunk,
    placer: &Placer<'_>,
    stages: &mut [Box<dyn Stage>],
    tested: usize,
    report: &mut ProcessReport,
    encoder: &crate::writer::Encoder,
    tracker: &mut crate::self_check::SelfCheck,
) -> Result<Vec<Encoded>> {
    use crate::consistency::Sample;
    let split = stages
        .iter()
        .position(|s| s.frame() == StageFrame::Cloud)
        .unwrap_or(stages.len());
    let sweeps_before = chunk.sweeps.len();
    run_stages(
        &mut chunk,
        stages,
        tested..split,
        Chunk::sensor_points,
        report,
    );
    report.sweeps_dropped += (sweeps_before - chunk.sweeps.len()) as u64;
    let t = Instant::now();
    if split == stages.len() {
        // No cloud stage: each sweep is encoded as soon as it is placed, while it is in cache.
        let done: Vec<_> = chunk
            .sweeps
            .par_iter()
            .map(|f| {
                let mut records = Encoded::with_capacity(f.points.len());
                let mut failed = Ok(());
                // The points of a sweep the self-consistency samples, kept as placed.
                let sampled = match (f.first_time, f.last_time) {
                    (Some(a), Some(b)) => crate::consistency::sampled(a, b),
                    _ => false,
                };
                let mut kept = Vec::new();
                let p = placer.place_each(f, |o| {
                    if failed.is_ok() {
                        failed = encoder.push(o, &mut records);
                    }
                    if sampled {
                        kept.push(o.xyz_m);
                    }
                });
                let sample = match (f.first_time, f.last_time, p.origin_m) {
                    (Some(a), Some(b), Some(o)) if sampled => Sample::of(a, b, o, kept.into_iter()),
                    _ => None,
                };
                (p, failed.map(|()| records), sample)
            })
            .collect();
        report.place_seconds += t.elapsed().as_secs_f64();
        let mut out = Vec::with_capacity(done.len());
        let mut samples = Vec::new();
        for (placed, e, sample) in done {
            report.unposed += placed.unposed;
            report.sweeps_levelled += u64::from(placed.tilt.is_some());
            out.push(e.map_err(|message| Error::Input { message })?);
            samples.extend(sample);
        }
        tracker.add_all(samples);
        return Ok(out);
    }
    chunk.placed = chunk.sweeps.par_iter().map(|f| placer.place(f)).collect();
    let samples = chunk
        .sweeps
        .iter()
        .zip(&chunk.placed)
        .filter_map(|(f, p)| Sample::of_placed(f.first_time?, f.last_time?, p))
        .collect();
    tracker.add_all(samples);
    chunk.sweeps.clear();
    report.place_seconds += t.elapsed().as_secs_f64();
    for p in &chunk.placed {
        report.unposed += p.unposed;
        report.sweeps_levelled += u64::from(p.tilt.is_some());
    }
    let all = stages.len();
    run_stages(&mut chunk, stages, split..all, Chunk::placed_points, report);
    encode(&chunk.placed, encoder, report)
}

/// What the leading per-point sensor stages ([`Stage::point_test`]), run inside the decoder,
/// did to a run of sweeps.
struct Tested {
    /// Points tested.
    points_in: u64,
    /// Points each test dropped (the first it failed).
    dropped: Vec<u64>,
}

impl Tested {
    /// Nothing yet, for `stages` tests.
    fn new(stages: usize) -> Tested {
        Tested {
            points_in: 0,
            dropped: vec![0; stages],
        }
    }

    /// Whether `tests` keep `p`, a point as decoded (before `clock` puts it on the
    /// trajectory's time base, which a time window tests).
    #[inline]
    fn test(&mut self, tests: &[PointTest], p: &vlp16::Point, clock: LidarClock) -> bool {
        self.points_in += 1;
        let failed = if clock.is_identity() {
            PointTest::first_failed(tests, p)
        } else {
            PointTest::first_failed(tests, &clock.point(p))
        };
        match failed {
            Some(i) => {
                self.dropped[i] += 1;
                false
            }
            None => true,
        }
    }

    /// Adds `other`'s counts to these.
    fn add(&mut self, other: &Tested) {
        self.points_in += other.points_in;
        for (d, o) in self.dropped.iter_mut().zip(&other.dropped) {
            *d += o;
        }
    }

    /// Adds the counts to the stages' reports.
    fn add_to(&self, reports: &mut [StageReport]) {
        let mut n = self.points_in;
        for (r, d) in reports.iter_mut().zip(&self.dropped) {
            r.points_in += n;
            n -= d;
            r.points_out += n;
        }
    }
}

/// The stages `which` on `chunk`, each timed and its points counted in and out with `count`
/// (sensor points for sensor-frame stages, placed points for cloud stages).
fn run_stages(
    chunk: &mut Chunk,
    stages: &mut [Box<dyn Stage>],
    which: std::ops::Range<usize>,
    count: fn(&Chunk) -> u64,
    report: &mut ProcessReport,
) {
    for i in which {
        let t = Instant::now();
        let n_in = count(chunk);
        stages[i].process(chunk);
        let r = &mut report.stages[i];
        r.points_in += n_in;
        r.points_out += count(chunk);
        r.seconds += t.elapsed().as_secs_f64();
    }
}

/// At the end: each stage's held sweeps through the stages after it, in order.
fn finish(
    stages: &mut [Box<dyn Stage>],
    report: &mut ProcessReport,
    encoder: &crate::writer::Encoder,
) -> Result<Vec<Encoded>> {
    let mut tail: Vec<Placed> = Vec::new();
    for i in 0..stages.len() {
        let mut chunk = Chunk::default();
        stages[i].finish(&mut chunk);
        let held = chunk.placed_points();
        report.stages[i].points_out += held;
        let all = stages.len();
        run_stages(&mut chunk, stages, i + 1..all, Chunk::placed_points, report);
        tail.extend(chunk.placed);
    }
    encode(&tail, encoder, report)
}

/// Records of each placed sweep, in parallel, in order.
fn encode(
    placed: &[Placed],
    encoder: &crate::writer::Encoder,
    report: &mut ProcessReport,
) -> Result<Vec<Encoded>> {
    let t = Instant::now();
    let encoded = placed
        .par_iter()
        .map(|p| encoder.encode(&p.points))
        .collect::<std::result::Result<Vec<_>, String>>()
        .map_err(|message| Error::Input { message })?;
    report.encode_seconds += t.elapsed().as_secs_f64();
    Ok(encoded)
}

/// The write thread: records appended in the order they come. Returns the points written and
/// its busy time.
fn write(rx: Receiver<Vec<Encoded>>, out: &mut LasWriter) -> Result<(u64, Duration)> {
    let mut busy = Duration::ZERO;
    let mut points = 0;
    for chunk in rx.iter() {
        #[cfg(test)]
        crate::test_util::pace::wait(&crate::test_util::pace::WRITE_US);
        let t = Instant::now();
        points += chunk.iter().map(|e| e.len() as u64).sum::<u64>();
        out.write_runs(chunk)?;
        busy += t.elapsed();
    }
    Ok((points, busy))
}
