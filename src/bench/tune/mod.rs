//! The tuner (docs/tuning.md): for a material, on a plane with its height map, height scale and
//! tiling, every candidate configuration's error per band of view angle against the exact oracle
//! and its GPU time on this device (`measure`), kept as a `Tuning` under the key of what it
//! depends on. `resolve` gives every `auto` material of a scene its bands, measuring where the
//! tuning file has no entry for its key.

pub mod bench_rows;
pub mod candidates;
pub mod measure;
pub mod resolve;
pub mod table;

use crate::bench::config::default_scene;
use crate::bench::run::BenchError;
use crate::bench::truth::ground_truth::MeasuredPlane;
use crate::formats::overrides;
use crate::model::material::Material;
use crate::model::material_params::MAX_AUTO_BANDS;
use crate::model::tuning::{AutoBands, Config, Tuning, TuningKey};
use crate::model::{Model, Scene};
use crate::permutation::Technique;
use crate::vk::Device;
use std::sync::Arc;

/// How the tuner measures.
#[derive(Clone, Debug, PartialEq)]
pub struct TuneConfig {
    /// The views the errors are measured at, degrees from the normal.
    pub views_deg: Vec<f64>,
    /// Bands of view angle, equal, over 0..`max_deg` (the last band open to 90).
    pub bands: usize,
    pub max_deg: f64,
    pub width: u32,
    pub height: u32,
    /// Timing: discarded frames per row, measured frames each row needs at least, and the cap on
    /// the rounds in seconds.
    pub warmup: u32,
    pub frames: usize,
    pub max_seconds: f64,
    /// Measure every material again, even where the tuning file holds its key (`tune --again`).
    pub again: bool,
    /// Time each candidate on a renderer made for each round, as the benchmark does
    /// (`BenchConfig::fresh_renderers`; `tune --keep-renderers`: one for the whole run).
    pub fresh_renderers: bool,
}

impl TuneConfig {
    /// The default: 9 views from 0 to 85 degrees, 8 bands, 160x120.
    pub fn standard() -> TuneConfig {
        TuneConfig::spanning(0.0, 85.0, 9)
    }

    /// `count` views evenly from `from` to `to` degrees, 8 bands up to `to`.
    pub fn spanning(from: f64, to: f64, count: usize) -> TuneConfig {
        let step = (to - from) / (count.max(2) - 1) as f64;
        TuneConfig {
            views_deg: (0..count.max(2)).map(|i| from + step * i as f64).collect(),
            bands: MAX_AUTO_BANDS,
            max_deg: to,
            width: 160,
            height: 120,
            warmup: 2,
            frames: 9,
            max_seconds: 20.0,
            again: false,
            fresh_renderers: true,
        }
    }

    pub fn band_deg(&self) -> f64 {
        self.max_deg / self.bands as f64
    }

    /// The middle of band `b`, degrees.
    pub fn band_middle(&self, b: usize) -> f64 {
        (b as f64 + 0.5) * self.band_deg()
    }

    /// The grid part of a tuning's key: views and image size.
    pub fn grid(&self) -> String {
        let views: Vec<String> = self.views_deg.iter().map(|v| format!("{v}")).collect();
        format!(
            "{}/{}b@{}x{}",
            views.join(","),
            self.bands,
            self.width,
            self.height
        )
    }
}

/// The plane a material is tuned on: the benchmark's plane with the material's maps, height scale
/// and `tiling`, and only the search's own settings (what `auto` draws: no layer rule by texels,
/// no mip reads, no fade, no silhouette, no shadow).
pub fn plane_of(material: &Material, tiling: f32) -> Scene {
    let mut scene = default_scene();
    scene.source = format!("tuning plane of material `{}`", material.name);
    let mut m = material.clone();
    m.auto = None;
    let p = &mut m.params;
    p.layer_texels = 0.0;
    p.mip_lod = false;
    p.fade_end = 0.0;
    p.silhouette = false;
    p.self_shadow = false;
    p.depth_offset = false;
    p.edge_discard = false;
    p.alpha_test = false;
    scene.materials = vec![m];
    for model in &mut scene.models {
        model.material = 0;
        if let Some(shape) = model.shape_mut() {
            shape.tiling = tiling;
        }
    }
    scene
}

