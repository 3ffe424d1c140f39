//! `tmtechs check-textures`: which normal and height conventions a texture set's files show.

use anyhow::{anyhow, bail, Result};
use clap::Args;
use std::path::PathBuf;

#[derive(Args)]
pub struct CheckTexturesArgs {
    /// Image files or folders of a texture set (maps sorted by name: *normal*, *_nh*,
    /// *normheight*; *height*, *depth*, *disp*, *bump*, *elevation*).
    #[arg(required_unless_present_any = ["normal", "packed"])]
    pub files: Vec<PathBuf>,
    /// A normal map to check against --height, whatever its file is called.
    #[arg(long, requires = "height")]
    pub normal: Option<PathBuf>,
    /// The grey map (height or depth) to check --normal against.
    #[arg(long, requires = "normal")]
    pub height: Option<PathBuf>,
    /// A normal map with the height in its alpha channel, whatever its file is called.
    #[arg(long)]
    pub packed: Option<PathBuf>,
    /// The normal maps' declared green convention, to check (gl or dx).
    #[arg(long, value_parser = ["gl", "dx"])]
    pub normal_y: Option<String>,
    /// The grey maps' declared kind, to check (height or depth).
    #[arg(long, value_parser = ["height", "depth"])]
    pub height_kind: Option<String>,
}

/// One line per normal/grey pair: the correlations and what they show; then a `skipped` line for
/// each file looked at and not checked, with why; with a declaration, a `warning:` line for each
/// pair that disagrees and a failure if any does.
pub fn check_textures(args: &CheckTexturesArgs) -> Result<()> {
    use crate::formats::check_textures::{check_files, NamedMaps};
    use crate::model::material::{HeightKind, NormalY};
    let named = NamedMaps {
        pair: args.normal.clone().zip(args.height.clone()),
        packed: args.packed.clone(),
    };
    let report = check_files(&args.files, &named).map_err(|e| anyhow!(e))?;
    let checks = &report.checks;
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
    for c in checks {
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
    for (file, why) in &report.skipped {
        println!("skipped {}: {why}", file.display());
    }
    if disagree > 0 {
        bail!(
            "{disagree} of {} pairs disagree with the declared conventions",
            checks.len()
        );
    }
    Ok(())
}
