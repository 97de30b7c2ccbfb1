//! Where a log's fixes lie, to tell logs of another drive or place from this one's: the median
//! position and the largest distance of a fix from it.

use crate::fix::Fix;

/// Mean Earth radius (IUGG), metres: distances here decide "kilometres apart", not survey
/// values.
const EARTH_RADIUS_M: f64 = 6_371_008.8;

/// Distance by which two extents of one drive may miss each other and still be one drive,
/// metres: a receiver's worst wander plus a phone's, with room to spare.
pub const EXTENT_SLACK_M: f64 = 1_000.0;

/// The median latitude and longitude of a set of fixes (WGS84 degrees) and the largest
/// great-circle distance of a fix from them (metres).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Extent {
    /// Median latitude, degrees.
    pub lat_deg: f64,
    /// Median longitude, degrees.
    pub lon_deg: f64,
    /// Largest distance of a fix from the median, metres.
    pub radius_m: f64,
}

impl Extent {
    /// The extent of points given as `[latitude, longitude]` in degrees, `None` when there
    /// are none.
    ///
    /// ```
    /// let here = lidarfuse_gnss::Extent::of(&[[47.5, 19.0], [47.501, 19.0], [47.502, 19.0]]).unwrap();
    /// assert!((here.radius_m - 111.2).abs() < 0.5); // 0.001 degrees of latitude
    /// assert!(!here.meets(&lidarfuse_gnss::Extent::of(&[[17.5, 19.0]]).unwrap()));
    /// assert!(here.meets(&lidarfuse_gnss::Extent::of(&[[47.51, 19.0]]).unwrap()));
    /// ```
    pub fn of(points_deg: &[[f64; 2]]) -> Option<Extent> {
        if points_deg.is_empty() {
            return None;
        }
        let median = |k: usize| {
            let mut v: Vec<f64> = points_deg.iter().map(|p| p[k]).collect();
            v.sort_by(f64::total_cmp);
            v[v.len() / 2]
        };
        let mut e = Extent {
            lat_deg: median(0),
            lon_deg: median(1),
            radius_m: 0.0,
        };
        e.radius_m = points_deg
            .iter()
            .map(|p| e.distance_m(p[0], p[1]))
            .fold(0.0, f64::max);
        Some(e)
    }

    /// The extent of fixes' positions.
    pub fn of_fixes<'a>(fixes: impl IntoIterator<Item = &'a Fix>) -> Option<Extent> {
        let points: Vec<[f64; 2]> = fixes
            .into_iter()
            .map(|f| [f.position.lat_deg, f.position.lon_deg])
            .collect();
        Extent::of(&points)
    }

    /// Great-circle distance from the median to a point (degrees), metres.
    pub fn distance_m(&self, lat_deg: f64, lon_deg: f64) -> f64 {
        let (p1, p2) = (self.lat_deg.to_radians(), lat_deg.to_radians());
        let dp = p2 - p1;
        let dl = (lon_deg - self.lon_deg).to_radians();
        let a = (dp / 2.0).sin().powi(2) + p1.cos() * p2.cos() * (dl / 2.0).sin().powi(2);
        2.0 * EARTH_RADIUS_M * a.sqrt().min(1.0).asin()
    }

    /// Metres by which a point lies outside this extent grown by [`EXTENT_SLACK_M`]; zero or
    /// less inside.
    pub fn outside_m(&self, lat_deg: f64, lon_deg: f64) -> f64 {
        self.distance_m(lat_deg, lon_deg) - self.radius_m - EXTENT_SLACK_M
    }

    /// Whether two extents could be of one drive: they touch, give or take
    /// [`EXTENT_SLACK_M`].
    pub fn meets(&self, other: &Extent) -> bool {
        self.outside_m(other.lat_deg, other.lon_deg) <= other.radius_m
    }
}
