//! `bench --textures LIST`: the benchmark on several texture sets in one run.
//!
//! An entry is a generated set's name (`spikes`) or a scene file (`FILE.xml`) whose first
//! material's maps, with their conventions, are the set (so a real file set is measured as a scene
//! states it). Each set is an ordinary run ([`super::benchmark`]) of the same scene with its
//! materials' textures switched to that set, into its own sub-folder `OUT/SET/` (so its pictures and per-set reports
//! never collide with another set's); the rows are then merged into one report at `OUT/` whose
//! table, CSV and JSON name the set in every row and whose chart has a row of panels per set.
//! Kept apart from the timing loop so that changes to either stay small.

use super::benchmark;
use crate::bench::report::chart::write_chart;
use crate::bench::report::BenchReport;
use crate::bench::run::{BenchConfig, BenchError};
use crate::formats::overrides;
use crate::formats::scene_source::{self, SceneSource};
use crate::formats::texture_set::source_name;
use crate::model::generated_sets;
use crate::model::Scene;
use crate::vk::Device;
use std::sync::Arc;

/// Whether a `--textures` entry names a scene file rather than a generated set.
fn is_scene_file(entry: &str) -> bool {
    entry.ends_with(".xml")
}

/// A `--textures` entry split into the set and its variant: `bricks:bc` is the generated bricks
/// drawn with `texture_compression="bc"`.
fn variant(entry: &str) -> (&str, Option<&str>) {
    match entry.rsplit_once(':') {
        Some((set, "bc")) => (set, Some("bc")),
        _ => (entry, None),
    }
}

/// Checks a `--textures` list: every entry a generated set or a scene file, with or without the
/// `:bc` variant, no repeats.
pub fn check_sets(sets: &[String]) -> Result<(), String> {
    for (i, entry) in sets.iter().enumerate() {
        let (set, _) = variant(entry);
        if !is_scene_file(set) && !generated_sets::NAMES.contains(&set) {
            return Err(format!(
                "--textures: unknown generated set `{set}` (and not a scene FILE.xml); sets: {}",
                generated_sets::NAMES.join(", ")
            ));
        }
        if sets[..i].contains(entry) {
            return Err(format!("--textures: `{entry}` is named twice"));
        }
    }
    Ok(())
}

/// Switches every material of `scene` to the set `entry` names, drawn block-compressed for the
/// `:bc` variant; returns the set's folder name (`bricks`, `bricks-bc`).
pub fn apply_set(scene: &mut Scene, entry: &str) -> Result<String, String> {
    let (set, variant) = variant(entry);
    let name = switch_set(scene, set)?;
    let Some(variant) = variant else {
        return Ok(name);
    };
    overrides::apply(scene, &format!("material.texture_compression={variant}"))?;
    Ok(format!("{name}-{variant}"))
}

/// Switches every material of `scene` to the set `entry` names; returns the set's name.
fn switch_set(scene: &mut Scene, entry: &str) -> Result<String, String> {
    if !is_scene_file(entry) {
        overrides::apply(scene, &format!("material.textures={entry}"))?;
        return Ok(entry.to_string());
    }
    let source = scene_source::load(SceneSource::File(std::path::Path::new(entry)))
        .map_err(|e| format!("--textures {entry}: {e}"))?;
    let from = source
        .materials
        .first()
        .ok_or_else(|| format!("--textures {entry}: the scene has no material"))?;
    for m in &mut scene.materials {
        m.textures = from.textures.clone();
        m.normal_y = from.normal_y;
    }
    Ok(source_name(&from.textures))
}

/// Runs `config` once per set and writes the merged report into `config.out_dir`.
pub fn run_sets(
    device: &Arc<Device>,
    config: &BenchConfig,
    sets: &[String],
) -> Result<BenchReport, BenchError> {
    check_sets(sets).map_err(BenchError::Setup)?;
    let mut merged: Option<BenchReport> = None;
    let mut names = std::collections::BTreeSet::new();
    for entry in sets {
        let mut one = config.clone();
        let set = apply_set(&mut one.scene, entry).map_err(BenchError::Setup)?;
        if !names.insert(set.clone()) {
            return Err(BenchError::Setup(format!(
                "--textures: two sets are named `{set}` (their folder); measure them in two runs"
            )));
        }
        one.out_dir = config.out_dir.join(&set);
        let mut report = benchmark(device, &one)?;
        for r in &mut report.results {
            r.picture = format!("{set}/{}", r.picture);
            r.error_map = format!("{set}/{}", r.error_map);
            r.cost_map = format!("{set}/{}", r.cost_map);
        }
        merged = Some(match merged {
            None => report,
            Some(mut all) => {
                all.texture = format!("{}, {}", all.texture, report.texture);
                all.wall_seconds += report.wall_seconds;
                all.peak_resident_bytes = report.peak_resident_bytes;
                all.reduced_maps.extend(report.reduced_maps);
                all.results.extend(report.results);
                all
            }
        });
    }
    let report = merged.ok_or_else(|| BenchError::Setup("--textures: no set named".into()))?;
    write_merged(&report, config).map_err(BenchError::Setup)?;
    Ok(report)
}

fn write_merged(report: &BenchReport, config: &BenchConfig) -> Result<(), String> {
    let out = &config.out_dir;
    report.write_json(&out.join("results.json"))?;
    report.write_csv(&out.join("results.csv"))?;
    report.write_markdown(&out.join("report.md"))?;
    let mut names: Vec<String> = Vec::new();
    for r in &report.results {
        if !names.contains(&r.technique) {
            names.push(r.technique.clone());
        }
    }
    write_chart(&out.join("error_vs_time"), &report.results, &names)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn set_lists_are_checked() {
        let list = |s: &[&str]| s.iter().map(|x| x.to_string()).collect::<Vec<_>>();
        assert!(check_sets(&list(&["bricks", "spikes", "terraces", "noise"])).is_ok());
        let e = check_sets(&list(&["bricks", "marble"])).unwrap_err();
        assert!(e.contains("marble") && e.contains("spikes"), "{e}");
        assert!(check_sets(&list(&["noise", "noise"]))
            .unwrap_err()
            .contains("twice"));
        assert!(check_sets(&list(&["bricks", "scenes/real.xml"])).is_ok());
        assert!(check_sets(&list(&["bricks", "bricks:bc", "scenes/real.xml:bc"])).is_ok());
        assert!(check_sets(&list(&["bricks:zip"]))
            .unwrap_err()
            .contains("bricks:zip"));
    }
}
