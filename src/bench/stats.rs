//! Summary statistics of repeated GPU timings (DESIGN section 9): median, min, p90, max.

use serde::Serialize;

/// Milliseconds over the measured frames (warm-up frames already discarded).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct TimeStats {
    pub median: f64,
    pub min: f64,
    pub p90: f64,
    pub max: f64,
    /// `(p90 - min) / median`: how noisy the frames were.
    pub spread: f64,
}

impl TimeStats {
    /// `None` for an empty sample.
    pub fn of(samples: &[f64]) -> Option<TimeStats> {
        if samples.is_empty() {
            return None;
        }
        let mut s = samples.to_vec();
        s.sort_by(f64::total_cmp);
        let n = s.len();
        let median = if n % 2 == 1 {
            s[n / 2]
        } else {
            0.5 * (s[n / 2 - 1] + s[n / 2])
        };
        let p90 = percentile_sorted(&s, 0.9);
        Some(TimeStats {
            median,
            min: s[0],
            p90,
            max: s[n - 1],
            spread: if median > 0.0 {
                (p90 - s[0]) / median
            } else {
                0.0
            },
        })
    }
}

/// Nearest-rank percentile of sorted data, `q` in (0, 1].
pub fn percentile_sorted(sorted: &[f64], q: f64) -> f64 {
    let n = sorted.len();
    let rank = ((q * n as f64).ceil() as usize).clamp(1, n);
    sorted[rank - 1]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stats_of_known_samples() {
        let t = TimeStats::of(&[5.0, 1.0, 4.0, 2.0, 3.0, 10.0, 6.0, 7.0, 8.0, 9.0]).unwrap();
        assert_eq!((t.median, t.min, t.p90, t.max), (5.5, 1.0, 9.0, 10.0));
        assert!((t.spread - 8.0 / 5.5).abs() < 1e-12);
        let one = TimeStats::of(&[2.0]).unwrap();
        assert_eq!((one.median, one.p90, one.spread), (2.0, 2.0, 0.0));
        assert!(TimeStats::of(&[]).is_none());
    }
}
