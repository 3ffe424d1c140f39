//! Summary statistics of repeated GPU timings (docs/architecture.md, section 9): median, min, p90,
//! max, and a 95% confidence interval of the median.
//!
//! The interval is the distribution-free order-statistics one: with `n` independent frames, the
//! number of them below the true median is Binomial(n, 1/2), so the k-th smallest and the k-th
//! largest frame bracket the true median with probability `1 - 2 P(B <= k - 1)`. We take the
//! largest `k` that keeps that at 95% or more. It assumes nothing about the shape of the frame
//! times (GPU times are skewed, with a long tail of slow frames), which a mean +- 2 sigma would.

use serde::Serialize;

/// The confidence of the median's interval.
pub const CONFIDENCE: f64 = 0.95;

/// Milliseconds over the measured frames (warm-up frames already discarded).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct TimeStats {
    pub median: f64,
    pub min: f64,
    pub p90: f64,
    pub max: f64,
    /// `(p90 - min) / median`: how noisy the frames were.
    pub spread: f64,
    /// How many frames these statistics are over.
    pub samples: usize,
    /// The 95% confidence interval of the median, `[low, high]`; `None` under 6 frames, where no
    /// two order statistics bracket the median with 95% probability.
    pub median_ci95: Option<[f64; 2]>,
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
            samples: n,
            median_ci95: median_interval_sorted(&s, CONFIDENCE),
        })
    }

    /// Half the interval's width relative to the median (`(high - low) / 2 / median`); `None`
    /// without an interval or with a zero median.
    pub fn ci_half_width(&self) -> Option<f64> {
        let [low, high] = self.median_ci95?;
        (self.median > 0.0).then(|| 0.5 * (high - low) / self.median)
    }
}

/// Nearest-rank percentile of sorted data, `q` in (0, 1].
pub fn percentile_sorted(sorted: &[f64], q: f64) -> f64 {
    let n = sorted.len();
    let rank = ((q * n as f64).ceil() as usize).clamp(1, n);
    sorted[rank - 1]
}

/// The order-statistics interval of the median of sorted data with at least `confidence`
/// coverage (see the module comment); `None` when the sample is too small for any.
pub fn median_interval_sorted(sorted: &[f64], confidence: f64) -> Option<[f64; 2]> {
    let k = median_interval_rank(sorted.len(), confidence)?;
    Some([sorted[k - 1], sorted[sorted.len() - k]])
}

/// The largest 1-based rank `k <= n / 2` with `P(k <= B <= n - k) >= confidence` for
/// `B ~ Binomial(n, 1/2)`, i.e. `P(B <= k - 1) <= (1 - confidence) / 2`.
pub fn median_interval_rank(n: usize, confidence: f64) -> Option<usize> {
    let tail = 0.5 * (1.0 - confidence);
    // The binomial probabilities in log space: 0.5^n underflows beyond n = 1074.
    let ln_half_n = -(n as f64) * std::f64::consts::LN_2;
    let mut ln_pmf = ln_half_n; // ln P(B = 0)
    let mut cdf = 0.0; // P(B <= j - 1) before step j
    let mut rank = None;
    for j in 0..n / 2 {
        if j > 0 {
            ln_pmf += ((n - j + 1) as f64 / j as f64).ln();
        }
        cdf += ln_pmf.exp();
        // cdf is now P(B <= j): rank j + 1 is allowed if it is at most the tail.
        if cdf > tail {
            break;
        }
        rank = Some(j + 1);
    }
    rank
}

/// A small deterministic random generator (SplitMix64): the benchmark's shuffles and the tests'
/// synthetic samples must repeat exactly, and need nothing stronger.
#[derive(Clone, Debug)]
pub struct SplitMix64(pub u64);

impl SplitMix64 {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in `0..n` (`n > 0`).
    pub fn below(&mut self, n: usize) -> usize {
        (self.next_f64() * n as f64) as usize % n
    }

    /// Fisher-Yates shuffle.
    pub fn shuffle<T>(&mut self, items: &mut [T]) {
        for i in (1..items.len()).rev() {
            items.swap(i, self.below(i + 1));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stats_of_known_samples() {
        let t = TimeStats::of(&[5.0, 1.0, 4.0, 2.0, 3.0, 10.0, 6.0, 7.0, 8.0, 9.0]).unwrap();
        assert_eq!((t.median, t.min, t.p90, t.max), (5.5, 1.0, 9.0, 10.0));
        assert!((t.spread - 8.0 / 5.5).abs() < 1e-12);
        assert_eq!(t.samples, 10);
        // n = 10: P(B <= 1) = 11/1024 <= 2.5% < P(B <= 2) = 56/1024, so ranks 2 and 9.
        assert_eq!(t.median_ci95, Some([2.0, 9.0]));
        let one = TimeStats::of(&[2.0]).unwrap();
        assert_eq!((one.median, one.p90, one.spread), (2.0, 2.0, 0.0));
        assert_eq!(one.median_ci95, None);
        assert!(TimeStats::of(&[]).is_none());
    }

    #[test]
    fn interval_ranks_match_the_binomial_tables() {
        // n <= 5: even min..max covers only 1 - 2 / 2^n < 95%.
        for n in 0..=5 {
            assert_eq!(median_interval_rank(n, 0.95), None, "n = {n}");
        }
        // The ranks computed with exact integer binomials (Python `math.comb`).
        for (n, k) in [
            (6, 1),
            (9, 2),
            (10, 2),
            (20, 6),
            (30, 10),
            (60, 22),
            (100, 40),
        ] {
            assert_eq!(median_interval_rank(n, 0.95), Some(k), "n = {n}");
        }
        // Large samples: close to n/2 - 0.98 sqrt(n), no underflow.
        let k = median_interval_rank(10_000, 0.95).unwrap();
        assert!((4900..=4902).contains(&k), "{k}");
    }

    /// Over many synthetic draws from a skewed distribution with a known median, the interval
    /// covers the true median about 95% of the time (at least 95% by construction, a little more
    /// because the binomial steps are discrete).
    #[test]
    fn interval_covers_the_true_median_95_percent_of_the_time() {
        let mut rng = SplitMix64(12);
        // Log-normal-ish frame times: 1 ms times exp(0.2 * normal); median exactly 1 ms.
        let mut normal = || {
            let (u1, u2) = (rng.next_f64().max(1e-300), rng.next_f64());
            (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
        };
        for n in [10, 30, 60, 200] {
            let trials = 4000;
            let mut covered = 0;
            for _ in 0..trials {
                let samples: Vec<f64> = (0..n).map(|_| (0.2 * normal()).exp()).collect();
                let [low, high] = TimeStats::of(&samples).unwrap().median_ci95.unwrap();
                if low <= 1.0 && 1.0 <= high {
                    covered += 1;
                }
            }
            let coverage = covered as f64 / trials as f64;
            // The exact coverage for these n is between 95.0% and 97.9%; 4000 trials have a
            // standard error of about 0.35%.
            assert!(
                (0.94..=0.99).contains(&coverage),
                "n = {n}: coverage {coverage}"
            );
        }
    }

    #[test]
    fn shuffle_is_a_repeatable_permutation() {
        let mut a: Vec<usize> = (0..20).collect();
        let mut b = a.clone();
        SplitMix64(7).shuffle(&mut a);
        SplitMix64(7).shuffle(&mut b);
        assert_eq!(a, b);
        assert_ne!(a, (0..20).collect::<Vec<_>>());
        let mut sorted = a.clone();
        sorted.sort();
        assert_eq!(sorted, (0..20).collect::<Vec<_>>());
    }
}
