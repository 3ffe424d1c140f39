//! The in-memory texture: tightly packed texels in one of the few formats the shaders sample
//! ([`TexelFormat`]), the one type the decoders produce, the surface data is computed from and the
//! renderer uploads.

use crate::model::block::{decode_bc4_channel, BlockCodec};
use std::fmt;

/// The texel formats the renderer uploads.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum TexelFormat {
    /// 8-bit RGBA, sRGB encoded colour (the sampler linearises it).
    Rgba8Srgb,
    /// 8-bit RGBA, linear data (normal maps, a packed height in alpha).
    Rgba8Unorm,
    /// One 8-bit linear channel (AO, specular: grey maps the shaders read `.r` of).
    R8Unorm,
    /// One 16-bit linear channel, little-endian (heights).
    R16Unorm,
    /// One 16-bit linear channel with a full mip chain of `levels` levels, level 0 first, each
    /// `max(1, size >> k)` per axis (the averaged height mips, `surface::height_mips`).
    R16UnormChain { levels: u32 },
    /// Two 16-bit linear channels per texel, little-endian, r first (a cone map: the height and
    /// the cone ratio, `surface::cone`, so that one bilinear read gives both).
    Rg16Unorm,
    /// Four 16-bit linear channels per texel with a full mip chain, laid out as
    /// `R16UnormChain` (the max-height hierarchy, `surface::maxmip`: each level-0 texel holds its
    /// cell's four corner heights, so that one read gives a visit everything it needs).
    Rgba16UnormChain { levels: u32 },
    /// Four 32-bit unsigned channels per texel with a mip chain of `levels` levels, laid out as
    /// `R16UnormChain` (the packed bounds, `surface::packed_maxmip`: each texel a 4 x 4 block of
    /// 8-bit node bounds, a row per channel), read with texelFetch only.
    Rgba32UintChain { levels: u32 },
    /// Block-compressed (`model::block`), `levels` levels of a chain laid out as
    /// `R16UnormChain`'s, each level whole blocks, row of blocks 0 first; `srgb` for a colour map.
    Block {
        codec: BlockCodec,
        srgb: bool,
        levels: u32,
    },
}

impl TexelFormat {
    /// Bytes one level of `width` x `height` texels occupies in [`TextureData::data`].
    pub fn level_bytes(self, width: u32, height: u32) -> usize {
        let texels = texel_count(width, height);
        match self {
            TexelFormat::Rgba8Srgb | TexelFormat::Rgba8Unorm | TexelFormat::Rg16Unorm => 4 * texels,
            TexelFormat::R16Unorm | TexelFormat::R16UnormChain { .. } => 2 * texels,
            TexelFormat::R8Unorm => texels,
            TexelFormat::Rgba16UnormChain { .. } => 8 * texels,
            TexelFormat::Rgba32UintChain { .. } => 16 * texels,
            TexelFormat::Block { codec, .. } => codec.level_bytes(width, height),
        }
    }

    /// The levels the data holds (1 for a format without a chain).
    pub fn levels(self) -> u32 {
        match self {
            TexelFormat::R16UnormChain { levels }
            | TexelFormat::Rgba16UnormChain { levels }
            | TexelFormat::Rgba32UintChain { levels }
            | TexelFormat::Block { levels, .. } => levels,
            _ => 1,
        }
    }
}

/// A decoded texture: tightly packed texels, row 0 (v = 0, the top of the image) first.
#[derive(Clone, PartialEq, Eq)]
pub struct TextureData {
    /// Texels per row.
    pub width: u32,
    /// Rows.
    pub height: u32,
    pub format: TexelFormat,
    /// `format.level_bytes(width, height)` bytes per level, the levels one after another;
    /// `R16Unorm` texels are little-endian `u16`.
    pub data: Vec<u8>,
    /// Where the texture came from (a file path or a generator's name), for messages and debug names.
    pub label: String,
}

// Hand-written so that a failing `assert_eq!` or a `{:?}` does not print megabytes of texels.
impl fmt::Debug for TextureData {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("TextureData")
            .field("width", &self.width)
            .field("height", &self.height)
            .field("format", &self.format)
            .field("bytes", &self.data.len())
            .field("label", &self.label)
            .finish()
    }
}

impl TextureData {
    /// An RGBA8 texture from tightly packed texels.
    ///
    /// # Panics
    /// If `data.len() != width * height * 4` (a programming error, not a property of a file).
    pub fn rgba8(
        width: u32,
        height: u32,
        data: Vec<u8>,
        srgb: bool,
        label: impl Into<String>,
    ) -> Self {
        assert_eq!(
            data.len(),
            texel_count(width, height) * 4,
            "RGBA8 data size"
        );
        let format = if srgb {
            TexelFormat::Rgba8Srgb
        } else {
            TexelFormat::Rgba8Unorm
        };
        TextureData {
            width,
            height,
            format,
            data,
            label: label.into(),
        }
    }

