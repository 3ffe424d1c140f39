//! KTX2 files (the `ktx2` crate's header and level index types read them): a BC1, BC3, BC4, BC5 or
//! BC7 image and its levels.

use super::{checked, BlockImage};
use crate::model::block::BlockCodec;
use ktx2::Format;

/// The KTX2 file identifier.
const MAGIC: [u8; 12] = [
    0xAB, 0x4B, 0x54, 0x58, 0x20, 0x32, 0x30, 0xBB, 0x0D, 0x0A, 0x1A, 0x0A,
];

pub fn is_ktx2(bytes: &[u8]) -> bool {
    bytes.starts_with(&MAGIC)
}

/// The Vulkan formats read and written, with their codec and whether they are sRGB; BC1's RGB
/// forms are read only (a codec is written as its first entry).
const FORMATS: [(BlockCodec, bool, Format); 10] = [
    (BlockCodec::Bc1, false, Format::BC1_RGBA_UNORM_BLOCK),
    (BlockCodec::Bc1, true, Format::BC1_RGBA_SRGB_BLOCK),
    (BlockCodec::Bc1, false, Format::BC1_RGB_UNORM_BLOCK),
    (BlockCodec::Bc1, true, Format::BC1_RGB_SRGB_BLOCK),
    (BlockCodec::Bc3, false, Format::BC3_UNORM_BLOCK),
    (BlockCodec::Bc3, true, Format::BC3_SRGB_BLOCK),
    (BlockCodec::Bc4, false, Format::BC4_UNORM_BLOCK),
    (BlockCodec::Bc5, false, Format::BC5_UNORM_BLOCK),
    (BlockCodec::Bc7, false, Format::BC7_UNORM_BLOCK),
    (BlockCodec::Bc7, true, Format::BC7_SRGB_BLOCK),
];

/// The codec of a Vulkan format, and whether it is an sRGB one.
pub fn codec_of(format: Format) -> Option<(BlockCodec, bool)> {
    super::codec_in(&FORMATS, &format)
}

/// The Vulkan format a codec is written as (BC4 and BC5 have no sRGB form).
pub fn format_of(codec: BlockCodec, srgb: bool) -> Format {
    super::format_in(&FORMATS, codec, srgb)
}

pub fn dimensions(bytes: &[u8]) -> Option<(u32, u32)> {
    let header = header(bytes).ok()?;
    Some((header.pixel_width, header.pixel_height.max(1)))
}

/// The file's header (the `ktx2` crate's type, read from the first 80 bytes).
fn header(bytes: &[u8]) -> Result<ktx2::Header, String> {
    let first = bytes
        .get(..ktx2::Header::LENGTH)
        .and_then(|b| <&[u8; ktx2::Header::LENGTH]>::try_from(b).ok())
        .ok_or("not a valid KTX2 file: it ends inside its header")?;
    ktx2::Header::from_bytes(first).map_err(|e| format!("not a valid KTX2 file: {e}"))
}

/// The level index's entries, level 0 first, each checked to lie inside the file.
fn level_data(bytes: &[u8], levels: u32) -> Result<Vec<&[u8]>, String> {
    (0..levels as usize)
        .map(|k| {
            let at = ktx2::Header::LENGTH + k * ktx2::LevelIndex::LENGTH;
            let entry = bytes
                .get(at..at + ktx2::LevelIndex::LENGTH)
                .and_then(|b| <&[u8; ktx2::LevelIndex::LENGTH]>::try_from(b).ok())
                .ok_or("not a valid KTX2 file: it ends inside its level index")?;
            let level = ktx2::LevelIndex::from_bytes(entry);
            let start = usize::try_from(level.byte_offset).ok();
            let end = start.zip(usize::try_from(level.byte_length).ok());
            end.and_then(|(s, n)| bytes.get(s..s.checked_add(n)?))
                .ok_or_else(|| format!("level {k}'s data lies outside the file"))
        })
        .collect()
}

/// Reads the header and the level index only (the data format descriptor is not needed: the
/// header's Vulkan format says everything tmtechs reads, and a malformed descriptor cannot
/// stop a file whose levels are sound).
pub fn parse(bytes: &[u8]) -> Result<BlockImage, String> {
    let header = header(bytes)?;
    let Some(format) = header.format else {
        return Err(
            "its format is VK_FORMAT_UNDEFINED (a Basis Universal file); tmtechs reads BC1, \
             BC3, BC4, BC5 and BC7"
                .into(),
        );
    };
    let (codec, _) = codec_of(format)
        .ok_or_else(|| format!("its format {format:?} is not BC1, BC3, BC4, BC5 or BC7"))?;
    if let Some(scheme) = header.supercompression_scheme {
        return Err(format!(
            "it is supercompressed ({scheme:?}), which tmtechs does not read"
        ));
    }
    if header.pixel_depth > 1 || header.layer_count > 1 || header.face_count != 1 {
        return Err(format!(
            "it is not one 2D image (depth {}, {} layers, {} faces)",
            header.pixel_depth, header.layer_count, header.face_count
        ));
    }
    if header.pixel_height == 0 {
        return Err("it is a 1D image (height 0)".into());
    }
    super::check_size(header.pixel_width, header.pixel_height)?;
    let levels = header.level_count.max(1);
    super::check_levels(header.pixel_width, header.pixel_height, levels)?;
    let mut data = Vec::new();
    for (k, level) in level_data(bytes, levels)?.into_iter().enumerate() {
        let (w, h) = (
            (header.pixel_width >> k).max(1),
            (header.pixel_height >> k).max(1),
        );
        let expected = codec.level_bytes(w, h);
        if level.len() != expected {
            return Err(format!(
                "level {k} holds {} bytes, but {w}x{h} texels of {} take {expected}",
                level.len(),
                codec.name()
            ));
        }
        data.extend_from_slice(level);
    }
    checked(header.pixel_width, header.pixel_height, codec, levels, data)
}
