//! From what a log reports to a one-sigma [`Sigma`] per axis.
//!
//! The best information wins: the receiver's own per-axis estimate (GST, RTKLIB), then a reported
//! accuracy figure (a phone's 68 % radius, Garmin PGRME), then DOP times a user equivalent range
//! error (UERE) for the fix quality, then the quality's default.

use serde::Serialize;

use crate::fix::{Dop, FixQuality, Reported, Sigma, SigmaOrigin};

/// Radius of a circular 2D Gaussian's 68 % circle in units of its per-axis sigma:
/// `sqrt(-2 ln 0.32)`. Android reports accuracy as this radius.
const RADIUS_68_PER_SIGMA: f64 = 1.509_574;

/// HDOP and VDOP assumed when a log gives none: typical open-sky values.
const DEFAULT_HDOP: f64 = 1.5;
const DEFAULT_VDOP: f64 = 2.5;

/// Vertical over per-axis horizontal error when only a horizontal figure is reported
/// (GNSS vertical error is typically 1.5 to 2 times the horizontal).
const VERTICAL_OVER_HORIZONTAL: f64 = 1.7;

/// User equivalent range error per fix quality, metres (one sigma): DOP times this is the
/// position sigma.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Uere {
    /// Metres for each quality, in the order of [`FixQuality::ALL`].
    pub metres: [f64; 8],
}

impl Default for Uere {
    /// Single 3 m, DGPS 0.7 m, PPP 0.1 m, RTK float 0.3 m, RTK fixed 0.015 m, estimated 10 m,
    /// manual 1 m, and 0.5 m where the format gives no quality (olp's figure for its RTK
    /// receiver's PDOP).
    fn default() -> Self {
        Uere {
            metres: [3.0, 0.7, 0.1, 0.3, 0.015, 10.0, 1.0, 0.5],
        }
    }
}

impl Uere {
    /// The UERE of one quality, metres.
    pub fn get(&self, q: FixQuality) -> f64 {
        self.metres[q as usize]
    }

    /// Sets the UERE of one quality, metres.
    pub fn set(&mut self, q: FixQuality, metres: f64) {
        self.metres[q as usize] = metres;
    }

    /// The one-sigma uncertainty of a fix from what its log reports. `has_height` false gives an
    /// infinite up sigma.
    ///
    /// ```
    /// use lidarfuse_gnss::{Dop, FixQuality, Reported, SigmaOrigin, Uere};
    /// let uere = Uere::default();
    /// // A phone's 68 % radius of 3 m is a per-axis sigma of 3 / 1.51 m.
    /// let phone = Reported { horizontal_m: Some(3.0), ..Default::default() };
    /// let s = uere.sigma(FixQuality::Unknown, &phone, &Dop::default(), true);
    /// assert!((s.east_m - 1.987).abs() < 1e-3);
    /// assert_eq!(s.origin, SigmaOrigin::Accuracy);
    /// // HDOP 1 at 3 m UERE: 3 m horizontal RMS, 2.12 m per axis.
    /// let dop = Dop { hdop: Some(1.0), vdop: Some(2.0), pdop: None };
    /// let s = uere.sigma(FixQuality::Single, &Reported::default(), &dop, true);
    /// assert!((s.north_m - 2.1213).abs() < 1e-4 && s.up_m == 6.0);
    /// ```
    pub fn sigma(&self, q: FixQuality, reported: &Reported, dop: &Dop, has_height: bool) -> Sigma {
        let finite = |v: f64| v.is_finite() && v > 0.0;
        let up = |v: f64| if has_height { v } else { f64::INFINITY };
        if let Some([e, n, u]) = reported.sigma_enu_m {
            if finite(e) && finite(n) {
                let u = if finite(u) {
                    u
                } else {
                    VERTICAL_OVER_HORIZONTAL * e.max(n)
                };
                return Sigma {
                    east_m: e,
                    north_m: n,
                    up_m: up(u),
                    origin: SigmaOrigin::Receiver,
                };
            }
        }
        if let Some(h) = reported.horizontal_m.filter(|&h| finite(h)) {
            let axis = h / RADIUS_68_PER_SIGMA;
            let u = reported
                .vertical_m
                .filter(|&v| finite(v))
                .unwrap_or(VERTICAL_OVER_HORIZONTAL * axis);
            return Sigma {
                east_m: axis,
                north_m: axis,
                up_m: up(u),
                origin: SigmaOrigin::Accuracy,
            };
        }
        let uere = self.get(q);
        let hdop = dop.hdop.filter(|&v| finite(v));
        let vdop = dop.vdop.filter(|&v| finite(v));
        let pdop = dop.pdop.filter(|&v| finite(v));
        // With PDOP only, split it in the typical proportion HDOP:VDOP = 0.6:0.8 (0.36 + 0.64 = 1).
        let (h, v, origin) = match (hdop, vdop, pdop) {
            (Some(h), Some(v), _) => (h, v, SigmaOrigin::Dop),
            (Some(h), None, _) => (h, h * DEFAULT_VDOP / DEFAULT_HDOP, SigmaOrigin::Dop),
            (None, Some(v), _) => (v * DEFAULT_HDOP / DEFAULT_VDOP, v, SigmaOrigin::Dop),
            (None, None, Some(p)) => (0.6 * p, 0.8 * p, SigmaOrigin::Dop),
            (None, None, None) => (DEFAULT_HDOP, DEFAULT_VDOP, SigmaOrigin::Default),
        };
        let axis = h * uere / std::f64::consts::SQRT_2;
        Sigma {
            east_m: axis,
            north_m: axis,
            up_m: up(v * uere),
            origin,
        }
    }
}
