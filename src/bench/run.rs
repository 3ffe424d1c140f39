//! The benchmark run (docs/architecture.md, section 9), in two phases. First, for every technique
//! and setting at every view, one measuring frame: its texture coordinates against the exact
//! oracle, its picture against the image reference's (`image_reference`). Then the timing: a
//! renderer per setting, all alive at once, timed in interleaved rounds over every setting and view
//! until the medians are known well enough (`rounds.rs`), so a slow stretch of the machine spreads
//! over all rows alike.

use crate::bench::metrics::flip::{flip_map, mean_where, write_flip_map};
use crate::bench::metrics::{image_rmse, uv_errors};
use crate::bench::report::chart::write_chart;
use crate::bench::report::outputs::write_error_map;
use crate::bench::report::{BenchReport, BenchResult, ErrorKind};
use crate::bench::timing::rounds::{run_rounds, RoundPlan, RoundsSummary};
use crate::bench::timing::stats::TimeStats;
use crate::bench::truth::ground_truth::MeasuredPlane;
use crate::formats::texture_set::source_name;
use crate::formats::{overrides, presets};
use crate::model::camera::Camera;
use crate::model::shape::Shape;
use crate::model::{Model, Scene};
use crate::permutation::Technique;
use crate::render::headless::Headless;
use crate::render::RenderError;
use crate::vk::sampler::{effective_anisotropy, SamplerDesc};
use crate::vk::Device;
use glam::Vec3;
use std::collections::BTreeMap;
use std::path::PathBuf;
use std::sync::Arc;
use std::time::Instant;

/// Views of the full run, degrees from the plane's normal.
pub const VIEWS_DEG: [f64; 5] = [0.0, 45.0, 70.0, 80.0, 85.0];

/// The default cap on the timing rounds, seconds.
pub const DEFAULT_MAX_SECONDS: f64 = 90.0;

