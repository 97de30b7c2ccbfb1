//! The accuracy suite: seeded scenarios across the axes a method must hold on (turn shapes
//! and radii, speeds of a cart and a car, mount heights, lever arms, a yawed sensor, scenes
//! from a dense street to an open field, RTK dropouts and float stretches in straights and in
//! turns), so that no accuracy claim rests on one drive. `scripts/accuracy-suite` simulates,
//! processes and scores each.
//!
//! Scenes other than the campus are laid out around the drive: buildings, parked cars and
//! poles along a street, trunks along a woodland path, a few poles in a field. Everything is
//! drawn from [`crate::rng::Rng`] streams keyed by the scenario, so a scenario is the same
//! bytes on every machine.

use gnss::Geodetic;

use crate::logs::RtkOptions;
use crate::path::{Path, PathFile, Resonance, Segment};
use crate::rng::Rng;
use crate::run::SimConfig;
use crate::scene::{Primitive, SceneFile, Shape};

/// One scenario: what to simulate and the mount `lidarfuse process` must be told.
#[derive(Clone, Debug)]
pub struct Scenario {
    /// Short name, used as a directory name.
    pub name: &'static str,
    /// What it tests, in a few words.
    pub about: &'static str,
    /// The scene.
    pub scene: SceneFile,
    /// The drive.
    pub path: PathFile,
    /// The rig, the receiver's outages, the seed.
    pub config: SimConfig,
    /// Which of the simulated logs a user of this rig has.
    pub logs: Logs,
}

/// The GNSS logs a scenario is processed with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Logs {
    /// The RTK receiver's NMEA and the phone's CSV.
    Both,
    /// The RTK receiver's alone.
    RtkOnly,
    /// The phone's alone (no survey receiver on the rig).
    PhoneOnly,
}

impl Logs {
    /// The file names in a simulation's directory, in the order `--gnss` is given them.
    ///
    /// ```
    /// use lidarfuse_sim::suite::Logs;
    /// assert_eq!(Logs::Both.files(), ["rtk.nmea", "phone.csv"]);
    /// assert_eq!(Logs::PhoneOnly.files(), ["phone.csv"]);
    /// ```
    pub fn files(self) -> &'static [&'static str] {
        use crate::run::names::{PHONE, RTK_NMEA};
        match self {
            Logs::Both => &[RTK_NMEA, PHONE],
            Logs::RtkOnly => &[RTK_NMEA],
            Logs::PhoneOnly => &[PHONE],
        }
    }
}

impl Scenario {
    /// The `lidarfuse process` flags a user of this rig gives: the lever arm and boresight
    /// as mounted, and `--platform car` when nobody pushes it.
    ///
    /// ```
    /// let s = lidarfuse_sim::suite::scenarios().into_iter().find(|s| s.name == "trees-yawed-sensor").unwrap();
    /// assert_eq!(s.process_flags(), "--lever-arm 0.2,0,0.3 --boresight 0,0,90 --platform cart");
    /// ```
    pub fn process_flags(&self) -> String {
        let m = &self.config.mount;
        let list = |v: [f64; 3]| format!("{},{},{}", v[0], v[1], v[2]);
        let motion = if self.config.lidar.operator.is_some() {
            "cart"
        } else {
            "car"
        };
        format!(
            "--lever-arm {} --boresight {} --platform {motion}",
            list(m.lever_arm_m),
            list(m.boresight_deg)
        )
    }
}

/// The kind of surroundings a scenario's scene is laid out as.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Surroundings {
    /// Buildings on both sides with gaps, parked cars, lamp posts.
    Street,
    /// Trunks at random distances either side, nothing flat.
    Trees,
    /// Ground and a pole every 40 m: little for a LiDAR to hold on to.
    Field,
}

