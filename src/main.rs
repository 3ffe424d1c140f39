//! The command line (docs/architecture.md, section 8): parses with `tmtechs::cli`, calls the
//! library, prints one line per failure and exits non-zero.

use anyhow::{anyhow, bail, Context, Result};
use clap::Parser;
use std::path::{Path, PathBuf};
use std::time::Instant;
use tmtechs::app::{ScriptAction, ViewerOptions};
use tmtechs::bench::ground_truth::MeasuredPlane;
use tmtechs::bench::run::BenchConfig;
use tmtechs::bench::{metrics, outputs};
use tmtechs::cli::{
    BenchArgs, CheckTexturesArgs, Cli, Command, Global, ListWhat, RenderArgs, SceneArgs,
    SceneInfoArgs, StabilityArgs, ViewArgs,
};
use tmtechs::permutation::Technique;
use tmtechs::render::headless::Headless;
use tmtechs::render::info::SceneInfo;
use tmtechs::scene::{overrides, presets, xml, Scene};
use tmtechs::vk::debug::MessageCounts;
use tmtechs::vk::{device, Instance, InstanceDesc};

/// Counts the Rust heap's bytes for the viewer's memory log (`view --memory-log`).
#[global_allocator]
static ALLOCATOR: tmtechs::heap::CountingAllocator = tmtechs::heap::CountingAllocator;

fn main() {
    let cli = Cli::parse();
    if let Err(e) = run(cli) {
        eprintln!("tmtechs: {}", one_line(&e));
        std::process::exit(1);
    }
}

/// The error and its causes on one line.
fn one_line(e: &anyhow::Error) -> String {
    e.chain()
        .map(|c| c.to_string())
        .collect::<Vec<_>>()
        .join(": ")
}

fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::List { what } => list(what),
        Command::Devices => devices(),
        Command::Render(args) => render(&cli.global, args),
        Command::Bench(args) => bench(&cli.global, args),
        Command::View(args) => view(&cli.global, args),
        Command::SceneInfo(args) => scene_info(&cli.global, args),
        Command::CheckTextures(args) => check_textures(&args),
        Command::Stability(args) => stability(&cli.global, args),
    }
}

/// One line per normal/grey pair: the correlations and what they show; with a declaration, a
/// `warning:` line for each pair that disagrees and a failure if any does.
fn check_textures(args: &CheckTexturesArgs) -> Result<()> {
    use tmtechs::scene::check_textures::check_files;
    use tmtechs::scene::material::{HeightKind, NormalY};
    let checks = check_files(&args.files).map_err(|e| anyhow!(e))?;
    let declared_y = args.normal_y.as_deref().map(|y| match y {
        "gl" => NormalY::Gl,
        _ => NormalY::Dx,
    });
    let declared_kind = args.height_kind.as_deref().map(|k| match k {
        "depth" => HeightKind::Depth,
        _ => HeightKind::Height,
    });
    let declaring = declared_y.is_some() || declared_kind.is_some();
    let mut disagree = 0;
    for c in &checks {
        let grey = c
            .grey
            .as_ref()
            .map_or("its alpha".into(), |g| g.display().to_string());
        println!(
            "{} with {grey}: x correlation {:.2}, y correlation {:.2} as dx / {:.2} as gl -> {}",
            c.normal.display(),
            c.agreement.x,
            c.agreement.y(NormalY::Dx),
            c.agreement.y(NormalY::Gl),
            c.verdict()
        );
        if declaring {
            // What is not declared is taken as the maps show it, so only the declaration is judged.
            let detected = c.agreement.detected();
            let y = declared_y.or(detected.map(|d| d.1)).unwrap_or(NormalY::Dx);
            let kind = declared_kind
                .or(detected.map(|d| {
                    if d.0 {
                        HeightKind::Depth
                    } else {
                        HeightKind::Height
                    }
                }))
                .unwrap_or(HeightKind::Height);
            if let Some(problem) = c.problem(y, kind) {
                println!("warning: {}: {problem}", c.normal.display());
                disagree += 1;
            }
        }
    }
    if disagree > 0 {
        bail!(
            "{disagree} of {} pairs disagree with the declared conventions",
            checks.len()
        );
    }
    Ok(())
}

