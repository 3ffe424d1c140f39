//! Block-compressed texture files: KTX2 (`ktx2` crate) and DDS (`ddsfile`) containers of BC1, BC3,
//! BC4, BC5 or BC7 with their mip chains, read into a [`TextureData`] whose texels stay compressed
//! (the GPU samples them as they are), and written by `tmtechs compress` (`write`, `encode`).
//!
//! A file is checked before anything is kept: one 2D image (no layers, faces or depth), no
//! supercompression, at most a full chain of levels, each level exactly its whole blocks. The codec
//! must suit the map's role: colour BC1, BC3 or BC7 (sampled as sRGB whatever the file says, as a
//! colour map is today), normals BC5 (x and y; the shader rebuilds z) or BC1, BC3, BC7, heights BC4
//! (level 0 only: the height map has one level), grey maps any codec (their red is read). A height
//! packed in a normal map's alpha is read from BC3 (its alpha is BC4-coded).

pub mod cache;
pub mod compress;
pub mod dds;
pub mod encode;
pub mod ktx2;
pub mod write;

use super::map_kind::{MapKind, TextureError};
use crate::model::block::{decode_bc4_channel, full_chain_levels, BlockCodec};
use crate::model::texture::{Mask, TexelFormat, TextureData};
use std::path::Path;

/// A container's image, checked: `levels` whole-block levels, level 0 first, concatenated.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BlockImage {
    pub width: u32,
    pub height: u32,
    pub codec: BlockCodec,
    pub levels: u32,
    pub data: Vec<u8>,
}

/// Whether `bytes` start like a KTX2 or DDS file.
pub fn is_block_file(bytes: &[u8]) -> bool {
    ktx2::is_ktx2(bytes) || dds::is_dds(bytes)
}

/// Parses a KTX2 or DDS file; the reason a file is refused, without its name.
pub fn parse(bytes: &[u8]) -> Result<BlockImage, String> {
    if ktx2::is_ktx2(bytes) {
        ktx2::parse(bytes)
    } else {
        dds::parse(bytes)
    }
}

/// The size from the header alone; `None` where it cannot be read.
pub fn dimensions(bytes: &[u8]) -> Option<(u32, u32)> {
    if ktx2::is_ktx2(bytes) {
        ktx2::dimensions(bytes)
    } else {
        dds::dimensions(bytes)
    }
}

/// The codec of `format` in a container's table of formats, and whether it is an sRGB one.
fn codec_in<F: PartialEq>(
    table: &[(BlockCodec, bool, F)],
    format: &F,
) -> Option<(BlockCodec, bool)> {
    table.iter().find(|e| e.2 == *format).map(|e| (e.0, e.1))
}

/// The format a codec is written as in a container's table: its first entry of that sRGB-ness,
/// else its first (BC4 and BC5 have no sRGB form).
fn format_in<F: Copy>(table: &[(BlockCodec, bool, F)], codec: BlockCodec, srgb: bool) -> F {
    let entry = table.iter().find(|e| (e.0, e.1) == (codec, srgb));
    let entry = entry.or_else(|| table.iter().find(|e| e.0 == codec));
    entry.expect("every codec has a format").2
}

/// The largest side a container may state: beyond any device's limit, and small enough that a
/// chain's size cannot overflow.
const MAX_SIDE: u32 = 1 << 16;

/// An error for a stated size that is empty or beyond any device, before anything is sized by it.
pub(super) fn check_size(width: u32, height: u32) -> Result<(), String> {
    if width == 0 || height == 0 {
        return Err(format!("the image is empty ({width}x{height})"));
    }
    if width > MAX_SIDE || height > MAX_SIDE {
        return Err(format!(
            "it states {width}x{height} texels, beyond any device ({MAX_SIDE} a side)"
        ));
    }
    Ok(())
}

/// An error for a level count a chain of `width` x `height` cannot have.
pub(super) fn check_levels(width: u32, height: u32, levels: u32) -> Result<(), String> {
    let full = full_chain_levels(width, height);
    if levels == 0 || levels > full {
        return Err(format!(
            "a mip chain of {levels} levels does not fit a {width}x{height} image (1 to {full})"
        ));
    }
    Ok(())
}

/// The checks every container shares, once its fields are read: a size, a level count that fits
/// it, and texel data of exactly the chain's size.
pub(super) fn checked(
    width: u32,
    height: u32,
    codec: BlockCodec,
    levels: u32,
    data: Vec<u8>,
) -> Result<BlockImage, String> {
    check_size(width, height)?;
    check_levels(width, height, levels)?;
    let expected = codec.chain_bytes(width, height, levels);
    if data.len() != expected {
        return Err(format!(
            "it holds {} bytes of texel data, but {levels} levels of {width}x{height} {} take {expected}",
            data.len(),
            codec.name()
        ));
    }
    Ok(BlockImage {
        width,
        height,
        codec,
        levels,
        data,
    })
}

