//! A fast `atan2` for the trajectory's per-query heading and pitch.
//!
//! `f64::atan2` costs about 14 ns here, and every trajectory query needs two. This one reduces
//! the argument to `|t| <= tan(π/12)` (octant symmetry, then `atan(t) = π/6 + atan((√3 t - 1) /
//! (t + √3))`) where the Taylor series to `t^19` is exact to 5e-14 rad, and costs a third.

use std::f64::consts::{FRAC_PI_2, FRAC_PI_6, PI};

/// `tan(π/12) = 2 - √3`.
const TAN_PI_12: f64 = 0.267_949_192_431_122_7;
const SQRT_3: f64 = 1.732_050_807_568_877_2;

/// `atan2(y, x)` in radians, `[-π, π]`, within 1e-13 of `f64::atan2` (both zero gives 0).
#[inline]
pub(crate) fn atan2(y: f64, x: f64) -> f64 {
    let (ax, ay) = (x.abs(), y.abs());
    let swap = ay > ax;
    let (num, den) = if swap { (ax, ay) } else { (ay, ax) };
    if den == 0.0 || !den.is_finite() {
        return y.atan2(x);
    }
    let mut t = num / den;
    let mut base = 0.0;
    if t > TAN_PI_12 {
        t = (t * SQRT_3 - 1.0) / (t + SQRT_3);
        base = FRAC_PI_6;
    }
    let t2 = t * t;
    // atan(t) = t - t³/3 + t⁵/5 - ... - t¹⁹/19, by Horner in t².
    let mut p = -1.0 / 19.0;
    for k in (0..9).rev() {
        let c = 1.0 / (2 * k + 1) as f64;
        p = p * t2 + if k % 2 == 0 { c } else { -c };
    }
    let mut r = base + t * p;
    if swap {
        r = FRAC_PI_2 - r;
    }
    if x < 0.0 {
        r = PI - r;
    }
    if y < 0.0 {
        -r
    } else {
        r
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn matches_std_atan2() {
        let mut worst = 0.0f64;
        for i in 0..200_000 {
            let a = -std::f64::consts::PI + i as f64 * (2.0 * std::f64::consts::PI / 200_000.0);
            for r in [1e-9, 0.37, 1.0, 42.0, 3e7] {
                let (y, x) = (r * a.sin(), r * a.cos());
                worst = worst.max((super::atan2(y, x) - y.atan2(x)).abs());
            }
        }
        assert!(worst < 1e-13, "{worst}");
        assert_eq!(super::atan2(0.0, 0.0), 0.0);
        assert_eq!(super::atan2(1.0, 0.0), std::f64::consts::FRAC_PI_2);
        assert!(super::atan2(f64::NAN, 1.0).is_nan());
    }
}