/// The suite's scenarios, in a fixed order. Every one has a stationary start (the receiver
/// and the filter settle) and ends standing.
///
/// ```
/// let suite = lidarfuse_sim::suite::scenarios();
/// assert!(suite.len() >= 12);
/// let names: std::collections::BTreeSet<_> = suite.iter().map(|s| s.name).collect();
/// assert_eq!(names.len(), suite.len(), "names are unique");
/// ```
pub fn scenarios() -> Vec<Scenario> {
    let mut out = Vec::new();

    // The built-in walk, as the demo runs it.
    out.push(Scenario {
        name: "campus-default",
        about: "the built-in walk (circular turns)",
        scene: crate::default_scene(),
        path: crate::default_path(),
        config: SimConfig::default(),
        logs: Logs::Both,
    });

    // The built-in campus walked with turns whose curvature ramps in and out, the LiDAR 1.8 m
    // high, a turn that ends 2 s before the stop, a 15 s dropout in a turn.
    let v = 1.2;
    out.push(Scenario {
        name: "campus-ramped-turns",
        about: "clothoid turns, LiDAR 1.8 m, turn 2 s before the stop, 15 s dropout in a turn",
        scene: crate::default_scene(),
        path: walk(vec![
            stop(8.0),
            straight(30.0, v),
            curve(12.0, 32.0, 7.0, v),
            curve(-12.0, 32.0, 7.0, v),
            straight(2.0, v),
            curve(90.0, 5.0, 4.5, 1.0),
            straight(100.0, v),
            curve(90.0, 4.5, 4.0, 1.0),
            straight(2.4, v),
            stop(6.0),
        ]),
        config: SimConfig {
            seed: 2,
            mount: mount(1.8, [0.0, 0.0, 0.3], 0.0),
            rtk: rtk(&[[40.0, 52.0]], &[[68.0, 83.0]]),
            ..SimConfig::default()
        },
        logs: Logs::Both,
    });

    // Streets: walked, driven, through long dropouts.
    out.push(laid(
        "street-s-bends",
        "S-bends of 8 m radius, 15 s dropout in a bend",
        Surroundings::Street,
        walk(vec![
            stop(8.0),
            straight(20.0, v),
            curve(60.0, 8.0, 5.0, v),
            curve(-120.0, 8.0, 5.0, v),
            curve(60.0, 8.0, 5.0, v),
            straight(25.0, v),
            stop(5.0),
        ]),
        SimConfig {
            seed: 3,
            rtk: rtk(&[[58.0, 70.0]], &[[34.0, 49.0]]),
            ..SimConfig::default()
        },
    ));
    out.push(laid(
        "street-u-turn-early",
        "a U-turn in the first 10 s and one in the last 10 s, lever arm 0.4 m",
        Surroundings::Street,
        walk(vec![
            stop(4.0),
            straight(3.0, v),
            curve(180.0, 5.0, 3.0, 1.0),
            straight(70.0, v),
            curve(-180.0, 6.0, 3.0, 1.0),
            straight(2.0, v),
            stop(4.0),
        ]),
        SimConfig {
            seed: 4,
            mount: mount(1.5, [0.3, -0.25, 0.35], 0.0),
            rtk: rtk(&[[45.0, 55.0]], &[[30.0, 38.0]]),
            ..SimConfig::default()
        },
    ));
    out.push(laid(
        "street-car-10mps",
        "a car at 10 m/s, curves of 30 m, LiDAR 2.0 m, 20 s dropout in a curve",
        Surroundings::Street,
        drive(vec![
            stop(8.0),
            straight(150.0, 10.0),
            curve(90.0, 30.0, 20.0, 10.0),
            straight(200.0, 10.0),
            curve(-60.0, 30.0, 20.0, 8.0),
            straight(150.0, 10.0),
            stop(5.0),
        ]),
        SimConfig {
            seed: 5,
            mount: mount(2.0, [0.0, 0.5, 0.25], 0.0),
            rtk: rtk(&[], &[[28.0, 48.0]]),
            ..car()
        },
    ));
    out.push(laid(
        "street-car-15mps-loop",
        "a car at 15 m/s around a block, 15 m corners, LiDAR 2.2 m",
        Surroundings::Street,
        drive(vec![
            stop(6.0),
            straight(120.0, 15.0),
            curve(90.0, 15.0, 12.0, 8.0),
            straight(150.0, 15.0),
            curve(90.0, 15.0, 12.0, 8.0),
            straight(120.0, 15.0),
            curve(90.0, 15.0, 12.0, 8.0),
            straight(100.0, 12.0),
            stop(5.0),
        ]),
        SimConfig {
            seed: 6,
            mount: mount(2.2, [-0.2, 0.3, 0.2], 0.0),
            rtk: rtk(&[[40.0, 50.0]], &[[25.0, 30.0]]),
            ..car()
        },
    ));
    out.push(laid(
        "street-dropout-60s",
        "a 60 s dropout across two turns",
        Surroundings::Street,
        walk(vec![
            stop(8.0),
            straight(25.0, v),
            curve(90.0, 10.0, 6.0, v),
            straight(40.0, v),
            curve(-90.0, 10.0, 6.0, v),
            straight(30.0, v),
            stop(5.0),
        ]),
        SimConfig {
            seed: 7,
            rtk: rtk(&[], &[[30.0, 90.0]]),
            ..SimConfig::default()
        },
    ));
    out.push(laid(
        "street-slow-tight",
        "0.5 m/s with 4 m corners, a stop inside a turn, LiDAR 1.0 m",
        Surroundings::Street,
        walk(vec![
            stop(6.0),
            straight(8.0, 0.5),
            curve(45.0, 4.0, 2.0, 0.5),
            stop(4.0),
            curve(45.0, 4.0, 2.0, 0.5),
            straight(12.0, 0.5),
            curve(-90.0, 4.0, 2.0, 0.5),
            straight(6.0, 0.5),
            stop(4.0),
        ]),
        SimConfig {
            seed: 8,
            mount: mount(1.0, [0.0, 0.0, 0.4], 0.0),
            rtk: rtk(&[[30.0, 45.0]], &[]),
            ..SimConfig::default()
        },
    ));

    // Woodland: trunks only.
    out.push(laid(
        "trees-figure-eight",
        "a figure-eight of 10 m loops among trunks",
        Surroundings::Trees,
        walk(vec![
            stop(6.0),
            straight(10.0, v),
            curve(270.0, 10.0, 4.0, v),
            straight(14.0, v),
            curve(-270.0, 10.0, 4.0, v),
            straight(10.0, v),
            stop(4.0),
        ]),
        SimConfig {
            seed: 9,
            rtk: rtk(&[[70.0, 85.0]], &[[40.0, 50.0]]),
            ..SimConfig::default()
        },
    ));
    out.push(laid(
        "trees-yawed-sensor",
        "the sensor turned 90 degrees on the cart, a 12 m loop, 20 s dropout",
        Surroundings::Trees,
        walk(vec![
            stop(6.0),
            straight(15.0, v),
            curve(-300.0, 12.0, 5.0, v),
            straight(20.0, v),
            stop(4.0),
        ]),
        SimConfig {
            seed: 10,
            mount: mount(1.4, [0.2, 0.0, 0.3], 90.0),
            rtk: rtk(&[], &[[35.0, 55.0]]),
            ..SimConfig::default()
        },
    ));

    // Open fields: ground and a few poles.
    out.push(laid(
        "field-walk",
        "an open field, S-bends, RTK fixed throughout but one float stretch",
        Surroundings::Field,
        walk(vec![
            stop(6.0),
            straight(20.0, v),
            curve(-70.0, 12.0, 6.0, v),
            curve(70.0, 12.0, 6.0, v),
            straight(25.0, v),
            stop(4.0),
        ]),
        SimConfig {
            seed: 11,
            rtk: rtk(&[[45.0, 60.0]], &[]),
            ..SimConfig::default()
        },
    ));
    out.push(laid(
        "field-car-8mps",
        "a car at 8 m/s on an open field, 25 m curves",
        Surroundings::Field,
        drive(vec![
            stop(6.0),
            straight(80.0, 8.0),
            curve(120.0, 25.0, 15.0, 8.0),
            straight(120.0, 8.0),
            stop(4.0),
        ]),
        SimConfig {
            seed: 12,
            mount: mount(1.9, [0.0, -0.4, 0.2], 0.0),
            rtk: rtk(&[], &[[20.0, 28.0]]),
            ..car()
        },
    ));

    // Where the sensors mislead. A receiver that reports a fixed solution (its centimetre
    // sigmas) that is a metre off: as a jump in open sky, and drifting in slowly right after a
    // dropout.
    out.push(laid(
        "street-wrong-fix-jump",
        "a fixed solution 1.0 m off for 12 s (a jump in open sky), and 0.35 m off for 6 s",
        Surroundings::Street,
        walk(vec![
            stop(8.0),
            straight(30.0, v),
            curve(90.0, 9.0, 5.0, v),
            straight(45.0, v),
            curve(-60.0, 12.0, 5.0, v),
            straight(20.0, v),
            stop(5.0),
        ]),
        SimConfig {
            seed: 13,
            rtk: RtkOptions {
                wrong_fixes: vec![
                    wrong([30.0, 42.0], [0.6, -0.8, 0.1], 0.0),
                    wrong([75.0, 81.0], [-0.3, 0.15, -0.1], 0.0),
                ],
                ..rtk(&[], &[])
            },
            ..SimConfig::default()
        },
    ));
    out.push(laid(
        "street-wrong-fix-drift",
        "after a 15 s dropout, a fixed solution drifting 1.6 m off over 20 s, wrong for 30 s",
        Surroundings::Street,
        walk(vec![
            stop(8.0),
            straight(25.0, v),
            curve(-90.0, 10.0, 6.0, v),
            straight(50.0, v),
            curve(90.0, 10.0, 6.0, v),
            straight(25.0, v),
            stop(5.0),
        ]),
        SimConfig {
            seed: 14,
            rtk: RtkOptions {
                wrong_fixes: vec![wrong([40.0, 70.0], [-1.2, 1.0, 0.3], 20.0)],
                ..rtk(&[], &[[25.0, 40.0]])
            },
            ..SimConfig::default()
        },
    ));

    // Nearly empty: ground with ramps and a cross slope, eight posts, none on the way back.
    let field = walk(vec![
        stop(6.0),
        straight(90.0, v),
        curve(180.0, 8.0, 5.0, v),
        straight(90.0, v),
        stop(4.0),
    ]);
    out.push(Scenario {
        name: "field-ramps-empty",
        about: "an open field with 10 % ramps and a cross slope, eight posts, ground only on the way back, 15 s dropout",
        scene: ramped_field(&field, 15),
        path: field,
        config: SimConfig {
            seed: 15,
            rtk: rtk(&[], &[[95.0, 110.0]]),
            ..SimConfig::default()
        },
        logs: Logs::Both,
    });

    // A road-mapping mount: pitched down, turned round.
    out.push(laid(
        "street-pitched-mount",
        "the sensor pitched 25 degrees down and yawed 180 on the cart, 15 s dropout in a turn",
        Surroundings::Street,
        walk(vec![
            stop(6.0),
            straight(25.0, v),
            curve(90.0, 8.0, 5.0, v),
            straight(35.0, v),
            curve(90.0, 8.0, 5.0, v),
            straight(15.0, v),
            stop(4.0),
        ]),
        SimConfig {
            seed: 16,
            mount: crate::Mount {
                lidar_m: [0.0, 0.0, 1.6],
                boresight_deg: [0.0, -25.0, 180.0],
                lever_arm_m: [0.1, -0.1, 0.35],
            },
            rtk: rtk(&[], &[[40.0, 55.0]]),
            ..SimConfig::default()
        },
    ));

    // A car on a road: 18 m/s, radii of 60-200 m, 45 s without RTK (trees, a tunnel).
    out.push(laid(
        "road-car-18mps-outage",
        "a car at 18 m/s on radii of 200 m and 60 m, a 45 s RTK outage across a curve",
        Surroundings::Street,
        drive(vec![
            stop(6.0),
            straight(300.0, 18.0),
            curve(50.0, 200.0, 40.0, 18.0),
            straight(250.0, 18.0),
            curve(-80.0, 60.0, 30.0, 14.0),
            straight(300.0, 18.0),
            stop(5.0),
        ]),
        SimConfig {
            seed: 17,
            mount: mount(2.1, [0.3, 0.0, 0.25], 0.0),
            rtk: rtk(&[], &[[25.0, 70.0]]),
            ..car()
        },
    ));

    // Revisits: two laps of a block, the fixed solution's error correlated over 20 s.
    let mut laps = vec![stop(6.0)];
    (0..2).for_each(|_| laps.extend(block(24.0, 10.0, v)));
    laps.push(stop(4.0));
    out.push(laid(
        "street-two-laps",
        "two laps of a block (revisits), the fixed solution's error correlated over 20 s",
        Surroundings::Street,
        walk(laps),
        SimConfig {
            seed: 18,
            rtk: RtkOptions {
                fixed_bias: Some(crate::logs::FixedBias {
                    sigma_m: [0.015, 0.025],
                    tau_s: 20.0,
                }),
                ..rtk(&[], &[[100.0, 112.0]])
            },
            ..SimConfig::default()
        },
    ));

    // One log only.
    let streets = walk(vec![
        stop(8.0),
        straight(30.0, v),
        curve(90.0, 10.0, 6.0, v),
        straight(40.0, v),
        curve(-90.0, 10.0, 6.0, v),
        straight(20.0, v),
        stop(5.0),
    ]);
    out.push(Scenario {
        logs: Logs::PhoneOnly,
        ..laid(
            "street-phone-only",
            "a phone and no survey receiver",
            Surroundings::Street,
            streets.clone(),
            SimConfig {
                seed: 19,
                ..SimConfig::default()
            },
        )
    });
    out.push(Scenario {
        logs: Logs::RtkOnly,
        ..laid(
            "street-rtk-only",
            "the RTK receiver and no phone, a 15 s dropout in a turn",
            Surroundings::Street,
            streets,
            SimConfig {
                seed: 20,
                rtk: rtk(&[], &[[35.0, 50.0]]),
                ..SimConfig::default()
            },
        )
    });
    out
}