fn block_error(path: &Path, reason: impl Into<String>) -> TextureError {
    TextureError::Block {
        path: path.into(),
        reason: reason.into(),
    }
}

/// Parses a file's bytes with the parsers' panics caught (a file is untrusted input).
fn parse_guarded(path: &Path, bytes: &[u8], max_size: u32) -> Result<BlockImage, TextureError> {
    let image = std::panic::catch_unwind(|| parse(bytes))
        .unwrap_or_else(|_| Err("the container reader failed (corrupt file?)".into()))
        .map_err(|reason| block_error(path, reason))?;
    if image.width > max_size || image.height > max_size {
        return Err(TextureError::TooLarge {
            path: path.into(),
            width: image.width,
            height: image.height,
            max_size,
        });
    }
    Ok(image)
}

/// Loads a block-compressed map for `kind` (see the module's text for what each role accepts).
pub fn load_map(
    path: &Path,
    bytes: &[u8],
    kind: MapKind,
    max_size: u32,
) -> Result<TextureData, TextureError> {
    let mut image = parse_guarded(path, bytes, max_size)?;
    let codec = image.codec;
    let allowed: &[BlockCodec] = match kind {
        MapKind::Colour | MapKind::Data => &[BlockCodec::Bc1, BlockCodec::Bc3, BlockCodec::Bc7],
        MapKind::Normal => &[
            BlockCodec::Bc5,
            BlockCodec::Bc1,
            BlockCodec::Bc3,
            BlockCodec::Bc7,
        ],
        MapKind::Height => &[BlockCodec::Bc4],
        MapKind::Linear => &BlockCodec::ALL,
        MapKind::Depth => {
            return Err(block_error(
                path,
                "a depth map (white = deep) cannot be block-compressed: its inversion into a \
                 height would change the blocks; store it as a height map",
            ))
        }
    };
    if !allowed.contains(&codec) {
        let names: Vec<&str> = allowed.iter().map(|c| c.name()).collect();
        return Err(block_error(
            path,
            format!(
                "it is {}, but a {} map is read from {}",
                codec.name(),
                kind_name(kind),
                names.join(", ")
            ),
        ));
    }
    if kind == MapKind::Height {
        image.levels = 1;
        image
            .data
            .truncate(codec.level_bytes(image.width, image.height));
    }
    Ok(TextureData {
        width: image.width,
        height: image.height,
        format: TexelFormat::Block {
            codec,
            srgb: kind == MapKind::Colour,
            levels: image.levels,
        },
        data: image.data,
        label: path.display().to_string(),
    })
}

/// The height packed in a BC3 normal map's alpha, decoded and rounded to 16 bits (`R16Unorm`):
/// the GPU samples that texture, so the oracle sees the same field.
pub fn load_height_from_alpha(
    path: &Path,
    bytes: &[u8],
    max_size: u32,
) -> Result<TextureData, TextureError> {
    let alpha = decoded_alpha(path, bytes, max_size, "a packed height")?;
    let (w, h, values) = alpha;
    let texels = values
        .into_iter()
        .map(|a| (f64::from(a) * 65535.0).round() as u16);
    Ok(TextureData::from_u16(
        w,
        h,
        texels,
        path.display().to_string(),
    ))
}

/// An alpha mask from a BC3 file's alpha or a BC4 file's red, rounded to 8 bits.
pub fn load_mask(path: &Path, bytes: &[u8], max_size: u32) -> Result<Mask, TextureError> {
    let (width, height, values) = decoded_alpha(path, bytes, max_size, "an alpha mask")?;
    Ok(Mask {
        width,
        height,
        values: values
            .into_iter()
            .map(|a| (a * 255.0).round() as u8)
            .collect(),
    })
}

fn decoded_alpha(
    path: &Path,
    bytes: &[u8],
    max_size: u32,
    what: &str,
) -> Result<(u32, u32, Vec<f32>), TextureError> {
    let image = parse_guarded(path, bytes, max_size)?;
    let values = decode_bc4_channel(image.codec, image.width, image.height, &image.data)
        .ok_or_else(|| {
            block_error(
                path,
                format!(
                    "{what} is read from a BC3 file's alpha or a BC4 file, not from {}",
                    image.codec.name()
                ),
            )
        })?;
    Ok((image.width, image.height, values))
}

/// A map kind's name in messages.
fn kind_name(kind: MapKind) -> &'static str {
    match kind {
        MapKind::Colour => "colour",
        MapKind::Normal => "normal",
        MapKind::Data => "metal-roughness",
        MapKind::Height => "height",
        MapKind::Depth => "depth",
        MapKind::Linear => "grey",
    }
}

#[cfg(test)]
mod tests;
