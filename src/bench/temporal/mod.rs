//! Shimmer along a camera path (docs/bench-format.md, "Shimmer"): every setting of a run drawn at
//! each frame of the path, against the exact technique drawn at k x k samples per pixel
//! (`reference`), summarised as still-frame errors and the temporal residual (`residual`), with a
//! flipbook per setting (`flipbook`); the report shows them (`report::temporal`,
//! `report::shimmer_chart`).

pub mod flipbook;
pub mod reference;
pub mod residual;

use crate::bench::config::{textures_of, BenchConfig, BenchError};
use crate::bench::settings::Setting;
use crate::bench::timing::stats::TimeStats;
use crate::model::camera::Camera;
use crate::model::camera_path::CameraPath;
use crate::model::Scene;
use crate::render::headless::Headless;
use crate::vk::Device;
use flipbook::Flipbook;
use reference::ReferenceFrame;
use residual::{TemporalAccumulator, TemporalMeasures};
use serde::Serialize;
use std::sync::Arc;

/// Frames drawn and discarded before a setting's first path frame: lavapipe's first frames after
/// another renderer ran are slower.
const WARMUP_FRAMES: u32 = 2;

/// The most memory the reference's pictures of a path may take (they are kept for every setting):
/// a longer path or a larger image is refused before anything is drawn.
pub const MAX_REFERENCE_BYTES: u64 = 2 << 30;

/// One setting's shimmer along the path.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TemporalResult {
    pub technique: String,
    pub textures: String,
    pub settings: std::collections::BTreeMap<String, f64>,
    pub path: String,
    pub supersampling: u32,
    #[serde(flatten)]
    pub measures: TemporalMeasures,
    /// The scene pass's GPU time of each path frame (one per frame, drawn in path order).
    pub gpu_ms: TimeStats,
    /// The flipbook, relative to the output folder.
    pub flipbook: String,
}

/// Refuses a run whose path's reference pictures would take more than `MAX_REFERENCE_BYTES`,
/// before anything is drawn.
pub fn check(config: &BenchConfig) -> Result<(), BenchError> {
    let Some(path) = &config.path else {
        return Ok(());
    };
    let (w, h) = (config.width, config.height);
    let bytes = path.frames as u64 * w as u64 * h as u64 * 4;
    if bytes <= MAX_REFERENCE_BYTES {
        return Ok(());
    }
    Err(BenchError::Setup(format!(
        "--path {}: {} frames at {w}x{h} would keep {:.1} GiB of reference pictures (at most {} \
         GiB): fewer --path-frames or a smaller --size",
        path.name,
        path.frames,
        bytes as f64 / (1u64 << 30) as f64,
        MAX_REFERENCE_BYTES >> 30
    )))
}

/// Measures every setting (`scenes[i]` draws `settings[i]`) along `path` against the reference
/// at `config.supersampling`, writing each setting's flipbook into `config.out_dir/flipbooks/`.
pub fn measure(
    device: &Arc<Device>,
    config: &BenchConfig,
    path: &CameraPath,
    settings: &[Setting],
    scenes: &[Scene],
) -> Result<Vec<TemporalResult>, BenchError> {
    let setup = BenchError::Setup;
    let size = (config.width, config.height);
    let cameras = path.cameras(&config.scene.camera);
    let dir = config.out_dir.join("flipbooks");
    std::fs::create_dir_all(&dir)
        .map_err(|e| setup(format!("cannot create {}: {e}", dir.display())))?;
    let progress = crate::progress::bar(settings.len(), "");
    // Settings shaded alike share one reference.
    let mut references: Vec<(Scene, Vec<ReferenceFrame>)> = Vec::new();
    let mut results = Vec::new();
    for (setting, scene) in settings.iter().zip(scenes) {
        let name = setting.technique.name();
        progress.set_message(format!("{name} along the {} path", path.name));
        let key = reference::reference_scene(scene);
        let index = match references.iter().position(|(s, _)| *s == key) {
            Some(i) => i,
            None => {
                let frames = reference::reference_frames(
                    device,
                    scene,
                    &cameras,
                    size,
                    config.supersampling,
                )?;
                references.push((key, frames));
                references.len() - 1
            }
        };
        let flipbook = format!("flipbooks/{}-{}.png", setting.stem(), path.name);
        let (measures, gpu_ms, book) =
            along_path(device, scene, &cameras, size, &references[index].1)?;
        book.write(&config.out_dir.join(&flipbook)).map_err(setup)?;
        results.push(TemporalResult {
            technique: name.to_string(),
            textures: textures_of(scene),
            settings: setting.values.clone(),
            path: path.name.clone(),
            supersampling: config.supersampling,
            measures,
            gpu_ms,
            flipbook,
        });
        progress.inc(1);
    }
    progress.finish_and_clear();
    Ok(results)
}

/// Draws `scene` at each of `cameras` against `reference`'s frames: the measures, each frame's
/// GPU time and the flipbook.
fn along_path(
    device: &Arc<Device>,
    scene: &Scene,
    cameras: &[Camera],
    (width, height): (u32, u32),
    reference: &[ReferenceFrame],
) -> Result<(TemporalMeasures, TimeStats, Flipbook), BenchError> {
    let mut scene = scene.clone();
    let mut renderer = Headless::new(device, &scene, width, height, false)?;
    scene.camera = cameras[0];
    for _ in 0..WARMUP_FRAMES {
        renderer.render(&scene)?;
    }
    let mut acc = TemporalAccumulator::new(width, height);
    let mut book = Flipbook::new(width, height);
    let mut ms = Vec::new();
    for (camera, reference) in cameras.iter().zip(reference) {
        scene.camera = *camera;
        if let Some(t) = renderer.render(&scene)? {
            ms.push(t.scene_ms);
        }
        let picture = renderer.read_output()?;
        let depth = renderer.read_depth()?;
        let covered: Vec<bool> = (depth.iter().zip(&reference.covered))
            .map(|(d, r)| *d < 1.0 || *r)
            .collect();
        let residual = acc.add(&picture, &reference.picture, &covered);
        book.add(&picture, &reference.picture, &residual);
    }
    Ok((acc.measures(), TimeStats::of(&ms).unwrap_or_default(), book))
}
