//! The built-in scene and drive: a small campus walked with the thesis cart. A stationary
//! start, 60 m north past parked cars and poles, a 90 degree right turn, 120 m east up a 3 m
//! ramp onto a plateau past trees, a stop, a second right turn, a stop.

use gnss::Geodetic;

use crate::path::{PathFile, Resonance, Segment};
use crate::scene::{Primitive, SceneFile, Shape};

fn p(name: &str, reflectivity: u8, shape: Shape) -> Primitive {
    Primitive {
        name: name.to_string(),
        shape,
        reflectivity,
    }
}

/// The built-in scene, its ENU origin in Budapest (47.4979 N, 19.0402 E, the EOV and UTM reference point of the gnss tests).
pub fn default_scene() -> SceneFile {
    let ground = |name: &str, x: [f64; 2], y: [f64; 2], z: f64, sx: f64| {
        p(
            name,
            20,
            Shape::Ground {
                x_m: x,
                y_m: y,
                z_m: z,
                slope_x: sx,
                slope_y: 0.0,
            },
        )
    };
    let wall = |name: &str, a: [f64; 2], b: [f64; 2], z: [f64; 2]| {
        p(
            name,
            60,
            Shape::Wall {
                from_m: a,
                to_m: b,
                z_m: z,
            },
        )
    };
    let car = |name: &str, c: [f64; 3], yaw: f64| {
        p(
            name,
            90,
            Shape::Box {
                center_m: c,
                size_m: [1.8, 4.5, 1.5],
                yaw_deg: yaw,
            },
        )
    };
    let pole = |name: &str, c: [f64; 2], r: f64, z: [f64; 2]| {
        p(
            name,
            70,
            Shape::Cylinder {
                center_m: c,
                radius_m: r,
                z_m: z,
            },
        )
    };
    SceneFile {
        origin: Geodetic {
            lat_deg: 47.4979,
            lon_deg: 19.0402,
            height_m: 120.0,
        },
        primitives: vec![
            ground("ground-west", [-40.0, 20.0], [-40.0, 130.0], 0.0, 0.0),
            ground("ground-south", [20.0, 160.0], [-40.0, 40.0], 0.0, 0.0),
            ground("ramp", [20.0, 50.0], [40.0, 130.0], 0.0, 0.1),
            ground("plateau", [50.0, 160.0], [40.0, 130.0], 3.0, 0.0),
            wall("retaining-wall", [50.0, 40.0], [160.0, 40.0], [0.0, 3.0]),
            wall("building-west", [-12.0, 100.0], [-12.0, -10.0], [0.0, 12.0]),
            wall("building-north", [45.0, 80.0], [-10.0, 80.0], [0.0, 10.0]),
            wall("building-plateau", [150.0, 85.0], [55.0, 85.0], [3.0, 13.0]),
            car("car-1", [5.0, 20.0, 0.75], 0.0),
            car("car-2", [-5.0, 45.0, 0.75], 0.0),
            car("car-3", [90.0, 58.0, 3.75], 90.0),
            pole("pole-1", [3.0, 10.0], 0.1, [0.0, 5.0]),
            pole("pole-2", [3.0, 30.0], 0.1, [0.0, 5.0]),
            pole("pole-3", [-3.0, 50.0], 0.1, [0.0, 5.0]),
            pole("tree-1", [80.0, 72.0], 0.25, [3.0, 8.0]),
            pole("tree-2", [110.0, 72.0], 0.25, [3.0, 8.0]),
            pole("pole-4", [128.0, 52.0], 0.1, [3.0, 8.0]),
        ],
    }
}

/// The built-in drive (about 3 minutes at walking pace).
pub fn default_path() -> PathFile {
    PathFile {
        start_m: [0.0, 0.0],
        heading_deg: 0.0,
        segments: vec![
            Segment::Stop { duration_s: 10.0 },
            Segment::Straight {
                length_m: 60.0,
                speed_mps: 1.2,
            },
            Segment::Turn {
                angle_deg: 90.0,
                radius_m: 5.0,
                speed_mps: 1.0,
            },
            Segment::Straight {
                length_m: 120.0,
                speed_mps: 1.2,
            },
            Segment::Stop { duration_s: 5.0 },
            Segment::Turn {
                angle_deg: 90.0,
                radius_m: 4.0,
                speed_mps: 1.0,
            },
            Segment::Straight {
                length_m: 12.0,
                speed_mps: 1.2,
            },
            Segment::Stop { duration_s: 5.0 },
        ],
        speed_change_s: 2.0,
        resonance: Resonance::default(),
        duration_s: None,
    }
}
