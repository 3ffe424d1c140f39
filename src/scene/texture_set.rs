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
use std::path::PathBuf;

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

/// The real texture sets, `shared/textures`, which live beside the repository, never in it (found
/// by `shared_data::shared_dir`).
pub fn shared_textures_dir() -> Result<PathBuf, String> {
    Ok(super::shared_data::shared_dir()?.join("textures"))
}

#[cfg(test)]
#[path = "texture_set_tests.rs"]
mod tests;
