//! `tmtechs stability`: the extreme cases, each judged (docs/stability.md).

use super::parse_size;
use super::Global;
use anyhow::{anyhow, bail, Result};
use clap::Args;
use std::path::PathBuf;
use std::time::Instant;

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

/// Validation is always on: a validation message fails its case.
pub fn stability(global: &Global, args: StabilityArgs) -> Result<()> {
    let start = Instant::now();
    let device = crate::gpu::open(true, global.device.as_deref())?;
    let (w, h) = args.size;
    let results = crate::bench::stability::run(&device, args.quick, w, h, &args.out)
        .map_err(|e| anyhow!(e))?;
    println!(
        "{} (wrote {}/stability.json, stability.md in {:.1} s)",
        crate::bench::stability::summary(&results),
        args.out.display(),
        start.elapsed().as_secs_f64()
    );
    if results.iter().any(crate::bench::stability::fails) {
        bail!("some stability cases fail (see stability.md)");
    }
    Ok(())
}