/// Drives of the suite's kinds in shapes, speeds, mounts and seeds the suite does not hold:
/// whether what was set on [`scenarios`] carries over. No constant of the pipeline was chosen
/// on them; `scripts/accuracy-suite` runs them with `SUITE_SET=held-out`.
///
/// ```
/// let held = lidarfuse_sim::suite::held_out();
/// assert!(held.iter().all(|h| h.name.starts_with("held-out-")));
/// assert!(held.iter().all(|h| lidarfuse_sim::suite::scenarios().iter().all(|s| s.name != h.name)));
/// ```
pub fn held_out() -> Vec<Scenario> {
    let v = 1.3;
    let mut out = Vec::new();
    out.push(laid(
        "held-out-wrong-fix-turn",
        "a fixed solution 0.5 m off for 20 s just after a turn, another drifting 0.8 m off over 12 s",
        Surroundings::Street,
        walk(vec![
            stop(7.0),
            straight(30.0, v),
            curve(-120.0, 12.0, 6.0, v),
            straight(45.0, v),
            curve(60.0, 15.0, 6.0, v),
            straight(30.0, v),
            stop(5.0),
        ]),
        SimConfig {
            seed: 101,
            rtk: RtkOptions {
                wrong_fixes: vec![
                    wrong([36.0, 56.0], [0.3, 0.4, 0.05], 0.0),
                    wrong([85.0, 100.0], [-0.5, -0.6, 0.2], 12.0),
                ],
                ..rtk(&[], &[])
            },
            ..SimConfig::default()
        },
    ));
    out.push(laid(
        "held-out-field-car-12mps",
        "a car at 12 m/s in an open field, curves of 100 m and 40 m, a 20 s dropout",
        Surroundings::Field,
        drive(vec![
            stop(6.0),
            straight(150.0, 12.0),
            curve(90.0, 100.0, 30.0, 12.0),
            straight(100.0, 12.0),
            curve(-120.0, 40.0, 20.0, 10.0),
            straight(120.0, 12.0),
            stop(5.0),
        ]),
        SimConfig {
            seed: 102,
            mount: mount(1.9, [0.0, -0.5, 0.25], 0.0),
            rtk: rtk(&[], &[[40.0, 60.0]]),
            ..car()
        },
    ));
    let square = || {
        let mut s = Vec::new();
        for _ in 0..4 {
            s.push(straight(30.0, v));
            s.push(curve(90.0, 5.0, 4.0, v));
        }
        s
    };
    let mut loops = vec![stop(6.0)];
    loops.extend(square());
    loops.extend(square());
    loops.push(stop(4.0));
    out.push(laid(
        "held-out-field-loop",
        "an open field walked round a square twice (revisits with only posts to see), 15 s float",
        Surroundings::Field,
        walk(loops),
        SimConfig {
            seed: 103,
            rtk: rtk(&[[60.0, 75.0]], &[]),
            ..SimConfig::default()
        },
    ));
    out.push(laid(
        "held-out-pitched-up",
        "the sensor pitched 15 degrees up and yawed 90 on the cart, a 20 s dropout on a straight",
        Surroundings::Street,
        walk(vec![
            stop(6.0),
            straight(40.0, v),
            curve(-90.0, 9.0, 5.0, v),
            straight(45.0, v),
            curve(-90.0, 9.0, 5.0, v),
            straight(20.0, v),
            stop(4.0),
        ]),
        SimConfig {
            seed: 104,
            mount: crate::Mount {
                lidar_m: [0.0, 0.0, 1.4],
                boresight_deg: [0.0, 15.0, 90.0],
                lever_arm_m: [-0.1, 0.1, 0.4],
            },
            rtk: rtk(&[], &[[30.0, 50.0]]),
            ..SimConfig::default()
        },
    ));
    out.push(laid(
        "held-out-road-car-outage",
        "a car at 12 m/s on radii of 120 m and 40 m, RTK lost for good after 30 s (the phone alone for the last 66 s)",
        Surroundings::Street,
        drive(vec![
            stop(6.0),
            straight(200.0, 12.0),
            curve(70.0, 120.0, 30.0, 12.0),
            straight(300.0, 12.0),
            curve(-90.0, 40.0, 20.0, 10.0),
            straight(250.0, 12.0),
            stop(5.0),
        ]),
        SimConfig {
            seed: 105,
            mount: mount(1.8, [0.2, 0.4, 0.3], 0.0),
            rtk: rtk(&[], &[[30.0, 100.0]]),
            ..car()
        },
    ));
    let mut laps = vec![stop(6.0)];
    (0..3).for_each(|_| laps.extend(block(20.0, 14.0, v)));
    laps.push(stop(4.0));
    out.push(laid(
        "held-out-three-laps",
        "three laps of a block, the fixed solution's error correlated over 30 s",
        Surroundings::Street,
        walk(laps),
        SimConfig {
            seed: 106,
            rtk: RtkOptions {
                fixed_bias: Some(crate::logs::FixedBias {
                    sigma_m: [0.02, 0.03],
                    tau_s: 30.0,
                }),
                ..rtk(&[], &[])
            },
            ..SimConfig::default()
        },
    ));
    out.push(Scenario {
        logs: Logs::RtkOnly,
        ..laid(
            "held-out-trees-rtk-only",
            "woodland with the RTK log alone, a 20 s dropout",
            Surroundings::Trees,
            walk(vec![
                stop(6.0),
                straight(35.0, v),
                curve(100.0, 10.0, 6.0, v),
                straight(40.0, v),
                curve(-60.0, 12.0, 6.0, v),
                straight(25.0, v),
                stop(4.0),
            ]),
            SimConfig {
                seed: 107,
                rtk: rtk(&[], &[[40.0, 60.0]]),
                ..SimConfig::default()
            },
        )
    });
    out
}