/// What to run.
#[derive(Clone, Debug)]
pub struct BenchConfig {
    pub scene: Scene,
    pub techniques: Vec<Technique>,
    pub views_deg: Vec<f64>,
    pub width: u32,
    pub height: u32,
    /// Measured frames each row needs at least (more rounds run until the intervals converge).
    pub frames: u32,
    /// Discarded frames per row before the first round.
    pub warmup: u32,
    /// Measured frames per row in each round.
    pub frames_per_visit: u32,
    /// Discarded frames at the start of each visit: on lavapipe the first frame after another
    /// renderer ran is several times slower (its threads and caches are cold).
    pub settle_frames: u32,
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
            frames_per_visit: 5,
            settle_frames: 1,
            max_seconds: DEFAULT_MAX_SECONDS,
            target_half_width: 0.02,
            seed: 1,
            sweep: false,
            views: Vec::new(),
            sets: Vec::new(),
            without_maps: false,
            out_dir,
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

/// The technique whose pictures the image metrics (RMSE, FLIP) are measured against, of those run:
/// `maxmip`, the exact traversal (it matches the oracle more closely than the 2048-layer search,
/// `docs/techniques.md`), else that dense search, `reference`.
pub fn image_reference(techniques: &[Technique]) -> Option<Technique> {
    [Technique::MaxMip, Technique::Reference]
        .into_iter()
        .find(|t| techniques.contains(t))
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
pub(super) struct Setting {
    pub(super) technique: Technique,
    pub(super) values: BTreeMap<String, f64>,
    /// In a sweep, the parameter this point's series varies (`max_layers`, `binary_steps`,
    /// `secant_steps`, `cone_steps`, `maxmip_iterations`, `tess_factor`): the chart joins a series' points in its order.
    pub(super) swept: Option<&'static str>,
}

/// Every setting of `techniques` in order (each one's sweep when `sweep`); outside a sweep with
/// the values that `sets` assigns to every material (BenchConfig::sets).
pub(super) fn settings_for(techniques: &[Technique], sweep: bool, sets: &[String]) -> Vec<Setting> {
    let mut settings: Vec<Setting> = techniques
        .iter()
        .flat_map(|t| settings_of(*t, sweep))
        .collect();
    if !sweep {
        for setting in &mut settings {
            setting.yield_to(sets);
        }
    }
    settings
}

impl Setting {
    /// Takes the value of each of its fields that a `material.FIELD=VALUE` assignment sets (the
    /// last one wins, as when they were applied). The assignments were applied to the scene
    /// already, so they parse; `materialN.FIELD` names one material, not the row's.
    fn yield_to(&mut self, sets: &[String]) {
        for a in sets.iter().filter_map(|s| overrides::parse(s).ok()) {
            if a.name != "material" || a.index.is_some() {
                continue;
            }
            if let (Some(v), Ok(x)) = (self.values.get_mut(a.field), a.value.parse::<f64>()) {
                *v = x;
            }
        }
    }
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
    mut results: Vec<BenchResult>,
) -> BenchReport {
    set_over_normal(&mut results);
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
        wall_seconds: start.elapsed().as_secs_f64(),
        rounds,
        results,
    }
}

/// Each row's median GPU ms over normal mapping's at the same texture set and view, where the
/// rows hold normal mapping there (`gpu_ms_over_normal`, docs/bench-format.md).
fn set_over_normal(results: &mut [BenchResult]) {
    let normal: BTreeMap<(String, String), f64> = results
        .iter()
        .filter(|r| r.technique == Technique::Normal.name() && r.gpu_ms.median > 0.0)
        .map(|r| ((r.textures.clone(), r.view.clone()), r.gpu_ms.median))
        .collect();
    for r in results.iter_mut() {
        r.gpu_ms_over_normal = normal
            .get(&(r.textures.clone(), r.view.clone()))
            .map(|n| r.gpu_ms.median / n);
    }
}

/// Cone with its step floored at one of `cone_layers` layers (docs/techniques.md, "cone"): the
/// floor as a series at 1 secant step, and single points with 2 secant steps or a binary search,
/// the configurations near a quarter of POM 8-32's error at its time on the five sets. Mostly at 64
/// cone steps, enough for the floor to bind before the cap on the smooth sets; at 24 the cap
/// also stops the slowest pixels of a SIMD group.
fn cone_layer_sweep() -> Vec<Setting> {
    let point = |swept, steps: f64, layers: f64, binary: f64, secant: f64| Setting {
        technique: Technique::Cone,
        values: [
            ("cone_steps", steps),
            ("cone_layers", layers),
            ("binary_steps", binary),
            ("secant_steps", secant),
        ]
        .iter()
        .filter(|(_, v)| *v > 0.0)
        .map(|(k, v)| (k.to_string(), *v))
        .collect(),
        swept,
    };
    let mut s: Vec<_> = [32.0, 48.0, 64.0, 96.0, 128.0, 192.0]
        .into_iter()
        .map(|n| point(Some("cone_layers"), 64.0, n, 0.0, 1.0))
        .collect();
    // (cone steps, cone_layers, binary steps, secant steps)
    let singles = [
        (64.0, 32.0, 0.0, 2.0),
        (64.0, 96.0, 0.0, 2.0),
        (64.0, 192.0, 0.0, 2.0),
        (64.0, 128.0, 3.0, 0.0),
        (64.0, 48.0, 5.0, 0.0),
        (64.0, 96.0, 5.0, 0.0),
        (64.0, 128.0, 5.0, 0.0),
        (24.0, 128.0, 0.0, 1.0),
        (24.0, 96.0, 4.0, 0.0),
        (24.0, 192.0, 4.0, 0.0),
    ];
    for (steps, layers, binary, secant) in singles {
        s.push(point(None, steps, layers, binary, secant));
    }
    s
}

pub(super) fn settings_of(technique: Technique, sweep: bool) -> Vec<Setting> {
    let point = |swept: Option<&'static str>, values: &[(&str, f64)]| Setting {
        technique,
        values: values.iter().map(|(k, v)| (k.to_string(), *v)).collect(),
        swept,
    };
    let one = |values: &[(&str, f64)]| point(None, values);
    let of_layers = |values: &[(&str, f64)]| point(Some("max_layers"), values);
    let layers = |l: f64| [("min_layers", (l / 4.0).max(1.0)), ("max_layers", l)];
    match technique {
        Technique::SteepParallax | Technique::Pom if sweep => {
            let mut s: Vec<_> = [4.0, 8.0, 16.0, 32.0, 64.0, 128.0, 256.0]
                .into_iter()
                .map(|l| of_layers(&layers(l)))
                .collect();
            if technique == Technique::Pom {
                s.extend(secant_sweep());
            }
            s.extend(texel_layer_sweep(technique));
            s
        }
        Technique::Relief if sweep => {
            let mut s: Vec<_> = [4.0, 8.0, 16.0, 32.0, 64.0, 128.0, 256.0]
                .into_iter()
                .map(|l| {
                    let [a, b] = layers(l);
                    of_layers(&[a, b, ("binary_steps", 5.0)])
                })
                .collect();
            for steps in [0.0, 1.0, 2.0, 4.0, 6.0, 8.0] {
                let [a, b] = layers(16.0);
                s.push(point(
                    Some("binary_steps"),
                    &[a, b, ("binary_steps", steps)],
                ));
            }
            s.extend(texel_layer_sweep(technique));
            s
        }
        // The cone steps at the default 5 binary steps, then the binary steps at 8 cone steps;
        // and, as single points, the configurations near a quarter of POM 8-32's error at its time
        // on the five sets of docs/techniques.md ("The new techniques against POM 8-32 at its
        // time"): 10 to 28 cone steps with a short binary search, or secant steps, after them.
        Technique::Cone if sweep => {
            let mut s: Vec<_> = [2.0, 4.0, 8.0, 16.0, 32.0, 64.0]
                .into_iter()
                .map(|n| point(Some("cone_steps"), &[("cone_steps", n)]))
                .collect();
            for steps in [0.0, 2.0, 8.0] {
                s.push(point(
                    Some("binary_steps"),
                    &[("cone_steps", 8.0), ("binary_steps", steps)],
                ));
            }
            // (cone steps, binary steps, secant steps); secant steps replace the binary search.
            let singles = [
                (12.0, 8.0, 0.0),
                (16.0, 3.0, 0.0),
                (24.0, 5.0, 0.0),
                (24.0, 8.0, 0.0),
                (28.0, 3.0, 0.0),
                (24.0, 0.0, 2.0),
                (24.0, 0.0, 3.0),
                (12.0, 0.0, 2.0),
                (16.0, 0.0, 2.0),
                (20.0, 0.0, 2.0),
                (16.0, 0.0, 1.0),
                (20.0, 0.0, 1.0),
                (10.0, 8.0, 0.0),
                (12.0, 6.0, 0.0),
                (10.0, 6.0, 0.0),
                (14.0, 6.0, 0.0),
                (20.0, 3.0, 0.0),
                (11.0, 7.0, 0.0),
            ];
            for (cone, binary, secant) in singles {
                s.push(if secant > 0.0 {
                    one(&[("cone_steps", cone), ("secant_steps", secant)])
                } else {
                    one(&[("cone_steps", cone), ("binary_steps", binary)])
                });
            }
            s.extend(cone_layer_sweep());
            s
        }
        // The traversal's iteration cap: how many node visits the exact answer needs; the cell
        // walk (maxmip_levels = 1) at caps of 8 to 64 cells, its own series; the hierarchy cut
        // to its lowest 2 to 6 levels at 24 visits (a walk that cannot climb to nodes larger than
        // the field's features spends no visits descending through them); and single points near
        // the frontier on the five sets.
        Technique::MaxMip if sweep => {
            let mut s: Vec<_> = [8.0, 16.0, 32.0, 64.0, 128.0, 256.0, 2048.0]
                .into_iter()
                .map(|n| point(Some("maxmip_iterations"), &[("maxmip_iterations", n)]))
                .collect();
            for n in [8.0, 12.0, 16.0, 20.0, 24.0, 32.0, 48.0, 64.0] {
                s.push(point(
                    Some("maxmip_cells"),
                    &[("maxmip_levels", 1.0), ("maxmip_iterations", n)],
                ));
            }
            for levels in [2.0, 3.0, 4.0, 6.0] {
                s.push(point(
                    Some("maxmip_levels"),
                    &[("maxmip_levels", levels), ("maxmip_iterations", 24.0)],
                ));
            }
            // Single points near the frontier, as the cone's: (levels, visits), 16 levels being
            // the whole hierarchy and 1 the cell walk.
            let singles = [
                (16.0, 24.0),
                (16.0, 28.0),
                (1.0, 28.0),
                (6.0, 16.0),
                (6.0, 20.0),
                (6.0, 28.0),
                (6.0, 32.0),
                (5.0, 20.0),
                (5.0, 24.0),
                (8.0, 32.0),
                (8.0, 48.0),
                (4.0, 32.0),
            ];
            for (levels, n) in singles {
                s.push(one(&[("maxmip_levels", levels), ("maxmip_iterations", n)]));
            }
            s
        }
        Technique::Tessellation if sweep => [1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0]
            .into_iter()
            .map(|f| point(Some("tess_factor"), &[("tess_factor", f)]))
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

/// The texel layer rule (`layer_texels`) beside the view rule's layer sweep: 4 to 1/4 texels per
/// layer, between 1 and 1024 layers (relief with its default 5 binary steps).
fn texel_layer_sweep(technique: Technique) -> Vec<Setting> {
    [4.0, 2.0, 1.0, 0.5, 0.25]
        .into_iter()
        .map(|texels| {
            let mut values: BTreeMap<String, f64> = [
                ("layer_texels", texels),
                ("min_layers", 1.0),
                ("max_layers", 1024.0),
            ]
            .iter()
            .map(|(k, v)| (k.to_string(), *v))
            .collect();
            if technique == Technique::Relief {
                values.insert("binary_steps".into(), 5.0);
            }
            Setting {
                technique,
                swept: Some("layer_texels"),
                values,
            }
        })
        .collect()
}

/// POM at 16 layers with 1 to 8 secant steps (0 is its layer sweep's 16-layer point).
fn secant_sweep() -> Vec<Setting> {
    [1.0, 2.0, 4.0, 8.0]
        .into_iter()
        .map(|steps| Setting {
            technique: Technique::Pom,
            swept: Some("secant_steps"),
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

/// The name of the texture set a benchmark scene measures (its first material's), as rows name it.
pub fn textures_of(scene: &Scene) -> String {
    scene
        .materials
        .first()
        .map_or_else(|| "none".into(), |m| source_name(&m.textures))
}

/// Runs the plane benchmark (the scene's one plane, measured against the exact oracle) and writes
/// every output into `config.out_dir`.
pub fn run_plane(device: &Arc<Device>, config: &BenchConfig) -> Result<BenchReport, BenchError> {
    let start = Instant::now();
    let setup = BenchError::Setup;
    let base = &config.scene;
    let max_size = device.physical.limits.max_image_dimension2_d;
    let plane = MeasuredPlane::of_scene(base, max_size).map_err(setup)?;
    std::fs::create_dir_all(config.out_dir.join("images"))
        .map_err(|e| setup(format!("cannot create {}: {e}", config.out_dir.display())))?;

    // The image reference first: its pictures are what the others' image error is measured against.
    let mut techniques = config.techniques.clone();
    let picture_reference = image_reference(&techniques);
    techniques.sort_by_key(|t| Some(*t) != picture_reference);
    let settings = settings_for(&techniques, config.sweep, &config.sets);
    let scenes = settings
        .iter()
        .map(|s| scene_for(base, s))
        .collect::<Result<Vec<_>, _>>()
        .map_err(setup)?;

    let mut results = measure_errors(device, config, &plane, &settings, &scenes)?;
    let cameras: Vec<Camera> = config
        .views_deg
        .iter()
        .map(|v| view_camera(&base.camera, *v))
        .collect();
    let (rounds, _) = time_rows(device, config, &scenes, &cameras, &mut results, false)?;

    let report = bench_report(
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
    write_chart(&out.join("error_vs_time"), &report.results, &names).map_err(setup)
}

pub(super) fn progress_bar(len: usize) -> indicatif::ProgressBar {
    let progress = indicatif::ProgressBar::new(len as u64);
    progress.set_style(
        indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} {msg} [{elapsed}]")
            .expect("valid template"),
    );
    progress
}

/// The error phase: one measuring frame per setting and view, its pictures written, its errors
/// against the oracle and the reference. Returns the rows, setting-major, without times yet.
fn measure_errors(
    device: &Arc<Device>,
    config: &BenchConfig,
    plane: &MeasuredPlane,
    settings: &[Setting],
    scenes: &[Scene],
) -> Result<Vec<BenchResult>, BenchError> {
    let setup = BenchError::Setup;
    let (w, h) = (config.width, config.height);
    let texture_size = plane.texture_size;
    let progress = progress_bar(settings.len() * config.views_deg.len());
    // The exact uv of every pixel, per view, shared by all techniques.
    let exact: Vec<_> = config
        .views_deg
        .iter()
        .map(|v| plane.exact(&view_camera(&config.scene.camera, *v), w, h))
        .collect();
    let mut reference_pictures: BTreeMap<u64, Vec<u8>> = BTreeMap::new();
    let picture_reference = image_reference(&config.techniques);
    let mut results = Vec::new();
    for (setting, scene) in settings.iter().zip(scenes) {
        let mut scene = scene.clone();
        let mut measuring = Headless::new(device, &scene, w, h, true)?;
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
            let cost_map = crate::bench::metrics::cost::write_cost_map(
                &config.out_dir,
                &name,
                &measured,
                w,
                h,
            )
            .map_err(setup)?;

            let key = view_deg.to_bits();
            if Some(setting.technique) == picture_reference {
                reference_pictures
                    .entry(key)
                    .or_insert_with(|| picture.clone());
            }
            let image_rmse = reference_pictures
                .get(&key)
                .map(|r| image_rmse(r, &picture));
            let flip = reference_pictures
                .get(&key)
                .map(|r| flip_map(r, &picture, w, h));
            let image_flip = flip.as_ref().map(|f| mean_where(f, |_| true));
            let flip_path = match &flip {
                Some(f) => {
                    let path = format!("images/{name}-flip.png");
                    write_flip_map(&config.out_dir.join(&path), f, w, h).map_err(setup)?;
                    Some(path)
                }
                None => None,
            };
            results.push(BenchResult {
                technique: setting.technique.name().into(),
                textures: textures_of(&config.scene),
                view: format!("{view_deg}deg"),
                view_deg: *view_deg,
                error: ErrorKind::UvOracle,
                flip_map: flip_path,
                materials: Vec::new(),
                settings: setting.values.clone(),
                swept: setting.swept.map(str::to_string),
                gpu_ms: TimeStats::default(),
                gpu_ms_without_maps: None,
                gpu_ms_over_normal: None,
                post_ms: TimeStats::default(),
                converged: false,
                fragments: None,
                ns_per_fragment: None,
                samples_per_pixel: crate::bench::metrics::cost::sample_cost(&measured, w as usize),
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
    Ok(results)
}

/// Per row, per scene material, the GPU milliseconds of each kept frame (`time_rows` with
/// `per_material`; empty otherwise).
pub(super) type MaterialSamples = Vec<Vec<Vec<f64>>>;

/// The timing phase: a timing renderer per setting, the warm-up frames of every row, then the
/// rounds. Fills in the times of `results` (setting-major, as `measure_errors` made them: row
/// `s * cameras.len() + v` is setting `s` seen by camera `v`). With `per_material` the renderers
/// also time each material's draws, returned per row.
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
    let mut scenes = scenes.to_vec();
    if config.without_maps {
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
    let mut timers = scenes
        .iter()
        .map(|scene| Headless::new(device, scene, w, h, false))
        .collect::<Result<Vec<_>, _>>()?;
    for timer in &mut timers {
        timer.renderer.time_materials(per_material);
    }
    let timed_rows = scenes.len() * views;
    let mut post_ms: Vec<Vec<f64>> = vec![Vec::new(); rows];
    let mut fragments: Vec<Option<u64>> = vec![None; rows];
    let mut material_ms: MaterialSamples = vec![Vec::new(); rows];
    // One row's frames: its setting's renderer, its view's camera; warm-up frames are not kept.
    // Only the scene pass is kept of a row without the maps (row >= rows).
    let mut frames = |row: usize, count: u32, keep: bool| -> Result<Vec<f64>, BenchError> {
        let (s, v) = (row / views, row % views);
        scenes[s].camera = cameras[v];
        let mut scene_ms = Vec::new();
        for _ in 0..count {
            if let (Some(t), true) = (timers[s].render(&scenes[s])?, keep) {
                scene_ms.push(t.scene_ms);
                if row >= rows {
                    continue;
                }
                post_ms[row].push(t.post_ms);
                fragments[row] = t.fragments;
                if let Some(ms) = timers[s].renderer.material_timings(0)? {
                    let row_ms = &mut material_ms[row];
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
    let progress = indicatif::ProgressBar::new_spinner();
    progress.set_style(
        indicatif::ProgressStyle::with_template("{spinner} timing: {msg} [{elapsed}]")
            .expect("valid template"),
    );
    progress.set_message(format!("round 1, {timed_rows} rows"));
    let start = Instant::now();
    let (samples, summary) = run_rounds(
        timed_rows,
        &plan,
        |row, count| {
            frames(row, config.settle_frames, false)?;
            frames(row, count, true)
        },
        || start.elapsed().as_secs_f64(),
        |round, converged| {
            progress.set_message(format!(
                "round {round}: {converged} of {timed_rows} rows converged"
            ));
            progress.tick();
        },
    )?;
    progress.finish_and_clear();
    for (row, r) in results.iter_mut().enumerate() {
        r.gpu_ms = TimeStats::of(&samples[row]).unwrap_or_default();
        r.post_ms = TimeStats::of(&post_ms[row]).unwrap_or_default();
        r.converged = plan.converged(&samples[row]);
        if config.without_maps {
            let without = &samples[rows + row];
            r.gpu_ms_without_maps = Some(TimeStats::of(without).unwrap_or_default());
            r.converged &= plan.converged(without);
        }
        r.fragments = fragments[row];
        r.ns_per_fragment = fragments[row]
            .filter(|f| *f > 0)
            .map(|f| r.gpu_ms.median * 1e6 / f as f64);
    }
    Ok((summary, material_ms))
}