/// The plane drawn with one candidate configuration.
fn candidate_scene(plane: &Scene, config: &Config) -> Result<Scene, String> {
    let mut scene = plane.clone();
    scene.set_technique(config.technique);
    for (key, value) in config.settings() {
        overrides::apply(&mut scene, &format!("material.{key}={value}"))?;
    }
    Ok(scene)
}

/// The plane drawn by `auto` with `config` in every band.
fn auto_scene(plane: &Scene, config: &Config) -> Scene {
    let mut scene = plane.clone();
    scene.set_technique(Technique::Auto);
    for m in &mut scene.materials {
        m.auto = Some(AutoBands::fixed(*config));
    }
    scene
}

/// The tiling of the first shape model that uses material `index` (1 where only meshes do).
pub fn tiling_of(scene: &Scene, index: usize) -> f32 {
    scene
        .models
        .iter()
        .filter(|m| m.material == index)
        .find_map(Model::shape)
        .map_or(1.0, |s| s.tiling)
}

/// The key of a material's tuning on this device.
pub fn key_of(
    device: &Device,
    plane: &MeasuredPlane,
    tiling: f32,
    config: &TuneConfig,
) -> TuningKey {
    let physical = &device.physical;
    let field = &plane.field;
    let mut hash = Fnv(0xcbf2_9ce4_8422_2325);
    hash.write(&(field.width as u64).to_le_bytes());
    hash.write(&(field.height as u64).to_le_bytes());
    for h in &field.data {
        hash.write(&h.to_bits().to_le_bytes());
    }
    TuningKey {
        height_hash: format!("{:016x}", hash.0),
        height_scale: format!("{}", plane.height_scale as f32),
        tiling: format!("{tiling}"),
        device: physical.name.clone(),
        driver: format!("{} ({})", physical.driver_name, physical.driver_info),
        tool: format!(
            "tmtechs {}, measurement {MEASUREMENT}",
            env!("CARGO_PKG_VERSION")
        ),
        grid: config.grid(),
    }
}

/// The revision of what the tuner measures, in every key's `tool`: raised when the measured
/// surface, the candidates or their timing change without the version changing (revision 2: the
/// plane's mapping that reads images the right way round; 3: renderers made for each round and
/// the times' intervals kept), so that older tunings are measured again rather than reused.
pub const MEASUREMENT: u32 = 3;

/// FNV-1a, 64 bits: a content hash with no dependency, stable across runs and machines.
struct Fnv(u64);

impl Fnv {
    fn write(&mut self, bytes: &[u8]) {
        for b in bytes {
            self.0 = (self.0 ^ u64::from(*b)).wrapping_mul(0x0100_0000_01b3);
        }
    }
}

/// Measures every candidate on a material's tuning plane (`plane_of`, its height field loaded in
/// `plane`) and returns its tuning under `key`; `label` names it on the progress bar.
pub fn tune_plane(
    device: &Arc<Device>,
    plane_scene: &Scene,
    plane: &MeasuredPlane,
    key: TuningKey,
    config: &TuneConfig,
) -> Result<Tuning, BenchError> {
    let setup = BenchError::Setup;
    let label = &plane_scene.materials[0].name;
    let configs = candidates::candidates();
    let scenes = configs
        .iter()
        .map(|c| candidate_scene(plane_scene, c))
        .collect::<Result<Vec<_>, _>>()
        .map_err(setup)?;
    let errors = measure::band_errors(device, config, plane, &scenes, label)?;
    // Timed as `auto` draws them: each alone in every band of auto's one pipeline, whose code
    // holds every kind (the same texture coordinates as its own pipeline's: tests/auto.rs).
    let in_auto: Vec<Scene> = configs.iter().map(|c| auto_scene(plane_scene, c)).collect();
    let times = measure::band_times(device, config, &in_auto)?;
    Ok(Tuning {
        key,
        band_deg: config.band_deg(),
        bands: config.bands,
        candidates: measure::candidates_measured(&configs, errors, &times),
    })
}