/// A turn by `angle_deg` (positive left) on `radius_m`, its curvature ramped over `ramp_m`.
fn curve(angle_deg: f64, radius_m: f64, ramp_m: f64, speed_mps: f64) -> Segment {
    Segment::Curve {
        angle_deg,
        radius_m,
        ramp_m,
        speed_mps,
    }
}

/// A straight of `length_m`.
fn straight(length_m: f64, speed_mps: f64) -> Segment {
    Segment::Straight {
        length_m,
        speed_mps,
    }
}

/// Standing still for `duration_s`.
fn stop(duration_s: f64) -> Segment {
    Segment::Stop { duration_s }
}

/// Drives of an hour, for the speed and memory of a long job rather than accuracy: laps of a
/// block at the suite's cart and car speeds, with a float stretch and a dropout every twenty
/// minutes or so, the scene laid out from one lap (each lap drives the same streets again).
/// Not in the accuracy suite (each is an hour of capture, 3.6 GB); `scripts/speed-ab` and
/// BENCHMARKS.md run them through `simulate --scenario NAME`.
///
/// ```
/// let long = lidarfuse_sim::suite::long_drives();
/// assert!(long.iter().all(|d| d.path.duration_s == Some(3600.0)));
/// ```
pub fn long_drives() -> Vec<Scenario> {
    const HOUR_S: f64 = 3600.0;
    // A start standing, then `lap` again and again for the hour.
    let looped = |lap: Vec<Segment>, shape: fn(Vec<Segment>) -> PathFile| {
        let one = shape(lap.clone());
        let lap_s = Path::new(one.clone()).map_or(60.0, |p| p.duration_s());
        let mut segments = vec![stop(6.0)];
        for _ in 0..(HOUR_S / lap_s).ceil() as usize {
            segments.extend(lap.iter().cloned());
        }
        let path = PathFile {
            duration_s: Some(HOUR_S),
            ..shape(segments)
        };
        (one, path)
    };
    let rtk = rtk(
        &[[1200.0, 1230.0], [2400.0, 2440.0]],
        &[[600.0, 630.0], [1800.0, 1845.0], [3000.0, 3020.0]],
    );
    let mut out = Vec::new();
    let (lap, path) = looped(block(24.0, 10.0, 1.3), walk);
    out.push(Scenario {
        name: "hour-cart-block",
        about: "an hour of a cart going round a block at 1.3 m/s",
        scene: surroundings(Surroundings::Street, &lap, 21),
        path,
        config: SimConfig {
            seed: 21,
            rtk: rtk.clone(),
            ..SimConfig::default()
        },
        logs: Logs::Both,
    });
    // One speed all round: the path's speed ramps at a change of speed would turn a corner
    // by more or less than its angle, and the laps would not close.
    let car_block: Vec<Segment> = [200.0, 120.0, 200.0, 120.0]
        .into_iter()
        .flat_map(|l| [straight(l, 12.0), curve(90.0, 40.0, 20.0, 12.0)])
        .collect();
    let (lap, path) = looped(car_block, drive);
    out.push(Scenario {
        name: "hour-car-block",
        about: "an hour of a car going round a block at 12 m/s, 40 m corners",
        scene: surroundings(Surroundings::Street, &lap, 22),
        path,
        config: SimConfig {
            seed: 22,
            mount: mount(2.0, [0.0, 0.3, 0.2], 0.0),
            rtk,
            ..car()
        },
        logs: Logs::Both,
    });
    out
}