    /// A 1x1 RGBA8 texture: the stand-in for a map a material does not have.
    pub fn solid_rgba8(rgba: [u8; 4], srgb: bool, label: impl Into<String>) -> Self {
        Self::rgba8(1, 1, rgba.to_vec(), srgb, label)
    }

    /// An `R8Unorm` grey texture (AO, specular) from one byte per texel.
    ///
    /// # Panics
    /// If `data.len() != width * height` (a programming error, not a property of a file).
    pub fn grey8(width: u32, height: u32, data: Vec<u8>, label: impl Into<String>) -> Self {
        assert_eq!(data.len(), texel_count(width, height), "R8 data size");
        TextureData {
            width,
            height,
            format: TexelFormat::R8Unorm,
            data,
            label: label.into(),
        }
    }

    /// An `R16Unorm` height texture from heights in [0, 1] (clamped, rounded to the nearest `u16`).
    ///
    /// # Panics
    /// If `heights.len() != width * height`.
    pub fn from_heights(
        width: u32,
        height: u32,
        heights: &[f32],
        label: impl Into<String>,
    ) -> Self {
        assert_eq!(heights.len(), texel_count(width, height), "height count");
        let texels = heights
            .iter()
            .map(|&h| (h.clamp(0.0, 1.0) * 65535.0).round() as u16);
        Self::from_u16(width, height, texels, label.into())
    }

    /// The texels of a height map as `u16`s: an `R16Unorm` texture's as they are, a BC4 one's
    /// decoded heights rounded to the nearest (what the max-height hierarchy and the cone map,
    /// 16-bit textures, are built from); `None` for other formats.
    pub fn heights_u16(&self) -> Option<Vec<u16>> {
        if let Some(decoded) = self.decoded_bc4() {
            return Some(
                decoded
                    .into_iter()
                    .map(|h| (f64::from(h) * 65535.0).round() as u16)
                    .collect(),
            );
        }
        (self.format == TexelFormat::R16Unorm).then(|| {
            self.data
                .chunks_exact(2)
                .map(|b| u16::from_le_bytes([b[0], b[1]]))
                .collect()
        })
    }

    /// The heights of a height map, exactly what the shaders sample at texel centres: an
    /// `R16Unorm` texture's `value / 65535`, a BC4 one's level 0 decoded as the specification
    /// defines it (`model::block`); `None` for other formats.
    pub fn heights(&self) -> Option<Vec<f32>> {
        if let Some(decoded) = self.decoded_bc4() {
            return Some(decoded);
        }
        self.heights_u16()
            .map(|v| v.into_iter().map(|t| f32::from(t) / 65535.0).collect())
    }

    /// Level 0 of a BC4 texture, decoded.
    fn decoded_bc4(&self) -> Option<Vec<f32>> {
        match self.format {
            TexelFormat::Block {
                codec: BlockCodec::Bc4,
                ..
            } => decode_bc4_channel(BlockCodec::Bc4, self.width, self.height, &self.data),
            _ => None,
        }
    }

    /// Size of the texel data in bytes (what the upload copies).
    pub fn byte_len(&self) -> usize {
        self.data.len()
    }

    pub(crate) fn from_u16(
        width: u32,
        height: u32,
        texels: impl Iterator<Item = u16>,
        label: String,
    ) -> Self {
        TextureData {
            width,
            height,
            format: TexelFormat::R16Unorm,
            data: texels.flat_map(u16::to_le_bytes).collect(),
            label,
        }
    }
}

fn texel_count(width: u32, height: u32) -> usize {
    width as usize * height as usize
}

/// One byte per texel, row 0 first: an alpha mask.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Mask {
    pub width: u32,
    pub height: u32,
    pub values: Vec<u8>,
}

impl TextureData {
    /// Replaces the alpha channel of an RGBA8 texture with `mask`, sampled at the nearest texel
    /// where the sizes differ (a mask need not match its colour map's size).
    ///
    /// # Panics
    /// If the texture is not RGBA8.
    pub fn set_alpha(&mut self, mask: &Mask) {
        assert!(
            matches!(
                self.format,
                TexelFormat::Rgba8Srgb | TexelFormat::Rgba8Unorm
            ),
            "alpha of an RGBA8 texture"
        );
        let (w, h) = (self.width as usize, self.height as usize);
        let (mw, mh) = (mask.width as usize, mask.height as usize);
        for j in 0..h {
            let mj = j * mh / h;
            for i in 0..w {
                let mi = i * mw / w;
                self.data[(j * w + i) * 4 + 3] = mask.values[mj * mw + mi];
            }
        }
    }
}
