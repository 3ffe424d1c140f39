//! Loading a material's texture set from its `TextureSource`: the project's generated sets (and, as
//! the scene format grows, files on disk with their conventions).

use super::material::TextureSource;
use super::texgen::{self, TextureSet};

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
    }
}
