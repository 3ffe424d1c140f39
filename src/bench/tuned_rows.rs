//! The rows of a run with `auto` (docs/tuning.md): the cheapest single configuration within the
//! budget at every band runs beside `auto`, both rows are marked (`report::TunedRow`: the budget,
//! whether the row's view was one of the tuning's, whether its measured error met the budget), and
//! `tuned.md` compares them per view.

use crate::bench::config::TunedRun;
use crate::bench::report::{BenchResult, TunedRow};
use crate::bench::settings::Setting;
use crate::model::tuning::Config;
use crate::permutation::Technique;
use std::collections::BTreeMap;
use std::fmt::Write;

/// A configuration's settings as a row holds them.
fn row_values(config: &Config) -> BTreeMap<String, f64> {
    let values = config.settings().into_iter();
    values.map(|(k, v)| (k.to_string(), f64::from(v))).collect()
}

/// The fixed configuration's setting, unless the settings already hold it.
pub fn fixed_setting(tuned: &TunedRun, settings: &[Setting]) -> Option<Setting> {
    let fixed = tuned.fixed?;
    let setting = Setting {
        technique: fixed.technique,
        values: row_values(&fixed),
        swept: None,
    };
    (!settings.contains(&setting)).then_some(setting)
}

/// Marks the `auto` rows and the fixed configuration's rows.
pub fn mark(results: &mut [BenchResult], tuned: &TunedRun) {
    let fixed = tuned.fixed.map(|f| (f.technique.name(), row_values(&f)));
    for r in results.iter_mut() {
        let is_fixed = fixed.as_ref().is_some_and(|(name, values)| {
            r.technique == *name && values.iter().all(|(k, v)| r.settings.get(k) == Some(v))
        });
        let role = match (r.technique == Technique::Auto.name(), is_fixed) {
            (true, _) => "auto",
            (false, true) => "fixed",
            _ => continue,
        };
        let b = &tuned.budget;
        r.tuned = Some(TunedRow {
            role,
            budget_texels: b.mean_texels,
            budget_over_1_texel: b.max_over,
            held_out: !tuned.grid_deg.iter().any(|g| (g - r.view_deg).abs() < 1e-9),
            met: r.uv_error_texels.mean <= b.mean_texels
                && b.max_over.is_none_or(|o| r.over_1_texel <= o),
        });
    }
}

/// The comparison per view: auto's error, whether it met the budget, its time and the fixed
/// configuration's, as markdown.
pub fn summary(results: &[BenchResult], tuned: &TunedRun) -> String {
    let fixed = tuned
        .fixed
        .map_or("none meets the budget everywhere".into(), |f| f.label());
    let mut s = format!(
        "## auto against one configuration\n\nbudget {} texel mean; the cheapest single \
         configuration within it at every band: {fixed}\n\n| textures | view | held out | auto \
         texels | met | auto ms | fixed ms | auto / fixed |\n|---|---|---|---|---|---|---|---|\n",
        tuned.budget.mean_texels
    );
    let role = |r: &BenchResult, role: &str| r.tuned.as_ref().is_some_and(|t| t.role == role);
    for auto in results.iter().filter(|r| role(r, "auto")) {
        let t = auto.tuned.as_ref().expect("a tuned row");
        let fixed_ms = results
            .iter()
            .find(|r| role(r, "fixed") && r.view == auto.view && r.textures == auto.textures)
            .map(|r| r.gpu_ms.median);
        let cell = |v: Option<f64>| v.map_or("-".into(), |v| format!("{v:.3}"));
        let _ = writeln!(
            s,
            "| {} | {} | {} | {:.4} | {} | {:.3} | {} | {} |",
            auto.textures,
            auto.view,
            if t.held_out { "yes" } else { "no" },
            auto.uv_error_texels.mean,
            if t.met { "yes" } else { "NO" },
            auto.gpu_ms.median,
            cell(fixed_ms),
            cell(
                fixed_ms
                    .filter(|f| *f > 0.0)
                    .map(|f| auto.gpu_ms.median / f)
            ),
        );
    }
    s
}
