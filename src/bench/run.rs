//! The benchmark run (docs/architecture.md, section 9), in two phases. First, for every technique
//! and setting at every view, one measuring frame: its texture coordinates against the exact
//! oracle, its picture against the image reference's (`image_reference`). Then the timing: a
//! renderer per setting, all alive at once, timed in interleaved rounds over every setting and view
//! until the medians are known well enough (`rounds.rs`), so a slow stretch of the machine spreads
//! over all rows alike.

use crate::bench::compression::{flip_against, Twin};
use crate::bench::metrics::flip::{flip_map, mean_where, write_flip_map};
use crate::bench::metrics::{image_rmse, uv_errors};
use crate::bench::report::chart::write_chart;
use crate::bench::report::outputs::write_error_map;
use crate::bench::report::{BenchReport, BenchResult, CompressionCost, ErrorKind};
use crate::bench::temporal;
use crate::bench::timers::Timers;
use crate::bench::timing::rounds::{run_rounds, Quantity, RoundPlan, RoundsSummary};
use crate::bench::timing::rows::{baselines, fill_times, KeptFrames};
use crate::bench::timing::stats::TimeStats;
use crate::bench::truth::ground_truth::MeasuredPlane;
use crate::bench::tuned_rows;
use crate::bench::view_level;
use crate::formats::overrides;
use crate::model::camera::Camera;
use crate::model::shape::Shape;
use crate::model::{Model, Scene};
use crate::permutation::Technique;
use crate::render::headless::{Headless, Measured};
use crate::vk::sampler::{effective_anisotropy, SamplerDesc};
use crate::vk::Device;
use glam::Vec3;
use std::cell::Cell;
use std::collections::BTreeMap;
use std::sync::Arc;
use std::time::Instant;

// The run's configuration, errors and settings, named here with the run that uses them.
pub use crate::bench::config::{
    default_scene, textures_of, BenchConfig, BenchError, DEFAULT_MAX_SECONDS, VIEWS_DEG,
};
pub(super) use crate::bench::settings::settings_for;
pub use crate::bench::settings::Setting;

/// The technique whose pictures the image metrics (RMSE, FLIP) are measured against, of those run:
/// `maxmip`, the exact traversal (it matches the oracle more closely than the 2048-layer search,
/// `docs/techniques.md`), else that dense search, `reference`.
pub fn image_reference(techniques: &[Technique]) -> Option<Technique> {
    [Technique::MaxMip, Technique::Reference]
        .into_iter()
        .find(|t| techniques.contains(t))
}

/// The report of a run that started at `start`: the device's and the run's description around
/// `results`; `texture` is the field's label, size and height scale (a scene run's materials
/// each have their own).
pub(super) fn bench_report(
    device: &Device,
    config: &BenchConfig,
    texture: (String, [u32; 2], f64),
    start: Instant,
    rounds: RoundsSummary,
    results: Vec<BenchResult>,
) -> BenchReport {
    let physical = &device.physical;
    BenchReport {
        tool: format!("tmtechs {}", env!("CARGO_PKG_VERSION")),
        commit: crate::provenance::commit(),
        command: crate::provenance::command_line(),
        date: crate::provenance::date_utc(),
        device: physical.name.clone(),
        driver: format!("{} ({})", physical.driver_name, physical.driver_info),
        api: physical.api_version_string(),
        size: [config.width, config.height],
        frames: config.frames,
        warmup: config.warmup,
        scene: config.scene.source.clone(),
        sets: config.sets.clone(),
        texture: texture.0,
        texture_size: texture.1,
        height_scale: texture.2,
        anisotropy: effective_anisotropy(
            device,
            &SamplerDesc::material(config.scene.settings.anisotropy),
        ),
        map_reads: config.scene.settings.map_reads,
        reduced_maps: Vec::new(),
        wall_seconds: start.elapsed().as_secs_f64(),
        peak_resident_bytes: crate::heap::peak_resident_bytes(),
        rounds,
        results,
        temporal: Vec::new(),
    }
}

