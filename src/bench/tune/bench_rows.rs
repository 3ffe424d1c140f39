//! `auto` in the benchmark: before the run, the scene's materials take their bands from the
//! tuning file (measured where it has none), and the run learns what it was tuned for
//! (`config::TunedRun`), which `tuned_rows` marks the rows with.

use super::resolve::{resolve, Which};
use super::TuneConfig;
use crate::bench::config::{BenchConfig, BenchError, TunedRun};
use crate::permutation::Technique;
use crate::vk::Device;
use std::sync::Arc;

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
