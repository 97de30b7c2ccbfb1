//! The GPS minus UTC leap second table.
//!
//! Source: IERS Bulletin C announcements; each entry is the UTC instant at which GPS - UTC grew by
//! one second. No leap second has been announced after 2017-01-01 (IERS Bulletin C 70, 2025).

/// UNIX seconds (UTC) of the instants at which GPS - UTC increased by one second since 1980.
const LEAP_INSTANTS_UNIX_S: [i64; 18] = [
    362_793_600,   // 1981-07-01
    394_329_600,   // 1982-07-01
    425_865_600,   // 1983-07-01
    489_024_000,   // 1985-07-01
    567_993_600,   // 1988-01-01
    631_152_000,   // 1990-01-01
    662_688_000,   // 1991-01-01
    709_948_800,   // 1992-07-01
    741_484_800,   // 1993-07-01
    773_020_800,   // 1994-07-01
    820_454_400,   // 1996-01-01
    867_715_200,   // 1997-07-01
    915_148_800,   // 1999-01-01
    1_136_073_600, // 2006-01-01
    1_230_768_000, // 2009-01-01
    1_341_100_800, // 2012-07-01
    1_435_708_800, // 2015-07-01
    1_483_228_800, // 2017-01-01
];

/// GPS - UTC in whole seconds at a UTC instant given as UNIX nanoseconds (0 before
/// 1981-07-01, 18 from 2017-01-01).
pub(crate) fn leap_seconds_at_utc_nanos(utc_ns: i64) -> i64 {
    let s = utc_ns.div_euclid(crate::NANOS_PER_SECOND);
    LEAP_INSTANTS_UNIX_S.iter().take_while(|&&i| i <= s).count() as i64
}

/// GPS - UTC at a GPS instant given as UNIX-epoch-aligned GPS nanoseconds (UTC + leaps).
pub(crate) fn leap_seconds_at_gps_unix_nanos(gps_unix_ns: i64) -> i64 {
    let s = gps_unix_ns.div_euclid(crate::NANOS_PER_SECOND);
    // In GPS time each leap instant falls `k` seconds later than in UTC (k = leaps before it + 1).
    LEAP_INSTANTS_UNIX_S
        .iter()
        .enumerate()
        .take_while(|(k, &i)| i + (*k as i64) < s)
        .count() as i64
}

#[cfg(test)]
mod tests {
    use crate::{leap_seconds_at_utc, UtcTime};

    #[test]
    fn table_matches_known_values() {
        // GPS - UTC was 13 s in 2000, 15 s in 2010, 17 s in 2016 (IERS / US Naval Observatory).
        let at = |y, m, d| leap_seconds_at_utc(UtcTime::from_civil(y, m, d, 0, 0, 0, 0).unwrap());
        assert_eq!(at(1980, 1, 6), 0);
        assert_eq!(at(2000, 1, 1), 13);
        assert_eq!(at(2010, 1, 1), 15);
        assert_eq!(at(2016, 1, 1), 17);
        assert_eq!(at(2026, 12, 12), 18);
    }
}
