//! Textures on the GPU, shared: one image per distinct [`TextureKey`], whichever materials read it,
//! kept by the renderer across content rebuilds so that switching a technique back and forth in the
//! viewer loads only the maps it did not have.
//!
//! The cache hands out `Arc`s; a texture lives while a material binds it or the cache holds it, and
//! [`TextureCache::prune`] lets go of those no material binds any more.

use super::{LoadStats, RenderError};
use crate::formats::convention::Probe;
use crate::formats::image::{dimensions, is_block_path, MapKind};
use crate::formats::texture_set::{load_keys_counted, TextureKey};
use crate::model::block::BlockCodec;
use crate::model::maps::MapRole;
use crate::model::texture::{TexelFormat, TextureData};
use crate::vk::image::require_features;
use crate::vk::{Commands, Device, Image, ImageDesc, VkResult};
use ash::vk;
use std::collections::HashMap;
use std::sync::Arc;
use std::time::Instant;

/// One uploaded texture and what it was made from.
pub struct GpuTexture {
    pub image: Image,
    pub key: TextureKey,
    /// For a normal or height map from a file: its small convention probe, kept so that a
    /// material's normal and height maps can be checked against each other whichever was loaded
    /// first (`formats::convention`).
    pub probe: Option<Probe>,
}

impl GpuTexture {
    /// Its format's name, e.g. `R8G8B8A8_SRGB`.
    pub fn format_name(&self) -> String {
        format!("{:?}", self.image.desc.format)
    }
}

/// Uploads a CPU texture. Colour-like maps get a mip chain; the height map gets exactly one level
/// (the surface of docs/architecture.md, section 5, reads it at mip 0, and the searches'
/// implicit-LOD samples then agree); a height-bounds hierarchy brings its own levels.
pub fn upload_texture(
    device: &Arc<Device>,
    commands: &mut Commands,
    texture: &TextureData,
) -> VkResult<Image> {
    /// Where the image's levels come from.
    #[derive(PartialEq)]
    enum Levels {
        One,
        /// Blitted from level 0 on the GPU.
        Blitted,
        /// A full chain computed on the CPU, uploaded as it is.
        Uploaded,
    }
    // Format, levels, and whether it is sampled bilinearly: every map is, the 16-bit height and
    // cone maps too (the oracle's field is their bilinear interpolation); the max-height
    // hierarchy and its packed bounds are read with texelFetch only.
    let (format, levels, filtered) = match texture.format {
        TexelFormat::Rgba8Srgb => (vk::Format::R8G8B8A8_SRGB, Levels::Blitted, true),
        TexelFormat::Rgba8Unorm => (vk::Format::R8G8B8A8_UNORM, Levels::Blitted, true),
        TexelFormat::R8Unorm => (vk::Format::R8_UNORM, Levels::Blitted, true),
        TexelFormat::R16Unorm => (vk::Format::R16_UNORM, Levels::One, true),
        // A cone map is read bilinearly at mip 0, as the height it carries (cone.glsl).
        TexelFormat::Rg16Unorm => (vk::Format::R16G16_UNORM, Levels::One, true),
        // The averaged height mips.
        TexelFormat::R16UnormChain { .. } => (vk::Format::R16_UNORM, Levels::Uploaded, true),
        TexelFormat::Rgba16UnormChain { .. } => {
            (vk::Format::R16G16B16A16_UNORM, Levels::Uploaded, false)
        }
        // The packed bounds, integers read with texelFetch.
        TexelFormat::Rgba32UintChain { .. } => {
            (vk::Format::R32G32B32A32_UINT, Levels::Uploaded, false)
        }
        // A block-compressed file's chain, as the file holds it.
        TexelFormat::Block { codec, srgb, .. } => {
            require_block_compression(device, codec, &texture.label)?;
            (block_format(codec, srgb), Levels::Uploaded, true)
        }
    };
    let sampled = vk::FormatFeatureFlags::SAMPLED_IMAGE;
    let (needed, purpose) = if filtered {
        (
            sampled | vk::FormatFeatureFlags::SAMPLED_IMAGE_FILTER_LINEAR,
            "a bilinearly sampled texture",
        )
    } else {
        (sampled, "a sampled texture")
    };
    require_features(device, format, needed, &texture.label, purpose)?;
    let mut desc = ImageDesc::texture(
        texture.width,
        texture.height,
        format,
        levels != Levels::One,
        &texture.label,
    );
    if levels == Levels::Uploaded {
        desc.mip_levels = texture.format.levels();
    }
    let image = Image::new(device, &desc)?;
    if levels == Levels::Uploaded {
        let level_bytes = |w, h| texture.format.level_bytes(w, h) as u64;
        image.upload_levels(commands, &texture.data, level_bytes)?;
    } else {
        image.upload(commands, &texture.data)?;
    }
    Ok(image)
}

