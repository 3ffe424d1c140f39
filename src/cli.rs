//! The command line's grammar: every command, argument and default, parsed by clap. `main.rs`
//! runs what it parses; tests parse the commands the documentation shows with the same grammar.

use crate::app::ScriptAction;
use clap::{Args, Parser, Subcommand};
use std::path::PathBuf;

#[derive(Parser)]
#[command(
    name = "tmtechs",
    version,
    about = "Surface-detail techniques on Vulkan: see them, time them, measure their error"
)]
pub struct Cli {
    #[command(flatten)]
    pub global: Global,
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Args)]
pub struct Global {
    /// Use the first Vulkan device whose name contains SUBSTRING (see `tmtechs devices`).
    #[arg(long, global = true, value_name = "SUBSTRING")]
    pub device: Option<String>,
    /// Turn on the Khronos validation layer (TMTECHS_VALIDATE=1 does too); any validation error
    /// makes the command fail.
    #[arg(long, global = true)]
    pub validate: bool,
}

#[derive(Subcommand)]
pub enum Command {
    /// Render one frame to a PNG file (and, on request, its texture coordinates and error map).
    Render(RenderArgs),
    /// Time every technique on the GPU and measure its error against the exact oracle.
    Bench(BenchArgs),
    /// The interactive viewer: a window with the scene, the camera and every parameter on panels.
    View(ViewArgs),
    /// Build a scene file's plan on the device and print it: permutations, pipelines, textures
    /// (and the maps left out), passes, GPU memory and the load-time breakdown.
    SceneInfo(SceneInfoArgs),
    /// Check normal maps against height or depth maps: which conventions (normal_y gl/dx,
    /// height_kind height/depth) the files show, and whether a declared one agrees.
    CheckTextures(CheckTexturesArgs),
    /// Draw the extreme cases (grazing views, huge tilings, layer counts, budgets) with validation
    /// on, and judge each: NaN or Inf, empty pictures, errors, frames over budget (docs/stability.md).
    Stability(StabilityArgs),
    /// List techniques, presets or the scene files in scenes/.
    List {
        #[arg(value_enum)]
        what: ListWhat,
    },
    /// List the Vulkan devices with driver and API version.
    Devices,
}

#[derive(Clone, Copy, clap::ValueEnum)]
pub enum ListWhat {
    Techniques,
    Presets,
    Scenes,
}

#[derive(Args)]
pub struct CheckTexturesArgs {
    /// Image files or folders of a texture set (maps sorted by name: *normal*, *_nh*; *height*,
    /// *depth*, *disp*, *bump*).
    #[arg(required = true)]
    pub files: Vec<PathBuf>,
    /// The normal maps' declared green convention, to check (gl or dx).
    #[arg(long, value_parser = ["gl", "dx"])]
    pub normal_y: Option<String>,
    /// The grey maps' declared kind, to check (height or depth).
    #[arg(long, value_parser = ["height", "depth"])]
    pub height_kind: Option<String>,
}

#[derive(Args)]
pub struct SceneInfoArgs {
    /// The scene file (docs/scene-format.md).
    pub file: PathBuf,
    /// Print JSON instead of text (docs/cli.md).
    #[arg(long)]
    pub json: bool,
    /// Draw every material with this technique first.
    #[arg(long)]
    pub technique: Option<String>,
    /// Change one scene attribute first, as for `render`.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub sets: Vec<String>,
}

/// Which scene a command draws: a file or a preset, then --technique, then each --set in order.
#[derive(Args)]
pub struct SceneArgs {
    /// A scene file (docs/scene-format.md).
    #[arg(long, value_name = "FILE", conflicts_with = "preset")]
    pub scene: Option<PathBuf>,
    /// A built-in preset (`tmtechs list presets`); `default` when no --scene is given.
    #[arg(long, value_name = "NAME")]
    pub preset: Option<String>,
    /// Draw every material with this technique (`tmtechs list techniques`).
    #[arg(long)]
    pub technique: Option<String>,
    /// Override a scene attribute, e.g. `material.height_scale=0.08` or `camera.eye=0,1,2`.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub sets: Vec<String>,
}

#[derive(Args)]
pub struct RenderArgs {
    #[command(flatten)]
    pub scene: SceneArgs,
    /// Output size in pixels.
    #[arg(long, default_value = "640x480", value_parser = parse_size)]
    pub size: (u32, u32),
    /// The PNG file to write.
    #[arg(long, default_value = "render.png")]
    pub out: PathBuf,
    /// Also write the final texture coordinate of every pixel (RG32F, NaN where no surface).
    #[arg(long, value_name = "FILE.exr")]
    pub uv_out: Option<PathBuf>,
    /// Also write a heat map of the texel error against the exact oracle (plane scenes).
    #[arg(long, value_name = "FILE.png")]
    pub error_out: Option<PathBuf>,
}