/// One lap of a block `long_m` by `short_m` (metres of straight), left turns of 6 m radius.
fn block(long_m: f64, short_m: f64, speed_mps: f64) -> Vec<Segment> {
    [long_m, short_m, long_m, short_m]
        .into_iter()
        .flat_map(|l| [straight(l, speed_mps), curve(90.0, 6.0, 4.0, speed_mps)])
        .collect()
}

/// A cart walk: the default resonance, speed changes over 2 s.
fn walk(segments: Vec<Segment>) -> PathFile {
    PathFile {
        start_m: [0.0, 0.0],
        heading_deg: 0.0,
        segments,
        speed_change_s: 2.0,
        resonance: Resonance::default(),
        duration_s: None,
    }
}

/// A car drive: speed changes over 4 s, a small body roll and pitch at a car's frequencies.
fn drive(segments: Vec<Segment>) -> PathFile {
    PathFile {
        speed_change_s: 4.0,
        resonance: Resonance {
            pitch_deg: 0.3,
            pitch_hz: 1.3,
            roll_deg: 0.3,
            roll_hz: 0.9,
            reference_speed_mps: 10.0,
        },
        ..walk(segments)
    }
}

/// The default rig for a car: nobody pushing it.
fn car() -> SimConfig {
    let mut c = SimConfig::default();
    c.lidar.operator = None;
    c
}

