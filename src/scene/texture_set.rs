//! Loading a material's texture set from its `TextureSource`: the project's generated sets, or image
//! files with the conventions the material states (DESIGN section 5, `../shared/textures/README.md`).
//!
//! Every set the renderer gets has a colour, a normal and a height map; a map a file set lacks is a
//! neutral 1x1 stand-in (white, flat, height 1 = the polygon), so a missing map changes nothing
//! rather than needing a special case in the plan or the shaders. Specular and AO stay optional,
//! because their absence selects a cheaper permutation.
//!
//! Also here: [`shared_textures_dir`], the one place that finds the real texture sets beside the
//! repository, for tests and scenes that use them.

use super::material::{HeightKind, TextureFiles, TextureSource};
use super::texgen::{self, TextureSet};
use super::texture::{load_height_from_alpha, load_map, MapKind, TextureData};
use std::path::{Path, PathBuf};

/// The CPU maps of `source`. `max_size` is the device's largest image side.
pub fn load(source: &TextureSource, max_size: u32) -> Result<TextureSet, String> {
    match source {
        TextureSource::Generated { name, size } => {
            if *size == 0 || *size > max_size {
                return Err(format!(
                    "texture_size {size} of generated set `{name}` is outside [1, {max_size}] (this device's limit)"
                ));
            }
            texgen::by_name(name, *size).ok_or_else(|| {
                format!(
                    "unknown generated texture set `{name}` (have: {})",
                    texgen::NAMES.join(", ")
                )
            })
        }
        TextureSource::Files(files) => load_files(files, max_size),
    }
}

/// A neutral colour map: white, so the base colour and lighting show as they are.
pub fn neutral_colour() -> TextureData {
    TextureData::solid_rgba8([255, 255, 255, 255], true, "neutral colour")
}

/// A neutral normal map: (0, 0, 1) in either green convention.
pub fn neutral_normal() -> TextureData {
    TextureData::solid_rgba8([128, 128, 255, 255], false, "neutral normal")
}

/// A neutral height map: 1 everywhere, the surface at the polygon (no depth at any height scale).
pub fn neutral_height() -> TextureData {
    TextureData::from_heights(1, 1, &[1.0], "neutral height")
}

fn load_files(files: &TextureFiles, max_size: u32) -> Result<TextureSet, String> {
    files.check().map_err(|e| e.to_string())?;
    // TextureError's message names the file; the map's role is added in front.
    let map = |role: &str, path: &Option<PathBuf>, kind: MapKind| {
        path.as_deref()
            .map(|p| load_map(p, kind, max_size).map_err(|e| format!("{role} map: {e}")))
            .transpose()
    };
    let height = match files.height_kind {
        HeightKind::Height => map("height", &files.height, MapKind::Height)?,
        HeightKind::Depth => map("height", &files.height, MapKind::Depth)?,
        HeightKind::NormalAlpha => {
            let normal = files
                .normal
                .as_deref()
                .expect("checked: normal-alpha has a normal");
            let height = load_height_from_alpha(normal, max_size)
                .map_err(|e| format!("height (normal map alpha): {e}"))?;
            Some(height)
        }
    };
    Ok(TextureSet {
        name: set_name(files),
        colour: map("colour", &files.colour, MapKind::Colour)?.unwrap_or_else(neutral_colour),
        normal: map("normal", &files.normal, MapKind::Normal)?.unwrap_or_else(neutral_normal),
        height: height.unwrap_or_else(neutral_height),
        ao: map("ao", &files.ao, MapKind::Linear)?,
        specular: map("specular", &files.specular, MapKind::Linear)?,
    })
}

/// A short name for messages: the folder of the first map, e.g. `godot-bricks`.
fn set_name(files: &TextureFiles) -> String {
    files
        .maps()
        .into_iter()
        .find_map(|(_, path)| path)
        .and_then(|p| p.parent())
        .and_then(|p| p.file_name())
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "files".into())
}

/// The environment variable that names the `shared` folder explicitly (it holds `textures/`).
pub const SHARED_DIR_VAR: &str = "TMTECHS_SHARED_DIR";

/// The real texture sets, `shared/textures`, which live beside the repository, never in it.
///
/// Looks, in order: in `$TMTECHS_SHARED_DIR/textures`; then for `shared/textures` in the crate's
/// source folder (fixed at compile time) and each of its parents; then the same from the current
/// folder and from the executable's folder. So it works in a checkout with `shared/` beside it (as
/// CI clones it), with `shared/` inside it, and for an installed binary run from such a folder. A
/// folder counts only if it has the README that documents the sets.
pub fn shared_textures_dir() -> Result<PathBuf, String> {
    if let Some(dir) = std::env::var_os(SHARED_DIR_VAR) {
        let textures = PathBuf::from(&dir).join("textures");
        return if is_shared_textures(&textures) {
            Ok(textures)
        } else {
            Err(format!(
                "{SHARED_DIR_VAR}={} has no textures/README.md",
                Path::new(&dir).display()
            ))
        };
    }
    let mut starts = vec![PathBuf::from(env!("CARGO_MANIFEST_DIR"))];
    starts.extend(std::env::current_dir().ok());
    starts.extend(
        std::env::current_exe()
            .ok()
            .and_then(|e| e.parent().map(Path::to_path_buf)),
    );
    starts.dedup();
    for start in &starts {
        // A few levels up: the repository root from target/debug/deps is four.
        for dir in start.ancestors().take(6) {
            let textures = dir.join("shared").join("textures");
            if is_shared_textures(&textures) {
                return Ok(textures);
            }
        }
    }
    let looked: Vec<String> = starts.iter().map(|s| s.display().to_string()).collect();
    Err(format!(
        "the shared texture sets (shared/textures/README.md) were not found beside or above {}; \
         put the `shared` folder beside the repository or set {SHARED_DIR_VAR}",
        looked.join(", ")
    ))
}

fn is_shared_textures(dir: &Path) -> bool {
    dir.join("README.md").is_file()
}

#[cfg(test)]
#[path = "texture_set_tests.rs"]
mod tests;
