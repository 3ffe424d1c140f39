//! The round scheduler of the timing protocol: which row is timed when, and when to stop.
//!
//! A row (a technique at one setting and one view) is not timed in one block: a slow minute of a
//! shared machine would then land on whichever row ran in it. Instead every round visits every
//! row that has not converged yet once, in an order shuffled with a fixed seed, and times a few
//! frames there; drift spreads over all rows alike. A row has converged when its 95% interval of
//! the median is narrow enough (`RoundPlan::target_half_width`) with at least `min_frames` frames;
//! it then leaves the rounds, so the time left goes to the rows that still need it (the slowest
//! rows, which cost most per frame, are usually the steadiest). Rounds are added until every row
//! has converged or the time cap is reached. This module knows nothing of Vulkan: a visit is a
//! closure, so the rule is tested on synthetic samples.

use crate::bench::timing::stats::{SplitMix64, TimeStats};
use serde::Serialize;

/// How the rounds run and when they stop.
#[derive(Clone, Debug, PartialEq)]
pub struct RoundPlan {
    /// Measured frames per row per round.
    pub frames_per_visit: u32,
    /// Measured frames each row needs at least before it can count as converged.
    pub min_frames: usize,
    /// A row has converged when its interval's half-width is at most this share of its median.
    pub target_half_width: f64,
    /// No round starts after this many seconds of rounds.
    pub max_seconds: f64,
    /// Seed of the order within the rounds.
    pub seed: u64,
}

impl RoundPlan {
    /// Whether a row with these frames has converged.
    pub fn converged(&self, samples: &[f64]) -> bool {
        samples.len() >= self.min_frames
            && TimeStats::of(samples)
                .and_then(|t| t.ci_half_width())
                .is_some_and(|h| h <= self.target_half_width)
    }
}

/// Why the rounds stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum StopReason {
    /// Every row's interval reached the target.
    Converged,
    /// The time cap came first; the rows that had not converged are marked.
    TimeCap,
    /// The device gave no timestamps: there is nothing to converge.
    NoTimestamps,
}

impl StopReason {
    pub fn describe(self) -> &'static str {
        match self {
            StopReason::Converged => "every row's interval reached the target",
            StopReason::TimeCap => "the time cap was reached before every row converged",
            StopReason::NoTimestamps => "the device reports no timestamps",
        }
    }
}

/// What the rounds did, for the report.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RoundsSummary {
    pub rounds: u32,
    pub stop: StopReason,
    /// Wall time spent in the rounds.
    pub seconds: f64,
    pub frames_per_visit: u32,
    pub min_frames: usize,
    pub target_half_width: f64,
    pub max_seconds: f64,
    pub seed: u64,
    /// Rows that converged, of all rows.
    pub converged_rows: usize,
    pub rows: usize,
}