/// LiDAR `height_m` above the ground, the lever arm (antenna minus LiDAR, vehicle frame,
/// metres), the sensor yawed `yaw_deg` against the vehicle.
fn mount(height_m: f64, lever_arm_m: [f64; 3], yaw_deg: f64) -> crate::Mount {
    crate::Mount {
        lidar_m: [0.0, 0.0, height_m],
        boresight_deg: [0.0, 0.0, yaw_deg],
        lever_arm_m,
    }
}

/// The default receiver with these float stretches and dropouts (seconds from the start).
fn rtk(float_spans: &[[f64; 2]], dropouts: &[[f64; 2]]) -> RtkOptions {
    RtkOptions {
        float_spans: float_spans.to_vec(),
        dropouts: dropouts.to_vec(),
        ..RtkOptions::default()
    }
}

/// A wrong fix over `span` (seconds from the start), `offset_m` off (ENU metres), reached over
/// `drift_s` seconds.
fn wrong(span: [f64; 2], offset_m: [f64; 3], drift_s: f64) -> crate::logs::WrongFix {
    crate::logs::WrongFix {
        span,
        offset_m,
        drift_s,
    }
}

/// An open field for a drive that goes north and comes back: flat ground, a 10 % ramp up to a
/// plateau 1.5 m high and a 10 % ramp down (both passes climb and descend them), eight poles beside the way out
/// and none beside the way back (which runs 16 m to the east, within their view).
fn ramped_field(path: &PathFile, seed: u64) -> SceneFile {
    let mut scene = surroundings(Surroundings::Field, path, seed);
    scene.primitives.retain(|p| p.name == "ground");
    let patch = |name: &str, y_m: [f64; 2], z_m: f64, slope_y: f64| Primitive {
        name: name.into(),
        shape: Shape::Ground {
            x_m: [-40.0, 60.0],
            y_m,
            z_m,
            slope_x: 0.0,
            slope_y,
        },
        reflectivity: 20,
    };
    // The heights meet at every x: 0 at y 25, 1.5 m from y 40 to 60, 0 at y 75.
    scene.primitives.extend([
        patch("ramp-up", [25.0, 40.0], 0.0, 0.1),
        patch("plateau", [40.0, 60.0], 1.5, 0.0),
        patch("ramp-down", [60.0, 75.0], 1.5, -0.1),
    ]);
    let mut rng = Rng::keyed(seed, 0xF1E1D);
    for i in 0..8 {
        let y = 8.0 + 10.0 * i as f64 + 4.0 * rng.uniform();
        let x = if i % 2 == 0 { -7.0 } else { 6.0 } - 3.0 * rng.uniform();
        scene
            .primitives
            .push(pole(format!("pole-{i}"), [x, y], 0.1, 5.0));
    }
    scene
}