/// The scene a setting is drawn in: the base scene with the technique, its parameters, and the
/// grid the geometry techniques need (the same surface as the plane).
fn scene_for(base: &Scene, setting: &Setting) -> Result<Scene, String> {
    let mut scene = base.clone();
    scene.set_technique(setting.technique);
    for (key, value) in &setting.values {
        overrides::apply(&mut scene, &format!("material.{key}={value}"))?;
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

/// Runs the plane benchmark (the scene's one plane, measured against the exact oracle) and writes
/// every output into `config.out_dir`.
pub fn run_plane(device: &Arc<Device>, config: &BenchConfig) -> Result<BenchReport, BenchError> {
    let start = Instant::now();
    let setup = BenchError::Setup;
    let max_size = device.physical.limits.max_image_dimension2_d;
    let cameras: Vec<Camera> = config
        .views_deg
        .iter()
        .map(|v| view_camera(&config.scene.camera, *v))
        .collect();
    let (base, reduced_maps) = if config.full_maps {
        (config.scene.clone(), Vec::new())
    } else {
        let size = [config.width, config.height];
        let dir = config.out_dir.join("maps");
        let mut seen = cameras.clone();
        if let Some(path) = &config.path {
            seen.extend(path.cameras(&config.scene.camera));
        }
        view_level::at_view_level(&config.scene, &seen, size, &dir, max_size).map_err(setup)?
    };
    let config = &BenchConfig {
        scene: base,
        ..config.clone()
    };
    let base = &config.scene;
    let plane = MeasuredPlane::of_scene(base, max_size).map_err(setup)?;
    let uncompressed = MeasuredPlane::uncompressed_of(base, max_size).map_err(setup)?;
    std::fs::create_dir_all(config.out_dir.join("images"))
        .map_err(|e| setup(format!("cannot create {}: {e}", config.out_dir.display())))?;

    // The image reference first: its pictures are what the others' image error is measured against.
    let mut techniques = config.techniques.clone();
    let picture_reference = image_reference(&techniques);
    techniques.sort_by_key(|t| Some(*t) != picture_reference);
    let mut settings = settings_for(&techniques, config.sweep, &config.sets);
    settings.extend(
        config
            .tuned
            .as_ref()
            .and_then(|t| tuned_rows::fixed_setting(t, &settings)),
    );
    let scenes = settings
        .iter()
        .map(|s| scene_for(base, s))
        .collect::<Result<Vec<_>, _>>()
        .map_err(setup)?;
    if config.full_maps {
        if let Some(cost) = view_level::full_size_cost(base, scenes.len()) {
            eprintln!("warning: {cost}");
        }
    }

    let planes = (&plane, uncompressed.as_ref());
    let mut results = measure_errors(device, config, planes, &settings, &scenes)?;
    let (rounds, _) = time_rows(device, config, &scenes, &cameras, &mut results, false)?;
    if let Some(tuned) = &config.tuned {
        tuned_rows::mark(&mut results, tuned);
    }
    let temporal = match &config.path {
        Some(path) => temporal::measure(device, config, path, &settings, &scenes)?,
        None => Vec::new(),
    };

    let mut report = bench_report(
        device,
        config,
        (
            plane.texture_label.clone(),
            plane.texture_size,
            plane.height_scale,
        ),
        start,
        rounds,
        results,
    );
    report.reduced_maps = reduced_maps;
    report.temporal = temporal;
    write_outputs(&report, config, &techniques)?;
    Ok(report)
}

/// Writes a run's files into `config.out_dir`: JSON, CSV, report.md, report.html, the charts.
pub(super) fn write_outputs(
    report: &BenchReport,
    config: &BenchConfig,
    techniques: &[Technique],
) -> Result<(), BenchError> {
    let setup = BenchError::Setup;
    let out = &config.out_dir;
    report
        .write_json(&out.join("results.json"))
        .map_err(setup)?;
    report.write_csv(&out.join("results.csv")).map_err(setup)?;
    report
        .write_markdown(&out.join("report.md"))
        .map_err(setup)?;
    report.write_html(&out.join("report.html")).map_err(setup)?;
    let names: Vec<String> = techniques.iter().map(|t| t.name().to_string()).collect();
    if !report.temporal.is_empty() {
        let csv = out.join("temporal.csv");
        std::fs::write(&csv, report.temporal_csv())
            .map_err(|e| setup(format!("cannot write {}: {e}", csv.display())))?;
        crate::bench::report::shimmer_chart::write_shimmer_chart(
            &out.join("shimmer_vs_time"),
            &report.temporal,
            &names,
        )
        .map_err(setup)?;
    }
    write_chart(&out.join("error_vs_time"), &report.results, &names).map_err(setup)
}

/// The error phase: one measuring frame per setting and view, its pictures written, its errors
/// against the oracle and the reference. Returns the rows, setting-major, without times yet.
/// The error phase of a plane run: one measuring frame per setting and view against the exact uv
/// of `planes.0`, the surface drawn; with block-compressed maps also against `planes.1`, the
/// uncompressed surface, and the uncompressed picture (`compression`).
fn measure_errors(
    device: &Arc<Device>,
    config: &BenchConfig,
    planes: (&MeasuredPlane, Option<&MeasuredPlane>),
    settings: &[Setting],
    scenes: &[Scene],
) -> Result<Vec<BenchResult>, BenchError> {
    let (w, h) = (config.width, config.height);
    let (plane, uncompressed) = planes;
    let progress = crate::progress::bar(settings.len() * config.views_deg.len(), "");
    // The exact uv of every pixel, per view, shared by all techniques.
    let exact_of = |plane: &MeasuredPlane| -> Vec<_> {
        config
            .views_deg
            .iter()
            .map(|v| plane.exact(&view_camera(&config.scene.camera, *v), w, h))
            .collect()
    };
    let exact = exact_of(plane);
    let exact_uncompressed = uncompressed.map(exact_of);
    let mut phase = ErrorPhase {
        config,
        texture_size: plane.texture_size,
        picture_reference: image_reference(&config.techniques),
        reference_pictures: BTreeMap::new(),
        texture_bytes: uncompressed.map(|u| (plane.texture_bytes, u.texture_bytes)),
    };
    let mut results = Vec::new();
    for (setting, scene) in settings.iter().zip(scenes) {
        let mut scene = scene.clone();
        let mut measuring = Headless::new(device, &scene, w, h, true)?;
        let mut twin = Twin::of(device, &scene, w, h)?;
        for (view_index, view_deg) in config.views_deg.iter().enumerate() {
            progress.set_message(format!(
                "error of {} at {view_deg} degrees",
                setting.technique.name()
            ));
            scene.camera = view_camera(&config.scene.camera, *view_deg);
            measuring.render(&scene)?;
            let measured = measuring
                .read_measure()?
                .expect("measuring renderer has a uv target");
            let uv: Vec<[f32; 2]> = measured.iter().map(|m| m.uv).collect();
            let picture = measuring.read_output()?;
            let twin_picture = twin.as_mut().map(|t| t.picture(scene.camera)).transpose()?;
            let frame = Frame {
                setting,
                view_deg: *view_deg,
                name: frame_name(setting, *view_deg),
                measured,
                uv,
                picture,
                exact: &exact[view_index],
                uncompressed: exact_uncompressed
                    .as_ref()
                    .map(|e| (e[view_index].as_slice(), twin_picture.unwrap_or_default())),
            };
            results.push(phase.row(&frame)?);
            progress.inc(1);
        }
    }
    progress.finish_and_clear();
    Ok(results)
}

/// The file stem of a setting's images at a view: the technique, each parameter with its value,
/// and the view (`pom-max_layers32-min_layers8-70deg`).
fn frame_name(setting: &Setting, view_deg: f64) -> String {
    format!("{}-{view_deg}deg", setting.stem())
}

/// One measuring frame of a setting at a view, as read back: its images' file stem, each pixel's
/// measurement, texture coordinate and colour, and the exact texture coordinates of its view.
struct Frame<'a> {
    setting: &'a Setting,
    view_deg: f64,
    name: String,
    measured: Vec<Measured>,
    uv: Vec<[f32; 2]>,
    picture: Vec<u8>,
    exact: &'a [Option<[f64; 2]>],
    /// With block-compressed maps: the uncompressed surface's exact uv and picture.
    uncompressed: Option<UncompressedFrame<'a>>,
}

/// The uncompressed surface's exact uv at a frame's view, and the uncompressed picture.
type UncompressedFrame<'a> = (&'a [Option<[f64; 2]>], Vec<u8>);

