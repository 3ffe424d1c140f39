//! `tmtechs tune`: for every height-mapped material of a scene (or a texture set on the benchmark's
//! plane), every candidate configuration's error per band of view angle and its GPU time on this
//! device, kept in the tuning file; then the table of what each material's budget chooses
//! (docs/tuning.md). `auto` materials elsewhere (`render`, `bench`, `view`) use the same file.

use super::scene_args::{load_scene, SceneArgs};
use super::{check_validation, parse_size, Global};
use crate::bench::tune::resolve::{resolve, Which};
use crate::bench::tune::{table, TuneConfig};
use crate::model::Scene;
use crate::permutation::Technique;
use anyhow::{anyhow, bail, Result};
use clap::Args;
use std::sync::Arc;

#[derive(Args)]
pub struct TuneArgs {
    #[command(flatten)]
    pub scene: SceneArgs,
    /// A texture set on the benchmark's plane instead of a scene: a generated set (bricks, spikes,
    /// terraces, noise) or a scene file whose first material's maps are the set.
    #[arg(long, value_name = "SET", conflicts_with_all = ["scene", "preset"])]
    pub textures: Option<String>,
    /// The error budget: mean texture-coordinate error in texels (every tuned material's
    /// `error_budget`; default: each material's own, 0.1 unless set).
    #[arg(long, value_name = "TEXELS")]
    pub budget: Option<f32>,
    /// Also at most this percentage of pixels more than one texel off (`budget_over_percent`).
    #[arg(long, value_name = "PCT")]
    pub max_over: Option<f32>,
    /// The tuning views, degrees from the normal: FROM-TO (9 views evenly, bands up to TO).
    #[arg(long, value_name = "FROM-TO", default_value = "0-85", value_parser = parse_views)]
    pub views: (f64, f64),
    /// Image size of the measurements.
    #[arg(long, value_parser = parse_size, default_value = "160x120")]
    pub size: (u32, u32),
    /// The cap on each material's timing rounds, seconds.
    #[arg(long, value_name = "SECONDS", default_value_t = 20.0)]
    pub max_seconds: f64,
    /// Measure every material again, even where the tuning file holds its key.
    #[arg(long)]
    pub again: bool,
    /// Time each candidate on one renderer for the whole run instead of one made for each round
    /// (as `bench --keep-renderers`).
    #[arg(long)]
    pub keep_renderers: bool,
}

fn parse_views(s: &str) -> Result<(f64, f64), String> {
    let (a, b) = s
        .split_once('-')
        .ok_or_else(|| format!("`{s}` is not FROM-TO (degrees)"))?;
    let parse = |v: &str| {
        v.trim()
            .parse::<f64>()
            .map_err(|_| format!("`{v}` is not a number"))
    };
    let (from, to) = (parse(a)?, parse(b)?);
    if !(0.0 <= from && from < to && to <= 89.0) {
        return Err(format!(
            "`{s}`: the views must satisfy 0 <= FROM < TO <= 89"
        ));
    }
    Ok((from, to))
}

/// The scene to tune: the named scene, or the benchmark's plane with `--textures`' set; then the
/// budget's assignments.
fn scene_of(args: &TuneArgs) -> Result<Scene> {
    let mut sets = args.scene.sets.clone();
    if let Some(b) = args.budget {
        sets.push(format!("material.error_budget={b}"));
    }
    if let Some(p) = args.max_over {
        sets.push(format!("material.budget_over_percent={p}"));
    }
    let base = match &args.textures {
        Some(set) => {
            let mut scene = crate::bench::config::default_scene();
            crate::bench::sets::apply_set(&mut scene, set).map_err(|e| anyhow!(e))?;
            scene
        }
        None => super::scene_args::base_scene(
            args.scene.scene.as_deref(),
            args.scene.preset.as_deref(),
        )?,
    };
    load_scene(base, args.scene.technique.as_deref(), &sets)
}

pub fn tune(global: &Global, args: TuneArgs) -> Result<()> {
    let mut scene = scene_of(&args)?;
    let mut config = TuneConfig::spanning(args.views.0, args.views.1, 9);
    (config.width, config.height) = args.size;
    if !(args.max_seconds.is_finite() && args.max_seconds >= 0.0) {
        bail!("--max-seconds must be a number of seconds, at least 0");
    }
    config.max_seconds = args.max_seconds;
    config.again = args.again;
    config.fresh_renderers = !args.keep_renderers;
    let device = crate::gpu::open(global.validate, global.device.as_deref())?;
    let counts = device.instance.validation_counts();
    let tuned = resolve(
        &device,
        &mut scene,
        &global.tuning,
        &config,
        Which::HeightMapped,
    )?;
    if tuned.is_empty() {
        bail!("{}: no material has a height map to tune", scene.source);
    }
    for t in &tuned {
        print!("{}", table::text(t));
    }
    println!("tunings in {}", global.tuning.display());
    drop(device);
    check_validation(counts)
}

/// Gives every `auto` material of `scene` its bands from the tuning file, measuring those it has
/// no entry for (each printed), with the tuner's default grid.
pub fn resolve_auto(
    global: &Global,
    device: &Arc<crate::vk::Device>,
    scene: &mut Scene,
) -> Result<()> {
    if !scene
        .materials
        .iter()
        .any(|m| m.technique == Technique::Auto)
    {
        return Ok(());
    }
    let tuned = resolve(
        device,
        scene,
        &global.tuning,
        &TuneConfig::standard(),
        Which::Auto,
    )?;
    for t in tuned.iter().filter(|t| t.measured) {
        print!("{}", table::text(t));
    }
    Ok(())
}
