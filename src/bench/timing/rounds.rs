//! The round scheduler of the timing protocol: which row is timed when, next to which baseline,
//! and when to stop.
//!
//! A row (a technique at one setting and one view) is not timed in one block: a slow minute of a
//! shared machine would then land on whichever row ran in it. Instead every round visits every
//! row that has not converged yet once, in an order shuffled with a fixed seed, and times a few
//! frames there; drift spreads over all rows alike.
//!
//! Whatever slows a visit (another process, the CPU's clock) slows every frame drawn then, so a
//! row with a baseline (`run_rounds`'s `baselines`: another row at the same view) is timed as a
//! ratio: each visit draws the baseline's frames and the row's back to back, the baseline first on
//! one visit and second on the next so that a drift within a visit favours neither, and records
//! each of the row's frames over the median of the baseline's frames of that visit. Such a row
//! converges on its ratio, or on its milliseconds where those reach the target first; a
//! baseline's ratio to itself is 1 by definition, so a baseline converges once it has the minimum
//! of frames (its milliseconds are all the frames drawn for its rows); a row without a baseline
//! converges on its milliseconds. A quantity has converged when its 95% interval of the
//! median is narrow enough (`RoundPlan::target_half_width`) with at least `min_frames` frames; the
//! row then leaves the rounds, so the time left goes to the rows that still need it; when the time
//! left cannot converge every row, the rows whose projected frames cost most sit out
//! (`RoundsTimes::set_aside`), so it goes to the rows it can converge. Rounds are
//! added until every row has converged or the time cap is reached. This module knows nothing of
//! Vulkan: a visit is a closure, so the rule is tested on synthetic samples.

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

/// The quantity a row's convergence is judged on: its ratio to a baseline timed in the same
/// visits, or its milliseconds (a row with no baseline).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Quantity {
    Ratio,
    #[default]
    Ms,
}

impl Quantity {
    /// Its name in the outputs: `ratio` or `ms`.
    pub fn name(self) -> &'static str {
        match self {
            Quantity::Ratio => "ratio",
            Quantity::Ms => "ms",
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
    /// Of the converged rows, those judged on their ratio to a baseline and those judged on
    /// their milliseconds.
    pub converged_on_ratio: usize,
    pub converged_on_ms: usize,
    /// Rows the last round left out because the frames they still needed would take longer than
    /// the time left (`RoundsTimes::set_aside`).
    pub set_aside_rows: usize,
    /// The timing renderers made: one per setting before the rounds, and one more for each round
    /// that visits a setting where every round draws with a fresh one (the bench's
    /// `fresh_renderers`); filled in by whoever makes them, 0 from `run_rounds` itself.
    pub renderers_made: usize,
    /// Whether every round drew with renderers made for it (set with `renderers_made`).
    pub fresh_renderers: bool,
}

/// Every row's frames as the rounds took them.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RoundsTimes {
    /// Milliseconds of each frame, in the order taken (a baseline's include every frame drawn
    /// next to its rows).
    pub ms: Vec<Vec<f64>>,
    /// Each frame's ratio to the median of the baseline's frames of the same visit; 1 for each
    /// of a baseline's own frames; empty for a row without a baseline.
    pub ratios: Vec<Vec<f64>>,
    /// What each row's convergence is judged on.
    pub judged_on: Vec<Quantity>,
    /// Whether each row converged.
    pub converged: Vec<bool>,
}

/// A row's part in the rounds.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Role {
    /// Timed on its own, judged on its milliseconds.
    Alone,
    /// Timed only next to the rows it is the baseline of.
    Baseline,
    /// Timed next to this baseline, judged on the ratio.
    Paired(usize),
}

fn roles(baselines: &[Option<usize>]) -> Vec<Role> {
    let mut roles: Vec<Role> = baselines
        .iter()
        .map(|b| b.map_or(Role::Alone, Role::Paired))
        .collect();
    for b in baselines.iter().flatten() {
        debug_assert_eq!(baselines[*b], None, "a baseline has no baseline");
        roles[*b] = Role::Baseline;
    }
    roles
}

impl RoundsTimes {
    fn new(roles: &[Role]) -> RoundsTimes {
        let rows = roles.len();
        RoundsTimes {
            ms: vec![Vec::new(); rows],
            ratios: vec![Vec::new(); rows],
            judged_on: roles
                .iter()
                .map(|r| match r {
                    Role::Alone => Quantity::Ms,
                    _ => Quantity::Ratio,
                })
                .collect(),
            converged: vec![false; rows],
        }
    }

