//! Encodes a decoded map into BC blocks with Intel's ISPC texture compressor (`intel_tex_2`), its
//! mip chain made on the CPU (each level a 2x2 box of the one above, colour in linear light,
//! `surface::reduce`), every level padded to whole blocks by repeating its last row and column.

use super::BlockImage;
use crate::model::block::{full_chain_levels, BlockCodec};
use crate::model::texture::{TexelFormat, TextureData};
use crate::surface::reduce::reduced;
use intel_tex_2::{bc1, bc3, bc4, bc5, bc7, RSurface, RgSurface, RgbaSurface};

/// `map` encoded as `codec`, with a full chain when `mips` (else level 0 only). The map must be
/// one of the decoders' formats: RGBA8 for BC1, BC3, BC5 (red, green) and BC7, R8 or R16 for BC4.
pub fn encode(map: &TextureData, codec: BlockCodec, mips: bool) -> Result<BlockImage, String> {
    let levels = if mips {
        full_chain_levels(map.width, map.height)
    } else {
        1
    };
    let mut data = Vec::with_capacity(codec.chain_bytes(map.width, map.height, levels));
    let mut level = map.clone();
    for k in 0..levels {
        if k > 0 {
            let (w, h) = ((map.width >> k).max(1), (map.height >> k).max(1));
            level = reduced(&level, 2)
                .map(|r| cropped(&r, w, h))
                .ok_or_else(|| format!("{}: no mip chain for its format", map.label))?;
        }
        data.extend(encode_level(&level, codec)?);
    }
    Ok(BlockImage {
        width: map.width,
        height: map.height,
        codec,
        levels,
        data,
    })
}

/// One level's blocks.
fn encode_level(map: &TextureData, codec: BlockCodec) -> Result<Vec<u8>, String> {
    let channels = match codec {
        BlockCodec::Bc4 => 1,
        BlockCodec::Bc5 => 2,
        _ => 4,
    };
    let texels = channel_bytes(map, channels)?;
    let (w, h) = (
        map.width.next_multiple_of(4),
        map.height.next_multiple_of(4),
    );
    let padded = padded(&texels, map.width, map.height, channels);
    let stride = w * channels as u32;
    let blocks = match codec {
        BlockCodec::Bc4 => bc4::compress_blocks(&RSurface {
            data: &padded,
            width: w,
            height: h,
            stride,
        }),
        BlockCodec::Bc5 => bc5::compress_blocks(&RgSurface {
            data: &padded,
            width: w,
            height: h,
            stride,
        }),
        _ => {
            let surface = RgbaSurface {
                data: &padded,
                width: w,
                height: h,
                stride,
            };
            match codec {
                BlockCodec::Bc1 => bc1::compress_blocks(&surface),
                BlockCodec::Bc3 => bc3::compress_blocks(&surface),
                _ if padded.chunks_exact(4).all(|t| t[3] == 255) => {
                    bc7::compress_blocks(&bc7::opaque_fast_settings(), &surface)
                }
                _ => bc7::compress_blocks(&bc7::alpha_fast_settings(), &surface),
            }
        }
    };
    debug_assert_eq!(blocks.len(), codec.level_bytes(map.width, map.height));
    Ok(blocks)
}

/// The map's texels as `channels` bytes each: RGBA8's first `channels`, R8 as it is, R16 rounded
/// to 8 bits (BC4's endpoints are 8-bit).
fn channel_bytes(map: &TextureData, channels: usize) -> Result<Vec<u8>, String> {
    match (map.format, channels) {
        (TexelFormat::Rgba8Srgb | TexelFormat::Rgba8Unorm, 4) => Ok(map.data.clone()),
        (TexelFormat::Rgba8Srgb | TexelFormat::Rgba8Unorm, n) => Ok(map
            .data
            .chunks_exact(4)
            .flat_map(|t| t[..n].to_vec())
            .collect()),
        (TexelFormat::R8Unorm, 1) => Ok(map.data.clone()),
        (TexelFormat::R16Unorm, 1) => Ok(map
            .heights_u16()
            .unwrap_or_default()
            .into_iter()
            .map(|t| ((u32::from(t) + 128) / 257) as u8)
            .collect()),
        (format, _) => Err(format!(
            "{}: a {format:?} map cannot be encoded with {channels} channels",
            map.label
        )),
    }
}

/// `texels` (`width` x `height`, `channels` bytes each) padded to multiples of 4 a side by
/// repeating the last column and row.
fn padded(texels: &[u8], width: u32, height: u32, channels: usize) -> Vec<u8> {
    let (w, h) = (width as usize, height as usize);
    let (pw, ph) = (w.next_multiple_of(4), h.next_multiple_of(4));
    let mut out = Vec::with_capacity(pw * ph * channels);
    for j in 0..ph {
        let row = &texels[j.min(h - 1) * w * channels..][..w * channels];
        out.extend_from_slice(row);
        let last = &row[(w - 1) * channels..];
        for _ in w..pw {
            out.extend_from_slice(last);
        }
    }
    out
}

/// The top-left `width` x `height` texels of `map` (a reduction of an odd side holds one more).
fn cropped(map: &TextureData, width: u32, height: u32) -> TextureData {
    if (map.width, map.height) == (width, height) {
        return map.clone();
    }
    let texel = map.format.level_bytes(1, 1);
    let row = map.width as usize * texel;
    let data = (0..height as usize)
        .flat_map(|j| map.data[j * row..][..width as usize * texel].to_vec())
        .collect();
    TextureData {
        width,
        height,
        data,
        ..map.clone()
    }
}
