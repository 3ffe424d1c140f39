//! `tmtechs compress`: block-compresses every map of a scene's materials (or of a generated set)
//! by role into the cache `texture_compression="bc"` reads, optionally writing the files out, and
//! prints what each map takes on the GPU before and after (docs/textures.md).

use super::scene_args::{load_scene_args, SceneArgs};
use crate::formats::block::cache;
use crate::formats::block::compress::{compress, scene_keys, Compressed};
use crate::formats::overrides;
use anyhow::{anyhow, bail, Result};
use clap::Args;
use std::path::PathBuf;
use std::time::Instant;

#[derive(Args)]
pub struct CompressArgs {
    #[command(flatten)]
    pub scene: SceneArgs,
    /// A generated set (bricks, spikes, terraces, noise) instead of a scene's materials.
    #[arg(long, value_name = "SET", conflicts_with_all = ["scene", "preset"])]
    pub textures: Option<String>,
    /// Also write each compressed map into DIR, as STEM-ROLE.ktx2.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Write DDS files (a DX10 header) instead of KTX2 into --out.
    #[arg(long, requires = "out")]
    pub dds: bool,
}

pub fn run(args: &CompressArgs) -> Result<()> {
    let mut scene = load_scene_args(&args.scene)?;
    if let Some(set) = &args.textures {
        overrides::apply(&mut scene, &format!("material.textures={set}"))
            .map_err(|e| anyhow!(e))?;
    }
    let keys = scene_keys(&scene);
    if keys.is_empty() {
        bail!("{}: its materials have no maps to compress", scene.source);
    }
    let start = Instant::now();
    let progress = crate::progress::bar(keys.len(), "block-compressing maps");
    let rows = compress(&keys, 16384, args.out.as_deref(), args.dds, |n| {
        progress.inc(n as u64)
    })
    .map_err(|e| anyhow!(e))?;
    progress.finish_and_clear();
    print_summary(&rows, start.elapsed().as_secs_f64());
    match cache::dir() {
        Some(dir) => println!(
            "cache: {} (texture_compression=\"bc\" reads it)",
            dir.display()
        ),
        None => println!(
            "cache: off ({} is empty): nothing is kept for the next run",
            cache::ENV
        ),
    }
    Ok(())
}

fn print_summary(rows: &[Compressed], seconds: f64) {
    let mib = |b: u64| b as f64 / (1024.0 * 1024.0);
    for r in rows {
        let to = match r.format {
            crate::model::texture::TexelFormat::Block { codec, .. } => codec.name(),
            _ => "?",
        };
        let written = r
            .written
            .as_ref()
            .map_or(String::new(), |p| format!(" -> {}", p.display()));
        println!(
            "{:>5}x{:<5} {:<15} {to}  {:>7.2} -> {:>6.2} MiB  {}{written}",
            r.width,
            r.height,
            r.role.name(),
            mib(r.bytes_before),
            mib(r.bytes_after),
            r.source
        );
    }
    let before: u64 = rows.iter().map(|r| r.bytes_before).sum();
    let after: u64 = rows.iter().map(|r| r.bytes_after).sum();
    println!(
        "{} maps: {:.1} MiB uncompressed -> {:.1} MiB block-compressed ({:.1}x) in {seconds:.1} s",
        rows.len(),
        mib(before),
        mib(after),
        before as f64 / after.max(1) as f64
    );
}
