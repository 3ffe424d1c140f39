//! What a map file holds and how it is converted ([`MapKind`]), and why one cannot be loaded
//! ([`TextureError`]): shared by the image decoders (`formats::image`) and the block-compressed
//! containers (`formats::block`).

use image::ImageError;
use std::path::PathBuf;

/// What a file holds, which decides how it is converted.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum MapKind {
    /// sRGB colour (albedo): `Rgba8Srgb`, grey expanded to RGB, alpha kept (255 if none).
    Colour,
    /// Tangent-space normal map: `Rgba8Unorm`, channels unchanged. A fourth channel is kept as is, because
    /// a packed normal+height map carries its height there. The DX/GL green convention is not converted
    /// here: the shader flips green for GL maps.
    Normal,
    /// Linear RGBA data read by channel (the metal-roughness map: roughness in green, metalness
    /// in blue): `Rgba8Unorm`, channels unchanged.
    Data,
    /// Height, white = high: `R16Unorm`.
    Height,
    /// Depth, white = deep: `R16Unorm` of `1 - value`, so that it reads as a height.
    Depth,
    /// Other linear grey data (AO, specular): `R8Unorm` of the first channel (the grey level, or
    /// red of a colour file: the channel the shaders read of such a map in RGBA).
    Linear,
}

/// Why a texture could not be loaded. Every message names the file.
#[derive(thiserror::Error, Debug)]
pub enum TextureError {
    /// The file is missing or unreadable.
    #[error("cannot read texture {}: {source}", .path.display())]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    /// Not a format (or a variant of one) this build decodes.
    #[error("unsupported image format in texture {}: {source}", .path.display())]
    Unsupported {
        path: PathBuf,
        #[source]
        source: ImageError,
    },
    /// Corrupt or truncated data; `source` is the decoder's reason.
    #[error("cannot decode texture {} (corrupt or truncated?): {source}", .path.display())]
    Decode {
        path: PathBuf,
        #[source]
        source: ImageError,
    },
    /// The decoder panicked on the file (caught, so that one bad file is one error).
    #[error("the image decoder failed on texture {} (corrupt file?)", .path.display())]
    DecoderPanic { path: PathBuf },
    /// The file has no bytes at all.
    #[error("texture {} is an empty file (0 bytes)", .path.display())]
    EmptyFile { path: PathBuf },
    /// The image has no texels.
    #[error("texture {} is empty ({width}x{height})", .path.display())]
    ZeroSize {
        path: PathBuf,
        width: u32,
        height: u32,
    },
    /// Wider or taller than the device's largest image.
    #[error(
        "texture {} is {width}x{height}, above the device limit of {max_size} texels a side",
        .path.display()
    )]
    TooLarge {
        path: PathBuf,
        width: u32,
        height: u32,
        max_size: u32,
    },
    /// A KTX2 or DDS file that cannot be read, or whose codec does not suit the map
    /// (`formats::block`).
    #[error("cannot load block-compressed texture {}: {reason}", .path.display())]
    Block { path: PathBuf, reason: String },
    /// [`load_height_from_alpha`] on a file without alpha.
    #[error("texture {} has no alpha channel to read a packed height from", .path.display())]
    NoAlpha { path: PathBuf },
}