    /// Records a paired visit: the row's frames and its baseline's, and the row's ratios: each of
    /// its frames over the median of the baseline's frames of the visit, so what slowed the whole
    /// visit cancels and no single baseline frame's own noise enters a ratio.
    fn record_pair(&mut self, row: usize, baseline: usize, row_ms: Vec<f64>, base_ms: Vec<f64>) {
        let base = TimeStats::of(&base_ms).map(|t| t.median);
        if let Some(base) = base.filter(|b| *b > 0.0) {
            self.ratios[row].extend(row_ms.iter().map(|r| r / base));
        }
        self.ratios[baseline].extend(base_ms.iter().map(|_| 1.0));
        self.ms[row].extend(row_ms);
        self.ms[baseline].extend(base_ms);
    }

    /// The samples a row is judged on now.
    fn judged(&self, row: usize) -> &[f64] {
        match self.judged_on[row] {
            Quantity::Ratio => &self.ratios[row],
            Quantity::Ms => &self.ms[row],
        }
    }

    /// Marks the rows whose judged quantity reached the plan's target; returns how many have. A
    /// row judged on its ratio converges on its milliseconds instead where those reach the target
    /// first: a row of long frames, whose own spread is small beside its short baseline's.
    fn update_converged(&mut self, plan: &RoundPlan) -> usize {
        for row in 0..self.converged.len() {
            if self.converged[row] {
                continue;
            }
            if plan.converged(self.judged(row)) {
                self.converged[row] = true;
            } else if self.judged_on[row] == Quantity::Ratio && plan.converged(&self.ms[row]) {
                self.converged[row] = true;
                self.judged_on[row] = Quantity::Ms;
            }
        }
        self.converged.iter().filter(|c| **c).count()
    }

    /// The rows a round leaves out when the time `left` cannot converge every row: each row's
    /// frames still needed are projected from its interval (the half-width shrinks as one over the
    /// square root of the frames), costed at its visits' mean wall time so far, and the rows are
    /// taken cheapest first while their total fits in `left`. The cheapest is always taken, and
    /// a row with fewer than twice the plan's least frames is never left out. Rows left out stay
    /// unconverged; converging the most rows within the cap is what the rounds are for.
    fn set_aside(
        &self,
        plan: &RoundPlan,
        visits: &[u32],
        visit_seconds: &[f64],
        left: f64,
    ) -> Vec<bool> {
        let mut costs: Vec<(usize, f64)> = (0..self.converged.len())
            .filter(|row| !self.converged[*row] && visits[*row] > 0)
            .filter_map(|row| {
                // A few visits' interval says little of what the row needs: each visit draws on
                // a renderer of its own, and two or three of them can be far apart.
                if self.ms[row].len() < 2 * plan.min_frames {
                    return None;
                }
                // Frames still needed on the quantity that needs fewer (`update_converged`).
                let need = |samples: &[f64]| -> Option<f64> {
                    let half_width = TimeStats::of(samples)?.ci_half_width()?;
                    let have = samples.len() as f64;
                    Some(have * (half_width / plan.target_half_width).powi(2) - have)
                };
                let need = match (need(self.judged(row)), need(&self.ms[row])) {
                    (Some(a), Some(b)) => a.min(b),
                    (a, b) => a.or(b)?,
                };
                let per_visit = visit_seconds[row] / visits[row] as f64;
                let visits_needed = (need / plan.frames_per_visit.max(1) as f64).ceil();
                Some((row, visits_needed.max(1.0) * per_visit))
            })
            .collect();
        costs.sort_by(|a, b| a.1.total_cmp(&b.1));
        let mut aside = vec![false; self.converged.len()];
        let mut total = 0.0;
        for (i, (row, cost)) in costs.into_iter().enumerate() {
            total += cost;
            aside[row] = i > 0 && total > left;
        }
        aside
    }

    /// How many rows converged judged on `quantity`.
    fn converged_on(&self, quantity: Quantity) -> usize {
        let judged = self.judged_on.iter().zip(&self.converged);
        judged.filter(|(q, c)| **c && **q == quantity).count()
    }
}