/// What the error phase's frames share: the run, the texture's size in texels, and the technique
/// whose pictures the image errors are measured against with its pictures so far, by view.
struct ErrorPhase<'a> {
    config: &'a BenchConfig,
    texture_size: [u32; 2],
    picture_reference: Option<Technique>,
    reference_pictures: BTreeMap<u64, Vec<u8>>,
    /// With block-compressed maps: their GPU memory, and uncompressed.
    texture_bytes: Option<(u64, u64)>,
}

/// A frame's errors against the image reference's picture at its view: RMSE, mean FLIP and the
/// FLIP map's path, none before that picture is drawn.
struct ImageErrors {
    rmse: Option<f64>,
    flip: Option<f64>,
    flip_map: Option<String>,
}

impl ErrorPhase<'_> {
    /// A frame's row, without times: its errors against the oracle and the image reference, and
    /// its files (picture, error map, cost map, FLIP map) written.
    fn row(&mut self, frame: &Frame) -> Result<BenchResult, BenchError> {
        let config = self.config;
        let (per_pixel, errors) = uv_errors(&frame.uv, frame.exact, self.texture_size);
        let (picture_path, error_path, cost_map) = self.write_maps(frame, &per_pixel)?;
        let image = self.image_errors(frame)?;
        let (setting, view_deg) = (frame.setting, frame.view_deg);
        Ok(BenchResult {
            technique: setting.technique.name().into(),
            textures: textures_of(&config.scene),
            view: format!("{view_deg}deg"),
            view_deg,
            error: ErrorKind::UvOracle,
            flip_map: image.flip_map,
            materials: Vec::new(),
            tuned: None,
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
            samples_per_pixel: crate::bench::metrics::cost::sample_cost(
                &frame.measured,
                config.width as usize,
            ),
            uv_error_texels: errors.texels,
            over_1_texel: errors.over_1_texel,
            coverage_mismatch: errors.coverage_mismatch,
            image_rmse: image.rmse,
            image_flip: image.flip,
            compared_pixels: errors.compared,
            picture: picture_path,
            error_map: error_path,
            cost_map,
            compression: self.compression_cost(frame),
        })
    }

    /// What compression adds to a frame drawn with block-compressed maps.
    fn compression_cost(&self, frame: &Frame) -> Option<CompressionCost> {
        let (exact, twin) = frame.uncompressed.as_ref()?;
        let (_, errors) = uv_errors(&frame.uv, exact, self.texture_size);
        let (w, h) = (self.config.width, self.config.height);
        let flip = (!twin.is_empty()).then(|| flip_against(twin, &frame.picture, w, h).1);
        let bytes = self.texture_bytes;
        Some(CompressionCost {
            uv_error_texels: Some(errors.texels.mean),
            over_1_texel: Some(errors.over_1_texel),
            flip,
            texture_bytes: bytes.map(|b| b.0),
            uncompressed_texture_bytes: bytes.map(|b| b.1),
        })
    }

    /// Writes a frame's picture, its texel error map (magenta where only one of the technique and
    /// the exact surface covers the pixel) and its cost map; returns their paths relative to the
    /// output folder.
    fn write_maps(
        &self,
        frame: &Frame,
        per_pixel: &[f64],
    ) -> Result<(String, String, String), BenchError> {
        let setup = BenchError::Setup;
        let config = self.config;
        let (w, h) = (config.width, config.height);
        let name = &frame.name;
        let picture_path = format!("images/{name}.png");
        let error_path = format!("images/{name}-error.png");
        image::save_buffer(
            config.out_dir.join(&picture_path),
            &frame.picture,
            w,
            h,
            image::ColorType::Rgba8,
        )
        .map_err(|e| setup(format!("cannot write {picture_path}: {e}")))?;
        let mismatch: Vec<bool> = frame
            .uv
            .iter()
            .zip(frame.exact)
            .map(|(m, e)| m[0].is_finite() != e.is_some())
            .collect();
        write_error_map(
            &config.out_dir.join(&error_path),
            per_pixel,
            &mismatch,
            w,
            h,
        )
        .map_err(setup)?;
        let cost_map = crate::bench::metrics::cost::write_cost_map(
            &config.out_dir,
            name,
            &frame.measured,
            w,
            h,
        )
        .map_err(setup)?;
        Ok((picture_path, error_path, cost_map))
    }

    /// A frame's errors against the image reference's picture at its view, its FLIP map written;
    /// the image reference's own frame keeps its picture for the others.
    fn image_errors(&mut self, frame: &Frame) -> Result<ImageErrors, BenchError> {
        let (w, h) = (self.config.width, self.config.height);
        let picture = &frame.picture;
        let key = frame.view_deg.to_bits();
        if Some(frame.setting.technique) == self.picture_reference {
            self.reference_pictures
                .entry(key)
                .or_insert_with(|| picture.clone());
        }
        let rmse = self
            .reference_pictures
            .get(&key)
            .map(|r| image_rmse(r, picture));
        let flip = self
            .reference_pictures
            .get(&key)
            .map(|r| flip_map(r, picture, w, h));
        let image_flip = flip.as_ref().map(|f| mean_where(f, |_| true));
        let flip_path = match &flip {
            Some(f) => {
                let path = format!("images/{}-flip.png", frame.name);
                write_flip_map(&self.config.out_dir.join(&path), f, w, h)
                    .map_err(BenchError::Setup)?;
                Some(path)
            }
            None => None,
        };
        Ok(ImageErrors {
            rmse,
            flip: image_flip,
            flip_map: flip_path,
        })
    }
}

