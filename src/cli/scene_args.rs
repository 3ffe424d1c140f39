//! Which scene a command draws: a scene file or a preset, then `--technique`, then each `--set`.

use crate::formats::scene_source::{self, SceneSource};
use crate::model::Scene;
use anyhow::{anyhow, Result};
use clap::Args;
use std::path::Path;
use std::path::PathBuf;

/// Which scene a command draws: a file or a preset, then --technique, then each --set in order.
#[derive(Args)]
pub struct SceneArgs {
    /// A scene file (docs/scene-format.md).
    #[arg(long, value_name = "FILE", conflicts_with = "preset")]
    pub scene: Option<PathBuf>,
    /// A built-in preset (`tmtechs list presets`); `default` when no --scene is given.
    #[arg(long, value_name = "NAME")]
    pub preset: Option<String>,
    /// Draw every material with this technique (`tmtechs list techniques`).
    #[arg(long)]
    pub technique: Option<String>,
    /// Override a scene attribute, e.g. `material.height_scale=0.08` or `camera.eye=0,1,2`.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub sets: Vec<String>,
}

/// Where a command's scene comes from: `--scene FILE` or `--preset NAME` (clap makes them
/// exclusive), `default` when neither is given; a file's warnings are printed.
pub fn base_scene(file: Option<&Path>, preset: Option<&str>) -> Result<Scene> {
    let scene = scene_source::load(SceneSource::of(file, preset)).map_err(|e| anyhow!(e))?;
    print_warnings(&scene);
    Ok(scene)
}

/// What was missing but did not stop the scene (an OBJ file's MTL or textures), one line each on
/// stderr; they never start with `tmtechs:`, which marks the one line of a failure.
pub fn print_warnings(scene: &Scene) {
    for w in &scene.warnings {
        eprintln!("warning: {w}");
    }
}

/// The scene a command's scene arguments name: a file or a preset, then --technique, then each
/// --set in order.
pub fn load_scene_args(args: &SceneArgs) -> Result<Scene> {
    let base = base_scene(args.scene.as_deref(), args.preset.as_deref())?;
    load_scene(base, args.technique.as_deref(), &args.sets)
}

/// `scene` with --technique and each --set applied, checked whole.
pub fn load_scene(mut scene: Scene, technique: Option<&str>, sets: &[String]) -> Result<Scene> {
    let technique = technique
        .map(scene_source::technique)
        .transpose()
        .map_err(|e| anyhow!(e))?;
    scene_source::assign(&mut scene, technique, sets).map_err(|e| anyhow!(e))?;
    scene.check().map_err(|e| anyhow!(e))?;
    Ok(scene)
}
