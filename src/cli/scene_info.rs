//! `tmtechs scene-info`: a scene's plan as the device builds it.

use super::check_validation;
use super::scene_args::base_scene;
use super::scene_args::load_scene;
use super::Global;
use crate::render::headless::Headless;
use crate::render::info::SceneInfo;
use anyhow::Result;
use clap::Args;
use std::path::PathBuf;
use std::time::Instant;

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

pub fn scene_info(global: &Global, args: SceneInfoArgs) -> Result<()> {
    let start = Instant::now();
    let base = base_scene(Some(&args.file), None)?;
    let load_seconds = start.elapsed().as_secs_f64();
    let scene = load_scene(base, args.technique.as_deref(), &args.sets)?;
    let device = crate::gpu::open(global.validate, global.device.as_deref())?;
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
