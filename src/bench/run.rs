//! The benchmark run: for every technique and setting, at every view, time the frames with GPU
//! timestamps, then draw one measuring frame and compare its texture coordinates with the exact
//! oracle and its picture with the reference technique's (DESIGN section 9).

use super::chart::write_chart;
use super::ground_truth::MeasuredPlane;
use super::metrics::{image_flip, image_rmse, uv_errors};
use super::outputs::write_error_map;
use super::report::{BenchReport, BenchResult};
use super::stats::TimeStats;
use crate::permutation::Technique;
use crate::render::headless::Headless;
use crate::render::RenderError;
use crate::scene::camera::Camera;
use crate::scene::shapes::Shape;
use crate::scene::{presets, Model, Scene};
use crate::vk::Device;
use glam::Vec3;
use std::collections::BTreeMap;
use std::path::PathBuf;
use std::sync::Arc;
use std::time::Instant;

/// Views of the full run, degrees from the plane's normal.
pub const VIEWS_DEG: [f64; 5] = [0.0, 45.0, 70.0, 80.0, 85.0];

/// What to run.
#[derive(Clone, Debug)]
pub struct BenchConfig {
    pub scene: Scene,
    pub techniques: Vec<Technique>,
    pub views_deg: Vec<f64>,
    pub width: u32,
    pub height: u32,
    pub frames: u32,
    pub warmup: u32,
    /// Sweep layer counts, binary steps and tessellation factors instead of one default setting.
    pub sweep: bool,
    pub out_dir: PathBuf,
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
            frames: 60,
            warmup: 10,
            sweep: false,
            out_dir,
        }
    }

    /// A smoke run that finishes in seconds: two views, a small image, few frames.
    pub fn quick(out_dir: PathBuf) -> BenchConfig {
        BenchConfig {
            views_deg: vec![0.0, 70.0],
            width: 128,
            height: 96,
            frames: 5,
            warmup: 2,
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

/// One point of the chart: a technique with the parameters that differ from its defaults.
#[derive(Clone, Debug)]
struct Setting {
    technique: Technique,
    values: BTreeMap<String, f64>,
}

fn settings_of(technique: Technique, sweep: bool) -> Vec<Setting> {
    let one = |values: &[(&str, f64)]| Setting {
        technique,
        values: values.iter().map(|(k, v)| (k.to_string(), *v)).collect(),
    };
    let layers = |l: f64| [("min_layers", (l / 4.0).max(1.0)), ("max_layers", l)];
    match technique {
        Technique::SteepParallax | Technique::Pom if sweep => {
            let mut s: Vec<_> = [4.0, 8.0, 16.0, 32.0, 64.0, 128.0, 256.0]
                .into_iter()
                .map(|l| one(&layers(l)))
                .collect();
            if technique == Technique::Pom {
                s.extend(secant_sweep());
            }
            s
        }
        Technique::Relief if sweep => {
            let mut s: Vec<_> = [4.0, 8.0, 16.0, 32.0, 64.0, 128.0, 256.0]
                .into_iter()
                .map(|l| {
                    let [a, b] = layers(l);
                    one(&[a, b, ("binary_steps", 5.0)])
                })
                .collect();
            for steps in [0.0, 1.0, 2.0, 4.0, 6.0, 8.0] {
                let [a, b] = layers(16.0);
                s.push(one(&[a, b, ("binary_steps", steps)]));
            }
            s
        }
        Technique::Tessellation if sweep => [1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0]
            .into_iter()
            .map(|f| one(&[("tess_factor", f)]))
            .collect(),
        Technique::SteepParallax | Technique::Pom => vec![one(&layers(32.0))],
        Technique::Relief => {
            let [a, b] = layers(32.0);
            vec![one(&[a, b, ("binary_steps", 5.0)])]
        }
        Technique::Tessellation => vec![one(&[("tess_factor", 16.0)])],
        _ => vec![one(&[])],
    }
}

/// POM at 16 layers with 1 to 8 secant steps (0 is its layer sweep's 16-layer point).
fn secant_sweep() -> Vec<Setting> {
    [1.0, 2.0, 4.0, 8.0]
        .into_iter()
        .map(|steps| Setting {
            technique: Technique::Pom,
            values: [
                ("min_layers", 4.0),
                ("max_layers", 16.0),
                ("secant_steps", steps),
            ]
            .iter()
            .map(|(k, v)| (k.to_string(), *v))
            .collect(),
        })
        .collect()
}

/// The scene a setting is drawn in: the base scene with the technique, its parameters, and the
/// grid the geometry techniques need (the same surface as the plane).
fn scene_for(base: &Scene, setting: &Setting) -> Result<Scene, String> {
    let mut scene = base.clone();
    scene.set_technique(setting.technique);
    for (key, value) in &setting.values {
        crate::scene::overrides::apply(&mut scene, &format!("material.{key}={value}"))?;
    }
    for shape in scene.models.iter_mut().filter_map(Model::shape_mut) {
        match setting.technique {
            Technique::Displacement => {
                shape.shape = Shape::Grid;
            }
            Technique::Tessellation => {
                shape.shape = Shape::Grid;
                shape.subdivisions = 8;
            }
            _ => {}
        }
    }
    Ok(scene)
}

/// The camera at `view_deg` from the normal, looking at the plane's centre from 2 units away.
pub fn view_camera(base: &Camera, view_deg: f64) -> Camera {
    let a = view_deg.to_radians() as f32;
    Camera {
        eye: Vec3::new(0.0, 2.0 * a.cos(), 2.0 * a.sin()),
        target: Vec3::ZERO,
        up: Vec3::Y,
        ..*base
    }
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

/// Runs the benchmark and writes every output into `config.out_dir`.
pub fn run(device: &Arc<Device>, config: &BenchConfig) -> Result<BenchReport, BenchError> {
    let start = Instant::now();
    let setup = BenchError::Setup;
    let base = &config.scene;
    let max_size = device.physical.limits.max_image_dimension2_d;
    let plane = MeasuredPlane::of_scene(base, max_size).map_err(setup)?;
    let texture_size = plane.texture_size;
    std::fs::create_dir_all(config.out_dir.join("images"))
        .map_err(|e| setup(format!("cannot create {}: {e}", config.out_dir.display())))?;

    // Reference first: its pictures are what the others' image error is measured against.
    let mut techniques = config.techniques.clone();
    techniques.sort_by_key(|t| *t != Technique::Reference);
    let settings: Vec<Setting> = techniques
        .iter()
        .flat_map(|t| settings_of(*t, config.sweep))
        .collect();
    let (w, h) = (config.width, config.height);
    let progress = indicatif::ProgressBar::new((settings.len() * config.views_deg.len()) as u64);
    progress.set_style(
        indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} {msg} [{elapsed}]")
            .expect("valid template"),
    );

    // The exact uv of every pixel, per view, shared by all techniques.
    let exact: Vec<_> = config
        .views_deg
        .iter()
        .map(|v| plane.exact(&view_camera(&base.camera, *v), w, h))
        .collect();

    let mut reference_pictures: BTreeMap<u64, Vec<u8>> = BTreeMap::new();
    let mut results = Vec::new();
    for setting in &settings {
        let mut scene = scene_for(base, setting).map_err(setup)?;
        let mut timing = Headless::new(device, &scene, w, h, false)?;
        let mut measuring = Headless::new(device, &scene, w, h, true)?;
        for (view_index, view_deg) in config.views_deg.iter().enumerate() {
            progress.set_message(format!(
                "{} at {view_deg} degrees",
                setting.technique.name()
            ));
            scene.camera = view_camera(&base.camera, *view_deg);
            let (mut scene_ms, mut post_ms, mut fragments) = (Vec::new(), Vec::new(), None);
            for frame in 0..config.warmup + config.frames {
                let t = timing.render(&scene)?;
                if let (Some(t), true) = (t, frame >= config.warmup) {
                    scene_ms.push(t.scene_ms);
                    post_ms.push(t.post_ms);
                    fragments = t.fragments;
                }
            }
            measuring.render(&scene)?;
            let measured = measuring
                .read_measure()?
                .expect("measuring renderer has a uv target");
            let uv: Vec<[f32; 2]> = measured.iter().map(|m| m.uv).collect();
            let picture = measuring.read_output()?;
            let (per_pixel, errors) = uv_errors(&uv, &exact[view_index], texture_size);

            let name = format!(
                "{}{}-{}deg",
                setting.technique.name(),
                setting
                    .values
                    .iter()
                    .map(|(k, v)| format!("-{k}{v}"))
                    .collect::<String>(),
                view_deg
            );
            let picture_path = format!("images/{name}.png");
            let error_path = format!("images/{name}-error.png");
            image::save_buffer(
                config.out_dir.join(&picture_path),
                &picture,
                w,
                h,
                image::ColorType::Rgba8,
            )
            .map_err(|e| setup(format!("cannot write {picture_path}: {e}")))?;
            let mismatch: Vec<bool> = uv
                .iter()
                .zip(&exact[view_index])
                .map(|(m, e)| m[0].is_finite() != e.is_some())
                .collect();
            write_error_map(
                &config.out_dir.join(&error_path),
                &per_pixel,
                &mismatch,
                w,
                h,
            )
            .map_err(setup)?;
            let cost_map = super::cost::write_cost_map(&config.out_dir, &name, &measured, w, h)
                .map_err(setup)?;

            let key = view_deg.to_bits();
            if setting.technique == Technique::Reference {
                reference_pictures
                    .entry(key)
                    .or_insert_with(|| picture.clone());
            }
            let image_rmse = reference_pictures
                .get(&key)
                .map(|r| image_rmse(r, &picture));
            let image_flip = reference_pictures
                .get(&key)
                .map(|r| image_flip(r, &picture, w, h));
            let gpu_ms = TimeStats::of(&scene_ms).unwrap_or_default();
            results.push(BenchResult {
                technique: setting.technique.name().into(),
                textures: super::sets::textures_of(base),
                view_deg: *view_deg,
                settings: setting.values.clone(),
                gpu_ms,
                post_ms: TimeStats::of(&post_ms).unwrap_or_default(),
                fragments,
                ns_per_fragment: fragments
                    .filter(|f| *f > 0)
                    .map(|f| gpu_ms.median * 1e6 / f as f64),
                samples_per_pixel: super::cost::sample_cost(&measured),
                uv_error_texels: errors.texels,
                over_1_texel: errors.over_1_texel,
                coverage_mismatch: errors.coverage_mismatch,
                image_rmse,
                image_flip,
                compared_pixels: errors.compared,
                picture: picture_path,
                error_map: error_path,
                cost_map,
            });
            progress.inc(1);
        }
    }
    progress.finish_and_clear();

    let physical = &device.physical;
    let report = BenchReport {
        tool: format!("tmtechs {}", env!("CARGO_PKG_VERSION")),
        device: physical.name.clone(),
        driver: format!("{} ({})", physical.driver_name, physical.driver_info),
        api: physical.api_version_string(),
        size: [w, h],
        frames: config.frames,
        warmup: config.warmup,
        scene: base.source.clone(),
        texture: plane.texture_label.clone(),
        texture_size,
        height_scale: plane.height_scale,
        wall_seconds: start.elapsed().as_secs_f64(),
        results,
    };
    let out = &config.out_dir;
    report
        .write_json(&out.join("results.json"))
        .map_err(setup)?;
    report.write_csv(&out.join("results.csv")).map_err(setup)?;
    report
        .write_markdown(&out.join("report.md"))
        .map_err(setup)?;
    let names: Vec<String> = techniques.iter().map(|t| t.name().to_string()).collect();
    write_chart(&out.join("error_vs_time"), &report.results, &names).map_err(setup)?;
    Ok(report)
}
