//! The benchmark on any scene: Sponza, the gallery, a glTF file. There is no exact
//! oracle for a whole scene, so the error is the picture's against the same scene and view drawn
//! with the `reference` technique: image RMSE and mean FLIP over the whole picture and per
//! material, the pixels attributed to materials through the measuring permutation's material-id
//! output (of the reference picture: where the true surface is). Each technique is applied to
//! the materials that have a height map; the others keep their own technique. Views are the
//! scene's camera, its `<view>` elements, or `--views`. Timing is the plane benchmark's rounds,
//! with timestamps around each material's draws besides the pass's.

use crate::bench::compression::{flip_against, Twin, TwinMaps};
use crate::bench::metrics::cost::{pixel_cost, sample_cost, write_cost_map};
use crate::bench::metrics::flip::{flip_map, mean_where, write_flip_map};
use crate::bench::metrics::{image_rmse, image_rmse_where};
use crate::bench::report::{BenchReport, BenchResult, CompressionCost, ErrorKind, MaterialResult};
use crate::bench::run::{
    bench_report, settings_for, time_rows, write_outputs, BenchConfig, BenchError, Setting,
};
use crate::bench::timing::rounds::Quantity;
use crate::bench::timing::stats::TimeStats;
use crate::bench::truth::ground_truth::PlaneSurface;
use crate::formats::fields;
use crate::model::camera::{NamedView, SCENE_CAMERA_VIEW};
use crate::model::shape::Shape;
use crate::model::Scene;
use crate::permutation::Technique;
use crate::render::headless::{Headless, Measured};
use crate::render::targets::NO_MATERIAL;
use crate::vk::Device;
use std::sync::Arc;
use std::time::Instant;

/// The name of the per-material row of every material without a height map.
pub const OTHERS: &str = "(others)";

/// Whether `config` is a scene run rather than the plane's: the scene is not one plane model,
/// or it names views (the plane benchmark's views are angles from the normal).
pub fn is_scene_run(config: &BenchConfig) -> bool {
    let scene = &config.scene;
    let one_plane = scene.models.len() == 1 && PlaneSurface::check(&scene.models[0]).is_ok();
    !one_plane || !config.views.is_empty() || !scene.views.is_empty()
}

/// The views a run measures. `spec` empty: the scene's camera (`camera`) and every `<view>`.
/// Otherwise each entry is `NAME` (`camera` or a `<view>`'s name) or `NAME=EYE/TARGET` (a new
/// view with the camera's lens, e.g. `low=0,1,0/5,1,0`).
pub fn views_of(scene: &Scene, spec: &[String]) -> Result<Vec<NamedView>, String> {
    let mut known = vec![NamedView {
        name: SCENE_CAMERA_VIEW.into(),
        camera: scene.camera,
    }];
    known.extend(scene.views.iter().cloned());
    if spec.is_empty() {
        return Ok(known);
    }
    let mut views: Vec<NamedView> = Vec::new();
    for entry in spec {
        let entry = entry.trim();
        let view = match entry.split_once('=') {
            None => known
                .iter()
                .find(|v| v.name == entry)
                .cloned()
                .ok_or_else(|| {
                    let names: Vec<&str> = known.iter().map(|v| v.name.as_str()).collect();
                    format!(
                        "--views: `{entry}` is not a view of {}; its views: {}",
                        scene.source,
                        names.join(", ")
                    )
                })?,
            Some((name, place)) => {
                let name = name.trim();
                let (eye, target) = place.split_once('/').ok_or_else(|| {
                    format!("--views {entry}: expected NAME=EYE/TARGET, e.g. low=0,1,0/5,1,0")
                })?;
                let mut camera = scene.camera;
                camera.eye =
                    fields::parse_vec3(eye).map_err(|e| format!("--views {entry}: eye {e}"))?;
                camera.target = fields::parse_vec3(target)
                    .map_err(|e| format!("--views {entry}: target {e}"))?;
                camera
                    .check()
                    .map_err(|e| format!("--views {entry}: {e}"))?;
                if name.is_empty() || name.contains(['/', ';']) {
                    return Err(format!(
                        "--views {entry}: a view needs a name without `/` or `;`"
                    ));
                }
                NamedView {
                    name: name.into(),
                    camera,
                }
            }
        };
        if views.iter().any(|v| v.name == view.name) {
            return Err(format!("--views: view `{}` is named twice", view.name));
        }
        views.push(view);
    }
    Ok(views)
}

