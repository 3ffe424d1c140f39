//! `tmtechs bench`: every technique timed on the GPU and measured against the exact oracle, on
//! the built-in benchmark scene, a preset, a scene file or several texture sets; or a sweep.

use super::check_validation;
use super::parse_size;
use super::scene_args::base_scene;
use super::Global;
use crate::bench::run::BenchConfig;
use crate::formats::scene_source;
use crate::model::camera_path::{self, CameraPath};
use crate::permutation::Technique;
use anyhow::{anyhow, bail, Result};
use clap::Args;
use std::path::PathBuf;

#[derive(Args)]
pub struct BenchArgs {
    /// A scene file instead of the built-in benchmark scene (docs/scene-format.md).
    #[arg(long, value_name = "FILE", conflicts_with = "preset")]
    pub scene: Option<PathBuf>,
    /// A built-in preset instead of the built-in benchmark scene (one plane model).
    #[arg(long, value_name = "NAME")]
    pub preset: Option<String>,
    /// Comma-separated techniques (default: all and the reference).
    #[arg(long, value_delimiter = ',')]
    pub techniques: Vec<String>,
    /// Change one scene attribute, as for `render`.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub sets: Vec<String>,
    /// Comma-separated texture sets to run on in turn: generated sets (bricks,spikes,terraces,noise)
    /// or scene files (FILE.xml: its first material's maps); each set's run goes to OUT/SET/, the
    /// merged report to OUT.
    #[arg(long, value_delimiter = ',', value_name = "SET,SET,...")]
    pub textures: Vec<String>,
    /// Sweep layer counts (4 to 256; and by texels crossed, 4 to 1/4 texels per layer), binary
    /// steps (0 to 8), secant steps (1 to 8), cone steps (2 to 64, and cone with binary or secant
    /// steps at 10 to 28 cone steps), cone's shortest step (32 to 192 cone layers), maxmip's
    /// iteration cap (8 to 2048, and its cell walk's, 8 to 64) and levels (2 to 8) and
    /// tessellation factors (1 to 64).
    #[arg(long, conflicts_with = "quick")]
    pub sweep: bool,
    /// A smoke run that finishes in seconds (two views, small image, few frames).
    #[arg(long)]
    pub quick: bool,
    /// Views of a scene to measure, separated by `;`: `camera` (the scene's), a `<view>`'s name,
    /// or NAME=EYE/TARGET (a new one, e.g. `low=-10,1,-4/0,1,-4`). Default: the camera and
    /// every `<view>`. A scene run measures image error against the reference technique.
    #[arg(long, value_delimiter = ';', value_name = "VIEW;VIEW;...")]
    pub views: Vec<String>,
    /// The plane run's view angles, degrees from the normal, comma-separated (default 0,45,70,80,85;
    /// 0,70 with --quick).
    #[arg(long, value_delimiter = ',', value_name = "DEG,DEG,...", value_parser = parse_angle)]
    pub angles: Vec<f64>,
    /// Image size (default 320x240; 128x96 with --quick).
    #[arg(long, value_parser = parse_size)]
    pub size: Option<(u32, u32)>,
    /// Measured frames each technique and view needs at least; rounds go on until the medians'
    /// intervals converge (default 15; 6 with --quick).
    #[arg(long)]
    pub frames: Option<u32>,
    /// Discarded warm-up frames per technique and view before the rounds (default 10; 2 with
    /// --quick).
    #[arg(long)]
    pub warmup: Option<u32>,
    /// Measured frames per technique and view in each round (default 5; 3 with --quick).
    #[arg(long, value_name = "N")]
    pub frames_per_round: Option<u32>,
    /// No timing round starts after this many seconds of rounds (default 150; 5 with --quick).
    #[arg(long, value_name = "SECONDS")]
    pub max_seconds: Option<f64>,
    /// Also time every row without the colour, normal, specular and AO maps' reads
    /// (settings.map_reads false), in the same interleaved rounds: each row's "GPU ms without
    /// maps" (results.json gpu_ms_without_maps). Twice the timing work.
    #[arg(long)]
    pub without_maps: bool,
    /// Time each setting on one renderer for the whole run. Without it every round draws with
    /// renderers made for that round: on lavapipe one renderer can run markedly slower than an
    /// identical one for as long as it lives (its memory placement), which one renderer per run
    /// would carry into the run's medians.
    #[arg(long)]
    pub keep_renderers: bool,
    /// Measure a plane run's maps as they are. Without it, a map larger than the views resolve is
    /// measured at the coarsest power-of-two level that keeps two texels across every pixel's
    /// footprint (written to OUT/maps/, said in the report).
    #[arg(long)]
    pub full_maps: bool,
    /// Also measure shimmer along a camera path: a built-in one of the plane run (orbit, dolly,
    /// strafe, static), a `<path>` of the scene by name, or a scene file whose `<path>` to take.
    /// Every technique is drawn at each frame against maxmip supersampled (docs/bench-format.md,
    /// "Shimmer"): temporal.csv, flipbooks/, shimmer_vs_time.png/.svg
    #[arg(long, value_name = "PATH")]
    pub path: Option<String>,
    /// Frames along the path (default: the path's own; 60 for the built-in ones)
    #[arg(long, value_name = "N")]
    pub path_frames: Option<u32>,
    /// The path's reference samples per pixel along each side (default 4: 16 samples)
    #[arg(long, value_name = "K", default_value_t = 4)]
    pub supersampling: u32,
    /// Output folder.
    #[arg(long, default_value = "target/tmtechs-bench")]
    pub out: PathBuf,
}