/// Runs rounds over the rows of `baselines`, which names each row's baseline (a row at the same
/// view that has none itself) or `None`. `visit(row, frames)` times `frames` frames of that row
/// and returns their times (empty without timestamps); `elapsed()` is the seconds since the
/// rounds began; `after_round(round, converged rows)` follows each round. Returns every row's
/// frames and ratios and the summary.
pub fn run_rounds<E>(
    baselines: &[Option<usize>],
    plan: &RoundPlan,
    mut visit: impl FnMut(usize, u32) -> Result<Vec<f64>, E>,
    mut elapsed: impl FnMut() -> f64,
    mut after_round: impl FnMut(u32, usize),
) -> Result<(RoundsTimes, RoundsSummary), E> {
    let rows = baselines.len();
    let roles = roles(baselines);
    let mut rng = SplitMix64(plan.seed);
    let mut times = RoundsTimes::new(&roles);
    let mut order: Vec<usize> = (0..rows).filter(|r| roles[*r] != Role::Baseline).collect();
    let mut visits = vec![0u32; rows];
    let mut visit_seconds = vec![0.0; rows];
    let n = plan.frames_per_visit;
    let mut rounds = 0;
    let mut set_aside = vec![false; rows];
    let stop = loop {
        rng.shuffle(&mut order);
        let left = plan.max_seconds - elapsed();
        set_aside = times.set_aside(plan, &visits, &visit_seconds, left);
        for &row in &order {
            if times.converged[row] || set_aside[row] {
                continue;
            }
            let visit_start = elapsed();
            if let Role::Paired(b) = roles[row] {
                // The baseline first on even visits, second on odd ones.
                let (base_ms, row_ms) = match visits[row] % 2 {
                    0 => (visit(b, n)?, visit(row, n)?),
                    _ => {
                        let row_ms = visit(row, n)?;
                        (visit(b, n)?, row_ms)
                    }
                };
                times.record_pair(row, b, row_ms, base_ms);
            } else {
                times.ms[row].extend(visit(row, n)?);
            }
            visits[row] += 1;
            visit_seconds[row] += elapsed() - visit_start;
        }
        rounds += 1;
        let converged = times.update_converged(plan);
        after_round(rounds, converged);
        if converged == rows {
            break StopReason::Converged;
        }
        if times.ms.iter().all(Vec::is_empty) {
            break StopReason::NoTimestamps;
        }
        if elapsed() >= plan.max_seconds {
            break StopReason::TimeCap;
        }
    };
    let summary = RoundsSummary {
        rounds,
        stop,
        seconds: elapsed(),
        frames_per_visit: plan.frames_per_visit,
        min_frames: plan.min_frames,
        target_half_width: plan.target_half_width,
        max_seconds: plan.max_seconds,
        seed: plan.seed,
        converged_rows: times.converged.iter().filter(|c| **c).count(),
        rows,
        converged_on_ratio: times.converged_on(Quantity::Ratio),
        converged_on_ms: times.converged_on(Quantity::Ms),
        set_aside_rows: set_aside.iter().filter(|s| **s).count(),
        renderers_made: 0,
        fresh_renderers: false,
    };
    Ok((times, summary))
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
        let cost = vec![0.001; noise.len()];
        let (times, summary, visits) = run_costed(noise, &cost, 99, &plan(max_seconds));
        (times.ms, summary, visits.iter().map(|v| v.0).collect())
    }

    /// Rows of uniform noise of +-`noise / 2` around 1 whose frames cost `cost` seconds each on
    /// a fake clock; returns each visit's row and the clock after it.
    fn run_costed(
        noise: &[f64],
        cost: &[f64],
        seed: u64,
        plan: &RoundPlan,
    ) -> (RoundsTimes, RoundsSummary, Vec<(usize, f64)>) {
        let clock = Cell::new(0.0);
        let mut rng = SplitMix64(seed);
        let mut visits = Vec::new();
        let (times, summary) = run_rounds::<()>(
            &vec![None; noise.len()],
            plan,
            |row, frames| {
                clock.set(clock.get() + cost[row] * frames as f64);
                visits.push((row, clock.get()));
                Ok((0..frames)
                    .map(|_| 1.0 + noise[row] * (rng.next_f64() - 0.5))
                    .collect())
            },
            || clock.get(),
            |_, _| {},
        )
        .unwrap();
        (times, summary, visits)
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
    fn a_ratio_is_over_the_median_of_the_visits_baseline_frames() {
        let mut times = RoundsTimes::new(&[Role::Baseline, Role::Paired(0)]);
        times.record_pair(1, 0, vec![2.0, 4.0, 6.0], vec![1.0, 2.0, 30.0]);
        assert_eq!(times.ratios[1], vec![1.0, 2.0, 3.0]);
        assert_eq!(times.ratios[0], vec![1.0; 3]);
        assert_eq!(times.ms[0], vec![1.0, 2.0, 30.0]);
    }

    #[test]
    fn a_row_of_long_frames_converges_on_its_milliseconds() {
        // The baseline's frames vary +-50%, the row's +-0.5%: the row's ratio carries the
        // baseline visits' spread, its milliseconds reach the target first.
        let truth = [1.0, 20.0];
        let noise = [1.0, 0.01];
        let clock = Cell::new(0.0);
        let mut rng = SplitMix64(5);
        let (times, summary) = run_rounds::<()>(
            &[None, Some(0)],
            &plan(10.0),
            |row, frames| {
                clock.set(clock.get() + 0.001 * frames as f64);
                Ok((0..frames)
                    .map(|_| truth[row] * (1.0 + noise[row] * (rng.next_f64() - 0.5)))
                    .collect())
            },
            || clock.get(),
            |_, _| {},
        )
        .unwrap();
        assert!(times.converged[1], "{summary:?}");
        assert_eq!(times.judged_on[1], Quantity::Ms);
        assert!(!plan(10.0).converged(&times.ratios[1]));
        assert_eq!(summary.converged_on_ms, 1);
    }

    #[test]
    fn a_row_with_few_visits_is_never_left_out() {
        // Three rows timed alone, each visit 1 s: one of 60 frames within +-5%, and two of
        // +-100%, one of 12 frames (3 visits) and one of 60. With 2 s left only the first fits;
        // the wild row with three visits is kept all the same (fewer than twice the 20 frames a
        // row needs), the one with fifteen is left out.
        let p = plan(10.0);
        let mut times = RoundsTimes::new(&[Role::Alone; 3]);
        let mut rng = SplitMix64(3);
        let mut draw = |n: usize, noise: f64| -> Vec<f64> {
            (0..n)
                .map(|_| 1.0 + noise * (rng.next_f64() - 0.5))
                .collect()
        };
        times.ms = vec![draw(60, 0.1), draw(12, 2.0), draw(60, 2.0)];
        let aside = times.set_aside(&p, &[15, 3, 15], &[15.0, 3.0, 15.0], 2.0);
        assert_eq!(aside, vec![false, false, true]);
    }

    #[test]
    fn when_time_runs_short_the_rows_needing_least_of_it_are_visited() {
        // Rows 0-2 draw a frame in 50 ms with noise of +-100%; rows 3-5 in 1 ms with +-10%, which
        // needs about a hundred frames. In 3 s, rounds that visit every row (0.61 s each) would
        // give each cheap row 20 frames; leaving out the expensive rows once they cannot make it
        // (after the 12 frames, twice the 6 a row needs, that let a row be judged) converges the
        // cheap ones.
        let cost = [0.05, 0.05, 0.05, 0.001, 0.001, 0.001];
        let noise = [2.0, 2.0, 2.0, 0.2, 0.2, 0.2];
        let plan = RoundPlan {
            min_frames: 6,
            ..plan(3.0)
        };
        let (times, summary, visited_last) = run_costed(&noise, &cost, 7, &plan);
        assert!(times.converged[3..].iter().all(|c| *c), "{summary:?}");
        assert!(times.converged[..3].iter().all(|c| !c));
        assert_eq!(summary.stop, StopReason::TimeCap);
        assert!(summary.set_aside_rows >= 2, "{summary:?}");
        // Once set aside, an expensive row is not visited again while a cheap row still needs
        // frames.
        let cheap_done = visited_last
            .iter()
            .filter(|(row, _)| *row >= 3)
            .map(|(_, t)| *t)
            .fold(0.0, f64::max);
        let expensive_late = visited_last
            .iter()
            .filter(|(row, t)| *row < 3 && *t < cheap_done)
            .count();
        let expensive_all = visited_last.iter().filter(|(row, _)| *row < 3).count();
        assert!(
            expensive_late < expensive_all,
            "{expensive_late} {expensive_all}"
        );
        assert!(
            times.ms[3..].iter().all(|s| s.len() > 20),
            "{:?}",
            times.ms[3].len()
        );
    }

    #[test]
    fn no_timestamps_stops_after_one_round() {
        let baselines = [None, Some(0)];
        let (_, summary) = run_rounds::<()>(
            &baselines,
            &plan(1e9),
            |_, _| Ok(Vec::new()),
            || 0.0,
            |_, _| {},
        )
        .unwrap();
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

    /// Rows of true times `truth` under common-mode noise: every frame of a round is scaled by
    /// the same factor, uniform in [0.5, 2), drawn anew after each round, and each frame has its
    /// own noise of +-`frame_noise / 2`. A fake clock: every frame costs a millisecond.
    fn run_common_mode(
        truth: &[f64],
        baselines: &[Option<usize>],
        frame_noise: f64,
        seed: u64,
        max_seconds: f64,
    ) -> (RoundsTimes, RoundsSummary, Vec<usize>) {
        let clock = Cell::new(0.0);
        let factor = Cell::new(1.0);
        let rng = std::cell::RefCell::new(SplitMix64(seed));
        let mut visits = Vec::new();
        let plan = RoundPlan {
            seed,
            ..plan(max_seconds)
        };
        let (times, summary) = run_rounds::<()>(
            baselines,
            &plan,
            |row, frames| {
                visits.push(row);
                clock.set(clock.get() + 0.001 * frames as f64);
                let mut rng = rng.borrow_mut();
                Ok((0..frames)
                    .map(|_| {
                        truth[row] * factor.get() * (1.0 + frame_noise * (rng.next_f64() - 0.5))
                    })
                    .collect())
            },
            || clock.get(),
            |_, _| factor.set(0.5 + 1.5 * rng.borrow_mut().next_f64()),
        )
        .unwrap();
        (times, summary, visits)
    }

    #[test]
    fn common_mode_noise_converges_on_the_ratio_and_not_on_milliseconds() {
        let truth = [1.0, 1.2, 1.5, 2.0];
        let paired = [None, Some(0), Some(0), Some(0)];
        let (times, summary, _) = run_common_mode(&truth, &paired, 0.02, 3, 0.5);
        assert_eq!(summary.stop, StopReason::Converged);
        assert_eq!(
            (summary.converged_on_ratio, summary.converged_on_ms),
            (4, 0)
        );
        // At the minimum of frames, in as many rounds as that takes.
        assert_eq!(summary.rounds as usize, plan(0.5).min_frames / 4);
        for (row, t) in truth.iter().enumerate() {
            let ratio = TimeStats::of(&times.ratios[row]).unwrap();
            assert!(
                (ratio.median / t - 1.0).abs() < 0.01,
                "row {row}: {ratio:?}"
            );
            assert_eq!(times.judged_on[row], Quantity::Ratio);
        }
        // The baseline's milliseconds are every frame drawn next to its rows.
        assert_eq!(times.ms[0].len(), 3 * times.ms[1].len());
        // The same rows without baselines: their milliseconds carry the noise, and after the same
        // frames and more none has converged.
        let alone = [None; 4];
        let (times, summary, _) = run_common_mode(&truth, &alone, 0.02, 3, 0.5);
        assert_eq!(summary.stop, StopReason::TimeCap);
        assert_eq!((summary.converged_rows, summary.converged_on_ms), (0, 0));
        assert!(times.ms[1].len() > 2 * plan(0.5).min_frames);
        assert!(times.ratios.iter().all(Vec::is_empty));
    }

    #[test]
    fn a_paired_visit_alternates_which_comes_first() {
        let (_, _, visits) = run_common_mode(&[1.0, 1.1], &[None, Some(0)], 0.02, 1, 1e9);
        assert_eq!(&visits[..8], [0, 1, 1, 0, 0, 1, 1, 0]);
    }

    #[test]
    fn two_close_ratios_rank_the_same_way_for_every_seed() {
        // 4% apart, under noise of up to 2x a round and +-5% a frame.
        let truth = [1.0, 1.10, 1.14, 1.0];
        let paired = [None, Some(0), Some(0), None];
        for seed in 1..=20 {
            let (times, summary, _) = run_common_mode(&truth, &paired, 0.1, seed, 2.0);
            let ratio = |row: usize| TimeStats::of(&times.ratios[row]).unwrap();
            assert!(ratio(1).median < ratio(2).median, "seed {seed}");
            // The rows converge on the ratio; the lone row's milliseconds, if at all, only on
            // many times their frames.
            assert!(times.converged[..3].iter().all(|c| *c), "seed {seed}");
            assert_eq!(times.judged_on[3], Quantity::Ms);
            let frames = |row: usize| times.ms[row].len();
            assert!(
                !times.converged[3] || frames(3) > 4 * frames(1).max(frames(2)),
                "seed {seed}: {} {} {}",
                frames(1),
                frames(2),
                frames(3)
            );
            assert_eq!(summary.converged_on_ratio, 3);
        }
    }
}