/// Per row, per scene material, the GPU milliseconds of each kept frame (`time_rows` with
/// `per_material`; empty otherwise).
pub(super) type MaterialSamples = Vec<Vec<Vec<f64>>>;

/// The timing phase: a timing renderer per setting, the warm-up frames of every row, then the
/// rounds, each row timed next to its baseline (`rows::baselines`: normal mapping's row at the same
/// view where the run has it). Fills in the times of `results` (setting-major, as `measure_errors`
/// made them: row `s * cameras.len() + v` is setting `s` seen by camera `v`). With `per_material`
/// the renderers also time each material's draws, returned per row.
pub(super) fn time_rows(
    device: &Arc<Device>,
    config: &BenchConfig,
    scenes: &[Scene],
    cameras: &[Camera],
    results: &mut [BenchResult],
    per_material: bool,
) -> Result<(RoundsSummary, MaterialSamples), BenchError> {
    let (w, h) = (config.width, config.height);
    let views = cameras.len();
    let rows = results.len();
    debug_assert_eq!(rows, scenes.len() * views);
    // With --without-maps every setting has a second renderer without the map reads, and its rows
    // (rows..2 * rows, in the same order) are timed in the same rounds as the first.
    let mut scenes = timed_scenes(scenes, config.without_maps);
    let mut timers = Timers::new(
        device,
        &scenes,
        (w, h),
        per_material,
        config.fresh_renderers,
    )?;
    // The round the rounds are in (0: the warm-up frames), for the renderers it draws with.
    let round = Cell::new(0u32);
    let timed_rows = scenes.len() * views;
    let mut kept = KeptFrames {
        post_ms: vec![Vec::new(); rows],
        fragments: vec![None; rows],
        material_ms: vec![Vec::new(); rows],
    };
    // One row's frames: its setting's renderer, its view's camera; warm-up frames are not kept.
    // Only the scene pass is kept of a row without the maps (row >= rows).
    let baselines = baselines(results, views, config.without_maps);
    let mut frames = |row: usize, count: u32, keep: bool| -> Result<Vec<f64>, BenchError> {
        let (s, v) = (row / views, row % views);
        scenes[s].camera = cameras[v];
        let timer = timers.for_round(s, &scenes[s], round.get())?;
        let mut scene_ms = Vec::new();
        for _ in 0..count {
            if let (Some(t), true) = (timer.render(&scenes[s])?, keep) {
                scene_ms.push(t.scene_ms);
                if row >= rows {
                    continue;
                }
                kept.post_ms[row].push(t.post_ms);
                kept.fragments[row] = t.fragments;
                if let Some(ms) = timer.renderer.material_timings(0)? {
                    let row_ms = &mut kept.material_ms[row];
                    row_ms.resize(ms.len(), Vec::new());
                    for (samples, m) in row_ms.iter_mut().zip(ms) {
                        samples.push(m);
                    }
                }
            }
        }
        Ok(scene_ms)
    };
    for row in 0..timed_rows {
        frames(row, config.warmup, false)?;
    }

    let plan = RoundPlan {
        frames_per_visit: config.frames_per_visit.max(1),
        min_frames: config.frames as usize,
        target_half_width: config.target_half_width,
        max_seconds: config.max_seconds,
        seed: config.seed,
    };
    let progress = rounds_spinner(timed_rows);
    let start = Instant::now();
    let (times, mut summary) = run_rounds(
        &baselines,
        &plan,
        |row, count| {
            frames(row, config.settle_frames, false)?;
            frames(row, count, true)
        },
        || start.elapsed().as_secs_f64(),
        |finished, converged| {
            round.set(finished);
            progress.set_message(format!(
                "round {finished}: {converged} of {timed_rows} rows converged"
            ));
            progress.tick();
        },
    )?;
    progress.finish_and_clear();
    summary.renderers_made = timers.made;
    summary.fresh_renderers = config.fresh_renderers;
    fill_times(results, &baselines, &times, &kept, config.without_maps);
    Ok((summary, kept.material_ms))
}

/// The scenes the timing renderers draw: each setting's, then with `without_maps` each again
/// without the maps' reads.
fn timed_scenes(scenes: &[Scene], without_maps: bool) -> Vec<Scene> {
    let mut scenes = scenes.to_vec();
    if without_maps {
        let unmapped: Vec<Scene> = scenes
            .iter()
            .map(|s| {
                let mut s = s.clone();
                s.settings.map_reads = false;
                s
            })
            .collect();
        scenes.extend(unmapped);
    }
    scenes
}

/// The timing rounds' progress line: a spinner with the round and how many rows converged.
fn rounds_spinner(timed_rows: usize) -> indicatif::ProgressBar {
    let progress = indicatif::ProgressBar::new_spinner();
    progress.set_style(
        indicatif::ProgressStyle::with_template("{spinner} timing: {msg} [{elapsed}]")
            .expect("valid template"),
    );
    progress.set_message(format!("round 1, {timed_rows} rows"));
    progress
}