/// The scene a setting is drawn in: its technique and parameters on every height-mapped material
/// (`mapped`), the others as they are; shapes of displaced materials become grids, as on the plane.
fn scene_for(base: &Scene, setting: &Setting, mapped: &[usize]) -> Result<Scene, String> {
    let mut scene = base.clone();
    let technique = setting.technique;
    for &m in mapped {
        let material = &mut scene.materials[m];
        material.technique = technique;
        if !technique.supports_self_shadow() {
            material.params.self_shadow = false;
        }
        if !technique.supports_alpha_test() {
            material.params.alpha_test = false;
        }
        for (key, value) in &setting.values {
            crate::formats::overrides::apply(&mut scene, &format!("material{m}.{key}={value}"))?;
        }
    }
    let geometry = matches!(technique, Technique::Displacement | Technique::Tessellation);
    for model in &mut scene.models {
        let displaced = geometry && mapped.contains(&model.material);
        if let (Some(shape), true) = (model.shape_mut(), displaced) {
            if matches!(shape.shape, Shape::Plane) {
                shape.shape = Shape::Grid;
            }
        }
    }
    Ok(scene)
}

/// What a scene row's `textures` column says: the scene file's name (each material has its own).
fn scene_label(scene: &Scene) -> String {
    let path = std::path::Path::new(&scene.source);
    path.file_stem()
        .map_or(scene.source.clone(), |s| s.to_string_lossy().into_owned())
}

/// One measured picture of the reference: what the others are compared with at its view.
struct Reference {
    picture: Vec<u8>,
    materials: Vec<u32>,
}

/// Runs the benchmark on a scene and writes every output into `config.out_dir`.
pub fn run(device: &Arc<Device>, config: &BenchConfig) -> Result<BenchReport, BenchError> {
    let start = Instant::now();
    let setup = BenchError::Setup;
    let base = &config.scene;
    let views = views_of(base, &config.views).map_err(setup)?;
    let mapped: Vec<usize> = (0..base.materials.len())
        .filter(|m| base.materials[*m].has_height_map())
        .collect();
    if mapped.is_empty() {
        return Err(setup(format!(
            "{}: no material has a height map, so no technique has anything to change",
            base.source
        )));
    }
    std::fs::create_dir_all(config.out_dir.join("images"))
        .map_err(|e| setup(format!("cannot create {}: {e}", config.out_dir.display())))?;
    // The reference first (added when not asked for): every other picture is compared with it.
    let mut techniques = config.techniques.clone();
    if !techniques.contains(&Technique::Reference) {
        techniques.push(Technique::Reference);
    }
    techniques.sort_by_key(|t| *t != Technique::Reference);
    let settings = settings_for(&techniques, config.sweep, &config.sets);
    let scenes = settings
        .iter()
        .map(|s| scene_for(base, s, &mapped))
        .collect::<Result<Vec<_>, _>>()
        .map_err(setup)?;

    let mut results = measure(device, config, &views, &mapped, &settings, &scenes)?;
    let cameras: Vec<_> = views.iter().map(|v| v.camera).collect();
    let (rounds, material_ms) = time_rows(device, config, &scenes, &cameras, &mut results, true)?;
    for (r, ms) in results.iter_mut().zip(&material_ms) {
        let time = |m: usize| ms.get(m).and_then(|s| TimeStats::of(s));
        for (row, m) in r.materials.iter_mut().zip(&mapped) {
            row.gpu_ms = time(*m);
        }
        // The others' time: the per-frame sum over every material without a height map.
        let others: Vec<f64> = (0..ms.first().map_or(0, Vec::len))
            .map(|frame| {
                (0..ms.len())
                    .filter(|m| !mapped.contains(m))
                    .map(|m| ms[m][frame])
                    .sum()
            })
            .collect();
        if let Some(row) = r.materials.last_mut() {
            row.gpu_ms = TimeStats::of(&others);
        }
    }

    let names: Vec<&str> = mapped
        .iter()
        .map(|m| base.materials[*m].name.as_str())
        .collect();
    let texture = format!("height-mapped materials: {}", names.join(", "));
    let temporal = match &config.path {
        Some(path) => crate::bench::temporal::measure(device, config, path, &settings, &scenes)?,
        None => Vec::new(),
    };
    let mut report = bench_report(
        device,
        config,
        (texture, [0, 0], 0.0),
        start,
        rounds,
        results,
    );
    report.temporal = temporal;
    write_outputs(&report, config, &techniques)?;
    Ok(report)
}