/// Runs rounds over `rows` rows. `visit(row, frames)` times `frames` frames of that row and
/// returns their times (empty without timestamps); `elapsed()` is the seconds since the rounds
/// began. Returns every row's frames, in the order taken, and the summary.
pub fn run_rounds<E>(
    rows: usize,
    plan: &RoundPlan,
    mut visit: impl FnMut(usize, u32) -> Result<Vec<f64>, E>,
    mut elapsed: impl FnMut() -> f64,
    mut after_round: impl FnMut(u32, usize),
) -> Result<(Vec<Vec<f64>>, RoundsSummary), E> {
    let mut rng = SplitMix64(plan.seed);
    let mut samples: Vec<Vec<f64>> = vec![Vec::new(); rows];
    let mut order: Vec<usize> = (0..rows).collect();
    let mut done = vec![false; rows];
    let mut rounds = 0;
    let stop = loop {
        rng.shuffle(&mut order);
        for &row in order.iter().filter(|row| !done[**row]) {
            samples[row].extend(visit(row, plan.frames_per_visit)?);
        }
        rounds += 1;
        for (row, done) in done.iter_mut().enumerate() {
            *done = *done || plan.converged(&samples[row]);
        }
        let converged = done.iter().filter(|d| **d).count();
        after_round(rounds, converged);
        if converged == rows {
            break StopReason::Converged;
        }
        if samples.iter().all(Vec::is_empty) {
            break StopReason::NoTimestamps;
        }
        if elapsed() >= plan.max_seconds {
            break StopReason::TimeCap;
        }
    };
    let converged_rows = done.iter().filter(|d| **d).count();
    let summary = RoundsSummary {
        rounds,
        stop,
        seconds: elapsed(),
        frames_per_visit: plan.frames_per_visit,
        min_frames: plan.min_frames,
        target_half_width: plan.target_half_width,
        max_seconds: plan.max_seconds,
        seed: plan.seed,
        converged_rows,
        rows,
    };
    Ok((samples, summary))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::cell::Cell;

    fn plan(max_seconds: f64) -> RoundPlan {
        RoundPlan {
            frames_per_visit: 4,
            min_frames: 20,
            target_half_width: 0.02,
            max_seconds,
            seed: 1,
        }
    }

    /// A fake clock: every frame costs a millisecond.
    fn run_synthetic(
        noise: &[f64],
        max_seconds: f64,
    ) -> (Vec<Vec<f64>>, RoundsSummary, Vec<usize>) {
        let clock = Cell::new(0.0);
        let mut rng = SplitMix64(99);
        let mut visits = Vec::new();
        let (samples, summary) = run_rounds::<()>(
            noise.len(),
            &plan(max_seconds),
            |row, frames| {
                visits.push(row);
                clock.set(clock.get() + 0.001 * frames as f64);
                Ok((0..frames)
                    .map(|_| 1.0 + noise[row] * (rng.next_f64() - 0.5))
                    .collect())
            },
            || clock.get(),
            |_, _| {},
        )
        .unwrap();
        (samples, summary, visits)
    }

    #[test]
    fn quiet_rows_converge_and_the_rounds_stop() {
        let (samples, summary, visits) = run_synthetic(&[0.01, 0.05, 0.1], 1e9);
        assert_eq!(summary.stop, StopReason::Converged);
        assert_eq!(summary.converged_rows, 3);
        let p = plan(1e9);
        assert!(samples.iter().all(|s| p.converged(s)));
        // The quietest row converges at the minimum of frames and leaves the rounds; the
        // noisiest needs more.
        assert_eq!(samples[0].len(), 20);
        assert!(samples[2].len() > samples[0].len());
        // The first rounds visit every row once, in shuffled order (not always 0, 1, 2).
        let first_rounds = &visits[..3 * 5];
        for round in first_rounds.chunks(3) {
            let mut sorted = round.to_vec();
            sorted.sort();
            assert_eq!(sorted, [0, 1, 2]);
        }
        assert!(first_rounds.chunks(3).any(|round| round != [0, 1, 2]));
    }

    #[test]
    fn a_noisy_row_stops_at_the_time_cap_and_is_not_converged() {
        // Uniform noise of +-150%: the median's interval stays wider than 2% for a long time.
        let (samples, summary, _) = run_synthetic(&[0.01, 3.0], 0.5);
        assert_eq!(summary.stop, StopReason::TimeCap);
        assert_eq!(summary.converged_rows, 1);
        let p = plan(0.5);
        assert!(p.converged(&samples[0]) && !p.converged(&samples[1]));
        // The cap is checked after each round: at most one round past it.
        assert!(
            summary.seconds < 0.5 + 2.0 * 0.004 + 1e-9,
            "{}",
            summary.seconds
        );
    }

    #[test]
    fn no_timestamps_stops_after_one_round() {
        let (_, summary) =
            run_rounds::<()>(2, &plan(1e9), |_, _| Ok(Vec::new()), || 0.0, |_, _| {}).unwrap();
        assert_eq!(
            (summary.stop, summary.rounds),
            (StopReason::NoTimestamps, 1)
        );
    }

    #[test]
    fn too_few_frames_is_not_converged() {
        let p = plan(1.0);
        assert!(!p.converged(&[1.0; 19]));
        assert!(p.converged(&[1.0; 20]));
    }
}
