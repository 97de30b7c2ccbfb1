//! The RTK state of a drive over time: at any instant, the best state among every source's
//! fixes within [`STATE_REACH_S`], or none (the trajectory coasts on its motion model there).

use serde::Serialize;
use timebase::GpsTime;

use crate::{Fix, FixQuality};

/// Seconds from a fix within which its state holds.
pub const STATE_REACH_S: f64 = 1.5;

/// What a fix's quality says of the position, in four states, best first.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum RtkState {
    /// RTK with fixed ambiguities: centimetres.
    Fixed,
    /// RTK with float ambiguities: decimetres.
    Float,
    /// Stand-alone, DGPS, SBAS or PPP, or a fix of unknown quality (a phone's log, which
    /// claims no RTK): metres.
    Single,
    /// No fix within reach, or a dead-reckoned or manual one.
    None,
}

impl RtkState {
    /// The state of a fix quality.
    pub fn of(q: FixQuality) -> RtkState {
        match q {
            FixQuality::RtkFixed => RtkState::Fixed,
            FixQuality::RtkFloat => RtkState::Float,
            FixQuality::Single | FixQuality::Dgps | FixQuality::Ppp | FixQuality::Unknown => {
                RtkState::Single
            }
            _ => RtkState::None,
        }
    }

    /// All four, best first.
    pub const ALL: [RtkState; 4] = [
        RtkState::Fixed,
        RtkState::Float,
        RtkState::Single,
        RtkState::None,
    ];

    /// Its name: `fixed`, `float`, `single`, `none`.
    pub fn name(self) -> &'static str {
        match self {
            RtkState::Fixed => "fixed",
            RtkState::Float => "float",
            RtkState::Single => "single",
            RtkState::None => "none",
        }
    }
}

/// The fixes' states by time, for [`RtkStates::at`].
#[derive(Clone, Debug, Default)]
pub struct RtkStates {
    /// (fix time, ns of GPS time; state), sorted by time.
    states: Vec<(i64, RtkState)>,
}

impl RtkStates {
    /// The states of `fixes` (every source's, in any order).
    ///
    /// ```
    /// use lidarfuse_gnss::{RtkState, RtkStates};
    /// let states = RtkStates::new(std::iter::empty());
    /// assert_eq!(states.at(timebase::GpsTime::from_nanos(0)), RtkState::None);
    /// ```
    pub fn new<'a>(fixes: impl IntoIterator<Item = &'a Fix>) -> RtkStates {
        let mut states: Vec<(i64, RtkState)> = fixes
            .into_iter()
            .map(|f| (f.time.as_nanos(), RtkState::of(f.quality)))
            .collect();
        states.sort_unstable();
        RtkStates { states }
    }

    /// The best state of a fix within [`STATE_REACH_S`] of `t`.
    pub fn at(&self, t: GpsTime) -> RtkState {
        let reach = (STATE_REACH_S * 1e9) as i64;
        let t = t.as_nanos();
        let i = self.states.partition_point(|&(ft, _)| ft < t - reach);
        self.states[i..]
            .iter()
            .take_while(|&&(ft, _)| ft <= t + reach)
            .map(|&(_, s)| s)
            .min()
            .unwrap_or(RtkState::None)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A fix's state reaches 1.5 s either side; of two in reach the better wins; beyond all
    /// fixes there is none.
    #[test]
    fn reach_and_best() {
        let fix = |s: f64, q| Fix {
            time: GpsTime::from_nanos((s * 1e9) as i64),
            time_base: crate::TimeBase::Gps,
            position: Default::default(),
            quality: q,
            sigma: crate::Sigma {
                east_m: 1.0,
                north_m: 1.0,
                up_m: 1.0,
                origin: crate::SigmaOrigin::Receiver,
            },
            dop: Default::default(),
            reported: Default::default(),
            satellites: None,
            speed_mps: None,
            course_deg: None,
            source: 0,
            line: 1,
        };
        let fixes = [
            fix(10.0, FixQuality::RtkFloat),
            fix(11.0, FixQuality::RtkFixed),
            fix(20.0, FixQuality::Single),
        ];
        let st = RtkStates::new(&fixes);
        let at = |s: f64| st.at(GpsTime::from_nanos((s * 1e9) as i64));
        assert_eq!(at(8.6), RtkState::Float);
        assert_eq!(at(8.4), RtkState::None);
        assert_eq!(at(10.0), RtkState::Fixed);
        assert_eq!(at(12.4), RtkState::Fixed);
        assert_eq!(at(12.6), RtkState::None);
        assert_eq!(at(21.0), RtkState::Single);
    }
}
