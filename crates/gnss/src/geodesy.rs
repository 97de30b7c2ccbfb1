//! WGS84 geodesy: geodetic <-> ECEF (earth-centred, earth-fixed) <-> a local East-North-Up
//! tangent frame. Exact formulas, no small-area approximation: a point 100 km from the origin is
//! placed as exactly as one beside it.

use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

/// WGS84 semi-major axis, metres.
pub const WGS84_A_M: f64 = 6_378_137.0;
/// WGS84 flattening.
pub const WGS84_F: f64 = 1.0 / 298.257_223_563;
/// WGS84 first eccentricity squared.
const E2: f64 = WGS84_F * (2.0 - WGS84_F);
/// WGS84 semi-minor axis, metres.
const B_M: f64 = WGS84_A_M * (1.0 - WGS84_F);

/// A WGS84 position: latitude and longitude in degrees, ellipsoidal height in metres.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Geodetic {
    /// Latitude, degrees, north positive.
    pub lat_deg: f64,
    /// Longitude, degrees, east positive.
    pub lon_deg: f64,
    /// Height above the WGS84 ellipsoid, metres.
    pub height_m: f64,
}

impl Geodetic {
    /// Whether the latitude and longitude are finite and in range.
    pub fn is_valid(&self) -> bool {
        self.lat_deg.is_finite()
            && self.lon_deg.is_finite()
            && self.height_m.is_finite()
            && self.lat_deg.abs() <= 90.0
            && self.lon_deg.abs() <= 180.0
    }

    /// ECEF coordinates in metres.
    ///
    /// ```
    /// use lidarfuse_gnss::Geodetic;
    /// let p = Geodetic { lat_deg: 0.0, lon_deg: 90.0, height_m: 10.0 }.to_ecef();
    /// assert!(p[0].abs() < 1e-6 && (p[1] - 6_378_147.0).abs() < 1e-6 && p[2].abs() < 1e-6);
    /// ```
    pub fn to_ecef(&self) -> [f64; 3] {
        let (lat, lon) = (self.lat_deg.to_radians(), self.lon_deg.to_radians());
        let (sl, cl) = lat.sin_cos();
        let n = WGS84_A_M / (1.0 - E2 * sl * sl).sqrt();
        [
            (n + self.height_m) * cl * lon.cos(),
            (n + self.height_m) * cl * lon.sin(),
            (n * (1.0 - E2) + self.height_m) * sl,
        ]
    }

    /// From ECEF metres (Bowring's starting value, then two Newton steps: sub-micrometre for any
    /// point near the Earth's surface).
    ///
    /// ```
    /// use lidarfuse_gnss::Geodetic;
    /// let g = Geodetic { lat_deg: 47.4979, lon_deg: 19.0402, height_m: 120.0 };
    /// let back = Geodetic::from_ecef(g.to_ecef());
    /// assert!((back.lat_deg - g.lat_deg).abs() < 1e-11 && (back.height_m - 120.0).abs() < 1e-6);
    /// ```
    pub fn from_ecef(p: [f64; 3]) -> Geodetic {
        let [x, y, z] = p;
        let lon = y.atan2(x);
        let r = x.hypot(y);
        let ep2 = E2 / (1.0 - E2);
        let theta = (z * WGS84_A_M).atan2(r * B_M);
        let (st, ct) = theta.sin_cos();
        let mut lat = (z + ep2 * B_M * st * st * st).atan2(r - E2 * WGS84_A_M * ct * ct * ct);
        let mut h = 0.0;
        for _ in 0..2 {
            let sl = lat.sin();
            let n = WGS84_A_M / (1.0 - E2 * sl * sl).sqrt();
            h = if lat.cos().abs() > 1e-9 {
                r / lat.cos() - n
            } else {
                z.abs() - B_M
            };
            lat = z.atan2(r * (1.0 - E2 * n / (n + h)));
        }
        Geodetic {
            lat_deg: lat.to_degrees(),
            lon_deg: lon.to_degrees(),
            height_m: h,
        }
    }
}