/// The Vulkan format of a block codec (the one a KTX2 file names); sRGB for a colour map (BC4 and
/// BC5 have no sRGB form).
pub fn block_format(codec: BlockCodec, srgb: bool) -> vk::Format {
    let format = crate::formats::block::ktx2::format_of(codec, srgb);
    vk::Format::from_raw(format.value() as i32)
}

/// An error naming the texture and its codec where the device cannot sample BC formats: tmtechs
/// does not decode them on the CPU for the GPU, so that what is measured is what the file holds.
fn require_block_compression(device: &Device, codec: BlockCodec, label: &str) -> VkResult<()> {
    if device.features.texture_compression_bc {
        return Ok(());
    }
    Err(crate::vk::VkError::Unsupported(format!(
        "texture {label} is {} block-compressed, but `{}` does not support \
         textureCompressionBC; use an uncompressed copy of it",
        codec.name(),
        device.physical.name
    )))
}

/// The device memory a texture of `key` will take, estimated from the file headers or the
/// generated size before anything is decoded: texel bytes of its upload format, times 4/3 for a
/// mip chain. `None` where a header cannot be read (loading then reports why).
pub fn estimate_bytes(key: &TextureKey) -> Option<u64> {
    let (size, texel, mips) = match key {
        // A block-compressed file uploads its blocks: about its size.
        TextureKey::File { path, .. } if is_block_path(path) => {
            return std::fs::metadata(path).ok().map(|m| m.len());
        }
        TextureKey::File { path, kind } => (
            dimensions(path)?,
            match kind {
                MapKind::Height | MapKind::Depth => 2,
                MapKind::Linear => 1,
                MapKind::Colour | MapKind::Normal | MapKind::Data => 4,
            },
            !matches!(kind, MapKind::Height | MapKind::Depth),
        ),
        TextureKey::MaskedColour { colour, mask } => {
            (dimensions(colour.as_ref().unwrap_or(mask))?, 4, true)
        }
        TextureKey::PackedHeight { path } => (dimensions(path)?, 2, false),
        // The height and a 16-bit ratio per height texel (R16G16), one level.
        TextureKey::ConeMap { height } => {
            let side = height_side(height)?;
            ((side, side), 4, false)
        }
        // The averaged chain of a height map: its size, 16-bit, with mips.
        TextureKey::HeightMips { height } => {
            let side = height_side(height)?;
            ((side, side), 2, true)
        }
        // The max-height mips of a height map padded to powers of two, four 16-bit channels
        // (level 0: each cell's corners).
        TextureKey::HeightBounds { height } => {
            let padded = height_side(height)?.next_power_of_two();
            ((padded, padded), 8, true)
        }
        // The packed bounds: a byte per padded cell, a third more for the levels above.
        TextureKey::PackedBounds { height } => {
            let padded = height_side(height)?.next_power_of_two();
            ((padded, padded), 1, true)
        }
        // Block-compressed: a quarter of the texels' RGBA8 or R16, half of R8 (BC4 of a grey map).
        TextureKey::Compressed { source } => {
            let bytes = estimate_bytes(source)?;
            return Some(match source.kind() {
                Some(MapKind::Linear) => bytes / 2,
                _ => bytes / 4,
            });
        }
        TextureKey::Generated { size, role, .. } => {
            let texel = match role {
                MapRole::Height | MapRole::HeightMips => 2,
                MapRole::PackedBounds => 1,
                MapRole::HeightBounds => 8,
                MapRole::Specular | MapRole::Ao => 1,
                MapRole::Colour | MapRole::Normal | MapRole::MetalRoughness | MapRole::Emissive => {
                    4
                }
            };
            ((*size, *size), texel, *role != MapRole::Height)
        }
    };
    let bytes = u64::from(size.0) * u64::from(size.1) * texel;
    Some(if mips { bytes / 3 * 4 } else { bytes })
}

