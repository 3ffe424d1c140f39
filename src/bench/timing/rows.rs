//! A run's rows in the timing rounds: which row each is timed next to (its baseline), and each
//! row's times from what the rounds measured.

use crate::bench::report::BenchResult;
use crate::bench::timing::rounds::RoundsTimes;
use crate::bench::timing::stats::TimeStats;
use crate::permutation::Technique;

/// What each row's kept frames measured besides the scene pass's time: the post-processing pass's
/// milliseconds, the fragments drawn, and per scene material the milliseconds of each frame.
pub struct KeptFrames {
    pub post_ms: Vec<Vec<f64>>,
    pub fragments: Vec<Option<u64>>,
    pub material_ms: Vec<Vec<Vec<f64>>>,
}

/// The baseline of each timed row, `results` being setting-major over `views` views (row
/// `s * views + v`): the row of normal mapping at the same view where the run has it, else the
/// first setting's; `None` for the baseline's own rows, and for every row of a run of one setting.
/// With `without_maps` the rows without the maps (`results.len()..`, in the same order) have the
/// baseline's row without the maps.
pub fn baselines(results: &[BenchResult], views: usize, without_maps: bool) -> Vec<Option<usize>> {
    let rows = results.len();
    let settings = rows / views.max(1);
    let normal = (0..settings).find(|s| results[s * views].technique == Technique::Normal.name());
    let base = normal.unwrap_or(0);
    let of = |row: usize| (settings > 1 && row / views != base).then(|| base * views + row % views);
    let mut baselines: Vec<Option<usize>> = (0..rows).map(of).collect();
    if without_maps {
        baselines.extend((0..rows).map(|row| of(row).map(|b| b + rows)));
    }
    baselines
}

/// A row's name as a baseline: its technique and settings (`pom max_layers=32`).
fn baseline_name(r: &BenchResult) -> String {
    let settings = r.settings.iter().map(|(k, v)| format!(" {k}={v}"));
    format!("{}{}", r.technique, settings.collect::<String>())
}

/// Each row's times from the rounds' `times` and its `kept` frames: the scene pass's milliseconds
/// and ratio to its baseline, the post-processing pass's statistics, whether the row converged
/// and on what (with `without_maps` its time without the maps too, rows `results.len()..` of
/// `times`, which must converge as well), its fragments and the nanoseconds per fragment. A row's
/// `gpu_ms_over_normal` is its ratio's median where the baseline is normal mapping.
pub fn fill_times(
    results: &mut [BenchResult],
    baselines: &[Option<usize>],
    times: &RoundsTimes,
    kept: &KeptFrames,
    without_maps: bool,
) {
    let rows = results.len();
    let names: Vec<String> = results.iter().map(baseline_name).collect();
    let normal: Vec<bool> = results
        .iter()
        .map(|r| r.technique == Technique::Normal.name())
        .collect();
    for (row, r) in results.iter_mut().enumerate() {
        // The baseline of the row, or the row itself where it is one.
        let base = baselines[row].or(baselines.contains(&Some(row)).then_some(row));
        r.gpu_ms = TimeStats::of(&times.ms[row]).unwrap_or_default();
        r.gpu_ratio = base.and(TimeStats::of(&times.ratios[row]));
        r.ratio_baseline = base.map(|b| names[b].clone());
        r.gpu_ms_over_normal = base
            .filter(|b| normal[*b])
            .and(r.gpu_ratio.map(|t| t.median));
        r.post_ms = TimeStats::of(&kept.post_ms[row]).unwrap_or_default();
        r.converged = times.converged[row];
        r.converged_on = times.judged_on[row];
        if without_maps {
            let without = &times.ms[rows + row];
            r.gpu_ms_without_maps = Some(TimeStats::of(without).unwrap_or_default());
            r.converged &= times.converged[rows + row];
        }
        r.fragments = kept.fragments[row];
        r.ns_per_fragment = kept.fragments[row]
            .filter(|f| *f > 0)
            .map(|f| r.gpu_ms.median * 1e6 / f as f64);
    }
}