/// A scenario whose scene is laid out around its drive.
fn laid(
    name: &'static str,
    about: &'static str,
    kind: Surroundings,
    path: PathFile,
    config: SimConfig,
) -> Scenario {
    Scenario {
        name,
        about,
        scene: surroundings(kind, &path, config.seed),
        path,
        config,
        logs: Logs::Both,
    }
}

/// Spacing of the drive's centreline samples a scene is laid out from, metres.
const STEP_M: f64 = 0.5;

/// The drive's centreline every [`STEP_M`] of travel, with the unit normal to its right,
/// ENU metres.
fn centreline(path: &PathFile) -> Vec<([f64; 2], [f64; 2])> {
    let Ok(p) = Path::new(path.clone()) else {
        return Vec::new();
    };
    let mut pts: Vec<[f64; 2]> = vec![p.position_xy(0.0)];
    let mut t = 0.0;
    while t < p.duration_s() {
        t += 0.01;
        let q = p.position_xy(t);
        let last = pts[pts.len() - 1];
        if (q[0] - last[0]).hypot(q[1] - last[1]) >= STEP_M {
            pts.push(q);
        }
    }
    (0..pts.len())
        .filter_map(|i| {
            let (a, b) = (pts[i.saturating_sub(1)], pts[(i + 1).min(pts.len() - 1)]);
            let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
            let l = dx.hypot(dy);
            (l > 0.0).then(|| (pts[i], [dy / l, -dx / l]))
        })
        .collect()
}