/// The camera path `--path` names: the scene's `<path>` of that name, a built-in one, or the
/// `<path>` of the scene file it names; with `--path-frames`' frame count.
fn camera_path(config: &BenchConfig, args: &BenchArgs) -> Result<Option<CameraPath>> {
    let Some(name) = &args.path else {
        return Ok(None);
    };
    let frames = args.path_frames;
    if frames.is_some_and(|f| !(1..=camera_path::MAX_FRAMES).contains(&f)) {
        bail!("--path-frames must be in [1, {}]", camera_path::MAX_FRAMES);
    }
    if !(1..=8).contains(&args.supersampling) {
        bail!("--supersampling must be in [1, 8] (samples per pixel along each side)");
    }
    let own = config.scene.paths.iter().find(|p| p.name == *name).cloned();
    let frames_or = |default| frames.unwrap_or(default);
    let mut path = match own {
        Some(p) => p,
        None => match camera_path::built_in(name, frames_or(camera_path::DEFAULT_FRAMES)) {
            Some(p) => p,
            None if std::path::Path::new(name).is_file() => {
                let scene = crate::formats::xml::load_scene(std::path::Path::new(name))?;
                scene.paths.into_iter().next().ok_or_else(|| {
                    anyhow!("--path {name}: the file has no <path> (docs/scene-format.md)")
                })?
            }
            None => bail!(
                "--path: `{name}` is not a built-in path ({}), a <path> of the scene or a scene \
                 file",
                camera_path::BUILT_IN.join(", ")
            ),
        },
    };
    path.frames = frames_or(path.frames);
    Ok(Some(path))
}

fn parse_angle(s: &str) -> Result<f64, String> {
    s.trim()
        .parse::<f64>()
        .ok()
        .filter(|a| (0.0..=89.0).contains(a))
        .ok_or_else(|| format!("`{s}` is not an angle in [0, 89] degrees"))
}

pub fn bench(global: &Global, args: BenchArgs) -> Result<()> {
    let out = args.out.clone();
    let mut config = if args.quick {
        BenchConfig::quick(out)
    } else {
        BenchConfig::full(out)
    };
    config.sweep = args.sweep;
    config.tuning.clone_from(&global.tuning);
    config.views = args.views.clone();
    if args.scene.is_some() || args.preset.is_some() {
        config.scene = base_scene(args.scene.as_deref(), args.preset.as_deref())?;
    }
    scene_source::assign(&mut config.scene, None, &args.sets).map_err(|e| anyhow!(e))?;
    config.sets = args.sets.clone();
    if args.without_maps && !config.scene.settings.map_reads {
        bail!(
            "--without-maps: the scene's settings.map_reads is already false, so both times \
             would be without the maps"
        );
    }
    config.without_maps = args.without_maps;
    config.fresh_renderers = !args.keep_renderers;
    config.full_maps = args.full_maps;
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
    crate::bench::sets::check_sets(&args.textures).map_err(|e| anyhow!(e))?;
    if !args.angles.is_empty() {
        config.views_deg.clone_from(&args.angles);
    }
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
    config.path = camera_path(&config, &args)?;
    config.supersampling = args.supersampling;
    if config.path.is_some() && !args.textures.is_empty() {
        bail!("--path measures one scene or the plane: give it no --textures");
    }
    let device = crate::gpu::open(global.validate, global.device.as_deref())?;
    let counts = device.instance.validation_counts();
    let report = if args.textures.is_empty() {
        crate::bench::benchmark(&device, &config)?
    } else {
        crate::bench::sets::run_sets(&device, &config, &args.textures)?
    };
    drop(device);
    print!("{}", report.table());
    println!("{}", report.rounds_text());
    let temporal = match config.path {
        Some(_) => ", temporal.csv, flipbooks/, shimmer_vs_time.png/.svg",
        None => "",
    };
    println!(
        "wrote {} (results.json, results.csv, report.md, error_vs_time.png/.svg, error_vs_samples.png/.svg, images/{temporal}) in {:.1} s",
        config.out_dir.display(),
        report.wall_seconds
    );
    check_validation(counts)
}
