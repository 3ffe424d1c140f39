//! The one way a scene is loaded, for the commands, the benchmark, the stability suite and the
//! viewer: a scene or model file, or a built-in preset ([`SceneSource`]); then, as the caller
//! asks, one technique for every material and `KEY=VALUE` assignments in order ([`assign`]).
//! Checking the whole scene is the caller's last step (`Scene::check`).

use crate::formats::{overrides, presets, xml};
use crate::model::Scene;
use crate::permutation::Technique;
use std::fmt;
use std::path::Path;

/// Where a scene comes from.
#[derive(Clone, Copy, Debug)]
pub enum SceneSource<'a> {
    /// A scene file (docs/scene-format.md) or a model file it wraps.
    File(&'a Path),
    /// A built-in preset (`tmtechs list presets`).
    Preset(&'a str),
}

impl<'a> SceneSource<'a> {
    /// `--scene FILE` or `--preset NAME` (exclusive), `default` when neither is given.
    pub fn of(file: Option<&'a Path>, preset: Option<&'a str>) -> SceneSource<'a> {
        match file {
            Some(path) => SceneSource::File(path),
            None => SceneSource::Preset(preset.unwrap_or("default")),
        }
    }
}

/// The scene `source` names, as read; the error names the file (and line) or lists the presets.
pub fn load(source: SceneSource) -> Result<Scene, String> {
    match source {
        SceneSource::File(path) => xml::load_scene(path).map_err(|e| e.to_string()),
        SceneSource::Preset(name) => presets::by_name(name).ok_or_else(|| {
            let names: Vec<&str> = presets::list().iter().map(|p| p.name).collect();
            format!("unknown preset `{name}`; presets: {}", names.join(", "))
        }),
    }
}

/// An assignment that did not apply, and why.
#[derive(Debug)]
pub struct AssignError {
    pub assignment: String,
    pub message: String,
}

impl fmt::Display for AssignError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

/// Draws every material of `scene` with `technique` when given, then applies each assignment
/// (`material.height_scale=0.08`, docs/scene-format.md) in order.
pub fn assign<S: AsRef<str>>(
    scene: &mut Scene,
    technique: Option<Technique>,
    assignments: &[S],
) -> Result<(), AssignError> {
    if let Some(t) = technique {
        scene.set_technique(t);
    }
    for a in assignments {
        let a = a.as_ref();
        overrides::apply(scene, a).map_err(|message| AssignError {
            assignment: a.to_string(),
            message,
        })?;
    }
    Ok(())
}

/// The technique called `name`; the error lists the compiled ones.
pub fn technique(name: &str) -> Result<Technique, String> {
    Technique::from_name(name).ok_or_else(|| {
        format!(
            "unknown technique `{name}`; techniques: {}",
            Technique::COMPILED.map(|t| t.name()).join(", ")
        )
    })
}
