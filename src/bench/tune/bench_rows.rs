//! `auto` in the benchmark: the scene's materials take their bands from the tuning file (measured
//! where it has none), the cheapest single configuration that meets the budget at every band is
//! run beside it, and both rows say so (`TunedRow`): the budget, whether the row's view was one of
//! the tuning's, and whether its measured error met the budget.

use super::resolve::{resolve, Which};
use super::TuneConfig;
use crate::bench::report::BenchResult;
use crate::bench::run::{BenchConfig, BenchError, Setting};
use crate::model::tuning::{Budget, Config};
use crate::permutation::Technique;
use crate::vk::Device;
use serde::Serialize;
use std::fmt::Write;
use std::sync::Arc;

/// What a run with `auto` was tuned for.
#[derive(Clone, Debug, PartialEq)]
pub struct TunedRun {
    /// The first tuned material's budget, the one the rows report.
    pub budget: Budget,
    /// The cheapest configuration that meets it in every band, if any.
    pub fixed: Option<Config>,
    /// The tuning's views, degrees.
    pub grid_deg: Vec<f64>,
}

/// A tuned row's part of the results: `auto` or the fixed configuration it is compared with.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TunedRow {
    /// `auto` or `fixed`.
    pub role: &'static str,
    pub budget_texels: f64,
    pub budget_over_1_texel: Option<f64>,
    /// Whether the view was not one of the tuning's views.
    pub held_out: bool,
    /// Whether the row's measured mean error (and share over one texel) met the budget.
    pub met: bool,
}

/// With `auto` among the techniques: every height-mapped material's tuning found or measured,
/// the bands set on the scene, `config.tuned` filled in.
pub fn prepare(device: &Arc<Device>, config: &mut BenchConfig) -> Result<(), BenchError> {
    if !config.techniques.contains(&Technique::Auto) {
        return Ok(());
    }
    let tune = TuneConfig::standard();
    let mut scene = config.scene.clone();
    scene.set_technique(Technique::Auto);
    let tuned = resolve(
        device,
        &mut scene,
        &config.tuning,
        &tune,
        Which::HeightMapped,
    )?;
    let first = tuned.first().ok_or_else(|| {
        BenchError::Setup(format!(
            "{}: auto needs a height-mapped material",
            scene.source
        ))
    })?;
    for (m, tuned) in config.scene.materials.iter_mut().zip(&scene.materials) {
        m.auto.clone_from(&tuned.auto);
    }
    config.tuned = Some(TunedRun {
        budget: first.budget,
        fixed: first.tuning.cheapest_fixed(&first.budget).map(|c| c.config),
        grid_deg: tune.views_deg,
    });
    Ok(())
}

/// The fixed configuration's setting, unless the settings already hold it.
pub fn fixed_setting(tuned: &TunedRun, settings: &[Setting]) -> Option<Setting> {
    let fixed = tuned.fixed?;
    let setting = Setting {
        technique: fixed.technique,
        values: fixed
            .settings()
            .into_iter()
            .map(|(k, v)| (k, v.parse().unwrap_or(0.0)))
            .collect(),
        swept: None,
    };
    (!settings.contains(&setting)).then_some(setting)
}

/// Marks the `auto` rows and the fixed configuration's rows.
pub fn mark(results: &mut [BenchResult], tuned: &TunedRun) {
    let fixed = tuned.fixed.map(|f| {
        let values: Vec<(String, f64)> = f
            .settings()
            .into_iter()
            .map(|(k, v)| (k, v.parse().unwrap_or(0.0)))
            .collect();
        (f.technique.name(), values)
    });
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