fn list(what: ListWhat) -> Result<()> {
    match what {
        ListWhat::Techniques => {
            for t in Technique::COMPILED {
                println!("{:<16} {}", t.name(), t.description());
            }
        }
        ListWhat::Presets => {
            for p in presets::list() {
                println!("{:<16} {}", p.name, p.description);
            }
        }
        ListWhat::Scenes => {
            for (path, description) in scene_files()? {
                println!("{:<28} {description}", path.display());
            }
        }
    }
    Ok(())
}

/// The scene files in `scenes/` (of the current folder, else of the source tree this binary was
/// built from) with their descriptions, by name.
fn scene_files() -> Result<Vec<(PathBuf, String)>> {
    let here = Path::new("scenes");
    let dir = if here.is_dir() {
        here.to_path_buf()
    } else {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes")
    };
    let entries =
        std::fs::read_dir(&dir).with_context(|| format!("cannot list {}", dir.display()))?;
    let mut files: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.is_file() && p.extension().is_some_and(|e| e == "xml"))
        .collect();
    files.sort();
    Ok(files
        .into_iter()
        .map(|path| {
            let text = std::fs::read_to_string(&path).unwrap_or_default();
            let description = xml::description(&text).unwrap_or_default();
            (path, description)
        })
        .collect())
}

fn scene_info(global: &Global, args: SceneInfoArgs) -> Result<()> {
    let start = Instant::now();
    let base = base_scene(Some(&args.file), None)?;
    let load_seconds = start.elapsed().as_secs_f64();
    let scene = load_scene(base, args.technique.as_deref(), &args.sets)?;
    let device = tmtechs::gpu::open(global.validate, global.device.as_deref())?;
    let counts = device.instance.validation_counts();
    let (w, h) = INFO_SIZE;
    let headless = Headless::new(&device, &scene, w, h, false)?;
    let info = SceneInfo::new(&scene, &headless.renderer, load_seconds);
    if args.json {
        println!("{}", serde_json::to_string_pretty(&info)?);
    } else {
        print!("{}", info.text());
        println!("(targets at {w}x{h}, the default render size)");
    }
    drop(headless);
    drop(device);
    check_validation(counts)
}

/// The target size `scene-info` builds at: `render`'s default.
const INFO_SIZE: (u32, u32) = (640, 480);

fn devices() -> Result<()> {
    let instance = Instance::new(&InstanceDesc::headless(false))?;
    let list = device::enumerate(&instance)?;
    if list.is_empty() {
        bail!("no Vulkan devices (on a machine without a GPU: apt install mesa-vulkan-drivers)");
    }
    for d in &list {
        println!(
            "{}  [{}]  driver {} ({})  Vulkan {}{}",
            d.name,
            d.type_name(),
            d.driver_name,
            d.driver_info,
            d.api_version_string(),
            d.unusable_reason()
                .map(|r| format!("  unusable: {r}"))
                .unwrap_or_default()
        );
    }
    Ok(())
}

/// Where a command's scene comes from: `--scene FILE` or `--preset NAME` (clap makes them
/// exclusive), `default` when neither is given.
fn base_scene(file: Option<&Path>, preset: Option<&str>) -> Result<Scene> {
    if let Some(path) = file {
        let scene = xml::load_scene(path)?;
        print_warnings(&scene);
        return Ok(scene);
    }
    let preset = preset.unwrap_or("default");
    presets::by_name(preset).ok_or_else(|| {
        anyhow!(
            "unknown preset `{preset}`; presets: {}",
            presets::list()
                .iter()
                .map(|p| p.name)
                .collect::<Vec<_>>()
                .join(", ")
        )
    })
}

/// What was missing but did not stop the scene (an OBJ file's MTL or textures), one line each on
/// stderr; they never start with `tmtechs:`, which marks the one line of a failure.
fn print_warnings(scene: &Scene) {
    for w in &scene.warnings {
        eprintln!("warning: {w}");
    }
}

/// The scene a command works on: the file or preset, then `--technique`, then each `--set` in
/// order.
/// The scene a command's scene arguments name: a file or a preset, then --technique, then each
/// --set in order.
fn load_scene_args(args: &SceneArgs) -> Result<Scene> {
    let base = base_scene(args.scene.as_deref(), args.preset.as_deref())?;
    load_scene(base, args.technique.as_deref(), &args.sets)
}

