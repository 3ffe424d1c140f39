//! What the benchmark runs (`BenchConfig`: the scene, techniques, views, frames and the rounds'
//! limits, with the built-in full and quick runs and their scene) and why a run could not
//! (`BenchError`).

use crate::formats::presets;
use crate::model::camera_path::CameraPath;
use crate::model::tuning::{Budget, Config};
use crate::model::Scene;
use crate::permutation::Technique;
use crate::render::RenderError;
use std::path::PathBuf;

/// Views of the full run, degrees from the plane's normal.
pub const VIEWS_DEG: [f64; 5] = [0.0, 45.0, 70.0, 80.0, 85.0];

/// The default cap on the timing rounds, seconds.
pub const DEFAULT_MAX_SECONDS: f64 = 150.0;

/// What to run.
#[derive(Clone, Debug)]
pub struct BenchConfig {
    pub scene: Scene,
    pub techniques: Vec<Technique>,
    pub views_deg: Vec<f64>,
    pub width: u32,
    pub height: u32,
    /// Measured frames each row needs at least (more rounds run until the intervals converge). The
    /// default, 15 (three visits), is what the time cap affords every row at 320x240 on lavapipe:
    /// a round over every row and its baseline takes a sixth or more of the cap (`rounds` in
    /// results.json), and the rows left after the first rounds need the rest.
    pub frames: u32,
    /// Discarded frames per row before the first round.
    pub warmup: u32,
    /// Measured frames per row in each round.
    pub frames_per_visit: u32,
    /// Discarded frames at the start of each visit: on lavapipe the first frame after another
    /// renderer ran is several times slower (its threads and caches are cold).
    pub settle_frames: u32,
    /// Whether each round draws a setting with a renderer made for that round (its own pipelines,
    /// textures and targets, so its own memory placement): on lavapipe one renderer's frames can
    /// run markedly slower than an identical renderer's for as long as it lives, so a row timed on
    /// one renderer carries that renderer's luck into its median.
    pub fresh_renderers: bool,
    /// No round starts after this many seconds of timing rounds.
    pub max_seconds: f64,
    /// A row has converged when its median's 95% interval has a half-width of at most this share
    /// of the median.
    pub target_half_width: f64,
    /// Seed of the order within the rounds.
    pub seed: u64,
    /// Sweep layer counts, binary, secant and cone steps and tessellation factors instead of one
    /// default setting.
    pub sweep: bool,
    /// `--views`: the scene's views to measure (`camera`, a `<view>`'s name) or new ones
    /// (`NAME=EYE/TARGET`); empty: the camera and every `<view>` (scene_bench.rs).
    pub views: Vec<String>,
    /// The command line's `--set` assignments, already applied to `scene`. Outside a sweep a
    /// `material.FIELD=VALUE` one also replaces the benchmark's own value of that field (POM's and
    /// steep parallax's layer counts, relief's binary steps, tessellation's factor), which would
    /// otherwise be set over it: the rows run what was asked for, and their settings say so. A
    /// sweep's points keep their values (they are what it varies).
    pub sets: Vec<String>,
    /// `--without-maps`: time every row a second time with `settings.map_reads` false, in the same
    /// interleaved rounds, so that each row also has its time without the maps' reads
    /// (`BenchResult::gpu_ms_without_maps`).
    pub without_maps: bool,
    /// `--full-maps`: measure a plane run's file maps as they are, not at the level its views
    /// resolve (`bench::view_level`).
    pub full_maps: bool,
    pub out_dir: PathBuf,
    /// The tuning file `auto` reads (docs/tuning.md).
    pub tuning: PathBuf,
    /// With `auto` among the techniques, what it was tuned for (`tune::bench_rows::prepare`).
    pub tuned: Option<TunedRun>,
    /// `--path`: the camera path along which every setting's shimmer is measured
    /// (`bench::temporal`).
    pub path: Option<CameraPath>,
    /// `--supersampling`: the path's reference is drawn at this many samples per pixel along
    /// each side.
    pub supersampling: u32,
}

impl BenchConfig {
    /// The built-in default run: every technique (and the reference) at every view.
    pub fn full(out_dir: PathBuf) -> BenchConfig {
        let mut techniques = Technique::ALL.to_vec();
        techniques.extend(Technique::NEW);
        techniques.push(Technique::Reference);
        BenchConfig {
            scene: default_scene(),
            techniques,
            views_deg: VIEWS_DEG.to_vec(),
            width: 320,
            height: 240,
            frames: 15,
            warmup: 10,
            frames_per_visit: 5,
            settle_frames: 1,
            fresh_renderers: true,
            max_seconds: DEFAULT_MAX_SECONDS,
            target_half_width: 0.02,
            seed: 1,
            sweep: false,
            views: Vec::new(),
            sets: Vec::new(),
            without_maps: false,
            full_maps: false,
            out_dir,
            tuning: PathBuf::from("target/tmtechs-tune/tuning.json"),
            tuned: None,
            path: None,
            supersampling: 4,
        }
    }

    /// A smoke run that finishes in seconds: two views, a small image, few frames.
    pub fn quick(out_dir: PathBuf) -> BenchConfig {
        BenchConfig {
            views_deg: vec![0.0, 70.0],
            width: 128,
            height: 96,
            frames: 6,
            warmup: 2,
            frames_per_visit: 3,
            max_seconds: 5.0,
            ..BenchConfig::full(out_dir)
        }
    }
}

/// The built-in default scene: the plane with the project's bricks, a strong relief.
pub fn default_scene() -> Scene {
    let mut scene = presets::by_name("default").expect("the default preset exists");
    scene.source = "built-in benchmark scene (plane, generated bricks)".into();
    scene.materials[0].params.height_scale = 0.08;
    scene
}

/// The name of the texture set a benchmark scene measures (its first material's), as rows name it.
/// A set drawn block-compressed is `SET:bc`.
pub fn textures_of(scene: &Scene) -> String {
    let Some(m) = scene.materials.first() else {
        return "none".into();
    };
    let compression = m.params.texture_compression;
    match compression {
        crate::model::material_params::TextureCompression::None => {
            crate::formats::texture_set::source_name(&m.textures)
        }
        _ => format!(
            "{}:{}",
            crate::formats::texture_set::source_name(&m.textures),
            compression.name()
        ),
    }
}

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

/// Why the benchmark could not run.
#[derive(thiserror::Error, Debug)]
pub enum BenchError {
    #[error(transparent)]
    Render(#[from] RenderError),
    #[error("{0}")]
    Setup(String),
}

impl From<crate::vk::VkError> for BenchError {
    fn from(e: crate::vk::VkError) -> Self {
        BenchError::Render(e.into())
    }
}