#[derive(Args)]
pub struct ViewArgs {
    #[command(flatten)]
    pub scene: SceneArgs,
    /// Window size in pixels.
    #[arg(long, default_value = "1280x720", value_parser = parse_size)]
    pub size: (u32, u32),
    /// Exit after N frames (for automation).
    #[arg(long)]
    pub frames: Option<u64>,
    /// With --frames: save the last frame, panels included, as a PNG.
    #[arg(long, value_name = "FILE.png", requires = "frames")]
    pub screenshot: Option<PathBuf>,
    /// Every 100 frames append `FRAME RESIDENT_BYTES GPU_ALLOCATED_BYTES PIPELINES` to FILE (soak
    /// tests; resident: anonymous memory, RssAnon).
    #[arg(long, value_name = "FILE")]
    pub memory_log: Option<PathBuf>,
    /// At frame N, apply KEY=VALUE (a --set key), resize the window (`size=WxH`) or load a scene
    /// or model file as if dropped on the window (`scene=FILE`); repeatable.
    #[arg(long = "at", value_name = "N:KEY=VALUE", value_parser = parse_script_step)]
    pub script: Vec<(u64, ScriptAction)>,
}

pub fn parse_script_step(s: &str) -> Result<(u64, ScriptAction), String> {
    let (frame, action) = s
        .split_once(':')
        .ok_or_else(|| format!("`{s}` is not FRAME:KEY=VALUE"))?;
    let frame = frame
        .parse::<u64>()
        .map_err(|_| format!("`{frame}` is not a frame number"))?;
    if let Some(file) = action.strip_prefix("scene=") {
        return Ok((frame, ScriptAction::Load(PathBuf::from(file))));
    }
    let action = match action.strip_prefix("size=") {
        Some(size) => {
            let (w, h) = parse_size(size)?;
            ScriptAction::Resize(w, h)
        }
        None if action.contains('=') => ScriptAction::Set(action.to_string()),
        None => return Err(format!("`{action}` is not KEY=VALUE or size=WxH")),
    };
    Ok((frame, action))
}

#[derive(Args)]
pub struct StabilityArgs {
    /// A representative subset that runs in seconds.
    #[arg(long)]
    pub quick: bool,
    /// Image size of every case.
    #[arg(long, value_parser = parse_size, default_value = "128x96")]
    pub size: (u32, u32),
    /// Output folder.
    #[arg(long, default_value = "target/tmtechs-stability")]
    pub out: PathBuf,
}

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
    /// Image size (default 320x240; 128x96 with --quick).
    #[arg(long, value_parser = parse_size)]
    pub size: Option<(u32, u32)>,
    /// Measured frames each technique and view needs at least; rounds go on until the medians'
    /// intervals converge (default 60; 6 with --quick).
    #[arg(long)]
    pub frames: Option<u32>,
    /// Discarded warm-up frames per technique and view before the rounds (default 10; 2 with
    /// --quick).
    #[arg(long)]
    pub warmup: Option<u32>,
    /// Measured frames per technique and view in each round (default 5; 3 with --quick).
    #[arg(long, value_name = "N")]
    pub frames_per_round: Option<u32>,
    /// No timing round starts after this many seconds of rounds (default 90; 5 with --quick).
    #[arg(long, value_name = "SECONDS")]
    pub max_seconds: Option<f64>,
    /// Also time every row without the colour, normal, specular and AO maps' reads
    /// (settings.map_reads false), in the same interleaved rounds: each row's "GPU ms without
    /// maps" (results.json gpu_ms_without_maps). Twice the timing work.
    #[arg(long)]
    pub without_maps: bool,
    /// Output folder.
    #[arg(long, default_value = "target/tmtechs-bench")]
    pub out: PathBuf,
}

pub fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let (w, h) = s
        .split_once(['x', 'X'])
        .ok_or_else(|| format!("`{s}` is not WIDTHxHEIGHT"))?;
    let parse = |v: &str| {
        v.parse::<u32>()
            .ok()
            .filter(|v| (1..=16384).contains(v))
            .ok_or_else(|| format!("`{s}`: each side must be a whole number in [1, 16384]"))
    };
    Ok((parse(w)?, parse(h)?))
}
