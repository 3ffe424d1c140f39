//! The measurement (docs/architecture.md, section 9): the exact CPU oracle, the per-pixel ground
//! truth, error metrics, timing statistics, and the benchmark that runs them and writes its
//! reports.

pub mod compression;
pub mod config;
pub mod metrics;
pub mod report;
pub mod run;
pub mod scene_bench;
pub mod sets;
mod settings;
pub mod stability;
pub mod temporal;
pub mod timers;
pub mod timing;
pub mod truth;
pub mod tune;
pub mod tuned_rows;
pub mod view_level;

use std::sync::Arc;

/// Runs the benchmark `config` asks for and writes every output into `config.out_dir`: the scene
/// benchmark (`scene_bench`) when the scene is not one plane model or names views, else the plane
/// benchmark (`run`); with `auto`, its tunings first and `tuned.md`, auto against the cheapest
/// fixed configuration.
pub fn benchmark(
    device: &Arc<crate::vk::Device>,
    config: &run::BenchConfig,
) -> Result<report::BenchReport, run::BenchError> {
    temporal::check(config)?;
    let mut config = config.clone();
    tune::bench_rows::prepare(device, &mut config)?;
    let report = if scene_bench::is_scene_run(&config) {
        scene_bench::run(device, &config)
    } else {
        run::run_plane(device, &config)
    }?;
    if let Some(tuned) = &config.tuned {
        let path = config.out_dir.join("tuned.md");
        std::fs::write(&path, tuned_rows::summary(&report.results, tuned))
            .map_err(|e| run::BenchError::Setup(format!("cannot write {}: {e}", path.display())))?;
    }
    Ok(report)
}