/// EGM2008 geoid height above the WGS84 ellipsoid at a position, metres (the `egm2008` crate's
/// interpolated grid, about 1 m accurate): for logs that give an altitude above the geoid but no
/// separation.
///
/// ```
/// // Budapest: the geoid lies about 43 m above the ellipsoid.
/// let n = lidarfuse_gnss::geoid_height_m(47.4979, 19.0402);
/// assert!((n - 43.0).abs() < 1.0);
/// // The egm2008 crate's own published value at 0 N, 0 E.
/// assert_eq!(lidarfuse_gnss::geoid_height_m(0.0, 0.0), f64::from(17.225f32));
/// ```
pub fn geoid_height_m(lat_deg: f64, lon_deg: f64) -> f64 {
    egm2008::geoid_height(lat_deg as f32, lon_deg as f32).map_or(0.0, f64::from)
}

/// A local East-North-Up tangent frame at an origin: metres, x east, y north, z along the
/// ellipsoid normal.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct EnuFrame {
    /// The origin.
    pub origin: Geodetic,
    origin_ecef: [f64; 3],
    /// Rows: east, north and up unit vectors in ECEF.
    ecef_to_enu: [[f64; 3]; 3],
}

impl EnuFrame {
    /// The frame whose origin is `origin`.
    pub fn new(origin: Geodetic) -> EnuFrame {
        let (sl, cl) = origin.lat_deg.to_radians().sin_cos();
        let (so, co) = origin.lon_deg.to_radians().sin_cos();
        EnuFrame {
            origin,
            origin_ecef: origin.to_ecef(),
            ecef_to_enu: [
                [-so, co, 0.0],
                [-sl * co, -sl * so, cl],
                [cl * co, cl * so, sl],
            ],
        }
    }

    /// The rotation from ECEF vectors to this frame's ENU vectors.
    pub fn rotation(&self) -> Matrix3<f64> {
        let r = self.ecef_to_enu;
        Matrix3::new(
            r[0][0], r[0][1], r[0][2], r[1][0], r[1][1], r[1][2], r[2][0], r[2][1], r[2][2],
        )
    }

    /// ENU metres of a geodetic position.
    ///
    /// ```
    /// use lidarfuse_gnss::{EnuFrame, Geodetic};
    /// let o = Geodetic { lat_deg: 47.0, lon_deg: 19.0, height_m: 100.0 };
    /// let f = EnuFrame::new(o);
    /// let p = f.to_enu(&Geodetic { height_m: 105.0, ..o });
    /// assert!(p[0].abs() < 1e-9 && p[1].abs() < 1e-9 && (p[2] - 5.0).abs() < 1e-9);
    /// ```
    pub fn to_enu(&self, g: &Geodetic) -> [f64; 3] {
        self.ecef_to_local(g.to_ecef())
    }

    /// ENU metres of an ECEF position.
    pub fn ecef_to_local(&self, p: [f64; 3]) -> [f64; 3] {
        let d = Vector3::new(
            p[0] - self.origin_ecef[0],
            p[1] - self.origin_ecef[1],
            p[2] - self.origin_ecef[2],
        );
        let v = self.rotation() * d;
        [v.x, v.y, v.z]
    }

    /// The geodetic position of ENU metres.
    ///
    /// ```
    /// use lidarfuse_gnss::{EnuFrame, Geodetic};
    /// let f = EnuFrame::new(Geodetic { lat_deg: 47.0, lon_deg: 19.0, height_m: 100.0 });
    /// let g = f.to_geodetic([1000.0, -2000.0, 3.0]);
    /// let back = f.to_enu(&g);
    /// assert!((back[0] - 1000.0).abs() < 1e-6 && (back[1] + 2000.0).abs() < 1e-6);
    /// ```
    pub fn to_geodetic(&self, enu: [f64; 3]) -> Geodetic {
        let v = self.rotation().transpose() * Vector3::new(enu[0], enu[1], enu[2]);
        Geodetic::from_ecef([
            self.origin_ecef[0] + v.x,
            self.origin_ecef[1] + v.y,
            self.origin_ecef[2] + v.z,
        ])
    }

    /// The rotation taking vectors in this frame to vectors in the ENU frame at `at` (the local
    /// east/north/up there).
    pub fn rotation_to_local_at(&self, at: &Geodetic) -> Matrix3<f64> {
        EnuFrame::new(*at).rotation() * self.rotation().transpose()
    }
}