/// A scene of `kind` around the drive: flat ground under all of it, and structures either
/// side of its centreline that stay clear of every part of the drive.
fn surroundings(kind: Surroundings, path: &PathFile, seed: u64) -> SceneFile {
    let line = centreline(path);
    let mut rng = Rng::keyed(seed, 0x5CE4E);
    let clear = |p: [f64; 2], d: f64| {
        line.iter()
            .all(|(c, _)| (p[0] - c[0]).hypot(p[1] - c[1]) >= d)
    };
    let mut prims = Vec::new();
    let (mut lo, mut hi) = ([f64::MAX; 2], [f64::MIN; 2]);
    for (c, _) in &line {
        for k in 0..2 {
            lo[k] = lo[k].min(c[k]);
            hi[k] = hi[k].max(c[k]);
        }
    }
    let margin = 60.0;
    prims.push(Primitive {
        name: "ground".into(),
        shape: Shape::Ground {
            x_m: [lo[0] - margin, hi[0] + margin],
            y_m: [lo[1] - margin, hi[1] + margin],
            z_m: 0.0,
            slope_x: 0.0,
            slope_y: 0.0,
        },
        reflectivity: 20,
    });
    let at = |i: usize, side: f64, d: f64| {
        let (c, n) = line[i];
        [c[0] + side * d * n[0], c[1] + side * d * n[1]]
    };
    let per_m = |m: f64| ((m / STEP_M).round() as usize).max(1);
    match kind {
        Surroundings::Street => {
            for side in [-1.0, 1.0] {
                // Facades 7-9 m from the centreline in pieces of 6 m, a gap now and then.
                let mut i = 0;
                let d = 7.0 + 2.0 * rng.uniform();
                while i + per_m(6.0) < line.len() {
                    let j = i + per_m(6.0);
                    let (a, b) = (at(i, side, d), at(j, side, d));
                    let mid = [(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0];
                    if rng.uniform() > 0.15 && [a, b, mid].iter().all(|&p| clear(p, 0.8 * d)) {
                        let top = 4.0 + 10.0 * rng.uniform();
                        prims.push(Primitive {
                            name: format!("facade-{}", prims.len()),
                            shape: Shape::Wall {
                                from_m: a,
                                to_m: b,
                                z_m: [0.0, top],
                            },
                            reflectivity: 60,
                        });
                    }
                    i = j;
                }
                // Parked cars 3.5 m out, lamp posts 4.5 m out.
                let mut i = per_m(4.0);
                while i < line.len() {
                    let c = at(i, side, 3.5);
                    if rng.uniform() < 0.5 && clear(c, 2.8) {
                        let (_, n) = line[i];
                        let yaw = (-n[1]).atan2(n[0]).to_degrees();
                        prims.push(Primitive {
                            name: format!("car-{}", prims.len()),
                            shape: Shape::Box {
                                center_m: [c[0], c[1], 0.75],
                                size_m: [1.8, 4.5, 1.5],
                                yaw_deg: yaw,
                            },
                            reflectivity: 90,
                        });
                    }
                    i += per_m(7.0);
                }
                let mut i = per_m(6.0);
                while i < line.len() {
                    let c = at(i, side, 4.5);
                    if clear(c, 3.5) {
                        prims.push(pole(format!("pole-{}", prims.len()), c, 0.1, 6.0));
                    }
                    i += per_m(15.0 + 5.0 * rng.uniform());
                }
            }
        }
        Surroundings::Trees => {
            let mut i = 0;
            while i < line.len() {
                let side = if rng.uniform() < 0.5 { -1.0 } else { 1.0 };
                let c = at(i, side, 2.5 + 12.0 * rng.uniform());
                if clear(c, 2.0) {
                    let r = 0.12 + 0.3 * rng.uniform();
                    prims.push(pole(
                        format!("trunk-{}", prims.len()),
                        c,
                        r,
                        6.0 + 8.0 * rng.uniform(),
                    ));
                }
                i += per_m(1.0 + 3.0 * rng.uniform());
            }
        }
        Surroundings::Field => {
            let mut i = per_m(10.0);
            while i < line.len() {
                let c = at(i, 1.0, 6.0);
                if clear(c, 4.0) {
                    prims.push(pole(format!("pole-{}", prims.len()), c, 0.1, 5.0));
                }
                i += per_m(40.0);
            }
        }
    }
    SceneFile {
        origin: Geodetic {
            lat_deg: 47.4979,
            lon_deg: 19.0402,
            height_m: 120.0,
        },
        primitives: prims,
    }
}

/// A vertical cylinder standing on the ground.
fn pole(name: String, c: [f64; 2], radius_m: f64, height_m: f64) -> Primitive {
    Primitive {
        name,
        shape: Shape::Cylinder {
            center_m: c,
            radius_m,
            z_m: [0.0, height_m],
        },
        reflectivity: 70,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The hour-long drives last the hour and their laps close: every lap runs on the first
    /// one's streets (within 0.1 m of where the first lap passed), so the scene laid out from
    /// one lap holds them all.
    #[test]
    fn long_drives_lap_the_same_streets() {
        for s in long_drives() {
            let path = Path::new(s.path.clone()).unwrap();
            assert!((path.duration_s() - 3600.0).abs() < 1e-6, "{}", s.name);
            // Every 1 cm of travel at 14 m/s and less at 1.3 m/s.
            let first: Vec<[f64; 2]> = (0..120_000)
                .map(|k| path.position_xy(k as f64 * 0.001))
                .collect();
            let mut t = 120.0;
            while t < 3600.0 {
                let [x, y] = path.position_xy(t);
                let near = first
                    .iter()
                    .map(|p| (p[0] - x).hypot(p[1] - y))
                    .fold(f64::INFINITY, f64::min);
                assert!(near < 0.1, "{} at {t} s: {near} m", s.name);
                t += 7.3;
            }
        }
    }

    /// Every scenario, held-out ones included, builds, is a drive of 40-300 s, and keeps its
    /// structures off the path.
    #[test]
    fn scenarios_are_sound() {
        for s in scenarios().into_iter().chain(held_out()) {
            let path = Path::new(s.path.clone()).unwrap();
            let d = path.duration_s();
            assert!((40.0..=300.0).contains(&d), "{}: {d} s", s.name);
            let scene = crate::Scene::new(s.scene.clone()).unwrap();
            let mut t = 0.0;
            while t < d {
                let [x, y] = path.position_xy(t);
                // Nothing but the ground within 0.9 m of a point 1.2 m above it.
                let z = scene.ground_height(x, y).unwrap_or(0.0) + 1.2;
                let (dist, prim) = scene.distance([x, y, z]);
                assert!(
                    dist > 0.9,
                    "{} at {t} s, ({x:.1}, {y:.1}): {dist} m from {}",
                    s.name,
                    s.scene.primitives[prim].name
                );
                t += 0.5;
            }
        }
    }

    /// A curve's heading change is its angle, its curvature starts and ends at zero.
    #[test]
    fn curve_turns_by_its_angle() {
        let path = Path::new(PathFile {
            segments: vec![
                Segment::Curve {
                    angle_deg: 90.0,
                    radius_m: 10.0,
                    ramp_m: 6.0,
                    speed_mps: 1.0,
                },
                Segment::Curve {
                    angle_deg: -20.0,
                    radius_m: 10.0,
                    ramp_m: 6.0,
                    speed_mps: 1.0,
                },
            ],
            speed_change_s: 0.0,
            ..walk(vec![])
        })
        .unwrap();
        let scene = crate::Scene::new(crate::default_scene()).unwrap();
        // First curve: 90 degrees over (pi/2 * 10 - 6) + 12 = 21.7 m.
        let len = std::f64::consts::FRAC_PI_2 * 10.0 + 6.0;
        let h = path.pose(&scene, len).heading_rad.to_degrees();
        assert!((h - 90.0).abs() < 0.05, "{h}");
        // The second has no room for an arc: all ramp, 12 m, back to 70 degrees.
        let h = path.pose(&scene, len + 12.0).heading_rad.to_degrees();
        assert!((h - 70.0).abs() < 0.05, "{h}");
        // Curvature ramps: 1 m into the first curve the heading has turned by k/2 * s^2.
        let k1 = 0.1 / 6.0;
        let h = path.pose(&scene, 1.0).heading_rad;
        assert!((h - 0.5 * k1).abs() < 1e-4, "{h}");
    }
}