fn load_scene(mut scene: Scene, technique: Option<&str>, sets: &[String]) -> Result<Scene> {
    if let Some(name) = technique {
        let t = Technique::from_name(name).ok_or_else(|| {
            anyhow!(
                "unknown technique `{name}`; techniques: {}",
                Technique::COMPILED.map(|t| t.name()).join(", ")
            )
        })?;
        scene.set_technique(t);
    }
    for s in sets {
        overrides::apply(&mut scene, s).map_err(|e| anyhow!(e))?;
    }
    scene.check().map_err(|e| anyhow!(e))?;
    Ok(scene)
}

fn view(global: &Global, args: ViewArgs) -> Result<()> {
    let scene = load_scene_args(&args.scene)?;
    for (_, action) in &args.script {
        if let ScriptAction::Set(assignment) = action {
            // Check the keys now, so a typo fails before the window opens.
            overrides::apply(&mut scene.clone(), assignment).map_err(|e| anyhow!("--at: {e}"))?;
        }
    }
    let report = tmtechs::app::run(ViewerOptions {
        scene,
        validate: global.validate,
        device: global.device.clone(),
        size: args.size,
        frames: args.frames,
        screenshot: args.screenshot,
        memory_log: args.memory_log,
        script: args.script,
    })?;
    if let Some(path) = &report.screenshot {
        println!("wrote {} after {} frames", path.display(), report.frames);
    }
    println!(
        "{} frames, {} scene updates, {} of them waited for the GPU to go idle",
        report.frames, report.scene_updates, report.scene_update_waits
    );
    if report.validation_errors > 0 || report.validation_warnings > 0 {
        bail!(
            "validation reported {} errors and {} warnings",
            report.validation_errors,
            report.validation_warnings
        );
    }
    Ok(())
}

fn render(global: &Global, args: RenderArgs) -> Result<()> {
    let start = Instant::now();
    let scene = load_scene_args(&args.scene)?;
    let device = tmtechs::gpu::open(global.validate, global.device.as_deref())?;
    let counts = device.instance.validation_counts();
    let (w, h) = args.size;
    let measure = args.uv_out.is_some() || args.error_out.is_some();
    let mut headless = Headless::new(&device, &scene, w, h, measure)?;
    let timings = headless.render(&scene)?;
    let pixels = headless.read_output()?;
    image::save_buffer(&args.out, &pixels, w, h, image::ColorType::Rgba8)
        .with_context(|| format!("cannot write {}", args.out.display()))?;
    if measure {
        let uv = headless
            .read_uv()?
            .expect("measuring renderer has a uv target");
        if let Some(path) = &args.uv_out {
            outputs::write_uv_exr(path, &uv, w, h).map_err(|e| anyhow!(e))?;
        }
        if let Some(path) = &args.error_out {
            let max_size = device.physical.limits.max_image_dimension2_d;
            let plane = MeasuredPlane::of_scene(&scene, max_size)
                .map_err(|e| anyhow!("--error-out: {e}"))?;
            let exact = plane.exact(&scene.camera, w, h);
            let (per_pixel, errors) = metrics::uv_errors(&uv, &exact, plane.texture_size);
            let mismatch: Vec<bool> = uv
                .iter()
                .zip(&exact)
                .map(|(m, e)| m[0].is_finite() != e.is_some())
                .collect();
            outputs::write_error_map(path, &per_pixel, &mismatch, w, h).map_err(|e| anyhow!(e))?;
            println!(
                "texel error mean {:.3}, p95 {:.3}, max {:.3}; {:.2}% over one texel; coverage mismatch {:.2}%",
                errors.texels.mean,
                errors.texels.p95,
                errors.texels.max,
                100.0 * errors.over_1_texel,
                100.0 * errors.coverage_mismatch
            );
        }
    }
    let gpu = timings
        .map(|t| {
            let triangles = t
                .primitives
                .map(|n| format!(", {n} triangles"))
                .unwrap_or_default();
            format!(
                ", GPU scene {:.3} ms + post {:.3} ms{triangles}",
                t.scene_ms, t.post_ms
            )
        })
        .unwrap_or_default();
    drop(headless);
    drop(device);
    println!(
        "wrote {} ({w}x{h}, {}{gpu}, {:.2} s)",
        args.out.display(),
        scene.source,
        start.elapsed().as_secs_f64()
    );
    check_validation(counts)
}

