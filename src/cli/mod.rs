//! The command line's grammar and its commands, one file each with its arguments: every command,
//! argument and default is parsed by clap from these types, and `run` dispatches to the command.
//! Tests parse the commands the documentation shows with the same grammar (`tests/docs.rs`).

mod bench;
mod check_textures;
mod compress;
mod list;
mod render;
mod scene_args;
mod scene_info;
mod stability;
mod tune;
mod view;

pub use bench::BenchArgs;
pub use check_textures::CheckTexturesArgs;
pub use compress::CompressArgs;
pub use list::ListWhat;
pub use render::RenderArgs;
pub use scene_args::SceneArgs;
pub use scene_info::SceneInfoArgs;
pub use stability::StabilityArgs;
pub use tune::TuneArgs;
pub use view::{parse_script_step, ViewArgs};

use crate::vk::debug::MessageCounts;
use anyhow::{bail, Result};
use clap::{Args, Parser, Subcommand};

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
    /// The tuning file `auto` materials read and `tune` writes (docs/tuning.md).
    #[arg(
        long,
        global = true,
        value_name = "FILE",
        default_value = "target/tmtechs-tune/tuning.json"
    )]
    pub tuning: std::path::PathBuf,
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
    /// Measure every candidate technique and setting per band of view angle on each height-mapped
    /// material, keep it in the tuning file, and show what each error budget chooses (`auto`).
    Tune(TuneArgs),
    /// Block-compress every map of a scene (or a generated set) by role into the cache that
    /// `texture_compression=bc` reads, and print each map's GPU memory before and after
    /// (docs/textures.md).
    Compress(CompressArgs),
    /// List techniques, presets or the scene files in scenes/.
    List {
        #[arg(value_enum)]
        what: ListWhat,
    },
    /// List the Vulkan devices with driver and API version.
    Devices,
}

/// Runs the parsed command.
pub fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::List { what } => list::list(what),
        Command::Devices => list::devices(),
        Command::Render(args) => render::render(&cli.global, args),
        Command::Bench(args) => bench::bench(&cli.global, args),
        Command::View(args) => view::view(&cli.global, args),
        Command::SceneInfo(args) => scene_info::scene_info(&cli.global, args),
        Command::CheckTextures(args) => check_textures::check_textures(&args),
        Command::Stability(args) => stability::stability(&cli.global, args),
        Command::Tune(args) => tune::tune(&cli.global, args),
        Command::Compress(args) => compress::run(&args),
    }
}

/// With validation on, any error or warning fails the command (after its outputs are written).
pub fn check_validation(counts: Option<std::sync::Arc<MessageCounts>>) -> Result<()> {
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