/// The side of a square of as many texels as the 16-bit height map `height` (estimated): the size
/// the maps derived from it are estimated at.
fn height_side(height: &TextureKey) -> Option<u32> {
    let texels = estimate_bytes(height)? / 2;
    Some((texels as f64).sqrt().ceil() as u32)
}

/// Fails before any decoding when the textures `missing` (indices into `keys`) cannot fit the
/// device's largest device-local heap on their own: an error naming the total, the heap and the
/// largest of them, instead of an allocation failure midway (or a host out of memory while
/// decoding maps that could never be uploaded).
fn check_fits(
    device: &Device,
    missing: &[usize],
    keys: &[TextureKey],
    users: &[String],
) -> Result<(), RenderError> {
    let heap = device.physical.device_local_bytes;
    let estimates: Vec<(usize, u64)> = missing
        .iter()
        .map(|&i| (i, estimate_bytes(&keys[i]).unwrap_or(0)))
        .collect();
    let total: u64 = estimates.iter().map(|(_, b)| b).sum();
    if heap == 0 || total <= heap {
        return Ok(());
    }
    let (largest, bytes) = estimates
        .iter()
        .max_by_key(|(_, b)| *b)
        .copied()
        .unwrap_or((0, 0));
    let mib = |b: u64| b as f64 / (1024.0 * 1024.0);
    Err(RenderError::Scene(format!(
        "out of device memory: the scene's {} textures need about {:.0} MiB, but the largest \
         device-local heap of `{}` holds {:.0} MiB (the largest texture: {}, {}, {:.0} MiB); use \
         smaller maps or fewer of them",
        estimates.len(),
        mib(total),
        device.physical.name,
        mib(heap),
        users[largest],
        keys[largest].describe(),
        mib(bytes)
    )))
}

/// Whether a texture of `key` gets a convention probe, a normal map's (`true`) or a height map's
/// (`false`): the ones made from a file, block-compressed or not.
fn probed(key: &TextureKey) -> Option<bool> {
    match key {
        TextureKey::File {
            kind: MapKind::Normal,
            ..
        } => Some(true),
        TextureKey::File {
            kind: MapKind::Height | MapKind::Depth,
            ..
        }
        | TextureKey::PackedHeight { .. } => Some(false),
        TextureKey::Compressed { source } => probed(source),
        _ => None,
    }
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
        check_fits(device, &missing, keys, users)?;
        let max_size = device.physical.limits.max_image_dimension2_d;
        let start = Instant::now();
        let (loaded, cones) = load_keys_counted(&wanted, max_size);
        stats.decode_seconds += start.elapsed().as_secs_f64() - cones.seconds;
        stats.cone_seconds += cones.seconds;
        stats.cones_built += cones.built;
        stats.cones_cached += cones.cached;
        let start = Instant::now();
        for (i, data) in missing.into_iter().zip(loaded) {
            let data = data.map_err(|e| RenderError::Scene(format!("{}: {e}", users[i])))?;
            let image = upload_texture(device, commands, &data)?;
            let probe = match probed(&keys[i]) {
                Some(normal) => Probe::of(&data, normal),
                None => None,
            };
            let texture = GpuTexture {
                image,
                key: keys[i].clone(),
                probe,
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
