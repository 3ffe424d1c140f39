//! `tmtechs view`: the interactive viewer, and its script for automation.

use super::parse_size;
use super::scene_args::load_scene_args;
use super::Global;
use super::SceneArgs;
use crate::formats::overrides;
use crate::permutation::Technique;
use crate::viewer::ScriptAction;
use crate::viewer::ViewerOptions;
use anyhow::{anyhow, bail, Result};
use clap::Args;
use std::path::PathBuf;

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

pub fn view(global: &Global, args: ViewArgs) -> Result<()> {
    let mut scene = load_scene_args(&args.scene)?;
    if scene
        .materials
        .iter()
        .any(|m| m.technique == Technique::Auto)
    {
        // The viewer opens its own device; the tuning is found or measured on a headless one.
        let device = crate::gpu::open(global.validate, global.device.as_deref())?;
        super::tune::resolve_auto(global, &device, &mut scene)?;
    }
    for (_, action) in &args.script {
        if let ScriptAction::Set(assignment) = action {
            // Check the keys now, so a typo fails before the window opens.
            overrides::apply(&mut scene.clone(), assignment).map_err(|e| anyhow!("--at: {e}"))?;
        }
    }
    let report = crate::viewer::run(ViewerOptions {
        scene,
        validate: global.validate,
        device: global.device.clone(),
        size: args.size,
        frames: args.frames,
        screenshot: args.screenshot,
        memory_log: args.memory_log,
        script: args.script,
        scene_file: args.scene.scene.clone(),
        tuning: global.tuning.clone(),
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
