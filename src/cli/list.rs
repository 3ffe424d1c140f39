//! `tmtechs list` (techniques, presets, the shipped scenes) and `tmtechs devices`.

use crate::formats::presets;
use crate::formats::xml;
use crate::permutation::Technique;
use crate::vk::device;
use crate::vk::Instance;
use crate::vk::InstanceDesc;
use anyhow::{bail, Context, Result};
use std::path::Path;
use std::path::PathBuf;

#[derive(Clone, Copy, clap::ValueEnum)]
pub enum ListWhat {
    Techniques,
    Presets,
    Scenes,
}

pub fn list(what: ListWhat) -> Result<()> {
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
pub fn scene_files() -> Result<Vec<(PathBuf, String)>> {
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

pub fn devices() -> Result<()> {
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