/// With validation on, any error or warning fails the command (after its outputs are written).
fn check_validation(counts: Option<std::sync::Arc<MessageCounts>>) -> Result<()> {
    if let Some(c) = counts {
        if c.errors() > 0 || c.warnings() > 0 {
            bail!(
                "validation reported {} errors and {} warnings",
                c.errors(),
                c.warnings()
            );
        }
    }
    Ok(())
}

/// Validation is always on: a validation message fails its case.
fn stability(global: &Global, args: StabilityArgs) -> Result<()> {
    let start = Instant::now();
    let device = tmtechs::gpu::open(true, global.device.as_deref())?;
    let (w, h) = args.size;
    let results = tmtechs::bench::stability::run(&device, args.quick, w, h, &args.out)
        .map_err(|e| anyhow!(e))?;
    println!(
        "{} (wrote {}/stability.json, stability.md in {:.1} s)",
        tmtechs::bench::stability::summary(&results),
        args.out.display(),
        start.elapsed().as_secs_f64()
    );
    if results.iter().any(tmtechs::bench::stability::fails) {
        bail!("some stability cases fail (see stability.md)");
    }
    Ok(())
}

fn bench(global: &Global, args: BenchArgs) -> Result<()> {
    let out = args.out.clone();
    let mut config = if args.quick {
        BenchConfig::quick(out)
    } else {
        BenchConfig::full(out)
    };
    config.sweep = args.sweep;
    config.views = args.views.clone();
    if args.scene.is_some() || args.preset.is_some() {
        config.scene = base_scene(args.scene.as_deref(), args.preset.as_deref())?;
    }
    for s in &args.sets {
        overrides::apply(&mut config.scene, s).map_err(|e| anyhow!(e))?;
    }
    config.sets = args.sets.clone();
    if args.without_maps && !config.scene.settings.map_reads {
        bail!(
            "--without-maps: the scene's settings.map_reads is already false, so both times \
             would be without the maps"
        );
    }
    config.without_maps = args.without_maps;
    if !args.techniques.is_empty() {
        config.techniques = args
            .techniques
            .iter()
            .map(|name| {
                Technique::from_name(name).ok_or_else(|| {
                    anyhow!(
                        "--techniques: unknown technique `{name}`; techniques: {}",
                        Technique::COMPILED.map(|t| t.name()).join(", ")
                    )
                })
            })
            .collect::<Result<_>>()?;
    }
    // Checked as each technique draws it: the benchmark switches every material to each in turn,
    // and an option only some take (`self_shadow`) is dropped for the others, as `set_technique`
    // does, rather than refused because the base scene's technique lacks it.
    for &t in &config.techniques {
        let mut scene = config.scene.clone();
        scene.set_technique(t);
        scene.check().map_err(|e| anyhow!(e))?;
    }
    tmtechs::bench::sets::check_sets(&args.textures).map_err(|e| anyhow!(e))?;
    if let Some((w, h)) = args.size {
        (config.width, config.height) = (w, h);
    }
    if let Some(f) = args.frames {
        if f == 0 {
            bail!("--frames must be at least 1");
        }
        config.frames = f;
    }
    if let Some(w) = args.warmup {
        config.warmup = w;
    }
    if let Some(f) = args.frames_per_round {
        if f == 0 {
            bail!("--frames-per-round must be at least 1");
        }
        config.frames_per_visit = f;
    }
    if let Some(s) = args.max_seconds {
        if !(s.is_finite() && s >= 0.0) {
            bail!("--max-seconds must be a number of seconds, at least 0 (got {s})");
        }
        config.max_seconds = s;
    }
    let device = tmtechs::gpu::open(global.validate, global.device.as_deref())?;
    let counts = device.instance.validation_counts();
    let report = if args.textures.is_empty() {
        tmtechs::bench::run::run(&device, &config)?
    } else {
        tmtechs::bench::sets::run_sets(&device, &config, &args.textures)?
    };
    drop(device);
    print!("{}", report.table());
    println!("{}", report.rounds_text());
    println!(
        "wrote {} (results.json, results.csv, report.md, error_vs_time.png/.svg, error_vs_samples.png/.svg, images/) in {:.1} s",
        config.out_dir.display(),
        report.wall_seconds
    );
    check_validation(counts)
}