/// The error phase: one measuring frame per setting and view, its pictures and FLIP map written,
/// its errors against the reference's picture of that view. Rows setting-major, without times.
fn measure(
    device: &Arc<Device>,
    config: &BenchConfig,
    views: &[NamedView],
    mapped: &[usize],
    settings: &[Setting],
    scenes: &[Scene],
) -> Result<Vec<BenchResult>, BenchError> {
    let setup = BenchError::Setup;
    let (w, h) = (config.width, config.height);
    let out = &config.out_dir;
    let progress = crate::progress::bar(settings.len() * views.len(), "");
    let mut references: Vec<Reference> = Vec::new();
    let mut results = Vec::new();
    for (setting, scene) in settings.iter().zip(scenes) {
        let mut scene = scene.clone();
        let mut measuring = Headless::new(device, &scene, w, h, true)?;
        let mut twin = Twin::of(device, &scene, w, h)?;
        let content = measuring.renderer.content();
        let drawn_bytes = (content.material_texture_bytes(), content.texture_bytes());
        let twin_bytes = twin.as_ref().map(Twin::texture_bytes);
        for (v, view) in views.iter().enumerate() {
            let technique = setting.technique.name();
            progress.set_message(format!("error of {technique} at view {}", view.name));
            scene.camera = view.camera;
            measuring.render(&scene)?;
            let measured = measuring
                .read_measure()?
                .expect("measuring renderer has a measurement target");
            let picture = measuring.read_output()?;
            let values: String = setting
                .values
                .iter()
                .map(|(k, v)| format!("-{k}{v}"))
                .collect();
            let name = format!("{technique}{values}-{}", view.name);
            let picture_path = format!("images/{name}.png");
            image::save_buffer(
                out.join(&picture_path),
                &picture,
                w,
                h,
                image::ColorType::Rgba8,
            )
            .map_err(|e| setup(format!("cannot write {picture_path}: {e}")))?;
            let cost_map = write_cost_map(out, &name, &measured, w, h).map_err(setup)?;
            if setting.technique == Technique::Reference && references.len() == v {
                references.push(Reference {
                    picture: picture.clone(),
                    materials: measured.iter().map(|m| m.material).collect(),
                });
            }
            let reference = &references[v];
            let flip = flip_map(&reference.picture, &picture, w, h);
            let flip_path = format!("images/{name}-flip.png");
            write_flip_map(&out.join(&flip_path), &flip, w, h).map_err(setup)?;
            let twin_flip = match twin.as_mut() {
                Some(t) => Some(flip_against(&t.picture(view.camera)?, &picture, w, h)),
                None => None,
            };
            let twin_maps = twin_flip
                .as_ref()
                .zip(twin_bytes.as_ref())
                .map(|(f, b)| TwinMaps {
                    flip: &f.0,
                    bytes: &drawn_bytes.0,
                    uncompressed_bytes: &b.0,
                });
            let flips = (flip.as_slice(), twin_maps);
            let materials =
                material_rows(&config.scene, mapped, reference, &picture, flips, &measured);
            results.push(BenchResult {
                technique: technique.into(),
                textures: scene_label(&config.scene),
                view: view.name.clone(),
                view_deg: f64::NAN,
                error: ErrorKind::ImageVsReference,
                settings: setting.values.clone(),
                swept: setting.swept.map(str::to_string),
                gpu_ms: TimeStats::default(),
                gpu_ms_without_maps: None,
                gpu_ms_over_normal: None,
                gpu_ratio: None,
                ratio_baseline: None,
                post_ms: TimeStats::default(),
                converged: false,
                converged_on: Quantity::default(),
                fragments: None,
                ns_per_fragment: None,
                samples_per_pixel: sample_cost(&measured, w as usize),
                uv_error_texels: Default::default(),
                over_1_texel: 0.0,
                coverage_mismatch: 0.0,
                image_rmse: Some(image_rmse(&reference.picture, &picture)),
                image_flip: Some(mean_where(&flip, |_| true)),
                compared_pixels: 0,
                picture: picture_path,
                error_map: flip_path.clone(),
                cost_map,
                flip_map: Some(flip_path),
                materials,
                tuned: None,
                compression: twin_flip.map(|(_, mean)| CompressionCost {
                    flip: Some(mean),
                    texture_bytes: Some(drawn_bytes.1),
                    uncompressed_texture_bytes: twin_bytes.as_ref().map(|b| b.1),
                    ..CompressionCost::default()
                }),
            });
            progress.inc(1);
        }
    }
    progress.finish_and_clear();
    Ok(results)
}

