//! Textures on the GPU, shared: one image per distinct [`TextureKey`], whichever materials read it,
//! kept by the renderer across content rebuilds so that switching a technique back and forth in the
//! viewer loads only the maps it did not have.
//!
//! The cache hands out `Arc`s; a texture lives while a material binds it or the cache holds it, and
//! [`TextureCache::prune`] lets go of those no material binds any more.

use super::{LoadStats, RenderError};
use crate::scene::texture::{TexelFormat, TextureData};
use crate::scene::texture_set::{load_keys, TextureKey};
use crate::vk::{Commands, Device, Image, ImageDesc, VkResult};
use ash::vk;
use std::collections::HashMap;
use std::sync::Arc;
use std::time::Instant;

/// One uploaded texture and what it was made from.
pub struct GpuTexture {
    pub image: Image,
    pub key: TextureKey,
}

impl GpuTexture {
    /// Its format's name, e.g. `R8G8B8A8_SRGB`.
    pub fn format_name(&self) -> String {
        format!("{:?}", self.image.desc.format)
    }
}

/// Uploads a CPU texture. Colour-like maps get a mip chain; the height map gets exactly one level
/// (DESIGN section 5 reads it at mip 0, and the searches' implicit-LOD samples then agree); a
/// height-bounds hierarchy brings its own levels.
pub fn upload_texture(
    device: &Arc<Device>,
    commands: &mut Commands,
    texture: &TextureData,
) -> VkResult<Image> {
    let (format, mips) = match texture.format {
        TexelFormat::Rgba8Srgb => (vk::Format::R8G8B8A8_SRGB, true),
        TexelFormat::Rgba8Unorm => (vk::Format::R8G8B8A8_UNORM, true),
        TexelFormat::R16Unorm => (vk::Format::R16_UNORM, false),
        TexelFormat::R16UnormChain { .. } => {
            // A full chain computed on the CPU (the max-height hierarchy): uploaded, not blitted.
            let desc = ImageDesc::texture(
                texture.width,
                texture.height,
                vk::Format::R16_UNORM,
                true,
                &texture.label,
            );
            let image = Image::new(device, &desc)?;
            image.upload_levels(commands, &texture.data, 2)?;
            return Ok(image);
        }
    };
    let image = Image::new(
        device,
        &ImageDesc::texture(texture.width, texture.height, format, mips, &texture.label),
    )?;
    image.upload(commands, &texture.data)?;
    Ok(image)
}

/// Every texture uploaded so far, by key.
#[derive(Default)]
pub struct TextureCache {
    entries: HashMap<TextureKey, Arc<GpuTexture>>,
}

impl TextureCache {
    /// The texture of each key (the keys distinct), loading (in parallel) and uploading those the
    /// cache lacks. `users[i]` names who reads `keys[i]` (e.g. "material `bricks`: normal map"),
    /// for the error message.
    pub fn get(
        &mut self,
        device: &Arc<Device>,
        commands: &mut Commands,
        keys: &[TextureKey],
        users: &[String],
        stats: &mut LoadStats,
    ) -> Result<Vec<Arc<GpuTexture>>, RenderError> {
        let missing: Vec<usize> = (0..keys.len())
            .filter(|&i| !self.entries.contains_key(&keys[i]))
            .collect();
        let wanted: Vec<TextureKey> = missing.iter().map(|&i| keys[i].clone()).collect();
        let max_size = device.physical.limits.max_image_dimension2_d;
        let start = Instant::now();
        let loaded = load_keys(&wanted, max_size);
        stats.decode_seconds += start.elapsed().as_secs_f64();
        let start = Instant::now();
        for (i, data) in missing.into_iter().zip(loaded) {
            let data = data.map_err(|e| RenderError::Scene(format!("{}: {e}", users[i])))?;
            let image = upload_texture(device, commands, &data)?;
            let texture = GpuTexture {
                image,
                key: keys[i].clone(),
            };
            self.entries.insert(keys[i].clone(), Arc::new(texture));
        }
        stats.upload_seconds += start.elapsed().as_secs_f64();
        Ok(keys.iter().map(|k| self.entries[k].clone()).collect())
    }

    /// Drops the textures only the cache still holds.
    pub fn prune(&mut self) {
        self.entries.retain(|_, t| Arc::strong_count(t) > 1);
    }

    /// How many textures the cache holds.
    pub fn len(&self) -> usize {
        self.entries.len()
    }

    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }
}
