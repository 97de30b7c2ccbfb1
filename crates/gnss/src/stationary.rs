//! Zero-velocity detection: which instants the antenna stood still.
//!
//! A noisy fix sequence of a standing receiver has a random "velocity"; heading from it is
//! invented. Around each instant, every source's fixes within a window are fitted with a
//! straight line (least squares, per horizontal axis), giving a speed and its one-sigma. A
//! source whose speed plus two sigma is below the stop speed says "stationary"; one whose speed
//! minus two sigma is above it says "moving"; a source too noisy to tell (a phone) says neither,
//! unless its Doppler speeds in the window are all below the stop speed. The instant is
//! stationary when some source says so and none says moving. (olp waited for two fixes more than
//! 0.09 m apart, which a phone's noise passes at once and a slow start fails.)

/// A fix as the detector sees it: time in seconds, horizontal ENU metres, per-axis sigma,
/// Doppler speed.
pub(crate) struct Sample {
    pub t_s: f64,
    pub e: f64,
    pub n: f64,
    pub sigma_m: f64,
    pub speed_mps: Option<f64>,
    pub source: usize,
}

/// For each time in `times` (increasing), whether the antenna stood still. `samples` are sorted
/// by time.
pub(crate) fn detect(
    samples: &[Sample],
    times: &[f64],
    window_s: f64,
    stop_mps: f64,
    sources: usize,
) -> Vec<bool> {
    let half = window_s / 2.0;
    let mut lo = 0;
    let mut out = Vec::with_capacity(times.len());
    let mut per_source: Vec<Vec<&Sample>> = vec![Vec::new(); sources];
    for &t in times {
        while lo < samples.len() && samples[lo].t_s < t - half {
            lo += 1;
        }
        for v in per_source.iter_mut() {
            v.clear();
        }
        for s in samples[lo..].iter().take_while(|s| s.t_s <= t + half) {
            per_source[s.source].push(s);
        }
        let (mut still, mut moving) = (false, false);
        for w in per_source.iter().filter(|w| w.len() >= 3) {
            match verdict(w, stop_mps) {
                Some(true) => still = true,
                Some(false) => moving = true,
                None => {
                    let speeds: Vec<f64> = w.iter().filter_map(|s| s.speed_mps).collect();
                    if speeds.len() >= 2 && speeds.iter().all(|&v| v < stop_mps) {
                        still = true;
                    }
                }
            }
        }
        out.push(still && !moving);
    }
    out
}

/// `Some(true)` confidently still, `Some(false)` confidently moving, `None` cannot tell.
fn verdict(w: &[&Sample], stop_mps: f64) -> Option<bool> {
    let n = w.len() as f64;
    let tm = w.iter().map(|s| s.t_s).sum::<f64>() / n;
    let sxx: f64 = w.iter().map(|s| (s.t_s - tm).powi(2)).sum();
    if sxx <= 0.0 {
        return None;
    }
    let slope = |f: &dyn Fn(&Sample) -> f64| {
        let m = w.iter().map(|s| f(s)).sum::<f64>() / n;
        w.iter().map(|s| (s.t_s - tm) * (f(s) - m)).sum::<f64>() / sxx
    };
    let (ve, vn) = (slope(&|s| s.e), slope(&|s| s.n));
    let speed = ve.hypot(vn);
    // Per-axis slope sigma from the fixes' own sigma (the largest in the window).
    let sigma = w.iter().map(|s| s.sigma_m).fold(0.0, f64::max) / sxx.sqrt();
    if speed + 2.0 * sigma < stop_mps {
        Some(true)
    } else if speed - 2.0 * sigma > stop_mps {
        Some(false)
    } else {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn s(t: f64, e: f64, sigma: f64, source: usize) -> Sample {
        Sample {
            t_s: t,
            e,
            n: 0.0,
            sigma_m: sigma,
            speed_mps: None,
            source,
        }
    }

    #[test]
    fn rtk_tells_still_from_slow_and_a_phone_alone_cannot() {
        let still: Vec<Sample> = (0..10)
            .map(|i| s(i as f64, 0.003 * ((i * 7 % 5) as f64 - 2.0), 0.01, 0))
            .collect();
        assert!(detect(&still, &[5.0], 3.0, 0.1, 1)[0]);
        let slow: Vec<Sample> = (0..10)
            .map(|i| s(i as f64, 0.3 * i as f64, 0.01, 0))
            .collect();
        assert!(!detect(&slow, &[5.0], 3.0, 0.1, 1)[0]);
        let phone: Vec<Sample> = (0..10).map(|i| s(i as f64, 0.0, 2.0, 0)).collect();
        assert!(!detect(&phone, &[5.0], 3.0, 0.1, 1)[0]);
    }
}