/// Per height-mapped material, then the others together: the pixels the reference shows it on
/// and the errors over them, and the technique's own reads per pixel of it. `flips`: the FLIP
/// map against the reference's picture and, with compressed maps, what the uncompressed twin
/// gives (`compression::TwinMaps`).
fn material_rows(
    scene: &Scene,
    mapped: &[usize],
    reference: &Reference,
    picture: &[u8],
    flips: (&[f32], Option<TwinMaps>),
    measured: &[Measured],
) -> Vec<MaterialResult> {
    let (flip, twin) = flips;
    let ids = &reference.materials;
    let is_mapped = |id: u32| mapped.iter().any(|m| *m as u32 == id);
    let row = |name: &str, shading: Option<String>, of: &dyn Fn(u32) -> bool| {
        let pixels = (0..ids.len()).filter(|i| of(ids[*i])).count();
        let own: Vec<Measured> = measured
            .iter()
            .filter(|m| of(m.material))
            .copied()
            .collect();
        let some = pixels > 0;
        MaterialResult {
            material: name.to_string(),
            shading,
            pixels,
            image_rmse: some.then(|| image_rmse_where(&reference.picture, picture, |i| of(ids[i]))),
            image_flip: some.then(|| mean_where(flip, |i| of(ids[i]))),
            samples_mean: pixel_cost(&own).mean,
            gpu_ms: None,
            compression: twin.as_ref().map(|t| {
                let bytes = |per: &[u64]| -> u64 {
                    (0..per.len())
                        .filter(|m| of(*m as u32))
                        .map(|m| per[m])
                        .sum()
                };
                CompressionCost {
                    flip: some.then(|| mean_where(t.flip, |i| of(ids[i]))),
                    texture_bytes: Some(bytes(t.bytes)),
                    uncompressed_texture_bytes: Some(bytes(t.uncompressed_bytes)),
                    ..CompressionCost::default()
                }
            }),
        }
    };
    let mut rows: Vec<MaterialResult> = mapped
        .iter()
        .map(|m| {
            let material = &scene.materials[*m];
            let shading = Some(material.params.shading.name().to_string());
            row(&material.name, shading, &|id| id == *m as u32)
        })
        .collect();
    rows.push(row(OTHERS, None, &|id| id != NO_MATERIAL && !is_mapped(id)));
    rows
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scene() -> Scene {
        let mut scene = crate::formats::presets::by_name("default").unwrap();
        scene.views.push(NamedView {
            name: "low".into(),
            camera: scene.camera,
        });
        scene
    }

    #[test]
    fn views_come_from_the_scene_or_the_command_line() {
        let scene = scene();
        let names = |v: Vec<NamedView>| v.into_iter().map(|v| v.name).collect::<Vec<_>>();
        assert_eq!(names(views_of(&scene, &[]).unwrap()), ["camera", "low"]);
        let spec = ["low".to_string(), "side=3,1,0/0,0,0".to_string()];
        let views = views_of(&scene, &spec).unwrap();
        assert_eq!(views[1].camera.eye, glam::Vec3::new(3.0, 1.0, 0.0));
        assert_eq!(views[1].camera.fov_y_deg, scene.camera.fov_y_deg);
        for (bad, says) in [
            ("nowhere", "not a view of"),
            ("x=1,2,3", "NAME=EYE/TARGET"),
            ("x=1,2/0,0,0", "eye"),
            ("x=0,0,0/0,0,0", "eye equals target"),
        ] {
            let e = views_of(&scene, &[bad.to_string()]).unwrap_err();
            assert!(e.contains(says), "{bad}: {e}");
        }
        let twice = views_of(&scene, &["low".into(), "low".into()]).unwrap_err();
        assert!(twice.contains("named twice"), "{twice}");
    }
}
